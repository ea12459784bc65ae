/* h7_fdcan.c - see h7_fdcan.h. RM0433 rev 8 chapter 56 (FDCAN), sections 56.4.1 (operating
   modes: INIT/CCE), 56.4.2 (message RAM), 56.4.3 (filters), 56.4.5 (Tx FIFO). */
#include "h7_fdcan.h"

#include <stddef.h>
#include <string.h>

h7_fdcan_status h7_fdcan_timing_for(uint32_t kernel_hz, uint32_t bitrate, uint16_t sample_permille,
                                    h7_fdcan_timing *t)
{
    if (t == NULL || bitrate == 0u || sample_permille < 500u || sample_permille > 950u) {
        return H7_FDCAN_E_TIMING;
    }
    for (uint32_t brp = 1u; brp <= 512u; ++brp) {
        if (kernel_hz % (brp * bitrate) != 0u) {
            continue; /* not exact */
        }
        const uint32_t tq = kernel_hz / (brp * bitrate); /* quanta per bit: 1 + tseg1 + tseg2 */
        if (tq < 8u || tq > 1u + 256u + 128u) {
            continue;
        }
        /* sample point after sync + tseg1 quanta */
        const uint32_t before = (tq * sample_permille + 500u) / 1000u;
        const uint32_t tseg1 = before - 1u;
        const uint32_t tseg2 = tq - before;
        if (tseg1 < 2u || tseg1 > 256u || tseg2 < 2u || tseg2 > 128u) {
            continue;
        }
        t->brp = (uint16_t)brp;
        t->tseg1 = (uint16_t)tseg1;
        t->tseg2 = (uint8_t)tseg2;
        t->sjw = (uint8_t)(tseg2 < 16u ? tseg2 : 16u);
        return H7_FDCAN_OK;
    }
    return H7_FDCAN_E_TIMING;
}

static bool wait_bits(const h7_reg *reg, uint32_t mask, uint32_t want)
{
    for (uint32_t i = 0u; i < H7_POLL_LIMIT; ++i) {
        if ((h7_rd(reg) & mask) == want) {
            return true;
        }
    }
    return false;
}

static uint32_t sa_field(uint32_t word)
{
    return (word * 4u) & FDCAN_SA_MASK; /* byte offset of the start word, bits 15:2 */
}

h7_fdcan_status h7_fdcan_init(h7_fdcan *c, h7_fdcan_regs *regs, h7_reg *ram,
                              const h7_fdcan_timing *t, const uint16_t *ids, uint8_t n_ids)
{
    if (c == NULL || regs == NULL || ram == NULL || t == NULL || ids == NULL || n_ids == 0u ||
        n_ids > 8u || t->brp == 0u || t->brp > 512u || t->tseg1 < 2u || t->tseg1 > 256u ||
        t->tseg2 < 2u || t->tseg2 > 128u || t->sjw == 0u || t->sjw > t->tseg2) {
        return H7_FDCAN_E_TIMING;
    }
    *c = (h7_fdcan){0};
    c->regs = regs;
    c->ram = ram;
    /* Out of clock-stop (power-down) first, then INIT, then CCE: the configuration
       registers are writable only with INIT and CCE both set. */
    h7_modify(&regs->CCCR, FDCAN_CCCR_CSR, 0u);
    if (!wait_bits(&regs->CCCR, FDCAN_CCCR_CSA, 0u)) {
        return H7_FDCAN_E_TIMEOUT;
    }
    h7_modify(&regs->CCCR, 0u, FDCAN_CCCR_INIT);
    if (!wait_bits(&regs->CCCR, FDCAN_CCCR_INIT, FDCAN_CCCR_INIT)) {
        return H7_FDCAN_E_TIMEOUT;
    }
    h7_modify(&regs->CCCR, 0u, FDCAN_CCCR_CCE);
    /* classic CAN (no FD, no bit rate switch), automatic retransmission on, normal mode */
    h7_modify(&regs->CCCR,
              FDCAN_CCCR_FDOE | FDCAN_CCCR_BRSE | FDCAN_CCCR_DAR | FDCAN_CCCR_MON | FDCAN_CCCR_TEST,
              0u);
    const uint32_t nbtp = ((uint32_t)(t->sjw - 1u) << FDCAN_NBTP_NSJW_SHIFT) |
                          ((uint32_t)(t->brp - 1u) << FDCAN_NBTP_NBRP_SHIFT) |
                          ((uint32_t)(t->tseg1 - 1u) << FDCAN_NBTP_NTSEG1_SHIFT) |
                          ((uint32_t)(t->tseg2 - 1u) << FDCAN_NBTP_NTSEG2_SHIFT);
    h7_wr(&regs->NBTP, nbtp);
    if (h7_rd(&regs->NBTP) != nbtp) {
        return H7_FDCAN_E_VERIFY; /* not in configuration mode after all */
    }
    /* Message RAM: clear our part (its content is undefined after power-on, and a
       stale filter element would accept a frame we never configured). */
    for (uint32_t w = 0u; w < H7_FDCAN_RAM_WORDS; ++w) {
        h7_wr(&ram[w], 0u);
    }
    /* Filters: one classic element per id (SFID2 = 0x7FF: all 11 bits must match). */
    for (uint8_t i = 0u; i < n_ids; ++i) {
        h7_wr(&ram[H7_FDCAN_FILTER_WORD + i],
              FDCAN_SFT_CLASSIC | FDCAN_SFEC_FIFO0 |
                  ((uint32_t)(ids[i] & LINK_CAN_SFF_MASK) << FDCAN_SFID1_SHIFT) |
                  LINK_CAN_SFF_MASK);
    }
    /* the list starts at word 0 of the layout today; the field is written all the same */
    // cppcheck-suppress badBitmaskCheck
    h7_wr(&regs->SIDFC, sa_field(H7_FDCAN_FILTER_WORD) | ((uint32_t)n_ids << FDCAN_SIDFC_LSS_SHIFT));
    h7_wr(&regs->XIDFC, 0u); /* no extended filters */
    /* Reject everything the filters do not accept, and every remote frame. */
    h7_wr(&regs->GFC, FDCAN_GFC_ANFS_REJECT | FDCAN_GFC_ANFE_REJECT | FDCAN_GFC_RRFS |
                          FDCAN_GFC_RRFE);
    h7_wr(&regs->RXF0C, sa_field(H7_FDCAN_RX_WORD) | (H7_FDCAN_RX_ELEMS << FDCAN_RXF0C_F0S_SHIFT));
    h7_wr(&regs->RXF1C, 0u);
    h7_wr(&regs->RXBC, 0u);
    h7_wr(&regs->RXESC, 0u); /* 8-byte data fields */
    h7_wr(&regs->TXBC, sa_field(H7_FDCAN_TX_WORD) | (H7_FDCAN_TX_ELEMS << FDCAN_TXBC_TFQS_SHIFT));
    h7_wr(&regs->TXESC, 0u);
    h7_wr(&regs->TXEFC, 0u); /* no Tx event FIFO */
    h7_wr(&regs->IE, 0u);    /* polled */
    h7_wr(&regs->IR, 0xFFFFFFFFu); /* rc_w1: clear whatever reset left */
    /* Run: clearing INIT also clears CCE (hardware); wait until the core has left INIT
       (it then needs 11 recessive bits to join the bus). */
    h7_modify(&regs->CCCR, FDCAN_CCCR_INIT, 0u);
    if (!wait_bits(&regs->CCCR, FDCAN_CCCR_INIT, 0u)) {
        return H7_FDCAN_E_TIMEOUT;
    }
    return H7_FDCAN_OK;
}

bool h7_fdcan_send(h7_fdcan *c, const link_can_frame *f)
{
    if (c->bus_off) {
        c->n.tx_bus_off++;
        return false;
    }
    if (f->len > 8u || (f->id & (LINK_CAN_EFF_FLAG | LINK_CAN_RTR_FLAG | LINK_CAN_ERR_FLAG)) != 0u) {
        return false; /* classic standard data frames only: the DBC has nothing else */
    }
    const uint32_t fqs = h7_rd(&c->regs->TXFQS);
    if ((fqs & FDCAN_TXFQS_TFQF) != 0u) {
        c->n.tx_full++;
        return false;
    }
    const uint32_t put = (fqs & FDCAN_TXFQS_TFQPI_MASK) >> FDCAN_TXFQS_TFQPI_SHIFT;
    if (put >= H7_FDCAN_TX_ELEMS) {
        c->n.tx_full++;
        return false;
    }
    h7_reg *e = &c->ram[H7_FDCAN_TX_WORD + put * H7_FDCAN_ELEM_WORDS];
    uint32_t w[2] = {0u, 0u};
    for (uint8_t i = 0u; i < f->len; ++i) {
        w[i / 4u] |= (uint32_t)f->data[i] << (8u * (i % 4u)); /* little-endian bytes */
    }
    h7_wr(&e[0], (f->id & LINK_CAN_SFF_MASK) << FDCAN_E0_STDID_SHIFT);
    h7_wr(&e[1], (uint32_t)f->len << FDCAN_E1_DLC_SHIFT);
    h7_wr(&e[2], w[0]);
    h7_wr(&e[3], w[1]);
    h7_wr(&c->regs->TXBAR, 1u << put); /* the put index advances in hardware */
    c->n.tx_frames++;
    return true;
}

bool h7_fdcan_receive(h7_fdcan *c, link_can_frame *f)
{
    const uint32_t s = h7_rd(&c->regs->RXF0S);
    if ((s & FDCAN_RXF0S_RF0L) != 0u) {
        c->n.rx_lost++;
        h7_wr(&c->regs->IR, FDCAN_IR_RF0L); /* rc_w1: clears RF0L in RXF0S too */
    }
    if ((s & FDCAN_RXF0S_F0FL_MASK) == 0u) {
        return false;
    }
    const uint32_t get = (s & FDCAN_RXF0S_F0GI_MASK) >> FDCAN_RXF0S_F0GI_SHIFT;
    if (get >= H7_FDCAN_RX_ELEMS) {
        return false;
    }
    const h7_reg *e = &c->ram[H7_FDCAN_RX_WORD + get * H7_FDCAN_ELEM_WORDS];
    const uint32_t r0 = h7_rd(&e[0]);
    const uint32_t r1 = h7_rd(&e[1]);
    const uint32_t d[2] = {h7_rd(&e[2]), h7_rd(&e[3])};
    h7_wr(&c->regs->RXF0A, get); /* frees the element, the get index advances */
    const uint32_t code = (r1 >> FDCAN_E1_DLC_SHIFT) & 0xFu;
    const uint32_t dlc = code > 8u ? 8u : code; /* classic CAN: DLC 9..15 mean 8 bytes */
    f->id = (r0 >> FDCAN_E0_STDID_SHIFT) & LINK_CAN_SFF_MASK;
    if ((r0 & FDCAN_E0_XTD) != 0u) {
        f->id = (r0 & 0x1FFFFFFFu) | LINK_CAN_EFF_FLAG; /* cannot pass the filters; kept */
    }
    if ((r0 & FDCAN_E0_RTR) != 0u) {
        f->id |= LINK_CAN_RTR_FLAG;
    }
    f->len = (uint8_t)dlc;
    memset(f->data, 0, sizeof f->data);
    /* cppcheck takes the element's word read through h7_rd for zero: false positive */
    // cppcheck-suppress knownConditionTrueFalse
    for (uint32_t i = 0u; i < dlc; ++i) {
        f->data[i] = (uint8_t)(d[i / 4u] >> (8u * (i % 4u)));
    }
    c->n.rx_frames++;
    return true;
}

void h7_fdcan_poll(h7_fdcan *c, h7_fdcan_events *ev)
{
    const uint32_t psr = h7_rd(&c->regs->PSR);
    const uint32_t ecr = h7_rd(&c->regs->ECR);
    h7_fdcan_events e = {false, false, (uint8_t)(ecr & FDCAN_ECR_TEC_MASK),
                         (uint8_t)((ecr & FDCAN_ECR_REC_MASK) >> FDCAN_ECR_REC_SHIFT)};
    const bool ep = (psr & FDCAN_PSR_EP) != 0u;
    if (ep && !c->error_passive) {
        c->n.error_passive++;
        e.entered_error_passive = true;
    }
    c->error_passive = ep;
    const bool init = (h7_rd(&c->regs->CCCR) & FDCAN_CCCR_INIT) != 0u;
    if ((psr & FDCAN_PSR_BO) != 0u) {
        if (!c->bus_off) {
            c->bus_off = true;
            c->n.bus_off++;
            e.entered_bus_off = true;
            /* stale commands must not go out after recovery */
            const uint32_t pending = h7_rd(&c->regs->TXBRP);
            if (pending != 0u) {
                h7_wr(&c->regs->TXBCR, pending);
                for (uint32_t m = pending; m != 0u; m &= m - 1u) {
                    c->n.tx_cancelled++;
                }
            }
        }
        if (init) {
            /* start the recovery sequence: the core rejoins after 128 x 11 recessive bits */
            h7_modify(&c->regs->CCCR, FDCAN_CCCR_INIT, 0u);
        }
        h7_wr(&c->regs->IR, FDCAN_IR_BO | FDCAN_IR_EP | FDCAN_IR_EW);
    } else if (c->bus_off && !init) {
        c->bus_off = false; /* recovered: BO clears when the sequence completes */
    }
    if (ev != NULL) {
        *ev = e;
    }
}
