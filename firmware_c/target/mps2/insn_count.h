/*
 * insn_count.h - instructions executed, counted under QEMU with -icount shift=0.
 *
 * With -icount shift=0 QEMU's virtual clock advances exactly 1 ns per guest instruction,
 * and every timer of the board is driven by that clock. SysTick on the processor clock
 * (mps2: 25 MHz, 40 ns per tick) therefore counts one tick per 40 instructions. The
 * ratio is not assumed: insn_count_calibrate() times a loop of known length (2
 * instructions per iteration) and the caller checks the result (target/replay.c). On
 * hardware the same code counts CPU cycles / 40, which is no instruction count; the
 * numbers are only meaningful under QEMU -icount.
 */
#ifndef RAC_TARGET_INSN_COUNT_H
#define RAC_TARGET_INSN_COUNT_H

#include <stdint.h>

/* Start SysTick free-running (24-bit, processor clock, no interrupt). */
void insn_count_init(void);
/* Current SysTick value (counts down, wraps at 2^24). */
uint32_t insn_count_ticks(void);
/* Ticks elapsed from `start` to `now` (both from insn_count_ticks; < 2^24 apart). */
uint32_t insn_count_elapsed(uint32_t start, uint32_t now);
/* Run `iterations` of a two-instruction loop (subs; bne) and return the ticks it took. */
uint32_t insn_count_known_loop(uint32_t iterations);

#endif
