/* h7_tim.c - see h7_tim.h. RM0433 rev 8 chapter 40 (basic timers TIM6/TIM7). */
#include "h7_tim.h"

#include <stddef.h>

bool h7_tim_divisors(uint32_t tim_hz, uint32_t rate_hz, uint32_t *psc, uint32_t *arr)
{
    if (rate_hz == 0u || tim_hz % rate_hz != 0u) {
        return false;
    }
    const uint32_t counts = tim_hz / rate_hz; /* = (psc + 1) (arr + 1) */
    if (counts == 0u) {
        return false; /* the timer clock is slower than the rate */
    }
    /* the smallest prescaler that lets the reload fit 16 bits: the finest resolution */
    for (uint32_t div = (counts - 1u) / 65536u + 1u; div <= 65536u && div <= counts; ++div) {
        if (counts % div == 0u && counts / div <= 65536u) {
            *psc = div - 1u;
            *arr = counts / div - 1u;
            return true;
        }
    }
    return false;
}

bool h7_tim_init(h7_tim *t, h7_tim_regs *regs, uint32_t tim_hz, uint32_t rate_hz)
{
    uint32_t psc = 0u;
    uint32_t arr = 0u;
    if (t == NULL || regs == NULL || !h7_tim_divisors(tim_hz, rate_hz, &psc, &arr)) {
        return false;
    }
    t->regs = regs;
    t->psc = psc;
    t->arr = arr;
    t->ticks = 0u;
    h7_wr(&regs->CR1, 0u); /* stopped while configured */
    h7_wr(&regs->PSC, psc);
    h7_wr(&regs->ARR, arr);
    /* PSC is buffered: the UG event loads it now. URS first, so UG does not raise UIF. */
    h7_wr(&regs->CR1, TIM_CR1_URS | TIM_CR1_ARPE);
    h7_wr(&regs->EGR, TIM_EGR_UG);
    h7_wr(&regs->SR, 0u);
    h7_wr(&regs->DIER, TIM_DIER_UIE);
    h7_wr(&regs->CR1, TIM_CR1_URS | TIM_CR1_ARPE | TIM_CR1_CEN);
    return true;
}

void h7_tim_irq(h7_tim *t)
{
    if ((h7_rd(&t->regs->SR) & TIM_SR_UIF) != 0u) {
        h7_wr(&t->regs->SR, ~TIM_SR_UIF); /* rc_w0: a 0 clears UIF, the 1s leave the rest */
        t->ticks = t->ticks + 1u;
    }
}
