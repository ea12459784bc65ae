/*
 * rac_controller.c - the mode state machine and the per-sample step (blocks 6-9).
 *
 * Modes: OFF (not engaged) -> ARMED (engaged, block 8 watching) -> IDENTIFYING (switched
 * on; MMFR acts on the database model while MPE refines it) -> ACTIVE (MPE one-step error
 * below 5 %) -> LOGGED_OFF (block 9: stable for logoff_time_s and the identified open loop
 * is stable; block 8 may switch on again). FAULT: input fault, adaptation frozen and the
 * last command faded to neutral over fade_time_s.
 * Do-no-harm guards (docs/controller_design.md, "Doing no harm"): after a switch-on (but a
 * hit on a quiet wing) the model gate holds every command until the design in use has
 * predicted the open-loop window, and refuses (LOGGED_OFF, id REFUSED, latched) a design
 * that does not; the soft start scales the first commands; the divergence and gross guards
 * log off (faded, latched) a loop that makes the wing worse. The latch is cleared by the
 * pilot (rac_engage).
 */
#include "rac/rac_controller.h"

#include <math.h>
#include <stddef.h>

#include "rac_linalg.h"
#include "rac_mmfr.h"
#include "rac_mpe.h"

#define RAC_ID_CONVERGED_ERR ((rac_real)0.05)
#define RAC_LOGOFF_SQUARINGS 6u /* block 9: (J_p + I_p alpha)^(2^6) */
#define RAC_PEAK_WINDOW_S ((rac_real)0.25) /* block 8's peak windows for the growth test */
/* Block 5: noise variance of the wing-tip accelerometers, subtracted in the frequency
   regression: 0.003 g white noise and the 0.001 g quantum of the DBC (uniform, q^2/12). */
#define RAC_TIP_NOISE_VAR ((rac_real)(0.003 * 0.003 + 0.001 * 0.001 / 12.0))
#define RAC_TIP_P 2u /* block 5 looks at the two wing-tip channels (y[0], y[1]) */
/* guard_gross after an impact: its reference is the envelope's peak over this time, the
   hit's own transient (damage_midflight: 2.3 g on the switch-on sample, 16 g 4 samples
   later, with the loop acting). */
#define RAC_IMPACT_SETTLE_S ((rac_real)0.1)

void rac_params_default(rac_params *prm)
{
    prm->kappa = (rac_real)0.3;
    prm->window = 32u;
    prm->mpe_lambda = (rac_real)1000.0; /* strong pull to theta0: docs/mpe.md */
    prm->q_weight = (rac_real)1.0;
    prm->r_weight = (rac_real)1.0;   /* tuned on the pipeline's lco_case1: rac/design.py */
    prm->switch_on_g = (rac_real)1.5;
    prm->osc_g = (rac_real)0.2;
    prm->growth_ratio = (rac_real)1.2;
    prm->growth_window_s = (rac_real)0.5;
    prm->osc_hold_s = (rac_real)1.0;
    prm->logoff_g = (rac_real)0.05;
    prm->logoff_time_s = (rac_real)2.0;
    prm->u_limit_deg[0] = (rac_real)25.0;
    prm->u_limit_deg[1] = (rac_real)20.0;
    prm->u_limit_deg[2] = (rac_real)10.0;
    prm->u_limit_deg[3] = (rac_real)10.0;
    prm->dt = (rac_real)(1.0 / 80.0);
    prm->guard_regularise = true;
    prm->guard_bound_adaptation = true;
    prm->theta_trust = (rac_real)0.2;
    prm->guard_input_reference = true; /* the gains are designed for it: rac/design_lq.py */
    prm->fade_time_s = (rac_real)0.25;
    /* A loop that makes the wing worse than it found it (an actuator stuck, a model far off)
       must hand back rather than drive it: twice the envelope peak of the first 0.5 s after
       switch-on (which holds an impact's own transient and the switch-on overshoot, 1.35x on
       lco_case1) is well above anything a working loop reaches (scenarios/faults/). */
    prm->guard_divergence = true;
    prm->mpe_qr = false;
    prm->diverge_ratio = (rac_real)2.0;
    prm->diverge_grace_s = (rac_real)0.5;
    prm->stfa_window = 40u;            /* the report's N = 40 at 80 Hz */
    /* 0.2 s: after an impact the controller suppresses a damage case in about 0.5 s, by when
       a full window holds a controlled response; the pick is stable after 6-12 samples of
       the growing mode (docs/block5_stfa.md) */
    prm->select_min_samples = 16u;
    prm->select_threshold = (rac_real)10.0;
    /* Measured on the 207 dispersed wings of docs/campaigns.md: a design of the wing's own
       family predicts its open-loop window to 1-7 %, the designs that made wings worse to
       13.5-48 %; 16 samples (0.2 s) is block 5's own minimum. */
    prm->guard_model_gate = true;
    prm->gate_max_error = (rac_real)0.10;
    prm->gate_min_samples = 16u;
    /* 3x: 2x (diverge_ratio without its grace) trips on the switch-on transients of nominal
       lco_case3 and of lco_case1-like wings, which then suppress. */
    prm->guard_gross = true;
    prm->gross_ratio = (rac_real)3.0;
    /* Off: measured on the dispersed wings, the best open-loop predictor's law made 48 of
       137 wings worse than open loop (2 without it), although it suppressed 30 within budget
       (14 without): open-loop data say nothing of the control path (docs/controller_design.md) */
    prm->gate_repick = false;
    /* Measured on the 207 dispersed wings (tools/offline_campaign.py): the table's first
       design, flown on a wing block 5 matched to nothing, passed the gate on about 30 and
       made 3 of them worse than open loop (up to 5.9x); refusing it makes none worse, at the
       price of the 27 damage wings it happened to suppress (docs/controller_design.md) */
    prm->gate_need_pick = true;
    /* Half, then 5/8, 3/4, 7/8 of the law's first four commands: the switch-on kick is the
       law building a 4-7 degree pulse over its first 0.1 s, which the wing answers 0.2-0.3 s
       later with a +2 g swing (nominal lco_case1 1.13x, lco_case5 1.17x its open-loop peak);
       halving the first commands keeps the pulse from forming. Longer ramps (0.1 s and more)
       put lco_case5 over its 1.0 s budget (docs/controller_design.md). */
    prm->soft_start_n = 4u;
    prm->soft_start_from = (rac_real)0.5;
    /* Measured on the 207 dispersed wings (tools/offline_campaign.py, docs/controller_design.md
       "Settings compared offline"): where block 5 matches nothing, the table's best predictor
       of the open-loop window, if it predicts to 5 % and to at most 0.3 times the runner-up's
       error, suppressed 10 more wings within budget (39 -> 49) and made none worse than open
       loop; with no margin it made 53 worse (the law of a design that predicts the open loop
       need not hold the wing), with 0.5 or a 10 % error 1-2 (up to 5.3x). The margin and the
       5 % are fitted on those wings. Block 5's pick, where it matches, is kept (2 would look
       at every switch-on). */
    prm->gate_pick_best = 1u;
    prm->gate_pick_margin = (rac_real)0.3;
    prm->gate_pick_error = (rac_real)0.05;
}

rac_status rac_params_check(const rac_params *prm)
{
    if (prm == NULL) {
        return RAC_E_ARG;
    }
    const bool ok = prm->kappa > (rac_real)0 && prm->kappa < (rac_real)1 && prm->window >= 4u &&
                    prm->window <= RAC_S_MAX && prm->mpe_lambda >= (rac_real)0 &&
                    prm->q_weight > (rac_real)0 && prm->r_weight > (rac_real)0 &&
                    prm->switch_on_g > (rac_real)0 && prm->logoff_g >= (rac_real)0 &&
                    prm->logoff_time_s > (rac_real)0 && prm->dt > (rac_real)0 &&
                    prm->dt < (rac_real)1 && prm->theta_trust > (rac_real)0 &&
                    prm->fade_time_s > (rac_real)0 && prm->osc_g > (rac_real)0 &&
                    prm->osc_g <= prm->switch_on_g && prm->growth_ratio > (rac_real)1 &&
                    prm->growth_window_s >= prm->dt &&
                    prm->growth_window_s + RAC_PEAK_WINDOW_S <=
                        (rac_real)RAC_ENV_HIST * prm->dt &&
                    prm->osc_hold_s > (rac_real)0 && prm->stfa_window >= 3u &&
                    prm->stfa_window <= RAC_STFA_N_MAX && prm->select_threshold >= (rac_real)0 &&
                    prm->select_min_samples >= 4u &&
                    prm->select_min_samples <= prm->stfa_window &&
                    prm->diverge_ratio > (rac_real)1 && prm->diverge_grace_s >= (rac_real)0 &&
                    prm->gate_max_error > (rac_real)0 && prm->gate_max_error <= (rac_real)1 &&
                    prm->gate_min_samples >= 4u && prm->gate_min_samples <= RAC_S_MAX &&
                    prm->gross_ratio > (rac_real)1 && prm->soft_start_n <= 80u &&
                    prm->soft_start_from >= (rac_real)0 && prm->soft_start_from <= (rac_real)1 &&
                    prm->gate_pick_best <= 2u && prm->gate_pick_margin >= (rac_real)0 &&
                    prm->gate_pick_margin <= (rac_real)1 &&
                    prm->gate_pick_error >= (rac_real)0 &&
                    prm->gate_pick_error <= (rac_real)1;
    if (!ok) {
        return RAC_E_RANGE;
    }
    for (uint16_t i = 0u; i < RAC_M; ++i) {
        if (!(prm->u_limit_deg[i] > (rac_real)0 && prm->u_limit_deg[i] <= (rac_real)30)) {
            return RAC_E_RANGE;
        }
    }
    return RAC_OK;
}

static void reset_histories(rac_controller *c)
{
    for (uint16_t i = 0u; i < RAC_P_MAX * RAC_Q_MAX; ++i) {
        c->Y[i] = (rac_real)0;
    }
    rac_mmfr_reset(&c->mmfr); /* Yhat */
    for (uint16_t i = 0u; i < (uint16_t)(RAC_M * (RAC_Q_MAX - 1u)); ++i) {
        c->W[i] = (rac_real)0;
    }
    for (uint16_t i = 0u; i < RAC_M; ++i) {
        c->u_last[i] = (rac_real)0;
    }
    rac_mpe_reset(&c->mpe); /* the window and its running sums, no update under way */
    c->have_phi_prev = false;
    c->hist_fill = 0u;
    c->env_now = (rac_real)0;
    c->env_head = 0u;
    c->env_count = 0u;
    c->osc_samples = 0u;
}

/* Block 5's result forgotten (at rac_init and at each switch-on: a report never shows the
   last switch-on's pick as this one's). */
static void clear_pick(rac_controller *c)
{
    c->rep.selected = RAC_SELECT_NO_MATCH;
    c->rep.select_residual = (rac_real)0;
    c->rep.pick_source = RAC_PICK_NONE;
    c->rep.pick_residual = (rac_real)-1;
    c->rep.runner_up_residual = (rac_real)-1;
    c->rep.nearest_case_id = 0u;
    c->rep.runner_up_case_id = 0u;
    c->pick_sig_ok = false;
}

rac_status rac_init(rac_controller *c, const rac_design *design, const rac_params *prm)
{
    if (c == NULL || design == NULL || prm == NULL) {
        return RAC_E_ARG;
    }
    if (design->p == 0u || design->p > RAC_P_MAX || design->q < 2u || design->q > RAC_Q_MAX) {
        return RAC_E_ARG;
    }
    const rac_status st = rac_params_check(prm);
    if (st != RAC_OK) {
        return st;
    }
    c->design = design;
    c->prm = *prm;
    c->p = design->p;
    c->q = design->q;
    rac_mpe_init(&c->mpe, design); /* theta = theta0, the window empty */
    reset_histories(c);
    c->mode = RAC_MODE_OFF;
    c->id_state = RAC_ID_NONE;
    c->engaged = false;
    c->fault = false;
    c->fade = (rac_real)0;
    c->stable_samples = 0u;
    c->logoff_sq = 0u;
    c->rep.switch_cause = RAC_SWITCH_NONE;
    clear_pick(c);
    c->rep.divergences = 0u;
    c->rep.gate_error = (rac_real)0;
    c->rep.gate_refusals = 0u;
    c->rep.gross_trips = 0u;
    c->env_ref = (rac_real)0;
    c->env_on = (rac_real)0;
    c->gate_pending = false;
    c->gate_scan = 0u;
    c->gate_best = -1;
    c->gate_best_error = (rac_real)0;
    c->gate_second_error = (rac_real)0;
    c->rep.gate_repicks = 0u;
    c->act_n = 0u;
    c->since_on = 0u;
    c->diverged = false;
    c->table = NULL;
    c->n_table = 0u;
    c->n_sel = 0u;
    c->select_pending = false;
    c->rep.mode = RAC_MODE_OFF;
    c->rep.id_state = RAC_ID_NONE;
    c->rep.case_id = design->case_id;
    c->rep.id_error = (rac_real)1;
    c->rep.samples = 0u;
    c->rep.switch_on_sample = 0u;
    return RAC_OK;
}

rac_status rac_set_database(rac_controller *c, const rac_design *table, uint16_t n)
{
    if (c == NULL || c->design == NULL || table == NULL || n == 0u || n > RAC_DESIGN_MAX) {
        return RAC_E_ARG;
    }
    uint16_t k = 0u;
    for (uint16_t i = 0u; i < n; ++i) {
        if (table[i].p == c->p && table[i].q == c->q) {
            c->sel_index[k] = i;
            for (uint16_t e = 0u; e < (uint16_t)RAC_SIG_MAX; ++e) {
                c->sel_sig[k][e] = table[i].signature[e];
            }
            ++k;
        }
    }
    if (k == 0u) {
        return RAC_E_ARG;
    }
    const rac_real nv[RAC_TIP_P] = {RAC_TIP_NOISE_VAR, RAC_TIP_NOISE_VAR};
    const rac_status st = rac_stfa_init(&c->stfa, RAC_TIP_P, c->prm.stfa_window, c->prm.dt, nv);
    if (st != RAC_OK) {
        return st;
    }
    c->table = table;
    c->n_table = n;
    c->n_sel = k;
    c->select_pending = false;
    return RAC_OK;
}

rac_status rac_set_params(rac_controller *c, const rac_params *prm)
{
    if (c == NULL || prm == NULL || c->design == NULL) {
        return RAC_E_ARG;
    }
    if (rac_params_check(prm) != RAC_OK || prm->dt != c->prm.dt) {
        return RAC_E_RANGE;
    }
    const bool window = prm->window != c->prm.window;
    const bool stfa = prm->stfa_window != c->prm.stfa_window;
    c->prm = *prm;
    if (window) {
        rac_mpe_reset(&c->mpe); /* and drops an update under way */
    }
    if (stfa && c->n_table > 0u) {
        const rac_real nv[RAC_TIP_P] = {RAC_TIP_NOISE_VAR, RAC_TIP_NOISE_VAR};
        /* its range is rac_params_check's: this cannot fail */
        (void)rac_stfa_init(&c->stfa, RAC_TIP_P, prm->stfa_window, prm->dt, nv);
        c->select_pending = false;
    }
    return RAC_OK;
}

/*
 * Block 5 at (or after) switch-on: once the window holds select_min_samples samples of an
 * oscillation, pick the design by least-norm match of the signature; a different design
 * restarts theta from its theta0 and the estimator from the measured history (the MPE
 * window's data stay: they are measurements, whichever model explains them).
 */
static const rac_real k_select_w[RAC_SIG_LEN(RAC_TIP_P)] = {RAC_SELECT_W_FREQ, RAC_SELECT_W_MAG,
                                                          RAC_SELECT_W_MAG};

/* The weighted signature distance of design d from this switch-on's signature: rac_select
   on a one-row table, so that it is bit for bit the residual block 5 computed for d's row;
   -1 without a signature. Cost: 3 (1 + p) flops, one sqrt. */
static rac_real pick_distance(const rac_controller *c, const rac_design *d)
{
    rac_select_result r;
    if (!c->pick_sig_ok ||
        rac_select(c->pick_sig, (uint16_t)RAC_SIG_LEN(RAC_TIP_P), d->signature, 1u,
                   (uint16_t)RAC_SIG_MAX, k_select_w, (rac_real)0, &r) != RAC_OK) {
        return (rac_real)-1;
    }
    return r.residual;
}

static void select_initial_model(rac_controller *c)
{
    if (!c->stfa.valid || c->stfa.count < c->prm.select_min_samples) {
        return; /* not yet: an impact, the window fills over the next samples */
    }
    c->select_pending = false;
    c->rep.pick_source = RAC_PICK_UNMATCHED; /* until a match below */
    rac_select_result r;
    if (rac_stfa_signature(&c->stfa, c->pick_sig) != RAC_OK ||
        rac_select(c->pick_sig, (uint16_t)RAC_SIG_LEN(RAC_TIP_P), &c->sel_sig[0][0], c->n_sel,
                   (uint16_t)RAC_SIG_MAX, k_select_w, c->prm.select_threshold, &r) != RAC_OK) {
        c->rep.selected = RAC_SELECT_NO_MATCH;
        return;
    }
    c->pick_sig_ok = true;
    c->rep.select_residual = r.residual;
    c->rep.nearest_case_id = c->table[c->sel_index[r.nearest]].case_id;
    if (r.second != RAC_SELECT_NO_MATCH) {
        c->rep.runner_up_case_id = c->table[c->sel_index[(uint16_t)r.second]].case_id;
        c->rep.runner_up_residual = r.runner_up;
    }
    if (r.index == RAC_SELECT_NO_MATCH) {
        c->rep.selected = RAC_SELECT_NO_MATCH; /* keep the design in use */
        c->rep.pick_residual = pick_distance(c, c->design);
        return;
    }
    const uint16_t idx = c->sel_index[(uint16_t)r.index];
    c->rep.selected = (int16_t)idx;
    c->rep.pick_source = RAC_PICK_SIGNATURE;
    c->rep.pick_residual = r.residual;
    const rac_design *d = &c->table[idx];
    if (d != c->design) {
        c->design = d;
        rac_mpe_set_theta(&c->mpe, d);
        rac_mmfr_restart(&c->mmfr, d, c->Y);
        c->rep.case_id = d->case_id;
    }
}

void rac_engage(rac_controller *c, bool engage)
{
    c->engaged = engage;
    if (engage) {
        c->diverged = false; /* the pilot takes the decision back */
        if (c->mode == RAC_MODE_OFF || c->mode == RAC_MODE_LOGGED_OFF) {
            c->mode = RAC_MODE_ARMED;
        }
    } else if (c->mode != RAC_MODE_FAULT) {
        if (c->mode == RAC_MODE_IDENTIFYING || c->mode == RAC_MODE_ACTIVE) {
            c->fade = (rac_real)1; /* pilot disengage: fade the last command out */
        }
        c->mode = RAC_MODE_OFF;
    }
    c->rep.mode = c->mode; /* the report is current at once, not one step late */
}

void rac_fault(rac_controller *c, bool active)
{
    if (active && !c->fault) {
        c->fault = true;
        c->fade = (c->mode == RAC_MODE_IDENTIFYING || c->mode == RAC_MODE_ACTIVE) ? (rac_real)1
                                                                                   : c->fade;
        c->mode = RAC_MODE_FAULT;
    } else if (!active && c->fault) {
        /* Good data again: histories restart from the new data, switch-on logic rearmed; a
           log-off latched before (a divergence, a refused design) stays latched, and says so:
           only the pilot clears it */
        c->fault = false;
        reset_histories(c);
        c->mode = !c->engaged ? RAC_MODE_OFF
                  : c->diverged ? RAC_MODE_LOGGED_OFF
                                : RAC_MODE_ARMED;
    }
    c->rep.mode = c->mode;
}


/*
 * Block 9's stability test of the identified open loop, ||(J_p + I_p alpha)^64||_F^2 < 0.25,
 * by six squarings, one per control step: a whole test (6 x (pq)^3 multiply-adds) in one
 * step would cost more than the rest of the step together (35k instructions on a Cortex-M7,
 * docs/firmware.md). The first squaring takes theta as it is then; the verdict comes with the
 * sixth, 5 samples (62 ms) later, against a log-off time of seconds. Returns true only on the
 * step that completes a test with a stable result; an overflow (norm^2 >= 1e12) ends a test
 * as unstable at once. The next test starts from the theta of its own first step.
 */
static bool open_loop_test_step(rac_controller *c)
{
    const uint16_t pq = (uint16_t)(c->p * c->q);
    rac_real(*m)[RAC_P_MAX * RAC_Q_MAX] = c->work_m[0];
    rac_real(*t)[RAC_P_MAX * RAC_Q_MAX] = c->work_m[1];
    if (c->logoff_sq == 0u) {
        for (uint16_t i = 0u; i < pq; ++i) {
            for (uint16_t j = 0u; j < pq; ++j) {
                m[i][j] = (i < c->p) ? c->mpe.theta[i][j]
                                     : ((j + c->p == i) ? (rac_real)1 : (rac_real)0);
            }
        }
    }
    rac_real norm2 = (rac_real)0;
    for (uint16_t i = 0u; i < pq; ++i) {
        for (uint16_t j = 0u; j < pq; ++j) {
            rac_real s = (rac_real)0;
            for (uint16_t k = 0u; k < pq; ++k) {
                s += m[i][k] * m[k][j];
            }
            t[i][j] = s;
            norm2 += s * s;
        }
    }
    for (uint16_t i = 0u; i < pq; ++i) {
        for (uint16_t j = 0u; j < pq; ++j) {
            m[i][j] = t[i][j];
        }
    }
    c->logoff_sq++;
    if (!(norm2 < (rac_real)1e12)) {
        c->logoff_sq = 0u;
        return false;
    }
    if (c->logoff_sq < RAC_LOGOFF_SQUARINGS) {
        return false;
    }
    c->logoff_sq = 0u;
    return norm2 < (rac_real)0.25;
}

static void track_envelope(rac_controller *c, const rac_real *y)
{
    /* Decaying peak of the wing-tip channels (time constant 0.25 s, about one LCO cycle). */
    const rac_real decay = RAC_EXP(-(c->prm.dt / (rac_real)0.25));
    rac_real env = c->env_now * decay;
    rac_real peak = (rac_real)0;
    for (uint16_t i = 0u; i < c->p && i < 2u; ++i) {
        const rac_real a = RAC_FABS(y[i]);
        peak = (a > peak) ? a : peak;
    }
    env = (peak > env) ? peak : env;
    c->env_now = env;
    c->env_hist[c->env_head] = peak;
    c->env_head = (uint16_t)((c->env_head + 1u) % RAC_ENV_HIST);
    if (c->env_count < RAC_ENV_HIST) {
        c->env_count++;
    }
    c->osc_samples = (env > c->prm.osc_g) ? c->osc_samples + 1u : 0u;
}

/* Largest |wing-tip accel| over `len` samples ending `back` samples ago (0: now). */
static rac_real peak_over(const rac_controller *c, uint16_t back, uint16_t len)
{
    rac_real m = (rac_real)0;
    for (uint16_t j = back; j < (uint16_t)(back + len); ++j) {
        const uint16_t idx = (uint16_t)((c->env_head + 2u * RAC_ENV_HIST - 1u - j) % RAC_ENV_HIST);
        m = (c->env_hist[idx] > m) ? c->env_hist[idx] : m;
    }
    return m;
}

/*
 * Block 8: why to switch on now, RAC_SWITCH_NONE if not. An impact (a hole, a store
 * release) shows as a large acceleration at once; a flutter or LCO onset as an
 * oscillation that grows from the noise, too small at first for the impact threshold; an
 * LCO already established when the pilot engages as one that stays. The envelope floor
 * osc_g keeps sensor noise (0.003 g here) from counting as either.
 * Growth compares peaks over RAC_PEAK_WINDOW_S windows (at least one cycle of every mode
 * above 4 Hz, so the envelope's ripple between peaks does not count as growth; sampling a
 * 10 Hz peak at 80 Hz still misses it by up to 8 %, hence growth_ratio well above 1.08).
 * Cost O(RAC_ENV_HIST).
 */
static rac_switch_cause switch_on_cause(const rac_controller *c)
{
    if (c->env_now > c->prm.switch_on_g) {
        return RAC_SWITCH_IMPACT;
    }
    if (c->env_now <= c->prm.osc_g) {
        return RAC_SWITCH_NONE;
    }
    const uint16_t win = (uint16_t)(RAC_PEAK_WINDOW_S / c->prm.dt + (rac_real)0.5);
    const uint16_t back = (uint16_t)(c->prm.growth_window_s / c->prm.dt + (rac_real)0.5);
    if (win >= 1u && (uint32_t)back + win <= c->env_count) {
        const rac_real now = peak_over(c, 0u, win);
        const rac_real then = peak_over(c, back, win);
        if (now > c->prm.osc_g && now > c->prm.growth_ratio * then) {
            return RAC_SWITCH_GROWING;
        }
    }
    if ((rac_real)c->osc_samples * c->prm.dt >= c->prm.osc_hold_s) {
        return RAC_SWITCH_SUSTAINED;
    }
    return RAC_SWITCH_NONE;
}

/*
 * Guard (prm.guard_model_gate): after a switch-on, no command until the design in use
 * (block 5's pick, or the one in hand) has predicted the MPE window, which holds the wing's
 * own open-loop motion then: its theta0's one-step error over the window at most
 * gate_max_error, checked once block 5 has picked and the window holds min(gate_min_samples,
 * window) columns. On an oscillation (growing, sustained, or above switch_on_g after the
 * envelope had been above osc_g over the whole window) that is the switch-on sample: the
 * window is full. With no window yet (switched on at start or after a fault, the wing already
 * moving) the loop waits, surfaces neutral, until the window holds those columns (about
 * 0.25 s). A design that fails is refused: LOGGED_OFF, id REFUSED, latched as after a
 * divergence, nothing to fade (nothing was commanded). With prm.gate_repick and a table
 * (rac_set_database), a design that fails is not refused at once: the gate goes through the
 * table, one design per step (the wait grows by one step per design: 0.11 s for nine), and
 * flies the one that predicts the window best if it passes (block 5's signature match picks
 * damage_case1 for almost every dispersed wing, docs/campaigns.md). With prm.gate_need_pick
 * and a table, a design block 5 did not pick (no match: the design in hand is the table's
 * first or an earlier pick) fails the gate whatever its error. With prm.gate_pick_best and a
 * table (1: when block 5 matched nothing or its pick fails, 2: at every switch-on) the gate
 * goes through the table the same way, the design in hand included, and flies the best
 * predictor if its error is at most gate_pick_error (0: gate_max_error) and at most
 * gate_pick_margin times the runner-up's; otherwise it refuses. The margin is the point:
 * with none, the best predictor's law made 53 of the 207 dispersed wings worse than open
 * loop (lco_case4's and lco_case5's designs predict each other's wings to 2 % and each
 * one's law destabilises the other's); with 0.3 and 5 % none, 10 more suppressed
 * (docs/controller_design.md). Open-loop data say
 * nothing of the control path: the gate catches a design of another wing, not a wrong CB.
 * Not after a hit on a quiet wing (a hole, a store leaving, a gust, with a window of the quiet
 * wing before it): the loop acts at once, as the report's does, and the gross and divergence
 * guards watch it. A hit into a violent flutter cannot wait (damage_midflight: holding the
 * commands the 0.24 s a post-hit window needs lets the hit's transient reach 57 g instead of
 * 20 g), and closed-loop data cannot stand in for the open-loop window: there the q = 4 I/O
 * form of a wing's own 7-state model predicts to 16-49 % (docs/controller_design.md).
 * Cost: one pass over the window, O(nphi p s), once per switch-on (or per design of a
 * re-pick).
 */
static void gate_refuse(rac_controller *c)
{
    c->gate_pending = false;
    c->mode = RAC_MODE_LOGGED_OFF;
    c->id_state = RAC_ID_REFUSED;
    c->diverged = true;
    c->rep.gate_refusals++;
}

/* The loop begins acting now with design d: the gross guard's reference, the estimator from
   the data (and theta from d's theta0 if d is another design than the one in hand). */
static void gate_accept(rac_controller *c, const rac_design *d)
{
    c->gate_pending = false;
    if (d != c->design) {
        c->design = d;
        rac_mpe_set_theta(&c->mpe, d);
        c->rep.case_id = d->case_id;
    }
    c->env_on = (c->env_now > c->env_on) ? c->env_now : c->env_on;
    rac_mmfr_restart(&c->mmfr, c->design, c->Y);
}

/* The gate's scan chose d (the design in hand, or another): the pick is by prediction, at
   d's own signature distance (not the nearest's: the scan may fly a farther design). */
static void picked_by_prediction(rac_controller *c, const rac_design *d)
{
    c->rep.pick_source = RAC_PICK_PREDICTION;
    c->rep.pick_residual = pick_distance(c, d);
}

/* The window columns the model gate checks: gate_min_samples, or the whole window. */
static uint16_t gate_need(const rac_controller *c)
{
    return (c->prm.gate_min_samples < c->prm.window) ? c->prm.gate_min_samples : c->prm.window;
}

static void gate_check(rac_controller *c)
{
    if (c->select_pending || c->mpe.win_count < gate_need(c)) {
        return; /* wait, surfaces neutral */
    }
    if (c->gate_scan == 0u) {
        c->rep.gate_error = rac_mpe_error_of(&c->mpe, &c->prm, c->design->theta0);
        /* prm.gate_need_pick: a design in hand that block 5 did not pick for this wing is no
           design for it, however well it predicts the open loop (a re-pick may still find
           one: the scan skips the design in hand) */
        const bool unpicked = c->prm.gate_need_pick && c->n_sel > 0u &&
                              c->rep.selected == RAC_SELECT_NO_MATCH;
        /* prm.gate_pick_best: the design by its prediction of the window, the one in hand
           included (1: when block 5 matched nothing or its pick fails, 2: always) */
        if (c->n_sel > 0u &&
            (c->prm.gate_pick_best >= 2u ||
             (c->prm.gate_pick_best == 1u &&
              (c->rep.selected == RAC_SELECT_NO_MATCH ||
               c->rep.gate_error > c->prm.gate_max_error)))) {
            c->gate_scan = 1u;
            c->gate_best = -1;
            c->gate_best_error = c->rep.gate_error;
            c->gate_second_error = (rac_real)INFINITY;
            return;
        }
        if (c->rep.gate_error <= c->prm.gate_max_error && !unpicked) {
            gate_accept(c, c->design);
        } else if (c->prm.gate_repick && c->n_sel > 0u) {
            c->gate_scan = 1u; /* the table, one design per step from the next */
            c->gate_best = -1;
            c->gate_best_error = c->rep.gate_error;
        } else {
            gate_refuse(c);
        }
        return;
    }
    /* Re-pick (prm.gate_repick): the design of the table that predicts the window best. */
    const uint16_t row = (uint16_t)(c->gate_scan - 1u);
    const rac_design *d = &c->table[c->sel_index[row]];
    if (d != c->design) {
        const rac_real e = rac_mpe_error_of(&c->mpe, &c->prm, d->theta0);
        if (e < c->gate_best_error) {
            c->gate_second_error = c->gate_best_error;
            c->gate_best = (int16_t)row;
            c->gate_best_error = e;
        } else if (e < c->gate_second_error) {
            c->gate_second_error = e;
        }
    }
    if (c->gate_scan < c->n_sel) {
        c->gate_scan++;
        return;
    }
    c->gate_scan = 0u;
    if (c->prm.gate_pick_best > 0u) {
        /* the best predictor, if it predicts well enough and clearly better than the
           runner-up (lco_case4's and lco_case5's designs predict each other's wings to 2 %
           and each one's law destabilises the other's) */
        const rac_real emax = (c->prm.gate_pick_error > (rac_real)0)
                                  ? c->prm.gate_pick_error
                                  : c->prm.gate_max_error;
        const bool ok = c->gate_best_error <= emax &&
                        (c->prm.gate_pick_margin <= (rac_real)0 ||
                         c->gate_best_error <= c->prm.gate_pick_margin * c->gate_second_error);
        if (!ok) {
            gate_refuse(c);
            return;
        }
        const rac_design *pick = c->design;
        if (c->gate_best >= 0) {
            const uint16_t idx = c->sel_index[(uint16_t)c->gate_best];
            pick = &c->table[idx];
            c->rep.selected = (int16_t)idx;
            if (pick != c->design) {
                c->rep.gate_repicks++;
            }
        }
        c->rep.gate_error = c->gate_best_error;
        picked_by_prediction(c, pick);
        gate_accept(c, pick);
        return;
    }
    if (c->gate_best >= 0 && c->gate_best_error <= c->prm.gate_max_error) {
        const uint16_t idx = c->sel_index[(uint16_t)c->gate_best];
        c->rep.gate_error = c->gate_best_error;
        c->rep.selected = (int16_t)idx;
        c->rep.gate_repicks++;
        picked_by_prediction(c, &c->table[idx]);
        gate_accept(c, &c->table[idx]);
    } else {
        gate_refuse(c);
    }
}

static void log_off_diverged(rac_controller *c)
{
    c->mode = RAC_MODE_LOGGED_OFF;
    c->id_state = RAC_ID_DIVERGED;
    c->fade = (rac_real)1;
    c->diverged = true;
    c->rep.divergences++;
}

/*
 * Guard (prm.guard_gross), from the first step the loop acts, grace included: an envelope
 * above gross_ratio times its level when the loop began acting (env_on, and above osc_g) is
 * a loop blowing the wing up (a root of tens per second, the commands saturating): log off at
 * once. After an impact env_on is the envelope's peak over the first RAC_IMPACT_SETTLE_S.
 * Guard (prm.guard_divergence): closed-loop divergence. The envelope's peak over the first
 * diverge_grace_s after switch-on is the reference; later, an envelope above diverge_ratio
 * times it (and above osc_g) means the loop is making the wing worse: log off, fade the
 * last command out, and latch, so that block 8 does not switch straight on again; the pilot
 * re-engages (rac_engage) to clear it. Off, the report's plain behaviour: no such check.
 */
static void check_divergence(rac_controller *c)
{
    c->since_on++;
    const bool settling = c->rep.switch_cause == RAC_SWITCH_IMPACT &&
                          (rac_real)c->since_on * c->prm.dt <= RAC_IMPACT_SETTLE_S;
    if (settling) {
        c->env_on = (c->env_now > c->env_on) ? c->env_now : c->env_on;
    } else if (c->prm.guard_gross && !c->gate_pending && c->env_now > c->prm.osc_g &&
               c->env_now > c->prm.gross_ratio * c->env_on) {
        log_off_diverged(c);
        c->rep.gross_trips++;
        return;
    }
    if ((rac_real)c->since_on * c->prm.dt <= c->prm.diverge_grace_s) {
        c->env_ref = (c->env_now > c->env_ref) ? c->env_now : c->env_ref;
        return;
    }
    if (c->prm.guard_divergence && c->env_now > c->prm.osc_g &&
        c->env_now > c->prm.diverge_ratio * c->env_ref) {
        log_off_diverged(c);
    }
}

static void neutral_or_fade(rac_controller *c, rac_real *u)
{
    if (c->fade > (rac_real)0) {
        c->fade -= c->prm.dt / c->prm.fade_time_s;
        if (c->fade < (rac_real)0) {
            c->fade = (rac_real)0;
        }
    }
    for (uint16_t i = 0u; i < RAC_M; ++i) {
        /* inside the saturation in force: a limit lowered during the fade holds at once */
        const rac_real lim = c->prm.u_limit_deg[i];
        const rac_real v = c->u_last[i] * c->fade;
        u[i] = v > lim ? lim : (v < -lim ? -lim : v);
    }
}

rac_status rac_step(rac_controller *c, const rac_real *y_in, rac_real *u_deg)
{
    if (c == NULL || u_deg == NULL || c->design == NULL) {
        return RAC_E_ARG;
    }
    c->rep.samples++;
    if (c->mode == RAC_MODE_FAULT || y_in == NULL || !rac_all_finite(y_in, c->p)) {
        neutral_or_fade(c, u_deg);
        c->rep.mode = c->mode;
        return (y_in == NULL || rac_all_finite(y_in, c->p)) ? RAC_OK : RAC_E_NONFINITE;
    }
    const uint16_t p = c->p;
    const uint16_t pq = (uint16_t)(c->p * c->q);
    const uint16_t mw = (uint16_t)(RAC_M * (c->q - 1u));
    /* Y_k = [y_k; Y_{k-1} shifted] */
    for (uint16_t i = (uint16_t)(pq - 1u); i >= p; --i) {
        c->Y[i] = c->Y[i - p];
    }
    for (uint16_t i = 0u; i < p; ++i) {
        c->Y[i] = y_in[i];
    }
    if (c->hist_fill < c->q) {
        c->hist_fill++;
    }
    if (c->have_phi_prev) {
        rac_mpe_push(&c->mpe, &c->prm, c->phi_prev, y_in);
    }
    track_envelope(c, y_in);
    if (c->n_table > 0u) {
        (void)rac_stfa_push(&c->stfa, y_in); /* finite (checked above); first two channels */
    }

    /* Block 8: switch-on on an impact, a growing or a sustained oscillation. */
    const rac_switch_cause cause =
        ((c->mode == RAC_MODE_ARMED || c->mode == RAC_MODE_LOGGED_OFF) && !c->diverged)
            ? switch_on_cause(c)
            : RAC_SWITCH_NONE;
    if (cause != RAC_SWITCH_NONE) {
        c->rep.switch_cause = cause;
        c->mode = RAC_MODE_IDENTIFYING;
        c->id_state = RAC_ID_INITIAL_MODEL;
        c->rep.switch_on_sample = c->rep.samples;
        c->stable_samples = 0u;
        c->logoff_sq = 0u;
        rac_mpe_cancel(&c->mpe); /* left over from an earlier switched-on period */
        rac_mmfr_restart(&c->mmfr, c->design, c->Y);
        c->select_pending = c->n_table > 0u;
        clear_pick(c);
        c->since_on = 0u;
        c->env_ref = (rac_real)0;
        c->env_on = c->env_now;
        /* Gated unless this is a hit on a wing that was quiet: an "impact" on an oscillation
           already under way (an LCO crossing switch_on_g before the growth test saw it) has
           the wing's own motion in the whole window, and one with no window yet (switched on
           at start, or after a fault, with the wing already moving) waits for it. */
        const bool hit = cause == RAC_SWITCH_IMPACT && c->mpe.win_count >= gate_need(c) &&
                         c->osc_samples <= (uint32_t)c->mpe.win_count;
        c->gate_pending = c->prm.guard_model_gate && !hit;
        c->gate_scan = 0u;
        c->act_n = 0u;
    }
    if (c->select_pending && (c->mode == RAC_MODE_IDENTIFYING || c->mode == RAC_MODE_ACTIVE)) {
        select_initial_model(c);
    }
    /* The step that passes the gate carries its pass over the window, so it does not begin
       an MPE update too (the next step does): the Cortex-M7's 50 k budget (docs/firmware.md). */
    bool gate_passed = false;
    if (c->gate_pending && (c->mode == RAC_MODE_IDENTIFYING || c->mode == RAC_MODE_ACTIVE)) {
        gate_check(c);
        gate_passed = !c->gate_pending;
    }

    if (c->mode == RAC_MODE_IDENTIFYING || c->mode == RAC_MODE_ACTIVE) {
        check_divergence(c);
    }
    rac_real u[RAC_M] = {0};
    rac_status st = RAC_OK;
    if ((c->mode == RAC_MODE_IDENTIFYING || c->mode == RAC_MODE_ACTIVE) && c->gate_pending) {
        /* The model gate's wait: surfaces neutral, the window keeps open-loop data. */
        rac_mmfr_estimator(&c->mmfr, c->design, &c->mpe.theta[0][0], c->Y, c->W, u);
        for (uint16_t i = 0u; i < RAC_M; ++i) {
            c->u_last[i] = u[i];
            u_deg[i] = u[i];
        }
    } else if (c->mode == RAC_MODE_IDENTIFYING || c->mode == RAC_MODE_ACTIVE) {
        if (c->mpe.win_count >= c->mpe.nphi / 2u && !gate_passed) {
            /* Block 6 over two steps (rac_mpe.h): the factor on one, the solve and the
               update of theta on the next, so that no step carries a whole update: the MPE
               updates theta at 40 Hz, each from the window of the step before. */
            st = c->mpe.pending ? rac_mpe_finish(&c->mpe, &c->prm, c->design)
                                : rac_mpe_begin(&c->mpe, &c->prm, c->design);
            if (st == RAC_OK && !c->mpe.pending) {
                c->rep.id_error = c->mpe.id_error;
                const bool conv = c->rep.id_error < RAC_ID_CONVERGED_ERR;
                c->id_state = conv ? RAC_ID_CONVERGED : RAC_ID_CONVERGING;
                if (conv) {
                    c->mode = RAC_MODE_ACTIVE;
                }
            }
        }
        const rac_status sc =
            rac_mmfr_control(&c->mmfr, c->design, &c->prm, &c->mpe.theta[0][0], c->Y, c->W, u);
        if (c->act_n < c->prm.soft_start_n) {
            /* soft start (exact in float and double for the default 4 steps from 1/2) */
            const rac_real s = c->prm.soft_start_from + ((rac_real)1 - c->prm.soft_start_from) *
                                                            ((rac_real)c->act_n /
                                                             (rac_real)c->prm.soft_start_n);
            for (uint16_t i = 0u; i < RAC_M; ++i) {
                u[i] = s * u[i];
            }
            c->act_n++;
        }
        if (sc != RAC_OK) {
            /* Divergence guard: fall back to the database model, restart from the data. */
            rac_mpe_set_theta(&c->mpe, c->design);
            c->id_state = RAC_ID_DIVERGED;
            for (uint16_t i = 0u; i < RAC_M; ++i) {
                u[i] = (rac_real)0;
            }
            st = sc;
        }
        for (uint16_t i = 0u; i < RAC_M; ++i) {
            const rac_real lim = c->prm.u_limit_deg[i];
            u[i] = u[i] > lim ? lim : (u[i] < -lim ? -lim : u[i]);
        }
        rac_mmfr_estimator(&c->mmfr, c->design, &c->mpe.theta[0][0], c->Y, c->W, u);
        /* Block 9: log off when stable long enough and the identified open loop is stable. */
        c->stable_samples = (c->env_now < c->prm.logoff_g) ? c->stable_samples + 1u : 0u;
        if ((rac_real)c->stable_samples * c->prm.dt < c->prm.logoff_time_s) {
            c->logoff_sq = 0u; /* a test under way is void once the wing is not quiet */
        } else if (open_loop_test_step(c)) {
            c->mode = RAC_MODE_LOGGED_OFF;
            c->fade = (rac_real)1;
        }
        for (uint16_t i = 0u; i < RAC_M; ++i) {
            c->u_last[i] = u[i];
            u_deg[i] = u[i];
        }
    } else {
        neutral_or_fade(c, u_deg);
        for (uint16_t i = 0u; i < RAC_M; ++i) {
            u[i] = u_deg[i];
        }
    }
    /* phi_k = [Y_k; u_k; W_k], then W_{k+1} = [u_k; W_k shifted]. */
    for (uint16_t i = 0u; i < pq; ++i) {
        c->phi_prev[i] = c->Y[i];
    }
    for (uint16_t i = 0u; i < RAC_M; ++i) {
        c->phi_prev[pq + i] = u[i];
    }
    for (uint16_t i = 0u; i < mw; ++i) {
        c->phi_prev[pq + RAC_M + i] = c->W[i];
    }
    /* A regressor whose history is still the zeros of a reset is no data of the plant: it
     * enters the MPE window only once Y holds q samples (after start, re-engage, recovery). */
    c->have_phi_prev = c->hist_fill >= c->q;
    if (mw > 0u) {
        for (uint16_t i = (uint16_t)(mw - 1u); i >= RAC_M; --i) {
            c->W[i] = c->W[i - RAC_M];
        }
        for (uint16_t i = 0u; i < RAC_M; ++i) {
            c->W[i] = u[i];
        }
    }
    c->rep.mode = c->mode;
    c->rep.id_state = c->id_state;
    return st;
}
