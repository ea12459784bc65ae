/* test_frame_guard.c - every rejection path of the sensor frame guard, counter wrap,
   TIP+FUS assembly, faulted samples and the MAVLink-lane value checks. */
#include <math.h>
#include <string.h>

#include "ase_hil_can.h"
#include "crc8.h"
#include "frame_guard.h"
#include "test_util.h"

static link_can_frame tip(uint16_t counter, double le, double te, uint8_t valid)
{
    struct ase_hil_can_sensor_tip_t m;
    link_can_frame f;
    (void)ase_hil_can_sensor_tip_init(&m);
    m.tip_accel_le = ase_hil_can_sensor_tip_tip_accel_le_encode(le);
    m.tip_accel_te = ase_hil_can_sensor_tip_tip_accel_te_encode(te);
    m.sample_counter = counter;
    m.sensor_valid = valid;
    memset(&f, 0, sizeof f);
    (void)ase_hil_can_sensor_tip_pack(f.data, &m, 8);
    f.id = ASE_HIL_CAN_SENSOR_TIP_FRAME_ID;
    f.len = 8;
    f.data[7] = crc8_can_frame(f.id, f.data);
    return f;
}

static link_can_frame fus(uint16_t counter, double roll, double yaw, uint8_t valid)
{
    struct ase_hil_can_sensor_fus_t m;
    link_can_frame f;
    (void)ase_hil_can_sensor_fus_init(&m);
    m.fus_roll = ase_hil_can_sensor_fus_fus_roll_encode(roll);
    m.fus_yaw = ase_hil_can_sensor_fus_fus_yaw_encode(yaw);
    m.sample_counter = counter;
    m.sensor_valid = valid;
    memset(&f, 0, sizeof f);
    (void)ase_hil_can_sensor_fus_pack(f.data, &m, 8);
    f.id = ASE_HIL_CAN_SENSOR_FUS_FRAME_ID;
    f.len = 8;
    f.data[7] = crc8_can_frame(f.id, f.data);
    return f;
}

/* Feed a good TIP+FUS pair; return the result of the second frame. */
static fg_result pair(fg_state *s, uint16_t k, link_sample *out)
{
    link_can_frame a = tip(k, 0.1, 0.2, 3);
    link_can_frame b = fus(k, 1.0, 2.0, 3);
    if (fg_can_frame(s, &a, out) != FG_NONE) {
        return FG_DROPPED;
    }
    return fg_can_frame(s, &b, out);
}

static void test_classify(void)
{
    uint32_t gap;
    CHECK(fg_classify(10, 11, 16, &gap) == FG_FRESH_NEXT && gap == 0);
    CHECK(fg_classify(10, 10, 16, &gap) == FG_FRESH_REPEATED);
    CHECK(fg_classify(10, 9, 16, &gap) == FG_FRESH_STALE);
    CHECK(fg_classify(10, 14, 16, &gap) == FG_FRESH_SKIPPED && gap == 3);
    /* wrap */
    CHECK(fg_classify(65535, 0, 16, &gap) == FG_FRESH_NEXT);
    CHECK(fg_classify(65534, 1, 16, &gap) == FG_FRESH_SKIPPED && gap == 2);
    CHECK(fg_classify(0, 65535, 16, &gap) == FG_FRESH_STALE);
    /* half-range boundary: up to 0x7FFF ahead is ahead, 0x8000 is behind */
    CHECK(fg_classify(0, 0x7FFF, 16, &gap) == FG_FRESH_SKIPPED && gap == 0x7FFE);
    CHECK(fg_classify(0, 0x8000, 16, &gap) == FG_FRESH_STALE);
    /* 16-bit classification ignores bits above 16 */
    CHECK(fg_classify(0x1FFFF, 0x20000, 16, &gap) == FG_FRESH_NEXT);
    /* 32 bit */
    CHECK(fg_classify(0xFFFFFFFFu, 0, 32, &gap) == FG_FRESH_NEXT);
    CHECK(fg_classify(0, 0xFFFFFFFFu, 32, &gap) == FG_FRESH_STALE);
    CHECK(fg_classify(5, 0x80000004u, 32, &gap) == FG_FRESH_SKIPPED);
    CHECK(fg_classify(5, 0x80000005u, 32, &gap) == FG_FRESH_STALE);
    CHECK(fg_used_mask(0) == 0x0 && fg_used_mask(2) == 0x3 && fg_used_mask(4) == 0xF &&
          fg_used_mask(9) == 0xF);
}

static void test_good_pair(void)
{
    fg_state s;
    link_sample out;
    fg_init(&s, 0xF);
    link_can_frame a = tip(40000, 1.234, -0.5, 3);
    link_can_frame b = fus(40000, 10.005, -3.0, 3);
    CHECK(fg_can_frame(&s, &a, &out) == FG_NONE);
    CHECK(fg_can_frame(&s, &b, &out) == FG_SAMPLE); /* the first counter is taken as is */
    CHECK(out.counter == 40000u && out.gap == 0u && out.valid == 0xF);
    CHECK_NEAR(out.y[LINK_Y_TIP_LE], 1.234, 1e-9);
    CHECK_NEAR(out.y[LINK_Y_TIP_TE], -0.5, 1e-9);
    CHECK_NEAR(out.y[LINK_Y_FUS_ROLL], 10.005, 1e-9);
    CHECK_NEAR(out.y[LINK_Y_FUS_YAW], -3.0, 1e-9);
    CHECK(s.n.accepted == 1u);

    /* FUS before TIP works too, consecutive: no gap */
    a = tip(40001, 0.0, 0.0, 3);
    b = fus(40001, 0.0, 0.0, 3);
    CHECK(fg_can_frame(&s, &b, &out) == FG_NONE);
    CHECK(fg_can_frame(&s, &a, &out) == FG_SAMPLE);
    CHECK(out.counter == 40001u && out.gap == 0u);

    /* extremes of the wire range decode in range */
    a = tip(40002, -32.768, 32.767, 3);
    b = fus(40002, -163.84, 163.835, 3);
    CHECK(fg_can_frame(&s, &a, &out) == FG_NONE);
    CHECK(fg_can_frame(&s, &b, &out) == FG_SAMPLE);
    CHECK_NEAR(out.y[LINK_Y_TIP_LE], -32.768, 1e-9);
    CHECK_NEAR(out.y[LINK_Y_FUS_YAW], 163.835, 1e-9);
    CHECK(s.n.crc_errors == 0 && s.n.counter_errors == 0 && s.n.rx_errors == 0);
}

static void test_counters(void)
{
    fg_state s;
    link_sample out;
    fg_init(&s, 0x3);
    CHECK(pair(&s, 100, &out) == FG_SAMPLE);

    /* skipped: accepted, gap counted once */
    CHECK(pair(&s, 103, &out) == FG_SAMPLE);
    CHECK(out.gap == 2u && s.n.skipped == 1u && s.n.skipped_samples == 2u);
    CHECK(s.n.counter_errors == 1u);

    /* repeated: the TIP of the last sample again */
    link_can_frame a = tip(103, 0, 0, 3);
    CHECK(fg_can_frame(&s, &a, &out) == FG_DROPPED && s.reason == FG_R_REPEATED);
    CHECK(s.n.repeated == 1u && s.n.counter_errors == 2u);

    /* stale */
    link_can_frame b = fus(90, 0, 0, 3);
    CHECK(fg_can_frame(&s, &b, &out) == FG_DROPPED && s.reason == FG_R_STALE);
    CHECK(s.n.stale == 1u && s.n.counter_errors == 3u);

    /* a stale frame does not disturb a waiting half */
    a = tip(104, 0, 0, 3);
    CHECK(fg_can_frame(&s, &a, &out) == FG_NONE);
    b = fus(50, 0, 0, 3);
    CHECK(fg_can_frame(&s, &b, &out) == FG_DROPPED);
    b = fus(104, 0, 0, 3);
    CHECK(fg_can_frame(&s, &b, &out) == FG_SAMPLE && out.counter == 104u);

    /* duplicate of a waiting half */
    a = tip(105, 0.5, 0, 3);
    CHECK(fg_can_frame(&s, &a, &out) == FG_NONE);
    a = tip(105, 0.9, 0, 3);
    CHECK(fg_can_frame(&s, &a, &out) == FG_DROPPED && s.reason == FG_R_REPEATED);
    b = fus(105, 0, 0, 3);
    CHECK(fg_can_frame(&s, &b, &out) == FG_SAMPLE);
    CHECK_NEAR(out.y[LINK_Y_TIP_LE], 0.5, 1e-9); /* the first copy was kept */

    /* incomplete: a TIP whose FUS never came is replaced by the next TIP */
    a = tip(106, 0, 0, 3);
    CHECK(fg_can_frame(&s, &a, &out) == FG_NONE);
    a = tip(107, 0, 0, 3);
    CHECK(fg_can_frame(&s, &a, &out) == FG_NONE && s.n.incomplete == 1u);
    b = fus(107, 0, 0, 3);
    CHECK(fg_can_frame(&s, &b, &out) == FG_SAMPLE && out.counter == 107u && out.gap == 1u);
}

static void test_wrap(void)
{
    fg_state s;
    link_sample out;
    fg_init(&s, 0x3);
    CHECK(pair(&s, 65534, &out) == FG_SAMPLE);
    CHECK(pair(&s, 65535, &out) == FG_SAMPLE && out.gap == 0u);
    CHECK(pair(&s, 0, &out) == FG_SAMPLE && out.gap == 0u && out.counter == 0u);
    CHECK(pair(&s, 1, &out) == FG_SAMPLE && out.gap == 0u);
    CHECK(s.n.counter_errors == 0u);
    /* 65535 after 1 is behind, not 65534 ahead */
    link_can_frame a = tip(65535, 0, 0, 3);
    CHECK(fg_can_frame(&s, &a, &out) == FG_DROPPED && s.reason == FG_R_STALE);
    /* a skip across the wrap */
    fg_init(&s, 0x3);
    CHECK(pair(&s, 65533, &out) == FG_SAMPLE);
    CHECK(pair(&s, 2, &out) == FG_SAMPLE && out.gap == 4u);
}

static void test_crc_and_length(void)
{
    fg_state s;
    link_sample out;
    fg_init(&s, 0x3);
    CHECK(pair(&s, 10, &out) == FG_SAMPLE);

    /* bad CRC on TIP, good FUS of the same sample: faulted sample 11, answerable */
    link_can_frame a = tip(11, 0, 0, 3);
    a.data[7] ^= 0x01;
    CHECK(fg_can_frame(&s, &a, &out) == FG_DROPPED && s.reason == FG_R_CRC);
    CHECK(s.n.crc_errors == 1u);
    link_can_frame b = fus(11, 0, 0, 3);
    CHECK(fg_can_frame(&s, &b, &out) == FG_FAULTED && out.counter == 11u);
    CHECK(s.reason == FG_R_CRC && s.n.faulted == 1u);
    /* and 11 is now taken: its TIP retransmitted would be repeated */
    a = tip(11, 0, 0, 3);
    CHECK(fg_can_frame(&s, &a, &out) == FG_DROPPED && s.reason == FG_R_REPEATED);

    /* good TIP waiting, then a corrupted FUS (payload bit flip): faulted at once */
    a = tip(12, 0, 0, 3);
    CHECK(fg_can_frame(&s, &a, &out) == FG_NONE);
    b = fus(12, 0, 0, 3);
    b.data[2] ^= 0x40;
    CHECK(fg_can_frame(&s, &b, &out) == FG_FAULTED && out.counter == 12u);
    CHECK(s.n.crc_errors == 2u);

    /* CRC computed for another id: a frame cannot masquerade as another id */
    b = fus(13, 0, 0, 3);
    b.data[7] = crc8_can_frame(0x101u, b.data);
    CHECK(fg_can_frame(&s, &b, &out) == FG_DROPPED && s.n.crc_errors == 3u);
    /* both halves bad: nothing to answer; the corrupt mark is cleared by the next pair */
    a = tip(13, 0, 0, 3);
    a.data[0] ^= 1;
    CHECK(fg_can_frame(&s, &a, &out) == FG_DROPPED && s.n.crc_errors == 4u);
    CHECK(pair(&s, 14, &out) == FG_SAMPLE && out.gap == 1u);
    a = tip(15, 0, 0, 3);
    CHECK(fg_can_frame(&s, &a, &out) == FG_NONE); /* no stale corrupt mark */

    /* wrong length on a sensor id, partner waiting: faulted, counted as rx error */
    fg_init(&s, 0x3);
    a = tip(20, 0, 0, 3);
    CHECK(fg_can_frame(&s, &a, &out) == FG_NONE);
    b = fus(20, 0, 0, 3);
    b.len = 7;
    CHECK(fg_can_frame(&s, &b, &out) == FG_FAULTED && s.reason == FG_R_LENGTH);
    CHECK(s.n.bad_length == 1u && s.n.rx_errors == 1u && s.n.crc_errors == 0u);
    b.len = 0;
    CHECK(fg_can_frame(&s, &b, &out) == FG_DROPPED && s.n.bad_length == 2u);
    /* ... and the length-corrupt mark faults the next good TIP */
    a = tip(21, 0, 0, 3);
    CHECK(fg_can_frame(&s, &a, &out) == FG_FAULTED && s.reason == FG_R_LENGTH);
}

static void test_foreign_frames(void)
{
    fg_state s;
    link_sample out;
    link_can_frame f = tip(1, 0, 0, 3);
    fg_init(&s, 0x3);

    f.id = 0x200u;
    CHECK(fg_can_frame(&s, &f, &out) == FG_DROPPED && s.reason == FG_R_UNKNOWN_ID);
    f.id = 0x101u | LINK_CAN_EFF_FLAG;
    CHECK(fg_can_frame(&s, &f, &out) == FG_DROPPED && s.reason == FG_R_UNKNOWN_ID);
    f.id = 0x101u | LINK_CAN_RTR_FLAG;
    CHECK(fg_can_frame(&s, &f, &out) == FG_DROPPED && s.reason == FG_R_UNKNOWN_ID);
    CHECK(s.n.unknown_id == 3u && s.n.rx_errors == 3u);
    f.id = LINK_CAN_ERR_FLAG | 0x004u; /* controller problem */
    CHECK(fg_can_frame(&s, &f, &out) == FG_DROPPED && s.reason == FG_R_ERROR_FRAME);
    CHECK(s.n.error_frames == 1u && s.n.rx_errors == 4u);
    /* a frame we send ourselves (echo) is foreign too */
    f.id = 0x110u;
    CHECK(fg_can_frame(&s, &f, &out) == FG_DROPPED && s.n.unknown_id == 4u);
    /* none of these disturbed the stream */
    CHECK(pair(&s, 1, &out) == FG_SAMPLE);
    CHECK(s.n.crc_errors == 0u && s.n.counter_errors == 0u);
}

static void test_validity_flags(void)
{
    fg_state s;
    link_sample out;
    fg_init(&s, fg_used_mask(2));
    link_can_frame a = tip(1, 0.3, 0.4, 0x1); /* TE flagged invalid */
    link_can_frame b = fus(1, 0, 0, 0x0);     /* unused sensors invalid: fine */
    CHECK(fg_can_frame(&s, &a, &out) == FG_NONE);
    CHECK(fg_can_frame(&s, &b, &out) == FG_FAULTED && s.reason == FG_R_INVALID);
    CHECK(s.n.sensor_invalid == 1u && s.n.rx_errors == 0u && out.valid == 0x1);
    a = tip(2, 0.3, 0.4, 0x3);
    b = fus(2, 0, 0, 0x0);
    CHECK(fg_can_frame(&s, &a, &out) == FG_NONE);
    CHECK(fg_can_frame(&s, &b, &out) == FG_SAMPLE);

    /* p = 4: the fuselage flags matter */
    fg_init(&s, fg_used_mask(4));
    a = tip(1, 0, 0, 0x3);
    b = fus(1, 0, 0, 0x1);
    CHECK(fg_can_frame(&s, &a, &out) == FG_NONE);
    CHECK(fg_can_frame(&s, &b, &out) == FG_FAULTED && s.reason == FG_R_INVALID);
    CHECK(out.valid == 0x7);
}

static link_sample mav(uint32_t k, double le, double te, double roll, double yaw)
{
    link_sample s;
    memset(&s, 0, sizeof s);
    s.counter = k;
    s.y[0] = le;
    s.y[1] = te;
    s.y[2] = roll;
    s.y[3] = yaw;
    s.valid = 0xF;
    return s;
}

static void test_mavlink_lane(void)
{
    fg_state s;
    link_sample in, out;
    fg_init(&s, fg_used_mask(2));

    in = mav(5, 0.1, 0.2, 3.0, 4.0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_SAMPLE && out.counter == 5u);
    CHECK_NEAR(out.y[2], 3.0, 0);

    in = mav(6, (double)NAN, 0.2, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_FAULTED && s.reason == FG_R_VALUE);
    CHECK(s.n.bad_value == 1u && s.n.rx_errors == 1u && out.y[0] == 0.0);
    in = mav(7, 0.1, (double)INFINITY, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_FAULTED && s.n.bad_value == 2u);
    in = mav(8, 40.0, 0, 0, 0); /* beyond the +-32.768 g wire range */
    CHECK(fg_mav_sample(&s, &in, &out) == FG_FAULTED && s.n.bad_value == 3u);
    /* one sample with two bad values counts once */
    in = mav(9, (double)NAN, (double)NAN, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_FAULTED && s.n.bad_value == 4u);
    /* NaN in an unused sensor: sample good, the NaN never leaks out */
    in = mav(10, 0.1, 0.2, (double)NAN, 500.0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_SAMPLE);
    CHECK(out.y[2] == 0.0 && out.y[3] == 0.0);
    /* used sensor flagged invalid */
    in = mav(11, 0.1, 0.2, 0, 0);
    in.valid = 0x2;
    CHECK(fg_mav_sample(&s, &in, &out) == FG_FAULTED && s.reason == FG_R_INVALID);
    /* counters */
    in = mav(11, 0.1, 0.2, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_DROPPED && s.reason == FG_R_REPEATED);
    in = mav(3, 0.1, 0.2, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_DROPPED && s.reason == FG_R_STALE);
    in = mav(20, 0.1, 0.2, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_SAMPLE && out.gap == 8u);
    CHECK(s.n.counter_errors == 3u);
    /* 32-bit wrap; 16-bit wrap is not a wrap on this lane */
    fg_init(&s, 0x3);
    in = mav(0xFFFFFFFFu, 0, 0, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_SAMPLE);
    in = mav(0, 0, 0, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_SAMPLE && out.gap == 0u);
    in = mav(200, 0, 0, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_SAMPLE && out.gap == 199u);
    fg_init(&s, 0x3);
    in = mav(65535, 0, 0, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_SAMPLE);
    in = mav(0, 0, 0, 0, 0); /* the next sample on a 16-bit lane; far behind on this one */
    CHECK(fg_mav_sample(&s, &in, &out) == FG_DROPPED && s.reason == FG_R_JUMP);

    /* p = 4: fuselage range checked (+-163.84 deg) */
    fg_init(&s, fg_used_mask(4));
    in = mav(1, 0, 0, 170.0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_FAULTED && s.reason == FG_R_VALUE);
    in = mav(2, 0, 0, 163.0, -163.0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_SAMPLE);
}

/* One forged frame with a counter far ahead (the attack: sample = 2^31 - 5) must not make
   the genuine frames after it stale; a real jump (the sender restarted) is adopted after
   FG_JUMP_CONFIRM consecutive samples. */
static void test_counter_jump(void)
{
    fg_state s;
    link_sample in, out;
    uint32_t k;
    fg_init(&s, 0x3);
    for (k = 0; k < 10u; k++) {
        in = mav(k, 0.1, 0.2, 0, 0);
        CHECK(fg_mav_sample(&s, &in, &out) == FG_SAMPLE);
    }
    in = mav(0x7FFFFFFBu, 5.0, 5.0, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_DROPPED && s.reason == FG_R_JUMP);
    CHECK(s.n.jump_held == 1u && s.n.counter_errors == 1u && s.n.resyncs == 0u);
    for (k = 10; k < 20u; k++) { /* the genuine frames keep flowing */
        in = mav(k, 0.1, 0.2, 0, 0);
        CHECK(fg_mav_sample(&s, &in, &out) == FG_SAMPLE && out.counter == k && out.gap == 0u);
    }
    CHECK(s.n.stale == 0u && s.n.accepted == 20u && s.n.counter_errors == 1u);
    /* the window: 256 ahead is a gap, 257 ahead is held; 256 behind stale, 257 a jump */
    in = mav(19u + FG_JUMP_WINDOW, 0, 0, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_SAMPLE && out.gap == FG_JUMP_WINDOW - 1u);
    k = 19u + FG_JUMP_WINDOW;
    in = mav(k + FG_JUMP_WINDOW + 1u, 0, 0, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_DROPPED && s.reason == FG_R_JUMP);
    in = mav(k - FG_JUMP_WINDOW, 0, 0, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_DROPPED && s.reason == FG_R_STALE);
    in = mav(k - FG_JUMP_WINDOW - 1u, 0, 0, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_DROPPED && s.reason == FG_R_JUMP);
    /* the sender restarts at 0: two samples held, the third continues them and is taken */
    in = mav(0, 0.1, 0.2, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_DROPPED && s.reason == FG_R_JUMP);
    in = mav(1, 0.1, 0.2, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_DROPPED && s.reason == FG_R_JUMP);
    in = mav(2, 0.1, 0.2, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_SAMPLE && out.counter == 2u && out.gap == 0u);
    CHECK(s.n.resyncs == 1u);
    in = mav(3, 0.1, 0.2, 0, 0);
    CHECK(fg_mav_sample(&s, &in, &out) == FG_SAMPLE && out.gap == 0u);

    /* CAN: a forged TIP far ahead is held, the genuine pairs go on; both halves of a
       restarted sender's samples count as one candidate each */
    fg_init(&s, 0x3);
    CHECK(pair(&s, 5000, &out) == FG_SAMPLE);
    link_can_frame a = tip(40000, 5.0, 5.0, 3);
    CHECK(fg_can_frame(&s, &a, &out) == FG_DROPPED && s.reason == FG_R_JUMP);
    CHECK(pair(&s, 5001, &out) == FG_SAMPLE && out.counter == 5001u && out.gap == 0u);
    CHECK(pair(&s, 7, &out) == FG_DROPPED && pair(&s, 8, &out) == FG_DROPPED);
    CHECK(pair(&s, 9, &out) == FG_SAMPLE && out.counter == 9u && s.n.resyncs == 1u);
    CHECK(pair(&s, 10, &out) == FG_SAMPLE && out.gap == 0u);
}

static void test_timeouts(void)
{
    fg_state s;
    fg_init(&s, 0x3);
    fg_sensor_timeout(&s);
    fg_sensor_timeout(&s);
    CHECK(s.n.sensor_timeouts == 2u);
}

int main(void)
{
    test_classify();
    test_good_pair();
    test_counters();
    test_wrap();
    test_crc_and_length();
    test_foreign_frames();
    test_validity_flags();
    test_mavlink_lane();
    test_counter_jump();
    test_timeouts();
    return test_report("test_frame_guard");
}
