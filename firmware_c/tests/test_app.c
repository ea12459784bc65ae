/*
 * test_app.c - the application glue with the fake core (u[i] = -(i+1) * r_weight * y[0],
 * clipped to u_limit_deg[i], when engaged), its hooks called directly over real loopback
 * sockets: what ASE_CTRL_STATUS and CTRL_STATUS carry in the realtime and lockstep lanes,
 * and the parameter backend's when-rules (immediately / held until the loop is off /
 * refused while engaged / read-only), observed in the commands the core computes.
 */
#include <math.h>
#include <string.h>

#include "app.h"
#include "ase_hil_can.h"
#include "mav_peer.h"
#include "param_table.h"
#include "rac_design_table.h"
#include "test_util.h"

static rac_controller ctrl;
static app a;
static args_config cfg;
static rt_hooks hk;
static mav_peer gcs, plant;

static void open_app(const char *mode)
{
    char gp[32], pp[32], err[256];
    rac_params prm;
    (void)snprintf(gp, sizeof gp, "127.0.0.1:%u", gcs.port);
    (void)snprintf(pp, sizeof pp, "127.0.0.1:%u", plant.port);
    char *argv[] = {"ase_rac", "--case", "fake_p2", "--link", "mavlink", "--mode", (char *)mode,
                    "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", gp, "--plant-peer", pp};
    rac_params_default(&prm);
    CHECK(args_parse((int)(sizeof argv / sizeof argv[0]), argv, &cfg, &prm, err, sizeof err) ==
          ARGS_OK);
    CHECK(rac_init(&ctrl, &rac_design_table[0], &prm) == RAC_OK);
    CHECK(app_open(&a, &cfg, &ctrl, err, sizeof err) == 0);
    app_hooks(&a, &hk);
}

/* One lockstep sample through the hooks; the command the port sent for it. */
static bool step(uint32_t k, float y0, mavlink_ase_hil_command_t *cmd)
{
    mavlink_message_t msg;
    pack_sensor(&msg, k, y0, 0.0f, 0x0F);
    CHECK(peer_send(&plant, a.mav.bound_port, &msg) == 0);
    struct pollfd pf = {a.mav.fd, POLLIN, 0};
    (void)poll(&pf, 1, 1000);
    if (!hk.drain(hk.ctx)) {
        return false;
    }
    hk.step(hk.ctx, true);
    if (!peer_recv(&plant, MAVLINK_MSG_ID_ASE_HIL_COMMAND, &msg, 1000)) {
        return false;
    }
    mavlink_msg_ase_hil_command_decode(&msg, cmd);
    return cmd->sample_echo == k;
}

static void test_status(void)
{
    mavlink_ase_ctrl_status_t s;
    mavlink_ase_hil_command_t cmd;
    open_app("lockstep");
    app_status(&a, &s);
    CHECK(s.step_time_us == 0.0f && s.step_time_max_us == 0.0f); /* before the first step */
    for (uint32_t k = 1; k <= 20u; ++k) {
        CHECK(step(k, 0.5f, &cmd));
    }
    app_status(&a, &s);
    CHECK(a.step_time.count == 20u && s.sample == 20u);
    CHECK(s.step_time_us >= 0.0f && s.step_time_us <= s.step_time_max_us);
    CHECK(s.step_time_max_us > 0.0f && s.step_time_max_us < 100000.0f); /* measured, sane */
    CHECK(s.step_time_us == (float)((double)a.step_time.last_ns / 1000.0));
    CHECK(isnan(s.wakeup_error_us)); /* lockstep: no tick, no wake-up error */
    CHECK(s.deadline_misses == 0u);
    /* the realtime lane reports the loop's measurements */
    a.rt.wake_err_last_ns = 123456;
    a.rt.deadline_misses = 7u;
    cfg.mode = RT_REALTIME;
    app_status(&a, &s);
    CHECK(s.wakeup_error_us == 123.456f && s.deadline_misses == 7u);
    /* and CTRL_STATUS on CAN carries the same step time and misses */
    cmd_status_in in;
    link_can_frame f;
    cmd_encoder enc;
    struct ase_hil_can_ctrl_status_t dec;
    app_can_status(&a, &in);
    CHECK(in.deadline_misses == 7u && in.step_time_us == (double)s.step_time_us);
    CHECK(in.mode == s.mode && in.case_id == s.case_id && in.id_state == s.id_state);
    cmd_init(&enc);
    cmd_status(&enc, &f, &in);
    CHECK(ase_hil_can_ctrl_status_unpack(&dec, f.data, sizeof f.data) == 0);
    CHECK(dec.deadline_misses == 7u);
    CHECK_NEAR(ase_hil_can_ctrl_status_step_time_decode(dec.step_time),
               (double)s.step_time_us, 0.05 + 1e-9);
    a.rt.wake_err_last_ns = 0;
    a.rt.deadline_misses = 0u;
    cfg.mode = RT_LOCKSTEP;
    app_close(&a);
}

/* ---- parameters ---------------------------------------------------------------------- */

static uint16_t index_of(const char *name)
{
    const uint16_t n = a.mav_h.param_count(a.mav_h.user);
    for (uint16_t i = 0; i < n; ++i) {
        mav_param p;
        memset(&p, 0, sizeof p);
        CHECK(a.mav_h.param_get(a.mav_h.user, i, &p));
        char z[17];
        memcpy(z, p.id, 16);
        z[16] = '\0';
        if (strcmp(z, name) == 0) {
            return i;
        }
    }
    return 0xFFFFu;
}

static float value_of(const char *name)
{
    mav_param p;
    memset(&p, 0, sizeof p);
    CHECK(a.mav_h.param_get(a.mav_h.user, index_of(name), &p));
    return p.value;
}

static uint8_t set(const char *name, float v)
{
    mav_param p;
    const uint16_t i = index_of(name);
    memset(&p, 0, sizeof p);
    CHECK(a.mav_h.param_get(a.mav_h.user, i, &p));
    return a.mav_h.param_set(a.mav_h.user, i, v, p.type);
}

/* The announcement of prm_pending's new value to the ground station (sent at the end of
   the drain that took the request, after its answer). */
static bool pending_announced(float expect)
{
    mavlink_message_t msg;
    mavlink_param_value_t v;
    (void)hk.drain(hk.ctx);
    while (peer_recv(&gcs, MAVLINK_MSG_ID_PARAM_VALUE, &msg, 500)) {
        mavlink_msg_param_value_decode(&msg, &v);
        if (strncmp(v.param_id, "PRM_PENDING", 16) == 0) {
            return v.param_value == expect && v.param_type == MAV_PARAM_TYPE_UINT16;
        }
    }
    return false;
}

static void test_params(void)
{
    mavlink_ase_hil_command_t cmd;
    open_app("lockstep");
    const uint16_t n = a.mav_h.param_count(a.mav_h.user);
    CHECK(n == prm_count() + APP_PARAM_EXTRA);
    CHECK(index_of("KAPPA") == 0u && index_of("HIST_Q") == prm_count() + APP_PARAM_HIST_Q);
    CHECK(index_of("PRM_PENDING") == prm_count() + APP_PARAM_PENDING);
    CHECK(value_of("HIST_Q") == 2.0f && value_of("PRM_PENDING") == 0.0f); /* fake_p2: q 2 */
    CHECK(value_of("WINDOW") == (float)ctrl.prm.window);
    mav_param p;
    CHECK(!a.mav_h.param_get(a.mav_h.user, n, &p));

    /* refused, whatever the mode: read-only, wrong type, out of range, cross-field */
    const rac_params before = ctrl.prm;
    CHECK(set("DT", 0.01f) == MAV_PARAM_ERROR_READ_ONLY);
    CHECK(set("HIST_Q", 3.0f) == MAV_PARAM_ERROR_READ_ONLY);
    CHECK(set("PRM_PENDING", 0.0f) == MAV_PARAM_ERROR_READ_ONLY);
    CHECK(a.mav_h.param_set(a.mav_h.user, index_of("WINDOW"), 8.0f, MAV_PARAM_TYPE_UINT8) ==
          MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE);
    /* REAL32 is taken for an integer entry (MAVProxy's sets), but an integer still */
    CHECK(a.mav_h.param_set(a.mav_h.user, index_of("WINDOW"), 8.5f, MAV_PARAM_TYPE_REAL32) ==
          MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE);
    CHECK(a.mav_h.param_set(a.mav_h.user, index_of("GUARD_GROSS"), 0.5f,
                            MAV_PARAM_TYPE_REAL32) == MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE);
    CHECK(a.mav_h.param_set(a.mav_h.user, index_of("KAPPA"), 0.25f, MAV_PARAM_TYPE_INT32) ==
          MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE);
    CHECK(set("KAPPA", 1.5f) == MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE);
    CHECK(set("WINDOW", 8.5f) == MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE);
    CHECK(set("WINDOW", 33.0f) == MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE);
    CHECK(set("KAPPA", NAN) == MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE);
    CHECK(set("OSC_G", 5.0f) == MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE); /* > switch_on_g */
    CHECK(memcmp(&before, &ctrl.prm, sizeof before) == 0 && a.n.param_refused == 12u);
    CHECK(memcmp(&before, &a.prm_cfg, sizeof before) == 0 && a.n.param_sets == 0u);

    /* never engaged (OFF): every settable parameter is in force at once */
    CHECK(set("R_WEIGHT", 1.0f) == MAV_PARAM_ERROR_NO_ERROR && ctrl.prm.r_weight == 1.0);
    CHECK(a.mav_h.param_set(a.mav_h.user, index_of("WINDOW"), 16.0f, MAV_PARAM_TYPE_REAL32) ==
              MAV_PARAM_ERROR_NO_ERROR &&
          ctrl.prm.window == 16u); /* REAL32, C cast: MAVProxy's set of a UINT16 */
    CHECK(value_of("WINDOW") == 16.0f && value_of("PRM_PENDING") == 0.0f);

    /* engaged and switched on (the fake goes ACTIVE on its first step) */
    CHECK(a.mav_h.on_engage(a.mav_h.user, true) == MAV_RESULT_ACCEPTED);
    CHECK(step(1, 1.0f, &cmd) && cmd.ail == -1.0f && cmd.tef == -2.0f);
    CHECK(rac_get_report(&ctrl)->mode == RAC_MODE_ACTIVE);
    peer_flush(&gcs);

    /* a switch-on parameter is held: accepted and reported, not in force */
    CHECK(set("R_WEIGHT", 2.0f) == MAV_PARAM_ERROR_NO_ERROR);
    CHECK(value_of("R_WEIGHT") == 2.0f && ctrl.prm.r_weight == 1.0);
    CHECK(a.prm_pending == 1u && value_of("PRM_PENDING") == 1.0f && pending_announced(1.0f));
    CHECK(set("KAPPA", 0.25f) == MAV_PARAM_ERROR_NO_ERROR && ctrl.prm.kappa == 0.5);
    CHECK(a.prm_pending == 2u && pending_announced(2.0f));
    CHECK(step(2, 1.0f, &cmd) && cmd.ail == -1.0f && cmd.tef == -2.0f); /* old gain */
    /* an immediate one is in force for the next step */
    CHECK(set("U_LIMIT_AIL_DEG", 0.5f) == MAV_PARAM_ERROR_NO_ERROR);
    CHECK(ctrl.prm.u_limit_deg[0] == (rac_real)0.5f && a.prm_pending == 2u);
    CHECK(step(3, 1.0f, &cmd) && cmd.ail == -0.5f && cmd.tef == -2.0f);
    /* a window size is refused while engaged: the GCS keeps the old value */
    CHECK(set("WINDOW", 8.0f) == MAV_PARAM_ERROR_PERMISSION_DENIED);
    CHECK(value_of("WINDOW") == 16.0f && ctrl.prm.window == 16u);
    CHECK(set("STFA_WINDOW", 20.0f) == MAV_PARAM_ERROR_PERMISSION_DENIED);
    /* setting a held one back to its value in force: nothing held any more for it */
    CHECK(set("KAPPA", 0.5f) == MAV_PARAM_ERROR_NO_ERROR && a.prm_pending == 1u);
    CHECK(pending_announced(1.0f));

    /* pilot disengage: the loop is off, the held change comes into force */
    CHECK(a.mav_h.on_engage(a.mav_h.user, false) == MAV_RESULT_ACCEPTED);
    CHECK(ctrl.prm.r_weight == 2.0 && a.prm_pending == 0u && pending_announced(0.0f));
    /* the last command was not neutral yet: still refused */
    CHECK(set("WINDOW", 8.0f) == MAV_PARAM_ERROR_PERMISSION_DENIED);
    CHECK(step(4, 1.0f, &cmd) && cmd.ail == 0.0f && cmd.olef == 0.0f);
    /* disengaged at neutral: accepted, the histories restart (the fake's sample count) */
    CHECK(ctrl.rep.samples > 0u);
    CHECK(set("WINDOW", 8.0f) == MAV_PARAM_ERROR_NO_ERROR && ctrl.prm.window == 8u);
    CHECK(ctrl.rep.samples == 0u && rac_get_report(&ctrl)->mode == RAC_MODE_OFF);
    CHECK(value_of("WINDOW") == 8.0f);
    /* engaged again: the next switch-on flies the new gain */
    CHECK(a.mav_h.on_engage(a.mav_h.user, true) == MAV_RESULT_ACCEPTED);
    CHECK(step(5, 1.0f, &cmd) && cmd.ail == -0.5f && cmd.tef == -4.0f && cmd.olef == -8.0f);

    /* while faulted (not switched on) a held change comes into force at once */
    CHECK(set("R_WEIGHT", 3.0f) == MAV_PARAM_ERROR_NO_ERROR && a.prm_pending == 1u);
    CHECK(step(6, NAN, &cmd) && cmd.ail == 0.0f); /* NaN: faulted sample */
    CHECK(rac_get_report(&ctrl)->mode == RAC_MODE_FAULT);
    CHECK(ctrl.prm.r_weight == 3.0 && a.prm_pending == 0u);
    CHECK(step(7, 1.0f, &cmd) && cmd.tef == -6.0f);
    CHECK(a.n.param_sets == 8u && a.n.param_refused == 15u);
    app_close(&a);
}

int main(void)
{
    CHECK(peer_open(&gcs, MAVLINK_COMM_1) == 0 && peer_open(&plant, MAVLINK_COMM_2) == 0);
    test_status();
    test_params();
    peer_close(&gcs);
    peer_close(&plant);
    return test_report("test_app");
}
