/*
 * rac_linalg.h - the dense linear algebra the controller needs, on caller-owned
 * row-major buffers with explicit leading dimensions. No allocation, no recursion.
 */
#ifndef RAC_LINALG_H
#define RAC_LINALG_H

#include <math.h>
#include <stdint.h>

#include "rac/rac_types.h"

/* libm in the precision of rac_real: a (double) cast around sqrt/exp/fabs would make the
   float build (RAC_USE_FLOAT, Cortex-M4F: single-precision FPU only) call the double
   functions through soft-float helpers. The double build calls exactly what it did. */
#ifdef RAC_USE_FLOAT
#define RAC_SQRT(x) sqrtf(x)
#define RAC_EXP(x) expf(x)
#define RAC_FABS(x) fabsf(x)
#else
#define RAC_SQRT(x) sqrt(x)
#define RAC_EXP(x) exp(x)
#define RAC_FABS(x) fabs(x)
#endif

/*
 * Solve A X = B for symmetric positive definite A (n x n, leading dimension lda) by
 * Cholesky; A is overwritten by its factor, B (n x nrhs, leading dimension ldb) by X.
 * Conditioning check: a pivot below min_pivot_rel * max(diag A) is RAC_E_SINGULAR.
 * O(n^3/6 + n^2 nrhs) flops.
 */
rac_status rac_chol_solve(rac_real *a, uint16_t n, uint16_t lda, rac_real *b, uint16_t nrhs,
                          uint16_t ldb, rac_real min_pivot_rel);

/* y = M x (+ y if accumulate); M is rows x cols with leading dimension ld. */
void rac_matvec(const rac_real *m, uint16_t rows, uint16_t cols, uint16_t ld,
                const rac_real *x, rac_real *y, bool accumulate);

/* true when every one of the n values is finite */
bool rac_all_finite(const rac_real *x, uint16_t n);

#endif
