#pragma once
// MESSAGE ASE_HIL_COMMAND PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_ASE_HIL_COMMAND 44101


typedef struct __mavlink_ase_hil_command_t {
 uint32_t sample_echo; /*<  Sample counter of the sensor sample the command was computed from.*/
 float ail; /*< [deg] Aileron command.*/
 float tef; /*< [deg] Trailing-edge flap command.*/
 float ilef; /*< [deg] Inboard leading-edge flap command.*/
 float olef; /*< [deg] Outboard leading-edge flap command.*/
} mavlink_ase_hil_command_t;

#define MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN 20
#define MAVLINK_MSG_ID_ASE_HIL_COMMAND_MIN_LEN 20
#define MAVLINK_MSG_ID_44101_LEN 20
#define MAVLINK_MSG_ID_44101_MIN_LEN 20

#define MAVLINK_MSG_ID_ASE_HIL_COMMAND_CRC 93
#define MAVLINK_MSG_ID_44101_CRC 93



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_ASE_HIL_COMMAND { \
    44101, \
    "ASE_HIL_COMMAND", \
    5, \
    {  { "sample_echo", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_ase_hil_command_t, sample_echo) }, \
         { "ail", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_ase_hil_command_t, ail) }, \
         { "tef", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_ase_hil_command_t, tef) }, \
         { "ilef", NULL, MAVLINK_TYPE_FLOAT, 0, 12, offsetof(mavlink_ase_hil_command_t, ilef) }, \
         { "olef", NULL, MAVLINK_TYPE_FLOAT, 0, 16, offsetof(mavlink_ase_hil_command_t, olef) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_ASE_HIL_COMMAND { \
    "ASE_HIL_COMMAND", \
    5, \
    {  { "sample_echo", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_ase_hil_command_t, sample_echo) }, \
         { "ail", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_ase_hil_command_t, ail) }, \
         { "tef", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_ase_hil_command_t, tef) }, \
         { "ilef", NULL, MAVLINK_TYPE_FLOAT, 0, 12, offsetof(mavlink_ase_hil_command_t, ilef) }, \
         { "olef", NULL, MAVLINK_TYPE_FLOAT, 0, 16, offsetof(mavlink_ase_hil_command_t, olef) }, \
         } \
}
#endif

/**
 * @brief Pack a ase_hil_command message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param sample_echo  Sample counter of the sensor sample the command was computed from.
 * @param ail [deg] Aileron command.
 * @param tef [deg] Trailing-edge flap command.
 * @param ilef [deg] Inboard leading-edge flap command.
 * @param olef [deg] Outboard leading-edge flap command.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_ase_hil_command_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               uint32_t sample_echo, float ail, float tef, float ilef, float olef)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN];
    _mav_put_uint32_t(buf, 0, sample_echo);
    _mav_put_float(buf, 4, ail);
    _mav_put_float(buf, 8, tef);
    _mav_put_float(buf, 12, ilef);
    _mav_put_float(buf, 16, olef);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN);
#else
    mavlink_ase_hil_command_t packet;
    packet.sample_echo = sample_echo;
    packet.ail = ail;
    packet.tef = tef;
    packet.ilef = ilef;
    packet.olef = olef;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_ASE_HIL_COMMAND;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_ASE_HIL_COMMAND_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_CRC);
}

/**
 * @brief Pack a ase_hil_command message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param sample_echo  Sample counter of the sensor sample the command was computed from.
 * @param ail [deg] Aileron command.
 * @param tef [deg] Trailing-edge flap command.
 * @param ilef [deg] Inboard leading-edge flap command.
 * @param olef [deg] Outboard leading-edge flap command.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_ase_hil_command_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               uint32_t sample_echo, float ail, float tef, float ilef, float olef)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN];
    _mav_put_uint32_t(buf, 0, sample_echo);
    _mav_put_float(buf, 4, ail);
    _mav_put_float(buf, 8, tef);
    _mav_put_float(buf, 12, ilef);
    _mav_put_float(buf, 16, olef);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN);
#else
    mavlink_ase_hil_command_t packet;
    packet.sample_echo = sample_echo;
    packet.ail = ail;
    packet.tef = tef;
    packet.ilef = ilef;
    packet.olef = olef;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_ASE_HIL_COMMAND;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_ASE_HIL_COMMAND_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_ASE_HIL_COMMAND_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN);
#endif
}

/**
 * @brief Pack a ase_hil_command message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param sample_echo  Sample counter of the sensor sample the command was computed from.
 * @param ail [deg] Aileron command.
 * @param tef [deg] Trailing-edge flap command.
 * @param ilef [deg] Inboard leading-edge flap command.
 * @param olef [deg] Outboard leading-edge flap command.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_ase_hil_command_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   uint32_t sample_echo,float ail,float tef,float ilef,float olef)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN];
    _mav_put_uint32_t(buf, 0, sample_echo);
    _mav_put_float(buf, 4, ail);
    _mav_put_float(buf, 8, tef);
    _mav_put_float(buf, 12, ilef);
    _mav_put_float(buf, 16, olef);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN);
#else
    mavlink_ase_hil_command_t packet;
    packet.sample_echo = sample_echo;
    packet.ail = ail;
    packet.tef = tef;
    packet.ilef = ilef;
    packet.olef = olef;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_ASE_HIL_COMMAND;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_ASE_HIL_COMMAND_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_CRC);
}

/**
 * @brief Encode a ase_hil_command struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param ase_hil_command C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_ase_hil_command_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_ase_hil_command_t* ase_hil_command)
{
    return mavlink_msg_ase_hil_command_pack(system_id, component_id, msg, ase_hil_command->sample_echo, ase_hil_command->ail, ase_hil_command->tef, ase_hil_command->ilef, ase_hil_command->olef);
}

/**
 * @brief Encode a ase_hil_command struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param ase_hil_command C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_ase_hil_command_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_ase_hil_command_t* ase_hil_command)
{
    return mavlink_msg_ase_hil_command_pack_chan(system_id, component_id, chan, msg, ase_hil_command->sample_echo, ase_hil_command->ail, ase_hil_command->tef, ase_hil_command->ilef, ase_hil_command->olef);
}

/**
 * @brief Encode a ase_hil_command struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param ase_hil_command C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_ase_hil_command_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_ase_hil_command_t* ase_hil_command)
{
    return mavlink_msg_ase_hil_command_pack_status(system_id, component_id, _status, msg,  ase_hil_command->sample_echo, ase_hil_command->ail, ase_hil_command->tef, ase_hil_command->ilef, ase_hil_command->olef);
}

/**
 * @brief Send a ase_hil_command message
 * @param chan MAVLink channel to send the message
 *
 * @param sample_echo  Sample counter of the sensor sample the command was computed from.
 * @param ail [deg] Aileron command.
 * @param tef [deg] Trailing-edge flap command.
 * @param ilef [deg] Inboard leading-edge flap command.
 * @param olef [deg] Outboard leading-edge flap command.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_ase_hil_command_send(mavlink_channel_t chan, uint32_t sample_echo, float ail, float tef, float ilef, float olef)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN];
    _mav_put_uint32_t(buf, 0, sample_echo);
    _mav_put_float(buf, 4, ail);
    _mav_put_float(buf, 8, tef);
    _mav_put_float(buf, 12, ilef);
    _mav_put_float(buf, 16, olef);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_ASE_HIL_COMMAND, buf, MAVLINK_MSG_ID_ASE_HIL_COMMAND_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_CRC);
#else
    mavlink_ase_hil_command_t packet;
    packet.sample_echo = sample_echo;
    packet.ail = ail;
    packet.tef = tef;
    packet.ilef = ilef;
    packet.olef = olef;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_ASE_HIL_COMMAND, (const char *)&packet, MAVLINK_MSG_ID_ASE_HIL_COMMAND_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_CRC);
#endif
}

/**
 * @brief Send a ase_hil_command message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_ase_hil_command_send_struct(mavlink_channel_t chan, const mavlink_ase_hil_command_t* ase_hil_command)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_ase_hil_command_send(chan, ase_hil_command->sample_echo, ase_hil_command->ail, ase_hil_command->tef, ase_hil_command->ilef, ase_hil_command->olef);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_ASE_HIL_COMMAND, (const char *)ase_hil_command, MAVLINK_MSG_ID_ASE_HIL_COMMAND_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_CRC);
#endif
}

#if MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_ase_hil_command_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  uint32_t sample_echo, float ail, float tef, float ilef, float olef)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_uint32_t(buf, 0, sample_echo);
    _mav_put_float(buf, 4, ail);
    _mav_put_float(buf, 8, tef);
    _mav_put_float(buf, 12, ilef);
    _mav_put_float(buf, 16, olef);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_ASE_HIL_COMMAND, buf, MAVLINK_MSG_ID_ASE_HIL_COMMAND_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_CRC);
#else
    mavlink_ase_hil_command_t *packet = (mavlink_ase_hil_command_t *)msgbuf;
    packet->sample_echo = sample_echo;
    packet->ail = ail;
    packet->tef = tef;
    packet->ilef = ilef;
    packet->olef = olef;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_ASE_HIL_COMMAND, (const char *)packet, MAVLINK_MSG_ID_ASE_HIL_COMMAND_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN, MAVLINK_MSG_ID_ASE_HIL_COMMAND_CRC);
#endif
}
#endif

#endif

// MESSAGE ASE_HIL_COMMAND UNPACKING


/**
 * @brief Get field sample_echo from ase_hil_command message
 *
 * @return  Sample counter of the sensor sample the command was computed from.
 */
static inline uint32_t mavlink_msg_ase_hil_command_get_sample_echo(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  0);
}

/**
 * @brief Get field ail from ase_hil_command message
 *
 * @return [deg] Aileron command.
 */
static inline float mavlink_msg_ase_hil_command_get_ail(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  4);
}

/**
 * @brief Get field tef from ase_hil_command message
 *
 * @return [deg] Trailing-edge flap command.
 */
static inline float mavlink_msg_ase_hil_command_get_tef(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  8);
}

/**
 * @brief Get field ilef from ase_hil_command message
 *
 * @return [deg] Inboard leading-edge flap command.
 */
static inline float mavlink_msg_ase_hil_command_get_ilef(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  12);
}

/**
 * @brief Get field olef from ase_hil_command message
 *
 * @return [deg] Outboard leading-edge flap command.
 */
static inline float mavlink_msg_ase_hil_command_get_olef(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  16);
}

/**
 * @brief Decode a ase_hil_command message into a struct
 *
 * @param msg The message to decode
 * @param ase_hil_command C-struct to decode the message contents into
 */
static inline void mavlink_msg_ase_hil_command_decode(const mavlink_message_t* msg, mavlink_ase_hil_command_t* ase_hil_command)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    ase_hil_command->sample_echo = mavlink_msg_ase_hil_command_get_sample_echo(msg);
    ase_hil_command->ail = mavlink_msg_ase_hil_command_get_ail(msg);
    ase_hil_command->tef = mavlink_msg_ase_hil_command_get_tef(msg);
    ase_hil_command->ilef = mavlink_msg_ase_hil_command_get_ilef(msg);
    ase_hil_command->olef = mavlink_msg_ase_hil_command_get_olef(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN? msg->len : MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN;
        memset(ase_hil_command, 0, MAVLINK_MSG_ID_ASE_HIL_COMMAND_LEN);
    memcpy(ase_hil_command, _MAV_PAYLOAD(msg), len);
#endif
}
