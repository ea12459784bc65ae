/*
 * mav_peer.h - a test-side MAVLink/UDP peer (plays plant or ground station): a loopback
 * socket, send a packed message to a port, receive the next message of a given id.
 */
#ifndef RAC_TEST_MAV_PEER_H
#define RAC_TEST_MAV_PEER_H

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include "ase_hil/mavlink.h"
#include "rt_loop.h"

#define PEER_SYSID 255u
#define PEER_COMPID 190u /* MAV_COMP_ID_MISSIONPLANNER */

typedef struct {
    int fd;
    uint16_t port;
    uint8_t chan;
} mav_peer;

static inline int peer_open(mav_peer *p, uint8_t chan)
{
    struct sockaddr_in sa;
    socklen_t len = sizeof sa;
    memset(&sa, 0, sizeof sa);
    sa.sin_family = AF_INET;
    sa.sin_addr.s_addr = htonl(0x7F000001u);
    p->chan = chan;
    p->fd = socket(AF_INET, SOCK_DGRAM, 0);
    if (p->fd < 0 || bind(p->fd, (struct sockaddr *)&sa, sizeof sa) != 0 ||
        getsockname(p->fd, (struct sockaddr *)&sa, &len) != 0) {
        return -1;
    }
    p->port = ntohs(sa.sin_port);
    return 0;
}

static inline void peer_close(mav_peer *p)
{
    (void)close(p->fd);
}

static inline int peer_send_raw(const mav_peer *p, uint16_t to_port, const void *buf, size_t n)
{
    struct sockaddr_in to;
    memset(&to, 0, sizeof to);
    to.sin_family = AF_INET;
    to.sin_addr.s_addr = htonl(0x7F000001u);
    to.sin_port = htons(to_port);
    return sendto(p->fd, buf, n, 0, (struct sockaddr *)&to, sizeof to) == (ssize_t)n ? 0 : -1;
}

static inline int peer_send(const mav_peer *p, uint16_t to_port, const mavlink_message_t *m)
{
    uint8_t buf[MAVLINK_MAX_PACKET_LEN];
    const uint16_t n = mavlink_msg_to_send_buffer(buf, m);
    return peer_send_raw(p, to_port, buf, n);
}

/* Wait up to timeout_ms for a message with msgid (others are skipped). */
static inline bool peer_recv(mav_peer *p, uint32_t msgid, mavlink_message_t *out, int timeout_ms)
{
    const int64_t end = rt_now_ns() + (int64_t)timeout_ms * 1000000LL;
    for (;;) {
        const int64_t left_ms = (end - rt_now_ns()) / 1000000LL;
        if (left_ms < 0) {
            return false;
        }
        struct pollfd pf = {p->fd, POLLIN, 0};
        if (poll(&pf, 1, (int)left_ms) <= 0) {
            return false;
        }
        uint8_t buf[2048];
        const ssize_t n = recv(p->fd, buf, sizeof buf, 0);
        for (ssize_t i = 0; i < n; ++i) {
            mavlink_status_t st;
            if (mavlink_parse_char(p->chan, buf[i], out, &st) == MAVLINK_FRAMING_OK &&
                out->msgid == msgid) {
                return true;
            }
        }
    }
}

/* Discard everything queued. */
static inline void peer_flush(mav_peer *p)
{
    uint8_t buf[2048];
    struct pollfd pf = {p->fd, POLLIN, 0};
    while (poll(&pf, 1, 0) > 0) {
        if (recv(p->fd, buf, sizeof buf, 0) < 0) {
            break;
        }
    }
}

static inline void pack_engage(mavlink_message_t *m, float param1, uint8_t target)
{
    (void)mavlink_msg_command_long_pack(PEER_SYSID, PEER_COMPID, m, target, 0,
                                        MAV_CMD_ASE_ENGAGE, 0, param1, 0, 0, 0, 0, 0, 0);
}

static inline void pack_sensor(mavlink_message_t *m, uint32_t k, float le, float te, uint8_t valid)
{
    (void)mavlink_msg_ase_hil_sensor_pack(PEER_SYSID, 0, m, (uint64_t)k * 12500u, k, le, te,
                                          0.5f, -0.5f, valid);
}

#endif
