/*
 * cmd_encode.h - frames the controller sends on CAN: SURFACE_CMD (per step),
 * CTRL_STATUS (per step) and CTRL_HEARTBEAT (1 Hz), packed with the cantools-generated
 * codec, with rolling counters and the frame CRC-8 in byte 7.
 */
#ifndef RAC_LINK_CMD_ENCODE_H
#define RAC_LINK_CMD_ENCODE_H

#include <stdbool.h>
#include <stdint.h>

#include "link_types.h"

#define CMD_NSURF 4u /* AIL, TEF, ILEF, OLEF, in this order everywhere */

/* SURFACE_CMD physical range (contracts/ase_hil.dbc: 12 bit, 0.0125 deg/bit). */
#define CMD_SURFACE_MIN_DEG (-25.6)
#define CMD_SURFACE_MAX_DEG 25.5875

/* Health bits of CTRL_HEARTBEAT (DBC comment). */
#define CMD_HEALTH_FAULT 0x01u
#define CMD_HEALTH_SENSOR_TIMEOUT 0x02u
#define CMD_HEALTH_CRC_SEEN 0x04u
#define CMD_HEALTH_COUNTER_SEEN 0x08u

/* Rolling counters of the periodic frames; caller-owned. */
typedef struct {
    uint8_t status_counter;
    uint8_t heartbeat_counter;
} cmd_encoder;

typedef struct {
    uint8_t mode;             /* rac_mode, 0..15 */
    uint8_t id_state;         /* rac_id_state, 0..15 */
    uint8_t case_id;
    uint32_t deadline_misses; /* saturates at 65535 on the wire */
    double step_time_us;      /* saturates at 6553.5 us on the wire */
} cmd_status_in;

void cmd_init(cmd_encoder *e);

/*
 * Clip one command to the SURFACE_CMD range; NaN/Inf become 0 (neutral is the only
 * safe reading of a non-number). Sets *clipped when the value was changed.
 */
double cmd_clip_deg(double deg, bool *clipped);

/*
 * SURFACE_CMD from u_deg[CMD_NSURF] and the low byte of the sample counter it was
 * computed from. Returns the mask of surfaces clipped (bit i = u_deg[i]).
 */
unsigned cmd_surface(link_can_frame *f, const double u_deg[CMD_NSURF], uint32_t sample_counter);
/* CTRL_STATUS; advances the status counter. */
void cmd_status(cmd_encoder *e, link_can_frame *f, const cmd_status_in *in);
/* The CMD_HEALTH_* bits from the port's state (both ports report the same way). */
uint8_t cmd_health(bool fault, bool sensor_timeout, uint32_t crc_errors, uint32_t counter_errors);
/* CTRL_HEARTBEAT; advances the heartbeat counter. health: CMD_HEALTH_* bits. */
void cmd_heartbeat(cmd_encoder *e, link_can_frame *f, uint32_t uptime_ms, uint8_t node_id,
                   uint8_t health);

#endif
