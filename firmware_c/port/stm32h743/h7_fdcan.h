/*
 * h7_fdcan.h - FDCAN1 (Bosch M_CAN) in classic CAN at 1 Mbit/s for the rig's DBC
 * (contracts/ase_hil.dbc): receives SENSOR_TIP 0x101 and SENSOR_FUS 0x102 into Rx FIFO 0
 * through two acceptance filters (everything else, remote frames included, rejected in
 * hardware), sends SURFACE_CMD 0x110, CTRL_STATUS 0x120 and CTRL_HEARTBEAT 0x130 through
 * the Tx FIFO, and recovers from bus-off.
 *
 * Message RAM (word offsets from the controller's base in the shared 10 KiB RAM):
 *   0 ..  1  standard ID filters (2 x 1 word)
 *   2 .. 33  Rx FIFO 0, 8 elements x 4 words (8-byte data field)
 *  34 .. 65  Tx FIFO, 8 elements x 4 words
 * Caller-owned state, no interrupts needed: h7_fdcan_poll() is called once per control
 * period (the FIFOs hold 8 frames; the rig sends 2 per 12.5 ms period).
 *
 * Bus-off (PSR.BO): the controller has set CCCR.INIT itself and stopped. poll() counts
 * it, cancels every pending Tx request (a command computed before the bus-off must not
 * reach the actuators after it), and clears INIT, which starts the recovery of ISO 11898-1
 * (128 occurrences of 11 recessive bits, about 1.4 ms at 1 Mbit/s). While the controller
 * is off the bus, send() refuses and counts.
 */
#ifndef RAC_H7_FDCAN_H
#define RAC_H7_FDCAN_H

#include <stdbool.h>
#include <stdint.h>

#include "h7_regs.h"
#include "link_types.h"

#define H7_FDCAN_RX_ELEMS 8u
#define H7_FDCAN_TX_ELEMS 8u
#define H7_FDCAN_ELEM_WORDS 4u
#define H7_FDCAN_FILTER_WORD 0u
#define H7_FDCAN_RX_WORD 2u
#define H7_FDCAN_TX_WORD (H7_FDCAN_RX_WORD + H7_FDCAN_RX_ELEMS * H7_FDCAN_ELEM_WORDS)
#define H7_FDCAN_RAM_WORDS (H7_FDCAN_TX_WORD + H7_FDCAN_TX_ELEMS * H7_FDCAN_ELEM_WORDS)

/* Nominal bit timing, in time quanta of the kernel clock / brp. */
typedef struct {
    uint16_t brp;   /* prescaler, 1..512 */
    uint16_t tseg1; /* propagation + phase 1, 2..256 */
    uint8_t tseg2;  /* phase 2, 2..128 */
    uint8_t sjw;    /* 1..tseg2 */
} h7_fdcan_timing;

typedef struct {
    uint32_t rx_frames;
    uint32_t rx_lost;       /* frames lost to a full Rx FIFO (RF0L) */
    uint32_t tx_frames;     /* queued for transmission */
    uint32_t tx_full;       /* refused: Tx FIFO full */
    uint32_t tx_bus_off;    /* refused: off the bus */
    uint32_t tx_cancelled;  /* pending at a bus-off, cancelled */
    uint32_t bus_off;       /* bus-off events */
    uint32_t error_passive; /* transitions into error passive */
} h7_fdcan_counters;

typedef struct {
    h7_fdcan_regs *regs;
    h7_reg *ram;            /* this controller's message RAM (H7_FDCAN_RAM_WORDS words) */
    bool bus_off;           /* recovering */
    bool error_passive;
    h7_fdcan_counters n;
} h7_fdcan;

typedef enum {
    H7_FDCAN_OK = 0,
    H7_FDCAN_E_TIMING = -1,  /* no exact bit timing for this kernel clock and bit rate */
    H7_FDCAN_E_TIMEOUT = -2, /* INIT/CCE/CSA handshake never completed */
    H7_FDCAN_E_VERIFY = -3   /* a protected register did not take its value */
} h7_fdcan_status;

/* Events of one poll(), for the application's error counters. */
typedef struct {
    bool entered_bus_off;
    bool entered_error_passive;
    uint8_t tec, rec;   /* error counters now */
} h7_fdcan_events;

/*
 * Bit timing for kernel_hz and bitrate with the sample point nearest sample_permille
 * (CiA 301: 875 up to 800 kbit/s; 800 used here at 1 Mbit/s for the transceiver loop delay),
 * the smallest prescaler with an exact bit rate. sjw = min(tseg2, 16).
 */
h7_fdcan_status h7_fdcan_timing_for(uint32_t kernel_hz, uint32_t bitrate, uint16_t sample_permille,
                                    h7_fdcan_timing *t);

/* Initialise from reset: INIT/CCE handshake, classic CAN, timing, message RAM layout,
   filters for ids[0..n_ids-1] (standard ids, n_ids 1..8) into Rx FIFO 0, then run. */
h7_fdcan_status h7_fdcan_init(h7_fdcan *c, h7_fdcan_regs *regs, h7_reg *ram,
                              const h7_fdcan_timing *t, const uint16_t *ids, uint8_t n_ids);

/* Queue one frame (classic, standard id, len <= 8). false: refused (counted). */
bool h7_fdcan_send(h7_fdcan *c, const link_can_frame *f);
/* Take the oldest received frame, if any. */
bool h7_fdcan_receive(h7_fdcan *c, link_can_frame *f);
/* Error and bus-off handling, once per period. */
void h7_fdcan_poll(h7_fdcan *c, h7_fdcan_events *ev);

#endif
