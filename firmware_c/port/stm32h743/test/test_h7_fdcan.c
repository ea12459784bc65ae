/*
 * test_h7_fdcan.c - h7_fdcan against a behavioural model of the M_CAN core (RM0433 ch. 56):
 *   - CCCR: INIT reads back some polls after it is set (the core finishes the frame on the
 *     bus first); CCE is writable only with INIT; the protected registers (bit timing,
 *     filters, message RAM layout) only with INIT and CCE; clearing INIT clears CCE;
 *   - the message RAM layout is taken from the registers the driver wrote (FLSSA, F0SA,
 *     TBSA), the filter elements from the RAM: the model's acceptance filtering reads the
 *     driver's filter list, so the filters are tested by their effect, not only their bits;
 *   - Tx FIFO: TXBAR must name the put index; the put index, free level and full flag
 *     follow; a bus tick sends the pending elements in order (decoded from the RAM);
 *   - Rx FIFO 0: the put/get indices, the fill level, acknowledge by RXF0A (must name the
 *     get index), message lost (RF0L) when full; IR is write-1-to-clear;
 *   - bus-off: PSR.BO and INIT set by the core; clearing INIT starts the recovery, which
 *     completes some bus ticks later; TXBCR cancels pending requests.
 */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "h7_fdcan.h"
#include "regmodel.h"
#include "test_util.h"

#define RAM_WORDS (H7_FDCAN_RAM_WORDS + 8u)
#define MAX_SENT 64u
#define OFF(f) offsetof(h7_fdcan_regs, f)

typedef struct {
    h7_fdcan_regs r;
    h7_reg ram[RAM_WORDS];
    bool init_stuck;       /* fault injection: INIT never reads back */
    unsigned init_wait;
    unsigned tx_put, tx_get, tx_fill;
    uint32_t tx_order[8];  /* element index per queue position */
    link_can_frame sent[MAX_SENT];
    unsigned n_sent;
    unsigned rx_put, rx_get, rx_fill;
    unsigned recovery;     /* bus ticks until bus-off recovery completes (0: none) */
} can_model;

static can_model g_m;
static regmodel_dev g_dev_regs, g_dev_ram;

static bool in_config(const can_model *m)
{
    return (m->r.CCCR & (FDCAN_CCCR_INIT | FDCAN_CCCR_CCE)) == (FDCAN_CCCR_INIT | FDCAN_CCCR_CCE);
}

static unsigned word_of(uint32_t sa)
{
    return (sa & FDCAN_SA_MASK) / 4u;
}

static bool is_protected(size_t off)
{
    return off == OFF(DBTP) || off == OFF(TEST) || off == OFF(RWD) || off == OFF(NBTP) ||
           off == OFF(TSCC) || off == OFF(TOCC) || off == OFF(TDCR) || off == OFF(GFC) ||
           off == OFF(SIDFC) || off == OFF(XIDFC) || off == OFF(XIDAM) || off == OFF(RXF0C) ||
           off == OFF(RXF1C) || off == OFF(RXBC) || off == OFF(RXESC) || off == OFF(TXBC) ||
           off == OFF(TXESC) || off == OFF(TXEFC);
}

static void regs_write(regmodel_dev *d, size_t off, h7_reg *reg, uint32_t v)
{
    can_model *m = d->ctx;
    if (off == OFF(CCCR)) {
        const uint32_t old = *reg;
        uint32_t nv = old;
        if ((v & FDCAN_CCCR_INIT) != 0u && (old & FDCAN_CCCR_INIT) == 0u) {
            m->init_wait = m->init_stuck ? UINT32_MAX : 4u; /* reads back later */
        }
        if ((v & FDCAN_CCCR_INIT) == 0u && (old & FDCAN_CCCR_INIT) != 0u) {
            nv &= ~(FDCAN_CCCR_INIT | FDCAN_CCCR_CCE); /* hardware clears CCE with INIT */
            m->init_wait = 0u;
            if ((m->r.PSR & FDCAN_PSR_BO) != 0u) {
                m->recovery = 3u; /* 128 x 11 recessive bits */
            }
        }
        if ((v & FDCAN_CCCR_CCE) != 0u && (old & FDCAN_CCCR_CCE) == 0u) {
            if ((old & FDCAN_CCCR_INIT) == 0u) {
                regmodel_violation("CCCR.CCE set without INIT (ignored)");
            } else {
                nv |= FDCAN_CCCR_CCE;
            }
        }
        if ((v & FDCAN_CCCR_CCE) == 0u) {
            nv &= ~FDCAN_CCCR_CCE;
        }
        const uint32_t cfg = FDCAN_CCCR_FDOE | FDCAN_CCCR_BRSE | FDCAN_CCCR_DAR | FDCAN_CCCR_MON |
                             FDCAN_CCCR_TEST;
        if (((v ^ old) & cfg) != 0u) {
            if (in_config(m)) {
                nv = (nv & ~cfg) | (v & cfg);
            } else {
                regmodel_violation("CCCR configuration bit changed outside INIT+CCE (ignored)");
            }
        }
        nv = (nv & ~(FDCAN_CCCR_CSR | FDCAN_CCCR_CSA)) | (v & FDCAN_CCCR_CSR);
        if ((v & FDCAN_CCCR_CSR) != 0u) {
            nv |= FDCAN_CCCR_CSA;
        }
        *reg = nv;
        return;
    }
    if (is_protected(off)) {
        if (!in_config(m)) {
            regmodel_violation("protected register 0x%03x written outside INIT+CCE (ignored)",
                               (unsigned)off);
            return;
        }
        *reg = v;
        return;
    }
    if (off == OFF(IR)) {
        *reg &= ~v; /* rc_w1 */
        return;
    }
    if (off == OFF(TXBAR)) {
        for (unsigned i = 0u; i < 32u; ++i) {
            if ((v & (1u << i)) == 0u) {
                continue;
            }
            if (i != m->tx_put || m->tx_fill >= 8u) {
                regmodel_violation("TXBAR bit %u: put index %u, fill %u", i, m->tx_put, m->tx_fill);
                continue;
            }
            m->tx_order[(m->tx_get + m->tx_fill) % 8u] = i;
            m->tx_fill++;
            m->tx_put = (m->tx_put + 1u) % 8u;
            m->r.TXBRP |= 1u << i;
        }
        return;
    }
    if (off == OFF(TXBCR)) {
        /* cancel pending requests: the queue drops them, the elements are free again */
        unsigned kept = 0u;
        uint32_t order[8];
        for (unsigned k = 0u; k < m->tx_fill; ++k) {
            const uint32_t e = m->tx_order[(m->tx_get + k) % 8u];
            if ((v & (1u << e)) != 0u) {
                m->r.TXBRP &= ~(1u << e);
                m->r.TXBCF |= 1u << e;
            } else {
                order[kept++] = e;
            }
        }
        for (unsigned k = 0u; k < kept; ++k) {
            m->tx_order[(m->tx_get + k) % 8u] = order[k];
        }
        m->tx_get = (m->tx_get + m->tx_fill - kept) % 8u;
        m->tx_fill = kept;
        for (unsigned k = 0u; k < kept; ++k) {
            m->tx_order[(m->tx_get + k) % 8u] = order[k];
        }
        return;
    }
    if (off == OFF(RXF0A)) {
        if (m->rx_fill == 0u || v != m->rx_get) {
            regmodel_violation("RXF0A %u: get index %u, fill %u", (unsigned)v, m->rx_get, m->rx_fill);
            return;
        }
        m->rx_get = (m->rx_get + 1u) % 8u;
        m->rx_fill--;
        return;
    }
    if (off == OFF(PSR) || off == OFF(ECR) || off == OFF(RXF0S) || off == OFF(TXFQS) ||
        off == OFF(TXBRP)) {
        return; /* read-only */
    }
    *reg = v;
}

static void regs_read(regmodel_dev *d, size_t off, h7_reg *reg)
{
    can_model *m = d->ctx;
    if (off == OFF(CCCR) && m->init_wait != UINT32_MAX && m->init_wait > 0u &&
        --m->init_wait == 0u) {
        *reg |= FDCAN_CCCR_INIT;
    } else if (off == OFF(TXFQS)) {
        *reg = (8u - m->tx_fill) | (m->tx_get << 8) | (m->tx_put << FDCAN_TXFQS_TFQPI_SHIFT) |
               (m->tx_fill == 8u ? FDCAN_TXFQS_TFQF : 0u);
    } else if (off == OFF(RXF0S)) {
        *reg = m->rx_fill | (m->rx_get << FDCAN_RXF0S_F0GI_SHIFT) |
               (m->rx_put << FDCAN_RXF0S_F0PI_SHIFT) | (m->rx_fill == 8u ? (1u << 24) : 0u) |
               ((m->r.IR & FDCAN_IR_RF0L) != 0u ? FDCAN_RXF0S_RF0L : 0u);
    }
}

static void model_reset(void)
{
    memset(&g_m, 0, sizeof g_m);
    g_m.r.CCCR = FDCAN_CCCR_INIT; /* reset value: in initialisation */
    g_m.r.TXFQS = 8u;
    for (unsigned i = 0u; i < RAM_WORDS; ++i) {
        g_m.ram[i] = 0xDEADBEEFu; /* undefined after power-on */
    }
    regmodel_reset();
    g_dev_regs = (regmodel_dev){"FDCAN1", &g_m.r, sizeof g_m.r, &g_m, regs_read, regs_write};
    g_dev_ram = (regmodel_dev){"SRAMCAN", g_m.ram, sizeof g_m.ram, &g_m, NULL, NULL};
    regmodel_add(&g_dev_regs);
    regmodel_add(&g_dev_ram);
}

/* The bus: pending frames go out in FIFO order; a bus-off recovery advances. */
static void model_tick(void)
{
    can_model *m = &g_m;
    if (m->recovery > 0u && --m->recovery == 0u) {
        m->r.PSR &= ~FDCAN_PSR_BO;
        m->r.ECR = 0u;
    }
    if ((m->r.CCCR & FDCAN_CCCR_INIT) != 0u || (m->r.PSR & FDCAN_PSR_BO) != 0u) {
        return;
    }
    const unsigned tbsa = word_of(m->r.TXBC);
    while (m->tx_fill > 0u) {
        const uint32_t e = m->tx_order[m->tx_get];
        const h7_reg *w = &m->ram[tbsa + e * 4u];
        link_can_frame f;
        memset(&f, 0, sizeof f);
        f.id = (w[0] >> FDCAN_E0_STDID_SHIFT) & 0x7FFu;
        f.len = (uint8_t)((w[1] >> FDCAN_E1_DLC_SHIFT) & 0xFu);
        for (unsigned i = 0u; i < 8u && i < f.len; ++i) {
            f.data[i] = (uint8_t)(w[2u + i / 4u] >> (8u * (i % 4u)));
        }
        if ((w[0] & (FDCAN_E0_XTD | FDCAN_E0_RTR)) != 0u || (w[1] & FDCAN_E1_FDF) != 0u) {
            regmodel_violation("Tx element %u is not a classic standard data frame", (unsigned)e);
        }
        if (m->n_sent < MAX_SENT) {
            m->sent[m->n_sent++] = f;
        }
        m->r.TXBRP &= ~(1u << e);
        m->r.TXBTO |= 1u << e;
        m->tx_get = (m->tx_get + 1u) % 8u;
        m->tx_fill--;
    }
}

/* Acceptance filtering as the core does it, from the driver's filter list in the RAM. */
static bool model_accepts(uint32_t id, bool ext, bool rtr)
{
    const uint32_t gfc = g_m.r.GFC;
    if (rtr && ((ext && (gfc & FDCAN_GFC_RRFE) != 0u) || (!ext && (gfc & FDCAN_GFC_RRFS) != 0u))) {
        return false;
    }
    if (!ext) {
        const unsigned lss = (g_m.r.SIDFC >> FDCAN_SIDFC_LSS_SHIFT) & 0xFFu;
        const unsigned base = word_of(g_m.r.SIDFC);
        for (unsigned i = 0u; i < lss; ++i) {
            const uint32_t e = g_m.ram[base + i];
            const uint32_t sft = e >> 30;
            const uint32_t sfec = (e >> 27) & 0x7u;
            const uint32_t id1 = (e >> FDCAN_SFID1_SHIFT) & 0x7FFu;
            const uint32_t id2 = e & 0x7FFu;
            bool match = false;
            if (sft == 0u) {
                match = id >= id1 && id <= id2;
            } else if (sft == 1u) {
                match = id == id1 || id == id2;
            } else if (sft == 2u) {
                match = (id & id2) == (id1 & id2);
            }
            if (match && sfec != 0u) {
                return sfec == 1u; /* store in FIFO 0; 3 = reject */
            }
        }
    }
    const uint32_t anf = ext ? (gfc >> 2) & 0x3u : (gfc >> 4) & 0x3u;
    return anf == 0u; /* 0: FIFO 0; 1: FIFO 1 (unused here); 2, 3: reject */
}

/* A frame arrives from the bus; true if stored in Rx FIFO 0. */
static bool model_inject(uint32_t id, bool ext, bool rtr, uint8_t len, const uint8_t *data)
{
    can_model *m = &g_m;
    if ((m->r.CCCR & FDCAN_CCCR_INIT) != 0u || !model_accepts(id, ext, rtr)) {
        return false;
    }
    const unsigned size = (m->r.RXF0C >> FDCAN_RXF0C_F0S_SHIFT) & 0x7Fu;
    if (m->rx_fill >= size) {
        m->r.IR |= FDCAN_IR_RF0L; /* blocking mode: the new frame is lost */
        return false;
    }
    h7_reg *w = &m->ram[word_of(m->r.RXF0C) + m->rx_put * 4u];
    w[0] = (ext ? (id | FDCAN_E0_XTD) : (id << FDCAN_E0_STDID_SHIFT)) | (rtr ? FDCAN_E0_RTR : 0u);
    w[1] = (uint32_t)len << FDCAN_E1_DLC_SHIFT;
    w[2] = 0u;
    w[3] = 0u;
    for (unsigned i = 0u; i < len && i < 8u; ++i) {
        w[2u + i / 4u] |= (uint32_t)data[i] << (8u * (i % 4u));
    }
    m->rx_put = (m->rx_put + 1u) % size;
    m->rx_fill++;
    return true;
}

static const uint16_t k_ids[2] = {0x101u, 0x102u};

static h7_fdcan g_c;

static bool start(void)
{
    model_reset();
    h7_fdcan_timing t;
    return h7_fdcan_timing_for(80000000u, 1000000u, 800u, &t) == H7_FDCAN_OK &&
           h7_fdcan_init(&g_c, &g_m.r, g_m.ram, &t, k_ids, 2u) == H7_FDCAN_OK;
}

static void test_timing(void)
{
    h7_fdcan_timing t;
    CHECK(h7_fdcan_timing_for(80000000u, 1000000u, 800u, &t) == H7_FDCAN_OK);
    CHECK(t.brp == 1u && t.tseg1 == 63u && t.tseg2 == 16u && t.sjw == 16u);
    const struct {
        uint32_t hz, rate;
        uint16_t sp;
    } ok[] = {{80000000u, 1000000u, 800u}, {100000000u, 1000000u, 875u}, {8000000u, 1000000u, 750u},
              {80000000u, 500000u, 875u}, {120000000u, 1000000u, 800u}};
    for (unsigned i = 0u; i < sizeof ok / sizeof ok[0]; ++i) {
        CHECK(h7_fdcan_timing_for(ok[i].hz, ok[i].rate, ok[i].sp, &t) == H7_FDCAN_OK);
        const uint32_t tq = 1u + t.tseg1 + t.tseg2;
        CHECK(ok[i].hz == ok[i].rate * t.brp * tq); /* exact bit rate */
        const uint32_t sp = (1000u * (1u + t.tseg1) + tq / 2u) / tq;
        CHECK(sp + 1000u / tq >= ok[i].sp && sp <= ok[i].sp + 1000u / tq); /* nearest quantum */
        CHECK(t.sjw >= 1u && t.sjw <= t.tseg2);
    }
    CHECK(h7_fdcan_timing_for(7000000u, 1000000u, 800u, &t) == H7_FDCAN_E_TIMING); /* 7 tq */
    CHECK(h7_fdcan_timing_for(80000000u, 0u, 800u, &t) == H7_FDCAN_E_TIMING);
    CHECK(h7_fdcan_timing_for(80000000u, 1000000u, 400u, &t) == H7_FDCAN_E_TIMING);
}

static void test_init(void)
{
    CHECK(start());
    CHECK(regmodel_violations() == 0u);
    CHECK((g_m.r.CCCR & (FDCAN_CCCR_INIT | FDCAN_CCCR_CCE | FDCAN_CCCR_FDOE | FDCAN_CCCR_BRSE)) == 0u);
    const uint32_t nbtp = g_m.r.NBTP;
    CHECK(((nbtp >> FDCAN_NBTP_NBRP_SHIFT) & 0x1FFu) + 1u == 1u);
    CHECK(((nbtp >> FDCAN_NBTP_NTSEG1_SHIFT) & 0xFFu) + 1u == 63u);
    CHECK(((nbtp >> FDCAN_NBTP_NTSEG2_SHIFT) & 0x7Fu) + 1u == 16u);
    CHECK(((nbtp >> FDCAN_NBTP_NSJW_SHIFT) & 0x7Fu) + 1u == 16u);
    CHECK(((g_m.r.SIDFC >> FDCAN_SIDFC_LSS_SHIFT) & 0xFFu) == 2u && word_of(g_m.r.SIDFC) == 0u);
    CHECK(g_m.ram[0] == (FDCAN_SFT_CLASSIC | FDCAN_SFEC_FIFO0 | (0x101u << 16) | 0x7FFu));
    CHECK(g_m.ram[1] == (FDCAN_SFT_CLASSIC | FDCAN_SFEC_FIFO0 | (0x102u << 16) | 0x7FFu));
    CHECK(g_m.r.GFC == (FDCAN_GFC_ANFS_REJECT | FDCAN_GFC_ANFE_REJECT | FDCAN_GFC_RRFS | FDCAN_GFC_RRFE));
    CHECK(word_of(g_m.r.RXF0C) == H7_FDCAN_RX_WORD && ((g_m.r.RXF0C >> 16) & 0x7Fu) == 8u);
    CHECK(word_of(g_m.r.TXBC) == H7_FDCAN_TX_WORD && ((g_m.r.TXBC >> 24) & 0x3Fu) == 8u);
    CHECK(g_m.r.RXESC == 0u && g_m.r.TXESC == 0u && g_m.r.TXEFC == 0u);
    /* the layout stays inside the RAM given */
    CHECK(H7_FDCAN_TX_WORD + 8u * H7_FDCAN_ELEM_WORDS == H7_FDCAN_RAM_WORDS);
    for (unsigned w = 2u; w < H7_FDCAN_RAM_WORDS; ++w) {
        CHECK(g_m.ram[w] == 0u); /* cleared: no stale element from power-on */
    }
    CHECK(g_m.ram[H7_FDCAN_RAM_WORDS] == 0xDEADBEEFu); /* and nothing beyond it touched */

    /* warm start (the core running, INIT clear): INIT reads back only after some polls,
       and CCE before that would be ignored, the bit timing refused */
    model_reset();
    g_m.r.CCCR = 0u;
    h7_fdcan_timing t;
    CHECK(h7_fdcan_timing_for(80000000u, 1000000u, 800u, &t) == H7_FDCAN_OK);
    CHECK(h7_fdcan_init(&g_c, &g_m.r, g_m.ram, &t, k_ids, 2u) == H7_FDCAN_OK);
    CHECK(regmodel_violations() == 0u && g_m.r.NBTP != 0u);
    model_reset();
    g_m.r.CCCR = 0u;
    g_m.init_stuck = true;
    CHECK(h7_fdcan_init(&g_c, &g_m.r, g_m.ram, &t, k_ids, 2u) == H7_FDCAN_E_TIMEOUT);
    t.sjw = 17u; /* > tseg2 */
    CHECK(h7_fdcan_init(&g_c, &g_m.r, g_m.ram, &t, k_ids, 2u) == H7_FDCAN_E_TIMING);
    CHECK(h7_fdcan_init(&g_c, &g_m.r, g_m.ram, &t, k_ids, 0u) == H7_FDCAN_E_TIMING);
}

static void test_filters(void)
{
    CHECK(start());
    const uint8_t d[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    CHECK(model_inject(0x101u, false, false, 8u, d));
    CHECK(model_inject(0x102u, false, false, 8u, d));
    /* the rig's own outputs, neighbours, extended and remote frames never reach the FIFO */
    const uint32_t others[] = {0x110u, 0x120u, 0x130u, 0x100u, 0x103u, 0x001u, 0x7FFu};
    for (unsigned i = 0u; i < sizeof others / sizeof others[0]; ++i) {
        CHECK(!model_inject(others[i], false, false, 8u, d));
    }
    CHECK(!model_inject(0x101u, true, false, 8u, d));
    CHECK(!model_inject(0x101u, false, true, 0u, d));
    link_can_frame f;
    CHECK(h7_fdcan_receive(&g_c, &f) && f.id == 0x101u && f.len == 8u && memcmp(f.data, d, 8) == 0);
    CHECK(h7_fdcan_receive(&g_c, &f) && f.id == 0x102u);
    CHECK(!h7_fdcan_receive(&g_c, &f));
    CHECK(g_c.n.rx_frames == 2u && regmodel_violations() == 0u);
}

static void test_rx_fifo(void)
{
    CHECK(start());
    link_can_frame f;
    for (unsigned k = 0u; k < 20u; ++k) { /* the get index goes round the 8 elements */
        const uint8_t d[3] = {(uint8_t)k, 0xA5u, (uint8_t)(255u - k)};
        CHECK(model_inject(k % 2u ? 0x102u : 0x101u, false, false, 3u, d));
        CHECK(h7_fdcan_receive(&g_c, &f));
        CHECK(f.len == 3u && f.data[0] == (uint8_t)k && f.data[1] == 0xA5u &&
              f.data[2] == (uint8_t)(255u - k) && f.data[3] == 0u);
    }
    CHECK(g_m.rx_get == 20u % 8u);
    /* full: the ninth is lost, counted once, and the flag cleared */
    for (unsigned k = 0u; k < 9u; ++k) {
        const uint8_t d[1] = {(uint8_t)k};
        (void)model_inject(0x101u, false, false, 1u, d);
    }
    unsigned got = 0u;
    while (h7_fdcan_receive(&g_c, &f)) {
        CHECK(f.data[0] == (uint8_t)got);
        got++;
    }
    CHECK(got == 8u && g_c.n.rx_lost == 1u);
    CHECK((g_m.r.IR & FDCAN_IR_RF0L) == 0u);
    CHECK(regmodel_violations() == 0u);
}

static link_can_frame frame(uint32_t id, uint8_t len, uint8_t seed)
{
    link_can_frame f;
    memset(&f, 0, sizeof f);
    f.id = id;
    f.len = len;
    for (unsigned i = 0u; i < len; ++i) {
        f.data[i] = (uint8_t)(seed + 17u * i);
    }
    return f;
}

static void test_tx_fifo(void)
{
    CHECK(start());
    const uint32_t ids[3] = {0x120u, 0x110u, 0x130u};
    for (unsigned i = 0u; i < 3u; ++i) {
        const link_can_frame f = frame(ids[i], 8u, (uint8_t)i);
        CHECK(h7_fdcan_send(&g_c, &f));
    }
    CHECK(g_m.tx_put == 3u && g_m.tx_fill == 3u);
    model_tick();
    CHECK(g_m.n_sent == 3u);
    for (unsigned i = 0u; i < 3u && i < g_m.n_sent; ++i) {
        const link_can_frame want = frame(ids[i], 8u, (uint8_t)i);
        CHECK(g_m.sent[i].id == want.id && g_m.sent[i].len == 8u &&
              memcmp(g_m.sent[i].data, want.data, 8) == 0);
    }
    /* round the ring: the put index wraps */
    for (unsigned i = 0u; i < 21u; ++i) {
        const link_can_frame f = frame(0x110u, (uint8_t)(i % 9u), (uint8_t)(100u + i));
        CHECK(h7_fdcan_send(&g_c, &f));
        if (i % 3u == 2u) {
            model_tick();
        }
    }
    CHECK(g_m.n_sent == 24u && g_m.tx_fill == 0u && g_m.tx_put == 24u % 8u);
    CHECK(g_m.sent[3 + 7].len == 7u && g_m.sent[3 + 7].data[0] == 107u);
    /* full: eight queue, the ninth is refused */
    for (unsigned i = 0u; i < 8u; ++i) {
        const link_can_frame f = frame(0x110u, 8u, 0u);
        CHECK(h7_fdcan_send(&g_c, &f));
    }
    const link_can_frame f = frame(0x110u, 8u, 0u);
    CHECK(!h7_fdcan_send(&g_c, &f) && g_c.n.tx_full == 1u);
    /* not classic standard data frames: refused */
    link_can_frame x = frame(0x110u | LINK_CAN_EFF_FLAG, 8u, 0u);
    model_tick();
    CHECK(!h7_fdcan_send(&g_c, &x));
    x = frame(0x110u, 8u, 0u);
    x.len = 9u;
    CHECK(!h7_fdcan_send(&g_c, &x));
    CHECK(regmodel_violations() == 0u);
}

static void test_bus_off(void)
{
    CHECK(start());
    for (unsigned i = 0u; i < 2u; ++i) {
        const link_can_frame f = frame(0x110u, 8u, (uint8_t)(50u + i)); /* stale commands */
        CHECK(h7_fdcan_send(&g_c, &f));
    }
    /* the core goes bus-off: BO, INIT set by hardware, TEC past 255 */
    g_m.r.PSR |= FDCAN_PSR_BO;
    g_m.r.CCCR |= FDCAN_CCCR_INIT;
    g_m.r.IR |= FDCAN_IR_BO;
    g_m.r.ECR = 0xF8u;
    h7_fdcan_events ev;
    h7_fdcan_poll(&g_c, &ev);
    CHECK(ev.entered_bus_off && g_c.bus_off && g_c.n.bus_off == 1u && ev.tec == 0xF8u);
    CHECK(g_c.n.tx_cancelled == 2u && g_m.tx_fill == 0u && g_m.r.TXBRP == 0u);
    CHECK((g_m.r.CCCR & FDCAN_CCCR_INIT) == 0u && g_m.recovery > 0u); /* recovery started */
    CHECK((g_m.r.IR & FDCAN_IR_BO) == 0u);
    const link_can_frame f = frame(0x110u, 8u, 1u);
    CHECK(!h7_fdcan_send(&g_c, &f) && g_c.n.tx_bus_off == 1u);
    h7_fdcan_poll(&g_c, &ev);
    CHECK(!ev.entered_bus_off && g_c.n.bus_off == 1u); /* counted once */
    model_tick();
    model_tick();
    model_tick(); /* recovery complete */
    h7_fdcan_poll(&g_c, &ev);
    CHECK(!g_c.bus_off);
    CHECK(h7_fdcan_send(&g_c, &f));
    model_tick();
    CHECK(g_m.n_sent == 1u && g_m.sent[0].data[0] == 1u); /* the stale ones never went out */
    CHECK(regmodel_violations() == 0u);

    /* error passive: one event per transition */
    g_m.r.PSR |= FDCAN_PSR_EP;
    h7_fdcan_poll(&g_c, &ev);
    CHECK(ev.entered_error_passive && g_c.n.error_passive == 1u);
    h7_fdcan_poll(&g_c, &ev);
    CHECK(!ev.entered_error_passive && g_c.n.error_passive == 1u);
    g_m.r.PSR &= ~FDCAN_PSR_EP;
    h7_fdcan_poll(&g_c, &ev);
    g_m.r.PSR |= FDCAN_PSR_EP;
    h7_fdcan_poll(&g_c, &ev);
    CHECK(g_c.n.error_passive == 2u);
}

/* The model must see a driver that writes the bit timing outside configuration mode. */
static void test_model_catches_a_wrong_sequence(void)
{
    (void)printf("negative tests: the model must report what follows\n");
    CHECK(start());
    h7_wr(&g_m.r.NBTP, 0u);
    CHECK(regmodel_violations() == 1u && g_m.r.NBTP != 0u);
    h7_wr(&g_m.r.TXBAR, 1u << 5); /* not the put index */
    CHECK(regmodel_violations() == 2u);
    h7_wr(&g_m.r.RXF0A, 0u); /* nothing to acknowledge */
    CHECK(regmodel_violations() == 3u);
}

int main(void)
{
    test_timing();
    test_init();
    test_filters();
    test_rx_fifo();
    test_tx_fifo();
    test_bus_off();
    test_model_catches_a_wrong_sequence();
    return test_report("test_h7_fdcan");
}
