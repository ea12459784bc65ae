/*
 * test_core_mmfr.c - block 7, modified model-following control (src/core/rac_mmfr.h), on
 * the generated design of lco_case1:
 *   - with the input-reference guard and an exact model (theta = theta0, Yhat = Y) the
 *     command is the LQR's u* = -K1 Y - K2 W;
 *   - in the report's plain form u solves the normal equations of eq 2.29,
 *     (R + CB^T Q CB) u = CB^T Q e, also for an adapted theta and Yhat != Y;
 *   - a singular normal matrix is reported and u is left alone;
 *   - the estimator (2.19) with the adapted gain L = I_p alpha - I_p alpha0 + L0 (2.21);
 *   - all on the block's own state (rac_mmfr_state, reset and restart from Y) and explicit
 *     inputs, without a controller.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "rac/rac_controller.h"
#include "rac_design_table.h"
#include "rac_mmfr.h"
#include "test_util.h"

#define PQMAX (RAC_P_MAX * RAC_Q_MAX)
#define MWMAX (RAC_M * (RAC_Q_MAX - 1u))

static uint32_t g_seed = 7u;
static double urand(void)
{
    g_seed = g_seed * 1664525u + 1013904223u;
    return (double)(g_seed >> 8) / (double)(1u << 24) * 2.0 - 1.0;
}

/* Block 7 on its own: its state and the inputs it is given (no controller). */
static rac_mmfr_state g_s;
static rac_params g_prm;
static rac_real g_theta[RAC_P_MAX][RAC_NPHI_MAX];
static rac_real g_Y[PQMAX];
static rac_real g_W[MWMAX];
static const rac_design *g_d;
static unsigned g_p, g_pq, g_mw, g_nphi;

static void init(bool input_reference)
{
    rac_params_default(&g_prm);
    g_prm.guard_input_reference = input_reference;
    memcpy(g_theta, g_d->theta0, sizeof g_theta);
    memset(g_Y, 0, sizeof g_Y);
    memset(g_W, 0, sizeof g_W);
    for (unsigned i = 0; i < g_pq; ++i) {
        g_Y[i] = (rac_real)(0.5 * urand());
    }
    for (unsigned i = 0; i < g_mw; ++i) {
        g_W[i] = (rac_real)(0.5 * urand());
    }
    rac_mmfr_reset(&g_s);
    for (unsigned i = 0; i < PQMAX; ++i) {
        CHECK(g_s.Yhat[i] == (rac_real)0);
    }
    rac_mmfr_restart(&g_s, g_d, g_Y); /* Yhat = Y */
    for (unsigned i = 0; i < g_pq; ++i) {
        CHECK(g_s.Yhat[i] == g_Y[i]);
    }
}

static rac_status control(rac_real u[RAC_M])
{
    return rac_mmfr_control(&g_s, g_d, &g_prm, &g_theta[0][0], g_Y, g_W, u);
}

static void estimate(const rac_real u[RAC_M])
{
    rac_mmfr_estimator(&g_s, g_d, &g_theta[0][0], g_Y, g_W, u);
}

static void lqr_ustar(double ustar[RAC_M])
{
    for (unsigned j = 0; j < RAC_M; ++j) {
        double s = 0.0;
        for (unsigned i = 0; i < g_pq; ++i) {
            s -= (double)g_d->K1[j][i] * (double)g_Y[i];
        }
        for (unsigned i = 0; i < g_mw; ++i) {
            s -= (double)g_d->K2[j][i] * (double)g_W[i];
        }
        ustar[j] = s;
    }
}

/* Largest entry of (R + CB^T Q CB) u - CB^T Q e - [R u* if reference] (eq 2.29). */
static double normal_eq_residual(const rac_real u[RAC_M], bool input_reference)
{
    double ustar[RAC_M];
    lqr_ustar(ustar);
    const unsigned ow = g_pq + RAC_M;
    double e[RAC_P_MAX];
    for (unsigned r = 0; r < g_p; ++r) {
        double ys = 0.0;
        for (unsigned i = 0; i < g_pq; ++i) {
            ys += (double)g_d->theta0[r][i] * (double)g_Y[i];
        }
        for (unsigned i = 0; i < g_mw; ++i) {
            ys += (double)g_d->theta0[r][ow + i] * (double)g_W[i];
        }
        for (unsigned j = 0; j < RAC_M; ++j) {
            ys += (double)g_d->theta0[r][g_pq + j] * ustar[j];
        }
        double pred = 0.0;
        for (unsigned i = 0; i < g_pq; ++i) {
            pred += (double)g_theta[r][i] * (double)g_s.Yhat[i];
        }
        for (unsigned i = 0; i < g_mw; ++i) {
            pred += (double)g_theta[r][ow + i] * (double)g_W[i];
        }
        e[r] = ys - pred;
    }
    const double qw = (double)g_prm.q_weight;
    const double rw = (double)g_prm.r_weight;
    double worst = 0.0;
    for (unsigned i = 0; i < RAC_M; ++i) {
        double lhs = rw * (double)u[i];
        double rhs = input_reference ? rw * ustar[i] : 0.0;
        for (unsigned r = 0; r < g_p; ++r) {
            const double cbi = (double)g_theta[r][g_pq + i];
            rhs += cbi * qw * e[r];
            for (unsigned j = 0; j < RAC_M; ++j) {
                lhs += cbi * qw * (double)g_theta[r][g_pq + j] * (double)u[j];
            }
        }
        worst = fmax(worst, fabs(lhs - rhs));
    }
    return worst;
}

static void test_exact_model_gives_lqr(void)
{
    init(true);
    rac_real u[RAC_M] = {0};
    CHECK(control(u) == RAC_OK);
    double ustar[RAC_M];
    lqr_ustar(ustar);
    double unorm = 0.0;
    for (unsigned j = 0; j < RAC_M; ++j) {
        CHECK_NEAR(u[j], ustar[j], 1e-9 * (1.0 + fabs(ustar[j])));
        unorm += fabs(ustar[j]);
    }
    CHECK(unorm > 1e-3); /* a real command, not a trivial zero */
    CHECK(normal_eq_residual(u, true) < 1e-10);
}

static void test_plain_form_normal_equations(void)
{
    init(false);
    rac_real u[RAC_M] = {0};
    CHECK(control(u) == RAC_OK);
    CHECK(normal_eq_residual(u, false) < 1e-10);
    /* p = 2 < m = 4: the plain form does not reproduce u* (see rac_mmfr.h) */
    double ustar[RAC_M];
    lqr_ustar(ustar);
    double diff = 0.0;
    for (unsigned j = 0; j < RAC_M; ++j) {
        diff += fabs((double)u[j] - ustar[j]);
    }
    CHECK(diff > 1e-6);

    /* adapted model and an estimator state off the measurement */
    for (unsigned r = 0; r < g_p; ++r) {
        for (unsigned i = 0; i < g_nphi; ++i) {
            g_theta[r][i] = g_d->theta0[r][i] * (rac_real)(1.0 + 0.1 * urand());
        }
    }
    for (unsigned i = 0; i < g_pq; ++i) {
        g_s.Yhat[i] = g_Y[i] + (rac_real)(0.1 * urand());
    }
    CHECK(control(u) == RAC_OK);
    CHECK(normal_eq_residual(u, false) < 1e-10);
    g_prm.guard_input_reference = true;
    CHECK(control(u) == RAC_OK);
    CHECK(normal_eq_residual(u, true) < 1e-10);
}

static void test_singular(void)
{
    init(false);
    /* no control effectiveness and no input weight: R + CB^T Q CB = 0 */
    for (unsigned r = 0; r < g_p; ++r) {
        for (unsigned j = 0; j < RAC_M; ++j) {
            g_theta[r][g_pq + j] = (rac_real)0;
        }
    }
    g_prm.r_weight = (rac_real)0;
    rac_real u[RAC_M] = {1, 2, 3, 4};
    CHECK(control(u) == RAC_E_SINGULAR);
    CHECK(u[0] == 1 && u[1] == 2 && u[2] == 3 && u[3] == 4);
    /* a NaN in the model is not a number to command with */
    g_prm.r_weight = (rac_real)1;
    g_theta[0][g_pq] = (rac_real)NAN;
    CHECK(control(u) != RAC_OK);
    CHECK(u[0] == 1 && u[1] == 2 && u[2] == 3 && u[3] == 4);
}

/* Yhat+ = J Yhat + [CB u + thW W; 0] + L (Y - Yhat), L = L0 + [alpha - alpha0; 0]. */
static void expected_estimate(const rac_real u[RAC_M], double out[PQMAX])
{
    const unsigned ow = g_pq + RAC_M;
    double err[PQMAX] = {0};
    for (unsigned i = 0; i < g_pq; ++i) {
        err[i] = (double)g_Y[i] - (double)g_s.Yhat[i];
    }
    for (unsigned i = 0; i < g_pq; ++i) {
        double s = 0.0;
        if (i < g_p) {
            for (unsigned j = 0; j < g_pq; ++j) {
                s += (double)g_theta[i][j] * (double)g_s.Yhat[j];
                s += ((double)g_theta[i][j] - (double)g_d->theta0[i][j]) * err[j];
            }
            for (unsigned j = 0; j < RAC_M; ++j) {
                s += (double)g_theta[i][g_pq + j] * (double)u[j];
            }
            for (unsigned j = 0; j < g_mw; ++j) {
                s += (double)g_theta[i][ow + j] * (double)g_W[j];
            }
        } else {
            s = (double)g_s.Yhat[i - g_p];
        }
        for (unsigned j = 0; j < g_pq; ++j) {
            s += (double)g_d->L0[i][j] * err[j];
        }
        out[i] = s;
    }
}

static void test_estimator(void)
{
    const rac_real u[RAC_M] = {(rac_real)0.3, (rac_real)-0.2, (rac_real)0.1, (rac_real)0.05};
    double want[PQMAX] = {0};

    /* database model, estimator state off the measurement */
    init(false);
    for (unsigned i = 0; i < g_pq; ++i) {
        g_s.Yhat[i] = g_Y[i] + (rac_real)(0.2 * urand());
    }
    expected_estimate(u, want);
    estimate(u);
    for (unsigned i = 0; i < g_pq; ++i) {
        CHECK_NEAR(g_s.Yhat[i], want[i], 1e-12);
    }

    /* adapted model: the gain carries alpha - alpha0 */
    for (unsigned r = 0; r < g_p; ++r) {
        for (unsigned i = 0; i < g_nphi; ++i) {
            g_theta[r][i] = g_d->theta0[r][i] * (rac_real)(1.0 + 0.05 * urand());
        }
    }
    expected_estimate(u, want);
    estimate(u);
    for (unsigned i = 0; i < g_pq; ++i) {
        CHECK_NEAR(g_s.Yhat[i], want[i], 1e-12);
    }

    /* exact measurement, exact model: the estimate is the model's one-step prediction */
    init(false);
    expected_estimate(u, want);
    estimate(u);
    for (unsigned i = g_p; i < g_pq; ++i) {
        CHECK(g_s.Yhat[i] == g_Y[i - g_p]); /* history shifted by one sample */
    }
    for (unsigned i = 0; i < g_pq; ++i) {
        CHECK_NEAR(g_s.Yhat[i], want[i], 1e-12);
    }
}

int main(void)
{
    g_d = rac_design_find("lco_case1");
    CHECK(g_d != NULL);
    if (g_d == NULL) {
        return test_report("test_core_mmfr");
    }
    g_p = g_d->p;
    g_pq = (unsigned)g_d->p * g_d->q;
    g_mw = RAC_M * (g_d->q - 1u);
    g_nphi = (g_p + RAC_M) * g_d->q;
    CHECK(g_p == 2u && g_pq <= PQMAX && g_mw <= MWMAX);
    test_exact_model_gives_lqr();
    test_plain_form_normal_equations();
    test_singular();
    test_estimator();
    return test_report("test_core_mmfr");
}
