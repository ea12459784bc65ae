/* param_table.c - see param_table.h. Names are the rac_params field names: a field added
   to rac_params needs its line here to be settable. */
#include "param_table.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

typedef enum { PT_REAL, PT_U16, PT_BOOL, PT_ULIMIT_ALL } prm_type;

typedef struct {
    const char *name;
    prm_type type;
    size_t offset;
} prm_entry;

#define ENTRY(field, type) {#field, type, offsetof(rac_params, field)}
#define ULIMIT(label, idx) \
    {"u_limit_" label "_deg", PT_REAL, offsetof(rac_params, u_limit_deg) + (idx) * sizeof(rac_real)}

/* dt is left out on purpose: the loop period is fixed at 80 Hz by the plant. */
static const prm_entry table[] = {
    ENTRY(kappa, PT_REAL),
    ENTRY(window, PT_U16),
    ENTRY(mpe_lambda, PT_REAL),
    ENTRY(q_weight, PT_REAL),
    ENTRY(r_weight, PT_REAL),
    ENTRY(switch_on_g, PT_REAL),
    ENTRY(osc_g, PT_REAL),
    ENTRY(growth_ratio, PT_REAL),
    ENTRY(growth_window_s, PT_REAL),
    ENTRY(osc_hold_s, PT_REAL),
    ENTRY(logoff_g, PT_REAL),
    ENTRY(logoff_time_s, PT_REAL),
    {"u_limit_deg", PT_ULIMIT_ALL, offsetof(rac_params, u_limit_deg)},
    ULIMIT("ail", 0u),
    ULIMIT("tef", 1u),
    ULIMIT("ilef", 2u),
    ULIMIT("olef", 3u),
    ENTRY(guard_regularise, PT_BOOL),
    ENTRY(guard_bound_adaptation, PT_BOOL),
    ENTRY(theta_trust, PT_REAL),
    ENTRY(guard_input_reference, PT_BOOL),
    ENTRY(fade_time_s, PT_REAL),
    ENTRY(guard_divergence, PT_BOOL),
    ENTRY(diverge_ratio, PT_REAL),
    ENTRY(diverge_grace_s, PT_REAL),
    ENTRY(stfa_window, PT_U16),
    ENTRY(select_min_samples, PT_U16),
    ENTRY(select_threshold, PT_REAL),
};

#define TABLE_LEN (sizeof table / sizeof table[0])

static const prm_entry *find(const char *name)
{
    for (size_t i = 0; i < TABLE_LEN; ++i) {
        if (strcmp(table[i].name, name) == 0) {
            return &table[i];
        }
    }
    return NULL;
}

prm_status prm_set(rac_params *prm, const char *name, double value)
{
    const prm_entry *e = find(name);
    unsigned char *base = (unsigned char *)prm;

    if (e == NULL) {
        return PRM_E_NAME;
    }
    if (!isfinite(value)) {
        return PRM_E_VALUE;
    }
    switch (e->type) {
    case PT_REAL: {
        const rac_real v = (rac_real)value;
        memcpy(base + e->offset, &v, sizeof v);
        return PRM_OK;
    }
    case PT_U16: {
        if (value < 0.0 || value > 65535.0 || floor(value) != value) {
            return PRM_E_VALUE;
        }
        const uint16_t v = (uint16_t)value;
        memcpy(base + e->offset, &v, sizeof v);
        return PRM_OK;
    }
    case PT_BOOL: {
        if (value != 0.0 && value != 1.0) {
            return PRM_E_VALUE;
        }
        const bool v = (value == 1.0);
        memcpy(base + e->offset, &v, sizeof v);
        return PRM_OK;
    }
    case PT_ULIMIT_ALL:
    default:
        for (unsigned i = 0; i < RAC_M; ++i) {
            prm->u_limit_deg[i] = (rac_real)value;
        }
        return PRM_OK;
    }
}

prm_status prm_get(const rac_params *prm, const char *name, double *value)
{
    const prm_entry *e = find(name);
    const unsigned char *base = (const unsigned char *)prm;

    if (e == NULL) {
        return PRM_E_NAME;
    }
    switch (e->type) {
    case PT_REAL: {
        rac_real v;
        memcpy(&v, base + e->offset, sizeof v);
        *value = (double)v;
        break;
    }
    case PT_U16: {
        uint16_t v;
        memcpy(&v, base + e->offset, sizeof v);
        *value = (double)v;
        break;
    }
    case PT_BOOL: {
        bool v;
        memcpy(&v, base + e->offset, sizeof v);
        *value = v ? 1.0 : 0.0;
        break;
    }
    case PT_ULIMIT_ALL:
    default:
        *value = (double)prm->u_limit_deg[0];
        break;
    }
    return PRM_OK;
}

unsigned prm_count(void)
{
    return (unsigned)TABLE_LEN;
}

const char *prm_name(unsigned i)
{
    return (i < TABLE_LEN) ? table[i].name : NULL;
}
