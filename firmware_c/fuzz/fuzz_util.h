/*
 * fuzz_util.h - what the harnesses share: a reader over the fuzzer's input (every read is
 * defined whatever the input length: past the end it yields zeros and sets .end), and the
 * invariant check (a violated invariant aborts, so libFuzzer saves the input as a crash).
 */
#ifndef RAC_FUZZ_UTIL_H
#define RAC_FUZZ_UTIL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);

typedef struct {
    const uint8_t *p;
    size_t n;
    size_t i;
    bool end; /* a read went past the end */
} fz_reader;

static inline fz_reader fz_make(const uint8_t *p, size_t n)
{
    fz_reader r = {p, n, 0u, false};
    return r;
}

static inline bool fz_more(const fz_reader *r)
{
    return r->i < r->n;
}

static inline size_t fz_left(const fz_reader *r)
{
    return r->n - r->i;
}

static inline void fz_bytes(fz_reader *r, void *out, size_t len)
{
    uint8_t *o = out;
    for (size_t k = 0; k < len; ++k) {
        if (r->i < r->n) {
            o[k] = r->p[r->i++];
        } else {
            o[k] = 0u;
            r->end = true;
        }
    }
}

static inline uint8_t fz_u8(fz_reader *r)
{
    uint8_t v;
    fz_bytes(r, &v, 1u);
    return v;
}

static inline uint16_t fz_u16(fz_reader *r)
{
    uint8_t b[2];
    fz_bytes(r, b, 2u);
    return (uint16_t)(b[0] | (uint16_t)(b[1] << 8));
}

static inline uint32_t fz_u32(fz_reader *r)
{
    uint8_t b[4];
    fz_bytes(r, b, 4u);
    return (uint32_t)b[0] | ((uint32_t)b[1] << 8) | ((uint32_t)b[2] << 16) |
           ((uint32_t)b[3] << 24);
}

/* Any bit pattern: NaN, infinities and subnormals included. */
static inline float fz_f32(fz_reader *r)
{
    const uint32_t u = fz_u32(r);
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

static inline double fz_f64(fz_reader *r)
{
    uint8_t b[8];
    double d;
    fz_bytes(r, b, 8u);
    memcpy(&d, b, sizeof d);
    return d;
}

/* An invariant of the code under test: report and abort (libFuzzer saves the input). */
#define FZ_CHECK(cond)                                                                         \
    do {                                                                                       \
        if (!(cond)) {                                                                         \
            (void)fprintf(stderr, "%s:%d: invariant failed: %s\n", __FILE__, __LINE__, #cond); \
            abort();                                                                           \
        }                                                                                      \
    } while (0)

#endif
