/* param_table.c - see param_table.h. A field added to rac_params needs its line here to be
   settable (append it: the order is the MAVLink param_index). Names are the MAVLink
   ecosystem's upper case (ArduPilot, PX4, MAVProxy); every lookup ignores case. */
#include "param_table.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

typedef enum { K_REAL, K_U16, K_BOOL } prm_kind;

typedef struct {
    prm_info info;
    prm_kind kind;
    size_t offset;
} prm_entry;

#define DT_80HZ (1.0 / 80.0)
/* Wing-tip accelerometer range on the wire (contracts/ase_hil.dbc, TipAccelLE/TE): a
   threshold above it could never be crossed. */
#define TIP_G_MAX 32.767
/* rac_params_check: growth_window_s + 0.25 s (block 8's peak window) <= RAC_ENV_HIST * dt */
#define GROWTH_WINDOW_MAX_S ((double)RAC_ENV_HIST * DT_80HZ - 0.25)
#define BIG 1e6 /* sanity bound of the unbounded weights (float-safe) */

#define OPEN true
#define SHUT false
#define REAL(name, field, when, lo, lo_open, hi, hi_open)                               \
    {{name, NULL, PRM_TYPE_REAL32, when, lo, hi, lo_open, hi_open}, K_REAL,               \
     offsetof(rac_params, field)}
#define U16(name, alias, field, when, lo, hi)                                           \
    {{name, alias, PRM_TYPE_UINT16, when, lo, hi, SHUT, SHUT}, K_U16, offsetof(rac_params, field)}
#define FLAG(name, alias, field, when)                                                  \
    {{name, alias, PRM_TYPE_UINT8, when, 0.0, 1.0, SHUT, SHUT}, K_BOOL,                   \
     offsetof(rac_params, field)}
#define ULIMIT(label, idx)                                                              \
    {{"U_LIMIT_" label "_DEG", NULL, PRM_TYPE_REAL32, PRM_WHEN_NOW, 0.0, 30.0, OPEN, SHUT},  \
     K_REAL, offsetof(rac_params, u_limit_deg) + (idx) * sizeof(rac_real)}

/* The ranges are rac_params_check's single-field rules (the same open/closed ends), with an
   upper sanity bound where the core has none; its cross-field rules (osc_g <= switch_on_g,
   select_min_samp <= stfa_window) stay with it. test_param_table checks both agree. */
static const prm_entry table[] = {
    REAL("KAPPA", kappa, PRM_WHEN_SWITCH_ON, 0.0, OPEN, 1.0, OPEN),
    U16("WINDOW", NULL, window, PRM_WHEN_DISENGAGED, 4.0, (double)RAC_S_MAX),
    REAL("MPE_LAMBDA", mpe_lambda, PRM_WHEN_SWITCH_ON, 0.0, SHUT, BIG, SHUT),
    REAL("Q_WEIGHT", q_weight, PRM_WHEN_SWITCH_ON, 0.0, OPEN, BIG, SHUT),
    REAL("R_WEIGHT", r_weight, PRM_WHEN_SWITCH_ON, 0.0, OPEN, BIG, SHUT),
    REAL("SWITCH_ON_G", switch_on_g, PRM_WHEN_NOW, 0.0, OPEN, TIP_G_MAX, SHUT),
    REAL("OSC_G", osc_g, PRM_WHEN_NOW, 0.0, OPEN, TIP_G_MAX, SHUT),
    REAL("GROWTH_RATIO", growth_ratio, PRM_WHEN_NOW, 1.0, OPEN, 100.0, SHUT),
    REAL("GROWTH_WINDOW_S", growth_window_s, PRM_WHEN_NOW, DT_80HZ, SHUT, GROWTH_WINDOW_MAX_S,
         SHUT),
    REAL("OSC_HOLD_S", osc_hold_s, PRM_WHEN_NOW, 0.0, OPEN, 60.0, SHUT),
    REAL("LOGOFF_G", logoff_g, PRM_WHEN_NOW, 0.0, SHUT, TIP_G_MAX, SHUT),
    REAL("LOGOFF_TIME_S", logoff_time_s, PRM_WHEN_NOW, 0.0, OPEN, 600.0, SHUT),
    ULIMIT("AIL", 0u),
    ULIMIT("TEF", 1u),
    ULIMIT("ILEF", 2u),
    ULIMIT("OLEF", 3u),
    FLAG("GUARD_REGULARISE", NULL, guard_regularise, PRM_WHEN_SWITCH_ON),
    FLAG("GUARD_TRUST", "guard_bound_adaptation", guard_bound_adaptation, PRM_WHEN_SWITCH_ON),
    REAL("THETA_TRUST", theta_trust, PRM_WHEN_SWITCH_ON, 0.0, OPEN, 10.0, SHUT),
    FLAG("GUARD_INPUT_REF", "guard_input_reference", guard_input_reference,
         PRM_WHEN_SWITCH_ON),
    REAL("FADE_TIME_S", fade_time_s, PRM_WHEN_NOW, 0.0, OPEN, 10.0, SHUT),
    FLAG("GUARD_DIVERGENCE", NULL, guard_divergence, PRM_WHEN_SWITCH_ON),
    REAL("DIVERGE_RATIO", diverge_ratio, PRM_WHEN_NOW, 1.0, OPEN, 100.0, SHUT),
    REAL("DIVERGE_GRACE_S", diverge_grace_s, PRM_WHEN_NOW, 0.0, SHUT, 60.0, SHUT),
    /* >= 4: the core's 3 with select_min_samp (>= 4) <= stfa_window */
    U16("STFA_WINDOW", NULL, stfa_window, PRM_WHEN_DISENGAGED, 4.0, (double)RAC_STFA_N_MAX),
    U16("SELECT_MIN_SAMP", "select_min_samples", select_min_samples, PRM_WHEN_SWITCH_ON, 4.0,
        (double)RAC_STFA_N_MAX),
    REAL("SELECT_THRESHOLD", select_threshold, PRM_WHEN_NOW, 0.0, SHUT, BIG, SHUT),
    FLAG("MPE_QR", NULL, mpe_qr, PRM_WHEN_SWITCH_ON),
    FLAG("GUARD_MODEL_GATE", NULL, guard_model_gate, PRM_WHEN_SWITCH_ON),
    REAL("GATE_MAX_ERROR", gate_max_error, PRM_WHEN_SWITCH_ON, 0.0, OPEN, 1.0, SHUT),
    U16("GATE_MIN_SAMPLES", NULL, gate_min_samples, PRM_WHEN_SWITCH_ON, 4.0, (double)RAC_S_MAX),
    FLAG("GATE_REPICK", NULL, gate_repick, PRM_WHEN_SWITCH_ON),
    FLAG("GATE_NEED_PICK", NULL, gate_need_pick, PRM_WHEN_SWITCH_ON),
    U16("GATE_PICK_BEST", NULL, gate_pick_best, PRM_WHEN_SWITCH_ON, 0.0, 2.0),
    REAL("GATE_PICK_MARGIN", gate_pick_margin, PRM_WHEN_SWITCH_ON, 0.0, SHUT, 1.0, SHUT),
    REAL("GATE_PICK_ERROR", gate_pick_error, PRM_WHEN_SWITCH_ON, 0.0, SHUT, 1.0, SHUT),
    FLAG("GUARD_GROSS", NULL, guard_gross, PRM_WHEN_SWITCH_ON),
    REAL("GROSS_RATIO", gross_ratio, PRM_WHEN_NOW, 1.0, OPEN, 100.0, SHUT),
    U16("SOFT_START_N", NULL, soft_start_n, PRM_WHEN_SWITCH_ON, 0.0, 80.0),
    REAL("SOFT_START_FROM", soft_start_from, PRM_WHEN_SWITCH_ON, 0.0, SHUT, 1.0, SHUT),
    /* the loop period is fixed at 80 Hz by the plant: listed, not settable */
    REAL("DT", dt, PRM_WHEN_NEVER, DT_80HZ, SHUT, DT_80HZ, SHUT),
};

#define TABLE_LEN (sizeof table / sizeof table[0])

unsigned prm_count(void)
{
    return (unsigned)TABLE_LEN;
}

const prm_info *prm_at(unsigned i)
{
    return (i < TABLE_LEN) ? &table[i].info : NULL;
}

const char *prm_name(unsigned i)
{
    return (i < TABLE_LEN) ? table[i].info.name : NULL;
}

/* ASCII only, no locale: 'a'..'z' to 'A'..'Z', every other byte as it is */
static int upper(char c)
{
    const int x = (unsigned char)c;
    return (x >= 'a' && x <= 'z') ? x - ('a' - 'A') : x;
}

/* The first n bytes of a and b equal, ignoring ASCII case (n bytes must be readable). */
static bool same_n(const char *a, const char *b, size_t n)
{
    for (size_t k = 0; k < n; ++k) {
        if (upper(a[k]) != upper(b[k])) {
            return false;
        }
    }
    return true;
}

bool prm_same_name(const char *a, const char *b)
{
    if (a == NULL || b == NULL) {
        return false;
    }
    const size_t n = strlen(a);
    return strlen(b) == n && same_n(a, b, n);
}

int prm_index(const char *name)
{
    for (size_t i = 0; name != NULL && i < TABLE_LEN; ++i) {
        const prm_info *e = &table[i].info;
        if (prm_same_name(e->name, name) || prm_same_name(e->alias, name)) {
            return (int)i;
        }
    }
    return -1;
}

int prm_index_id(const char id[PRM_NAME_MAX])
{
    for (size_t i = 0; id != NULL && i < TABLE_LEN; ++i) {
        const char *name = table[i].info.name;
        const size_t n = strlen(name); /* <= PRM_NAME_MAX: test_param_table */
        /* id[0..n-1] are not NUL where they match a name byte, so same_n reads no further */
        if (n <= PRM_NAME_MAX && same_n(id, name, n) && (n == PRM_NAME_MAX || id[n] == '\0')) {
            return (int)i;
        }
    }
    return -1;
}

prm_status prm_check(unsigned i, double v)
{
    if (i >= TABLE_LEN) {
        return PRM_E_NAME;
    }
    const prm_info *e = &table[i].info;
    if (!isfinite(v)) {
        return PRM_E_VALUE;
    }
    if (e->type != PRM_TYPE_REAL32 && floor(v) != v) {
        return PRM_E_VALUE;
    }
    const bool lo_ok = e->lo_open ? v > e->lo : v >= e->lo;
    const bool hi_ok = e->hi_open ? v < e->hi : v <= e->hi;
    return (lo_ok && hi_ok) ? PRM_OK : PRM_E_VALUE;
}

prm_status prm_set_at(rac_params *prm, unsigned i, double v)
{
    if (i >= TABLE_LEN) {
        return PRM_E_NAME;
    }
    const prm_entry *e = &table[i];
    if (e->info.when == PRM_WHEN_NEVER) {
        return PRM_E_READONLY;
    }
    const prm_status st = prm_check(i, v);
    if (st != PRM_OK) {
        return st;
    }
    unsigned char *base = (unsigned char *)prm;
    switch (e->kind) {
    case K_U16: {
        const uint16_t x = (uint16_t)v;
        memcpy(base + e->offset, &x, sizeof x);
        break;
    }
    case K_BOOL: {
        const bool x = (v == 1.0);
        memcpy(base + e->offset, &x, sizeof x);
        break;
    }
    case K_REAL:
    default: {
        const rac_real x = (rac_real)v;
        memcpy(base + e->offset, &x, sizeof x);
        break;
    }
    }
    return PRM_OK;
}

prm_status prm_get_at(const rac_params *prm, unsigned i, double *v)
{
    if (i >= TABLE_LEN) {
        return PRM_E_NAME;
    }
    const prm_entry *e = &table[i];
    const unsigned char *base = (const unsigned char *)prm;
    switch (e->kind) {
    case K_U16: {
        uint16_t x;
        memcpy(&x, base + e->offset, sizeof x);
        *v = (double)x;
        break;
    }
    case K_BOOL: {
        bool x;
        memcpy(&x, base + e->offset, sizeof x);
        *v = x ? 1.0 : 0.0;
        break;
    }
    case K_REAL:
    default: {
        rac_real x;
        memcpy(&x, base + e->offset, sizeof x);
        *v = (double)x;
        break;
    }
    }
    return PRM_OK;
}

prm_status prm_set(rac_params *prm, const char *name, double value)
{
    if (prm_same_name(name, PRM_ALL_SURFACES)) {
        const int first = prm_index("U_LIMIT_AIL_DEG");
        for (unsigned k = 0; k < RAC_M; ++k) { /* all or nothing: one range */
            if (prm_check((unsigned)first + k, value) != PRM_OK) {
                return PRM_E_VALUE;
            }
        }
        for (unsigned k = 0; k < RAC_M; ++k) {
            (void)prm_set_at(prm, (unsigned)first + k, value);
        }
        return PRM_OK;
    }
    const int i = prm_index(name);
    return (i < 0) ? PRM_E_NAME : prm_set_at(prm, (unsigned)i, value);
}

prm_status prm_get(const rac_params *prm, const char *name, double *value)
{
    const int i = prm_index(name);
    return (i < 0) ? PRM_E_NAME : prm_get_at(prm, (unsigned)i, value);
}

bool prm_switched_on(rac_mode mode)
{
    return mode == RAC_MODE_IDENTIFYING || mode == RAC_MODE_ACTIVE;
}

prm_action prm_decide(prm_when when, rac_mode mode, bool neutral)
{
    switch (when) {
    case PRM_WHEN_NOW:
        return PRM_APPLY_NOW;
    case PRM_WHEN_SWITCH_ON:
        return prm_switched_on(mode) ? PRM_APPLY_DEFER : PRM_APPLY_NOW;
    case PRM_WHEN_DISENGAGED:
        return (mode == RAC_MODE_OFF && neutral) ? PRM_APPLY_RESTART : PRM_REFUSE_ENGAGED;
    case PRM_WHEN_NEVER:
    default:
        return PRM_REFUSE_READONLY;
    }
}

unsigned prm_differences(const rac_params *a, const rac_params *b)
{
    unsigned n = 0;
    for (unsigned i = 0; i < TABLE_LEN; ++i) {
        double va;
        double vb;
        (void)prm_get_at(a, i, &va);
        (void)prm_get_at(b, i, &vb);
        n += (va != vb) ? 1u : 0u;
    }
    return n;
}
