/* board.c - see board.h. */
#include "board.h"

#include <stddef.h>

#include "fw_config.h"
#include "link_types.h"

#define DEMCR (*(h7_reg *)0xE000EDFCu)
#define DEMCR_TRCENA (1u << 24)
#define DWT_CTRL (*(h7_reg *)0xE0001000u)
#define DWT_CYCCNT (*(h7_reg *)0xE0001004u)
#define DWT_LAR (*(h7_reg *)0xE0001FB0u)
#define DWT_CTRL_CYCCNTENA (1u << 0)

/* pin = alternate function af, very high speed, no pull */
static void pin_af(h7_gpio_regs *g, uint32_t pin, uint32_t af)
{
    h7_modify(&g->MODER, 0x3u << (2u * pin), 0x2u << (2u * pin));
    h7_modify(&g->OSPEEDR, 0x3u << (2u * pin), 0x3u << (2u * pin));
    h7_modify(&g->PUPDR, 0x3u << (2u * pin), 0u);
    h7_modify(&g->AFR[pin / 8u], 0xFu << (4u * (pin % 8u)), af << (4u * (pin % 8u)));
}

static void irq_enable(uint32_t irq, uint8_t priority)
{
    H7_NVIC_IPR[irq] = (uint8_t)(priority << 4); /* 16 levels in the top four bits */
    h7_wr(&H7_NVIC_ISER[irq / 32u], 1u << (irq % 32u));
}

int board_init(board *b)
{
    h7_clock_hw hw = {H7_RCC, H7_PWR, H7_FLASH, H7_SYSCFG, NULL};
    if (h7_clock_init(&hw, &h7_clock_400mhz, &b->clocks) != H7_CLOCK_OK) {
        b->failed = hw.failed_step != NULL ? hw.failed_step : "clock plan";
        return -1;
    }
    /* cycle counter for the step time (the M7's DWT needs the lock access key) */
    h7_modify(&DEMCR, 0u, DEMCR_TRCENA);
    h7_wr(&DWT_LAR, 0xC5ACCE55u);
    h7_wr(&DWT_CYCCNT, 0u);
    h7_modify(&DWT_CTRL, 0u, DWT_CTRL_CYCCNTENA);

    h7_modify(&H7_RCC->AHB4ENR, 0u, RCC_AHB4ENR_GPIODEN);
    h7_modify(&H7_RCC->APB1LENR, 0u, RCC_APB1LENR_TIM6EN | RCC_APB1LENR_USART3EN);
    h7_modify(&H7_RCC->APB1HENR, 0u, RCC_APB1HENR_FDCANEN);
    (void)h7_rd(&H7_RCC->APB1HENR); /* RM0433 8.5.10: a read-back before the first access */
    pin_af(H7_GPIOD, 0u, 9u);       /* FDCAN1_RX */
    pin_af(H7_GPIOD, 1u, 9u);       /* FDCAN1_TX */
    pin_af(H7_GPIOD, 8u, 7u);       /* USART3_TX */
    pin_af(H7_GPIOD, 9u, 7u);       /* USART3_RX */

    h7_fdcan_timing t;
    static const uint16_t rx_ids[] = {0x101u, 0x102u}; /* SENSOR_TIP, SENSOR_FUS */
    if (h7_fdcan_timing_for(b->clocks.fdcan_hz, FW_CAN_BITRATE, FW_CAN_SAMPLE_PERMILLE, &t) !=
            H7_FDCAN_OK ||
        h7_fdcan_init(&b->can, H7_FDCAN1, H7_SRAMCAN, &t, rx_ids,
                      (uint8_t)(sizeof rx_ids / sizeof rx_ids[0])) != H7_FDCAN_OK) {
        b->failed = "FDCAN1";
        return -1;
    }
    if (!h7_uart_init(&b->uart, H7_USART3, b->clocks.pclk1_hz, FW_UART_BAUD)) {
        b->failed = "USART3";
        return -1;
    }
    if (!h7_tim_init(&b->tim, H7_TIM6, b->clocks.tim_hz, FW_CONTROL_HZ)) {
        b->failed = "TIM6";
        return -1;
    }
    /* the period tick preempts the UART (a late byte costs nothing, a late tick a period) */
    irq_enable(H7_IRQ_TIM6_DAC, 1u);
    irq_enable(H7_IRQ_USART3, 2u);
    __asm__ volatile("cpsie i" ::: "memory");
    return 0;
}

uint32_t board_cycles(void)
{
    return h7_rd(&DWT_CYCCNT);
}

void board_wait(void)
{
    __asm__ volatile("dsb\n\twfi" ::: "memory");
}

_Noreturn void board_halt(void)
{
    __asm__ volatile("cpsid i" ::: "memory");
    for (;;) {
        __asm__ volatile("wfi");
    }
}
