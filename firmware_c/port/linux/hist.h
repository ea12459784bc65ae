/*
 * hist.h - fixed-size latency histogram (no heap) for p50/p99/max of wake-up error and
 * step time over a whole run; a sorted sample log would grow without bound.
 */
#ifndef RAC_PORT_HIST_H
#define RAC_PORT_HIST_H

#include <stdint.h>

#define HIST_BINS 4096u

typedef struct {
    int64_t bin_ns;           /* width of one bin */
    uint32_t bins[HIST_BINS]; /* last bin also takes everything beyond the range */
    uint64_t count;
    int64_t max_ns;
    int64_t last_ns;
} hist;

void hist_init(hist *h, int64_t bin_ns);
/* Negative values (early wake-ups) count in bin 0; max/last keep the true value. */
void hist_add(hist *h, int64_t value_ns);
/* Upper edge of the bin holding quantile q (0..1); the exact max for the top bin; 0 if empty. */
int64_t hist_quantile_ns(const hist *h, double q);

#endif
