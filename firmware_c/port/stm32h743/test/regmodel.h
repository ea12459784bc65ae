/*
 * regmodel.h - the register model the board code is tested against on the host.
 *
 * The drivers are compiled with H7_REG_MODEL, so every h7_rd/h7_wr lands here instead of
 * on hardware. A test places plain structs (h7_rcc_regs, h7_fdcan_regs, ...) in RAM and
 * registers each with a behavioural model: callbacks that see every access in order and
 * act like the peripheral where the driver depends on it (a ready flag that comes only
 * after some polls, a field writable only in configuration mode, write-1-to-clear bits, a
 * FIFO index that advances). An access to memory no model claims is plain load/store.
 * Models record what RM0433 forbids (a protected write outside configuration mode, a clock
 * switch with too few flash wait states) as violations the tests assert are absent, and
 * tests with a deliberately wrong sequence assert that the models do see them.
 */
#ifndef RAC_REGMODEL_H
#define RAC_REGMODEL_H

#include <stddef.h>
#include <stdint.h>

#include "h7_regs.h"

typedef struct regmodel_dev regmodel_dev;
struct regmodel_dev {
    const char *name;
    volatile void *base;
    size_t size;          /* bytes */
    void *ctx;
    /* called before the stored value is returned (may update it) */
    void (*on_read)(regmodel_dev *d, size_t offset, h7_reg *reg);
    /* decides what a write does to the stored value (NULL: plain store) */
    void (*on_write)(regmodel_dev *d, size_t offset, h7_reg *reg, uint32_t value);
};

#define REGMODEL_MAX_DEVS 8u
#define REGMODEL_MAX_VIOLATIONS 16u

void regmodel_reset(void);
void regmodel_add(regmodel_dev *d);
/* Record a rule broken by the driver (printed, counted). */
void regmodel_violation(const char *fmt, ...);
unsigned regmodel_violations(void);
/* Accesses seen since regmodel_reset (reads, writes). */
unsigned long regmodel_reads(void);
unsigned long regmodel_writes(void);

#endif
