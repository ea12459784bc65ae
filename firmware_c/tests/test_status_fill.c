/*
 * test_status_fill.c - the status and heartbeat contents both ports send
 * (src/link/status_fill.c), on the fake core (tests/fakes) through the real control step:
 *   - ASE_CTRL_STATUS: every field from the report (mode, id_state, case id, id_error),
 *     the step (the sample stepped on), the frame guard's counters plus the port's own
 *     (parse errors with the CRC errors, receive errors with the guard's) and the port's
 *     measurements passed through unchanged (NaN wake-up error included); block 5's
 *     pick in the extension fields (none: -1 distances); nothing left from before (the
 *     struct is filled whole);
 *   - CTRL_STATUS's inputs agree with it;
 *   - the heartbeats: STANDBY and not armed when OFF, ACTIVE and armed otherwise, CRITICAL on
 *     the core's fault and on the control step's; the health bits of the step's state.
 */
#include <math.h>
#include <string.h>

#include "control_step.h"
#include "rac_design_table.h"
#include "status_fill.h"
#include "test_util.h"

static rac_controller g_c;
static cs_state g_loop;

static void setup(void)
{
    rac_params prm;
    rac_params_default(&prm);
    CHECK(rac_init(&g_c, &rac_design_table[0], &prm) == RAC_OK); /* fake_p2, case id 7 */
    const cs_sink sink = {NULL, NULL, NULL, NULL, NULL};
    cs_init(&g_loop, &g_c, 2u, &sink);
}

static sf_port port(void)
{
    sf_port p;
    p.step_time_us = 12.5f;
    p.step_time_max_us = 40.25f;
    p.wakeup_error_us = 3.0f;
    p.deadline_misses = 7u;
    p.parse_errors = 10u;
    p.rx_errors = 20u;
    return p;
}

static void step_on(uint32_t counter)
{
    link_sample smp;
    memset(&smp, 0, sizeof smp);
    smp.counter = counter;
    smp.y[0] = 0.1;
    smp.valid = 0x0Fu;
    cs_offer(&g_loop, FG_SAMPLE, &smp);
    cs_step(&g_loop, true);
}

static void test_ctrl_status(void)
{
    setup();
    const sf_port p = port();
    mavlink_ase_ctrl_status_t s;
    memset(&s, 0xA5, sizeof s); /* whatever was there */
    sf_ctrl_status(&g_loop, &p, &s);
    CHECK(s.sample == 0u && s.mode == (uint8_t)RAC_MODE_OFF && s.case_id == 7u);
    CHECK(s.id_state == (uint8_t)RAC_ID_NONE && s.id_error == 0.0f);
    CHECK(s.crc_errors == 10u && s.counter_errors == 0u && s.rx_errors == 20u &&
          s.sensor_timeouts == 0u);
    /* no pick yet: none, and no distances (-1) */
    CHECK(s.pick_source == (uint8_t)ASE_PICK_SOURCE_NONE && s.pick_distance == -1.0f);
    CHECK(s.nearest_case_id == 0u && s.nearest_distance == -1.0f);
    CHECK(s.runner_up_case_id == 0u && s.runner_up_distance == -1.0f);

    rac_engage(&g_c, true);
    step_on(42u);
    g_c.rep.id_error = (rac_real)0.25;       /* the report's values, as the core left them */
    g_c.rep.id_state = RAC_ID_CONVERGING;
    g_loop.guard.n.crc_errors = 3u;
    g_loop.guard.n.counter_errors = 4u;
    g_loop.guard.n.rx_errors = 5u;
    g_loop.guard.n.sensor_timeouts = 6u;
    sf_ctrl_status(&g_loop, &p, &s);
    CHECK(s.sample == 42u);
    CHECK(s.mode == (uint8_t)RAC_MODE_ACTIVE && s.id_state == (uint8_t)RAC_ID_CONVERGING);
    CHECK(s.case_id == 7u && s.id_error == 0.25f);
    CHECK(s.step_time_us == 12.5f && s.step_time_max_us == 40.25f);
    CHECK(s.wakeup_error_us == 3.0f && s.deadline_misses == 7u);
    CHECK(s.crc_errors == 13u && s.counter_errors == 4u && s.rx_errors == 25u);
    CHECK(s.sensor_timeouts == 6u);

    /* block 5's result as the report has it: a wing picked by prediction (case 12) at 7.5
       from its signature, whose nearest design (case 11) is 2.25 away, the runner-up 12 */
    g_c.rep.pick_source = RAC_PICK_PREDICTION;
    g_c.rep.pick_residual = (rac_real)7.5;
    g_c.rep.nearest_case_id = 11u;
    g_c.rep.select_residual = (rac_real)2.25;
    g_c.rep.runner_up_case_id = 12u;
    g_c.rep.runner_up_residual = (rac_real)7.5;
    sf_ctrl_status(&g_loop, &p, &s);
    CHECK(s.pick_source == (uint8_t)ASE_PICK_SOURCE_PREDICTION && s.pick_distance == 7.5f);
    CHECK(s.nearest_case_id == 11u && s.nearest_distance == 2.25f);
    CHECK(s.runner_up_case_id == 12u && s.runner_up_distance == 7.5f);
    /* the enum values on the wire are the core's */
    CHECK((int)ASE_PICK_SOURCE_SIGNATURE == (int)RAC_PICK_SIGNATURE &&
          (int)ASE_PICK_SOURCE_UNMATCHED == (int)RAC_PICK_UNMATCHED &&
          (int)ASE_PICK_SOURCE_PREDICTION == (int)RAC_PICK_PREDICTION);

    sf_port q = p;
    q.wakeup_error_us = NAN; /* lockstep: no tick */
    sf_ctrl_status(&g_loop, &q, &s);
    CHECK(isnan(s.wakeup_error_us));

    /* CTRL_STATUS: the same values */
    cmd_status_in in;
    memset(&in, 0xA5, sizeof in);
    sf_can_status(&g_loop, &p, &in);
    CHECK(in.mode == s.mode && in.id_state == s.id_state && in.case_id == s.case_id);
    CHECK(in.deadline_misses == 7u && in.step_time_us == 12.5);
}

static void test_heartbeat(void)
{
    setup();
    sf_heartbeat hb;
    sf_heartbeat_fill(&g_loop, &hb);
    CHECK(hb.custom_mode == (uint32_t)RAC_MODE_OFF);
    CHECK(hb.base_mode == (uint8_t)MAV_MODE_FLAG_CUSTOM_MODE_ENABLED); /* not armed */
    CHECK(hb.system_status == (uint8_t)MAV_STATE_STANDBY && hb.health == 0u);

    rac_engage(&g_c, true); /* the report follows at once: ARMED */
    sf_heartbeat_fill(&g_loop, &hb);
    CHECK(hb.custom_mode == (uint32_t)RAC_MODE_ARMED);
    CHECK(hb.base_mode ==
          (uint8_t)(MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | MAV_MODE_FLAG_SAFETY_ARMED));
    CHECK(hb.system_status == (uint8_t)MAV_STATE_ACTIVE);

    /* errors seen: the health bits, the state unchanged */
    g_loop.guard.n.crc_errors = 1u;
    sf_heartbeat_fill(&g_loop, &hb);
    CHECK(hb.health == CMD_HEALTH_CRC_SEEN && hb.system_status == (uint8_t)MAV_STATE_ACTIVE);
    g_loop.guard.n.counter_errors = 2u;
    sf_heartbeat_fill(&g_loop, &hb);
    CHECK(hb.health == (CMD_HEALTH_CRC_SEEN | CMD_HEALTH_COUNTER_SEEN));

    /* the control step's timeouts raise its fault (the core then in FAULT too) */
    step_on(1u);
    CHECK(!cs_timeout(&g_loop)); /* the first timeout: not yet a fault */
    sf_heartbeat_fill(&g_loop, &hb);
    CHECK(hb.health == (CMD_HEALTH_SENSOR_TIMEOUT | CMD_HEALTH_CRC_SEEN |
                        CMD_HEALTH_COUNTER_SEEN));
    CHECK(hb.system_status == (uint8_t)MAV_STATE_ACTIVE);
    CHECK(cs_timeout(&g_loop));
    sf_heartbeat_fill(&g_loop, &hb);
    CHECK(hb.health == (CMD_HEALTH_FAULT | CMD_HEALTH_SENSOR_TIMEOUT | CMD_HEALTH_CRC_SEEN |
                        CMD_HEALTH_COUNTER_SEEN));
    CHECK(hb.system_status == (uint8_t)MAV_STATE_CRITICAL);
    CHECK(hb.custom_mode == (uint32_t)RAC_MODE_FAULT);

    /* the control step's fault alone (the core not faulted) is critical too */
    g_c.rep.mode = RAC_MODE_ACTIVE;
    sf_heartbeat_fill(&g_loop, &hb);
    CHECK(hb.system_status == (uint8_t)MAV_STATE_CRITICAL);
    /* ... and the core's alone */
    g_loop.fault = false;
    g_c.rep.mode = RAC_MODE_FAULT;
    sf_heartbeat_fill(&g_loop, &hb);
    CHECK(hb.system_status == (uint8_t)MAV_STATE_CRITICAL);
    CHECK((hb.base_mode & MAV_MODE_FLAG_SAFETY_ARMED) != 0u);
    g_c.rep.mode = RAC_MODE_ACTIVE;
    sf_heartbeat_fill(&g_loop, &hb);
    CHECK(hb.system_status == (uint8_t)MAV_STATE_ACTIVE);
}

int main(void)
{
    test_ctrl_status();
    test_heartbeat();
    return test_report("test_status_fill");
}
