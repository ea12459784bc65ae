/* fw_app.c - see fw_app.h. The choices (what a fault, a timeout, an error status mean) are
   src/link/control_step.c's, shared with port/linux/app.c, so the two lanes behave alike. */
#include "fw_app.h"

#include <string.h>

#include "fw_config.h"
#include "status_fill.h" /* after fw_app.h: fw_mav.h's MAVLink configuration first */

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

static void step_pre(void *ctx);
static void step_post(void *ctx);
static void step_status(void *ctx);
static void step_command(void *ctx, const rac_real u[RAC_M], uint32_t echo);

void fw_app_init(fw_app *a, rac_controller *c, const fw_io *io)
{
    memset(a, 0, sizeof *a);
    a->c = c;
    a->io = io;
    const cs_sink sink = {a, step_pre, step_post, step_status, step_command};
    cs_init(&a->loop, c, FW_TIMEOUT_FAULT_PERIODS, &sink);
    cmd_init(&a->enc);
    static const uint8_t key[FW_MAV_KEY_LEN] = FW_MAV_KEY;
    fw_mav_init(&a->mav, FW_MAV_SYSID, FW_MAV_COMPID, mav_write, a, on_engage, a, key,
                (uint64_t)FW_MAV_SIGN_TIME0);
}

void fw_app_can_frame(fw_app *a, const link_can_frame *f)
{
    cs_can_frame(&a->loop, f);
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

/* What only the board measures, for the status (status_fill.h fills the rest): step times
   from the cycle counter, no wake-up error (the timer interrupt is the tick), no receive
   errors of its own beyond the guard's. */
static void port_status(const fw_app *a, sf_port *p)
{
    p->step_time_us = cycles_us(a, a->step_cycles_last);
    p->step_time_max_us = cycles_us(a, a->step_cycles_max);
    p->wakeup_error_us = 0.0f;
    p->deadline_misses = a->n.deadline_misses;
    p->parse_errors = a->mav.n.parse_errors;
    p->rx_errors = 0u;
}

static void send_status(fw_app *a)
{
    link_can_frame f;
    sf_port p;
    cmd_status_in in;
    port_status(a, &p);
    sf_can_status(&a->loop, &p, &in);
    cmd_status(&a->enc, &f, &in);
    (void)can_send(a, &f);
}

static void send_command(fw_app *a, const rac_real u[RAC_M], uint32_t echo)
{
    double ud[CMD_NSURF];
    for (unsigned i = 0u; i < CMD_NSURF; ++i) {
        ud[i] = (double)u[i];
    }
    link_can_frame f;
    if (cmd_surface(&f, ud, echo) != 0u) {
        a->n.clipped++;
    }
    (void)can_send(a, &f);
}

static void send_mav_status(fw_app *a)
{
    mavlink_ase_ctrl_status_t s;
    sf_port p;
    port_status(a, &p);
    sf_ctrl_status(&a->loop, &p, &s);
    const uint32_t before = a->mav.n.tx_dropped;
    fw_mav_send_status(&a->mav, &s);
    a->n.tx_errors += a->mav.n.tx_dropped - before;
}

static void send_heartbeats(fw_app *a)
{
    sf_heartbeat hb;
    sf_heartbeat_fill(&a->loop, &hb);
    const uint32_t before = a->mav.n.tx_dropped;
    fw_mav_send_heartbeat(&a->mav, hb.base_mode, hb.custom_mode, hb.system_status);
    a->n.tx_errors += a->mav.n.tx_dropped - before;
    link_can_frame f;
    const uint32_t p = a->n.periods; /* 32-bit arithmetic: no 64-bit division in the image */
    const uint32_t up_ms = (p / FW_CONTROL_HZ) * 1000u + ((p % FW_CONTROL_HZ) * 1000u) / FW_CONTROL_HZ;
    cmd_heartbeat(&a->enc, &f, up_ms, FW_CAN_NODE_ID, hb.health);
    (void)can_send(a, &f);
}

/* ---- the control step's board side (cs_sink; the policy is control_step.c's) --------- */

static void step_pre(void *ctx)
{
    fw_app *a = ctx;
    a->step_t0 = cycles(a);
}

static void step_post(void *ctx)
{
    fw_app *a = ctx;
    a->step_cycles_last = cycles(a) - a->step_t0;
    a->step_cycles_max =
        a->step_cycles_last > a->step_cycles_max ? a->step_cycles_last : a->step_cycles_max;
}

static void step_status(void *ctx)
{
    send_status(ctx);
}

static void step_command(void *ctx, const rac_real u[RAC_M], uint32_t echo)
{
    send_command(ctx, u, echo);
}

void fw_app_period(fw_app *a, uint32_t missed)
{
    a->n.periods += 1u + missed;
    a->n.deadline_misses += missed;
    fw_mav_tick(&a->mav, (1u + missed) * FW_MAV_SIGN_UNITS_PER_PERIOD);
    /* a fresh sample, or held data once the timeouts have raised the fault */
    const bool fresh = cs_ready(&a->loop);
    if (fresh || cs_timeout(&a->loop)) {
        cs_step(&a->loop, fresh); /* CTRL_STATUS, then SURFACE_CMD */
    }
    /* periodic messages: after a stall one of each, no burst */
    if (a->n.periods >= a->next_status) {
        send_mav_status(a);
        a->next_status = a->n.periods + FW_MAV_STATUS_PERIODS;
    }
    if (a->n.periods >= a->next_heartbeat) {
        send_heartbeats(a); /* the first in the first period */
        a->next_heartbeat = a->n.periods + FW_HEARTBEAT_PERIODS;
    }
}
