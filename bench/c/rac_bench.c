/*
 * rac_bench.c - the controller core's step time on the host, without Python (issue 20,
 * DESIGN.md section 6: median <= 10 us, p99 <= 30 us at -O2 on x86-64).
 *
 *   rac_bench [--repeats N] [--warmup N] [--only NAME]... [--dump-inputs] [--raw]
 *
 * Built by firmware_c/bench/CMakeLists.txt (target rac_bench, build/firmware_c/bench/) from
 * the same rac_core library ase_rac links, and run by bench/bench_core.py (`make bench`).
 *
 * The runs, each replayed open loop (the controller sees recorded sensor data only):
 *   vector   every shared vector tests/vectors/rac_*.json (converted to C at build time by
 *            tools/vectors_to_c.py, as the firmware lanes do), with its own design,
 *            parameters and events;
 *   auto     rac_lco_case1 with block 5 on the whole design table, started from the first
 *            p = 2 design (as `ase_rac --case auto`; firmware_c/target/replay.c's auto run);
 *   case     every design of the generated table (rac/design.py), default parameters,
 *            engaged at sample 0, driven by the sensor data of a vector of that case when
 *            there is one ("source" says which), else by a synthetic decaying sinusoid at
 *            the case's critical frequency (its block 5 signature: f Hz and the wing tips'
 *            magnitudes) with a little deterministic noise.
 * Per run: one untimed replay (warm cache: code, design table, the controller state), then
 * `repeats` timed replays, each from rac_init; every rac_step is timed on its own with
 * clock_gettime(CLOCK_MONOTONIC) (no cycle counter: portable), the timer's own cost is
 * measured and reported, not subtracted. Per run and over all runs: median, p99 (nearest
 * rank) and max in microseconds, over all steps and over the steps of each kind:
 *   switch_on    the step block 8 switched on in (report.switch_on_sample == samples);
 *   mpe_begin    the first half of an MPE update (rac_mpe_begin: the window's sums
 *                snapshotted, G + lam I factored; mpe.pending false -> true);
 *   mpe_finish   the second half (rac_mpe_finish: the solve, theta += kappa dtheta, the
 *                trust region, id_error; mpe.pending true -> false);
 *   logoff_test  a step of block 9's open-loop stability test (one squaring per step);
 *   plain        none of these (armed, logged off, faulted, or switched on between updates).
 * Output: one JSON document on stdout (format "ase-hil-rac-bench/1"; --raw adds every timed
 * step, for bench_core.py's pooled and step-by-step figures); --dump-inputs prints
 * instead every run's inputs (y, events, parameters' origin), so that bench_core.py steps the
 * Python reference on exactly the same data. Exit 0, or 2 on bad usage / a run that could not
 * start (rac_init refused). Needs POSIX clock_gettime (_POSIX_C_SOURCE, set by the build).
 */
#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "rac/rac_controller.h"
#include "rac_design_table.h"
#include "rac_vectors.h"

#define BENCH_FORMAT "ase-hil-rac-bench/1"
#ifndef RAC_BENCH_FLAGS
#define RAC_BENCH_FLAGS "?"
#endif
#ifndef RAC_BENCH_COMPILER
#define RAC_BENCH_COMPILER "?"
#endif
#ifndef RAC_BENCH_BUILD_TYPE
#define RAC_BENCH_BUILD_TYPE "?"
#endif

/* The synthetic drive: samples, start amplitude (g, above switch_on_g: switch-on at once),
   decay time constant (s: quiet below logoff_g after about 3.3 s, so block 9 runs from
   about 5.3 s), noise (uniform, +- g), the second wing tip's phase (rad; the signature
   holds magnitudes only). */
#define SYN_N 640u
#define SYN_AMP_G 3.0
#define SYN_TAU_S 0.8
#define SYN_NOISE_G 0.01
#define SYN_PHASE2 0.7853981633974483
#define TWO_PI 6.283185307179586
#define RUNS_MAX (2u * RAC_DESIGN_MAX + 8u)

enum { K_ALL, K_SWITCH_ON, K_MPE_BEGIN, K_MPE_FINISH, K_LOGOFF, K_PLAIN, K_COUNT };
static const char *const k_names[K_COUNT] = {"all",        "switch_on",   "mpe_begin",
                                             "mpe_finish", "logoff_test", "plain"};

typedef struct {
    const char *kind;                /* "vector" | "auto" | "case" */
    const char *case_name;           /* the design flown */
    const rac_design *design;        /* rac_init's design */
    const rv_vector *params_of;      /* parameters of this vector, or NULL: the defaults */
    const rv_event *events;          /* the events (engage at 0 for the case runs) */
    const rac_real (*y)[RAC_P_MAX];  /* controller input */
    uint16_t n_events;
    uint16_t n;
    bool auto_select;                /* block 5 on the design table */
    uint8_t p;                       /* sensors in y */
    char name[64];
    char source[160];                /* where y comes from */
} bench_run;

typedef struct {
    uint32_t n;
    double median_us, p99_us, max_us, mean_us;
} stats;

static rac_controller g_c;
static bench_run g_runs[RUNS_MAX];
static unsigned g_n_runs;
static rac_real g_syn[RAC_DESIGN_MAX][SYN_N][RAC_P_MAX];
static const rv_event g_engage_at_0[] = {{0u, RV_EV_ENGAGE, true}};

/* ---- time ------------------------------------------------------------------------- */

static uint64_t now_ns(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec;
}

static int cmp_u32(const void *a, const void *b)
{
    const uint32_t x = *(const uint32_t *)a;
    const uint32_t y = *(const uint32_t *)b;
    return (x > y) - (x < y);
}

/* Nearest-rank percentile q (0..1] of sorted a[0..n-1], n > 0. */
static uint32_t rank(const uint32_t *a, uint32_t n, double q)
{
    double r = ceil(q * (double)n);
    uint32_t i = (r < 1.0) ? 0u : (uint32_t)r - 1u;
    return a[i < n ? i : n - 1u];
}

/* Stats of a[0..n-1] (sorted in place), nanoseconds in, microseconds out. */
static stats stats_of(uint32_t *a, uint32_t n)
{
    stats s = {n, 0.0, 0.0, 0.0, 0.0};
    if (n == 0u) {
        return s;
    }
    qsort(a, n, sizeof a[0], cmp_u32);
    double sum = 0.0;
    for (uint32_t i = 0u; i < n; ++i) {
        sum += (double)a[i];
    }
    s.median_us = (double)rank(a, n, 0.5) * 1e-3;
    s.p99_us = (double)rank(a, n, 0.99) * 1e-3;
    s.max_us = (double)a[n - 1u] * 1e-3;
    s.mean_us = sum / (double)n * 1e-3;
    return s;
}

/* Median cost of one clock_gettime pair (what every timed step carries on top). */
static double timer_overhead_ns(void)
{
    enum { N = 20001 };
    static uint32_t d[N];
    for (unsigned i = 0u; i < (unsigned)N; ++i) {
        const uint64_t t0 = now_ns();
        const uint64_t t1 = now_ns();
        d[i] = (uint32_t)(t1 - t0);
    }
    qsort(d, N, sizeof d[0], cmp_u32);
    const uint32_t mid = d[N / 2];
    return (double)mid;
}

/* ---- the runs --------------------------------------------------------------------- */

static const rv_vector *vector_named(const char *name)
{
    for (unsigned i = 0u; i < rv_vector_count; ++i) {
        if (strcmp(rv_vectors[i].name, name) == 0) {
            return &rv_vectors[i];
        }
    }
    return NULL;
}

/* A vector of case `name` (rac_<name> first, else the first in name order), or NULL. */
static const rv_vector *vector_of_case(const char *name)
{
    char own[80];
    (void)snprintf(own, sizeof own, "rac_%s", name);
    const rv_vector *v = vector_named(own);
    for (unsigned i = 0u; v == NULL && i < rv_vector_count; ++i) {
        if (strcmp(rv_vectors[i].case_name, name) == 0) {
            v = &rv_vectors[i];
        }
    }
    return v;
}

static const rac_design *first_p2_design(void)
{
    for (unsigned i = 0u; i < rac_design_count; ++i) {
        if (rac_design_table[i].p == 2u) {
            return &rac_design_table[i];
        }
    }
    return NULL;
}

static uint32_t g_rng = 1u;
static double noise(void)
{
    g_rng ^= g_rng << 13;
    g_rng ^= g_rng >> 17;
    g_rng ^= g_rng << 5;
    return ((double)g_rng / 4294967295.0 * 2.0 - 1.0) * SYN_NOISE_G;
}

/* The synthetic drive of design d into g_syn[slot]; its description into src. */
static void synthesize(unsigned slot, const rac_design *d, char *src, size_t size)
{
    const double f = (double)d->signature[0];
    const double dt = 1.0 / 80.0;
    g_rng = 1u + slot;
    for (unsigned k = 0u; k < SYN_N; ++k) {
        const double t = (double)k * dt;
        const double env = SYN_AMP_G * exp(-t / SYN_TAU_S);
        for (unsigned j = 0u; j < RAC_P_MAX; ++j) {
            double v = 0.0;
            if (j < d->p) {
                const double mag = (j < 2u) ? (double)d->signature[1u + j] : 0.0;
                const double ph = (j == 1u) ? SYN_PHASE2 : 0.0;
                v = env * mag * sin(TWO_PI * f * t + ph) + noise();
            }
            g_syn[slot][k][j] = (rac_real)v;
        }
    }
    (void)snprintf(src, size,
                   "synthetic: decaying sinusoid at the critical frequency %.3f Hz, "
                   "%.1f g x signature magnitudes, tau %.1f s, noise +-%.2f g, %u samples",
                   f, SYN_AMP_G, SYN_TAU_S, SYN_NOISE_G, SYN_N);
}

static void build_runs(void)
{
    for (unsigned i = 0u; i < rv_vector_count && g_n_runs < RUNS_MAX; ++i) {
        const rv_vector *v = &rv_vectors[i];
        bench_run *r = &g_runs[g_n_runs++];
        (void)snprintf(r->name, sizeof r->name, "%s", v->name);
        r->kind = "vector";
        r->case_name = v->case_name;
        r->design = rac_design_find(v->case_name);
        r->params_of = v;
        r->events = v->events;
        r->n_events = v->n_events;
        r->y = v->y;
        r->n = v->n;
        r->p = v->p;
        (void)snprintf(r->source, sizeof r->source, "vector %s", v->name);
    }
    const rv_vector *lco = vector_named("rac_lco_case1");
    if (lco != NULL && g_n_runs < RUNS_MAX) {
        bench_run *r = &g_runs[g_n_runs++];
        *r = (bench_run){0};
        (void)snprintf(r->name, sizeof r->name, "auto_%s", lco->name);
        r->kind = "auto";
        r->case_name = lco->case_name;
        r->design = first_p2_design();
        r->auto_select = true;
        r->params_of = lco;
        r->events = lco->events;
        r->n_events = lco->n_events;
        r->y = lco->y;
        r->n = lco->n;
        r->p = lco->p;
        (void)snprintf(r->source, sizeof r->source,
                       "vector %s, block 5 on the design table from %s", lco->name,
                       r->design != NULL ? r->design->name : "?");
    }
    for (unsigned i = 0u; i < rac_design_count && i < RAC_DESIGN_MAX && g_n_runs < RUNS_MAX; ++i) {
        const rac_design *d = &rac_design_table[i];
        bench_run *r = &g_runs[g_n_runs++];
        *r = (bench_run){0};
        (void)snprintf(r->name, sizeof r->name, "case_%s", d->name);
        r->kind = "case";
        r->case_name = d->name;
        r->design = d;
        r->events = g_engage_at_0;
        r->n_events = 1u;
        const rv_vector *v = vector_of_case(d->name);
        if (v != NULL && v->p == d->p) {
            r->y = v->y;
            r->n = v->n;
            r->p = v->p;
            (void)snprintf(r->source, sizeof r->source,
                           "vector %s (its sensor data; default parameters, engaged at 0)",
                           v->name);
        } else {
            synthesize(i, d, r->source, sizeof r->source);
            r->y = (const rac_real(*)[RAC_P_MAX])g_syn[i];
            r->n = (uint16_t)SYN_N;
            r->p = d->p;
        }
    }
}

/* ---- one replay ------------------------------------------------------------------- */

static bool start(const bench_run *r)
{
    rac_params prm;
    if (r->params_of != NULL) {
        r->params_of->params(&prm);
    } else {
        rac_params_default(&prm);
    }
    if (r->design == NULL || rac_init(&g_c, r->design, &prm) != RAC_OK) {
        return false;
    }
    return !r->auto_select ||
           rac_set_database(&g_c, rac_design_table, (uint16_t)rac_design_count) == RAC_OK;
}

/* Replay r; with ns != NULL time every step into ns[k] and its kinds into kinds[k]
   (bit K_* set). False when the run cannot start. */
static bool replay(const bench_run *r, uint32_t *ns, uint8_t *kinds)
{
    if (!start(r)) {
        return false;
    }
    uint16_t ev = 0u;
    for (uint16_t k = 0u; k < r->n; ++k) {
        for (; ev < r->n_events && r->events[ev].k == k; ++ev) {
            if (r->events[ev].kind == RV_EV_ENGAGE) {
                rac_engage(&g_c, r->events[ev].on);
            } else {
                rac_fault(&g_c, r->events[ev].on);
            }
        }
        rac_real y[RAC_P_MAX];
        for (uint16_t i = 0u; i < RAC_P_MAX; ++i) {
            y[i] = (i < r->p) ? r->y[k][i] : (rac_real)0;
        }
        rac_real u[RAC_M];
        const bool pending0 = g_c.mpe.pending;
        const rac_mode mode0 = g_c.mode;
        const uint64_t t0 = now_ns();
        (void)rac_step(&g_c, y, u);
        const uint64_t t1 = now_ns();
        if (ns == NULL) {
            continue;
        }
        const rac_report *rep = rac_get_report(&g_c);
        const bool on = rep->switch_on_sample == rep->samples && rep->samples != 0u;
        const bool switched = on || mode0 == RAC_MODE_IDENTIFYING || mode0 == RAC_MODE_ACTIVE;
        uint8_t kk = (uint8_t)(1u << K_ALL);
        if (on) {
            kk |= (uint8_t)(1u << K_SWITCH_ON);
        }
        if (!pending0 && g_c.mpe.pending) {
            kk |= (uint8_t)(1u << K_MPE_BEGIN);
        }
        if (pending0 && !g_c.mpe.pending && !on) {
            kk |= (uint8_t)(1u << K_MPE_FINISH);
        }
        if (switched && (double)g_c.stable_samples * (double)g_c.prm.dt >=
                            (double)g_c.prm.logoff_time_s) {
            kk |= (uint8_t)(1u << K_LOGOFF);
        }
        if (kk == (uint8_t)(1u << K_ALL)) {
            kk |= (uint8_t)(1u << K_PLAIN);
        }
        ns[k] = (uint32_t)(t1 - t0 > UINT32_MAX ? UINT32_MAX : t1 - t0);
        kinds[k] = kk;
    }
    return true;
}

/* ---- output ------------------------------------------------------------------------ */

static void json_str(const char *s)
{
    (void)putchar('"');
    for (; *s != '\0'; ++s) {
        if (*s == '"' || *s == '\\') {
            (void)putchar('\\');
        }
        (void)putchar(*s);
    }
    (void)putchar('"');
}

static void json_stats(const char *key, const stats *s)
{
    (void)printf("\"%s\": {\"n\": %u, \"median_us\": %.4f, \"p99_us\": %.4f, \"max_us\": %.4f, "
                 "\"mean_us\": %.4f}",
                 key, (unsigned)s->n, s->median_us, s->p99_us, s->max_us, s->mean_us);
}

static void json_real(rac_real v)
{
    if (isfinite(v)) {
        (void)printf("%.17g", (double)v);
    } else {
        (void)fputs("null", stdout);
    }
}

/* A run's opening in both JSON documents (its inputs, its timings): the same fields. */
static void json_run_head(const bench_run *r, unsigned i)
{
    (void)fputs(i ? ",\n{" : "\n{", stdout);
    (void)fputs("\"name\": ", stdout);
    json_str(r->name);
    (void)printf(", \"kind\": \"%s\", \"case\": ", r->kind);
    json_str(r->case_name);
    (void)fputs(", \"design\": ", stdout);
    json_str(r->design != NULL ? r->design->name : "");
}

static void dump_inputs(const bench_run *const *sel, unsigned n_sel)
{
    (void)printf("{\"format\": \"%s-inputs\", \"runs\": [", BENCH_FORMAT);
    for (unsigned i = 0u; i < n_sel; ++i) {
        const bench_run *r = sel[i];
        json_run_head(r, i);
        (void)printf(", \"auto_select\": %s, \"params\": ", r->auto_select ? "true" : "false");
        json_str(r->params_of != NULL ? r->params_of->name : "default");
        (void)fputs(", \"source\": ", stdout);
        json_str(r->source);
        (void)fputs(", \"events\": [", stdout);
        for (uint16_t e = 0u; e < r->n_events; ++e) {
            (void)printf("%s{\"k\": %u, \"%s\": %s}", e ? ", " : "", (unsigned)r->events[e].k,
                         r->events[e].kind == RV_EV_ENGAGE ? "engage" : "fault",
                         r->events[e].on ? "true" : "false");
        }
        (void)fputs("], \"y\": [", stdout);
        for (uint16_t k = 0u; k < r->n; ++k) {
            (void)fputs(k ? ", [" : "[", stdout);
            for (uint16_t j = 0u; j < r->p; ++j) {
                if (j) {
                    (void)fputs(", ", stdout);
                }
                json_real(r->y[k][j]);
            }
            (void)putchar(']');
        }
        (void)fputs("]}", stdout);
    }
    (void)fputs("\n]}\n", stdout);
}

/* The raw times of one run (n steps x repeats, replay by replay) and its steps' kinds (those
   of the first replay; "kinds_stable" says whether every replay had the same). */
static void print_raw(const uint32_t *ns, const uint8_t *kinds, uint16_t n, unsigned repeats)
{
    bool stable = true;
    for (unsigned rep = 1u; rep < repeats && stable; ++rep) {
        stable = memcmp(kinds, &kinds[(size_t)rep * n], n) == 0;
    }
    (void)fputs("\"step_ns\": [", stdout);
    for (size_t i = 0u; i < (size_t)n * repeats; ++i) {
        (void)printf("%s%u", i ? "," : "", (unsigned)ns[i]);
    }
    (void)fputs("], \"step_kinds\": [", stdout);
    for (uint16_t k = 0u; k < n; ++k) {
        (void)printf("%s%u", k ? "," : "", (unsigned)kinds[k]);
    }
    (void)printf("], \"kinds_stable\": %s, ", stable ? "true" : "false");
}

static void usage(void)
{
    (void)fputs("usage: rac_bench [--repeats N] [--warmup N] [--only NAME]... [--dump-inputs]"
                " [--raw]\n"
                "  --repeats N    timed replays of every run (default 20)\n"
                "  --warmup N     untimed replays before them (default 1)\n"
                "  --only NAME    this run only (repeatable; names: --only list)\n"
                "  --dump-inputs  print every run's inputs as JSON instead of timing\n"
                "  --raw          every timed step too: per run step_ns (ns, replay by replay)\n"
                "                 and step_kinds (bits of \"kinds\", per step)\n",
                stderr);
}

static bool parse_count(const char *s, unsigned long max, unsigned *out)
{
    char *end = NULL;
    const unsigned long v = strtoul(s, &end, 10);
    if (end == s || *end != '\0' || v > max) {
        return false;
    }
    *out = (unsigned)v;
    return true;
}

int main(int argc, char **argv)
{
    unsigned repeats = 20u;
    unsigned warmup = 1u;
    bool dump = false;
    bool raw = false;
    const char *only[RUNS_MAX] = {NULL};
    unsigned n_only = 0u;
    for (int a = 1; a < argc; ++a) {
        const bool has_val = a + 1 < argc;
        if (strcmp(argv[a], "--repeats") == 0 && has_val) {
            if (!parse_count(argv[++a], 100000u, &repeats) || repeats == 0u) {
                usage();
                return 2;
            }
        } else if (strcmp(argv[a], "--warmup") == 0 && has_val) {
            if (!parse_count(argv[++a], 1000u, &warmup)) {
                usage();
                return 2;
            }
        } else if (strcmp(argv[a], "--only") == 0 && has_val && n_only < RUNS_MAX) {
            only[n_only++] = argv[++a];
        } else if (strcmp(argv[a], "--dump-inputs") == 0) {
            dump = true;
        } else if (strcmp(argv[a], "--raw") == 0) {
            raw = true;
        } else {
            usage();
            return 2;
        }
    }
    build_runs();
    const bench_run *sel[RUNS_MAX];
    unsigned n_sel = 0u;
    for (unsigned i = 0u; i < g_n_runs; ++i) {
        bool want = n_only == 0u;
        for (unsigned j = 0u; j < n_only && !want; ++j) {
            want = strcmp(only[j], g_runs[i].name) == 0;
        }
        if (want) {
            sel[n_sel++] = &g_runs[i];
        }
    }
    if (n_only > 0u && (n_sel == 0u || strcmp(only[0], "list") == 0)) {
        for (unsigned i = 0u; i < g_n_runs; ++i) {
            (void)fprintf(stderr, "%s\n", g_runs[i].name);
        }
        return (n_sel == 0u) ? 2 : 0;
    }
    if (dump) {
        dump_inputs(sel, n_sel);
        return 0;
    }

    /* every selected run's steps x repeats, pooled per run and over all runs */
    size_t total = 0u;
    for (unsigned i = 0u; i < n_sel; ++i) {
        total += (size_t)sel[i]->n * repeats;
    }
    if (total == 0u) {
        (void)fputs("rac_bench: nothing to time\n", stderr);
        return 2;
    }
    uint32_t *all_ns = malloc(total * sizeof *all_ns);
    uint8_t *all_k = malloc(total * sizeof *all_k);
    uint32_t *tmp = malloc(total * sizeof *tmp);
    if (all_ns == NULL || all_k == NULL || tmp == NULL) {
        (void)fputs("rac_bench: out of memory\n", stderr);
        free(all_ns);
        free(all_k);
        free(tmp);
        return 2;
    }
    const double overhead = timer_overhead_ns();
    const uint64_t wall0 = now_ns();
    size_t off[RUNS_MAX + 1u];
    off[0] = 0u;
    int rc = 0;
    for (unsigned i = 0u; i < n_sel; ++i) {
        const bench_run *r = sel[i];
        bool ok = true;
        for (unsigned w = 0u; w < warmup && ok; ++w) {
            ok = replay(r, NULL, NULL);
        }
        for (unsigned rep = 0u; rep < repeats && ok; ++rep) {
            const size_t at = off[i] + (size_t)rep * r->n;
            ok = replay(r, &all_ns[at], &all_k[at]);
        }
        if (!ok) {
            (void)fprintf(stderr, "rac_bench: %s: rac_init/rac_set_database refused the run\n",
                          r->name);
            rc = 2;
            memset(&all_ns[off[i]], 0, (size_t)r->n * repeats * sizeof *all_ns);
            memset(&all_k[off[i]], 0, (size_t)r->n * repeats * sizeof *all_k);
        }
        off[i + 1u] = off[i] + (size_t)r->n * repeats;
    }
    const double wall_s = (double)(now_ns() - wall0) * 1e-9;

    (void)printf("{\n\"format\": \"%s\",\n\"clock\": \"CLOCK_MONOTONIC\",\n", BENCH_FORMAT);
    (void)printf("\"timer_overhead_ns\": %.1f,\n\"repeats\": %u,\n\"warmup\": %u,\n", overhead,
                 repeats, warmup);
    (void)printf("\"wall_s\": %.3f,\n\"rac_real\": \"%s\",\n", wall_s,
                 sizeof(rac_real) == 4u ? "float" : "double");
    (void)fputs("\"compiler\": ", stdout);
    json_str(RAC_BENCH_COMPILER);
    (void)fputs(",\n\"build_type\": ", stdout);
    json_str(RAC_BENCH_BUILD_TYPE);
    (void)fputs(",\n\"flags\": ", stdout);
    json_str(RAC_BENCH_FLAGS);
    (void)fputs(",\n\"kinds\": [", stdout);
    for (unsigned k = 0u; k < K_COUNT; ++k) {
        (void)printf("%s\"%s\"", k ? ", " : "", k_names[k]);
    }
    (void)fputs("],\n\"runs\": [", stdout);
    for (unsigned i = 0u; i <= n_sel; ++i) {
        const bool summary = (i == n_sel);
        const size_t lo = summary ? 0u : off[i];
        const size_t hi = summary ? off[n_sel] : off[i + 1u];
        if (summary) {
            (void)fputs("\n],\n\"summary\": {", stdout);
        } else {
            const bench_run *r = sel[i];
            json_run_head(r, i);
            (void)fputs(", \"source\": ", stdout);
            json_str(r->source);
            (void)printf(", \"steps\": %u, ", (unsigned)r->n);
            if (raw) {
                print_raw(&all_ns[lo], &all_k[lo], r->n, repeats);
            }
        }
        for (unsigned k = 0u; k < K_COUNT; ++k) {
            uint32_t m = 0u;
            for (size_t s = lo; s < hi; ++s) {
                if (all_k[s] & (1u << k)) {
                    tmp[m++] = all_ns[s];
                }
            }
            const stats st = stats_of(tmp, m);
            if (k) {
                (void)fputs(", ", stdout);
            }
            json_stats(k_names[k], &st);
        }
        (void)fputs("}", stdout);
    }
    (void)fputs("\n}\n", stdout);
    free(all_ns);
    free(all_k);
    free(tmp);
    return rc;
}
