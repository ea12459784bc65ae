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
 * destabilised six of the eight report cases (with the MPE at 80 Hz; at 40 Hz four are never
 * suppressed, bench/bench_guards.py), with 100 still two (lco_case1, lco_case4). At
 * 1000 theta stays next to theta0: adaptation is all but frozen, the robustness is the
 * offline design's, and the one-step error reports how well the database model predicts.
 * Guard (prm.guard_bound_adaptation): theta is kept within theta_trust * ||theta0||_F of
 * theta0. Cost of an update O(nphi^3/6 + nphi^2 p + nphi s p) from the running sums
 * (the prediction-error pass is the s term), plus O(nphi^2) per sample to keep them.
 */
#ifndef RAC_MPE_H
#define RAC_MPE_H

#include "rac/rac_controller.h"

/* Empty the window and its running sums. */
void rac_mpe_reset(rac_controller *c);
/* Append (phi_{k-1}, y_k) to the window ring buffer and its running sums (G = sum phi phi^T,
   Sy = sum phi y^T; O(nphi^2) per sample). Rounding of the sliding sums is bounded: a second
   accumulator sums the same columns from scratch and replaces them every s samples. */
void rac_mpe_push(rac_controller *c, const rac_real *phi_prev, const rac_real *y);
/* One update of theta from the window; sets c->rep.id_error. rac_mpe_begin + rac_mpe_finish.
 * The controller spreads an update over two control steps (the Cortex-M7 instruction
 * budget, docs/firmware.md): rac_mpe_begin snapshots the window's sums and factors
 * G + lam I (the O(nphi^3/6) half; with mpe_qr the whole QR solve, from the window as it is);
 * rac_mpe_finish, on the next step, solves with the snapshot, updates theta and sets
 * rep.id_error (the error of the updated theta over the snapshot window; with mpe_qr over
 * the window as it is then). theta is not changed by rac_mpe_begin, and must not be changed
 * between the two (the controller cancels a pending update when it resets theta). */
rac_status rac_mpe_update(rac_controller *c);
rac_status rac_mpe_begin(rac_controller *c);
rac_status rac_mpe_finish(rac_controller *c);
/* Relative one-step prediction error of theta over the window. */
rac_real rac_mpe_error(const rac_controller *c);

#endif
