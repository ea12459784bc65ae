#include "rac_mpe.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "rac_linalg.h"

/* Conditioning floors of the two solves, the same bound on cond(Phi) = sqrt(cond(Phi Phi^T)):
   a Cholesky pivot below 1e-12 of the largest diagonal entry of Phi Phi^T (+ lam I), or an
   |R_ii| below 1e-6 of the largest, skips the update. */
#define RAC_MPE_CHOL_MIN_PIVOT ((rac_real)1e-12)
#define RAC_MPE_QR_MIN_DIAG ((rac_real)1e-6)

/* Column j of the window in chronological order -> ring index. */
static uint16_t win_index(const rac_mpe_state *m, uint16_t cap, uint16_t j)
{
    return (uint16_t)((m->win_head + cap - m->win_count + j) % cap);
}

/* Packed lower triangle, row i >= column j. */
static uint16_t tri(uint16_t i, uint16_t j)
{
    return (uint16_t)((uint32_t)i * (i + 1u) / 2u + j);
}

void rac_mpe_reset(rac_mpe_state *m)
{
    m->pending = false;
    m->win_head = 0u;
    m->win_count = 0u;
    m->acc_count = 0u;
    m->yy = (rac_real)0;
    m->acc_yy = (rac_real)0;
    for (uint16_t k = 0u; k < (uint16_t)RAC_TRI_MAX; ++k) {
        m->g[k] = (rac_real)0;
        m->acc_g[k] = (rac_real)0;
    }
    for (uint16_t i = 0u; i < (uint16_t)RAC_NPHI_MAX; ++i) {
        for (uint16_t r = 0u; r < (uint16_t)RAC_P_MAX; ++r) {
            m->sy[i][r] = (rac_real)0;
            m->acc_sy[i][r] = (rac_real)0;
        }
    }
}

void rac_mpe_cancel(rac_mpe_state *m)
{
    m->pending = false;
}

void rac_mpe_set_theta(rac_mpe_state *m, const rac_design *d)
{
    m->pending = false; /* an update under way was for the theta replaced here */
    for (uint16_t r = 0u; r < RAC_P_MAX; ++r) {
        for (uint16_t i = 0u; i < (uint16_t)RAC_NPHI_MAX; ++i) {
            m->theta[r][i] = d->theta0[r][i];
        }
    }
}

void rac_mpe_init(rac_mpe_state *m, const rac_design *d)
{
    m->p = d->p;
    m->nphi = (uint16_t)((d->p + RAC_M) * d->q);
    m->id_error = (rac_real)1;
    rac_mpe_set_theta(m, d);
    rac_mpe_reset(m);
}

/* The sums take the new column (phi, y) and, when old_phi is not NULL, lose (old_phi, old_y):
   G += phi phi^T - old old^T (lower triangle), Sy likewise; the accumulator takes the new
   column too. One pass, each product formed once: this runs every sample. */
static void slide_sums(rac_mpe_state *m, const rac_real *phi, const rac_real *y,
                       const rac_real *old_phi, const rac_real *old_y)
{
    const uint16_t n = m->nphi;
    const uint16_t p = m->p;
    rac_real *g = m->g;
    rac_real *h = m->acc_g;
    rac_real yy = (rac_real)0;
    rac_real yy_old = (rac_real)0;
    for (uint16_t r = 0u; r < p; ++r) {
        yy += y[r] * y[r];
        yy_old += (old_y != NULL) ? old_y[r] * old_y[r] : (rac_real)0;
    }
    m->yy += yy - yy_old;
    m->acc_yy += yy;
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
                m->sy[i][r] += pn - b * old_y[r];
                m->acc_sy[i][r] += pn;
            }
        } else {
            for (uint16_t j = 0u; j <= i; ++j) {
                const rac_real pn = a * phi[j];
                g[row + j] += pn;
                h[row + j] += pn;
            }
            for (uint16_t r = 0u; r < p; ++r) {
                const rac_real pn = a * y[r];
                m->sy[i][r] += pn;
                m->acc_sy[i][r] += pn;
            }
        }
    }
}

void rac_mpe_push(rac_mpe_state *m, const rac_params *prm, const rac_real *phi_prev,
                  const rac_real *y)
{
    const uint16_t cap = prm->window;
    if (m->win_count > cap || m->win_head >= cap) {
        /* the window was resized under us (a parameter change): restart it rather than
           index the ring outside its new size */
        rac_mpe_reset(m);
    }
    const uint16_t n = m->nphi;
    const uint16_t p = m->p;
    const bool full = m->win_count == cap; /* then the oldest column leaves the sums */
    slide_sums(m, phi_prev, y, full ? m->win_phi[m->win_head] : NULL,
               full ? m->win_y[m->win_head] : NULL);
    if (++m->acc_count == cap) {
        /* acc holds exactly the window's cap columns, summed without a subtraction: it
           replaces the sliding sums, so their rounding never outlives one window */
        for (uint16_t k = 0u; k < tri(n, 0u); ++k) {
            m->g[k] = m->acc_g[k];
            m->acc_g[k] = (rac_real)0;
        }
        m->yy = m->acc_yy;
        m->acc_yy = (rac_real)0;
        /* the first n rows whole (the columns past p stay zero), as rac_mpe_begin's copy */
        memcpy(m->sy, m->acc_sy, (size_t)n * sizeof m->acc_sy[0]);
        memset(m->acc_sy, 0, (size_t)n * sizeof m->acc_sy[0]);
        m->acc_count = 0u;
    }
    for (uint16_t i = 0u; i < n; ++i) {
        m->win_phi[m->win_head][i] = phi_prev[i];
    }
    for (uint16_t i = 0u; i < p; ++i) {
        m->win_y[m->win_head][i] = y[i];
    }
    m->win_head = (uint16_t)((m->win_head + 1u) % cap);
    if (m->win_count < cap) {
        m->win_count++;
    }
}

static rac_real predict(const rac_real *theta_row, uint16_t nphi, const rac_real *phi)
{
    rac_real s = (rac_real)0;
    for (uint16_t i = 0u; i < nphi; ++i) {
        s += theta_row[i] * phi[i];
    }
    return s;
}

rac_real rac_mpe_error_of(const rac_mpe_state *m, const rac_params *prm,
                          const rac_real theta[RAC_P_MAX][RAC_NPHI_MAX])
{
    const uint16_t cap = prm->window;
    rac_real num = (rac_real)0;
    rac_real den = (rac_real)0;
    for (uint16_t j = 0u; j < m->win_count; ++j) {
        const uint16_t w = win_index(m, cap, j);
        for (uint16_t r = 0u; r < m->p; ++r) {
            const rac_real e = m->win_y[w][r] - predict(theta[r], m->nphi, m->win_phi[w]);
            num += e * e;
            den += m->win_y[w][r] * m->win_y[w][r];
        }
    }
    const rac_real tiny = (rac_real)1e-18;
    return RAC_SQRT(num / (den > tiny ? den : tiny));
}

rac_real rac_mpe_error(const rac_mpe_state *m, const rac_params *prm)
{
    return rac_mpe_error_of(m, prm, m->theta);
}

/* Eq 2.33 by the normal equations: G = Phi Phi^T (+ lam I), X = (Y - theta Phi) Phi^T
   (- lam (theta - theta0))^T, solved by Cholesky; dtheta^T in work_x.
   The regularisation weight lam = mpe_lambda tr(G) / nphi (0 without the guard). */
static rac_real mpe_lam(const rac_mpe_state *m, const rac_params *prm)
{
    if (!prm->guard_regularise) {
        return (rac_real)0;
    }
    rac_real trace = (rac_real)0;
    /* the diagonal of the packed triangle: tri(i, i), the next one i + 2 entries on */
    for (uint16_t i = 0u, k = 0u; i < m->nphi; k = (uint16_t)(k + i + 2u), ++i) {
        trace += m->g[k];
    }
    return prm->mpe_lambda * (trace / (rac_real)m->nphi + (rac_real)1e-12);
}

/* out = G th^T with G the snapshot rac_mpe_begin left in work_g: its strict upper triangle
   (the factor only touched the lower one) and work_diag. */
static void snap_g_times(const rac_mpe_state *m, const rac_real *th, rac_real out[][RAC_P_MAX])
{
    const uint16_t n = m->nphi;
    const uint16_t p = m->p;
    for (uint16_t i = 0u; i < n; ++i) {
        /* row i of G: (j < i) column i of the upper triangle, (j > i) row i of it */
        for (uint16_t r = 0u; r < p; ++r) {
            const rac_real *tr = &th[(size_t)r * (size_t)RAC_NPHI_MAX];
            rac_real s = tr[i] * m->work_diag[i];
            const rac_real *gc = &m->work_g[0][i];
            for (uint16_t j = 0u; j < i; ++j, gc += (size_t)RAC_NPHI_MAX) {
                s += tr[j] * *gc;
            }
            const rac_real *gi = m->work_g[i];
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
static rac_real error_from_sums(const rac_mpe_state *m)
{
    rac_real cross = (rac_real)0;
    rac_real quad = (rac_real)0;
    for (uint16_t i = 0u; i < m->nphi; ++i) {
        for (uint16_t r = 0u; r < m->p; ++r) {
            cross += m->theta[r][i] * m->snap_sy[i][r];
            quad += m->theta[r][i] * m->work_gt[i][r];
        }
    }
    const rac_real num = m->snap_yy - (rac_real)2 * cross + quad;
    const rac_real tiny = (rac_real)1e-18;
    const rac_real den = m->snap_yy > tiny ? m->snap_yy : tiny;
    return RAC_SQRT((num > (rac_real)0 ? num : (rac_real)0) / den);
}

/* The same least-squares problem by Givens QR on the data themselves (prm.mpe_qr): the rows
   [phi_j' | resid_j'] of the window, then (guard_regularise) sqrt(lam) [e_i' | -(theta -
   theta0)_i'] for every i. R in work_g, Z = dtheta^T in work_x. */
static rac_status mpe_solve_qr(rac_mpe_state *m, const rac_params *prm, const rac_design *d)
{
    const uint16_t n = m->nphi;
    const uint16_t p = m->p;
    rac_qr_reset(&m->work_g[0][0], n, RAC_NPHI_MAX, &m->work_x[0][0], p, RAC_P_MAX);
    rac_real trace = (rac_real)0;
    rac_real rhs[RAC_P_MAX];
    for (uint16_t col = 0u; col < m->win_count; ++col) {
        const uint16_t w = win_index(m, prm->window, col);
        const rac_real *phi = m->win_phi[w];
        for (uint16_t i = 0u; i < n; ++i) {
            m->work_row[i] = phi[i];
            trace += phi[i] * phi[i];
        }
        for (uint16_t r = 0u; r < p; ++r) {
            rhs[r] = m->win_y[w][r] - predict(m->theta[r], m->nphi, phi);
        }
        const rac_status st = rac_qr_add_row(&m->work_g[0][0], n, RAC_NPHI_MAX,
                                             &m->work_x[0][0], p, RAC_P_MAX, m->work_row, rhs);
        if (st != RAC_OK) {
            return st;
        }
    }
    if (prm->guard_regularise) {
        const rac_real lam = prm->mpe_lambda * (trace / (rac_real)n + (rac_real)1e-12);
        const rac_real sl = RAC_SQRT(lam);
        for (uint16_t i = 0u; i < n; ++i) {
            for (uint16_t j = 0u; j < n; ++j) {
                m->work_row[j] = (j == i) ? sl : (rac_real)0;
            }
            for (uint16_t r = 0u; r < p; ++r) {
                rhs[r] = -sl * (m->theta[r][i] - d->theta0[r][i]);
            }
            const rac_status st = rac_qr_add_row(&m->work_g[0][0], n, RAC_NPHI_MAX,
                                                 &m->work_x[0][0], p, RAC_P_MAX, m->work_row,
                                                 rhs);
            if (st != RAC_OK) {
                return st;
            }
        }
    }
    return rac_qr_solve(&m->work_g[0][0], n, RAC_NPHI_MAX, &m->work_x[0][0], p, RAC_P_MAX,
                        RAC_MPE_QR_MIN_DIAG);
}

rac_status rac_mpe_begin(rac_mpe_state *m, const rac_params *prm, const rac_design *d)
{
    const uint16_t n = m->nphi;
    m->snap_lam = mpe_lam(m, prm);
    m->snap_yy = m->yy;
    /* Sy's first n rows whole (the columns past p are zero): one contiguous copy, not a
       copy of p values per row (n library calls, 1 100 instructions on the M7) */
    memcpy(m->snap_sy, m->sy, (size_t)n * sizeof m->sy[0]);
    rac_status st;
    if (prm->mpe_qr) {
        st = mpe_solve_qr(m, prm, d); /* dtheta^T in work_x, from the window as it is now */
        m->pending = st == RAC_OK;
        return st;
    }
    /* G + lam I: its lower triangle for the factor, G's strict upper triangle and diagonal
       kept beside it for rac_mpe_finish's products */
    for (uint16_t i = 0u; i < n; ++i) {
        const rac_real *gi = &m->g[tri(i, 0u)];
        for (uint16_t j = 0u; j < i; ++j) {
            m->work_g[i][j] = gi[j];
            m->work_g[j][i] = gi[j];
        }
        m->work_diag[i] = gi[i];
        m->work_g[i][i] = gi[i] + m->snap_lam;
    }
    st = rac_chol_factor(&m->work_g[0][0], n, RAC_NPHI_MAX, RAC_MPE_CHOL_MIN_PIVOT);
    m->pending = st == RAC_OK;
    return st;
}

rac_status rac_mpe_finish(rac_mpe_state *m, const rac_params *prm, const rac_design *d)
{
    const uint16_t n = m->nphi;
    const uint16_t p = m->p;
    const rac_real lam = m->snap_lam;
    m->pending = false;
    if (!prm->mpe_qr) {
        /* rhs = Sy - G theta^T - lam (theta - theta0)^T of the snapshot, then the
           substitutions with the factor: dtheta^T in work_x */
        snap_g_times(m, &m->theta[0][0], m->work_gt);
        for (uint16_t i = 0u; i < n; ++i) {
            for (uint16_t r = 0u; r < p; ++r) {
                m->work_x[i][r] = m->snap_sy[i][r] - m->work_gt[i][r] -
                                  lam * (m->theta[r][i] - d->theta0[r][i]);
            }
        }
        const rac_status st =
            rac_chol_subst(&m->work_g[0][0], n, RAC_NPHI_MAX, &m->work_x[0][0], p, RAC_P_MAX);
        if (st != RAC_OK) {
            return st; /* theta unchanged */
        }
    }
    const rac_real kappa = prm->kappa;
    for (uint16_t r = 0u; r < p; ++r) {
        for (uint16_t i = 0u; i < n; ++i) {
            if (!prm->mpe_qr) {
                /* G theta'^T = G theta^T + kappa G dtheta^T, and from the solved system
                   G dtheta^T = rhs - lam dtheta^T: no second product with G */
                const rac_real rhs = m->snap_sy[i][r] - m->work_gt[i][r] -
                                     lam * (m->theta[r][i] - d->theta0[r][i]);
                m->work_gt[i][r] += kappa * (rhs - lam * m->work_x[i][r]);
            }
            m->theta[r][i] += kappa * m->work_x[i][r];
        }
    }
    if (prm->guard_bound_adaptation) {
        rac_real dev2 = (rac_real)0;
        rac_real ref2 = (rac_real)0;
        for (uint16_t r = 0u; r < p; ++r) {
            for (uint16_t i = 0u; i < n; ++i) {
                const rac_real dv = m->theta[r][i] - d->theta0[r][i];
                dev2 += dv * dv;
                ref2 += d->theta0[r][i] * d->theta0[r][i];
            }
        }
        const rac_real rad = prm->theta_trust * RAC_SQRT(ref2);
        const rac_real dev = RAC_SQRT(dev2);
        if (dev > rad) {
            const rac_real s = rad / dev;
            for (uint16_t r = 0u; r < p; ++r) {
                for (uint16_t i = 0u; i < n; ++i) {
                    const rac_real t0 = d->theta0[r][i];
                    m->theta[r][i] = t0 + (m->theta[r][i] - t0) * s;
                }
            }
            if (!prm->mpe_qr) {
                /* theta moved off the solve's line */
                snap_g_times(m, &m->theta[0][0], m->work_gt);
            }
        }
    }
    m->id_error = prm->mpe_qr ? rac_mpe_error(m, prm) : error_from_sums(m);
    return RAC_OK;
}

rac_status rac_mpe_update(rac_mpe_state *m, const rac_params *prm, const rac_design *d)
{
    const rac_status st = rac_mpe_begin(m, prm, d);
    return (st != RAC_OK) ? st : rac_mpe_finish(m, prm, d);
}
