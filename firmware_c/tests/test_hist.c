/* test_hist.c - quantiles of the log-linear latency histogram. */
#include "hist.h"
#include "test_util.h"

static hist h; /* large: keep off the stack */

/* Every bin's edges: contiguous, increasing, and each value lands in the bin whose edges
   hold it (checked at both edges of every bin). */
static void test_bins_tile_the_range(void)
{
    hist_init(&h, 1000);
    int64_t lower = 0;
    for (uint32_t b = 0; b < HIST_BINS; ++b) {
        const int64_t upper = hist_bin_upper_ns(&h, b);
        CHECK(upper > lower);
        CHECK(hist_bin_of(&h, lower) == b);
        CHECK(hist_bin_of(&h, upper - 1) == b);
        /* above the linear bins a bin is at most 1/HIST_SUB of its value wide */
        if (b >= HIST_LINEAR) {
            CHECK((upper - lower) * (int64_t)HIST_SUB <= lower);
        }
        lower = upper;
    }
    CHECK(lower == HIST_RANGE_UNITS * 1000); /* 8.4 s at 1 us */
    CHECK(hist_bin_of(&h, lower) == HIST_BINS - 1u); /* beyond: the top bin */
    CHECK(hist_bin_of(&h, INT64_MAX) == HIST_BINS - 1u);
}

int main(void)
{
    hist_init(&h, 1000);
    CHECK(hist_quantile_ns(&h, 0.5) == 0);
    for (int i = 1; i <= 100; ++i) {
        hist_add(&h, (int64_t)i * 1000 - 500); /* 0.5 us .. 99.5 us */
    }
    CHECK(h.count == 100u);
    CHECK(hist_quantile_ns(&h, 0.5) == 50000);
    CHECK(hist_quantile_ns(&h, 0.99) == 99000);
    CHECK(hist_quantile_ns(&h, 1.0) == 99500); /* never above the true max */
    CHECK(h.max_ns == 99500 && h.last_ns == 99500);
    /* out of range and negative values */
    hist_add(&h, -3000);
    CHECK(h.bins[0] == 2u && h.last_ns == -3000);
    hist_add(&h, 100000000000LL); /* 100 s: beyond the range, the top bin */
    CHECK(h.bins[HIST_BINS - 1u] == 1u && h.max_ns == 100000000000LL);
    CHECK(hist_quantile_ns(&h, 1.0) == 100000000000LL);

    /* A stalled run: 98 wake-ups of 50 us and two of 12.2 ms and 60 ms. With 1 us linear
       bins the 4 096th bin (4.096 ms) took both, and p99 read as the max; now p99 is the
       12.2 ms one to within 0.4 %, and the max is exact. */
    hist_init(&h, 1000);
    for (int i = 0; i < 98; ++i) {
        hist_add(&h, 50000);
    }
    hist_add(&h, 12200000);
    hist_add(&h, 60000000);
    const int64_t p99 = hist_quantile_ns(&h, 0.99);
    CHECK(p99 >= 12200000 && p99 <= 12200000 + 12200000 / (int64_t)HIST_SUB);
    CHECK(hist_quantile_ns(&h, 0.5) == 51000); /* the upper edge of its 1 us bin */
    CHECK(hist_quantile_ns(&h, 1.0) == 60000000);
    test_bins_tile_the_range();
    return test_report("test_hist");
}
