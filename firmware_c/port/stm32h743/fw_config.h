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

#endif
