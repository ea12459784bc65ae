/*
 * rac_mpe.h - block 6: modal parameter estimation (report eqs 2.30-2.34), on its own state
 * (rac_mpe_state, rac_controller.h) and explicit inputs: the parameters in force, the design
 * in use (theta0) and the regressor/output pairs the controller builds from its histories.
 *
 * What: theta of y_{k+1} = theta phi_k, phi_k = [Y_k; u_k; W_k] (2.30), refined over a
 * window of s samples by theta += kappa dtheta, dtheta = (Y - theta Phi) Phi^T (Phi Phi^T)^-1
 * (2.33, 2.34); with the guards (prm.guard_regularise: a Tikhonov pull of weight
 * lam = mpe_lambda tr(Phi Phi^T)/nphi towards theta0; prm.guard_bound_adaptation: theta
 * within theta_trust ||theta0||_F of theta0). The derivation, the guards' reasons and the
 * measured choice of mpe_lambda: docs/mpe.md.
 * Inputs: p and nphi (rac_mpe_init, from the design), prm.window / kappa / mpe_lambda /
 * guard_regularise / guard_bound_adaptation / theta_trust / mpe_qr, the design's theta0,
 * (phi_{k-1}, y_k) per sample. Outputs: theta, id_error (the relative one-step prediction
 * error of theta over the window).
 * Cost: O(nphi^2) per sample to keep the running sums; an update O(nphi^3/6 + nphi^2 p +
 * nphi p) from them (with mpe_qr O(s nphi^2) Givens rotations plus O(nphi p s) for the
 * error), spread over two calls (rac_mpe_begin, rac_mpe_finish). No heap, no globals.
 */
#ifndef RAC_MPE_H
#define RAC_MPE_H

#include "rac/rac_controller.h"

/* The state for a design's p and nphi = (p + m) q: theta = its theta0, the window empty, no
   update under way, id_error 1. */
void rac_mpe_init(rac_mpe_state *m, const rac_design *d);
/* theta = theta0 of d (same p and q as rac_mpe_init's design); cancels an update under way
   (it was for the theta replaced). */
void rac_mpe_set_theta(rac_mpe_state *m, const rac_design *d);
/* Empty the window and its running sums (and cancel an update under way). */
void rac_mpe_reset(rac_mpe_state *m);
/* Drop an update under way (rac_mpe_begin done): the next call is a rac_mpe_begin. */
void rac_mpe_cancel(rac_mpe_state *m);
/* Append (phi_prev = phi_{k-1}, y = y_k) to the window of prm->window columns and to its
   running sums (G = sum phi phi^T, Sy = sum phi y^T; O(nphi^2) per sample). Rounding of the
   sliding sums is bounded: a second accumulator sums the same columns from scratch and
   replaces them every s samples. A window larger than prm->window (a parameter change) is
   restarted. */
void rac_mpe_push(rac_mpe_state *m, const rac_params *prm, const rac_real *phi_prev,
                  const rac_real *y);
/* One update of theta from the window; sets m->id_error. rac_mpe_begin + rac_mpe_finish.
 * The controller spreads an update over two control steps (the Cortex-M7 instruction
 * budget, docs/firmware.md): rac_mpe_begin snapshots the window's sums and factors
 * G + lam I (the O(nphi^3/6) half; with mpe_qr the whole QR solve, from the window as it is);
 * rac_mpe_finish, on the next step, solves with the snapshot, updates theta and sets
 * id_error (the error of the updated theta over the snapshot window; with mpe_qr over the
 * window as it is then). theta is not changed by rac_mpe_begin, and must not be changed
 * between the two (rac_mpe_set_theta cancels a pending update). m->pending: true from a
 * successful rac_mpe_begin to the next rac_mpe_finish (or cancel). RAC_E_SINGULAR (a pivot
 * or |R_ii| below its floor) and RAC_E_NONFINITE (QR: NaN/Inf in the window) leave theta
 * and id_error as they were. */
rac_status rac_mpe_update(rac_mpe_state *m, const rac_params *prm, const rac_design *d);
rac_status rac_mpe_begin(rac_mpe_state *m, const rac_params *prm, const rac_design *d);
rac_status rac_mpe_finish(rac_mpe_state *m, const rac_params *prm, const rac_design *d);
/* Relative one-step prediction error of theta over the window (a pass over it:
   O(nphi p s)); 0 for an empty window. */
rac_real rac_mpe_error(const rac_mpe_state *m, const rac_params *prm);
/* The same for a given theta: the model gate, a design's theta0 on the open-loop window. */
rac_real rac_mpe_error_of(const rac_mpe_state *m, const rac_params *prm,
                          const rac_real theta[RAC_P_MAX][RAC_NPHI_MAX]);

#endif
