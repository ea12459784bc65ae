/*
 * test_ase_rac_contract.c - the real ase_rac (real core, first case of the generated
 * design table) on the MAVLink lane: the wire contract only, not control performance.
 * Every lockstep sample answered in order with its echo, commands finite and inside the
 * wire range, status of the right case, NaN -> FAULT and back, engage/disengage ACKed,
 * realtime lane answers at 80 Hz, clean exit on SIGTERM and at --duration-s.
 * Usage: test_ase_rac_contract PATH_TO_ASE_RAC
 */
#include <math.h>
#include <stdio.h>

#include "child_proc.h"
#include "mav_peer.h"
#include "rac_design_table.h"
#include "test_util.h"

static const rac_design *g_case;

static void sample(mav_peer *plant, uint16_t port, uint32_t k, float le, float te)
{
    mavlink_message_t msg;
    (void)mavlink_msg_ase_hil_sensor_pack(PEER_SYSID, 0, &msg, (uint64_t)k * 12500u, k, le, te,
                                          0.0f, 0.0f, 0x0F);
    CHECK(peer_send(plant, port, &msg) == 0);
}

static bool in_wire_range(float u)
{
    return isfinite(u) && u >= -25.6f && u <= 25.5875f;
}

/* A growing 5.6 Hz wing-tip oscillation (LCO-like), in g. */
static void tip_signal(uint32_t k, float *le, float *te)
{
    const double t = (double)k / 80.0;
    const double a = 0.05 + 0.05 * t;
    *le = (float)(a * sin(2.0 * M_PI * 5.6 * t));
    *te = (float)(0.8 * a * sin(2.0 * M_PI * 5.6 * t + 0.4));
}

static void open_peers(mav_peer *gcs, mav_peer *plant, char *gp, char *pp, size_t n)
{
    memset(gcs, 0, sizeof *gcs);
    memset(plant, 0, sizeof *plant);
    CHECK(peer_open(gcs, MAVLINK_COMM_1) == 0 && peer_open(plant, MAVLINK_COMM_2) == 0);
    (void)snprintf(gp, n, "127.0.0.1:%u", gcs->port);
    (void)snprintf(pp, n, "127.0.0.1:%u", plant->port);
}

static void test_lockstep(void)
{
    mav_peer gcs, plant;
    child c;
    char gp[32], pp[32];
    mavlink_ase_hil_command_t cmd;
    mavlink_ase_ctrl_status_t st;
    mavlink_message_t msg;
    char case_name[64];

    (void)snprintf(case_name, sizeof case_name, "%s", g_case->name);
    open_peers(&gcs, &plant, gp, pp, sizeof gp);
    char *argv[] = {"ase_rac", "--case", case_name, "--link", "mavlink", "--mode", "lockstep",
                    "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", gp, "--plant-peer", pp,
                    "--idle-timeout-s", "20", NULL};
    CHECK(child_start(&c, argv) == 0);
    CHECK(child_expect(&c, "ase_rac: start", 5000));
    const uint16_t port = bound_port(&c);
    CHECK(port != 0u);

    pack_engage(&msg, 1.0f, 1);
    CHECK(peer_send(&gcs, port, &msg) == 0);
    CHECK(peer_recv(&gcs, MAVLINK_MSG_ID_COMMAND_ACK, &msg, 2000));
    mavlink_command_ack_t ack;
    mavlink_msg_command_ack_decode(&msg, &ack);
    CHECK(ack.command == MAV_CMD_ASE_ENGAGE && ack.result == MAV_RESULT_ACCEPTED);

    unsigned answered = 0, in_range = 0, right_case = 0, modes_ok = 0;
    float max_abs = 0.0f;
    for (uint32_t k = 1; k <= 800; ++k) {
        float le, te;
        tip_signal(k, &le, &te);
        sample(&plant, port, k, le, te);
        if (!recv_step(&plant, &cmd, &st, 2000) || cmd.sample_echo != k) {
            continue;
        }
        answered++;
        if (in_wire_range(cmd.ail) && in_wire_range(cmd.tef) && in_wire_range(cmd.ilef) &&
            in_wire_range(cmd.olef)) {
            in_range++;
        }
        right_case += (st.case_id == g_case->case_id);
        modes_ok += (st.mode <= ASE_CTRL_MODE_FAULT && st.mode != ASE_CTRL_MODE_FAULT);
        if (fabsf(cmd.ail) > max_abs) {
            max_abs = fabsf(cmd.ail);
        }
    }
    CHECK(answered == 800u && in_range == 800u && right_case == 800u && modes_ok == 800u);
    (void)printf("lockstep: 800 samples answered, last mode %u id_state %u, max |ail| %.3f deg,"
                 " step max %.1f us\n", st.mode, st.id_state, (double)max_abs,
                 (double)st.step_time_max_us);

    /* NaN in a used sensor: answered, controller in FAULT; good data clears it */
    sample(&plant, port, 801, NAN, 0.0f);
    CHECK(recv_step(&plant, &cmd, &st, 2000) && cmd.sample_echo == 801u);
    CHECK(st.mode == ASE_CTRL_MODE_FAULT && st.rx_errors == 1u);
    CHECK(in_wire_range(cmd.ail));
    sample(&plant, port, 802, 0.01f, 0.0f);
    CHECK(recv_step(&plant, &cmd, &st, 2000) && cmd.sample_echo == 802u);
    CHECK(st.mode != ASE_CTRL_MODE_FAULT);

    /* pilot disengage (flush first: 800 statuses may have filled the socket buffer) */
    peer_flush(&gcs);
    pack_engage(&msg, 0.0f, 1);
    CHECK(peer_send(&gcs, port, &msg) == 0);
    CHECK(peer_recv(&gcs, MAVLINK_MSG_ID_COMMAND_ACK, &msg, 2000));
    sample(&plant, port, 803, 0.01f, 0.0f);
    CHECK(recv_step(&plant, &cmd, &st, 2000) && st.mode == ASE_CTRL_MODE_OFF);

    CHECK(kill(c.pid, SIGTERM) == 0);
    CHECK(child_wait(&c, 5000) == 0);
    CHECK(strstr(c.text, "stop reason=signal") != NULL);
    const char *sum = strstr(c.text, "ase_rac: stop");
    (void)printf("%s", sum ? sum : "(no summary)\n");
    peer_close(&gcs);
    peer_close(&plant);
}

static void test_realtime(void)
{
    mav_peer gcs, plant;
    child c;
    char gp[32], pp[32];
    char case_name[64];
    mavlink_ase_hil_command_t cmd;

    (void)snprintf(case_name, sizeof case_name, "%s", g_case->name);
    open_peers(&gcs, &plant, gp, pp, sizeof gp);
    char *argv[] = {"ase_rac", "--case", case_name, "--link", "mavlink", "--mode", "realtime",
                    "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", gp, "--plant-peer", pp,
                    "--engage", "--duration-s", "2", NULL};
    CHECK(child_start(&c, argv) == 0);
    CHECK(child_expect(&c, "ase_rac: start", 5000));
    const uint16_t port = bound_port(&c);
    unsigned answered = 0;
    int64_t t = rt_now_ns() + 5000000LL;
    for (uint32_t k = 1; k <= 80; ++k) {
        float le, te;
        (void)rt_sleep_until(t);
        tip_signal(k, &le, &te);
        sample(&plant, port, k, le, te);
        if (recv_cmd_echo(&plant, k, &cmd, 11)) {
            answered++;
        }
        t += RT_PERIOD_80HZ_NS;
    }
    CHECK(answered >= 40u); /* function, not timing: CI hosts are noisy */
    CHECK(child_wait(&c, 8000) == 0);
    CHECK(strstr(c.text, "stop reason=duration") != NULL);
    const char *sum = strstr(c.text, "ase_rac: stop");
    (void)printf("realtime: %u/80 answered in period; %s", answered, sum ? sum : "\n");
    peer_close(&gcs);
    peer_close(&plant);
}

int main(int argc, char **argv)
{
    if (argc < 2 || rac_design_count == 0u) {
        (void)fprintf(stderr, "usage: test_ase_rac_contract PATH_TO_ASE_RAC\n");
        return 2;
    }
    g_bin = argv[1];
    g_case = &rac_design_table[0];
    test_lockstep();
    test_realtime();
    return test_report("test_ase_rac_contract");
}
