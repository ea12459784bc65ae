/** @file
 *    @brief MAVLink comm protocol testsuite generated from ase_hil.xml
 *    @see https://mavlink.io/en/
 */
#pragma once
#ifndef ASE_HIL_TESTSUITE_H
#define ASE_HIL_TESTSUITE_H

#ifdef __cplusplus
extern "C" {
#endif

#ifndef MAVLINK_TEST_ALL
#define MAVLINK_TEST_ALL
static void mavlink_test_common(uint8_t, uint8_t, mavlink_message_t *last_msg);
static void mavlink_test_ase_hil(uint8_t, uint8_t, mavlink_message_t *last_msg);

static void mavlink_test_all(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
    mavlink_test_common(system_id, component_id, last_msg);
    mavlink_test_ase_hil(system_id, component_id, last_msg);
}
#endif

#include "../common/testsuite.h"


static void mavlink_test_ase_hil_sensor(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_ASE_HIL_SENSOR >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_ase_hil_sensor_t packet_in = {
        93372036854775807ULL,963497880,101.0,129.0,157.0,185.0,89
    };
    mavlink_ase_hil_sensor_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.time_usec = packet_in.time_usec;
        packet1.sample = packet_in.sample;
        packet1.tip_accel_le = packet_in.tip_accel_le;
        packet1.tip_accel_te = packet_in.tip_accel_te;
        packet1.fus_roll = packet_in.fus_roll;
        packet1.fus_yaw = packet_in.fus_yaw;
        packet1.valid = packet_in.valid;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_ASE_HIL_SENSOR_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_ASE_HIL_SENSOR_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_ase_hil_sensor_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_ase_hil_sensor_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_ase_hil_sensor_pack(system_id, component_id, &msg , packet1.time_usec , packet1.sample , packet1.tip_accel_le , packet1.tip_accel_te , packet1.fus_roll , packet1.fus_yaw , packet1.valid );
    mavlink_msg_ase_hil_sensor_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_ase_hil_sensor_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.time_usec , packet1.sample , packet1.tip_accel_le , packet1.tip_accel_te , packet1.fus_roll , packet1.fus_yaw , packet1.valid );
    mavlink_msg_ase_hil_sensor_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_ase_hil_sensor_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_ase_hil_sensor_send(MAVLINK_COMM_1 , packet1.time_usec , packet1.sample , packet1.tip_accel_le , packet1.tip_accel_te , packet1.fus_roll , packet1.fus_yaw , packet1.valid );
    mavlink_msg_ase_hil_sensor_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("ASE_HIL_SENSOR") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_ASE_HIL_SENSOR) != NULL);
#endif
}

static void mavlink_test_ase_hil_command(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_ASE_HIL_COMMAND >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_ase_hil_command_t packet_in = {
        963497464,45.0,73.0,101.0,129.0
    };
    mavlink_ase_hil_command_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.sample_echo = packet_in.sample_echo;
        packet1.ail = packet_in.ail;
        packet1.tef = packet_in.tef;
        packet1.ilef = packet_in.ilef;
        packet1.olef = packet_in.olef;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_ASE_HIL_COMMAND_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_ASE_HIL_COMMAND_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_ase_hil_command_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_ase_hil_command_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_ase_hil_command_pack(system_id, component_id, &msg , packet1.sample_echo , packet1.ail , packet1.tef , packet1.ilef , packet1.olef );
    mavlink_msg_ase_hil_command_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_ase_hil_command_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.sample_echo , packet1.ail , packet1.tef , packet1.ilef , packet1.olef );
    mavlink_msg_ase_hil_command_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_ase_hil_command_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_ase_hil_command_send(MAVLINK_COMM_1 , packet1.sample_echo , packet1.ail , packet1.tef , packet1.ilef , packet1.olef );
    mavlink_msg_ase_hil_command_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("ASE_HIL_COMMAND") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_ASE_HIL_COMMAND) != NULL);
#endif
}

static void mavlink_test_ase_ctrl_status(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
    mavlink_status_t *status = mavlink_get_channel_status(MAVLINK_COMM_0);
        if ((status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) && MAVLINK_MSG_ID_ASE_CTRL_STATUS >= 256) {
            return;
        }
#endif
    mavlink_message_t msg;
        uint8_t buffer[MAVLINK_MAX_PACKET_LEN];
        uint16_t i;
    mavlink_ase_ctrl_status_t packet_in = {
        963497464,45.0,73.0,101.0,129.0,963498504,963498712,963498920,963499128,963499336,125,192,3,70,325.0,149,360.0,228,395.0
    };
    mavlink_ase_ctrl_status_t packet1, packet2;
        memset(&packet1, 0, sizeof(packet1));
        packet1.sample = packet_in.sample;
        packet1.id_error = packet_in.id_error;
        packet1.step_time_us = packet_in.step_time_us;
        packet1.step_time_max_us = packet_in.step_time_max_us;
        packet1.wakeup_error_us = packet_in.wakeup_error_us;
        packet1.deadline_misses = packet_in.deadline_misses;
        packet1.crc_errors = packet_in.crc_errors;
        packet1.counter_errors = packet_in.counter_errors;
        packet1.rx_errors = packet_in.rx_errors;
        packet1.sensor_timeouts = packet_in.sensor_timeouts;
        packet1.mode = packet_in.mode;
        packet1.id_state = packet_in.id_state;
        packet1.case_id = packet_in.case_id;
        packet1.pick_source = packet_in.pick_source;
        packet1.pick_distance = packet_in.pick_distance;
        packet1.nearest_case_id = packet_in.nearest_case_id;
        packet1.nearest_distance = packet_in.nearest_distance;
        packet1.runner_up_case_id = packet_in.runner_up_case_id;
        packet1.runner_up_distance = packet_in.runner_up_distance;
        
        
#ifdef MAVLINK_STATUS_FLAG_OUT_MAVLINK1
        if (status->flags & MAVLINK_STATUS_FLAG_OUT_MAVLINK1) {
           // cope with extensions
           memset(MAVLINK_MSG_ID_ASE_CTRL_STATUS_MIN_LEN + (char *)&packet1, 0, sizeof(packet1)-MAVLINK_MSG_ID_ASE_CTRL_STATUS_MIN_LEN);
        }
#endif
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_ase_ctrl_status_encode(system_id, component_id, &msg, &packet1);
    mavlink_msg_ase_ctrl_status_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_ase_ctrl_status_pack(system_id, component_id, &msg , packet1.sample , packet1.mode , packet1.id_state , packet1.case_id , packet1.id_error , packet1.step_time_us , packet1.step_time_max_us , packet1.wakeup_error_us , packet1.deadline_misses , packet1.crc_errors , packet1.counter_errors , packet1.rx_errors , packet1.sensor_timeouts , packet1.pick_source , packet1.pick_distance , packet1.nearest_case_id , packet1.nearest_distance , packet1.runner_up_case_id , packet1.runner_up_distance );
    mavlink_msg_ase_ctrl_status_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_ase_ctrl_status_pack_chan(system_id, component_id, MAVLINK_COMM_0, &msg , packet1.sample , packet1.mode , packet1.id_state , packet1.case_id , packet1.id_error , packet1.step_time_us , packet1.step_time_max_us , packet1.wakeup_error_us , packet1.deadline_misses , packet1.crc_errors , packet1.counter_errors , packet1.rx_errors , packet1.sensor_timeouts , packet1.pick_source , packet1.pick_distance , packet1.nearest_case_id , packet1.nearest_distance , packet1.runner_up_case_id , packet1.runner_up_distance );
    mavlink_msg_ase_ctrl_status_decode(&msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

        memset(&packet2, 0, sizeof(packet2));
        mavlink_msg_to_send_buffer(buffer, &msg);
        for (i=0; i<mavlink_msg_get_send_buffer_length(&msg); i++) {
            comm_send_ch(MAVLINK_COMM_0, buffer[i]);
        }
    mavlink_msg_ase_ctrl_status_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);
        
        memset(&packet2, 0, sizeof(packet2));
    mavlink_msg_ase_ctrl_status_send(MAVLINK_COMM_1 , packet1.sample , packet1.mode , packet1.id_state , packet1.case_id , packet1.id_error , packet1.step_time_us , packet1.step_time_max_us , packet1.wakeup_error_us , packet1.deadline_misses , packet1.crc_errors , packet1.counter_errors , packet1.rx_errors , packet1.sensor_timeouts , packet1.pick_source , packet1.pick_distance , packet1.nearest_case_id , packet1.nearest_distance , packet1.runner_up_case_id , packet1.runner_up_distance );
    mavlink_msg_ase_ctrl_status_decode(last_msg, &packet2);
        MAVLINK_ASSERT(memcmp(&packet1, &packet2, sizeof(packet1)) == 0);

#ifdef MAVLINK_HAVE_GET_MESSAGE_INFO
    MAVLINK_ASSERT(mavlink_get_message_info_by_name("ASE_CTRL_STATUS") != NULL);
    MAVLINK_ASSERT(mavlink_get_message_info_by_id(MAVLINK_MSG_ID_ASE_CTRL_STATUS) != NULL);
#endif
}

static void mavlink_test_ase_hil(uint8_t system_id, uint8_t component_id, mavlink_message_t *last_msg)
{
    mavlink_test_ase_hil_sensor(system_id, component_id, last_msg);
    mavlink_test_ase_hil_command(system_id, component_id, last_msg);
    mavlink_test_ase_ctrl_status(system_id, component_id, last_msg);
}

#ifdef __cplusplus
}
#endif // __cplusplus
#endif // ASE_HIL_TESTSUITE_H
