/*
 * board.h - NUCLEO-H743ZI bring-up: clocks (h7_clock), pins, peripheral clocks, the FDCAN,
 * UART and timer drivers, the interrupt priorities, the cycle counter.
 *
 * Pins: FDCAN1 RX/TX on PD0/PD1 (AF9, to a CAN transceiver on the Zio connector CN9),
 * USART3 TX/RX on PD8/PD9 (AF7, the ST-LINK virtual COM port).
 */
#ifndef RAC_BOARD_H
#define RAC_BOARD_H

#include <stdint.h>

#include "h7_clock.h"
#include "h7_fdcan.h"
#include "h7_tim.h"
#include "h7_uart.h"

typedef struct {
    h7_clock_plan clocks;
    h7_fdcan can;
    h7_uart uart;
    h7_tim tim;
    const char *failed; /* what board_init stopped at */
} board;

/* 0 ok; -1: b->failed names the step. Interrupts enabled on success. */
int board_init(board *b);
/* DWT cycle counter (CPU clock). */
uint32_t board_cycles(void);
/* Sleep until the next interrupt. */
void board_wait(void);
/* Stop here for good (interrupts off): the CAN side then sees the controller silent. */
_Noreturn void board_halt(void);

#endif
