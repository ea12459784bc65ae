/* control_step.c - see control_step.h. */
#include "control_step.h"

#include <string.h>

_Static_assert(LINK_NY <= RAC_P_MAX, "every link sensor must fit the core's y[]");

void cs_init(cs_state *s, rac_controller *c, uint32_t timeout_fault_periods, const cs_sink *sink)
{
    const cs_sink k = *sink; /* before the memset: sink may be s's own copy */
    memset(s, 0, sizeof *s);
    s->c = c;
    s->timeout_fault_periods = timeout_fault_periods;
    s->neutral = true;
    s->sink = k;
    const uint8_t p = rac_get_p(c); /* 0 without a design: then every sensor is checked */
    fg_init(&s->guard, fg_used_mask(p != 0u ? p : RAC_P_MAX));
}

/* Only edges reach the core: rac_fault(c, false) restarts its histories, so it must not be
   repeated on every good sample. */
static void set_fault(cs_state *s, bool on)
{
    if (on != s->fault) {
        s->fault = on;
        rac_fault(s->c, on);
        if (on) {
            s->n.faults_raised++;
        }
    }
}

void cs_offer(cs_state *s, fg_result r, const link_sample *smp)
{
    switch (r) {
    case FG_SAMPLE:
    case FG_FAULTED:
        if (s->have_ready) {
            s->n.overwritten++;
        }
        s->ready = *smp;
        s->ready_kind = r;
        s->have_ready = true;
        break;
    case FG_DROPPED:
        /* Counted by the guard, but no fault: a stale, repeated or lone corrupt frame
           leaves the stepped data stream intact, and rac_fault(false) restarts the core's
           histories, so one replayed frame must not be able to interrupt suppression.
           If fresh data stops, the timeout raises the fault. */
    case FG_NONE: /* waiting for the partner frame */
    default:
        break;
    }
}

void cs_can_frame(cs_state *s, const link_can_frame *f)
{
    link_sample smp;
    cs_offer(s, fg_can_frame(&s->guard, f, &smp), &smp);
}

void cs_mav_sample(cs_state *s, const link_sample *raw)
{
    link_sample smp;
    cs_offer(s, fg_mav_sample(&s->guard, raw, &smp), &smp);
}

bool cs_ready(const cs_state *s)
{
    return s->have_ready;
}

bool cs_timeout(cs_state *s)
{
    if (!s->have_sample) {
        return false; /* plant not started yet: nothing has timed out */
    }
    fg_sensor_timeout(&s->guard);
    s->in_timeout = true;
    s->timeout_periods++;
    if (s->timeout_periods >= s->timeout_fault_periods) {
        set_fault(s, true);
        return true; /* keep stepping (and commanding) while faulted */
    }
    return false;
}

/* Take the ready sample: its counter is what the command answers. */
static void hand_off(cs_state *s)
{
    s->have_ready = false;
    s->have_sample = true;
    s->in_timeout = false;
    s->timeout_periods = 0u;
    s->echo = s->ready.counter;
    if (s->ready_kind == FG_SAMPLE) {
        set_fault(s, false);
        for (unsigned i = 0u; i < LINK_NY; ++i) {
            s->y_hold[i] = (rac_real)s->ready.y[i];
        }
    } else {
        set_fault(s, true); /* step on held data so the core's fade proceeds */
        s->n.fault_steps++;
    }
}

static void call(void (*hook)(void *ctx), void *ctx)
{
    if (hook != NULL) {
        hook(ctx);
    }
}

void cs_step(cs_state *s, bool fresh)
{
    const cs_sink *k = &s->sink;
    rac_real u[RAC_M] = {0};

    if (fresh) {
        hand_off(s);
    } else {
        s->n.held_steps++;
    }
    call(k->pre_step, k->ctx);
    const rac_status st = rac_step(s->c, s->y_hold, u);
    call(k->post_step, k->ctx);
    s->n.steps++;
    if (st != RAC_OK) {
        s->n.step_errors++;
        /* The core writes a safe command whatever the status (rac_controller.h): the last
           command faded on a non-finite input, neutral when MMFR fails, the normal one
           when only the MPE update was skipped (RAC_E_SINGULAR). Only a bad argument
           leaves it undefined. */
        if (st == RAC_E_ARG) {
            memset(u, 0, sizeof u);
        }
    }
    /* Status first: a lockstep plant that has the command then also has the status of
       the same sample queued before it (frames and datagrams keep their order on one
       link), so the recorded controller mode is deterministic. */
    call(k->status, k->ctx);
    if (k->command != NULL) {
        k->command(k->ctx, u, s->echo);
    }
    s->neutral = true;
    for (unsigned i = 0u; i < RAC_M; ++i) {
        s->neutral = s->neutral && u[i] == (rac_real)0;
    }
}
