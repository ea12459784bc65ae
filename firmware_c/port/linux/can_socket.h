/*
 * can_socket.h - raw SocketCAN (AF_CAN/CAN_RAW) endpoint of the CAN lane: kernel filters
 * pass only the two sensor ids (exact match, standard data frames) plus error frames,
 * so the controller never spends time on other traffic but still sees bus errors.
 * Non-blocking; the loop drains it every tick.
 */
#ifndef RAC_PORT_CAN_SOCKET_H
#define RAC_PORT_CAN_SOCKET_H

#include <stddef.h>
#include <stdint.h>

#include "link_types.h"

typedef struct {
    int fd;
    uint32_t rx_frames;
    uint32_t rx_errors; /* short/odd reads and socket errors (frame errors are the guard's) */
    uint32_t tx_frames;
    uint32_t tx_errors; /* e.g. ENOBUFS: tx queue full */
} can_socket;

/* Open and bind on iface (e.g. "vcan0"). 0 on success, else -1 with a message in err. */
int can_socket_open(can_socket *s, const char *iface, char *err, size_t errlen);
/* 1: *f holds a frame; 0: nothing pending; -1: read error (counted). */
int can_socket_read(can_socket *s, link_can_frame *f);
/* 0: sent; -1: not sent (counted). */
int can_socket_write(can_socket *s, const link_can_frame *f);
void can_socket_close(can_socket *s);

#endif
