/* insn_count.c - see insn_count.h. SysTick is part of every Cortex-M core (ARMv7-M ARM
   B3.3), so this runs unchanged on the M7 (mps2-an500) and the M4F (mps2-an386). */
#include "insn_count.h"

#define SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define SYST_CSR_ENABLE 0x1u
#define SYST_CSR_CLKSOURCE_CPU 0x4u
#define SYST_MASK 0x00FFFFFFu

void insn_count_init(void)
{
    SYST_CSR = 0u;
    SYST_RVR = SYST_MASK;
    SYST_CVR = 0u; /* any write clears it; it reloads from RVR on the next tick */
    SYST_CSR = SYST_CSR_ENABLE | SYST_CSR_CLKSOURCE_CPU;
}

uint32_t insn_count_ticks(void)
{
    return SYST_CVR & SYST_MASK;
}

uint32_t insn_count_elapsed(uint32_t start, uint32_t now)
{
    return (start - now) & SYST_MASK; /* counts down */
}

uint32_t insn_count_known_loop(uint32_t iterations)
{
    register uint32_t n __asm__("r0") = iterations;
    const uint32_t t0 = insn_count_ticks();
    __asm__ volatile("1:\n\t"
                     "subs %0, %0, #1\n\t"
                     "bne 1b"
                     : "+r"(n)
                     :
                     : "cc");
    return insn_count_elapsed(t0, insn_count_ticks());
}
