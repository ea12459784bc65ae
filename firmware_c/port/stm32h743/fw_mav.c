/* fw_mav.c - see fw_mav.h. */
#include "fw_mav.h"

#include <stddef.h>
#include <string.h>

#include "link_types.h"

/* The reduced MAVLINK_MESSAGE_CRCS of fw_mav.h, against the dialect (one assertion per
   number, so a stale entry names itself). */
#define FW_MAV_STALE "fw_mav.h's CRC_EXTRA table is stale: update it from the dialect"
_Static_assert(MAVLINK_MSG_ID_HEARTBEAT == 0, FW_MAV_STALE);
_Static_assert(MAVLINK_MSG_ID_HEARTBEAT_CRC == 50, FW_MAV_STALE);
_Static_assert(MAVLINK_MSG_ID_HEARTBEAT_MIN_LEN == 9, FW_MAV_STALE);
_Static_assert(MAVLINK_MSG_ID_HEARTBEAT_LEN == 9, FW_MAV_STALE);
_Static_assert(MAVLINK_MSG_ID_COMMAND_INT == 75, FW_MAV_STALE);
_Static_assert(MAVLINK_MSG_ID_COMMAND_INT_CRC == 158, FW_MAV_STALE);
_Static_assert(MAVLINK_MSG_ID_COMMAND_INT_MIN_LEN == 35, FW_MAV_STALE);
_Static_assert(MAVLINK_MSG_ID_COMMAND_INT_LEN == 35, FW_MAV_STALE);
_Static_assert(offsetof(mavlink_command_int_t, target_system) == 30, FW_MAV_STALE);
_Static_assert(offsetof(mavlink_command_int_t, target_component) == 31, FW_MAV_STALE);
_Static_assert(MAVLINK_MSG_ID_COMMAND_LONG == 76, FW_MAV_STALE);
_Static_assert(MAVLINK_MSG_ID_COMMAND_LONG_CRC == 152, FW_MAV_STALE);
_Static_assert(MAVLINK_MSG_ID_COMMAND_LONG_MIN_LEN == 33, FW_MAV_STALE);
_Static_assert(MAVLINK_MSG_ID_COMMAND_LONG_LEN == 33, FW_MAV_STALE);
_Static_assert(offsetof(mavlink_command_long_t, target_system) == 30, FW_MAV_STALE);
_Static_assert(offsetof(mavlink_command_long_t, target_component) == 31, FW_MAV_STALE);

/* Taken unsigned when signing is on: heartbeats only (they just count). */
static bool accept_unsigned(const mavlink_status_t *status, uint32_t msgid)
{
    (void)status;
    return msgid == MAVLINK_MSG_ID_HEARTBEAT;
}

void fw_mav_init(fw_mav *m, uint8_t sysid, uint8_t compid, fw_mav_write_fn write, void *write_ctx,
                 fw_mav_engage_fn on_engage, void *user, const uint8_t *key,
                 uint64_t timestamp0)
{
    memset(m, 0, sizeof *m);
    m->sysid = sysid;
    m->compid = compid;
    m->write = write;
    m->write_ctx = write_ctx;
    m->on_engage = on_engage;
    m->user = user;
    if (key != NULL) {
        memcpy(m->signing.secret_key, key, FW_MAV_KEY_LEN);
        m->signing.timestamp = timestamp0;
        m->signing.accept_unsigned_callback = accept_unsigned;
        m->status.signing = &m->signing;
        m->status.signing_streams = &m->streams;
    }
}

void fw_mav_tick(fw_mav *m, uint32_t units)
{
    m->signing.timestamp += units;
}

/* A message the signing check refused: counted by why. */
static void refused(fw_mav *m)
{
    if ((m->rx.incompat_flags & MAVLINK_IFLAG_SIGNED) == 0u) {
        m->n.unsigned_refused++;
    } else if (m->signing.last_status == MAVLINK_SIGNING_STATUS_OLD_TIMESTAMP ||
               m->signing.last_status == MAVLINK_SIGNING_STATUS_REPLAY) {
        m->n.replayed++;
    } else if (m->signing.last_status == MAVLINK_SIGNING_STATUS_TOO_MANY_STREAMS) {
        m->n.streams_full++;
    } else {
        m->n.bad_signature++;
    }
    m->signing.last_status = MAVLINK_SIGNING_STATUS_NONE;
}

static void send(fw_mav *m, const mavlink_message_t *msg)
{
    uint8_t buf[MAVLINK_MAX_PACKET_LEN];
    const uint16_t len = mavlink_msg_to_send_buffer(buf, msg);
    if (m->write != NULL && m->write(m->write_ctx, buf, len)) {
        m->n.tx_messages++;
    } else {
        m->n.tx_dropped++;
    }
}

static bool for_us(const fw_mav *m, uint8_t sys, uint8_t comp)
{
    return (sys == 0u || sys == m->sysid) && (comp == 0u || comp == m->compid);
}

static void ack(fw_mav *m, uint16_t command, uint8_t result)
{
    mavlink_message_t msg;
    (void)mavlink_msg_command_ack_pack_status(m->sysid, m->compid, &m->status, &msg, command,
                                              result, 0, 0, m->rx.sysid, m->rx.compid);
    send(m, &msg);
    m->n.commands++;
}

static uint8_t engage_result(const fw_mav *m, float param1)
{
    if (m->on_engage == NULL) {
        return MAV_RESULT_UNSUPPORTED;
    }
    bool engage = false;
    return link_engage_param(param1, &engage) ? m->on_engage(m->user, engage)
                                              : MAV_RESULT_DENIED;
}

static void dispatch(fw_mav *m)
{
    m->n.messages++;
    switch (m->rx.msgid) {
    case MAVLINK_MSG_ID_COMMAND_LONG: {
        mavlink_command_long_t c;
        mavlink_msg_command_long_decode(&m->rx, &c);
        if (!for_us(m, c.target_system, c.target_component)) {
            m->n.not_for_us++;
            break;
        }
        ack(m, c.command,
            c.command == MAV_CMD_ASE_ENGAGE ? engage_result(m, c.param1) : MAV_RESULT_UNSUPPORTED);
        break;
    }
    case MAVLINK_MSG_ID_COMMAND_INT: {
        mavlink_command_int_t c;
        mavlink_msg_command_int_decode(&m->rx, &c);
        if (!for_us(m, c.target_system, c.target_component)) {
            m->n.not_for_us++;
            break;
        }
        /* answered, so a GCS that tries COMMAND_INT first learns to fall back */
        ack(m, c.command,
            c.command == MAV_CMD_ASE_ENGAGE ? MAV_RESULT_COMMAND_LONG_ONLY : MAV_RESULT_UNSUPPORTED);
        break;
    }
    case MAVLINK_MSG_ID_HEARTBEAT:
        m->n.heartbeats++;
        break;
    default:
        m->n.unhandled++;
        break;
    }
}

void fw_mav_rx(fw_mav *m, const uint8_t *buf, size_t len)
{
    for (size_t i = 0u; i < len; ++i) {
        const uint8_t got = mavlink_frame_char_buffer(&m->rx, &m->status, buf[i], NULL, NULL);
        if (m->status.parse_state == MAVLINK_PARSE_STATE_SIGNATURE_WAIT_BAD_CRC) {
            continue; /* a bad CRC with a signature to come: judged once, after it */
        }
        if (got == MAVLINK_FRAMING_OK) {
            if (m->signing.last_status == MAVLINK_SIGNING_STATUS_OK) {
                m->n.signed_ok++;
                m->signing.last_status = MAVLINK_SIGNING_STATUS_NONE;
            }
            dispatch(m);
        } else if (got == MAVLINK_FRAMING_BAD_CRC && mavlink_get_msg_entry(m->rx.msgid) == NULL) {
            m->n.unhandled++; /* an id we have no CRC_EXTRA for: not ours, not corrupt */
        } else if (got == MAVLINK_FRAMING_BAD_CRC) {
            m->n.parse_errors++;
        } else if (got == MAVLINK_FRAMING_BAD_SIGNATURE) {
            refused(m);
        }
    }
}

void fw_mav_send_heartbeat(fw_mav *m, uint8_t base_mode, uint32_t custom_mode, uint8_t state)
{
    mavlink_message_t msg;
    (void)mavlink_msg_heartbeat_pack_status(m->sysid, m->compid, &m->status, &msg,
                                            MAV_TYPE_FIXED_WING, MAV_AUTOPILOT_GENERIC, base_mode,
                                            custom_mode, state);
    send(m, &msg);
}

void fw_mav_send_status(fw_mav *m, const mavlink_ase_ctrl_status_t *s)
{
    mavlink_message_t msg;
    (void)mavlink_msg_ase_ctrl_status_encode_status(m->sysid, m->compid, &m->status, &msg, s);
    send(m, &msg);
}
