/* test_mav_udp.c - the MAVLink/UDP module over real loopback sockets: engage command and
   its ACK, sensor decoding, targeting, bad CRC, truncation, garbage, what we send, and the
   wire rules of the parameter protocol against a fake backend. */
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "mav_peer.h"
#include "mav_udp.h"
#include "test_util.h"

typedef struct {
    unsigned engages, disengages, sensors;
    link_sample last;
} handler_log;

static uint8_t h_engage(void *user, bool engage)
{
    handler_log *l = user;
    if (engage) {
        l->engages++;
    } else {
        l->disengages++;
    }
    return MAV_RESULT_ACCEPTED;
}

static void h_sensor(void *user, const link_sample *s)
{
    handler_log *l = user;
    l->sensors++;
    l->last = *s;
}

static mav_udp m;
static mav_peer gcs, plant;
static handler_log log_;
static mav_udp_handlers hs;

/* Give the datagram time to land, then drain. */
static unsigned drain(void)
{
    struct pollfd pf = {m.fd, POLLIN, 0};
    (void)poll(&pf, 1, 500);
    return mav_udp_drain(&m, &hs);
}

static void test_endpoints(void)
{
    mav_endpoint ep;
    char err[128];
    CHECK(mav_parse_endpoint("127.0.0.1:14550", &ep, err, sizeof err) == 0);
    CHECK(ep.addr == 0x7F000001u && ep.port == 14550u);
    CHECK(mav_parse_endpoint("127.1.2.3:0", &ep, err, sizeof err) == 0 && ep.port == 0u);
    CHECK(mav_parse_endpoint("192.168.1.1:5", &ep, err, sizeof err) != 0);
    CHECK(mav_parse_endpoint("127.0.0.1:x", &ep, err, sizeof err) != 0);
    CHECK(mav_parse_endpoint(":5", &ep, err, sizeof err) != 0);
    CHECK(mav_parse_endpoint("127.0.0.1:65536", &ep, err, sizeof err) != 0);
}

static void expect_ack(uint16_t command, uint8_t result)
{
    mavlink_message_t msg;
    mavlink_command_ack_t a;
    CHECK(peer_recv(&gcs, MAVLINK_MSG_ID_COMMAND_ACK, &msg, 1000));
    mavlink_msg_command_ack_decode(&msg, &a);
    CHECK(a.command == command && a.result == result);
    CHECK(a.target_system == PEER_SYSID && a.target_component == PEER_COMPID);
    CHECK(msg.sysid == 1u && msg.compid == 1u);
}

static void test_engage(void)
{
    mavlink_message_t msg;

    pack_engage(&msg, 1.0f, 1);
    CHECK(peer_send(&gcs, m.bound_port, &msg) == 0);
    CHECK(drain() == 1u);
    CHECK(log_.engages == 1u);
    expect_ack(MAV_CMD_ASE_ENGAGE, MAV_RESULT_ACCEPTED);

    pack_engage(&msg, 0.0f, 0); /* broadcast target */
    CHECK(peer_send(&gcs, m.bound_port, &msg) == 0);
    (void)drain();
    CHECK(log_.disengages == 1u);
    expect_ack(MAV_CMD_ASE_ENGAGE, MAV_RESULT_ACCEPTED);

    pack_engage(&msg, 0.5f, 1);
    CHECK(peer_send(&gcs, m.bound_port, &msg) == 0);
    (void)drain();
    CHECK(log_.engages == 1u && log_.disengages == 1u);
    expect_ack(MAV_CMD_ASE_ENGAGE, MAV_RESULT_DENIED);

    (void)mavlink_msg_command_long_pack(PEER_SYSID, PEER_COMPID, &msg, 1, 1,
                                        MAV_CMD_COMPONENT_ARM_DISARM, 0, 1, 0, 0, 0, 0, 0, 0);
    CHECK(peer_send(&gcs, m.bound_port, &msg) == 0);
    (void)drain();
    expect_ack(MAV_CMD_COMPONENT_ARM_DISARM, MAV_RESULT_UNSUPPORTED);

    (void)mavlink_msg_command_int_pack(PEER_SYSID, PEER_COMPID, &msg, 1, 1, 0,
                                       MAV_CMD_ASE_ENGAGE, 0, 0, 1, 0, 0, 0, 0, 0, 0);
    CHECK(peer_send(&gcs, m.bound_port, &msg) == 0);
    (void)drain();
    expect_ack(MAV_CMD_ASE_ENGAGE, MAV_RESULT_COMMAND_LONG_ONLY);
    CHECK(log_.engages == 1u);

    /* addressed to another system: ignored, no ACK */
    const uint32_t before = m.n.not_for_us;
    pack_engage(&msg, 1.0f, 42);
    CHECK(peer_send(&gcs, m.bound_port, &msg) == 0);
    (void)drain();
    CHECK(m.n.not_for_us == before + 1u && log_.engages == 1u);
    CHECK(!peer_recv(&gcs, MAVLINK_MSG_ID_COMMAND_ACK, &msg, 100));

    /* without an engage handler the command is unsupported */
    hs.on_engage = NULL;
    pack_engage(&msg, 1.0f, 1);
    CHECK(peer_send(&gcs, m.bound_port, &msg) == 0);
    (void)drain();
    expect_ack(MAV_CMD_ASE_ENGAGE, MAV_RESULT_UNSUPPORTED);
    hs.on_engage = h_engage;
}

static void test_sensor_and_errors(void)
{
    mavlink_message_t msg;
    uint8_t buf[2 * MAVLINK_MAX_PACKET_LEN];

    pack_sensor(&msg, 77, 1.5f, -2.25f, 0x0F);
    CHECK(peer_send(&plant, m.bound_port, &msg) == 0);
    (void)drain();
    CHECK(log_.sensors == 1u && log_.last.counter == 77u);
    CHECK(log_.last.time_usec == 77u * 12500u && log_.last.valid == 0x0Fu);
    CHECK(log_.last.y[0] == 1.5 && log_.last.y[1] == -2.25);
    CHECK(log_.last.y[2] == 0.5 && log_.last.y[3] == -0.5);

    /* two messages in one datagram */
    uint16_t n = mavlink_msg_to_send_buffer(buf, &msg);
    pack_sensor(&msg, 78, 0, 0, 0x0F);
    n = (uint16_t)(n + mavlink_msg_to_send_buffer(buf + n, &msg));
    CHECK(peer_send_raw(&plant, m.bound_port, buf, n) == 0);
    CHECK(drain() == 2u && log_.sensors == 3u && log_.last.counter == 78u);

    /* bad CRC: a payload byte flipped */
    const uint32_t pe = m.n.parse_errors;
    pack_sensor(&msg, 79, 0, 0, 0x0F);
    n = mavlink_msg_to_send_buffer(buf, &msg);
    buf[12] ^= 0x20;
    CHECK(peer_send_raw(&plant, m.bound_port, buf, n) == 0);
    (void)drain();
    CHECK(log_.sensors == 3u && m.n.parse_errors == pe + 1u);
    /* and the next good one still parses (no stuck parser) */
    CHECK(peer_send(&plant, m.bound_port, &msg) == 0);
    (void)drain();
    CHECK(log_.sensors == 4u && log_.last.counter == 79u);

    /* truncated: half a packet, then a whole one in the next datagram */
    const uint32_t tr = m.n.truncated;
    n = mavlink_msg_to_send_buffer(buf, &msg);
    CHECK(peer_send_raw(&plant, m.bound_port, buf, n / 2u) == 0);
    (void)drain();
    CHECK(m.n.truncated == tr + 1u && log_.sensors == 4u);
    pack_sensor(&msg, 80, 0, 0, 0x0F);
    CHECK(peer_send(&plant, m.bound_port, &msg) == 0);
    (void)drain();
    CHECK(log_.sensors == 5u && log_.last.counter == 80u);

    /* garbage never crashes and never yields a message */
    uint32_t x = 99u;
    for (int k = 0; k < 50; ++k) {
        for (size_t i = 0; i < sizeof buf; ++i) {
            x = x * 1664525u + 1013904223u;
            buf[i] = (uint8_t)(x >> 24);
        }
        CHECK(peer_send_raw(&plant, m.bound_port, buf, (size_t)(x % sizeof buf) + 1u) == 0);
    }
    for (int k = 0; k < 5; ++k) {
        (void)drain();
    }
    CHECK(log_.sensors == 5u);

    /* heartbeat: counted, not an error; other messages: unhandled */
    (void)mavlink_msg_heartbeat_pack(PEER_SYSID, PEER_COMPID, &msg, MAV_TYPE_GCS,
                                     MAV_AUTOPILOT_INVALID, 0, 0, MAV_STATE_ACTIVE);
    CHECK(peer_send(&gcs, m.bound_port, &msg) == 0);
    (void)drain();
    CHECK(m.n.heartbeats >= 1u);
    const uint32_t un = m.n.unhandled;
    (void)mavlink_msg_system_time_pack(PEER_SYSID, PEER_COMPID, &msg, 1, 2);
    CHECK(peer_send(&gcs, m.bound_port, &msg) == 0);
    (void)drain();
    CHECK(m.n.unhandled == un + 1u);
    /* sensors with no sensor handler (CAN lane): unhandled */
    hs.on_sensor = NULL;
    pack_sensor(&msg, 81, 0, 0, 0x0F);
    CHECK(peer_send(&plant, m.bound_port, &msg) == 0);
    (void)drain();
    CHECK(m.n.unhandled == un + 2u && log_.sensors == 5u);
    hs.on_sensor = h_sensor;
    /* a sensor message from anyone but the plant's socket (here: the ground station's) is
       refused and counted: only the plant feeds the loop */
    pack_sensor(&msg, 82, 9.0f, 9.0f, 0x0F);
    CHECK(peer_send(&gcs, m.bound_port, &msg) == 0);
    (void)drain();
    CHECK(m.n.foreign_sensor == 1u && log_.sensors == 5u && log_.last.counter == 80u);
    pack_sensor(&msg, 82, 0, 0, 0x0F);
    CHECK(peer_send(&plant, m.bound_port, &msg) == 0);
    (void)drain();
    CHECK(log_.sensors == 6u && log_.last.counter == 82u);
}

static void test_send(void)
{
    mavlink_message_t msg;
    mavlink_ase_ctrl_status_t st, got;
    memset(&st, 0, sizeof st);
    st.sample = 1234u;
    st.mode = 3u;
    st.crc_errors = 5u;
    st.step_time_us = 4.5f;
    peer_flush(&gcs);
    peer_flush(&plant);

    CHECK(mav_udp_send_status(&m, MAV_TO_GCS | MAV_TO_PLANT, &st) == 0u);
    CHECK(peer_recv(&gcs, MAVLINK_MSG_ID_ASE_CTRL_STATUS, &msg, 1000));
    mavlink_msg_ase_ctrl_status_decode(&msg, &got);
    CHECK(got.sample == 1234u && got.mode == 3u && got.crc_errors == 5u && got.step_time_us == 4.5f);
    CHECK(peer_recv(&plant, MAVLINK_MSG_ID_ASE_CTRL_STATUS, &msg, 1000));

    const float u[4] = {1.0f, -2.0f, 3.0f, -4.0f};
    CHECK(mav_udp_send_command(&m, 99u, u) == 0u);
    CHECK(peer_recv(&plant, MAVLINK_MSG_ID_ASE_HIL_COMMAND, &msg, 1000));
    mavlink_ase_hil_command_t c;
    mavlink_msg_ase_hil_command_decode(&msg, &c);
    CHECK(c.sample_echo == 99u && c.ail == 1.0f && c.tef == -2.0f && c.ilef == 3.0f && c.olef == -4.0f);

    CHECK(mav_udp_send_heartbeat(&m, MAV_TO_GCS, MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, 3u,
                                 MAV_STATE_ACTIVE) == 0u);
    CHECK(peer_recv(&gcs, MAVLINK_MSG_ID_HEARTBEAT, &msg, 1000));
    mavlink_heartbeat_t hb;
    mavlink_msg_heartbeat_decode(&msg, &hb);
    CHECK(hb.custom_mode == 3u && hb.type == MAV_TYPE_FIXED_WING && hb.system_status == MAV_STATE_ACTIVE);
    /* the plant was not asked for a heartbeat */
    CHECK(!peer_recv(&plant, MAVLINK_MSG_ID_HEARTBEAT, &msg, 100));
}

/* ---- parameter protocol ---------------------------------------------------------------- */

/* Fake backend: "alpha" REAL32 in [0, 10]; "exactly_16_chars" UINT16, settable; "ro"
   read-only. Counts the calls so a test sees what reached it. */
#define NPRM 3u
static const char *const prm_names[NPRM] = {"alpha", "exactly_16_chars", "ro"};
static const uint8_t prm_types[NPRM] = {MAV_PARAM_TYPE_REAL32, MAV_PARAM_TYPE_UINT16,
                                        MAV_PARAM_TYPE_REAL32};
static float prm_vals[NPRM] = {1.5f, 7.0f, 42.0f};
static unsigned prm_set_calls;

static uint16_t b_count(void *user)
{
    (void)user;
    return NPRM;
}

static bool b_get(void *user, uint16_t i, mav_param *out)
{
    (void)user;
    if (i >= NPRM) {
        return false;
    }
    const size_t n = strlen(prm_names[i]);
    memcpy(out->id, prm_names[i], n < MAV_PARAM_ID_LEN ? n : MAV_PARAM_ID_LEN);
    out->value = prm_vals[i];
    out->type = prm_types[i];
    return true;
}

static uint8_t b_set(void *user, uint16_t i, float v, uint8_t type)
{
    (void)user;
    prm_set_calls++;
    if (i == 2u) {
        return MAV_PARAM_ERROR_READ_ONLY;
    }
    if (type != prm_types[i] || !(v >= 0.0f && v <= 10.0f)) {
        return MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE;
    }
    prm_vals[i] = v;
    return MAV_PARAM_ERROR_NO_ERROR;
}

static bool recv_value(mav_peer *p, mavlink_param_value_t *v, int ms)
{
    mavlink_message_t msg;
    if (!peer_recv(p, MAVLINK_MSG_ID_PARAM_VALUE, &msg, ms)) {
        return false;
    }
    mavlink_msg_param_value_decode(&msg, v);
    return true;
}

static bool recv_error(mav_peer *p, mavlink_param_error_t *e, int ms)
{
    mavlink_message_t msg;
    if (!peer_recv(p, MAVLINK_MSG_ID_PARAM_ERROR, &msg, ms)) {
        return false;
    }
    mavlink_msg_param_error_decode(&msg, e);
    return true;
}

static bool id_is(const char id[16], const char *name)
{
    char z[17];
    memcpy(z, id, 16);
    z[16] = '\0';
    return strcmp(z, name) == 0;
}

static void send_read(const mav_peer *from, const char *id16, int16_t index, uint8_t sys,
                      uint8_t comp)
{
    mavlink_message_t msg;
    (void)mavlink_msg_param_request_read_pack(PEER_SYSID, PEER_COMPID, &msg, sys, comp, id16,
                                              index);
    CHECK(peer_send(from, m.bound_port, &msg) == 0);
    (void)drain();
}

static void send_set(const mav_peer *from, const char *id16, float v, uint8_t type, uint8_t sys,
                     uint8_t comp)
{
    mavlink_message_t msg;
    (void)mavlink_msg_param_set_pack(PEER_SYSID, PEER_COMPID, &msg, sys, comp, id16, v, type);
    CHECK(peer_send(from, m.bound_port, &msg) == 0);
    (void)drain();
}

/* 16 bytes: the pack functions copy exactly that many */
static const char *id16(const char *name, char buf[16])
{
    const size_t n = strlen(name);
    memset(buf, 0, 16);
    memcpy(buf, name, n < 16u ? n : 16u);
    return buf;
}

static void test_params(void)
{
    mavlink_message_t msg;
    mavlink_param_value_t v;
    mavlink_param_error_t e;
    char b[16];
    hs.param_count = b_count;
    hs.param_get = b_get;
    hs.param_set = b_set;
    peer_flush(&gcs);
    peer_flush(&plant);

    /* list: every entry once, count and index right, 16-char id intact */
    for (unsigned round = 0; round < 2u; ++round) { /* and the same again */
        (void)mavlink_msg_param_request_list_pack(PEER_SYSID, PEER_COMPID, &msg, 1,
                                                  round == 0u ? 1 : 0);
        CHECK(peer_send(&gcs, m.bound_port, &msg) == 0);
        (void)drain();
        unsigned seen = 0;
        for (unsigned k = 0; k < NPRM; ++k) {
            CHECK(recv_value(&gcs, &v, 1000));
            CHECK(v.param_count == NPRM && v.param_index == k);
            CHECK(id_is(v.param_id, prm_names[k]) && v.param_type == prm_types[k]);
            CHECK(v.param_value == prm_vals[k]);
            seen |= 1u << v.param_index;
        }
        CHECK(seen == 7u && !recv_value(&gcs, &v, 100));
    }
    /* requests for another system or component: ignored */
    uint32_t nfu = m.n.not_for_us;
    (void)mavlink_msg_param_request_list_pack(PEER_SYSID, PEER_COMPID, &msg, 42, 0);
    CHECK(peer_send(&gcs, m.bound_port, &msg) == 0);
    (void)drain();
    (void)mavlink_msg_param_request_list_pack(PEER_SYSID, PEER_COMPID, &msg, 1, 7);
    CHECK(peer_send(&gcs, m.bound_port, &msg) == 0);
    (void)drain();
    send_read(&gcs, id16("alpha", b), -1, 42, 1);
    send_set(&gcs, id16("alpha", b), 3.0f, MAV_PARAM_TYPE_REAL32, 1, 9);
    CHECK(m.n.not_for_us == nfu + 4u && prm_set_calls == 0u && prm_vals[0] == 1.5f);
    CHECK(!recv_value(&gcs, &v, 100));
    /* target system 0 is every system */
    send_read(&gcs, id16("alpha", b), -1, 0, 0);
    CHECK(recv_value(&gcs, &v, 1000) && v.param_index == 0u);

    /* read by name (index -1): 16 chars without NUL, bytes after a NUL ignored */
    send_read(&gcs, "exactly_16_chars", -1, 1, 1);
    CHECK(recv_value(&gcs, &v, 1000) && v.param_index == 1u && v.param_value == 7.0f);
    CHECK(v.param_type == MAV_PARAM_TYPE_UINT16 && id_is(v.param_id, "exactly_16_chars"));
    send_read(&gcs, "alpha\0xxxxxxxxxx", -1, 1, 1);
    CHECK(recv_value(&gcs, &v, 1000) && v.param_index == 0u);
    /* the name in another case is the same parameter, answered by the table's name */
    send_read(&gcs, id16("AlPhA", b), -1, 1, 1);
    CHECK(recv_value(&gcs, &v, 1000) && v.param_index == 0u && id_is(v.param_id, "alpha"));
    send_read(&gcs, "EXACTLY_16_CHARS", -1, 1, 1);
    CHECK(recv_value(&gcs, &v, 1000) && v.param_index == 1u);
    send_read(&gcs, id16("alph@", b), -1, 1, 1); /* '@' is not 'A' in another case */
    CHECK(recv_error(&gcs, &e, 1000) && e.error == MAV_PARAM_ERROR_DOES_NOT_EXIST);
    /* read by index: the id is ignored */
    send_read(&gcs, id16("no_such_thing", b), 2, 1, 1);
    CHECK(recv_value(&gcs, &v, 1000) && v.param_index == 2u && id_is(v.param_id, "ro"));
    /* unknown: PARAM_ERROR DOES_NOT_EXIST to the requester, no PARAM_VALUE */
    send_read(&gcs, id16("no_such_thing", b), -1, 1, 1);
    CHECK(recv_error(&gcs, &e, 1000) && e.error == MAV_PARAM_ERROR_DOES_NOT_EXIST);
    CHECK(e.param_index == -1 && id_is(e.param_id, "no_such_thing"));
    CHECK(e.target_system == PEER_SYSID && e.target_component == PEER_COMPID);
    send_read(&gcs, id16("alpha", b), 3, 1, 1);
    CHECK(recv_error(&gcs, &e, 1000) && e.error == MAV_PARAM_ERROR_DOES_NOT_EXIST);
    CHECK(e.param_index == 3);
    send_read(&gcs, id16("alpha", b), -2, 1, 1); /* only -1 means by name */
    CHECK(recv_error(&gcs, &e, 1000) && e.param_index == -2);
    CHECK(!recv_value(&gcs, &v, 100));

    /* set: PARAM_VALUE with the new value, no error */
    const uint32_t errs = m.n.param_errors;
    send_set(&gcs, id16("alpha", b), 2.5f, MAV_PARAM_TYPE_REAL32, 1, 1);
    CHECK(recv_value(&gcs, &v, 1000) && v.param_index == 0u && v.param_value == 2.5f);
    CHECK(v.param_count == NPRM && prm_vals[0] == 2.5f && m.n.param_errors == errs);
    send_set(&gcs, "exactly_16_chars", 9.0f, MAV_PARAM_TYPE_UINT16, 1, 0);
    CHECK(recv_value(&gcs, &v, 1000) && v.param_index == 1u && v.param_value == 9.0f);
    /* refused: PARAM_VALUE with the value still held, and PARAM_ERROR with the reason */
    send_set(&gcs, id16("alpha", b), 99.0f, MAV_PARAM_TYPE_REAL32, 1, 1);
    CHECK(recv_value(&gcs, &v, 1000) && v.param_index == 0u && v.param_value == 2.5f);
    CHECK(recv_error(&gcs, &e, 1000) && e.error == MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE);
    CHECK(e.param_index == 0 && id_is(e.param_id, "alpha") && e.target_system == PEER_SYSID);
    send_set(&gcs, id16("alpha", b), 3.0f, MAV_PARAM_TYPE_INT32, 1, 1); /* wrong type */
    CHECK(recv_value(&gcs, &v, 1000) && v.param_value == 2.5f);
    CHECK(recv_error(&gcs, &e, 1000) && e.error == MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE);
    send_set(&gcs, id16("ro", b), 1.0f, MAV_PARAM_TYPE_REAL32, 1, 1);
    CHECK(recv_value(&gcs, &v, 1000) && v.param_index == 2u && v.param_value == 42.0f);
    CHECK(recv_error(&gcs, &e, 1000) && e.error == MAV_PARAM_ERROR_READ_ONLY);
    /* unknown name: PARAM_ERROR only (there is no value to report), backend not asked */
    const unsigned calls = prm_set_calls;
    send_set(&gcs, id16("no_such_thing", b), 1.0f, MAV_PARAM_TYPE_REAL32, 1, 1);
    CHECK(recv_error(&gcs, &e, 1000) && e.error == MAV_PARAM_ERROR_DOES_NOT_EXIST);
    CHECK(e.param_index == -1 && prm_set_calls == calls && !recv_value(&gcs, &v, 100));

    /* a requester other than the ground-station peer: PARAM_VALUE to both (broadcast),
       PARAM_ERROR to the requester only */
    peer_flush(&gcs);
    send_set(&plant, id16("alpha", b), 4.0f, MAV_PARAM_TYPE_REAL32, 1, 1);
    CHECK(recv_value(&plant, &v, 1000) && v.param_value == 4.0f);
    CHECK(recv_value(&gcs, &v, 1000) && v.param_value == 4.0f);
    send_set(&plant, id16("alpha", b), -1.0f, MAV_PARAM_TYPE_REAL32, 1, 1);
    CHECK(recv_value(&plant, &v, 1000) && v.param_value == 4.0f);
    CHECK(recv_value(&gcs, &v, 1000) && v.param_value == 4.0f);
    CHECK(recv_error(&plant, &e, 1000) && !recv_error(&gcs, &e, 100));

    /* an unsolicited change goes to the ground station */
    prm_vals[2] = 43.0f;
    CHECK(mav_udp_send_param(&m, &hs, 2) == 0u);
    CHECK(recv_value(&gcs, &v, 1000) && v.param_index == 2u && v.param_value == 43.0f);
    CHECK(mav_udp_send_param(&m, &hs, NPRM) == 1u);

    /* without a backend the PARAM messages are unhandled, not answered */
    hs.param_count = NULL;
    const uint32_t un = m.n.unhandled;
    send_read(&gcs, id16("alpha", b), -1, 1, 1);
    CHECK(m.n.unhandled == un + 1u && !recv_value(&gcs, &v, 100));
    CHECK(mav_udp_send_param(&m, &hs, 0) == 1u);
    hs.param_count = b_count;
}

/* ---- signing ------------------------------------------------------------------------ */

static const uint8_t key_a[MAV_KEY_LEN] = {
    0x00, 0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77, 0x88, 0x99, 0xaa, 0xbb, 0xcc, 0xdd, 0xee, 0xff,
    0x0f, 0x1e, 0x2d, 0x3c, 0x4b, 0x5a, 0x69, 0x78, 0x87, 0x96, 0xa5, 0xb4, 0xc3, 0xd2, 0xe1, 0xf0};
#define KEY_A_HEX "00112233445566778899AABBCCDDEEFF0f1e2d3c4b5a69788796a5b4c3d2e1f0"

/* A key file in the working directory (the build tree) with this text and mode. */
static int key_file(char path[32], const char *text, mode_t mode)
{
    strcpy(path, "mav_key_XXXXXX");
    const int fd = mkstemp(path);
    if (fd < 0) {
        return -1;
    }
    const size_t n = strlen(text);
    const int ok = write(fd, text, n) == (ssize_t)n && fchmod(fd, mode) == 0;
    (void)close(fd);
    return ok ? 0 : -1;
}

static void test_key_file(void)
{
    char path[32];
    char err[256];
    uint8_t key[MAV_KEY_LEN];

    CHECK(key_file(path, KEY_A_HEX "\n", 0600) == 0);
    CHECK(mav_key_load(path, key, err, sizeof err) == 0 && memcmp(key, key_a, MAV_KEY_LEN) == 0);
    CHECK(chmod(path, 0400) == 0 && mav_key_load(path, key, err, sizeof err) == 0);
    CHECK(chmod(path, 0640) == 0 && mav_key_load(path, key, err, sizeof err) != 0 &&
          strstr(err, "chmod 600") != NULL && strstr(err, path) != NULL);
    CHECK(chmod(path, 0604) == 0 && mav_key_load(path, key, err, sizeof err) != 0);
    (void)unlink(path);
    CHECK(mav_key_load(path, key, err, sizeof err) != 0 && strstr(err, path) != NULL);

    const char *bad[] = {"0011", KEY_A_HEX "00", "g0112233445566778899AABBCCDDEEFF0f1e2d3c4b5a69788796a5b4c3d2e1f0",
                         KEY_A_HEX " x", ""};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        CHECK(key_file(path, bad[i], 0600) == 0);
        CHECK(mav_key_load(path, key, err, sizeof err) != 0 && strstr(err, "64 hex digits") != NULL);
        (void)unlink(path);
    }
}

/* A signing sender (a ground station with a key): its own status and signing state. */
typedef struct {
    mavlink_signing_t signing;
    mavlink_status_t status;
} signer;

static void signer_init(signer *s, const uint8_t key[MAV_KEY_LEN], uint8_t link_id,
                        uint64_t timestamp)
{
    memset(s, 0, sizeof *s);
    memcpy(s->signing.secret_key, key, MAV_KEY_LEN);
    s->signing.flags = MAVLINK_SIGNING_FLAG_SIGN_OUTGOING;
    s->signing.link_id = link_id;
    s->signing.timestamp = timestamp;
    s->status.signing = &s->signing;
}

static void signed_engage(signer *s, uint8_t sysid, mavlink_message_t *msg, float param1)
{
    (void)mavlink_msg_command_long_pack_status(sysid, PEER_COMPID, &s->status, msg, 1, 0,
                                               MAV_CMD_ASE_ENGAGE, 0, param1, 0, 0, 0, 0, 0, 0);
}

static mav_udp ms; /* a signing controller */
static unsigned refusals_seen;
static mav_refusal last_refusal;

static void on_refused(void *user, const mav_refusal *r)
{
    (void)user;
    refusals_seen++;
    last_refusal = *r;
}

static unsigned drain_signed(void)
{
    struct pollfd pf = {ms.fd, POLLIN, 0};
    (void)poll(&pf, 1, 500);
    return mav_udp_drain(&ms, &hs);
}

static void send_signed_to(const mav_peer *from, const mavlink_message_t *msg)
{
    CHECK(peer_send(from, ms.bound_port, msg) == 0);
}

static void test_signing(mav_udp_config cfg)
{
    mavlink_message_t msg;
    mav_peer stranger;
    signer good, forger, old;
    char err[160];
    char b[16];
    uint8_t raw[MAVLINK_MAX_PACKET_LEN];

    CHECK(peer_open(&stranger, MAVLINK_COMM_2) == 0);
    cfg.bind.port = 0;
    cfg.chan = MAVLINK_COMM_3;
    cfg.sign = true;
    memcpy(cfg.key, key_a, MAV_KEY_LEN);
    CHECK(mav_udp_open(&ms, &cfg, err, sizeof err) == 0);
    ms.on_refused = on_refused;
    const uint64_t now = mav_sign_time_now();
    CHECK(now > 100000ull * 3600u * 24u * 365u * 10u); /* after 2025: a real clock */
    hs.param_count = b_count;
    hs.param_get = b_get;
    hs.param_set = b_set;
    const unsigned engages0 = log_.engages, disengages0 = log_.disengages;
    peer_flush(&gcs);

    /* unsigned disengage from the ground station's port, and from a stranger's port and
       system id, broadcast target: refused, counted, not acknowledged */
    pack_engage(&msg, 0.0f, 1);
    send_signed_to(&gcs, &msg);
    CHECK(drain_signed() == 0u);
    (void)mavlink_msg_command_long_pack(77, 1, &msg, 0, 0, MAV_CMD_ASE_ENGAGE, 0, 0.0f, 0, 0, 0,
                                        0, 0, 0);
    send_signed_to(&stranger, &msg);
    CHECK(drain_signed() == 0u);
    CHECK(ms.n.unsigned_refused == 2u && log_.disengages == disengages0);
    CHECK(refusals_seen == 2u && strcmp(last_refusal.why, "unsigned") == 0 &&
          last_refusal.sysid == 77u && last_refusal.msgid == MAVLINK_MSG_ID_COMMAND_LONG &&
          last_refusal.from_port == stranger.port && last_refusal.from_addr == 0x7F000001u);
    CHECK(!peer_recv(&gcs, MAVLINK_MSG_ID_COMMAND_ACK, &msg, 100));

    /* signed with another key (a forged signature): refused as bad_signature */
    uint8_t key_b[MAV_KEY_LEN];
    memcpy(key_b, key_a, MAV_KEY_LEN);
    key_b[31] ^= 1u;
    signer_init(&forger, key_b, 0, now);
    signed_engage(&forger, 77, &msg, 0.0f);
    CHECK((msg.incompat_flags & MAVLINK_IFLAG_SIGNED) != 0u);
    send_signed_to(&stranger, &msg);
    CHECK(drain_signed() == 0u && ms.n.bad_signature == 1u && log_.disengages == disengages0);
    CHECK(strcmp(last_refusal.why, "bad_signature") == 0);

    /* a signature block with the right key and a payload altered after signing (CRC fixed) */
    signer_init(&good, key_a, 0, now);
    signed_engage(&good, PEER_SYSID, &msg, 1.0f);
    uint16_t n = mavlink_msg_to_send_buffer(raw, &msg);
    raw[10] ^= 0x40u; /* param1's low byte */
    uint16_t crc = crc_calculate(raw + 1, (uint16_t)(MAVLINK_CORE_HEADER_LEN + msg.len));
    crc_accumulate(MAVLINK_MSG_ID_COMMAND_LONG_CRC, &crc);
    raw[MAVLINK_NUM_HEADER_BYTES + msg.len] = (uint8_t)(crc & 0xFFu);
    raw[MAVLINK_NUM_HEADER_BYTES + msg.len + 1u] = (uint8_t)(crc >> 8);
    CHECK(peer_send_raw(&gcs, ms.bound_port, raw, n) == 0);
    CHECK(drain_signed() == 0u && ms.n.bad_signature == 2u && ms.n.parse_errors == 0u);

    /* signed with the key: accepted, acknowledged */
    signed_engage(&good, PEER_SYSID, &msg, 1.0f);
    n = mavlink_msg_to_send_buffer(raw, &msg);
    CHECK(peer_send_raw(&gcs, ms.bound_port, raw, n) == 0);
    CHECK(drain_signed() == 1u && log_.engages == engages0 + 1u && ms.n.signed_ok == 1u);
    expect_ack(MAV_CMD_ASE_ENGAGE, MAV_RESULT_ACCEPTED);

    /* the same bytes again (a replay), from the ground station's port and from another */
    CHECK(peer_send_raw(&gcs, ms.bound_port, raw, n) == 0);
    CHECK(drain_signed() == 0u);
    CHECK(peer_send_raw(&stranger, ms.bound_port, raw, n) == 0);
    CHECK(drain_signed() == 0u && ms.n.replayed == 2u && log_.engages == engages0 + 1u);
    CHECK(strcmp(last_refusal.why, "replayed") == 0);

    /* an older timestamp of the same stream, validly signed: refused */
    signer_init(&old, key_a, 0, now - 100u);
    signed_engage(&old, PEER_SYSID, &msg, 0.0f);
    send_signed_to(&gcs, &msg);
    CHECK(drain_signed() == 0u && ms.n.replayed == 3u && log_.disengages == disengages0);
    /* a new stream (another link id) two minutes behind our clock: refused; one 30 s behind
       is a new stream within the minute: accepted */
    signer_init(&old, key_a, 7, now - 120u * 100000u);
    signed_engage(&old, PEER_SYSID, &msg, 0.0f);
    send_signed_to(&gcs, &msg);
    CHECK(drain_signed() == 0u && ms.n.replayed == 4u && log_.disengages == disengages0);
    signer_init(&old, key_a, 8, now - 30u * 100000u);
    signed_engage(&old, PEER_SYSID, &msg, 0.0f);
    send_signed_to(&gcs, &msg);
    CHECK(drain_signed() == 1u && log_.disengages == disengages0 + 1u && ms.n.signed_ok == 2u);

    /* parameter write from a stranger, unsigned: refused before the backend sees it */
    const unsigned set_calls0 = prm_set_calls;
    const float alpha0 = prm_vals[0];
    (void)mavlink_msg_param_set_pack(66, 1, &msg, 1, 1, id16("alpha", b), 0.001f,
                                     MAV_PARAM_TYPE_REAL32);
    send_signed_to(&stranger, &msg);
    CHECK(drain_signed() == 0u && prm_set_calls == set_calls0 && prm_vals[0] == alpha0);
    CHECK(ms.n.unsigned_refused == 3u);
    (void)mavlink_msg_param_request_list_pack(66, 1, &msg, 1, 1); /* reads too */
    send_signed_to(&stranger, &msg);
    CHECK(drain_signed() == 0u && ms.n.unsigned_refused == 4u && ms.n.param_values == 0u);
    /* ... and signed: set */
    (void)mavlink_msg_param_set_pack_status(PEER_SYSID, PEER_COMPID, &good.status, &msg, 1, 1,
                                            id16("alpha", b), 2.5f, MAV_PARAM_TYPE_REAL32);
    send_signed_to(&gcs, &msg);
    CHECK(drain_signed() == 1u && prm_set_calls == set_calls0 + 1u && prm_vals[0] == 2.5f);
    CHECK(ms.n.signed_ok == 3u);

    /* unsigned HEARTBEAT and the plant's unsigned ASE_HIL_SENSOR are taken; a sensor sample
       from elsewhere is still foreign */
    const unsigned sensors0 = log_.sensors;
    (void)mavlink_msg_heartbeat_pack(PEER_SYSID, PEER_COMPID, &msg, MAV_TYPE_GCS,
                                     MAV_AUTOPILOT_INVALID, 0, 0, MAV_STATE_ACTIVE);
    send_signed_to(&gcs, &msg);
    CHECK(drain_signed() == 1u && ms.n.heartbeats == 1u);
    pack_sensor(&msg, 5, 0.25f, 0.5f, 0xF);
    send_signed_to(&plant, &msg);
    CHECK(drain_signed() == 1u && log_.sensors == sensors0 + 1u);
    send_signed_to(&stranger, &msg);
    CHECK(drain_signed() == 1u && log_.sensors == sensors0 + 1u && ms.n.foreign_sensor == 1u);
    CHECK(ms.n.unsigned_refused == 4u && refusals_seen == 10u);
    CHECK(ms.n.parse_errors == 0u && ms.n.truncated == 0u);

    /* the refusal leaves the parser clean: a good message in the same datagram after a
       refused one is taken */
    uint8_t two[2u * MAVLINK_MAX_PACKET_LEN];
    pack_engage(&msg, 0.0f, 1);
    uint16_t len1 = mavlink_msg_to_send_buffer(two, &msg);
    signed_engage(&good, PEER_SYSID, &msg, 0.0f);
    len1 = (uint16_t)(len1 + mavlink_msg_to_send_buffer(two + len1, &msg));
    CHECK(peer_send_raw(&gcs, ms.bound_port, two, len1) == 0);
    CHECK(drain_signed() == 1u && ms.n.unsigned_refused == 5u &&
          log_.disengages == disengages0 + 2u);

    /* a refused frame whose last byte happens to be 0xFD (the start-of-frame byte), followed
       in the same datagram by a good one: the good one is taken and nothing is truncated.
       Found by search, so the case is certain, not one run in 256 */
    const uint32_t truncated0 = ms.n.truncated;
    const uint32_t bad0 = ms.n.bad_signature;
    uint16_t nf = 0;
    for (uint32_t k = 1u; k < 100000u; ++k) {
        signer_init(&forger, key_b, 0, now + k);
        signed_engage(&forger, PEER_SYSID, &msg, 0.0f);
        nf = mavlink_msg_to_send_buffer(two, &msg);
        if (two[nf - 1u] == MAVLINK_STX) {
            break;
        }
    }
    CHECK(two[nf - 1u] == MAVLINK_STX);
    signed_engage(&good, PEER_SYSID, &msg, 1.0f);
    nf = (uint16_t)(nf + mavlink_msg_to_send_buffer(two + nf, &msg));
    CHECK(peer_send_raw(&gcs, ms.bound_port, two, nf) == 0);
    CHECK(drain_signed() == 1u && ms.n.bad_signature == bad0 + 1u &&
          ms.n.truncated == truncated0 && log_.engages == engages0 + 2u);
    /* the same with an unsigned frame (taken unsigned: a HEARTBEAT) whose wrong CRC ends in
       0xFD */
    const uint32_t pe0 = ms.n.parse_errors;
    const uint32_t hb0 = ms.n.heartbeats;
    (void)mavlink_msg_heartbeat_pack(PEER_SYSID, PEER_COMPID, &msg, MAV_TYPE_GCS,
                                     MAV_AUTOPILOT_INVALID, 0, 0, MAV_STATE_ACTIVE);
    nf = mavlink_msg_to_send_buffer(two, &msg);
    two[nf - 2u] = (uint8_t)(two[nf - 2u] ^ 0x5Au);
    two[nf - 1u] = MAVLINK_STX;
    nf = (uint16_t)(nf + mavlink_msg_to_send_buffer(two + nf, &msg));
    CHECK(peer_send_raw(&gcs, ms.bound_port, two, nf) == 0);
    CHECK(drain_signed() == 1u && ms.n.parse_errors == pe0 + 1u &&
          ms.n.truncated == truncated0 && ms.n.heartbeats == hb0 + 1u);

    /* a signed message corrupted on the wire: one CRC error (its signature is read, not
       parsed as a new frame), no truncation, and the parser takes the next one */
    const uint32_t errors0 = ms.n.parse_errors;
    signed_engage(&good, PEER_SYSID, &msg, 1.0f);
    n = mavlink_msg_to_send_buffer(raw, &msg);
    raw[11] ^= 0x01u;
    CHECK(peer_send_raw(&gcs, ms.bound_port, raw, n) == 0);
    CHECK(drain_signed() == 0u && ms.n.parse_errors == errors0 + 1u && ms.n.truncated == 0u);
    signed_engage(&good, PEER_SYSID, &msg, 1.0f);
    send_signed_to(&gcs, &msg);
    CHECK(drain_signed() == 1u && log_.engages == engages0 + 3u);

    mav_udp_close(&ms);
    peer_close(&stranger);
    hs.param_count = NULL;
    hs.param_get = NULL;
    hs.param_set = NULL;
}

int main(void)
{
    mav_udp_config cfg;
    char err[160];

    test_endpoints();
    CHECK(peer_open(&gcs, MAVLINK_COMM_1) == 0);
    CHECK(peer_open(&plant, MAVLINK_COMM_2) == 0);
    memset(&cfg, 0, sizeof cfg);
    cfg.bind.addr = 0x7F000001u;
    cfg.bind.port = 0;
    cfg.gcs.addr = 0x7F000001u;
    cfg.gcs.port = gcs.port;
    cfg.plant.addr = 0x7F000001u;
    cfg.plant.port = plant.port;
    cfg.has_plant = true;
    cfg.sysid = 1;
    cfg.compid = 1;
    cfg.chan = MAVLINK_COMM_0;
    CHECK(mav_udp_open(&m, &cfg, err, sizeof err) == 0);
    CHECK(m.bound_port != 0u);
    hs.user = &log_;
    hs.on_engage = h_engage;
    hs.on_sensor = h_sensor;

    /* binding a port in use fails with a message */
    mav_udp m2;
    cfg.bind.port = m.bound_port;
    CHECK(mav_udp_open(&m2, &cfg, err, sizeof err) != 0 && strstr(err, "bind") != NULL);

    test_engage();
    test_sensor_and_errors();
    test_send();
    test_params();
    test_key_file();
    test_signing(cfg);
    mav_udp_close(&m);
    peer_close(&gcs);
    peer_close(&plant);
    return test_report("test_mav_udp");
}
