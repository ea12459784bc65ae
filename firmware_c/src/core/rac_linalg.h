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
/* The two halves of rac_chol_solve, for a caller that spreads a solve over two control
   steps: the factor (lower triangle of a overwritten, strict upper triangle untouched;
   O(n^3/6), the same checks) and the substitutions with it (O(n^2 nrhs)). */
rac_status rac_chol_factor(rac_real *a, uint16_t n, uint16_t lda, rac_real min_pivot_rel);
rac_status rac_chol_subst(const rac_real *a, uint16_t n, uint16_t lda, rac_real *b,
                          uint16_t nrhs, uint16_t ldb);

/*
 * Least squares min ||A X - B|| by Givens rotations, one row of [A | B] at a time (the
 * square-root information form): the caller owns R (n x n, upper triangle used, leading
 * dimension ldr) and Z (n x nrhs, leading dimension ldz), zeroed by rac_qr_reset;
 * rac_qr_add_row rotates the row a (n values) with right-hand side b (nrhs values) into them,
 * overwriting a and b; rac_qr_solve overwrites Z by X.
 * Why, beside Cholesky: the same solution as the normal equations A'A X = A'B in exact
 * arithmetic, but it works on A, so rounding sees cond(A) and not cond(A)^2 (the MPE's
 * closed-loop window, where Phi Phi' is close to singular). No memory beyond R and Z, rows in
 * any number and order.
 * Conditioning check: min |R_ii| below min_diag_rel * max |R_ii| (an estimate of 1/cond(A))
 * is RAC_E_SINGULAR, and X is not formed.
 * O(3 n^2 + 4 n nrhs) flops per row (n square roots), O(n^2 nrhs / 2) for the solve.
 */
void rac_qr_reset(rac_real *r, uint16_t n, uint16_t ldr, rac_real *z, uint16_t nrhs,
                  uint16_t ldz);
/* RAC_E_NONFINITE (R and Z untouched) when a or b holds a NaN or an infinity. */
rac_status rac_qr_add_row(rac_real *r, uint16_t n, uint16_t ldr, rac_real *z, uint16_t nrhs,
                          uint16_t ldz, rac_real *a, rac_real *b);
rac_status rac_qr_solve(const rac_real *r, uint16_t n, uint16_t ldr, rac_real *z, uint16_t nrhs,
                        uint16_t ldz, rac_real min_diag_rel);

/* y = M x (+ y if accumulate); M is rows x cols with leading dimension ld. */
void rac_matvec(const rac_real *m, uint16_t rows, uint16_t cols, uint16_t ld,
                const rac_real *x, rac_real *y, bool accumulate);

/* true when every one of the n values is finite */
bool rac_all_finite(const rac_real *x, uint16_t n);

#endif
