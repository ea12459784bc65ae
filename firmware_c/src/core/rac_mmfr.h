/*
 * rac_mmfr.h - block 7: modified model-following reconfigurable control (eqs 2.16-2.29).
 *
 * theta = [alpha | CB | thW] with thW = -alpha P; Y, W, Yhat as in rac_controller.h.
 *   u*      = -K1 Y - K2 W                                           (2.23)
 *   y*_{k+1} = alpha0 Y - alpha0 P0 W + CB0 u*                       (2.24, initial model)
 *   u       = (R + CB^T Q CB)^-1 CB^T Q (y* - alpha Yhat + alpha P W)  (2.29)
 * Guard (prm.guard_input_reference, on by default): the R term weights u - u* instead of u, adding R u*
 * to the right-hand side. With p < m the plain form gives the null space of CB to a
 * minimum-norm choice that is not the LQR's; with the reference an exact model gives
 * u = u*, and model following corrects only for what identification changed. The gains K1,
 * K2 of the design table are designed for this form (hil/design_lq.py); off, the plain
 * eq 2.29 shrinks u* by (R + CB^T Q CB)^-1 CB^T Q CB and uses only p of the m directions.
 * Estimator (2.19) with the adapted gain L = I_p alpha - I_p alpha0 + L0 (2.21).
 * Cost O(m (pq + m q) + m^3).
 */
#ifndef RAC_MMFR_H
#define RAC_MMFR_H

#include "rac/rac_controller.h"

rac_status rac_mmfr_control(rac_controller *c, rac_real *u);
void rac_mmfr_estimator(rac_controller *c, const rac_real *u);

#endif
