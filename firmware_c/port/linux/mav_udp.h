/*
 * mav_udp.h - MAVLink 2 over UDP on the loopback: the ground-station link in both lanes
 * (HEARTBEAT, COMMAND_LONG MAV_CMD_ASE_ENGAGE -> COMMAND_ACK, ASE_CTRL_STATUS) and, in
 * the mavlink lane, the HIL loop itself (ASE_HIL_SENSOR in, ASE_HIL_COMMAND out).
 * One non-blocking socket bound to --mav-bind; every received byte goes through
 * mavlink_parse_char; what the messages mean is left to the caller's handlers.
 */
#ifndef RAC_PORT_MAV_UDP_H
#define RAC_PORT_MAV_UDP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "ase_hil/mavlink.h"
#include "link_types.h"

#define MAV_TO_GCS 0x1u
#define MAV_TO_PLANT 0x2u

typedef struct {
    uint32_t addr; /* IPv4, host byte order */
    uint16_t port; /* host byte order; 0 for bind = any free port */
} mav_endpoint;

typedef struct {
    mav_endpoint bind;
    mav_endpoint gcs;
    mav_endpoint plant;
    bool has_plant;
    uint8_t sysid;  /* our MAVLink system id */
    uint8_t compid; /* our component id */
    uint8_t chan;   /* mavlink parser/sequence channel (MAVLINK_COMM_n) */
} mav_udp_config;

typedef struct {
    void *user;
    /* ASE_HIL_SENSOR decoded to a sample (not yet checked). NULL: counted as unhandled. */
    void (*on_sensor)(void *user, const link_sample *raw);
    /* MAV_CMD_ASE_ENGAGE with param1 1 (engage) or 0 (disengage); returns a MAV_RESULT.
       NULL: the command is answered MAV_RESULT_UNSUPPORTED. */
    uint8_t (*on_engage)(void *user, bool engage);
} mav_udp_handlers;

typedef struct {
    uint32_t datagrams;
    uint32_t messages;      /* good messages */
    uint32_t parse_errors;  /* bad CRC (also unknown ids: no CRC_EXTRA) or bad header */
    uint32_t truncated;     /* datagram ended inside a message, or was cut by the buffer */
    uint32_t socket_errors;
    uint32_t unhandled;     /* good messages we do not act on (other than HEARTBEAT) */
    uint32_t heartbeats;    /* HEARTBEATs received (GCS or plant alive) */
    uint32_t not_for_us;    /* commands addressed to another system/component */
    uint32_t commands;      /* COMMAND_LONG/INT answered */
    uint32_t tx_messages;
    uint32_t tx_errors;
} mav_udp_counters;

typedef struct {
    int fd;
    mav_udp_config cfg;
    uint16_t bound_port; /* actual port (useful when bind.port was 0) */
    mav_udp_counters n;
} mav_udp;

/* Parse "A.B.C.D:PORT"; only 127.0.0.0/8 is accepted (this rig talks loopback only).
   0 on success, -1 with a message. */
int mav_parse_endpoint(const char *text, mav_endpoint *ep, char *err, size_t errlen);

int mav_udp_open(mav_udp *m, const mav_udp_config *cfg, char *err, size_t errlen);
void mav_udp_close(mav_udp *m);
/* Read and handle every pending datagram (bounded per call). Returns messages handled. */
unsigned mav_udp_drain(mav_udp *m, const mav_udp_handlers *h);

/* Senders; dest is a MAV_TO_* mask (PLANT is skipped when there is no plant peer).
   Return the number of datagrams that failed (0 = all sent). */
unsigned mav_udp_send_heartbeat(mav_udp *m, unsigned dest, uint8_t base_mode,
                                uint32_t custom_mode, uint8_t system_status);
unsigned mav_udp_send_status(mav_udp *m, unsigned dest, const mavlink_ase_ctrl_status_t *st);
unsigned mav_udp_send_command(mav_udp *m, uint32_t sample_echo, const float u_deg[4]);

#endif
