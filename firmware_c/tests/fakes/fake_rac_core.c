/*
 * fake_rac_core.c (TEST FAKE) - a stand-in for the RAC core with the API of
 * rac_controller.h and a two-case design table, so the Linux port (links, loop, main)
 * is tested end to end without the real algorithm. Behaviour, chosen to be checkable
 * from outside: when engaged and not faulted, u[i] = -(i+1) * r_weight * y[0] degrees,
 * clipped to +-u_limit_deg[i] (mode ACTIVE); otherwise u = 0. Faulted: mode FAULT.
 * Non-finite y: RAC_E_NONFINITE. r_weight (a switch-on parameter) and u_limit_deg (an
 * immediate one) make it visible on the wire when a parameter change takes effect; the
 * restart of the histories (rac_fault on, then off) sets rep.samples back to 0.
 */
#include <math.h>
#include <string.h>

#include "rac/rac_controller.h"
#include "rac_design_table.h"

const rac_design rac_design_table[] = {
    {.case_id = 7u, .name = "fake_p2", .p = 2u, .q = 2u},
    {.case_id = 9u, .name = "fake_p4", .p = 4u, .q = 2u},
};
const unsigned rac_design_count = (unsigned)(sizeof rac_design_table / sizeof rac_design_table[0]);

/* Keep the report in step with the state after every mutation. */
static void refresh_report(rac_controller *c)
{
    c->rep.mode = c->mode;
    c->rep.id_state = c->id_state;
}

const rac_design *rac_design_find(const char *name)
{
    for (unsigned i = 0; name != NULL && i < rac_design_count; ++i) {
        if (strcmp(rac_design_table[i].name, name) == 0) {
            return &rac_design_table[i];
        }
    }
    return NULL;
}

/* Inside the ranges of param_table, different from the real core's (kappa, window). */
void rac_params_default(rac_params *prm)
{
    memset(prm, 0, sizeof *prm);
    prm->kappa = 0.5;
    prm->window = 24u;
    prm->mpe_lambda = 10.0;
    prm->q_weight = 1.0;
    prm->r_weight = 1.0;
    prm->switch_on_g = 0.1;
    prm->osc_g = 0.05;
    prm->growth_ratio = 1.5;
    prm->growth_window_s = 0.5;
    prm->osc_hold_s = 1.0;
    prm->logoff_g = 0.01;
    prm->logoff_time_s = 1.0;
    for (unsigned i = 0; i < RAC_M; ++i) {
        prm->u_limit_deg[i] = 30.0; /* wider than the wire range: the port's clip shows */
    }
    prm->dt = 1.0 / 80.0;
    prm->guard_regularise = true;
    prm->theta_trust = 0.5;
    prm->fade_time_s = 0.25;
    prm->diverge_ratio = 2.0;
    prm->stfa_window = 40u;
    prm->select_min_samples = 16u;
    prm->select_threshold = 10.0;
}

/* The real core's rules for kappa and window, and one of its cross-field rules. */
rac_status rac_params_check(const rac_params *prm)
{
    if (!(prm->kappa > 0.0 && prm->kappa < 1.0) || prm->window == 0u ||
        prm->window > RAC_S_MAX || prm->osc_g > prm->switch_on_g) {
        return RAC_E_RANGE;
    }
    return RAC_OK;
}

/* Block 5 is the real core's; the fake only checks the arguments (main.c's --case auto).
   The signature must be the real one's, which writes c. */
/* cppcheck-suppress constParameter */
rac_status rac_set_database(rac_controller *c, const rac_design *table, uint16_t n)
{
    return (c == NULL || table == NULL || n == 0u || n > RAC_DESIGN_MAX) ? RAC_E_ARG : RAC_OK;
}

rac_status rac_init(rac_controller *c, const rac_design *design, const rac_params *prm)
{
    if (c == NULL || design == NULL || prm == NULL) {
        return RAC_E_ARG;
    }
    memset(c, 0, sizeof *c);
    c->design = design;
    c->prm = *prm;
    c->p = design->p;
    c->q = design->q;
    c->mode = RAC_MODE_OFF;
    c->rep.case_id = design->case_id;
    c->rep.selected = RAC_SELECT_NO_MATCH; /* no pick yet, as the real core says it */
    c->rep.pick_residual = (rac_real)-1;
    c->rep.runner_up_residual = (rac_real)-1;
    refresh_report(c);
    return RAC_OK;
}

rac_status rac_set_params(rac_controller *c, const rac_params *prm)
{
    if (c == NULL || prm == NULL) {
        return RAC_E_ARG;
    }
    if (rac_params_check(prm) != RAC_OK || prm->dt != c->prm.dt) {
        return RAC_E_RANGE;
    }
    if (prm->window != c->prm.window || prm->stfa_window != c->prm.stfa_window) {
        c->rep.samples = 0u; /* as the real core restarts a resized window */
    }
    c->prm = *prm;
    return RAC_OK;
}

void rac_engage(rac_controller *c, bool engage)
{
    c->engaged = engage;
    if (c->mode != RAC_MODE_FAULT) {
        c->mode = engage ? RAC_MODE_ARMED : RAC_MODE_OFF;
    }
    refresh_report(c);
}

void rac_fault(rac_controller *c, bool active)
{
    if (active) {
        c->mode = RAC_MODE_FAULT;
    } else if (c->mode == RAC_MODE_FAULT) {
        c->mode = c->engaged ? RAC_MODE_ARMED : RAC_MODE_OFF;
        c->rep.samples = 0u; /* as the real core restarts its histories */
    }
    refresh_report(c);
}

rac_status rac_step(rac_controller *c, const rac_real *y, rac_real *u_deg)
{
    for (unsigned i = 0; i < RAC_M; ++i) {
        u_deg[i] = 0;
    }
    c->rep.samples++;
    for (unsigned i = 0; i < c->p; ++i) {
        if (!isfinite(y[i])) {
            return RAC_E_NONFINITE;
        }
    }
    if (c->mode == RAC_MODE_FAULT || !c->engaged) {
        return RAC_OK;
    }
    c->mode = RAC_MODE_ACTIVE;
    refresh_report(c);
    for (unsigned i = 0; i < RAC_M; ++i) {
        const rac_real lim = c->prm.u_limit_deg[i];
        const rac_real u = -(rac_real)(i + 1u) * c->prm.r_weight * y[0];
        u_deg[i] = u > lim ? lim : (u < -lim ? -lim : u);
    }
    return RAC_OK;
}
