/* test_rt_loop.c - timing policy with fake hooks: tick arithmetic, realtime timeouts,
   overrun resynchronisation without a burst (and its exact accounting), stepping as soon as
   input arrives, lockstep idle exit, stop flag and signal wake-up; rt_setup's decision and
   its one warning line through the system-call hook, and the real calls once. Time bounds
   are loose: a shared CI host is no RTOS. */
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>

#include "rt_loop.h"
#include "test_util.h"

#define MS 1000000LL
#define MAX_STEPS 256

typedef struct {
    int fd;                 /* read end of a pipe, or -1 */
    bool always_ready;
    unsigned steps, timeouts, services;
    unsigned last_consecutive;
    int64_t step_at[MAX_STEPS];
    int64_t slow_step_ns;   /* the 3rd step takes this long */
    unsigned stop_after;    /* set *stop after this many steps (0 = never) */
    volatile sig_atomic_t *stop;
    const rt_stats *st;     /* if set: the loop's counters as each step starts */
    uint32_t misses_at[MAX_STEPS];
    uint32_t skipped_at[MAX_STEPS];
    int64_t wake_err_at[MAX_STEPS];
} fake;

static bool f_drain(void *ctx)
{
    fake *f = ctx;
    if (f->always_ready) {
        return true;
    }
    char b;
    return f->fd >= 0 && read(f->fd, &b, 1) == 1; /* one sample per byte */
}

static void f_step(void *ctx, bool fresh)
{
    fake *f = ctx;
    (void)fresh;
    if (f->steps < MAX_STEPS) {
        f->step_at[f->steps] = rt_now_ns();
        if (f->st != NULL) {
            f->misses_at[f->steps] = f->st->deadline_misses;
            f->skipped_at[f->steps] = f->st->ticks_skipped;
            f->wake_err_at[f->steps] = f->st->wake_err_last_ns;
        }
    }
    f->steps++;
    if (f->steps == 3u && f->slow_step_ns > 0) {
        const struct timespec ts = {0, (long)f->slow_step_ns};
        (void)nanosleep(&ts, NULL);
    }
    if (f->stop_after != 0u && f->steps >= f->stop_after) {
        *f->stop = 1;
    }
}

static bool f_timeout(void *ctx, unsigned consecutive)
{
    fake *f = ctx;
    f->timeouts++;
    f->last_consecutive = consecutive;
    return false;
}

static void f_service(void *ctx, int64_t now)
{
    fake *f = ctx;
    (void)now;
    f->services++;
}

static rt_hooks hooks_for(fake *f)
{
    rt_hooks h;
    memset(&h, 0, sizeof h);
    h.ctx = f;
    if (f->fd >= 0) {
        h.fds[h.nfds++] = f->fd;
    }
    h.drain = f_drain;
    h.step = f_step;
    h.timeout = f_timeout;
    h.service = f_service;
    return h;
}

static rt_config cfg_for(rt_mode mode, int64_t duration_ns)
{
    rt_config c;
    memset(&c, 0, sizeof c);
    c.mode = mode;
    c.period_ns = RT_PERIOD_80HZ_NS;
    c.rx_window_ns = 10 * MS;
    c.duration_ns = duration_ns;
    c.service_ns = 20 * MS;
    return c;
}

static rt_stats st; /* holds a histogram: keep off the stack */

static void test_next_tick(void)
{
    uint32_t skipped = 0;
    CHECK(rt_next_tick(0, 10, 5, &skipped) == 10 && skipped == 0u);
    CHECK(rt_next_tick(0, 10, 10, &skipped) == 20 && skipped == 1u);
    skipped = 0;
    CHECK(rt_next_tick(0, 10, 35, &skipped) == 40 && skipped == 3u);
    skipped = 0;
    CHECK(rt_next_tick(100, 10, 109, &skipped) == 110 && skipped == 0u);
}

static void test_realtime_no_input(void)
{
    fake f;
    memset(&f, 0, sizeof f);
    f.fd = -1;
    const rt_config c = cfg_for(RT_REALTIME, 250 * MS);
    const rt_hooks h = hooks_for(&f);
    rt_stats_init(&st);
    const int64_t t0 = rt_now_ns();
    CHECK(rt_run(&c, &h, &st, NULL) == RT_EXIT_DURATION);
    const int64_t took = rt_now_ns() - t0;
    CHECK(took >= 240 * MS && took < 1000 * MS);
    CHECK(st.ticks >= 10u && st.ticks <= 21u); /* 250 ms / 12.5 ms = 20; load may skip */
    CHECK(f.timeouts == st.ticks && st.timeouts == st.ticks);
    CHECK(f.last_consecutive == st.ticks); /* never reset: no sample ever */
    CHECK(f.steps == 0u && f.services == st.ticks);
    CHECK(st.wake.count == st.ticks);
    CHECK(st.wake_err_last_ns >= 0);
}

static void test_realtime_overrun(void)
{
    fake f;
    memset(&f, 0, sizeof f);
    f.fd = -1;
    f.always_ready = true;
    f.slow_step_ns = 45 * MS; /* the 3rd step spans 3.6 periods */
    f.st = &st;
    const rt_config c = cfg_for(RT_REALTIME, 300 * MS);
    const rt_hooks h = hooks_for(&f);
    rt_stats_init(&st);
    CHECK(rt_run(&c, &h, &st, NULL) == RT_EXIT_DURATION);
    CHECK(f.steps >= 8u && f.steps == st.steps && st.steps == st.ticks);
    /* the overrun is one deadline miss, counted when the slow step's period ends (between
       the 3rd and the 4th step), and at least the 3 ticks it covered are dropped */
    CHECK(f.misses_at[3] == f.misses_at[2] + 1u);
    CHECK(f.skipped_at[3] >= f.skipped_at[2] + 3u);
    CHECK(st.deadline_misses >= 1u && st.ticks_skipped >= 3u);
    /* resynchronised, not caught up: every tick of the 300 ms (23 after the start) was
       either run or skipped, once; a catch-up would run them all */
    CHECK(st.ticks + st.ticks_skipped == 23u);
    /* no burst: a catch-up would run steps back to back for ticks already past, each with a
       large wake-up error. A step within 2 ms of the previous one is allowed only on time
       (the previous wake-up was late under the machine's load, this one is for the next tick
       as it comes). */
    unsigned burst = 0;
    for (unsigned i = 1; i < f.steps && i < MAX_STEPS; ++i) {
        const int64_t gap = f.step_at[i] - f.step_at[i - 1];
        if (gap < 2 * MS && f.wake_err_at[i] > 2 * MS) {
            burst++;
        }
    }
    CHECK(burst == 0u);
    CHECK(f.step_at[3] - f.step_at[2] >= 45 * MS);
    /* after the overrun the loop wakes on the phase again: wake-up errors stay small (an
       absolute-time sleep never wakes early) */
    for (unsigned i = 0; i < f.steps && i < MAX_STEPS; ++i) {
        CHECK(f.wake_err_at[i] >= 0 && f.wake_err_at[i] < 1000 * MS);
    }
    CHECK(st.wake.count == st.ticks);
}

/* Writes one byte every period from `first` after it starts (20 ms when 0: 7.5 ms after the
   loop's first tick would be at best). */
typedef struct {
    int fd;
    int count;
    int64_t sent_at[64];
    int64_t first;
} feeder;

static void *feed(void *arg)
{
    feeder *fd = arg;
    int64_t t = rt_now_ns() + (fd->first > 0 ? fd->first : 20 * MS);
    for (int i = 0; i < fd->count; ++i) {
        (void)rt_sleep_until(t);
        fd->sent_at[i] = rt_now_ns();
        if (write(fd->fd, "x", 1) != 1) {
            break;
        }
        t += RT_PERIOD_80HZ_NS;
    }
    return NULL;
}

/* Run the loop of `c` on a fake fed by `fd` (its write end a fresh pipe, the fake reading the
   other end, non-blocking) until the loop's duration ends; the pipe is closed after. */
static void run_fed(const rt_config *c, fake *f, feeder *fd)
{
    int p[2];
    CHECK(pipe(p) == 0);
    (void)fcntl(p[0], F_SETFL, O_NONBLOCK);
    memset(f, 0, sizeof *f);
    f->fd = p[0];
    fd->fd = p[1];
    pthread_t th;
    const rt_hooks h = hooks_for(f);
    rt_stats_init(&st);
    CHECK(pthread_create(&th, NULL, feed, fd) == 0);
    CHECK(rt_run(c, &h, &st, NULL) == RT_EXIT_DURATION);
    (void)pthread_join(th, NULL);
    (void)close(p[0]);
    (void)close(p[1]);
}

static void test_realtime_steps_on_arrival(void)
{
    fake f;
    feeder fd = {-1, 20, {0}, 0};
    const rt_config c = cfg_for(RT_REALTIME, 400 * MS);
    run_fed(&c, &f, &fd);
    CHECK(f.steps >= 12u && f.steps <= 20u);
    /* latency from write to step: within the window, so well under a period mostly */
    unsigned fast = 0;
    for (unsigned i = 0; i < f.steps && i < 20u; ++i) {
        const int64_t lat = f.step_at[i] - fd.sent_at[i];
        if (lat >= 0 && lat < 5 * MS) {
            fast++;
        }
    }
    CHECK(fast * 2u >= f.steps); /* at least half stepped within 5 ms of arrival */
}

static void test_phase_due(void)
{
    const int64_t P = 100, L = 24, S = 25;
    /* free-running (lead 0) or no sample: the nominal period */
    CHECK(rt_phase_due(1000, P, 0, S, RT_ARRIVAL_WAITED, 1090) == 1100);
    CHECK(rt_phase_due(1000, P, L, S, RT_ARRIVAL_NONE, 0) == 1100);
    /* a sample that came while waiting: the next tick `lead` before the next one's due */
    CHECK(rt_phase_due(1000, P, L, S, RT_ARRIVAL_WAITED, 1024) == 1100); /* locked: nominal */
    CHECK(rt_phase_due(1000, P, L, S, RT_ARRIVAL_WAITED, 1005) == 1081);
    CHECK(rt_phase_due(1000, P, L, S, RT_ARRIVAL_WAITED, 1026) == 1102);
    /* later by lead / 8 a tick at most (one late sample is jitter), earlier by max_slew */
    CHECK(rt_phase_due(1000, P, L, S, RT_ARRIVAL_WAITED, 1090) == 1103);
    CHECK(rt_phase_due(1000, P, L, S, RT_ARRIVAL_WAITED, 990) == 1075);
    /* already there at the wake-up (it came during the sleep): move up by max_slew */
    CHECK(rt_phase_due(1000, P, L, S, RT_ARRIVAL_EARLY, 0) == 1075);
}

/* The phase lock against a free-running clock, on a feeder whose samples come 6 ms after the
   loop's ticks with a 4 ms window: a free-running clock finds each one at the next tick,
   6.5 ms late; locked, the loop is waiting when it comes. */
static int64_t median_latency_late_half(int64_t lead_ns)
{
    fake f;
    feeder fd = {-1, 40, {0}, RT_PERIOD_80HZ_NS + 6 * MS};
    rt_config c = cfg_for(RT_REALTIME, 560 * MS);
    c.rx_window_ns = 4 * MS;
    c.rx_lead_ns = lead_ns;
    run_fed(&c, &f, &fd);
    /* step i is on sample i (one byte a step); the first 20 are the lock's pull-in */
    int64_t lat[20];
    unsigned n = 0;
    for (unsigned i = 20; i < f.steps && i < 40u; ++i) {
        lat[n++] = f.step_at[i] - fd.sent_at[i];
    }
    CHECK(n >= 15u);
    if (n == 0u) {
        return -1;
    }
    for (unsigned i = 1; i < n; ++i) { /* insertion sort: 20 values */
        const int64_t v = lat[i];
        unsigned j = i;
        for (; j > 0 && lat[j - 1] > v; --j) {
            lat[j] = lat[j - 1];
        }
        lat[j] = v;
    }
    return lat[n / 2u];
}

static void test_realtime_phase_lock(void)
{
    const int64_t free_running = median_latency_late_half(0);
    const int64_t locked = median_latency_late_half(2 * MS);
    (void)printf("phase lock: median sample-to-step %.3f ms free-running, %.3f ms locked\n",
                 (double)free_running / 1e6, (double)locked / 1e6);
    CHECK(free_running > 4 * MS); /* 6.5 ms by construction, earlier only if a tick slips */
    /* loose for a shared host: a wake-up from ppoll, not a period */
    CHECK(locked >= 0 && locked < 2 * MS);
}

static void test_lockstep(void)
{
    int p[2];
    CHECK(pipe(p) == 0);
    (void)fcntl(p[0], F_SETFL, O_NONBLOCK);
    CHECK(write(p[1], "abcde", 5) == 5);
    fake f;
    memset(&f, 0, sizeof f);
    f.fd = p[0];
    rt_config c = cfg_for(RT_LOCKSTEP, 0);
    c.idle_timeout_ns = 150 * MS;
    const rt_hooks h = hooks_for(&f);
    rt_stats_init(&st);
    const int64_t t0 = rt_now_ns();
    CHECK(rt_run(&c, &h, &st, NULL) == RT_EXIT_IDLE);
    const int64_t took = rt_now_ns() - t0;
    CHECK(f.steps == 5u && st.steps == 5u);
    CHECK(took >= 150 * MS && took < 1000 * MS);
    CHECK(f.services >= 5u); /* heartbeats go on while idle */
    CHECK(f.timeouts == 0u); /* lockstep never times out per period */

    /* stop flag from a hook */
    volatile sig_atomic_t stop = 0;
    CHECK(write(p[1], "abcde", 5) == 5);
    memset(&f, 0, sizeof f);
    f.fd = p[0];
    f.stop_after = 2;
    f.stop = &stop;
    const rt_hooks h2 = hooks_for(&f);
    CHECK(rt_run(&c, &h2, &st, &stop) == RT_EXIT_STOPPED && f.steps == 2u);

    /* duration ends a lockstep run too */
    char drainbuf[8];
    while (read(p[0], drainbuf, sizeof drainbuf) > 0) {
    }
    memset(&f, 0, sizeof f);
    f.fd = p[0];
    c = cfg_for(RT_LOCKSTEP, 100 * MS);
    const rt_hooks h3 = hooks_for(&f);
    CHECK(rt_run(&c, &h3, &st, NULL) == RT_EXIT_DURATION);
    (void)close(p[0]);
    (void)close(p[1]);
}

static volatile sig_atomic_t g_sig;
static void on_sig(int s)
{
    (void)s;
    g_sig = 1;
}

static void test_signal_wakes_wait(void)
{
    struct sigaction sa;
    sigset_t block, wait_mask;
    int p[2];
    CHECK(pipe(p) == 0);
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_sig;
    (void)sigaction(SIGUSR1, &sa, NULL);
    (void)sigemptyset(&block);
    (void)sigaddset(&block, SIGUSR1);
    (void)sigprocmask(SIG_BLOCK, &block, &wait_mask);
    (void)sigdelset(&wait_mask, SIGUSR1);
    (void)raise(SIGUSR1); /* pending while blocked: must not be lost */
    /* cppcheck-suppress unreachableCode ; raise() returns: the signal is blocked */
    CHECK(g_sig == 0);
    const int64_t t0 = rt_now_ns();
    CHECK(rt_wait_readable(&p[0], 1, t0 + 2000 * MS, &wait_mask) == -1);
    CHECK(g_sig == 1);
    CHECK(rt_now_ns() - t0 < 500 * MS);
    CHECK(rt_wait_readable(&p[0], 1, rt_now_ns() + 10 * MS, &wait_mask) == 0);
    CHECK(write(p[1], "x", 1) == 1);
    CHECK(rt_wait_readable(&p[0], 1, rt_now_ns() + 1000 * MS, &wait_mask) == 1);
    (void)sigprocmask(SIG_UNBLOCK, &block, NULL);
    (void)close(p[0]);
    (void)close(p[1]);
}

/* ---- rt_setup ----------------------------------------------------------------------- */

static int fake_fifo_err, fake_lock_err, fake_prio_seen;
static int fake_fifo(int priority)
{
    fake_prio_seen = priority;
    return fake_fifo_err;
}
static int fake_lock(void)
{
    return fake_lock_err;
}
static const rt_sys fake_sys = {fake_fifo, fake_lock};

/* What rt_setup wrote, read back from a temporary file; its number of lines. */
static unsigned run_setup(int fifo_err, int lock_err, rt_setup_result *r, char *text, size_t n)
{
    FILE *f = tmpfile();
    CHECK(f != NULL);
    if (f == NULL) {
        return 0;
    }
    fake_fifo_err = fifo_err;
    fake_lock_err = lock_err;
    *r = rt_setup(49, &fake_sys, f);
    rewind(f);
    const size_t got = fread(text, 1, n - 1u, f);
    text[got] = '\0';
    (void)fclose(f);
    unsigned lines = 0;
    for (size_t i = 0; i < got; ++i) {
        lines += (text[i] == '\n') ? 1u : 0u;
    }
    return lines;
}

static void test_rt_setup_decision(void)
{
    rt_setup_result r;
    char text[512];
    char d[32];

    CHECK(run_setup(0, 0, &r, text, sizeof text) == 0u && text[0] == '\0');
    CHECK(r.fifo && r.locked && r.priority == 49 && fake_prio_seen == 49);
    rt_setup_describe(&r, d, sizeof d);
    CHECK(strcmp(d, "fifo:49+mlock") == 0);

    CHECK(run_setup(EPERM, 0, &r, text, sizeof text) == 1u);
    CHECK(!r.fifo && r.locked && r.fifo_errno == EPERM);
    CHECK(strncmp(text, "ase_rac: warning: ", 18) == 0);
    CHECK(strstr(text, "SCHED_FIFO priority 49") && strstr(text, strerror(EPERM)));
    CHECK(strstr(text, "mlockall") == NULL && strstr(text, "--no-rt") != NULL);
    rt_setup_describe(&r, d, sizeof d);
    CHECK(strcmp(d, "mlock") == 0);

    CHECK(run_setup(0, ENOMEM, &r, text, sizeof text) == 1u);
    CHECK(r.fifo && !r.locked && r.lock_errno == ENOMEM);
    CHECK(strstr(text, "mlockall") && strstr(text, strerror(ENOMEM)));
    CHECK(strstr(text, "SCHED_FIFO") == NULL);
    rt_setup_describe(&r, d, sizeof d);
    CHECK(strcmp(d, "fifo:49") == 0);

    /* both refused: still ONE line, naming both */
    CHECK(run_setup(EPERM, EPERM, &r, text, sizeof text) == 1u);
    CHECK(!r.fifo && !r.locked && strstr(text, "SCHED_FIFO") && strstr(text, "mlockall"));
    rt_setup_describe(&r, d, sizeof d);
    CHECK(strcmp(d, "refused") == 0);
}

static long vm_locked_kb(void)
{
    FILE *f = fopen("/proc/self/status", "r");
    char line[256];
    long kb = -1;
    while (f != NULL && fgets(line, sizeof line, f) != NULL) {
        if (strncmp(line, "VmLck:", 6) == 0) {
            kb = strtol(line + 6, NULL, 10);
        }
    }
    if (f != NULL) {
        (void)fclose(f);
    }
    return kb;
}

#if defined(__SANITIZE_ADDRESS__)
#define UNDER_ASAN 1 /* ASan intercepts mlockall: returns 0, locks nothing */
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define UNDER_ASAN 1
#endif
#endif

/* The real system calls once, whatever this host permits: granted is checked with the
   kernel's view, refused with its one warning line; the test process is put back after. */
static void test_rt_setup_real(void)
{
    char text[512];
    FILE *f = tmpfile();
    CHECK(f != NULL && sched_getscheduler(0) == SCHED_OTHER);
    if (f == NULL) {
        return;
    }
    const rt_setup_result r = rt_setup(1, NULL, f);
    rewind(f);
    const size_t got = fread(text, 1, sizeof text - 1u, f);
    text[got] = '\0';
    (void)fclose(f);
    unsigned lines = 0;
    for (size_t i = 0; i < got; ++i) {
        lines += (text[i] == '\n') ? 1u : 0u;
    }
    CHECK(lines == ((r.fifo && r.locked) ? 0u : 1u));
    if (r.fifo) {
        struct sched_param sp;
        CHECK((sched_getscheduler(0) & ~SCHED_RESET_ON_FORK) == SCHED_FIFO);
        CHECK(sched_getparam(0, &sp) == 0 && sp.sched_priority == 1);
        memset(&sp, 0, sizeof sp);
        CHECK(sched_setscheduler(0, SCHED_OTHER, &sp) == 0);
    } else {
        CHECK(r.fifo_errno != 0 && strstr(text, strerror(r.fifo_errno)) != NULL);
        CHECK(sched_getscheduler(0) == SCHED_OTHER); /* unchanged, and the test goes on */
    }
    if (r.locked) {
        const long kb = vm_locked_kb();
#ifndef UNDER_ASAN
        CHECK(kb > 0);
#endif
        (void)printf("VmLck %ld kB\n", kb);
        CHECK(munlockall() == 0);
    } else {
        CHECK(r.lock_errno != 0 && strstr(text, strerror(r.lock_errno)) != NULL);
    }
    (void)printf("rt_setup on this host: %s%s%s\n", r.fifo ? "SCHED_FIFO granted" : "SCHED_FIFO refused",
                 r.locked ? ", mlockall granted" : ", mlockall refused", lines ? " (warned)" : "");
}

int main(void)
{
    test_next_tick();
    test_realtime_no_input();
    test_realtime_overrun();
    test_realtime_steps_on_arrival();
    test_phase_due();
    test_realtime_phase_lock();
    test_lockstep();
    test_signal_wakes_wait();
    test_rt_setup_decision();
    test_rt_setup_real();
    return test_report("test_rt_loop");
}
