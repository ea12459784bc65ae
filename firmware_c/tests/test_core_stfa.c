/*
 * test_core_stfa.c - block 5 (rac_stfa): frequency of a noisy sine, magnitude after N
 * samples, least-norm selection, and the error paths. Plain C, nonzero exit on failure.
 * Builds with and without -DRAC_USE_FLOAT (tolerances below name both).
 *
 * Tolerances (the signal of the wing-tip accelerometers: 0.6 and 0.9 g at 6.45 Hz, white
 * noise 0.003 g, 80 Hz, N = 40):
 *  - noise-free sine: the regression and the least-squares magnitude are exact, so only
 *    rounding is left: 1e-9 relative in double, 1e-4 in float (c is known to 1e-7, and
 *    d omega = d c / sin omega);
 *  - noisy frequency: the tapered regression's error is about 1 mHz rms here (Cramer-Rao
 *    bound 0.7 mHz; tests/test_stfa.py measures it); every trial within 5 mHz, the rms
 *    of 60 trials below 2 mHz;
 *  - noisy magnitude: the least-squares amplitude over N samples has an error of rms
 *    sigma sqrt(2/N) = 0.67 mg; every trial within 3 mg (4.5 rms).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "rac/rac_stfa.h"
#include "test_util.h"

#define DT ((rac_real)(1.0 / 80.0))
#define TWO_PI 6.283185307179586
#define N_WIN 40u

#ifdef RAC_USE_FLOAT
#define EXACT_REL 1e-4
#else
#define EXACT_REL 1e-9
#endif

/* xorshift64* and Box-Muller: a reproducible Gaussian, no dependence on rand(). */
static uint64_t g_rng = 88172645463325252ull;

static double uniform01(void)
{
    g_rng ^= g_rng >> 12;
    g_rng ^= g_rng << 25;
    g_rng ^= g_rng >> 27;
    const uint64_t r = g_rng * 2685821657736338717ull;
    return ((double)(r >> 11) + 0.5) / 9007199254740992.0;
}

static double gauss(void)
{
    const double u1 = uniform01();
    const double u2 = uniform01();
    return sqrt(-2.0 * log(u1)) * cos(TWO_PI * u2);
}

/* Tip-like two-sensor sample k of a sine at f_hz, amplitudes a0, a1, phases ph0, ph1. */
static void sine2(rac_real *y, unsigned k, double f_hz, double a0, double a1, double ph0,
                  double ph1, double noise)
{
    const double th = TWO_PI * f_hz * (double)k / 80.0;
    y[0] = (rac_real)(a0 * sin(th + ph0) + noise * gauss());
    y[1] = (rac_real)(a1 * sin(th + ph1) + noise * gauss());
}

static double freq_of(rac_real omega)
{
    return (double)omega * 80.0 / TWO_PI;
}

static void test_exact_frequency(void)
{
    static const double freqs[] = {2.3, 5.43, 6.45, 9.91, 17.5, 30.0};
    rac_real win[N_WIN][2];
    for (unsigned i = 0u; i < sizeof freqs / sizeof freqs[0]; ++i) {
        for (unsigned k = 0u; k < N_WIN; ++k) {
            sine2(win[k], k, freqs[i], 0.6, 0.9, 0.3, 0.35, 0.0);
        }
        rac_real om = (rac_real)0;
        CHECK(rac_sine_freq(&win[0][0], (uint16_t)N_WIN, 2u, 2u, NULL, &om) == RAC_OK);
        CHECK(fabs(freq_of(om) / freqs[i] - 1.0) < EXACT_REL);
        /* a single sensor, a short window: still exact */
        CHECK(rac_sine_freq(&win[0][1], 5u, 1u, 2u, NULL, &om) == RAC_OK);
        CHECK(fabs(freq_of(om) / freqs[i] - 1.0) < EXACT_REL);
    }
}

static void test_noisy_frequency_and_magnitude(void)
{
    const double f0 = 6.45;
    const rac_real nv[2] = {(rac_real)(0.003 * 0.003), (rac_real)(0.003 * 0.003)};
    double sum_f2 = 0.0;
    double worst_f = 0.0;
    double worst_m = 0.0;
    const unsigned trials = 60u;
    rac_stfa s;
    for (unsigned t = 0u; t < trials; ++t) {
        CHECK(rac_stfa_init(&s, 2u, (uint16_t)N_WIN, DT, nv) == RAC_OK);
        const double ph = 0.1 * (double)t;
        rac_real y[2];
        for (unsigned k = 0u; k < N_WIN; ++k) {
            sine2(y, k, f0, 0.6, 0.9, ph, ph + 0.02, 0.003);
            CHECK(rac_stfa_push(&s, y) == RAC_OK);
        }
        rac_real f = (rac_real)0;
        rac_real m[2] = {(rac_real)0, (rac_real)0};
        CHECK(s.valid);
        CHECK(rac_stfa_estimate(&s, &f, m) == RAC_OK);
        const double ef = fabs((double)f - f0);
        sum_f2 += ef * ef;
        worst_f = ef > worst_f ? ef : worst_f;
        const double em0 = fabs((double)m[0] - 0.6);
        const double em1 = fabs((double)m[1] - 0.9);
        worst_m = em0 > worst_m ? em0 : worst_m;
        worst_m = em1 > worst_m ? em1 : worst_m;
    }
    const double rms_f = sqrt(sum_f2 / (double)trials);
    (void)printf("noisy sine 6.45 Hz: frequency rms %.2f mHz, worst %.2f mHz; magnitude worst "
                 "%.2f mg\n", rms_f * 1e3, worst_f * 1e3, worst_m * 1e3);
    CHECK(worst_f < 0.005);
    CHECK(rms_f < 0.002);
    CHECK(worst_m < 0.003);
}

static void test_magnitude_exact_after_n_and_wrap(void)
{
    /* Noise-free: the least-squares magnitude is reached once the window is full, for any
     * phase (no leakage ripple), and stays right while the ring buffer wraps. */
    rac_stfa s;
    CHECK(rac_stfa_init(&s, 2u, (uint16_t)N_WIN, DT, NULL) == RAC_OK);
    rac_real y[2];
    rac_real f = (rac_real)0;
    rac_real m[2] = {(rac_real)0, (rac_real)0};
    for (unsigned k = 0u; k < 3u * N_WIN + 7u; ++k) {
        sine2(y, k, 9.91, 0.9, 1.6, 1.0, 0.9, 0.0);
        CHECK(rac_stfa_push(&s, y) == RAC_OK);
        CHECK(s.valid == (k >= 2u));
        if (k + 1u == N_WIN || k + 1u == 3u * N_WIN + 7u) {
            CHECK(rac_stfa_estimate(&s, &f, m) == RAC_OK);
            CHECK(fabs((double)f / 9.91 - 1.0) < EXACT_REL);
            CHECK(fabs((double)m[0] / 0.9 - 1.0) < EXACT_REL);
            CHECK(fabs((double)m[1] / 1.6 - 1.0) < EXACT_REL);
        }
    }
    CHECK(s.count == N_WIN);
    rac_real sig[RAC_SIG_MAX];
    CHECK(rac_stfa_signature(&s, sig) == RAC_OK);
    const double norm = sqrt(0.9 * 0.9 + 1.6 * 1.6);
    CHECK(fabs((double)sig[1] - 0.9 / norm) < EXACT_REL);
    CHECK(fabs((double)sig[2] - 1.6 / norm) < EXACT_REL);
    /* reset forgets everything, keeps the configuration */
    CHECK(rac_stfa_reset(&s) == RAC_OK);
    CHECK(s.count == 0u && !s.valid && s.n_window == N_WIN && s.p == 2u);
    CHECK(rac_stfa_estimate(&s, &f, m) == RAC_E_RANGE);
    CHECK(rac_stfa_signature(&s, sig) == RAC_E_RANGE);
}

/* Database signatures (rac/stfa_reference.py case_signature, rounded). */
static const rac_real k_table[4][RAC_SIG_MAX] = {
    {(rac_real)9.91198, (rac_real)0.484854, (rac_real)0.874595, (rac_real)0, (rac_real)0},
    {(rac_real)9.58580, (rac_real)0.510483, (rac_real)0.859888, (rac_real)0, (rac_real)0},
    {(rac_real)6.44536, (rac_real)0.570457, (rac_real)0.821328, (rac_real)0, (rac_real)0},
    {(rac_real)7.12831, (rac_real)0.564071, (rac_real)0.825726, (rac_real)0, (rac_real)0},
};
static const rac_real k_w[3] = {(rac_real)500, (rac_real)1000, (rac_real)1000};

static void test_selection(void)
{
    /* A noisy damage_case3-like signal: 9.5858 Hz, TE/LE = 0.859888/0.510483. */
    const rac_real nv[2] = {(rac_real)(0.003 * 0.003), (rac_real)(0.003 * 0.003)};
    rac_stfa s;
    CHECK(rac_stfa_init(&s, 2u, (uint16_t)N_WIN, DT, nv) == RAC_OK);
    rac_real y[2];
    for (unsigned k = 0u; k < N_WIN; ++k) {
        sine2(y, k, 9.5858, 0.85, 0.85 * 0.859888 / 0.510483, 0.2, 0.2, 0.003);
        CHECK(rac_stfa_push(&s, y) == RAC_OK);
    }
    rac_real sig[RAC_SIG_MAX];
    CHECK(rac_stfa_signature(&s, sig) == RAC_OK);
    rac_select_result r;
    CHECK(rac_select(sig, 3u, &k_table[0][0], 4u, (uint16_t)RAC_SIG_MAX, k_w, (rac_real)10,
                     &r) == RAC_OK);
    CHECK(r.index == 1 && r.nearest == 1u && r.second >= 0 && r.second != 1);
    CHECK(r.residual < (rac_real)5);          /* a few estimation errors */
    CHECK(r.runner_up > (rac_real)100);       /* damage_case1 is 0.33 Hz away: 160 */

    /* the same signature at 9.75 Hz is in no case's neighbourhood: no match, nearest kept */
    sig[0] = (rac_real)9.75;
    CHECK(rac_select(sig, 3u, &k_table[0][0], 4u, (uint16_t)RAC_SIG_MAX, k_w, (rac_real)10,
                     &r) == RAC_OK);
    CHECK(r.index == RAC_SELECT_NO_MATCH);
    CHECK(r.nearest == 1u && r.residual > (rac_real)10);

    /* exact rows: residual 0; ties go to the lower index; one row: runner-up infinite */
    CHECK(rac_select(k_table[3], 3u, &k_table[0][0], 4u, (uint16_t)RAC_SIG_MAX, k_w,
                     (rac_real)0, &r) == RAC_OK);
    CHECK(r.index == 3 && r.residual == (rac_real)0);
    const rac_real twin[2][3] = {{(rac_real)1, (rac_real)0, (rac_real)1},
                                 {(rac_real)1, (rac_real)0, (rac_real)1}};
    CHECK(rac_select(twin[0], 3u, &twin[0][0], 2u, 3u, k_w, (rac_real)1, &r) == RAC_OK);
    CHECK(r.index == 0 && r.runner_up == (rac_real)0 && r.second == 1);
    CHECK(rac_select(twin[0], 3u, &twin[0][0], 1u, 3u, k_w, (rac_real)1, &r) == RAC_OK);
    CHECK(r.index == 0 && isinf(r.runner_up) && r.second == RAC_SELECT_NO_MATCH);
}

static void test_errors(void)
{
    rac_stfa s;
    rac_real y[2] = {(rac_real)0, (rac_real)0};
    rac_real om = (rac_real)0;
    rac_real sig[RAC_SIG_MAX];
    rac_select_result r;
    const rac_real bad_nv[2] = {(rac_real)-1, (rac_real)0};
    CHECK(rac_stfa_init(NULL, 2u, 40u, DT, NULL) == RAC_E_ARG);
    CHECK(rac_stfa_init(&s, 0u, 40u, DT, NULL) == RAC_E_ARG);
    CHECK(rac_stfa_init(&s, (uint16_t)(RAC_P_MAX + 1u), 40u, DT, NULL) == RAC_E_ARG);
    CHECK(rac_stfa_init(&s, 2u, 2u, DT, NULL) == RAC_E_ARG);
    CHECK(rac_stfa_init(&s, 2u, (uint16_t)(RAC_STFA_N_MAX + 1u), DT, NULL) == RAC_E_ARG);
    CHECK(rac_stfa_init(&s, 2u, 40u, (rac_real)0, NULL) == RAC_E_RANGE);
    CHECK(rac_stfa_init(&s, 2u, 40u, (rac_real)NAN, NULL) == RAC_E_NONFINITE);
    CHECK(rac_stfa_init(&s, 2u, 40u, DT, bad_nv) == RAC_E_RANGE);
    CHECK(rac_stfa_init(&s, 2u, (uint16_t)RAC_STFA_N_MAX, DT, NULL) == RAC_OK);

    /* zero signal: no oscillation, samples stored, no estimate */
    for (unsigned k = 0u; k < 10u; ++k) {
        CHECK(rac_stfa_push(&s, y) == RAC_OK);
    }
    CHECK(!s.valid && s.count == 10u);
    CHECK(rac_stfa_estimate(&s, NULL, NULL) == RAC_E_RANGE);
    /* a NaN sample is rejected and changes nothing */
    y[1] = (rac_real)NAN;
    CHECK(rac_stfa_push(&s, y) == RAC_E_NONFINITE);
    CHECK(s.count == 10u);
    CHECK(rac_stfa_push(&s, NULL) == RAC_E_ARG);

    /* (a) */
    const rac_real flat[4][1] = {{(rac_real)1}, {(rac_real)1}, {(rac_real)1}, {(rac_real)1}};
    const rac_real nanw[3][1] = {{(rac_real)1}, {(rac_real)INFINITY}, {(rac_real)1}};
    CHECK(rac_sine_freq(&flat[0][0], 2u, 1u, 1u, NULL, &om) == RAC_E_ARG);
    CHECK(rac_sine_freq(&flat[0][0], 4u, 2u, 1u, NULL, &om) == RAC_E_ARG);
    CHECK(rac_sine_freq(NULL, 4u, 1u, 1u, NULL, &om) == RAC_E_ARG);
    CHECK(rac_sine_freq(&flat[0][0], 4u, 1u, 1u, NULL, &om) == RAC_E_RANGE); /* c = 1 */
    CHECK(rac_sine_freq(&nanw[0][0], 3u, 1u, 1u, NULL, &om) == RAC_E_NONFINITE);
    const rac_real big_nv[1] = {(rac_real)2};
    CHECK(rac_sine_freq(&flat[0][0], 4u, 1u, 1u, big_nv, &om) == RAC_E_RANGE); /* < noise */

    /* (b) */
    rac_real x[2] = {(rac_real)0, (rac_real)0};
    CHECK(rac_stfa_step(x, &flat[0][0], 0u, 1u, (rac_real)0.5, 40u) == RAC_E_ARG);
    CHECK(rac_stfa_step(x, &flat[0][0], 4u, 1u, (rac_real)0.5, 3u) == RAC_E_ARG);
    CHECK(rac_stfa_step(x, &flat[0][0], 4u, 0u, (rac_real)0.5, 40u) == RAC_E_ARG);
    CHECK(rac_stfa_step(NULL, &flat[0][0], 4u, 1u, (rac_real)0.5, 40u) == RAC_E_ARG);
    CHECK(rac_stfa_step(x, &nanw[0][0], 3u, 1u, (rac_real)0.5, 40u) == RAC_E_NONFINITE);
    CHECK(x[0] == (rac_real)0 && x[1] == (rac_real)0);

    /* (c) */
    const rac_real zero[2] = {(rac_real)0, (rac_real)0};
    CHECK(rac_signature((rac_real)6, zero, 2u, sig) == RAC_E_RANGE);
    CHECK(rac_signature((rac_real)6, zero, 0u, sig) == RAC_E_ARG);
    CHECK(rac_signature((rac_real)NAN, y, 1u, sig) == RAC_E_NONFINITE);

    /* (d) */
    const rac_real negw[3] = {(rac_real)1, (rac_real)-1, (rac_real)1};
    rac_real table[2][3] = {{(rac_real)1, (rac_real)0, (rac_real)1},
                            {(rac_real)2, (rac_real)0, (rac_real)1}};
    CHECK(rac_select(table[0], 3u, &table[0][0], 2u, 3u, negw, (rac_real)1, &r) ==
          RAC_E_RANGE);
    CHECK(rac_select(table[0], 3u, &table[0][0], 2u, 3u, k_w, (rac_real)-1, &r) ==
          RAC_E_RANGE);
    CHECK(rac_select(table[0], 3u, &table[0][0], 2u, 3u, k_w, (rac_real)NAN, &r) ==
          RAC_E_NONFINITE);
    CHECK(rac_select(table[0], 3u, &table[0][0], 0u, 3u, k_w, (rac_real)1, &r) == RAC_E_ARG);
    CHECK(rac_select(table[0], 3u, &table[0][0], 2u, 2u, k_w, (rac_real)1, &r) == RAC_E_ARG);
    CHECK(rac_select(table[0], 1u, &table[0][0], 2u, 3u, k_w, (rac_real)1, &r) == RAC_E_ARG);
    CHECK(rac_select(table[0], (uint16_t)(RAC_SIG_MAX + 1u), &table[0][0], 2u, 8u, k_w,
                     (rac_real)1, &r) == RAC_E_ARG);
    CHECK(rac_select(table[0], 3u, &table[0][0], 2u, 3u, k_w, (rac_real)1, NULL) == RAC_E_ARG);
    const rac_real sig_copy[3] = {table[0][0], table[0][1], table[0][2]};
    table[1][2] = (rac_real)NAN;
    CHECK(rac_select(sig_copy, 3u, &table[0][0], 2u, 3u, k_w, (rac_real)1, &r) ==
          RAC_E_NONFINITE);
}

int main(void)
{
    test_exact_frequency();
    test_noisy_frequency_and_magnitude();
    test_magnitude_exact_after_n_and_wrap();
    test_selection();
    test_errors();
    return test_report("test_core_stfa");
}
