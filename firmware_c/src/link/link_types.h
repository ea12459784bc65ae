/*
 * link_types.h - the link layer's view of a CAN frame and of one sensor sample.
 * Portable (no OS headers) so the frame guard and encoders run on the host, in unit
 * tests and on the MCU alike.
 */
#ifndef RAC_LINK_TYPES_H
#define RAC_LINK_TYPES_H

#include <stdbool.h>
#include <stdint.h>

/* Identifier flag bits as in Linux <linux/can.h>, so a SocketCAN can_id passes unchanged. */
#define LINK_CAN_EFF_FLAG 0x80000000u /* extended 29-bit frame */
#define LINK_CAN_RTR_FLAG 0x40000000u /* remote transmission request */
#define LINK_CAN_ERR_FLAG 0x20000000u /* error frame (controller/bus error report) */
#define LINK_CAN_SFF_MASK 0x000007FFu

typedef struct {
    uint32_t id;     /* 11-bit id plus the flag bits above */
    uint8_t len;     /* data length code, 0..8 */
    uint8_t data[8];
} link_can_frame;

/* Index of each sensor signal in link_sample.y; also the core's y[] order. */
enum {
    LINK_Y_TIP_LE = 0, /* wing-tip accelerometer, leading edge, g */
    LINK_Y_TIP_TE = 1, /* wing-tip accelerometer, trailing edge, g */
    LINK_Y_FUS_ROLL = 2, /* fuselage roll attitude, deg */
    LINK_Y_FUS_YAW = 3,  /* fuselage yaw attitude, deg */
    LINK_NY = 4
};

/* One plant sample as the controller sees it, whichever lane it came on. */
typedef struct {
    uint32_t counter;   /* CAN: SampleCounter (16 bit); MAVLink: full 32-bit sample */
    uint64_t time_usec; /* plant time (MAVLink only; 0 on CAN) */
    double y[LINK_NY];
    uint8_t valid;      /* bit i: y[i] flagged valid by the plant */
    uint32_t gap;       /* samples missing just before this one (0 = consecutive) */
} link_sample;

/* MAV_CMD_ASE_ENGAGE's param1 (contracts/ase_hil.xml): exactly 1 engages, exactly 0
   disengages; anything else (NaN, 0.5, 2) is no command (the caller answers DENIED).
   One rule for every port. */
static inline bool link_engage_param(float param1, bool *engage)
{
    if (param1 == 1.0f || param1 == 0.0f) {
        *engage = param1 == 1.0f;
        return true;
    }
    return false;
}

#endif
