#include "rac_mpe.h"

#include <math.h>
#include <stddef.h>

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

/* Packed lower triangle, row i >= column j. */
static uint16_t tri(uint16_t i, uint16_t j)
{
    return (uint16_t)((uint32_t)i * (i + 1u) / 2u + j);
}

void rac_mpe_reset(rac_controller *c)
{
    c->win_head = 0u;
    c->win_count = 0u;
    c->acc_count = 0u;
    c->mpe_yy = (rac_real)0;
    c->acc_yy = (rac_real)0;
    for (uint16_t k = 0u; k < (uint16_t)RAC_TRI_MAX; ++k) {
        c->mpe_g[k] = (rac_real)0;
        c->acc_g[k] = (rac_real)0;
    }
    for (uint16_t i = 0u; i < (uint16_t)RAC_NPHI_MAX; ++i) {
        for (uint16_t r = 0u; r < (uint16_t)RAC_P_MAX; ++r) {
            c->mpe_sy[i][r] = (rac_real)0;
            c->acc_sy[i][r] = (rac_real)0;
        }
    }
}

/* The sums take the new column (phi, y) and, when old_phi is not NULL, lose (old_phi, old_y):
   G += phi phi^T - old old^T (lower triangle), Sy likewise; the accumulator takes the new
   column too. One pass, each product formed once: this runs every sample. */
static void slide_sums(rac_controller *c, const rac_real *phi, const rac_real *y,
                       const rac_real *old_phi, const rac_real *old_y)
{
    const uint16_t n = c->nphi;
    const uint16_t p = c->p;
    rac_real *g = c->mpe_g;
    rac_real *h = c->acc_g;
    rac_real yy = (rac_real)0;
    rac_real yy_old = (rac_real)0;
    for (uint16_t r = 0u; r < p; ++r) {
        yy += y[r] * y[r];
        yy_old += (old_y != NULL) ? old_y[r] * old_y[r] : (rac_real)0;
    }
    c->mpe_yy += yy - yy_old;
    c->acc_yy += yy;
    for (uint16_t i = 0u; i < n; ++i) {
        const rac_real a = phi[i];
        const uint16_t row = tri(i, 0u);
        if (old_phi != NULL) {
            const rac_real b = old_phi[i];
            for (uint16_t j = 0u; j <= i; ++j) {
                const rac_real pn = a * phi[j];
                g[row + j] += pn - b * old_phi[j];
                h[row + j] += pn;
            }
            for (uint16_t r = 0u; r < p; ++r) {
                const rac_real pn = a * y[r];
                c->mpe_sy[i][r] += pn - b * old_y[r];
                c->acc_sy[i][r] += pn;
            }
        } else {
            for (uint16_t j = 0u; j <= i; ++j) {
                const rac_real pn = a * phi[j];
                g[row + j] += pn;
                h[row + j] += pn;
            }
            for (uint16_t r = 0u; r < p; ++r) {
                const rac_real pn = a * y[r];
                c->mpe_sy[i][r] += pn;
                c->acc_sy[i][r] += pn;
            }
        }
    }
}

void rac_mpe_push(rac_controller *c, const rac_real *phi_prev, const rac_real *y)
{
    const uint16_t cap = c->prm.window;
    if (c->win_count > cap || c->win_head >= cap) {
        /* the window was resized under us (a parameter change): restart it rather than
           index the ring outside its new size */
        rac_mpe_reset(c);
    }
    const uint16_t n = c->nphi;
    const uint16_t p = c->p;
    const bool full = c->win_count == cap; /* then the oldest column leaves the sums */
    slide_sums(c, phi_prev, y, full ? c->win_phi[c->win_head] : NULL,
               full ? c->win_y[c->win_head] : NULL);
    if (++c->acc_count == cap) {
        /* acc holds exactly the window's cap columns, summed without a subtraction: it
           replaces the sliding sums, so their rounding never outlives one window */
        for (uint16_t k = 0u; k < tri(n, 0u); ++k) {
            c->mpe_g[k] = c->acc_g[k];
            c->acc_g[k] = (rac_real)0;
        }
        c->mpe_yy = c->acc_yy;
        c->acc_yy = (rac_real)0;
        for (uint16_t i = 0u; i < n; ++i) {
            for (uint16_t r = 0u; r < p; ++r) {
                c->mpe_sy[i][r] = c->acc_sy[i][r];
                c->acc_sy[i][r] = (rac_real)0;
            }
        }
        c->acc_count = 0u;
    }
    for (uint16_t i = 0u; i < n; ++i) {
        c->win_phi[c->win_head][i] = phi_prev[i];
    }
    for (uint16_t i = 0u; i < p; ++i) {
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
/* The regularisation weight lam = mpe_lambda tr(G) / nphi (0 without the guard). */
static rac_real mpe_lam(const rac_controller *c)
{
    if (!c->prm.guard_regularise) {
        return (rac_real)0;
    }
    rac_real trace = (rac_real)0;
    for (uint16_t i = 0u; i < c->nphi; ++i) {
        trace += c->mpe_g[tri(i, i)];
    }
    return c->prm.mpe_lambda * (trace / (rac_real)c->nphi + (rac_real)1e-12);
}

/* out = G th^T with G the snapshot rac_mpe_begin left in work_g: its strict upper triangle
   (the factor only touched the lower one) and work_diag. */
static void snap_g_times(const rac_controller *c, const rac_real *th, rac_real out[][RAC_P_MAX])
{
    const uint16_t n = c->nphi;
    const uint16_t p = c->p;
    for (uint16_t i = 0u; i < n; ++i) {
        /* row i of G: (j < i) column i of the upper triangle, (j > i) row i of it */
        for (uint16_t r = 0u; r < p; ++r) {
            const rac_real *tr = &th[(size_t)r * (size_t)RAC_NPHI_MAX];
            rac_real s = tr[i] * c->work_diag[i];
            const rac_real *gc = &c->work_g[0][i];
            for (uint16_t j = 0u; j < i; ++j, gc += (size_t)RAC_NPHI_MAX) {
                s += tr[j] * *gc;
            }
            const rac_real *gi = c->work_g[i];
            for (uint16_t j = (uint16_t)(i + 1u); j < n; ++j) {
                s += tr[j] * gi[j];
            }
            out[i][r] = s;
        }
    }
}

/* The relative one-step error of theta over the snapshot window from its sums:
   sum |y - theta phi|^2 = sum |y|^2 - 2 theta . Sy + theta . (G theta^T), with G theta^T in
   work_gt: O(nphi p) instead of rac_mpe_error's O(nphi p s) pass. The difference of sums
   cancels to the error's size: in double harmless; in float (RAC_USE_FLOAT) the error is
   good to about 1e-3 at a 5 % error, ample for the 5 % decision. */
static rac_real error_from_sums(const rac_controller *c)
{
    rac_real cross = (rac_real)0;
    rac_real quad = (rac_real)0;
    for (uint16_t i = 0u; i < c->nphi; ++i) {
        for (uint16_t r = 0u; r < c->p; ++r) {
            cross += c->theta[r][i] * c->snap_sy[i][r];
            quad += c->theta[r][i] * c->work_gt[i][r];
        }
    }
    const rac_real num = c->snap_yy - (rac_real)2 * cross + quad;
    const rac_real tiny = (rac_real)1e-18;
    const rac_real den = c->snap_yy > tiny ? c->snap_yy : tiny;
    return RAC_SQRT((num > (rac_real)0 ? num : (rac_real)0) / den);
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

rac_status rac_mpe_begin(rac_controller *c)
{
    const uint16_t n = c->nphi;
    const uint16_t p = c->p;
    c->snap_lam = mpe_lam(c);
    c->snap_yy = c->mpe_yy;
    for (uint16_t i = 0u; i < n; ++i) {
        for (uint16_t r = 0u; r < p; ++r) {
            c->snap_sy[i][r] = c->mpe_sy[i][r];
        }
    }
    if (c->prm.mpe_qr) {
        return mpe_solve_qr(c); /* dtheta^T in work_x, from the window as it is now */
    }
    /* G + lam I: its lower triangle for the factor, G's strict upper triangle and diagonal
       kept beside it for rac_mpe_finish's products */
    for (uint16_t i = 0u; i < n; ++i) {
        const rac_real *gi = &c->mpe_g[tri(i, 0u)];
        for (uint16_t j = 0u; j < i; ++j) {
            c->work_g[i][j] = gi[j];
            c->work_g[j][i] = gi[j];
        }
        c->work_diag[i] = gi[i];
        c->work_g[i][i] = gi[i] + c->snap_lam;
    }
    return rac_chol_factor(&c->work_g[0][0], n, RAC_NPHI_MAX, RAC_MPE_CHOL_MIN_PIVOT);
}

rac_status rac_mpe_finish(rac_controller *c)
{
    const uint16_t n = c->nphi;
    const uint16_t p = c->p;
    const rac_real lam = c->snap_lam;
    if (!c->prm.mpe_qr) {
        /* rhs = Sy - G theta^T - lam (theta - theta0)^T of the snapshot, then the
           substitutions with the factor: dtheta^T in work_x */
        snap_g_times(c, &c->theta[0][0], c->work_gt);
        for (uint16_t i = 0u; i < n; ++i) {
            for (uint16_t r = 0u; r < p; ++r) {
                c->work_x[i][r] = c->snap_sy[i][r] - c->work_gt[i][r] -
                                  lam * (c->theta[r][i] - c->design->theta0[r][i]);
            }
        }
        const rac_status st =
            rac_chol_subst(&c->work_g[0][0], n, RAC_NPHI_MAX, &c->work_x[0][0], p, RAC_P_MAX);
        if (st != RAC_OK) {
            return st; /* theta unchanged */
        }
    }
    const rac_real kappa = c->prm.kappa;
    for (uint16_t r = 0u; r < p; ++r) {
        for (uint16_t i = 0u; i < n; ++i) {
            if (!c->prm.mpe_qr) {
                /* G theta'^T = G theta^T + kappa G dtheta^T, and from the solved system
                   G dtheta^T = rhs - lam dtheta^T: no second product with G */
                const rac_real rhs = c->snap_sy[i][r] - c->work_gt[i][r] -
                                     lam * (c->theta[r][i] - c->design->theta0[r][i]);
                c->work_gt[i][r] += kappa * (rhs - lam * c->work_x[i][r]);
            }
            c->theta[r][i] += kappa * c->work_x[i][r];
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
            if (!c->prm.mpe_qr) {
                /* theta moved off the solve's line */
                snap_g_times(c, &c->theta[0][0], c->work_gt);
            }
        }
    }
    c->rep.id_error = c->prm.mpe_qr ? rac_mpe_error(c) : error_from_sums(c);
    return RAC_OK;
}

rac_status rac_mpe_update(rac_controller *c)
{
    const rac_status st = rac_mpe_begin(c);
    return (st != RAC_OK) ? st : rac_mpe_finish(c);
}
