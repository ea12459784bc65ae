/*
 * app.h - the controller application: glue between the links (CAN socket, MAVLink/UDP),
 * the frame guard, the RAC core and the encoders. It provides the hooks rt_loop calls:
 * what "a sample is ready" and "step" mean. Timing policy stays in rt_loop.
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
#include "frame_guard.h"
#include "hist.h"
#include "mav_udp.h"
#include "rac/rac_controller.h"
#include "rt_loop.h"

#define APP_MAV_SYSID 1u  /* our MAVLink system id */
#define APP_MAV_COMPID 1u /* MAV_COMP_ID_AUTOPILOT1 */
#define APP_CAN_NODE_ID 1u

typedef struct {
    uint64_t steps;        /* rac_step calls */
    uint64_t fault_steps;  /* steps on a faulted sample (held data, fault asserted) */
    uint64_t held_steps;   /* steps after sensor timeouts (held data) */
    uint64_t step_errors;  /* rac_step returned non-OK (its command is still sent, see app.c) */
    uint64_t overwritten;  /* a ready sample replaced before it was stepped on */
    uint64_t clipped;      /* commands clipped to the wire range */
    uint64_t faults_raised;
    uint64_t tx_errors;    /* CAN or UDP sends that failed */
} app_counters;

typedef struct {
    const args_config *cfg;
    rac_controller *c;
    fg_state guard;
    cmd_encoder enc;
    can_socket can;
    bool use_can;
    mav_udp mav;
    mav_udp_handlers mav_h;
    rt_stats rt;

    link_sample ready;     /* newest checked sample not yet stepped on */
    fg_result ready_kind;  /* FG_SAMPLE or FG_FAULTED */
    bool have_ready;
    rac_real y_hold[RAC_P_MAX]; /* last good sensor values (held through faults) */
    uint32_t echo;         /* counter of the sample last stepped on */
    bool have_sample;      /* the plant has been heard (timeouts count only after) */
    bool fault;            /* rac_fault(c, true) asserted by us */
    bool in_timeout;

    int64_t t_start_ns;
    int64_t next_hb_ns;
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

#endif
