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

void fw_mav_init(fw_mav *m, uint8_t sysid, uint8_t compid, fw_mav_write_fn write, void *write_ctx,
                 fw_mav_engage_fn on_engage, void *user)
{
    memset(m, 0, sizeof *m);
    m->sysid = sysid;
    m->compid = compid;
    m->write = write;
    m->write_ctx = write_ctx;
    m->on_engage = on_engage;
    m->user = user;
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
        if (got == MAVLINK_FRAMING_OK) {
            dispatch(m);
        } else if (got == MAVLINK_FRAMING_BAD_CRC && mavlink_get_msg_entry(m->rx.msgid) == NULL) {
            m->n.unhandled++; /* an id we have no CRC_EXTRA for: not ours, not corrupt */
        } else if (got == MAVLINK_FRAMING_BAD_CRC || got == MAVLINK_FRAMING_BAD_SIGNATURE) {
            m->n.parse_errors++;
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
