/* hist.c - see hist.h. */
#include "hist.h"

#include <string.h>

void hist_init(hist *h, int64_t bin_ns)
{
    memset(h, 0, sizeof *h);
    h->bin_ns = bin_ns > 0 ? bin_ns : 1;
    h->max_ns = INT64_MIN;
}

void hist_add(hist *h, int64_t value_ns)
{
    int64_t idx = value_ns / h->bin_ns;
    if (idx < 0) {
        idx = 0;
    } else if (idx >= (int64_t)HIST_BINS) {
        idx = (int64_t)HIST_BINS - 1;
    }
    h->bins[idx]++;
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
            const int64_t upper = (int64_t)(i + 1u) * h->bin_ns;
            /* never report above the true maximum (top bin, or a coarse last bin) */
            return (i == HIST_BINS - 1u || upper > h->max_ns) ? h->max_ns : upper;
        }
    }
    return h->max_ns;
}
