/*
 * test_control_step.c - the ports' control step (src/link/control_step.c) against a
 * scripted core defined here (rac_step returns what the test asks for and writes a given
 * command; every core call and sink call is logged in order): the hand-off of the newest
 * sample, overwritten and dropped ones; status before command, after rac_step; a faulted
 * sample raises the fault (once, before the step) and steps on held data; the timeout
 * policy (nothing before the plant is heard, the fault on the N-th consecutive timeout
 * and held steps from then on, reset by a fresh sample; N = 0 acts as 1); the safe
 * command (neutral on RAC_E_ARG only); neutral tracking; NULL hooks; the guard's lanes.
 */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "control_step.h"
#include "test_util.h"

/* ---- scripted core: only what control_step.c calls -------------------------------------- */

static char g_log[64]; /* F/f fault on/off, P pre, S rac_step, p post, s status, c command */
static unsigned g_nlog;
static rac_status g_step_status = RAC_OK;
static rac_real g_step_u[RAC_M];        /* what rac_step writes */
static rac_real g_step_y[RAC_P_MAX];    /* what rac_step was given */
static rac_real g_cmd_u[RAC_M];         /* what the sink's command got */
static uint32_t g_cmd_echo;
static unsigned g_faults_on, g_faults_off;

static void logc(char c)
{
    if (g_nlog + 1u < sizeof g_log) {
        g_log[g_nlog++] = c;
        g_log[g_nlog] = '\0';
    }
}

static void log_reset(void)
{
    g_nlog = 0u;
    g_log[0] = '\0';
}

rac_status rac_step(rac_controller *c, const rac_real *y, rac_real *u_deg)
{
    logc('S');
    for (unsigned i = 0u; i < RAC_P_MAX; ++i) {
        g_step_y[i] = y[i];
    }
    for (unsigned i = 0u; i < RAC_M; ++i) {
        u_deg[i] = g_step_u[i];
    }
    c->rep.samples++;
    return g_step_status;
}

void rac_fault(rac_controller *c, bool active)
{
    logc(active ? 'F' : 'f');
    if (active) {
        g_faults_on++;
    } else {
        g_faults_off++;
    }
    c->mode = active ? RAC_MODE_FAULT : RAC_MODE_OFF;
}

uint8_t rac_get_p(const rac_controller *c)
{
    return c->design != NULL ? c->design->p : 0u;
}

/* ---- sink ------------------------------------------------------------------------------ */

static cs_state g_s;
static unsigned g_ctx_ok;

static void on_pre(void *ctx)
{
    g_ctx_ok += ctx == &g_s;
    logc('P');
}

static void on_post(void *ctx)
{
    g_ctx_ok += ctx == &g_s;
    logc('p');
}

static void on_status(void *ctx)
{
    g_ctx_ok += ctx == &g_s;
    logc('s');
}

static void on_command(void *ctx, const rac_real u[RAC_M], uint32_t echo)
{
    g_ctx_ok += ctx == &g_s;
    logc('c');
    for (unsigned i = 0u; i < RAC_M; ++i) {
        g_cmd_u[i] = u[i];
    }
    g_cmd_echo = echo;
}

static rac_design g_design;
static rac_controller g_c;

static void setup(uint32_t timeout_fault_periods)
{
    const cs_sink sink = {&g_s, on_pre, on_post, on_status, on_command};
    memset(&g_design, 0, sizeof g_design);
    g_design.p = 2u;
    memset(&g_c, 0, sizeof g_c);
    g_c.design = &g_design;
    g_step_status = RAC_OK;
    for (unsigned i = 0u; i < RAC_M; ++i) {
        g_step_u[i] = (rac_real)(i + 1u);
        g_cmd_u[i] = (rac_real)-99;
    }
    g_faults_on = g_faults_off = 0u;
    g_ctx_ok = 0u;
    cs_init(&g_s, &g_c, timeout_fault_periods, &sink);
    log_reset();
}

static link_sample smp(uint32_t counter, double y0)
{
    link_sample s;
    memset(&s, 0, sizeof s);
    s.counter = counter;
    s.y[0] = y0;
    s.y[1] = -y0;
    s.y[2] = 1.0;
    s.y[3] = 2.0;
    s.valid = 0x0Fu;
    return s;
}

static void offer(fg_result r, uint32_t counter, double y0)
{
    const link_sample s = smp(counter, y0);
    cs_offer(&g_s, r, &s);
}

static bool log_is(const char *want)
{
    const bool ok = strcmp(g_log, want) == 0;
    if (!ok) {
        (void)fprintf(stderr, "  log \"%s\", expected \"%s\"\n", g_log, want);
    }
    log_reset();
    return ok;
}

static void test_init(void)
{
    setup(2u);
    CHECK(!cs_ready(&g_s) && !g_s.fault && !g_s.in_timeout && !g_s.have_sample);
    CHECK(g_s.neutral); /* nothing sent yet: neutral */
    CHECK(g_s.guard.used_mask == 0x03u); /* the design's p = 2 sensors */
    g_design.p = 4u;
    cs_init(&g_s, &g_c, 2u, &g_s.sink);
    CHECK(g_s.guard.used_mask == 0x0Fu);
    CHECK(g_s.sink.status == on_status && g_s.sink.ctx == &g_s); /* s's own sink: kept */
    g_design.p = 1u;
    cs_init(&g_s, &g_c, 2u, &g_s.sink);
    CHECK(g_s.guard.used_mask == 0x01u);
    g_c.design = NULL; /* no design: every sensor checked */
    cs_init(&g_s, &g_c, 2u, &g_s.sink);
    CHECK(g_s.guard.used_mask == 0x0Fu);
}

static void test_hand_off_and_order(void)
{
    setup(2u);
    offer(FG_SAMPLE, 5u, 0.25);
    CHECK(cs_ready(&g_s));
    cs_step(&g_s, true);
    /* no fault edge for a good sample while not faulted; status after the step, before
       the command */
    CHECK(log_is("PSpsc"));
    CHECK(g_ctx_ok == 4u);
    CHECK(!cs_ready(&g_s) && g_s.have_sample && g_s.echo == 5u && g_cmd_echo == 5u);
    CHECK(g_step_y[0] == (rac_real)0.25 && g_step_y[1] == (rac_real)-0.25 &&
          g_step_y[2] == (rac_real)1.0 && g_step_y[3] == (rac_real)2.0);
    CHECK(g_cmd_u[0] == (rac_real)1 && g_cmd_u[3] == (rac_real)4 && !g_s.neutral);
    CHECK(g_s.n.steps == 1u && g_s.n.step_errors == 0u && g_s.n.held_steps == 0u);

    /* a newer sample replaces the waiting one (counted); dropped / partial frames do not */
    offer(FG_SAMPLE, 6u, 0.5);
    offer(FG_SAMPLE, 7u, 0.75);
    offer(FG_DROPPED, 3u, 9.0);
    offer(FG_NONE, 8u, 9.0);
    CHECK(g_s.n.overwritten == 1u && cs_ready(&g_s) && g_s.ready.counter == 7u);
    cs_step(&g_s, true);
    CHECK(log_is("PSpsc") && g_cmd_echo == 7u && g_step_y[0] == (rac_real)0.75);
    offer(FG_DROPPED, 9u, 9.0);
    CHECK(!cs_ready(&g_s));

    /* a neutral command is tracked */
    memset(g_step_u, 0, sizeof g_step_u);
    offer(FG_SAMPLE, 8u, 0.0);
    cs_step(&g_s, true);
    CHECK(g_s.neutral);
    g_step_u[2] = (rac_real)-0.5;
    offer(FG_SAMPLE, 9u, 0.0);
    cs_step(&g_s, true);
    CHECK(!g_s.neutral);
}

static void test_faulted_sample(void)
{
    setup(2u);
    offer(FG_SAMPLE, 1u, 0.125);
    cs_step(&g_s, true);
    CHECK(log_is("PSpsc"));
    /* faulted: the fault raised before the step, which runs on the held data and answers
       the faulted sample's counter */
    offer(FG_FAULTED, 2u, 7.0);
    cs_step(&g_s, true);
    CHECK(log_is("FPSpsc"));
    CHECK(g_s.fault && g_s.n.faults_raised == 1u && g_s.n.fault_steps == 1u);
    CHECK(g_step_y[0] == (rac_real)0.125 && g_cmd_echo == 2u);
    /* another one: no second edge (the core sees the fault once) */
    offer(FG_FAULTED, 3u, 7.0);
    cs_step(&g_s, true);
    CHECK(log_is("PSpsc") && g_faults_on == 1u && g_s.n.fault_steps == 2u);
    CHECK(g_step_y[0] == (rac_real)0.125);
    /* good data again: the fault cleared first, then the step on the new data */
    offer(FG_SAMPLE, 4u, 0.5);
    cs_step(&g_s, true);
    CHECK(log_is("fPSpsc") && !g_s.fault && g_faults_off == 1u);
    CHECK(g_step_y[0] == (rac_real)0.5 && g_s.n.faults_raised == 1u && g_s.n.steps == 4u);
}

static void test_timeouts(void)
{
    setup(3u);
    /* before the plant is heard: nothing times out, nothing is stepped */
    for (unsigned i = 0u; i < 10u; ++i) {
        CHECK(!cs_timeout(&g_s));
    }
    CHECK(g_s.guard.n.sensor_timeouts == 0u && !g_s.in_timeout && log_is(""));
    offer(FG_SAMPLE, 10u, 0.25);
    cs_step(&g_s, true);
    CHECK(log_is("PSpsc"));
    /* N = 3: two timeouts counted, no step; the third raises the fault, step on held data */
    CHECK(!cs_timeout(&g_s) && g_s.in_timeout && !g_s.fault);
    CHECK(!cs_timeout(&g_s) && !g_s.fault && g_s.guard.n.sensor_timeouts == 2u);
    CHECK(log_is(""));
    CHECK(cs_timeout(&g_s) && g_s.fault && g_s.n.faults_raised == 1u);
    CHECK(log_is("F"));
    offer(FG_DROPPED, 10u, 9.0); /* a repeated frame does not end the timeout */
    cs_step(&g_s, false);
    CHECK(log_is("PSpsc") && g_s.n.held_steps == 1u && g_s.n.fault_steps == 0u);
    CHECK(g_step_y[0] == (rac_real)0.25 && g_cmd_echo == 10u); /* held data, last counter */
    /* and every period after it, without a second fault edge */
    CHECK(cs_timeout(&g_s));
    cs_step(&g_s, false);
    CHECK(log_is("PSpsc") && g_s.n.held_steps == 2u && g_faults_on == 1u);
    CHECK(g_s.guard.n.sensor_timeouts == 4u && g_s.in_timeout);
    /* a fresh sample ends it: fault cleared, the count restarts */
    offer(FG_SAMPLE, 11u, 0.5);
    cs_step(&g_s, true);
    CHECK(log_is("fPSpsc") && !g_s.fault && !g_s.in_timeout);
    CHECK(!cs_timeout(&g_s) && !cs_timeout(&g_s) && cs_timeout(&g_s));
    CHECK(g_s.n.faults_raised == 2u);
    /* a faulted sample also counts as fresh for the timeout count */
    offer(FG_FAULTED, 12u, 9.0);
    cs_step(&g_s, true);
    CHECK(!g_s.in_timeout && !cs_timeout(&g_s) && g_s.fault);

    setup(1u); /* N = 1: the first timeout faults */
    offer(FG_SAMPLE, 1u, 0.0);
    cs_step(&g_s, true);
    CHECK(cs_timeout(&g_s) && g_s.fault);
    setup(0u); /* N = 0 acts as 1 */
    offer(FG_SAMPLE, 1u, 0.0);
    cs_step(&g_s, true);
    CHECK(cs_timeout(&g_s) && g_s.fault);
}

static void test_safe_command(void)
{
    setup(2u);
    /* RAC_E_ARG leaves u undefined: neutral is sent */
    for (unsigned i = 0u; i < RAC_M; ++i) {
        g_step_u[i] = (rac_real)99;
    }
    g_step_status = RAC_E_ARG;
    offer(FG_SAMPLE, 1u, 0.0);
    cs_step(&g_s, true);
    CHECK(log_is("PSpsc") && g_s.n.step_errors == 1u && g_s.n.steps == 1u);
    CHECK(g_cmd_u[0] == (rac_real)0 && g_cmd_u[1] == (rac_real)0 && g_cmd_u[2] == (rac_real)0 &&
          g_cmd_u[3] == (rac_real)0 && g_s.neutral);
    /* every other status: the core's command (a fade, neutral or the normal one) as is */
    const rac_status others[] = {RAC_E_NONFINITE, RAC_E_SINGULAR, RAC_E_RANGE};
    for (unsigned k = 0u; k < sizeof others / sizeof others[0]; ++k) {
        g_step_status = others[k];
        g_step_u[1] = (rac_real)(0.5 + (double)k);
        offer(FG_SAMPLE, 2u + k, 0.0);
        cs_step(&g_s, true);
        CHECK(g_cmd_u[1] == (rac_real)(0.5 + (double)k) && g_cmd_u[0] == (rac_real)99);
        CHECK(!g_s.neutral && g_s.n.step_errors == 2u + k);
    }
    /* a fault does not zero the command itself: the core fades it */
    g_step_status = RAC_OK;
    offer(FG_FAULTED, 9u, 0.0);
    cs_step(&g_s, true);
    CHECK(g_s.fault && g_cmd_u[0] == (rac_real)99 && g_s.n.step_errors == 4u);
}

static void test_null_hooks(void)
{
    static const cs_sink none = {NULL, NULL, NULL, NULL, NULL};
    setup(2u);
    cs_init(&g_s, &g_c, 2u, &none);
    offer(FG_SAMPLE, 1u, 0.0);
    cs_step(&g_s, true);
    CHECK(log_is("S") && g_s.n.steps == 1u && !g_s.neutral);
}

static void test_lanes(void)
{
    setup(2u);
    /* MAVLink: through the guard; a repeated counter is dropped, nothing to step on */
    link_sample raw = smp(40u, 0.1);
    cs_mav_sample(&g_s, &raw);
    CHECK(cs_ready(&g_s) && g_s.ready.counter == 40u && g_s.guard.n.accepted == 1u);
    cs_step(&g_s, true);
    cs_mav_sample(&g_s, &raw);
    CHECK(!cs_ready(&g_s) && g_s.guard.n.repeated == 1u);
    /* a used sensor out of range: faulted, stepped in fault on held data */
    raw = smp(41u, (double)NAN);
    cs_mav_sample(&g_s, &raw);
    CHECK(cs_ready(&g_s) && g_s.ready_kind == FG_FAULTED);
    log_reset();
    cs_step(&g_s, true);
    CHECK(log_is("FPSpsc") && g_step_y[0] == (rac_real)0.1 && g_cmd_echo == 41u);
    /* CAN: an error frame is counted by the guard, nothing is ready */
    link_can_frame f;
    memset(&f, 0, sizeof f);
    f.id = LINK_CAN_ERR_FLAG;
    cs_can_frame(&g_s, &f);
    CHECK(!cs_ready(&g_s) && g_s.guard.n.error_frames == 1u);
}

int main(void)
{
    test_init();
    test_hand_off_and_order();
    test_faulted_sample();
    test_timeouts();
    test_safe_command();
    test_null_hooks();
    test_lanes();
    return test_report("test_control_step");
}
