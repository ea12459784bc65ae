/*
 * rt_loop.h - timing policy of the controller process, and nothing else.
 *
 * realtime: own 80 Hz clock, clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) to each tick;
 *   then wait (ppoll) up to a window for a fresh sample and step as soon as it is there.
 *   With a lead (rx_lead_ns > 0) the clock locks its phase to the samples' arrival: each
 *   tick is put `lead` before the next sample is expected (rt_phase_due), so the loop is
 *   waiting when it comes instead of finding it at the next tick, up to a period late.
 *   Wake-up error, deadline misses and timeouts are counted; after an overrun the loop
 *   resynchronises to the next future tick instead of catching up in a burst.
 * lockstep: block (ppoll with timeout) until a sample is ready and step at once; the plant
 *   paces the loop. Exits when no sample came for idle_timeout.
 * rt_setup: SCHED_FIFO and mlockall for the realtime lane, where the system permits them.
 *
 * What "ready" and "step" mean is the caller's business (hooks), so this is testable with
 * a pipe and fake hooks.
 */
#ifndef RAC_PORT_RT_LOOP_H
#define RAC_PORT_RT_LOOP_H

#include <signal.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "hist.h"

#define RT_MAX_FDS 4u
#define RT_NS_PER_S 1000000000LL
#define RT_PERIOD_80HZ_NS 12500000LL

typedef enum { RT_LOCKSTEP = 0, RT_REALTIME = 1 } rt_mode;

typedef enum {
    RT_EXIT_STOPPED = 0,  /* *stop became non-zero (signal) */
    RT_EXIT_DURATION = 1, /* duration elapsed */
    RT_EXIT_IDLE = 2,     /* lockstep: no sample within idle_timeout */
    RT_EXIT_ERROR = 3     /* poll/clock failure (errno kept) */
} rt_exit;

typedef struct {
    rt_mode mode;
    int64_t period_ns;       /* realtime tick period */
    int64_t rx_window_ns;    /* realtime: wait this long after a tick for a fresh sample */
    int64_t rx_lead_ns;      /* realtime: tick this long before the next sample is expected
                                (phase lock, rt_phase_due); 0 = a free-running clock */
    int64_t idle_timeout_ns; /* lockstep: exit after this long without a sample; 0 = never */
    int64_t duration_ns;     /* stop after this long; 0 = until *stop */
    int64_t service_ns;      /* lockstep: longest wait between service() calls */
    const sigset_t *wait_mask; /* signal mask while waiting (ppoll), NULL = unchanged */
} rt_config;

typedef struct {
    void *ctx;
    int fds[RT_MAX_FDS]; /* watched for input */
    unsigned nfds;
    /* Read all pending input; true when a sample is ready to step on. */
    bool (*drain)(void *ctx);
    /* Step on the ready sample (fresh) or, after a timeout, on held data (!fresh). */
    void (*step)(void *ctx, bool fresh);
    /* Realtime: no sample within the window; consecutive counts such ticks.
       Return true to step on held data anyway. May be NULL (never step). */
    bool (*timeout)(void *ctx, unsigned consecutive);
    /* Periodic work (heartbeats); called every tick / wake-up. May be NULL. */
    void (*service)(void *ctx, int64_t now_ns);
} rt_hooks;

typedef struct {
    uint64_t ticks;           /* realtime ticks, or lockstep steps */
    uint64_t steps;
    uint32_t deadline_misses; /* realtime periods whose work (wait + step) ended after the
                                 next tick began: one per overrun, however long */
    uint32_t ticks_skipped;   /* ticks dropped to resynchronise after an overrun (an overrun
                                 of n.x periods skips n ticks; none is caught up) */
    uint32_t timeouts;        /* realtime ticks without a sample in the window */
    int64_t wake_err_last_ns;
    hist wake;                /* wake-up error (realtime), 1 us bins */
} rt_stats;

int64_t rt_now_ns(void);
void rt_stats_init(rt_stats *st);
/*
 * Wait until an fd is readable or the absolute CLOCK_MONOTONIC deadline passes.
 * Returns 1 readable, 0 deadline, -1 interrupted by a signal (EINTR), -2 error.
 */
int rt_wait_readable(const int *fds, unsigned nfds, int64_t deadline_ns, const sigset_t *mask);
/* Sleep to an absolute CLOCK_MONOTONIC time (clock_nanosleep, TIMER_ABSTIME). */
int rt_sleep_until(int64_t t_ns);
/* Next tick strictly after now, given the tick that was due (no burst catch-up). */
int64_t rt_next_tick(int64_t due_ns, int64_t period_ns, int64_t now_ns, uint32_t *skipped);

/* How the sample a realtime tick stepped on came (rt_phase_due's input). */
typedef enum {
    RT_ARRIVAL_NONE = 0,    /* no sample within the window */
    RT_ARRIVAL_WAITED = 1,  /* it came while the loop waited, at a known time */
    RT_ARRIVAL_EARLY = 2    /* it was already there when the loop woke: came while it slept */
} rt_arrival;

/*
 * The realtime loop's next tick (before overrun resynchronisation): the tick that was due
 * plus a period, moved towards `lead` before the next sample is expected (a sample that came
 * at arrived_ns while the loop waited is expected a period later), or `max_slew` earlier when
 * the sample was already waiting at the wake-up (it came at an unknown time during the
 * sleep). Earlier by at most max_slew a tick, later by at most lead / 8 (a late sample is
 * the plant's jitter more often than its phase), and not at all without a sample (a silent
 * plant leaves the nominal 80 Hz). lead 0: the free-running clock, due + period.
 * Pure arithmetic: the phase lock's policy, tested without a clock.
 */
int64_t rt_phase_due(int64_t due_ns, int64_t period_ns, int64_t lead_ns, int64_t max_slew_ns,
                     rt_arrival how, int64_t arrived_ns);

rt_exit rt_run(const rt_config *cfg, const rt_hooks *h, rt_stats *st,
               volatile sig_atomic_t *stop);

/* ---- real-time scheduling and memory locking ----------------------------------------- */

/* The two system calls, behind a hook so the decision and its warning are testable whether
   or not this host permits them. Each returns 0 or the errno value. */
typedef struct {
    int (*set_fifo)(int priority); /* sched_setscheduler(0, SCHED_FIFO | RESET_ON_FORK) */
    int (*lock_memory)(void);      /* mlockall(MCL_CURRENT | MCL_FUTURE), stack prefaulted */
} rt_sys;

typedef struct {
    int priority;
    bool fifo;      /* SCHED_FIFO in force */
    bool locked;    /* memory locked */
    int fifo_errno; /* why not, 0 if granted */
    int lock_errno;
} rt_setup_result;

/* The real system calls. */
extern const rt_sys rt_sys_linux;

/*
 * Ask for SCHED_FIFO at priority (1..99) and for locked memory. Whatever is refused (EPERM
 * without CAP_SYS_NICE / RLIMIT_RTPRIO, ENOMEM or EPERM over RLIMIT_MEMLOCK) is named in
 * ONE line on warn and the process goes on without it: the loop still runs, with more
 * jitter. sys NULL: rt_sys_linux.
 */
rt_setup_result rt_setup(int priority, const rt_sys *sys, FILE *warn);
/* "fifo:49+mlock", "fifo:49", "mlock" or "refused", for the start line. */
void rt_setup_describe(const rt_setup_result *r, char *buf, size_t n);

#endif
