/* test_param_table.c - the parameter table: names (MAVLink param_id rules), types, ranges,
   command-line aliases, the when-rules (prm_decide), and, built against the real core,
   that every value the table accepts is one rac_params_check accepts too. */
#include <math.h>
#include <string.h>

#include "param_table.h"
#include "test_util.h"

static int idx(const char *name)
{
    return prm_index(name);
}

static void test_names(void)
{
    const unsigned n = prm_count();
    CHECK(n >= 20u && prm_name(n) == NULL && prm_at(n) == NULL);
    unsigned exactly16 = 0;
    for (unsigned i = 0; i < n; ++i) {
        const prm_info *e = prm_at(i);
        CHECK(e != NULL && e->name != NULL && strcmp(prm_name(i), e->name) == 0);
        const size_t len = strlen(e->name);
        CHECK(len >= 1u && len <= PRM_NAME_MAX); /* fits a param_id */
        for (size_t k = 0; k < len; ++k) { /* the MAVLink convention: upper case, digits, _ */
            const char c = e->name[k];
            CHECK((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_');
        }
        exactly16 += (len == PRM_NAME_MAX) ? 1u : 0u;
        CHECK(e->type == PRM_TYPE_REAL32 || e->type == PRM_TYPE_UINT16 ||
              e->type == PRM_TYPE_UINT8);
        CHECK(prm_index(e->name) == (int)i);
        if (e->alias != NULL) {
            CHECK(strlen(e->alias) > PRM_NAME_MAX); /* only where the field name is too long */
            CHECK(prm_index(e->alias) == (int)i);
        }
        for (unsigned j = 0; j < i; ++j) { /* unique in any case, also against the aliases */
            const prm_info *o = prm_at(j);
            CHECK(!prm_same_name(o->name, e->name));
            CHECK(o->alias == NULL || !prm_same_name(o->alias, e->name));
            CHECK(e->alias == NULL || !prm_same_name(e->alias, o->name));
        }
    }
    CHECK(exactly16 >= 3u); /* u_limit_ilef_deg, u_limit_olef_deg, guard_regularise, ... */
    /* the table does not change: same count and names however often it is read */
    CHECK(prm_count() == n && strcmp(prm_name(0), "KAPPA") == 0 &&
          strcmp(prm_name(1), "WINDOW") == 0);

    /* param_id: 16 bytes, NUL-terminated only when shorter */
    const char olef[PRM_NAME_MAX] = {'u', '_', 'l', 'i', 'm', 'i', 't', '_',
                                     'o', 'l', 'e', 'f', '_', 'd', 'e', 'g'};
    CHECK(prm_index_id(olef) == idx("U_LIMIT_OLEF_DEG"));
    char id[PRM_NAME_MAX];
    memset(id, 0, sizeof id);
    memcpy(id, "KAPPA", 5);
    CHECK(prm_index_id(id) == idx("KAPPA"));
    memcpy(id, "kappa\0junk_after", PRM_NAME_MAX); /* bytes after the NUL do not count */
    CHECK(prm_index_id(id) == idx("KAPPA"));
    memset(id, 0, sizeof id);
    memcpy(id, "kappaX", 6);
    CHECK(prm_index_id(id) == -1);
    memset(id, 0, sizeof id);
    memcpy(id, "kapp", 4); /* a prefix is not the name */
    CHECK(prm_index_id(id) == -1);
    memset(id, 0, sizeof id);
    memcpy(id, "u_limit_olef_de", 15);
    CHECK(prm_index_id(id) == -1);
    memcpy(id, "GUARD_REGULARISE", PRM_NAME_MAX);
    CHECK(prm_index_id(id) == idx("GUARD_REGULARISE"));
    memcpy(id, "guard_bound_adap", PRM_NAME_MAX); /* the long alias is not a wire name */
    CHECK(prm_index_id(id) == -1);
    CHECK(prm_index("nope") == -1 && prm_index(NULL) == -1 && prm_index_id(NULL) == -1);

    /* any case, by name, alias and param_id (scenarios and --param write osc_g) */
    CHECK(idx("osc_g") == idx("OSC_G") && idx("Osc_G") == idx("OSC_G") && idx("OSC_G") >= 0);
    CHECK(idx("GUARD_BOUND_ADAPTATION") == idx("GUARD_TRUST") && idx("GUARD_TRUST") >= 0);
    CHECK(idx("osc_g ") == -1 && idx("osc_") == -1 && idx("") == -1);
    memset(id, 0, sizeof id);
    memcpy(id, "osc_g", 5);
    CHECK(prm_index_id(id) == idx("OSC_G"));
    memcpy(id, "u_limit_ilef_deg", PRM_NAME_MAX);
    CHECK(prm_index_id(id) == idx("U_LIMIT_ILEF_DEG"));
    CHECK(prm_same_name("abc_Z9", "ABC_z9") && !prm_same_name("abc", "abcd") &&
          !prm_same_name("abc", NULL) && !prm_same_name(NULL, NULL) &&
          !prm_same_name("a@", "a`")); /* only letters fold: '@' and '`' are not a pair */
}

static void test_types_and_when(void)
{
    CHECK(prm_at((unsigned)idx("KAPPA"))->type == PRM_TYPE_REAL32);
    CHECK(prm_at((unsigned)idx("WINDOW"))->type == PRM_TYPE_UINT16);
    CHECK(prm_at((unsigned)idx("STFA_WINDOW"))->type == PRM_TYPE_UINT16);
    CHECK(prm_at((unsigned)idx("SELECT_MIN_SAMP"))->type == PRM_TYPE_UINT16);
    CHECK(prm_at((unsigned)idx("GUARD_DIVERGENCE"))->type == PRM_TYPE_UINT8);
    CHECK(prm_at((unsigned)idx("GUARD_TRUST"))->type == PRM_TYPE_UINT8);
    CHECK(prm_at((unsigned)idx("U_LIMIT_AIL_DEG"))->type == PRM_TYPE_REAL32);

    /* the documented when-classes (docs/linux_port.md) */
    static const char *const now[] = {"SWITCH_ON_G", "OSC_G", "GROWTH_RATIO", "GROWTH_WINDOW_S",
                                      "OSC_HOLD_S", "LOGOFF_G", "LOGOFF_TIME_S",
                                      "U_LIMIT_AIL_DEG", "U_LIMIT_TEF_DEG", "U_LIMIT_ILEF_DEG",
                                      "U_LIMIT_OLEF_DEG", "FADE_TIME_S", "DIVERGE_RATIO",
                                      "DIVERGE_GRACE_S", "SELECT_THRESHOLD", "GROSS_RATIO"};
    static const char *const at_on[] = {"KAPPA", "MPE_LAMBDA", "Q_WEIGHT", "R_WEIGHT",
                                        "GUARD_REGULARISE", "GUARD_TRUST", "THETA_TRUST",
                                        "GUARD_INPUT_REF", "GUARD_DIVERGENCE",
                                        "SELECT_MIN_SAMP", "MPE_QR", "GUARD_MODEL_GATE",
                                        "GATE_MAX_ERROR", "GATE_MIN_SAMPLES", "GATE_REPICK",
                                        "GATE_NEED_PICK", "GATE_PICK_BEST", "GATE_PICK_MARGIN",
                                        "GATE_PICK_ERROR",
                                        "GUARD_GROSS",
                                        "SOFT_START_N", "SOFT_START_FROM"};
    static const char *const disengaged[] = {"WINDOW", "STFA_WINDOW"};
    unsigned seen = 0;
    for (unsigned i = 0; i < sizeof now / sizeof now[0]; ++i, ++seen) {
        CHECK(idx(now[i]) >= 0 && prm_at((unsigned)idx(now[i]))->when == PRM_WHEN_NOW);
    }
    for (unsigned i = 0; i < sizeof at_on / sizeof at_on[0]; ++i, ++seen) {
        CHECK(idx(at_on[i]) >= 0 && prm_at((unsigned)idx(at_on[i]))->when == PRM_WHEN_SWITCH_ON);
    }
    for (unsigned i = 0; i < sizeof disengaged / sizeof disengaged[0]; ++i, ++seen) {
        CHECK(idx(disengaged[i]) >= 0 &&
              prm_at((unsigned)idx(disengaged[i]))->when == PRM_WHEN_DISENGAGED);
    }
    CHECK(prm_at((unsigned)idx("DT"))->when == PRM_WHEN_NEVER);
    CHECK(seen + 1u == prm_count()); /* every entry is in one of the lists */
}

static void test_set_get(void)
{
    rac_params p;
    double v;
    memset(&p, 0, sizeof p);

    CHECK(prm_set(&p, "KAPPA", 0.25) == PRM_OK && p.kappa == (rac_real)0.25);
    CHECK(prm_set(&p, "KAPPA", 0.0) == PRM_E_VALUE && prm_set(&p, "KAPPA", 1.0) == PRM_E_VALUE);
    CHECK(p.kappa == (rac_real)0.25);
    CHECK(prm_set(&p, "WINDOW", 32) == PRM_OK && p.window == 32u);
    CHECK(prm_set(&p, "WINDOW", 3.5) == PRM_E_VALUE && p.window == 32u);
    CHECK(prm_set(&p, "WINDOW", -1) == PRM_E_VALUE);
    CHECK(prm_set(&p, "WINDOW", 70000) == PRM_E_VALUE);
    CHECK(prm_set(&p, "WINDOW", 33) == PRM_E_VALUE && prm_set(&p, "WINDOW", 3) == PRM_E_VALUE);
    CHECK(prm_set(&p, "WINDOW", 4) == PRM_OK && p.window == 4u);
    CHECK(prm_set(&p, "GUARD_REGULARISE", 1) == PRM_OK && p.guard_regularise);
    CHECK(prm_set(&p, "GUARD_REGULARISE", 0) == PRM_OK && !p.guard_regularise);
    CHECK(prm_set(&p, "guard_bound_adaptation", 2) == PRM_E_VALUE);
    CHECK(prm_set(&p, "guard_bound_adaptation", 1) == PRM_OK && p.guard_bound_adaptation);
    CHECK(prm_set(&p, "GUARD_TRUST", 0) == PRM_OK && !p.guard_bound_adaptation);
    CHECK(prm_set(&p, "guard_input_reference", 1) == PRM_OK && p.guard_input_reference);
    CHECK(prm_set(&p, "select_min_samples", 12) == PRM_OK && p.select_min_samples == 12u);
    CHECK(prm_set(&p, "u_limit_deg", 8) == PRM_OK);
    CHECK(p.u_limit_deg[0] == 8 && p.u_limit_deg[1] == 8 && p.u_limit_deg[3] == 8);
    CHECK(prm_set(&p, "U_LIMIT_DEG", 31) == PRM_E_VALUE && p.u_limit_deg[2] == 8);
    CHECK(prm_set(&p, "U_LIMIT_TEF_DEG", 5) == PRM_OK);
    CHECK(p.u_limit_deg[1] == 5 && p.u_limit_deg[0] == 8 && p.u_limit_deg[2] == 8);
    CHECK(prm_set(&p, "U_LIMIT_OLEF_DEG", 3) == PRM_OK && p.u_limit_deg[3] == 3);
    CHECK(prm_set(&p, "U_LIMIT_OLEF_DEG", 0) == PRM_E_VALUE && p.u_limit_deg[3] == 3);
    CHECK(prm_set(&p, "THETA_TRUST", (double)NAN) == PRM_E_VALUE);
    CHECK(prm_set(&p, "THETA_TRUST", (double)INFINITY) == PRM_E_VALUE);
    CHECK(prm_set(&p, "nope", 1) == PRM_E_NAME);
    p.dt = (rac_real)0.0125;
    CHECK(prm_set(&p, "DT", 0.01) == PRM_E_READONLY && p.dt == (rac_real)0.0125);
    CHECK(prm_set(&p, "DT", 0.0125) == PRM_E_READONLY); /* even its own value */
    CHECK(prm_get(&p, "DT", &v) == PRM_OK && v == (double)(rac_real)0.0125);

    CHECK(prm_get(&p, "WINDOW", &v) == PRM_OK && v == 4.0);
    CHECK(prm_get(&p, "KAPPA", &v) == PRM_OK && v == 0.25);
    CHECK(prm_get(&p, "GUARD_REGULARISE", &v) == PRM_OK && v == 0.0);
    CHECK(prm_get(&p, "guard_bound_adaptation", &v) == PRM_OK && v == 0.0);
    CHECK(prm_get(&p, "nope", &v) == PRM_E_NAME);
    CHECK(prm_set_at(&p, prm_count(), 1.0) == PRM_E_NAME);
    CHECK(prm_get_at(&p, prm_count(), &v) == PRM_E_NAME);
    CHECK(prm_check(prm_count(), 1.0) == PRM_E_NAME);
}

/* A value strictly inside an open end, still inside after the float cast of the wire. */
static double inward(double end, bool up)
{
    const double d = fabs(end) > 1.0 ? fabs(end) * 1e-6 : 1e-6;
    return up ? end + d : end - d;
}

static void test_ranges(void)
{
    rac_params p;
    memset(&p, 0, sizeof p);
    for (unsigned i = 0; i < prm_count(); ++i) {
        const prm_info *e = prm_at(i);
        CHECK(e->lo <= e->hi);
        CHECK(prm_check(i, (double)NAN) == PRM_E_VALUE);
        CHECK(prm_check(i, (double)INFINITY) == PRM_E_VALUE);
        CHECK(prm_check(i, (double)-INFINITY) == PRM_E_VALUE);
        CHECK(prm_check(i, e->lo - 1.0) == PRM_E_VALUE);
        CHECK(prm_check(i, e->hi + 1.0) == PRM_E_VALUE);
        CHECK(prm_check(i, e->lo) == (e->lo_open ? PRM_E_VALUE : PRM_OK));
        CHECK(prm_check(i, e->hi) == (e->hi_open ? PRM_E_VALUE : PRM_OK));
        if (e->type == PRM_TYPE_REAL32 && e->lo < e->hi) {
            CHECK(prm_check(i, (double)(float)inward(e->lo, true)) == PRM_OK);
            CHECK(prm_check(i, (double)(float)inward(e->hi, false)) == PRM_OK);
        } else {
            CHECK(!e->lo_open && !e->hi_open);
            CHECK(prm_check(i, e->lo + 0.5) == PRM_E_VALUE); /* integers only */
        }
        if (e->type == PRM_TYPE_UINT8) {
            CHECK(e->lo == 0.0 && e->hi == 1.0);
        }
        /* every settable value in range is written and read back exactly, as a float */
        const double mid = (e->type == PRM_TYPE_REAL32) ? (double)(float)(0.5 * (e->lo + e->hi))
                                                        : floor(0.5 * (e->lo + e->hi));
        double back = -1.0;
        if (e->when == PRM_WHEN_NEVER) {
            CHECK(prm_set_at(&p, i, mid) == PRM_E_READONLY);
        } else {
            CHECK(prm_set_at(&p, i, mid) == PRM_OK);
            CHECK(prm_get_at(&p, i, &back) == PRM_OK && back == mid);
            CHECK((double)(float)back == back); /* survives PARAM_VALUE's float */
        }
    }
}

static void test_decide(void)
{
    static const rac_mode modes[] = {RAC_MODE_OFF,    RAC_MODE_ARMED,      RAC_MODE_IDENTIFYING,
                                     RAC_MODE_ACTIVE, RAC_MODE_LOGGED_OFF, RAC_MODE_FAULT};
    for (unsigned k = 0; k < sizeof modes / sizeof modes[0]; ++k) {
        const rac_mode m = modes[k];
        const bool on = (m == RAC_MODE_IDENTIFYING || m == RAC_MODE_ACTIVE);
        CHECK(prm_switched_on(m) == on);
        for (int neutral = 0; neutral <= 1; ++neutral) {
            CHECK(prm_decide(PRM_WHEN_NOW, m, neutral) == PRM_APPLY_NOW);
            CHECK(prm_decide(PRM_WHEN_SWITCH_ON, m, neutral) ==
                  (on ? PRM_APPLY_DEFER : PRM_APPLY_NOW));
            CHECK(prm_decide(PRM_WHEN_DISENGAGED, m, neutral) ==
                  ((m == RAC_MODE_OFF && neutral) ? PRM_APPLY_RESTART : PRM_REFUSE_ENGAGED));
            CHECK(prm_decide(PRM_WHEN_NEVER, m, neutral) == PRM_REFUSE_READONLY);
        }
    }
}

static void test_differences(void)
{
    rac_params a;
    rac_params b;
    rac_params_default(&a);
    b = a;
    CHECK(prm_differences(&a, &b) == 0u);
    CHECK(prm_set(&b, "KAPPA", 0.125) == PRM_OK && prm_differences(&a, &b) == 1u);
    CHECK(prm_set(&b, "U_LIMIT_ILEF_DEG", 2) == PRM_OK && prm_differences(&a, &b) == 2u);
    CHECK(prm_set(&b, "GUARD_DIVERGENCE", a.guard_divergence ? 0 : 1) == PRM_OK);
    CHECK(prm_differences(&a, &b) == 3u && prm_differences(&b, &a) == 3u);
}

#ifdef TEST_REAL_CORE
/* Partners of the cross-field rules set first, so one entry's range can be tried alone. */
static void make_room(rac_params *p, unsigned i, double v)
{
    const char *name = prm_name(i);
    if (strcmp(name, "OSC_G") == 0) {
        p->switch_on_g = (rac_real)32.767;
    } else if (strcmp(name, "SWITCH_ON_G") == 0) {
        p->osc_g = (rac_real)v;
    } else if (strcmp(name, "SELECT_MIN_SAMP") == 0) {
        p->stfa_window = (uint16_t)RAC_STFA_N_MAX;
    } else if (strcmp(name, "STFA_WINDOW") == 0) {
        p->select_min_samples = 4u;
    }
}

/* Every value the table lets through (its ends, just inside open ends, the middle) passes
   the real core's rac_params_check: the table is never looser than the core. */
static void test_agrees_with_core(void)
{
    for (unsigned i = 0; i < prm_count(); ++i) {
        const prm_info *e = prm_at(i);
        if (e->when == PRM_WHEN_NEVER) {
            continue;
        }
        double vals[3];
        if (e->type == PRM_TYPE_REAL32) {
            vals[0] = (double)(float)(e->lo_open ? inward(e->lo, true) : e->lo);
            vals[1] = (double)(float)(e->hi_open ? inward(e->hi, false) : e->hi);
            vals[2] = (double)(float)(0.5 * (e->lo + e->hi));
        } else {
            vals[0] = e->lo;
            vals[1] = e->hi;
            vals[2] = floor(0.5 * (e->lo + e->hi));
        }
        for (unsigned k = 0; k < 3u; ++k) {
            rac_params p;
            rac_params_default(&p);
            make_room(&p, i, vals[k]);
            if (prm_check(i, vals[k]) != PRM_OK) {
                continue; /* a float-rounded end outside a closed range: refused anyway */
            }
            CHECK(prm_set_at(&p, i, vals[k]) == PRM_OK);
            const rac_status st = rac_params_check(&p);
            CHECK(st == RAC_OK);
            if (st != RAC_OK) {
                (void)fprintf(stderr, "  %s = %.9g refused by rac_params_check\n", e->name,
                              vals[k]);
            }
        }
    }
    /* the defaults themselves are inside the table */
    rac_params d;
    rac_params_default(&d);
    for (unsigned i = 0; i < prm_count(); ++i) {
        double v;
        CHECK(prm_get_at(&d, i, &v) == PRM_OK && prm_check(i, v) == PRM_OK);
    }
}
#endif

int main(void)
{
    test_names();
    test_types_and_when();
    test_set_get();
    test_ranges();
    test_decide();
    test_differences();
#ifdef TEST_REAL_CORE
    test_agrees_with_core();
#endif
    return test_report("test_param_table");
}
