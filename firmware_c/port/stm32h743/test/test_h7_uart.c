/*
 * test_h7_uart.c - h7_uart (USART3, the MAVLink link) against a model of the USART
 * (RM0433 ch. 48, FIFO off): BRR writable only while UE is off; TDR may be written only
 * when TXE, then the byte shifts out on the model's clock and TXE returns; a received byte
 * sets RXNE until RDR is read, a second one meanwhile is an overrun (ORE, the byte lost);
 * error flags clear by writing 1 to ICR.
 */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "h7_uart.h"
#include "regmodel.h"
#include "test_util.h"

#define OFF(f) offsetof(h7_usart_regs, f)

typedef struct {
    h7_usart_regs r;
    uint8_t line[1024]; /* what went out on TX */
    size_t n_line;
    bool tdr_full;
} uart_model;

static uart_model g_m;
static regmodel_dev g_dev;

static void uart_write(regmodel_dev *d, size_t off, h7_reg *reg, uint32_t v)
{
    uart_model *m = d->ctx;
    if (off == OFF(BRR) || off == OFF(CR2) || off == OFF(PRESC)) {
        if ((m->r.CR1 & USART_CR1_UE) != 0u) {
            regmodel_violation("USART BRR/CR2/PRESC written with UE set (ignored)");
            return;
        }
    }
    if (off == OFF(TDR)) {
        if (m->tdr_full) {
            regmodel_violation("TDR written while not empty (byte lost)");
            return;
        }
        m->tdr_full = true;
        m->r.ISR &= ~(USART_ISR_TXE | USART_ISR_TC);
        *reg = v & 0xFFu;
        return;
    }
    if (off == OFF(ICR)) {
        m->r.ISR &= ~(v & (USART_ICR_PECF | USART_ICR_FECF | USART_ICR_NECF | USART_ICR_ORECF));
        return;
    }
    if (off == OFF(ISR) || off == OFF(RDR)) {
        return; /* read-only */
    }
    *reg = v;
}

static void uart_read(regmodel_dev *d, size_t off, h7_reg *reg)
{
    uart_model *m = d->ctx;
    (void)reg;
    if (off == OFF(RDR)) {
        m->r.ISR &= ~USART_ISR_RXNE;
    }
}

/* one character time: the byte in TDR leaves */
static void model_shift(void)
{
    if (g_m.tdr_full) {
        if (g_m.n_line < sizeof g_m.line) {
            g_m.line[g_m.n_line++] = (uint8_t)g_m.r.TDR;
        }
        g_m.tdr_full = false;
        g_m.r.ISR |= USART_ISR_TXE | USART_ISR_TC;
    }
}

static void model_receive(uint8_t b)
{
    if ((g_m.r.ISR & USART_ISR_RXNE) != 0u) {
        g_m.r.ISR |= USART_ISR_ORE; /* overrun: the new byte is lost */
        return;
    }
    g_m.r.RDR = b;
    g_m.r.ISR |= USART_ISR_RXNE;
}

static void model_reset(void)
{
    memset(&g_m, 0, sizeof g_m);
    g_m.r.ISR = USART_ISR_TXE | USART_ISR_TC;
    regmodel_reset();
    g_dev = (regmodel_dev){"USART3", &g_m.r, sizeof g_m.r, &g_m, uart_read, uart_write};
    regmodel_add(&g_dev);
}

/* the interrupt controller: call the ISR while one of its enabled sources is pending */
static void service(h7_uart *u)
{
    for (unsigned guard = 0u; guard < 4000u; ++guard) {
        const bool tx = (g_m.r.CR1 & USART_CR1_TXEIE) != 0u && (g_m.r.ISR & USART_ISR_TXE) != 0u;
        const bool rx = (g_m.r.CR1 & USART_CR1_RXNEIE) != 0u &&
                        (g_m.r.ISR & (USART_ISR_RXNE | USART_ISR_ORE)) != 0u;
        if (tx || rx) {
            h7_uart_irq(u);
        }
        model_shift();
        if (!tx && !rx && !g_m.tdr_full) {
            return;
        }
    }
}

static h7_uart g_u;

static void test_brr(void)
{
    uint32_t brr = 0u;
    CHECK(h7_uart_brr(100000000u, 115200u, &brr) && brr == 868u);
    CHECK(h7_uart_brr(120000000u, 115200u, &brr) && brr == 1042u);
    CHECK(h7_uart_brr(16000000u, 1000000u, &brr) && brr == 16u);
    CHECK(!h7_uart_brr(1000000u, 115200u, &brr));  /* below 16 */
    CHECK(!h7_uart_brr(2000000u, 115200u, &brr));  /* 17: 3.5 % off */
    CHECK(!h7_uart_brr(100000000u, 0u, &brr));
}

static void test_tx(void)
{
    model_reset();
    CHECK(h7_uart_init(&g_u, &g_m.r, 100000000u, 115200u));
    CHECK(regmodel_violations() == 0u && g_m.r.BRR == 868u);
    CHECK(g_m.r.CR1 == (USART_CR1_UE | USART_CR1_RE | USART_CR1_TE | USART_CR1_RXNEIE));
    static const char msg[] = "MAVLink frame bytes";
    CHECK(h7_uart_write(&g_u, (const uint8_t *)msg, sizeof msg - 1u));
    CHECK((g_m.r.CR1 & USART_CR1_TXEIE) != 0u);
    service(&g_u);
    CHECK(g_m.n_line == sizeof msg - 1u && memcmp(g_m.line, msg, sizeof msg - 1u) == 0);
    CHECK((g_m.r.CR1 & USART_CR1_TXEIE) == 0u); /* drained: interrupt off */
    /* all or nothing: 255 bytes fit, a frame that does not fit is refused whole */
    uint8_t big[200];
    for (unsigned i = 0u; i < sizeof big; ++i) {
        big[i] = (uint8_t)i;
    }
    g_m.n_line = 0u;
    CHECK(h7_uart_write(&g_u, big, 200u));
    CHECK(!h7_uart_write(&g_u, big, 100u) && g_u.n.tx_dropped == 1u);
    CHECK(h7_uart_write(&g_u, big, 55u));
    CHECK(!h7_uart_write(&g_u, big, 1u) && g_u.n.tx_dropped == 2u);
    service(&g_u);
    CHECK(g_m.n_line == 255u && g_m.line[199] == 199u && g_m.line[200] == 0u && g_m.line[254] == 54u);
    CHECK(g_u.n.tx_bytes == (sizeof msg - 1u) + 255u && regmodel_violations() == 0u);
}

static void test_rx(void)
{
    model_reset();
    CHECK(h7_uart_init(&g_u, &g_m.r, 100000000u, 115200u));
    for (unsigned i = 0u; i < 10u; ++i) {
        model_receive((uint8_t)(0x30u + i));
        service(&g_u);
    }
    uint8_t buf[64];
    CHECK(h7_uart_read(&g_u, buf, 4u) == 4u && buf[0] == 0x30u && buf[3] == 0x33u);
    CHECK(h7_uart_read(&g_u, buf, sizeof buf) == 6u && buf[5] == 0x39u);
    CHECK(h7_uart_read(&g_u, buf, sizeof buf) == 0u);
    /* the ring holds 63: the rest is dropped and counted */
    for (unsigned i = 0u; i < 70u; ++i) {
        model_receive((uint8_t)i);
        service(&g_u);
    }
    CHECK(g_u.n.rx_dropped == 7u && h7_uart_read(&g_u, buf, sizeof buf) == 63u && buf[62] == 62u);
    /* a byte arriving before the last was read: hardware overrun, counted, flag cleared */
    model_receive(1u);
    model_receive(2u);
    service(&g_u);
    CHECK(g_u.n.rx_overruns == 1u && (g_m.r.ISR & USART_ISR_ORE) == 0u);
    CHECK(h7_uart_read(&g_u, buf, sizeof buf) == 1u && buf[0] == 1u);
    g_m.r.ISR |= USART_ISR_FE; /* framing error */
    model_receive(3u);
    service(&g_u);
    CHECK(g_u.n.rx_errors == 1u && (g_m.r.ISR & USART_ISR_FE) == 0u);
    CHECK(regmodel_violations() == 0u);
}

static void test_model_catches_a_wrong_sequence(void)
{
    (void)printf("negative tests: the model must report what follows\n");
    model_reset();
    CHECK(h7_uart_init(&g_u, &g_m.r, 100000000u, 115200u));
    h7_wr(&g_m.r.BRR, 1u); /* UE set */
    h7_wr(&g_m.r.TDR, 1u);
    h7_wr(&g_m.r.TDR, 2u); /* TDR not empty */
    CHECK(regmodel_violations() == 2u && g_m.r.BRR == 868u);
}

int main(void)
{
    test_brr();
    test_tx();
    test_rx();
    test_model_catches_a_wrong_sequence();
    return test_report("test_h7_uart");
}
