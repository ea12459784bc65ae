/* args.c - see args.h. Accepts "--opt value" and "--opt=value". */
#include "args.h"

#include <errno.h>
#include <stdarg.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "param_table.h"

#define DEFAULT_IFACE "vcan0"
#define DEFAULT_IDLE_TIMEOUT_S 30.0
#define DEFAULT_RX_WINDOW_MS 10.0 /* 80 % of the 12.5 ms period: leaves time to step */
/* Ticks are put this long before the next sample is expected: more than the plant's send
   jitter on a loaded non-RT host (its wake-up error is 0.1-1 ms), so the loop is waiting when
   the sample comes; it only costs idle time in ppoll. */
#define DEFAULT_RX_LEAD_MS 2.0
#define DEFAULT_TIMEOUT_FAULT_PERIODS 2u

void args_usage(FILE *f)
{
    (void)fputs(
        "usage: ase_rac --case NAME --link can|mavlink [--iface vcan0]\n"
        "               --mode lockstep|realtime --mav-bind 127.0.0.1:PORT\n"
        "               --gcs-peer 127.0.0.1:PORT [--plant-peer 127.0.0.1:PORT]\n"
        "               --mav-key FILE | --mav-unsigned\n"
        "               [--engage] [--param NAME=VALUE ...] [--duration-s N]\n"
        "               [--idle-timeout-s N] [--rx-window-ms N] [--rx-lead-ms N]\n"
        "               [--timeout-fault-periods N]\n"
        "               [--rt-priority N | --no-rt] [--exit-with-parent PID]\n"
        "  --case NAME        design case of the generated table, or auto (block 5 picks\n"
        "                     it at switch-on from the wing-tip signature)\n"
        "  --link             sensor/command lane: SocketCAN or MAVLink/UDP\n"
        "  --iface IF         CAN interface (default vcan0)\n"
        "  --mode             lockstep: step on each sample; realtime: own 80 Hz clock\n"
        "  --mav-bind         our MAVLink UDP address (PORT 0 = any free port, printed)\n"
        "  --gcs-peer         ground station: HEARTBEAT, ASE_CTRL_STATUS\n"
        "  --plant-peer       plant (required with --link mavlink): ASE_HIL_COMMAND\n"
        "                     out, ASE_HIL_SENSOR taken only from this address and port\n"
        "  --mav-key FILE     MAVLink 2 signing key: 64 hex digits, mode 0600; every message\n"
        "                     we act on but HEARTBEAT and ASE_HIL_SENSOR must be signed\n"
        "                     with it (unsigned, bad signature, replay: refused, counted)\n"
        "  --mav-unsigned     no signing: anyone on the host commands us (bench use only)\n"
        "  --engage           engage at start, as MAV_CMD_ASE_ENGAGE param1=1\n"
        "  --param NAME=VALUE set a controller parameter (repeatable; the MAVLink parameter\n"
        "                     ids, OSC_G, in any case; docs/linux_port.md; read-only ones\n"
        "                     are refused)\n"
        "  --duration-s N     exit 0 after N s of wall time (default: until SIGINT/SIGTERM)\n"
        "  --idle-timeout-s N lockstep: exit 3 after N s without a sample (default 30, 0=never)\n"
        "  --rx-window-ms N   realtime: wait up to N ms after a tick for the sample (default 10)\n"
        "  --rx-lead-ms N     realtime: lock the tick to the samples, N ms before the next is\n"
        "                     expected (default 2; 0: a free-running clock)\n"
        "  --timeout-fault-periods N  realtime: fault after N periods without a sample "
        "(default 2)\n"
        "  --rt-priority N    realtime: SCHED_FIFO priority 1..99 (default 49), with mlockall;\n"
        "                     what the system refuses is named in one warning line and the\n"
        "                     loop runs on without it\n"
        "  --no-rt            realtime: stay SCHED_OTHER, no mlockall (lockstep never asks)\n"
        "  --exit-with-parent PID  stop (as on SIGTERM) when PID, the parent that started us,\n"
        "                     ends: a killed runner leaves no controller behind\n"
        "exit: 0 clean stop, 1 runtime/system failure, 2 bad arguments, 3 lockstep idle timeout\n",
        f);
}

static int parse_double(const char *s, double *out)
{
    char *end = NULL;
    errno = 0;
    const double v = strtod(s, &end);
    if (s[0] == '\0' || *end != '\0' || errno != 0 || !isfinite(v)) {
        return -1;
    }
    *out = v;
    return 0;
}

/* Format the one-line reason into err; always returns ARGS_ERROR. */
__attribute__((format(printf, 3, 4))) static args_status bad(char *err, size_t errlen,
                                                             const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    /* clang 14's analyzer misses the va_start above (false positive) */
    // NOLINTNEXTLINE(clang-analyzer-valist.Uninitialized)
    (void)vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
    return ARGS_ERROR;
}

static args_status apply_param(const char *nv, rac_params *prm, char *err, size_t errlen)
{
    char name[64];
    const char *eq = strchr(nv, '=');
    double v;

    if (eq == NULL || eq == nv || (size_t)(eq - nv) >= sizeof name) {
        return bad(err, errlen, "--param '%s': expected NAME=VALUE", nv);
    }
    memcpy(name, nv, (size_t)(eq - nv));
    name[eq - nv] = '\0';
    if (parse_double(eq + 1, &v) != 0) {
        return bad(err, errlen, "--param %s: '%s' is not a number", name, eq + 1);
    }
    switch (prm_set(prm, name, v)) {
    case PRM_OK:
        return ARGS_OK;
    case PRM_E_NAME: {
        char known[512];
        size_t used = 0;
        known[0] = '\0';
        for (unsigned i = 0; i < prm_count() && used + 1u < sizeof known; ++i) {
            const int w = snprintf(known + used, sizeof known - used, "%s%s", i ? " " : "",
                                   prm_name(i));
            if (w < 0) {
                break;
            }
            used += (size_t)w;
        }
        return bad(err, errlen, "--param: unknown parameter '%s' (known: %s)", name, known);
    }
    case PRM_E_READONLY:
        return bad(err, errlen, "--param %s: read-only", name);
    case PRM_E_VALUE:
    default: {
        const int i = prm_index(prm_same_name(name, PRM_ALL_SURFACES) ? "U_LIMIT_AIL_DEG" : name);
        const prm_info *e = prm_at(i < 0 ? 0u : (unsigned)i);
        const char *kind = "a number";
        if (e->type == PRM_TYPE_UINT8) {
            kind = "0 or 1";
        } else if (e->type == PRM_TYPE_UINT16) {
            kind = "an integer";
        }
        return bad(err, errlen, "--param %s: bad value '%s' (%s in %c%g, %g%c)", name, eq + 1,
                   kind, e->lo_open ? '(' : '[', e->lo, e->hi, e->hi_open ? ')' : ']');
    }
    }
}

static void defaults(args_config *cfg)
{
    memset(cfg, 0, sizeof *cfg);
    cfg->iface = DEFAULT_IFACE;
    cfg->mode = RT_LOCKSTEP;
    cfg->idle_timeout_s = DEFAULT_IDLE_TIMEOUT_S;
    cfg->rx_window_ms = DEFAULT_RX_WINDOW_MS;
    cfg->rx_lead_ms = DEFAULT_RX_LEAD_MS;
    cfg->timeout_fault_periods = DEFAULT_TIMEOUT_FAULT_PERIODS;
    cfg->rt = true;
    cfg->rt_priority = ARGS_DEFAULT_RT_PRIORITY;
}

/* Options seen, to check the required ones at the end. */
typedef struct {
    bool link, mode, bind, gcs, rt_priority, rx_lead;
} seen_set;

static args_status one_option(const char *opt, const char *val, args_config *cfg,
                              rac_params *prm, seen_set *seen, char *err, size_t errlen)
{
    char epmsg[160];
    double d;

    if (strcmp(opt, "--case") == 0) {
        if (val[0] == '\0') {
            return bad(err, errlen, "--case: empty name");
        }
        cfg->case_name = val;
    } else if (strcmp(opt, "--link") == 0) {
        if (strcmp(val, "can") == 0) {
            cfg->link = ARGS_LINK_CAN;
        } else if (strcmp(val, "mavlink") == 0) {
            cfg->link = ARGS_LINK_MAVLINK;
        } else {
            return bad(err, errlen, "--link: '%s' is not can or mavlink", val);
        }
        seen->link = true;
    } else if (strcmp(opt, "--iface") == 0) {
        if (val[0] == '\0') {
            return bad(err, errlen, "--iface: empty name");
        }
        cfg->iface = val;
    } else if (strcmp(opt, "--mode") == 0) {
        if (strcmp(val, "lockstep") == 0) {
            cfg->mode = RT_LOCKSTEP;
        } else if (strcmp(val, "realtime") == 0) {
            cfg->mode = RT_REALTIME;
        } else {
            return bad(err, errlen, "--mode: '%s' is not lockstep or realtime", val);
        }
        seen->mode = true;
    } else if (strcmp(opt, "--mav-bind") == 0 || strcmp(opt, "--gcs-peer") == 0 ||
               strcmp(opt, "--plant-peer") == 0) {
        mav_endpoint ep;
        if (mav_parse_endpoint(val, &ep, epmsg, sizeof epmsg) != 0) {
            return bad(err, errlen, "%s: %s", opt, epmsg);
        }
        if (strcmp(opt, "--mav-bind") == 0) {
            cfg->mav_bind = ep;
            seen->bind = true;
        } else {
            if (ep.port == 0u) {
                return bad(err, errlen, "%s: port 0 is not a peer address", opt);
            }
            if (strcmp(opt, "--gcs-peer") == 0) {
                cfg->gcs_peer = ep;
                seen->gcs = true;
            } else {
                cfg->plant_peer = ep;
                cfg->has_plant_peer = true;
            }
        }
    } else if (strcmp(opt, "--mav-key") == 0) {
        if (val[0] == '\0') {
            return bad(err, errlen, "--mav-key: empty file name");
        }
        cfg->mav_key_file = val;
    } else if (strcmp(opt, "--param") == 0) {
        return apply_param(val, prm, err, errlen);
    } else if (strcmp(opt, "--duration-s") == 0 || strcmp(opt, "--idle-timeout-s") == 0 ||
               strcmp(opt, "--rx-window-ms") == 0 || strcmp(opt, "--rx-lead-ms") == 0) {
        if (parse_double(val, &d) != 0 || d < 0.0) {
            return bad(err, errlen, "%s: '%s' is not a number >= 0", opt, val);
        }
        if (strcmp(opt, "--duration-s") == 0) {
            cfg->duration_s = d;
        } else if (strcmp(opt, "--idle-timeout-s") == 0) {
            cfg->idle_timeout_s = d;
        } else if (strcmp(opt, "--rx-lead-ms") == 0) {
            cfg->rx_lead_ms = d; /* against the window once all options are in */
            seen->rx_lead = true;
        } else {
            if (d <= 0.0 || d >= 12.5) {
                return bad(err, errlen, "%s: '%s' must be > 0 and < 12.5 (the period)", opt, val);
            }
            cfg->rx_window_ms = d;
        }
    } else if (strcmp(opt, "--timeout-fault-periods") == 0) {
        if (parse_double(val, &d) != 0 || d < 1.0 || d > 10000.0 || floor(d) != d) {
            return bad(err, errlen, "%s: '%s' is not an integer 1..10000", opt, val);
        }
        cfg->timeout_fault_periods = (unsigned)d;
    } else if (strcmp(opt, "--exit-with-parent") == 0) {
        /* pid_t is at most 2^22 on Linux (pid_max); 2^31 - 1 bounds any configuration */
        if (parse_double(val, &d) != 0 || d < 1.0 || d > 2147483647.0 || floor(d) != d) {
            return bad(err, errlen, "%s: '%s' is not a process id", opt, val);
        }
        cfg->exit_with_parent = (long)d;
    } else if (strcmp(opt, "--rt-priority") == 0) {
        if (parse_double(val, &d) != 0 || d < 1.0 || d > 99.0 || floor(d) != d) {
            return bad(err, errlen, "%s: '%s' is not an integer 1..99", opt, val);
        }
        cfg->rt_priority = (int)d;
        seen->rt_priority = true;
    } else {
        return bad(err, errlen, "unknown option '%s'", opt);
    }
    return ARGS_OK;
}

static bool takes_value(const char *opt)
{
    return strcmp(opt, "--engage") != 0 && strcmp(opt, "--no-rt") != 0 &&
           strcmp(opt, "--mav-unsigned") != 0 &&
           strcmp(opt, "--help") != 0 && strcmp(opt, "-h") != 0;
}

args_status args_parse(int argc, char *const argv[], args_config *cfg, rac_params *prm,
                       char *err, size_t errlen)
{
    seen_set seen = {false, false, false, false, false, false};
    defaults(cfg);
    err[0] = '\0';

    for (int i = 1; i < argc; ++i) {
        char opt[48];
        const char *arg = argv[i];
        const char *val = NULL;
        const char *eq = strchr(arg, '=');

        if (strncmp(arg, "--", 2) != 0 && strcmp(arg, "-h") != 0) {
            return bad(err, errlen, "unexpected argument '%s'", arg);
        }
        if (eq != NULL && (size_t)(eq - arg) < sizeof opt) {
            memcpy(opt, arg, (size_t)(eq - arg));
            opt[eq - arg] = '\0';
            val = eq + 1;
        } else if (strlen(arg) < sizeof opt) {
            memcpy(opt, arg, strlen(arg) + 1u);
        } else {
            return bad(err, errlen, "unknown option '%s'", arg);
        }
        if (!takes_value(opt)) {
            if (val != NULL) {
                return bad(err, errlen, "%s takes no value", opt);
            }
            if (strcmp(opt, "--engage") == 0) {
                cfg->engage = true;
            } else if (strcmp(opt, "--no-rt") == 0) {
                cfg->rt = false;
            } else if (strcmp(opt, "--mav-unsigned") == 0) {
                cfg->mav_unsigned = true;
            } else { /* --help or -h */
                cfg->help = true;
                return ARGS_OK;
            }
            continue;
        }
        if (val == NULL) {
            if (i + 1 >= argc) {
                return bad(err, errlen, "%s needs a value", opt);
            }
            val = argv[++i];
        }
        if (one_option(opt, val, cfg, prm, &seen, err, errlen) != ARGS_OK) {
            return ARGS_ERROR;
        }
    }

    if (cfg->case_name == NULL) {
        return bad(err, errlen, "--case is required");
    }
    if (!seen.link) {
        return bad(err, errlen, "--link is required (can or mavlink)");
    }
    if (!seen.mode) {
        return bad(err, errlen, "--mode is required (lockstep or realtime)");
    }
    if (!seen.bind) {
        return bad(err, errlen, "--mav-bind is required");
    }
    if (!seen.gcs) {
        return bad(err, errlen, "--gcs-peer is required");
    }
    if (cfg->link == ARGS_LINK_MAVLINK && !cfg->has_plant_peer) {
        return bad(err, errlen, "--plant-peer is required with --link mavlink");
    }
    if (!seen.rx_lead && cfg->rx_lead_ms >= cfg->rx_window_ms) {
        cfg->rx_lead_ms = cfg->rx_window_ms / 2.0; /* a short window given alone keeps a lock */
    }
    if (cfg->rx_lead_ms >= cfg->rx_window_ms) {
        /* the loop waits for the sample within the window: a lead past it would never see
           one come */
        return bad(err, errlen, "--rx-lead-ms %g must be less than --rx-window-ms %g",
                   cfg->rx_lead_ms, cfg->rx_window_ms);
    }
    if (!cfg->rt && seen.rt_priority) {
        return bad(err, errlen, "--no-rt and --rt-priority exclude each other");
    }
    if (cfg->mav_key_file != NULL && cfg->mav_unsigned) {
        return bad(err, errlen, "--mav-key and --mav-unsigned exclude each other");
    }
    if (cfg->mav_key_file == NULL && !cfg->mav_unsigned) {
        return bad(err, errlen,
                   "--mav-key FILE is required (the ground-station link's signing key; "
                   "--mav-unsigned for a bench without one)");
    }
    return ARGS_OK;
}
