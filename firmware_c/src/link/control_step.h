/*
 * control_step.h - the port-independent half of a control period: from a checked sensor
 * sample to one rac_step and its outputs, with the fault and sensor-timeout policy.
 *
 * Both ports (port/linux/app.c on a poll loop, port/stm32h743/fw_app.c on a timer) make the
 * same choices, so they are made here, once:
 *   - hand-off: the newest sample the frame guard accepted (or faulted) waits for the next
 *     step; a newer one replaces it (counted), a dropped frame changes nothing;
 *   - fault: a faulted sample asserts rac_fault and the core steps on the last good data
 *     (held), so its fade to neutral proceeds and the plant gets an answer for that counter;
 *     the next good sample clears the fault;
 *   - timeout: a period without a sample is a sensor timeout once the plant has been heard;
 *     after timeout_fault_periods consecutive ones the fault is raised and the core steps on
 *     held data every period until data comes back;
 *   - safe command: the core's u is sent whatever rac_step returned, except RAC_E_ARG
 *     (the one status that leaves it undefined): then neutral;
 *   - order: the step's status goes out before its command, so a lockstep plant that has
 *     the command also has the status of the same sample (one link keeps its order).
 * The port keeps what is its own: where frames come from, the clock, how status and
 * command are encoded and sent (cs_sink), periodic messages, parameters.
 *
 * Caller-owned state, no heap, no I/O of its own; everything O(1) apart from rac_step.
 */
#ifndef RAC_LINK_CONTROL_STEP_H
#define RAC_LINK_CONTROL_STEP_H

#include <stdbool.h>
#include <stdint.h>

#include "frame_guard.h"
#include "link_types.h"
#include "rac/rac_controller.h"

typedef struct {
    uint32_t steps;         /* rac_step calls */
    uint32_t fault_steps;   /* steps on a faulted sample (held data, fault asserted) */
    uint32_t held_steps;    /* steps after sensor timeouts (held data) */
    uint32_t step_errors;   /* rac_step returned non-OK (its command is still sent) */
    uint32_t overwritten;   /* a ready sample replaced before it was stepped on */
    uint32_t faults_raised; /* rac_fault(c, true) calls (fault edges) */
} cs_counters;

/* The port's side of a step, called by cs_step in this order: pre_step, rac_step,
   post_step, status, command. Any may be NULL (nothing done). */
typedef struct {
    void *ctx;
    /* After the hand-off (the fault already set), just before rac_step: start the step
       timer; parameters that wait for the loop to be off can come into force here. */
    void (*pre_step)(void *ctx);
    /* Just after rac_step: stop the step timer (the status below reports it). */
    void (*post_step)(void *ctx);
    /* This step's status (rac_get_report is this step's; cs_state.echo its sample). */
    void (*status)(void *ctx);
    /* This step's command, degrees about trim, for sample counter echo. */
    void (*command)(void *ctx, const rac_real u[RAC_M], uint32_t echo);
} cs_sink;

typedef struct {
    rac_controller *c;
    fg_state guard;              /* the frames' checks; the port feeds it (cs_can_frame,
                                    cs_mav_sample) and reports its counters */
    link_sample ready;           /* newest checked sample not yet stepped on */
    fg_result ready_kind;        /* FG_SAMPLE or FG_FAULTED */
    rac_real y_hold[RAC_P_MAX];  /* last good sensor values (held through faults) */
    uint32_t echo;               /* counter of the sample last stepped on */
    uint32_t timeout_periods;    /* consecutive periods without a fresh sample */
    uint32_t timeout_fault_periods; /* ... that raise the input fault */
    bool have_ready;
    bool have_sample;            /* the plant has been heard (timeouts count only after) */
    bool fault;                  /* rac_fault(c, true) asserted by us */
    bool in_timeout;             /* the last period had no fresh sample */
    bool neutral;                /* the last command sent was 0 on every surface */
    cs_sink sink;
    cs_counters n;
} cs_state;

/* c: initialised by the caller (rac_init); the guard checks the first rac_get_p(c) sensors
   (all RAC_P_MAX of them for a controller without a design).
   timeout_fault_periods: consecutive timeouts before the fault (0 acts as 1). sink is
   copied; its ctx must outlive s. */
void cs_init(cs_state *s, rac_controller *c, uint32_t timeout_fault_periods, const cs_sink *sink);

/* A frame guard result: FG_SAMPLE / FG_FAULTED make *smp the ready sample (a waiting one
   is replaced and counted as overwritten); FG_DROPPED and FG_NONE change nothing. */
void cs_offer(cs_state *s, fg_result r, const link_sample *smp);
/* CAN lane: one received frame through the guard, then cs_offer. */
void cs_can_frame(cs_state *s, const link_can_frame *f);
/* MAVLink lane: one decoded ASE_HIL_SENSOR through the guard, then cs_offer. */
void cs_mav_sample(cs_state *s, const link_sample *raw);
/* A sample waits to be stepped on (cs_step(s, true)). */
bool cs_ready(const cs_state *s);

/*
 * A period ended without a sample. Before the plant is heard: nothing (false). After: a
 * sensor timeout (counted in the guard); the timeout_fault_periods-th consecutive one and
 * every later one raise the fault and return true: step on held data now (cs_step(s,
 * false)), so the core's fade proceeds and the command keeps going out.
 */
bool cs_timeout(cs_state *s);

/*
 * One control step. fresh: on the ready sample (call only when cs_ready; it is consumed,
 * its counter becomes echo, a good one clears the fault and becomes the held data, a
 * faulted one raises the fault); !fresh: on held data after cs_timeout returned true.
 * Then the sink's pre_step, rac_step, post_step, status and command, in this order, with
 * the safe-command rule above; neutral is updated from the command sent.
 */
void cs_step(cs_state *s, bool fresh);

#endif
