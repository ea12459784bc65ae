/* test_hist.c - quantiles of the fixed-bin latency histogram. */
#include "hist.h"
#include "test_util.h"

static hist h; /* large: keep off the stack */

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
    hist_add(&h, 100000000); /* 100 ms: the top bin */
    CHECK(h.bins[HIST_BINS - 1u] == 1u && h.max_ns == 100000000);
    CHECK(hist_quantile_ns(&h, 1.0) == 100000000);
    return test_report("test_hist");
}
