#pragma once
// MESSAGE ASE_CTRL_STATUS PACKING

#include <stdint.h>

#define MAVLINK_MSG_ID_ASE_CTRL_STATUS 44102

MAVPACKED(
typedef struct __mavlink_ase_ctrl_status_t {
 uint32_t sample; /*<  Sample counter of the last processed sensor sample.*/
 float id_error; /*<  Relative one-step MPE prediction error over the window (0..1).*/
 float step_time_us; /*< [us] Execution time of the last control step.*/
 float step_time_max_us; /*< [us] Maximum step execution time since start.*/
 float wakeup_error_us; /*< [us] Wake-up error of the last period (real-time mode).*/
 uint32_t deadline_misses; /*<  Control periods whose step ended after the next period began.*/
 uint32_t crc_errors; /*<  Frames dropped for a bad CRC.*/
 uint32_t counter_errors; /*<  Samples dropped as stale, repeated or skipped.*/
 uint32_t rx_errors; /*<  Frames dropped as malformed, wrong length, unknown or error frames.*/
 uint32_t sensor_timeouts; /*<  Periods without a fresh sensor sample.*/
 uint8_t mode; /*<  Controller mode.*/
 uint8_t id_state; /*<  Identification state.*/
 uint8_t case_id; /*<  Database case of the initial model.*/
 uint8_t pick_source; /*<  How the design in use (case_id) was chosen at the last switch-on.*/
 float pick_distance; /*<  Weighted wing-tip signature distance of the design in use from the wing's signature at the last switch-on (block 5's residual); -1: none.*/
 uint8_t nearest_case_id; /*<  Database case nearest the wing's signature at the last switch-on, picked or not; 0: none.*/
 float nearest_distance; /*<  Its weighted signature distance: how far the wing is from the database; -1: none.*/
 uint8_t runner_up_case_id; /*<  The second nearest case; 0: none.*/
 float runner_up_distance; /*<  Its weighted signature distance; -1: none.*/
}) mavlink_ase_ctrl_status_t;

#define MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN 58
#define MAVLINK_MSG_ID_ASE_CTRL_STATUS_MIN_LEN 43
#define MAVLINK_MSG_ID_44102_LEN 58
#define MAVLINK_MSG_ID_44102_MIN_LEN 43

#define MAVLINK_MSG_ID_ASE_CTRL_STATUS_CRC 157
#define MAVLINK_MSG_ID_44102_CRC 157



#if MAVLINK_COMMAND_24BIT
#define MAVLINK_MESSAGE_INFO_ASE_CTRL_STATUS { \
    44102, \
    "ASE_CTRL_STATUS", \
    19, \
    {  { "sample", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_ase_ctrl_status_t, sample) }, \
         { "mode", NULL, MAVLINK_TYPE_UINT8_T, 0, 40, offsetof(mavlink_ase_ctrl_status_t, mode) }, \
         { "id_state", NULL, MAVLINK_TYPE_UINT8_T, 0, 41, offsetof(mavlink_ase_ctrl_status_t, id_state) }, \
         { "case_id", NULL, MAVLINK_TYPE_UINT8_T, 0, 42, offsetof(mavlink_ase_ctrl_status_t, case_id) }, \
         { "id_error", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_ase_ctrl_status_t, id_error) }, \
         { "step_time_us", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_ase_ctrl_status_t, step_time_us) }, \
         { "step_time_max_us", NULL, MAVLINK_TYPE_FLOAT, 0, 12, offsetof(mavlink_ase_ctrl_status_t, step_time_max_us) }, \
         { "wakeup_error_us", NULL, MAVLINK_TYPE_FLOAT, 0, 16, offsetof(mavlink_ase_ctrl_status_t, wakeup_error_us) }, \
         { "deadline_misses", NULL, MAVLINK_TYPE_UINT32_T, 0, 20, offsetof(mavlink_ase_ctrl_status_t, deadline_misses) }, \
         { "crc_errors", NULL, MAVLINK_TYPE_UINT32_T, 0, 24, offsetof(mavlink_ase_ctrl_status_t, crc_errors) }, \
         { "counter_errors", NULL, MAVLINK_TYPE_UINT32_T, 0, 28, offsetof(mavlink_ase_ctrl_status_t, counter_errors) }, \
         { "rx_errors", NULL, MAVLINK_TYPE_UINT32_T, 0, 32, offsetof(mavlink_ase_ctrl_status_t, rx_errors) }, \
         { "sensor_timeouts", NULL, MAVLINK_TYPE_UINT32_T, 0, 36, offsetof(mavlink_ase_ctrl_status_t, sensor_timeouts) }, \
         { "pick_source", NULL, MAVLINK_TYPE_UINT8_T, 0, 43, offsetof(mavlink_ase_ctrl_status_t, pick_source) }, \
         { "pick_distance", NULL, MAVLINK_TYPE_FLOAT, 0, 44, offsetof(mavlink_ase_ctrl_status_t, pick_distance) }, \
         { "nearest_case_id", NULL, MAVLINK_TYPE_UINT8_T, 0, 48, offsetof(mavlink_ase_ctrl_status_t, nearest_case_id) }, \
         { "nearest_distance", NULL, MAVLINK_TYPE_FLOAT, 0, 49, offsetof(mavlink_ase_ctrl_status_t, nearest_distance) }, \
         { "runner_up_case_id", NULL, MAVLINK_TYPE_UINT8_T, 0, 53, offsetof(mavlink_ase_ctrl_status_t, runner_up_case_id) }, \
         { "runner_up_distance", NULL, MAVLINK_TYPE_FLOAT, 0, 54, offsetof(mavlink_ase_ctrl_status_t, runner_up_distance) }, \
         } \
}
#else
#define MAVLINK_MESSAGE_INFO_ASE_CTRL_STATUS { \
    "ASE_CTRL_STATUS", \
    19, \
    {  { "sample", NULL, MAVLINK_TYPE_UINT32_T, 0, 0, offsetof(mavlink_ase_ctrl_status_t, sample) }, \
         { "mode", NULL, MAVLINK_TYPE_UINT8_T, 0, 40, offsetof(mavlink_ase_ctrl_status_t, mode) }, \
         { "id_state", NULL, MAVLINK_TYPE_UINT8_T, 0, 41, offsetof(mavlink_ase_ctrl_status_t, id_state) }, \
         { "case_id", NULL, MAVLINK_TYPE_UINT8_T, 0, 42, offsetof(mavlink_ase_ctrl_status_t, case_id) }, \
         { "id_error", NULL, MAVLINK_TYPE_FLOAT, 0, 4, offsetof(mavlink_ase_ctrl_status_t, id_error) }, \
         { "step_time_us", NULL, MAVLINK_TYPE_FLOAT, 0, 8, offsetof(mavlink_ase_ctrl_status_t, step_time_us) }, \
         { "step_time_max_us", NULL, MAVLINK_TYPE_FLOAT, 0, 12, offsetof(mavlink_ase_ctrl_status_t, step_time_max_us) }, \
         { "wakeup_error_us", NULL, MAVLINK_TYPE_FLOAT, 0, 16, offsetof(mavlink_ase_ctrl_status_t, wakeup_error_us) }, \
         { "deadline_misses", NULL, MAVLINK_TYPE_UINT32_T, 0, 20, offsetof(mavlink_ase_ctrl_status_t, deadline_misses) }, \
         { "crc_errors", NULL, MAVLINK_TYPE_UINT32_T, 0, 24, offsetof(mavlink_ase_ctrl_status_t, crc_errors) }, \
         { "counter_errors", NULL, MAVLINK_TYPE_UINT32_T, 0, 28, offsetof(mavlink_ase_ctrl_status_t, counter_errors) }, \
         { "rx_errors", NULL, MAVLINK_TYPE_UINT32_T, 0, 32, offsetof(mavlink_ase_ctrl_status_t, rx_errors) }, \
         { "sensor_timeouts", NULL, MAVLINK_TYPE_UINT32_T, 0, 36, offsetof(mavlink_ase_ctrl_status_t, sensor_timeouts) }, \
         { "pick_source", NULL, MAVLINK_TYPE_UINT8_T, 0, 43, offsetof(mavlink_ase_ctrl_status_t, pick_source) }, \
         { "pick_distance", NULL, MAVLINK_TYPE_FLOAT, 0, 44, offsetof(mavlink_ase_ctrl_status_t, pick_distance) }, \
         { "nearest_case_id", NULL, MAVLINK_TYPE_UINT8_T, 0, 48, offsetof(mavlink_ase_ctrl_status_t, nearest_case_id) }, \
         { "nearest_distance", NULL, MAVLINK_TYPE_FLOAT, 0, 49, offsetof(mavlink_ase_ctrl_status_t, nearest_distance) }, \
         { "runner_up_case_id", NULL, MAVLINK_TYPE_UINT8_T, 0, 53, offsetof(mavlink_ase_ctrl_status_t, runner_up_case_id) }, \
         { "runner_up_distance", NULL, MAVLINK_TYPE_FLOAT, 0, 54, offsetof(mavlink_ase_ctrl_status_t, runner_up_distance) }, \
         } \
}
#endif

/**
 * @brief Pack a ase_ctrl_status message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 *
 * @param sample  Sample counter of the last processed sensor sample.
 * @param mode  Controller mode.
 * @param id_state  Identification state.
 * @param case_id  Database case of the initial model.
 * @param id_error  Relative one-step MPE prediction error over the window (0..1).
 * @param step_time_us [us] Execution time of the last control step.
 * @param step_time_max_us [us] Maximum step execution time since start.
 * @param wakeup_error_us [us] Wake-up error of the last period (real-time mode).
 * @param deadline_misses  Control periods whose step ended after the next period began.
 * @param crc_errors  Frames dropped for a bad CRC.
 * @param counter_errors  Samples dropped as stale, repeated or skipped.
 * @param rx_errors  Frames dropped as malformed, wrong length, unknown or error frames.
 * @param sensor_timeouts  Periods without a fresh sensor sample.
 * @param pick_source  How the design in use (case_id) was chosen at the last switch-on.
 * @param pick_distance  Weighted wing-tip signature distance of the design in use from the wing's signature at the last switch-on (block 5's residual); -1: none.
 * @param nearest_case_id  Database case nearest the wing's signature at the last switch-on, picked or not; 0: none.
 * @param nearest_distance  Its weighted signature distance: how far the wing is from the database; -1: none.
 * @param runner_up_case_id  The second nearest case; 0: none.
 * @param runner_up_distance  Its weighted signature distance; -1: none.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_ase_ctrl_status_pack(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg,
                               uint32_t sample, uint8_t mode, uint8_t id_state, uint8_t case_id, float id_error, float step_time_us, float step_time_max_us, float wakeup_error_us, uint32_t deadline_misses, uint32_t crc_errors, uint32_t counter_errors, uint32_t rx_errors, uint32_t sensor_timeouts, uint8_t pick_source, float pick_distance, uint8_t nearest_case_id, float nearest_distance, uint8_t runner_up_case_id, float runner_up_distance)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN];
    _mav_put_uint32_t(buf, 0, sample);
    _mav_put_float(buf, 4, id_error);
    _mav_put_float(buf, 8, step_time_us);
    _mav_put_float(buf, 12, step_time_max_us);
    _mav_put_float(buf, 16, wakeup_error_us);
    _mav_put_uint32_t(buf, 20, deadline_misses);
    _mav_put_uint32_t(buf, 24, crc_errors);
    _mav_put_uint32_t(buf, 28, counter_errors);
    _mav_put_uint32_t(buf, 32, rx_errors);
    _mav_put_uint32_t(buf, 36, sensor_timeouts);
    _mav_put_uint8_t(buf, 40, mode);
    _mav_put_uint8_t(buf, 41, id_state);
    _mav_put_uint8_t(buf, 42, case_id);
    _mav_put_uint8_t(buf, 43, pick_source);
    _mav_put_float(buf, 44, pick_distance);
    _mav_put_uint8_t(buf, 48, nearest_case_id);
    _mav_put_float(buf, 49, nearest_distance);
    _mav_put_uint8_t(buf, 53, runner_up_case_id);
    _mav_put_float(buf, 54, runner_up_distance);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN);
#else
    mavlink_ase_ctrl_status_t packet;
    packet.sample = sample;
    packet.id_error = id_error;
    packet.step_time_us = step_time_us;
    packet.step_time_max_us = step_time_max_us;
    packet.wakeup_error_us = wakeup_error_us;
    packet.deadline_misses = deadline_misses;
    packet.crc_errors = crc_errors;
    packet.counter_errors = counter_errors;
    packet.rx_errors = rx_errors;
    packet.sensor_timeouts = sensor_timeouts;
    packet.mode = mode;
    packet.id_state = id_state;
    packet.case_id = case_id;
    packet.pick_source = pick_source;
    packet.pick_distance = pick_distance;
    packet.nearest_case_id = nearest_case_id;
    packet.nearest_distance = nearest_distance;
    packet.runner_up_case_id = runner_up_case_id;
    packet.runner_up_distance = runner_up_distance;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_ASE_CTRL_STATUS;
    return mavlink_finalize_message(msg, system_id, component_id, MAVLINK_MSG_ID_ASE_CTRL_STATUS_MIN_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_CRC);
}

/**
 * @brief Pack a ase_ctrl_status message
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 *
 * @param sample  Sample counter of the last processed sensor sample.
 * @param mode  Controller mode.
 * @param id_state  Identification state.
 * @param case_id  Database case of the initial model.
 * @param id_error  Relative one-step MPE prediction error over the window (0..1).
 * @param step_time_us [us] Execution time of the last control step.
 * @param step_time_max_us [us] Maximum step execution time since start.
 * @param wakeup_error_us [us] Wake-up error of the last period (real-time mode).
 * @param deadline_misses  Control periods whose step ended after the next period began.
 * @param crc_errors  Frames dropped for a bad CRC.
 * @param counter_errors  Samples dropped as stale, repeated or skipped.
 * @param rx_errors  Frames dropped as malformed, wrong length, unknown or error frames.
 * @param sensor_timeouts  Periods without a fresh sensor sample.
 * @param pick_source  How the design in use (case_id) was chosen at the last switch-on.
 * @param pick_distance  Weighted wing-tip signature distance of the design in use from the wing's signature at the last switch-on (block 5's residual); -1: none.
 * @param nearest_case_id  Database case nearest the wing's signature at the last switch-on, picked or not; 0: none.
 * @param nearest_distance  Its weighted signature distance: how far the wing is from the database; -1: none.
 * @param runner_up_case_id  The second nearest case; 0: none.
 * @param runner_up_distance  Its weighted signature distance; -1: none.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_ase_ctrl_status_pack_status(uint8_t system_id, uint8_t component_id, mavlink_status_t *_status, mavlink_message_t* msg,
                               uint32_t sample, uint8_t mode, uint8_t id_state, uint8_t case_id, float id_error, float step_time_us, float step_time_max_us, float wakeup_error_us, uint32_t deadline_misses, uint32_t crc_errors, uint32_t counter_errors, uint32_t rx_errors, uint32_t sensor_timeouts, uint8_t pick_source, float pick_distance, uint8_t nearest_case_id, float nearest_distance, uint8_t runner_up_case_id, float runner_up_distance)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN];
    _mav_put_uint32_t(buf, 0, sample);
    _mav_put_float(buf, 4, id_error);
    _mav_put_float(buf, 8, step_time_us);
    _mav_put_float(buf, 12, step_time_max_us);
    _mav_put_float(buf, 16, wakeup_error_us);
    _mav_put_uint32_t(buf, 20, deadline_misses);
    _mav_put_uint32_t(buf, 24, crc_errors);
    _mav_put_uint32_t(buf, 28, counter_errors);
    _mav_put_uint32_t(buf, 32, rx_errors);
    _mav_put_uint32_t(buf, 36, sensor_timeouts);
    _mav_put_uint8_t(buf, 40, mode);
    _mav_put_uint8_t(buf, 41, id_state);
    _mav_put_uint8_t(buf, 42, case_id);
    _mav_put_uint8_t(buf, 43, pick_source);
    _mav_put_float(buf, 44, pick_distance);
    _mav_put_uint8_t(buf, 48, nearest_case_id);
    _mav_put_float(buf, 49, nearest_distance);
    _mav_put_uint8_t(buf, 53, runner_up_case_id);
    _mav_put_float(buf, 54, runner_up_distance);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN);
#else
    mavlink_ase_ctrl_status_t packet;
    packet.sample = sample;
    packet.id_error = id_error;
    packet.step_time_us = step_time_us;
    packet.step_time_max_us = step_time_max_us;
    packet.wakeup_error_us = wakeup_error_us;
    packet.deadline_misses = deadline_misses;
    packet.crc_errors = crc_errors;
    packet.counter_errors = counter_errors;
    packet.rx_errors = rx_errors;
    packet.sensor_timeouts = sensor_timeouts;
    packet.mode = mode;
    packet.id_state = id_state;
    packet.case_id = case_id;
    packet.pick_source = pick_source;
    packet.pick_distance = pick_distance;
    packet.nearest_case_id = nearest_case_id;
    packet.nearest_distance = nearest_distance;
    packet.runner_up_case_id = runner_up_case_id;
    packet.runner_up_distance = runner_up_distance;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_ASE_CTRL_STATUS;
#if MAVLINK_CRC_EXTRA
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_ASE_CTRL_STATUS_MIN_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_CRC);
#else
    return mavlink_finalize_message_buffer(msg, system_id, component_id, _status, MAVLINK_MSG_ID_ASE_CTRL_STATUS_MIN_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN);
#endif
}

/**
 * @brief Pack a ase_ctrl_status message on a channel
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param sample  Sample counter of the last processed sensor sample.
 * @param mode  Controller mode.
 * @param id_state  Identification state.
 * @param case_id  Database case of the initial model.
 * @param id_error  Relative one-step MPE prediction error over the window (0..1).
 * @param step_time_us [us] Execution time of the last control step.
 * @param step_time_max_us [us] Maximum step execution time since start.
 * @param wakeup_error_us [us] Wake-up error of the last period (real-time mode).
 * @param deadline_misses  Control periods whose step ended after the next period began.
 * @param crc_errors  Frames dropped for a bad CRC.
 * @param counter_errors  Samples dropped as stale, repeated or skipped.
 * @param rx_errors  Frames dropped as malformed, wrong length, unknown or error frames.
 * @param sensor_timeouts  Periods without a fresh sensor sample.
 * @param pick_source  How the design in use (case_id) was chosen at the last switch-on.
 * @param pick_distance  Weighted wing-tip signature distance of the design in use from the wing's signature at the last switch-on (block 5's residual); -1: none.
 * @param nearest_case_id  Database case nearest the wing's signature at the last switch-on, picked or not; 0: none.
 * @param nearest_distance  Its weighted signature distance: how far the wing is from the database; -1: none.
 * @param runner_up_case_id  The second nearest case; 0: none.
 * @param runner_up_distance  Its weighted signature distance; -1: none.
 * @return length of the message in bytes (excluding serial stream start sign)
 */
static inline uint16_t mavlink_msg_ase_ctrl_status_pack_chan(uint8_t system_id, uint8_t component_id, uint8_t chan,
                               mavlink_message_t* msg,
                                   uint32_t sample,uint8_t mode,uint8_t id_state,uint8_t case_id,float id_error,float step_time_us,float step_time_max_us,float wakeup_error_us,uint32_t deadline_misses,uint32_t crc_errors,uint32_t counter_errors,uint32_t rx_errors,uint32_t sensor_timeouts,uint8_t pick_source,float pick_distance,uint8_t nearest_case_id,float nearest_distance,uint8_t runner_up_case_id,float runner_up_distance)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN];
    _mav_put_uint32_t(buf, 0, sample);
    _mav_put_float(buf, 4, id_error);
    _mav_put_float(buf, 8, step_time_us);
    _mav_put_float(buf, 12, step_time_max_us);
    _mav_put_float(buf, 16, wakeup_error_us);
    _mav_put_uint32_t(buf, 20, deadline_misses);
    _mav_put_uint32_t(buf, 24, crc_errors);
    _mav_put_uint32_t(buf, 28, counter_errors);
    _mav_put_uint32_t(buf, 32, rx_errors);
    _mav_put_uint32_t(buf, 36, sensor_timeouts);
    _mav_put_uint8_t(buf, 40, mode);
    _mav_put_uint8_t(buf, 41, id_state);
    _mav_put_uint8_t(buf, 42, case_id);
    _mav_put_uint8_t(buf, 43, pick_source);
    _mav_put_float(buf, 44, pick_distance);
    _mav_put_uint8_t(buf, 48, nearest_case_id);
    _mav_put_float(buf, 49, nearest_distance);
    _mav_put_uint8_t(buf, 53, runner_up_case_id);
    _mav_put_float(buf, 54, runner_up_distance);

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), buf, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN);
#else
    mavlink_ase_ctrl_status_t packet;
    packet.sample = sample;
    packet.id_error = id_error;
    packet.step_time_us = step_time_us;
    packet.step_time_max_us = step_time_max_us;
    packet.wakeup_error_us = wakeup_error_us;
    packet.deadline_misses = deadline_misses;
    packet.crc_errors = crc_errors;
    packet.counter_errors = counter_errors;
    packet.rx_errors = rx_errors;
    packet.sensor_timeouts = sensor_timeouts;
    packet.mode = mode;
    packet.id_state = id_state;
    packet.case_id = case_id;
    packet.pick_source = pick_source;
    packet.pick_distance = pick_distance;
    packet.nearest_case_id = nearest_case_id;
    packet.nearest_distance = nearest_distance;
    packet.runner_up_case_id = runner_up_case_id;
    packet.runner_up_distance = runner_up_distance;

        memcpy(_MAV_PAYLOAD_NON_CONST(msg), &packet, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN);
#endif

    msg->msgid = MAVLINK_MSG_ID_ASE_CTRL_STATUS;
    return mavlink_finalize_message_chan(msg, system_id, component_id, chan, MAVLINK_MSG_ID_ASE_CTRL_STATUS_MIN_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_CRC);
}

/**
 * @brief Encode a ase_ctrl_status struct
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param msg The MAVLink message to compress the data into
 * @param ase_ctrl_status C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_ase_ctrl_status_encode(uint8_t system_id, uint8_t component_id, mavlink_message_t* msg, const mavlink_ase_ctrl_status_t* ase_ctrl_status)
{
    return mavlink_msg_ase_ctrl_status_pack(system_id, component_id, msg, ase_ctrl_status->sample, ase_ctrl_status->mode, ase_ctrl_status->id_state, ase_ctrl_status->case_id, ase_ctrl_status->id_error, ase_ctrl_status->step_time_us, ase_ctrl_status->step_time_max_us, ase_ctrl_status->wakeup_error_us, ase_ctrl_status->deadline_misses, ase_ctrl_status->crc_errors, ase_ctrl_status->counter_errors, ase_ctrl_status->rx_errors, ase_ctrl_status->sensor_timeouts, ase_ctrl_status->pick_source, ase_ctrl_status->pick_distance, ase_ctrl_status->nearest_case_id, ase_ctrl_status->nearest_distance, ase_ctrl_status->runner_up_case_id, ase_ctrl_status->runner_up_distance);
}

/**
 * @brief Encode a ase_ctrl_status struct on a channel
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param chan The MAVLink channel this message will be sent over
 * @param msg The MAVLink message to compress the data into
 * @param ase_ctrl_status C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_ase_ctrl_status_encode_chan(uint8_t system_id, uint8_t component_id, uint8_t chan, mavlink_message_t* msg, const mavlink_ase_ctrl_status_t* ase_ctrl_status)
{
    return mavlink_msg_ase_ctrl_status_pack_chan(system_id, component_id, chan, msg, ase_ctrl_status->sample, ase_ctrl_status->mode, ase_ctrl_status->id_state, ase_ctrl_status->case_id, ase_ctrl_status->id_error, ase_ctrl_status->step_time_us, ase_ctrl_status->step_time_max_us, ase_ctrl_status->wakeup_error_us, ase_ctrl_status->deadline_misses, ase_ctrl_status->crc_errors, ase_ctrl_status->counter_errors, ase_ctrl_status->rx_errors, ase_ctrl_status->sensor_timeouts, ase_ctrl_status->pick_source, ase_ctrl_status->pick_distance, ase_ctrl_status->nearest_case_id, ase_ctrl_status->nearest_distance, ase_ctrl_status->runner_up_case_id, ase_ctrl_status->runner_up_distance);
}

/**
 * @brief Encode a ase_ctrl_status struct with provided status structure
 *
 * @param system_id ID of this system
 * @param component_id ID of this component (e.g. 200 for IMU)
 * @param status MAVLink status structure
 * @param msg The MAVLink message to compress the data into
 * @param ase_ctrl_status C-struct to read the message contents from
 */
static inline uint16_t mavlink_msg_ase_ctrl_status_encode_status(uint8_t system_id, uint8_t component_id, mavlink_status_t* _status, mavlink_message_t* msg, const mavlink_ase_ctrl_status_t* ase_ctrl_status)
{
    return mavlink_msg_ase_ctrl_status_pack_status(system_id, component_id, _status, msg,  ase_ctrl_status->sample, ase_ctrl_status->mode, ase_ctrl_status->id_state, ase_ctrl_status->case_id, ase_ctrl_status->id_error, ase_ctrl_status->step_time_us, ase_ctrl_status->step_time_max_us, ase_ctrl_status->wakeup_error_us, ase_ctrl_status->deadline_misses, ase_ctrl_status->crc_errors, ase_ctrl_status->counter_errors, ase_ctrl_status->rx_errors, ase_ctrl_status->sensor_timeouts, ase_ctrl_status->pick_source, ase_ctrl_status->pick_distance, ase_ctrl_status->nearest_case_id, ase_ctrl_status->nearest_distance, ase_ctrl_status->runner_up_case_id, ase_ctrl_status->runner_up_distance);
}

/**
 * @brief Send a ase_ctrl_status message
 * @param chan MAVLink channel to send the message
 *
 * @param sample  Sample counter of the last processed sensor sample.
 * @param mode  Controller mode.
 * @param id_state  Identification state.
 * @param case_id  Database case of the initial model.
 * @param id_error  Relative one-step MPE prediction error over the window (0..1).
 * @param step_time_us [us] Execution time of the last control step.
 * @param step_time_max_us [us] Maximum step execution time since start.
 * @param wakeup_error_us [us] Wake-up error of the last period (real-time mode).
 * @param deadline_misses  Control periods whose step ended after the next period began.
 * @param crc_errors  Frames dropped for a bad CRC.
 * @param counter_errors  Samples dropped as stale, repeated or skipped.
 * @param rx_errors  Frames dropped as malformed, wrong length, unknown or error frames.
 * @param sensor_timeouts  Periods without a fresh sensor sample.
 * @param pick_source  How the design in use (case_id) was chosen at the last switch-on.
 * @param pick_distance  Weighted wing-tip signature distance of the design in use from the wing's signature at the last switch-on (block 5's residual); -1: none.
 * @param nearest_case_id  Database case nearest the wing's signature at the last switch-on, picked or not; 0: none.
 * @param nearest_distance  Its weighted signature distance: how far the wing is from the database; -1: none.
 * @param runner_up_case_id  The second nearest case; 0: none.
 * @param runner_up_distance  Its weighted signature distance; -1: none.
 */
#ifdef MAVLINK_USE_CONVENIENCE_FUNCTIONS

static inline void mavlink_msg_ase_ctrl_status_send(mavlink_channel_t chan, uint32_t sample, uint8_t mode, uint8_t id_state, uint8_t case_id, float id_error, float step_time_us, float step_time_max_us, float wakeup_error_us, uint32_t deadline_misses, uint32_t crc_errors, uint32_t counter_errors, uint32_t rx_errors, uint32_t sensor_timeouts, uint8_t pick_source, float pick_distance, uint8_t nearest_case_id, float nearest_distance, uint8_t runner_up_case_id, float runner_up_distance)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char buf[MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN];
    _mav_put_uint32_t(buf, 0, sample);
    _mav_put_float(buf, 4, id_error);
    _mav_put_float(buf, 8, step_time_us);
    _mav_put_float(buf, 12, step_time_max_us);
    _mav_put_float(buf, 16, wakeup_error_us);
    _mav_put_uint32_t(buf, 20, deadline_misses);
    _mav_put_uint32_t(buf, 24, crc_errors);
    _mav_put_uint32_t(buf, 28, counter_errors);
    _mav_put_uint32_t(buf, 32, rx_errors);
    _mav_put_uint32_t(buf, 36, sensor_timeouts);
    _mav_put_uint8_t(buf, 40, mode);
    _mav_put_uint8_t(buf, 41, id_state);
    _mav_put_uint8_t(buf, 42, case_id);
    _mav_put_uint8_t(buf, 43, pick_source);
    _mav_put_float(buf, 44, pick_distance);
    _mav_put_uint8_t(buf, 48, nearest_case_id);
    _mav_put_float(buf, 49, nearest_distance);
    _mav_put_uint8_t(buf, 53, runner_up_case_id);
    _mav_put_float(buf, 54, runner_up_distance);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_ASE_CTRL_STATUS, buf, MAVLINK_MSG_ID_ASE_CTRL_STATUS_MIN_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_CRC);
#else
    mavlink_ase_ctrl_status_t packet;
    packet.sample = sample;
    packet.id_error = id_error;
    packet.step_time_us = step_time_us;
    packet.step_time_max_us = step_time_max_us;
    packet.wakeup_error_us = wakeup_error_us;
    packet.deadline_misses = deadline_misses;
    packet.crc_errors = crc_errors;
    packet.counter_errors = counter_errors;
    packet.rx_errors = rx_errors;
    packet.sensor_timeouts = sensor_timeouts;
    packet.mode = mode;
    packet.id_state = id_state;
    packet.case_id = case_id;
    packet.pick_source = pick_source;
    packet.pick_distance = pick_distance;
    packet.nearest_case_id = nearest_case_id;
    packet.nearest_distance = nearest_distance;
    packet.runner_up_case_id = runner_up_case_id;
    packet.runner_up_distance = runner_up_distance;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_ASE_CTRL_STATUS, (const char *)&packet, MAVLINK_MSG_ID_ASE_CTRL_STATUS_MIN_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_CRC);
#endif
}

/**
 * @brief Send a ase_ctrl_status message
 * @param chan MAVLink channel to send the message
 * @param struct The MAVLink struct to serialize
 */
static inline void mavlink_msg_ase_ctrl_status_send_struct(mavlink_channel_t chan, const mavlink_ase_ctrl_status_t* ase_ctrl_status)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    mavlink_msg_ase_ctrl_status_send(chan, ase_ctrl_status->sample, ase_ctrl_status->mode, ase_ctrl_status->id_state, ase_ctrl_status->case_id, ase_ctrl_status->id_error, ase_ctrl_status->step_time_us, ase_ctrl_status->step_time_max_us, ase_ctrl_status->wakeup_error_us, ase_ctrl_status->deadline_misses, ase_ctrl_status->crc_errors, ase_ctrl_status->counter_errors, ase_ctrl_status->rx_errors, ase_ctrl_status->sensor_timeouts, ase_ctrl_status->pick_source, ase_ctrl_status->pick_distance, ase_ctrl_status->nearest_case_id, ase_ctrl_status->nearest_distance, ase_ctrl_status->runner_up_case_id, ase_ctrl_status->runner_up_distance);
#else
    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_ASE_CTRL_STATUS, (const char *)ase_ctrl_status, MAVLINK_MSG_ID_ASE_CTRL_STATUS_MIN_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_CRC);
#endif
}

#if MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN <= MAVLINK_MAX_PAYLOAD_LEN
/*
  This variant of _send() can be used to save stack space by reusing
  memory from the receive buffer.  The caller provides a
  mavlink_message_t which is the size of a full mavlink message. This
  is usually the receive buffer for the channel, and allows a reply to an
  incoming message with minimum stack space usage.
 */
static inline void mavlink_msg_ase_ctrl_status_send_buf(mavlink_message_t *msgbuf, mavlink_channel_t chan,  uint32_t sample, uint8_t mode, uint8_t id_state, uint8_t case_id, float id_error, float step_time_us, float step_time_max_us, float wakeup_error_us, uint32_t deadline_misses, uint32_t crc_errors, uint32_t counter_errors, uint32_t rx_errors, uint32_t sensor_timeouts, uint8_t pick_source, float pick_distance, uint8_t nearest_case_id, float nearest_distance, uint8_t runner_up_case_id, float runner_up_distance)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    char *buf = (char *)msgbuf;
    _mav_put_uint32_t(buf, 0, sample);
    _mav_put_float(buf, 4, id_error);
    _mav_put_float(buf, 8, step_time_us);
    _mav_put_float(buf, 12, step_time_max_us);
    _mav_put_float(buf, 16, wakeup_error_us);
    _mav_put_uint32_t(buf, 20, deadline_misses);
    _mav_put_uint32_t(buf, 24, crc_errors);
    _mav_put_uint32_t(buf, 28, counter_errors);
    _mav_put_uint32_t(buf, 32, rx_errors);
    _mav_put_uint32_t(buf, 36, sensor_timeouts);
    _mav_put_uint8_t(buf, 40, mode);
    _mav_put_uint8_t(buf, 41, id_state);
    _mav_put_uint8_t(buf, 42, case_id);
    _mav_put_uint8_t(buf, 43, pick_source);
    _mav_put_float(buf, 44, pick_distance);
    _mav_put_uint8_t(buf, 48, nearest_case_id);
    _mav_put_float(buf, 49, nearest_distance);
    _mav_put_uint8_t(buf, 53, runner_up_case_id);
    _mav_put_float(buf, 54, runner_up_distance);

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_ASE_CTRL_STATUS, buf, MAVLINK_MSG_ID_ASE_CTRL_STATUS_MIN_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_CRC);
#else
    mavlink_ase_ctrl_status_t *packet = (mavlink_ase_ctrl_status_t *)msgbuf;
    packet->sample = sample;
    packet->id_error = id_error;
    packet->step_time_us = step_time_us;
    packet->step_time_max_us = step_time_max_us;
    packet->wakeup_error_us = wakeup_error_us;
    packet->deadline_misses = deadline_misses;
    packet->crc_errors = crc_errors;
    packet->counter_errors = counter_errors;
    packet->rx_errors = rx_errors;
    packet->sensor_timeouts = sensor_timeouts;
    packet->mode = mode;
    packet->id_state = id_state;
    packet->case_id = case_id;
    packet->pick_source = pick_source;
    packet->pick_distance = pick_distance;
    packet->nearest_case_id = nearest_case_id;
    packet->nearest_distance = nearest_distance;
    packet->runner_up_case_id = runner_up_case_id;
    packet->runner_up_distance = runner_up_distance;

    _mav_finalize_message_chan_send(chan, MAVLINK_MSG_ID_ASE_CTRL_STATUS, (const char *)packet, MAVLINK_MSG_ID_ASE_CTRL_STATUS_MIN_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN, MAVLINK_MSG_ID_ASE_CTRL_STATUS_CRC);
#endif
}
#endif

#endif

// MESSAGE ASE_CTRL_STATUS UNPACKING


/**
 * @brief Get field sample from ase_ctrl_status message
 *
 * @return  Sample counter of the last processed sensor sample.
 */
static inline uint32_t mavlink_msg_ase_ctrl_status_get_sample(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  0);
}

/**
 * @brief Get field mode from ase_ctrl_status message
 *
 * @return  Controller mode.
 */
static inline uint8_t mavlink_msg_ase_ctrl_status_get_mode(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  40);
}

/**
 * @brief Get field id_state from ase_ctrl_status message
 *
 * @return  Identification state.
 */
static inline uint8_t mavlink_msg_ase_ctrl_status_get_id_state(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  41);
}

/**
 * @brief Get field case_id from ase_ctrl_status message
 *
 * @return  Database case of the initial model.
 */
static inline uint8_t mavlink_msg_ase_ctrl_status_get_case_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  42);
}

/**
 * @brief Get field id_error from ase_ctrl_status message
 *
 * @return  Relative one-step MPE prediction error over the window (0..1).
 */
static inline float mavlink_msg_ase_ctrl_status_get_id_error(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  4);
}

/**
 * @brief Get field step_time_us from ase_ctrl_status message
 *
 * @return [us] Execution time of the last control step.
 */
static inline float mavlink_msg_ase_ctrl_status_get_step_time_us(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  8);
}

/**
 * @brief Get field step_time_max_us from ase_ctrl_status message
 *
 * @return [us] Maximum step execution time since start.
 */
static inline float mavlink_msg_ase_ctrl_status_get_step_time_max_us(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  12);
}

/**
 * @brief Get field wakeup_error_us from ase_ctrl_status message
 *
 * @return [us] Wake-up error of the last period (real-time mode).
 */
static inline float mavlink_msg_ase_ctrl_status_get_wakeup_error_us(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  16);
}

/**
 * @brief Get field deadline_misses from ase_ctrl_status message
 *
 * @return  Control periods whose step ended after the next period began.
 */
static inline uint32_t mavlink_msg_ase_ctrl_status_get_deadline_misses(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  20);
}

/**
 * @brief Get field crc_errors from ase_ctrl_status message
 *
 * @return  Frames dropped for a bad CRC.
 */
static inline uint32_t mavlink_msg_ase_ctrl_status_get_crc_errors(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  24);
}

/**
 * @brief Get field counter_errors from ase_ctrl_status message
 *
 * @return  Samples dropped as stale, repeated or skipped.
 */
static inline uint32_t mavlink_msg_ase_ctrl_status_get_counter_errors(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  28);
}

/**
 * @brief Get field rx_errors from ase_ctrl_status message
 *
 * @return  Frames dropped as malformed, wrong length, unknown or error frames.
 */
static inline uint32_t mavlink_msg_ase_ctrl_status_get_rx_errors(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  32);
}

/**
 * @brief Get field sensor_timeouts from ase_ctrl_status message
 *
 * @return  Periods without a fresh sensor sample.
 */
static inline uint32_t mavlink_msg_ase_ctrl_status_get_sensor_timeouts(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint32_t(msg,  36);
}

/**
 * @brief Get field pick_source from ase_ctrl_status message
 *
 * @return  How the design in use (case_id) was chosen at the last switch-on.
 */
static inline uint8_t mavlink_msg_ase_ctrl_status_get_pick_source(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  43);
}

/**
 * @brief Get field pick_distance from ase_ctrl_status message
 *
 * @return  Weighted wing-tip signature distance of the design in use from the wing's signature at the last switch-on (block 5's residual); -1: none.
 */
static inline float mavlink_msg_ase_ctrl_status_get_pick_distance(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  44);
}

/**
 * @brief Get field nearest_case_id from ase_ctrl_status message
 *
 * @return  Database case nearest the wing's signature at the last switch-on, picked or not; 0: none.
 */
static inline uint8_t mavlink_msg_ase_ctrl_status_get_nearest_case_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  48);
}

/**
 * @brief Get field nearest_distance from ase_ctrl_status message
 *
 * @return  Its weighted signature distance: how far the wing is from the database; -1: none.
 */
static inline float mavlink_msg_ase_ctrl_status_get_nearest_distance(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  49);
}

/**
 * @brief Get field runner_up_case_id from ase_ctrl_status message
 *
 * @return  The second nearest case; 0: none.
 */
static inline uint8_t mavlink_msg_ase_ctrl_status_get_runner_up_case_id(const mavlink_message_t* msg)
{
    return _MAV_RETURN_uint8_t(msg,  53);
}

/**
 * @brief Get field runner_up_distance from ase_ctrl_status message
 *
 * @return  Its weighted signature distance; -1: none.
 */
static inline float mavlink_msg_ase_ctrl_status_get_runner_up_distance(const mavlink_message_t* msg)
{
    return _MAV_RETURN_float(msg,  54);
}

/**
 * @brief Decode a ase_ctrl_status message into a struct
 *
 * @param msg The message to decode
 * @param ase_ctrl_status C-struct to decode the message contents into
 */
static inline void mavlink_msg_ase_ctrl_status_decode(const mavlink_message_t* msg, mavlink_ase_ctrl_status_t* ase_ctrl_status)
{
#if MAVLINK_NEED_BYTE_SWAP || !MAVLINK_ALIGNED_FIELDS
    ase_ctrl_status->sample = mavlink_msg_ase_ctrl_status_get_sample(msg);
    ase_ctrl_status->id_error = mavlink_msg_ase_ctrl_status_get_id_error(msg);
    ase_ctrl_status->step_time_us = mavlink_msg_ase_ctrl_status_get_step_time_us(msg);
    ase_ctrl_status->step_time_max_us = mavlink_msg_ase_ctrl_status_get_step_time_max_us(msg);
    ase_ctrl_status->wakeup_error_us = mavlink_msg_ase_ctrl_status_get_wakeup_error_us(msg);
    ase_ctrl_status->deadline_misses = mavlink_msg_ase_ctrl_status_get_deadline_misses(msg);
    ase_ctrl_status->crc_errors = mavlink_msg_ase_ctrl_status_get_crc_errors(msg);
    ase_ctrl_status->counter_errors = mavlink_msg_ase_ctrl_status_get_counter_errors(msg);
    ase_ctrl_status->rx_errors = mavlink_msg_ase_ctrl_status_get_rx_errors(msg);
    ase_ctrl_status->sensor_timeouts = mavlink_msg_ase_ctrl_status_get_sensor_timeouts(msg);
    ase_ctrl_status->mode = mavlink_msg_ase_ctrl_status_get_mode(msg);
    ase_ctrl_status->id_state = mavlink_msg_ase_ctrl_status_get_id_state(msg);
    ase_ctrl_status->case_id = mavlink_msg_ase_ctrl_status_get_case_id(msg);
    ase_ctrl_status->pick_source = mavlink_msg_ase_ctrl_status_get_pick_source(msg);
    ase_ctrl_status->pick_distance = mavlink_msg_ase_ctrl_status_get_pick_distance(msg);
    ase_ctrl_status->nearest_case_id = mavlink_msg_ase_ctrl_status_get_nearest_case_id(msg);
    ase_ctrl_status->nearest_distance = mavlink_msg_ase_ctrl_status_get_nearest_distance(msg);
    ase_ctrl_status->runner_up_case_id = mavlink_msg_ase_ctrl_status_get_runner_up_case_id(msg);
    ase_ctrl_status->runner_up_distance = mavlink_msg_ase_ctrl_status_get_runner_up_distance(msg);
#else
        uint8_t len = msg->len < MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN? msg->len : MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN;
        memset(ase_ctrl_status, 0, MAVLINK_MSG_ID_ASE_CTRL_STATUS_LEN);
    memcpy(ase_ctrl_status, _MAV_PAYLOAD(msg), len);
#endif
}
