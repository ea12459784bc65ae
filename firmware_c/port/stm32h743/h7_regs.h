/*
 * h7_regs.h - the STM32H743 registers this port touches (RM0433), as plain structs at
 * their base addresses, and the one access path every driver uses.
 *
 * Why not the vendor CMSIS header: only a few dozen registers are needed, and the drivers
 * must also build on the host against a register model (port/stm32h743/test/), where every
 * read and write goes to a behavioural model instead of hardware. So drivers take pointers
 * to these structs (caller-owned, libcanard style) and access them only through
 * h7_rd/h7_wr: on the target plain volatile loads and stores, under H7_REG_MODEL calls
 * into the model (which sees every access, in order).
 */
#ifndef RAC_H7_REGS_H
#define RAC_H7_REGS_H

#include <stdint.h>

typedef volatile uint32_t h7_reg;

#ifdef H7_REG_MODEL
uint32_t h7_rd(const h7_reg *reg);
void h7_wr(h7_reg *reg, uint32_t value);
#else
static inline uint32_t h7_rd(const h7_reg *reg)
{
    return *reg;
}
static inline void h7_wr(h7_reg *reg, uint32_t value)
{
    *reg = value;
}
#endif

/* Read-modify-write: clear `clear`, then set `set`. */
static inline void h7_modify(h7_reg *reg, uint32_t clear, uint32_t set)
{
    h7_wr(reg, (h7_rd(reg) & ~clear) | set);
}

/* A bounded busy-wait: every wait for a hardware flag gives up after this many polls
   (far longer than any documented settling time at 400 MHz, e.g. HSE start-up 2 ms). */
#define H7_POLL_LIMIT 1000000u

/* ---- RCC (reset and clock control), 0x58024400 ------------------------------------- */
typedef struct {
    h7_reg CR;        /* 0x00 */
    h7_reg HSICFGR;   /* 0x04 */
    h7_reg CRRCR;     /* 0x08 */
    h7_reg CSICFGR;   /* 0x0C */
    h7_reg CFGR;      /* 0x10 */
    h7_reg RES0;      /* 0x14 */
    h7_reg D1CFGR;    /* 0x18 */
    h7_reg D2CFGR;    /* 0x1C */
    h7_reg D3CFGR;    /* 0x20 */
    h7_reg RES1;      /* 0x24 */
    h7_reg PLLCKSELR; /* 0x28 */
    h7_reg PLLCFGR;   /* 0x2C */
    h7_reg PLL1DIVR;  /* 0x30 */
    h7_reg PLL1FRACR; /* 0x34 */
    h7_reg PLL2DIVR;  /* 0x38 */
    h7_reg PLL2FRACR; /* 0x3C */
    h7_reg PLL3DIVR;  /* 0x40 */
    h7_reg PLL3FRACR; /* 0x44 */
    h7_reg RES2;      /* 0x48 */
    h7_reg D1CCIPR;   /* 0x4C */
    h7_reg D2CCIP1R;  /* 0x50 */
    h7_reg D2CCIP2R;  /* 0x54 */
    h7_reg D3CCIPR;   /* 0x58 */
    h7_reg RES3;      /* 0x5C */
    h7_reg CIER;      /* 0x60 */
    h7_reg CIFR;      /* 0x64 */
    h7_reg CICR;      /* 0x68 */
    h7_reg RES4;      /* 0x6C */
    h7_reg BDCR;      /* 0x70 */
    h7_reg CSR;       /* 0x74 */
    h7_reg RES5;      /* 0x78 */
    h7_reg AHB3RSTR;  /* 0x7C */
    h7_reg AHB1RSTR;  /* 0x80 */
    h7_reg AHB2RSTR;  /* 0x84 */
    h7_reg AHB4RSTR;  /* 0x88 */
    h7_reg APB3RSTR;  /* 0x8C */
    h7_reg APB1LRSTR; /* 0x90 */
    h7_reg APB1HRSTR; /* 0x94 */
    h7_reg APB2RSTR;  /* 0x98 */
    h7_reg APB4RSTR;  /* 0x9C */
    h7_reg GCR;       /* 0xA0 */
    h7_reg RES6;      /* 0xA4 */
    h7_reg D3AMR;     /* 0xA8 */
    h7_reg RES7[9];   /* 0xAC..0xCC */
    h7_reg RSR;       /* 0xD0 */
    h7_reg AHB3ENR;   /* 0xD4 */
    h7_reg AHB1ENR;   /* 0xD8 */
    h7_reg AHB2ENR;   /* 0xDC */
    h7_reg AHB4ENR;   /* 0xE0 */
    h7_reg APB3ENR;   /* 0xE4 */
    h7_reg APB1LENR;  /* 0xE8 */
    h7_reg APB1HENR;  /* 0xEC */
    h7_reg APB2ENR;   /* 0xF0 */
    h7_reg APB4ENR;   /* 0xF4 */
} h7_rcc_regs;

#define RCC_CR_HSEON (1u << 16)
#define RCC_CR_HSERDY (1u << 17)
#define RCC_CR_HSEBYP (1u << 18)
#define RCC_CR_PLL1ON (1u << 24)
#define RCC_CR_PLL1RDY (1u << 25)
#define RCC_CFGR_SW_MASK 0x7u
#define RCC_CFGR_SW_PLL1 0x3u
#define RCC_CFGR_SWS_SHIFT 3u
#define RCC_CFGR_TIMPRE (1u << 15)
#define RCC_PLLCKSELR_SRC_MASK 0x3u
#define RCC_PLLCKSELR_SRC_HSE 0x2u
#define RCC_PLLCKSELR_DIVM1_SHIFT 4u
#define RCC_PLLCKSELR_DIVM1_MASK (0x3Fu << 4)
#define RCC_PLLCFGR_PLL1FRACEN (1u << 0)
#define RCC_PLLCFGR_PLL1VCOSEL (1u << 1) /* 1: medium VCO 150-420 MHz; 0: wide */
#define RCC_PLLCFGR_PLL1RGE_SHIFT 2u
#define RCC_PLLCFGR_PLL1RGE_MASK (0x3u << 2)
#define RCC_PLLCFGR_DIVP1EN (1u << 16)
#define RCC_PLLCFGR_DIVQ1EN (1u << 17)
#define RCC_PLLCFGR_DIVR1EN (1u << 18)
#define RCC_PLL1_MASK (RCC_PLLCFGR_PLL1FRACEN | RCC_PLLCFGR_PLL1VCOSEL | RCC_PLLCFGR_PLL1RGE_MASK | \
                       RCC_PLLCFGR_DIVP1EN | RCC_PLLCFGR_DIVQ1EN | RCC_PLLCFGR_DIVR1EN)
#define RCC_D1CFGR_HPRE_DIV2 0x8u          /* bits 3:0 */
#define RCC_D1CFGR_D1PPRE_DIV2 (0x4u << 4) /* bits 6:4 */
#define RCC_D1CFGR_D1CPRE_SHIFT 8u         /* bits 11:8, 0 = /1 */
#define RCC_D2CFGR_D2PPRE1_DIV2 (0x4u << 4)
#define RCC_D2CFGR_D2PPRE2_DIV2 (0x4u << 8)
#define RCC_D3CFGR_D3PPRE_DIV2 (0x4u << 4)
#define RCC_D2CCIP1R_FDCANSEL_MASK (0x3u << 28)
#define RCC_D2CCIP1R_FDCANSEL_PLL1Q (0x1u << 28)
#define RCC_D2CCIP2R_USART234578SEL_MASK 0x7u /* 0: rcc_pclk1 */
#define RCC_AHB4ENR_GPIODEN (1u << 3)
#define RCC_APB1LENR_TIM6EN (1u << 4)
#define RCC_APB1LENR_USART3EN (1u << 18)
#define RCC_APB1HENR_FDCANEN (1u << 8)
#define RCC_APB4ENR_SYSCFGEN (1u << 1)

/* ---- PWR, 0x58024800 ---------------------------------------------------------------- */
typedef struct {
    h7_reg CR1;    /* 0x00 */
    h7_reg CSR1;   /* 0x04 */
    h7_reg CR2;    /* 0x08 */
    h7_reg CR3;    /* 0x0C */
    h7_reg CPUCR;  /* 0x10 */
    h7_reg RES0;   /* 0x14 */
    h7_reg D3CR;   /* 0x18 */
} h7_pwr_regs;

#define PWR_CSR1_ACTVOSRDY (1u << 13)
#define PWR_CR3_BYPASS (1u << 0)
#define PWR_CR3_LDOEN (1u << 1)
#define PWR_CR3_SCUEN (1u << 2)
#define PWR_D3CR_VOSRDY (1u << 13)
#define PWR_D3CR_VOS_MASK (0x3u << 14)
#define PWR_D3CR_VOS1 (0x3u << 14) /* scale 1; VOS0 = scale 1 + SYSCFG_PWRCR.ODEN */

/* ---- FLASH interface, 0x52002000 (ACR only) --------------------------------------- */
typedef struct {
    h7_reg ACR; /* 0x00 */
} h7_flash_regs;

#define FLASH_ACR_LATENCY_MASK 0xFu
#define FLASH_ACR_WRHIGHFREQ_SHIFT 4u
#define FLASH_ACR_WRHIGHFREQ_MASK (0x3u << 4)

/* ---- SYSCFG, 0x58000400 (PWRCR only, at 0x2C) ----------------------------------- */
typedef struct {
    h7_reg RES0[11]; /* 0x00..0x28 */
    h7_reg PWRCR;    /* 0x2C */
} h7_syscfg_regs;

#define SYSCFG_PWRCR_ODEN (1u << 0)

/* ---- GPIO port, GPIOD 0x58020C00 ----------------------------------------------------- */
typedef struct {
    h7_reg MODER;   /* 0x00 */
    h7_reg OTYPER;  /* 0x04 */
    h7_reg OSPEEDR; /* 0x08 */
    h7_reg PUPDR;   /* 0x0C */
    h7_reg IDR;     /* 0x10 */
    h7_reg ODR;     /* 0x14 */
    h7_reg BSRR;    /* 0x18 */
    h7_reg LCKR;    /* 0x1C */
    h7_reg AFR[2];  /* 0x20, 0x24 */
} h7_gpio_regs;

/* ---- basic timer TIM6, 0x40001000 ---------------------------------------------------- */
typedef struct {
    h7_reg CR1;  /* 0x00 */
    h7_reg CR2;  /* 0x04 */
    h7_reg RES0; /* 0x08 */
    h7_reg DIER; /* 0x0C */
    h7_reg SR;   /* 0x10 */
    h7_reg EGR;  /* 0x14 */
    h7_reg RES1[3]; /* 0x18..0x20 */
    h7_reg CNT;  /* 0x24 */
    h7_reg PSC;  /* 0x28 */
    h7_reg ARR;  /* 0x2C */
} h7_tim_regs;

#define TIM_CR1_CEN (1u << 0)
#define TIM_CR1_URS (1u << 2) /* only counter overflow raises UIF, not the UG write */
#define TIM_CR1_ARPE (1u << 7)
#define TIM_DIER_UIE (1u << 0)
#define TIM_SR_UIF (1u << 0) /* rc_w0: write 0 to clear, 1 leaves it */
#define TIM_EGR_UG (1u << 0)

/* ---- USART3, 0x40004800 ------------------------------------------------------------- */
typedef struct {
    h7_reg CR1;   /* 0x00 */
    h7_reg CR2;   /* 0x04 */
    h7_reg CR3;   /* 0x08 */
    h7_reg BRR;   /* 0x0C */
    h7_reg GTPR;  /* 0x10 */
    h7_reg RTOR;  /* 0x14 */
    h7_reg RQR;   /* 0x18 */
    h7_reg ISR;   /* 0x1C */
    h7_reg ICR;   /* 0x20 */
    h7_reg RDR;   /* 0x24 */
    h7_reg TDR;   /* 0x28 */
    h7_reg PRESC; /* 0x2C */
} h7_usart_regs;

#define USART_CR1_UE (1u << 0)
#define USART_CR1_RE (1u << 2)
#define USART_CR1_TE (1u << 3)
#define USART_CR1_RXNEIE (1u << 5)
#define USART_CR1_TXEIE (1u << 7)
#define USART_CR1_OVER8 (1u << 15)
#define USART_CR1_FIFOEN (1u << 29)
#define USART_ISR_PE (1u << 0)
#define USART_ISR_FE (1u << 1)
#define USART_ISR_NE (1u << 2)
#define USART_ISR_ORE (1u << 3)
#define USART_ISR_RXNE (1u << 5)
#define USART_ISR_TC (1u << 6)
#define USART_ISR_TXE (1u << 7)
#define USART_ICR_PECF (1u << 0)
#define USART_ICR_FECF (1u << 1)
#define USART_ICR_NECF (1u << 2)
#define USART_ICR_ORECF (1u << 3)

/* ---- FDCAN1 (Bosch M_CAN), 0x4000A000; message RAM 0x4000AC00, 10 KiB ------------- */
typedef struct {
    h7_reg CREL;   /* 0x000 */
    h7_reg ENDN;   /* 0x004 */
    h7_reg RES0;   /* 0x008 */
    h7_reg DBTP;   /* 0x00C */
    h7_reg TEST;   /* 0x010 */
    h7_reg RWD;    /* 0x014 */
    h7_reg CCCR;   /* 0x018 */
    h7_reg NBTP;   /* 0x01C */
    h7_reg TSCC;   /* 0x020 */
    h7_reg TSCV;   /* 0x024 */
    h7_reg TOCC;   /* 0x028 */
    h7_reg TOCV;   /* 0x02C */
    h7_reg RES1[4]; /* 0x030..0x03C */
    h7_reg ECR;    /* 0x040 */
    h7_reg PSR;    /* 0x044 */
    h7_reg TDCR;   /* 0x048 */
    h7_reg RES2;   /* 0x04C */
    h7_reg IR;     /* 0x050 */
    h7_reg IE;     /* 0x054 */
    h7_reg ILS;    /* 0x058 */
    h7_reg ILE;    /* 0x05C */
    h7_reg RES3[8]; /* 0x060..0x07C */
    h7_reg GFC;    /* 0x080 */
    h7_reg SIDFC;  /* 0x084 */
    h7_reg XIDFC;  /* 0x088 */
    h7_reg RES4;   /* 0x08C */
    h7_reg XIDAM;  /* 0x090 */
    h7_reg HPMS;   /* 0x094 */
    h7_reg NDAT1;  /* 0x098 */
    h7_reg NDAT2;  /* 0x09C */
    h7_reg RXF0C;  /* 0x0A0 */
    h7_reg RXF0S;  /* 0x0A4 */
    h7_reg RXF0A;  /* 0x0A8 */
    h7_reg RXBC;   /* 0x0AC */
    h7_reg RXF1C;  /* 0x0B0 */
    h7_reg RXF1S;  /* 0x0B4 */
    h7_reg RXF1A;  /* 0x0B8 */
    h7_reg RXESC;  /* 0x0BC */
    h7_reg TXBC;   /* 0x0C0 */
    h7_reg TXFQS;  /* 0x0C4 */
    h7_reg TXESC;  /* 0x0C8 */
    h7_reg TXBRP;  /* 0x0CC */
    h7_reg TXBAR;  /* 0x0D0 */
    h7_reg TXBCR;  /* 0x0D4 */
    h7_reg TXBTO;  /* 0x0D8 */
    h7_reg TXBCF;  /* 0x0DC */
    h7_reg TXBTIE; /* 0x0E0 */
    h7_reg TXBCIE; /* 0x0E4 */
    h7_reg RES5[2]; /* 0x0E8, 0x0EC */
    h7_reg TXEFC;  /* 0x0F0 */
    h7_reg TXEFS;  /* 0x0F4 */
    h7_reg TXEFA;  /* 0x0F8 */
} h7_fdcan_regs;

#define FDCAN_CCCR_INIT (1u << 0)
#define FDCAN_CCCR_CCE (1u << 1)
#define FDCAN_CCCR_CSA (1u << 3)
#define FDCAN_CCCR_CSR (1u << 4)
#define FDCAN_CCCR_MON (1u << 5)
#define FDCAN_CCCR_DAR (1u << 6)
#define FDCAN_CCCR_TEST (1u << 7)
#define FDCAN_CCCR_FDOE (1u << 8)
#define FDCAN_CCCR_BRSE (1u << 9)
#define FDCAN_NBTP_NSJW_SHIFT 25u  /* 7 bits, value - 1 */
#define FDCAN_NBTP_NBRP_SHIFT 16u  /* 9 bits, value - 1 */
#define FDCAN_NBTP_NTSEG1_SHIFT 8u /* 8 bits, value - 1 */
#define FDCAN_NBTP_NTSEG2_SHIFT 0u /* 7 bits, value - 1 */
#define FDCAN_ECR_TEC_MASK 0xFFu
#define FDCAN_ECR_REC_SHIFT 8u
#define FDCAN_ECR_REC_MASK (0x7Fu << 8)
#define FDCAN_PSR_LEC_MASK 0x7u
#define FDCAN_PSR_EP (1u << 5)
#define FDCAN_PSR_EW (1u << 6)
#define FDCAN_PSR_BO (1u << 7)
#define FDCAN_IR_RF0L (1u << 3)
#define FDCAN_IR_EP (1u << 23)
#define FDCAN_IR_EW (1u << 24)
#define FDCAN_IR_BO (1u << 25)
#define FDCAN_GFC_RRFE (1u << 0)      /* reject remote frames, extended */
#define FDCAN_GFC_RRFS (1u << 1)      /* reject remote frames, standard */
#define FDCAN_GFC_ANFE_REJECT (0x2u << 2)
#define FDCAN_GFC_ANFS_REJECT (0x2u << 4)
#define FDCAN_SIDFC_LSS_SHIFT 16u     /* number of standard filter elements */
#define FDCAN_RXF0C_F0S_SHIFT 16u     /* FIFO 0 elements */
#define FDCAN_RXF0S_F0FL_MASK 0x7Fu
#define FDCAN_RXF0S_F0GI_SHIFT 8u
#define FDCAN_RXF0S_F0GI_MASK (0x3Fu << 8)
#define FDCAN_RXF0S_F0PI_SHIFT 16u
#define FDCAN_RXF0S_F0PI_MASK (0x3Fu << 16)
#define FDCAN_RXF0S_RF0L (1u << 25)
#define FDCAN_TXBC_TFQS_SHIFT 24u     /* Tx FIFO elements */
#define FDCAN_TXFQS_TFFL_MASK 0x3Fu
#define FDCAN_TXFQS_TFQPI_SHIFT 16u
#define FDCAN_TXFQS_TFQPI_MASK (0x1Fu << 16)
#define FDCAN_TXFQS_TFQF (1u << 21)
/* Message RAM start address fields (SIDFC.FLSSA, RXF0C.F0SA, TXBC.TBSA) hold the byte
   offset of a word-aligned address in bits 15:2. */
#define FDCAN_SA_MASK 0xFFFCu
/* Standard ID filter element (1 word) */
#define FDCAN_SFT_DUAL (0x1u << 30)
#define FDCAN_SFT_CLASSIC (0x2u << 30)
#define FDCAN_SFEC_FIFO0 (0x1u << 27)
#define FDCAN_SFID1_SHIFT 16u
/* Rx/Tx element header words */
#define FDCAN_E0_XTD (1u << 30)
#define FDCAN_E0_RTR (1u << 29)
#define FDCAN_E0_STDID_SHIFT 18u
#define FDCAN_E1_DLC_SHIFT 16u
#define FDCAN_E1_FDF (1u << 21)

/* ---- Cortex-M7 system control (SCB, NVIC) -------------------------------------------- */
#define H7_SCB_CPACR (*(h7_reg *)0xE000ED88u)
#define H7_NVIC_ISER ((h7_reg *)0xE000E100u)
#define H7_NVIC_IPR ((volatile uint8_t *)0xE000E400u)

/* ---- base addresses and interrupt numbers (RM0433 table 2, table 141) ------------- */
#define H7_RCC ((h7_rcc_regs *)0x58024400u)
#define H7_PWR ((h7_pwr_regs *)0x58024800u)
#define H7_FLASH ((h7_flash_regs *)0x52002000u)
#define H7_SYSCFG ((h7_syscfg_regs *)0x58000400u)
#define H7_GPIOD ((h7_gpio_regs *)0x58020C00u)
#define H7_TIM6 ((h7_tim_regs *)0x40001000u)
#define H7_USART3 ((h7_usart_regs *)0x40004800u)
#define H7_FDCAN1 ((h7_fdcan_regs *)0x4000A000u)
#define H7_SRAMCAN ((h7_reg *)0x4000AC00u)
#define H7_SRAMCAN_WORDS 2560u

#define H7_IRQ_FDCAN1_IT0 19u
#define H7_IRQ_USART3 39u
#define H7_IRQ_TIM6_DAC 54u
#define H7_IRQ_COUNT 150u

#endif
