#include "rac_linalg.h"

#include <math.h>
#include <stddef.h>

rac_status rac_chol_factor(rac_real *a, uint16_t n, uint16_t lda, rac_real min_pivot_rel)
{
    if (a == NULL || n == 0u || lda < n) {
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
    /* Cholesky-Banachiewicz: lower factor L in the lower triangle of a (the strict upper
       triangle is neither read nor written). Row pointers and one reciprocal per pivot: this
       is the controller step's largest cost (docs/firmware.md). */
    for (uint16_t j = 0u; j < n; ++j) {
        rac_real *aj = &a[(size_t)j * lda];
        rac_real s = aj[j];
        for (uint16_t k = 0u; k < j; ++k) {
            s -= aj[k] * aj[k];
        }
        if (!(s > floor_pivot)) {
            return RAC_E_SINGULAR;
        }
        const rac_real ljj = RAC_SQRT(s);
        aj[j] = ljj;
        const rac_real inv = (rac_real)1 / ljj;
        for (uint16_t i = (uint16_t)(j + 1u); i < n; ++i) {
            rac_real *ai = &a[(size_t)i * lda];
            rac_real t = ai[j];
            for (uint16_t k = 0u; k < j; ++k) {
                t -= ai[k] * aj[k];
            }
            ai[j] = t * inv;
        }
    }
    return RAC_OK;
}

rac_status rac_chol_subst(const rac_real *a, uint16_t n, uint16_t lda, rac_real *b,
                          uint16_t nrhs, uint16_t ldb)
{
    if (a == NULL || b == NULL || n == 0u || lda < n || ldb < nrhs) {
        return RAC_E_ARG;
    }
    /* forward L z = b, backward L^T x = z; right-hand sides two at a time in registers (the
       MPE solves p = 2 or 4 of them; this half of the solve runs in its own control step) */
    uint16_t c = 0u;
    for (; (uint16_t)(c + 1u) < nrhs; c = (uint16_t)(c + 2u)) {
        for (uint16_t i = 0u; i < n; ++i) {
            const rac_real *ai = &a[(size_t)i * lda];
            const rac_real *bk = &b[c];
            rac_real t0 = b[(size_t)i * ldb + c];
            rac_real t1 = b[(size_t)i * ldb + c + 1u];
            for (uint16_t k = 0u; k < i; ++k, bk += ldb) {
                t0 -= ai[k] * bk[0];
                t1 -= ai[k] * bk[1];
            }
            const rac_real inv = (rac_real)1 / ai[i];
            b[(size_t)i * ldb + c] = t0 * inv;
            b[(size_t)i * ldb + c + 1u] = t1 * inv;
        }
        for (uint16_t ii = n; ii > 0u; --ii) {
            const uint16_t i = (uint16_t)(ii - 1u);
            const rac_real *lk = &a[(size_t)(i + 1u) * lda + i];
            const rac_real *bk = &b[(size_t)(i + 1u) * ldb + c];
            rac_real t0 = b[(size_t)i * ldb + c];
            rac_real t1 = b[(size_t)i * ldb + c + 1u];
            for (uint16_t k = (uint16_t)(i + 1u); k < n; ++k, lk += lda, bk += ldb) {
                t0 -= *lk * bk[0];
                t1 -= *lk * bk[1];
            }
            const rac_real inv = (rac_real)1 / a[(size_t)i * lda + i];
            b[(size_t)i * ldb + c] = t0 * inv;
            b[(size_t)i * ldb + c + 1u] = t1 * inv;
        }
    }
    if (c < nrhs) { /* an odd last one */
        for (uint16_t i = 0u; i < n; ++i) {
            const rac_real *ai = &a[(size_t)i * lda];
            const rac_real *bk = &b[c];
            rac_real t = b[(size_t)i * ldb + c];
            for (uint16_t k = 0u; k < i; ++k, bk += ldb) {
                t -= ai[k] * *bk;
            }
            b[(size_t)i * ldb + c] = t * ((rac_real)1 / ai[i]);
        }
        for (uint16_t ii = n; ii > 0u; --ii) {
            const uint16_t i = (uint16_t)(ii - 1u);
            const rac_real *lk = &a[(size_t)(i + 1u) * lda + i];
            const rac_real *bk = &b[(size_t)(i + 1u) * ldb + c];
            rac_real t = b[(size_t)i * ldb + c];
            for (uint16_t k = (uint16_t)(i + 1u); k < n; ++k, lk += lda, bk += ldb) {
                t -= *lk * *bk;
            }
            b[(size_t)i * ldb + c] = t * ((rac_real)1 / a[(size_t)i * lda + i]);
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

rac_status rac_chol_solve(rac_real *a, uint16_t n, uint16_t lda, rac_real *b, uint16_t nrhs,
                          uint16_t ldb, rac_real min_pivot_rel)
{
    if (a == NULL || b == NULL || n == 0u || lda < n || ldb < nrhs) {
        return RAC_E_ARG;
    }
    const rac_status st = rac_chol_factor(a, n, lda, min_pivot_rel);
    return (st != RAC_OK) ? st : rac_chol_subst(a, n, lda, b, nrhs, ldb);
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
        rac_real *rj = &r[(size_t)j * ldr];
        rac_real *zj = &z[(size_t)j * ldz];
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
