/*
 * fuzz_frame_guard.c - the sensor frame guard (src/link/frame_guard.c) on any sequence of
 * CAN frames (the can lane) or decoded ASE_HIL_SENSOR samples (the mavlink lane).
 *
 * Input: byte 0 picks the lane (bit 7: mavlink) and the sensors used (p = 1 + bits 0..1),
 * then records until the input ends:
 *   CAN lane, op byte: bits 0..1 the id (0 SENSOR_TIP, 1 SENSOR_FUS, 2 any 32-bit id word
 *     from the input, flag bits included, 3 a sensor timeout, no frame), bit 2 seal the frame
 *     (byte 7 = its CRC-8, so the fuzzer gets past the CRC), then len (any byte) and 8 data
 *     bytes;
 *   mavlink lane, op byte: bits 0..1 (0 a counter from the input, 1 the last delivered
 *     counter plus a signed byte, 2 a timeout), then counter or delta, 4 floats (any bit
 *     pattern), valid.
 * Invariants (besides ASan/UBSan): what the guard delivers is fresh (unless a resync was
 * counted since the last delivery: never the last delivered counter again, never more than
 * FG_JUMP_WINDOW ahead, and its gap is the counters skipped); a delivered good sample has every used sensor finite and flagged valid; a
 * dropped or pending frame changes neither the last delivered counter (unless it confirmed
 * a jump: a resync) nor the delivered counts; accepted and faulted count exactly the samples delivered.
 */
#include "fuzz_util.h"

#include <math.h>

#include "crc8.h"
#include "frame_guard.h"

#define CAN_TIP 0x101u
#define CAN_FUS 0x102u

typedef struct {
    bool have;
    uint32_t counter;
    uint32_t samples, faulted;
    uint32_t resyncs; /* s->n.resyncs at the last delivery */
} delivered;

static void check_result(const fg_state *before, const fg_state *s, fg_result r,
                         const link_sample *out, uint32_t mask, delivered *d)
{
    if (r == FG_NONE || r == FG_DROPPED) {
        /* a confirmed jump (a resync) is adopted on the frame that confirms it, even when
           that frame is a first half still waiting for its partner */
        if (s->n.resyncs == before->n.resyncs) {
            FZ_CHECK(s->have_last == before->have_last && s->last == before->last);
        }
        FZ_CHECK(s->n.accepted == before->n.accepted && s->n.faulted == before->n.faulted);
        return;
    }
    FZ_CHECK(r == FG_SAMPLE || r == FG_FAULTED);
    FZ_CHECK(s->have_last && s->last == (out->counter & mask));
    if (d->have) {
        const uint32_t step = (out->counter - d->counter) & mask;
        /* no jump adopted since the last delivery (a resync: the sender restarted, so its
           counters may come again) */
        if (s->n.resyncs == d->resyncs) {
            FZ_CHECK(step != 0u); /* never the same sample twice */
            FZ_CHECK(step <= FG_JUMP_WINDOW);
            FZ_CHECK(out->gap == step - 1u);
        }
    }
    d->have = true;
    d->counter = out->counter;
    d->resyncs = s->n.resyncs;
    if (r == FG_SAMPLE) {
        d->samples++;
        for (unsigned i = 0; i < LINK_NY; ++i) {
            if ((s->used_mask & (1u << i)) != 0u) {
                FZ_CHECK(isfinite(out->y[i]));
                FZ_CHECK((out->valid & (1u << i)) != 0u);
            }
        }
    } else {
        d->faulted++;
    }
    FZ_CHECK(s->n.accepted == d->samples && s->n.faulted == d->faulted);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader rd = fz_make(data, size);
    fg_state s;
    delivered d;
    const uint8_t head = fz_u8(&rd);
    const bool mav = (head & 0x80u) != 0u;
    const uint32_t mask = mav ? 0xFFFFFFFFu : 0xFFFFu;

    memset(&d, 0, sizeof d);
    fg_init(&s, fg_used_mask(1u + (head & 3u)));
    FZ_CHECK(s.used_mask == (uint8_t)((1u << (1u + (head & 3u))) - 1u));
    while (fz_more(&rd)) {
        const uint8_t op = fz_u8(&rd);
        const fg_state before = s;
        link_sample out;
        fg_result r;
        memset(&out, 0, sizeof out);
        if ((op & 3u) == 3u || (mav && (op & 3u) == 2u)) {
            fg_sensor_timeout(&s);
            FZ_CHECK(s.n.sensor_timeouts == before.n.sensor_timeouts + 1u);
            continue;
        }
        if (!mav) {
            link_can_frame f;
            memset(&f, 0, sizeof f);
            f.id = (op & 3u) == 0u ? CAN_TIP : (op & 3u) == 1u ? CAN_FUS : fz_u32(&rd);
            f.len = fz_u8(&rd);
            fz_bytes(&rd, f.data, sizeof f.data);
            if ((op & 4u) != 0u) {
                f.data[7] = crc8_can_frame(f.id, f.data);
            }
            r = fg_can_frame(&s, &f, &out);
            if (r == FG_SAMPLE) { /* both halves passed length and CRC */
                FZ_CHECK(f.len == 8u && f.data[7] == crc8_can_frame(f.id, f.data));
            }
        } else {
            link_sample in;
            memset(&in, 0, sizeof in);
            if ((op & 3u) == 1u) {
                in.counter = s.last + (uint32_t)(int32_t)(int8_t)fz_u8(&rd);
            } else {
                in.counter = fz_u32(&rd);
            }
            in.time_usec = 0u;
            for (unsigned i = 0; i < LINK_NY; ++i) {
                in.y[i] = (double)fz_f32(&rd);
            }
            in.valid = fz_u8(&rd);
            r = fg_mav_sample(&s, &in, &out);
            if (r == FG_SAMPLE || r == FG_FAULTED) {
                FZ_CHECK(out.counter == in.counter);
            }
        }
        check_result(&before, &s, r, &out, mask, &d);
    }
    return 0;
}
