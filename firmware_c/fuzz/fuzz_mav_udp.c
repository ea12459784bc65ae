/*
 * fuzz_mav_udp.c - the Linux port's MAVLink link (port/linux/mav_udp.c: mavlink_parse_char
 * on every byte, the dispatch, the command and parameter protocol handlers) behind the
 * real application (port/linux/app.c: the parameter backend with its when-rules, engage,
 * the sensor path into the control step and the real core), through the public functions
 * only: ase_rac's own argument parser, app_open, the rt_loop hooks, over real loopback
 * sockets. Three peers send: the plant (the --plant-peer address), the ground station
 * (--gcs-peer) and a stranger (anyone else on the host).
 *
 * Input: byte 0 picks the design (--case); then records until the input ends:
 *   header byte: bits 0..1 the sender (0 plant, 1 ground station, 2 stranger, 3 end of a
 *   period: no datagram, the loop's timeout hook), bit 2 framed, bit 3 signed (framed
 *   only), bit 4 with the wrong key; length (u16, cut to what is left), then the bytes:
 *   raw, the datagram as is; framed, a message body the harness frames with a correct
 *   header and CRC: msgid selector, sysid, compid, payload (so the fuzzer reaches every
 *   handler without solving CRC-16/MCRF4XX with CRC_EXTRA); signed, MAVLink 2 signed with
 *   the run's key (link id and a timestamp that only grows: the signature check passes and
 *   the handlers behind it are reached) or, bit 4, with another key (refused).
 * ase_rac runs with --mav-key (a key file the harness writes at start, mode 0600), as hil
 * starts it: the signing check is on the path of every message.
 *   After each datagram the application drains its socket and steps when a sample is
 *   ready, as the lockstep loop does.
 * Invariants: every datagram the port sends is one well-formed MAVLink 2 message (its CRC
 * checks); ASE_HIL_COMMAND goes to the plant only, finite; a sensor datagram from anyone
 * but the plant's address never reaches the control step.
 */
#include "fuzz_util.h"

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "app.h"
#include "args.h"
#include "rac/rac_controller.h"
#include "rac_design_table.h"

enum { PEER_PLANT = 0, PEER_GCS = 1, PEER_STRANGER = 2, NPEERS = 3 };

typedef struct {
    int fd;
    uint16_t port;
    uint8_t chan; /* our parser channel for what the port sends this peer */
} peer;

static peer g_peer[NPEERS];
static char g_key_path[64];
static mavlink_signing_t g_sign_good, g_sign_bad; /* the harness's own signers */
static uint64_t g_sign_time;
static rac_controller g_ctrl;
static app g_app;

static int peer_open(peer *p, uint8_t chan)
{
    struct sockaddr_in sa;
    socklen_t len = sizeof sa;
    memset(&sa, 0, sizeof sa);
    sa.sin_family = AF_INET;
    sa.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    p->fd = socket(AF_INET, SOCK_DGRAM, 0);
    if (p->fd < 0 || bind(p->fd, (const struct sockaddr *)&sa, sizeof sa) != 0 ||
        getsockname(p->fd, (struct sockaddr *)&sa, &len) != 0) {
        return -1;
    }
    p->port = ntohs(sa.sin_port);
    p->chan = chan;
    return 0;
}

/* The run's key as ase_rac reads it: 64 hex digits in a 0600 file of a private folder. */
static void write_key(void)
{
    char dir[] = "/tmp/fuzz_mav_udp_XXXXXX";
    FZ_CHECK(mkdtemp(dir) != NULL);
    (void)snprintf(g_key_path, sizeof g_key_path, "%s/key", dir);
    const int fd = open(g_key_path, O_WRONLY | O_CREAT | O_EXCL, 0600);
    FZ_CHECK(fd >= 0);
    char hex[2u * MAV_KEY_LEN + 1u];
    for (unsigned i = 0; i < MAV_KEY_LEN; ++i) {
        g_sign_good.secret_key[i] = (uint8_t)(0xA5u ^ i);
        g_sign_bad.secret_key[i] = (uint8_t)(0x5Au ^ i);
        (void)snprintf(hex + 2u * i, 3, "%02x", g_sign_good.secret_key[i]);
    }
    FZ_CHECK(write(fd, hex, 2u * MAV_KEY_LEN) == (ssize_t)(2u * MAV_KEY_LEN));
    FZ_CHECK(close(fd) == 0);
    g_sign_good.flags = g_sign_bad.flags = MAVLINK_SIGNING_FLAG_SIGN_OUTGOING;
    g_sign_good.link_id = g_sign_bad.link_id = 7u;
    g_sign_time = mav_sign_time_now();
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    write_key();
    for (unsigned i = 0; i < NPEERS; ++i) {
        if (peer_open(&g_peer[i], (uint8_t)(MAVLINK_COMM_1 + i)) != 0) {
            (void)fprintf(stderr, "fuzz_mav_udp: loopback socket: %s\n", strerror(errno));
            abort();
        }
    }
    return 0;
}

static void peer_send(const peer *p, uint16_t to_port, const uint8_t *buf, size_t n)
{
    struct sockaddr_in to;
    memset(&to, 0, sizeof to);
    to.sin_family = AF_INET;
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    to.sin_port = htons(to_port);
    /* loopback UDP: queued at the receiver before sendto returns (or dropped if full) */
    (void)sendto(p->fd, buf, n, 0, (const struct sockaddr *)&to, sizeof to);
}

/* Everything the port sent this peer: one good message per datagram. */
static void peer_check_rx(peer *p, unsigned who)
{
    uint8_t buf[2048];
    for (;;) {
        const ssize_t n = recv(p->fd, buf, sizeof buf, MSG_DONTWAIT);
        if (n < 0) {
            FZ_CHECK(errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR);
            return;
        }
        mavlink_message_t msg;
        mavlink_status_t st;
        unsigned good = 0;
        mavlink_reset_channel_status(p->chan);
        for (ssize_t i = 0; i < n; ++i) {
            if (mavlink_parse_char(p->chan, buf[i], &msg, &st) == MAVLINK_FRAMING_OK) {
                good++;
                FZ_CHECK(i == n - 1); /* the message is the whole datagram */
            }
        }
        FZ_CHECK(good == 1u);
        FZ_CHECK(msg.sysid == APP_MAV_SYSID && msg.compid == APP_MAV_COMPID);
        if (msg.msgid == MAVLINK_MSG_ID_ASE_HIL_COMMAND) {
            mavlink_ase_hil_command_t c;
            FZ_CHECK(who == PEER_PLANT);
            mavlink_msg_ase_hil_command_decode(&msg, &c);
            FZ_CHECK(isfinite(c.ail) && isfinite(c.tef) && isfinite(c.ilef) &&
                     isfinite(c.olef));
        }
    }
}

/* A framed message: header and CRC right (and the signature, when asked), the body the
   fuzzer's. */
static size_t frame(fz_reader *rd, size_t len, uint8_t *out, unsigned sign)
{
    static const uint32_t ids[] = {
        MAVLINK_MSG_ID_HEARTBEAT,          MAVLINK_MSG_ID_COMMAND_LONG,
        MAVLINK_MSG_ID_COMMAND_INT,        MAVLINK_MSG_ID_PARAM_REQUEST_LIST,
        MAVLINK_MSG_ID_PARAM_REQUEST_READ, MAVLINK_MSG_ID_PARAM_SET,
        MAVLINK_MSG_ID_ASE_HIL_SENSOR,     MAVLINK_MSG_ID_ASE_HIL_COMMAND,
        MAVLINK_MSG_ID_PARAM_VALUE,        MAVLINK_MSG_ID_COMMAND_ACK};
    mavlink_message_t msg;
    const size_t start = rd->i;
    const uint32_t msgid = ids[fz_u8(rd) % (sizeof ids / sizeof ids[0])];
    const uint8_t sysid = fz_u8(rd);
    const uint8_t compid = fz_u8(rd);
    const mavlink_msg_entry_t *e = mavlink_get_msg_entry(msgid);
    FZ_CHECK(e != NULL);
    memset(&msg, 0, sizeof msg);
    const size_t used = rd->i - start;
    size_t body = len > used ? len - used : 0u;
    if (body > e->max_msg_len) {
        body = e->max_msg_len;
    }
    fz_bytes(rd, _MAV_PAYLOAD_NON_CONST(&msg), body);
    if (len > used + body) {
        rd->i += len - used - body; /* the rest of the record is skipped */
    }
    msg.msgid = msgid;
    /* a status of our own: the port's channel (MAVLINK_COMM_0) holds its signing state */
    mavlink_status_t st;
    memset(&st, 0, sizeof st);
    if (sign != 0u) {
        mavlink_signing_t *s = (sign & 2u) != 0u ? &g_sign_bad : &g_sign_good;
        s->timestamp = ++g_sign_time; /* never a replay of ours */
        st.signing = s;
    }
    (void)mavlink_finalize_message_buffer(&msg, sysid, compid, &st, e->min_msg_len,
                                          e->max_msg_len, e->crc_extra);
    return mavlink_msg_to_send_buffer(out, &msg);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader rd = fz_make(data, size);
    args_config cfg;
    rac_params prm;
    rt_hooks hk;
    char err[256], gp[32], pp[32];
    const rac_design *d = &rac_design_table[fz_u8(&rd) % rac_design_count];

    (void)snprintf(gp, sizeof gp, "127.0.0.1:%u", g_peer[PEER_GCS].port);
    (void)snprintf(pp, sizeof pp, "127.0.0.1:%u", g_peer[PEER_PLANT].port);
    char *argv[] = {"ase_rac", "--case", (char *)d->name, "--link", "mavlink", "--mode",
                    "lockstep", "--mav-bind", "127.0.0.1:0", "--gcs-peer", gp,
                    "--plant-peer", pp, "--mav-key", g_key_path};
    rac_params_default(&prm);
    FZ_CHECK(args_parse((int)(sizeof argv / sizeof argv[0]), argv, &cfg, &prm, err,
                        sizeof err) == ARGS_OK);
    FZ_CHECK(rac_init(&g_ctrl, d, &prm) == RAC_OK);
    FZ_CHECK(app_open(&g_app, &cfg, &g_ctrl, err, sizeof err) == 0);
    app_hooks(&g_app, &hk);

    unsigned timeouts = 0;
    while (fz_more(&rd)) {
        const uint8_t hdr = fz_u8(&rd);
        const unsigned who = hdr & 3u;
        if (who == 3u) {
            if (hk.timeout(hk.ctx, ++timeouts)) {
                hk.step(hk.ctx, false);
            }
            for (unsigned i = 0; i < NPEERS; ++i) {
                peer_check_rx(&g_peer[i], i);
            }
            continue;
        }
        size_t len = fz_u16(&rd) % 2200u; /* past the port's 2048-byte buffer */
        if (len > fz_left(&rd)) {
            len = fz_left(&rd);
        }
        uint8_t buf[4096];
        size_t n;
        if ((hdr & 4u) != 0u) {
            n = frame(&rd, len, buf, (hdr >> 3) & 3u);
        } else {
            fz_bytes(&rd, buf, len);
            n = len;
        }
        const uint32_t fed = g_app.loop.guard.n.accepted + g_app.loop.guard.n.faulted +
                             g_app.loop.guard.n.counter_errors;
        const uint32_t dgrams = g_app.mav.n.datagrams;
        peer_send(&g_peer[who], g_app.mav.bound_port, buf, n);
        if (hk.drain(hk.ctx)) {
            hk.step(hk.ctx, true);
            timeouts = 0;
        }
        FZ_CHECK(g_app.mav.n.datagrams == dgrams + 1u); /* loopback: delivered at once */
        if (who != PEER_PLANT) {
            FZ_CHECK(g_app.loop.guard.n.accepted + g_app.loop.guard.n.faulted +
                         g_app.loop.guard.n.counter_errors == fed);
        }
        for (unsigned i = 0; i < NPEERS; ++i) {
            peer_check_rx(&g_peer[i], i);
        }
    }
    app_close(&g_app);
    return 0;
}
