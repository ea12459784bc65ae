/* frame_guard.c - see frame_guard.h. */
#include "frame_guard.h"

#include <math.h>
#include <string.h>

#include "ase_hil_can.h"
#include "crc8.h"

enum { HALF_TIP = 0, HALF_FUS = 1 };

#define CAN_COUNTER_BITS 16u
#define MAV_COUNTER_BITS 32u

void fg_init(fg_state *s, uint8_t used_mask)
{
    memset(s, 0, sizeof *s);
    s->used_mask = (uint8_t)(used_mask & 0x0Fu);
}

uint8_t fg_used_mask(unsigned p)
{
    /* mask in unsigned, narrowed once: gcc's -Wconversion misreads a narrowed shift under
       -fsanitize=shift (the ASan+UBSan build) */
    const unsigned m = (p >= LINK_NY) ? 0x0Fu : ((1u << p) - 1u);
    return (uint8_t)(m & 0x0Fu);
}

fg_freshness fg_classify(uint32_t last, uint32_t now, unsigned bits, uint32_t *gap)
{
    const uint32_t mask = (bits >= 32u) ? 0xFFFFFFFFu : ((1u << bits) - 1u);
    const uint32_t d = (now - last) & mask;
    *gap = 0;
    if (d == 0u) {
        return FG_FRESH_REPEATED;
    }
    if (d > (mask >> 1)) { /* more than half the counter range ahead means behind */
        return FG_FRESH_STALE;
    }
    if (d == 1u) {
        return FG_FRESH_NEXT;
    }
    *gap = d - 1u;
    return FG_FRESH_SKIPPED;
}

/* A counter far from the last delivered sample: hold it until FG_JUMP_CONFIRM consecutive
   samples continue it (frame_guard.h). True when this one confirms it. */
static bool jump_confirmed(fg_state *s, uint32_t counter, uint32_t mask)
{
    if (s->have_cand && counter == s->cand) {
        /* the other half of the held CAN sample: the same candidate */
    } else if (s->have_cand && ((counter - s->cand) & mask) == 1u) {
        s->cand_run++;
    } else {
        s->have_cand = true;
        s->cand_run = 1u;
    }
    s->cand = counter;
    s->n.counter_errors++;
    if (s->cand_run >= FG_JUMP_CONFIRM) {
        s->have_cand = false;
        s->n.resyncs++;
        s->last = (counter - 1u) & mask; /* delivered as the next sample: no gap counted */
        return true;
    }
    s->n.jump_held++;
    s->reason = FG_R_JUMP;
    return false;
}

/* Reject a counter that is not ahead of the last delivered sample, or too far from it. */
static bool fresh_enough(fg_state *s, uint32_t counter, unsigned bits)
{
    const uint32_t mask = (bits >= 32u) ? 0xFFFFFFFFu : ((1u << bits) - 1u);
    uint32_t d;
    if (!s->have_last) {
        return true;
    }
    d = (counter - s->last) & mask;
    if (d == 0u) {
        s->n.repeated++;
        s->n.counter_errors++;
        s->reason = FG_R_REPEATED;
        return false;
    }
    if (d <= FG_JUMP_WINDOW) {
        return true;
    }
    if (mask - d < FG_JUMP_WINDOW) { /* at most FG_JUMP_WINDOW behind */
        s->n.stale++;
        s->n.counter_errors++;
        s->reason = FG_R_STALE;
        return false;
    }
    return jump_confirmed(s, counter, mask);
}

/* Record counter as delivered; a gap before it is counted once. */
static uint32_t deliver_counter(fg_state *s, uint32_t counter, unsigned bits)
{
    uint32_t gap = 0;
    if (s->have_last && fg_classify(s->last, counter, bits, &gap) == FG_FRESH_SKIPPED) {
        s->n.skipped++;
        s->n.skipped_samples += gap;
        s->n.counter_errors++;
    }
    s->have_last = true;
    s->last = counter;
    return gap;
}

static bool tip_in_range(double v)
{
    /* One range for both accelerometers (same DBC signal definition). */
    return isfinite(v) && ase_hil_can_sensor_tip_tip_accel_le_is_in_phys_range(v);
}

static bool fus_in_range(double v)
{
    return isfinite(v) && ase_hil_can_sensor_fus_fus_roll_is_in_phys_range(v);
}

/*
 * Check flags and values of the used sensors; unused ones are zeroed if unusable so a
 * NaN can never leak into the core. Returns FG_SAMPLE or FG_FAULTED.
 */
static fg_result check_values(fg_state *s, link_sample *out)
{
    fg_result r = FG_SAMPLE;
    for (unsigned i = 0; i < LINK_NY; ++i) {
        const bool used = (((unsigned)s->used_mask >> i) & 1u) != 0u;
        const bool ok = (i < 2u) ? tip_in_range(out->y[i]) : fus_in_range(out->y[i]);
        if (!ok) {
            out->y[i] = 0.0;
        }
        if (!used) {
            continue;
        }
        if (!ok) {
            if (r == FG_SAMPLE) {
                s->n.bad_value++;
                s->n.rx_errors++;
                s->reason = FG_R_VALUE;
            }
            r = FG_FAULTED;
        } else if ((((unsigned)out->valid >> i) & 1u) == 0u) {
            if (r == FG_SAMPLE) {
                s->n.sensor_invalid++;
                s->reason = FG_R_INVALID;
            }
            r = FG_FAULTED;
        }
    }
    if (r == FG_SAMPLE) {
        s->n.accepted++;
    } else {
        s->n.faulted++;
    }
    return r;
}

static void clear_pending(fg_state *s)
{
    s->half[HALF_TIP].present = false;
    s->half[HALF_FUS].present = false;
    s->corrupt[HALF_TIP] = FG_R_NONE;
    s->corrupt[HALF_FUS] = FG_R_NONE;
}

/* A sample is known (by its good half) but its other half was corrupt: deliver as faulted. */
static fg_result deliver_faulted(fg_state *s, uint16_t counter, link_sample *out)
{
    memset(out, 0, sizeof *out);
    out->counter = counter;
    out->gap = deliver_counter(s, counter, CAN_COUNTER_BITS);
    s->n.faulted++;
    clear_pending(s);
    return FG_FAULTED;
}

static fg_result deliver_pair(fg_state *s, link_sample *out)
{
    const fg_half *tip = &s->half[HALF_TIP];
    const fg_half *fus = &s->half[HALF_FUS];
    memset(out, 0, sizeof *out);
    out->counter = tip->counter;
    out->y[LINK_Y_TIP_LE] = tip->a;
    out->y[LINK_Y_TIP_TE] = tip->b;
    out->y[LINK_Y_FUS_ROLL] = fus->a;
    out->y[LINK_Y_FUS_YAW] = fus->b;
    out->valid = (uint8_t)((tip->valid & 0x3u) | (uint8_t)((fus->valid & 0x3u) << 2));
    out->gap = deliver_counter(s, tip->counter, CAN_COUNTER_BITS);
    clear_pending(s);
    return check_values(s, out);
}

/*
 * A frame of kind k failed length or CRC: its counter cannot be trusted, but the partner
 * frame's counter can. Frames come TIP k, FUS k, TIP k+1, ...: a corrupt frame with a
 * waiting partner faults that partner's sample; one without is marked so the partner
 * still to come faults it. Both halves corrupt: the sample is lost, nothing to answer.
 */
static fg_result corrupt_half(fg_state *s, int k, link_sample *out)
{
    const int other = 1 - k;
    if (s->corrupt[other] != FG_R_NONE) {
        s->corrupt[other] = FG_R_NONE;
        return FG_DROPPED;
    }
    s->corrupt[k] = s->reason;
    if (s->half[other].present) {
        return deliver_faulted(s, s->half[other].counter, out);
    }
    return FG_DROPPED;
}

static void decode_half(const link_can_frame *f, int k, fg_half *h)
{
    if (k == HALF_TIP) {
        struct ase_hil_can_sensor_tip_t m;
        (void)ase_hil_can_sensor_tip_unpack(&m, f->data, f->len);
        h->counter = m.sample_counter;
        h->a = ase_hil_can_sensor_tip_tip_accel_le_decode(m.tip_accel_le);
        h->b = ase_hil_can_sensor_tip_tip_accel_te_decode(m.tip_accel_te);
        h->valid = m.sensor_valid;
    } else {
        struct ase_hil_can_sensor_fus_t m;
        (void)ase_hil_can_sensor_fus_unpack(&m, f->data, f->len);
        h->counter = m.sample_counter;
        h->a = ase_hil_can_sensor_fus_fus_roll_decode(m.fus_roll);
        h->b = ase_hil_can_sensor_fus_fus_yaw_decode(m.fus_yaw);
        h->valid = m.sensor_valid;
    }
    h->present = true;
}

fg_result fg_can_frame(fg_state *s, const link_can_frame *f, link_sample *out)
{
    int k;
    fg_half h;

    s->reason = FG_R_NONE;
    if ((f->id & LINK_CAN_ERR_FLAG) != 0u) {
        s->n.error_frames++;
        s->n.rx_errors++;
        s->reason = FG_R_ERROR_FRAME;
        return FG_DROPPED;
    }
    /* exact match on the whole id word: 0x101 as an extended or remote frame is not ours */
    if (f->id == ASE_HIL_CAN_SENSOR_TIP_FRAME_ID) {
        k = HALF_TIP;
    } else if (f->id == ASE_HIL_CAN_SENSOR_FUS_FRAME_ID) {
        k = HALF_FUS;
    } else {
        k = -1;
    }
    if (k < 0) {
        s->n.unknown_id++;
        s->n.rx_errors++;
        s->reason = FG_R_UNKNOWN_ID;
        return FG_DROPPED;
    }
    if (f->len != ASE_HIL_CAN_SENSOR_TIP_LENGTH) {
        s->n.bad_length++;
        s->n.rx_errors++;
        s->reason = FG_R_LENGTH;
        return corrupt_half(s, k, out);
    }
    if (crc8_can_frame(f->id, f->data) != f->data[7]) {
        s->n.crc_errors++;
        s->reason = FG_R_CRC;
        return corrupt_half(s, k, out);
    }

    decode_half(f, k, &h);
    if (!fresh_enough(s, h.counter, CAN_COUNTER_BITS)) {
        return FG_DROPPED;
    }
    s->corrupt[k] = FG_R_NONE; /* a good frame of this kind supersedes a corrupt one */
    if (s->half[k].present) {
        if (s->half[k].counter == h.counter) { /* duplicate of a waiting half: keep the first */
            s->n.repeated++;
            s->n.counter_errors++;
            s->reason = FG_R_REPEATED;
            return FG_DROPPED;
        }
        s->n.incomplete++; /* its partner never came; this newer half replaces it */
    }
    s->half[k] = h;

    const int other = 1 - k;
    if (s->half[other].present && s->half[other].counter == h.counter) {
        return deliver_pair(s, out);
    }
    if (s->corrupt[other] != FG_R_NONE) {
        s->reason = s->corrupt[other]; /* counted when the corrupt partner came */
        return deliver_faulted(s, h.counter, out);
    }
    return FG_NONE;
}

fg_result fg_mav_sample(fg_state *s, const link_sample *in, link_sample *out)
{
    s->reason = FG_R_NONE;
    if (!fresh_enough(s, in->counter, MAV_COUNTER_BITS)) {
        return FG_DROPPED;
    }
    *out = *in;
    out->gap = deliver_counter(s, in->counter, MAV_COUNTER_BITS);
    return check_values(s, out);
}

void fg_sensor_timeout(fg_state *s)
{
    s->n.sensor_timeouts++;
}
