/* hist.c - see hist.h. */
#include "hist.h"

#include <string.h>

void hist_init(hist *h, int64_t bin_ns)
{
    memset(h, 0, sizeof *h);
    h->bin_ns = bin_ns > 0 ? bin_ns : 1;
    h->max_ns = INT64_MIN;
}

static uint32_t msb_of(uint64_t u) /* u > 0 */
{
    uint32_t m = 0;
    while (u > 1u) {
        u >>= 1u;
        ++m;
    }
    return m;
}

uint32_t hist_bin_of(const hist *h, int64_t value_ns)
{
    if (value_ns < 0) {
        return 0u;
    }
    const int64_t units = value_ns / h->bin_ns;
    if (units < (int64_t)HIST_LINEAR) {
        return (uint32_t)units;
    }
    if (units >= HIST_RANGE_UNITS) {
        return HIST_BINS - 1u;
    }
    /* octave o holds [HIST_LINEAR << o, HIST_LINEAR << (o + 1)); shifted down by o + 1 a
       value of it lies in [HIST_SUB, 2 HIST_SUB) */
    const uint32_t octave = msb_of((uint64_t)units) - 9u; /* HIST_LINEAR = 2^9 */
    const uint32_t sub = (uint32_t)((uint64_t)units >> (octave + 1u)) - HIST_SUB;
    return HIST_LINEAR + octave * HIST_SUB + sub;
}

int64_t hist_bin_upper_ns(const hist *h, uint32_t bin)
{
    if (bin < HIST_LINEAR) {
        return (int64_t)(bin + 1u) * h->bin_ns;
    }
    const uint32_t octave = (bin - HIST_LINEAR) / HIST_SUB;
    const uint32_t sub = (bin - HIST_LINEAR) % HIST_SUB;
    return ((int64_t)(HIST_SUB + sub + 1u) << (octave + 1u)) * h->bin_ns;
}

void hist_add(hist *h, int64_t value_ns)
{
    h->bins[hist_bin_of(h, value_ns)]++;
    h->count++;
    h->last_ns = value_ns;
    if (value_ns > h->max_ns) {
        h->max_ns = value_ns;
    }
}

int64_t hist_quantile_ns(const hist *h, double q)
{
    if (h->count == 0u) {
        return 0;
    }
    if (q < 0.0) {
        q = 0.0;
    } else if (q > 1.0) {
        q = 1.0;
    }
    /* rank of the quantile sample, 1-based, rounded up */
    uint64_t rank = (uint64_t)(q * (double)h->count);
    if ((double)rank < q * (double)h->count) {
        rank++;
    }
    if (rank == 0u) {
        rank = 1u;
    }
    uint64_t seen = 0;
    for (uint32_t i = 0; i < HIST_BINS; ++i) {
        seen += h->bins[i];
        if (seen >= rank) {
            const int64_t upper = hist_bin_upper_ns(h, i);
            /* never report above the true maximum (top bin, or a coarse last bin) */
            return (i == HIST_BINS - 1u || upper > h->max_ns) ? h->max_ns : upper;
        }
    }
    return h->max_ns;
}
