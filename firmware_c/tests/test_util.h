/*
 * test_util.h - minimal checks for the C unit tests: CHECK keeps going after a failure
 * (so one run shows every broken case) and works with NDEBUG, unlike assert().
 */
#ifndef RAC_TEST_UTIL_H
#define RAC_TEST_UTIL_H

#include <math.h>
#include <stdio.h>

static unsigned g_checks;
static unsigned g_failures;

#define CHECK(cond)                                                              \
    do {                                                                         \
        g_checks++;                                                              \
        if (!(cond)) {                                                           \
            g_failures++;                                                        \
            (void)fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, \
                          #cond);                                                \
        }                                                                        \
    } while (0)

#define CHECK_NEAR(a, b, tol) CHECK(fabs((double)(a) - (double)(b)) <= (double)(tol))

/* Print the plain closing line and return the process exit code. */
static inline int test_report(const char *name)
{
    (void)printf("%s: %u checks, %u passed, %u failed\n", name, g_checks, g_checks - g_failures,
                 g_failures);
    return g_failures == 0u ? 0 : 1;
}

#endif
