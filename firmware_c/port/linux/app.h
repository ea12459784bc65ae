/*
 * app.h - the controller application: glue between the links (CAN socket, MAVLink/UDP),
 * the control step (src/link/control_step.h: frame guard, sample hand-off, fault and
 * timeout policy, rac_step, status before command, shared with the STM32 image) and the
 * encoders. It provides the hooks rt_loop calls: what "a sample is ready" and "step" mean.
 * Timing policy stays in rt_loop.
 * It is also the MAVLink parameter protocol's backend: the param_table entries, then the
 * read-only APP_PARAM_EXTRA entries, with the when-rules of param_table.h
 * (docs/linux_port.md).
 */
#ifndef RAC_PORT_APP_H
#define RAC_PORT_APP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "args.h"
#include "can_socket.h"
#include "cmd_encode.h"
#include "control_step.h"
#include "frame_guard.h"
#include "hist.h"
#include "mav_udp.h"
#include "rac/rac_controller.h"
#include "rt_loop.h"

#define APP_MAV_SYSID 1u  /* our MAVLink system id */
#define APP_MAV_COMPID 1u /* MAV_COMP_ID_AUTOPILOT1 */
#define APP_CAN_NODE_ID 1u
/* Read-only parameters after the param_table entries (index prm_count() + k). */
#define APP_PARAM_HIST_Q 0u     /* "HIST_Q": the design's I/O history length q */
#define APP_PARAM_PENDING 1u    /* "PRM_PENDING": configured values not yet in force */
#define APP_PARAM_EXTRA 2u

/* The step's own counters (steps, fault/held steps, step errors, overwritten samples,
   faults raised) are the control step's: loop.n (control_step.h). */
typedef struct {
    uint64_t clipped;      /* commands clipped to the wire range */
    uint64_t tx_errors;    /* CAN or UDP sends that failed */
    uint64_t param_sets;   /* PARAM_SETs accepted */
    uint64_t param_refused; /* PARAM_SETs refused (value, type, read-only, engaged) */
} app_counters;

typedef struct {
    const args_config *cfg;
    rac_controller *c;
    cs_state loop;         /* frame guard, sample hand-off, fault/timeout policy, the step */
    cmd_encoder enc;
    can_socket can;
    bool use_can;
    mav_udp mav;
    mav_udp_handlers mav_h;
    rt_stats rt;

    rac_params prm_cfg;    /* parameters as configured (what PARAM_VALUE reports); those in
                              force are rac_get_params(c), behind by the held (switch-on)
                              changes */
    unsigned prm_pending;  /* entries where they differ */
    bool prm_announce;     /* prm_pending changed: PARAM_VALUE to the ground station due */

    int64_t t_start_ns;
    int64_t next_hb_ns;
    int64_t step_t0_ns;    /* rac_step's start (the step timer, cs_sink hooks) */
    hist step_time;        /* rac_step execution time, 100 ns bins */
    app_counters n;
} app;

/* Open the links (CAN only in the can lane). 0 ok; -1 with a message in err. */
int app_open(app *a, const args_config *cfg, rac_controller *c, char *err, size_t errlen);
/* Hooks for rt_run; a must outlive the run. */
void app_hooks(app *a, rt_hooks *h);
void app_close(app *a);
/* One key=value line about the run (counters, timing quantiles). */
void app_print_summary(const app *a, FILE *f, const char *reason);
/* The status of the last step as ASE_CTRL_STATUS carries it (realtime: wakeup_error_us of
   the last tick; lockstep: NaN, the plant paces the loop and there is no wake-up); filled by
   src/link/status_fill.c from this port's measurements. */
void app_status(const app *a, mavlink_ase_ctrl_status_t *s);
/* ... and as CTRL_STATUS on CAN carries it (no wake-up error field there). */
void app_can_status(const app *a, cmd_status_in *in);

#endif
