/*
 * fw_app.h - the flight image's application: the same glue as the Linux port's app.c
 * (port/linux/app.c), on a timer instead of a poll loop; the rules the two share (sample
 * hand-off, fault and timeout policy, the step's safe command, status before command) are
 * one module, src/link/control_step.c. Per control period: the newest
 * sample the frame guard accepted (CAN lane), one rac_step, CTRL_STATUS then SURFACE_CMD;
 * on a missing sample the held data after FW_TIMEOUT_FAULT_PERIODS periods, with the input
 * fault raised (the core fades the command out); CTRL_HEARTBEAT and the MAVLink heartbeat
 * at 1 Hz, ASE_CTRL_STATUS on the UART at 10 Hz; MAV_CMD_ASE_ENGAGE from the ground station.
 *
 * Portable: no register access. The board (main.c) supplies the I/O hooks; the host tests
 * (port/stm32h743/test/test_fw_app.c) supply fakes.
 */
#ifndef RAC_FW_APP_H
#define RAC_FW_APP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "cmd_encode.h"
#include "control_step.h"
#include "frame_guard.h"
#include "fw_mav.h"
#include "link_types.h"
#include "rac/rac_controller.h"

typedef struct {
    void *ctx;
    bool (*can_send)(void *ctx, const link_can_frame *f);           /* false: refused */
    bool (*mav_write)(void *ctx, const uint8_t *buf, size_t len);   /* false: refused */
    uint32_t (*cycles)(void *ctx); /* free-running CPU cycle counter (DWT), or NULL */
    uint32_t cpu_hz;
} fw_io;

/* The step's own counters (steps, fault/held steps, step errors, overwritten samples,
   faults raised) are the control step's: loop.n (control_step.h). */
typedef struct {
    uint32_t periods;         /* control periods (timer ticks) seen */
    uint32_t clipped;         /* commands clipped to the wire range */
    uint32_t tx_errors;       /* CAN frames or MAVLink messages refused */
    uint32_t deadline_misses; /* periods that began before the previous one was done */
    uint32_t can_errors;      /* bus-off / error-passive events of the controller */
} fw_counters;

typedef struct {
    rac_controller *c;
    const fw_io *io;
    cs_state loop;              /* frame guard, sample hand-off, fault/timeout policy, the step */
    cmd_encoder enc;
    fw_mav mav;
    uint32_t step_t0;           /* cycle counter at rac_step's start */
    uint32_t step_cycles_last;
    uint32_t step_cycles_max;
    uint32_t next_status;       /* period of the next ASE_CTRL_STATUS */
    uint32_t next_heartbeat;    /* period of the next heartbeats */
    fw_counters n;
} fw_app;

/* c: initialised by the caller (rac_init, rac_set_database); io: outlives a. */
void fw_app_init(fw_app *a, rac_controller *c, const fw_io *io);
/* A received CAN frame (data or, from the driver's error reports, error frame). */
void fw_app_can_frame(fw_app *a, const link_can_frame *f);
/* The CAN controller went error passive or bus-off: counted as an error frame. */
void fw_app_can_error(fw_app *a);
/* Bytes from the ground-station UART. */
void fw_app_mav_bytes(fw_app *a, const uint8_t *buf, size_t n);
/* One control period; missed: periods that elapsed unserved since the last call. */
void fw_app_period(fw_app *a, uint32_t missed);

#endif
