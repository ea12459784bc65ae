/*
 * hist.h - fixed-size latency histogram (no heap) for p50/p99/max of wake-up error and
 * step time over a whole run; a sorted sample log would grow without bound.
 *
 * Log-linear bins (the HdrHistogram idea): in units of bin_ns, values 0..HIST_LINEAR-1 each
 * have a bin of their own; above, every octave [2^m, 2^(m+1)) is cut into HIST_SUB bins, so
 * a quantile is exact to one unit below HIST_LINEAR units and to 1/HIST_SUB (0.4 %) above,
 * up to HIST_RANGE_UNITS (2^23 units: 8.4 s at 1 us). The 4 096 linear bins before saturated
 * at 4.096 ms of wake-up error, so a p99 of a stalled run read as its max. Only what is
 * beyond the range shares the top bin; max_ns is exact always.
 */
#ifndef RAC_PORT_HIST_H
#define RAC_PORT_HIST_H

#include <stdint.h>

#define HIST_LINEAR 512u /* units with a bin each: 2 x HIST_SUB */
#define HIST_SUB 256u    /* bins per octave above */
#define HIST_OCTAVES 14u /* octaves 2^9 .. 2^23 units */
#define HIST_BINS (HIST_LINEAR + HIST_OCTAVES * HIST_SUB) /* 4 096 */
#define HIST_RANGE_UNITS ((int64_t)HIST_LINEAR << HIST_OCTAVES)

typedef struct {
    int64_t bin_ns;           /* the unit: width of one linear bin */
    uint32_t bins[HIST_BINS]; /* the last bin also takes everything beyond the range */
    uint64_t count;
    int64_t max_ns;
    int64_t last_ns;
} hist;

void hist_init(hist *h, int64_t bin_ns);
/* Negative values (early wake-ups) count in bin 0; max/last keep the true value. O(1). */
void hist_add(hist *h, int64_t value_ns);
/* Upper edge of the bin holding quantile q (0..1), never above the true max; the exact max
   for the top bin; 0 if empty. O(HIST_BINS). */
int64_t hist_quantile_ns(const hist *h, double q);
/* The bin a value falls in, and a bin's upper edge in ns (exported for the tests). */
uint32_t hist_bin_of(const hist *h, int64_t value_ns);
int64_t hist_bin_upper_ns(const hist *h, uint32_t bin);

#endif
