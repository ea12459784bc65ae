/*
 * replay.c - the shared C/Python test vectors (tests/vectors/rac_NAME.json, converted
 * by tools/vectors_to_c.py) replayed through the controller core, plus one block 5 run.
 *
 * One source, three builds (target/CMakeLists.txt):
 *   host (RAC_REPLAY_HOST, double): runs every replay and writes what it computed as C
 *     source (argv[1]), the reference the target builds are compared with;
 *   Cortex-M7 under QEMU (double): (A) every command, mode, id_state and id_error bit for
 *     bit equal to the host's; (B) against the vectors' recorded reference outputs with
 *     the tolerance of tests/test_rac_binding.py; (C) instructions per rac_step (QEMU
 *     -icount) within DESIGN.md's 50 k; (D) the stack rac_step needs within what the
 *     flight image reserves for it;
 *   Cortex-M4F under QEMU (RAC_USE_FLOAT): (A') the commands' signal-to-noise ratio
 *     against the host's double ones above RP_FLOAT_SNR_MIN_DB, block 5's pick the same;
 *     (C) and (D) as on the M7.
 * The runs: each vector from its own case's design ("free-running": the controller sees
 * only the recorded y and its own state), and "auto": rac_lco_case1 with block 5 on the
 * whole design table, started from the first p = 2 design as `ase_rac --case auto` is
 * (switch-on, selection, theta restart, MPE updates: the realistic worst case).
 *
 * (B) in detail, as in the binding test: |u - u_ref| <= 1e-9 max|u_ref| + 1e-12 deg,
 * |id_error - id_error_ref| <= 1e-9, mode and id_state equal, up to the vector's
 * predictability horizon: the first sample where the core itself, with every input moved
 * by one ulp, drifts from its unperturbed run by 1 % of that tolerance (the binding test
 * measures it on the reference; rac_damage_case2's adaptive loop amplifies rounding by
 * about 2.5x per sample, so two implementations with different rounding cannot agree
 * beyond it). The compared range must cover the whole vector or at least 5 MPE updates.
 * Exit code 0: every check passed; 1: a check failed (the lines above say which).
 */
#include "replay.h"

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "rac/rac_controller.h"
#include "rac_design_table.h"
#include "rac_vectors.h"

#ifdef RAC_REPLAY_HOST
#include <stdio.h>
#else
#include "insn_count.h"
#include "semihost.h"
#endif

/* DESIGN.md section 6: a controller step on the Cortex-M7 under QEMU -icount. */
#define RP_STEP_INSN_BUDGET 50000u
/* Stack rac_step may use (measured below the replay loop); the flight image reserves
   this plus its own frames (port/stm32h743/fw_config.h). */
#ifndef RP_CPU_NAME
#define RP_CPU_NAME "host"
#endif
#ifndef RP_STEP_STACK_MAX
#define RP_STEP_STACK_MAX 1024u
#endif
/* Single precision (M4F) against the double reference: the threshold and its reason are
   in docs/firmware.md ("Single precision"). */
#define RP_FLOAT_SNR_MIN_DB 80
/* tests/test_rac_binding.py */
#define RP_U_REL 1e-9
#define RP_U_ABS 1e-12
#define RP_ID_ERR_ABS 1e-9
#define RP_HORIZON_FRACTION 1e-2
#define RP_MIN_UPDATES 5u
#define RP_RUNS_MAX 16u

typedef struct {
    uint16_t n;
    rac_real u[RP_MAX_N][RAC_M];
    rac_real id_error[RP_MAX_N];
    uint8_t mode[RP_MAX_N];
    uint8_t id_state[RP_MAX_N];
    bool update[RP_MAX_N]; /* an MPE update ran in this step */
    int16_t selected;
    rp_pick pick;          /* block 5's result at the end */
    bool ok;               /* rac_init (and rac_set_database) accepted the run */
} run_out;

static rac_controller g_c;
static run_out g_nom;
static unsigned g_failures;

/* ---- output: no printf on the target (the float image must not pull in the soft-double
   helpers that printf's %f needs), a few integer formatters instead ------------------ */

static void out_s(const char *s)
{
#ifdef RAC_REPLAY_HOST
    (void)fputs(s, stdout);
#else
    semihost_puts(s);
#endif
}

static void out_u(uint32_t v)
{
    char buf[12];
    size_t i = sizeof buf - 1u;
    buf[i] = '\0';
    do {
        buf[--i] = (char)('0' + (char)(v % 10u));
        v /= 10u;
    } while (v != 0u && i > 0u);
    out_s(&buf[i]);
}

static void out_i(int32_t v)
{
    if (v < 0) {
        out_s("-");
        out_u((uint32_t)(-(v + 1)) + 1u);
    } else {
        out_u((uint32_t)v);
    }
}

#ifndef RAC_REPLAY_HOST
/* x with one decimal (|x| < 2e8). */
static void out_f1(rac_real x)
{
    if (!isfinite(x)) {
        out_s(x > (rac_real)0 ? "inf" : (x < (rac_real)0 ? "-inf" : "nan"));
        return;
    }
    const int32_t t = (int32_t)(x * (rac_real)10 + (x < (rac_real)0 ? (rac_real)-0.5 : (rac_real)0.5));
    if (t < 0) {
        out_s("-");
    }
    const uint32_t a = (t < 0) ? (uint32_t)(-(t + 1)) + 1u : (uint32_t)t;
    out_u(a / 10u);
    out_s(".");
    out_u(a % 10u);
}

/* x as d.dde[+-]XX (3 significant digits). */
static void out_e(rac_real x)
{
    if (x == (rac_real)0) {
        out_s("0");
        return;
    }
    if (!isfinite(x)) {
        out_f1(x);
        return;
    }
    if (x < (rac_real)0) {
        out_s("-");
        x = -x;
    }
    int32_t e = 0;
    while (x >= (rac_real)10) {
        x /= (rac_real)10;
        e++;
    }
    while (x < (rac_real)1) {
        x *= (rac_real)10;
        e--;
    }
    uint32_t m = (uint32_t)(x * (rac_real)100 + (rac_real)0.5);
    if (m >= 1000u) {
        m /= 10u;
        e++;
    }
    out_u(m / 100u);
    out_s(".");
    out_u((m / 10u) % 10u);
    out_u(m % 10u);
    out_s(e < 0 ? "e-" : "e+");
    out_u((uint32_t)(e < 0 ? -e : e));
}
#endif

static void fail(const char *what)
{
    g_failures++;
    out_s("FAIL: ");
    out_s(what);
    out_s("\n");
}

/* ---- instruction counting (target) ------------------------------------------------- */

#ifndef RAC_REPLAY_HOST
static uint32_t g_insn_per_tick;
static uint32_t g_insn[RP_RUNS_MAX * RP_MAX_N];
static unsigned g_n_insn;
static uint32_t g_insn_max;
static const char *g_insn_max_run;
static uint16_t g_insn_max_k;
static uint8_t g_insn_max_mode;
static uint32_t g_insn_upd[RP_RUNS_MAX * RP_MAX_N]; /* steps with an MPE update */
static unsigned g_n_insn_upd;

/* Calibration with a loop of known length: 2 instructions per iteration. The ratio must
   come out an integer to within one tick (QEMU -icount shift=0, SysTick on the 25 MHz
   processor clock: 40), else the numbers below would mean nothing. */
static bool calibrate(void)
{
    insn_count_init();
    const uint32_t iters = 200000u;
    const uint32_t ticks = insn_count_known_loop(iters);
    if (ticks == 0u) {
        fail("SysTick does not count (not QEMU, or no -icount?)");
        return false;
    }
    const uint32_t k = (2u * iters + ticks / 2u) / ticks;
    const uint32_t err = (2u * iters > k * ticks) ? 2u * iters - k * ticks : k * ticks - 2u * iters;
    out_s("insn: calibration loop of ");
    out_u(2u * iters);
    out_s(" instructions = ");
    out_u(ticks);
    out_s(" SysTick ticks: ");
    out_u(k);
    out_s(" instructions per tick\n");
    if (k == 0u || err > k) {
        fail("instruction count calibration is not an integer ratio");
        return false;
    }
    g_insn_per_tick = k;
    return true;
}
#endif

/* ---- stack high-water mark (target) ------------------------------------------------ */

#ifndef RAC_REPLAY_HOST
#define RP_PAINT 0xC0FFEE5Au
extern uint32_t tgt_stack_bottom[];
static uintptr_t g_paint_top;

static uintptr_t current_sp(void)
{
    uintptr_t sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    return sp;
}

/* Paint the free stack below the caller's frame (leaving this function's own frame). */
__attribute__((noinline)) static void stack_paint(void)
{
    g_paint_top = current_sp() - 256u;
    for (uint32_t *p = tgt_stack_bottom; (uintptr_t)p < g_paint_top; ++p) {
        *p = RP_PAINT;
    }
}

/* Bytes used below g_paint_top since stack_paint (+ the 256 it left). */
static uint32_t stack_used(void)
{
    const uint32_t *p = tgt_stack_bottom;
    while ((uintptr_t)p < g_paint_top && *p == RP_PAINT) {
        ++p;
    }
    return (uint32_t)(g_paint_top + 256u - (uintptr_t)p);
}
#endif

/* ---- one replay -------------------------------------------------------------------- */

static const rac_design *first_p2_design(void)
{
    for (unsigned i = 0u; i < rac_design_count; ++i) {
        if (rac_design_table[i].p == 2u) {
            return &rac_design_table[i];
        }
    }
    return NULL;
}

#ifndef RAC_USE_FLOAT
static uint32_t g_rng;
static rac_real perturbed(rac_real v)
{
    g_rng ^= g_rng << 13;
    g_rng ^= g_rng >> 17;
    g_rng ^= g_rng << 5;
    if (!isfinite(v)) {
        return v;
    }
    return nextafter(v, (g_rng & 1u) ? (rac_real)INFINITY : -(rac_real)INFINITY);
}
#endif

/* Replay v (auto_case: block 5 on the design table, from the first p = 2 design). With
   perturb, every finite input moved by one ulp up or down (double builds only). */
static void run(const rv_vector *v, bool auto_case, bool perturb, bool count, const char *label,
                run_out *o)
{
    rac_params prm;
    v->params(&prm);
    const rac_design *d = auto_case ? first_p2_design() : rac_design_find(v->case_name);
    o->n = v->n;
    o->ok = d != NULL && rac_init(&g_c, d, &prm) == RAC_OK &&
            (!auto_case || rac_set_database(&g_c, rac_design_table,
                                            (uint16_t)rac_design_count) == RAC_OK);
    o->selected = RAC_SELECT_NO_MATCH;
    if (!o->ok) {
        return;
    }
#ifndef RAC_USE_FLOAT
    g_rng = 7u;
#endif
    uint16_t ev = 0u;
    for (uint16_t k = 0u; k < v->n; ++k) {
        for (; ev < v->n_events && v->events[ev].k == k; ++ev) {
            if (v->events[ev].kind == RV_EV_ENGAGE) {
                rac_engage(&g_c, v->events[ev].on);
            } else {
                rac_fault(&g_c, v->events[ev].on);
            }
        }
        rac_real y[RAC_P_MAX];
        for (uint16_t i = 0u; i < v->p; ++i) {
#ifndef RAC_USE_FLOAT
            y[i] = perturb ? perturbed(v->y[k][i]) : v->y[k][i];
#else
            (void)perturb;
            y[i] = v->y[k][i];
#endif
        }
        rac_real u[RAC_M];
#ifndef RAC_REPLAY_HOST
        const uint32_t t0 = insn_count_ticks();
        (void)rac_step(&g_c, y, u);
        const uint32_t insn = insn_count_elapsed(t0, insn_count_ticks()) * g_insn_per_tick;
#else
        (void)count;
        (void)label;
        (void)rac_step(&g_c, y, u);
#endif
        const rac_report *r = rac_get_report(&g_c);
        for (uint16_t i = 0u; i < RAC_M; ++i) {
            o->u[k][i] = u[i];
        }
        o->id_error[k] = r->id_error;
        o->mode[k] = (uint8_t)r->mode;
        o->id_state[k] = (uint8_t)r->id_state;
        o->update[k] = (r->mode == RAC_MODE_IDENTIFYING || r->mode == RAC_MODE_ACTIVE) &&
                       g_c.mpe.win_count >= g_c.mpe.nphi / 2u;
#ifndef RAC_REPLAY_HOST
        if (count && g_n_insn < RP_RUNS_MAX * RP_MAX_N) {
            g_insn[g_n_insn++] = insn;
            if (o->update[k]) {
                g_insn_upd[g_n_insn_upd++] = insn;
            }
            if (insn > g_insn_max) {
                g_insn_max = insn;
                g_insn_max_run = label;
                g_insn_max_k = k;
                g_insn_max_mode = o->mode[k];
            }
        }
#endif
    }
    const rac_report *r = rac_get_report(&g_c);
    o->selected = r->selected;
    o->pick.source = (uint8_t)r->pick_source;
    o->pick.nearest_case_id = r->nearest_case_id;
    o->pick.runner_up_case_id = r->runner_up_case_id;
    o->pick.pick_residual = r->pick_residual;
    o->pick.select_residual = r->select_residual;
    o->pick.runner_up_residual = r->runner_up_residual;
}

/* "auto_" + name for the block 5 run, else name (truncated to fit). */
static void label_of(char *out, size_t size, bool auto_run, const char *name)
{
    static const char prefix[] = "auto_";
    size_t n = 0u;
    for (size_t i = 0u; auto_run && prefix[i] != '\0' && n + 1u < size; ++i) {
        out[n++] = prefix[i];
    }
    for (size_t i = 0u; name[i] != '\0' && n + 1u < size; ++i) {
        out[n++] = name[i];
    }
    out[n] = '\0';
}

#if !defined(RAC_REPLAY_HOST) && !defined(RAC_USE_FLOAT)
static bool same_real(rac_real a, rac_real b)
{
    return (isnan(a) && isnan(b)) || memcmp(&a, &b, sizeof a) == 0;
}

#endif

#ifndef RAC_REPLAY_HOST
/* Block 5's result the same: cases and source, and (exact: the double builds) the
   distances bit for bit. */
static bool same_pick(const rp_pick *a, const rp_pick *b, bool exact)
{
    bool same = a->source == b->source && a->nearest_case_id == b->nearest_case_id &&
                a->runner_up_case_id == b->runner_up_case_id;
#ifndef RAC_USE_FLOAT
    if (exact) {
        same = same && same_real(a->pick_residual, b->pick_residual) &&
               same_real(a->select_residual, b->select_residual) &&
               same_real(a->runner_up_residual, b->runner_up_residual);
    }
#else
    (void)exact; /* single precision: its own signature estimate, other distances */
#endif
    return same;
}
#endif

/* ---- the predictability horizon (double builds) ------------------------------------ */

#ifndef RAC_USE_FLOAT
static rac_real absd(rac_real x)
{
    return x < (rac_real)0 ? -x : x;
}

/* The binding test's command tolerance for v: 1e-9 max|u_ref| + 1e-12. */
static rac_real tolerance(const rv_vector *v)
{
    rac_real scale = (rac_real)0;
    for (uint16_t k = 0u; k < v->n; ++k) {
        for (uint16_t i = 0u; i < RAC_M; ++i) {
            const rac_real a = absd(v->u[k][i]);
            scale = (isfinite(a) && a > scale) ? a : scale;
        }
    }
    return (rac_real)RP_U_REL * scale + (rac_real)RP_U_ABS;
}

/* First sample where the run with every input moved by one ulp drifts from `nominal` by
   RP_HORIZON_FRACTION of the tolerance; v->n if none. */
static run_out g_pert;
static uint16_t predictability_horizon(const rv_vector *v, bool auto_run, const run_out *nominal)
{
    const rac_real limit = (rac_real)RP_HORIZON_FRACTION * tolerance(v);
    run(v, auto_run, true, false, v->name, &g_pert);
    for (uint16_t k = 0u; k < v->n; ++k) {
        for (uint16_t i = 0u; i < RAC_M; ++i) {
            if (absd(nominal->u[k][i] - g_pert.u[k][i]) > limit) {
                return k;
            }
        }
    }
    return v->n;
}
#endif

/* ---- host: write the trace ------------------------------------------------------- */

#ifdef RAC_REPLAY_HOST
static void trace_real(FILE *f, rac_real x)
{
    if (isnan(x)) {
        (void)fputs("(rac_real)NAN", f);
    } else {
        (void)fprintf(f, "RT(%a)", (double)x);
    }
}

static void trace_run(FILE *f, unsigned idx, const run_out *o)
{
    (void)fprintf(f, "static const rac_real t%u_u[%u][RAC_M] = {\n", idx, o->n);
    for (uint16_t k = 0u; k < o->n; ++k) {
        (void)fputs("    {", f);
        for (uint16_t i = 0u; i < RAC_M; ++i) {
            trace_real(f, o->u[k][i]);
            (void)fputs(i + 1u < RAC_M ? ", " : "},\n", f);
        }
    }
    (void)fprintf(f, "};\nstatic const rac_real t%u_id_error[%u] = {\n", idx, o->n);
    for (uint16_t k = 0u; k < o->n; ++k) {
        (void)fputs("    ", f);
        trace_real(f, o->id_error[k]);
        (void)fputs(",\n", f);
    }
    (void)fprintf(f, "};\nstatic const uint8_t t%u_mode[%u] = {", idx, o->n);
    for (uint16_t k = 0u; k < o->n; ++k) {
        (void)fprintf(f, "%s%uu,", (k % 32u) ? " " : "\n    ", o->mode[k]);
    }
    (void)fprintf(f, "\n};\nstatic const uint8_t t%u_id_state[%u] = {", idx, o->n);
    for (uint16_t k = 0u; k < o->n; ++k) {
        (void)fprintf(f, "%s%uu,", (k % 32u) ? " " : "\n    ", o->id_state[k]);
    }
    (void)fputs("\n};\n", f);
}
#endif

/* ---- target: the checks ------------------------------------------------------------ */

#ifndef RAC_REPLAY_HOST
static const rp_trace *host_trace(const char *name)
{
    for (unsigned i = 0u; i < rp_host_trace_count; ++i) {
        if (strcmp(rp_host_trace[i].name, name) == 0) {
            return &rp_host_trace[i];
        }
    }
    return NULL;
}

#ifndef RAC_USE_FLOAT
/* (A) bit for bit against the host. */
static void check_host(const char *name, const run_out *o)
{
    const rp_trace *t = host_trace(name);
    if (t == NULL || t->n != o->n) {
        fail("host trace missing or of another length (rebuild the host replay)");
        return;
    }
    unsigned differ = 0u;
    unsigned first = 0u;
    rac_real dmax = (rac_real)0;
    for (uint16_t k = 0u; k < o->n; ++k) {
        bool same = same_real(o->id_error[k], t->id_error[k]) && o->mode[k] == t->mode[k] &&
                    o->id_state[k] == t->id_state[k];
        for (uint16_t i = 0u; i < RAC_M; ++i) {
            same = same && same_real(o->u[k][i], t->u[k][i]);
            const rac_real d = absd(o->u[k][i] - t->u[k][i]);
            dmax = d > dmax ? d : dmax;
        }
        if (!same && differ++ == 0u) {
            first = k;
        }
    }
    out_s("  (A) host agreement: ");
    out_u(o->n - differ);
    out_s("/");
    out_u(o->n);
    out_s(" samples bit-identical (u, id_error, mode, id_state)");
    if (differ != 0u) {
        out_s(", first difference at sample ");
        out_u(first);
        out_s(", max |du| ");
        out_e(dmax);
        out_s(" deg\n");
        fail("target and host differ (the core must be bit-identical with -ffp-contract=off)");
        return;
    }
    if (t->selected != o->selected) {
        fail("block 5 picked a different design than on the host");
    }
    if (!same_pick(&t->pick, &o->pick, true)) {
        fail("block 5's pick (source, cases, distances) differs from the host's");
    }
    out_s("\n");
}

/* (B) against the recorded reference outputs, to the predictability horizon. */
static void check_reference(const rv_vector *v, const run_out *o)
{
    const rac_real tol = tolerance(v);
    const uint16_t horizon = predictability_horizon(v, false, o);
    unsigned updates = 0u;
    rac_real dmax = (rac_real)0;
    for (uint16_t k = 0u; k < horizon; ++k) {
        updates += o->update[k] ? 1u : 0u;
        for (uint16_t i = 0u; i < RAC_M; ++i) {
            const rac_real d = absd(o->u[k][i] - v->u[k][i]);
            const bool both_nan = isnan(o->u[k][i]) && isnan(v->u[k][i]);
            if (!both_nan && !(d <= tol)) {
                out_s("  (B) sample ");
                out_u(k);
                out_s(": |u - u_ref| = ");
                out_e(d);
                out_s(" > tolerance ");
                out_e(tol);
                out_s("\n");
                fail("command differs from the vector's reference output (stale vectors? "
                     "run tools/make_rac_vectors.py)");
                return;
            }
            dmax = (!both_nan && d > dmax) ? d : dmax;
        }
        if (o->mode[k] != v->mode[k] || o->id_state[k] != v->id_state[k] ||
            !(absd(o->id_error[k] - v->id_error[k]) <= (rac_real)RP_ID_ERR_ABS)) {
            out_s("  (B) sample ");
            out_u(k);
            out_s(": mode ");
            out_u(o->mode[k]);
            out_s(" (reference ");
            out_u(v->mode[k]);
            out_s("), id_state ");
            out_u(o->id_state[k]);
            out_s(" (");
            out_u(v->id_state[k]);
            out_s("), id_error ");
            out_e(o->id_error[k]);
            out_s(" (");
            out_e(v->id_error[k]);
            out_s(")\n");
            fail("state differs from the vector's reference output (stale vectors? run "
                 "tools/make_rac_vectors.py)");
            return;
        }
    }
    out_s("  (B) reference: ");
    out_u(horizon);
    out_s("/");
    out_u(v->n);
    out_s(" samples to the predictability horizon within tolerance ");
    out_e(tol);
    out_s(" deg (max |du| ");
    out_e(dmax);
    out_s("), ");
    out_u(updates);
    out_s(" MPE updates\n");
    if (horizon < v->n && updates < RP_MIN_UPDATES) {
        fail("the compared range covers fewer than 5 MPE updates");
    }
}
#else
/* (A') single precision against the host's double: SNR of the commands in dB. */
static void check_snr(const char *name, const run_out *o)
{
    const rp_trace *t = host_trace(name);
    if (t == NULL || t->n != o->n) {
        fail("host trace missing or of another length (rebuild the host replay)");
        return;
    }
    /* over the double build's predictability horizon (the threshold), and the whole run */
    rac_real sig[2] = {(rac_real)0, (rac_real)0};
    rac_real err[2] = {(rac_real)0, (rac_real)0};
    unsigned mode_differ = 0u;
    for (uint16_t k = 0u; k < o->n; ++k) {
        const unsigned in = (k < t->horizon) ? 1u : 0u;
        for (uint16_t i = 0u; i < RAC_M; ++i) {
            const rac_real d = o->u[k][i] - t->u[k][i];
            sig[0] += t->u[k][i] * t->u[k][i];
            err[0] += d * d;
            sig[1] += in ? t->u[k][i] * t->u[k][i] : (rac_real)0;
            err[1] += in ? d * d : (rac_real)0;
        }
        mode_differ += (in && o->mode[k] != t->mode[k]) ? 1u : 0u;
    }
    rac_real snr[2];
    for (unsigned j = 0u; j < 2u; ++j) {
        snr[j] = (err[j] > (rac_real)0) ? (rac_real)10 * log10f(sig[j] / err[j]) : (rac_real)INFINITY;
    }
    out_s("  (A') float vs host double: command SNR ");
    out_f1(snr[1]);
    out_s(" dB to the horizon (");
    out_u(t->horizon);
    out_s("/");
    out_u(o->n);
    out_s(" samples, threshold ");
    out_u(RP_FLOAT_SNR_MIN_DB);
    out_s(" dB, rms error ");
    out_e(sqrtf(err[1] / (rac_real)(t->horizon * RAC_M)));
    out_s(" deg, mode differs in ");
    out_u(mode_differ);
    out_s("); whole run ");
    out_f1(snr[0]);
    out_s(" dB\n");
    if (!(snr[1] >= (rac_real)RP_FLOAT_SNR_MIN_DB) || mode_differ != 0u) {
        fail("single-precision commands below the SNR threshold (or another mode)");
    }
    if (t->selected != o->selected) {
        fail("block 5 picked a different design than the double build");
    }
    if (!same_pick(&t->pick, &o->pick, false)) {
        fail("block 5's pick (source, nearest and runner-up cases) differs from the double "
             "build's");
    }
}
#endif

static void sort_u32(uint32_t *a, unsigned n)
{
    for (unsigned gap = n / 2u; gap > 0u; gap /= 2u) { /* Shell sort: no recursion */
        for (unsigned i = gap; i < n; ++i) {
            const uint32_t x = a[i];
            unsigned j = i;
            for (; j >= gap && a[j - gap] > x; j -= gap) {
                a[j] = a[j - gap];
            }
            a[j] = x;
        }
    }
}

static void report_insn(void)
{
    sort_u32(g_insn, g_n_insn);
    sort_u32(g_insn_upd, g_n_insn_upd);
    out_s("insn: rac_step over ");
    out_u(g_n_insn);
    out_s(" steps: median ");
    out_u(g_insn[g_n_insn / 2u]);
    out_s(", p99 ");
    out_u(g_insn[(g_n_insn * 99u) / 100u]);
    out_s(", max ");
    out_u(g_insn_max);
    out_s(" (");
    out_s(g_insn_max_run);
    out_s(" sample ");
    out_u(g_insn_max_k);
    out_s(", mode ");
    out_u(g_insn_max_mode);
    out_s("); steps with an MPE update: ");
    out_u(g_n_insn_upd);
    if (g_n_insn_upd > 0u) {
        out_s(", median ");
        out_u(g_insn_upd[g_n_insn_upd / 2u]);
    }
    out_s("; budget ");
    out_u(RP_STEP_INSN_BUDGET);
    out_s(" (+-");
    out_u(g_insn_per_tick);
    out_s(")\n");
    if (g_n_insn == 0u || g_n_insn_upd == 0u) {
        fail("no steps (or no MPE update) counted");
    }
    if (g_insn_max > RP_STEP_INSN_BUDGET) {
        fail("rac_step above the instruction budget");
    }
}
#endif

int main(int argc, char **argv)
{
#ifdef RAC_REPLAY_HOST
    if (argc != 2) {
        (void)fputs("usage: rac_replay_host TRACE.c\n", stderr);
        return 2;
    }
    FILE *f = fopen(argv[1], "w");
    if (f == NULL) {
        perror(argv[1]);
        return 2;
    }
    (void)fputs("/* Generated by the host build of firmware_c/target/replay.c. Do not edit. */\n"
                "#include <math.h>\n\n#include \"replay.h\"\n\n"
                "/* exact in double (hexadecimal); rounded once, at compile time, in float */\n"
                "#define RT(x) ((rac_real)(x))\n\n",
                f);
    unsigned nt = 0u;
    char names[RP_RUNS_MAX][64];
    int16_t sel[RP_RUNS_MAX];
    rp_pick picks[RP_RUNS_MAX];
    uint16_t ns[RP_RUNS_MAX];
    uint16_t hz[RP_RUNS_MAX];
#else
    (void)argc;
    (void)argv;
    /* which half: "check" (A, B / A'), "budget" (C, D); both when neither is named */
    char cmd[96];
    semihost_cmdline(cmd, sizeof cmd);
    const bool do_check = strstr(cmd, "budget") == NULL;
    const bool do_budget = strstr(cmd, "check") == NULL;
    out_s("replay: " RP_CPU_NAME);
    out_s(sizeof(rac_real) == 4u ? ", single precision (RAC_USE_FLOAT)\n" : ", double precision\n");
    if (do_budget) {
        if (!calibrate()) {
            return 1;
        }
        stack_paint();
    }
#endif
    const rv_vector *lco = NULL;
    for (unsigned r = 0u; r <= rv_vector_count; ++r) {
        const bool auto_run = (r == rv_vector_count);
        const rv_vector *v = auto_run ? lco : &rv_vectors[r];
        if (v == NULL) {
            fail("no rac_lco_case1 vector for the block 5 run");
            break;
        }
        if (!auto_run && strcmp(v->name, "rac_lco_case1") == 0) {
            lco = v;
        }
        char label[64];
        label_of(label, sizeof label, auto_run, v->name);
        run(v, auto_run, false, true, v->name, &g_nom);
        out_s(label);
        out_s(": ");
        out_u(v->n);
        out_s(" samples");
        if (auto_run) {
            out_s(", block 5 picked design ");
            out_i(g_nom.selected);
            out_s(" (source ");
            out_u(g_nom.pick.source);
            out_s(", nearest case ");
            out_u(g_nom.pick.nearest_case_id);
            out_s(", runner-up case ");
            out_u(g_nom.pick.runner_up_case_id);
            out_s(")");
        }
        out_s("\n");
        if (!g_nom.ok) {
            fail("rac_init/rac_set_database rejected the vector's parameters or case");
            continue;
        }
        if (auto_run) {
            const rac_design *own = rac_design_find(v->case_name);
            if (own == NULL || g_nom.selected != (int16_t)(own - rac_design_table)) {
                fail("block 5 did not pick the vector's own case");
            }
            /* the nominal wing: its own design, by signature, nearest, within the threshold */
            if (own == NULL || g_nom.pick.source != (uint8_t)RAC_PICK_SIGNATURE ||
                g_nom.pick.nearest_case_id != own->case_id ||
                !(g_nom.pick.pick_residual >= (rac_real)0) ||
                g_nom.pick.pick_residual != g_nom.pick.select_residual) {
                fail("block 5's report does not say it picked the vector's own case by "
                     "signature");
            }
        }
#ifdef RAC_REPLAY_HOST
        if (nt < RP_RUNS_MAX) {
            trace_run(f, nt, &g_nom);
            label_of(names[nt], sizeof names[nt], false, label);
            sel[nt] = g_nom.selected;
            picks[nt] = g_nom.pick;
            ns[nt] = g_nom.n;
            hz[nt] = predictability_horizon(v, auto_run, &g_nom);
            (void)printf("  predictability horizon %u of %u samples\n", hz[nt], g_nom.n);
            nt++;
        }
#elif defined(RAC_USE_FLOAT)
        if (do_check) {
            check_snr(label, &g_nom);
        }
#else
        if (do_check) {
            check_host(label, &g_nom);
            if (!auto_run) {
                check_reference(v, &g_nom);
            }
        }
#endif
    }
#ifdef RAC_REPLAY_HOST
    (void)fputs("const rp_trace rp_host_trace[] = {\n", f);
    for (unsigned i = 0u; i < nt; ++i) {
        (void)fprintf(f, "    {\"%s\", %uu, t%u_u, t%u_id_error, t%u_mode, t%u_id_state, %d, {%uu, %uu, %uu, ",
                      names[i], ns[i], i, i, i, i, sel[i], picks[i].source,
                      picks[i].nearest_case_id, picks[i].runner_up_case_id);
        trace_real(f, picks[i].pick_residual);
        (void)fputs(", ", f);
        trace_real(f, picks[i].select_residual);
        (void)fputs(", ", f);
        trace_real(f, picks[i].runner_up_residual);
        (void)fprintf(f, "}, %uu},\n", hz[i]);
    }
    (void)fprintf(f, "};\nconst unsigned rp_host_trace_count = %uu;\n", nt);
    if (fclose(f) != 0) {
        perror(argv[1]);
        return 2;
    }
#else
    if (!do_budget) {
        out_s(g_failures == 0u ? "replay: PASS\n" : "replay: FAILED\n");
        return g_failures == 0u ? 0 : 1;
    }
    const uint32_t stack = stack_used();
    out_s("stack: used below main (rac_step, the checks, the output): ");
    out_u(stack);
    out_s(" bytes (limit ");
    out_u(RP_STEP_STACK_MAX);
    out_s(")\n");
    if (stack > RP_STEP_STACK_MAX) {
        fail("rac_step needs more stack than the flight image reserves for it");
    }
    report_insn();
#endif
    out_s(g_failures == 0u ? "replay: PASS\n" : "replay: FAILED\n");
    return g_failures == 0u ? 0 : 1;
}
