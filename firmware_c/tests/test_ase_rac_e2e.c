/*
 * test_ase_rac_e2e.c - the ase_rac process end to end on the MAVLink lane: this test is
 * the plant and the ground station, the controller runs as a child process (built with
 * the fake core, whose u[i] = -(i+1) * y[0] when engaged makes commands checkable).
 * Covers: start line, echo of the sample counter, status on both peers, repeated/NaN
 * samples, engage/disengage via COMMAND_LONG, clipping, realtime lane, every exit code;
 * the parameter protocol through the process and when its changes take effect (the fake's
 * gain is r_weight, its clip u_limit_deg); the status's timing fields in both lanes, a real
 * overrun (SIGSTOP) counted and resynchronised; SCHED_FIFO/mlockall granted, refused (one
 * warning line, the loop goes on) and --no-rt.
 * Usage: test_ase_rac_e2e PATH_TO_ASE_RAC
 */
#include <errno.h>
#include <fcntl.h>
#include <linux/capability.h>
#include <sched.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "child_proc.h"

#if defined(__SANITIZE_ADDRESS__)
#define UNDER_ASAN 1 /* the binary under test is built the same way */
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define UNDER_ASAN 1
#endif
#endif
#include "mav_peer.h"
#include "test_util.h"

static void send_sample(mav_peer *plant, uint16_t port, uint32_t k, float le)
{
    mavlink_message_t msg;
    pack_sensor(&msg, k, le, 0.0f, 0x0F);
    CHECK(peer_send(plant, port, &msg) == 0);
}

static unsigned count_of(const char *text, const char *needle)
{
    unsigned n = 0;
    for (const char *p = strstr(text, needle); p != NULL; p = strstr(p + 1, needle)) {
        n++;
    }
    return n;
}

/* ---- parameter protocol helpers (the test is the ground station) ---------------------- */

static void param_set(mav_peer *gcs, uint16_t port, const char *name, float v, uint8_t type)
{
    mavlink_message_t msg;
    char id[16];
    memset(id, 0, sizeof id);
    memcpy(id, name, strlen(name) < 16u ? strlen(name) : 16u);
    (void)mavlink_msg_param_set_pack(PEER_SYSID, PEER_COMPID, &msg, 1, 1, id, v, type);
    CHECK(peer_send(gcs, port, &msg) == 0);
}

/* The next PARAM_VALUE named name (others skipped). */
static bool param_value(mav_peer *gcs, const char *name, mavlink_param_value_t *v, int ms)
{
    mavlink_message_t msg;
    const int64_t end = rt_now_ns() + (int64_t)ms * 1000000LL;
    while (rt_now_ns() < end) {
        if (!peer_recv(gcs, MAVLINK_MSG_ID_PARAM_VALUE, &msg, ms)) {
            return false;
        }
        mavlink_msg_param_value_decode(&msg, v);
        if (strncmp(v->param_id, name, 16) == 0) {
            return true;
        }
    }
    return false;
}

static bool param_error(mav_peer *gcs, mavlink_param_error_t *e, int ms)
{
    mavlink_message_t msg;
    if (!peer_recv(gcs, MAVLINK_MSG_ID_PARAM_ERROR, &msg, ms)) {
        return false;
    }
    mavlink_msg_param_error_decode(&msg, e);
    return true;
}

static void check_rt_granted_or_warned(const child *c);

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
                    "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", gp, "--plant-peer", pp,
                    "--engage", "--idle-timeout-s", "20", NULL};
    CHECK(child_start(&c, argv) == 0);
    CHECK(child_expect(&c, "ase_rac: start", 5000));
    CHECK(strstr(c.text, "case=fake_p2") && strstr(c.text, "link=mavlink") &&
          strstr(c.text, "mode=lockstep") && strstr(c.text, "engage=1"));
    CHECK(strstr(c.text, " rt=off") != NULL); /* lockstep never asks for SCHED_FIFO */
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
    /* lockstep timing fields: the step measured, no wake-up (NaN), no deadline */
    CHECK(isnan(st.wakeup_error_us) && st.deadline_misses == 0u);
    CHECK(st.step_time_us >= 0.0f && st.step_time_us <= st.step_time_max_us);
    CHECK(st.step_time_max_us < 100000.0f);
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
    CHECK(strstr(c.text, "deadline_misses=0 ticks_skipped=0 wake_err_us_p50=nan") != NULL);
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
                    "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", gp, "--plant-peer", pp,
                    "--engage", "--duration-s", "3", NULL};
    CHECK(child_start(&c, argv) == 0);
    CHECK(child_expect(&c, "ase_rac: start", 5000));
    const uint16_t port = bound_port(&c);
    check_rt_granted_or_warned(&c);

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
    /* realtime timing fields, as measured: a wake-up error (late, never early) every tick */
    unsigned statuses = 0, woke_late = 0, within_period = 0;
    while (recv_status(&gcs, &st, 0)) { /* what is queued (one comes every period) */
        statuses++;
        CHECK(isfinite(st.wakeup_error_us) && st.wakeup_error_us >= 0.0f);
        CHECK(st.step_time_us >= 0.0f && st.step_time_us <= st.step_time_max_us);
        woke_late += (st.wakeup_error_us > 0.0f);
        within_period += (st.wakeup_error_us < 12500.0f);
    }
    CHECK(statuses >= 16u && woke_late * 2u >= statuses && within_period * 2u >= statuses);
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
                       "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", "127.0.0.1:9",
                       "--plant-peer", "127.0.0.1:9", NULL};
    CHECK(run_quick(unknown, &c) == 2 && strstr(c.text, "unknown case 'nope'") != NULL &&
          strstr(c.text, "fake_p2") != NULL);

    char *badparam[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode",
                        "lockstep", "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", "127.0.0.1:9",
                        "--plant-peer", "127.0.0.1:9", "--param", "kappa=2", NULL};
    CHECK(run_quick(badparam, &c) == 2 && strstr(c.text, "--param kappa") != NULL &&
          strstr(c.text, "(0, 1)") != NULL);
    /* each value in range, the pair not: rac_params_check's cross-field rule */
    char *crossparam[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode",
                          "lockstep", "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", "127.0.0.1:9",
                          "--plant-peer", "127.0.0.1:9", "--param", "switch_on_g=0.5",
                          "--param", "osc_g=1", NULL};
    CHECK(run_quick(crossparam, &c) == 2 && strstr(c.text, "rac_params_check") != NULL);
    char *roparam[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode",
                       "lockstep", "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", "127.0.0.1:9",
                       "--plant-peer", "127.0.0.1:9", "--param", "dt=0.01", NULL};
    CHECK(run_quick(roparam, &c) == 2 && strstr(c.text, "read-only") != NULL);
    char *rtboth[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode",
                      "realtime", "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", "127.0.0.1:9",
                      "--plant-peer", "127.0.0.1:9", "--no-rt", "--rt-priority", "10", NULL};
    CHECK(run_quick(rtboth, &c) == 2 && strstr(c.text, "exclude") != NULL);

    char *idle[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode", "lockstep",
                    "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", "127.0.0.1:9",
                    "--plant-peer", "127.0.0.1:9", "--idle-timeout-s", "0.5", NULL};
    const int64_t t0 = rt_now_ns();
    CHECK(run_quick(idle, &c) == 3 && strstr(c.text, "idle timeout") != NULL);
    CHECK(rt_now_ns() - t0 < 5000000000LL);

    /* CAN lane where the kernel has no CAN (or no such interface): runtime failure */
    char *can[] = {"ase_rac", "--case", "fake_p2", "--link", "can", "--iface", "nosuchcan7",
                   "--mode", "lockstep", "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer",
                   "127.0.0.1:9", NULL};
    CHECK(run_quick(can, &c) == 1 && strstr(c.text, "CAN") != NULL);

    /* the bind port is taken: runtime failure */
    mav_peer taken;
    char tp[32];
    CHECK(peer_open(&taken, MAVLINK_COMM_3) == 0);
    (void)snprintf(tp, sizeof tp, "127.0.0.1:%u", taken.port);
    char *busy[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode", "lockstep",
                    "--mav-unsigned", "--mav-bind", tp, "--gcs-peer", "127.0.0.1:9", "--plant-peer",
                    "127.0.0.1:9", NULL};
    CHECK(run_quick(busy, &c) == 1 && strstr(c.text, "bind") != NULL);
    peer_close(&taken);

    /* SIGINT works like SIGTERM */
    char *run[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode", "realtime",
                   "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", "127.0.0.1:9",
                   "--plant-peer", "127.0.0.1:9", NULL};
    CHECK(child_start(&c, run) == 0);
    CHECK(child_expect(&c, "ase_rac: start", 5000));
    CHECK(kill(c.pid, SIGINT) == 0);
    CHECK(child_wait(&c, 5000) == 0);
}

/* The start line's rt= field against the kernel's view of the child. */
static void check_rt_granted_or_warned(const child *c)
{
    const char *rt = strstr(c->text, " rt=");
    CHECK(rt != NULL);
    if (rt == NULL) {
        return;
    }
    if (strncmp(rt, " rt=fifo:49", 11) == 0) {
        CHECK((sched_getscheduler(c->pid) & ~SCHED_RESET_ON_FORK) == SCHED_FIFO);
        struct sched_param sp;
        CHECK(sched_getparam(c->pid, &sp) == 0 && sp.sched_priority == 49);
    } else {
        CHECK(sched_getscheduler(c->pid) == SCHED_OTHER);
    }
    const bool full = strncmp(rt, " rt=fifo:49+mlock", 17) == 0;
    CHECK(count_of(c->text, "ase_rac: warning:") == (full ? 0u : 1u));
    (void)printf("realtime start: %.*s\n", (int)strcspn(rt + 1, "\n"), rt + 1);
}

/* In the child before exec: SCHED_FIFO and mlockall taken away (no real-time or
   locked-memory allowance, rlimits 0; for root no CAP_SYS_NICE / CAP_IPC_LOCK, dropped from
   the bounding set, so exec does not give them back). */
static void deny_rt(void)
{
    const struct rlimit zero = {0, 0};
    (void)setrlimit(RLIMIT_RTPRIO, &zero);
    (void)setrlimit(RLIMIT_MEMLOCK, &zero);
    (void)prctl(PR_CAPBSET_DROP, CAP_SYS_NICE, 0, 0, 0);
    (void)prctl(PR_CAPBSET_DROP, CAP_IPC_LOCK, 0, 0, 0);
}

/* Refused: one warning line, SCHED_OTHER, and the loop runs on. --no-rt: not asked. */
static void test_rt_paths(void)
{
    mav_peer gcs, plant;
    child c;
    char gp[32], pp[32];
    mavlink_ase_hil_command_t cmd;
    CHECK(peer_open(&gcs, MAVLINK_COMM_1) == 0 && peer_open(&plant, MAVLINK_COMM_2) == 0);
    (void)snprintf(gp, sizeof gp, "127.0.0.1:%u", gcs.port);
    (void)snprintf(pp, sizeof pp, "127.0.0.1:%u", plant.port);
    char *argv[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode", "realtime",
                    "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", gp, "--plant-peer", pp,
                    "--engage", "--duration-s", "1.5", NULL};

    /* root can only be denied with CAP_SETPCAP (to drop from the bounding set) */
    if (geteuid() != 0 || prctl(PR_CAPBSET_READ, CAP_SETPCAP, 0, 0, 0) == 1) {
        CHECK(child_start_with(&c, argv, deny_rt) == 0);
        CHECK(child_expect(&c, "ase_rac: start", 5000));
        const uint16_t port = bound_port(&c);
#ifdef UNDER_ASAN /* ASan's mlockall interceptor returns 0 whatever the limits */
        CHECK(strstr(c.text, " rt=mlock") != NULL);
#else
        CHECK(strstr(c.text, " rt=refused") != NULL && strstr(c.text, "mlockall") != NULL);
#endif
        CHECK(count_of(c.text, "ase_rac: warning:") == 1u);
        CHECK(strstr(c.text, "SCHED_FIFO priority 49") != NULL);
        CHECK(sched_getscheduler(c.pid) == SCHED_OTHER);
        const char *w = strstr(c.text, "ase_rac: warning:");
        (void)printf("denied: %.*s\n", w ? (int)strcspn(w, "\n") : 0, w ? w : "");
        unsigned answered = 0;
        int64_t t = rt_now_ns() + 5000000LL;
        for (uint32_t k = 1; k <= 40; ++k) {
            (void)rt_sleep_until(t);
            send_sample(&plant, port, k, 1.0f);
            answered += recv_cmd_echo(&plant, k, &cmd, 11) ? 1u : 0u;
            t += RT_PERIOD_80HZ_NS;
        }
        CHECK(answered >= 8u); /* it goes on, in real time */
        CHECK(child_wait(&c, 8000) == 0 && strstr(c.text, "stop reason=duration") != NULL);
        CHECK(count_of(c.text, "ase_rac: warning:") == 1u); /* once, not per period */
    } else {
        (void)printf("test_rt_paths: root without CAP_SETPCAP, refusal not forced here\n");
    }

    char *norta[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode", "realtime",
                     "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", gp, "--plant-peer", pp,
                     "--no-rt", "--duration-s", "0.5", NULL};
    CHECK(child_start(&c, norta) == 0);
    CHECK(child_expect(&c, "ase_rac: start", 5000));
    CHECK(strstr(c.text, " rt=off") != NULL && sched_getscheduler(c.pid) == SCHED_OTHER);
    CHECK(child_wait(&c, 8000) == 0 && count_of(c.text, "ase_rac: warning:") == 0u);

    char *prio[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode", "realtime",
                    "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", gp, "--plant-peer", pp,
                    "--rt-priority", "7", "--duration-s", "0.5", NULL};
    CHECK(child_start(&c, prio) == 0);
    CHECK(child_expect(&c, "ase_rac: start", 5000));
    if (strstr(c.text, " rt=fifo:7") != NULL) {
        struct sched_param sp;
        CHECK(sched_getparam(c.pid, &sp) == 0 && sp.sched_priority == 7);
    } else {
        CHECK(count_of(c.text, "ase_rac: warning:") == 1u &&
              strstr(c.text, "SCHED_FIFO priority 7") != NULL);
    }
    CHECK(child_wait(&c, 8000) == 0);
    peer_close(&gcs);
    peer_close(&plant);
}

static unsigned summary_field(const char *text, const char *key)
{
    const char *p = strstr(text, key);
    return p ? (unsigned)strtoul(p + strlen(key), NULL, 10) : 0u;
}

/* A real overrun: the controller stopped for 200 ms (16 periods) mid-run. */
static void test_realtime_overrun(void)
{
    mav_peer gcs, plant;
    child c;
    char gp[32], pp[32];
    mavlink_ase_hil_command_t cmd;
    mavlink_ase_ctrl_status_t st;
    CHECK(peer_open(&gcs, MAVLINK_COMM_1) == 0 && peer_open(&plant, MAVLINK_COMM_2) == 0);
    (void)snprintf(gp, sizeof gp, "127.0.0.1:%u", gcs.port);
    (void)snprintf(pp, sizeof pp, "127.0.0.1:%u", plant.port);
    char *argv[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode", "realtime",
                    "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", gp, "--plant-peer", pp,
                    "--engage", "--duration-s", "2.5", NULL};
    CHECK(child_start(&c, argv) == 0);
    CHECK(child_expect(&c, "ase_rac: start", 5000));
    const uint16_t port = bound_port(&c);
    int64_t t = rt_now_ns() + 5000000LL;
    uint32_t k = 1;
    for (; k <= 40u; ++k) {
        (void)rt_sleep_until(t);
        send_sample(&plant, port, k, 1.0f);
        (void)recv_cmd_echo(&plant, k, &cmd, 11);
        t += RT_PERIOD_80HZ_NS;
    }
    uint32_t misses_before = 0;
    while (recv_status(&gcs, &st, 0)) {
        misses_before = st.deadline_misses;
    }
    CHECK(kill(c.pid, SIGSTOP) == 0);
    (void)rt_sleep_until(rt_now_ns() + 200000000LL);
    CHECK(kill(c.pid, SIGCONT) == 0);
    t = rt_now_ns();
    for (; k <= 120u; ++k) {
        (void)rt_sleep_until(t);
        send_sample(&plant, port, k, 1.0f);
        (void)recv_cmd_echo(&plant, k, &cmd, 11);
        t += RT_PERIOD_80HZ_NS;
    }
    uint32_t misses_after = 0;
    while (recv_status(&gcs, &st, 0)) {
        CHECK(isfinite(st.wakeup_error_us) && st.wakeup_error_us >= 0.0f);
        misses_after = st.deadline_misses;
    }
    CHECK(misses_after > misses_before); /* counted, and reported over MAVLink */
    CHECK(child_wait(&c, 8000) == 0);
    /* resynchronised: the 16 periods stopped are dropped ticks, not a burst of steps */
    CHECK(summary_field(c.text, " ticks_skipped=") >= 10u);
    CHECK(summary_field(c.text, " deadline_misses=") >= 1u);
    const char *sum = strstr(c.text, "ase_rac: stop");
    (void)printf("after a 200 ms stop: %s", sum ? sum : "(no summary)\n");
    peer_close(&gcs);
    peer_close(&plant);
}

/* The parameter protocol through the process, and when a change takes effect. */
static void test_params_session(void)
{
    mav_peer gcs, plant;
    child c;
    char gp[32], pp[32];
    mavlink_ase_hil_command_t cmd;
    mavlink_ase_ctrl_status_t st;
    mavlink_message_t msg;
    mavlink_param_value_t v;
    mavlink_param_error_t e;

    CHECK(peer_open(&gcs, MAVLINK_COMM_1) == 0 && peer_open(&plant, MAVLINK_COMM_2) == 0);
    (void)snprintf(gp, sizeof gp, "127.0.0.1:%u", gcs.port);
    (void)snprintf(pp, sizeof pp, "127.0.0.1:%u", plant.port);
    char *argv[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode", "lockstep",
                    "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", gp, "--plant-peer", pp,
                    "--engage", "--param", "kappa=0.125", "--idle-timeout-s", "20", NULL};
    CHECK(child_start(&c, argv) == 0);
    CHECK(child_expect(&c, "ase_rac: start", 5000));
    const uint16_t port = bound_port(&c);

    /* the whole table, each index once, the --param value in it */
    (void)mavlink_msg_param_request_list_pack(PEER_SYSID, PEER_COMPID, &msg, 1, 0);
    CHECK(peer_send(&gcs, port, &msg) == 0);
    unsigned got = 0, count = 0;
    unsigned char seen[64] = {0};
    bool kappa_seen = false;
    while (peer_recv(&gcs, MAVLINK_MSG_ID_PARAM_VALUE, &msg, 1000)) {
        mavlink_msg_param_value_decode(&msg, &v);
        count = v.param_count;
        CHECK(v.param_index < 64u && !seen[v.param_index]);
        seen[v.param_index % 64u] = 1;
        if (strncmp(v.param_id, "KAPPA", 16) == 0) { /* the wire's upper case */
            CHECK(v.param_value == 0.125f && v.param_type == MAV_PARAM_TYPE_REAL32);
            kappa_seen = true;
        }
        if (++got == count) {
            break;
        }
    }
    CHECK(count >= 30u && got == count && kappa_seen);

    send_sample(&plant, port, 1, 1.0f);
    CHECK(recv_step(&plant, &cmd, &st, 2000) && st.mode == ASE_CTRL_MODE_ACTIVE);
    CHECK(cmd.ail == -1.0f && cmd.tef == -2.0f);
    peer_flush(&gcs);
    /* switched on: the gain is held (accepted, announced as pending); an id in lower case
       is the same parameter, answered by its name */
    param_set(&gcs, port, "r_weight", 2.0f, MAV_PARAM_TYPE_REAL32);
    CHECK(param_value(&gcs, "R_WEIGHT", &v, 2000) && v.param_value == 2.0f);
    CHECK(param_value(&gcs, "PRM_PENDING", &v, 2000) && v.param_value == 1.0f);
    /* the clip is immediate */
    param_set(&gcs, port, "U_LIMIT_TEF_DEG", 1.5f, MAV_PARAM_TYPE_REAL32);
    CHECK(param_value(&gcs, "U_LIMIT_TEF_DEG", &v, 2000) && v.param_value == 1.5f);
    send_sample(&plant, port, 2, 1.0f);
    CHECK(recv_step(&plant, &cmd, &st, 2000) && cmd.ail == -1.0f && cmd.tef == -1.5f);
    /* a window size is refused while engaged: the old value, and why */
    param_set(&gcs, port, "WINDOW", 8.0f, MAV_PARAM_TYPE_UINT16);
    CHECK(param_value(&gcs, "WINDOW", &v, 2000) && v.param_value == 24.0f);
    CHECK(param_error(&gcs, &e, 2000) && e.error == MAV_PARAM_ERROR_PERMISSION_DENIED);
    /* pilot disengage: the held gain comes into force */
    pack_engage(&msg, 0.0f, 1);
    CHECK(peer_send(&gcs, port, &msg) == 0);
    CHECK(param_value(&gcs, "PRM_PENDING", &v, 2000) && v.param_value == 0.0f);
    send_sample(&plant, port, 3, 1.0f);
    CHECK(recv_step(&plant, &cmd, &st, 2000) && cmd.ail == 0.0f && st.mode == ASE_CTRL_MODE_OFF);
    param_set(&gcs, port, "WINDOW", 8.0f, MAV_PARAM_TYPE_UINT16);
    CHECK(param_value(&gcs, "WINDOW", &v, 2000) && v.param_value == 8.0f);
    pack_engage(&msg, 1.0f, 1);
    CHECK(peer_send(&gcs, port, &msg) == 0);
    CHECK(peer_recv(&gcs, MAVLINK_MSG_ID_COMMAND_ACK, &msg, 2000));
    send_sample(&plant, port, 4, 1.0f);
    CHECK(recv_step(&plant, &cmd, &st, 2000) && cmd.ail == -2.0f && cmd.tef == -1.5f);

    CHECK(kill(c.pid, SIGTERM) == 0);
    CHECK(child_wait(&c, 5000) == 0);
    CHECK(strstr(c.text, "param R_WEIGHT=2 (held until the loop is off") != NULL);
    CHECK(strstr(c.text, "1 held parameter change now in force") != NULL);
    CHECK(strstr(c.text, "param WINDOW=8 (in force, its estimation window restarted)"));
    CHECK(strstr(c.text, " param_sets=3 param_refused=1 ") != NULL);
    peer_close(&gcs);
    peer_close(&plant);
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
    test_params_session();
    test_realtime();
    test_realtime_overrun();
    test_rt_paths();
    return test_report("test_ase_rac_e2e");
}
