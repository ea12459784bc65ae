/*
 * rac_mmfr.h - block 7: modified model-following reconfigurable control (eqs 2.16-2.29)
 * and its estimator (eq 2.19), on its own state (rac_mmfr_state: Yhat) and explicit inputs.
 *
 * theta = [alpha | CB | thW] with thW = -alpha P (block 6's, rac_mpe_state.theta); Y, W the
 * controller's output and input histories (rac_controller.h).
 *   u*      = -K1 Y - K2 W                                           (2.23)
 *   y*_{k+1} = alpha0 Y - alpha0 P0 W + CB0 u*                       (2.24, initial model)
 *   u       = (R + CB^T Q CB)^-1 CB^T Q (y* - alpha Yhat + alpha P W)  (2.29)
 * Guard (prm.guard_input_reference, on by default): the R term weights u - u* instead of u, adding R u*
 * to the right-hand side. With p < m the plain form gives the null space of CB to a
 * minimum-norm choice that is not the LQR's; with the reference an exact model gives
 * u = u*, and model following corrects only for what identification changed. The gains K1,
 * K2 of the design table are designed for this form (rac/design_lq.py); off, the plain
 * eq 2.29 shrinks u* by (R + CB^T Q CB)^-1 CB^T Q CB and uses only p of the m directions.
 * Estimator (2.19) with the adapted gain L = I_p alpha - I_p alpha0 + L0 (2.21).
 * Inputs: the design d (p, q, theta0, K1, K2, L0), prm (q_weight, r_weight,
 * guard_input_reference), theta (p rows of RAC_NPHI_MAX), Y (pq), W (m(q-1)).
 * Cost O(m (pq + m q) + m^3) for the law, O((pq)^2) for the estimator. No heap, no globals.
 */
#ifndef RAC_MMFR_H
#define RAC_MMFR_H

#include "rac/rac_controller.h"

/* Yhat = 0 (every entry). */
void rac_mmfr_reset(rac_mmfr_state *est);
/* The estimator restarts from the measured history: Yhat = Y (pq values of d). */
void rac_mmfr_restart(rac_mmfr_state *est, const rac_design *d, const rac_real *Y);
/* The command u (m values) of eq 2.29. RAC_E_SINGULAR (or a non-finite normal matrix): u
   left alone. */
rac_status rac_mmfr_control(const rac_mmfr_state *est, const rac_design *d,
                            const rac_params *prm,
                            const rac_real *theta, const rac_real *Y,
                            const rac_real *W, rac_real *u);
/* One estimator step (eqs 2.19, 2.21) with the command u sent: Yhat_k -> Yhat_{k+1}. */
void rac_mmfr_estimator(rac_mmfr_state *est, const rac_design *d,
                        const rac_real *theta, const rac_real *Y,
                        const rac_real *W, const rac_real *u);

#endif
