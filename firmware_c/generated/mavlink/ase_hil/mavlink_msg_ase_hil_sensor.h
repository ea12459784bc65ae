#pragma once
// MESSAGE ASE_HIL_SENSOR PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_ASE_HIL_SENSOR 44100


typedef struct __mavlink_ase_hil_sensor_t {
 uint64_t time_usec; /*< [us] Plant time of the sample.*/
 uint32_t sample; /*<  Plant sample counter k.*/
 float tip_accel_le; /*< [g] Wing-tip accelerometer, leading edge.*/
 float tip_accel_te; /*< [g] Wing-tip accelerometer, trailing edge.*/
 float fus_roll; /*< [deg] Fuselage roll attitude sensor.*/
 float fus_yaw; /*< [deg] Fuselage yaw attitude sensor.*/
 uint8_t valid; /*<  Bit 0..3: LE, TE, roll, yaw valid.*/
} mavlink_ase_hil_sensor_t;

#define MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN 29
#define MAVLINK_MSG_ID_ASE_HIL_SENSOR_MIN_LEN 29
#define MAVLINK_MSG_ID_44100_LEN 29
#define MAVLINK_MSG_ID_44100_MIN_LEN 29

#define MAVLINK_MSG_ID_ASE_HIL_SENSOR_CRC 150
#define MAVLINK_MSG_ID_44100_CRC 150



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_ASE_HIL_SENSOR { \
    44100, \
    "ASE_HIL_SENSOR", \
    7, \
    {  { "time_usec", NULL, MAVLINK_TYPE_UINT64_T, 0, 0, offsetof(mavlink_ase_hil_sensor_t, time_usec) }, \
         { "sample", NULL, MAVLINK_TYPE_UINT32_T, 0, 8, offsetof(mavlink_ase_hil_sensor_t, sample) }, \
         { "tip_accel_le", NULL, MAVLINK_TYPE_FLOAT, 0, 12, offsetof(mavlink_ase_hil_sensor_t, tip_accel_le) }, \
         { "tip_accel_te", NULL, MAVLINK_TYPE_FLOAT, 0, 16, offsetof(mavlink_ase_hil_sensor_t, tip_accel_te) }, \
         { "fus_roll", NULL, MAVLINK_TYPE_FLOAT, 0, 20, offsetof(mavlink_ase_hil_sensor_t, fus_roll) }, \
         { "fus_yaw", NULL, MAVLINK_TYPE_FLOAT, 0, 24, offsetof(mavlink_ase_hil_sensor_t, fus_yaw) }, \
         { "valid", NULL, MAVLINK_TYPE_UINT8_T, 0, 28, offsetof(mavlink_ase_hil_sensor_t, valid) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_ASE_HIL_SENSOR { \
    "ASE_HIL_SENSOR", \
    7, \
    {  { "time_usec", NULL, MAVLINK_TYPE_UINT64_T, 0, 0, offsetof(mavlink_ase_hil_sensor_t, time_usec) }, \
         { "sample", NULL, MAVLINK_TYPE_UINT32_T, 0, 8, offsetof(mavlink_ase_hil_sensor_t, sample) }, \
         { "tip_accel_le", NULL, MAVLINK_TYPE_FLOAT, 0, 12, offsetof(mavlink_ase_hil_sensor_t, tip_accel_le) }, \
         { "tip_accel_te", NULL, MAVLINK_TYPE_FLOAT, 0, 16, offsetof(mavlink_ase_hil_sensor_t, tip_accel_te) }, \
         { "fus_roll", NULL, MAVLINK_TYPE_FLOAT, 0, 20, offsetof(mavlink_ase_hil_sensor_t, fus_roll) }, \
         { "fus_yaw", NULL, MAVLINK_TYPE_FLOAT, 0, 24, offsetof(mavlink_ase_hil_sensor_t, fus_yaw) }, \
         { "valid", NULL, MAVLINK_TYPE_UINT8_T, 0, 28, offsetof(mavlink_ase_hil_sensor_t, valid) }, \
         } \
}
#endif

/**
 * @brief Pack a ase_hil_sensor message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param time_usec [us] Plant time of the sample.
 * @param sample  Plant sample counter k.
 * @param tip_accel_le [g] Wing-tip accelerometer, leading edge.
 * @param tip_accel_te [g] Wing-tip accelerometer, trailing edge.
 * @param fus_roll [deg] Fuselage roll attitude sensor.
 * @param fus_yaw [deg] Fuselage yaw attitude sensor.
 * @param valid  Bit 0..3: LE, TE, roll, yaw valid.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_ase_hil_sensor_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               uint64_t time_usec, uint32_t sample, float tip_accel_le, float tip_accel_te, float fus_roll, float fus_yaw, uint8_t valid)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN];
    _mav_put_uint64_t(buf, 0, time_usec);
    _mav_put_uint32_t(buf, 8, sample);
    _mav_put_float(buf, 12, tip_accel_le);
    _mav_put_float(buf, 16, tip_accel_te);
    _mav_put_float(buf, 20, fus_roll);
    _mav_put_float(buf, 24, fus_yaw);
    _mav_put_uint8_t(buf, 28, valid);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN);
#else
    mavlink_ase_hil_sensor_t packet;
    packet.time_usec = time_usec;
    packet.sample = sample;
    packet.tip_accel_le = tip_accel_le;
    packet.tip_accel_te = tip_accel_te;
    packet.fus_roll = fus_roll;
    packet.fus_yaw = fus_yaw;
    packet.valid = valid;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_ASE_HIL_SENSOR;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_ASE_HIL_SENSOR_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_CRC);
}

/**
 * @brief Pack a ase_hil_sensor message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param time_usec [us] Plant time of the sample.
 * @param sample  Plant sample counter k.
 * @param tip_accel_le [g] Wing-tip accelerometer, leading edge.
 * @param tip_accel_te [g] Wing-tip accelerometer, trailing edge.
 * @param fus_roll [deg] Fuselage roll attitude sensor.
 * @param fus_yaw [deg] Fuselage yaw attitude sensor.
 * @param valid  Bit 0..3: LE, TE, roll, yaw valid.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_ase_hil_sensor_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               uint64_t time_usec, uint32_t sample, float tip_accel_le, float tip_accel_te, float fus_roll, float fus_yaw, uint8_t valid)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN];
    _mav_put_uint64_t(buf, 0, time_usec);
    _mav_put_uint32_t(buf, 8, sample);
    _mav_put_float(buf, 12, tip_accel_le);
    _mav_put_float(buf, 16, tip_accel_te);
    _mav_put_float(buf, 20, fus_roll);
    _mav_put_float(buf, 24, fus_yaw);
    _mav_put_uint8_t(buf, 28, valid);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN);
#else
    mavlink_ase_hil_sensor_t packet;
    packet.time_usec = time_usec;
    packet.sample = sample;
    packet.tip_accel_le = tip_accel_le;
    packet.tip_accel_te = tip_accel_te;
    packet.fus_roll = fus_roll;
    packet.fus_yaw = fus_yaw;
    packet.valid = valid;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_ASE_HIL_SENSOR;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_ASE_HIL_SENSOR_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_ASE_HIL_SENSOR_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN);
#endif
}

/**
 * @brief Pack a ase_hil_sensor message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param time_usec [us] Plant time of the sample.
 * @param sample  Plant sample counter k.
 * @param tip_accel_le [g] Wing-tip accelerometer, leading edge.
 * @param tip_accel_te [g] Wing-tip accelerometer, trailing edge.
 * @param fus_roll [deg] Fuselage roll attitude sensor.
 * @param fus_yaw [deg] Fuselage yaw attitude sensor.
 * @param valid  Bit 0..3: LE, TE, roll, yaw valid.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_ase_hil_sensor_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   uint64_t time_usec,uint32_t sample,float tip_accel_le,float tip_accel_te,float fus_roll,float fus_yaw,uint8_t valid)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN];
    _mav_put_uint64_t(buf, 0, time_usec);
    _mav_put_uint32_t(buf, 8, sample);
    _mav_put_float(buf, 12, tip_accel_le);
    _mav_put_float(buf, 16, tip_accel_te);
    _mav_put_float(buf, 20, fus_roll);
    _mav_put_float(buf, 24, fus_yaw);
    _mav_put_uint8_t(buf, 28, valid);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN);
#else
    mavlink_ase_hil_sensor_t packet;
    packet.time_usec = time_usec;
    packet.sample = sample;
    packet.tip_accel_le = tip_accel_le;
    packet.tip_accel_te = tip_accel_te;
    packet.fus_roll = fus_roll;
    packet.fus_yaw = fus_yaw;
    packet.valid = valid;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_ASE_HIL_SENSOR;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_ASE_HIL_SENSOR_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_CRC);
}

/**
 * @brief Encode a ase_hil_sensor struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param ase_hil_sensor C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_ase_hil_sensor_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_ase_hil_sensor_t* ase_hil_sensor)
{
    return mavlink_msg_ase_hil_sensor_pack(system_id, component_id, msg, ase_hil_sensor->time_usec, ase_hil_sensor->sample, ase_hil_sensor->tip_accel_le, ase_hil_sensor->tip_accel_te, ase_hil_sensor->fus_roll, ase_hil_sensor->fus_yaw, ase_hil_sensor->valid);
}

/**
 * @brief Encode a ase_hil_sensor struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param ase_hil_sensor C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_ase_hil_sensor_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_ase_hil_sensor_t* ase_hil_sensor)
{
    return mavlink_msg_ase_hil_sensor_pack_chan(system_id, component_id, chan, msg, ase_hil_sensor->time_usec, ase_hil_sensor->sample, ase_hil_sensor->tip_accel_le, ase_hil_sensor->tip_accel_te, ase_hil_sensor->fus_roll, ase_hil_sensor->fus_yaw, ase_hil_sensor->valid);
}

/**
 * @brief Encode a ase_hil_sensor struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param ase_hil_sensor C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_ase_hil_sensor_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_ase_hil_sensor_t* ase_hil_sensor)
{
    return mavlink_msg_ase_hil_sensor_pack_status(system_id, component_id, _status, msg,  ase_hil_sensor->time_usec, ase_hil_sensor->sample, ase_hil_sensor->tip_accel_le, ase_hil_sensor->tip_accel_te, ase_hil_sensor->fus_roll, ase_hil_sensor->fus_yaw, ase_hil_sensor->valid);
}

/**
 * @brief Send a ase_hil_sensor message
 * @param chan MAVLink channel to send the message
 *
 * @param time_usec [us] Plant time of the sample.
 * @param sample  Plant sample counter k.
 * @param tip_accel_le [g] Wing-tip accelerometer, leading edge.
 * @param tip_accel_te [g] Wing-tip accelerometer, trailing edge.
 * @param fus_roll [deg] Fuselage roll attitude sensor.
 * @param fus_yaw [deg] Fuselage yaw attitude sensor.
 * @param valid  Bit 0..3: LE, TE, roll, yaw valid.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_ase_hil_sensor_send(mavlink_channel_t chan, uint64_t time_usec, uint32_t sample, float tip_accel_le, float tip_accel_te, float fus_roll, float fus_yaw, uint8_t valid)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN];
    _mav_put_uint64_t(buf, 0, time_usec);
    _mav_put_uint32_t(buf, 8, sample);
    _mav_put_float(buf, 12, tip_accel_le);
    _mav_put_float(buf, 16, tip_accel_te);
    _mav_put_float(buf, 20, fus_roll);
    _mav_put_float(buf, 24, fus_yaw);
    _mav_put_uint8_t(buf, 28, valid);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_ASE_HIL_SENSOR, buf, MAVLINK_MSG_ID_ASE_HIL_SENSOR_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_CRC);
#else
    mavlink_ase_hil_sensor_t packet;
    packet.time_usec = time_usec;
    packet.sample = sample;
    packet.tip_accel_le = tip_accel_le;
    packet.tip_accel_te = tip_accel_te;
    packet.fus_roll = fus_roll;
    packet.fus_yaw = fus_yaw;
    packet.valid = valid;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_ASE_HIL_SENSOR, (const char *)&packet, MAVLINK_MSG_ID_ASE_HIL_SENSOR_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_CRC);
#endif
}

/**
 * @brief Send a ase_hil_sensor message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_ase_hil_sensor_send_struct(mavlink_channel_t chan, const mavlink_ase_hil_sensor_t* ase_hil_sensor)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_ase_hil_sensor_send(chan, ase_hil_sensor->time_usec, ase_hil_sensor->sample, ase_hil_sensor->tip_accel_le, ase_hil_sensor->tip_accel_te, ase_hil_sensor->fus_roll, ase_hil_sensor->fus_yaw, ase_hil_sensor->valid);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_ASE_HIL_SENSOR, (const char *)ase_hil_sensor, MAVLINK_MSG_ID_ASE_HIL_SENSOR_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_CRC);
#endif
}

#if MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_ase_hil_sensor_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  uint64_t time_usec, uint32_t sample, float tip_accel_le, float tip_accel_te, float fus_roll, float fus_yaw, uint8_t valid)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_uint64_t(buf, 0, time_usec);
    _mav_put_uint32_t(buf, 8, sample);
    _mav_put_float(buf, 12, tip_accel_le);
    _mav_put_float(buf, 16, tip_accel_te);
    _mav_put_float(buf, 20, fus_roll);
    _mav_put_float(buf, 24, fus_yaw);
    _mav_put_uint8_t(buf, 28, valid);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_ASE_HIL_SENSOR, buf, MAVLINK_MSG_ID_ASE_HIL_SENSOR_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_CRC);
#else
    mavlink_ase_hil_sensor_t *packet = (mavlink_ase_hil_sensor_t *)msgbuf;
    packet->time_usec = time_usec;
    packet->sample = sample;
    packet->tip_accel_le = tip_accel_le;
    packet->tip_accel_te = tip_accel_te;
    packet->fus_roll = fus_roll;
    packet->fus_yaw = fus_yaw;
    packet->valid = valid;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_ASE_HIL_SENSOR, (const char *)packet, MAVLINK_MSG_ID_ASE_HIL_SENSOR_MIN_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN, MAVLINK_MSG_ID_ASE_HIL_SENSOR_CRC);
#endif
}
#endif

#endif

// MESSAGE ASE_HIL_SENSOR UNPACKING


/**
 * @brief Get field time_usec from ase_hil_sensor message
 *
 * @return [us] Plant time of the sample.
 */
static inline uint64_t mavlink_msg_ase_hil_sensor_get_time_usec(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint64_t(msg,  0);
}

/**
 * @brief Get field sample from ase_hil_sensor message
 *
 * @return  Plant sample counter k.
 */
static inline uint32_t mavlink_msg_ase_hil_sensor_get_sample(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  8);
}

/**
 * @brief Get field tip_accel_le from ase_hil_sensor message
 *
 * @return [g] Wing-tip accelerometer, leading edge.
 */
static inline float mavlink_msg_ase_hil_sensor_get_tip_accel_le(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  12);
}

/**
 * @brief Get field tip_accel_te from ase_hil_sensor message
 *
 * @return [g] Wing-tip accelerometer, trailing edge.
 */
static inline float mavlink_msg_ase_hil_sensor_get_tip_accel_te(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  16);
}

/**
 * @brief Get field fus_roll from ase_hil_sensor message
 *
 * @return [deg] Fuselage roll attitude sensor.
 */
static inline float mavlink_msg_ase_hil_sensor_get_fus_roll(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  20);
}

/**
 * @brief Get field fus_yaw from ase_hil_sensor message
 *
 * @return [deg] Fuselage yaw attitude sensor.
 */
static inline float mavlink_msg_ase_hil_sensor_get_fus_yaw(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  24);
}

/**
 * @brief Get field valid from ase_hil_sensor message
 *
 * @return  Bit 0..3: LE, TE, roll, yaw valid.
 */
static inline uint8_t mavlink_msg_ase_hil_sensor_get_valid(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  28);
}

/**
 * @brief Decode a ase_hil_sensor message into a struct
 *
 * @param msg The message to decode
 * @param ase_hil_sensor C-struct to decode the message contents into
 */
static inline void mavlink_msg_ase_hil_sensor_decode(const mavlink_message_t* msg, mavlink_ase_hil_sensor_t* ase_hil_sensor)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    ase_hil_sensor->time_usec = mavlink_msg_ase_hil_sensor_get_time_usec(msg);
    ase_hil_sensor->sample = mavlink_msg_ase_hil_sensor_get_sample(msg);
    ase_hil_sensor->tip_accel_le = mavlink_msg_ase_hil_sensor_get_tip_accel_le(msg);
    ase_hil_sensor->tip_accel_te = mavlink_msg_ase_hil_sensor_get_tip_accel_te(msg);
    ase_hil_sensor->fus_roll = mavlink_msg_ase_hil_sensor_get_fus_roll(msg);
    ase_hil_sensor->fus_yaw = mavlink_msg_ase_hil_sensor_get_fus_yaw(msg);
    ase_hil_sensor->valid = mavlink_msg_ase_hil_sensor_get_valid(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN? msg->len : MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN;
        memset(ase_hil_sensor, 0, MAVLINK_MSG_ID_ASE_HIL_SENSOR_LEN);
    memcpy(ase_hil_sensor, _MAV_PAYLOAD(msg), len);
#endif
}
