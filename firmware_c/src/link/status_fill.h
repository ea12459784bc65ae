/*
 * status_fill.h - what the controller reports, filled once for both ports: the MAVLink
 * ASE_CTRL_STATUS, the CAN CTRL_STATUS and the heartbeats (MAVLink HEARTBEAT's mode and
 * state, CAN CTRL_HEARTBEAT's health) of port/linux/app.c and port/stm32h743/fw_app.c.
 *
 * The values come from the core's report (rac_get_report), the control step (cs_state:
 * the sample stepped on, the frame guard's counters, the fault and timeout state) and what
 * only the port measures (sf_port: its clock, its links' own error counters). The port
 * keeps the sending, the rates and the uptime (its clock).
 *
 * Includes the generated MAVLink headers; a port that configures them (fw_mav.h: the
 * image's reduced CRC table, no signing) includes its configuration before this header.
 * Caller-owned, no heap, no I/O; O(1).
 */
#ifndef RAC_LINK_STATUS_FILL_H
#define RAC_LINK_STATUS_FILL_H

#include <stdint.h>

#include "ase_hil/mavlink.h"
#include "cmd_encode.h"
#include "control_step.h"

/* What the port measures itself. */
typedef struct {
    float step_time_us;     /* the last rac_step's execution time, 0 before the first */
    float step_time_max_us; /* the longest so far, 0 before the first */
    float wakeup_error_us;  /* the lateness of this period's wake-up; NaN where the loop has
                               no tick (lockstep), 0 where it is not measured (the image) */
    uint32_t deadline_misses; /* periods that overran */
    uint32_t parse_errors;  /* MAVLink parser rejections, reported with the guard's CRC errors */
    uint32_t rx_errors;     /* the port's own receive errors (socket, truncation, CAN
                               controller), reported with the guard's */
} sf_port;

/* The heartbeats' contents. */
typedef struct {
    uint32_t custom_mode;   /* the rac_mode */
    uint8_t base_mode;      /* MAV_MODE_FLAG_*: custom mode, armed unless the mode is OFF */
    uint8_t system_status;  /* MAV_STATE_*: STANDBY when OFF, ACTIVE when armed, CRITICAL on
                               a fault (the core's or the control step's) */
    uint8_t health;         /* CTRL_HEARTBEAT's CMD_HEALTH_* bits (cmd_health) */
} sf_heartbeat;

/* ASE_CTRL_STATUS of the last step: every field written (the struct zeroed first), block
   5's pick (source, the distance of the design in use, the nearest and runner-up cases and
   distances) in its extension fields. */
void sf_ctrl_status(const cs_state *loop, const sf_port *port, mavlink_ase_ctrl_status_t *s);
/* CTRL_STATUS's inputs (cmd_status) of the last step: the same mode, id_state, case id,
   deadline misses and step time as sf_ctrl_status. */
void sf_can_status(const cs_state *loop, const sf_port *port, cmd_status_in *in);
/* The heartbeats' mode, state and health now. */
void sf_heartbeat_fill(const cs_state *loop, sf_heartbeat *hb);

#endif
