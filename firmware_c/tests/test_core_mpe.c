/*
 * test_core_mpe.c - block 6, modal parameter estimation (src/core/rac_mpe.h), on
 * synthetic data from a known ARX model in the controller's regressor layout
 * phi_k = [Y_k; u_k; W_k]:
 *   - plain form (eq 2.33/2.34): theta approaches the true theta by exactly (1 - kappa)
 *     per update on noise-free data, and the one-step error goes to ~0;
 *   - regularised guard: theta converges to the fixed point of the regularised normal
 *     equations, between theta0 and the truth; an under-determined window (s < nphi) is
 *     singular in the plain form and solvable with the guard;
 *   - bounded adaptation: theta stays on the trust sphere around theta0;
 *   - the window ring buffer keeps the last s samples; rac_mpe_error's definition;
 *   - the block's own state (rac_mpe_state, no controller): init, pending, cancel, restart.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "rac/rac_controller.h"
#include "rac_mpe.h"
#include "test_util.h"

#define P 2u
#define Q 3u
#define PQ (P * Q)
#define MW (RAC_M * (Q - 1u))
#define NPHI (PQ + RAC_M + MW) /* (p + m) q = 18 */
#define NSAMP 64u

static uint32_t g_seed = 2024u;
static double urand(void)
{
    g_seed = g_seed * 1664525u + 1013904223u;
    return (double)(g_seed >> 8) / (double)(1u << 24) * 2.0 - 1.0;
}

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

static rac_design g_design;
/* Block 6 on its own: its state, the parameters and the design it is given (no controller). */
static rac_mpe_state g_m;
static rac_params g_prm;
static rac_real g_theta_true[RAC_P_MAX][RAC_NPHI_MAX];
static rac_real g_phi[NSAMP][RAC_NPHI_MAX]; /* phi_k */
static rac_real g_y[NSAMP][RAC_P_MAX];      /* y_{k+1} = theta_true phi_k */

/* A stable ARX model: y_{k+1} = A0 y_k + A1 y_{k-1} + A2 y_{k-2} + B0 u_k + B1 u_{k-1} + B2 u_{k-2}. */
static void make_true_model(void)
{
    memset(g_theta_true, 0, sizeof g_theta_true);
    const double a[Q][P][P] = {{{0.5, 0.1}, {-0.1, 0.4}},
                               {{-0.2, 0.0}, {0.05, -0.1}},
                               {{0.05, 0.02}, {0.0, 0.03}}};
    for (unsigned r = 0; r < P; ++r) {
        for (unsigned lag = 0; lag < Q; ++lag) {
            for (unsigned ch = 0; ch < P; ++ch) {
                g_theta_true[r][lag * P + ch] = (rac_real)a[lag][r][ch];
            }
        }
        for (unsigned j = 0; j < RAC_M; ++j) {
            g_theta_true[r][PQ + j] = (rac_real)(0.5 * urand());        /* CB */
        }
        for (unsigned j = 0; j < MW; ++j) {
            g_theta_true[r][PQ + RAC_M + j] = (rac_real)(0.2 * urand()); /* -alpha P */
        }
    }
}

/* Simulate the model with white-noise inputs; record (phi_k, y_{k+1}). */
static void simulate(void)
{
    rac_real yh[Q][P] = {{0}};         /* y_k, y_{k-1}, ... */
    rac_real uh[Q][RAC_M] = {{0}};     /* u_k, u_{k-1}, ... */
    for (unsigned k = 0; k < NSAMP; ++k) {
        for (unsigned lag = Q - 1u; lag > 0u; --lag) {
            memcpy(uh[lag], uh[lag - 1u], sizeof uh[0]);
        }
        for (unsigned j = 0; j < RAC_M; ++j) {
            uh[0][j] = (rac_real)urand();
        }
        memset(g_phi[k], 0, sizeof g_phi[k]);
        for (unsigned lag = 0; lag < Q; ++lag) {
            for (unsigned ch = 0; ch < P; ++ch) {
                g_phi[k][lag * P + ch] = yh[lag][ch];
            }
        }
        for (unsigned j = 0; j < RAC_M; ++j) {
            g_phi[k][PQ + j] = uh[0][j];
        }
        for (unsigned lag = 1; lag < Q; ++lag) {
            for (unsigned j = 0; j < RAC_M; ++j) {
                g_phi[k][PQ + RAC_M + (lag - 1u) * RAC_M + j] = uh[lag][j];
            }
        }
        for (unsigned r = 0; r < P; ++r) {
            double s = 0.0;
            for (unsigned i = 0; i < NPHI; ++i) {
                s += (double)g_theta_true[r][i] * (double)g_phi[k][i];
            }
            g_y[k][r] = (rac_real)s;
        }
        for (unsigned lag = Q - 1u; lag > 0u; --lag) {
            memcpy(yh[lag], yh[lag - 1u], sizeof yh[0]);
        }
        memcpy(yh[0], g_y[k], sizeof yh[0]);
    }
}

/* Design whose theta0 is the truth plus a perturbation of relative size rel. */
static void make_design(double rel)
{
    memset(&g_design, 0, sizeof g_design);
    g_design.case_id = 99u;
    g_design.name = "mpe_synthetic";
    g_design.p = (uint8_t)P;
    g_design.q = (uint8_t)Q;
    for (unsigned r = 0; r < P; ++r) {
        for (unsigned i = 0; i < NPHI; ++i) {
            g_design.theta0[r][i] = g_theta_true[r][i] + (rac_real)(rel * urand());
        }
    }
}

static void init(uint16_t window, bool regularise, bool bound, double trust)
{
    rac_params prm;
    rac_params_default(&prm);
    prm.window = window;
    prm.kappa = (rac_real)0.3;
    prm.guard_regularise = regularise;
    prm.guard_bound_adaptation = bound;
    prm.theta_trust = (rac_real)trust;
    CHECK(rac_params_check(&prm) == RAC_OK);
    g_prm = prm;
    rac_mpe_init(&g_m, &g_design);
    CHECK(g_m.nphi == NPHI && g_m.p == P && !g_m.pending && g_m.win_count == 0u);
    CHECK(g_m.id_error == (rac_real)1);
    CHECK(same_values(&g_m.theta[0][0], &g_design.theta0[0][0],
                      (unsigned)(RAC_P_MAX * RAC_NPHI_MAX)));
}

static void fill_window(unsigned first, unsigned count)
{
    for (unsigned k = first; k < first + count; ++k) {
        rac_mpe_push(&g_m, &g_prm, g_phi[k], g_y[k]);
    }
}

static double dist(rac_real a[RAC_P_MAX][RAC_NPHI_MAX], rac_real b[RAC_P_MAX][RAC_NPHI_MAX])
{
    double s = 0.0;
    for (unsigned r = 0; r < P; ++r) {
        for (unsigned i = 0; i < NPHI; ++i) {
            const double d = (double)a[r][i] - (double)b[r][i];
            s += d * d;
        }
    }
    return sqrt(s);
}

static void test_plain_converges_geometrically(void)
{
    make_design(0.05);
    init(32u, false, false, 0.2);
    fill_window(0u, 32u);
    CHECK(g_m.win_count == 32u);
    const double e_start = dist(g_m.theta, g_theta_true);
    double e_prev = e_start;
    CHECK(e_start > 0.05);
    const double id0 = (double)rac_mpe_error(&g_m, &g_prm);
    CHECK(id0 > 1e-3);
    double id_prev = id0;
    for (unsigned it = 0; it < 40u; ++it) {
        CHECK(rac_mpe_update(&g_m, &g_prm, &g_design) == RAC_OK);
        const double e = dist(g_m.theta, g_theta_true);
        if (e_prev > 1e-9) {
            CHECK_NEAR(e / e_prev, 0.7, 1e-4); /* theta += kappa (theta_true - theta) */
        }
        /* the reported error comes from the window's running sums (a difference of sums:
           in double its floor is sqrt(1e-16 sum|y|^2 / sum|y|^2) ~ 1e-8); the direct pass
           rac_mpe_error is the definition */
        const double direct = (double)rac_mpe_error(&g_m, &g_prm);
        CHECK_NEAR(g_m.id_error, direct, 1e-7);
        CHECK(direct <= id_prev * (1.0 + 1e-9));
        id_prev = direct;
        e_prev = e;
    }
    CHECK(e_prev < 1e-6 * e_start); /* 0.7^40 = 6.4e-7 */
    CHECK(rac_mpe_error(&g_m, &g_prm) < 1e-6);
    CHECK(g_m.id_error < 1e-6);
    CHECK(g_m.id_error < (rac_real)0.05); /* the controller's ACTIVE threshold */
}

static void test_regularised_fixed_point(void)
{
    make_design(0.05);
    init(32u, true, false, 0.2);
    fill_window(10u, 32u);
    const double e0 = dist(g_design.theta0, g_theta_true);
    for (unsigned it = 0; it < 200u; ++it) {
        CHECK(rac_mpe_update(&g_m, &g_prm, &g_design) == RAC_OK);
    }
    const double e = dist(g_m.theta, g_theta_true);
    CHECK(e < e0);          /* closer to the truth than the database model ... */
    CHECK(e > 1e-6 * e0);   /* ... but held back by the regularisation */

    /* fixed point: (theta_true - theta) G = lam (theta - theta0), G = Phi Phi^T */
    static double g[NPHI][NPHI];
    double tr = 0.0;
    for (unsigned i = 0; i < NPHI; ++i) {
        for (unsigned j = 0; j < NPHI; ++j) {
            double s = 0.0;
            for (unsigned k = 10u; k < 42u; ++k) {
                s += (double)g_phi[k][i] * (double)g_phi[k][j];
            }
            g[i][j] = s;
        }
        tr += g[i][i];
    }
    const double lam = (double)g_prm.mpe_lambda * (tr / (double)NPHI + 1e-12);
    double worst = 0.0;
    for (unsigned r = 0; r < P; ++r) {
        for (unsigned j = 0; j < NPHI; ++j) {
            double s = 0.0;
            for (unsigned i = 0; i < NPHI; ++i) {
                s += ((double)g_theta_true[r][i] - (double)g_m.theta[r][i]) * g[i][j];
            }
            s -= lam * ((double)g_m.theta[r][j] - (double)g_design.theta0[r][j]);
            worst = fmax(worst, fabs(s));
        }
    }
    CHECK(worst < 1e-9 * lam);
}

static void test_underdetermined_window(void)
{
    /* s = 8 < nphi = 18: Phi Phi^T has rank 8 */
    make_design(0.05);
    init(8u, false, false, 0.2);
    fill_window(0u, 8u);
    rac_real before[RAC_P_MAX][RAC_NPHI_MAX];
    memcpy(before, g_m.theta, sizeof before);
    const rac_real id_before = g_m.id_error;
    CHECK(rac_mpe_update(&g_m, &g_prm, &g_design) == RAC_E_SINGULAR);
    CHECK(same_values(&before[0][0], &g_m.theta[0][0], (unsigned)(RAC_P_MAX * RAC_NPHI_MAX))); /* theta unchanged */
    CHECK(g_m.id_error == id_before);

    g_prm.guard_regularise = true;
    const double err_before = (double)rac_mpe_error(&g_m, &g_prm);
    CHECK(rac_mpe_update(&g_m, &g_prm, &g_design) == RAC_OK);
    CHECK((double)g_m.id_error < err_before); /* fits the window better */
}

static void test_bounded_adaptation(void)
{
    make_design(0.3); /* the truth lies far outside a 5 % trust region */
    init(32u, false, true, 0.05);
    fill_window(0u, 32u);
    double ref = 0.0;
    for (unsigned r = 0; r < P; ++r) {
        for (unsigned i = 0; i < NPHI; ++i) {
            ref += (double)g_design.theta0[r][i] * (double)g_design.theta0[r][i];
        }
    }
    const double rad = 0.05 * sqrt(ref);
    for (unsigned it = 0; it < 20u; ++it) {
        CHECK(rac_mpe_update(&g_m, &g_prm, &g_design) == RAC_OK);
        CHECK(dist(g_m.theta, g_design.theta0) <= rad * (1.0 + 1e-12));
    }
    CHECK_NEAR(dist(g_m.theta, g_design.theta0), rad, 1e-9 * rad); /* on the sphere */
    CHECK(dist(g_m.theta, g_theta_true) < dist(g_design.theta0, g_theta_true));

    /* inside the trust region the bound does not act: same step as the plain form */
    make_design(0.001);
    init(32u, false, true, 0.5);
    fill_window(0u, 32u);
    const double e0 = dist(g_m.theta, g_theta_true);
    CHECK(rac_mpe_update(&g_m, &g_prm, &g_design) == RAC_OK);
    CHECK_NEAR(dist(g_m.theta, g_theta_true) / e0, 0.7, 1e-4);
}

static void test_window_ring(void)
{
    make_design(0.05);
    init(8u, false, false, 0.2);
    CHECK(rac_mpe_error(&g_m, &g_prm) == 0); /* empty window: no error */
    /* 12 samples that do not fit the model, then 8 that do */
    static rac_real junk[RAC_P_MAX] = {5, -5, 0, 0};
    for (unsigned k = 0; k < 12u; ++k) {
        rac_mpe_push(&g_m, &g_prm, g_phi[k], junk);
    }
    CHECK(g_m.win_count == 8u);
    fill_window(20u, 8u);
    CHECK(g_m.win_count == 8u && g_m.win_head == (uint16_t)(20u % 8u));
    memcpy(g_m.theta, g_theta_true, sizeof g_m.theta);
    CHECK(rac_mpe_error(&g_m, &g_prm) < 1e-12); /* only the last s samples count */
    /* theta = 0 predicts 0: the relative error is exactly 1 */
    memset(g_m.theta, 0, sizeof g_m.theta);
    CHECK_NEAR(rac_mpe_error(&g_m, &g_prm), 1.0, 1e-15);
    /* one junk sample back in the window is seen */
    memcpy(g_m.theta, g_theta_true, sizeof g_m.theta);
    rac_mpe_push(&g_m, &g_prm, g_phi[0], junk);
    CHECK(rac_mpe_error(&g_m, &g_prm) > 0.1);
}

/* prm.mpe_qr: the same update by Givens QR on the window, plain and regularised, to
 * rounding; the under-determined plain window is singular for QR too. */
static void test_qr_solve_is_the_same_update(void)
{
    for (int regularise = 0; regularise <= 1; ++regularise) {
        make_design(0.05);
        init(32u, regularise != 0, false, 0.2);
        g_prm.mpe_lambda = (rac_real)1; /* a regularisation that lets theta move */
        fill_window(5u, 32u);
        static rac_mpe_state chol;
        chol = g_m;
        const rac_params prm_chol = g_prm;
        g_prm.mpe_qr = true;
        for (unsigned it = 0; it < 5u; ++it) {
            CHECK(rac_mpe_update(&chol, &prm_chol, &g_design) == RAC_OK);
            CHECK(rac_mpe_update(&g_m, &g_prm, &g_design) == RAC_OK);
        }
        const double scale = dist(chol.theta, g_design.theta0);
        CHECK(scale > 1e-3);                                  /* theta did move */
        CHECK(dist(g_m.theta, chol.theta) < 1e-9 * scale);    /* to the same place */
        CHECK_NEAR(g_m.id_error, chol.id_error, 1e-12);
    }
    make_design(0.05);
    init(8u, false, false, 0.2);
    g_prm.mpe_qr = true;
    fill_window(0u, 8u);
    CHECK(rac_mpe_update(&g_m, &g_prm, &g_design) == RAC_E_SINGULAR);
    /* a non-finite regressor in the window is reported, theta kept */
    init(32u, true, false, 0.2);
    g_prm.mpe_qr = true;
    fill_window(0u, 32u);
    g_m.win_phi[3][2] = (rac_real)NAN;
    rac_real before[RAC_P_MAX][RAC_NPHI_MAX];
    memcpy(before, g_m.theta, sizeof before);
    CHECK(rac_mpe_update(&g_m, &g_prm, &g_design) == RAC_E_NONFINITE);
    CHECK(same_values(&before[0][0], &g_m.theta[0][0], (unsigned)(RAC_P_MAX * RAC_NPHI_MAX)));
}

/* The running sums rac_mpe_push keeps equal the window's own sums: after every push, and
 * after a transient 1e4 times larger has left the window (the accumulator's refresh bounds
 * the sliding sums' rounding to one window). */
static void test_running_sums(void)
{
    make_design(0.05);
    init(16u, true, false, 0.2);
    double worst = 0.0;
    for (unsigned k = 0; k < NSAMP; ++k) {
        rac_real phi[NPHI];
        rac_real y[P];
        const double scale = (k >= 8u && k < 12u) ? 1e4 : 1.0; /* a transient */
        for (unsigned i = 0; i < NPHI; ++i) {
            phi[i] = (rac_real)(scale * (double)g_phi[k][i]);
        }
        for (unsigned r = 0; r < P; ++r) {
            y[r] = (rac_real)(scale * (double)g_y[k][r]);
        }
        rac_mpe_push(&g_m, &g_prm, phi, y);
        if (k < 40u) {
            continue; /* the transient left the window at k = 27; refreshed by k = 32 */
        }
        double yy = 0.0;
        for (unsigned j = 0; j < g_m.win_count; ++j) {
            for (unsigned r = 0; r < P; ++r) {
                yy += (double)g_m.win_y[j][r] * (double)g_m.win_y[j][r];
            }
        }
        worst = fmax(worst, fabs((double)g_m.yy - yy) / yy);
        for (unsigned i = 0; i < NPHI; ++i) {
            for (unsigned jj = 0; jj <= i; ++jj) {
                double gs = 0.0;
                for (unsigned j = 0; j < g_m.win_count; ++j) {
                    gs += (double)g_m.win_phi[j][i] * (double)g_m.win_phi[j][jj];
                }
                const double got = (double)g_m.g[i * (i + 1u) / 2u + jj];
                worst = fmax(worst, fabs(got - gs) / (fabs(gs) + 1e-3));
            }
            for (unsigned r = 0; r < P; ++r) {
                double sy = 0.0;
                for (unsigned j = 0; j < g_m.win_count; ++j) {
                    sy += (double)g_m.win_phi[j][i] * (double)g_m.win_y[j][r];
                }
                worst = fmax(worst, fabs((double)g_m.sy[i][r] - sy) / (fabs(sy) + 1e-3));
            }
        }
    }
    CHECK(worst < 1e-12); /* without the refresh: the transient's 1e8 x eps would stay */
}

/* The block's own bookkeeping: pending from a successful rac_mpe_begin to rac_mpe_finish,
 * dropped by rac_mpe_cancel, rac_mpe_set_theta and rac_mpe_reset; a failed begin leaves
 * nothing pending; rac_mpe_set_theta puts theta0 back and keeps the window. */
static void test_pending_and_restart(void)
{
    make_design(0.05);
    init(32u, true, false, 0.2);
    fill_window(0u, 32u);
    CHECK(rac_mpe_begin(&g_m, &g_prm, &g_design) == RAC_OK && g_m.pending);
    CHECK(g_m.id_error == (rac_real)1); /* begin does not touch theta or the error */
    CHECK(rac_mpe_finish(&g_m, &g_prm, &g_design) == RAC_OK && !g_m.pending);
    CHECK(g_m.id_error < (rac_real)1);
    CHECK(!same_values(&g_m.theta[0][0], &g_design.theta0[0][0],
                       (unsigned)(RAC_P_MAX * RAC_NPHI_MAX))); /* theta moved */
    CHECK(rac_mpe_begin(&g_m, &g_prm, &g_design) == RAC_OK && g_m.pending);
    rac_mpe_cancel(&g_m);
    CHECK(!g_m.pending);
    CHECK(rac_mpe_begin(&g_m, &g_prm, &g_design) == RAC_OK && g_m.pending);
    rac_mpe_set_theta(&g_m, &g_design);
    CHECK(!g_m.pending && g_m.win_count == 32u);
    CHECK(same_values(&g_m.theta[0][0], &g_design.theta0[0][0],
                      (unsigned)(RAC_P_MAX * RAC_NPHI_MAX)));
    CHECK(rac_mpe_begin(&g_m, &g_prm, &g_design) == RAC_OK && g_m.pending);
    rac_mpe_reset(&g_m);
    CHECK(!g_m.pending && g_m.win_count == 0u && g_m.yy == (rac_real)0);
    /* a singular plain window: begin fails, nothing pending (QR alike) */
    init(8u, false, false, 0.2);
    fill_window(0u, 8u);
    CHECK(rac_mpe_begin(&g_m, &g_prm, &g_design) == RAC_E_SINGULAR && !g_m.pending);
    g_prm.mpe_qr = true;
    CHECK(rac_mpe_begin(&g_m, &g_prm, &g_design) == RAC_E_SINGULAR && !g_m.pending);
}

int main(void)
{
    make_true_model();
    simulate();
    /* the simulated data stay bounded (stable model) and excite every regressor */
    double ymax = 0.0;
    for (unsigned k = 0; k < NSAMP; ++k) {
        ymax = fmax(ymax, fabs((double)g_y[k][0]) + fabs((double)g_y[k][1]));
    }
    CHECK(ymax > 0.1 && ymax < 100.0);

    test_plain_converges_geometrically();
    test_regularised_fixed_point();
    test_underdetermined_window();
    test_bounded_adaptation();
    test_window_ring();
    test_qr_solve_is_the_same_update();
    test_running_sums();
    test_pending_and_restart();
    return test_report("test_core_mpe");
}
