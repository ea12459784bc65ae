/* One plant sample in C: PlantDynamics.step's sub-step loop (plant_server/dynamics.py), the
 * same arithmetic in the same order, so that a seeded run's time series is bit for bit the
 * numpy path's.  Why C: the loop is 16 sub-steps of a 15-state system, about 10 numpy calls
 * each, and numpy's per-call overhead (about 1 us) was most of a lockstep sample's plant time
 * (issue 20); the arithmetic itself is a few hundred nanoseconds.
 *
 * Bit for bit, because:
 * - the two matrix-vector products are numpy's own: the caller passes the cblas_dgemv numpy's
 *   matmul calls (the OpenBLAS numpy ships; same library, same kernel for this CPU) with the
 *   arguments numpy passes it for a C-contiguous matrix times a vector; plant_server/
 *   plant_kernel.py checks the result against numpy at load time and refuses the kernel if
 *   one bit differs;
 * - everything else is element-wise and written as numpy/Python evaluate it: left to right,
 *   no fused multiply-add (built with -ffp-contract=off), NaN propagated as np.maximum and
 *   np.minimum propagate it, Python's min(a, b) returning a unless b < a.
 *
 * No allocation: the caller owns every buffer (struct plant_kernel); scratch is the caller's
 * too.  Complexity per call: n_sub * (nz^2 + nz*nm + nz) multiply-adds.
 */
#include <math.h>
#include <stdint.h>

/* cblas_dgemv of an ILP64 OpenBLAS (numpy's scipy_openblas64_): 64-bit integer arguments */
typedef void (*dgemv_fn)(int order, int trans, int64_t m, int64_t n, double alpha,
                         const double *a, int64_t lda, const double *x, int64_t incx,
                         double beta, double *y, int64_t incy);

enum { CBLAS_ROW_MAJOR = 101, CBLAS_NO_TRANS = 111 };

struct friction_law {
    int64_t mode;    /* modal force index */
    int64_t vi;      /* index of its modal velocity in z */
    double k;        /* (8/3) zeta_ref / (omega a_ref^2), as Python evaluates it */
    double cap;      /* 2 FRICTION_ZETA_MAX omega */
    double b;        /* gam_f[vi, mode] */
};

struct plant_kernel {
    dgemv_fn dgemv;
    int64_t nz, n, m, nm;          /* states; ASE states; surfaces; structural modes */
    const double *phi;             /* nz x nz, C order */
    const double *gam_f;           /* nz x nm, C order */
    const double *pos_lim;         /* m */
    const double *rate_lo;         /* m: -rate limit */
    const double *rate_hi;         /* m */
    const struct friction_law *laws;
    int64_t n_laws;
    const int64_t *stuck_index;    /* surfaces held, and where (rad) */
    const double *stuck_pos;
    int64_t n_stuck;
    double *scratch;               /* nz + nz + nm doubles */
};

int plant_kernel_abi(void);
int plant_kernel_abi(void) { return 1; }

/* numpy's A @ x for C-contiguous A (rows x cols) and contiguous x: y = A x */
static void matvec(const struct plant_kernel *k, const double *a, int64_t rows, int64_t cols,
                   const double *x, double *y)
{
    k->dgemv(CBLAS_ROW_MAJOR, CBLAS_NO_TRANS, rows, cols, 1.0, a, cols, x, 1, 0.0, y, 1);
}

static double np_maximum(double a, double b) { return (isnan(a) || a >= b) ? a : b; }
static double np_minimum(double a, double b) { return (isnan(a) || a <= b) ? a : b; }

void plant_kernel_step(const struct plant_kernel *k, double *z, const double *gu,
                       int64_t n_sub, int limits);
void plant_kernel_step(const struct plant_kernel *k, double *z, const double *gu,
                       int64_t n_sub, int limits)
{
    const int64_t nz = k->nz, n = k->n, m = k->m, nm = k->nm;
    double *y = k->scratch;          /* phi @ z, then gam_f @ f */
    double *f = y + nz + nz;         /* friction forces */
    for (int64_t s = 0; s < n_sub; ++s) {
        matvec(k, k->phi, nz, nz, z, y);                    /* z = phi @ z + gu */
        for (int64_t i = 0; i < nz; ++i)
            z[i] = y[i] + gu[i];
        if (k->n_laws > 0) {                                 /* z = z + gam_f @ f(z) */
            for (int64_t i = 0; i < nm; ++i)
                f[i] = 0.0;
            for (int64_t j = 0; j < k->n_laws; ++j) {
                const struct friction_law *fr = &k->laws[j];
                const double v = z[fr->vi];
                const double kvv = fr->k * v * v;
                const double c = (fr->cap < kvv) ? fr->cap : kvv;   /* min(kvv, cap) */
                f[fr->mode] = f[fr->mode] - c * v / (1.0 + fr->b * c);
            }
            double *g = y + nz;
            matvec(k, k->gam_f, nz, nm, f, g);
            for (int64_t i = 0; i < nz; ++i)
                z[i] = z[i] + g[i];
        }
        if (limits) {
            double *pos = z + n, *rate = z + n + m;
            for (int64_t i = 0; i < m; ++i)
                rate[i] = np_minimum(np_maximum(rate[i], k->rate_lo[i]), k->rate_hi[i]);
            for (int64_t i = 0; i < m; ++i) {
                if (fabs(pos[i]) > k->pos_lim[i]) {          /* np.sign(pos) * lim */
                    pos[i] = (pos[i] > 0.0) ? k->pos_lim[i] : -k->pos_lim[i];
                    rate[i] = 0.0;
                }
            }
        }
        for (int64_t j = 0; j < k->n_stuck; ++j) {
            z[n + k->stuck_index[j]] = k->stuck_pos[j];
            z[n + m + k->stuck_index[j]] = 0.0;
        }
    }
}
