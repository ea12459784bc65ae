/* One plant sample in C: PlantDynamics.step's sub-step loop (plant_server/dynamics.py), and
 * (ABI 2) the sample's input from the commands in degrees (plant_kernel_sample) and the
 * sensors (plant_kernel_sense), the same arithmetic in the same order, so that a seeded
 * run's time series is bit for bit the numpy path's.  Why C: the loop is 16 sub-steps of a
 * 15-state system, about 10 numpy calls each, and numpy's per-call overhead (about 1 us) was
 * most of a lockstep sample's plant time (issue 20); the arithmetic itself is a few hundred
 * nanoseconds.  plant_server/kernel/plant_exchange.c's blocks of samples call the sample and
 * the sensors through pointers to them.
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
#include <stddef.h>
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
    /* ABI 2: the sample's input (plant_kernel_sample) and the sensors (plant_kernel_sense) */
    const double *gam_u;           /* nz x m, row stride gam_u_ld (a view of ZOH's gamma) */
    int64_t gam_u_ld;
    const double *gam_g;           /* nz, stride gam_g_inc; NULL: the case has no gust input */
    int64_t gam_g_inc;
    const double *pos_lo;          /* m: -position limit (rad) */
    const double *c;               /* n_out x nz, C order: the sensor outputs of z */
    int64_t n_out;
    const double *d_gust;          /* n_out, or NULL: the gust's direct feedthrough */
    const double *bias;            /* n_out */
    const double *noise_std;       /* n_out */
    const double *q_safe;          /* n_out: the quantum, 1 where there is none */
    const double *q;               /* n_out: the quantum, 0 where there is none */
    const int64_t *q_on;           /* n_out: 1 where the sensor is quantised */
    int64_t noise;                 /* 1: sensor noise on */
    double *u_scratch;             /* m */
    double *gu_scratch;            /* nz */
};

int plant_kernel_abi(void);
int plant_kernel_abi(void) { return 2; }

/* numpy's A @ x for C-contiguous A (rows x cols) and contiguous x: y = A x */
static void matvec(const struct plant_kernel *k, const double *a, int64_t rows, int64_t cols,
                   const double *x, double *y)
{
    k->dgemv(CBLAS_ROW_MAJOR, CBLAS_NO_TRANS, rows, cols, 1.0, a, cols, x, 1, 0.0, y, 1);
}

/* the same for a row-strided view (numpy passes its row stride as lda) */
static void matvec_ld(const struct plant_kernel *k, const double *a, int64_t rows,
                      int64_t cols, int64_t ld, const double *x, double *y)
{
    k->dgemv(CBLAS_ROW_MAJOR, CBLAS_NO_TRANS, rows, cols, 1.0, a, ld, x, 1, 0.0, y, 1);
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

/* One sample of PlantDynamics.step (plant_server/dynamics.py), from the surface commands in
 * degrees: u = u_deg * DEG, clipped to the position limits (limits), gu = gam_u @ u, plus
 * gam_g * gust where the held gust is not 0, then the sub-steps.  Complexity: nz*m, then
 * plant_kernel_step's. */
void plant_kernel_sample(const struct plant_kernel *k, double *z, const double *u_deg,
                         double deg, double gust_held, int64_t n_sub, int limits);
void plant_kernel_sample(const struct plant_kernel *k, double *z, const double *u_deg,
                         double deg, double gust_held, int64_t n_sub, int limits)
{
    double *u = k->u_scratch, *gu = k->gu_scratch;
    for (int64_t i = 0; i < k->m; ++i) {
        u[i] = u_deg[i] * deg;
        if (limits)                      /* np.minimum(np.maximum(u, -lim), lim) */
            u[i] = np_minimum(np_maximum(u[i], k->pos_lo[i]), k->pos_lim[i]);
    }
    matvec_ld(k, k->gam_u, k->nz, k->m, k->gam_u_ld, u, gu);
    if (gust_held != 0.0 && k->gam_g != NULL) {   /* Python's `if gust_held:` (NaN is true) */
        for (int64_t i = 0; i < k->nz; ++i)
            gu[i] = gu[i] + k->gam_g[i * k->gam_g_inc] * gust_held;
    }
    plant_kernel_step(k, z, gu, n_sub, limits);
}

/* PlantDynamics.sense, then the fuselage sensors a case without rigid-body states does not
 * have (plant_server/server.py): out[0 .. n_out) the case's sensors, y = c z (+ d_gust *
 * gust where held) + bias (+ noise * std), rint(y / q_safe) * q where quantised;
 * out[n_out .. n_out + n_fus) the fuselage noise: x = d * 0.01 / 0.005, rint(x) * 0.005,
 * or 0 with the sign of x (Python's round(x), an int, times 0.005).  `noise` holds the
 * sample's normal draws in the order the Python path takes them: the case's sensors' (if
 * noise is on), then the fuselage's. */
void plant_kernel_sense(const struct plant_kernel *k, const double *z, double gust_held,
                        const double *noise, int64_t n_fus, double *out);
void plant_kernel_sense(const struct plant_kernel *k, const double *z, double gust_held,
                        const double *noise, int64_t n_fus, double *out)
{
    const int64_t n_out = k->n_out;
    matvec(k, k->c, n_out, k->nz, z, out);
    if (k->d_gust != NULL && gust_held != 0.0) {
        for (int64_t i = 0; i < n_out; ++i)
            out[i] = out[i] + k->d_gust[i] * gust_held;
    }
    for (int64_t i = 0; i < n_out; ++i)
        out[i] = out[i] + k->bias[i];
    if (k->noise) {
        for (int64_t i = 0; i < n_out; ++i)
            out[i] = out[i] + noise[i] * k->noise_std[i];
        noise += n_out;
    }
    for (int64_t i = 0; i < n_out; ++i) {
        if (k->q_on[i])
            out[i] = rint(out[i] / k->q_safe[i]) * k->q[i];
    }
    for (int64_t j = 0; j < n_fus; ++j) {
        const double x = noise[j] * 0.01 / 0.005;
        const double r = rint(x);
        out[n_out + j] = (r != 0.0) ? r * 0.005 : copysign(0.0, x);
    }
}
