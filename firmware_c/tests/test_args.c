/* test_args.c - the ase_rac command line: required options, forms, every error path, the
   real-time options and --param against the parameter table (names, aliases, ranges). */
#include <math.h>
#include <string.h>

#include "args.h"
#include "test_util.h"

#define ARGC(a) ((int)(sizeof(a) / sizeof((a)[0])))

static rac_params prm;
static args_config cfg;
static char err[512];

/* the required options, for the tests of one more option */
#define BASE0 "ase_rac", "--case", "c", "--link", "can", "--mode", "realtime", "--mav-unsigned", "--mav-bind", \
              "127.0.0.1:1", "--gcs-peer", "127.0.0.1:2"

static args_status parse(int argc, char **argv)
{
    memset(&prm, 0, sizeof prm);
    prm.kappa = 0.5;
    return args_parse(argc, argv, &cfg, &prm, err, sizeof err);
}

static bool err_has(const char *s)
{
    return strstr(err, s) != NULL;
}

static void test_good(void)
{
    char *a[] = {"ase_rac", "--case", "lco1", "--link", "mavlink", "--mode", "realtime",
                 "--mav-unsigned", "--mav-bind", "127.0.0.1:14560", "--gcs-peer", "127.0.0.1:14550",
                 "--plant-peer=127.0.0.2:14570", "--engage", "--param", "kappa=0.25",
                 "--param=window=12", "--duration-s", "2.5", "--rx-window-ms=8",
                 "--timeout-fault-periods", "3", "--idle-timeout-s", "0"};
    CHECK(parse(ARGC(a), a) == ARGS_OK);
    CHECK(strcmp(cfg.case_name, "lco1") == 0);
    CHECK(cfg.link == ARGS_LINK_MAVLINK && cfg.mode == RT_REALTIME);
    CHECK(cfg.mav_bind.addr == 0x7F000001u && cfg.mav_bind.port == 14560u);
    CHECK(cfg.gcs_peer.port == 14550u);
    CHECK(cfg.has_plant_peer && cfg.plant_peer.addr == 0x7F000002u && cfg.plant_peer.port == 14570u);
    CHECK(cfg.engage && cfg.duration_s == 2.5 && cfg.rx_window_ms == 8.0);
    CHECK(cfg.timeout_fault_periods == 3u && cfg.idle_timeout_s == 0.0);
    CHECK(prm.kappa == (rac_real)0.25 && prm.window == 12u);
    CHECK(strcmp(cfg.iface, "vcan0") == 0);

    char *b[] = {"ase_rac", "--case", "x", "--link", "can", "--iface", "can0", "--mode",
                 "lockstep", "--mav-unsigned", "--mav-bind", "127.0.0.1:0", "--gcs-peer", "127.0.0.1:1"};
    CHECK(parse(ARGC(b), b) == ARGS_OK);
    CHECK(cfg.link == ARGS_LINK_CAN && cfg.mode == RT_LOCKSTEP && !cfg.has_plant_peer);
    CHECK(strcmp(cfg.iface, "can0") == 0 && cfg.mav_bind.port == 0u);
    CHECK(cfg.idle_timeout_s == 30.0 && cfg.timeout_fault_periods == 2u && !cfg.engage);
    CHECK(cfg.duration_s == 0.0 && cfg.rx_window_ms == 10.0 && cfg.rx_lead_ms == 2.0);
    CHECK(cfg.rt && cfg.rt_priority == ARGS_DEFAULT_RT_PRIORITY && cfg.rt_priority == 49);

    char *h[] = {"ase_rac", "--help"};
    CHECK(parse(ARGC(h), h) == ARGS_OK && cfg.help);
    char *h2[] = {"ase_rac", "-h"};
    CHECK(parse(ARGC(h2), h2) == ARGS_OK && cfg.help);
}

static void test_rt_options(void)
{
    char *a[] = {BASE0, "--no-rt"};
    CHECK(parse(ARGC(a), a) == ARGS_OK && !cfg.rt);
    char *b[] = {BASE0, "--rt-priority", "10"};
    CHECK(parse(ARGC(b), b) == ARGS_OK && cfg.rt && cfg.rt_priority == 10);
    char *c[] = {BASE0, "--rt-priority=99"};
    CHECK(parse(ARGC(c), c) == ARGS_OK && cfg.rt_priority == 99);
    char *d[] = {BASE0, "--rt-priority=1"};
    CHECK(parse(ARGC(d), d) == ARGS_OK && cfg.rt_priority == 1);
    static const char *const bad_prio[] = {"0", "100", "1.5", "x", "-3", ""};
    for (unsigned i = 0; i < sizeof bad_prio / sizeof bad_prio[0]; ++i) {
        char *e[] = {BASE0, "--rt-priority", (char *)bad_prio[i]};
        CHECK(parse(ARGC(e), e) == ARGS_ERROR && err_has("--rt-priority") && err_has("1..99"));
    }
    char *p[] = {BASE0, "--exit-with-parent", "4242"};
    CHECK(parse(ARGC(p), p) == ARGS_OK && cfg.exit_with_parent == 4242);
    char *p0[] = {BASE0};
    CHECK(parse(ARGC(p0), p0) == ARGS_OK && cfg.exit_with_parent == 0);
    static const char *const bad_pid[] = {"0", "-1", "1.5", "x", "", "2147483648"};
    for (unsigned i = 0; i < sizeof bad_pid / sizeof bad_pid[0]; ++i) {
        char *q[] = {BASE0, "--exit-with-parent", (char *)bad_pid[i]};
        CHECK(parse(ARGC(q), q) == ARGS_ERROR && err_has("--exit-with-parent") &&
              err_has("process id"));
    }
    char *f[] = {BASE0, "--no-rt=1"};
    CHECK(parse(ARGC(f), f) == ARGS_ERROR && err_has("no value"));
    char *g[] = {BASE0, "--no-rt", "--rt-priority", "20"};
    CHECK(parse(ARGC(g), g) == ARGS_ERROR && err_has("exclude"));
    char *h[] = {BASE0, "--rt-priority", "20", "--no-rt"}; /* either order */
    CHECK(parse(ARGC(h), h) == ARGS_ERROR && err_has("exclude"));
    char *i[] = {BASE0, "--rt-priority"};
    CHECK(parse(ARGC(i), i) == ARGS_ERROR && err_has("needs a value"));
}

static void test_params(void)
{
    char *a[] = {BASE0, "--param", "guard_bound_adaptation=0", "--param", "guard_trust=1",
                 "--param", "select_min_samples=8", "--param", "select_min_samp=9",
                 "--param", "u_limit_deg=7", "--param", "u_limit_tef_deg=3"};
    CHECK(parse(ARGC(a), a) == ARGS_OK);
    CHECK(prm.guard_bound_adaptation && prm.select_min_samples == 9u); /* in order */
    CHECK(prm.u_limit_deg[0] == 7 && prm.u_limit_deg[1] == 3 && prm.u_limit_deg[3] == 7);
    char *b[] = {BASE0, "--param", "kappa=1"};
    CHECK(parse(ARGC(b), b) == ARGS_ERROR && err_has("kappa") && err_has("(0, 1)"));
    char *c[] = {BASE0, "--param", "window=40"};
    CHECK(parse(ARGC(c), c) == ARGS_ERROR && err_has("an integer in [4, 32]"));
    char *d[] = {BASE0, "--param", "guard_divergence=0.5"};
    CHECK(parse(ARGC(d), d) == ARGS_ERROR && err_has("0 or 1"));
    char *e[] = {BASE0, "--param", "u_limit_deg=45"};
    CHECK(parse(ARGC(e), e) == ARGS_ERROR && err_has("(0, 30]"));
    char *f[] = {BASE0, "--param", "dt=0.01"};
    CHECK(parse(ARGC(f), f) == ARGS_ERROR && err_has("read-only"));
    char *g[] = {BASE0, "--param", "q=3"}; /* the design's q is no parameter */
    CHECK(parse(ARGC(g), g) == ARGS_ERROR && err_has("unknown parameter"));
    /* names in any case: the wire's OSC_G, the scenarios' osc_g, the aliases */
    char *h[] = {BASE0, "--param", "OSC_G=0.3", "--param", "Kappa=0.2", "--param",
                 "U_LIMIT_DEG=6", "--param", "SELECT_MIN_SAMPLES=7"};
    CHECK(parse(ARGC(h), h) == ARGS_OK);
    CHECK(fabs((double)prm.osc_g - 0.3) < 1e-6 && fabs((double)prm.kappa - 0.2) < 1e-6);
    CHECK(prm.u_limit_deg[0] == 6 && prm.u_limit_deg[2] == 6 && prm.select_min_samples == 7u);
    char *i[] = {BASE0, "--param", "OSC_G=40"};
    CHECK(parse(ARGC(i), i) == ARGS_ERROR && err_has("OSC_G") && err_has("(0, 32.767]"));
}

static void test_required(void)
{
    char *no_case[] = {"ase_rac", "--link", "can", "--mode", "lockstep", "--mav-unsigned", "--mav-bind",
                       "127.0.0.1:1", "--gcs-peer", "127.0.0.1:2"};
    CHECK(parse(ARGC(no_case), no_case) == ARGS_ERROR && err_has("--case"));
    char *no_link[] = {"ase_rac", "--case", "c", "--mode", "lockstep", "--mav-unsigned", "--mav-bind",
                       "127.0.0.1:1", "--gcs-peer", "127.0.0.1:2"};
    CHECK(parse(ARGC(no_link), no_link) == ARGS_ERROR && err_has("--link"));
    char *no_mode[] = {"ase_rac", "--case", "c", "--link", "can", "--mav-unsigned", "--mav-bind",
                       "127.0.0.1:1", "--gcs-peer", "127.0.0.1:2"};
    CHECK(parse(ARGC(no_mode), no_mode) == ARGS_ERROR && err_has("--mode"));
    char *no_bind[] = {"ase_rac", "--case", "c", "--link", "can", "--mode", "lockstep",
                       "--gcs-peer", "127.0.0.1:2"};
    CHECK(parse(ARGC(no_bind), no_bind) == ARGS_ERROR && err_has("--mav-bind"));
    char *no_gcs[] = {"ase_rac", "--case", "c", "--link", "can", "--mode", "lockstep",
                      "--mav-unsigned", "--mav-bind", "127.0.0.1:1"};
    CHECK(parse(ARGC(no_gcs), no_gcs) == ARGS_ERROR && err_has("--gcs-peer"));
    char *no_plant[] = {"ase_rac", "--case", "c", "--link", "mavlink", "--mode", "lockstep",
                        "--mav-unsigned", "--mav-bind", "127.0.0.1:1", "--gcs-peer", "127.0.0.1:2"};
    CHECK(parse(ARGC(no_plant), no_plant) == ARGS_ERROR && err_has("--plant-peer"));
}

#define BASE "ase_rac", "--case", "c", "--link", "can", "--mode", "lockstep", "--mav-unsigned", "--mav-bind", \
             "127.0.0.1:1", "--gcs-peer", "127.0.0.1:2"

static void test_bad_values(void)
{
    char *a1[] = {BASE, "--link", "bogus"};
    CHECK(parse(ARGC(a1), a1) == ARGS_ERROR && err_has("bogus"));
    char *a2[] = {BASE, "--mode", "fast"};
    CHECK(parse(ARGC(a2), a2) == ARGS_ERROR && err_has("fast"));
    char *a3[] = {BASE, "--gcs-peer", "10.0.0.1:5"};
    CHECK(parse(ARGC(a3), a3) == ARGS_ERROR && err_has("loopback"));
    char *a4[] = {BASE, "--gcs-peer", "127.0.0.1:99999"};
    CHECK(parse(ARGC(a4), a4) == ARGS_ERROR && err_has("port"));
    char *a5[] = {BASE, "--gcs-peer", "127.0.0.1:"};
    CHECK(parse(ARGC(a5), a5) == ARGS_ERROR);
    char *a6[] = {BASE, "--gcs-peer", "localhost:5"};
    CHECK(parse(ARGC(a6), a6) == ARGS_ERROR && err_has("IPv4"));
    char *a7[] = {BASE, "--gcs-peer", "127.0.0.1"};
    CHECK(parse(ARGC(a7), a7) == ARGS_ERROR && err_has("HOST:PORT"));
    char *a8[] = {BASE, "--gcs-peer", "127.0.0.1:0"};
    CHECK(parse(ARGC(a8), a8) == ARGS_ERROR && err_has("port 0"));
    char *a9[] = {BASE, "--param", "bogus=1"};
    CHECK(parse(ARGC(a9), a9) == ARGS_ERROR && err_has("bogus") && err_has("KAPPA"));
    char *a10[] = {BASE, "--param", "kappa=abc"};
    CHECK(parse(ARGC(a10), a10) == ARGS_ERROR && err_has("not a number"));
    char *a11[] = {BASE, "--param", "kappa"};
    CHECK(parse(ARGC(a11), a11) == ARGS_ERROR && err_has("NAME=VALUE"));
    char *a12[] = {BASE, "--param", "window=1.5"};
    CHECK(parse(ARGC(a12), a12) == ARGS_ERROR && err_has("window"));
    char *a13[] = {BASE, "--duration-s", "-1"};
    CHECK(parse(ARGC(a13), a13) == ARGS_ERROR);
    char *a14[] = {BASE, "--duration-s", "nan"};
    CHECK(parse(ARGC(a14), a14) == ARGS_ERROR);
    char *a15[] = {BASE, "--rx-window-ms", "13"};
    CHECK(parse(ARGC(a15), a15) == ARGS_ERROR);
    char *a15b[] = {BASE, "--rx-lead-ms", "10"}; /* not less than the window (10) */
    CHECK(parse(ARGC(a15b), a15b) == ARGS_ERROR && err_has("--rx-lead-ms"));
    char *a15c[] = {BASE, "--rx-window-ms", "3", "--rx-lead-ms", "0"}; /* 0: free-running */
    CHECK(parse(ARGC(a15c), a15c) == ARGS_OK && cfg.rx_lead_ms == 0.0);
    char *a15d[] = {BASE, "--rx-window-ms", "3"}; /* the default lead (2) within it */
    CHECK(parse(ARGC(a15d), a15d) == ARGS_OK && cfg.rx_lead_ms == 2.0);
    char *a15f[] = {BASE, "--rx-window-ms", "1.5"}; /* a window alone: the lead within it */
    CHECK(parse(ARGC(a15f), a15f) == ARGS_OK && cfg.rx_lead_ms == 0.75);
    char *a15e[] = {BASE, "--rx-lead-ms", "-1"};
    CHECK(parse(ARGC(a15e), a15e) == ARGS_ERROR);
    char *a16[] = {BASE, "--timeout-fault-periods", "0"};
    CHECK(parse(ARGC(a16), a16) == ARGS_ERROR);
    char *a17[] = {BASE, "--timeout-fault-periods", "1.5"};
    CHECK(parse(ARGC(a17), a17) == ARGS_ERROR);
    char *a18[] = {BASE, "--engage=1"};
    CHECK(parse(ARGC(a18), a18) == ARGS_ERROR && err_has("no value"));
    char *a19[] = {BASE, "--frobnicate", "1"};
    CHECK(parse(ARGC(a19), a19) == ARGS_ERROR && err_has("frobnicate"));
    char *a20[] = {BASE, "stray"};
    CHECK(parse(ARGC(a20), a20) == ARGS_ERROR && err_has("stray"));
    char *a21[] = {BASE, "--case"};
    CHECK(parse(ARGC(a21), a21) == ARGS_ERROR && err_has("needs a value"));
    char *a22[] = {BASE, "--case", ""};
    CHECK(parse(ARGC(a22), a22) == ARGS_ERROR);
    char *a23[] = {BASE, "--idle-timeout-s", "x"};
    CHECK(parse(ARGC(a23), a23) == ARGS_ERROR);
}

/* Signing: a key file or an explicit --mav-unsigned, never neither, never both. */
#define NOSIGN "ase_rac", "--case", "c", "--link", "can", "--mode", "lockstep", "--mav-bind", \
               "127.0.0.1:1", "--gcs-peer", "127.0.0.1:2"

static void test_signing_options(void)
{
    char *none[] = {NOSIGN};
    CHECK(parse(ARGC(none), none) == ARGS_ERROR && err_has("--mav-key FILE is required") &&
          err_has("--mav-unsigned"));
    char *key[] = {NOSIGN, "--mav-key", "k.hex"};
    CHECK(parse(ARGC(key), key) == ARGS_OK && !cfg.mav_unsigned &&
          strcmp(cfg.mav_key_file, "k.hex") == 0);
    char *key_eq[] = {NOSIGN, "--mav-key=k2"};
    CHECK(parse(ARGC(key_eq), key_eq) == ARGS_OK && strcmp(cfg.mav_key_file, "k2") == 0);
    char *uns[] = {NOSIGN, "--mav-unsigned"};
    CHECK(parse(ARGC(uns), uns) == ARGS_OK && cfg.mav_unsigned && cfg.mav_key_file == NULL);
    char *both[] = {NOSIGN, "--mav-unsigned", "--mav-key", "k"};
    CHECK(parse(ARGC(both), both) == ARGS_ERROR && err_has("exclude each other"));
    char *empty[] = {NOSIGN, "--mav-key", ""};
    CHECK(parse(ARGC(empty), empty) == ARGS_ERROR && err_has("--mav-key: empty"));
    char *val[] = {NOSIGN, "--mav-unsigned=1"};
    CHECK(parse(ARGC(val), val) == ARGS_ERROR && err_has("takes no value"));
    char *novalue[] = {NOSIGN, "--mav-key"};
    CHECK(parse(ARGC(novalue), novalue) == ARGS_ERROR && err_has("needs a value"));
}

int main(void)
{
    test_signing_options();
    test_good();
    test_rt_options();
    test_params();
    test_required();
    test_bad_values();
    return test_report("test_args");
}
