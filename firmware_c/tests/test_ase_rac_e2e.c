/*
 * test_ase_rac_e2e.c - the ase_rac process end to end on the MAVLink lane: this test is
 * the plant and the ground station, the controller runs as a child process (built with
 * the fake core, whose u[i] = -(i+1) * y[0] when engaged makes commands checkable).
 * Covers: start line, echo of the sample counter, status on both peers, repeated/NaN
 * samples, engage/disengage via COMMAND_LONG, clipping, realtime lane, every exit code.
 * Usage: test_ase_rac_e2e PATH_TO_ASE_RAC
 */
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "child_proc.h"
#include "mav_peer.h"
#include "test_util.h"

static void send_sample(mav_peer *plant, uint16_t port, uint32_t k, float le)
{
    mavlink_message_t msg;
    pack_sensor(&msg, k, le, 0.0f, 0x0F);
    CHECK(peer_send(plant, port, &msg) == 0);
}

static void test_lockstep_session(void)
{
    mav_peer gcs, plant;
    child c;
    char gp[32], pp[32];
    mavlink_ase_hil_command_t cmd;
    mavlink_ase_ctrl_status_t st;
    mavlink_message_t msg;

    CHECK(peer_open(&gcs, MAVLINK_COMM_1) == 0 && peer_open(&plant, MAVLINK_COMM_2) == 0);
    (void)snprintf(gp, sizeof gp, "127.0.0.1:%u", gcs.port);
    (void)snprintf(pp, sizeof pp, "127.0.0.1:%u", plant.port);
    char *argv[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode", "lockstep",
                    "--mav-bind", "127.0.0.1:0", "--gcs-peer", gp, "--plant-peer", pp,
                    "--engage", "--idle-timeout-s", "20", NULL};
    CHECK(child_start(&c, argv) == 0);
    CHECK(child_expect(&c, "ase_rac: start", 5000));
    CHECK(strstr(c.text, "case=fake_p2") && strstr(c.text, "link=mavlink") &&
          strstr(c.text, "mode=lockstep") && strstr(c.text, "engage=1"));
    const uint16_t port = bound_port(&c);
    CHECK(port != 0u);

    /* heartbeat to the ground station at start */
    CHECK(peer_recv(&gcs, MAVLINK_MSG_ID_HEARTBEAT, &msg, 2000));

    /* sample 1 -> command echoing 1, u = -(i+1) * y0 */
    send_sample(&plant, port, 1, 1.0f);
    CHECK(recv_step(&plant, &cmd, &st, 2000));
    CHECK(cmd.sample_echo == 1u && cmd.ail == -1.0f && cmd.tef == -2.0f && cmd.ilef == -3.0f &&
          cmd.olef == -4.0f);
    CHECK(st.sample == 1u && st.mode == ASE_CTRL_MODE_ACTIVE);
    CHECK(st.case_id == 7u);
    CHECK(recv_status(&gcs, &st, 2000) && st.sample == 1u);

    send_sample(&plant, port, 2, 2.0f);
    CHECK(recv_cmd(&plant, &cmd, 2000) && cmd.sample_echo == 2u && cmd.ail == -2.0f);

    /* repeated sample 2: dropped, not answered, counted */
    send_sample(&plant, port, 2, 5.0f);
    CHECK(!recv_cmd(&plant, &cmd, 300));
    /* NaN sample 3: answered (lockstep must not stall) in fault, neutral */
    send_sample(&plant, port, 3, NAN);
    CHECK(recv_step(&plant, &cmd, &st, 2000) && cmd.sample_echo == 3u && cmd.ail == 0.0f);
    CHECK(st.sample == 3u && st.mode == ASE_CTRL_MODE_FAULT);
    CHECK(st.counter_errors == 1u && st.rx_errors == 1u);
    /* good data again clears the fault */
    send_sample(&plant, port, 4, 0.5f);
    CHECK(recv_step(&plant, &cmd, &st, 2000) && cmd.sample_echo == 4u && cmd.ail == -0.5f);
    CHECK(st.mode == ASE_CTRL_MODE_ACTIVE);
    /* a gap: accepted, counted */
    send_sample(&plant, port, 10, 30.0f);
    CHECK(recv_step(&plant, &cmd, &st, 2000) && cmd.sample_echo == 10u);
    CHECK(cmd.ail == -25.6f && cmd.olef == -25.6f); /* clipped to the wire range */
    CHECK(st.counter_errors == 2u);

    /* pilot disengage from the ground station */
    peer_flush(&gcs);
    pack_engage(&msg, 0.0f, 1);
    CHECK(peer_send(&gcs, port, &msg) == 0);
    CHECK(peer_recv(&gcs, MAVLINK_MSG_ID_COMMAND_ACK, &msg, 2000));
    mavlink_command_ack_t ack;
    mavlink_msg_command_ack_decode(&msg, &ack);
    CHECK(ack.command == MAV_CMD_ASE_ENGAGE && ack.result == MAV_RESULT_ACCEPTED);
    CHECK(child_expect(&c, "disengaged by ground station", 2000));
    send_sample(&plant, port, 11, 1.0f);
    CHECK(recv_step(&plant, &cmd, &st, 2000) && cmd.sample_echo == 11u && cmd.ail == 0.0f);
    CHECK(st.mode == ASE_CTRL_MODE_OFF);
    /* engage again */
    pack_engage(&msg, 1.0f, 0);
    CHECK(peer_send(&gcs, port, &msg) == 0);
    CHECK(peer_recv(&gcs, MAVLINK_MSG_ID_COMMAND_ACK, &msg, 2000));
    send_sample(&plant, port, 12, 1.0f);
    CHECK(recv_cmd(&plant, &cmd, 2000) && cmd.sample_echo == 12u && cmd.ail == -1.0f);

    /* a burst of 200 lockstep samples, each answered in order */
    unsigned answered = 0;
    for (uint32_t k = 13; k < 213; ++k) {
        send_sample(&plant, port, k, 0.01f * (float)(k % 7u));
        if (recv_cmd(&plant, &cmd, 2000) && cmd.sample_echo == k) {
            answered++;
        }
    }
    CHECK(answered == 200u);

    /* SIGTERM: clean exit 0 with a summary line */
    CHECK(kill(c.pid, SIGTERM) == 0);
    CHECK(child_wait(&c, 5000) == 0);
    CHECK(strstr(c.text, "stop reason=signal") != NULL);
    CHECK(strstr(c.text, "steps=207 ") != NULL);
    peer_close(&gcs);
    peer_close(&plant);
}

static void test_realtime(void)
{
    mav_peer gcs, plant;
    child c;
    char gp[32], pp[32];
    mavlink_ase_hil_command_t cmd;
    mavlink_ase_ctrl_status_t st;

    CHECK(peer_open(&gcs, MAVLINK_COMM_1) == 0 && peer_open(&plant, MAVLINK_COMM_2) == 0);
    (void)snprintf(gp, sizeof gp, "127.0.0.1:%u", gcs.port);
    (void)snprintf(pp, sizeof pp, "127.0.0.1:%u", plant.port);
    char *argv[] = {"ase_rac", "--case", "fake_p4", "--link", "mavlink", "--mode", "realtime",
                    "--mav-bind", "127.0.0.1:0", "--gcs-peer", gp, "--plant-peer", pp,
                    "--engage", "--duration-s", "3", NULL};
    CHECK(child_start(&c, argv) == 0);
    CHECK(child_expect(&c, "ase_rac: start", 5000));
    const uint16_t port = bound_port(&c);

    /* 1 s of samples at 80 Hz from our own clock */
    unsigned answered = 0;
    int64_t t = rt_now_ns() + 5000000LL;
    for (uint32_t k = 1; k <= 80; ++k) {
        (void)rt_sleep_until(t);
        send_sample(&plant, port, k, 1.0f);
        if (recv_cmd_echo(&plant, k, &cmd, 11)) {
            answered++;
        }
        t += RT_PERIOD_80HZ_NS;
    }
    /* within the same period, on a loaded 2-core host (the quality lanes run ctest five
       times, the coverage build slowest) about half: the contract is that it answers at
       all, in real time; latency is measured in bench/, not asserted here */
    CHECK(answered >= 16u);
    /* plant goes silent: timeouts counted, fault after 2 periods, commands go on */
    (void)rt_sleep_until(rt_now_ns() + 200000000LL);
    peer_flush(&plant);
    CHECK(recv_step(&plant, &cmd, &st, 500) && cmd.sample_echo == 80u && cmd.ail == 0.0f);
    CHECK(st.mode == ASE_CTRL_MODE_FAULT && st.sensor_timeouts >= 2u);
    CHECK(child_wait(&c, 8000) == 0);
    CHECK(strstr(c.text, "stop reason=duration") != NULL);
    CHECK(strstr(c.text, "wake_err_us_p99=") != NULL);
    peer_close(&gcs);
    peer_close(&plant);
}

static void test_exit_codes(void)
{
    child c;
    char *help[] = {"ase_rac", "--help", NULL};
    CHECK(run_quick(help, &c) == 0);

    char *bad[] = {"ase_rac", "--case", "fake_p2", "--link", "bogus", NULL};
    CHECK(run_quick(bad, &c) == 2 && strstr(c.text, "bogus") != NULL);

    char *unknown[] = {"ase_rac", "--case", "nope", "--link", "mavlink", "--mode", "lockstep",
                       "--mav-bind", "127.0.0.1:0", "--gcs-peer", "127.0.0.1:9",
                       "--plant-peer", "127.0.0.1:9", NULL};
    CHECK(run_quick(unknown, &c) == 2 && strstr(c.text, "unknown case 'nope'") != NULL &&
          strstr(c.text, "fake_p2") != NULL);

    char *badparam[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode",
                        "lockstep", "--mav-bind", "127.0.0.1:0", "--gcs-peer", "127.0.0.1:9",
                        "--plant-peer", "127.0.0.1:9", "--param", "kappa=2", NULL};
    CHECK(run_quick(badparam, &c) == 2 && strstr(c.text, "rac_params_check") != NULL);

    char *idle[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode", "lockstep",
                    "--mav-bind", "127.0.0.1:0", "--gcs-peer", "127.0.0.1:9",
                    "--plant-peer", "127.0.0.1:9", "--idle-timeout-s", "0.5", NULL};
    const int64_t t0 = rt_now_ns();
    CHECK(run_quick(idle, &c) == 3 && strstr(c.text, "idle timeout") != NULL);
    CHECK(rt_now_ns() - t0 < 5000000000LL);

    /* CAN lane where the kernel has no CAN (or no such interface): runtime failure */
    char *can[] = {"ase_rac", "--case", "fake_p2", "--link", "can", "--iface", "nosuchcan7",
                   "--mode", "lockstep", "--mav-bind", "127.0.0.1:0", "--gcs-peer",
                   "127.0.0.1:9", NULL};
    CHECK(run_quick(can, &c) == 1 && strstr(c.text, "CAN") != NULL);

    /* the bind port is taken: runtime failure */
    mav_peer taken;
    char tp[32];
    CHECK(peer_open(&taken, MAVLINK_COMM_3) == 0);
    (void)snprintf(tp, sizeof tp, "127.0.0.1:%u", taken.port);
    char *busy[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode", "lockstep",
                    "--mav-bind", tp, "--gcs-peer", "127.0.0.1:9", "--plant-peer",
                    "127.0.0.1:9", NULL};
    CHECK(run_quick(busy, &c) == 1 && strstr(c.text, "bind") != NULL);
    peer_close(&taken);

    /* SIGINT works like SIGTERM */
    char *run[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode", "realtime",
                   "--mav-bind", "127.0.0.1:0", "--gcs-peer", "127.0.0.1:9",
                   "--plant-peer", "127.0.0.1:9", NULL};
    CHECK(child_start(&c, run) == 0);
    CHECK(child_expect(&c, "ase_rac: start", 5000));
    CHECK(kill(c.pid, SIGINT) == 0);
    CHECK(child_wait(&c, 5000) == 0);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        (void)fprintf(stderr, "usage: test_ase_rac_e2e PATH_TO_ASE_RAC\n");
        return 2;
    }
    g_bin = argv[1];
    test_exit_codes();
    test_lockstep_session();
    test_realtime();
    return test_report("test_ase_rac_e2e");
}
