/*
 * main.c - ase_rac, the RAC controller process of the rig (Linux port).
 * Parses the command line, initialises the core for one design case, opens the links and
 * runs the loop until a signal, --duration-s, or (lockstep) the idle timeout.
 * Exit: 0 clean stop, 1 runtime/system failure, 2 bad arguments, 3 lockstep idle timeout.
 */
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/prctl.h>
#include <unistd.h>

#include "app.h"
#include "args.h"
#include "rac/rac_controller.h"
#include "rac_design_table.h"
#include "rt_loop.h"

enum { EXIT_OK = 0, EXIT_RUNTIME = 1, EXIT_USAGE = 2, EXIT_IDLE = 3 };

/* Static, not on the stack: the controller and the histograms are tens of KiB. */
static rac_controller g_ctrl;
static app g_app;
static volatile sig_atomic_t g_stop;

static void on_signal(int sig)
{
    (void)sig;
    g_stop = 1;
}

/* Block SIGINT/SIGTERM except inside ppoll, so a signal can never slip in between the
   stop check and the wait. *wait_mask is the mask to wait with. */
static int setup_signals(sigset_t *wait_mask)
{
    struct sigaction sa;
    sigset_t block;

    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    (void)sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0; /* no SA_RESTART: waits must return EINTR */
    if (sigaction(SIGINT, &sa, NULL) != 0 || sigaction(SIGTERM, &sa, NULL) != 0) {
        return -1;
    }
    (void)sigemptyset(&block);
    (void)sigaddset(&block, SIGINT);
    (void)sigaddset(&block, SIGTERM);
    if (sigprocmask(SIG_BLOCK, &block, wait_mask) != 0) {
        return -1;
    }
    (void)sigdelset(wait_mask, SIGINT);
    (void)sigdelset(wait_mask, SIGTERM);
    return 0;
}

/* --exit-with-parent: the kernel sends SIGTERM (a clean stop: the stop line is printed) when
   the parent thread ends, SIGKILL included. The parent may have ended before the request was
   made; then we are already someone else's child and stop at once. The signal is blocked
   outside ppoll (setup_signals), so it is taken at the loop's next wait, like any stop. */
static int exit_with_parent(long parent)
{
    if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0) {
        perror("ase_rac: prctl(PR_SET_PDEATHSIG)");
        return -1;
    }
    if ((long)getppid() != parent) {
        (void)fprintf(stderr, "ase_rac: --exit-with-parent %ld: that process has already "
                              "ended; stopping\n", parent);
        g_stop = 1;
    }
    return 0;
}

static void list_cases(FILE *f)
{
    (void)fputs("ase_rac: known cases:", f);
    for (unsigned i = 0; i < rac_design_count; ++i) {
        (void)fprintf(f, " %s", rac_design_table[i].name);
    }
    (void)fputc('\n', f);
}

static void ep_str(char *buf, size_t n, const mav_endpoint *ep)
{
    (void)snprintf(buf, n, "%u.%u.%u.%u:%u", ep->addr >> 24, (ep->addr >> 16) & 0xFFu,
                   (ep->addr >> 8) & 0xFFu, ep->addr & 0xFFu, ep->port);
}

static void print_start(const args_config *cfg, const app *a, const rac_design *d,
                        const char *rt)
{
    char bind[32];
    char gcs[32];
    char plant[32];
    mav_endpoint b = cfg->mav_bind;
    b.port = a->mav.bound_port;
    ep_str(bind, sizeof bind, &b);
    ep_str(gcs, sizeof gcs, &cfg->gcs_peer);
    if (cfg->has_plant_peer) {
        ep_str(plant, sizeof plant, &cfg->plant_peer);
    } else {
        (void)snprintf(plant, sizeof plant, "none");
    }
    (void)fprintf(stderr,
                  "ase_rac: start case=%s case_id=%u p=%u link=%s%s%s mode=%s mav_bind=%s "
                  "gcs_peer=%s plant_peer=%s engage=%d rt=%s\n",
                  cfg->case_name, d->case_id, d->p,
                  cfg->link == ARGS_LINK_CAN ? "can" : "mavlink",
                  cfg->link == ARGS_LINK_CAN ? " iface=" : "",
                  cfg->link == ARGS_LINK_CAN ? cfg->iface : "",
                  cfg->mode == RT_REALTIME ? "realtime" : "lockstep", bind, gcs, plant,
                  cfg->engage ? 1 : 0, rt);
}

int main(int argc, char **argv)
{
    static args_config cfg;
    rac_params prm;
    char err[512];
    sigset_t wait_mask;

    rac_params_default(&prm);
    if (args_parse(argc, argv, &cfg, &prm, err, sizeof err) != ARGS_OK) {
        (void)fprintf(stderr, "ase_rac: %s\n(ase_rac --help for usage)\n", err);
        return EXIT_USAGE;
    }
    if (cfg.help) {
        args_usage(stdout);
        return EXIT_OK;
    }
    if (cfg.mav_key_file != NULL) { /* a bad key file is a bad argument: said here, exit 2 */
        uint8_t key[MAV_KEY_LEN];
        const int bad_key = mav_key_load(cfg.mav_key_file, key, err, sizeof err);
        memset(key, 0, sizeof key);
        if (bad_key != 0) {
            (void)fprintf(stderr, "ase_rac: %s\n", err);
            return EXIT_USAGE;
        }
    } else {
        (void)fprintf(stderr, "ase_rac: --mav-unsigned: the ground-station link takes "
                              "commands and parameter writes from anyone on this host\n");
    }
    const rac_status pst = rac_params_check(&prm);
    if (pst != RAC_OK) {
        (void)fprintf(stderr, "ase_rac: parameters rejected by rac_params_check (status %d); "
                              "check the --param values\n", (int)pst);
        return EXIT_USAGE;
    }
    /* "auto": block 5 picks the case at switch-on; it starts from the first design with
       the wing-tip outputs only (p = 2) until then */
    const bool auto_case = strcmp(cfg.case_name, "auto") == 0;
    const rac_design *d = NULL;
    for (unsigned i = 0u; auto_case && d == NULL && i < rac_design_count; ++i) {
        d = (rac_design_table[i].p == 2u) ? &rac_design_table[i] : NULL;
    }
    if (!auto_case) {
        d = rac_design_find(cfg.case_name);
    }
    if (d == NULL) {
        (void)fprintf(stderr, "ase_rac: unknown case '%s'\n", cfg.case_name);
        list_cases(stderr);
        return EXIT_USAGE;
    }
    const rac_status ist = rac_init(&g_ctrl, d, &prm);
    if (ist != RAC_OK) {
        (void)fprintf(stderr, "ase_rac: rac_init failed for case '%s' (status %d)\n",
                      cfg.case_name, (int)ist);
        return EXIT_USAGE;
    }
    if (auto_case &&
        rac_set_database(&g_ctrl, rac_design_table, (uint16_t)rac_design_count) != RAC_OK) {
        (void)fprintf(stderr, "ase_rac: rac_set_database failed\n");
        return EXIT_USAGE;
    }
    if (cfg.engage) {
        rac_engage(&g_ctrl, true);
    }
    if (setup_signals(&wait_mask) != 0) {
        perror("ase_rac: signals");
        return EXIT_RUNTIME;
    }
    if (cfg.exit_with_parent != 0 && exit_with_parent(cfg.exit_with_parent) != 0) {
        return EXIT_RUNTIME;
    }
    if (app_open(&g_app, &cfg, &g_ctrl, err, sizeof err) != 0) {
        (void)fprintf(stderr, "ase_rac: %s\n", err);
        return EXIT_RUNTIME;
    }
    /* realtime: SCHED_FIFO + mlockall where permitted (one warning line where not); the
       lockstep lane is paced by the plant and asks for neither */
    char rt[32] = "off";
    if (cfg.mode == RT_REALTIME && cfg.rt) {
        const rt_setup_result rr = rt_setup(cfg.rt_priority, NULL, stderr);
        rt_setup_describe(&rr, rt, sizeof rt);
    }
    print_start(&cfg, &g_app, d, rt);

    rt_config rc;
    rt_hooks hooks;
    memset(&rc, 0, sizeof rc);
    rc.mode = cfg.mode;
    rc.period_ns = RT_PERIOD_80HZ_NS;
    rc.rx_window_ns = (int64_t)(cfg.rx_window_ms * 1e6);
    rc.rx_lead_ns = (int64_t)(cfg.rx_lead_ms * 1e6);
    rc.idle_timeout_ns = (int64_t)(cfg.idle_timeout_s * 1e9);
    rc.duration_ns = (int64_t)(cfg.duration_s * 1e9);
    rc.service_ns = 100000000LL;
    rc.wait_mask = &wait_mask;
    app_hooks(&g_app, &hooks);

    const rt_exit why = rt_run(&rc, &hooks, &g_app.rt, &g_stop);
    int code = EXIT_OK;
    const char *reason = "signal";
    switch (why) {
    case RT_EXIT_STOPPED:
        break;
    case RT_EXIT_DURATION:
        reason = "duration";
        break;
    case RT_EXIT_IDLE:
        reason = "idle_timeout";
        code = EXIT_IDLE;
        (void)fprintf(stderr,
                      "ase_rac: lockstep idle timeout: no sensor sample for %.1f s on the %s "
                      "link (is the plant running and sending to this process?)\n",
                      cfg.idle_timeout_s, cfg.link == ARGS_LINK_CAN ? "can" : "mavlink");
        break;
    case RT_EXIT_ERROR:
    default:
        reason = "error";
        code = EXIT_RUNTIME;
        perror("ase_rac: loop");
        break;
    }
    app_print_summary(&g_app, stderr, reason);
    app_close(&g_app);
    return code;
}
