/* app.c - see app.h. */
#include "app.h"

#include <math.h>
#include <string.h>

#include "param_table.h"
#include "status_fill.h"

_Static_assert(PRM_TYPE_UINT8 == MAV_PARAM_TYPE_UINT8 && PRM_TYPE_UINT16 == MAV_PARAM_TYPE_UINT16 &&
                   PRM_TYPE_REAL32 == MAV_PARAM_TYPE_REAL32,
               "param_table's types are MAV_PARAM_TYPE values");
_Static_assert(PRM_NAME_MAX == MAV_PARAM_ID_LEN, "a table name is a param_id");

#define HEARTBEAT_NS RT_NS_PER_S
#define CAN_FRAMES_PER_DRAIN 64u /* bound one drain; the rest is read on the next wake-up */

static void on_mav_sensor(void *user, const link_sample *raw)
{
    app *a = user;
    cs_mav_sample(&a->loop, raw);
}

/* ---- parameters (param_table.h when-rules; docs/linux_port.md) ------------------------ */

/* The core's mode now: its report is refreshed by rac_engage and rac_fault as well as by
   rac_step, so it is current right after an engage from the ground station. */
static rac_mode core_mode(const app *a)
{
    return rac_get_report(a->c)->mode;
}

static uint16_t param_pending_index(void)
{
    return (uint16_t)(prm_count() + APP_PARAM_PENDING);
}

/* Recount the configured values not yet in force; a change of the count is a change of
   the prm_pending parameter, which the ground station is told of (announce_params) once
   the answer to the request that caused it has gone out. */
static void update_pending(app *a)
{
    const unsigned n = prm_differences(&a->prm_cfg, rac_get_params(a->c));
    if (n != a->prm_pending) {
        a->prm_pending = n;
        a->prm_announce = true;
    }
}

static void announce_params(app *a)
{
    if (a->prm_announce) {
        a->prm_announce = false;
        a->n.tx_errors += mav_udp_send_param(&a->mav, &a->mav_h, param_pending_index());
    }
}

/* Held (switch-on) changes come into force as soon as the loop is not switched on. */
static void params_sync(app *a)
{
    if (a->prm_pending != 0u && !prm_switched_on(core_mode(a))) {
        const unsigned n = a->prm_pending;
        /* held values passed rac_params_check as a set when they were accepted */
        (void)rac_set_params(a->c, &a->prm_cfg);
        (void)fprintf(stderr, "ase_rac: %u held parameter change%s now in force\n", n,
                      n == 1u ? "" : "s");
        update_pending(a);
    }
}

static void put_id(char id[MAV_PARAM_ID_LEN], const char *name)
{
    const size_t n = strlen(name);
    memset(id, 0, MAV_PARAM_ID_LEN);
    memcpy(id, name, n < MAV_PARAM_ID_LEN ? n : MAV_PARAM_ID_LEN);
}

static uint16_t on_param_count(void *user)
{
    (void)user;
    return (uint16_t)(prm_count() + APP_PARAM_EXTRA);
}

static bool on_param_get(void *user, uint16_t index, mav_param *out)
{
    const app *a = user;
    if (index < prm_count()) {
        const prm_info *e = prm_at(index);
        double v = 0.0;
        (void)prm_get_at(&a->prm_cfg, index, &v);
        put_id(out->id, e->name);
        out->value = (float)v;
        out->type = e->type;
        return true;
    }
    switch (index - prm_count()) {
    case APP_PARAM_HIST_Q:
        put_id(out->id, "HIST_Q");
        out->value = (float)rac_get_q(a->c);
        out->type = MAV_PARAM_TYPE_UINT8;
        return true;
    case APP_PARAM_PENDING:
        put_id(out->id, "PRM_PENDING");
        out->value = (float)a->prm_pending;
        out->type = MAV_PARAM_TYPE_UINT16;
        return true;
    default:
        return false;
    }
}

static uint8_t refuse(app *a, uint8_t why)
{
    a->n.param_refused++;
    return why;
}

static uint8_t on_param_set(void *user, uint16_t index, float value, uint8_t type)
{
    app *a = user;
    const prm_info *e = prm_at(index);
    if (e == NULL || e->when == PRM_WHEN_NEVER) {
        return refuse(a, MAV_PARAM_ERROR_READ_ONLY);
    }
    /* MAV_PARAM_ERROR has no "wrong type": a value of another type does not fit the range.
       REAL32 is taken for every entry, the value C-cast (as ArduPilot takes a set): MAVProxy
       sends every set of a non-PX4 autopilot as REAL32; prm_set_at still wants an integer
       (or 0/1) for an integer (or flag) entry. */
    if (type != e->type && type != MAV_PARAM_TYPE_REAL32) {
        return refuse(a, MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE);
    }
    const double v = (double)value;
    rac_params cfg = a->prm_cfg;
    if (prm_set_at(&cfg, index, v) != PRM_OK || rac_params_check(&cfg) != RAC_OK) {
        return refuse(a, MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE);
    }
    rac_params force = *rac_get_params(a->c);
    const char *when = "in force";
    switch (prm_decide(e->when, core_mode(a), a->loop.neutral && !a->loop.fault)) {
    case PRM_APPLY_NOW:
    case PRM_APPLY_RESTART:
        (void)prm_set_at(&force, index, v);
        if (rac_params_check(&force) != RAC_OK) { /* a cross-field rule with a held value */
            return refuse(a, MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE);
        }
        if (rac_set_params(a->c, &force) != RAC_OK) { /* the core's own check, as a set */
            return refuse(a, MAV_PARAM_ERROR_VALUE_OUT_OF_RANGE);
        }
        if (e->when == PRM_WHEN_DISENGAGED) {
            when = "in force, its estimation window restarted";
        }
        break;
    case PRM_APPLY_DEFER: {
        double in_force = 0.0;
        (void)prm_get_at(&force, index, &in_force);
        if (in_force != v) {
            when = "held until the loop is off: log-off, disengage or fault";
        }
        break;
    }
    case PRM_REFUSE_ENGAGED:
        return refuse(a, MAV_PARAM_ERROR_PERMISSION_DENIED);
    case PRM_REFUSE_READONLY:
    default:
        return refuse(a, MAV_PARAM_ERROR_READ_ONLY);
    }
    a->prm_cfg = cfg;
    a->n.param_sets++;
    (void)fprintf(stderr, "ase_rac: param %s=%g (%s)\n", e->name, v, when);
    update_pending(a);
    return MAV_PARAM_ERROR_NO_ERROR;
}

static uint8_t on_engage(void *user, bool engage)
{
    app *a = user;
    rac_engage(a->c, engage);
    (void)fprintf(stderr, "ase_rac: %s by ground station\n", engage ? "engaged" : "disengaged");
    params_sync(a);
    return MAV_RESULT_ACCEPTED;
}

/* A message refused by the signing check: one log line each for the first
   APP_REFUSAL_LINES, then every APP_REFUSAL_EVERY-th (a flood must not fill the disk); the
   counters have them all. hil reads these lines as events (hil/run.py). */
#define APP_REFUSAL_LINES 20u
#define APP_REFUSAL_EVERY 1000u
static void on_refused(void *user, const mav_refusal *r)
{
    app *a = user;
    const mav_udp_counters *n = &a->mav.n;
    const uint32_t total = n->unsigned_refused + n->bad_signature + n->replayed +
                           n->streams_full;
    if (total <= APP_REFUSAL_LINES || total % APP_REFUSAL_EVERY == 0u) {
        const double t = (double)(rt_now_ns() - a->t_start_ns) * 1e-9;
        (void)fprintf(stderr,
                      "ase_rac: refused %s msgid=%u sysid=%u compid=%u from=%u.%u.%u.%u:%u "
                      "t=%.3f total=%u\n",
                      r->why, (unsigned)r->msgid, r->sysid, r->compid, r->from_addr >> 24,
                      (r->from_addr >> 16) & 0xFFu, (r->from_addr >> 8) & 0xFFu,
                      r->from_addr & 0xFFu, r->from_port, t, (unsigned)total);
    }
}

static bool hook_drain(void *ctx)
{
    app *a = ctx;
    if (a->use_can) {
        for (unsigned k = 0; k < CAN_FRAMES_PER_DRAIN; ++k) {
            link_can_frame f;
            if (can_socket_read(&a->can, &f) <= 0) {
                break;
            }
            cs_can_frame(&a->loop, &f);
        }
    }
    (void)mav_udp_drain(&a->mav, &a->mav_h);
    announce_params(a);
    return cs_ready(&a->loop);
}

static unsigned mav_dest(const app *a)
{
    return a->use_can ? MAV_TO_GCS : (MAV_TO_GCS | MAV_TO_PLANT);
}

static void send_command(app *a, const rac_real u[RAC_M], uint32_t echo)
{
    double ud[CMD_NSURF];
    for (unsigned i = 0; i < CMD_NSURF; ++i) {
        ud[i] = (double)u[i];
    }
    if (a->use_can) {
        link_can_frame f;
        if (cmd_surface(&f, ud, echo) != 0u) {
            a->n.clipped++;
        }
        if (can_socket_write(&a->can, &f) != 0) {
            a->n.tx_errors++;
        }
        return;
    }
    float uf[CMD_NSURF];
    bool any = false;
    for (unsigned i = 0; i < CMD_NSURF; ++i) {
        bool clipped;
        uf[i] = (float)cmd_clip_deg(ud[i], &clipped); /* same range on both lanes */
        any = any || clipped;
    }
    if (any) {
        a->n.clipped++;
    }
    a->n.tx_errors += mav_udp_send_command(&a->mav, echo, uf);
}

/* What only this port measures, for the status (status_fill.h fills the rest). */
static void port_status(const app *a, sf_port *p)
{
    /* measured around rac_step (hook_step); 0 before the first step */
    p->step_time_us = (float)((double)a->step_time.last_ns / 1000.0);
    p->step_time_max_us =
        (float)((double)(a->step_time.count ? a->step_time.max_ns : 0) / 1000.0);
    /* realtime: clock_nanosleep's lateness at this period's tick (rt_loop); lockstep has no
       tick to be late for */
    p->wakeup_error_us = (a->cfg->mode == RT_REALTIME)
                             ? (float)((double)a->rt.wake_err_last_ns / 1000.0)
                             : NAN;
    /* realtime: periods that overran, up to the previous one (this step's is counted after
       it ends); lockstep: 0, there is no deadline */
    p->deadline_misses = a->rt.deadline_misses;
    p->parse_errors = a->mav.n.parse_errors;
    p->rx_errors = a->mav.n.truncated + a->mav.n.socket_errors + a->can.rx_errors;
}

void app_status(const app *a, mavlink_ase_ctrl_status_t *s)
{
    sf_port p;
    port_status(a, &p);
    sf_ctrl_status(&a->loop, &p, s);
}

void app_can_status(const app *a, cmd_status_in *in)
{
    sf_port p;
    port_status(a, &p);
    sf_can_status(&a->loop, &p, in);
}

static void send_status(app *a)
{
    mavlink_ase_ctrl_status_t s;
    app_status(a, &s);

    if (a->use_can) {
        link_can_frame f;
        cmd_status_in in;
        app_can_status(a, &in);
        cmd_status(&a->enc, &f, &in);
        if (can_socket_write(&a->can, &f) != 0) {
            a->n.tx_errors++;
        }
    }
    a->n.tx_errors += mav_udp_send_status(&a->mav, mav_dest(a), &s);
}

/* ---- the control step's port side (cs_sink; the policy is control_step.c's) ---------- */

static void step_pre(void *ctx)
{
    app *a = ctx;
    params_sync(a); /* e.g. after a fault that came in with this sample */
    a->step_t0_ns = rt_now_ns();
}

static void step_post(void *ctx)
{
    app *a = ctx;
    hist_add(&a->step_time, rt_now_ns() - a->step_t0_ns);
}

static void step_status(void *ctx)
{
    send_status(ctx);
}

static void step_command(void *ctx, const rac_real u[RAC_M], uint32_t echo)
{
    send_command(ctx, u, echo);
}

static void hook_step(void *ctx, bool fresh)
{
    app *a = ctx;
    cs_step(&a->loop, fresh); /* status, then command */
    params_sync(a); /* the step may have logged off */
    announce_params(a);
}

/* rt_loop's consecutive count equals the control step's own: both restart at a fresh
   sample, and before the plant is heard none counts. */
static bool hook_timeout(void *ctx, unsigned consecutive)
{
    app *a = ctx;
    (void)consecutive;
    return cs_timeout(&a->loop);
}

static void hook_service(void *ctx, int64_t now_ns)
{
    app *a = ctx;
    if (now_ns < a->next_hb_ns) {
        return;
    }
    a->next_hb_ns += HEARTBEAT_NS;
    if (a->next_hb_ns <= now_ns) {
        a->next_hb_ns = now_ns + HEARTBEAT_NS; /* after a stall: no burst of heartbeats */
    }

    sf_heartbeat hb;
    sf_heartbeat_fill(&a->loop, &hb);
    a->n.tx_errors += mav_udp_send_heartbeat(&a->mav, mav_dest(a), hb.base_mode, hb.custom_mode,
                                             hb.system_status);

    if (a->use_can) {
        link_can_frame f;
        const int64_t up_ms = (now_ns - a->t_start_ns) / 1000000;
        cmd_heartbeat(&a->enc, &f, (uint32_t)up_ms, APP_CAN_NODE_ID, hb.health);
        if (can_socket_write(&a->can, &f) != 0) {
            a->n.tx_errors++;
        }
    }
}

int app_open(app *a, const args_config *cfg, rac_controller *c, char *err, size_t errlen)
{
    mav_udp_config mc;

    memset(a, 0, sizeof *a);
    a->cfg = cfg;
    a->c = c;
    a->can.fd = -1;
    a->mav.fd = -1;
    a->use_can = (cfg->link == ARGS_LINK_CAN);
    a->prm_cfg = *rac_get_params(c); /* as rac_init took them (defaults + --param) */
    const cs_sink sink = {a, step_pre, step_post, step_status, step_command};
    cs_init(&a->loop, c, cfg->timeout_fault_periods, &sink);
    cmd_init(&a->enc);
    rt_stats_init(&a->rt);
    hist_init(&a->step_time, 100);

    memset(&mc, 0, sizeof mc);
    mc.bind = cfg->mav_bind;
    mc.gcs = cfg->gcs_peer;
    mc.plant = cfg->plant_peer;
    mc.has_plant = cfg->has_plant_peer && !a->use_can;
    mc.sysid = APP_MAV_SYSID;
    mc.compid = APP_MAV_COMPID;
    mc.chan = (uint8_t)MAVLINK_COMM_0;
    if (cfg->mav_key_file != NULL) {
        if (mav_key_load(cfg->mav_key_file, mc.key, err, errlen) != 0) {
            return -1;
        }
        mc.sign = true;
    }
    const int opened = mav_udp_open(&a->mav, &mc, err, errlen);
    memset(mc.key, 0, sizeof mc.key);
    if (opened != 0) {
        return -1;
    }
    a->mav.on_refused = on_refused;
    a->mav.refused_user = a;
    if (a->use_can && can_socket_open(&a->can, cfg->iface, err, errlen) != 0) {
        mav_udp_close(&a->mav);
        return -1;
    }
    a->mav_h.user = a;
    a->mav_h.on_sensor = a->use_can ? NULL : on_mav_sensor;
    a->mav_h.on_engage = on_engage;
    a->mav_h.param_count = on_param_count;
    a->mav_h.param_get = on_param_get;
    a->mav_h.param_set = on_param_set;
    a->t_start_ns = rt_now_ns();
    a->next_hb_ns = a->t_start_ns; /* first heartbeat at once */
    return 0;
}

void app_hooks(app *a, rt_hooks *h)
{
    memset(h, 0, sizeof *h);
    h->ctx = a;
    h->fds[h->nfds++] = a->mav.fd;
    if (a->use_can) {
        h->fds[h->nfds++] = a->can.fd;
    }
    h->drain = hook_drain;
    h->step = hook_step;
    h->timeout = hook_timeout;
    h->service = hook_service;
}

void app_close(app *a)
{
    if (a->use_can) {
        can_socket_close(&a->can);
    }
    mav_udp_close(&a->mav);
}

static double us(int64_t ns)
{
    return (double)ns / 1000.0;
}

/* Wake-up error quantile in us; NaN without ticks (lockstep: no own clock). */
static double wake_us(const hist *h, double q)
{
    if (h->count == 0u) {
        return (double)NAN;
    }
    return us(q >= 1.0 ? h->max_ns : hist_quantile_ns(h, q));
}

void app_print_summary(const app *a, FILE *f, const char *reason)
{
    const fg_counters *g = &a->loop.guard.n;
    const cs_counters *n = &a->loop.n;
    (void)fprintf(f,
                  "ase_rac: stop reason=%s steps=%llu fault_steps=%llu held_steps=%llu "
                  "step_errors=%llu overwritten=%llu clipped=%llu faults_raised=%llu "
                  "crc_errors=%u counter_errors=%u rx_errors=%u sensor_timeouts=%u "
                  "repeated=%u stale=%u skipped=%u jump_held=%u resyncs=%u bad_length=%u "
                  "unknown_id=%u error_frames=%u "
                  "bad_value=%u sensor_invalid=%u mav_parse_errors=%u foreign_sensor=%u "
                  "mav_signing=%s mav_signed_ok=%u mav_unsigned=%u mav_bad_signature=%u "
                  "mav_replayed=%u mav_streams_full=%u "
                  "tx_errors=%llu "
                  "param_sets=%llu param_refused=%llu "
                  "deadline_misses=%u ticks_skipped=%u "
                  "wake_err_us_p50=%.1f wake_err_us_p99=%.1f wake_err_us_max=%.1f "
                  "step_us_p50=%.2f step_us_p99=%.2f step_us_max=%.2f\n",
                  reason, (unsigned long long)n->steps, (unsigned long long)n->fault_steps,
                  (unsigned long long)n->held_steps, (unsigned long long)n->step_errors,
                  (unsigned long long)n->overwritten, (unsigned long long)a->n.clipped,
                  (unsigned long long)n->faults_raised, g->crc_errors, g->counter_errors,
                  g->rx_errors, g->sensor_timeouts, g->repeated, g->stale, g->skipped,
                  g->jump_held, g->resyncs, g->bad_length, g->unknown_id, g->error_frames, g->bad_value, g->sensor_invalid,
                  a->mav.n.parse_errors, a->mav.n.foreign_sensor,
                  a->mav.cfg.sign ? "on" : "off", a->mav.n.signed_ok, a->mav.n.unsigned_refused,
                  a->mav.n.bad_signature, a->mav.n.replayed, a->mav.n.streams_full,
                  (unsigned long long)a->n.tx_errors,
                  (unsigned long long)a->n.param_sets, (unsigned long long)a->n.param_refused,
                  a->rt.deadline_misses, a->rt.ticks_skipped, wake_us(&a->rt.wake, 0.5),
                  wake_us(&a->rt.wake, 0.99), wake_us(&a->rt.wake, 1.0),
                  us(hist_quantile_ns(&a->step_time, 0.5)),
                  us(hist_quantile_ns(&a->step_time, 0.99)),
                  us(a->step_time.count ? a->step_time.max_ns : 0));
}
