/* mav_udp.c - see mav_udp.h. Linux only. */
#include "mav_udp.h"

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define MAV_RX_BUF 2048u       /* several MAVLink 2 packets (<= 280 B each) per datagram */
#define MAV_MAX_DGRAMS_PER_DRAIN 64u /* bound the time one drain can take */

int mav_parse_endpoint(const char *text, mav_endpoint *ep, char *err, size_t errlen)
{
    char host[64];
    const char *colon = (text != NULL) ? strrchr(text, ':') : NULL;
    struct in_addr a;

    if (colon == NULL || colon == text || (size_t)(colon - text) >= sizeof host) {
        (void)snprintf(err, errlen, "'%s' is not HOST:PORT", text ? text : "");
        return -1;
    }
    memcpy(host, text, (size_t)(colon - text));
    host[colon - text] = '\0';
    if (inet_pton(AF_INET, host, &a) != 1) {
        (void)snprintf(err, errlen, "'%s': '%s' is not an IPv4 address", text, host);
        return -1;
    }
    char *end = NULL;
    errno = 0;
    const unsigned long port = strtoul(colon + 1, &end, 10);
    if (colon[1] == '\0' || *end != '\0' || errno != 0 || port > 65535UL) {
        (void)snprintf(err, errlen, "'%s': bad port '%s'", text, colon + 1);
        return -1;
    }
    ep->addr = ntohl(a.s_addr);
    ep->port = (uint16_t)port;
    if ((ep->addr >> 24) != 127u) {
        (void)snprintf(err, errlen, "'%s': only loopback (127.0.0.0/8) addresses are allowed",
                       text);
        return -1;
    }
    return 0;
}

static int hex_digit(int c)
{
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    return -1;
}

int mav_key_load(const char *path, uint8_t key[MAV_KEY_LEN], char *err, size_t errlen)
{
    char text[MAV_KEY_HEX_LEN + 64u];
    struct stat st;
    const int fd = open(path, O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) {
        (void)snprintf(err, errlen, "--mav-key %s: %s", path, strerror(errno));
        return -1;
    }
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        (void)snprintf(err, errlen, "--mav-key %s: not a regular file", path);
        (void)close(fd);
        return -1;
    }
    if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0u) {
        (void)snprintf(err, errlen,
                       "--mav-key %s: mode %03o lets others read or change the key "
                       "(chmod 600 it)", path, (unsigned)(st.st_mode & 0777u));
        (void)close(fd);
        return -1;
    }
    const ssize_t n = read(fd, text, sizeof text);
    (void)close(fd);
    size_t len = (n > 0) ? (size_t)n : 0u;
    while (len > 0u && (text[len - 1u] == '\n' || text[len - 1u] == '\r' ||
                        text[len - 1u] == ' ' || text[len - 1u] == '\t')) {
        len--;
    }
    if (n < 0 || len != MAV_KEY_HEX_LEN) {
        (void)snprintf(err, errlen, "--mav-key %s: not 64 hex digits (a 32-byte key)", path);
        return -1;
    }
    for (size_t i = 0; i < MAV_KEY_LEN; ++i) {
        const int hi = hex_digit((unsigned char)text[2u * i]);
        const int lo = hex_digit((unsigned char)text[2u * i + 1u]);
        if (hi < 0 || lo < 0) {
            (void)snprintf(err, errlen, "--mav-key %s: not 64 hex digits (a 32-byte key)",
                           path);
            memset(key, 0, MAV_KEY_LEN);
            return -1;
        }
        key[i] = (uint8_t)((unsigned)hi * 16u + (unsigned)lo);
    }
    memset(text, 0, sizeof text);
    return 0;
}

uint64_t mav_sign_time_now(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_REALTIME, &ts) != 0 || ts.tv_sec < MAV_SIGN_EPOCH_UNIX_S) {
        return 0u;
    }
    return (uint64_t)(ts.tv_sec - MAV_SIGN_EPOCH_UNIX_S) * 100000u +
           (uint64_t)ts.tv_nsec / 10000u;
}

/* The messages taken unsigned when signing is on: heartbeats (they only count as alive) and
   the loop's sensor samples (restricted to the plant peer's address and port instead). */
static bool accept_unsigned(const mavlink_status_t *status, uint32_t msgid)
{
    (void)status;
    return msgid == MAVLINK_MSG_ID_HEARTBEAT || msgid == MAVLINK_MSG_ID_ASE_HIL_SENSOR;
}

static struct sockaddr_in to_sockaddr(const mav_endpoint *ep)
{
    struct sockaddr_in sa;
    memset(&sa, 0, sizeof sa);
    sa.sin_family = AF_INET;
    sa.sin_addr.s_addr = htonl(ep->addr);
    sa.sin_port = htons(ep->port);
    return sa;
}

int mav_udp_open(mav_udp *m, const mav_udp_config *cfg, char *err, size_t errlen)
{
    memset(m, 0, sizeof *m);
    m->cfg = *cfg;
    m->fd = socket(AF_INET, SOCK_DGRAM, 0);
    if (m->fd < 0) {
        (void)snprintf(err, errlen, "MAVLink socket: %s", strerror(errno));
        return -1;
    }
    const int flags = fcntl(m->fd, F_GETFL, 0);
    struct sockaddr_in sa = to_sockaddr(&cfg->bind);
    if (flags < 0 || fcntl(m->fd, F_SETFL, flags | O_NONBLOCK) != 0 ||
        bind(m->fd, (const struct sockaddr *)&sa, sizeof sa) != 0) {
        (void)snprintf(err, errlen, "MAVLink bind %u.%u.%u.%u:%u: %s", cfg->bind.addr >> 24,
                       (cfg->bind.addr >> 16) & 0xFFu, (cfg->bind.addr >> 8) & 0xFFu,
                       cfg->bind.addr & 0xFFu, cfg->bind.port, strerror(errno));
        (void)close(m->fd);
        m->fd = -1;
        return -1;
    }
    socklen_t len = sizeof sa;
    if (getsockname(m->fd, (struct sockaddr *)&sa, &len) == 0) {
        m->bound_port = ntohs(sa.sin_port);
    }
    mavlink_reset_channel_status(cfg->chan);
    mavlink_status_t *chan = mavlink_get_channel_status(cfg->chan);
    if (cfg->sign) {
        memcpy(m->signing.secret_key, cfg->key, MAV_KEY_LEN);
        m->signing.link_id = cfg->chan;
        m->signing.flags = 0u; /* what we send is not signed */
        m->signing.timestamp = mav_sign_time_now();
        m->signing.accept_unsigned_callback = accept_unsigned;
        chan->signing = &m->signing;
        chan->signing_streams = &m->streams;
    } else {
        chan->signing = NULL;
        chan->signing_streams = NULL;
    }
    return 0;
}

void mav_udp_close(mav_udp *m)
{
    if (m->fd >= 0) {
        (void)close(m->fd);
    }
    m->fd = -1;
    mavlink_status_t *chan = mavlink_get_channel_status(m->cfg.chan);
    if (chan->signing == &m->signing) {
        chan->signing = NULL;
        chan->signing_streams = NULL;
    }
    memset(m->signing.secret_key, 0, sizeof m->signing.secret_key);
}

static unsigned send_msg(mav_udp *m, const struct sockaddr_in *to, const mavlink_message_t *msg)
{
    uint8_t buf[MAVLINK_MAX_PACKET_LEN];
    const uint16_t len = mavlink_msg_to_send_buffer(buf, msg);
    const ssize_t n = sendto(m->fd, buf, len, 0, (const struct sockaddr *)to, sizeof *to);
    if (n != (ssize_t)len) {
        m->n.tx_errors++;
        return 1u;
    }
    m->n.tx_messages++;
    return 0u;
}

static unsigned send_dest(mav_udp *m, unsigned dest, const mavlink_message_t *msg)
{
    unsigned failed = 0;
    if ((dest & MAV_TO_GCS) != 0u) {
        const struct sockaddr_in to = to_sockaddr(&m->cfg.gcs);
        failed += send_msg(m, &to, msg);
    }
    if ((dest & MAV_TO_PLANT) != 0u && m->cfg.has_plant) {
        const struct sockaddr_in to = to_sockaddr(&m->cfg.plant);
        failed += send_msg(m, &to, msg);
    }
    return failed;
}

static void ack(mav_udp *m, const struct sockaddr_in *to, const mavlink_message_t *req,
                uint16_t command, uint8_t result)
{
    mavlink_message_t msg;
    (void)mavlink_msg_command_ack_pack_chan(m->cfg.sysid, m->cfg.compid, m->cfg.chan, &msg,
                                            command, result, 0, 0, req->sysid, req->compid);
    (void)send_msg(m, to, &msg);
    m->n.commands++;
}

static bool for_us(const mav_udp *m, uint8_t sys, uint8_t comp)
{
    return (sys == 0u || sys == m->cfg.sysid) && (comp == 0u || comp == m->cfg.compid);
}

static uint8_t engage_result(const mav_udp_handlers *h, float param1)
{
    if (h->on_engage == NULL) {
        return MAV_RESULT_UNSUPPORTED;
    }
    bool engage = false;
    return link_engage_param(param1, &engage) ? h->on_engage(h->user, engage)
                                              : MAV_RESULT_DENIED;
}

static void on_command_long(mav_udp *m, const mav_udp_handlers *h, const mavlink_message_t *msg,
                            const struct sockaddr_in *from)
{
    mavlink_command_long_t c;
    mavlink_msg_command_long_decode(msg, &c);
    if (!for_us(m, c.target_system, c.target_component)) {
        m->n.not_for_us++;
        return;
    }
    const uint8_t result =
        (c.command == MAV_CMD_ASE_ENGAGE) ? engage_result(h, c.param1) : MAV_RESULT_UNSUPPORTED;
    ack(m, from, msg, c.command, result);
}

static void on_command_int(mav_udp *m, const mavlink_message_t *msg,
                           const struct sockaddr_in *from)
{
    mavlink_command_int_t c;
    mavlink_msg_command_int_decode(msg, &c);
    if (!for_us(m, c.target_system, c.target_component)) {
        m->n.not_for_us++;
        return;
    }
    /* answered, so a GCS that tries COMMAND_INT first learns to fall back */
    const uint8_t result =
        (c.command == MAV_CMD_ASE_ENGAGE) ? MAV_RESULT_COMMAND_LONG_ONLY : MAV_RESULT_UNSUPPORTED;
    ack(m, from, msg, c.command, result);
}

/* ---- parameter protocol (see mav_udp.h) ---------------------------------------------- */

static bool same_peer(const struct sockaddr_in *a, const mav_endpoint *b)
{
    return ntohl(a->sin_addr.s_addr) == b->addr && ntohs(a->sin_port) == b->port;
}

static bool param_get(const mav_udp_handlers *h, uint16_t index, mav_param *p)
{
    memset(p, 0, sizeof *p);
    return index < h->param_count(h->user) && h->param_get(h->user, index, p);
}

/* PARAM_VALUE of entry index to the requester and, if that is someone else, the ground
   station too (the protocol broadcasts it so every GCS keeps an up-to-date cache). */
static void param_value(mav_udp *m, const mav_udp_handlers *h, const struct sockaddr_in *to,
                        uint16_t index)
{
    mav_param p;
    mavlink_message_t msg;
    if (!param_get(h, index, &p)) {
        return;
    }
    (void)mavlink_msg_param_value_pack_chan(m->cfg.sysid, m->cfg.compid, m->cfg.chan, &msg,
                                            p.id, p.value, p.type, h->param_count(h->user),
                                            index);
    (void)send_msg(m, to, &msg);
    m->n.param_values++;
    if (!same_peer(to, &m->cfg.gcs)) {
        const struct sockaddr_in gcs = to_sockaddr(&m->cfg.gcs);
        (void)send_msg(m, &gcs, &msg);
    }
}

static void param_error(mav_udp *m, const struct sockaddr_in *to, const mavlink_message_t *req,
                        const char id[MAV_PARAM_ID_LEN], int16_t index, uint8_t error)
{
    mavlink_message_t msg;
    (void)mavlink_msg_param_error_pack_chan(m->cfg.sysid, m->cfg.compid, m->cfg.chan, &msg,
                                            req->sysid, req->compid, id, index, error);
    (void)send_msg(m, to, &msg);
    m->n.param_errors++;
}

/* ASCII only, no locale: 'a'..'z' to 'A'..'Z', every other byte as it is */
static int upper_ascii(char c)
{
    const int x = (unsigned char)c;
    return (x >= 'a' && x <= 'z') ? x - ('a' - 'A') : x;
}

/* The entry named by a param_id (16 bytes, NUL-terminated only when shorter); -1 if none.
   Case is ignored (the table is upper case, as the MAVLink ecosystem's; a ground station
   that sends osc_g means OSC_G: docs/linux_port.md). */
static int param_find(const mav_udp_handlers *h, const char id[MAV_PARAM_ID_LEN])
{
    const uint16_t n = h->param_count(h->user);
    for (uint16_t i = 0; i < n; ++i) {
        mav_param p;
        if (!param_get(h, i, &p)) {
            continue;
        }
        bool same = true; /* both zero-padded: equal bytes (but case) is equal names */
        for (unsigned k = 0; same && k < MAV_PARAM_ID_LEN; ++k) {
            same = upper_ascii(p.id[k]) == upper_ascii(id[k]);
        }
        if (same) {
            return (int)i;
        }
    }
    return -1;
}

/* A received param_id, zero-padded after its first NUL (senders may leave garbage there). */
static void clean_id(char out[MAV_PARAM_ID_LEN], const char in[MAV_PARAM_ID_LEN])
{
    bool ended = false;
    for (unsigned i = 0; i < MAV_PARAM_ID_LEN; ++i) {
        ended = ended || in[i] == '\0';
        if (ended) {
            out[i] = '\0';
        } else {
            out[i] = in[i];
        }
    }
}

static void on_param(mav_udp *m, const mav_udp_handlers *h, const mavlink_message_t *msg,
                     const struct sockaddr_in *from)
{
    char id[MAV_PARAM_ID_LEN];
    switch (msg->msgid) {
    case MAVLINK_MSG_ID_PARAM_REQUEST_LIST: {
        mavlink_param_request_list_t r;
        mavlink_msg_param_request_list_decode(msg, &r);
        if (!for_us(m, r.target_system, r.target_component)) {
            m->n.not_for_us++;
            return;
        }
        m->n.param_requests++;
        const uint16_t n = h->param_count(h->user);
        for (uint16_t i = 0; i < n; ++i) {
            param_value(m, h, from, i);
        }
        return;
    }
    case MAVLINK_MSG_ID_PARAM_REQUEST_READ: {
        mavlink_param_request_read_t r;
        mavlink_msg_param_request_read_decode(msg, &r);
        if (!for_us(m, r.target_system, r.target_component)) {
            m->n.not_for_us++;
            return;
        }
        m->n.param_requests++;
        clean_id(id, r.param_id);
        const int i = (r.param_index == -1) ? param_find(h, id) : (int)r.param_index;
        if (i < 0 || i >= (int)h->param_count(h->user)) {
            param_error(m, from, msg, id, r.param_index, MAV_PARAM_ERROR_DOES_NOT_EXIST);
            return;
        }
        param_value(m, h, from, (uint16_t)i);
        return;
    }
    case MAVLINK_MSG_ID_PARAM_SET:
    default: {
        mavlink_param_set_t r;
        mavlink_msg_param_set_decode(msg, &r);
        if (!for_us(m, r.target_system, r.target_component)) {
            m->n.not_for_us++;
            return;
        }
        m->n.param_requests++;
        clean_id(id, r.param_id);
        const int i = param_find(h, id);
        if (i < 0) {
            param_error(m, from, msg, id, -1, MAV_PARAM_ERROR_DOES_NOT_EXIST);
            return;
        }
        const uint8_t err = h->param_set(h->user, (uint16_t)i, r.param_value, r.param_type);
        param_value(m, h, from, (uint16_t)i); /* the value now held, set or not */
        if (err != (uint8_t)MAV_PARAM_ERROR_NO_ERROR) {
            param_error(m, from, msg, id, (int16_t)i, err);
        }
        return;
    }
    }
}

static void on_sensor(const mav_udp_handlers *h, const mavlink_message_t *msg)
{
    mavlink_ase_hil_sensor_t s;
    link_sample raw;

    mavlink_msg_ase_hil_sensor_decode(msg, &s);
    memset(&raw, 0, sizeof raw);
    raw.counter = s.sample;
    raw.time_usec = s.time_usec;
    raw.y[LINK_Y_TIP_LE] = (double)s.tip_accel_le;
    raw.y[LINK_Y_TIP_TE] = (double)s.tip_accel_te;
    raw.y[LINK_Y_FUS_ROLL] = (double)s.fus_roll;
    raw.y[LINK_Y_FUS_YAW] = (double)s.fus_yaw;
    raw.valid = (uint8_t)(s.valid & 0x0Fu);
    h->on_sensor(h->user, &raw);
}

static void dispatch(mav_udp *m, const mav_udp_handlers *h, const mavlink_message_t *msg,
                     const struct sockaddr_in *from)
{
    m->n.messages++;
    switch (msg->msgid) {
    case MAVLINK_MSG_ID_ASE_HIL_SENSOR:
        if (h->on_sensor == NULL) { /* CAN lane: sensors come on the bus, not here */
            m->n.unhandled++;
        } else if (!m->cfg.has_plant || !same_peer(from, &m->cfg.plant)) {
            m->n.foreign_sensor++; /* only the plant's own socket feeds the loop */
        } else {
            on_sensor(h, msg);
        }
        break;
    case MAVLINK_MSG_ID_COMMAND_LONG:
        on_command_long(m, h, msg, from);
        break;
    case MAVLINK_MSG_ID_COMMAND_INT:
        on_command_int(m, msg, from);
        break;
    case MAVLINK_MSG_ID_PARAM_REQUEST_LIST:
    case MAVLINK_MSG_ID_PARAM_REQUEST_READ:
    case MAVLINK_MSG_ID_PARAM_SET:
        if (h->param_count == NULL || h->param_get == NULL || h->param_set == NULL) {
            m->n.unhandled++;
        } else {
            on_param(m, h, msg, from);
        }
        break;
    case MAVLINK_MSG_ID_HEARTBEAT:
        m->n.heartbeats++;
        break;
    default:
        m->n.unhandled++;
        break;
    }
}

/* A message the signing check refused (MAVLINK_FRAMING_BAD_SIGNATURE): counted by why. */
static void refused(mav_udp *m, const mavlink_message_t *msg, const struct sockaddr_in *from)
{
    mav_refusal r;
    memset(&r, 0, sizeof r);
    if ((msg->incompat_flags & MAVLINK_IFLAG_SIGNED) == 0u) {
        m->n.unsigned_refused++;
        r.why = "unsigned";
    } else if (m->signing.last_status == MAVLINK_SIGNING_STATUS_OLD_TIMESTAMP ||
               m->signing.last_status == MAVLINK_SIGNING_STATUS_REPLAY) {
        m->n.replayed++;
        r.why = "replayed";
    } else if (m->signing.last_status == MAVLINK_SIGNING_STATUS_TOO_MANY_STREAMS) {
        m->n.streams_full++;
        r.why = "streams_full";
    } else {
        m->n.bad_signature++;
        r.why = "bad_signature";
    }
    if (m->on_refused != NULL) {
        r.msgid = msg->msgid;
        r.sysid = msg->sysid;
        r.compid = msg->compid;
        r.from_addr = ntohl(from->sin_addr.s_addr);
        r.from_port = ntohs(from->sin_port);
        m->on_refused(m->refused_user, &r);
    }
}

/* Parse one datagram byte by byte (mavlink_parse_char's steps, with the framing result kept
   so a refused signature is told from a bad CRC). UDP keeps messages whole, so a parser left
   mid-message at the end of a datagram means a truncated message: count it and start clean. */
static unsigned parse_datagram(mav_udp *m, const mav_udp_handlers *h, const uint8_t *buf,
                               size_t len, const struct sockaddr_in *from)
{
    mavlink_message_t msg;
    mavlink_status_t st;
    mavlink_status_t *chan = mavlink_get_channel_status(m->cfg.chan);
    mavlink_message_t *rx = mavlink_get_channel_buffer(m->cfg.chan);
    unsigned handled = 0;

    for (size_t i = 0; i < len; ++i) {
        const uint8_t got = mavlink_frame_char(m->cfg.chan, buf[i], &msg, &st);
        /* the parser moves its error count into st on every byte */
        m->n.parse_errors += st.packet_rx_drop_count;
        if (chan->parse_state == MAVLINK_PARSE_STATE_SIGNATURE_WAIT_BAD_CRC) {
            continue; /* a bad CRC with a signature to come: judged once, after it */
        }
        if (got == MAVLINK_FRAMING_OK) {
            if ((msg.incompat_flags & MAVLINK_IFLAG_SIGNED) != 0u && m->cfg.sign &&
                m->signing.last_status == MAVLINK_SIGNING_STATUS_OK) {
                m->n.signed_ok++;
                m->signing.last_status = MAVLINK_SIGNING_STATUS_NONE;
            }
            dispatch(m, h, &msg, from);
            handled++;
        } else if (got == MAVLINK_FRAMING_BAD_CRC || got == MAVLINK_FRAMING_BAD_SIGNATURE) {
            if (got == MAVLINK_FRAMING_BAD_CRC) {
                m->n.parse_errors++;
            } else {
                refused(m, rx, from);
                m->signing.last_status = MAVLINK_SIGNING_STATUS_NONE;
            }
            /* start clean at the next byte. Not as mavlink_parse_char, which restarts a frame
               at this byte if it is 0xFD: this byte is the judged frame's last (a CRC or
               signature byte, 0xFD one time in 256), so that restart would report a truncated
               frame and eat the first bytes of a good message after it in the datagram */
            chan->msg_received = MAVLINK_FRAMING_INCOMPLETE;
            chan->parse_state = MAVLINK_PARSE_STATE_IDLE;
        }
    }
    /* a bad CRC on the last byte is only noted in the channel status: collect it */
    m->n.parse_errors += chan->parse_error;
    chan->parse_error = 0;
    if (chan->parse_state != MAVLINK_PARSE_STATE_IDLE &&
        chan->parse_state != MAVLINK_PARSE_STATE_UNINIT) {
        m->n.truncated++;
        mavlink_reset_channel_status(m->cfg.chan);
    }
    return handled;
}

unsigned mav_udp_drain(mav_udp *m, const mav_udp_handlers *h)
{
    uint8_t buf[MAV_RX_BUF];
    unsigned handled = 0;

    if (m->cfg.sign) { /* a new stream is judged against the wall clock, not our start */
        const uint64_t now = mav_sign_time_now();
        if (now > m->signing.timestamp) {
            m->signing.timestamp = now;
        }
    }
    for (unsigned k = 0; k < MAV_MAX_DGRAMS_PER_DRAIN; ++k) {
        struct sockaddr_in from;
        socklen_t flen = sizeof from;
        /* MSG_TRUNC: the return value is the real datagram size, so cut datagrams show */
        const ssize_t n = recvfrom(m->fd, buf, sizeof buf, MSG_TRUNC, (struct sockaddr *)&from,
                                   &flen);
        if (n < 0) {
            if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
                m->n.socket_errors++; /* e.g. ECONNREFUSED reported for an earlier send */
                continue;
            }
            break;
        }
        m->n.datagrams++;
        size_t len = (size_t)n;
        if (len > sizeof buf) {
            m->n.truncated++;
            len = sizeof buf;
        }
        handled += parse_datagram(m, h, buf, len, &from);
    }
    return handled;
}

unsigned mav_udp_send_heartbeat(mav_udp *m, unsigned dest, uint8_t base_mode,
                                uint32_t custom_mode, uint8_t system_status)
{
    mavlink_message_t msg;
    (void)mavlink_msg_heartbeat_pack_chan(m->cfg.sysid, m->cfg.compid, m->cfg.chan, &msg,
                                          MAV_TYPE_FIXED_WING, MAV_AUTOPILOT_GENERIC, base_mode,
                                          custom_mode, system_status);
    return send_dest(m, dest, &msg);
}

unsigned mav_udp_send_status(mav_udp *m, unsigned dest, const mavlink_ase_ctrl_status_t *st)
{
    mavlink_message_t msg;
    (void)mavlink_msg_ase_ctrl_status_encode_chan(m->cfg.sysid, m->cfg.compid, m->cfg.chan, &msg,
                                                  st);
    return send_dest(m, dest, &msg);
}

unsigned mav_udp_send_command(mav_udp *m, uint32_t sample_echo, const float u_deg[4])
{
    mavlink_message_t msg;
    (void)mavlink_msg_ase_hil_command_pack_chan(m->cfg.sysid, m->cfg.compid, m->cfg.chan, &msg,
                                                sample_echo, u_deg[0], u_deg[1], u_deg[2],
                                                u_deg[3]);
    return send_dest(m, MAV_TO_PLANT, &msg);
}

unsigned mav_udp_send_param(mav_udp *m, const mav_udp_handlers *h, uint16_t index)
{
    mav_param p;
    mavlink_message_t msg;
    if (h->param_count == NULL || h->param_get == NULL || !param_get(h, index, &p)) {
        return 1u;
    }
    (void)mavlink_msg_param_value_pack_chan(m->cfg.sysid, m->cfg.compid, m->cfg.chan, &msg,
                                            p.id, p.value, p.type, h->param_count(h->user),
                                            index);
    m->n.param_values++;
    return send_dest(m, MAV_TO_GCS, &msg);
}
