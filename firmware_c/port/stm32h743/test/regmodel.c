/* regmodel.c - see regmodel.h. */
#include "regmodel.h"

#include <stdarg.h>
#include <stdio.h>

static regmodel_dev *g_devs[REGMODEL_MAX_DEVS];
static unsigned g_n_devs;
static unsigned g_violations;
static unsigned long g_reads;
static unsigned long g_writes;

void regmodel_reset(void)
{
    g_n_devs = 0u;
    g_violations = 0u;
    g_reads = 0u;
    g_writes = 0u;
}

void regmodel_add(regmodel_dev *d)
{
    if (g_n_devs < REGMODEL_MAX_DEVS) {
        g_devs[g_n_devs++] = d;
    }
}

void regmodel_violation(const char *fmt, ...)
{
    va_list ap;
    g_violations++;
    (void)fputs("  regmodel: ", stdout);
    va_start(ap, fmt);
    (void)vprintf(fmt, ap);
    va_end(ap);
    (void)fputc('\n', stdout);
}

unsigned regmodel_violations(void)
{
    return g_violations;
}

unsigned long regmodel_reads(void)
{
    return g_reads;
}

unsigned long regmodel_writes(void)
{
    return g_writes;
}

static regmodel_dev *find(const volatile void *reg, size_t *offset)
{
    const uintptr_t a = (uintptr_t)reg;
    for (unsigned i = 0u; i < g_n_devs; ++i) {
        const uintptr_t b = (uintptr_t)g_devs[i]->base;
        if (a >= b && a < b + g_devs[i]->size) {
            *offset = (size_t)(a - b);
            return g_devs[i];
        }
    }
    return NULL;
}

uint32_t h7_rd(const h7_reg *reg)
{
    size_t off = 0u;
    regmodel_dev *d = find(reg, &off);
    g_reads++;
    if (d != NULL && d->on_read != NULL) {
        d->on_read(d, off, (h7_reg *)(uintptr_t)reg);
    }
    return *reg;
}

void h7_wr(h7_reg *reg, uint32_t value)
{
    size_t off = 0u;
    regmodel_dev *d = find(reg, &off);
    g_writes++;
    if (d != NULL && d->on_write != NULL) {
        d->on_write(d, off, reg, value);
    } else {
        *reg = value;
    }
}
