/*
 * h7_uart.h - USART3 (the NUCLEO-H743ZI's ST-LINK virtual COM port, PD8/PD9) as the
 * MAVLink ground-station link: 8N1, interrupt-driven, a receive and a transmit ring.
 *
 * Concurrency: one producer and one consumer per ring (RX: ISR -> main, TX: main -> ISR),
 * each index written by one side only, so no critical section is needed. The ISR is the
 * only one to clear TXEIE (when the ring is empty); main sets it after adding bytes, so a
 * race can at worst cost one spurious interrupt, never a stalled ring.
 */
#ifndef RAC_H7_UART_H
#define RAC_H7_UART_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "h7_regs.h"

#define H7_UART_RX_SIZE 64u  /* power of two; a COMMAND_LONG is 45 bytes */
#define H7_UART_TX_SIZE 256u /* power of two; a status and a heartbeat per period */

typedef struct {
    uint32_t rx_bytes;
    uint32_t rx_dropped;   /* the ring was full */
    uint32_t rx_errors;    /* framing, noise, parity */
    uint32_t rx_overruns;  /* the hardware lost a byte (ORE) */
    uint32_t tx_bytes;
    uint32_t tx_dropped;   /* writes refused: not enough room */
} h7_uart_counters;

typedef struct {
    h7_usart_regs *regs;
    uint8_t rx[H7_UART_RX_SIZE];
    uint8_t tx[H7_UART_TX_SIZE];
    volatile uint16_t rx_head, rx_tail; /* head: ISR, tail: main */
    volatile uint16_t tx_head, tx_tail; /* head: main, tail: ISR */
    h7_uart_counters n;
} h7_uart;

/* BRR for baud from kernel_hz, oversampling 16 (false: error above 1 %). */
bool h7_uart_brr(uint32_t kernel_hz, uint32_t baud, uint32_t *brr);
bool h7_uart_init(h7_uart *u, h7_usart_regs *regs, uint32_t kernel_hz, uint32_t baud);
/* The USART interrupt's body. */
void h7_uart_irq(h7_uart *u);
/* Up to max received bytes; returns how many. */
size_t h7_uart_read(h7_uart *u, uint8_t *buf, size_t max);
/* All len bytes or none (a MAVLink frame must not be cut); false: refused, counted. */
bool h7_uart_write(h7_uart *u, const uint8_t *buf, size_t len);

#endif
