/* One lockstep sample's MAVLink exchange in C: the plant's side of the loop between "sample
 * k is sensed" and "its command is in" (plant_server/server.py's run loop, MavPlantLink,
 * GroundStation.wait_status), with the semantics of the Python path it replaces, message by
 * message, so that nothing recorded changes (plant_server/plant_exchange.py says how that
 * is checked).
 *
 * Why C: that exchange is one sendto, a wait and about four recvfrom a sample, and in Python
 * (socket calls, select, struct, the MAVLink CRC) it was about 140 us of a 240 us lockstep
 * sample; the plant's Python side could not reach 100x real time around it (issue 20,
 * bench/results.md "the Python link's ceiling").
 *
 * What it does, in order, all in one call:
 * 1. packs ASE_HIL_SENSOR with mavgen's C codec (firmware_c/generated/mavlink, from the
 *    dialect XML, as the controller's) and the caller's sequence number, and sends it to the
 *    controller;
 * 2. waits for the command echoing k on the loop socket until the deadline, reading every
 *    datagram that is there each time it wakes (MavPlantLink.poll), then reads the socket
 *    empty once more (the run loop's drain of the status sent with the command);
 * 3. on the ground-station socket: reads it empty, or waits until the status of sample k is
 *    in (GroundStation.wait_status), or nothing.
 * Every message it takes is handed back in arrival order (msgid and payload, zero-extended
 * as MAVLink 2 truncates it), for the Python side to decode with the dialect's own struct;
 * C only frames, checks and routes.
 *
 * What it takes: a datagram from the endpoint's peer (address and port) that is exactly one
 * unsigned MAVLink 2 message with no incompatibility flag, a payload no longer than its
 * message's, a good CRC, of ASE_HIL_COMMAND or ASE_CTRL_STATUS (loop) or ASE_CTRL_STATUS or
 * HEARTBEAT (ground station): what ase_wire/mavlink_codec.unpack_datagram takes of those.
 * A datagram from anyone else is counted and dropped (MavEndpoint's only_peer). Anything
 * else from the peer (signed, several messages, another message, a bad CRC) stops the call:
 * the datagram is handed back whole and the Python path, with pymavlink's parser, goes on
 * from exactly there, so it is parsed and counted as it always was.
 *
 * No allocation; the caller owns every buffer (struct plant_exchange). Complexity per call:
 * one send, and per datagram read one recvfrom and a CRC over at most 280 bytes; at most
 * XCHG_MAX_ITEMS messages are taken per call (then it stops and Python goes on).
 */
#define _GNU_SOURCE
#include <errno.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdint.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>

#include "ase_hil/mavlink.h"

enum { XCHG_ABI = 1 };
enum { XCHG_MAX_ITEMS = 32, XCHG_PAYLOAD = 64, XCHG_DGRAM = 2048 };

/* where the call stopped (struct plant_exchange.phase): the Python path goes on from there */
enum {
    XCHG_SENT = 1,        /* sent; waiting for the command (stopped before it came) */
    XCHG_COMMAND = 2,     /* the command is in, or the deadline passed (got says which) */
    XCHG_DRAINED = 3,     /* the loop socket was read empty after it */
    XCHG_DONE = 4         /* the ground station's part is done too */
};

/* ground-station part (struct plant_exchange.gcs_mode) */
enum { XCHG_GCS_NONE = 0, XCHG_GCS_DRAIN = 1, XCHG_GCS_WAIT = 2 };

/* items' endpoint and phase */
enum { XCHG_EP_LOOP = 0, XCHG_EP_GCS = 1 };
enum { XCHG_IN_WAIT = 0, XCHG_IN_DRAIN = 1, XCHG_IN_GCS = 2 };

struct xchg_item {
    int32_t ep;          /* XCHG_EP_LOOP or XCHG_EP_GCS */
    int32_t in;          /* XCHG_IN_*: which part of the exchange read it */
    uint32_t msgid;
    int32_t len;         /* payload bytes on the wire (before zero extension) */
    int32_t group;       /* XCHG_IN_WAIT: the items one MavPlantLink.poll would have returned
                            together (it returns once a command is among them) */
    int32_t pad_;
    int64_t rx_ns;       /* CLOCK_MONOTONIC when it was taken */
    uint8_t payload[XCHG_PAYLOAD];
};

struct xchg_endpoint {
    int64_t fd;            /* the Python endpoint's socket (non-blocking UDP) */
    uint32_t peer_addr;    /* network byte order */
    uint32_t peer_port;    /* network byte order, in the low 16 bits */
};

/* what the call counts on one endpoint (zeroed at each call) */
struct xchg_counts {
    int64_t foreign;       /* datagrams from anyone but the peer, dropped */
    int64_t packets;       /* messages taken (the parser's total_packets_received) */
    int64_t bytes;         /* their bytes (total_bytes_received) */
};

/* Laid out in three blocks of 8-byte fields, so that the binding reads and writes each
 * block with one struct call (plant_exchange.py) */
struct plant_exchange {
    /* set once */
    struct xchg_endpoint loop, gcs;
    double dt;                 /* the sample period (s): ASE_HIL_SENSOR.time_usec */
    int64_t sysid, compid;
    int64_t echo_modulus_m1;   /* commands and statuses echo k & this (2^32 - 1) */
    /* in, per call */
    int64_t k;                 /* the sample */
    int64_t seq;               /* the loop link's next sequence number */
    int64_t valid;             /* ASE_HIL_SENSOR.valid */
    int64_t gcs_mode;          /* XCHG_GCS_* */
    int64_t gcs_last_sample;   /* GroundStation.last_sample (-1: none) */
    double y[4];               /* the sensor values (rounded to float32 here: y_wire) */
    double timeout_s;          /* > 0: the command's deadline is this after the send ... */
    double deadline_s;         /* ... else this, CLOCK_MONOTONIC seconds (realtime) */
    double status_wait_s;      /* XCHG_GCS_WAIT: how long to wait for the status of k */
    /* out, per call */
    int64_t phase;             /* XCHG_* reached */
    int64_t got;               /* the index in items of the command echoing k, or -1 */
    int64_t seq_out;           /* the sequence number after the send */
    int64_t sent_ns;           /* CLOCK_MONOTONIC just before the send */
    int64_t sent_bytes;        /* the sensor datagram's length, 0 if the send failed */
    int64_t send_errno;        /* 0, or why sendto failed */
    int64_t status_missed;     /* XCHG_GCS_WAIT: 1 if the status of k did not come */
    int64_t deadline_ns;       /* the deadline of the part where the call stopped */
    int64_t pushback_ep;       /* -1, or the endpoint whose datagram is handed back */
    int64_t pushback_len;
    int64_t n_items;
    int64_t done_ns;           /* CLOCK_MONOTONIC when the call returned */
    struct xchg_counts loop_counts, gcs_counts;
    double y_wire[4];          /* y as sent: rounded to float32 (MavPlantLink.wire_values) */
    struct xchg_item items[XCHG_MAX_ITEMS];
    uint8_t pushback[XCHG_DGRAM];
};

int plant_exchange_abi(void);
int plant_exchange_abi(void) { return XCHG_ABI; }

size_t plant_exchange_size(void);
size_t plant_exchange_size(void) { return sizeof(struct plant_exchange); }

static int64_t now_ns(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + (int64_t)ts.tv_nsec;
}

/* the message ids each endpoint takes here, and their payload size */
static int taken(int ep, uint32_t msgid, uint8_t *size, uint8_t *crc_extra)
{
    if (msgid == MAVLINK_MSG_ID_ASE_CTRL_STATUS) {
        *size = MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN;
        *crc_extra = MAVLINK_MSG_ID_ASE_CTRL_STATUS_CRC;
        return 1;
    }
    if (ep == XCHG_EP_LOOP && msgid == MAVLINK_MSG_ID_ASE_HIL_COMMAND) {
        *size = MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN;
        *crc_extra = MAVLINK_MSG_ID_ASE_HIL_COMMAND_CRC;
        return 1;
    }
    if (ep == XCHG_EP_GCS && msgid == MAVLINK_MSG_ID_HEARTBEAT) {
        *size = MAVLINK_MSG_ID_HEARTBEAT_LEN;
        *crc_extra = MAVLINK_MSG_ID_HEARTBEAT_CRC;
        return 1;
    }
    return 0;
}

static uint32_t le32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

/* outcome of reading one endpoint */
enum { RD_EMPTY = 0, RD_STOP = 1 };

/* Read `ep` until its socket is empty, taking each message as an item (phase `in`); RD_STOP
 * if a datagram is handed back or the items are full. */
static int read_empty(struct plant_exchange *x, int ep_index, int32_t in, int32_t group)
{
    const struct xchg_endpoint *ep = ep_index == XCHG_EP_LOOP ? &x->loop : &x->gcs;
    struct xchg_counts *cnt = ep_index == XCHG_EP_LOOP ? &x->loop_counts : &x->gcs_counts;
    uint8_t buf[XCHG_DGRAM];
    for (;;) {
        if (x->n_items >= XCHG_MAX_ITEMS)
            return RD_STOP;
        struct sockaddr_in from;
        socklen_t flen = sizeof from;
        const ssize_t n = recvfrom((int)ep->fd, buf, sizeof buf, MSG_DONTWAIT,
                                   (struct sockaddr *)&from, &flen);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return RD_EMPTY;     /* EAGAIN (or an error Python's next read will meet) */
        }
        if (flen < (socklen_t)sizeof from || from.sin_family != AF_INET
                || from.sin_addr.s_addr != ep->peer_addr
                || (uint32_t)from.sin_port != ep->peer_port) {
            cnt->foreign += 1;
            continue;
        }
        const size_t len = (size_t)n;
        uint8_t size = 0, crc_extra = 0;
        const uint32_t msgid = len >= MAVLINK_NUM_NON_PAYLOAD_BYTES
            ? ((uint32_t)buf[7] | (uint32_t)buf[8] << 8 | (uint32_t)buf[9] << 16) : 0u;
        int ok = len >= MAVLINK_NUM_NON_PAYLOAD_BYTES && buf[0] == MAVLINK_STX
            && buf[2] == 0 && len == (size_t)buf[1] + MAVLINK_NUM_NON_PAYLOAD_BYTES
            && taken(ep_index, msgid, &size, &crc_extra) && buf[1] <= size;
        if (ok) {
            uint16_t crc = crc_calculate(buf + 1, (uint16_t)(len - 3));
            crc_accumulate(crc_extra, &crc);
            ok = crc == (uint16_t)(buf[len - 2] | buf[len - 1] << 8);
        }
        if (!ok) {
            x->pushback_ep = ep_index;
            x->pushback_len = (int64_t)len;
            memcpy(x->pushback, buf, len);
            return RD_STOP;
        }
        struct xchg_item *it = &x->items[x->n_items++];
        it->ep = ep_index;
        it->in = in;
        it->group = group;
        it->pad_ = 0;
        it->msgid = msgid;
        it->len = buf[1];
        it->rx_ns = now_ns();
        memset(it->payload, 0, sizeof it->payload);
        memcpy(it->payload, buf + 10, buf[1]);
        cnt->packets += 1;
        cnt->bytes += (int64_t)len;
    }
}

/* Wait until `ep`'s socket is readable or `deadline_ns` (0 for no wait); 1 if readable. */
static int wait_readable(const struct xchg_endpoint *ep, int64_t deadline_ns)
{
    for (;;) {
        const int64_t left = deadline_ns - now_ns();
        if (left <= 0)
            return 0;
        struct pollfd p = {.fd = (int)ep->fd, .events = POLLIN, .revents = 0};
        struct timespec ts = {.tv_sec = (time_t)(left / 1000000000LL),
                              .tv_nsec = (long)(left % 1000000000LL)};
        const int r = ppoll(&p, 1, &ts, NULL);
        if (r > 0)
            return 1;
        if (r == 0)
            return 0;
        if (errno != EINTR)
            return 1;            /* let the read meet the error, as select's caller would */
    }
}

static int is_command_for_k(const struct plant_exchange *x, const struct xchg_item *it)
{
    return it->ep == XCHG_EP_LOOP && it->msgid == MAVLINK_MSG_ID_ASE_HIL_COMMAND
        && (int64_t)le32(it->payload) == (x->k & x->echo_modulus_m1);
}

static void send_sensors(struct plant_exchange *x)
{
    mavlink_status_t st;
    memset(&st, 0, sizeof st);
    st.current_tx_seq = (uint8_t)x->seq;
    mavlink_message_t msg;
    float f[4];
    for (int i = 0; i < 4; ++i) {        /* IEEE round to nearest, as np.float32(y) */
        f[i] = (float)x->y[i];
        x->y_wire[i] = (double)f[i];
    }
    /* (k * DT) * 1e6 rounded half to even: Python's round(k * DT * 1e6) */
    const double t_us = (double)x->k * x->dt * 1e6;
    (void)mavlink_msg_ase_hil_sensor_pack_status(
        (uint8_t)x->sysid, (uint8_t)x->compid, &st, &msg, (uint64_t)llrint(t_us),
        (uint32_t)((uint64_t)x->k & 0xFFFFFFFFu), f[0], f[1], f[2], f[3], (uint8_t)x->valid);
    uint8_t buf[MAVLINK_MAX_PACKET_LEN];
    const uint16_t n = mavlink_msg_to_send_buffer(buf, &msg);
    struct sockaddr_in to;
    memset(&to, 0, sizeof to);
    to.sin_family = AF_INET;
    to.sin_addr.s_addr = x->loop.peer_addr;
    to.sin_port = (in_port_t)x->loop.peer_port;
    x->sent_ns = now_ns();
    ssize_t r;
    do {
        r = sendto((int)x->loop.fd, buf, n, 0, (const struct sockaddr *)&to, sizeof to);
    } while (r < 0 && errno == EINTR);
    x->send_errno = r < 0 ? errno : 0;
    x->sent_bytes = r < 0 ? 0 : (int64_t)n;
    x->seq_out = r < 0 ? x->seq : (int64_t)((x->seq + 1) & 0xFF);
}

static void exchange(struct plant_exchange *x)
{
    x->phase = 0;
    x->got = -1;
    x->status_missed = 0;
    x->pushback_ep = -1;
    x->pushback_len = 0;
    x->n_items = 0;
    x->deadline_ns = 0;
    memset(&x->loop_counts, 0, sizeof x->loop_counts);
    memset(&x->gcs_counts, 0, sizeof x->gcs_counts);
    send_sensors(x);
    if (x->send_errno != 0)
        return;                  /* Python's send raises it, as before */
    x->phase = XCHG_SENT;
    const int64_t deadline = x->timeout_s > 0.0
        ? now_ns() + (int64_t)(x->timeout_s * 1e9) : (int64_t)(x->deadline_s * 1e9);
    x->deadline_ns = deadline;
    /* 2. the command: wake, read everything there, until the command of k is among it */
    int32_t group = 0;
    while (x->got < 0) {
        if (!wait_readable(&x->loop, deadline))
            break;
        const int64_t first = x->n_items;
        const int stop = read_empty(x, XCHG_EP_LOOP, XCHG_IN_WAIT, group);
        int commands = 0;
        for (int64_t i = first; i < x->n_items; ++i) {
            const struct xchg_item *it = &x->items[i];
            commands |= it->msgid == MAVLINK_MSG_ID_ASE_HIL_COMMAND;
            if (is_command_for_k(x, it))
                x->got = i;
        }
        if (stop == RD_STOP)
            return;
        group += commands;
    }
    x->phase = XCHG_COMMAND;
    if (x->got < 0)
        return;                  /* no command by the deadline: the run loop decides */
    if (read_empty(x, XCHG_EP_LOOP, XCHG_IN_DRAIN, 0) == RD_STOP)
        return;
    x->phase = XCHG_DRAINED;
    /* 3. the ground station */
    if (x->gcs_mode == XCHG_GCS_DRAIN) {
        if (read_empty(x, XCHG_EP_GCS, XCHG_IN_GCS, 0) == RD_STOP)
            return;
    } else if (x->gcs_mode == XCHG_GCS_WAIT) {
        const int64_t want = x->k & x->echo_modulus_m1;
        const int64_t until = now_ns() + (int64_t)(x->status_wait_s * 1e9);
        x->deadline_ns = until;
        int64_t last = x->gcs_last_sample;
        int64_t seen = x->n_items;
        int stop = read_empty(x, XCHG_EP_GCS, XCHG_IN_GCS, 0);
        for (;;) {
            for (; seen < x->n_items; ++seen) {
                const struct xchg_item *it = &x->items[seen];
                if (it->msgid == MAVLINK_MSG_ID_ASE_CTRL_STATUS)
                    last = (int64_t)le32(it->payload);
            }
            if (stop == RD_STOP)
                return;
            if (last == want)
                break;
            if (!wait_readable(&x->gcs, until)) {
                x->status_missed = 1;
                break;
            }
            stop = read_empty(x, XCHG_EP_GCS, XCHG_IN_GCS, 0);
        }
    }
    x->phase = XCHG_DONE;
}

/* The exchange of sample x->k (see the top of the file); x->phase says how far it went. */
void plant_exchange_sample(struct plant_exchange *x);
void plant_exchange_sample(struct plant_exchange *x)
{
    exchange(x);
    x->done_ns = now_ns();
}
