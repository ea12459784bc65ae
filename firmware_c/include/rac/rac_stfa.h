/*
 * rac_stfa.h - block 5: critical-mode identification by short-time Fourier analysis
 * (report section 6.1, eqs 6.1-6.5) and the least-norm selection of the initial model
 * from the database (report Figure 1.5: block 5 runs when the switch-on logic, block 8,
 * fires, and hands the selected case to the parameter estimation, block 6).
 *
 * What: one mode (the critical one) is assumed excited, every sensor j carrying
 * y_j(k) ~ M_j sin(omega k + Phi_j) (6.1). Over a window of the last n <= N samples:
 *   (a) omega, rad per sample, by a tapered single-sine regression, noise-corrected;
 *   (b) M_j by the recursive short-time Fourier analysis of eq 6.2 at that omega;
 *   (c) the signature sig = [f Hz, M_j / |M|] (unit-norm magnitudes);
 *   (d) the least-norm pick of the database row nearest to sig, weighted, or "no match"
 *       above a threshold.
 * The derivations (why the taper, why the noise variance, the reading of eq 6.2 and its
 * fixed point, the weights and the threshold) are docs/block5_stfa.md, "Algorithm".
 * Inputs: per sample the p wing-tip signals (g); the window N, the sample time, the
 * sensors' noise variances (rac_stfa_init); for (d) the table rows, weights, threshold.
 * Outputs: the estimate (omega, the phasors and magnitudes), the signature, the pick.
 * All state is caller-owned (rac_stfa), fixed size, no heap, no recursion; every function
 * returns rac_status. Costs are per call, for p sensors and n = samples in the window
 * (rac_stfa_push: 21 n p flops).
 */
#ifndef RAC_STFA_H
#define RAC_STFA_H

#include <stdbool.h>
#include <stdint.h>

#include "rac/rac_types.h"

/* Largest window (samples). The report's N = 40 at 80 Hz; 64 leaves room for 100 Hz. */
#define RAC_STFA_N_MAX 64u
/* Signature length for p sensors, and its largest value. */
#define RAC_SIG_LEN(p) (1u + (p))
#define RAC_SIG_MAX (1u + RAC_P_MAX)
#define RAC_SELECT_NO_MATCH (-1)

typedef struct {
    /* configuration (rac_stfa_init) */
    uint16_t p;                      /* sensors, 1..RAC_P_MAX */
    uint16_t n_window;               /* N, 3..RAC_STFA_N_MAX */
    rac_real dt;                     /* sample time, s */
    rac_real noise_var[RAC_P_MAX];   /* per sensor noise variance subtracted in (a) */
    /* window: sample slot i is written at buf[i] and buf[i + n_window], so the last
     * `count` samples are always contiguous (oldest first) without copying */
    rac_real buf[2u * RAC_STFA_N_MAX][RAC_P_MAX];
    uint16_t head;                   /* next slot, 0..n_window-1 */
    uint16_t count;                  /* samples in the window, 0..n_window */
    /* estimates */
    bool valid;                      /* omega and x hold an estimate */
    rac_real omega;                  /* rad per sample (a) */
    rac_real x[RAC_P_MAX][2];        /* phasors x_hat(k), referenced to k+1 (b) */
} rac_stfa;

typedef struct {
    int16_t index;       /* selected row, or RAC_SELECT_NO_MATCH if residual > threshold */
    uint16_t nearest;    /* least-residual row, whatever the threshold */
    int16_t second;      /* the runner-up's row, RAC_SELECT_NO_MATCH when runner_up is
                          * infinite (a table of one row) */
    rac_real residual;   /* its residual r */
    rac_real runner_up;  /* second least residual (the margin of the pick); +infinity
                          * when the table has one row */
} rac_select_result;

/*
 * (a) Frequency of the window y (n rows of p sensors, row stride ld >= p, oldest first),
 * in radians per sample, into *omega. noise_var: p variances, or NULL for none.
 * RAC_E_ARG: null, n < 3, p outside 1..RAC_P_MAX, ld < p. RAC_E_NONFINITE: NaN/Inf sums.
 * RAC_E_RANGE: no oscillation to fit (noise-corrected power <= 0, or |c| >= 1, i.e. no
 * frequency strictly between 0 and Nyquist); *omega untouched.
 * Cost: 8 n p flops, one acos.
 */
rac_status rac_sine_freq(const rac_real *y, uint16_t n, uint16_t p, uint16_t ld,
                         const rac_real *noise_var, rac_real *omega);

/*
 * (b) One step of eq 6.2 for one sensor: x (2 values) goes from x_hat(k-1) to x_hat(k).
 * y: that sensor's last n samples, oldest first, element i at y[i * stride] (so a column of
 * a row-major window); 1 <= n <= n_window <= RAC_STFA_N_MAX; omega in rad per sample.
 * RAC_E_ARG: null or sizes out of range. RAC_E_NONFINITE: non-finite result (x untouched).
 * Cost: 13 n flops (the C^l, S^l by one rotation per lag, no table), one cos, one sin.
 */
rac_status rac_stfa_step(rac_real *x, const rac_real *y, uint16_t n, uint16_t stride,
                         rac_real omega, uint16_t n_window);

/*
 * (c) sig (1 + p values) = [freq_hz, M_j / |M|]. RAC_E_RANGE when every M_j is 0,
 * RAC_E_NONFINITE on NaN/Inf, RAC_E_ARG on null or p out of range. Cost: 3 p flops, 1 sqrt.
 */
rac_status rac_signature(rac_real freq_hz, const rac_real *mags, uint16_t p, rac_real *sig);

/*
 * (d) Least-norm selection of sig (sig_len values) among n_cases rows of table (row-major,
 * row stride ld >= sig_len), with weights (sig_len values, >= 0) and threshold (>= 0).
 * RAC_E_ARG: null, sig_len outside 2..RAC_SIG_MAX, n_cases 0 or > INT16_MAX, ld < sig_len.
 * RAC_E_RANGE: a negative weight or threshold. RAC_E_NONFINITE: NaN/Inf in sig, weights,
 * threshold or table. *out is written only on RAC_OK. Cost: 3 n_cases sig_len flops and
 * n_cases sqrt.
 */
rac_status rac_select(const rac_real *sig, uint16_t sig_len, const rac_real *table,
                      uint16_t n_cases, uint16_t ld, const rac_real *weights,
                      rac_real threshold, rac_select_result *out);

/*
 * Streaming block 5. init: p sensors, window N = n_window, sample time dt (> 0), noise_var
 * (p values >= 0, or NULL for none); clears the window. RAC_E_ARG / RAC_E_RANGE on bad
 * values. Cost: O(N_MAX p) (clearing).
 */
rac_status rac_stfa_init(rac_stfa *s, uint16_t p, uint16_t n_window, rac_real dt,
                         const rac_real *noise_var);

/* Forget the window and the estimates, keep the configuration (e.g. at switch-on). */
rac_status rac_stfa_reset(rac_stfa *s);

/*
 * Push one sample y (p values): store it, re-estimate omega over the window (a), one eq 6.2
 * step per sensor (b). s->valid tells whether an estimate exists: from the third sample on,
 * while the window holds an oscillation (a RAC_E_RANGE of (a) clears the phasors and
 * valid, and the sample is still stored). RAC_E_NONFINITE: a NaN/Inf sample is rejected
 * and the state left as it was (a sensor fault is the frame guard's to report).
 * Cost: 21 n p flops (8 n p for (a), 13 n p for (b)), one acos, p cos and p sin; n =
 * samples in the window.
 */
rac_status rac_stfa_push(rac_stfa *s, const rac_real *y);

/*
 * The current estimate: *freq_hz and mags (p magnitudes M_j, eq 6.5, sensor units); either
 * may be NULL. RAC_E_RANGE when there is no estimate (s->valid false). Cost: 3 p flops.
 */
rac_status rac_stfa_estimate(const rac_stfa *s, rac_real *freq_hz, rac_real *mags);

/* The signature (c) of the current estimate into sig (1 + p values). RAC_E_RANGE: none. */
rac_status rac_stfa_signature(const rac_stfa *s, rac_real *sig);

#endif
