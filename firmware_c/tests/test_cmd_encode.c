/* test_cmd_encode.c - SURFACE_CMD / CTRL_STATUS / CTRL_HEARTBEAT: decoded back with the
   generated unpack, clipping, echo counter, rolling counters and CRC. */
#include <math.h>
#include <string.h>

#include "ase_hil_can.h"
#include "cmd_encode.h"
#include "crc8.h"
#include "test_util.h"

/* The 12-bit signed fields: sign-extend what the generated unpack returns. */
static double surf(int16_t raw)
{
    int32_t v = raw & 0x0FFF;
    if (v >= 0x800) {
        v -= 0x1000;
    }
    return (double)v * 0.0125;
}

static void test_surface(void)
{
    link_can_frame f;
    struct ase_hil_can_surface_cmd_t m;
    const double u[4] = {1.0, -2.5, 0.0125, -25.6};

    CHECK(cmd_surface(&f, u, 0x1234u) == 0u);
    CHECK(f.id == ASE_HIL_CAN_SURFACE_CMD_FRAME_ID && f.len == 8u);
    CHECK(f.data[7] == crc8_can_frame(f.id, f.data));
    CHECK(ase_hil_can_surface_cmd_unpack(&m, f.data, 8) == 0);
    CHECK(m.echo_counter == 0x34u); /* low byte of the sample counter */
    CHECK_NEAR(surf(m.ail_cmd), 1.0, 1e-12);
    CHECK_NEAR(surf(m.tef_cmd), -2.5, 1e-12);
    CHECK_NEAR(surf(m.ilef_cmd), 0.0125, 1e-12);
    CHECK_NEAR(surf(m.olef_cmd), -25.6, 1e-12);

    /* clipping to the DBC range, NaN/Inf to neutral */
    const double big[4] = {100.0, -100.0, (double)NAN, (double)INFINITY};
    CHECK(cmd_surface(&f, big, 0xFFu) == 0xFu);
    CHECK(ase_hil_can_surface_cmd_unpack(&m, f.data, 8) == 0);
    CHECK_NEAR(surf(m.ail_cmd), CMD_SURFACE_MAX_DEG, 1e-12);
    CHECK_NEAR(surf(m.tef_cmd), CMD_SURFACE_MIN_DEG, 1e-12);
    CHECK(surf(m.ilef_cmd) == 0.0 && surf(m.olef_cmd) == 0.0);
    CHECK(m.echo_counter == 0xFFu);
    CHECK(f.data[7] == crc8_can_frame(f.id, f.data));
    /* only the offending surfaces are flagged */
    const double one[4] = {0.0, 26.0, 0.0, 0.0};
    CHECK(cmd_surface(&f, one, 0) == 0x2u);

    /* the clip limits are the generated codec's physical range */
    CHECK(ase_hil_can_surface_cmd_ail_cmd_is_in_phys_range(CMD_SURFACE_MAX_DEG));
    CHECK(ase_hil_can_surface_cmd_ail_cmd_is_in_phys_range(CMD_SURFACE_MIN_DEG));
    CHECK(!ase_hil_can_surface_cmd_ail_cmd_is_in_phys_range(CMD_SURFACE_MAX_DEG + 0.0125));
    CHECK(!ase_hil_can_surface_cmd_ail_cmd_is_in_phys_range(CMD_SURFACE_MIN_DEG - 0.0125));

    bool clipped;
    CHECK(cmd_clip_deg(3.0, &clipped) == 3.0 && !clipped);
    CHECK(cmd_clip_deg(-30.0, &clipped) == CMD_SURFACE_MIN_DEG && clipped);
    CHECK(cmd_clip_deg((double)NAN, &clipped) == 0.0 && clipped);

    /* every value of the range round-trips to within half a bit */
    for (int raw = -2048; raw <= 2047; raw += 7) {
        const double want = raw * 0.0125;
        const double v[4] = {want, want, want, want};
        (void)cmd_surface(&f, v, 0);
        (void)ase_hil_can_surface_cmd_unpack(&m, f.data, 8);
        CHECK_NEAR(surf(m.ail_cmd), want, 1e-9);
        CHECK_NEAR(surf(m.olef_cmd), want, 1e-9);
    }
}

static void test_status(void)
{
    cmd_encoder e;
    link_can_frame f;
    struct ase_hil_can_ctrl_status_t m;
    cmd_init(&e);

    const cmd_status_in in = {3u, 2u, 42u, 7u, 12.34};
    cmd_status(&e, &f, &in);
    CHECK(f.id == ASE_HIL_CAN_CTRL_STATUS_FRAME_ID && f.len == 8u);
    CHECK(f.data[7] == crc8_can_frame(f.id, f.data));
    CHECK(ase_hil_can_ctrl_status_unpack(&m, f.data, 8) == 0);
    CHECK(m.mode == 3u && m.id_state == 2u && m.case_id == 42u && m.deadline_misses == 7u);
    CHECK_NEAR(ase_hil_can_ctrl_status_step_time_decode(m.step_time), 12.3, 1e-9);
    CHECK(m.status_counter == 0u);

    /* saturation of the narrow wire fields */
    const cmd_status_in sat = {20u, 99u, 1u, 100000u, 1e9};
    cmd_status(&e, &f, &sat);
    (void)ase_hil_can_ctrl_status_unpack(&m, f.data, 8);
    CHECK(m.mode == 15u && m.id_state == 15u && m.deadline_misses == 65535u);
    CHECK(m.step_time == 65535u && m.status_counter == 1u);
    const cmd_status_in neg = {0u, 0u, 0u, 0u, -5.0};
    cmd_status(&e, &f, &neg);
    (void)ase_hil_can_ctrl_status_unpack(&m, f.data, 8);
    CHECK(m.step_time == 0u);

    /* the rolling counter wraps at 256 */
    for (int i = 0; i < 256; ++i) {
        cmd_status(&e, &f, &in);
    }
    (void)ase_hil_can_ctrl_status_unpack(&m, f.data, 8);
    CHECK(m.status_counter == 2u); /* 3 + 256 frames sent, counter = 258 mod 256 */
}

static void test_heartbeat(void)
{
    cmd_encoder e;
    link_can_frame f;
    struct ase_hil_can_ctrl_heartbeat_t m;
    cmd_init(&e);

    cmd_heartbeat(&e, &f, 123456789u, 1u, CMD_HEALTH_FAULT | CMD_HEALTH_CRC_SEEN);
    CHECK(f.id == ASE_HIL_CAN_CTRL_HEARTBEAT_FRAME_ID && f.len == 8u);
    CHECK(f.data[7] == crc8_can_frame(f.id, f.data));
    CHECK(ase_hil_can_ctrl_heartbeat_unpack(&m, f.data, 8) == 0);
    CHECK(m.uptime_ms == 123456789u && m.node_id == 1u && m.health == 0x05u);
    CHECK(m.heartbeat_counter == 0u);
    cmd_heartbeat(&e, &f, 1u, 1u, 0);
    (void)ase_hil_can_ctrl_heartbeat_unpack(&m, f.data, 8);
    CHECK(m.heartbeat_counter == 1u && m.health == 0u);
    /* independent of the status counter */
    CHECK(e.status_counter == 0u);
    e.heartbeat_counter = 255u;
    cmd_heartbeat(&e, &f, 1u, 1u, 0);
    (void)ase_hil_can_ctrl_heartbeat_unpack(&m, f.data, 8);
    CHECK(m.heartbeat_counter == 255u && e.heartbeat_counter == 0u);
}

/* The health bits both ports put in CTRL_HEARTBEAT, and the engage rule of the dialect. */
static void test_health_and_engage(void)
{
    CHECK(cmd_health(false, false, 0u, 0u) == 0u);
    CHECK(cmd_health(true, false, 0u, 0u) == CMD_HEALTH_FAULT);
    CHECK(cmd_health(false, true, 0u, 0u) == CMD_HEALTH_SENSOR_TIMEOUT);
    CHECK(cmd_health(false, false, 3u, 0u) == CMD_HEALTH_CRC_SEEN);
    CHECK(cmd_health(true, true, 1u, 9u) ==
          (CMD_HEALTH_FAULT | CMD_HEALTH_SENSOR_TIMEOUT | CMD_HEALTH_CRC_SEEN |
           CMD_HEALTH_COUNTER_SEEN));
    bool on = false;
    CHECK(link_engage_param(1.0f, &on) && on);
    CHECK(link_engage_param(0.0f, &on) && !on);
    on = true;
    CHECK(!link_engage_param(0.5f, &on) && !link_engage_param(2.0f, &on) &&
          !link_engage_param(NAN, &on) && on); /* refused: nothing written */
}

int main(void)
{
    test_surface();
    test_status();
    test_heartbeat();
    test_health_and_engage();
    return test_report("test_cmd_encode");
}
