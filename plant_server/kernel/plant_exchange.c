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
 * What it takes is handed back as the Python path would absorb it, decoded by mavgen's C
 * codec into typed records: the command echoing k; for each group of statuses the Python
 * path absorbs together (the loop's poll returns once a command is among what it read; the
 * drain after it is one more), the last status of the group, which is all that absorbing it
 * leaves behind (every field is overwritten, then the mode compared); at the ground
 * station, how many statuses and heartbeats came and the last status.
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
 * one send, a recvmmsg per XCHG_BATCH datagrams read and a CRC over each (at most 280
 * bytes); at most
 * XCHG_MAX_GROUPS groups of loop statuses are taken per call (then it stops and Python goes
 * on).
 */
#define _GNU_SOURCE
#include <assert.h>
#include <errno.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdint.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <time.h>

#include "ase_hil/mavlink.h"

enum { XCHG_ABI = 2 };
enum { XCHG_MAX_GROUPS = 4, XCHG_BATCH = 8 };
/* a datagram read at most, as MavEndpoint reads one (recvfrom(4096)): a longer one is cut
 * where the Python path would cut it */
enum { XCHG_DGRAM = 4096 };

/* where the call stopped (struct plant_exchange.phase): the Python path goes on from there */
enum {
    XCHG_SENT = 1,        /* sent; waiting for the command (stopped before it came) */
    XCHG_COMMAND = 2,     /* the command is in, or the deadline passed (got says which) */
    XCHG_DRAINED = 3,     /* the loop socket was read empty after it */
    XCHG_DONE = 4         /* the ground station's part is done too */
};

/* ground-station part (struct plant_exchange.gcs_mode) */
enum { XCHG_GCS_NONE = 0, XCHG_GCS_DRAIN = 1, XCHG_GCS_WAIT = 2 };

enum { XCHG_EP_LOOP = 0, XCHG_EP_GCS = 1 };

/* ASE_CTRL_STATUS as the plant's loop absorbs it (plant_server/server.py _absorb_status):
 * ints as int64, floats as double, in the binding's order */
/* block 5's pick (PICK_FIELDS), the tail of both records below */
struct xchg_pick {
    int64_t pick_source;
    double pick_distance;
    int64_t nearest_case_id;
    double nearest_distance;
    int64_t runner_up_case_id;
    double runner_up_distance;
};

struct xchg_status {
    int64_t mode, id_state, case_id, deadline_misses;
    double step_time_us, id_error;
    struct xchg_pick pick;
};

/* ASE_CTRL_STATUS as the ground station keeps it (ase_wire/ground_station.py take) */
struct xchg_gcs_status {
    int64_t sample, crc_errors, counter_errors, rx_errors, sensor_timeouts;
    double step_time_max_us, id_error;
    struct xchg_pick pick;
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

/* What a call did (the out block; a block of samples keeps one per sample) */
struct xchg_out {
    int64_t phase;             /* XCHG_* reached */
    int64_t got;               /* 1: the command echoing k is in (cmd_*) */
    int64_t seq_out;           /* the sequence number after the send */
    int64_t sent_ns;           /* CLOCK_MONOTONIC just before the send */
    int64_t sent_bytes;        /* the sensor datagram's length, 0 if the send failed */
    int64_t send_errno;        /* 0, or why sendto failed */
    int64_t status_missed;     /* XCHG_GCS_WAIT: 1 if the status of k did not come */
    int64_t deadline_ns;       /* the deadline of the part where the call stopped */
    int64_t pushback_ep;       /* -1, or the endpoint whose datagrams are handed back */
    int64_t pushback_n;        /* how many (in pushback, each XCHG_DGRAM bytes apart) */
    int64_t done_ns;           /* CLOCK_MONOTONIC when the call returned */
    struct xchg_counts loop_counts, gcs_counts;
    int64_t cmd_echo, cmd_rx_ns;
    int64_t n_groups;          /* loop status groups (each's last status in groups[]) */
    int64_t gcs_statuses, gcs_heartbeats;
    int64_t waits;             /* times the call blocked (ppoll) before what it waited for */
    int64_t enter_ns;          /* CLOCK_MONOTONIC when the call began (encode: to sent_ns) */
    double y_wire[4];          /* y as sent: rounded to float32 (MavPlantLink.wire_values) */
    double cmd_u[4];           /* the command's surfaces (deg), float32 as double */
    struct xchg_status groups[XCHG_MAX_GROUPS];
    struct xchg_gcs_status gcs_last;
};

/* Laid out in blocks of 8-byte fields, so that the binding reads and writes each block with
 * one struct call (plant_exchange.py) */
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
    struct xchg_out o;
    int64_t pushback_len[XCHG_BATCH];
    uint8_t pushback[XCHG_BATCH][XCHG_DGRAM];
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

/* the loop's read: which group a status belongs to (the wait's polls 0, 1, ...; the drain) */
enum { GROUP_DRAIN = -1 };

/* outcome of reading one endpoint */
enum { RD_EMPTY = 0, RD_STOP = 1 };

struct read_state {
    int32_t group;             /* the loop: the group statuses go to */
    int32_t last_group;        /* the group of groups[n_groups - 1] */
    int commands;              /* the loop: commands read in this read */
    int64_t gcs_last;          /* the ground station: the last status's sample */
};

static void take_pick(struct xchg_pick *p, const mavlink_ase_ctrl_status_t *st)
{
    p->pick_source = st->pick_source;
    p->pick_distance = (double)st->pick_distance;
    p->nearest_case_id = st->nearest_case_id;
    p->nearest_distance = (double)st->nearest_distance;
    p->runner_up_case_id = st->runner_up_case_id;
    p->runner_up_distance = (double)st->runner_up_distance;
}

static void take_status(struct plant_exchange *x, struct read_state *rs,
                        const mavlink_message_t *msg, int ep_index)
{
    mavlink_ase_ctrl_status_t st;
    mavlink_msg_ase_ctrl_status_decode(msg, &st);
    if (ep_index == XCHG_EP_GCS) {
        struct xchg_gcs_status *g = &x->o.gcs_last;
        x->o.gcs_statuses += 1;
        g->sample = st.sample;
        g->crc_errors = st.crc_errors;
        g->counter_errors = st.counter_errors;
        g->rx_errors = st.rx_errors;
        g->sensor_timeouts = st.sensor_timeouts;
        g->step_time_max_us = (double)st.step_time_max_us;
        g->id_error = (double)st.id_error;
        take_pick(&g->pick, &st);
        rs->gcs_last = (int64_t)st.sample;
        return;
    }
    if (x->o.n_groups == 0 || rs->last_group != rs->group) {
        x->o.n_groups += 1;                  /* the caller made room */
        rs->last_group = rs->group;
    }
    struct xchg_status *s = &x->o.groups[x->o.n_groups - 1];
    s->mode = st.mode;
    s->id_state = st.id_state;
    s->case_id = st.case_id;
    s->deadline_misses = st.deadline_misses;
    s->step_time_us = (double)st.step_time_us;
    s->id_error = (double)st.id_error;
    take_pick(&s->pick, &st);
}

static void take_command(struct plant_exchange *x, struct read_state *rs,
                         const mavlink_message_t *msg, int in_wait)
{
    rs->commands += 1;
    if (!in_wait)
        return;                  /* the run loop ignores commands of the drain after it */
    mavlink_ase_hil_command_t c;
    mavlink_msg_ase_hil_command_decode(msg, &c);
    if ((int64_t)c.sample_echo != (x->k & x->echo_modulus_m1))
        return;                  /* stale: waited past */
    x->o.got = 1;
    x->o.cmd_echo = c.sample_echo;
    x->o.cmd_rx_ns = now_ns();
    x->o.cmd_u[0] = (double)c.ail;
    x->o.cmd_u[1] = (double)c.tef;
    x->o.cmd_u[2] = (double)c.ilef;
    x->o.cmd_u[3] = (double)c.olef;
}

/* Take one datagram from the peer: 1, or 0 if it is not one the call takes (then the
 * caller hands it back). */
static int take_datagram(struct plant_exchange *x, int ep_index, struct read_state *rs,
                         const uint8_t *buf, size_t len)
{
    struct xchg_counts *cnt = ep_index == XCHG_EP_LOOP ? &x->o.loop_counts : &x->o.gcs_counts;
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
    /* a status that would open a group with none left: Python takes it and the rest */
    if (!ok || (ep_index == XCHG_EP_LOOP && msgid == MAVLINK_MSG_ID_ASE_CTRL_STATUS
                && x->o.n_groups == XCHG_MAX_GROUPS && rs->last_group != rs->group))
        return 0;
    mavlink_message_t msg;
    memset(&msg, 0, sizeof msg);       /* the decoders read len and the payload only */
    msg.len = buf[1];
    memcpy(_MAV_PAYLOAD_NON_CONST(&msg), buf + 10, buf[1]);
    if (msgid == MAVLINK_MSG_ID_ASE_CTRL_STATUS)
        take_status(x, rs, &msg, ep_index);
    else if (msgid == MAVLINK_MSG_ID_ASE_HIL_COMMAND)
        take_command(x, rs, &msg, rs->group != GROUP_DRAIN);
    else
        x->o.gcs_heartbeats += 1;
    cnt->packets += 1;
    cnt->bytes += (int64_t)len;
    return 1;
}

static int from_peer(const struct xchg_endpoint *ep, const struct sockaddr_in *from,
                     socklen_t flen)
{
    return flen >= (socklen_t)sizeof *from && from->sin_family == AF_INET
        && from->sin_addr.s_addr == ep->peer_addr && (uint32_t)from->sin_port == ep->peer_port;
}

/* Read `ep` until its socket is empty, taking each message (recvmmsg: up to XCHG_BATCH
 * datagrams a system call; one that returns fewer found the socket empty, as a read that
 * would block does); RD_STOP if datagrams are handed back: the first one the call does not
 * take and the peer's datagrams read after it, in order (anyone else's are counted and
 * dropped, as the Python path would). */
static int read_empty(struct plant_exchange *x, int ep_index, struct read_state *rs)
{
    const struct xchg_endpoint *ep = ep_index == XCHG_EP_LOOP ? &x->loop : &x->gcs;
    struct xchg_counts *cnt = ep_index == XCHG_EP_LOOP ? &x->o.loop_counts : &x->o.gcs_counts;
    static_assert(XCHG_BATCH * XCHG_DGRAM <= 32768, "the batch's buffers live on the stack");
    uint8_t bufs[XCHG_BATCH][XCHG_DGRAM];
    struct sockaddr_in from[XCHG_BATCH];
    struct iovec iov[XCHG_BATCH];
    struct mmsghdr hdr[XCHG_BATCH];
    for (;;) {
        memset(hdr, 0, sizeof hdr);
        for (int i = 0; i < XCHG_BATCH; ++i) {
            iov[i].iov_base = bufs[i];
            iov[i].iov_len = XCHG_DGRAM;
            hdr[i].msg_hdr.msg_iov = &iov[i];
            hdr[i].msg_hdr.msg_iovlen = 1;
            hdr[i].msg_hdr.msg_name = &from[i];
            hdr[i].msg_hdr.msg_namelen = sizeof from[i];
        }
        const int n = recvmmsg((int)ep->fd, hdr, XCHG_BATCH, MSG_DONTWAIT, NULL);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return RD_EMPTY;     /* EAGAIN (or an error Python's next read will meet) */
        }
        int stopped = 0;
        for (int i = 0; i < n; ++i) {
            if (!from_peer(ep, &from[i], hdr[i].msg_hdr.msg_namelen)) {
                cnt->foreign += 1;
                continue;
            }
            const size_t len = hdr[i].msg_len;
            if (!stopped && take_datagram(x, ep_index, rs, bufs[i], len))
                continue;
            if (!stopped) {
                stopped = 1;
                x->o.pushback_ep = ep_index;
            }
            memcpy(x->pushback[x->o.pushback_n], bufs[i], len);
            x->pushback_len[x->o.pushback_n] = (int64_t)len;
            x->o.pushback_n += 1;
        }
        if (stopped)
            return RD_STOP;
        if (n < XCHG_BATCH)
            return RD_EMPTY;
    }
}

/* Wait until `ep`'s socket is readable or `deadline_ns`; 1 if readable. */
static int wait_readable(struct plant_exchange *x, const struct xchg_endpoint *ep,
                         int64_t deadline_ns)
{
    x->o.waits += 1;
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

static void send_sensors(struct plant_exchange *x)
{
    mavlink_status_t st;
    memset(&st, 0, sizeof st);
    st.current_tx_seq = (uint8_t)x->seq;
    mavlink_message_t msg;
    float f[4];
    for (int i = 0; i < 4; ++i) {        /* IEEE round to nearest, as np.float32(y) */
        f[i] = (float)x->y[i];
        x->o.y_wire[i] = (double)f[i];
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
    x->o.sent_ns = now_ns();
    ssize_t r;
    do {
        r = sendto((int)x->loop.fd, buf, n, 0, (const struct sockaddr *)&to, sizeof to);
    } while (r < 0 && errno == EINTR);
    x->o.send_errno = r < 0 ? errno : 0;
    x->o.sent_bytes = r < 0 ? 0 : (int64_t)n;
    x->o.seq_out = r < 0 ? x->seq : (int64_t)((x->seq + 1) & 0xFF);
}

static void exchange(struct plant_exchange *x)
{
    x->o.enter_ns = now_ns();
    x->o.phase = 0;
    x->o.got = 0;
    x->o.status_missed = 0;
    x->o.pushback_ep = -1;
    x->o.pushback_n = 0;
    x->o.deadline_ns = 0;
    x->o.n_groups = 0;
    x->o.gcs_statuses = 0;
    x->o.gcs_heartbeats = 0;
    x->o.waits = 0;
    memset(&x->o.loop_counts, 0, sizeof x->o.loop_counts);
    memset(&x->o.gcs_counts, 0, sizeof x->o.gcs_counts);
    struct read_state rs = {.group = 0, .last_group = GROUP_DRAIN - 1, .commands = 0,
                            .gcs_last = x->gcs_last_sample};
    send_sensors(x);
    if (x->o.send_errno != 0)
        return;                  /* Python's send raises it, as before */
    x->o.phase = XCHG_SENT;
    const int64_t deadline = x->timeout_s > 0.0
        ? now_ns() + (int64_t)(x->timeout_s * 1e9) : (int64_t)(x->deadline_s * 1e9);
    x->o.deadline_ns = deadline;
    /* 2. the command: wake, read everything there, until the command of k is among it; a
     * read that brought a command ends one poll of the Python path (one group) */
    while (!x->o.got) {
        if (!wait_readable(x, &x->loop, deadline))
            break;
        rs.commands = 0;
        if (read_empty(x, XCHG_EP_LOOP, &rs) == RD_STOP)
            return;
        if (rs.commands)
            rs.group += 1;
    }
    x->o.phase = XCHG_COMMAND;
    if (!x->o.got)
        return;                  /* no command by the deadline: the run loop decides */
    rs.group = GROUP_DRAIN;
    if (read_empty(x, XCHG_EP_LOOP, &rs) == RD_STOP)
        return;
    x->o.phase = XCHG_DRAINED;
    /* 3. the ground station */
    if (x->gcs_mode == XCHG_GCS_DRAIN) {
        if (read_empty(x, XCHG_EP_GCS, &rs) == RD_STOP)
            return;
    } else if (x->gcs_mode == XCHG_GCS_WAIT) {
        const int64_t want = x->k & x->echo_modulus_m1;
        const int64_t until = now_ns() + (int64_t)(x->status_wait_s * 1e9);
        x->o.deadline_ns = until;
        if (read_empty(x, XCHG_EP_GCS, &rs) == RD_STOP)
            return;
        while (rs.gcs_last != want) {
            if (!wait_readable(x, &x->gcs, until)) {
                x->o.status_missed = 1;
                break;
            }
            if (read_empty(x, XCHG_EP_GCS, &rs) == RD_STOP)
                return;
        }
    }
    x->o.phase = XCHG_DONE;
}

/* The exchange of sample x->k (see the top of the file); x->o.phase says how far it went. */
void plant_exchange_sample(struct plant_exchange *x);
void plant_exchange_sample(struct plant_exchange *x)
{
    exchange(x);
    x->o.done_ns = now_ns();
}

/* ---- a block of quiet lockstep samples (plant_server/server.py PlantServer._run_block) ----
 *
 * A lockstep sample where nothing acts (no event, fault, gust, FCS; the controller up; its
 * command and status as expected) is sense, exchange, step. Between the controller's turns,
 * a sample's Python (the calls into C, absorbing, the telemetry) cost about twice what it
 * costs run together (the caches and predictors the controller's turn took), so a block of
 * such samples runs here at once: per sample the plant kernel's sensors (plant_kernel_sense,
 * through the pointers the binding passes), the exchange, the surfaces' state before the
 * step, and the step with the command (plant_kernel_sample); what each recorded is kept in
 * the block's records, for the run loop to absorb and publish afterwards in order, with the
 * code it uses for a sample flown one at a time.
 *
 * The block stops at the first sample that is not quiet after its exchange (the exchange
 * stopped early, no command, a status whose mode differs from the last one recorded: a mode
 * event), before its step: that sample's record is the exchange so far, and the run loop
 * goes on with it as after a single call. Complexity: n times a sample's. */

enum { XCHG_BLOCK_MAX = 16 };

typedef void (*kernel_sense_fn)(const void *kernel, const double *z, double gust_held,
                                const double *noise, int64_t n_fus, double *out);
typedef void (*kernel_sample_fn)(const void *kernel, double *z, const double *u_deg,
                                 double deg, double gust_held, int64_t n_sub, int limits);

struct xchg_block_rec {
    struct xchg_out o;         /* the sample's exchange */
    double surf[8];            /* the surfaces' positions (deg), then rates (deg/s), before
                                  the step: z[n_state ..] / deg, as numpy's division */
};

struct plant_block {
    /* set once per case (the kernel is the case's) */
    kernel_sense_fn sense;
    kernel_sample_fn sample;
    const void *kernel;
    double *z;                 /* the kernel's state buffer: the block flies it */
    int64_t n_sub, n_fus, draws, m, n_state;
    int64_t perm[4];           /* SENSORS index of the sensors' value i */
    double deg;
    /* in, per call */
    int64_t k0, n;             /* the samples k0 .. k0 + n - 1 (n <= XCHG_BLOCK_MAX) */
    const double *noise;       /* n * draws normal draws, in the order the samples take them */
    double gust_held;          /* the gust held over the step before k0 (0 after any step) */
    int64_t last_mode;         /* the controller mode last recorded */
    int64_t valid;             /* ASE_HIL_SENSOR.valid (all sensors) */
    int64_t waits_missed;      /* GroundStation.status_waits_missed: at 3 it only drains */
    int64_t plus_zero;         /* 1: the surfaces' input is the command + 0.0 (the run loop
                                  adds a case's baseline FCS, zeros where it has none) */
    double timeout_s, status_wait_s;
    /* out */
    int64_t n_done;            /* samples sensed, exchanged and stepped */
    int64_t stopped;           /* 1: sample k0 + n_done was sensed and exchanged, not stepped */
    int64_t draws_used;
    int64_t sense_ns, step_ns;  /* the kernel's time in the samples' sensors and steps */
    struct xchg_block_rec rec[XCHG_BLOCK_MAX];
};

size_t plant_block_size(void);
size_t plant_block_size(void) { return sizeof(struct plant_block); }

void plant_exchange_block(struct plant_exchange *x, struct plant_block *b);
void plant_exchange_block(struct plant_exchange *x, struct plant_block *b)
{
    const int64_t n = b->n < XCHG_BLOCK_MAX ? b->n : XCHG_BLOCK_MAX;
    double gust = b->gust_held;
    b->n_done = 0;
    b->stopped = 0;
    b->draws_used = 0;
    b->sense_ns = 0;
    b->step_ns = 0;
    x->valid = b->valid;
    x->timeout_s = b->timeout_s;
    x->status_wait_s = b->status_wait_s;
    for (int64_t j = 0; j < n; ++j) {
        double out[8];
        const int64_t t0 = now_ns();
        b->sense(b->kernel, b->z, gust, b->noise + j * b->draws, b->n_fus, out);
        b->sense_ns += now_ns() - t0;
        b->draws_used += b->draws;
        for (int i = 0; i < 4; ++i)
            x->y[b->perm[i]] = out[i];
        x->k = b->k0 + j;
        x->gcs_mode = b->waits_missed < 3 ? XCHG_GCS_WAIT : XCHG_GCS_DRAIN;
        exchange(x);
        x->o.done_ns = now_ns();
        struct xchg_block_rec *r = &b->rec[j];
        r->o = x->o;
        if (x->o.send_errno == 0)
            x->seq = x->o.seq_out;
        if (x->o.gcs_statuses > 0)
            x->gcs_last_sample = x->o.gcs_last.sample;
        b->waits_missed += x->o.status_missed;
        int quiet = x->o.phase == XCHG_DONE && x->o.got;
        for (int64_t g = 0; g < x->o.n_groups; ++g)
            quiet = quiet && x->o.groups[g].mode == b->last_mode;
        if (!quiet) {
            b->stopped = 1;
            return;
        }
        for (int64_t i = 0; i < 2 * b->m; ++i)
            r->surf[i] = b->z[b->n_state + i] / b->deg;
        double u_in[4];
        for (int i = 0; i < 4; ++i)      /* + 0.0 is not nothing: -0.0 + 0.0 is +0.0 */
            u_in[i] = b->plus_zero ? x->o.cmd_u[i] + 0.0 : x->o.cmd_u[i];
        const int64_t t1 = now_ns();
        b->sample(b->kernel, b->z, u_in, b->deg, 0.0, b->n_sub, 1);
        b->step_ns += now_ns() - t1;
        gust = 0.0;
        b->n_done = j + 1;
    }
}
