/*
 * h7_tim.h - a basic timer (TIM6) as the control period: an update interrupt at an exact
 * rate (80 Hz) from the APB1 timer clock. The ISR only counts ticks; the main loop steps
 * the controller when the count moves, and counts a deadline miss when it moved by more
 * than one (a step, or anything else, took longer than a period).
 */
#ifndef RAC_H7_TIM_H
#define RAC_H7_TIM_H

#include <stdbool.h>
#include <stdint.h>

#include "h7_regs.h"

typedef struct {
    h7_tim_regs *regs;
    uint32_t psc;                /* PSC register: prescaler - 1 */
    uint32_t arr;                /* ARR register: counts per period - 1 */
    volatile uint32_t ticks;     /* periods elapsed (ISR writes, main reads) */
} h7_tim;

/* Prescaler and reload for exactly rate_hz from tim_hz (false: no exact 16-bit pair). */
bool h7_tim_divisors(uint32_t tim_hz, uint32_t rate_hz, uint32_t *psc, uint32_t *arr);
/* Configure and start with the update interrupt enabled (the NVIC is the caller's). */
bool h7_tim_init(h7_tim *t, h7_tim_regs *regs, uint32_t tim_hz, uint32_t rate_hz);
/* The update interrupt's body. */
void h7_tim_irq(h7_tim *t);

#endif
