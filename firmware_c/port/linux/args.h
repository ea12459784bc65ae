/*
 * args.h - command line of ase_rac (see args_usage for the full text). Pure parsing,
 * no I/O besides the usage text, so it is unit-tested.
 */
#ifndef RAC_PORT_ARGS_H
#define RAC_PORT_ARGS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "mav_udp.h"
#include "rac/rac_controller.h"
#include "rt_loop.h"

typedef enum { ARGS_LINK_CAN = 0, ARGS_LINK_MAVLINK = 1 } args_link;

/* Default SCHED_FIFO priority: below the kernel's threaded interrupt handlers (50 on
   PREEMPT_RT), so the CAN and network receive path that feeds the loop is not starved. */
#define ARGS_DEFAULT_RT_PRIORITY 49

typedef struct {
    const char *case_name;
    args_link link;
    const char *iface;          /* CAN interface (can lane) */
    rt_mode mode;
    mav_endpoint mav_bind;
    mav_endpoint gcs_peer;
    mav_endpoint plant_peer;
    bool has_plant_peer;
    const char *mav_key_file;   /* --mav-key: the ground-station link's signing key file */
    bool mav_unsigned;          /* --mav-unsigned: no signing (bench use); one of the two */
    bool engage;                /* engage at start (as MAV_CMD_ASE_ENGAGE 1 would) */
    double duration_s;          /* 0 = run until SIGINT/SIGTERM */
    double idle_timeout_s;      /* lockstep: exit 3 after this long without a sample; 0 = never */
    double rx_window_ms;        /* realtime: wait after a tick for the sample */
    double rx_lead_ms;          /* realtime: tick this long before the expected sample (0 off) */
    unsigned timeout_fault_periods; /* realtime: consecutive timeouts before rac_fault */
    bool rt;                    /* realtime: ask for SCHED_FIFO + mlockall (--no-rt: false) */
    int rt_priority;            /* SCHED_FIFO priority, 1..99 */
    long exit_with_parent;      /* --exit-with-parent PID: stop when PID, our parent, ends
                                   (0: never; the rig's runner passes its own pid) */
    bool help;
} args_config;

typedef enum { ARGS_OK = 0, ARGS_ERROR = -1 } args_status;

/*
 * Parse argv. --param NAME=VALUE is applied to *prm in order (so the caller fills *prm
 * with rac_params_default first). On error writes a one-line reason into err.
 */
args_status args_parse(int argc, char *const argv[], args_config *cfg, rac_params *prm,
                       char *err, size_t errlen);
void args_usage(FILE *f);

#endif
