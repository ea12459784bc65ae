/*
 * rac_stfa.c - block 5: critical-mode identification (contract in rac_stfa.h, the equations and
 * their derivation in docs/block5_stfa.md).
 *
 * The order of every sum is that of rac/stfa_reference.py, operation for operation, so the
 * double build agrees with the reference to rounding (tests/test_stfa.py compares them).
 */
#include "rac/rac_stfa.h"

#include <math.h>
#include <stddef.h>

/* libm in the precision of rac_real: no double arithmetic in the float build. */
#ifdef RAC_USE_FLOAT
#define STFA_SQRT(x) sqrtf(x)
#define STFA_COS(x) cosf(x)
#define STFA_SIN(x) sinf(x)
#define STFA_ACOS(x) acosf(x)
#else
#define STFA_SQRT(x) sqrt(x)
#define STFA_COS(x) cos(x)
#define STFA_SIN(x) sin(x)
#define STFA_ACOS(x) acos(x)
#endif
#define STFA_PI ((rac_real)3.14159265358979323846)

rac_status rac_sine_freq(const rac_real *y, uint16_t n, uint16_t p, uint16_t ld,
                         const rac_real *noise_var, rac_real *omega)
{
    if (y == NULL || omega == NULL || n < 3u || p == 0u || p > RAC_P_MAX || ld < p) {
        return RAC_E_ARG;
    }
    rac_real num = (rac_real)0;
    rac_real den = (rac_real)0;
    for (uint16_t j = 0u; j < p; ++j) {
        rac_real tsum = (rac_real)0;
        for (uint16_t k = 1u; k + 1u < n; ++k) {
            /* triangular taper t_k = min(k, n-1-k): why, docs/block5_stfa.md (a) */
            const uint16_t back = (uint16_t)(n - 1u - k);
            const rac_real t = (rac_real)(k < back ? k : back);
            const rac_real yk = y[(size_t)k * ld + j];
            const rac_real ynext = y[(size_t)(k + 1u) * ld + j];
            const rac_real yprev = y[(size_t)(k - 1u) * ld + j];
            num += t * (yk * (ynext + yprev));
            den += t * (yk * yk);
            tsum += t;
        }
        /* white noise adds sigma^2 to every y_k^2 of the denominator only */
        den -= tsum * (noise_var != NULL ? noise_var[j] : (rac_real)0);
    }
    if (!isfinite(num) || !isfinite(den)) {
        return RAC_E_NONFINITE;
    }
    if (!(den > (rac_real)0)) {
        return RAC_E_RANGE; /* nothing above the noise */
    }
    const rac_real c = num / ((rac_real)2 * den);
    if (!(c > (rac_real)-1 && c < (rac_real)1)) {
        return RAC_E_RANGE; /* not an oscillation between 0 and Nyquist */
    }
    *omega = STFA_ACOS(c);
    return RAC_OK;
}

rac_status rac_stfa_step(rac_real *x, const rac_real *y, uint16_t n, uint16_t stride,
                         rac_real omega, uint16_t n_window)
{
    if (x == NULL || y == NULL || n == 0u || n > n_window || n_window > RAC_STFA_N_MAX ||
        stride == 0u) {
        return RAC_E_ARG;
    }
    const rac_real c1 = STFA_COS(omega);
    const rac_real s1 = STFA_SIN(omega);
    const rac_real x0 = x[0];
    const rac_real x1 = x[1];
    /* prior R x_hat(k-1): the phasor carried on one sample, now referenced to k+1 */
    const rac_real p0 = c1 * x0 + s1 * x1;
    const rac_real p1 = -s1 * x0 + c1 * x1;
    rac_real a0 = (rac_real)0;
    rac_real a1 = (rac_real)0;
    /* C^l, S^l by one rotation per lag: 4 flops instead of a cos and a sin per lag, and
     * the rounding grows only linearly in l (not like the Chebyshev recurrence near 0) */
    rac_real cl = c1;
    rac_real sl = s1;
    for (uint16_t lag = 1u; lag <= n; ++lag) {
        /* y(k-l+1) - y_hat(k-l+1): the prior's model value at that sample */
        const rac_real r = y[(size_t)(n - lag) * stride] - (cl * p0 - sl * p1);
        a0 += cl * r;
        a1 -= sl * r;
        const rac_real cn = cl * c1 - sl * s1;
        const rac_real sn = sl * c1 + cl * s1;
        cl = cn;
        sl = sn;
    }
    const rac_real g = (rac_real)2 / (rac_real)n_window;
    const rac_real n0 = p0 + g * a0;
    const rac_real n1 = p1 + g * a1;
    if (!isfinite(n0) || !isfinite(n1)) {
        return RAC_E_NONFINITE;
    }
    x[0] = n0;
    x[1] = n1;
    return RAC_OK;
}

rac_status rac_signature(rac_real freq_hz, const rac_real *mags, uint16_t p, rac_real *sig)
{
    if (mags == NULL || sig == NULL || p == 0u || p > RAC_P_MAX) {
        return RAC_E_ARG;
    }
    rac_real ss = (rac_real)0;
    for (uint16_t j = 0u; j < p; ++j) {
        ss += mags[j] * mags[j];
    }
    if (!isfinite(ss) || !isfinite(freq_hz)) {
        return RAC_E_NONFINITE;
    }
    if (!(ss > (rac_real)0)) {
        return RAC_E_RANGE;
    }
    /* unit-norm magnitudes: the disturbance size is not a property of the case */
    const rac_real norm = STFA_SQRT(ss);
    sig[0] = freq_hz;
    for (uint16_t j = 0u; j < p; ++j) {
        sig[1u + j] = mags[j] / norm;
    }
    return RAC_OK;
}

rac_status rac_select(const rac_real *sig, uint16_t sig_len, const rac_real *table,
                      uint16_t n_cases, uint16_t ld, const rac_real *weights,
                      rac_real threshold, rac_select_result *out)
{
    if (sig == NULL || table == NULL || weights == NULL || out == NULL || sig_len < 2u ||
        sig_len > RAC_SIG_MAX || n_cases == 0u || n_cases > (uint16_t)INT16_MAX ||
        ld < sig_len) {
        return RAC_E_ARG;
    }
    if (!isfinite(threshold)) {
        return RAC_E_NONFINITE;
    }
    if (threshold < (rac_real)0) {
        return RAC_E_RANGE;
    }
    for (uint16_t e = 0u; e < sig_len; ++e) {
        if (!isfinite(sig[e]) || !isfinite(weights[e])) {
            return RAC_E_NONFINITE;
        }
        if (weights[e] < (rac_real)0) {
            return RAC_E_RANGE;
        }
    }
    uint16_t best = 0u;
    uint16_t second = 0u;
    rac_real best_r = (rac_real)INFINITY;
    rac_real second_r = (rac_real)INFINITY;
    for (uint16_t i = 0u; i < n_cases; ++i) {
        const rac_real *row = &table[(size_t)i * ld];
        rac_real acc = (rac_real)0;
        for (uint16_t e = 0u; e < sig_len; ++e) {
            if (!isfinite(row[e])) {
                return RAC_E_NONFINITE; /* a corrupt table must not select silently */
            }
            const rac_real d = weights[e] * (sig[e] - row[e]);
            acc += d * d;
        }
        const rac_real r = STFA_SQRT(acc);
        if (r < best_r) {
            second_r = best_r;
            second = best;
            best_r = r;
            best = i;
        } else if (r < second_r) {
            second_r = r;
            second = i;
        }
    }
    out->nearest = best;
    out->index = (int16_t)RAC_SELECT_NO_MATCH;
    if (best_r <= threshold) {
        out->index = (int16_t)best; /* best < n_cases <= INT16_MAX */
    }
    /* no runner-up while second_r is still the start value (one row) */
    out->second = (int16_t)RAC_SELECT_NO_MATCH;
    if (second_r < (rac_real)INFINITY) {
        out->second = (int16_t)second; /* second < n_cases <= INT16_MAX */
    }
    out->residual = best_r;
    out->runner_up = second_r;
    return RAC_OK;
}

static void clear_estimate(rac_stfa *s)
{
    s->valid = false;
    s->omega = (rac_real)0;
    for (uint16_t j = 0u; j < RAC_P_MAX; ++j) {
        s->x[j][0] = (rac_real)0;
        s->x[j][1] = (rac_real)0;
    }
}

rac_status rac_stfa_reset(rac_stfa *s)
{
    if (s == NULL) {
        return RAC_E_ARG;
    }
    for (uint16_t i = 0u; i < 2u * RAC_STFA_N_MAX; ++i) {
        for (uint16_t j = 0u; j < RAC_P_MAX; ++j) {
            s->buf[i][j] = (rac_real)0;
        }
    }
    s->head = 0u;
    s->count = 0u;
    clear_estimate(s);
    return RAC_OK;
}

rac_status rac_stfa_init(rac_stfa *s, uint16_t p, uint16_t n_window, rac_real dt,
                         const rac_real *noise_var)
{
    if (s == NULL || p == 0u || p > RAC_P_MAX || n_window < 3u ||
        n_window > RAC_STFA_N_MAX) {
        return RAC_E_ARG;
    }
    if (!isfinite(dt)) {
        return RAC_E_NONFINITE;
    }
    if (!(dt > (rac_real)0)) {
        return RAC_E_RANGE;
    }
    for (uint16_t j = 0u; j < p; ++j) {
        const rac_real v = noise_var != NULL ? noise_var[j] : (rac_real)0;
        if (!isfinite(v)) {
            return RAC_E_NONFINITE;
        }
        if (v < (rac_real)0) {
            return RAC_E_RANGE;
        }
    }
    s->p = p;
    s->n_window = n_window;
    s->dt = dt;
    for (uint16_t j = 0u; j < RAC_P_MAX; ++j) {
        s->noise_var[j] = (j < p && noise_var != NULL) ? noise_var[j] : (rac_real)0;
    }
    return rac_stfa_reset(s);
}

rac_status rac_stfa_push(rac_stfa *s, const rac_real *y)
{
    if (s == NULL || y == NULL || s->p == 0u || s->p > RAC_P_MAX || s->n_window < 3u ||
        s->n_window > RAC_STFA_N_MAX || s->head >= s->n_window) {
        return RAC_E_ARG;
    }
    for (uint16_t j = 0u; j < s->p; ++j) {
        if (!isfinite(y[j])) {
            return RAC_E_NONFINITE;
        }
    }
    const uint16_t newest = (uint16_t)(s->head + s->n_window);
    for (uint16_t j = 0u; j < s->p; ++j) {
        s->buf[s->head][j] = y[j];
        s->buf[newest][j] = y[j];
    }
    s->head = (uint16_t)((s->head + 1u) % s->n_window);
    if (s->count < s->n_window) {
        s->count++;
    }
    if (s->count < 3u) {
        clear_estimate(s);
        return RAC_OK;
    }
    /* the last `count` samples, oldest first, end at the copy of the newest one */
    const rac_real *win = &s->buf[newest + 1u - s->count][0];
    rac_real om = (rac_real)0;
    rac_status st = rac_sine_freq(win, s->count, s->p, (uint16_t)RAC_P_MAX, s->noise_var, &om);
    if (st == RAC_E_RANGE) {
        clear_estimate(s); /* no oscillation in the window: nothing to hand to block 6 */
        return RAC_OK;
    }
    if (st != RAC_OK) {
        clear_estimate(s);
        return st;
    }
    for (uint16_t j = 0u; j < s->p; ++j) {
        st = rac_stfa_step(s->x[j], win + j, s->count, (uint16_t)RAC_P_MAX, om, s->n_window);
        if (st != RAC_OK) {
            clear_estimate(s);
            return st;
        }
    }
    s->omega = om;
    s->valid = true;
    return RAC_OK;
}

rac_status rac_stfa_estimate(const rac_stfa *s, rac_real *freq_hz, rac_real *mags)
{
    if (s == NULL || s->p == 0u || s->p > RAC_P_MAX) {
        return RAC_E_ARG;
    }
    if (!s->valid) {
        return RAC_E_RANGE;
    }
    if (freq_hz != NULL) {
        *freq_hz = s->omega / ((rac_real)2 * STFA_PI * s->dt);
    }
    if (mags != NULL) {
        for (uint16_t j = 0u; j < s->p; ++j) {
            mags[j] = STFA_SQRT(s->x[j][0] * s->x[j][0] + s->x[j][1] * s->x[j][1]); /* 6.5 */
        }
    }
    return RAC_OK;
}

rac_status rac_stfa_signature(const rac_stfa *s, rac_real *sig)
{
    if (s == NULL || sig == NULL) {
        return RAC_E_ARG;
    }
    rac_real f = (rac_real)0;
    rac_real m[RAC_P_MAX];
    const rac_status st = rac_stfa_estimate(s, &f, m);
    if (st != RAC_OK) {
        return st;
    }
    return rac_signature(f, m, s->p, sig);
}
