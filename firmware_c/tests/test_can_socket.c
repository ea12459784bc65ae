/*
 * test_can_socket.c - the SocketCAN endpoint on a real (virtual) CAN interface:
 * kernel filters pass only the sensor ids, error-frame mask set, frames sent arrive.
 * Needs vcan0 (or $RAC_TEST_CANIF): where the kernel has no CAN it exits 77 = skipped
 * (run it inside the virtme-ng VM of DESIGN.md section 2).
 */
#include <errno.h>
#include <net/if.h>
#include <poll.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include <linux/can.h>
#include <linux/can/raw.h>

#include "can_socket.h"
#include "can_peer.h"
#include "test_util.h"

static void raw_send(int fd, uint32_t id, uint8_t len)
{
    struct can_frame f;
    memset(&f, 0, sizeof f);
    f.can_id = id;
    f.len = len;
    f.data[0] = 0xAB;
    CHECK(write(fd, &f, sizeof f) == (ssize_t)sizeof f);
}

/* Read what the module receives within 200 ms. */
static unsigned collect(can_socket *s, link_can_frame *out, unsigned max)
{
    unsigned n = 0;
    struct pollfd p = {s->fd, POLLIN, 0};
    while (n < max && poll(&p, 1, 200) > 0) {
        if (can_socket_read(s, &out[n]) == 1) {
            n++;
        }
    }
    return n;
}

int main(void)
{
    const char *iface = getenv("RAC_TEST_CANIF") ? getenv("RAC_TEST_CANIF") : "vcan0";
    can_socket s;
    char err[160];

    if (can_socket_open(&s, iface, err, sizeof err) != 0) {
        (void)printf("test_can_socket: skipped (%s)\n", err);
        return SKIP;
    }
    const int peer = can_peer_open(iface);
    CHECK(peer >= 0);

    raw_send(peer, 0x101u, 8);
    raw_send(peer, 0x200u, 8);                 /* filtered: other id */
    raw_send(peer, 0x101u | CAN_EFF_FLAG, 8);  /* filtered: extended frame */
    raw_send(peer, 0x102u | CAN_RTR_FLAG, 0);  /* filtered: remote frame */
    raw_send(peer, 0x102u, 3);                 /* passes: the guard rejects its length */
    link_can_frame got[8];
    const unsigned n = collect(&s, got, 8);
    CHECK(n == 2u);
    CHECK(n >= 1u && got[0].id == 0x101u && got[0].len == 8u && got[0].data[0] == 0xABu);
    CHECK(n >= 2u && got[1].id == 0x102u && got[1].len == 3u);
    CHECK(s.rx_frames == 2u);
    CHECK(can_socket_read(&s, &got[0]) == 0); /* non-blocking when empty */

    /* what the module sends reaches other sockets on the bus */
    link_can_frame f;
    memset(&f, 0, sizeof f);
    f.id = 0x110u;
    f.len = 8u;
    f.data[7] = 0x5Au;
    CHECK(can_socket_write(&s, &f) == 0 && s.tx_frames == 1u);
    struct pollfd p = {peer, POLLIN, 0};
    CHECK(poll(&p, 1, 500) == 1);
    struct can_frame rf;
    CHECK(read(peer, &rf, sizeof rf) == (ssize_t)sizeof rf);
    CHECK(rf.can_id == 0x110u && rf.len == 8u && rf.data[7] == 0x5Au);

    (void)close(peer);
    can_socket_close(&s);
    return test_report("test_can_socket");
}
