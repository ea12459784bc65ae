/*
 * rac_controller.h - the on-line RAC controller (report Figure 1.5, blocks 6-9):
 * modal parameter estimation (MPE, eqs 2.30-2.34), modified model-following
 * reconfigurable control (MMFR, eqs 2.16-2.29), switch-on (block 8) and log-off (block 9).
 *
 * Caller-owned state, no heap, no globals: the caller allocates rac_controller and
 * calls rac_step() once per 80 Hz sample. Every function returns a rac_status.
 * Complexity of rac_step: O(p*nphi*s) for the MPE update plus O(nphi^3) for its solve
 * (nphi = (p+m)q <= RAC_NPHI_MAX), bounded at compile time; with block 5 on
 * (rac_set_database) plus O(N) for the short-time Fourier window and, once per switch-on,
 * O(RAC_DESIGN_MAX) for the selection.
 */
#ifndef RAC_CONTROLLER_H
#define RAC_CONTROLLER_H

#include "rac/rac_stfa.h"
#include "rac/rac_types.h"

/* Largest number of designs block 5 chooses among (rac_set_database). */
#define RAC_DESIGN_MAX 16u
/* Block 5's signature weights (rac_select; docs/block5_stfa.md, the "estimation" set):
   per Hz of frequency and per unit of normalised magnitude, 1 / the estimation error. */
#define RAC_SELECT_W_FREQ ((rac_real)500.0)
#define RAC_SELECT_W_MAG ((rac_real)1000.0)

/* Offline design data of one database case (generated table, see rac_design_table.h). */
typedef struct {
    uint8_t case_id;
    const char *name;
    uint8_t p;                                 /* outputs used */
    uint8_t q;                                 /* I/O history length */
    rac_real theta0[RAC_P_MAX][RAC_NPHI_MAX];  /* [alpha0, CB0, -alpha0 P0] (eq 2.30) */
    rac_real L0[RAC_P_MAX * RAC_Q_MAX][RAC_P_MAX * RAC_Q_MAX]; /* estimator gain (eq 2.21) */
    rac_real K1[RAC_M][RAC_P_MAX * RAC_Q_MAX]; /* LQR on eq 2.17: u* = -K1 Y - K2 W */
    rac_real K2[RAC_M][RAC_M * (RAC_Q_MAX - 1u)];
    rac_real y_scale[RAC_P_MAX];               /* engineering units per normalised unit */
    rac_real u_scale[RAC_M];                   /* degrees per normalised unit */
    /* block 5: [f Hz, m_1 .. m_p] of the critical mode at the wing tips (p = 2 entries of
       m, unit norm), from rac/stfa_reference.py case_signature */
    rac_real signature[RAC_SIG_MAX];
} rac_design;

/* Tunable parameters (the MAVLink parameter table maps onto these). Grouped by type (the
   reals, then the integers, then the flags: padding), each group in the blocks' order. */
typedef struct {
    rac_real kappa;            /* MPE step size, 0 < kappa < 1 (eq 2.34) */
    rac_real mpe_lambda;       /* guard: Tikhonov regularisation of Phi Phi^T (0 = report's plain form) */
    rac_real q_weight;         /* Q = q_weight * I (eq 2.27) */
    rac_real r_weight;         /* R = r_weight * I (eq 2.27) */
    rac_real switch_on_g;      /* block 8, impact: |tip accel| threshold, g */
    rac_real osc_g;            /* block 8, oscillation: envelope floor, g (above the noise) */
    rac_real growth_ratio;     /* block 8, growing: envelope grew by this factor ... */
    rac_real growth_window_s;  /* ... over this time (+ 0.25 s <= RAC_ENV_HIST * dt) */
    rac_real osc_hold_s;       /* block 8, sustained: envelope above osc_g for this time */
    rac_real logoff_g;         /* block 9: envelope below which the plant counts as stable, g */
    rac_real logoff_time_s;    /* block 9: time the envelope must stay below logoff_g */
    rac_real u_limit_deg[RAC_M]; /* command saturation, degrees about trim */
    rac_real dt;               /* sample time, s (1/80) */
    rac_real theta_trust;      /* relative trust radius for the bounded adaptation */
    rac_real fade_time_s;      /* commands fade to neutral in this time on a fault */
    rac_real diverge_ratio;    /* guard_divergence: when the envelope exceeds this times its
                                  peak ... */
    rac_real diverge_grace_s;  /* ... over the first diverge_grace_s after switch-on */
    rac_real select_threshold; /* block 5: no match above this weighted residual */
    rac_real gate_max_error;   /* guard_model_gate: the design must predict the open-loop
                                  window to this one-step error (0 < e <= 1), or nothing is
                                  commanded: log-off latched as after a divergence */
    rac_real gross_ratio;      /* guard_gross: log off when the envelope exceeds this times its
                                  level when the loop began acting (no grace: diverge_ratio's
                                  grace lets a blow-up raise its own reference) */
    rac_real soft_start_from;  /* soft start: its first scale, 0 <= from <= 1 */
    rac_real gate_pick_margin; /* gate_pick_best: the best predictor flies only if its error
                                  is at most this times the runner-up's (0: no such test;
                                  0 <= margin <= 1) */
    rac_real gate_pick_error; /* gate_pick_best: ... and at most this (0: gate_max_error;
                                  0 <= e <= 1) */
    uint16_t window;           /* MPE data window s, <= RAC_S_MAX */
    uint16_t stfa_window;      /* block 5: short-time Fourier window N, samples */
    uint16_t select_min_samples; /* block 5: picks once the window holds this many */
    uint16_t gate_min_samples; /* guard_model_gate: checks once the window holds this many
                                  samples (or is full) */
    uint16_t soft_start_n;     /* soft start: the first commands after a switch-on scaled by
                                  soft_start_from + (1 - soft_start_from) k / soft_start_n,
                                  k = 0 .. soft_start_n - 1 (0: off) */
    uint16_t gate_pick_best;   /* guard_model_gate: pick the design by its prediction of the
                                  open-loop window: the table's best predictor flies (if it
                                  passes gate_pick_error and gate_pick_margin), 1 when
                                  block 5 matched nothing or its pick fails the gate, 2 at
                                  every switch-on (0: off; needs a table) */
    bool guard_regularise;     /* use mpe_lambda */
    bool mpe_qr;               /* MPE solve by Givens QR on the window (rac_qr_*), not by
                                  Cholesky on Phi Phi^T: rounding sees cond(Phi), not its
                                  square; about 8x the flops (off by default) */
    bool guard_bound_adaptation; /* clip theta to a trust region around theta0 */
    bool guard_input_reference; /* weight u - u* instead of u in eq 2.27 (see rac_mmfr.h) */
    bool guard_divergence;     /* closed-loop divergence: log off, latched until re-engage */
    bool guard_model_gate;     /* at a switch-on (but a hit on a quiet wing) the design must
                                  predict the open-loop window (the MPE's, before any
                                  command): gate_max_error, gate_min_samples */
    bool gate_repick;          /* ... and a design that fails it is replaced by the table's
                                  best predictor of the window, if that one passes */
    bool gate_need_pick;       /* ... and with a table, a design block 5 did not pick for
                                  this wing (no signature match) fails it */
    bool guard_gross;          /* gross divergence: gross_ratio */
} rac_params;

typedef struct {
    rac_mode mode;
    rac_id_state id_state;
    uint8_t case_id;
    rac_real id_error;         /* relative one-step prediction error over the window */
    uint32_t samples;          /* samples processed */
    uint32_t switch_on_sample; /* samples count at switch-on (0 if never) */
    rac_switch_cause switch_cause; /* why block 8 switched on last */
    int16_t selected;          /* block 5: database index picked at the last switch-on,
                                  RAC_SELECT_NO_MATCH for none (or no database, or not yet) */
    rac_real select_residual;  /* the weighted signature residual of the design nearest the
                                  signature (nearest_case_id), picked or not (0 if none) */
    uint32_t divergences;      /* closed-loop divergences detected (guard_divergence,
                                  guard_gross) */
    rac_real gate_error;       /* the model gate's one-step error of the design's theta0 over
                                  the open-loop window at the last switch-on (0: none yet) */
    uint32_t gate_refusals;    /* switch-ons the model gate refused (guard_model_gate) */
    uint32_t gross_trips;      /* of the divergences, those of guard_gross */
    uint32_t gate_repicks;     /* switch-ons the gate gave another design (gate_repick) */
    /* Block 5's result at the last switch-on, reset there (how far the wing is from the
       database, and what was flown on it): residuals are rac_select's weighted signature
       distances, -1 where there is none (no database, no signature yet) */
    rac_real pick_residual;    /* of the design in use (case_id) */
    rac_real runner_up_residual; /* of the second nearest design */
    rac_pick_source pick_source; /* how the design in use was chosen */
    uint8_t nearest_case_id;   /* the design nearest the signature, whatever select_threshold
                                  (its residual: select_residual); 0: none */
    uint8_t runner_up_case_id; /* the second nearest; 0: none (a table of one design) */
} rac_report;

/*
 * Block 6's state (modal parameter estimation; its functions and their contract are
 * src/core/rac_mpe.h, the derivation docs/mpe.md): the identified model theta, the data
 * window with its running sums, an update under way and its work buffers. Part of
 * rac_controller (caller-owned, no heap); the controller passes it with its inputs
 * (rac_params, the design, the regressor) and reads theta and id_error back.
 * The small fields come first, so that the functions reach them at small offsets from the
 * struct's address (on the Cortex-M7 the far ones cost a second base register inside the
 * update's loops, about 560 instructions per rac_mpe_begin: docs/firmware.md); then the rac_real
 * fields. Padding: 5 bytes after the head in double, 1 in single precision.
 */
typedef struct {
    uint16_t p, nphi;                        /* outputs, regressor length (p + m) q */
    uint16_t win_head, win_count;
    uint16_t acc_count;                      /* columns in acc_g / acc_sy */
    bool pending;                            /* rac_mpe_begin done, rac_mpe_finish next */
    rac_real theta[RAC_P_MAX][RAC_NPHI_MAX]; /* [alpha | CB | -alpha P] (eq 2.30) */
    /* The window: regressors and targets, ring buffer of s columns. */
    rac_real win_phi[RAC_S_MAX][RAC_NPHI_MAX];
    rac_real win_y[RAC_S_MAX][RAC_P_MAX];
    /* Its running sums (rac_mpe_push): G = sum phi phi^T (packed lower triangle),
       Sy = sum phi y^T; and the accumulator that rebuilds them from scratch every s columns. */
    rac_real g[RAC_TRI_MAX];
    rac_real sy[RAC_NPHI_MAX][RAC_P_MAX];
    rac_real acc_g[RAC_TRI_MAX];
    rac_real acc_sy[RAC_NPHI_MAX][RAC_P_MAX];
    rac_real yy, acc_yy;                     /* sum |y|^2 over the window / the accumulator */
    /* An update under way (rac_mpe_begin -> rac_mpe_finish on the next step): the sums it
       works on, lam, G's diagonal, G theta^T. */
    rac_real snap_sy[RAC_NPHI_MAX][RAC_P_MAX];
    rac_real snap_yy, snap_lam;
    rac_real work_diag[RAC_NPHI_MAX];
    rac_real work_gt[RAC_NPHI_MAX][RAC_P_MAX];
    /* Work buffers of the solves (no stack arrays, no heap). */
    rac_real work_g[RAC_NPHI_MAX][RAC_NPHI_MAX];
    rac_real work_x[RAC_NPHI_MAX][RAC_P_MAX];
    rac_real work_row[RAC_NPHI_MAX];         /* one row of the QR solve (prm.mpe_qr) */
    rac_real id_error;                       /* relative one-step error after the last update */
} rac_mpe_state;

/*
 * Block 7's state (modified model-following control and its estimator, eq 2.19; functions
 * in src/core/rac_mmfr.h): the estimated output history. The law's other inputs (the design,
 * rac_params, block 6's theta, the controller's histories Y and W) are passed to it.
 */
typedef struct {
    rac_real Yhat[RAC_P_MAX * RAC_Q_MAX];    /* estimator state (eq 2.19), newest first */
} rac_mmfr_state;

/* The whole controller state, owned by the caller; its fields are the core's (a port reads
   them through the functions below). Grouped by size (largest first), the blocks' own
   structs (rac_mmfr_state, rac_stfa, rac_mpe_state) among the rac_real fields: what padding
   remains is inside those (rac_mpe_state's head, rac_stfa's) and at the end (3 bytes). */
typedef struct {
    const rac_design *design;
    const rac_design *table;                /* block 5 (rac_set_database), or NULL */
    rac_params prm;
    rac_mmfr_state mmfr;                    /* block 7 */
    rac_real Y[RAC_P_MAX * RAC_Q_MAX];      /* output history, newest first */
    rac_real W[RAC_M * (RAC_Q_MAX - 1u)];   /* input history u_{k-1}..u_{k-q+1} */
    rac_real phi_prev[RAC_NPHI_MAX];        /* phi_{k-1}, pairs with y_k (block 6's input) */
    rac_real env_now;                       /* decaying peak of |wing-tip accel| (blocks 8, 9) */
    rac_real env_hist[RAC_ENV_HIST];        /* max |wing-tip accel| of the last samples */
    rac_real fade;                          /* 1 -> 0 command fade when faulted / disengaged */
    rac_real u_last[RAC_M];                 /* last command sent (faded from on a fault) */
    rac_real env_ref;                       /* envelope peak over the grace after switch-on */
    rac_real env_on;                        /* envelope when the loop began acting (guard_gross) */
    rac_real gate_best_error;               /* the gate's re-pick: the best error so far ... */
    rac_real gate_second_error;             /* ... the runner-up's (gate_pick_best) */
    rac_real pick_sig[RAC_SIG_MAX];         /* block 5's signature at the last pick: the
                                               distance of a design the gate picks later */
    /* Block 9's work buffers (no stack arrays, no heap). */
    rac_real work_m[2][RAC_P_MAX * RAC_Q_MAX][RAC_P_MAX * RAC_Q_MAX];
    /* Block 5: the signatures of the designs it may pick, its short-time Fourier state. */
    rac_real sel_sig[RAC_DESIGN_MAX][RAC_SIG_MAX];
    rac_stfa stfa;
    rac_mpe_state mpe;                      /* block 6 */
    rac_report rep;
    uint32_t osc_samples;                   /* consecutive samples with env_now > osc_g */
    uint32_t stable_samples;                /* consecutive samples with env_now < logoff_g */
    uint32_t since_on;                      /* samples since the last switch-on */
    rac_mode mode;
    rac_id_state id_state;
    uint16_t env_head, env_count;
    uint16_t n_table;
    uint16_t n_sel;                         /* designs with this controller's p and q */
    uint16_t sel_index[RAC_DESIGN_MAX];     /* block 5 row -> index into table */
    uint8_t p, q;
    uint8_t hist_fill;                      /* samples in Y since the last reset (<= q) */
    uint8_t logoff_sq;                      /* block 9: squarings done of the test under way */
    uint16_t act_n;                         /* commands sent since the switch-on (soft start;
                                               counts to soft_start_n) */
    uint16_t gate_scan;                     /* ... 1 + the block 5 row it checks next (0: none) */
    int16_t gate_best;                      /* ... and the row that has it (-1: none) */
    bool engaged;                           /* pilot engage (MAVLink) */
    bool have_phi_prev;                     /* phi_prev holds q samples of history */
    bool fault;
    bool select_pending;                    /* switched on, case not picked yet */
    bool pick_sig_ok;                       /* pick_sig holds this switch-on's signature */
    bool gate_pending;                      /* switched on, the model gate not passed yet:
                                               commands held, no MPE update */
    bool diverged;                          /* guard_divergence fired: no switch-on until
                                               the pilot engages again */
} rac_controller;

/* Default parameters for the report's form with the standard guards on. */
void rac_params_default(rac_params *prm);
/* Validate params: every value in range; RAC_E_RANGE names nothing, caller logs field. */
rac_status rac_params_check(const rac_params *prm);

rac_status rac_init(rac_controller *c, const rac_design *design, const rac_params *prm);
/*
 * Block 5: let the controller pick its initial model from `table` (n designs, the generated
 * design table) by the wing-tip signature, instead of the design given to rac_init. From
 * now on the wing-tip samples feed a short-time Fourier analysis (rac_stfa.h); at each
 * switch-on, once its window holds prm.select_min_samples samples (at once when the
 * oscillation grew in view, up to that many samples later after an impact), the least-
 * norm match among the designs with the same p selects the design: theta restarts from its
 * theta0 and the estimator from the measured history. No match (residual above
 * prm.select_threshold) keeps the design in use. Call after rac_init. RAC_E_ARG: null,
 * n = 0 or > RAC_DESIGN_MAX, no design with this p. Cost O(n).
 */
rac_status rac_set_database(rac_controller *c, const rac_design *table, uint16_t n);
/*
 * New parameters at run time (the port's parameter protocol decides when: see
 * docs/linux_port.md). Checked as a whole (rac_params_check: RAC_E_RANGE, nothing changed);
 * dt cannot change (RAC_E_RANGE). A new MPE window size restarts the MPE window (and drops an
 * update under way), a new stfa_window restarts block 5's Fourier window; every other value
 * is in force from the next step. O(1), plus O(nphi^2) for a window restart.
 */
rac_status rac_set_params(rac_controller *c, const rac_params *prm);
/* Pilot engage (true: arm, switch-on logic active; clears a divergence latch) or
   disengage (false: commands neutral). */
void rac_engage(rac_controller *c, bool engage);
/*
 * One control step. y: p sensor values in engineering units (g for the wing tips, deg for
 * the fuselage). u_deg: m surface commands in degrees about trim (neutral 0 when not active).
 * u_deg is written and safe to send whatever the status, except RAC_E_ARG (null pointers):
 * RAC_E_NONFINITE (y not finite): the last command faded, the state untouched;
 * RAC_E_SINGULAR (the MPE solve rejected): the update skipped, theta kept, the command the
 * normal one; an MMFR failure: neutral, theta back to the database model (divergence guard).
 */
rac_status rac_step(rac_controller *c, const rac_real *y, rac_real *u_deg);
/* Freeze adaptation and fade to neutral (input fault); cleared by rac_fault(c, false). */
void rac_fault(rac_controller *c, bool active);
/* The report of the controller's state: current after every call above (rac_step,
   rac_engage, rac_fault, rac_set_database, rac_init), never one step behind. */
const rac_report *rac_get_report(const rac_controller *c);
/* The parameters in force (rac_init, rac_set_params), for a port that compares or edits
   them: a changed copy goes back through rac_set_params. */
const rac_params *rac_get_params(const rac_controller *c);
/* The design's dimensions: p sensors used (y[0..p-1] of rac_step) and the I/O history
   length q; 0 for a controller without a design (zeroed, before rac_init). */
uint8_t rac_get_p(const rac_controller *c);
uint8_t rac_get_q(const rac_controller *c);
/* The design in use: rac_init's, or block 5's pick since a switch-on. */
const rac_design *rac_get_design(const rac_controller *c);
/* Block 6's identified model theta = [alpha | CB | -alpha P]: rac_get_p(c) rows of
   (p + m) q values, row stride RAC_NPHI_MAX. */
const rac_real *rac_get_theta(const rac_controller *c);

#endif
