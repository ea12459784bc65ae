/*
 * test_h7_clock.c - h7_clock (supply, voltage scaling, HSE, PLL1, flash wait states, the
 * SYSCLK switch) against a model of RCC, PWR, FLASH and SYSCFG (RM0433 rev 8):
 *   - PWR_CR3 is write-once; ACTVOSRDY comes some polls after it; VOS may change only then;
 *     VOSRDY comes some polls after each change; SYSCFG_PWRCR.ODEN (VOS0) needs VOS1 ready
 *     and the SYSCFG clock;
 *   - HSERDY / PLL1RDY come some polls after HSEON / PLL1ON; HSEBYP only while HSE is off;
 *     the PLL registers only while PLL1 is off; PLL1 locks only with a valid configuration
 *     (HSE ready, input 1..16 MHz in the PLL1RGE range, VCO in range);
 *   - at the switch to PLL1 the model computes SYSCLK, AXI and APB clocks from the
 *     registers and checks them against the voltage scale's limits and the flash wait
 *     states against its own copy of RM0433 table 17; SWS follows SW some polls later.
 */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "h7_clock.h"
#include "regmodel.h"
#include "test_util.h"

typedef struct {
    h7_rcc_regs rcc;
    h7_pwr_regs pwr;
    h7_flash_regs flash;
    h7_syscfg_regs syscfg;
    uint32_t hse_hz;
    bool hse_dead;       /* fault injection: the oscillator never starts */
    bool pll_dead;       /* fault injection: PLL1 never locks */
    unsigned supply_wait, vos_wait, hse_wait, pll_wait, sws_wait;
    bool supply_written;
    bool vos0_pending;
    unsigned level;      /* 0: scale 3 (reset), 1: VOS1, 2: VOS0 */
    uint32_t sysclk_hz, hclk_hz, pclk1_hz;
    unsigned switches;
} clock_model;

static clock_model g_m;
static regmodel_dev g_dev_rcc, g_dev_pwr, g_dev_flash, g_dev_syscfg;

#define OFF(type, field) offsetof(type, field)

static bool pll_config_ok(const clock_model *m, uint32_t *vco)
{
    const uint32_t sel = m->rcc.PLLCKSELR;
    const uint32_t divm = (sel & RCC_PLLCKSELR_DIVM1_MASK) >> RCC_PLLCKSELR_DIVM1_SHIFT;
    if ((sel & RCC_PLLCKSELR_SRC_MASK) != RCC_PLLCKSELR_SRC_HSE ||
        (m->rcc.CR & RCC_CR_HSERDY) == 0u || divm == 0u) {
        return false;
    }
    const uint32_t ref = m->hse_hz / divm;
    const uint32_t rge = (m->rcc.PLLCFGR & RCC_PLLCFGR_PLL1RGE_MASK) >> RCC_PLLCFGR_PLL1RGE_SHIFT;
    static const uint32_t lo[4] = {1000000u, 2000000u, 4000000u, 8000000u};
    static const uint32_t hi[4] = {2000000u, 4000000u, 8000000u, 16000000u};
    if (ref < lo[rge] || ref > hi[rge]) {
        return false;
    }
    const uint32_t n = (m->rcc.PLL1DIVR & 0x1FFu) + 1u;
    const uint64_t v = (uint64_t)ref * n;
    const bool medium = (m->rcc.PLLCFGR & RCC_PLLCFGR_PLL1VCOSEL) != 0u;
    if (medium ? (v < 150000000u || v > 420000000u) : (v < 192000000u || v > 960000000u)) {
        return false;
    }
    *vco = (uint32_t)v;
    return true;
}

/* RM0433 table 17, transcribed independently of h7_clock.c: max AXI MHz per latency. */
static unsigned required_latency(uint32_t hclk_mhz, unsigned *wrhighfreq)
{
    *wrhighfreq = hclk_mhz <= 70u ? 0u : (hclk_mhz <= 185u ? 1u : (hclk_mhz <= 225u ? 2u : 3u));
    if (hclk_mhz <= 70u) {
        return 0u;
    }
    if (hclk_mhz <= 140u) {
        return 1u;
    }
    if (hclk_mhz <= 210u) {
        return 2u;
    }
    return hclk_mhz <= 225u ? 3u : 4u;
}

static uint32_t div_hpre(uint32_t f)
{
    return (f & 0x8u) ? (1u << ((f & 0x7u) + 1u)) : 1u; /* 0b1000 = /2, 0b1001 = /4, ... */
}

static uint32_t div_ppre(uint32_t f)
{
    return (f & 0x4u) ? (1u << ((f & 0x3u) + 1u)) : 1u; /* 0b100 = /2, ... */
}

static void on_switch_to_pll(clock_model *m)
{
    uint32_t vco = 0u;
    if ((m->rcc.CR & RCC_CR_PLL1RDY) == 0u || !pll_config_ok(m, &vco)) {
        regmodel_violation("SYSCLK switched to PLL1 before it locked");
        return;
    }
    const uint32_t p = ((m->rcc.PLL1DIVR >> 9) & 0x7Fu) + 1u;
    const uint32_t sys = vco / p;
    const uint32_t cpu = sys / div_hpre((m->rcc.D1CFGR >> RCC_D1CFGR_D1CPRE_SHIFT) & 0xFu);
    const uint32_t hclk = cpu / div_hpre(m->rcc.D1CFGR & 0xFu);
    const uint32_t apb1 = hclk / div_ppre((m->rcc.D2CFGR >> 4) & 0x7u);
    const uint32_t apb2 = hclk / div_ppre((m->rcc.D2CFGR >> 8) & 0x7u);
    const uint32_t apb3 = hclk / div_ppre((m->rcc.D1CFGR >> 4) & 0x7u);
    const uint32_t apb4 = hclk / div_ppre((m->rcc.D3CFGR >> 4) & 0x7u);
    const bool vos_ready = (m->pwr.D3CR & PWR_D3CR_VOSRDY) != 0u;
    const uint32_t sys_max = m->level == 2u ? 480000000u : (m->level == 1u ? 400000000u : 200000000u);
    const uint32_t hclk_max = m->level == 2u ? 240000000u : 200000000u;
    const uint32_t apb_max = m->level == 2u ? 120000000u : 100000000u;
    if (!vos_ready || cpu > sys_max) {
        regmodel_violation("CPU at %u Hz above the voltage scale's limit", (unsigned)cpu);
    }
    if (hclk > hclk_max || apb1 > apb_max || apb2 > apb_max || apb3 > apb_max || apb4 > apb_max) {
        regmodel_violation("a bus above its limit (AXI %u Hz)", (unsigned)hclk);
    }
    unsigned wrhf = 0u;
    const unsigned need = required_latency((hclk + 999999u) / 1000000u, &wrhf);
    const unsigned have = m->flash.ACR & FLASH_ACR_LATENCY_MASK;
    const unsigned have_wrhf = (m->flash.ACR & FLASH_ACR_WRHIGHFREQ_MASK) >> FLASH_ACR_WRHIGHFREQ_SHIFT;
    if (have < need || have_wrhf != wrhf) {
        regmodel_violation("flash LATENCY %u / WRHIGHFREQ %u for AXI %u Hz (need %u / %u)", have,
                           have_wrhf, (unsigned)hclk, need, wrhf);
    }
    m->sysclk_hz = cpu;
    m->hclk_hz = hclk;
    m->pclk1_hz = apb1;
    m->switches++;
}

static void rcc_write(regmodel_dev *d, size_t off, h7_reg *reg, uint32_t v)
{
    clock_model *m = d->ctx;
    const uint32_t old = *reg;
    if (off == OFF(h7_rcc_regs, CR)) {
        if ((old & RCC_CR_HSEON) != 0u && ((old ^ v) & RCC_CR_HSEBYP) != 0u) {
            regmodel_violation("HSEBYP changed while HSE is on");
            v = (v & ~RCC_CR_HSEBYP) | (old & RCC_CR_HSEBYP);
        }
        if ((v & RCC_CR_HSEON) != 0u && (old & RCC_CR_HSEON) == 0u) {
            m->hse_wait = m->hse_dead ? UINT32_MAX : 5u;
        }
        if ((v & RCC_CR_PLL1ON) != 0u && (old & RCC_CR_PLL1ON) == 0u) {
            uint32_t vco = 0u;
            const bool ok = pll_config_ok(m, &vco);
            if (!ok) {
                regmodel_violation("PLL1 started with an invalid configuration");
            }
            m->pll_wait = (ok && !m->pll_dead) ? 5u : UINT32_MAX;
        }
        /* the ready flags are read-only: keep the model's */
        v = (v & ~(RCC_CR_HSERDY | RCC_CR_PLL1RDY)) | (old & (RCC_CR_HSERDY | RCC_CR_PLL1RDY));
        if ((v & RCC_CR_PLL1ON) == 0u) {
            v &= ~RCC_CR_PLL1RDY;
        }
        *reg = v;
        return;
    }
    if (off == OFF(h7_rcc_regs, PLLCKSELR) || off == OFF(h7_rcc_regs, PLLCFGR) ||
        off == OFF(h7_rcc_regs, PLL1DIVR) || off == OFF(h7_rcc_regs, PLL1FRACR)) {
        if ((m->rcc.CR & (RCC_CR_PLL1ON | RCC_CR_PLL1RDY)) != 0u) {
            regmodel_violation("PLL1 register written while PLL1 is on (ignored)");
            return;
        }
    }
    if (off == OFF(h7_rcc_regs, CFGR)) {
        *reg = (v & ~(0x7u << RCC_CFGR_SWS_SHIFT)) | (old & (0x7u << RCC_CFGR_SWS_SHIFT));
        if ((v & RCC_CFGR_SW_MASK) == RCC_CFGR_SW_PLL1 && (old & RCC_CFGR_SW_MASK) != RCC_CFGR_SW_PLL1) {
            on_switch_to_pll(m);
            m->sws_wait = 2u;
        }
        return;
    }
    *reg = v;
}

static void rcc_read(regmodel_dev *d, size_t off, h7_reg *reg)
{
    clock_model *m = d->ctx;
    if (off == OFF(h7_rcc_regs, CR)) {
        if (m->hse_wait != UINT32_MAX && m->hse_wait > 0u && --m->hse_wait == 0u) {
            *reg |= RCC_CR_HSERDY;
        }
        if (m->pll_wait != UINT32_MAX && m->pll_wait > 0u && --m->pll_wait == 0u) {
            *reg |= RCC_CR_PLL1RDY;
        }
    } else if (off == OFF(h7_rcc_regs, CFGR) && m->sws_wait > 0u && --m->sws_wait == 0u) {
        *reg = (*reg & ~(0x7u << RCC_CFGR_SWS_SHIFT)) | ((*reg & RCC_CFGR_SW_MASK) << RCC_CFGR_SWS_SHIFT);
    }
}

static void pwr_write(regmodel_dev *d, size_t off, h7_reg *reg, uint32_t v)
{
    clock_model *m = d->ctx;
    if (off == OFF(h7_pwr_regs, CR3)) {
        if (m->supply_written) {
            regmodel_violation("PWR_CR3 written twice (locked until the next power-on)");
            return;
        }
        m->supply_written = true;
        *reg = v;
        m->supply_wait = ((v & PWR_CR3_LDOEN) != 0u && (v & PWR_CR3_BYPASS) == 0u) ? 3u : UINT32_MAX;
        return;
    }
    if (off == OFF(h7_pwr_regs, D3CR)) {
        if ((m->pwr.CSR1 & PWR_CSR1_ACTVOSRDY) == 0u) {
            regmodel_violation("VOS changed before the supply configuration was taken");
        }
        *reg = v & ~PWR_D3CR_VOSRDY;
        m->vos_wait = 3u;
        m->level = 0u;
        return;
    }
    *reg = v;
}

static void pwr_read(regmodel_dev *d, size_t off, h7_reg *reg)
{
    clock_model *m = d->ctx;
    if (off == OFF(h7_pwr_regs, CSR1) && m->supply_wait != UINT32_MAX && m->supply_wait > 0u &&
        --m->supply_wait == 0u) {
        *reg |= PWR_CSR1_ACTVOSRDY;
    }
    if (off == OFF(h7_pwr_regs, D3CR) && m->vos_wait > 0u && --m->vos_wait == 0u) {
        *reg |= PWR_D3CR_VOSRDY;
        const bool scale1 = (*reg & PWR_D3CR_VOS_MASK) == PWR_D3CR_VOS1;
        m->level = scale1 ? (m->vos0_pending ? 2u : 1u) : 0u;
    }
}

static void syscfg_write(regmodel_dev *d, size_t off, h7_reg *reg, uint32_t v)
{
    clock_model *m = d->ctx;
    if ((m->rcc.APB4ENR & RCC_APB4ENR_SYSCFGEN) == 0u) {
        regmodel_violation("SYSCFG written with its clock off (ignored)");
        return;
    }
    if (off == OFF(h7_syscfg_regs, PWRCR) && (v & SYSCFG_PWRCR_ODEN) != 0u) {
        if (m->level != 1u) {
            regmodel_violation("ODEN (VOS0) set before VOS1 was ready");
        }
        m->vos0_pending = true;
        m->pwr.D3CR &= ~PWR_D3CR_VOSRDY;
        m->vos_wait = 3u;
    }
    *reg = v;
}

static void model_reset(void)
{
    memset(&g_m, 0, sizeof g_m);
    g_m.hse_hz = 8000000u;
    g_m.rcc.CR = 0x00000025u;        /* HSI on and ready */
    g_m.rcc.PLLCKSELR = 0x02020200u; /* reset values (RM0433 8.7) */
    g_m.rcc.PLLCFGR = 0x01FF0000u;
    g_m.rcc.PLL1DIVR = 0x01010280u;
    g_m.flash.ACR = 0x37u;           /* 7 wait states, WRHIGHFREQ 3 */
    g_m.pwr.CR3 = PWR_CR3_SCUEN | PWR_CR3_LDOEN;
    g_m.pwr.D3CR = 0x1u << 14;       /* VOS3 */
    regmodel_reset();
    g_dev_rcc = (regmodel_dev){"RCC", &g_m.rcc, sizeof g_m.rcc, &g_m, rcc_read, rcc_write};
    g_dev_pwr = (regmodel_dev){"PWR", &g_m.pwr, sizeof g_m.pwr, &g_m, pwr_read, pwr_write};
    g_dev_flash = (regmodel_dev){"FLASH", &g_m.flash, sizeof g_m.flash, &g_m, NULL, NULL};
    g_dev_syscfg = (regmodel_dev){"SYSCFG", &g_m.syscfg, sizeof g_m.syscfg, &g_m, NULL, syscfg_write};
    regmodel_add(&g_dev_rcc);
    regmodel_add(&g_dev_pwr);
    regmodel_add(&g_dev_flash);
    regmodel_add(&g_dev_syscfg);
}

static h7_clock_hw model_hw(void)
{
    return (h7_clock_hw){&g_m.rcc, &g_m.pwr, &g_m.flash, &g_m.syscfg, NULL};
}

static void test_plans(void)
{
    h7_clock_plan p;
    CHECK(h7_clock_plan_for(&h7_clock_400mhz, &p) == H7_CLOCK_OK);
    CHECK(p.sysclk_hz == 400000000u && p.hclk_hz == 200000000u && p.pclk1_hz == 100000000u);
    CHECK(p.tim_hz == 200000000u && p.fdcan_hz == 80000000u);
    CHECK(p.pll_range == 1u && p.flash_latency == 2u && p.flash_wrhighfreq == 2u);
    CHECK(h7_clock_plan_for(&h7_clock_480mhz, &p) == H7_CLOCK_OK);
    CHECK(p.sysclk_hz == 480000000u && p.hclk_hz == 240000000u && p.pclk1_hz == 120000000u);
    CHECK(p.tim_hz == 240000000u && p.fdcan_hz == 80000000u);
    CHECK(p.flash_latency == 4u && p.flash_wrhighfreq == 3u);

    h7_clock_config c = h7_clock_400mhz;
    c.pllm = 0u;
    CHECK(h7_clock_plan_for(&c, &p) == H7_CLOCK_E_CONFIG);
    c = h7_clock_400mhz;
    c.pllm = 16u; /* 0.5 MHz PLL input */
    CHECK(h7_clock_plan_for(&c, &p) == H7_CLOCK_E_CONFIG);
    c = h7_clock_400mhz;
    c.plln = 500u; /* VCO 1 GHz */
    CHECK(h7_clock_plan_for(&c, &p) == H7_CLOCK_E_CONFIG);
    c = h7_clock_480mhz;
    c.vos0 = false; /* 480 MHz (VCO 960) without VOS0 */
    CHECK(h7_clock_plan_for(&c, &p) == H7_CLOCK_E_CONFIG);
    c = h7_clock_400mhz;
    c.pllp = 3u; /* odd P */
    CHECK(h7_clock_plan_for(&c, &p) == H7_CLOCK_E_CONFIG);
    c = h7_clock_400mhz;
    c.pllp = 1u; /* 800 MHz */
    CHECK(h7_clock_plan_for(&c, &p) == H7_CLOCK_E_CONFIG);
    c = h7_clock_400mhz;
    c.hse_hz = 60000000u;
    CHECK(h7_clock_plan_for(&c, &p) == H7_CLOCK_E_CONFIG);
    c = h7_clock_400mhz;
    c.hse_hz = 8100000u; /* 8.1 / 4: not exact */
    CHECK(h7_clock_plan_for(&c, &p) == H7_CLOCK_E_CONFIG);
    CHECK(h7_clock_plan_for(NULL, &p) == H7_CLOCK_E_CONFIG);
}

static void test_400mhz_sequence(void)
{
    model_reset();
    h7_clock_hw hw = model_hw();
    h7_clock_plan p;
    CHECK(h7_clock_init(&hw, &h7_clock_400mhz, &p) == H7_CLOCK_OK);
    CHECK(regmodel_violations() == 0u);
    CHECK(g_m.switches == 1u);
    CHECK(g_m.sysclk_hz == p.sysclk_hz && g_m.hclk_hz == p.hclk_hz && g_m.pclk1_hz == p.pclk1_hz);
    CHECK(g_m.sysclk_hz == 400000000u);
    CHECK(g_m.level == 1u); /* VOS1, no overdrive */
    CHECK((g_m.syscfg.PWRCR & SYSCFG_PWRCR_ODEN) == 0u);
    CHECK((g_m.pwr.CR3 & (PWR_CR3_LDOEN | PWR_CR3_BYPASS | PWR_CR3_SCUEN)) == PWR_CR3_LDOEN);
    CHECK((g_m.rcc.CR & (RCC_CR_HSEON | RCC_CR_HSEBYP | RCC_CR_PLL1ON)) ==
          (RCC_CR_HSEON | RCC_CR_HSEBYP | RCC_CR_PLL1ON));
    CHECK((g_m.rcc.PLLCKSELR & RCC_PLLCKSELR_SRC_MASK) == RCC_PLLCKSELR_SRC_HSE);
    CHECK(((g_m.rcc.PLLCKSELR & RCC_PLLCKSELR_DIVM1_MASK) >> 4) == 4u);
    CHECK((g_m.rcc.PLL1DIVR & 0x1FFu) == 399u);         /* N - 1 */
    CHECK(((g_m.rcc.PLL1DIVR >> 9) & 0x7Fu) == 1u);     /* P - 1 */
    CHECK(((g_m.rcc.PLL1DIVR >> 16) & 0x7Fu) == 9u);    /* Q - 1 */
    CHECK((g_m.rcc.PLLCFGR & RCC_PLL1_MASK) ==
          ((1u << RCC_PLLCFGR_PLL1RGE_SHIFT) | RCC_PLLCFGR_DIVP1EN | RCC_PLLCFGR_DIVQ1EN));
    CHECK((g_m.flash.ACR & 0x3Fu) == (2u | (2u << 4)));
    CHECK(((g_m.rcc.CFGR >> RCC_CFGR_SWS_SHIFT) & 0x7u) == RCC_CFGR_SW_PLL1);
    CHECK((g_m.rcc.D2CCIP1R & RCC_D2CCIP1R_FDCANSEL_MASK) == RCC_D2CCIP1R_FDCANSEL_PLL1Q);
    CHECK((g_m.rcc.D2CCIP2R & RCC_D2CCIP2R_USART234578SEL_MASK) == 0u);
    CHECK(hw.failed_step == NULL);
}

static void test_480mhz_sequence(void)
{
    model_reset();
    h7_clock_hw hw = model_hw();
    h7_clock_plan p;
    CHECK(h7_clock_init(&hw, &h7_clock_480mhz, &p) == H7_CLOCK_OK);
    CHECK(regmodel_violations() == 0u);
    CHECK(g_m.level == 2u && (g_m.syscfg.PWRCR & SYSCFG_PWRCR_ODEN) != 0u);
    CHECK(g_m.sysclk_hz == 480000000u && g_m.hclk_hz == 240000000u);
    CHECK((g_m.flash.ACR & 0x3Fu) == (4u | (3u << 4)));
}

static void test_timeouts(void)
{
    (void)printf("negative tests: the model must report what follows\n");
    model_reset();
    g_m.hse_dead = true;
    h7_clock_hw hw = model_hw();
    h7_clock_plan p;
    CHECK(h7_clock_init(&hw, &h7_clock_400mhz, &p) == H7_CLOCK_E_TIMEOUT);
    CHECK(hw.failed_step != NULL && strcmp(hw.failed_step, "RCC_CR.HSERDY") == 0);
    CHECK(g_m.switches == 0u); /* still on HSI */

    model_reset();
    g_m.pll_dead = true;
    hw = model_hw();
    CHECK(h7_clock_init(&hw, &h7_clock_400mhz, &p) == H7_CLOCK_E_TIMEOUT);
    CHECK(hw.failed_step != NULL && strcmp(hw.failed_step, "RCC_CR.PLL1RDY") == 0);
    CHECK(g_m.switches == 0u);

    model_reset();
    g_m.pwr.CR3 = 0u;
    g_m.supply_written = true; /* someone configured the supply differently before */
    hw = model_hw();
    CHECK(h7_clock_init(&hw, &h7_clock_400mhz, &p) == H7_CLOCK_E_TIMEOUT);
    CHECK(hw.failed_step != NULL && strcmp(hw.failed_step, "PWR_CSR1.ACTVOSRDY") == 0);
}

/* The model itself must catch a wrong sequence, or the tests above prove nothing. */
static void test_model_catches_a_wrong_sequence(void)
{
    model_reset();
    h7_clock_hw hw = model_hw();
    h7_clock_plan p;
    CHECK(h7_clock_init(&hw, &h7_clock_400mhz, &p) == H7_CLOCK_OK);
    const unsigned before = regmodel_violations();
    h7_wr(&g_m.rcc.PLL1DIVR, 0u); /* PLL running */
    CHECK(regmodel_violations() == before + 1u);

    model_reset();
    hw = model_hw();
    CHECK(h7_clock_init(&hw, &h7_clock_400mhz, &p) == H7_CLOCK_OK);
    h7_wr(&g_m.rcc.CFGR, 0u);    /* back to HSI ... */
    h7_wr(&g_m.flash.ACR, 0u);   /* ... with no wait states ... */
    h7_wr(&g_m.rcc.CFGR, RCC_CFGR_SW_PLL1); /* ... and up to 400 MHz again: too fast */
    CHECK(regmodel_violations() >= 1u);

    model_reset();
    h7_wr(&g_m.pwr.D3CR, PWR_D3CR_VOS1); /* VOS before the supply */
    CHECK(regmodel_violations() == 1u);
}

int main(void)
{
    test_plans();
    test_400mhz_sequence();
    test_480mhz_sequence();
    test_timeouts();
    test_model_catches_a_wrong_sequence();
    return test_report("test_h7_clock");
}
