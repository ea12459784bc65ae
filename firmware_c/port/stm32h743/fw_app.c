/* fw_app.c - see fw_app.h. The choices (what a fault, a timeout, an error status mean) are
   those of port/linux/app.c, so the two lanes behave alike; the comments there say why. */
#include "fw_app.h"

#include <string.h>

#include "fw_config.h"

_Static_assert(LINK_NY <= RAC_P_MAX, "every link sensor must fit the core's y[]");

static void set_fault(fw_app *a, bool on)
{
    if (on != a->fault) {
        a->fault = on;
        rac_fault(a->c, on);
        if (on) {
            a->n.faults_raised++;
        }
    }
}

static void offer(fw_app *a, fg_result r, const link_sample *s)
{
    if (r == FG_SAMPLE || r == FG_FAULTED) {
        if (a->have_ready) {
            a->n.overwritten++;
        }
        a->ready = *s;
        a->ready_kind = r;
        a->have_ready = true;
    }
    /* FG_DROPPED: counted by the guard, no fault (a stale or lone corrupt frame leaves the
       stepped stream intact); FG_NONE: waiting for the partner frame. */
}

static uint8_t on_engage(void *user, bool engage)
{
    fw_app *a = user;
    rac_engage(a->c, engage);
    return MAV_RESULT_ACCEPTED;
}

static bool mav_write(void *ctx, const uint8_t *buf, size_t len)
{
    const fw_app *a = ctx;
    return a->io->mav_write != NULL && a->io->mav_write(a->io->ctx, buf, len);
}

void fw_app_init(fw_app *a, rac_controller *c, const fw_io *io)
{
    memset(a, 0, sizeof *a);
    a->c = c;
    a->io = io;
    fg_init(&a->guard, fg_used_mask(c->design != NULL ? c->design->p : RAC_P_MAX));
    cmd_init(&a->enc);
    fw_mav_init(&a->mav, FW_MAV_SYSID, FW_MAV_COMPID, mav_write, a, on_engage, a);
}

void fw_app_can_frame(fw_app *a, const link_can_frame *f)
{
    link_sample s;
    offer(a, fg_can_frame(&a->guard, f, &s), &s);
}

void fw_app_can_error(fw_app *a)
{
    link_can_frame f;
    memset(&f, 0, sizeof f);
    f.id = LINK_CAN_ERR_FLAG;
    a->n.can_errors++;
    fw_app_can_frame(a, &f); /* the guard counts it as error_frames, like SocketCAN's */
}

void fw_app_mav_bytes(fw_app *a, const uint8_t *buf, size_t n)
{
    fw_mav_rx(&a->mav, buf, n);
}

static bool can_send(fw_app *a, const link_can_frame *f)
{
    if (a->io->can_send != NULL && a->io->can_send(a->io->ctx, f)) {
        return true;
    }
    a->n.tx_errors++;
    return false;
}

static uint32_t cycles(const fw_app *a)
{
    return a->io->cycles != NULL ? a->io->cycles(a->io->ctx) : 0u;
}

static float cycles_us(const fw_app *a, uint32_t cyc)
{
    const uint32_t per_us = a->io->cpu_hz / 1000000u;
    return per_us != 0u ? (float)cyc / (float)per_us : 0.0f;
}

static void send_status(fw_app *a, const rac_report *r)
{
    link_can_frame f;
    const cmd_status_in in = {(uint8_t)r->mode, (uint8_t)r->id_state, r->case_id,
                              a->n.deadline_misses, (double)cycles_us(a, a->step_cycles_last)};
    cmd_status(&a->enc, &f, &in);
    (void)can_send(a, &f);
}

static void send_command(fw_app *a, const rac_real u[RAC_M])
{
    double ud[CMD_NSURF];
    for (unsigned i = 0u; i < CMD_NSURF; ++i) {
        ud[i] = (double)u[i];
    }
    link_can_frame f;
    if (cmd_surface(&f, ud, a->echo) != 0u) {
        a->n.clipped++;
    }
    (void)can_send(a, &f);
}

static void send_mav_status(fw_app *a, const rac_report *r)
{
    mavlink_ase_ctrl_status_t s;
    memset(&s, 0, sizeof s);
    s.sample = a->echo;
    s.mode = (uint8_t)r->mode;
    s.id_state = (uint8_t)r->id_state;
    s.case_id = r->case_id;
    s.id_error = (float)r->id_error;
    s.step_time_us = cycles_us(a, a->step_cycles_last);
    s.step_time_max_us = cycles_us(a, a->step_cycles_max);
    s.deadline_misses = a->n.deadline_misses;
    s.crc_errors = a->guard.n.crc_errors + a->mav.n.parse_errors;
    s.counter_errors = a->guard.n.counter_errors;
    s.rx_errors = a->guard.n.rx_errors;
    s.sensor_timeouts = a->guard.n.sensor_timeouts;
    const uint32_t before = a->mav.n.tx_dropped;
    fw_mav_send_status(&a->mav, &s);
    a->n.tx_errors += a->mav.n.tx_dropped - before;
}

static void send_heartbeats(fw_app *a, const rac_report *r)
{
    const bool armed = r->mode != RAC_MODE_OFF;
    const uint8_t base = (uint8_t)(MAV_MODE_FLAG_CUSTOM_MODE_ENABLED |
                                   (armed ? MAV_MODE_FLAG_SAFETY_ARMED : 0));
    uint8_t state = armed ? MAV_STATE_ACTIVE : MAV_STATE_STANDBY;
    if (r->mode == RAC_MODE_FAULT || a->fault) {
        state = MAV_STATE_CRITICAL;
    }
    const uint32_t before = a->mav.n.tx_dropped;
    fw_mav_send_heartbeat(&a->mav, base, (uint32_t)r->mode, state);
    a->n.tx_errors += a->mav.n.tx_dropped - before;
    link_can_frame f;
    const uint32_t p = a->n.periods; /* 32-bit arithmetic: no 64-bit division in the image */
    const uint32_t up_ms = (p / FW_CONTROL_HZ) * 1000u + ((p % FW_CONTROL_HZ) * 1000u) / FW_CONTROL_HZ;
    cmd_heartbeat(&a->enc, &f, up_ms, FW_CAN_NODE_ID,
                  cmd_health(a->fault, a->in_timeout, a->guard.n.crc_errors,
                             a->guard.n.counter_errors));
    (void)can_send(a, &f);
}

void fw_app_period(fw_app *a, uint32_t missed)
{
    a->n.periods += 1u + missed;
    a->n.deadline_misses += missed;
    bool step = false;
    if (a->have_ready) {
        a->have_ready = false;
        a->have_sample = true;
        a->in_timeout = false;
        a->timeout_periods = 0u;
        a->echo = a->ready.counter;
        if (a->ready_kind == FG_SAMPLE) {
            set_fault(a, false);
            for (unsigned i = 0u; i < LINK_NY; ++i) {
                a->y_hold[i] = (rac_real)a->ready.y[i];
            }
        } else {
            set_fault(a, true); /* step on held data so the core's fade proceeds */
            a->n.fault_steps++;
        }
        step = true;
    } else if (a->have_sample) { /* before the plant is heard nothing has timed out */
        fg_sensor_timeout(&a->guard);
        a->in_timeout = true;
        a->timeout_periods++;
        if (a->timeout_periods >= FW_TIMEOUT_FAULT_PERIODS) {
            set_fault(a, true);
            a->n.held_steps++;
            step = true; /* keep stepping (and commanding) while faulted */
        }
    }
    if (step) {
        rac_real u[RAC_M] = {0};
        const uint32_t t0 = cycles(a);
        const rac_status st = rac_step(a->c, a->y_hold, u);
        a->step_cycles_last = cycles(a) - t0;
        a->step_cycles_max =
            a->step_cycles_last > a->step_cycles_max ? a->step_cycles_last : a->step_cycles_max;
        a->n.steps++;
        if (st != RAC_OK) {
            a->n.step_errors++;
            if (st == RAC_E_ARG) {
                memset(u, 0, sizeof u); /* the only status that leaves u undefined */
            }
        }
        const rac_report *r = rac_get_report(a->c);
        send_status(a, r); /* status first: a lockstep plant then has both in order */
        send_command(a, u);
    }
    /* periodic messages: after a stall one of each, no burst */
    const rac_report *r = rac_get_report(a->c);
    if (a->n.periods >= a->next_status) {
        send_mav_status(a, r);
        a->next_status = a->n.periods + FW_MAV_STATUS_PERIODS;
    }
    if (a->n.periods >= a->next_heartbeat) {
        send_heartbeats(a, r); /* the first in the first period */
        a->next_heartbeat = a->n.periods + FW_HEARTBEAT_PERIODS;
    }
}
