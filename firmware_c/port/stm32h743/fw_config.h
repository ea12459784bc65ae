/*
 * fw_config.h - build-time configuration of the flight image (NUCLEO-H743ZI wiring).
 * One place for the numbers the board code, the application and the docs share.
 */
#ifndef RAC_FW_CONFIG_H
#define RAC_FW_CONFIG_H

#define FW_CONTROL_HZ 80u            /* the controller's sample rate (DESIGN.md, 1/dt) */
#define FW_CAN_BITRATE 1000000u      /* classic CAN, contracts/ase_hil.dbc */
#define FW_CAN_SAMPLE_PERMILLE 800u  /* sample point at 1 Mbit/s */
#define FW_UART_BAUD 115200u         /* ST-LINK virtual COM port */
#define FW_MAV_SYSID 1u              /* as ase_rac (port/linux/app.h) */
#define FW_MAV_COMPID 1u             /* MAV_COMP_ID_AUTOPILOT1 */
#define FW_CAN_NODE_ID 1u
#define FW_HEARTBEAT_PERIODS 80u     /* CTRL_HEARTBEAT and MAVLink HEARTBEAT at 1 Hz */
#define FW_MAV_STATUS_PERIODS 8u     /* ASE_CTRL_STATUS at 10 Hz: 55 bytes at 115200 baud */
#define FW_TIMEOUT_FAULT_PERIODS 2u  /* periods without a sample before the input fault
                                        (ase_rac's --timeout-fault-periods default) */
#define FW_ENGAGE_AT_BOOT 0          /* 1: armed at power-on; 0: the ground station engages */
/* Design: "auto" (block 5 picks at switch-on from the whole table, starting from the first
   p = 2 design, as `ase_rac --case auto`), or a case name of the generated table. */
#define FW_CASE "auto"

/* MAVLink 2 signing of the ground-station link (fw_mav.h; docs/firmware.md, docs/security.md):
   COMMAND_LONG / COMMAND_INT are taken only signed with FW_MAV_KEY (32 bytes).
   The flight image's build generates fw_mav_key.h (defining FW_MAV_KEY_GENERATED): the key
   of the CMake option RAC_FW_MAV_KEY_FILE (a key file as ase_rac --mav-key and hil --mav-key
   read: 64 hex digits, mode 0600), or without it a fresh random key it writes beside the
   image (stm32h743/key/fw_mav_key.hex, in a folder only its owner can open), and
   FW_MAV_SIGN_TIME0, the configure time in signing units (10 us since 2015-01-01): the
   image has no clock, its timestamp starts there and advances FW_MAV_SIGN_UNITS_PER_PERIOD
   a period. Other builds (host tests, the QEMU replay) use the public test key below,
   which no flight image is built with (target/CMakeLists.txt always generates the key). */
#ifdef FW_MAV_KEY_GENERATED
#include "fw_mav_key.h"
#else
/* "ase-hil public TEST key, no use!" */
#define FW_MAV_KEY                                                                           \
    {0x61, 0x73, 0x65, 0x2d, 0x68, 0x69, 0x6c, 0x20, 0x70, 0x75, 0x62, 0x6c, 0x69, 0x63, 0x20, \
     0x54, 0x45, 0x53, 0x54, 0x20, 0x6b, 0x65, 0x79, 0x2c, 0x20, 0x6e, 0x6f, 0x20, 0x75, 0x73, \
     0x65, 0x21}
#define FW_MAV_SIGN_TIME0 0u
#endif
#define FW_MAV_SIGN_UNITS_PER_PERIOD (100000u / FW_CONTROL_HZ) /* 1250: 12.5 ms */

#endif
