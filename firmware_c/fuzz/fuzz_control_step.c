/*
 * fuzz_control_step.c - the ports' control step (src/link/control_step.c) with the real
 * core behind it (rac_step, every block and guard), on fuzzed frames and samples: what the
 * frame guard lets through reaches the core, and whatever reaches it the command that goes
 * out must be finite and inside the saturation limits in force.
 *
 * Input: byte 0 picks the design (rac_design_table index, or block 5's database pick
 * "auto" as ase_rac --case auto), byte 1 the consecutive timeouts before the fault; then
 * records until the input ends, op byte then its operands:
 *   0 a CAN frame: bit 3 SENSOR_FUS (else TIP), bit 4 sealed (byte 7 = CRC-8); len, 8 bytes;
 *   1 an ASE_HIL_SENSOR sample: counter = last + signed byte, 4 floats (any bits), valid;
 *   2 end of period: step on the ready sample, else cs_timeout (and step on held data when
 *     it says so);
 *   3 engage (bit 3) or disengage;
 *   4 a burst of n periods (byte) of a sine on every sensor: amplitude (float bits),
 *     frequency (byte, 0.1 Hz steps), valid mask: samples with consecutive counters, each
 *     stepped on (so the core can switch on, identify and act);
 *   5 a parameter write, as PARAM_SET does (app.c): index byte, float; the table's range
 *     check, the core's cross-field check, then rac_set_params.
 * Invariants: every command sent is finite and |u[i]| <= u_limit_deg[i] of the parameters
 * in force at that step, in every mode (a fade included: the finding fixed in
 * rac_controller.c's neutral_or_fade, docs/quality.md); a fresh step echoes the counter of
 * the sample it stepped on; the steps counted are the steps taken; a write the table and
 * rac_params_check accept, the core accepts.
 */
#include "fuzz_util.h"

#include <math.h>

#include "control_step.h"
#include "crc8.h"
#include "param_table.h"
#include "rac/rac_controller.h"
#include "rac_design_table.h"

#define MAX_STEPS 600u /* per input: a few hundred core steps keep an input in the ms */

typedef struct {
    rac_controller *c;
    uint32_t commands;
    uint32_t last_echo;
} sink_ctx;

static rac_controller g_c;

/* The command of a step, checked against the saturation in force at that step (the core
   reads its parameters at the step; nothing changes them between the step and here). */
static void on_command(void *ctx, const rac_real u[RAC_M], uint32_t echo)
{
    sink_ctx *k = ctx;
    const rac_params *p = rac_get_params(k->c);
    for (unsigned i = 0; i < RAC_M; ++i) {
        FZ_CHECK(isfinite(u[i]));
        FZ_CHECK(fabs((double)u[i]) <= (double)p->u_limit_deg[i]);
    }
    k->commands++;
    k->last_echo = echo;
}

static void step(cs_state *s, sink_ctx *k, bool fresh, unsigned *steps)
{
    const uint32_t before = s->n.steps;
    const uint32_t commands = k->commands;
    const uint32_t counter = s->ready.counter;
    cs_step(s, fresh);
    (*steps)++;
    FZ_CHECK(s->n.steps == before + 1u && k->commands == commands + 1u);
    if (fresh) {
        FZ_CHECK(k->last_echo == counter && s->echo == counter);
    }
}

static void end_period(cs_state *s, sink_ctx *k, unsigned *steps)
{
    if (cs_ready(s)) {
        step(s, k, true, steps);
    } else if (cs_timeout(s)) {
        step(s, k, false, steps);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader rd = fz_make(data, size);
    rac_params prm;
    cs_state s;
    sink_ctx k;
    unsigned steps = 0u;
    const unsigned pick = fz_u8(&rd) % (rac_design_count + 1u);
    const uint32_t timeout_periods = fz_u8(&rd) % 8u;

    rac_params_default(&prm);
    FZ_CHECK(rac_init(&g_c, &rac_design_table[pick < rac_design_count ? pick : 0u], &prm) ==
             RAC_OK);
    if (pick == rac_design_count) {
        FZ_CHECK(rac_set_database(&g_c, rac_design_table, (uint16_t)rac_design_count) == RAC_OK);
    }
    memset(&k, 0, sizeof k);
    k.c = &g_c;
    const cs_sink sink = {&k, NULL, NULL, NULL, on_command};
    cs_init(&s, &g_c, timeout_periods, &sink);

    while (fz_more(&rd) && steps < MAX_STEPS) {
        const uint8_t op = fz_u8(&rd);
        switch (op % 6u) {
        case 0: {
            link_can_frame f;
            memset(&f, 0, sizeof f);
            f.id = (op & 8u) != 0u ? 0x102u : 0x101u;
            f.len = fz_u8(&rd);
            fz_bytes(&rd, f.data, sizeof f.data);
            if ((op & 16u) != 0u) {
                f.data[7] = crc8_can_frame(f.id, f.data);
            }
            cs_can_frame(&s, &f);
            break;
        }
        case 1: {
            link_sample in;
            memset(&in, 0, sizeof in);
            in.counter = s.guard.last + (uint32_t)(int32_t)(int8_t)fz_u8(&rd);
            for (unsigned i = 0; i < LINK_NY; ++i) {
                in.y[i] = (double)fz_f32(&rd);
            }
            in.valid = fz_u8(&rd);
            cs_mav_sample(&s, &in);
            break;
        }
        case 2:
            end_period(&s, &k, &steps);
            break;
        case 3:
            rac_engage(&g_c, (op & 8u) != 0u);
            break;
        case 4: {
            const unsigned n = fz_u8(&rd);
            const float amp = fz_f32(&rd);
            const double hz = 0.1 * (double)fz_u8(&rd);
            const uint8_t valid = fz_u8(&rd);
            for (unsigned j = 0; j < n && steps < MAX_STEPS; ++j) {
                link_sample in;
                memset(&in, 0, sizeof in);
                in.counter = s.guard.last + 1u;
                const double w = sin(6.283185307179586 * hz * (double)in.counter / 80.0);
                for (unsigned i = 0; i < LINK_NY; ++i) {
                    in.y[i] = (double)amp * w * (i < 2u ? 1.0 : 0.2);
                }
                in.valid = valid;
                cs_mav_sample(&s, &in);
                end_period(&s, &k, &steps);
            }
            break;
        }
        default: {
            const unsigned i = fz_u8(&rd) % prm_count();
            const double v = (double)fz_f32(&rd);
            rac_params next = *rac_get_params(&g_c);
            if (prm_set_at(&next, i, v) == PRM_OK && rac_params_check(&next) == RAC_OK) {
                FZ_CHECK(rac_set_params(&g_c, &next) == RAC_OK);
            }
            break;
        }
        }
    }
    FZ_CHECK(s.n.steps == steps);
    return 0;
}
