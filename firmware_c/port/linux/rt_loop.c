/* rt_loop.c - see rt_loop.h. */
#include "rt_loop.h"

#include <errno.h>
#include <poll.h>
#include <sched.h>
#include <string.h>
#include <sys/mman.h>
#include <time.h>

#define RT_STACK_PREFAULT (128u * 1024u) /* stack the loop may use, faulted in once */
#define RT_PAGE 4096u

int64_t rt_now_ns(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * RT_NS_PER_S + (int64_t)ts.tv_nsec;
}

static struct timespec to_ts(int64_t ns)
{
    struct timespec ts;
    if (ns < 0) {
        ns = 0;
    }
    ts.tv_sec = (time_t)(ns / RT_NS_PER_S);
    ts.tv_nsec = (long)(ns % RT_NS_PER_S);
    return ts;
}

void rt_stats_init(rt_stats *st)
{
    st->ticks = 0;
    st->steps = 0;
    st->deadline_misses = 0;
    st->ticks_skipped = 0;
    st->timeouts = 0;
    st->wake_err_last_ns = 0;
    hist_init(&st->wake, 1000);
}

int rt_wait_readable(const int *fds, unsigned nfds, int64_t deadline_ns, const sigset_t *mask)
{
    struct pollfd p[RT_MAX_FDS];
    const unsigned n = nfds > RT_MAX_FDS ? RT_MAX_FDS : nfds;
    /* cppcheck-suppress knownConditionTrueFalse ; false positive from a caller with nfds 0 */
    for (unsigned i = 0; i < n; ++i) {
        p[i].fd = fds[i];
        p[i].events = POLLIN;
        p[i].revents = 0;
    }
    const int64_t left = deadline_ns - rt_now_ns();
    const struct timespec ts = to_ts(left);
    /* ppoll unblocks the stop signals only while waiting: no lost-wake-up race. */
    const int r = ppoll(p, (nfds_t)n, &ts, mask);
    if (r > 0) {
        return 1;
    }
    if (r == 0) {
        return 0;
    }
    return (errno == EINTR) ? -1 : -2;
}

int rt_sleep_until(int64_t t_ns)
{
    const struct timespec ts = to_ts(t_ns);
    int r;
    do {
        r = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL);
    } while (r == EINTR); /* absolute time: just sleep again */
    return r;
}

int64_t rt_next_tick(int64_t due_ns, int64_t period_ns, int64_t now_ns, uint32_t *skipped)
{
    int64_t next = due_ns + period_ns;
    if (next <= now_ns) {
        /* overran by one or more periods: drop the missed ticks, keep the phase */
        const int64_t behind = (now_ns - next) / period_ns + 1;
        next += behind * period_ns;
        *skipped += (uint32_t)behind;
    }
    return next;
}

int64_t rt_phase_due(int64_t due_ns, int64_t period_ns, int64_t lead_ns, int64_t max_slew_ns,
                     rt_arrival how, int64_t arrived_ns)
{
    const int64_t nominal = due_ns + period_ns;
    if (lead_ns <= 0 || how == RT_ARRIVAL_NONE) {
        return nominal;
    }
    int64_t want = nominal - max_slew_ns; /* EARLY: the sample is before the tick; move up */
    if (how == RT_ARRIVAL_WAITED) {
        want = arrived_ns + period_ns - lead_ns;
    }
    /* Later only by an eighth of the lead a tick: one sample sent late (the plant woke late)
       must not move the next tick past the next sample, which comes on time; earlier at
       once, up to max_slew: the tick then settles `lead` before the earliest arrivals. */
    const int64_t later = lead_ns / 8;
    if (want > nominal + later) {
        want = nominal + later;
    }
    if (want < nominal - max_slew_ns) {
        want = nominal - max_slew_ns;
    }
    return want;
}

static bool stop_requested(const volatile sig_atomic_t *stop)
{
    return stop != NULL && *stop != 0;
}

static rt_exit run_realtime(const rt_config *cfg, const rt_hooks *h, rt_stats *st,
                            volatile sig_atomic_t *stop, int64_t end_ns)
{
    int64_t due = rt_now_ns() + cfg->period_ns;
    unsigned consecutive = 0;

    for (;;) {
        if (stop_requested(stop)) {
            return RT_EXIT_STOPPED;
        }
        if (end_ns != 0 && due >= end_ns) {
            return RT_EXIT_DURATION;
        }
        if (rt_sleep_until(due) != 0) {
            return RT_EXIT_ERROR;
        }
        const int64_t woke = rt_now_ns();
        st->ticks++;
        st->wake_err_last_ns = woke - due;
        hist_add(&st->wake, woke - due);
        if (h->service != NULL) {
            h->service(h->ctx, woke);
        }

        const int64_t window_end = due + cfg->rx_window_ns;
        bool ready = h->drain(h->ctx);
        rt_arrival how = ready ? RT_ARRIVAL_EARLY : RT_ARRIVAL_NONE;
        int64_t arrived = 0;
        while (!ready && rt_now_ns() < window_end) {
            const int w = rt_wait_readable(h->fds, h->nfds, window_end, cfg->wait_mask);
            if (w == -1 && stop_requested(stop)) {
                return RT_EXIT_STOPPED;
            }
            if (w == -2) {
                return RT_EXIT_ERROR;
            }
            if (w == 1) {
                arrived = rt_now_ns();
                ready = h->drain(h->ctx);
                how = ready ? RT_ARRIVAL_WAITED : RT_ARRIVAL_NONE;
            }
        }
        if (ready) {
            consecutive = 0;
            h->step(h->ctx, true);
            st->steps++;
        } else {
            consecutive++;
            st->timeouts++;
            if (h->timeout != NULL && h->timeout(h->ctx, consecutive)) {
                h->step(h->ctx, false);
                st->steps++;
            }
        }

        const int64_t done = rt_now_ns();
        if (done > due + cfg->period_ns) {
            st->deadline_misses++;
        }
        /* a quarter period a tick at most: the lock follows the plant, not its jitter */
        const int64_t next = rt_phase_due(due, cfg->period_ns, cfg->rx_lead_ns,
                                          cfg->period_ns / 4, how, arrived);
        due = rt_next_tick(next - cfg->period_ns, cfg->period_ns, done, &st->ticks_skipped);
    }
}

static int64_t min_nonzero(int64_t a, int64_t b)
{
    if (a == 0) {
        return b;
    }
    if (b == 0) {
        return a;
    }
    return a < b ? a : b;
}

static rt_exit run_lockstep(const rt_config *cfg, const rt_hooks *h, rt_stats *st,
                            volatile sig_atomic_t *stop, int64_t end_ns)
{
    int64_t last_sample = rt_now_ns();
    const int64_t service_ns = cfg->service_ns > 0 ? cfg->service_ns : 100000000LL;

    for (;;) {
        if (stop_requested(stop)) {
            return RT_EXIT_STOPPED;
        }
        int64_t now = rt_now_ns();
        if (h->service != NULL) {
            h->service(h->ctx, now);
        }
        if (end_ns != 0 && now >= end_ns) {
            return RT_EXIT_DURATION;
        }
        if (h->drain(h->ctx)) {
            h->step(h->ctx, true);
            st->ticks++;
            st->steps++;
            last_sample = rt_now_ns();
            continue; /* more may be queued; drain again before sleeping */
        }
        const int64_t idle_end = cfg->idle_timeout_ns > 0 ? last_sample + cfg->idle_timeout_ns : 0;
        if (idle_end != 0 && now >= idle_end) {
            return RT_EXIT_IDLE;
        }
        const int64_t deadline = min_nonzero(min_nonzero(now + service_ns, idle_end), end_ns);
        const int w = rt_wait_readable(h->fds, h->nfds, deadline, cfg->wait_mask);
        if (w == -2) {
            return RT_EXIT_ERROR;
        }
    }
}

rt_exit rt_run(const rt_config *cfg, const rt_hooks *h, rt_stats *st,
               volatile sig_atomic_t *stop)
{
    const int64_t end_ns = cfg->duration_ns > 0 ? rt_now_ns() + cfg->duration_ns : 0;
    if (cfg->mode == RT_REALTIME) {
        return run_realtime(cfg, h, st, stop, end_ns);
    }
    return run_lockstep(cfg, h, st, stop, end_ns);
}

/* ---- real-time scheduling and memory locking (see rt_loop.h) ------------------------- */

static int linux_set_fifo(int priority)
{
    struct sched_param sp;
    memset(&sp, 0, sizeof sp);
    sp.sched_priority = priority;
    /* RESET_ON_FORK: a child (none today) would not inherit the real-time class */
    return sched_setscheduler(0, SCHED_FIFO | SCHED_RESET_ON_FORK, &sp) == 0 ? 0 : errno;
}

/* Touch the stack the loop will use, so its pages are resident (and locked) before the
   first period rather than faulted in during one. */
static void prefault_stack(void)
{
    volatile unsigned char buf[RT_STACK_PREFAULT];
    for (size_t i = 0; i < sizeof buf; i += RT_PAGE) {
        buf[i] = 0;
    }
}

static int linux_lock_memory(void)
{
    if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
        return errno;
    }
    prefault_stack();
    return 0;
}

const rt_sys rt_sys_linux = {linux_set_fifo, linux_lock_memory};

rt_setup_result rt_setup(int priority, const rt_sys *sys, FILE *warn)
{
    rt_setup_result r;
    const rt_sys *s = (sys != NULL) ? sys : &rt_sys_linux;

    memset(&r, 0, sizeof r);
    r.priority = priority;
    r.fifo_errno = s->set_fifo(priority);
    r.fifo = (r.fifo_errno == 0);
    r.lock_errno = s->lock_memory();
    r.locked = (r.lock_errno == 0);
    if (!r.fifo || !r.locked) {
        char fifo_why[96] = "";
        char lock_why[96] = "";
        if (!r.fifo) {
            (void)snprintf(fifo_why, sizeof fifo_why, "SCHED_FIFO priority %d: %s", priority,
                           strerror(r.fifo_errno));
        }
        if (!r.locked) {
            (void)snprintf(lock_why, sizeof lock_why, "mlockall: %s", strerror(r.lock_errno));
        }
        (void)fprintf(warn != NULL ? warn : stderr,
                      "ase_rac: warning: running without %s%s%s (%s%s%s); the loop goes on "
                      "with more jitter (--no-rt: do not ask)\n",
                      r.fifo ? "" : "real-time scheduling", (!r.fifo && !r.locked) ? " and " : "",
                      r.locked ? "" : "locked memory", fifo_why,
                      (!r.fifo && !r.locked) ? "; " : "", lock_why);
    }
    return r;
}

void rt_setup_describe(const rt_setup_result *r, char *buf, size_t n)
{
    if (r->fifo) {
        (void)snprintf(buf, n, "fifo:%d%s", r->priority, r->locked ? "+mlock" : "");
    } else {
        (void)snprintf(buf, n, "%s", r->locked ? "mlock" : "refused");
    }
}
