/*
 * rac_mpe.h - block 6: modal parameter estimation (report eqs 2.30-2.34).
 *
 *   y_{k+1} = theta phi_k,  phi_k = [Y_k; u_k; W_k]                          (2.30)
 *   theta(k) = theta(k-1) + kappa dtheta                                      (2.34)
 *   dtheta   = (Y - theta Phi) Phi^T (Phi Phi^T)^-1                           (2.33)
 * over a window of s samples. Guard (prm.guard_regularise): dtheta minimises
 *   ||Y - theta Phi||^2 + lam ||theta - theta0||^2,  lam = mpe_lambda tr(Phi Phi^T)/nphi,
 * i.e. dtheta = [(Y - theta Phi) Phi^T - lam (theta - theta0)] (Phi Phi^T + lam I)^-1:
 * closed-loop data excite little beyond the oscillating mode, so the plain normal matrix
 * is ill-conditioned; the guard makes identification a refinement of the database model.
 * Default mpe_lambda = 1000: the MMFR loop closed on the full plant tolerates little change
 * of theta (a random 1 % change of alpha still destabilises lco_case3 and lco_case4's loops,
 * docs/controller_design.md); with mpe_lambda = 1 the adaptation on closed-loop data
 * destabilised six of the eight report cases, with 100 still two (lco_case1, lco_case4). At
 * 1000 theta stays next to theta0: adaptation is all but frozen, the robustness is the
 * offline design's, and the one-step error reports how well the database model predicts.
 * Guard (prm.guard_bound_adaptation): theta is kept within theta_trust * ||theta0||_F of
 * theta0. Cost O(nphi^2 s + nphi^3/6).
 */
#ifndef RAC_MPE_H
#define RAC_MPE_H

#include "rac/rac_controller.h"

/* Append (phi_{k-1}, y_k) to the window ring buffer. */
void rac_mpe_push(rac_controller *c, const rac_real *phi_prev, const rac_real *y);
/* One update of theta from the window; sets c->rep.id_error. */
rac_status rac_mpe_update(rac_controller *c);
/* Relative one-step prediction error of theta over the window. */
rac_real rac_mpe_error(const rac_controller *c);

#endif
