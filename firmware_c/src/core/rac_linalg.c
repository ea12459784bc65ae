#include "rac_linalg.h"

#include <math.h>
#include <stddef.h>

rac_status rac_chol_solve(rac_real *a, uint16_t n, uint16_t lda, rac_real *b, uint16_t nrhs,
                          uint16_t ldb, rac_real min_pivot_rel)
{
    if (a == NULL || b == NULL || n == 0u || lda < n || ldb < nrhs) {
        return RAC_E_ARG;
    }
    rac_real dmax = (rac_real)0;
    for (uint16_t i = 0u; i < n; ++i) {
        const rac_real d = a[(uint32_t)i * lda + i];
        if (!isfinite(d)) {
            return RAC_E_NONFINITE;
        }
        if (d > dmax) {
            dmax = d;
        }
    }
    if (!(dmax > (rac_real)0)) {
        return RAC_E_SINGULAR;
    }
    const rac_real floor_pivot = min_pivot_rel * dmax;
    /* Cholesky-Banachiewicz: lower factor L in the lower triangle of a. */
    for (uint16_t j = 0u; j < n; ++j) {
        rac_real s = a[(uint32_t)j * lda + j];
        for (uint16_t k = 0u; k < j; ++k) {
            const rac_real l = a[(uint32_t)j * lda + k];
            s -= l * l;
        }
        if (!(s > floor_pivot)) {
            return RAC_E_SINGULAR;
        }
        const rac_real ljj = RAC_SQRT(s);
        a[(uint32_t)j * lda + j] = ljj;
        for (uint16_t i = (uint16_t)(j + 1u); i < n; ++i) {
            rac_real t = a[(uint32_t)i * lda + j];
            for (uint16_t k = 0u; k < j; ++k) {
                t -= a[(uint32_t)i * lda + k] * a[(uint32_t)j * lda + k];
            }
            a[(uint32_t)i * lda + j] = t / ljj;
        }
    }
    for (uint16_t c = 0u; c < nrhs; ++c) {
        /* forward: L z = b */
        for (uint16_t i = 0u; i < n; ++i) {
            rac_real t = b[(uint32_t)i * ldb + c];
            for (uint16_t k = 0u; k < i; ++k) {
                t -= a[(uint32_t)i * lda + k] * b[(uint32_t)k * ldb + c];
            }
            b[(uint32_t)i * ldb + c] = t / a[(uint32_t)i * lda + i];
        }
        /* backward: L^T x = z */
        for (uint16_t ii = n; ii > 0u; --ii) {
            const uint16_t i = (uint16_t)(ii - 1u);
            rac_real t = b[(uint32_t)i * ldb + c];
            for (uint16_t k = (uint16_t)(i + 1u); k < n; ++k) {
                t -= a[(uint32_t)k * lda + i] * b[(uint32_t)k * ldb + c];
            }
            b[(uint32_t)i * ldb + c] = t / a[(uint32_t)i * lda + i];
        }
    }
    /* every entry of X, not just the first: a NaN anywhere must not come back RAC_OK */
    for (uint16_t i = 0u; i < n; ++i) {
        if (!rac_all_finite(&b[(size_t)i * ldb], nrhs)) {
            return RAC_E_NONFINITE;
        }
    }
    return RAC_OK;
}

void rac_matvec(const rac_real *m, uint16_t rows, uint16_t cols, uint16_t ld,
                const rac_real *x, rac_real *y, bool accumulate)
{
    for (uint16_t i = 0u; i < rows; ++i) {
        rac_real s = accumulate ? y[i] : (rac_real)0;
        for (uint16_t j = 0u; j < cols; ++j) {
            s += m[(uint32_t)i * ld + j] * x[j];
        }
        y[i] = s;
    }
}

bool rac_all_finite(const rac_real *x, uint16_t n)
{
    for (uint16_t i = 0u; i < n; ++i) {
        if (!isfinite(x[i])) {
            return false;
        }
    }
    return true;
}

void rac_qr_reset(rac_real *r, uint16_t n, uint16_t ldr, rac_real *z, uint16_t nrhs,
                  uint16_t ldz)
{
    if (r == NULL || z == NULL || ldr < n || ldz < nrhs) {
        return;
    }
    for (uint16_t i = 0u; i < n; ++i) {
        for (uint16_t j = 0u; j < n; ++j) {
            r[(uint32_t)i * ldr + j] = (rac_real)0;
        }
        for (uint16_t k = 0u; k < nrhs; ++k) {
            z[(uint32_t)i * ldz + k] = (rac_real)0;
        }
    }
}

rac_status rac_qr_add_row(rac_real *r, uint16_t n, uint16_t ldr, rac_real *z, uint16_t nrhs,
                          uint16_t ldz, rac_real *a, rac_real *b)
{
    if (r == NULL || z == NULL || a == NULL || (b == NULL && nrhs > 0u) || n == 0u || ldr < n ||
        ldz < nrhs) {
        return RAC_E_ARG;
    }
    if (!rac_all_finite(a, n) || (nrhs > 0u && !rac_all_finite(b, nrhs))) {
        return RAC_E_NONFINITE;
    }
    for (uint16_t j = 0u; j < n; ++j) {
        if (a[j] == (rac_real)0) {
            continue; /* nothing to rotate away in this column */
        }
        rac_real *rj = &r[(uint32_t)j * ldr];
        rac_real *zj = &z[(uint32_t)j * ldz];
        const rac_real h = RAC_SQRT(rj[j] * rj[j] + a[j] * a[j]);
        const rac_real c = rj[j] / h;
        const rac_real s = a[j] / h;
        rj[j] = h;
        a[j] = (rac_real)0;
        for (uint16_t k = (uint16_t)(j + 1u); k < n; ++k) {
            const rac_real t = rj[k];
            rj[k] = c * t + s * a[k];
            a[k] = c * a[k] - s * t;
        }
        for (uint16_t k = 0u; k < nrhs; ++k) {
            const rac_real t = zj[k];
            zj[k] = c * t + s * b[k];
            b[k] = c * b[k] - s * t;
        }
    }
    return RAC_OK;
}

rac_status rac_qr_solve(const rac_real *r, uint16_t n, uint16_t ldr, rac_real *z, uint16_t nrhs,
                        uint16_t ldz, rac_real min_diag_rel)
{
    if (r == NULL || z == NULL || n == 0u || ldr < n || ldz < nrhs) {
        return RAC_E_ARG;
    }
    rac_real dmax = (rac_real)0;
    rac_real dmin = (rac_real)0;
    for (uint16_t i = 0u; i < n; ++i) {
        const rac_real d = RAC_FABS(r[(uint32_t)i * ldr + i]);
        if (!isfinite(d)) {
            return RAC_E_NONFINITE;
        }
        dmax = (i == 0u || d > dmax) ? d : dmax;
        dmin = (i == 0u || d < dmin) ? d : dmin;
    }
    if (!(dmax > (rac_real)0) || !(dmin >= min_diag_rel * dmax)) {
        return RAC_E_SINGULAR;
    }
    for (uint16_t k = 0u; k < nrhs; ++k) {
        for (uint16_t ii = n; ii > 0u; --ii) {
            const uint16_t i = (uint16_t)(ii - 1u);
            rac_real s = z[(uint32_t)i * ldz + k];
            for (uint16_t j = (uint16_t)(i + 1u); j < n; ++j) {
                s -= r[(uint32_t)i * ldr + j] * z[(uint32_t)j * ldz + k];
            }
            z[(uint32_t)i * ldz + k] = s / r[(uint32_t)i * ldr + i];
        }
    }
    for (uint16_t i = 0u; i < n; ++i) {
        for (uint16_t k = 0u; k < nrhs; ++k) {
            if (!isfinite(z[(uint32_t)i * ldz + k])) {
                return RAC_E_NONFINITE;
            }
        }
    }
    return RAC_OK;
}
