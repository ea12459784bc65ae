/* rac_py.c - see rac_py.h. The only file that knows both the core's structs and the ABI. */
#include "rac_py.h"

#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "rac/rac_controller.h"
#include "rac_design_table.h"

typedef struct {
    rac_controller c;
    rac_params staged;   /* rac_py_set_param writes here; rac_py_init copies it in */
    bool ready;          /* rac_py_init succeeded */
    int last_status;     /* of the last rac_step */
    uint32_t n_nonfinite, n_singular, n_other;
} rac_py_state;

/* --- parameter table ------------------------------------------------------------------ */

typedef enum { PT_FLOAT, PT_DOUBLE, PT_BOOL, PT_UINT, PT_SINT } pt_type;

typedef struct {
    const char *name;
    size_t offset;
    size_t elem_size; /* bytes of one element (integers: 1, 2, 4 or 8) */
    pt_type type;     /* after the size_t fields: no padding between them */
    unsigned len;     /* 1 for a scalar, the element count for an array */
} pt_entry;

/* The element type is taken from the field itself, so a field that changes type cannot be
   written wrongly, and a field of a type not listed here fails to compile. (Enums are
   compatible with unsigned int or int.) */
#define PT_TYPE_OF(x)                                                                        \
    _Generic((x), float: PT_FLOAT, double: PT_DOUBLE, bool: PT_BOOL, unsigned char: PT_UINT, \
             unsigned short: PT_UINT, unsigned int: PT_UINT, unsigned long: PT_UINT,         \
             signed char: PT_SINT, short: PT_SINT, int: PT_SINT, long: PT_SINT)
#define PT_FIELD(f) (((rac_params *)0)->f)
#define SCALAR(f) {#f, offsetof(rac_params, f), sizeof PT_FIELD(f), PT_TYPE_OF(PT_FIELD(f)), 1u}
#define ARRAY(f)                                                                             \
    {#f, offsetof(rac_params, f), sizeof PT_FIELD(f)[0], PT_TYPE_OF(PT_FIELD(f)[0]),         \
     (unsigned)(sizeof PT_FIELD(f) / sizeof PT_FIELD(f)[0])}

/* One line per rac_params field, in the order of rac.reference.Params where it has it. */
static const pt_entry params[] = {
    SCALAR(kappa),
    SCALAR(window),
    SCALAR(mpe_lambda),
    SCALAR(q_weight),
    SCALAR(r_weight),
    SCALAR(switch_on_g),
    SCALAR(osc_g),
    SCALAR(growth_ratio),
    SCALAR(growth_window_s),
    SCALAR(osc_hold_s),
    SCALAR(logoff_g),
    SCALAR(logoff_time_s),
    ARRAY(u_limit_deg),
    SCALAR(dt),
    SCALAR(guard_regularise),
    SCALAR(guard_bound_adaptation),
    SCALAR(guard_input_reference),
    SCALAR(theta_trust),
    SCALAR(fade_time_s),
    SCALAR(guard_divergence),
    SCALAR(mpe_qr),
    SCALAR(diverge_ratio),
    SCALAR(diverge_grace_s),
    SCALAR(stfa_window),
    SCALAR(select_min_samples),
    SCALAR(select_threshold),
    SCALAR(guard_model_gate),
    SCALAR(gate_max_error),
    SCALAR(gate_min_samples),
    SCALAR(gate_repick),
    SCALAR(gate_need_pick),
    SCALAR(gate_pick_best),
    SCALAR(gate_pick_margin),
    SCALAR(gate_pick_error),
    SCALAR(guard_gross),
    SCALAR(gross_ratio),
    SCALAR(soft_start_n),
    SCALAR(soft_start_from),
};

#define N_PARAMS (sizeof params / sizeof params[0])

unsigned rac_py_param_count(void)
{
    return (unsigned)N_PARAMS;
}

const char *rac_py_param_name(unsigned i)
{
    return i < N_PARAMS ? params[i].name : NULL;
}

unsigned rac_py_param_len(unsigned i)
{
    return i < N_PARAMS ? params[i].len : 0u;
}

/* "name" -> (entry, first, count): "u_limit_deg[2]" is element 2, "u_limit_deg" all. */
static const pt_entry *lookup(const char *name, unsigned *first, unsigned *count)
{
    if (name == NULL) {
        return NULL;
    }
    size_t n = strlen(name);
    const char *br = strchr(name, '[');
    unsigned idx = 0u;
    bool indexed = false;
    if (br != NULL) {
        const char *p = br + 1;
        if (*p < '0' || *p > '9' || n < 3u || name[n - 1u] != ']') {
            return NULL;
        }
        for (; *p >= '0' && *p <= '9'; ++p) {
            idx = idx * 10u + (unsigned)(*p - '0');
            if (idx > 1000u) {
                return NULL;
            }
        }
        if (p != name + n - 1u) {
            return NULL;
        }
        n = (size_t)(br - name);
        indexed = true;
    }
    for (size_t i = 0; i < N_PARAMS; ++i) {
        const pt_entry *e = &params[i];
        if (strlen(e->name) == n && strncmp(e->name, name, n) == 0) {
            if (indexed && idx >= e->len) {
                return NULL;
            }
            *first = indexed ? idx : 0u;
            *count = indexed ? 1u : e->len;
            return e;
        }
    }
    return NULL;
}

static int store(unsigned char *dst, const pt_entry *e, double v)
{
    switch (e->type) {
    case PT_FLOAT: {
        const float x = (float)v;
        memcpy(dst, &x, sizeof x);
        return 0;
    }
    case PT_DOUBLE:
        memcpy(dst, &v, sizeof v);
        return 0;
    case PT_BOOL: {
        if (v != 0.0 && v != 1.0) {
            return RAC_PY_E_VALUE;
        }
        const bool x = v == 1.0;
        memcpy(dst, &x, sizeof x);
        return 0;
    }
    case PT_UINT:
    case PT_SINT:
    default: {
        /* whole numbers within the field's range (up to 32 bits exactly) */
        const unsigned bits = e->elem_size >= 4u ? 32u : (unsigned)(8u * e->elem_size);
        const double span = ldexp(1.0, (int)bits);
        const double lo = e->type == PT_UINT ? 0.0 : -span / 2.0;
        const double hi = (e->type == PT_UINT ? span : span / 2.0) - 1.0;
        if (v < lo || v > hi || floor(v) != v) {
            return RAC_PY_E_VALUE;
        }
        const int64_t x = (int64_t)v;
        if (e->elem_size == 1u) {
            const uint8_t b = (uint8_t)(x & 0xff);
            memcpy(dst, &b, 1u);
        } else if (e->elem_size == 2u) {
            const uint16_t b = (uint16_t)(x & 0xffff);
            memcpy(dst, &b, 2u);
        } else if (e->elem_size == 4u) {
            const uint32_t b = (uint32_t)(x & 0xffffffff);
            memcpy(dst, &b, 4u);
        } else {
            const uint64_t b = (uint64_t)x;
            memcpy(dst, &b, 8u);
        }
        return 0;
    }
    }
}

static double load(const unsigned char *src, const pt_entry *e)
{
    switch (e->type) {
    case PT_FLOAT: {
        float x;
        memcpy(&x, src, sizeof x);
        return (double)x;
    }
    case PT_DOUBLE: {
        double x;
        memcpy(&x, src, sizeof x);
        return x;
    }
    case PT_BOOL: {
        bool x;
        memcpy(&x, src, sizeof x);
        return x ? 1.0 : 0.0;
    }
    case PT_UINT:
    case PT_SINT:
    default: {
        const bool sgn = e->type == PT_SINT;
        if (e->elem_size == 1u) {
            uint8_t b;
            memcpy(&b, src, 1u);
            return sgn ? (double)(int8_t)b : (double)b;
        }
        if (e->elem_size == 2u) {
            uint16_t b;
            memcpy(&b, src, 2u);
            return sgn ? (double)(int16_t)b : (double)b;
        }
        if (e->elem_size == 4u) {
            uint32_t b;
            memcpy(&b, src, 4u);
            return sgn ? (double)(int32_t)b : (double)b;
        }
        uint64_t b;
        memcpy(&b, src, 8u);
        return sgn ? (double)(int64_t)b : (double)b;
    }
    }
}

int rac_py_set_param(void *buf, const char *name, double value)
{
    unsigned first = 0u;
    unsigned count = 0u;
    const pt_entry *e = lookup(name, &first, &count);
    if (buf == NULL || e == NULL) {
        return RAC_PY_E_NAME;
    }
    if (!isfinite(value)) {
        return RAC_PY_E_VALUE;
    }
    unsigned char *base = (unsigned char *)&((rac_py_state *)buf)->staged + e->offset;
    for (unsigned i = first; i < first + count; ++i) {
        const int st = store(base + (size_t)i * e->elem_size, e, value);
        if (st != 0) {
            return st;
        }
    }
    return 0;
}

int rac_py_get_param(const void *buf, const char *name, double *value)
{
    unsigned first = 0u;
    unsigned count = 0u;
    const pt_entry *e = lookup(name, &first, &count);
    if (buf == NULL || value == NULL || e == NULL) {
        return RAC_PY_E_NAME;
    }
    const unsigned char *base =
        (const unsigned char *)&((const rac_py_state *)buf)->staged + e->offset;
    *value = load(base + (size_t)first * e->elem_size, e);
    return 0;
}

/* --- life cycle ------------------------------------------------------------------------ */

unsigned rac_py_abi_version(void)
{
    return RAC_PY_ABI_VERSION;
}

size_t rac_py_sizeof(void)
{
    return sizeof(rac_py_state);
}

size_t rac_py_alignof(void)
{
    return _Alignof(rac_py_state);
}

size_t rac_py_real_size(void)
{
    return sizeof(rac_real);
}

unsigned rac_py_case_count(void)
{
    return rac_design_count;
}

const char *rac_py_case_name(unsigned i)
{
    return i < rac_design_count ? rac_design_table[i].name : NULL;
}

void rac_py_defaults(void *buf)
{
    if (buf == NULL) {
        return;
    }
    rac_py_state *s = buf;
    memset(s, 0, sizeof *s);
    rac_params_default(&s->staged);
}

int rac_py_check(const void *buf)
{
    return buf == NULL ? (int)RAC_E_ARG : (int)rac_params_check(&((const rac_py_state *)buf)->staged);
}

int rac_py_init(void *buf, const char *case_name)
{
    if (buf == NULL) {
        return RAC_E_ARG;
    }
    rac_py_state *s = buf;
    s->ready = false;
    const rac_design *d = rac_design_find(case_name);
    if (d == NULL) {
        return RAC_PY_E_CASE;
    }
    const rac_status st = rac_init(&s->c, d, &s->staged);
    if (st != RAC_OK) {
        return st;
    }
    s->ready = true;
    s->last_status = RAC_OK;
    s->n_nonfinite = 0u;
    s->n_singular = 0u;
    s->n_other = 0u;
    return RAC_OK;
}

int rac_py_set_database(void *buf)
{
    rac_py_state *s = buf;
    if (s == NULL || !s->ready) {
        return RAC_PY_E_STATE;
    }
    return (int)rac_set_database(&s->c, rac_design_table, (uint16_t)rac_design_count);
}

int rac_py_dims(const void *buf, unsigned *out)
{
    const rac_py_state *s = buf;
    if (s == NULL || out == NULL || !s->ready) {
        return RAC_PY_E_STATE;
    }
    const unsigned p = rac_get_p(&s->c);
    const unsigned q = rac_get_q(&s->c);
    out[0] = p;
    out[1] = RAC_M;
    out[2] = q;
    out[3] = (p + RAC_M) * q;
    return 4;
}

/* --- per sample ---------------------------------------------------------------------- */

int rac_py_step(void *buf, const double *y, double *u_out)
{
    rac_py_state *s = buf;
    if (s == NULL || u_out == NULL || !s->ready) {
        return RAC_PY_E_STATE;
    }
    rac_real yr[RAC_P_MAX];
    rac_real ur[RAC_M];
    const unsigned p = rac_get_p(&s->c);
    for (unsigned i = 0u; i < RAC_P_MAX; ++i) {
        yr[i] = (y != NULL && i < p) ? (rac_real)y[i] : (rac_real)0;
    }
    const rac_status st = rac_step(&s->c, y != NULL ? yr : NULL, ur);
    for (unsigned i = 0u; i < RAC_M; ++i) {
        u_out[i] = (double)ur[i];
    }
    s->last_status = st;
    if (st == RAC_E_NONFINITE) {
        s->n_nonfinite++;
    } else if (st == RAC_E_SINGULAR) {
        s->n_singular++;
    } else if (st != RAC_OK) {
        s->n_other++;
    }
    return st;
}

void rac_py_engage(void *buf, int on)
{
    rac_py_state *s = buf;
    if (s != NULL && s->ready) {
        rac_engage(&s->c, on != 0);
    }
}

void rac_py_fault(void *buf, int on)
{
    rac_py_state *s = buf;
    if (s != NULL && s->ready) {
        rac_fault(&s->c, on != 0);
    }
}

/* mode and id_state are the controller's current ones (rac_get_report: rac_engage and
   rac_fault refresh it at once); report_mode, the same value, stays for the ABI (it was the
   report's copy when that followed only at the next rac_step). */
static const char *const report_names[] = {
    "mode",        "id_state",   "case_id",       "id_error",
    "samples",     "switch_on_sample", "last_status", "n_nonfinite",
    "n_singular",  "n_other_error",    "report_mode", "switch_cause",
    "selected",    "select_residual", "divergences",
    "gate_error",  "gate_refusals",   "gross_trips",      "gate_repicks",
    "pick_source", "pick_residual",   "nearest_case_id",  "runner_up_case_id",
    "runner_up_residual",
};

#define N_REPORT (sizeof report_names / sizeof report_names[0])

const char *rac_py_report_name(unsigned i)
{
    return i < N_REPORT ? report_names[i] : NULL;
}

int rac_py_report(const void *buf, double *out, unsigned n)
{
    const rac_py_state *s = buf;
    if (s == NULL || !s->ready) {
        return RAC_PY_E_STATE;
    }
    const rac_report *r = rac_get_report(&s->c);
    const double v[N_REPORT] = {
        (double)r->mode,     (double)r->id_state,    (double)r->case_id,
        (double)r->id_error, (double)r->samples,     (double)r->switch_on_sample,
        (double)s->last_status, (double)s->n_nonfinite, (double)s->n_singular,
        (double)s->n_other,  (double)r->mode,       (double)r->switch_cause,
        (double)r->selected, (double)r->select_residual, (double)r->divergences,
        (double)r->gate_error, (double)r->gate_refusals, (double)r->gross_trips,
        (double)r->gate_repicks,
        (double)r->pick_source, (double)r->pick_residual, (double)r->nearest_case_id,
        (double)r->runner_up_case_id, (double)r->runner_up_residual,
    };
    for (unsigned i = 0u; out != NULL && i < n && i < N_REPORT; ++i) {
        out[i] = v[i];
    }
    return (int)N_REPORT;
}

int rac_py_theta(const void *buf, double *out, unsigned n)
{
    const rac_py_state *s = buf;
    if (s == NULL || !s->ready) {
        return RAC_PY_E_STATE;
    }
    const unsigned p = rac_get_p(&s->c);
    const unsigned nphi = (p + RAC_M) * rac_get_q(&s->c);
    const rac_real *theta = rac_get_theta(&s->c);
    if (out == NULL || n < p * nphi) {
        return RAC_E_ARG;
    }
    for (unsigned r = 0u; r < p; ++r) {
        for (unsigned i = 0u; i < nphi; ++i) {
            out[r * nphi + i] = (double)theta[(size_t)r * (size_t)RAC_NPHI_MAX + i];
        }
    }
    return (int)(p * nphi);
}

int rac_py_design_matrix(const void *buf, const char *which, double *out, unsigned n)
{
    const rac_py_state *s = buf;
    if (s == NULL || !s->ready) {
        return RAC_PY_E_STATE;
    }
    if (which == NULL) {
        return RAC_PY_E_NAME;
    }
    const rac_design *d = rac_get_design(&s->c);
    const unsigned p = rac_get_p(&s->c);
    const unsigned q = rac_get_q(&s->c);
    const unsigned pq = p * q;
    const unsigned mw = RAC_M * (q - 1u);
    unsigned rows;
    unsigned cols;
    if (strcmp(which, "theta0") == 0) {
        rows = p;
        cols = (p + RAC_M) * q;
    } else if (strcmp(which, "L0") == 0) {
        rows = pq;
        cols = pq;
    } else if (strcmp(which, "K1") == 0) {
        rows = RAC_M;
        cols = pq;
    } else if (strcmp(which, "K2") == 0) {
        rows = RAC_M;
        cols = mw;
    } else {
        return RAC_PY_E_NAME;
    }
    if (out == NULL || n < rows * cols) {
        return RAC_E_ARG;
    }
    for (unsigned r = 0u; r < rows; ++r) {
        for (unsigned j = 0u; j < cols; ++j) {
            double v;
            if (which[0] == 't') {
                v = (double)d->theta0[r][j];
            } else if (which[0] == 'L') {
                v = (double)d->L0[r][j];
            } else if (which[1] == '1') {
                v = (double)d->K1[r][j];
            } else {
                v = (double)d->K2[r][j];
            }
            out[r * cols + j] = v;
        }
    }
    return (int)(rows * cols);
}

/* Column j (oldest first) of the MPE window ring: the layout of rac_mpe.c's win_index. */
static unsigned win_slot(const rac_controller *c, unsigned j)
{
    const unsigned cap = rac_get_params(c)->window;
    return (c->mpe.win_head + cap - c->mpe.win_count + j) % cap;
}

int rac_py_state_vec(const void *buf, const char *which, double *out, unsigned n)
{
    const rac_py_state *s = buf;
    if (s == NULL || !s->ready) {
        return RAC_PY_E_STATE;
    }
    if (which == NULL) {
        return RAC_PY_E_NAME;
    }
    /* the one reader of the core's internal state (its struct fields): a view for the
       Python reference's state-synchronised comparisons, nothing a port needs */
    const rac_controller *c = &s->c;
    const unsigned p = rac_get_p(c);
    const unsigned q = rac_get_q(c);
    const unsigned pq = p * q;
    const unsigned mw = RAC_M * (q - 1u);
    const unsigned nw = c->mpe.win_count;
    double scalar = 0.0;
    const rac_real *vec = NULL;
    unsigned count;
    if (strcmp(which, "Y") == 0) {
        vec = c->Y;
        count = pq;
    } else if (strcmp(which, "Yhat") == 0) {
        vec = c->mmfr.Yhat;
        count = pq;
    } else if (strcmp(which, "W") == 0) {
        vec = c->W;
        count = mw;
    } else if (strcmp(which, "phi_prev") == 0) {
        vec = c->phi_prev;
        count = c->have_phi_prev ? c->mpe.nphi : 0u;
    } else if (strcmp(which, "u_last") == 0) {
        vec = c->u_last;
        count = RAC_M;
    } else if (strcmp(which, "win_phi") == 0) {
        count = nw * c->mpe.nphi;
    } else if (strcmp(which, "win_y") == 0) {
        count = nw * p;
    } else if (strcmp(which, "env_hist") == 0) {
        count = c->env_count;
    } else if (strcmp(which, "logoff_mat") == 0) {
        count = pq * pq; /* block 9's test under way: the matrix after logoff_sq squarings */
    } else {
        count = 1u;
        if (strcmp(which, "engaged") == 0) {
            scalar = c->engaged ? 1.0 : 0.0;
        } else if (strcmp(which, "fault") == 0) {
            scalar = c->fault ? 1.0 : 0.0;
        } else if (strcmp(which, "fade") == 0) {
            scalar = (double)c->fade;
        } else if (strcmp(which, "env") == 0) {
            scalar = (double)c->env_now;
        } else if (strcmp(which, "stable_samples") == 0) {
            scalar = (double)c->stable_samples;
        } else if (strcmp(which, "osc_samples") == 0) {
            scalar = (double)c->osc_samples;
        } else if (strcmp(which, "since_on") == 0) {
            scalar = (double)c->since_on;
        } else if (strcmp(which, "env_ref") == 0) {
            scalar = (double)c->env_ref;
        } else if (strcmp(which, "diverged") == 0) {
            scalar = c->diverged ? 1.0 : 0.0;
        } else if (strcmp(which, "env_on") == 0) {
            scalar = (double)c->env_on;
        } else if (strcmp(which, "gate_scan") == 0) {
            scalar = (double)c->gate_scan;
        } else if (strcmp(which, "gate_best") == 0) {
            scalar = (double)c->gate_best;
        } else if (strcmp(which, "gate_best_error") == 0) {
            scalar = (double)c->gate_best_error;
        } else if (strcmp(which, "act_n") == 0) {
            scalar = (double)c->act_n;
        } else if (strcmp(which, "gate_pending") == 0) {
            scalar = c->gate_pending ? 1.0 : 0.0;

        } else if (strcmp(which, "hist_fill") == 0) {
            scalar = (double)c->hist_fill;
        } else if (strcmp(which, "logoff_sq") == 0) {
            scalar = (double)c->logoff_sq;
        } else if (strcmp(which, "mpe_pending") == 0) {
            scalar = c->mpe.pending ? 1.0 : 0.0;
        } else {
            return RAC_PY_E_NAME;
        }
    }
    if (out == NULL) {
        return (int)count;
    }
    if (n < count) {
        return RAC_E_ARG;
    }
    if (strcmp(which, "win_phi") == 0) {
        for (unsigned j = 0u; j < nw; ++j) {
            for (unsigned i = 0u; i < c->mpe.nphi; ++i) {
                out[j * c->mpe.nphi + i] = (double)c->mpe.win_phi[win_slot(c, j)][i];
            }
        }
    } else if (strcmp(which, "win_y") == 0) {
        for (unsigned j = 0u; j < nw; ++j) {
            for (unsigned i = 0u; i < p; ++i) {
                out[j * p + i] = (double)c->mpe.win_y[win_slot(c, j)][i];
            }
        }
    } else if (strcmp(which, "logoff_mat") == 0) {
        for (unsigned i = 0u; i < pq; ++i) {
            for (unsigned j = 0u; j < pq; ++j) {
                out[i * pq + j] = (double)c->work_m[0][i][j];
            }
        }
    } else if (strcmp(which, "env_hist") == 0) {
        /* oldest first: the ring layout of rac_controller.c's track_envelope */
        for (unsigned j = 0u; j < count; ++j) {
            out[j] = (double)c->env_hist[(c->env_head + RAC_ENV_HIST - count + j) % RAC_ENV_HIST];
        }
    } else if (vec != NULL) {
        for (unsigned i = 0u; i < count; ++i) {
            out[i] = (double)vec[i];
        }
    } else {
        out[0] = scalar;
    }
    return (int)count;
}
