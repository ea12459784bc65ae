#include "rac_mmfr.h"

#include "rac_linalg.h"

/* theta row r applied to the three blocks of the regressor. */
static rac_real row_dot(const rac_real *row, const rac_real *x, uint16_t off, uint16_t n)
{
    rac_real s = (rac_real)0;
    for (uint16_t i = 0u; i < n; ++i) {
        s += row[off + i] * x[i];
    }
    return s;
}

rac_status rac_mmfr_control(rac_controller *c, rac_real *u)
{
    const rac_design *d = c->design;
    const uint16_t p = c->p;
    const uint16_t pq = (uint16_t)(c->p * c->q);
    const uint16_t mw = (uint16_t)(RAC_M * (c->q - 1u));
    const uint16_t ocb = pq;
    const uint16_t ow = (uint16_t)(pq + RAC_M);

    rac_real ustar[RAC_M];
    for (uint16_t j = 0u; j < RAC_M; ++j) {
        rac_real s = (rac_real)0;
        for (uint16_t i = 0u; i < pq; ++i) {
            s -= d->K1[j][i] * c->Y[i];
        }
        for (uint16_t i = 0u; i < mw; ++i) {
            s -= d->K2[j][i] * c->W[i];
        }
        ustar[j] = s;
    }
    /* e = y* - alpha Yhat + alpha P W  (alpha P W = -thW W) */
    rac_real e[RAC_P_MAX];
    for (uint16_t r = 0u; r < p; ++r) {
        const rac_real ystar = row_dot(d->theta0[r], c->Y, 0u, pq) +
                               row_dot(d->theta0[r], c->W, ow, mw) +
                               row_dot(d->theta0[r], ustar, ocb, RAC_M);
        e[r] = ystar - row_dot(c->theta[r], c->Yhat, 0u, pq) - row_dot(c->theta[r], c->W, ow, mw);
    }
    rac_real a[RAC_M][RAC_M];
    rac_real b[RAC_M][1];
    const rac_real qw = c->prm.q_weight;
    const rac_real rw = c->prm.r_weight;
    for (uint16_t i = 0u; i < RAC_M; ++i) {
        rac_real s = (rac_real)0;
        for (uint16_t r = 0u; r < p; ++r) {
            s += c->theta[r][ocb + i] * qw * e[r];
        }
        b[i][0] = s + (c->prm.guard_input_reference ? rw * ustar[i] : (rac_real)0);
        for (uint16_t j = 0u; j < RAC_M; ++j) {
            rac_real g = (i == j) ? rw : (rac_real)0;
            for (uint16_t r = 0u; r < p; ++r) {
                g += c->theta[r][ocb + i] * qw * c->theta[r][ocb + j];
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

void rac_mmfr_estimator(rac_controller *c, const rac_real *u)
{
    const rac_design *d = c->design;
    const uint16_t p = c->p;
    const uint16_t pq = (uint16_t)(c->p * c->q);
    const uint16_t mw = (uint16_t)(RAC_M * (c->q - 1u));
    const uint16_t ow = (uint16_t)(pq + RAC_M);
    rac_real err[RAC_P_MAX * RAC_Q_MAX] = {0};
    rac_real nxt[RAC_P_MAX * RAC_Q_MAX];
    for (uint16_t i = 0u; i < pq; ++i) {
        err[i] = c->Y[i] - c->Yhat[i];
    }
    for (uint16_t r = 0u; r < p; ++r) {
        rac_real s = row_dot(c->theta[r], c->Yhat, 0u, pq) + row_dot(c->theta[r], c->W, ow, mw) +
                     row_dot(c->theta[r], u, pq, RAC_M);
        for (uint16_t i = 0u; i < pq; ++i) {
            s += (c->theta[r][i] - d->theta0[r][i]) * err[i];
        }
        nxt[r] = s;
    }
    for (uint16_t i = p; i < pq; ++i) {
        nxt[i] = c->Yhat[i - p];
    }
    for (uint16_t i = 0u; i < pq; ++i) {
        rac_real s = nxt[i];
        for (uint16_t j = 0u; j < pq; ++j) {
            s += d->L0[i][j] * err[j];
        }
        c->Yhat[i] = s;
    }
}
