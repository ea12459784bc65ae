/* can_socket.c - see can_socket.h. Linux only. */
#include "can_socket.h"

#include <errno.h>
#include <fcntl.h>
#include <net/if.h>
#include <stdio.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>

#include "ase_hil_can.h"

/* Our flag constants must be the kernel's, since ids pass through unchanged. */
_Static_assert(LINK_CAN_EFF_FLAG == CAN_EFF_FLAG, "EFF flag differs from <linux/can.h>");
_Static_assert(LINK_CAN_RTR_FLAG == CAN_RTR_FLAG, "RTR flag differs from <linux/can.h>");
_Static_assert(LINK_CAN_ERR_FLAG == CAN_ERR_FLAG, "ERR flag differs from <linux/can.h>");

static int fail(can_socket *s, char *err, size_t errlen, const char *what, const char *iface)
{
    const int e = errno;
    (void)snprintf(err, errlen, "CAN %s on %s: %s", what, iface, strerror(e));
    if (s->fd >= 0) {
        (void)close(s->fd);
        s->fd = -1;
    }
    return -1;
}

int can_socket_open(can_socket *s, const char *iface, char *err, size_t errlen)
{
    struct sockaddr_can addr;
    /* Exact-id filters: the mask includes EFF and RTR so extended or remote frames with
       the same 11 bits do not pass. */
    const struct can_filter filters[2] = {
        {ASE_HIL_CAN_SENSOR_TIP_FRAME_ID, CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG},
        {ASE_HIL_CAN_SENSOR_FUS_FRAME_ID, CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG},
    };
    const can_err_mask_t err_mask = CAN_ERR_MASK; /* every error class is counted */

    memset(s, 0, sizeof *s);
    s->fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (s->fd < 0) {
        return fail(s, err, errlen, "socket(PF_CAN)", iface);
    }
    if (setsockopt(s->fd, SOL_CAN_RAW, CAN_RAW_FILTER, filters, sizeof filters) != 0) {
        return fail(s, err, errlen, "CAN_RAW_FILTER", iface);
    }
    if (setsockopt(s->fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) != 0) {
        return fail(s, err, errlen, "CAN_RAW_ERR_FILTER", iface);
    }
    const int flags = fcntl(s->fd, F_GETFL, 0);
    if (flags < 0 || fcntl(s->fd, F_SETFL, flags | O_NONBLOCK) != 0) {
        return fail(s, err, errlen, "O_NONBLOCK", iface);
    }
    const unsigned ifindex = if_nametoindex(iface);
    if (ifindex == 0u) {
        return fail(s, err, errlen, "interface lookup", iface);
    }
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    addr.can_ifindex = (int)ifindex;
    if (bind(s->fd, (const struct sockaddr *)&addr, sizeof addr) != 0) {
        return fail(s, err, errlen, "bind", iface);
    }
    return 0;
}

int can_socket_read(can_socket *s, link_can_frame *f)
{
    struct can_frame cf;
    const ssize_t n = read(s->fd, &cf, sizeof cf);
    if (n < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) {
            return 0;
        }
        s->rx_errors++;
        return -1;
    }
    if ((size_t)n != sizeof cf) { /* classic frames only (CAN FD not enabled) */
        s->rx_errors++;
        return -1;
    }
    f->id = cf.can_id;
    /* pass the DLC as received (the guard rejects != 8), but never copy beyond 8 bytes */
    f->len = cf.len;
    memset(f->data, 0, sizeof f->data);
    memcpy(f->data, cf.data, cf.len > 8u ? 8u : cf.len);
    s->rx_frames++;
    return 1;
}

int can_socket_write(can_socket *s, const link_can_frame *f)
{
    struct can_frame cf;
    memset(&cf, 0, sizeof cf);
    cf.can_id = f->id;
    cf.len = f->len > 8u ? 8u : f->len;
    memcpy(cf.data, f->data, cf.len);
    const ssize_t n = write(s->fd, &cf, sizeof cf);
    if (n != (ssize_t)sizeof cf) {
        s->tx_errors++;
        return -1;
    }
    s->tx_frames++;
    return 0;
}

void can_socket_close(can_socket *s)
{
    if (s->fd >= 0) {
        (void)close(s->fd);
    }
    s->fd = -1;
}
