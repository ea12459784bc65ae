/*
 * h7_clock.h - STM32H743 clock tree: LDO supply, voltage scaling, HSE, PLL1 and the bus
 * prescalers, in the order RM0433 requires (section 8.4 and 6.8.2), with every wait bounded.
 *
 * PLL1 from HSE: ref = HSE / M (1..16 MHz), VCO = ref * N, SYSCLK = VCO / P, the FDCAN
 * kernel clock = VCO / Q. AXI/AHB (HCLK) = SYSCLK / 2 and every APB = HCLK / 2, so the
 * APB1 timers run at HCLK (RM0433 table 56: x2 when the APB prescaler divides).
 * Two plans: 400 MHz at VOS1 (every silicon revision) and 480 MHz at VOS0 (revision V
 * only: VOS0 needs SYSCFG_PWRCR.ODEN and the 960 MHz VCO).
 */
#ifndef RAC_H7_CLOCK_H
#define RAC_H7_CLOCK_H

#include <stdbool.h>
#include <stdint.h>

#include "h7_regs.h"

typedef struct {
    uint32_t hse_hz;  /* external clock: 8 MHz on a NUCLEO-H743ZI (ST-LINK MCO) */
    bool hse_bypass;  /* an oscillator or MCO drives OSC_IN (no crystal) */
    uint8_t pllm;     /* DIVM1, 1..63 */
    uint16_t plln;    /* DIVN1, 4..512 */
    uint8_t pllp;     /* DIVP1, 2..128, even */
    uint8_t pllq;     /* DIVQ1, 1..128 */
    bool vos0;        /* 480 MHz: VOS0 (overdrive), revision V silicon only */
} h7_clock_config;

/* What the registers are set to and the frequencies that result. */
typedef struct {
    uint32_t sysclk_hz;
    uint32_t hclk_hz;     /* AXI, AHB */
    uint32_t pclk1_hz;    /* APB1: USART3 kernel clock */
    uint32_t tim_hz;      /* APB1 timers: TIM6 */
    uint32_t fdcan_hz;    /* PLL1Q: FDCAN kernel clock */
    uint8_t pll_range;    /* PLLCFGR.PLL1RGE */
    uint8_t flash_latency; /* FLASH_ACR.LATENCY, wait states */
    uint8_t flash_wrhighfreq;
} h7_clock_plan;

typedef enum {
    H7_CLOCK_OK = 0,
    H7_CLOCK_E_CONFIG = -1,  /* a divider or frequency outside RM0433's limits */
    H7_CLOCK_E_TIMEOUT = -2, /* a ready flag never came (which: h7_clock_hw.failed_step) */
    H7_CLOCK_E_VERIFY = -3   /* a register did not read back what was written */
} h7_clock_status;

/* The registers the sequence touches (the real ones on the target, a model in tests). */
typedef struct {
    h7_rcc_regs *rcc;
    h7_pwr_regs *pwr;
    h7_flash_regs *flash;
    h7_syscfg_regs *syscfg;
    const char *failed_step; /* set by h7_clock_init on a timeout or verify failure */
} h7_clock_hw;

extern const h7_clock_config h7_clock_400mhz; /* HSE 8 MHz bypass: M 4, N 400, P 2, Q 10 */
extern const h7_clock_config h7_clock_480mhz; /* HSE 8 MHz bypass: M 4, N 480, P 2, Q 12 */

/* Check cfg against RM0433's limits and compute the plan (no register access). */
h7_clock_status h7_clock_plan_for(const h7_clock_config *cfg, h7_clock_plan *plan);
/* Run the sequence from the reset state (HSI, no PLL). plan: written on H7_CLOCK_OK. */
h7_clock_status h7_clock_init(h7_clock_hw *hw, const h7_clock_config *cfg, h7_clock_plan *plan);

#endif
