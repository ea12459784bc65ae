/* status_fill.c - see status_fill.h. */
#include "status_fill.h"

#include <string.h>

void sf_ctrl_status(const cs_state *loop, const sf_port *port, mavlink_ase_ctrl_status_t *s)
{
    const rac_report *r = rac_get_report(loop->c);
    const fg_counters *g = &loop->guard.n;
    memset(s, 0, sizeof *s);
    s->sample = loop->echo;
    s->mode = (uint8_t)r->mode;
    s->id_state = (uint8_t)r->id_state;
    s->case_id = r->case_id;
    s->id_error = (float)r->id_error;
    s->step_time_us = port->step_time_us;
    s->step_time_max_us = port->step_time_max_us;
    s->wakeup_error_us = port->wakeup_error_us;
    s->deadline_misses = port->deadline_misses;
    s->crc_errors = g->crc_errors + port->parse_errors;
    s->counter_errors = g->counter_errors;
    s->rx_errors = g->rx_errors + port->rx_errors;
    s->sensor_timeouts = g->sensor_timeouts;
    /* block 5's result (MAVLink 2 extension fields: the CAN CTRL_STATUS frame is full) */
    s->pick_source = (uint8_t)r->pick_source;
    s->pick_distance = (float)r->pick_residual;
    s->nearest_case_id = r->nearest_case_id;
    s->nearest_distance = r->nearest_case_id != 0u ? (float)r->select_residual : -1.0f;
    s->runner_up_case_id = r->runner_up_case_id;
    s->runner_up_distance = (float)r->runner_up_residual;
}

void sf_can_status(const cs_state *loop, const sf_port *port, cmd_status_in *in)
{
    const rac_report *r = rac_get_report(loop->c);
    in->mode = (uint8_t)r->mode;
    in->id_state = (uint8_t)r->id_state;
    in->case_id = r->case_id;
    in->deadline_misses = port->deadline_misses;
    in->step_time_us = (double)port->step_time_us;
}

void sf_heartbeat_fill(const cs_state *loop, sf_heartbeat *hb)
{
    const rac_report *r = rac_get_report(loop->c);
    const bool armed = r->mode != RAC_MODE_OFF;
    hb->custom_mode = (uint32_t)r->mode;
    hb->base_mode = (uint8_t)(MAV_MODE_FLAG_CUSTOM_MODE_ENABLED |
                              (armed ? MAV_MODE_FLAG_SAFETY_ARMED : 0));
    hb->system_status = (uint8_t)(armed ? MAV_STATE_ACTIVE : MAV_STATE_STANDBY);
    if (r->mode == RAC_MODE_FAULT || loop->fault) {
        hb->system_status = (uint8_t)MAV_STATE_CRITICAL;
    }
    hb->health = cmd_health(loop->fault, loop->in_timeout, loop->guard.n.crc_errors,
                            loop->guard.n.counter_errors);
}
