/*
 * replay.h - the shared test vectors replayed through the controller core, on the host and
 * on the target (target/replay.c). The host build writes what it computed as C source
 * (rp_trace below, rac_host_trace.c in the build directory); the target builds compile
 * that in and compare against it: bit for bit in double (Cortex-M7), by signal-to-noise
 * ratio in single precision (Cortex-M4F).
 */
#ifndef RAC_TARGET_REPLAY_H
#define RAC_TARGET_REPLAY_H

#include <stdint.h>

#include "rac/rac_controller.h"

/* Longest vector (tests/test_rac_binding.py allows up to 1000 samples). */
#define RP_MAX_N 1000u

/* Block 5's result at the end of a replay (rac_report's pick fields). */
typedef struct {
    uint8_t source;                 /* rac_pick_source */
    uint8_t nearest_case_id;
    uint8_t runner_up_case_id;
    rac_real pick_residual;
    rac_real select_residual;
    rac_real runner_up_residual;
} rp_pick;

/* One replay as the host's double build ran it. */
typedef struct {
    const char *name;               /* vector name, "auto_" + name for the block 5 run */
    uint16_t n;
    const rac_real (*u)[RAC_M];     /* commands after each step */
    const rac_real *id_error;
    const uint8_t *mode;
    const uint8_t *id_state;
    int16_t selected;               /* block 5's pick at the end (RAC_SELECT_NO_MATCH) */
    rp_pick pick;                   /* ... how, and at what signature distances */
    uint16_t horizon;               /* predictability horizon of the double build (replay.c) */
} rp_trace;

extern const rp_trace rp_host_trace[];
extern const unsigned rp_host_trace_count;

#endif
