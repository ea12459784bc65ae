/*
 * test_fw_app.c - the flight image's application (fw_app.c, fw_mav.c) on the host with the
 * real core and fake board I/O: per period CTRL_STATUS then SURFACE_CMD with the sample's
 * counter; a missing sample is a sensor timeout, and FW_TIMEOUT_FAULT_PERIODS of them the
 * input fault (held data, the core fading out, FAULT and SENSOR_TIMEOUT in the heartbeat's
 * health); nothing counts as a timeout before the plant is heard; CAN controller errors
 * counted as error frames; deadline misses; refused sends counted; the periodic messages'
 * rates; the MAVLink engage command (accepted, denied, COMMAND_INT, other targets),
 * unknown and corrupt messages.
 */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "ase_hil_can.h"
#include "crc8.h"
#include "fw_app.h"
#include "fw_config.h"
#include "rac/rac_controller.h"
#include "rac_design_table.h"
#include "sign_frame.h"
#include "test_util.h"

static rac_controller g_c;
static fw_app g_a;
static link_can_frame g_sent[16];
static unsigned g_n_sent;
static unsigned g_can_heartbeats;
static uint8_t g_last_health;
static bool g_can_refuse;
static uint8_t g_mav[4096];
static size_t g_n_mav;

static bool fake_can_send(void *ctx, const link_can_frame *f)
{
    (void)ctx;
    if (g_can_refuse) {
        return false;
    }
    if (f->id == ASE_HIL_CAN_CTRL_HEARTBEAT_FRAME_ID) {
        struct ase_hil_can_ctrl_heartbeat_t h;
        CHECK(ase_hil_can_ctrl_heartbeat_unpack(&h, f->data, 8) == 0);
        g_last_health = h.health;
        g_can_heartbeats++;
        return true;
    }
    if (g_n_sent < 16u) {
        g_sent[g_n_sent++] = *f;
    }
    return true;
}

static bool fake_mav_write(void *ctx, const uint8_t *buf, size_t len)
{
    (void)ctx;
    if (len > sizeof g_mav - g_n_mav) {
        return false;
    }
    memcpy(&g_mav[g_n_mav], buf, len);
    g_n_mav += len;
    return true;
}

static uint32_t g_cycles;
static uint32_t fake_cycles(void *ctx)
{
    (void)ctx;
    g_cycles += 4000u; /* 10 us at 400 MHz per call pair */
    return g_cycles;
}

static const fw_io k_io = {NULL, fake_can_send, fake_mav_write, fake_cycles, 400000000u};

static link_can_frame tip(uint16_t counter, double le, double te)
{
    struct ase_hil_can_sensor_tip_t m;
    link_can_frame f;
    (void)ase_hil_can_sensor_tip_init(&m);
    m.tip_accel_le = ase_hil_can_sensor_tip_tip_accel_le_encode(le);
    m.tip_accel_te = ase_hil_can_sensor_tip_tip_accel_te_encode(te);
    m.sample_counter = counter;
    m.sensor_valid = 3u;
    memset(&f, 0, sizeof f);
    (void)ase_hil_can_sensor_tip_pack(f.data, &m, 8);
    f.id = ASE_HIL_CAN_SENSOR_TIP_FRAME_ID;
    f.len = 8u;
    f.data[7] = crc8_can_frame(f.id, f.data);
    return f;
}

static link_can_frame fus(uint16_t counter)
{
    struct ase_hil_can_sensor_fus_t m;
    link_can_frame f;
    (void)ase_hil_can_sensor_fus_init(&m);
    m.sample_counter = counter;
    m.sensor_valid = 3u;
    memset(&f, 0, sizeof f);
    (void)ase_hil_can_sensor_fus_pack(f.data, &m, 8);
    f.id = ASE_HIL_CAN_SENSOR_FUS_FRAME_ID;
    f.len = 8u;
    f.data[7] = crc8_can_frame(f.id, f.data);
    return f;
}

static void sample(uint16_t k, double le)
{
    const link_can_frame a = tip(k, le, -le);
    const link_can_frame b = fus(k);
    fw_app_can_frame(&g_a, &a);
    fw_app_can_frame(&g_a, &b);
}

static void period(uint32_t missed)
{
    g_n_sent = 0u;
    fw_app_period(&g_a, missed);
}

/* MAVLink messages out: the image's CRC_EXTRA table (fw_mav.h) lacks what it only sends,
   so those checksums are checked here with the dialect's CRC_EXTRA. */
typedef struct {
    unsigned heartbeats, statuses, acks;
    uint8_t last_ack_result;
    uint16_t last_ack_command;
} mav_seen;

static mav_seen parse_out(void)
{
    mav_seen s;
    memset(&s, 0, sizeof s);
    mavlink_message_t m;
    mavlink_status_t st;
    memset(&st, 0, sizeof st);
    for (size_t i = 0u; i < g_n_mav; ++i) {
        const uint8_t got = mavlink_frame_char_buffer(&m, &st, g_mav[i], NULL, NULL);
        if (got == MAVLINK_FRAMING_OK && m.msgid == MAVLINK_MSG_ID_HEARTBEAT) {
            s.heartbeats++;
        } else if (got == MAVLINK_FRAMING_BAD_CRC) {
            uint16_t crc = m.checksum;
            const uint16_t wire = (uint16_t)(m.ck[0] | (m.ck[1] << 8));
            if (m.msgid == MAVLINK_MSG_ID_COMMAND_ACK) {
                crc_accumulate(MAVLINK_MSG_ID_COMMAND_ACK_CRC, &crc);
                CHECK(crc == wire);
                mavlink_command_ack_t a;
                mavlink_msg_command_ack_decode(&m, &a);
                s.acks++;
                s.last_ack_result = a.result;
                s.last_ack_command = a.command;
            } else if (m.msgid == MAVLINK_MSG_ID_ASE_CTRL_STATUS) {
                crc_accumulate(MAVLINK_MSG_ID_ASE_CTRL_STATUS_CRC, &crc);
                CHECK(crc == wire);
                s.statuses++;
            } else {
                CHECK(false); /* nothing else is sent */
            }
        }
    }
    g_n_mav = 0u;
    return s;
}

/* A ground station that signs with a key, link id and timestamp of its own (sign_frame.h);
   g_gcs signs with the image's key (fw_config.h: the test key in this build). */
typedef struct {
    const uint8_t *key;
    uint8_t link_id;
    uint64_t timestamp; /* of its next message */
} signer;

static const uint8_t k_key[FW_MAV_KEY_LEN] = FW_MAV_KEY;
static signer g_gcs;

static uint16_t finish(const signer *sg, uint8_t *buf, const mavlink_message_t *msg,
                       uint8_t crc_extra)
{
    const uint16_t len = mavlink_msg_to_send_buffer(buf, msg);
    return sg == NULL ? len : sign_frame(buf, len, crc_extra, sg->key, sg->link_id, sg->timestamp);
}

/* MAV_CMD_ASE_ENGAGE, signed by sg (NULL: unsigned); sg's timestamp then advances. */
static uint16_t pack_engage(signer *sg, uint8_t *buf, float param1)
{
    mavlink_message_t msg;
    mavlink_status_t st;
    memset(&st, 0, sizeof st);
    (void)mavlink_msg_command_long_pack_status(255u, 190u, &st, &msg, FW_MAV_SYSID, FW_MAV_COMPID,
                                               MAV_CMD_ASE_ENGAGE, 0u, param1, 0.0f, 0.0f, 0.0f,
                                               0.0f, 0.0f, 0.0f);
    const uint16_t len = finish(sg, buf, &msg, MAVLINK_MSG_ID_COMMAND_LONG_CRC);
    if (sg != NULL) {
        sg->timestamp++;
    }
    return len;
}

static void gcs_command_long(uint8_t target, uint16_t command, float param1, bool corrupt)
{
    mavlink_message_t msg;
    mavlink_status_t st;
    memset(&st, 0, sizeof st);
    (void)mavlink_msg_command_long_pack_status(255u, 190u, &st, &msg, target, FW_MAV_COMPID,
                                               command, 0u, param1, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f,
                                               0.0f);
    uint8_t buf[MAVLINK_MAX_PACKET_LEN];
    const uint16_t len = finish(&g_gcs, buf, &msg, MAVLINK_MSG_ID_COMMAND_LONG_CRC);
    g_gcs.timestamp++;
    if (corrupt) {
        buf[12] ^= 0x40u;
    }
    fw_app_mav_bytes(&g_a, buf, len);
}

static void setup(void)
{
    rac_params prm;
    rac_params_default(&prm);
    CHECK(rac_init(&g_c, rac_design_find("lco_case1"), &prm) == RAC_OK);
    fw_app_init(&g_a, &g_c, &k_io);
    g_gcs.key = k_key;
    g_gcs.link_id = 0u;
    g_gcs.timestamp = 1000000u;
    g_n_mav = 0u;
    g_can_heartbeats = 0u;
    g_can_refuse = false;
}

static void test_engage_and_commands(void)
{
    setup();
    gcs_command_long(FW_MAV_SYSID, MAV_CMD_ASE_ENGAGE, 1.0f, false);
    mav_seen s = parse_out();
    CHECK(s.acks == 1u && s.last_ack_result == MAV_RESULT_ACCEPTED &&
          s.last_ack_command == MAV_CMD_ASE_ENGAGE);
    CHECK(g_c.engaged);
    gcs_command_long(FW_MAV_SYSID, MAV_CMD_ASE_ENGAGE, 0.5f, false);
    s = parse_out();
    CHECK(s.acks == 1u && s.last_ack_result == MAV_RESULT_DENIED && g_c.engaged);
    gcs_command_long(FW_MAV_SYSID, 400u /* ARM_DISARM */, 1.0f, false);
    s = parse_out();
    CHECK(s.acks == 1u && s.last_ack_result == MAV_RESULT_UNSUPPORTED);
    gcs_command_long(7u, MAV_CMD_ASE_ENGAGE, 0.0f, false); /* another system */
    s = parse_out();
    CHECK(s.acks == 0u && g_a.mav.n.not_for_us == 1u && g_c.engaged);
    gcs_command_long(FW_MAV_SYSID, MAV_CMD_ASE_ENGAGE, 0.0f, true); /* corrupt */
    s = parse_out();
    CHECK(s.acks == 0u && g_a.mav.n.parse_errors == 1u && g_c.engaged);
    /* COMMAND_INT: answered, pointing to COMMAND_LONG */
    mavlink_message_t msg;
    mavlink_status_t st;
    memset(&st, 0, sizeof st);
    (void)mavlink_msg_command_int_pack_status(255u, 190u, &st, &msg, FW_MAV_SYSID, 0u, 0u,
                                              MAV_CMD_ASE_ENGAGE, 0u, 0u, 1.0f, 0.0f, 0.0f, 0.0f,
                                              0, 0, 0.0f);
    uint8_t buf[MAVLINK_MAX_PACKET_LEN];
    uint16_t len = finish(&g_gcs, buf, &msg, MAVLINK_MSG_ID_COMMAND_INT_CRC);
    g_gcs.timestamp++;
    fw_app_mav_bytes(&g_a, buf, len);
    s = parse_out();
    CHECK(s.acks == 1u && s.last_ack_result == MAV_RESULT_COMMAND_LONG_ONLY);
    /* a message the image has no CRC_EXTRA for: unhandled, not a CRC error */
    (void)mavlink_msg_param_request_list_pack_status(255u, 190u, &st, &msg, FW_MAV_SYSID, 0u);
    len = mavlink_msg_to_send_buffer(buf, &msg);
    fw_app_mav_bytes(&g_a, buf, len);
    CHECK(g_a.mav.n.unhandled == 1u && g_a.mav.n.parse_errors == 1u);
    /* a heartbeat from the ground station */
    (void)mavlink_msg_heartbeat_pack_status(255u, 190u, &st, &msg, MAV_TYPE_GCS,
                                            MAV_AUTOPILOT_INVALID, 0u, 0u, MAV_STATE_ACTIVE);
    len = mavlink_msg_to_send_buffer(buf, &msg);
    fw_app_mav_bytes(&g_a, buf, len);
    CHECK(g_a.mav.n.heartbeats == 1u);
    CHECK(g_a.mav.n.signed_ok == 5u && g_a.mav.n.unsigned_refused == 0u);

    /* per period: CTRL_STATUS then SURFACE_CMD, the command echoing the sample counter */
    for (uint16_t k = 0u; k < 10u; ++k) {
        sample((uint16_t)(300u + k), 0.02);
        period(0u);
        CHECK(g_n_sent == 2u && g_sent[0].id == ASE_HIL_CAN_CTRL_STATUS_FRAME_ID &&
              g_sent[1].id == ASE_HIL_CAN_SURFACE_CMD_FRAME_ID);
        struct ase_hil_can_surface_cmd_t c;
        struct ase_hil_can_ctrl_status_t cs;
        CHECK(ase_hil_can_surface_cmd_unpack(&c, g_sent[1].data, 8) == 0);
        CHECK(ase_hil_can_ctrl_status_unpack(&cs, g_sent[0].data, 8) == 0);
        CHECK(c.echo_counter == (uint8_t)(300u + k));
        CHECK(cs.mode == (uint8_t)RAC_MODE_ARMED && cs.case_id == rac_design_find("lco_case1")->case_id);
        CHECK(crc8_can_frame(g_sent[1].id, g_sent[1].data) == g_sent[1].data[7]);
    }
    CHECK(g_a.loop.n.steps == 10u && g_a.loop.guard.n.accepted == 10u &&
          g_a.step_cycles_last == 4000u);
}

static void test_timeouts_and_fault(void)
{
    setup();
    rac_engage(&g_c, true);
    /* before the plant is heard: nothing to step on, nothing timed out */
    for (unsigned i = 0u; i < 5u; ++i) {
        period(0u);
        CHECK(g_n_sent == 0u);
    }
    CHECK(g_a.loop.n.steps == 0u && g_a.loop.guard.n.sensor_timeouts == 0u);
    sample(1u, 0.01);
    period(0u);
    CHECK(g_a.loop.n.steps == 1u && !g_a.loop.fault);
    period(0u); /* first missing sample: counted, no step yet */
    CHECK(g_a.loop.n.steps == 1u && g_a.loop.guard.n.sensor_timeouts == 1u && g_n_sent == 0u &&
          !g_a.loop.fault);
    period(0u); /* FW_TIMEOUT_FAULT_PERIODS: the input fault, stepping on held data */
    CHECK(FW_TIMEOUT_FAULT_PERIODS == 2u);
    CHECK(g_a.loop.fault && g_a.loop.n.faults_raised == 1u && g_a.loop.n.held_steps == 1u &&
          g_n_sent == 2u);
    CHECK(rac_get_report(&g_c)->mode == RAC_MODE_FAULT);
    for (unsigned i = 0u; i < 80u; ++i) {
        period(0u); /* a heartbeat comes in this second */
    }
    CHECK((g_last_health & (CMD_HEALTH_FAULT | CMD_HEALTH_SENSOR_TIMEOUT)) ==
          (CMD_HEALTH_FAULT | CMD_HEALTH_SENSOR_TIMEOUT));
    sample(2u, 0.01); /* data again: fault cleared, histories restarted, armed */
    period(0u);
    CHECK(!g_a.loop.fault && rac_get_report(&g_c)->mode == RAC_MODE_ARMED);
    /* a stale sample is dropped (counted), no fault */
    sample(2u, 0.01);
    period(0u);
    CHECK(g_a.loop.guard.n.repeated >= 1u && g_a.loop.guard.n.counter_errors >= 1u);
}

static void test_counters_and_rates(void)
{
    setup();
    g_n_mav = 0u;
    for (unsigned k = 0u; k < 160u; ++k) {
        sample((uint16_t)k, 0.0);
        period(0u);
    }
    const mav_seen s = parse_out();
    CHECK(s.heartbeats == 2u && g_can_heartbeats == 2u);          /* 1 Hz */
    CHECK(s.statuses == 160u / FW_MAV_STATUS_PERIODS);              /* 10 Hz */
    fw_app_can_error(&g_a);
    CHECK(g_a.loop.guard.n.error_frames == 1u && g_a.n.can_errors == 1u);
    sample(160u, 0.0);
    period(3u); /* three periods passed unserved */
    CHECK(g_a.n.deadline_misses == 3u && g_a.n.periods == 164u);
    g_can_refuse = true;
    sample(161u, 0.0);
    period(0u);
    CHECK(g_a.n.tx_errors == 2u); /* CTRL_STATUS and SURFACE_CMD refused */
}

/* Signing (fw_mav.h): only COMMAND_* signed with the key act; the rest is counted. */
static void test_signing(void)
{
    uint8_t buf[MAVLINK_MAX_PACKET_LEN];
    uint8_t again[MAVLINK_MAX_PACKET_LEN];
    signer sg;
    setup();

    /* unsigned engage (the spoofed command of the finding): refused, no ACK */
    uint16_t len = pack_engage(NULL, buf, 1.0f);
    fw_app_mav_bytes(&g_a, buf, len);
    mav_seen s = parse_out();
    CHECK(s.acks == 0u && !g_c.engaged && g_a.mav.n.unsigned_refused == 1u);
    /* signed with another key (forged): refused */
    uint8_t other[FW_MAV_KEY_LEN];
    memcpy(other, k_key, sizeof other);
    other[0] ^= 0x80u;
    sg = (signer){other, 0u, 1000000u};
    len = pack_engage(&sg, buf, 1.0f);
    fw_app_mav_bytes(&g_a, buf, len);
    s = parse_out();
    CHECK(s.acks == 0u && !g_c.engaged && g_a.mav.n.bad_signature == 1u);
    /* signed with the key: engaged, acknowledged */
    len = pack_engage(&g_gcs, buf, 1.0f);
    memcpy(again, buf, len);
    fw_app_mav_bytes(&g_a, buf, len);
    s = parse_out();
    CHECK(s.acks == 1u && s.last_ack_result == MAV_RESULT_ACCEPTED && g_c.engaged);
    CHECK(g_a.mav.n.signed_ok == 1u);
    /* disengage, then the captured engage replayed: refused, stays disengaged */
    len = pack_engage(&g_gcs, buf, 0.0f);
    fw_app_mav_bytes(&g_a, buf, len);
    CHECK(parse_out().acks == 1u && !g_c.engaged);
    fw_app_mav_bytes(&g_a, again, len);
    s = parse_out();
    CHECK(s.acks == 0u && !g_c.engaged && g_a.mav.n.replayed == 1u);
    /* our clock runs with the periods: two minutes of them, then a new stream (another link
       id) stamped at the ground station's start, now 2 minutes old, is refused; one within
       the minute is taken */
    for (unsigned k = 0u; k < 120u * FW_CONTROL_HZ; ++k) {
        fw_mav_tick(&g_a.mav, FW_MAV_SIGN_UNITS_PER_PERIOD);
    }
    CHECK(g_a.mav.signing.timestamp >= 1000000u + 120u * 100000u);
    sg = (signer){k_key, 5u, g_a.mav.signing.timestamp - 120u * 100000u};
    len = pack_engage(&sg, buf, 1.0f);
    fw_app_mav_bytes(&g_a, buf, len);
    CHECK(parse_out().acks == 0u && !g_c.engaged && g_a.mav.n.replayed == 2u);
    sg = (signer){k_key, 6u, g_a.mav.signing.timestamp - 30u * 100000u};
    len = pack_engage(&sg, buf, 1.0f);
    fw_app_mav_bytes(&g_a, buf, len);
    CHECK(parse_out().acks == 1u && g_c.engaged && g_a.mav.n.signed_ok == 3u);
    /* streams: 2 in use (link ids 0 and 6; 5 was refused, not kept); two more fill the 4,
       the next is refused as streams_full */
    for (uint8_t id = 10u; id < 13u; ++id) {
        sg = (signer){k_key, id, g_a.mav.signing.timestamp + 10u};
        len = pack_engage(&sg, buf, 1.0f);
        fw_app_mav_bytes(&g_a, buf, len);
        (void)parse_out();
    }
    CHECK(g_a.mav.streams.num_signing_streams == MAVLINK_MAX_SIGNING_STREAMS);
    CHECK(g_a.mav.n.signed_ok == 5u && g_a.mav.n.streams_full == 1u);
    /* a signed message corrupted on the wire: a CRC error, not a refusal */
    len = pack_engage(&g_gcs, buf, 0.0f);
    buf[12] ^= 0x01u;
    fw_app_mav_bytes(&g_a, buf, len);
    CHECK(parse_out().acks == 0u && g_c.engaged && g_a.mav.n.parse_errors == 1u);
    CHECK(g_a.mav.n.unsigned_refused == 1u && g_a.mav.n.bad_signature == 1u &&
          g_a.mav.n.replayed == 2u);
    /* the parser is clean after all of it: the next signed command acts */
    len = pack_engage(&g_gcs, buf, 0.0f);
    fw_app_mav_bytes(&g_a, buf, len);
    CHECK(parse_out().acks == 1u && !g_c.engaged);
}

int main(void)
{
    test_signing();
    test_engage_and_commands();
    test_timeouts_and_fault();
    test_counters_and_rates();
    return test_report("test_fw_app");
}
