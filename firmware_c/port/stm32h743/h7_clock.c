/* h7_clock.c - see h7_clock.h. Register sequence: RM0433 rev 8, 6.8.2 (supply), 6.8.4
   (VOS), 8.5.2 (HSE), 8.7.2/8.7.12 (PLL), 4.3.8 table 17 (flash wait states), 8.5.6. */
#include "h7_clock.h"

#include <stddef.h>

const h7_clock_config h7_clock_400mhz = {8000000u, true, 4u, 400u, 2u, 10u, false};
const h7_clock_config h7_clock_480mhz = {8000000u, true, 4u, 480u, 2u, 12u, true};

/* RM0433 table 17: AXI clock limit (MHz) per number of wait states and WRHIGHFREQ. */
typedef struct {
    uint16_t max_mhz;
    uint8_t latency;
    uint8_t wrhighfreq;
} flash_ws;

static const flash_ws k_flash_ws[] = {
    {70u, 0u, 0u}, {140u, 1u, 1u}, {185u, 2u, 1u}, {210u, 2u, 2u}, {225u, 3u, 2u}, {240u, 4u, 3u},
};

h7_clock_status h7_clock_plan_for(const h7_clock_config *cfg, h7_clock_plan *plan)
{
    if (cfg == NULL || plan == NULL || cfg->pllm == 0u || cfg->pllm > 63u || cfg->plln < 4u ||
        cfg->plln > 512u || cfg->pllp < 2u || cfg->pllp > 128u || (cfg->pllp & 1u) != 0u ||
        cfg->pllq == 0u || cfg->pllq > 128u || cfg->hse_hz < 4000000u || cfg->hse_hz > 50000000u) {
        return H7_CLOCK_E_CONFIG;
    }
    const uint32_t ref = cfg->hse_hz / cfg->pllm;
    if (ref * cfg->pllm != cfg->hse_hz || ref < 1000000u || ref > 16000000u) {
        return H7_CLOCK_E_CONFIG; /* PLL input 1..16 MHz, exact */
    }
    /* wide VCO (VCOSEL 0): 192..836 MHz; 960 MHz on revision V, i.e. with VOS0 here
       (checked by division first, so ref * N never overflows 32 bits) */
    const uint32_t vco_max = cfg->vos0 ? 960000000u : 836000000u;
    if (cfg->plln > vco_max / ref) {
        return H7_CLOCK_E_CONFIG;
    }
    const uint32_t vco = ref * cfg->plln;
    if (vco < 192000000u) {
        return H7_CLOCK_E_CONFIG;
    }
    const uint32_t sys = vco / cfg->pllp;
    const uint32_t sys_max = cfg->vos0 ? 480000000u : 400000000u;
    if (sys > sys_max || sys * cfg->pllp != vco) {
        return H7_CLOCK_E_CONFIG;
    }
    plan->sysclk_hz = sys;
    plan->hclk_hz = sys / 2u;
    plan->pclk1_hz = plan->hclk_hz / 2u;
    plan->tim_hz = plan->pclk1_hz * 2u;
    plan->fdcan_hz = vco / cfg->pllq;
    plan->pll_range = ref < 2000000u ? 0u : (ref < 4000000u ? 1u : (ref < 8000000u ? 2u : 3u));
    const uint32_t hclk_mhz = (plan->hclk_hz + 999999u) / 1000000u;
    const size_t n = sizeof k_flash_ws / sizeof k_flash_ws[0];
    for (size_t i = 0u; i < n; ++i) {
        if (hclk_mhz <= k_flash_ws[i].max_mhz) {
            plan->flash_latency = k_flash_ws[i].latency;
            plan->flash_wrhighfreq = k_flash_ws[i].wrhighfreq;
            /* AXI at most 200 MHz at VOS1, 240 MHz at VOS0 */
            return hclk_mhz <= (cfg->vos0 ? 240u : 200u) ? H7_CLOCK_OK : H7_CLOCK_E_CONFIG;
        }
    }
    return H7_CLOCK_E_CONFIG;
}

/* Poll until (reg & mask) == want, at most H7_POLL_LIMIT reads. */
static bool wait_for(const h7_reg *reg, uint32_t mask, uint32_t want)
{
    for (uint32_t i = 0u; i < H7_POLL_LIMIT; ++i) {
        if ((h7_rd(reg) & mask) == want) {
            return true;
        }
    }
    return false;
}

static h7_clock_status timeout(h7_clock_hw *hw, const char *step)
{
    hw->failed_step = step;
    return H7_CLOCK_E_TIMEOUT;
}

h7_clock_status h7_clock_init(h7_clock_hw *hw, const h7_clock_config *cfg, h7_clock_plan *plan)
{
    h7_clock_plan p;
    const h7_clock_status st = h7_clock_plan_for(cfg, &p);
    if (st != H7_CLOCK_OK || hw == NULL) {
        return H7_CLOCK_E_CONFIG;
    }
    hw->failed_step = NULL;

    /* 1. Supply: LDO on, bypass off. Writable once per power-on; the voltage scaling
       below is refused until ACTVOSRDY says the supply took the configuration. */
    h7_modify(&hw->pwr->CR3, PWR_CR3_SCUEN | PWR_CR3_LDOEN | PWR_CR3_BYPASS, PWR_CR3_LDOEN);
    if (!wait_for(&hw->pwr->CSR1, PWR_CSR1_ACTVOSRDY, PWR_CSR1_ACTVOSRDY)) {
        return timeout(hw, "PWR_CSR1.ACTVOSRDY");
    }
    /* 2. Voltage scale 1 (up to 400 MHz), then overdrive for VOS0 (480 MHz). */
    h7_modify(&hw->pwr->D3CR, PWR_D3CR_VOS_MASK, PWR_D3CR_VOS1);
    if (!wait_for(&hw->pwr->D3CR, PWR_D3CR_VOSRDY, PWR_D3CR_VOSRDY)) {
        return timeout(hw, "PWR_D3CR.VOSRDY (VOS1)");
    }
    if (cfg->vos0) {
        h7_modify(&hw->rcc->APB4ENR, 0u, RCC_APB4ENR_SYSCFGEN);
        h7_modify(&hw->syscfg->PWRCR, 0u, SYSCFG_PWRCR_ODEN);
        if (!wait_for(&hw->pwr->D3CR, PWR_D3CR_VOSRDY, PWR_D3CR_VOSRDY)) {
            return timeout(hw, "PWR_D3CR.VOSRDY (VOS0)");
        }
    }
    /* 3. HSE: the bypass bit only while HSE is off. */
    if (cfg->hse_bypass) {
        h7_modify(&hw->rcc->CR, 0u, RCC_CR_HSEBYP);
    }
    h7_modify(&hw->rcc->CR, 0u, RCC_CR_HSEON);
    if (!wait_for(&hw->rcc->CR, RCC_CR_HSERDY, RCC_CR_HSERDY)) {
        return timeout(hw, "RCC_CR.HSERDY");
    }
    /* 4. PLL1 (its registers are writable only while it is off; it is off after reset). */
    h7_modify(&hw->rcc->CR, RCC_CR_PLL1ON, 0u);
    if (!wait_for(&hw->rcc->CR, RCC_CR_PLL1RDY, 0u)) {
        return timeout(hw, "RCC_CR.PLL1RDY clear");
    }
    h7_modify(&hw->rcc->PLLCKSELR, RCC_PLLCKSELR_SRC_MASK | RCC_PLLCKSELR_DIVM1_MASK,
              RCC_PLLCKSELR_SRC_HSE | ((uint32_t)cfg->pllm << RCC_PLLCKSELR_DIVM1_SHIFT));
    h7_wr(&hw->rcc->PLL1DIVR, (uint32_t)(cfg->plln - 1u) | ((uint32_t)(cfg->pllp - 1u) << 9) |
                                  ((uint32_t)(cfg->pllq - 1u) << 16) | (1u << 24));
    h7_wr(&hw->rcc->PLL1FRACR, 0u);
    h7_modify(&hw->rcc->PLLCFGR, RCC_PLL1_MASK,
              ((uint32_t)p.pll_range << RCC_PLLCFGR_PLL1RGE_SHIFT) | RCC_PLLCFGR_DIVP1EN |
                  RCC_PLLCFGR_DIVQ1EN); /* wide VCO, integer mode, R unused */
    h7_modify(&hw->rcc->CR, 0u, RCC_CR_PLL1ON);
    if (!wait_for(&hw->rcc->CR, RCC_CR_PLL1RDY, RCC_CR_PLL1RDY)) {
        return timeout(hw, "RCC_CR.PLL1RDY");
    }
    /* 5. Flash wait states for the new AXI clock before it rises; read back (RM0433
       4.3.8: the new latency is effective when it reads back). */
    const uint32_t acr = (uint32_t)p.flash_latency |
                         ((uint32_t)p.flash_wrhighfreq << FLASH_ACR_WRHIGHFREQ_SHIFT);
    h7_modify(&hw->flash->ACR, FLASH_ACR_LATENCY_MASK | FLASH_ACR_WRHIGHFREQ_MASK, acr);
    if ((h7_rd(&hw->flash->ACR) & (FLASH_ACR_LATENCY_MASK | FLASH_ACR_WRHIGHFREQ_MASK)) != acr) {
        hw->failed_step = "FLASH_ACR read-back";
        return H7_CLOCK_E_VERIFY;
    }
    /* 6. Prescalers before the switch, so no bus ever runs above its limit:
       CPU /1, AXI/AHB /2, APB3 /2; APB1, APB2 /2; APB4 /2. */
    h7_wr(&hw->rcc->D1CFGR, RCC_D1CFGR_HPRE_DIV2 | RCC_D1CFGR_D1PPRE_DIV2);
    h7_wr(&hw->rcc->D2CFGR, RCC_D2CFGR_D2PPRE1_DIV2 | RCC_D2CFGR_D2PPRE2_DIV2);
    h7_wr(&hw->rcc->D3CFGR, RCC_D3CFGR_D3PPRE_DIV2);
    /* 7. SYSCLK from PLL1. */
    h7_modify(&hw->rcc->CFGR, RCC_CFGR_SW_MASK | RCC_CFGR_TIMPRE, RCC_CFGR_SW_PLL1);
    if (!wait_for(&hw->rcc->CFGR, RCC_CFGR_SW_MASK << RCC_CFGR_SWS_SHIFT,
                  RCC_CFGR_SW_PLL1 << RCC_CFGR_SWS_SHIFT)) {
        return timeout(hw, "RCC_CFGR.SWS = PLL1");
    }
    /* 8. Kernel clocks: FDCAN from PLL1Q; USART3 stays on PCLK1 (its reset value). */
    h7_modify(&hw->rcc->D2CCIP1R, RCC_D2CCIP1R_FDCANSEL_MASK, RCC_D2CCIP1R_FDCANSEL_PLL1Q);
    h7_modify(&hw->rcc->D2CCIP2R, RCC_D2CCIP2R_USART234578SEL_MASK, 0u);
    if (plan != NULL) {
        *plan = p;
    }
    return H7_CLOCK_OK;
}
