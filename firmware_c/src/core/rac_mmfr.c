#include "rac_mmfr.h"

#include <stddef.h>

#include "rac_linalg.h"

/* Row r of theta (p rows, row stride RAC_NPHI_MAX). */
static const rac_real *row(const rac_real *theta, uint16_t r)
{
    return &theta[(size_t)r * (size_t)RAC_NPHI_MAX];
}

/* theta row r applied to the three blocks of the regressor. */
static rac_real row_dot(const rac_real *row, const rac_real *x, uint16_t off, uint16_t n)
{
    rac_real s = (rac_real)0;
    for (uint16_t i = 0u; i < n; ++i) {
        s += row[off + i] * x[i];
    }
    return s;
}

void rac_mmfr_reset(rac_mmfr_state *est)
{
    for (uint16_t i = 0u; i < RAC_P_MAX * RAC_Q_MAX; ++i) {
        est->Yhat[i] = (rac_real)0;
    }
}

void rac_mmfr_restart(rac_mmfr_state *est, const rac_design *d, const rac_real *Y)
{
    for (uint16_t i = 0u; i < (uint16_t)(d->p * d->q); ++i) {
        est->Yhat[i] = Y[i];
    }
}

rac_status rac_mmfr_control(const rac_mmfr_state *est, const rac_design *d,
                            const rac_params *prm,
                            const rac_real *theta, const rac_real *Y,
                            const rac_real *W, rac_real *u)
{
    const uint16_t p = d->p;
    const uint16_t pq = (uint16_t)(d->p * d->q);
    const uint16_t mw = (uint16_t)(RAC_M * (d->q - 1u));
    const uint16_t ocb = pq;
    const uint16_t ow = (uint16_t)(pq + RAC_M);

    rac_real ustar[RAC_M];
    for (uint16_t j = 0u; j < RAC_M; ++j) {
        rac_real s = (rac_real)0;
        for (uint16_t i = 0u; i < pq; ++i) {
            s -= d->K1[j][i] * Y[i];
        }
        for (uint16_t i = 0u; i < mw; ++i) {
            s -= d->K2[j][i] * W[i];
        }
        ustar[j] = s;
    }
    /* e = y* - alpha Yhat + alpha P W  (alpha P W = -thW W) */
    rac_real e[RAC_P_MAX];
    for (uint16_t r = 0u; r < p; ++r) {
        const rac_real ystar = row_dot(d->theta0[r], Y, 0u, pq) +
                               row_dot(d->theta0[r], W, ow, mw) +
                               row_dot(d->theta0[r], ustar, ocb, RAC_M);
        const rac_real *th = row(theta, r);
        e[r] = ystar - row_dot(th, est->Yhat, 0u, pq) - row_dot(th, W, ow, mw);
    }
    rac_real a[RAC_M][RAC_M];
    rac_real b[RAC_M][1];
    const rac_real qw = prm->q_weight;
    const rac_real rw = prm->r_weight;
    /* CB's columns gathered once (the loops below read each m times), by column */
    rac_real cb[RAC_M][RAC_P_MAX];
    for (uint16_t r = 0u; r < p; ++r) {
        const rac_real *th = row(theta, r);
        for (uint16_t i = 0u; i < RAC_M; ++i) {
            cb[i][r] = th[ocb + i];
        }
    }
    for (uint16_t i = 0u; i < RAC_M; ++i) {
        rac_real s = (rac_real)0;
        for (uint16_t r = 0u; r < p; ++r) {
            s += cb[i][r] * qw * e[r];
        }
        b[i][0] = s + (prm->guard_input_reference ? rw * ustar[i] : (rac_real)0);
        for (uint16_t j = 0u; j < RAC_M; ++j) {
            rac_real g = (i == j) ? rw : (rac_real)0;
            for (uint16_t r = 0u; r < p; ++r) {
                g += cb[i][r] * qw * cb[j][r];
            }
            a[i][j] = g;
        }
    }
    const rac_status st = rac_chol_solve(&a[0][0], RAC_M, RAC_M, &b[0][0], 1u, 1u, (rac_real)1e-12);
    if (st != RAC_OK) {
        return st;
    }
    for (uint16_t i = 0u; i < RAC_M; ++i) {
        u[i] = b[i][0];
    }
    return RAC_OK;
}

void rac_mmfr_estimator(rac_mmfr_state *est, const rac_design *d,
                        const rac_real *theta, const rac_real *Y,
                        const rac_real *W, const rac_real *u)
{
    const uint16_t p = d->p;
    const uint16_t pq = (uint16_t)(d->p * d->q);
    const uint16_t mw = (uint16_t)(RAC_M * (d->q - 1u));
    const uint16_t ow = (uint16_t)(pq + RAC_M);
    rac_real err[RAC_P_MAX * RAC_Q_MAX] = {0};
    rac_real nxt[RAC_P_MAX * RAC_Q_MAX];
    for (uint16_t i = 0u; i < pq; ++i) {
        err[i] = Y[i] - est->Yhat[i];
    }
    for (uint16_t r = 0u; r < p; ++r) {
        const rac_real *th = row(theta, r);
        rac_real s = row_dot(th, est->Yhat, 0u, pq) + row_dot(th, W, ow, mw) +
                     row_dot(th, u, pq, RAC_M);
        for (uint16_t i = 0u; i < pq; ++i) {
            s += (th[i] - d->theta0[r][i]) * err[i];
        }
        nxt[r] = s;
    }
    for (uint16_t i = p; i < pq; ++i) {
        nxt[i] = est->Yhat[i - p];
    }
    for (uint16_t i = 0u; i < pq; ++i) {
        rac_real s = nxt[i];
        for (uint16_t j = 0u; j < pq; ++j) {
            s += d->L0[i][j] * err[j];
        }
        est->Yhat[i] = s;
    }
}
