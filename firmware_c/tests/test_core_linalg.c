/*
 * test_core_linalg.c - the core's dense linear algebra (src/core/rac_linalg.h): Cholesky
 * solve residuals and known solutions, leading dimensions, singular / non-finite
 * detection, argument checks; the Givens QR least squares (exact and against the normal
 * equations, rank deficiency, bad rows, arguments); matvec with and without accumulation;
 * rac_all_finite.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "rac_linalg.h"
#include "test_util.h"

#define N 6u
#define LDA 8u  /* padded rows: the solver must honour lda, not assume lda == n */
#define NRHS 3u
#define LDB 5u

/* Deterministic pseudo-random numbers in [-1, 1) (LCG; no libc rand state). */
static uint32_t g_seed = 12345u;
static double urand(void)
{
    g_seed = g_seed * 1664525u + 1013904223u;
    return (double)(g_seed >> 8) / (double)(1u << 24) * 2.0 - 1.0;
}

/* A = M M^T + shift I: symmetric positive definite for shift > 0. */
static void make_spd(rac_real a[N][LDA], double shift)
{
    double m[N][N];
    for (unsigned i = 0; i < N; ++i) {
        for (unsigned j = 0; j < N; ++j) {
            m[i][j] = urand();
        }
    }
    for (unsigned i = 0; i < N; ++i) {
        for (unsigned j = 0; j < LDA; ++j) {
            a[i][j] = (rac_real)-999.0; /* padding must never be read into the result */
        }
        for (unsigned j = 0; j < N; ++j) {
            double s = (i == j) ? shift : 0.0;
            for (unsigned k = 0; k < N; ++k) {
                s += m[i][k] * m[j][k];
            }
            a[i][j] = (rac_real)s;
        }
    }
}

static void test_solve_known_solution(void)
{
    rac_real a[N][LDA];
    rac_real a0[N][LDA];
    rac_real x_true[N][NRHS];
    rac_real b[N][LDB];
    make_spd(a, 0.5);
    memcpy(a0, a, sizeof a);
    for (unsigned i = 0; i < N; ++i) {
        for (unsigned c = 0; c < NRHS; ++c) {
            x_true[i][c] = (rac_real)urand();
        }
    }
    for (unsigned i = 0; i < N; ++i) {
        for (unsigned c = 0; c < LDB; ++c) {
            b[i][c] = (rac_real)777.0; /* columns >= nrhs are padding, must stay untouched */
        }
        for (unsigned c = 0; c < NRHS; ++c) {
            double s = 0.0;
            for (unsigned k = 0; k < N; ++k) {
                s += (double)a0[i][k] * (double)x_true[k][c];
            }
            b[i][c] = (rac_real)s;
        }
    }
    rac_real b0[N][LDB];
    memcpy(b0, b, sizeof b);

    CHECK(rac_chol_solve(&a[0][0], N, LDA, &b[0][0], NRHS, LDB, (rac_real)1e-12) == RAC_OK);
    double max_err = 0.0;
    double max_resid = 0.0;
    for (unsigned c = 0; c < NRHS; ++c) {
        for (unsigned i = 0; i < N; ++i) {
            max_err = fmax(max_err, fabs((double)b[i][c] - (double)x_true[i][c]));
            double r = -(double)b0[i][c];
            for (unsigned k = 0; k < N; ++k) {
                r += (double)a0[i][k] * (double)b[k][c];
            }
            max_resid = fmax(max_resid, fabs(r));
        }
    }
    CHECK(max_err < 1e-10);
    CHECK(max_resid < 1e-12);
    for (unsigned i = 0; i < N; ++i) {
        CHECK(b[i][NRHS] == (rac_real)777.0 && b[i][LDB - 1u] == (rac_real)777.0);
        CHECK(a[i][LDA - 1u] == (rac_real)-999.0);
    }
    /* A holds its lower Cholesky factor: L L^T reproduces A */
    double max_fact = 0.0;
    for (unsigned i = 0; i < N; ++i) {
        for (unsigned j = 0; j <= i; ++j) {
            double s = 0.0;
            for (unsigned k = 0; k <= j; ++k) {
                s += (double)a[i][k] * (double)a[j][k];
            }
            max_fact = fmax(max_fact, fabs(s - (double)a0[i][j]));
        }
        CHECK(a[i][i] > (rac_real)0);
    }
    CHECK(max_fact < 1e-12);
}

static void test_solve_small_exact(void)
{
    /* [4 2; 2 3] x = [2; 1]  ->  x = [0.5; 0] */
    rac_real a[2][2] = {{4, 2}, {2, 3}};
    rac_real b[2] = {2, 1};
    CHECK(rac_chol_solve(&a[0][0], 2u, 2u, b, 1u, 1u, (rac_real)1e-12) == RAC_OK);
    CHECK_NEAR(b[0], 0.5, 1e-15);
    CHECK_NEAR(b[1], 0.0, 1e-15);
    CHECK_NEAR(a[0][0], 2.0, 1e-15); /* L = [2 0; 1 sqrt(2)] */
    CHECK_NEAR(a[1][0], 1.0, 1e-15);
    CHECK_NEAR(a[1][1], sqrt(2.0), 1e-15);

    /* 1 x 1 */
    rac_real a1 = 9;
    rac_real b1 = 3;
    CHECK(rac_chol_solve(&a1, 1u, 1u, &b1, 1u, 1u, (rac_real)0) == RAC_OK);
    CHECK_NEAR(b1, 1.0 / 3.0, 1e-15);
}

static void test_singular(void)
{
    /* rank one: second pivot is 0 */
    rac_real a[2][2] = {{1, 1}, {1, 1}};
    rac_real b[2] = {1, 1};
    CHECK(rac_chol_solve(&a[0][0], 2u, 2u, b, 1u, 1u, (rac_real)1e-12) == RAC_E_SINGULAR);

    /* zero and negative diagonals */
    rac_real z[2][2] = {{0, 0}, {0, 0}};
    CHECK(rac_chol_solve(&z[0][0], 2u, 2u, b, 1u, 1u, (rac_real)1e-12) == RAC_E_SINGULAR);
    rac_real neg[2][2] = {{-1, 0}, {0, -2}};
    CHECK(rac_chol_solve(&neg[0][0], 2u, 2u, b, 1u, 1u, (rac_real)1e-12) == RAC_E_SINGULAR);

    /* indefinite: [1 2; 2 1] has eigenvalues 3 and -1 */
    rac_real ind[2][2] = {{1, 2}, {2, 1}};
    CHECK(rac_chol_solve(&ind[0][0], 2u, 2u, b, 1u, 1u, (rac_real)1e-12) == RAC_E_SINGULAR);

    /* positive definite but ill-conditioned beyond the guard: pivot 1e-9 of the max */
    rac_real ill[2][2] = {{1, 0}, {0, 1e-9}};
    rac_real bi[2] = {1, 1};
    CHECK(rac_chol_solve(&ill[0][0], 2u, 2u, bi, 1u, 1u, (rac_real)1e-6) == RAC_E_SINGULAR);
    rac_real ill2[2][2] = {{1, 0}, {0, 1e-9}};
    CHECK(rac_chol_solve(&ill2[0][0], 2u, 2u, bi, 1u, 1u, (rac_real)1e-12) == RAC_OK);
    CHECK_NEAR(bi[1], 1e9, 1e-3);

    /* a nearly dependent 6 x 6 (shift 0, M M^T of rank 6 but add an exact duplicate row) */
    rac_real big[N][LDA];
    make_spd(big, 0.0);
    for (unsigned j = 0; j < N; ++j) {
        big[N - 1u][j] = big[0][j];
        big[j][N - 1u] = big[j][0];
    }
    big[N - 1u][N - 1u] = big[0][0];
    rac_real bb[N][LDB] = {{0}};
    CHECK(rac_chol_solve(&big[0][0], N, LDA, &bb[0][0], 1u, LDB, (rac_real)1e-12) ==
          RAC_E_SINGULAR);
}

static void test_nonfinite(void)
{
    rac_real a[2][2] = {{(rac_real)NAN, 0}, {0, 1}};
    rac_real b[2] = {1, 1};
    CHECK(rac_chol_solve(&a[0][0], 2u, 2u, b, 1u, 1u, (rac_real)1e-12) == RAC_E_NONFINITE);
    rac_real ai[2][2] = {{1, 0}, {0, (rac_real)INFINITY}};
    CHECK(rac_chol_solve(&ai[0][0], 2u, 2u, b, 1u, 1u, (rac_real)1e-12) == RAC_E_NONFINITE);
    /* a NaN right-hand side in the first entry comes back as RAC_E_NONFINITE */
    rac_real a2[2][2] = {{2, 0}, {0, 2}};
    rac_real bn[2] = {(rac_real)NAN, 1};
    CHECK(rac_chol_solve(&a2[0][0], 2u, 2u, bn, 1u, 1u, (rac_real)1e-12) == RAC_E_NONFINITE);
    /* ... and in any other entry too (the solve used to check the first one only) */
    rac_real a4[2][2] = {{2, 0}, {0, 2}};
    rac_real b4[2] = {1, (rac_real)NAN};
    CHECK(rac_chol_solve(&a4[0][0], 2u, 2u, b4, 1u, 1u, (rac_real)1e-12) == RAC_E_NONFINITE);
    /* a NaN below the diagonal poisons the next pivot: not positive definite */
    rac_real a3[2][2] = {{2, 0}, {(rac_real)NAN, 2}};
    rac_real b3[2] = {1, 1};
    CHECK(rac_chol_solve(&a3[0][0], 2u, 2u, b3, 1u, 1u, (rac_real)1e-12) == RAC_E_SINGULAR);
}

static void test_args(void)
{
    rac_real a[2][2] = {{1, 0}, {0, 1}};
    rac_real b[2] = {1, 1};
    CHECK(rac_chol_solve(NULL, 2u, 2u, b, 1u, 1u, (rac_real)0) == RAC_E_ARG);
    CHECK(rac_chol_solve(&a[0][0], 2u, 2u, NULL, 1u, 1u, (rac_real)0) == RAC_E_ARG);
    CHECK(rac_chol_solve(&a[0][0], 0u, 2u, b, 1u, 1u, (rac_real)0) == RAC_E_ARG);
    CHECK(rac_chol_solve(&a[0][0], 2u, 1u, b, 1u, 1u, (rac_real)0) == RAC_E_ARG);   /* lda < n */
    CHECK(rac_chol_solve(&a[0][0], 2u, 2u, b, 2u, 1u, (rac_real)0) == RAC_E_ARG);   /* ldb < nrhs */
    /* nothing was touched by the rejected calls */
    CHECK(a[0][0] == 1 && a[0][1] == 0 && a[1][0] == 0 && a[1][1] == 1 && b[0] == 1 && b[1] == 1);
}

static void test_matvec(void)
{
    /* 2 x 3 inside a leading dimension of 4 */
    const rac_real m[2][4] = {{1, 2, 3, 100}, {-1, 0.5, 2, 100}};
    const rac_real x[3] = {1, -2, 0.5};
    rac_real y[2] = {10, 20};
    rac_matvec(&m[0][0], 2u, 3u, 4u, x, y, false);
    CHECK_NEAR(y[0], 1.0 - 4.0 + 1.5, 1e-15);
    CHECK_NEAR(y[1], -1.0 - 1.0 + 1.0, 1e-15);
    rac_matvec(&m[0][0], 2u, 3u, 4u, x, y, true);
    CHECK_NEAR(y[0], 2.0 * (1.0 - 4.0 + 1.5), 1e-15);
    CHECK_NEAR(y[1], 2.0 * (-1.0 - 1.0 + 1.0), 1e-15);
    /* zero columns: plain product is 0, accumulate keeps y */
    rac_matvec(&m[0][0], 2u, 0u, 4u, x, y, true);
    CHECK_NEAR(y[0], -3.0, 1e-15);
    rac_matvec(&m[0][0], 2u, 0u, 4u, x, y, false);
    CHECK(y[0] == 0 && y[1] == 0);
}

static void test_all_finite(void)
{
    rac_real v[4] = {0, -1e300, 1e-300, 5};
    CHECK(rac_all_finite(v, 4u));
    CHECK(rac_all_finite(v, 0u));
    v[3] = (rac_real)NAN;
    CHECK(!rac_all_finite(v, 4u));
    CHECK(rac_all_finite(v, 3u)); /* only the first n are looked at */
    v[3] = (rac_real)-INFINITY;
    CHECK(!rac_all_finite(v, 4u));
    v[3] = (rac_real)INFINITY;
    CHECK(!rac_all_finite(v, 4u));
}

/* ---- Givens QR least squares ------------------------------------------------------- */

#define QM 20u   /* rows of the tall system */
#define LDR 8u   /* padded: the solver must honour ldr / ldz */
#ifdef RAC_USE_FLOAT
#define QR_TOL 2e-3
#else
#define QR_TOL 1e-10
#endif

static void qr_build(rac_real r[N][LDR], rac_real z[N][LDB], rac_real a[QM][N],
                     rac_real b[QM][NRHS])
{
    for (unsigned i = 0; i < N; ++i) {
        for (unsigned j = 0; j < LDR; ++j) {
            r[i][j] = (rac_real)-999.0; /* padding: never written by reset or rotations */
        }
        for (unsigned j = 0; j < LDB; ++j) {
            z[i][j] = (rac_real)-999.0;
        }
    }
    rac_qr_reset(&r[0][0], N, LDR, &z[0][0], NRHS, LDB);
    for (unsigned k = 0; k < QM; ++k) {
        rac_real row[N];
        rac_real rhs[NRHS];
        memcpy(row, a[k], sizeof row);
        memcpy(rhs, b[k], sizeof rhs);
        CHECK(rac_qr_add_row(&r[0][0], N, LDR, &z[0][0], NRHS, LDB, row, rhs) == RAC_OK);
    }
}

static void test_qr_known_and_normal_equations(void)
{
    rac_real a[QM][N];
    rac_real b[QM][NRHS];
    rac_real x_true[N][NRHS];
    for (unsigned k = 0; k < QM; ++k) {
        for (unsigned j = 0; j < N; ++j) {
            a[k][j] = (rac_real)urand();
        }
    }
    for (unsigned j = 0; j < N; ++j) {
        for (unsigned c = 0; c < NRHS; ++c) {
            x_true[j][c] = (rac_real)urand();
        }
    }
    /* consistent system: the exact solution back */
    for (unsigned k = 0; k < QM; ++k) {
        for (unsigned c = 0; c < NRHS; ++c) {
            double s = 0.0;
            for (unsigned j = 0; j < N; ++j) {
                s += (double)a[k][j] * (double)x_true[j][c];
            }
            b[k][c] = (rac_real)s;
        }
    }
    rac_real r[N][LDR];
    rac_real z[N][LDB];
    qr_build(r, z, a, b);
    CHECK(rac_qr_solve(&r[0][0], N, LDR, &z[0][0], NRHS, LDB, (rac_real)1e-6) == RAC_OK);
    for (unsigned j = 0; j < N; ++j) {
        for (unsigned c = 0; c < NRHS; ++c) {
            CHECK_NEAR(z[j][c], x_true[j][c], QR_TOL);
        }
        CHECK(r[j][N] == (rac_real)-999.0 && z[j][NRHS] == (rac_real)-999.0);
        CHECK(r[j][j] >= (rac_real)0); /* rotations keep the diagonal non-negative */
    }
    /* inconsistent system: the normal equations' solution (Cholesky), to rounding */
    for (unsigned k = 0; k < QM; ++k) {
        for (unsigned c = 0; c < NRHS; ++c) {
            b[k][c] = (rac_real)(b[k][c] + 0.3 * urand());
        }
    }
    qr_build(r, z, a, b);
    CHECK(rac_qr_solve(&r[0][0], N, LDR, &z[0][0], NRHS, LDB, (rac_real)1e-6) == RAC_OK);
    rac_real g[N][LDA];
    rac_real x[N][LDB];
    for (unsigned i = 0; i < N; ++i) {
        for (unsigned j = 0; j < N; ++j) {
            double s = 0.0;
            for (unsigned k = 0; k < QM; ++k) {
                s += (double)a[k][i] * (double)a[k][j];
            }
            g[i][j] = (rac_real)s;
        }
        for (unsigned c = 0; c < NRHS; ++c) {
            double s = 0.0;
            for (unsigned k = 0; k < QM; ++k) {
                s += (double)a[k][i] * (double)b[k][c];
            }
            x[i][c] = (rac_real)s;
        }
    }
    CHECK(rac_chol_solve(&g[0][0], N, LDA, &x[0][0], NRHS, LDB, (rac_real)1e-12) == RAC_OK);
    for (unsigned j = 0; j < N; ++j) {
        for (unsigned c = 0; c < NRHS; ++c) {
            CHECK_NEAR(z[j][c], x[j][c], QR_TOL * 10.0);
        }
    }
}

static void test_qr_rank_and_bad_rows(void)
{
    rac_real a[QM][N];
    rac_real b[QM][NRHS];
    for (unsigned k = 0; k < QM; ++k) {
        for (unsigned j = 0; j < N; ++j) {
            a[k][j] = (rac_real)urand();
        }
        a[k][3] = a[k][1]; /* two equal columns: rank N - 1 */
        for (unsigned c = 0; c < NRHS; ++c) {
            b[k][c] = (rac_real)urand();
        }
    }
    rac_real r[N][LDR];
    rac_real z[N][LDB];
    qr_build(r, z, a, b);
    CHECK(rac_qr_solve(&r[0][0], N, LDR, &z[0][0], NRHS, LDB, (rac_real)1e-6) == RAC_E_SINGULAR);
    /* fewer rows than unknowns: singular too */
    rac_qr_reset(&r[0][0], N, LDR, &z[0][0], NRHS, LDB);
    rac_real row[N] = {1, 2, 3, 4, 5, 6};
    rac_real rhs[NRHS] = {1, 0, 0};
    CHECK(rac_qr_add_row(&r[0][0], N, LDR, &z[0][0], NRHS, LDB, row, rhs) == RAC_OK);
    CHECK(rac_qr_solve(&r[0][0], N, LDR, &z[0][0], NRHS, LDB, (rac_real)1e-6) == RAC_E_SINGULAR);
    /* a non-finite row is refused and leaves R and Z as they were */
    rac_real r0[N][LDR];
    rac_real z0[N][LDB];
    memcpy(r0, r, sizeof r);
    memcpy(z0, z, sizeof z);
    rac_real bad[N] = {1, (rac_real)NAN, 0, 0, 0, 0};
    rac_real bad_rhs[NRHS] = {0, 0, (rac_real)INFINITY};
    CHECK(rac_qr_add_row(&r[0][0], N, LDR, &z[0][0], NRHS, LDB, bad, rhs) == RAC_E_NONFINITE);
    CHECK(rac_qr_add_row(&r[0][0], N, LDR, &z[0][0], NRHS, LDB, row, bad_rhs) == RAC_E_NONFINITE);
    CHECK(memcmp(r0, r, sizeof r) == 0 && memcmp(z0, z, sizeof z) == 0);
    /* arguments */
    CHECK(rac_qr_add_row(NULL, N, LDR, &z[0][0], NRHS, LDB, row, rhs) == RAC_E_ARG);
    CHECK(rac_qr_add_row(&r[0][0], N, (uint16_t)(N - 1u), &z[0][0], NRHS, LDB, row, rhs) ==
          RAC_E_ARG);
    CHECK(rac_qr_add_row(&r[0][0], 0u, LDR, &z[0][0], NRHS, LDB, row, rhs) == RAC_E_ARG);
    CHECK(rac_qr_solve(NULL, N, LDR, &z[0][0], NRHS, LDB, (rac_real)1e-6) == RAC_E_ARG);
    CHECK(rac_qr_solve(&r[0][0], N, LDR, &z[0][0], (uint16_t)(LDB + 1u), LDB, (rac_real)1e-6) ==
          RAC_E_ARG);
    /* a non-finite factor (a caller's corruption) is reported, not solved */
    r[2][2] = (rac_real)NAN;
    CHECK(rac_qr_solve(&r[0][0], N, LDR, &z[0][0], NRHS, LDB, (rac_real)1e-6) == RAC_E_NONFINITE);
    rac_qr_reset(NULL, N, LDR, &z[0][0], NRHS, LDB); /* no-op, no crash */
}

int main(void)
{
    test_solve_known_solution();
    test_solve_small_exact();
    test_singular();
    test_nonfinite();
    test_args();
    test_matvec();
    test_all_finite();
    test_qr_known_and_normal_equations();
    test_qr_rank_and_bad_rows();
    return test_report("test_core_linalg");
}
