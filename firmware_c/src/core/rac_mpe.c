#include "rac_mpe.h"

#include <math.h>

#include "rac_linalg.h"

/* Conditioning floors of the two solves, the same bound on cond(Phi) = sqrt(cond(Phi Phi^T)):
   a Cholesky pivot below 1e-12 of the largest diagonal entry of Phi Phi^T (+ lam I), or an
   |R_ii| below 1e-6 of the largest, skips the update. */
#define RAC_MPE_CHOL_MIN_PIVOT ((rac_real)1e-12)
#define RAC_MPE_QR_MIN_DIAG ((rac_real)1e-6)

/* Column j of the window in chronological order -> ring index. */
static uint16_t win_index(const rac_controller *c, uint16_t j)
{
    const uint16_t cap = c->prm.window;
    return (uint16_t)((c->win_head + cap - c->win_count + j) % cap);
}

void rac_mpe_push(rac_controller *c, const rac_real *phi_prev, const rac_real *y)
{
    const uint16_t cap = c->prm.window;
    if (c->win_count > cap || c->win_head >= cap) {
        /* the window was resized under us (a parameter change): restart it rather than
           index the ring outside its new size */
        c->win_head = 0u;
        c->win_count = 0u;
    }
    for (uint16_t i = 0u; i < c->nphi; ++i) {
        c->win_phi[c->win_head][i] = phi_prev[i];
    }
    for (uint16_t i = 0u; i < c->p; ++i) {
        c->win_y[c->win_head][i] = y[i];
    }
    c->win_head = (uint16_t)((c->win_head + 1u) % cap);
    if (c->win_count < cap) {
        c->win_count++;
    }
}

static rac_real predict(const rac_controller *c, uint16_t row, const rac_real *phi)
{
    rac_real s = (rac_real)0;
    for (uint16_t i = 0u; i < c->nphi; ++i) {
        s += c->theta[row][i] * phi[i];
    }
    return s;
}

rac_real rac_mpe_error(const rac_controller *c)
{
    rac_real num = (rac_real)0;
    rac_real den = (rac_real)0;
    for (uint16_t j = 0u; j < c->win_count; ++j) {
        const uint16_t w = win_index(c, j);
        for (uint16_t r = 0u; r < c->p; ++r) {
            const rac_real e = c->win_y[w][r] - predict(c, r, c->win_phi[w]);
            num += e * e;
            den += c->win_y[w][r] * c->win_y[w][r];
        }
    }
    const rac_real tiny = (rac_real)1e-18;
    return RAC_SQRT(num / (den > tiny ? den : tiny));
}

/* Eq 2.33 by the normal equations: G = Phi Phi^T (+ lam I), X = (Y - theta Phi) Phi^T
   (- lam (theta - theta0))^T, solved by Cholesky; dtheta^T in work_x. */
static rac_status mpe_solve_normal(rac_controller *c)
{
    const uint16_t n = c->nphi;
    const uint16_t p = c->p;
    /* G = Phi Phi^T, X = (Y - theta Phi) Phi^T as (nphi x p). */
    for (uint16_t i = 0u; i < n; ++i) {
        for (uint16_t j = 0u; j < n; ++j) {
            c->work_g[i][j] = (rac_real)0;
        }
        for (uint16_t r = 0u; r < p; ++r) {
            c->work_x[i][r] = (rac_real)0;
        }
    }
    for (uint16_t col = 0u; col < c->win_count; ++col) {
        const uint16_t w = win_index(c, col);
        const rac_real *phi = c->win_phi[w];
        rac_real resid[RAC_P_MAX];
        for (uint16_t r = 0u; r < p; ++r) {
            resid[r] = c->win_y[w][r] - predict(c, r, phi);
        }
        for (uint16_t i = 0u; i < n; ++i) {
            for (uint16_t j = 0u; j <= i; ++j) {
                c->work_g[i][j] += phi[i] * phi[j];
            }
            for (uint16_t r = 0u; r < p; ++r) {
                c->work_x[i][r] += resid[r] * phi[i];
            }
        }
    }
    rac_real trace = (rac_real)0;
    for (uint16_t i = 0u; i < n; ++i) {
        for (uint16_t j = 0u; j < i; ++j) {
            c->work_g[j][i] = c->work_g[i][j];
        }
        trace += c->work_g[i][i];
    }
    if (c->prm.guard_regularise) {
        const rac_real lam = c->prm.mpe_lambda * (trace / (rac_real)n + (rac_real)1e-12);
        for (uint16_t i = 0u; i < n; ++i) {
            c->work_g[i][i] += lam;
            for (uint16_t r = 0u; r < p; ++r) {
                c->work_x[i][r] -= lam * (c->theta[r][i] - c->design->theta0[r][i]);
            }
        }
    }
    return rac_chol_solve(&c->work_g[0][0], n, RAC_NPHI_MAX, &c->work_x[0][0], p, RAC_P_MAX,
                          RAC_MPE_CHOL_MIN_PIVOT);
}

/* The same least-squares problem by Givens QR on the data themselves (prm.mpe_qr): the rows
   [phi_j' | resid_j'] of the window, then (guard_regularise) sqrt(lam) [e_i' | -(theta -
   theta0)_i'] for every i. R in work_g, Z = dtheta^T in work_x. */
static rac_status mpe_solve_qr(rac_controller *c)
{
    const uint16_t n = c->nphi;
    const uint16_t p = c->p;
    rac_qr_reset(&c->work_g[0][0], n, RAC_NPHI_MAX, &c->work_x[0][0], p, RAC_P_MAX);
    rac_real trace = (rac_real)0;
    rac_real rhs[RAC_P_MAX];
    for (uint16_t col = 0u; col < c->win_count; ++col) {
        const uint16_t w = win_index(c, col);
        const rac_real *phi = c->win_phi[w];
        for (uint16_t i = 0u; i < n; ++i) {
            c->work_row[i] = phi[i];
            trace += phi[i] * phi[i];
        }
        for (uint16_t r = 0u; r < p; ++r) {
            rhs[r] = c->win_y[w][r] - predict(c, r, phi);
        }
        const rac_status st = rac_qr_add_row(&c->work_g[0][0], n, RAC_NPHI_MAX,
                                             &c->work_x[0][0], p, RAC_P_MAX, c->work_row, rhs);
        if (st != RAC_OK) {
            return st;
        }
    }
    if (c->prm.guard_regularise) {
        const rac_real lam = c->prm.mpe_lambda * (trace / (rac_real)n + (rac_real)1e-12);
        const rac_real sl = RAC_SQRT(lam);
        for (uint16_t i = 0u; i < n; ++i) {
            for (uint16_t j = 0u; j < n; ++j) {
                c->work_row[j] = (j == i) ? sl : (rac_real)0;
            }
            for (uint16_t r = 0u; r < p; ++r) {
                rhs[r] = -sl * (c->theta[r][i] - c->design->theta0[r][i]);
            }
            const rac_status st = rac_qr_add_row(&c->work_g[0][0], n, RAC_NPHI_MAX,
                                                 &c->work_x[0][0], p, RAC_P_MAX, c->work_row,
                                                 rhs);
            if (st != RAC_OK) {
                return st;
            }
        }
    }
    return rac_qr_solve(&c->work_g[0][0], n, RAC_NPHI_MAX, &c->work_x[0][0], p, RAC_P_MAX,
                        RAC_MPE_QR_MIN_DIAG);
}

rac_status rac_mpe_update(rac_controller *c)
{
    const uint16_t n = c->nphi;
    const uint16_t p = c->p;
    const rac_status st = c->prm.mpe_qr ? mpe_solve_qr(c) : mpe_solve_normal(c);
    if (st != RAC_OK) {
        return st; /* theta unchanged */
    }
    for (uint16_t r = 0u; r < p; ++r) {
        for (uint16_t i = 0u; i < n; ++i) {
            c->theta[r][i] += c->prm.kappa * c->work_x[i][r];
        }
    }
    if (c->prm.guard_bound_adaptation) {
        rac_real dev2 = (rac_real)0;
        rac_real ref2 = (rac_real)0;
        for (uint16_t r = 0u; r < p; ++r) {
            for (uint16_t i = 0u; i < n; ++i) {
                const rac_real d = c->theta[r][i] - c->design->theta0[r][i];
                dev2 += d * d;
                ref2 += c->design->theta0[r][i] * c->design->theta0[r][i];
            }
        }
        const rac_real rad = c->prm.theta_trust * RAC_SQRT(ref2);
        const rac_real dev = RAC_SQRT(dev2);
        if (dev > rad) {
            const rac_real s = rad / dev;
            for (uint16_t r = 0u; r < p; ++r) {
                for (uint16_t i = 0u; i < n; ++i) {
                    const rac_real t0 = c->design->theta0[r][i];
                    c->theta[r][i] = t0 + (c->theta[r][i] - t0) * s;
                }
            }
        }
    }
    c->rep.id_error = rac_mpe_error(c);
    return RAC_OK;
}
