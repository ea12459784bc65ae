/* h7_uart.c - see h7_uart.h. RM0433 rev 8 chapter 48 (USART), FIFO mode off. */
#include "h7_uart.h"

#define RX_MASK (H7_UART_RX_SIZE - 1u)
#define TX_MASK (H7_UART_TX_SIZE - 1u)
_Static_assert((H7_UART_RX_SIZE & RX_MASK) == 0u && (H7_UART_TX_SIZE & TX_MASK) == 0u,
               "ring sizes must be powers of two");

bool h7_uart_brr(uint32_t kernel_hz, uint32_t baud, uint32_t *brr)
{
    if (baud == 0u) {
        return false;
    }
    const uint32_t div = (kernel_hz + baud / 2u) / baud; /* oversampling 16: BRR = f / baud */
    if (div < 16u || div > 0xFFFFu) {
        return false;
    }
    const uint32_t actual = kernel_hz / div;
    const uint32_t err = actual > baud ? actual - baud : baud - actual;
    if (err > baud / 100u) {
        return false;
    }
    *brr = div;
    return true;
}

bool h7_uart_init(h7_uart *u, h7_usart_regs *regs, uint32_t kernel_hz, uint32_t baud)
{
    uint32_t brr = 0u;
    if (u == NULL || regs == NULL || !h7_uart_brr(kernel_hz, baud, &brr)) {
        return false;
    }
    *u = (h7_uart){0};
    u->regs = regs;
    h7_wr(&regs->CR1, 0u); /* UE off: BRR and the frame format are writable only then */
    h7_wr(&regs->CR2, 0u); /* 1 stop bit */
    h7_wr(&regs->CR3, 0u);
    h7_wr(&regs->PRESC, 0u);
    h7_wr(&regs->BRR, brr);
    h7_wr(&regs->ICR, USART_ICR_PECF | USART_ICR_FECF | USART_ICR_NECF | USART_ICR_ORECF);
    h7_wr(&regs->CR1, USART_CR1_UE | USART_CR1_RE | USART_CR1_TE | USART_CR1_RXNEIE);
    return true;
}

void h7_uart_irq(h7_uart *u)
{
    h7_usart_regs *r = u->regs;
    const uint32_t isr = h7_rd(&r->ISR);
    if ((isr & (USART_ISR_PE | USART_ISR_FE | USART_ISR_NE)) != 0u) {
        u->n.rx_errors++;
        h7_wr(&r->ICR, USART_ICR_PECF | USART_ICR_FECF | USART_ICR_NECF);
    }
    if ((isr & USART_ISR_ORE) != 0u) {
        u->n.rx_overruns++;
        h7_wr(&r->ICR, USART_ICR_ORECF);
    }
    if ((isr & USART_ISR_RXNE) != 0u) {
        const uint8_t b = (uint8_t)h7_rd(&r->RDR); /* reading RDR clears RXNE */
        const uint16_t next = (uint16_t)((u->rx_head + 1u) & RX_MASK);
        if (next == u->rx_tail) {
            u->n.rx_dropped++;
        } else {
            u->rx[u->rx_head] = b;
            u->rx_head = next;
            u->n.rx_bytes++;
        }
    }
    if ((isr & USART_ISR_TXE) != 0u && (h7_rd(&r->CR1) & USART_CR1_TXEIE) != 0u) {
        if (u->tx_tail == u->tx_head) {
            h7_modify(&r->CR1, USART_CR1_TXEIE, 0u); /* drained */
        } else {
            h7_wr(&r->TDR, u->tx[u->tx_tail]);
            u->tx_tail = (uint16_t)((u->tx_tail + 1u) & TX_MASK);
            u->n.tx_bytes++;
        }
    }
}

size_t h7_uart_read(h7_uart *u, uint8_t *buf, size_t max)
{
    size_t n = 0u;
    while (n < max && u->rx_tail != u->rx_head) {
        buf[n++] = u->rx[u->rx_tail];
        u->rx_tail = (uint16_t)((u->rx_tail + 1u) & RX_MASK);
    }
    return n;
}

bool h7_uart_write(h7_uart *u, const uint8_t *buf, size_t len)
{
    const uint16_t head = u->tx_head;
    const size_t used = (size_t)((head - u->tx_tail) & TX_MASK);
    if (len > (H7_UART_TX_SIZE - 1u) - used) {
        u->n.tx_dropped++;
        return false;
    }
    for (size_t i = 0u; i < len; ++i) {
        u->tx[(head + i) & TX_MASK] = buf[i];
    }
    u->tx_head = (uint16_t)((head + len) & TX_MASK);
    h7_modify(&u->regs->CR1, 0u, USART_CR1_TXEIE);
    return true;
}
