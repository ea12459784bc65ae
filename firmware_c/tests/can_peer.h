/* can_peer.h - a raw SocketCAN socket for the tests that play the other side of the bus. */
#ifndef RAC_TEST_CAN_PEER_H
#define RAC_TEST_CAN_PEER_H

#include <net/if.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include <linux/can.h>
#include <linux/can/raw.h>

/* Exit code ctest reads as "skipped" (no vcan on this kernel). */
#define SKIP 77

/* Bound raw CAN socket on iface (no filters: the peer sees every frame), or -1. */
static inline int can_peer_open(const char *iface)
{
    struct sockaddr_can a;
    const int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd < 0) {
        return -1;
    }
    memset(&a, 0, sizeof a);
    a.can_family = AF_CAN;
    a.can_ifindex = (int)if_nametoindex(iface);
    if (a.can_ifindex == 0 || bind(fd, (struct sockaddr *)&a, sizeof a) != 0) {
        (void)close(fd);
        return -1;
    }
    return fd;
}

#endif
