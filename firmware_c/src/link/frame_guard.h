/*
 * frame_guard.h - validation of received sensor data before it reaches the controller.
 *
 * CAN lane: length, CRC-8, SampleCounter freshness (16-bit, wrapping) and assembly of
 * SENSOR_TIP + SENSOR_FUS of the same counter into one sample. MAVLink lane: freshness
 * (32-bit) of ASE_HIL_SENSOR. Both: plant validity flags, NaN and physical range.
 *
 * Pure functions over a caller-owned state, no I/O: the port feeds frames in and acts
 * on the result. Every rejection increments a named counter.
 */
#ifndef RAC_LINK_FRAME_GUARD_H
#define RAC_LINK_FRAME_GUARD_H

#include <stdbool.h>
#include <stdint.h>

#include "link_types.h"

/*
 * The first four are the counters ASE_CTRL_STATUS carries; the rest break them down.
 * rx_errors includes bad_value (NaN/out of range is a malformed sample).
 */
typedef struct {
    uint32_t crc_errors;      /* sensor frames with a bad CRC-8 */
    uint32_t counter_errors;  /* repeated + stale frames dropped, and gaps (one per gap) */
    uint32_t rx_errors;       /* wrong length, unknown id/format, error frames, bad values */
    uint32_t sensor_timeouts; /* periods without a fresh sample (reported by the port) */

    uint32_t repeated;        /* counter equal to the last accepted one (or a duplicate half) */
    uint32_t stale;           /* counter behind the last accepted one */
    uint32_t skipped;         /* samples accepted after a gap */
    uint32_t skipped_samples; /* samples missing in those gaps */
    uint32_t bad_length;      /* sensor id with DLC != 8 */
    uint32_t unknown_id;      /* id not a sensor frame, extended or remote frame */
    uint32_t error_frames;    /* CAN error frames (bus/controller errors) */
    uint32_t bad_value;       /* NaN, Inf or outside the DBC physical range */
    uint32_t sensor_invalid;  /* a used sensor flagged invalid by the plant */
    uint32_t incomplete;      /* half-samples abandoned (partner never came) */
    uint32_t accepted;        /* good samples delivered */
    uint32_t faulted;         /* samples delivered as faulted (see FG_FAULTED) */
    uint32_t jump_held;       /* frames held, not adopted: counter beyond FG_JUMP_WINDOW */
    uint32_t resyncs;         /* such jumps adopted after FG_JUMP_CONFIRM consecutive samples */
} fg_counters;

typedef enum {
    FG_NONE = 0, /* frame taken; waiting for its partner frame */
    FG_SAMPLE,   /* *out is a complete, fresh, valid sample */
    FG_FAULTED,  /* *out->counter names a fresh sample whose data was rejected (bad CRC or
                    length of one half, NaN, range, invalid flag): step in fault on held data
                    and answer that counter, so a lockstep plant is not left waiting */
    FG_DROPPED   /* frame rejected; nothing to step on */
} fg_result;

/* Why the last frame was dropped or faulted (for logs and tests). */
typedef enum {
    FG_R_NONE = 0,
    FG_R_ERROR_FRAME,
    FG_R_UNKNOWN_ID,
    FG_R_LENGTH,
    FG_R_CRC,
    FG_R_REPEATED,
    FG_R_STALE,
    FG_R_VALUE,
    FG_R_INVALID,
    FG_R_JUMP    /* counter far from the last sample: held as a candidate (see below) */
} fg_reason;

/*
 * Freshness no single frame can poison. A counter at most FG_JUMP_WINDOW samples ahead of
 * the last delivered one is taken (a gap is counted); one at most FG_JUMP_WINDOW behind is
 * stale. Any other counter (far ahead, or far behind: the sender restarted) is held as a
 * candidate and dropped, and adopted only when FG_JUMP_CONFIRM consecutive samples continue
 * it (the last of them is delivered, the jump counted as a resync). So one forged frame with
 * a counter 2^31 ahead is counted and changes nothing, while genuine frames keep flowing;
 * a real jump (a restarted plant) costs FG_JUMP_CONFIRM - 1 samples. 256 samples (3.2 s at
 * 80 Hz) is longer than any bus silence the rig flies.
 */
#define FG_JUMP_WINDOW 256u
#define FG_JUMP_CONFIRM 3u

typedef enum {
    FG_FRESH_NEXT = 0, /* exactly one ahead */
    FG_FRESH_SKIPPED,  /* more than one ahead (gap) */
    FG_FRESH_REPEATED, /* equal */
    FG_FRESH_STALE     /* behind */
} fg_freshness;

/* One half of a CAN sample (TIP or FUS) waiting for its partner. */
typedef struct {
    bool present;
    uint16_t counter;
    double a, b;   /* TIP: LE, TE (g); FUS: roll, yaw (deg) */
    uint8_t valid; /* SensorValid bits 0..1 */
} fg_half;

typedef struct {
    uint8_t used_mask;  /* sensors the controller uses (bit i = y[i]); others are not checked */
    bool have_last;
    bool have_cand;     /* a far counter is held (FG_JUMP_WINDOW) */
    uint8_t cand_run;   /* consecutive samples that continued it */
    uint32_t last;      /* counter of the last sample delivered (good or faulted) */
    uint32_t cand;      /* the held counter */
    fg_half half[2];    /* [0] = SENSOR_TIP, [1] = SENSOR_FUS */
    fg_reason corrupt[2]; /* FG_R_CRC/FG_R_LENGTH: such a frame of that kind came since the
                             last sample; FG_R_NONE: none */
    fg_reason reason;
    fg_counters n;
} fg_state;

/* used_mask: bit i set when y[i] feeds the controller (see fg_used_mask). */
void fg_init(fg_state *s, uint8_t used_mask);
/* Mask of the first p sensors (the core uses y[0..p-1]). */
uint8_t fg_used_mask(unsigned p);

/* Classify counter now against last with wrap-around over (bits) bits (1..32). */
fg_freshness fg_classify(uint32_t last, uint32_t now, unsigned bits, uint32_t *gap);

/* CAN lane: one received frame (data or error frame). *out is written on SAMPLE/FAULTED. */
fg_result fg_can_frame(fg_state *s, const link_can_frame *f, link_sample *out);
/* MAVLink lane: one decoded ASE_HIL_SENSOR. *out is written on SAMPLE/FAULTED. */
fg_result fg_mav_sample(fg_state *s, const link_sample *in, link_sample *out);
/* The port saw a period without a fresh sample. */
void fg_sensor_timeout(fg_state *s);

#endif
