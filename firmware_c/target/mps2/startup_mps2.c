/*
 * startup_mps2.c - reset and fault handling of the QEMU test images: FPU on, .data
 * copied, .bss zeroed, exit(main()) so that stdio is flushed and the exit code reaches
 * QEMU (semihost.c). A fault prints its status registers and exits 3, so a crashing test
 * fails at once instead of hanging until the ctest timeout.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "semihost.h"

extern uint32_t tgt_data_start[];
extern uint32_t tgt_data_end[];
extern const uint32_t tgt_data_load[];
extern uint32_t tgt_bss_start[];
extern uint32_t tgt_bss_end[];
extern uint32_t tgt_stack_top[];

int main(void);
void Reset_Handler(void);
void Fault_Handler(void);

#define SCB_CPACR (*(volatile uint32_t *)0xE000ED88u)
#define SCB_CFSR (*(volatile uint32_t *)0xE000ED28u)
#define SCB_HFSR (*(volatile uint32_t *)0xE000ED2Cu)
#define SCB_MMFAR (*(volatile uint32_t *)0xE000ED34u)
#define SCB_BFAR (*(volatile uint32_t *)0xE000ED38u)
#define SCB_ICSR (*(volatile uint32_t *)0xE000ED04u)

static void put_hex(const char *label, uint32_t v)
{
    char buf[20];
    size_t n = 0;
    buf[n++] = ' ';
    while (*label != '\0' && n < 8u) {
        buf[n++] = *label++;
    }
    buf[n++] = '=';
    for (int s = 28; s >= 0; s -= 4) {
        buf[n++] = "0123456789abcdef"[(v >> (unsigned)s) & 0xFu];
    }
    semihost_write(2, buf, n);
}

void Fault_Handler(void)
{
    static const char msg[] = "target: fault, exception";
    semihost_write(2, msg, sizeof msg - 1u);
    put_hex("num", SCB_ICSR & 0x1FFu);
    put_hex("CFSR", SCB_CFSR);
    put_hex("HFSR", SCB_HFSR);
    put_hex("MMFAR", SCB_MMFAR);
    put_hex("BFAR", SCB_BFAR);
    semihost_write(2, "\n", 1u);
    semihost_exit(3);
}

void Reset_Handler(void)
{
    /* CP10/CP11 full access before any floating-point instruction (the compiler may use
       FP registers for copies too, so this comes first and needs the barriers). */
    SCB_CPACR |= (0xFu << 20);
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    const size_t data_words = (size_t)(tgt_data_end - tgt_data_start);
    for (size_t i = 0; i < data_words; ++i) {
        tgt_data_start[i] = tgt_data_load[i];
    }
    const size_t bss_words = (size_t)(tgt_bss_end - tgt_bss_start);
    for (size_t i = 0; i < bss_words; ++i) {
        tgt_bss_start[i] = 0u;
    }
    exit(main());
}

/* Cortex-M core exceptions only: the tests enable no peripheral interrupt. */
__attribute__((section(".isr_vector"), used)) static const uintptr_t g_vectors[16] = {
    (uintptr_t)tgt_stack_top,    (uintptr_t)Reset_Handler,  (uintptr_t)Fault_Handler, /* NMI */
    (uintptr_t)Fault_Handler, /* HardFault */
    (uintptr_t)Fault_Handler, /* MemManage */
    (uintptr_t)Fault_Handler, /* BusFault */
    (uintptr_t)Fault_Handler, /* UsageFault */
    0u, 0u, 0u, 0u,
    (uintptr_t)Fault_Handler, /* SVCall */
    (uintptr_t)Fault_Handler, /* DebugMon */
    0u,
    (uintptr_t)Fault_Handler, /* PendSV */
    (uintptr_t)Fault_Handler, /* SysTick (never enabled: the counter is read, not used) */
};
