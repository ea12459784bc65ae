/*
 * test_h7_tim.c - h7_tim (TIM6, the 80 Hz control period) against a model of a basic
 * timer (RM0433 ch. 40): PSC is preloaded and takes effect at an update event (UG or
 * overflow), ARR likewise with ARPE; UG raises UIF unless URS; SR is rc_w0 (writing 0
 * clears a flag, writing 1 leaves it); the counter advances one step per PSC+1 timer
 * clocks and overflows after ARR.
 */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "h7_tim.h"
#include "regmodel.h"
#include "test_util.h"

#define OFF(f) offsetof(h7_tim_regs, f)
#define SR_OTHER (1u << 9) /* a flag the driver must leave alone (rc_w0) */

typedef struct {
    h7_tim_regs r;
    uint32_t psc_active, arr_active;
    uint32_t prescale; /* timer clocks into the current count */
    unsigned updates;
} tim_model;

static tim_model g_m;
static regmodel_dev g_dev;

static void update_event(tim_model *m, bool from_ug)
{
    m->psc_active = m->r.PSC;
    m->arr_active = m->r.ARR;
    m->r.CNT = 0u;
    m->prescale = 0u;
    if (!(from_ug && (m->r.CR1 & TIM_CR1_URS) != 0u)) {
        m->r.SR |= TIM_SR_UIF;
        m->updates++;
    }
}

static void tim_write(regmodel_dev *d, size_t off, h7_reg *reg, uint32_t v)
{
    tim_model *m = d->ctx;
    if (off == OFF(SR)) {
        *reg &= v; /* rc_w0 */
        return;
    }
    if (off == OFF(EGR)) {
        if ((v & TIM_EGR_UG) != 0u) {
            update_event(m, true);
        }
        return;
    }
    if ((off == OFF(PSC) || off == OFF(ARR)) && (m->r.CR1 & TIM_CR1_CEN) != 0u) {
        regmodel_violation("TIM6 reconfigured while counting");
    }
    *reg = v;
}

/* n timer clocks pass; returns the update events (overflows) among them */
static unsigned model_advance(uint64_t n)
{
    tim_model *m = &g_m;
    const unsigned before = m->updates;
    if ((m->r.CR1 & TIM_CR1_CEN) == 0u) {
        return 0u;
    }
    while (n > 0u) {
        const uint64_t per = (uint64_t)m->psc_active + 1u;
        const uint64_t to_next = ((uint64_t)m->arr_active - m->r.CNT) * per + (per - m->prescale);
        if (n < to_next) {
            const uint64_t t = m->prescale + n;
            m->r.CNT += (uint32_t)(t / per);
            m->prescale = (uint32_t)(t % per);
            break;
        }
        n -= to_next;
        update_event(m, false);
    }
    return m->updates - before;
}

static void model_reset(void)
{
    memset(&g_m, 0, sizeof g_m);
    regmodel_reset();
    g_dev = (regmodel_dev){"TIM6", &g_m.r, sizeof g_m.r, &g_m, NULL, tim_write};
    regmodel_add(&g_dev);
}

static void test_divisors(void)
{
    uint32_t psc = 0u;
    uint32_t arr = 0u;
    CHECK(h7_tim_divisors(200000000u, 80u, &psc, &arr) && psc == 39u && arr == 62499u);
    CHECK(h7_tim_divisors(240000000u, 80u, &psc, &arr) && (psc + 1u) * (arr + 1u) == 3000000u);
    CHECK(arr <= 65535u && psc <= 65535u);
    CHECK(h7_tim_divisors(200000000u, 1u, &psc, &arr) && (psc + 1u) * (arr + 1u) == 200000000u &&
          arr <= 65535u);
    CHECK(h7_tim_divisors(1000u, 1000u, &psc, &arr) && psc == 0u && arr == 0u);
    CHECK(!h7_tim_divisors(200000000u, 7u, &psc, &arr)); /* not exact */
    CHECK(!h7_tim_divisors(200000000u, 0u, &psc, &arr));
    CHECK(!h7_tim_divisors(50u, 80u, &psc, &arr)); /* timer clock below the rate */
}

static void test_period(void)
{
    model_reset();
    h7_tim t;
    CHECK(h7_tim_init(&t, &g_m.r, 200000000u, 80u));
    CHECK(regmodel_violations() == 0u);
    CHECK(g_m.psc_active == 39u && g_m.arr_active == 62499u); /* loaded by UG */
    CHECK(g_m.updates == 0u && (g_m.r.SR & TIM_SR_UIF) == 0u); /* URS: UG raised no UIF */
    CHECK((g_m.r.DIER & TIM_DIER_UIE) != 0u && (g_m.r.CR1 & TIM_CR1_CEN) != 0u);
    const uint64_t period = 200000000u / 80u;
    CHECK(model_advance(period - 1u) == 0u); /* exact: not one clock early */
    CHECK(model_advance(1u) == 1u);
    g_m.r.SR |= SR_OTHER;
    h7_tim_irq(&t);
    CHECK(t.ticks == 1u && (g_m.r.SR & TIM_SR_UIF) == 0u && (g_m.r.SR & SR_OTHER) != 0u);
    h7_tim_irq(&t); /* no UIF: no tick */
    CHECK(t.ticks == 1u);
    for (unsigned i = 1u; i < 80u; ++i) {
        CHECK(model_advance(period) == 1u);
        h7_tim_irq(&t);
    }
    CHECK(t.ticks == 80u && g_m.r.CNT == 0u && g_m.prescale == 0u); /* one second exactly */
    CHECK(!h7_tim_init(&t, &g_m.r, 200000000u, 7u));
}

int main(void)
{
    test_divisors();
    test_period();
    return test_report("test_h7_tim");
}
