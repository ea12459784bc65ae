/* test_mav_udp.c - the MAVLink/UDP module over real loopback sockets: engage command and
   its ACK, sensor decoding, targeting, bad CRC, truncation, garbage, and what we send. */
#include <string.h>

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
    mav_udp_close(&m);
    peer_close(&gcs);
    peer_close(&plant);
    return test_report("test_mav_udp");
}
