/*
 * rac_py.h - a flat C ABI over the RAC core for rac/binding.py (ctypes).
 *
 * Why a shim: rac_controller and rac_params change as the core grows, so Python must not
 * mirror their layout. Everything here is plain scalars, double arrays and strings; the
 * controller lives in an opaque caller-owned buffer of rac_py_sizeof() bytes aligned to
 * rac_py_alignof(). Values cross the ABI as double whatever rac_real is (RAC_USE_FLOAT).
 *
 * Call order:
 *   rac_py_defaults(buf)                  zero the state, stage rac_params_default()
 *   rac_py_set_param(buf, name, value)*   change staged parameters by rac_params field name
 *   rac_py_init(buf, case_name)           rac_init() with the staged parameters
 *   rac_py_engage / rac_py_step / rac_py_fault / rac_py_report / rac_py_theta ...
 *
 * Status codes: the core's rac_status (0 ok, negative error) plus the RAC_PY_E_* below.
 * Adding a rac_params field: one line in the table in rac_py.c.
 */
#ifndef RAC_PY_H
#define RAC_PY_H

#include <stddef.h>

#define RAC_PY_ABI_VERSION 1

#define RAC_PY_E_NAME (-10)  /* no parameter of that name, or index out of range */
#define RAC_PY_E_VALUE (-11) /* not a value of the parameter's type (integer, 0/1, finite) */
#define RAC_PY_E_CASE (-12)  /* no design of that case name in rac_design_table */
#define RAC_PY_E_STATE (-13) /* rac_py_init has not succeeded on this buffer */

unsigned rac_py_abi_version(void);
size_t rac_py_sizeof(void);
size_t rac_py_alignof(void);
/* sizeof(rac_real): 8 (double) unless built with RAC_USE_FLOAT (4). */
size_t rac_py_real_size(void);

/* Design table: count and names (NULL past the end). */
unsigned rac_py_case_count(void);
const char *rac_py_case_name(unsigned i);

/*
 * Parameters, by rac_params field name. Array fields take an index: "u_limit_deg[2]";
 * the bare name "u_limit_deg" sets every element. Booleans are 0 or 1, integers whole.
 * Range checks are rac_params_check()'s (rac_py_check, rac_py_init).
 */
unsigned rac_py_param_count(void);
const char *rac_py_param_name(unsigned i); /* NULL past the end */
unsigned rac_py_param_len(unsigned i);     /* 1, or the element count of an array field */
int rac_py_set_param(void *buf, const char *name, double value);
int rac_py_get_param(const void *buf, const char *name, double *value);

void rac_py_defaults(void *buf);
/* rac_params_check() of the staged parameters. */
int rac_py_check(const void *buf);
/* rac_init() on the design of case_name with the staged parameters. */
int rac_py_init(void *buf, const char *case_name);

/* out[0..3] = p, m, q, nphi of the initialised controller; returns 4 or RAC_PY_E_STATE. */
int rac_py_dims(const void *buf, unsigned *out);
/* Block 5 over the whole generated design table (rac_set_database); a rac_status. */
int rac_py_set_database(void *buf);

/* y: p values (engineering units), u_out: m values (deg). Returns rac_step's status. */
int rac_py_step(void *buf, const double *y, double *u_out);
void rac_py_engage(void *buf, int on);
void rac_py_fault(void *buf, int on);

/*
 * Report: mode, id_state (the controller's current ones), case_id, id_error, samples,
 * switch_on_sample (rac_report), then the shim's counters: last_status, n_nonfinite,
 * n_singular, n_other_error (rac_step returns other than RAC_OK), then report_mode
 * (rac_report's mode: the same value as mode, since rac_engage and rac_fault refresh the
 * report at once; kept for the ABI) and switch_cause (rac_report: why block 8 switched on
 * last).
 * Writes min(n, count) values, returns count (or RAC_PY_E_STATE). rac_py_report_name(i)
 * names field i (NULL past the end).
 */
int rac_py_report(const void *buf, double *out, unsigned n);
const char *rac_py_report_name(unsigned i);

/* The current theta, p x nphi row-major. Returns p*nphi; RAC_E_ARG if n is smaller. */
int rac_py_theta(const void *buf, double *out, unsigned n);

/*
 * The design the controller was initialised with, row-major, unpadded: "theta0" (p x nphi),
 * "L0" (pq x pq), "K1" (m x pq), "K2" (m x m(q-1)). Returns the element count; RAC_E_ARG if
 * n is smaller, RAC_PY_E_NAME for another name.
 */
int rac_py_design_matrix(const void *buf, const char *which, double *out, unsigned n);

/*
 * Read-only view of internal state, for state-synchronised comparisons with the Python
 * reference: "Y", "Yhat" (pq), "W" (m(q-1)), "phi_prev" (nphi, or empty before the first
 * regressor), "win_phi" (count x nphi) and "win_y" (count x p), the MPE window oldest
 * column first, "u_last" (m), "env_hist" (block 8's per-sample wing-tip peaks, oldest
 * first), "logoff_mat" (pq x pq: block 9's test under way), and the scalars "engaged",
 * "fault", "fade", "env", "stable_samples", "osc_samples", "since_on", "env_ref",
 * "diverged", "env_on", "gate_pending", "gate_scan", "gate_best", "gate_best_error", "act_n",
 * "hist_fill", "logoff_sq", "mpe_pending". Returns the element count (with out == NULL: the count only); RAC_E_ARG if n is smaller, RAC_PY_E_NAME
 * for another name.
 */
int rac_py_state_vec(const void *buf, const char *which, double *out, unsigned n);

#endif
