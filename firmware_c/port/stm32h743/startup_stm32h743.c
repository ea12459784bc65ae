/*
 * startup_stm32h743.c - vector table and reset of the flight image.
 *
 * Reset: FPU on (before any floating-point instruction), .data copied from flash, .bss
 * zeroed, instruction and data caches on (everything the core writes is in DTCM, which the
 * cache does not cover, and the peripherals are Device memory: nothing to maintain), main.
 * The stack sits at the bottom of DTCM (stm32h743.ld), so an overflow faults on the
 * unmapped address below 0x20000000 instead of overwriting the controller state.
 * Unexpected interrupts and faults stop the controller (board_halt): it falls silent on
 * CAN, which the plant side detects as a timeout; no half-working controller.
 */
#include <stddef.h>
#include <stdint.h>

#include "board.h"
#include "h7_regs.h"

extern uint32_t fw_data_start[];
extern uint32_t fw_data_end[];
extern const uint32_t fw_data_load[];
extern uint32_t fw_bss_start[];
extern uint32_t fw_bss_end[];
extern uint32_t fw_stack_top[];

int main(void);
void Reset_Handler(void);
void Default_Handler(void);
void TIM6_DAC_IRQHandler(void);
void USART3_IRQHandler(void);

#define SCB_CCR (*(h7_reg *)0xE000ED14u)
#define SCB_CCR_DC (1u << 16)
#define SCB_CCR_IC (1u << 17)
#define SCB_CCSIDR (*(h7_reg *)0xE000ED80u)
#define SCB_CSSELR (*(h7_reg *)0xE000ED84u)
#define SCB_ICIALLU (*(h7_reg *)0xE000EF50u)
#define SCB_DCISW (*(h7_reg *)0xE000EF60u)

static void barrier(void)
{
    __asm__ volatile("dsb\n\tisb" ::: "memory");
}

/* ARMv7-M ARM B2.2.7 / Cortex-M7 TRM 3.5: invalidate, then enable. */
static void caches_on(void)
{
    SCB_ICIALLU = 0u;
    barrier();
    SCB_CCR |= SCB_CCR_IC;
    barrier();
    SCB_CSSELR = 0u; /* level 1 data cache */
    barrier();
    const uint32_t ccsidr = SCB_CCSIDR;
    const uint32_t sets = ((ccsidr >> 13) & 0x7FFFu) + 1u;
    const uint32_t ways = ((ccsidr >> 3) & 0x3FFu) + 1u;
    for (uint32_t s = 0u; s < sets; ++s) {
        for (uint32_t w = 0u; w < ways; ++w) {
            SCB_DCISW = (s << 5) | (w << 30); /* 32-byte lines, 4 ways */
        }
    }
    barrier();
    SCB_CCR |= SCB_CCR_DC;
    barrier();
}

void Reset_Handler(void)
{
    H7_SCB_CPACR |= (0xFu << 20); /* CP10, CP11: full access */
    barrier();
    /* sizes from the linker's addresses as integers (the symbols are distinct objects) */
    const size_t data_words = ((uintptr_t)fw_data_end - (uintptr_t)fw_data_start) / 4u;
    const size_t bss_words = ((uintptr_t)fw_bss_end - (uintptr_t)fw_bss_start) / 4u;
    for (size_t i = 0u; i < data_words; ++i) {
        fw_data_start[i] = fw_data_load[i];
    }
    for (size_t i = 0u; i < bss_words; ++i) {
        fw_bss_start[i] = 0u;
    }
    caches_on();
    (void)main();
    board_halt();
}

void Default_Handler(void)
{
    board_halt();
}

#define D ((uintptr_t)Default_Handler)
#define D10 D, D, D, D, D, D, D, D, D, D

/* ARMv7-M: 16 system entries, then the STM32H743's 150 interrupts (RM0433 table 141). */
__attribute__((section(".isr_vector"), used)) static const uintptr_t g_vectors[16 + H7_IRQ_COUNT] = {
    (uintptr_t)fw_stack_top,
    (uintptr_t)Reset_Handler,
    D, D, D, D, D, 0u, 0u, 0u, 0u, D, D, 0u, D, D, /* NMI .. SysTick */
    D10, D, D, D, D, D, D, D, D, D, /* IRQ 0..18 */
    D, /* 19 FDCAN1_IT0: polled, not enabled */
    D10, D, D, D, D, D, D, D, D, D, /* 20..38 */
    (uintptr_t)USART3_IRQHandler,   /* 39 */
    D10, D, D, D, D, /* 40..53 */
    (uintptr_t)TIM6_DAC_IRQHandler, /* 54 */
    D10, D10, D10, D10, D10, D10, D10, D10, D10, D, D, D, D, D, /* 55..149 */
};
_Static_assert(sizeof g_vectors / sizeof g_vectors[0] == 16u + H7_IRQ_COUNT, "vector count");
