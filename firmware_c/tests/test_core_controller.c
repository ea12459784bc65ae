/*
 * test_core_controller.c - the controller's public API (include/rac/rac_controller.h):
 * parameter checks, init, the mode machine (blocks 8 and 9), command fade on a fault or
 * disengage, non-finite input, saturation, the divergence guard, and the do-no-harm guards
 * (the model gate refusing another wing's design, the gross guard on a wing whose surfaces
 * act the other way).
 *
 * Closed loop: the plant is the ARX model of the generated design lco_case1 itself,
 * y_{k+1} = theta0 [Y_k; u_k; W_k]. Its open loop is the LCO (an oscillation that grows
 * from a small disturbance); a gust puts it at 2 g while the controller is ARMED.
 * Log-off (block 9) needs an identified open loop that is stable, so that part runs on
 * two small synthetic designs (alpha = 0.5 I: stable; alpha = 1.6 I: unstable) fed with
 * recorded-like data (a spike, then a quiet wing).
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "rac/rac_controller.h"
#include "rac_design_table.h"
#include "test_util.h"

#define PQMAX (RAC_P_MAX * RAC_Q_MAX)
#define MWMAX (RAC_M * (RAC_Q_MAX - 1u))
#define GUST_K 40u /* sample at which the gust hits */

static rac_controller g_c;

/* Value equality of n reals (exact: "unchanged", not "close"). */
static bool same_values(const rac_real *a, const rac_real *b, unsigned n)
{
    for (unsigned i = 0; i < n; ++i) {
        if (!(a[i] == b[i])) {
            return false;
        }
    }
    return true;
}

/* ---- the lco_case1 plant ------------------------------------------------------------ */

typedef struct {
    const rac_design *d;
    unsigned p, pq, mw;
    double Y[PQMAX];
    double W[MWMAX];
} plant;

static void plant_reset(plant *pl, const rac_design *d)
{
    memset(pl, 0, sizeof *pl);
    pl->d = d;
    pl->p = d->p;
    pl->pq = (unsigned)d->p * d->q;
    pl->mw = RAC_M * (d->q - 1u);
}

static void plant_step(plant *pl, const rac_real u[RAC_M])
{
    double yn[RAC_P_MAX] = {0};
    for (unsigned r = 0; r < pl->p; ++r) {
        double s = 0.0;
        for (unsigned i = 0; i < pl->pq; ++i) {
            s += (double)pl->d->theta0[r][i] * pl->Y[i];
        }
        for (unsigned j = 0; j < RAC_M; ++j) {
            s += (double)pl->d->theta0[r][pl->pq + j] * (double)u[j];
        }
        for (unsigned i = 0; i < pl->mw; ++i) {
            s += (double)pl->d->theta0[r][pl->pq + RAC_M + i] * pl->W[i];
        }
        yn[r] = s;
    }
    for (unsigned i = pl->pq - 1u; i >= pl->p; --i) {
        pl->Y[i] = pl->Y[i - pl->p];
    }
    for (unsigned r = 0; r < pl->p; ++r) {
        pl->Y[r] = yn[r];
    }
    for (unsigned i = pl->mw - 1u; i >= RAC_M; --i) {
        pl->W[i] = pl->W[i - RAC_M];
    }
    for (unsigned j = 0; j < RAC_M; ++j) {
        pl->W[j] = (double)u[j];
    }
}

static double plant_amp(const plant *pl)
{
    double a = 0.0;
    for (unsigned r = 0; r < pl->p; ++r) {
        a = fmax(a, fabs(pl->Y[r]));
    }
    return a;
}

static void plant_y(const plant *pl, rac_real y[RAC_P_MAX])
{
    for (unsigned r = 0; r < RAC_P_MAX; ++r) {
        y[r] = (r < pl->p) ? (rac_real)pl->Y[r] : (rac_real)0;
    }
}

static const rac_design *g_lco;
static double g_gust_state[PQMAX]; /* plant output history of the LCO at 2 g */

/* Open-loop LCO growth from a small disturbance: the state when it reaches 1 g, x 2. */
static void make_gust(void)
{
    plant pl;
    plant_reset(&pl, g_lco);
    pl.Y[0] = 0.01;
    pl.Y[1] = -0.005;
    const rac_real zero[RAC_M] = {0};
    unsigned k = 0;
    const double a0 = plant_amp(&pl);
    while (plant_amp(&pl) < 1.0 && k < 20000u) {
        plant_step(&pl, zero);
        ++k;
    }
    CHECK(k < 20000u && plant_amp(&pl) > 50.0 * a0); /* the open loop is the growing LCO */
    for (unsigned i = 0; i < pl.pq; ++i) {
        g_gust_state[i] = 2.0 * pl.Y[i];
    }
}

static double max_abs(const rac_real *v, unsigned n)
{
    double a = 0.0;
    for (unsigned i = 0; i < n; ++i) {
        a = fmax(a, fabs((double)v[i]));
    }
    return a;
}

/* ---- parameters and init ------------------------------------------------------------ */

static void test_params(void)
{
    rac_params d;
    rac_params_default(&d);
    CHECK(rac_params_check(&d) == RAC_OK);
    CHECK(rac_params_check(NULL) == RAC_E_ARG);
    CHECK(d.window <= RAC_S_MAX && d.kappa > 0 && d.kappa < 1);
    CHECK_NEAR(d.dt, 1.0 / 80.0, 1e-15);

    rac_params p;
#define BAD(field, value)                                 \
    do {                                                  \
        p = d;                                            \
        p.field = (value);                                \
        CHECK(rac_params_check(&p) == RAC_E_RANGE);       \
    } while (0)
#define GOOD(field, value)                                \
    do {                                                  \
        p = d;                                            \
        p.field = (value);                                \
        CHECK(rac_params_check(&p) == RAC_OK);            \
    } while (0)
    BAD(kappa, (rac_real)0);
    BAD(kappa, (rac_real)1);
    BAD(kappa, (rac_real)-0.1);
    BAD(kappa, (rac_real)NAN);
    GOOD(kappa, (rac_real)0.999);
    BAD(window, 3u);
    BAD(window, (uint16_t)(RAC_S_MAX + 1u));
    GOOD(window, 4u);
    GOOD(window, (uint16_t)RAC_S_MAX);
    BAD(mpe_lambda, (rac_real)-1e-9);
    BAD(mpe_lambda, (rac_real)NAN);
    GOOD(mpe_lambda, (rac_real)0);
    BAD(q_weight, (rac_real)0);
    BAD(r_weight, (rac_real)0);
    BAD(r_weight, (rac_real)-1);
    BAD(switch_on_g, (rac_real)0);
    BAD(logoff_g, (rac_real)-0.01);
    GOOD(logoff_g, (rac_real)0);
    BAD(logoff_time_s, (rac_real)0);
    BAD(dt, (rac_real)0);
    BAD(dt, (rac_real)1);
    BAD(dt, (rac_real)INFINITY);
    BAD(theta_trust, (rac_real)0);
    BAD(fade_time_s, (rac_real)0);
    BAD(fade_time_s, (rac_real)NAN);
    for (unsigned i = 0; i < RAC_M; ++i) {
        BAD(u_limit_deg[i], (rac_real)0);
        BAD(u_limit_deg[i], (rac_real)30.001);
        BAD(u_limit_deg[i], (rac_real)NAN);
        BAD(u_limit_deg[i], (rac_real)-5);
        GOOD(u_limit_deg[i], (rac_real)30);
    }
#undef BAD
#undef GOOD
}

static void test_init(void)
{
    rac_params prm;
    rac_params_default(&prm);
    CHECK(rac_init(NULL, g_lco, &prm) == RAC_E_ARG);
    CHECK(rac_init(&g_c, NULL, &prm) == RAC_E_ARG);
    CHECK(rac_init(&g_c, g_lco, NULL) == RAC_E_ARG);
    static rac_design bad;
    bad = *g_lco;
    bad.p = 0u;
    CHECK(rac_init(&g_c, &bad, &prm) == RAC_E_ARG);
    bad.p = (uint8_t)(RAC_P_MAX + 1u);
    CHECK(rac_init(&g_c, &bad, &prm) == RAC_E_ARG);
    bad = *g_lco;
    bad.q = 1u;
    CHECK(rac_init(&g_c, &bad, &prm) == RAC_E_ARG);
    bad.q = (uint8_t)(RAC_Q_MAX + 1u);
    CHECK(rac_init(&g_c, &bad, &prm) == RAC_E_ARG);
    rac_params badp = prm;
    badp.kappa = (rac_real)2;
    CHECK(rac_init(&g_c, g_lco, &badp) == RAC_E_RANGE);

    CHECK(rac_init(&g_c, g_lco, &prm) == RAC_OK);
    const rac_report *r = rac_get_report(&g_c);
    CHECK(r->mode == RAC_MODE_OFF && r->id_state == RAC_ID_NONE);
    CHECK(r->case_id == g_lco->case_id && r->samples == 0u && r->switch_on_sample == 0u);
    CHECK(r->id_error == (rac_real)1);
    CHECK(g_c.mpe.nphi == (uint16_t)((g_lco->p + RAC_M) * g_lco->q));
    CHECK(same_values(&g_c.mpe.theta[0][0], &g_lco->theta0[0][0], (unsigned)(RAC_P_MAX * RAC_NPHI_MAX)));
    /* the accessors the ports read the core through */
    CHECK(rac_get_params(&g_c) == &g_c.prm && rac_get_params(&g_c)->kappa == prm.kappa);
    CHECK(rac_get_params(&g_c)->window == prm.window);
    CHECK(rac_get_p(&g_c) == g_lco->p && rac_get_q(&g_c) == g_lco->q);
    CHECK(rac_get_design(&g_c) == g_lco);
    CHECK(same_values(rac_get_theta(&g_c), &g_lco->theta0[0][0],
                      (unsigned)(RAC_P_MAX * RAC_NPHI_MAX)));

    /* rac_step refuses missing arguments and an uninitialised controller */
    rac_real y[RAC_P_MAX] = {0};
    rac_real u[RAC_M];
    CHECK(rac_step(NULL, y, u) == RAC_E_ARG);
    CHECK(rac_step(&g_c, y, NULL) == RAC_E_ARG);
    static rac_controller blank; /* zeroed: no design */
    CHECK(rac_step(&blank, y, u) == RAC_E_ARG);
    CHECK(rac_get_p(&blank) == 0u && rac_get_q(&blank) == 0u && rac_get_design(&blank) == NULL);
}

/* ---- closed loop on lco_case1 ------------------------------------------------------- */

/* Init, engage, quiet plant until GUST_K, gust, closed loop for n samples (n > GUST_K).
   Records the reported mode per sample; returns the first ACTIVE sample (or n). */
/* The default parameters without the model gate, the gross guard and the soft start: the
   tests below pin the report's blocks sample by sample (switch-on, the law's commands from
   the first step, the divergence guard after its grace); those three have their own tests
   at the end. */
static void params_blocks(rac_params *prm)
{
    rac_params_default(prm);
    prm->guard_model_gate = false;
    prm->guard_gross = false;
    prm->soft_start_n = 0u;
}

static rac_mode g_modes[1200];
static double g_amp[1200];
static double g_umax[1200];

/* The gust scenario with controller design `ctl` on the plant of design `wing`: the modes,
   amplitudes and largest commands per sample in g_modes, g_amp, g_umax; returns the first
   ACTIVE sample (n if none). */
static unsigned run_gust_on(const rac_design *ctl, const rac_design *wing,
                            const rac_params *prm, plant *pl, unsigned n)
{
    CHECK(rac_init(&g_c, ctl, prm) == RAC_OK);
    plant_reset(pl, wing);
    rac_engage(&g_c, true);
    unsigned first_active = n;
    rac_real u[RAC_M] = {0};
    for (unsigned k = 0; k < n; ++k) {
        if (k == GUST_K) {
            for (unsigned i = 0; i < pl->pq; ++i) {
                pl->Y[i] = g_gust_state[i];
            }
        }
        rac_real y[RAC_P_MAX];
        plant_y(pl, y);
        CHECK(rac_step(&g_c, y, u) == RAC_OK);
        g_modes[k] = rac_get_report(&g_c)->mode;
        g_amp[k] = plant_amp(pl);
        g_umax[k] = max_abs(u, RAC_M);
        if (g_modes[k] == RAC_MODE_ACTIVE && first_active == n) {
            first_active = k;
        }
        plant_step(pl, u);
    }
    return first_active;
}

/* The gust scenario on lco_case1's own design and wing. */
static unsigned run_gust(plant *pl, const rac_params *prm, unsigned n)
{
    return run_gust_on(g_lco, g_lco, prm, pl, n);
}

static void test_modes_closed_loop(void)
{
    rac_params prm;
    params_blocks(&prm);
    /* the identified-form plant diverges under gains designed for the full-order one (see
       below): the divergence guard would log off; test_divergence_guard_logs_off has it */
    prm.guard_divergence = false;
    plant pl;

    /* OFF: not engaged, no switch-on however large the signal, commands neutral */
    CHECK(rac_init(&g_c, g_lco, &prm) == RAC_OK);
    const rac_real big[RAC_P_MAX] = {5, -5, 0, 0};
    rac_real u[RAC_M] = {1, 1, 1, 1};
    for (unsigned k = 0; k < 10u; ++k) {
        CHECK(rac_step(&g_c, big, u) == RAC_OK);
        CHECK(g_c.rep.mode == RAC_MODE_OFF && max_abs(u, RAC_M) == 0.0);
    }
    CHECK(rac_get_report(&g_c)->samples == 10u);

    const unsigned n = 1200u;
    const unsigned first_active = run_gust(&pl, &prm, n);
    for (unsigned k = 0; k < GUST_K; ++k) {
        CHECK(g_modes[k] == RAC_MODE_ARMED && g_umax[k] == 0.0); /* armed, neutral */
    }
    /* block 8: the gust sample crosses switch_on_g: identification starts on it */
    CHECK(g_modes[GUST_K] == RAC_MODE_IDENTIFYING);
    CHECK(g_c.rep.switch_on_sample == GUST_K + 1u);
    /* MMFR acts on the database model while MPE refines it: real commands */
    CHECK(g_umax[GUST_K + 1u] > 0.1);
    /* ACTIVE once the one-step error is below 5 %: the gust sample (not explained by
       the model) has to leave the window first */
    CHECK(first_active > GUST_K + 1u && first_active < GUST_K + 2u * RAC_S_MAX);
    for (unsigned k = GUST_K; k < first_active; ++k) {
        CHECK(g_modes[k] == RAC_MODE_IDENTIFYING);
    }
    for (unsigned k = first_active; k < n; ++k) {
        CHECK(g_modes[k] == RAC_MODE_ACTIVE);
    }
    CHECK(g_c.rep.id_state == RAC_ID_CONVERGED && g_c.rep.id_error < (rac_real)0.05);
    /* No suppression is asserted here: this plant is the identified form itself, and the
       gains K1, K2 are designed for the full-order plant with its actuators
       (rac/design_lq.py), on which the I/O-history model is only a one-step predictor.
       Suppression is asserted on the rig, plant and controller process, in
       tests/test_report_cases.py. What holds here: real, bounded, finite commands. */
    double umax_all = 0.0;
    for (unsigned k = GUST_K; k < n; ++k) {
        CHECK(isfinite(g_umax[k]));
        umax_all = fmax(umax_all, g_umax[k]);
    }
    CHECK(umax_all > 0.1 && umax_all <= 25.0);
    CHECK(g_c.rep.mode == RAC_MODE_ACTIVE && g_c.rep.samples == n);

    /* without the controller the same gust keeps oscillating */
    plant open;
    plant_reset(&open, g_lco);
    for (unsigned i = 0; i < open.pq; ++i) {
        open.Y[i] = g_gust_state[i];
    }
    const rac_real zero[RAC_M] = {0};
    double open_late = 0.0;
    for (unsigned k = GUST_K; k < n; ++k) {
        plant_step(&open, zero);
        if (k >= GUST_K + 240u) {
            open_late = fmax(open_late, plant_amp(&open));
        }
    }
    CHECK(open_late > 1.0);
}

static void test_saturation(void)
{
    rac_params prm;
    params_blocks(&prm);
    for (unsigned i = 0; i < RAC_M; ++i) {
        prm.u_limit_deg[i] = (rac_real)0.05;
    }
    plant pl;
    (void)run_gust(&pl, &prm, 120u);
    double umax = 0.0;
    for (unsigned k = 0; k < 120u; ++k) {
        umax = fmax(umax, g_umax[k]);
    }
    CHECK_NEAR(umax, 0.05, 1e-15); /* the limit is reached and never exceeded */
}

/* Run the gust scenario until ACTIVE + 2 samples; u holds the last command. */
static void to_active(plant *pl, rac_real u[RAC_M])
{
    rac_params prm;
    params_blocks(&prm);
    CHECK(rac_init(&g_c, g_lco, &prm) == RAC_OK);
    plant_reset(pl, g_lco);
    rac_engage(&g_c, true);
    unsigned after = 0;
    for (unsigned k = 0; k < 400u && after < 3u; ++k) {
        if (k == GUST_K) {
            for (unsigned i = 0; i < pl->pq; ++i) {
                pl->Y[i] = g_gust_state[i];
            }
        }
        rac_real y[RAC_P_MAX];
        plant_y(pl, y);
        CHECK(rac_step(&g_c, y, u) == RAC_OK);
        if (g_c.rep.mode == RAC_MODE_ACTIVE) {
            ++after;
        }
        plant_step(pl, u);
    }
    CHECK(g_c.rep.mode == RAC_MODE_ACTIVE && max_abs(u, RAC_M) > 1e-4);
}

/* After a fault or disengage: u_k = u_last (1 - k dt / fade_time), 0 within fade_time. */
static void check_fade(plant *pl, const rac_real u_last[RAC_M], rac_mode mode)
{
    const double dt = (double)g_c.prm.dt;
    const double tf = (double)g_c.prm.fade_time_s;
    const unsigned n_fade = (unsigned)ceil(tf / dt - 1e-9); /* 20 samples at 80 Hz */
    rac_real u[RAC_M];
    double prev = max_abs(u_last, RAC_M);
    unsigned zero_at = 0;
    for (unsigned k = 1; k <= n_fade + 5u; ++k) {
        rac_real y[RAC_P_MAX];
        plant_y(pl, y);
        CHECK(rac_step(&g_c, y, u) == RAC_OK);
        CHECK(g_c.rep.mode == mode);
        const double now = max_abs(u, RAC_M);
        CHECK(now <= prev);
        if (k < n_fade) {
            for (unsigned i = 0; i < RAC_M; ++i) {
                CHECK_NEAR(u[i], (double)u_last[i] * (1.0 - (double)k * dt / tf), 1e-12);
            }
        }
        if (now == 0.0 && zero_at == 0u) {
            zero_at = k;
        }
        prev = now;
        plant_step(pl, u);
    }
    /* neutral within fade_time_s (one sample of rounding slack) and stays neutral */
    CHECK(zero_at >= n_fade && zero_at <= n_fade + 1u);
    CHECK(prev == 0.0);
}

static void test_fault_fade(void)
{
    plant pl;
    rac_real u[RAC_M];
    to_active(&pl, u);
    rac_real u_last[RAC_M];
    memcpy(u_last, u, sizeof u_last);
    rac_real theta[RAC_P_MAX][RAC_NPHI_MAX];
    memcpy(theta, g_c.mpe.theta, sizeof theta);

    rac_fault(&g_c, true);
    CHECK(g_c.mode == RAC_MODE_FAULT);
    rac_fault(&g_c, true); /* repeated: no restart of the fade */
    const uint32_t s0 = g_c.rep.samples;
    check_fade(&pl, u_last, RAC_MODE_FAULT);
    CHECK(g_c.rep.samples > s0);
    CHECK(same_values(&theta[0][0], &g_c.mpe.theta[0][0], (unsigned)(RAC_P_MAX * RAC_NPHI_MAX))); /* adaptation frozen */
    /* engage/disengage do not leave FAULT */
    rac_engage(&g_c, true);
    CHECK(g_c.mode == RAC_MODE_FAULT);

    /* fault cleared: re-armed (engaged), histories restart from the new data */
    rac_fault(&g_c, false);
    CHECK(g_c.mode == RAC_MODE_ARMED && g_c.mpe.win_count == 0u && !g_c.have_phi_prev);
    CHECK(max_abs(g_c.Y, PQMAX) == 0.0 && max_abs(g_c.W, MWMAX) == 0.0);
    rac_fault(&g_c, false); /* no-op */
    CHECK(g_c.mode == RAC_MODE_ARMED);

    /* a fault while armed and then disengaged: cleared to OFF, nothing to fade */
    rac_fault(&g_c, true);
    rac_engage(&g_c, false);
    CHECK(g_c.mode == RAC_MODE_FAULT);
    rac_fault(&g_c, false);
    CHECK(g_c.mode == RAC_MODE_OFF);
    rac_real y[RAC_P_MAX] = {0};
    CHECK(rac_step(&g_c, y, u) == RAC_OK && max_abs(u, RAC_M) == 0.0);
}

static void test_disengage_fade(void)
{
    plant pl;
    rac_real u[RAC_M];
    to_active(&pl, u);
    rac_real u_last[RAC_M];
    memcpy(u_last, u, sizeof u_last);
    rac_engage(&g_c, false);
    CHECK(g_c.mode == RAC_MODE_OFF);
    check_fade(&pl, u_last, RAC_MODE_OFF);
    rac_engage(&g_c, true);
    CHECK(g_c.mode == RAC_MODE_ARMED);
    rac_engage(&g_c, true); /* engage while armed: stays armed */
    CHECK(g_c.mode == RAC_MODE_ARMED);
    rac_engage(&g_c, false); /* disengage while armed: OFF, no fade */
    CHECK(g_c.mode == RAC_MODE_OFF && g_c.fade == (rac_real)0);
}

/* A saturation limit lowered during a fade (PARAM_SET u_limit_*_deg is in force from the
   next step, in any mode) holds at once: the faded command never exceeds it, and still
   reaches neutral within fade_time_s. Found by firmware_c/fuzz/fuzz_control_step.c: the
   fade went on from the last command, above the new limit, for up to fade_time_s. */
static void test_fade_within_lowered_limit(void)
{
    for (int disengage = 0; disengage <= 1; ++disengage) {
        plant pl;
        rac_real u[RAC_M];
        to_active(&pl, u);
        const double big = max_abs(u, RAC_M);
        CHECK(big > 1e-4);
        if (disengage) {
            rac_engage(&g_c, false);
        } else {
            rac_fault(&g_c, true);
        }
        rac_params prm = g_c.prm;
        for (unsigned i = 0; i < RAC_M; ++i) {
            prm.u_limit_deg[i] = (rac_real)(0.25 * big);
        }
        CHECK(rac_set_params(&g_c, &prm) == RAC_OK);
        const unsigned n_fade = (unsigned)ceil((double)(prm.fade_time_s / prm.dt) - 1e-9);
        double first = 0.0;
        for (unsigned k = 1; k <= n_fade + 2u; ++k) {
            rac_real y[RAC_P_MAX];
            plant_y(&pl, y);
            CHECK(rac_step(&g_c, y, u) == RAC_OK);
            for (unsigned i = 0; i < RAC_M; ++i) {
                CHECK(fabs((double)u[i]) <= (double)prm.u_limit_deg[i]);
            }
            if (k == 1u) {
                first = max_abs(u, RAC_M);
            }
            plant_step(&pl, u);
        }
        CHECK(first == (double)prm.u_limit_deg[0]); /* held at the new limit, not dropped */
        CHECK(max_abs(u, RAC_M) == 0.0);               /* and neutral after the fade */
    }
}

static void test_nonfinite_input(void)
{
    plant pl;
    rac_real u[RAC_M];
    to_active(&pl, u);
    rac_real theta[RAC_P_MAX][RAC_NPHI_MAX];
    memcpy(theta, g_c.mpe.theta, sizeof theta);
    rac_real hist[PQMAX];
    memcpy(hist, g_c.Y, sizeof hist);
    const uint32_t s0 = g_c.rep.samples;

    const rac_real bad[3][RAC_P_MAX] = {{(rac_real)NAN, 0, 0, 0},
                                        {0, (rac_real)INFINITY, 0, 0},
                                        {0, (rac_real)-INFINITY, 0, 0}};
    for (unsigned b = 0; b < 3u; ++b) {
        rac_real out[RAC_M] = {9, 9, 9, 9};
        CHECK(rac_step(&g_c, bad[b], out) == RAC_E_NONFINITE);
        CHECK(out[0] == 0 && out[1] == 0 && out[2] == 0 && out[3] == 0); /* neutral */
    }
    CHECK(g_c.rep.samples == s0 + 3u);
    CHECK(same_values(&theta[0][0], &g_c.mpe.theta[0][0], (unsigned)(RAC_P_MAX * RAC_NPHI_MAX)));   /* nothing learnt from it */
    CHECK(same_values(hist, g_c.Y, PQMAX));         /* not in the history */
    CHECK(g_c.rep.mode == RAC_MODE_ACTIVE);

    /* no sample at all (held data): neutral, not an error */
    rac_real out[RAC_M] = {9, 9, 9, 9};
    CHECK(rac_step(&g_c, NULL, out) == RAC_OK);
    CHECK(max_abs(out, RAC_M) == 0.0);

    /* a NaN in a channel the case does not use (p = 2) is ignored */
    rac_real y[RAC_P_MAX];
    plant_y(&pl, y);
    y[2] = (rac_real)NAN;
    y[3] = (rac_real)INFINITY;
    CHECK(rac_step(&g_c, y, out) == RAC_OK && g_c.rep.mode == RAC_MODE_ACTIVE);
}

static void test_divergence_guard(void)
{
    plant pl;
    rac_real u[RAC_M];
    to_active(&pl, u);
    const unsigned pq = (unsigned)g_lco->p * g_lco->q;
    g_c.mpe.theta[0][pq] = (rac_real)NAN; /* a broken model (e.g. a corrupted estimate) */
    rac_real y[RAC_P_MAX];
    plant_y(&pl, y);
    const rac_status st = rac_step(&g_c, y, u);
    CHECK(st == RAC_E_NONFINITE || st == RAC_E_SINGULAR);
    CHECK(g_c.rep.id_state == RAC_ID_DIVERGED);
    CHECK(max_abs(u, RAC_M) == 0.0);
    CHECK(same_values(&g_c.mpe.theta[0][0], &g_lco->theta0[0][0], (unsigned)(RAC_P_MAX * RAC_NPHI_MAX))); /* back to theta0 */
    /* and the controller goes on from the database model */
    plant_step(&pl, u);
    plant_y(&pl, y);
    CHECK(rac_step(&g_c, y, u) == RAC_OK);
    for (unsigned i = 0; i < RAC_M; ++i) {
        CHECK(isfinite((double)u[i]));
    }
}

/* ---- block 9 on synthetic designs --------------------------------------------------- */

static rac_design g_syn;

static void make_synthetic(double alpha)
{
    memset(&g_syn, 0, sizeof g_syn);
    g_syn.case_id = 200u;
    g_syn.name = "synthetic";
    g_syn.p = 2u;
    g_syn.q = 2u;
    /* theta row r = [alpha (pq = 4) | CB (4) | thW (4)] */
    g_syn.theta0[0][0] = (rac_real)alpha;
    g_syn.theta0[1][1] = (rac_real)alpha;
    g_syn.theta0[0][4] = (rac_real)0.5; /* AIL moves tip 1, TEF tip 2 */
    g_syn.theta0[1][5] = (rac_real)0.5;
    /* K1 = K2 = 0 (u* = 0), L0 = 0 */
}

/* ARMED, spike of 2 g at sample 5, then a quiet wing. Returns the log-off sample or n. */
static unsigned run_spike(unsigned n, unsigned *first_quiet, double trust)
{
    rac_params prm;
    params_blocks(&prm);
    prm.theta_trust = (rac_real)trust;
    CHECK(rac_init(&g_c, &g_syn, &prm) == RAC_OK);
    rac_engage(&g_c, true);
    unsigned logoff = n;
    *first_quiet = n;
    rac_real u[RAC_M];
    for (unsigned k = 0; k < n; ++k) {
        rac_real y[RAC_P_MAX] = {0};
        if (k == 5u) {
            y[0] = (rac_real)2.0;
        }
        CHECK(rac_step(&g_c, y, u) == RAC_OK);
        g_modes[k] = g_c.rep.mode;
        if (k > 5u && *first_quiet == n && g_c.env_now < prm.logoff_g) {
            *first_quiet = k;
        }
        if (g_c.rep.mode == RAC_MODE_LOGGED_OFF && logoff == n) {
            logoff = k;
        }
    }
    return logoff;
}

static void test_logoff(void)
{
    make_synthetic(0.5); /* stable identified open loop */
    unsigned quiet = 0;
    const unsigned n = 400u;
    const unsigned logoff = run_spike(n, &quiet, 0.2);
    CHECK(g_modes[4] == RAC_MODE_ARMED);
    CHECK(g_modes[5] == RAC_MODE_IDENTIFYING || g_modes[5] == RAC_MODE_ACTIVE);
    /* the envelope decays with 0.25 s: 2 g -> 0.05 g in 0.25 ln(40) s = 74 samples */
    CHECK(quiet >= 5u + 72u && quiet <= 5u + 76u);
    /* log-off after logoff_time_s = 2 s (160 samples) below logoff_g, and the 5 more steps
       block 9's stability test takes (one of its six squarings per step) */
    CHECK(logoff >= quiet + 163u && logoff <= quiet + 165u);
    for (unsigned k = 6; k < logoff; ++k) {
        CHECK(g_modes[k] == RAC_MODE_IDENTIFYING || g_modes[k] == RAC_MODE_ACTIVE);
    }
    for (unsigned k = logoff; k < n; ++k) {
        CHECK(g_modes[k] == RAC_MODE_LOGGED_OFF);
    }
    rac_real u[RAC_M];
    rac_real y[RAC_P_MAX] = {0};
    CHECK(rac_step(&g_c, y, u) == RAC_OK && max_abs(u, RAC_M) == 0.0);

    /* block 8 stays active after log-off: a new oscillation switches on again */
    const uint32_t s_before = g_c.rep.samples;
    y[1] = (rac_real)-1.8;
    CHECK(rac_step(&g_c, y, u) == RAC_OK);
    CHECK(g_c.rep.mode == RAC_MODE_IDENTIFYING || g_c.rep.mode == RAC_MODE_ACTIVE);
    CHECK(g_c.rep.switch_on_sample == s_before + 1u);

    /* engaging from LOGGED_OFF arms */
    make_synthetic(0.5);
    (void)run_spike(n, &quiet, 0.2);
    CHECK(g_c.mode == RAC_MODE_LOGGED_OFF);
    rac_engage(&g_c, true);
    CHECK(g_c.mode == RAC_MODE_ARMED);
}

static void test_no_logoff_when_unstable(void)
{
    make_synthetic(1.6); /* the identified open loop diverges (1.6^64) */
    unsigned quiet = 0;
    const unsigned n = 400u;
    const unsigned logoff = run_spike(n, &quiet, 0.01);
    CHECK(logoff == n);
    CHECK(quiet < 100u);
    CHECK(g_c.rep.mode == RAC_MODE_IDENTIFYING || g_c.rep.mode == RAC_MODE_ACTIVE);
    CHECK((double)g_c.stable_samples * (double)g_c.prm.dt > (double)g_c.prm.logoff_time_s);
}

/* The same gust with the divergence guard on (the default): the loop makes the plant worse
   than at switch-on, so the guard logs off, fades the command out, latches (no switch-on
   although the oscillation is far above switch_on_g) until the pilot engages again. */
static void test_divergence_guard_logs_off(void)
{
    rac_params prm;
    params_blocks(&prm);
    plant pl;
    const unsigned n = 600u;
    (void)run_gust(&pl, &prm, n);
    unsigned k_off = n;
    for (unsigned k = GUST_K; k < n; ++k) {
        if (g_modes[k] == RAC_MODE_LOGGED_OFF) {
            k_off = k;
            break;
        }
    }
    CHECK(k_off < n);
    CHECK((double)(k_off - GUST_K) * (double)prm.dt > (double)prm.diverge_grace_s);
    CHECK(g_c.rep.divergences == 1u && g_c.diverged && g_c.rep.id_state == RAC_ID_DIVERGED);
    for (unsigned k = k_off; k < n; ++k) {
        CHECK(g_modes[k] == RAC_MODE_LOGGED_OFF); /* latched: no switch-on */
    }
    /* commands faded to neutral within fade_time_s of the log-off */
    const unsigned fade_n = (unsigned)(prm.fade_time_s / prm.dt) + 1u;
    for (unsigned k = k_off + fade_n; k < n; ++k) {
        CHECK(g_umax[k] == 0.0);
    }
    CHECK(g_amp[n - 1u] > (double)prm.switch_on_g);
    /* the pilot engages again: the latch clears and block 8 switches on at once */
    rac_engage(&g_c, true);
    CHECK(!g_c.diverged);
    rac_real u[RAC_M];
    rac_real y[RAC_P_MAX];
    plant_y(&pl, y);
    CHECK(rac_step(&g_c, y, u) == RAC_OK);
    /* switched on (and, on this exact-model plant, identified in the same step) */
    CHECK(g_c.mode == RAC_MODE_IDENTIFYING || g_c.mode == RAC_MODE_ACTIVE);
    CHECK(g_c.rep.switch_on_sample == g_c.rep.samples);
    /* off, the report's plain behaviour: no log-off */
    prm.guard_divergence = false;
    (void)run_gust(&pl, &prm, n);
    CHECK(g_c.rep.divergences == 0u && g_c.mode != RAC_MODE_LOGGED_OFF);
    rac_params bad;
    rac_params_default(&bad);
    bad.diverge_ratio = (rac_real)1.0;
    CHECK(rac_params_check(&bad) == RAC_E_RANGE);
}

/* y = A [m_le, m_te] sin(2 pi f k dt), the critical mode of design `d` as block 5 sees it;
   k runs on across calls (g_sine_k), so the sine is continuous */
static unsigned g_sine_k;

static void feed_sine(rac_controller *c, const rac_design *d, rac_real f_hz, unsigned n)
{
    rac_real u[RAC_M];
    for (unsigned j = 0; j < n; ++j, ++g_sine_k) {
        const double s =
            sin(2.0 * 3.141592653589793 * (double)f_hz * (double)g_sine_k / 80.0 + 0.3);
        const rac_real y[RAC_P_MAX] = {(rac_real)(2.0 * (double)d->signature[1] * s),
                                       (rac_real)(2.0 * (double)d->signature[2] * s), 0, 0};
        CHECK(rac_step(c, y, u) == RAC_OK);
    }
}

static void test_block5_selection(void)
{
    rac_params prm;
    params_blocks(&prm);
    const rac_design *start = rac_design_find("lco_case1");
    const rac_design *d3 = rac_design_find("damage_case3");
    CHECK(start != NULL && d3 != NULL);
    if (start == NULL || d3 == NULL) {
        return;
    }
    CHECK(rac_init(&g_c, start, &prm) == RAC_OK);
    CHECK(rac_set_database(NULL, rac_design_table, 1u) == RAC_E_ARG);
    CHECK(rac_set_database(&g_c, NULL, 1u) == RAC_E_ARG);
    CHECK(rac_set_database(&g_c, rac_design_table, 0u) == RAC_E_ARG);
    CHECK(rac_set_database(&g_c, rac_design_table, (uint16_t)(RAC_DESIGN_MAX + 1u)) == RAC_E_ARG);
    CHECK(rac_set_database(&g_c, rac_design_table, (uint16_t)rac_design_count) == RAC_OK);
    CHECK(g_c.rep.selected == RAC_SELECT_NO_MATCH && g_c.rep.case_id == start->case_id);
    rac_engage(&g_c, true);
    g_sine_k = 0u;
    /* an impact (2 g at once): switch-on at the first sample; the pick waits for
       select_min_samples samples of the window, then flies damage_case3's design */
    feed_sine(&g_c, d3, d3->signature[0], prm.select_min_samples - 1u);
    CHECK(g_c.mode == RAC_MODE_IDENTIFYING && g_c.select_pending);
    CHECK(g_c.design == start);
    /* no pick yet: the report says none, not the design in hand */
    CHECK(g_c.rep.pick_source == RAC_PICK_NONE && g_c.rep.nearest_case_id == 0u);
    CHECK(g_c.rep.pick_residual == (rac_real)-1 && g_c.rep.runner_up_residual == (rac_real)-1);
    feed_sine(&g_c, d3, d3->signature[0], 2u);
    CHECK(!g_c.select_pending && g_c.design == d3 && g_c.rep.case_id == d3->case_id);
    CHECK(rac_get_design(&g_c) == d3);
    CHECK(g_c.rep.selected >= 0 && &rac_design_table[g_c.rep.selected] == d3);
    CHECK(g_c.rep.select_residual < prm.select_threshold);
    /* the wing is the design point: it picks itself by signature at a distance of a few
       estimation errors (the threshold is 10), the runner-up another case, farther */
    CHECK(g_c.rep.pick_source == RAC_PICK_SIGNATURE && g_c.rep.nearest_case_id == d3->case_id);
    CHECK(g_c.rep.pick_residual == g_c.rep.select_residual);
    CHECK(g_c.rep.select_residual >= (rac_real)0 && g_c.rep.select_residual < (rac_real)1);
    CHECK(g_c.rep.runner_up_case_id != 0u && g_c.rep.runner_up_case_id != d3->case_id);
    CHECK(g_c.rep.runner_up_residual > (rac_real)10 * g_c.rep.select_residual);
    CHECK(g_c.rep.runner_up_residual > prm.select_threshold);
    const rac_real own_distance = g_c.rep.select_residual;
    /* theta restarted from its theta0 (MPE has refined it by one anchored step since) */
    double dev = 0.0, norm = 0.0;
    for (unsigned r = 0; r < RAC_P_MAX; ++r) {
        for (unsigned i = 0; i < RAC_NPHI_MAX; ++i) {
            dev = fmax(dev, fabs((double)(g_c.mpe.theta[r][i] - d3->theta0[r][i])));
            norm = fmax(norm, fabs((double)d3->theta0[r][i]));
        }
    }
    CHECK(dev < 0.01 * norm);
    /* a wing off the design point (its mode 0.01 Hz higher, about 0.1 % in frequency): the
       same nearest case, picked at a distance > 0 (about 500 per Hz: 5) */
    CHECK(rac_init(&g_c, start, &prm) == RAC_OK);
    CHECK(rac_set_database(&g_c, rac_design_table, (uint16_t)rac_design_count) == RAC_OK);
    rac_engage(&g_c, true);
    g_sine_k = 0u;
    feed_sine(&g_c, d3, d3->signature[0] + (rac_real)0.01, prm.select_min_samples + 1u);
    CHECK(!g_c.select_pending && g_c.design == d3);
    CHECK(g_c.rep.pick_source == RAC_PICK_SIGNATURE && g_c.rep.nearest_case_id == d3->case_id);
    CHECK(g_c.rep.select_residual > own_distance + (rac_real)2);
    CHECK(g_c.rep.select_residual < prm.select_threshold);
    CHECK(g_c.rep.pick_residual == g_c.rep.select_residual);
    /* a 3 Hz oscillation is no case of the database: no match, the design is kept; the
       report still says which design is nearest and how far, and how far the one kept is */
    CHECK(rac_init(&g_c, start, &prm) == RAC_OK);
    CHECK(rac_set_database(&g_c, rac_design_table, (uint16_t)rac_design_count) == RAC_OK);
    rac_engage(&g_c, true);
    g_sine_k = 0u;
    feed_sine(&g_c, d3, (rac_real)3.0, 40u);
    CHECK(!g_c.select_pending && g_c.rep.selected == RAC_SELECT_NO_MATCH);
    CHECK(g_c.design == start && g_c.rep.select_residual > prm.select_threshold);
    CHECK(g_c.rep.pick_source == RAC_PICK_UNMATCHED && g_c.rep.nearest_case_id != 0u);
    CHECK(g_c.rep.runner_up_residual >= g_c.rep.select_residual);
    CHECK(g_c.rep.pick_residual >= g_c.rep.select_residual);
    CHECK(g_c.rep.nearest_case_id != start->case_id ||
          g_c.rep.pick_residual == g_c.rep.select_residual);
    /* a database without a design of this p is refused (the table's designs are all
       p = 2 now, so a p = 4 copy stands for one) */
    static rac_design p4;
    p4 = *start;
    p4.p = 4u;
    CHECK(rac_set_database(&g_c, &p4, 1u) == RAC_E_ARG);
    /* block 5's parameters are range-checked */
    rac_params bad = prm;
    bad.select_min_samples = (uint16_t)(prm.stfa_window + 1u);
    CHECK(rac_params_check(&bad) == RAC_E_RANGE);
    bad = prm;
    bad.stfa_window = (uint16_t)(RAC_STFA_N_MAX + 1u);
    CHECK(rac_params_check(&bad) == RAC_E_RANGE);
    bad = prm;
    bad.select_threshold = (rac_real)-1;
    CHECK(rac_params_check(&bad) == RAC_E_RANGE);
}

/* The MPE window takes a regressor only once Y holds q samples: phi built on the zero
 * history of a reset is no data of the plant (a wing already oscillating when the
 * controller starts would be mis-predicted by the whole zero-filled part). */
static void test_window_waits_for_history(void)
{
    rac_params prm;
    params_blocks(&prm);
    CHECK(rac_init(&g_c, g_lco, &prm) == RAC_OK);
    rac_engage(&g_c, true);
    const rac_real y[RAC_P_MAX] = {(rac_real)0.5, (rac_real)-0.25};
    rac_real u[RAC_M];
    const unsigned q = g_lco->q;
    for (unsigned k = 1u; k <= q + 2u; ++k) {
        CHECK(rac_step(&g_c, y, u) == RAC_OK);
        /* phi_{k-1} pairs with y_k: the first full phi is built at sample q and enters
         * the window with sample q + 1 */
        CHECK(g_c.hist_fill == (k < q ? k : q));
        CHECK(g_c.have_phi_prev == (k >= q));
        CHECK(g_c.mpe.win_count == (k > q ? k - q : 0u));
    }
    /* a fault's recovery restarts the count */
    rac_fault(&g_c, true);
    rac_fault(&g_c, false);
    CHECK(g_c.hist_fill == 0u && !g_c.have_phi_prev && g_c.mpe.win_count == 0u);
    CHECK(rac_step(&g_c, y, u) == RAC_OK);
    CHECK(g_c.hist_fill == 1u && !g_c.have_phi_prev && g_c.mpe.win_count == 0u);
}

/* The report follows engage and fault at once (the status frame is built from it), and a
 * window shrunk under a full ring restarts it instead of indexing outside its new size. */
static void test_report_current_and_window_resize(void)
{
    rac_params prm;
    params_blocks(&prm);
    CHECK(rac_init(&g_c, g_lco, &prm) == RAC_OK);
    rac_engage(&g_c, true);
    CHECK(g_c.rep.mode == RAC_MODE_ARMED && rac_get_report(&g_c)->mode == RAC_MODE_ARMED);
    rac_fault(&g_c, true);
    CHECK(g_c.rep.mode == RAC_MODE_FAULT);
    rac_fault(&g_c, false);
    CHECK(g_c.rep.mode == RAC_MODE_ARMED);
    rac_engage(&g_c, false);
    CHECK(g_c.rep.mode == RAC_MODE_OFF);
    rac_engage(&g_c, true);
    const rac_real y[RAC_P_MAX] = {(rac_real)0.01, (rac_real)-0.01};
    rac_real u[RAC_M];
    for (unsigned k = 0u; k < 3u * prm.window; ++k) {
        CHECK(rac_step(&g_c, y, u) == RAC_OK);
    }
    CHECK(g_c.mpe.win_count == prm.window);
    g_c.prm.window = (uint16_t)(prm.window / 2u); /* what a port's parameter change does */
    CHECK(rac_step(&g_c, y, u) == RAC_OK);
    CHECK(g_c.mpe.win_count == 1u && g_c.mpe.win_head == 1u);
    for (unsigned k = 0u; k < prm.window; ++k) {
        CHECK(rac_step(&g_c, y, u) == RAC_OK);
    }
    CHECK(g_c.mpe.win_count == g_c.prm.window && g_c.mpe.win_head < g_c.prm.window);
}

/* rac_set_params: checked as a set (nothing changed on a refusal), dt fixed, a resized
 * MPE or Fourier window restarted and nothing else, other values in force at once. */
static void test_set_params(void)
{
    rac_params prm;
    params_blocks(&prm);
    CHECK(rac_init(&g_c, g_lco, &prm) == RAC_OK);
    CHECK(rac_set_database(&g_c, rac_design_table, (uint16_t)rac_design_count) == RAC_OK);
    rac_engage(&g_c, true);
    const rac_real y[RAC_P_MAX] = {(rac_real)0.01, (rac_real)-0.01};
    rac_real u[RAC_M];
    for (unsigned k = 0u; k < 60u; ++k) {
        CHECK(rac_step(&g_c, y, u) == RAC_OK);
    }
    CHECK(g_c.mpe.win_count == prm.window && g_c.stfa.count > 0u);
    rac_params bad = prm;
    bad.kappa = (rac_real)1.5;
    CHECK(rac_set_params(&g_c, &bad) == RAC_E_RANGE && g_c.prm.kappa == prm.kappa);
    bad = prm;
    bad.dt = (rac_real)0.01;
    CHECK(rac_set_params(&g_c, &bad) == RAC_E_RANGE && g_c.prm.dt == prm.dt);
    CHECK(rac_set_params(NULL, &prm) == RAC_E_ARG && rac_set_params(&g_c, NULL) == RAC_E_ARG);
    rac_params next = prm;
    next.r_weight = (rac_real)2;
    CHECK(rac_set_params(&g_c, &next) == RAC_OK && g_c.prm.r_weight == (rac_real)2);
    CHECK(g_c.mpe.win_count == prm.window && g_c.stfa.count > 0u); /* nothing restarted */
    next.window = 20u;
    CHECK(rac_set_params(&g_c, &next) == RAC_OK);
    CHECK(g_c.mpe.win_count == 0u && g_c.stfa.count > 0u && !g_c.mpe.pending);
    next.stfa_window = 30u;
    CHECK(rac_set_params(&g_c, &next) == RAC_OK);
    CHECK(g_c.stfa.count == 0u && g_c.stfa.n_window == 30u);
    CHECK(rac_step(&g_c, y, u) == RAC_OK && g_c.mpe.win_count == 1u && g_c.stfa.count == 1u);
}

/* ---- do-no-harm guards: the model gate and the gross-divergence guard ------------------ */

/* Engaged while the LCO grows from a small disturbance, design `ctl` on lco_case1's wing:
   block 8 switches on on the growing oscillation (not an impact). Returns the commands
   sent (samples with a non-zero command) until the gate has decided, or n samples. */
static unsigned run_growing(const rac_design *ctl, const rac_params *prm, plant *pl,
                            unsigned n)
{
    CHECK(rac_init(&g_c, ctl, prm) == RAC_OK);
    plant_reset(pl, g_lco);
    pl->Y[0] = 0.01;
    pl->Y[1] = -0.005;
    rac_engage(&g_c, true);
    unsigned sent = 0;
    bool decided = false;
    for (unsigned k = 0; k < n; ++k) {
        rac_real y[RAC_P_MAX];
        rac_real u[RAC_M];
        plant_y(pl, y);
        CHECK(rac_step(&g_c, y, u) == RAC_OK);
        decided = decided || (g_c.rep.switch_on_sample > 0u && !g_c.gate_pending);
        sent += (!decided && max_abs(u, RAC_M) > 0.0);
        g_modes[k] = g_c.rep.mode;
        g_umax[k] = max_abs(u, RAC_M);
        plant_step(pl, u);
    }
    return sent;
}

/* The table on (block 5 and the gate): the growing LCO from a small start, the controller
   starting on `start`; returns the first sample (1-based) with a command, 0 if none within n,
   and (k_on, if not NULL) the switch-on sample (1-based, 0 if none). */
static unsigned run_table(const rac_design *start, const rac_params *prm, plant *pl,
                          unsigned n, unsigned *k_on)
{
    unsigned on = 0;
    CHECK(rac_init(&g_c, start, prm) == RAC_OK);
    CHECK(rac_set_database(&g_c, rac_design_table, (uint16_t)rac_design_count) == RAC_OK);
    plant_reset(pl, g_lco);
    pl->Y[0] = 0.01;
    pl->Y[1] = -0.005;
    rac_engage(&g_c, true);
    for (unsigned k = 0; k < n; ++k) {
        rac_real yy[RAC_P_MAX];
        rac_real uu[RAC_M];
        plant_y(pl, yy);
        CHECK(rac_step(&g_c, yy, uu) == RAC_OK);
        on = (on == 0u && g_c.rep.switch_on_sample > 0u) ? k + 1u : on;
        if (k_on != NULL) {
            *k_on = on;
        }
        if (max_abs(uu, RAC_M) > 0.0) {
            return k + 1u;
        }
        plant_step(pl, uu);
    }
    return 0u;
}

static void test_model_gate(void)
{
    rac_params prm;
    rac_params_default(&prm);
    CHECK(prm.guard_model_gate && prm.gate_min_samples == 16u);
    prm.guard_divergence = false; /* this exact-model plant diverges under the gains: above */
    prm.guard_gross = false;
    plant pl;
    const unsigned n = 1200u; /* g_modes' length */

    /* The design of the wing: checked on the switch-on sample (the window is full of the
       growing LCO), accepted, the loop acts from that sample. */
    CHECK(run_growing(g_lco, &prm, &pl, n) == 0u);
    const unsigned on = g_c.rep.switch_on_sample - 1u; /* its index */
    CHECK(g_c.rep.switch_cause == RAC_SWITCH_GROWING ||
          g_c.rep.switch_cause == RAC_SWITCH_SUSTAINED);
    CHECK(g_c.rep.gate_refusals == 0u && g_c.rep.gate_error < (rac_real)1e-3);
    CHECK(g_umax[on] > 0.0 && !g_c.diverged);

    /* Another wing's design on this wing: refused on the switch-on sample, nothing ever
       commanded, latched (no switch-on again however large the oscillation grows), not a
       divergence. */
    const rac_design *other = rac_design_find("damage_case1");
    CHECK(other != NULL && other->p == g_lco->p && other->q == g_lco->q);
    CHECK(run_growing(other, &prm, &pl, n) == 0u);
    const unsigned on2 = g_c.rep.switch_on_sample - 1u;
    CHECK(g_c.rep.gate_error > prm.gate_max_error);
    CHECK(g_c.rep.gate_refusals == 1u && g_c.rep.divergences == 0u && g_c.diverged);
    CHECK(g_c.rep.id_state == RAC_ID_REFUSED);
    for (unsigned k = 0; k < n; ++k) {
        CHECK(g_umax[k] == 0.0);
    }
    for (unsigned k = on2; k < n; ++k) {
        CHECK(g_modes[k] == RAC_MODE_LOGGED_OFF);
    }
    CHECK(plant_amp(&pl) > (double)prm.osc_g);
    /* the pilot engages again: the latch clears, block 8 switches on at once on the
       oscillation, and the gate refuses the design again */
    rac_engage(&g_c, true);
    CHECK(!g_c.diverged && g_c.mode == RAC_MODE_ARMED);
    rac_real u[RAC_M];
    rac_real y[RAC_P_MAX];
    plant_y(&pl, y);
    CHECK(rac_step(&g_c, y, u) == RAC_OK);
    CHECK(g_c.rep.switch_on_sample == g_c.rep.samples && g_c.rep.gate_refusals == 2u);
    CHECK(max_abs(u, RAC_M) == 0.0 && g_c.diverged);

    /* An impact is not held: the gust scenario commands from its switch-on sample. */
    (void)run_gust_on(other, g_lco, &prm, &pl, 60u);
    CHECK(g_umax[GUST_K] > 0.0 && g_c.rep.gate_refusals == 0u);

    /* With the table (block 5 on, its signature match off: no match keeps damage_case1), the
       gate goes through the table one design per step and flies the wing's own design: no
       command while it looks, then lco_case1's commands. */
    prm.select_threshold = (rac_real)0;
    prm.gate_pick_best = 0u; /* on by default (below): the re-pick and gate_need_pick alone */
    prm.gate_repick = true;
    unsigned k_on = 0;
    const unsigned k_act = run_table(other, &prm, &pl, 3000u, &k_on);
    CHECK(k_on > 0u && k_act == k_on + (unsigned)rac_design_count);
    CHECK(g_c.rep.gate_repicks == 1u && g_c.rep.gate_refusals == 0u && g_c.design == g_lco);
    CHECK(g_c.rep.case_id == g_lco->case_id && g_c.rep.gate_error < (rac_real)1e-3);
    prm.gate_repick = false;

    /* gate_need_pick (on by default): with the table and no signature match, even the wing's
       own design, in hand and predicting the window, is refused, nothing commanded; off, it
       flies. The wing-tip signature then picks (threshold open): it flies. */
    CHECK(prm.gate_need_pick);
    CHECK(run_table(g_lco, &prm, &pl, 3000u, NULL) == 0u);
    CHECK(g_c.rep.selected == RAC_SELECT_NO_MATCH && g_c.rep.gate_refusals == 1u);
    CHECK(g_c.rep.gate_error < (rac_real)1e-3 && g_c.rep.id_state == RAC_ID_REFUSED);
    /* an input fault and its recovery keep the latch, and say so (the wing flies open loop
       into sensor range: tests/test_do_no_harm.py's softer damage_case1); the pilot clears it */
    rac_fault(&g_c, true);
    CHECK(g_c.mode == RAC_MODE_FAULT);
    rac_fault(&g_c, false);
    CHECK(g_c.mode == RAC_MODE_LOGGED_OFF && g_c.rep.mode == RAC_MODE_LOGGED_OFF && g_c.diverged);
    rac_engage(&g_c, true);
    CHECK(g_c.mode == RAC_MODE_ARMED && !g_c.diverged);
    prm.gate_need_pick = false;
    CHECK(run_table(g_lco, &prm, &pl, 3000u, NULL) > 0u && g_c.rep.gate_refusals == 0u);
    prm.gate_need_pick = true;
    prm.select_threshold = (rac_real)1e30;
    CHECK(run_table(g_lco, &prm, &pl, 3000u, NULL) > 0u && g_c.rep.gate_refusals == 0u);
    CHECK(g_c.rep.selected >= 0 && g_c.rep.case_id == g_c.design->case_id);
    prm.select_threshold = (rac_real)10;

    /* gate_pick_best 1 (issue 19): block 5 matches nothing (threshold 0) and the design in
       hand is another wing's: the gate looks through the table, one design per step, and
       flies the best predictor of the window, the wing's own design (this plant is its
       model: error 0; the refusals by gate_pick_error and gate_pick_margin are
       tests/test_rac_binding.py's, on a vector's wing). */
    prm.select_threshold = (rac_real)0;
    prm.gate_pick_best = 1u;
    prm.gate_pick_margin = (rac_real)0;
    prm.gate_pick_error = (rac_real)0;
    k_on = 0;
    CHECK(run_table(other, &prm, &pl, 3000u, &k_on) == k_on + (unsigned)rac_design_count);
    CHECK(k_on > 0u && g_c.design == g_lco && g_c.rep.gate_repicks == 1u);
    CHECK(g_c.rep.gate_refusals == 0u && g_c.rep.case_id == g_lco->case_id);
    CHECK(g_c.rep.selected >= 0 && &rac_design_table[g_c.rep.selected] == g_lco);
    /* picked by prediction, at the flown design's own signature distance */
    CHECK(g_c.rep.pick_source == RAC_PICK_PREDICTION);
    CHECK(g_c.rep.pick_residual >= g_c.rep.select_residual && g_c.rep.nearest_case_id != 0u);
    CHECK(g_c.rep.nearest_case_id != g_lco->case_id ||
          g_c.rep.pick_residual == g_c.rep.select_residual);
    CHECK(g_c.rep.gate_error < (rac_real)1e-3 && g_c.gate_second_error > g_c.rep.gate_error);
    prm.gate_pick_margin = (rac_real)1; /* the best is never worse than the runner-up */
    CHECK(run_table(other, &prm, &pl, 3000u, NULL) == k_on + (unsigned)rac_design_count);
    CHECK(g_c.design == g_lco);
    prm.gate_pick_margin = (rac_real)0;
    /* the wing's own design in hand: with gate_pick_best 1 the gate still looks (no match),
       and keeps it (no re-pick); block 5 picking (threshold open), 1 does not look and 2
       does */
    CHECK(run_table(g_lco, &prm, &pl, 3000u, NULL) == k_on + (unsigned)rac_design_count);
    CHECK(g_c.design == g_lco && g_c.rep.gate_repicks == 0u && g_c.rep.gate_refusals == 0u);
    prm.select_threshold = (rac_real)1e30;
    CHECK(run_table(g_lco, &prm, &pl, 3000u, NULL) == k_on);
    prm.gate_pick_best = 2u;
    CHECK(run_table(g_lco, &prm, &pl, 3000u, NULL) == k_on + (unsigned)rac_design_count);
    CHECK(g_c.design == g_lco && g_c.rep.gate_refusals == 0u);
    prm.gate_pick_best = 0u;
    prm.select_threshold = (rac_real)10;

    /* Off: the report's plain behaviour, no check. */
    prm.guard_model_gate = false;
    (void)run_growing(other, &prm, &pl, n);
    CHECK(g_c.rep.gate_refusals == 0u && g_c.rep.switch_on_sample > 0u);
    CHECK(g_umax[g_c.rep.switch_on_sample - 1u] > 0.0);

    rac_params bad;
    rac_params_default(&bad);
    bad.gate_max_error = (rac_real)0;
    CHECK(rac_params_check(&bad) == RAC_E_RANGE);
    rac_params_default(&bad);
    CHECK(bad.gate_pick_best == 1u && bad.gate_pick_margin == (rac_real)0.3 &&
          bad.gate_pick_error == (rac_real)0.05);
    bad.gate_pick_best = 3u;
    CHECK(rac_params_check(&bad) == RAC_E_RANGE);
    rac_params_default(&bad);
    bad.gate_pick_margin = (rac_real)1.5;
    CHECK(rac_params_check(&bad) == RAC_E_RANGE);
    rac_params_default(&bad);
    bad.gate_pick_error = (rac_real)-0.1;
    CHECK(rac_params_check(&bad) == RAC_E_RANGE);
    rac_params_default(&bad);
    bad.gate_min_samples = 3u;
    CHECK(rac_params_check(&bad) == RAC_E_RANGE);
}

/* The soft start: the first command after a switch-on is exactly soft_start_from times the
   law's (the same state, the same sample), and the scale is 1 from the soft_start_n-th. */
static void test_soft_start(void)
{
    rac_params prm;
    params_blocks(&prm);
    plant pl;
    (void)run_gust_on(g_lco, g_lco, &prm, &pl, GUST_K + 1u);
    const double plain = g_umax[GUST_K];
    rac_params_default(&prm);
    prm.guard_gross = false;
    CHECK(prm.soft_start_n == 4u && prm.soft_start_from == (rac_real)0.5);
    (void)run_gust_on(g_lco, g_lco, &prm, &pl, GUST_K + 8u);
    CHECK(plain > 0.1 && g_umax[GUST_K] == 0.5 * plain);
    CHECK(g_c.act_n == prm.soft_start_n);
    rac_params bad;
    rac_params_default(&bad);
    bad.soft_start_from = (rac_real)1.5;
    CHECK(rac_params_check(&bad) == RAC_E_RANGE);
    rac_params_default(&bad);
    bad.soft_start_n = 81u;
    CHECK(rac_params_check(&bad) == RAC_E_RANGE);
}

static rac_design g_flip;

/* A wing whose surfaces act the other way (every input column of theta0 negated): its open
   loop is lco_case1's, so the model gate passes, and lco_case1's law then drives it up. */
static unsigned logoffs(unsigned n)
{
    unsigned count = 0;
    for (unsigned k = 1; k < n; ++k) {
        count += (g_modes[k] == RAC_MODE_LOGGED_OFF && g_modes[k - 1u] != RAC_MODE_LOGGED_OFF);
    }
    return count;
}

static void test_gross_guard(void)
{
    g_flip = *g_lco;
    const unsigned pq = (unsigned)g_lco->p * g_lco->q;
    const unsigned nphi = (unsigned)(g_lco->p + RAC_M) * g_lco->q;
    for (unsigned r = 0; r < g_lco->p; ++r) {
        for (unsigned i = pq; i < nphi; ++i) {
            g_flip.theta0[r][i] = -g_lco->theta0[r][i];
        }
    }
    rac_params prm;
    rac_params_default(&prm);
    plant pl;
    const unsigned n = 400u;
    (void)run_gust_on(g_lco, &g_flip, &prm, &pl, n);
    CHECK(g_c.rep.gate_refusals == 0u && g_c.rep.gate_error < (rac_real)1e-3);
    /* one log-off, by the gross guard, latched to the end: no cycling */
    CHECK(g_c.rep.gross_trips == 1u && g_c.rep.divergences == 1u && logoffs(n) == 1u);
    CHECK(g_c.rep.id_state == RAC_ID_DIVERGED && g_c.diverged);
    unsigned k_off = 0;
    double amp_on = 0.0;
    double peak_on = 0.0;
    for (unsigned k = GUST_K; k < n; ++k) {
        if (g_modes[k] == RAC_MODE_LOGGED_OFF) {
            k_off = k;
            break;
        }
        amp_on = (g_umax[k] > 0.0 && amp_on == 0.0) ? g_amp[k] : amp_on;
        peak_on = fmax(peak_on, g_amp[k]);
    }
    CHECK(k_off > GUST_K);
    /* inside diverge_grace_s of the switch-on: the divergence guard could not have fired */
    CHECK((double)(k_off - GUST_K) * (double)prm.dt <= (double)prm.diverge_grace_s);
    CHECK(amp_on > 0.0 && peak_on > (double)prm.gross_ratio * 0.5 * amp_on);
    for (unsigned k = k_off; k < n; ++k) {
        CHECK(g_modes[k] == RAC_MODE_LOGGED_OFF);
    }
    const unsigned fade_n = (unsigned)(prm.fade_time_s / prm.dt) + 1u;
    for (unsigned k = k_off + fade_n; k < n; ++k) {
        CHECK(g_umax[k] == 0.0);
    }
    for (unsigned k = k_off + 1u; k < k_off + fade_n; ++k) {
        CHECK(g_umax[k] <= g_umax[k - 1u]); /* faded, not cut */
    }
    /* Without it the divergence guard ends the same run later, from a larger envelope. */
    double peak_gross = 0.0;
    for (unsigned k = 0; k < k_off; ++k) {
        peak_gross = fmax(peak_gross, g_amp[k]);
    }
    prm.guard_gross = false;
    (void)run_gust_on(g_lco, &g_flip, &prm, &pl, n);
    double peak_plain = 0.0;
    unsigned k_plain = n;
    for (unsigned k = 0; k < n && k_plain == n; ++k) {
        peak_plain = fmax(peak_plain, g_amp[k]);
        k_plain = (g_modes[k] == RAC_MODE_LOGGED_OFF) ? k : n;
    }
    CHECK(k_plain > k_off && peak_plain > peak_gross && g_c.rep.gross_trips == 0u);
    rac_params bad;
    rac_params_default(&bad);
    bad.gross_ratio = (rac_real)1.0;
    CHECK(rac_params_check(&bad) == RAC_E_RANGE);
}

int main(void)
{
    g_lco = rac_design_find("lco_case1");
    CHECK(g_lco != NULL);
    CHECK(rac_design_find("no_such_case") == NULL);
    if (g_lco == NULL) {
        return test_report("test_core_controller");
    }
    make_gust();
    test_params();
    test_init();
    test_modes_closed_loop();
    test_saturation();
    test_fault_fade();
    test_disengage_fade();
    test_fade_within_lowered_limit();
    test_nonfinite_input();
    test_divergence_guard();
    test_logoff();
    test_no_logoff_when_unstable();
    test_block5_selection();
    test_divergence_guard_logs_off();
    test_window_waits_for_history();
    test_report_current_and_window_resize();
    test_set_params();
    test_model_gate();
    test_soft_start();
    test_gross_guard();
    return test_report("test_core_controller");
}
