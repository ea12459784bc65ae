/*
 * test_can_lane_e2e.c - ase_rac (fake core) on the CAN lane over a real vcan0: this test
 * is the plant on the bus and the ground station on MAVLink. Checks frame ids, CRCs,
 * echo counter (low byte, wrapping), rolling status/heartbeat counters, faulted answers
 * to a corrupt half-sample, and the error counters in ASE_CTRL_STATUS.
 * Needs vcan0 (or $RAC_TEST_CANIF): exits 77 = skipped where the kernel has no CAN.
 * Usage: test_can_lane_e2e PATH_TO_ASE_RAC
 */
#include <net/if.h>
#include <stdio.h>

#include <linux/can.h>
#include <linux/can/raw.h>

#include "ase_hil_can.h"
#include "child_proc.h"
#include "crc8.h"
#include "mav_peer.h"
#include "can_peer.h"
#include "test_util.h"

static int g_bus = -1;

static void bus_send(uint32_t id, const uint8_t *data, uint8_t len)
{
    struct can_frame f;
    memset(&f, 0, sizeof f);
    f.can_id = id;
    f.len = len;
    memcpy(f.data, data, len);
    CHECK(write(g_bus, &f, sizeof f) == (ssize_t)sizeof f);
}

static void send_tip(uint16_t k, double le, bool corrupt_crc, uint8_t len)
{
    struct ase_hil_can_sensor_tip_t m;
    uint8_t d[8];
    (void)ase_hil_can_sensor_tip_init(&m);
    m.tip_accel_le = ase_hil_can_sensor_tip_tip_accel_le_encode(le);
    m.sample_counter = k;
    m.sensor_valid = 3;
    (void)ase_hil_can_sensor_tip_pack(d, &m, 8);
    d[7] = (uint8_t)(crc8_can_frame(0x101u, d) ^ (corrupt_crc ? 0x01u : 0x00u));
    bus_send(0x101u, d, len);
}

static void send_fus(uint16_t k)
{
    struct ase_hil_can_sensor_fus_t m;
    uint8_t d[8];
    (void)ase_hil_can_sensor_fus_init(&m);
    m.sample_counter = k;
    m.sensor_valid = 3;
    (void)ase_hil_can_sensor_fus_pack(d, &m, 8);
    d[7] = crc8_can_frame(0x102u, d);
    bus_send(0x102u, d, 8);
}

typedef struct {
    bool have_cmd, have_status;
    struct ase_hil_can_surface_cmd_t cmd;
    struct ase_hil_can_ctrl_status_t status;
    unsigned heartbeats;
    unsigned bad_crc;
} bus_rx;

/* Read frames until a SURFACE_CMD and a CTRL_STATUS came (or timeout). */
static bool recv_answer(bus_rx *r, int timeout_ms)
{
    const int64_t end = rt_now_ns() + (int64_t)timeout_ms * 1000000LL;
    r->have_cmd = r->have_status = false;
    while (!(r->have_cmd && r->have_status)) {
        const int64_t left = (end - rt_now_ns()) / 1000000LL;
        struct pollfd p = {g_bus, POLLIN, 0};
        struct can_frame f;
        if (left < 0 || poll(&p, 1, (int)left) <= 0) {
            return false;
        }
        if (read(g_bus, &f, sizeof f) != (ssize_t)sizeof f || f.len != 8u) {
            continue;
        }
        if (crc8_can_frame(f.can_id, f.data) != f.data[7]) {
            r->bad_crc++;
            continue;
        }
        if (f.can_id == 0x110u) {
            (void)ase_hil_can_surface_cmd_unpack(&r->cmd, f.data, 8);
            r->have_cmd = true;
        } else if (f.can_id == 0x120u) {
            (void)ase_hil_can_ctrl_status_unpack(&r->status, f.data, 8);
            r->have_status = true;
        } else if (f.can_id == 0x130u) {
            r->heartbeats++;
        }
    }
    return true;
}

static double ail_deg(const bus_rx *r)
{
    int32_t v = r->cmd.ail_cmd & 0x0FFF;
    return (v >= 0x800 ? v - 0x1000 : v) * 0.0125;
}

int main(int argc, char **argv)
{
    const char *iface = getenv("RAC_TEST_CANIF") ? getenv("RAC_TEST_CANIF") : "vcan0";
    mav_peer gcs;
    child c;
    char gp[32], ifarg[IF_NAMESIZE + 1];
    bus_rx r;
    mavlink_message_t msg;

    if (argc < 2) {
        return 2;
    }
    g_bin = argv[1];
    g_bus = can_peer_open(iface);
    if (g_bus < 0) {
        (void)printf("test_can_lane_e2e: skipped (no CAN interface %s)\n", iface);
        return SKIP;
    }
    memset(&r, 0, sizeof r);
    memset(&gcs, 0, sizeof gcs);
    CHECK(peer_open(&gcs, MAVLINK_COMM_1) == 0);
    (void)snprintf(gp, sizeof gp, "127.0.0.1:%u", gcs.port);
    (void)snprintf(ifarg, sizeof ifarg, "%s", iface);
    char *args[] = {"ase_rac", "--case", "fake_p2", "--link", "can", "--iface", ifarg, "--mode",
                    "lockstep", "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", gp, "--engage",
                    "--idle-timeout-s", "30", NULL};
    CHECK(child_start(&c, args) == 0);
    CHECK(child_expect(&c, "ase_rac: start", 10000));
    CHECK(strstr(c.text, "link=can") != NULL);

    /* every sample answered; echo is the low byte and wraps */
    unsigned answered = 0, echo_ok = 0;
    uint8_t last_status_counter = 0;
    unsigned status_counter_ok = 0;
    for (uint16_t k = 1; k <= 300; ++k) {
        send_tip(k, 1.0, false, 8);
        send_fus(k);
        if (recv_answer(&r, 5000)) {
            answered++;
            echo_ok += (r.cmd.echo_counter == (uint8_t)(k & 0xFFu));
            if (k > 1 && r.status.status_counter == (uint8_t)(last_status_counter + 1u)) {
                status_counter_ok++;
            }
            last_status_counter = r.status.status_counter;
        }
    }
    CHECK(answered == 300u && echo_ok == 300u && status_counter_ok == 299u);
    CHECK(r.bad_crc == 0u);
    CHECK(r.status.mode == ASE_CTRL_MODE_ACTIVE);
    CHECK(ail_deg(&r) > -1.0001 && ail_deg(&r) < -0.9999);

    /* corrupt TIP of 301 with a good FUS: answered as faulted, neutral command */
    send_tip(301, 1.0, true, 8);
    send_fus(301);
    CHECK(recv_answer(&r, 5000) && r.cmd.echo_counter == (uint8_t)(301u & 0xFFu));
    CHECK(r.status.mode == ASE_CTRL_MODE_FAULT && ail_deg(&r) == 0.0);
    /* wrong length TIP of 302 with a good FUS: the same */
    send_tip(302, 1.0, false, 6);
    send_fus(302);
    CHECK(recv_answer(&r, 5000) && r.cmd.echo_counter == (uint8_t)(302u & 0xFFu));
    CHECK(r.status.mode == ASE_CTRL_MODE_FAULT);
    /* a foreign id is filtered by the kernel: not even counted */
    bus_send(0x200u, (const uint8_t *)"\0\0\0\0\0\0\0\0", 8);
    /* good data again */
    send_tip(303, 1.0, false, 8);
    send_fus(303);
    CHECK(recv_answer(&r, 5000) && r.status.mode == ASE_CTRL_MODE_ACTIVE);
    CHECK(r.heartbeats >= 1u);

    /* the ground station sees the counters */
    peer_flush(&gcs);
    send_tip(304, 1.0, false, 8);
    send_fus(304);
    CHECK(peer_recv(&gcs, MAVLINK_MSG_ID_ASE_CTRL_STATUS, &msg, 5000));
    mavlink_ase_ctrl_status_t st;
    mavlink_msg_ase_ctrl_status_decode(&msg, &st);
    CHECK(st.sample == 304u && st.crc_errors == 1u && st.rx_errors == 1u);
    CHECK(st.counter_errors == 0u);

    CHECK(kill(c.pid, SIGTERM) == 0);
    CHECK(child_wait(&c, 5000) == 0);
    const char *sum = strstr(c.text, "ase_rac: stop");
    (void)printf("%s", sum ? sum : "(no summary)\n");
    (void)close(g_bus);
    peer_close(&gcs);
    return test_report("test_can_lane_e2e");
}
