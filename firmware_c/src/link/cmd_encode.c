/* cmd_encode.c - see cmd_encode.h. */
#include "cmd_encode.h"

#include <math.h>
#include <string.h>

#include "ase_hil_can.h"
#include "crc8.h"

void cmd_init(cmd_encoder *e)
{
    e->status_counter = 0;
    e->heartbeat_counter = 0;
}

double cmd_clip_deg(double deg, bool *clipped)
{
    if (!isfinite(deg)) {
        *clipped = true;
        return 0.0;
    }
    if (deg < CMD_SURFACE_MIN_DEG) {
        *clipped = true;
        return CMD_SURFACE_MIN_DEG;
    }
    if (deg > CMD_SURFACE_MAX_DEG) {
        *clipped = true;
        return CMD_SURFACE_MAX_DEG;
    }
    *clipped = false;
    return deg;
}

static void finish(link_can_frame *f, uint32_t id)
{
    f->id = id;
    f->len = 8u;
    f->data[7] = crc8_can_frame(id, f->data);
}

unsigned cmd_surface(link_can_frame *f, const double u_deg[CMD_NSURF], uint32_t sample_counter)
{
    struct ase_hil_can_surface_cmd_t m;
    double v[CMD_NSURF];
    unsigned clipped_mask = 0;

    for (unsigned i = 0; i < CMD_NSURF; ++i) {
        bool clipped;
        v[i] = cmd_clip_deg(u_deg[i], &clipped);
        if (clipped) {
            clipped_mask |= 1u << i;
        }
    }
    (void)ase_hil_can_surface_cmd_init(&m);
    m.ail_cmd = ase_hil_can_surface_cmd_ail_cmd_encode(v[0]);
    m.tef_cmd = ase_hil_can_surface_cmd_tef_cmd_encode(v[1]);
    m.ilef_cmd = ase_hil_can_surface_cmd_ilef_cmd_encode(v[2]);
    m.olef_cmd = ase_hil_can_surface_cmd_olef_cmd_encode(v[3]);
    m.echo_counter = (uint8_t)(sample_counter & 0xFFu);
    m.crc8 = 0;
    memset(f->data, 0, sizeof f->data);
    (void)ase_hil_can_surface_cmd_pack(f->data, &m, sizeof f->data);
    finish(f, ASE_HIL_CAN_SURFACE_CMD_FRAME_ID);
    return clipped_mask;
}

void cmd_status(cmd_encoder *e, link_can_frame *f, const cmd_status_in *in)
{
    struct ase_hil_can_ctrl_status_t m;
    double step = in->step_time_us;

    if (!isfinite(step) || step < 0.0) {
        step = 0.0;
    } else if (step > 6553.5) {
        step = 6553.5;
    }
    (void)ase_hil_can_ctrl_status_init(&m);
    m.mode = (uint8_t)(in->mode > 15u ? 15u : in->mode);
    m.id_state = (uint8_t)(in->id_state > 15u ? 15u : in->id_state);
    m.case_id = in->case_id;
    m.deadline_misses = (uint16_t)(in->deadline_misses > 0xFFFFu ? 0xFFFFu : in->deadline_misses);
    m.step_time = ase_hil_can_ctrl_status_step_time_encode(step);
    m.status_counter = e->status_counter++;
    m.crc8 = 0;
    memset(f->data, 0, sizeof f->data);
    (void)ase_hil_can_ctrl_status_pack(f->data, &m, sizeof f->data);
    finish(f, ASE_HIL_CAN_CTRL_STATUS_FRAME_ID);
}

void cmd_heartbeat(cmd_encoder *e, link_can_frame *f, uint32_t uptime_ms, uint8_t node_id,
                   uint8_t health)
{
    struct ase_hil_can_ctrl_heartbeat_t m;

    (void)ase_hil_can_ctrl_heartbeat_init(&m);
    m.uptime_ms = uptime_ms;
    m.node_id = node_id;
    m.health = health;
    m.heartbeat_counter = e->heartbeat_counter++;
    m.crc8 = 0;
    memset(f->data, 0, sizeof f->data);
    (void)ase_hil_can_ctrl_heartbeat_pack(f->data, &m, sizeof f->data);
    finish(f, ASE_HIL_CAN_CTRL_HEARTBEAT_FRAME_ID);
}

uint8_t cmd_health(bool fault, bool sensor_timeout, uint32_t crc_errors, uint32_t counter_errors)
{
    uint8_t h = 0u;
    h |= fault ? CMD_HEALTH_FAULT : 0u;
    h |= sensor_timeout ? CMD_HEALTH_SENSOR_TIMEOUT : 0u;
    h |= crc_errors != 0u ? CMD_HEALTH_CRC_SEEN : 0u;
    h |= counter_errors != 0u ? CMD_HEALTH_COUNTER_SEEN : 0u;
    return h;
}
