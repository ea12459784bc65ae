"""Python reference of the on-line RAC algorithms, written beside the report's equations.

Notation (report section 2): p outputs, m inputs, history length q.
  Y_k = [y_k; y_{k-1}; ...; y_{k-q+1}]            (pq)
  W_k = [u_{k-1}; ...; u_{k-q+1}]                  (m(q-1))
  phi_k = [Y_k; u_k; W_k]                          ((p+m)q)
  y_{k+1} = theta phi_k,  theta = [alpha, CB, -alpha P]                         (2.30)
The C core (firmware_c/src/core) implements the same steps; tests compare the two.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ase_wire.names import DT
from rac.stfa_reference import NO_MATCH, TIP_NOISE_VAR, Stfa, default_weights, select

Array = NDArray[np.float64]

SWITCH_NONE, SWITCH_IMPACT, SWITCH_GROWING, SWITCH_SUSTAINED = range(4)
LOGOFF_SQUARINGS = 6  # block 9: (J_p + I_p alpha)^(2^6), one squaring per step
PEAK_WINDOW_S = 0.25  # block 8's peak windows for the growth test
ENV_HIST = 80  # samples of |wing-tip accel| block 8 keeps
IMPACT_SETTLE_S = 0.1  # guard_gross after an impact: its reference is the peak over this time
MODE_OFF, MODE_ARMED, MODE_IDENTIFYING, MODE_ACTIVE, MODE_LOGGED_OFF, MODE_FAULT = range(6)
ID_NONE, ID_INITIAL, ID_CONVERGING, ID_CONVERGED, ID_DIVERGED, ID_REFUSED = range(6)
# How the design in use was chosen at the last switch-on (the C rac_pick_source)
PICK_NONE, PICK_SIGNATURE, PICK_UNMATCHED, PICK_PREDICTION = range(4)
PICK_KEYS = ("pick_source", "pick_residual", "select_residual", "nearest_case_id",
             "runner_up_case_id", "runner_up_residual")
"""Block 5's result at the last switch-on, as the C rac_report has it (RacReference.pick,
rac.binding.RacC.pick): residuals are weighted signature distances (-1: none), case ids 0
for none; select_residual is the nearest design's."""


@dataclass
class Design:
    """Offline design data of one case (block 4)."""

    name: str
    case_id: int
    p: int
    m: int
    q: int
    theta0: Array  # (p, (p+m)q)
    L0: Array  # (pq, pq)
    K1: Array  # (m, pq)
    K2: Array  # (m, m(q-1))
    signature: Array = field(default_factory=lambda: np.zeros(0))  # block 5: [f Hz, m_le, m_te]

    @property
    def nphi(self) -> int:
        return (self.p + self.m) * self.q


@dataclass
class Params:
    kappa: float = 0.3
    window: int = 32
    mpe_lambda: float = 1000.0
    q_weight: float = 1.0
    r_weight: float = 1.0
    switch_on_g: float = 1.5
    osc_g: float = 0.2
    growth_ratio: float = 1.2
    growth_window_s: float = 0.5
    osc_hold_s: float = 1.0
    logoff_g: float = 0.05
    logoff_time_s: float = 2.0
    u_limit_deg: Array = field(default_factory=lambda: np.array([25.0, 20.0, 10.0, 10.0]))
    dt: float = DT
    guard_regularise: bool = True
    guard_bound_adaptation: bool = True
    guard_input_reference: bool = True
    theta_trust: float = 0.2
    fade_time_s: float = 0.25
    guard_divergence: bool = True
    mpe_qr: bool = False      # eq 2.33 by QR on the window instead of Cholesky on Phi Phi^T
    diverge_ratio: float = 2.0
    diverge_grace_s: float = 0.5
    stfa_window: int = 40
    select_min_samples: int = 16
    select_threshold: float = 10.0
    # do-no-harm guards (firmware_c/src/core/rac_controller.c gate_check, check_divergence)
    guard_model_gate: bool = True
    gate_max_error: float = 0.10
    gate_min_samples: int = 16
    gate_repick: bool = False  # measured harmful: the C core's rac_params_default
    gate_need_pick: bool = True  # with a table, a design block 5 did not pick fails the gate
    gate_pick_best: int = 1  # the table's best predictor of the window flies (gate_check):
    # 1 when block 5's pick is missing or fails the gate, 2 always (0: off)
    gate_pick_margin: float = 0.3  # ... only if its error <= this x the runner-up's (0: off)
    gate_pick_error: float = 0.05  # ... and at most this (0: gate_max_error)
    guard_gross: bool = True
    gross_ratio: float = 3.0
    soft_start_n: int = 4       # the first commands after a switch-on scaled from ...
    soft_start_from: float = 0.5  # ... this up to 1 (the C core's rac_params_default: why)


def split_theta(theta: Array, p: int, m: int, q: int) -> tuple[Array, Array, Array]:
    """theta -> (alpha (p,pq), CB (p,m), alphaP (p, m(q-1)))."""
    pq = p * q
    return theta[:, :pq], theta[:, pq : pq + m], -theta[:, pq + m :]


def _chol_ok(g: Array, min_pivot_rel: float) -> bool:
    """Whether the C core's Cholesky (rac_chol_solve) accepts g: every pivot above
    min_pivot_rel times the largest diagonal entry."""
    n = g.shape[0]
    dmax = float(np.max(np.diag(g))) if n else 0.0
    if not dmax > 0:
        return False
    low = np.zeros_like(g)
    for j in range(n):
        s = g[j, j] - low[j, :j] @ low[j, :j]
        if not s > min_pivot_rel * dmax:
            return False
        low[j, j] = np.sqrt(s)
        low[j + 1:, j] = (g[j + 1:, j] - low[j + 1:, :j] @ low[j, :j]) / low[j, j]
    return True


def io_state_space(theta: Array, p: int, m: int, q: int) -> tuple[Array, Array]:
    """The I/O-history realisation of eq 2.17: X = [Y; W], X_{k+1} = A X_k + B u_k."""
    alpha, cb, alpha_p = split_theta(theta, p, m, q)
    pq, mw = p * q, m * (q - 1)
    a = np.zeros((pq + mw, pq + mw))
    a[:p, :pq] = alpha  # I_p alpha
    a[p:pq, : pq - p] = np.eye(pq - p)  # J_p (shift)
    a[:p, pq:] = -alpha_p  # -I_p alpha P
    if mw:
        a[pq + m :, pq : pq + mw - m] = np.eye(mw - m)  # J_m
    b = np.zeros((pq + mw, m))
    b[:p] = cb  # I_p CB
    if mw:
        b[pq : pq + m] = np.eye(m)  # I_m
    return a, b


class RacReference:
    """Blocks 6-9 for one case, one call of `step` per sample."""

    def __init__(self, design: Design, params: Params) -> None:
        self.d = design
        self.prm = params
        p, m, q = design.p, design.m, design.q
        self.theta = design.theta0.copy()
        self.Y = np.zeros(p * q)
        self.W = np.zeros(m * (q - 1))
        self.Yhat = np.zeros(p * q)
        self.win_phi: list[Array] = []
        self.win_y: list[Array] = []
        self.phi_prev: Array | None = None
        self.hist_fill = 0
        self.mpe_snap: tuple[Array, Array, Array] | None = None  # block 6 update under way
        self.mode = MODE_OFF
        self.id_state = ID_NONE
        self.id_error = 1.0
        self.engaged = False
        self.fault_active = False
        self.env = 0.0
        self.peaks: list[float] = []  # max |wing-tip accel| per sample, newest last
        self.osc_samples = 0
        self.switch_cause = SWITCH_NONE
        self.table: list[Design] = []       # block 5 (set_database)
        self.stfa: object | None = None
        self.select_pending = False
        self._pick_sig: Array | None = None  # block 5's signature at the last pick
        self._clear_pick()  # selected, select_residual and the rest of block 5's result
        self.fade = 0.0           # 1 -> 0: the last command faded out (fault, disengage, log-off)
        self.u_last = np.zeros(design.m)
        self.stable_samples = 0   # block 9
        self.logoff_sq = 0        # ... squarings done of the stability test under way
        self.logoff_mat = np.zeros((0, 0))
        self.n_nonfinite = 0
        self.env_ref = 0.0        # guard_divergence: envelope peak over the grace
        self.since_on = 0
        self.diverged = False
        self.divergences = 0
        self.env_on = 0.0         # guard_gross: the envelope when the loop began acting
        self.gate_pending = False  # guard_model_gate: switched on, the model not checked yet
        self.gate_error = 0.0
        self.act_n = 0            # soft start: commands sent since the switch-on
        self.gate_scan = 0        # the gate's re-pick: 1 + the block 5 row checked next
        self.gate_best = -1       # ... the row with the best error so far
        self.gate_best_error = 0.0
        self.gate_second_error = 0.0  # gate_pick_best: the runner-up's error
        self.gate_repicks = 0
        self.gate_refusals = 0
        self.gross_trips = 0

    def engage(self, on: bool) -> None:
        """Pilot engage (arm; clears a divergence latch) or disengage (off; a command in
        flight fades out over fade_time_s). A FAULT stays until the input is good again."""
        self.engaged = on
        if on:
            self.diverged = False
            if self.mode in (MODE_OFF, MODE_LOGGED_OFF):
                self.mode = MODE_ARMED
        elif self.mode != MODE_FAULT:
            if self.mode in (MODE_IDENTIFYING, MODE_ACTIVE):
                self.fade = 1.0
            self.mode = MODE_OFF

    def fault(self, active: bool) -> None:
        """Input fault: adaptation frozen, the last command faded to neutral (mode FAULT).
        Cleared: the histories restart from the new data, block 8 re-armed (a latched log-off
        stays LOGGED_OFF)."""
        if active and not self.fault_active:
            self.fault_active = True
            if self.mode in (MODE_IDENTIFYING, MODE_ACTIVE):
                self.fade = 1.0
            self.mode = MODE_FAULT
        elif not active and self.fault_active:
            self.fault_active = False
            self._reset_histories()
            # a latched log-off (divergence, refused design) stays latched: the C core's reasons
            self.mode = MODE_OFF if not self.engaged else \
                MODE_LOGGED_OFF if self.diverged else MODE_ARMED

    def _reset_histories(self) -> None:
        d = self.d
        self.Y = np.zeros(d.p * d.q)
        self.Yhat = np.zeros(d.p * d.q)
        self.W = np.zeros(d.m * (d.q - 1))
        self.u_last = np.zeros(d.m)
        self.win_phi, self.win_y = [], []
        self.phi_prev = None
        self.mpe_snap = None
        self.hist_fill = 0  # samples in Y since the reset; phi enters the window at q
        self.env = 0.0
        self.peaks = []
        self.osc_samples = 0

    def neutral_or_fade(self) -> Array:
        """Outside IDENTIFYING/ACTIVE: the last command faded by dt / fade_time_s per sample."""
        if self.fade > 0:
            self.fade = max(0.0, self.fade - self.prm.dt / self.prm.fade_time_s)
        # inside the saturation in force, as the C core (a limit lowered during the fade)
        return np.clip(self.u_last * self.fade, -self.prm.u_limit_deg, self.prm.u_limit_deg)

    # --- block 9: log-off -------------------------------------------------------------
    def open_loop_test_step(self) -> bool:
        """One step of block 9's test ||(J_p + I_p alpha)^64||_F^2 < 0.25: one of its six
        squarings per control step (the C core's cost split), the first on theta as it is
        then; True only on the sixth with a stable result; norm^2 >= 1e12 ends it unstable."""
        d = self.d
        p, pq = d.p, d.p * d.q
        if self.logoff_sq == 0:
            mat = np.zeros((pq, pq))
            mat[:p] = self.theta[:, :pq]
            mat[p:, :pq - p] = np.eye(pq - p)
            self.logoff_mat = mat
        self.logoff_mat = self.logoff_mat @ self.logoff_mat
        norm2 = float(np.sum(self.logoff_mat * self.logoff_mat))
        self.logoff_sq += 1
        if not norm2 < 1e12:
            self.logoff_sq = 0
            return False
        if self.logoff_sq < LOGOFF_SQUARINGS:
            return False
        self.logoff_sq = 0
        return norm2 < 0.25

    # --- block 5: initial model from the wing-tip signature (rac_set_database) ---------
    def set_database(self, designs: list[Design]) -> None:
        """Pick the initial model at each switch-on among `designs` (those with this p, q)
        by the least-norm match of the short-time Fourier signature (rac.stfa_reference)."""
        self.table = list(designs)
        self._sel = [i for i, d in enumerate(self.table) if d.p == self.d.p and d.q == self.d.q]
        if not self._sel:
            raise ValueError("no design with this controller's p and q")
        self._sel_sig = np.array([self.table[i].signature for i in self._sel])
        self.stfa = Stfa(p=2, n_window=self.prm.stfa_window, dt=self.prm.dt,
                         noise_var=[TIP_NOISE_VAR, TIP_NOISE_VAR])

    def _clear_pick(self) -> None:
        """Block 5's result forgotten (at a switch-on; the C core's clear_pick)."""
        self.selected = -1
        self.select_residual = 0.0
        self.pick_source = PICK_NONE
        self.pick_residual = -1.0
        self.runner_up_residual = -1.0
        self.nearest_case_id = 0
        self.runner_up_case_id = 0
        self._pick_sig = None

    @property
    def pick(self) -> dict[str, float]:
        """Block 5's result at the last switch-on (PICK_KEYS)."""
        return {k: getattr(self, k) for k in PICK_KEYS}

    def _pick_distance(self, d: Design) -> float:
        """d's weighted signature distance from this switch-on's signature (-1: none), as
        block 5 computed it for d's row (the C core's pick_distance)."""
        if self._pick_sig is None:
            return -1.0
        sig = self._pick_sig
        return select(sig, np.asarray(d.signature[:len(sig)])[None, :], default_weights(2),
                      0.0).residual

    def select_initial_model(self) -> None:
        st = self.stfa
        assert st is not None
        if not st.valid or len(st.win) < self.prm.select_min_samples:  # type: ignore[attr-defined]
            return
        self.select_pending = False
        self.pick_source = PICK_UNMATCHED  # until a match below
        sig = st.signature()  # type: ignore[attr-defined]
        r = select(sig, self._sel_sig, default_weights(2), self.prm.select_threshold)
        self._pick_sig = sig
        self.select_residual = r.residual
        self.nearest_case_id = self.table[self._sel[r.nearest]].case_id
        if r.second != NO_MATCH:
            self.runner_up_case_id = self.table[self._sel[r.second]].case_id
            self.runner_up_residual = r.runner_up
        if r.index == NO_MATCH:
            self.selected = -1
            self.pick_residual = self._pick_distance(self.d)
            return
        idx = self._sel[r.index]
        self.selected = idx
        self.pick_source = PICK_SIGNATURE
        self.pick_residual = r.residual
        d = self.table[idx]
        if d is not self.d:
            self.d = d
            self.theta = d.theta0.copy()
            self.mpe_snap = None  # an update under way was for the theta replaced here
            self.Yhat = self.Y.copy()

    # --- block 8: switch-on ----------------------------------------------------------
    def track_envelope(self, y: Array) -> None:
        """Decaying peak (0.25 s) of the wing-tip channels and the per-sample peaks."""
        peak = float(np.max(np.abs(y[:2])))
        self.env = max(self.env * float(np.exp(-self.prm.dt / 0.25)), peak)
        self.peaks = [*self.peaks, peak][-ENV_HIST:]
        self.osc_samples = self.osc_samples + 1 if self.env > self.prm.osc_g else 0

    def switch_on_cause(self) -> int:
        """Impact (|y| above switch_on_g), growing oscillation (peak over the last 0.25 s
        above osc_g and growth_ratio times the peak growth_window_s earlier) or sustained
        oscillation (envelope above osc_g for osc_hold_s)."""
        prm = self.prm
        if self.env > prm.switch_on_g:
            return SWITCH_IMPACT
        if self.env <= prm.osc_g:
            return SWITCH_NONE
        win = int(PEAK_WINDOW_S / prm.dt + 0.5)
        back = int(prm.growth_window_s / prm.dt + 0.5)
        if win >= 1 and back + win <= len(self.peaks):
            now = max(self.peaks[len(self.peaks) - win:])
            then = max(self.peaks[len(self.peaks) - back - win:len(self.peaks) - back])
            if now > prm.osc_g and now > prm.growth_ratio * then:
                return SWITCH_GROWING
        if self.osc_samples * prm.dt >= prm.osc_hold_s:
            return SWITCH_SUSTAINED
        return SWITCH_NONE

    def _window_error(self, d: Design) -> float:
        """One-step error of d's theta0 over the MPE window (the C core's rac_mpe_error_of)."""
        phi, yw = np.array(self.win_phi).T, np.array(self.win_y).T
        num = float(np.sum((yw - d.theta0 @ phi) ** 2))
        return float(np.sqrt(num / max(float(np.sum(yw * yw)), 1e-18)))

    def _gate_refuse(self) -> None:
        self.gate_pending = False
        self.mode = MODE_LOGGED_OFF
        self.id_state = ID_REFUSED
        self.diverged = True
        self.gate_refusals += 1

    def _picked_by_prediction(self, d: Design) -> None:
        """The gate's scan chose d: a pick by prediction, at d's own signature distance."""
        self.pick_source = PICK_PREDICTION
        self.pick_residual = self._pick_distance(d)

    def _gate_accept(self, d: Design) -> None:
        self.gate_pending = False
        if d is not self.d:
            self.d = d
            self.theta = d.theta0.copy()
            self.mpe_snap = None
        self.env_on = max(self.env_on, self.env)  # the loop begins acting now
        self.Yhat = self.Y.copy()

    def _gate_need(self) -> int:
        """The window columns the model gate checks: gate_min_samples, or the whole window."""
        return min(self.prm.gate_min_samples, self.prm.window)

    def gate_check(self) -> None:
        """Guard (guard_model_gate): no command until the design in use predicts the MPE
        window (open-loop data: nothing was commanded yet) to gate_max_error. One that does
        not is refused (LOGGED_OFF, ID_REFUSED, latched until the pilot engages), or with
        gate_repick replaced by the table's best predictor if that passes, the table checked
        one design per step (the C core's gate_check has the reasons). With gate_pick_best
        (1: when block 5 matched nothing or its pick fails, 2: always) the design is the
        table's best predictor, the one in hand included, if its error is at most
        gate_pick_error (0: gate_max_error) and gate_pick_margin times the runner-up's."""
        if self.select_pending or len(self.win_phi) < self._gate_need():
            return
        if self.gate_scan == 0:
            self.gate_error = self._window_error(self.d)
            unpicked = self.prm.gate_need_pick and bool(self.table) and self.selected < 0
            # gate_pick_best: the design by its prediction of the window (the C core's reasons)
            look = self.prm.gate_pick_best >= 2 or (self.prm.gate_pick_best == 1 and (
                self.selected < 0 or self.gate_error > self.prm.gate_max_error))
            if self.table and look:
                self.gate_scan, self.gate_best, self.gate_best_error = 1, -1, self.gate_error
                self.gate_second_error = float("inf")
                return
            if self.gate_error <= self.prm.gate_max_error and not unpicked:
                self._gate_accept(self.d)
            elif self.prm.gate_repick and self.table:
                self.gate_scan, self.gate_best, self.gate_best_error = 1, -1, self.gate_error
            else:
                self._gate_refuse()
            return
        row = self.gate_scan - 1
        d = self.table[self._sel[row]]
        if d is not self.d:
            e = self._window_error(d)
            if e < self.gate_best_error:
                self.gate_second_error = self.gate_best_error
                self.gate_best, self.gate_best_error = row, e
            elif e < self.gate_second_error:
                self.gate_second_error = e
        if self.gate_scan < len(self._sel):
            self.gate_scan += 1
            return
        self.gate_scan = 0
        if self.prm.gate_pick_best:
            emax = self.prm.gate_pick_error if self.prm.gate_pick_error > 0 \
                else self.prm.gate_max_error
            ok = self.gate_best_error <= emax and (
                self.prm.gate_pick_margin <= 0
                or self.gate_best_error <= self.prm.gate_pick_margin * self.gate_second_error)
            if not ok:
                self._gate_refuse()
                return
            d = self.d if self.gate_best < 0 else self.table[self._sel[self.gate_best]]
            self.gate_error = self.gate_best_error
            if self.gate_best >= 0:
                self.selected = self._sel[self.gate_best]
                self.gate_repicks += int(d is not self.d)
            self._picked_by_prediction(d)
            self._gate_accept(d)
            return
        if self.gate_best >= 0 and self.gate_best_error <= self.prm.gate_max_error:
            idx = self._sel[self.gate_best]
            self.gate_error = self.gate_best_error
            self.selected = idx
            self.gate_repicks += 1
            self._picked_by_prediction(self.table[idx])
            self._gate_accept(self.table[idx])
        else:
            self._gate_refuse()

    def _log_off_diverged(self) -> None:
        self.mode = MODE_LOGGED_OFF
        self.id_state = ID_DIVERGED
        self.fade = 1.0
        self.diverged = True
        self.divergences += 1

    def check_divergence(self) -> None:
        """Guard (guard_gross), from the first step the loop acts, grace included: the
        envelope above gross_ratio times env_on logs off at once. Guard (guard_divergence):
        the envelope above diverge_ratio times its peak over the first diverge_grace_s after
        switch-on (and above osc_g) logs off. Either fades the last command out over
        fade_time_s (as the C core does) and latches until the pilot engages again."""
        prm = self.prm
        self.since_on += 1
        if self.switch_cause == SWITCH_IMPACT and self.since_on * prm.dt <= IMPACT_SETTLE_S:
            self.env_on = max(self.env_on, self.env)  # the hit's own transient
        elif prm.guard_gross and not self.gate_pending and self.env > prm.osc_g \
                and self.env > prm.gross_ratio * self.env_on:
            self._log_off_diverged()
            self.gross_trips += 1
            return
        if self.since_on * prm.dt <= prm.diverge_grace_s:
            self.env_ref = max(self.env_ref, self.env)
            return
        if prm.guard_divergence and self.env > prm.osc_g \
                and self.env > prm.diverge_ratio * self.env_ref:
            self._log_off_diverged()

    # --- block 6: MPE (eqs 2.31-2.34) -------------------------------------------------
    def mpe_update(self) -> bool:
        """Eq 2.34, theta += kappa * dtheta, with dtheta from eq 2.33: mpe_begin then
        mpe_finish at once. Returns whether it ran."""
        return self.mpe_begin() and self.mpe_finish()

    def dtheta_of(self, Phi: Array, Yw: Array) -> Array | None:
        """dtheta of eq 2.33 on the window (Phi, Yw) at the current theta, or None when the
        C core's solve would refuse it.

        Guard (guard_regularise): dtheta minimises ||Y - theta Phi||^2 + lam ||theta - theta0||^2
        over the step, i.e. dtheta = [(Y - theta Phi) Phi^T - lam (theta - theta0)]
        (Phi Phi^T + lam I)^-1, a regularised refinement of the database model: closed-loop data
        excite little more than the oscillating mode, so Phi Phi^T alone is ill-conditioned.
        lam = mpe_lambda * trace(Phi Phi^T) / nphi keeps the guard scale-free. Without the guard
        this is the report's plain eq 2.33.
        The solve is the C core's: a Cholesky factor whose pivots must stay above 1e-12 of
        the largest diagonal entry; otherwise (plain eq 2.33 on closed-loop data, where
        Phi Phi^T is singular) the update is skipped and theta kept.
        """
        resid = Yw - self.theta @ Phi
        G = Phi @ Phi.T
        rhs = resid @ Phi.T
        lam = self.prm.mpe_lambda * (np.trace(G) / G.shape[0] + 1e-12)
        if self.prm.mpe_qr:
            # the same problem on the data: min ||A dtheta' - B|| with A = [Phi'; sqrt(lam) I],
            # B = [resid'; -sqrt(lam) (theta - theta0)'], A by QR (the C core's Givens rows);
            # skipped when min |R_ii| < 1e-6 max |R_ii|
            a, b = Phi.T, resid.T
            if self.prm.guard_regularise:
                sl = np.sqrt(lam)
                a = np.vstack([a, sl * np.eye(G.shape[0])])
                b = np.vstack([b, -sl * (self.theta - self.d.theta0).T])
            qm, rm = np.linalg.qr(a)
            dr = np.abs(np.diag(rm))
            if not (dr.max() > 0 and dr.min() >= 1e-6 * dr.max()):
                return None
            return np.linalg.solve(rm, qm.T @ b).T
        if self.prm.guard_regularise:
            G = G + lam * np.eye(G.shape[0])
            rhs = rhs - lam * (self.theta - self.d.theta0)
        if not _chol_ok(G, 1e-12):
            return None
        return np.linalg.solve(G, rhs.T).T  # G symmetric positive definite

    def mpe_begin(self) -> bool:
        """The first step of an update (the C core's rac_mpe_begin, the factor): the window
        as it is now is the update's; with mpe_qr the whole solve is made now. False when
        the solve is refused (nothing pending)."""
        Phi = np.array(self.win_phi).T  # (nphi, s)
        Yw = np.array(self.win_y).T  # (p, s)
        dtheta = self.dtheta_of(Phi, Yw)
        if dtheta is None:
            return False
        self.mpe_snap = (Phi, Yw, dtheta)
        return True

    def mpe_finish(self) -> bool:
        """The second step (rac_mpe_finish): theta += kappa dtheta from the snapshot window
        (theta has not changed since mpe_begin), the trust region, and id_error over the
        snapshot window (with mpe_qr over the window as it is now, like the C core)."""
        assert self.mpe_snap is not None
        Phi, Yw, dtheta = self.mpe_snap
        self.mpe_snap = None
        theta = self.theta + self.prm.kappa * dtheta
        if self.prm.guard_bound_adaptation:
            dev = theta - self.d.theta0
            rad = self.prm.theta_trust * np.linalg.norm(self.d.theta0)
            nd = np.linalg.norm(dev)
            if nd > rad:
                theta = self.d.theta0 + dev * (rad / nd)
        self.theta = theta
        if self.prm.mpe_qr:
            Phi, Yw = np.array(self.win_phi).T, np.array(self.win_y).T
        pred = self.theta @ Phi
        self.id_error = float(np.linalg.norm(Yw - pred) / max(np.linalg.norm(Yw), 1e-9))
        return True

    # --- block 7: MMFR (eqs 2.19-2.29) ------------------------------------------------
    def mmfr(self) -> Array:
        d = self.d
        p, m, q = d.p, d.m, d.q
        alpha0, cb0, alpha_p0 = split_theta(d.theta0, p, m, q)
        alpha, cb, alpha_p = split_theta(self.theta, p, m, q)
        u_star = -d.K1 @ self.Y - d.K2 @ self.W  # 2.23
        y_star = alpha0 @ self.Y - alpha_p0 @ self.W + cb0 @ u_star  # 2.24
        Q = self.prm.q_weight * np.eye(p)
        R = self.prm.r_weight * np.eye(m)
        rhs = cb.T @ Q @ (y_star - alpha @ self.Yhat + alpha_p @ self.W)
        if self.prm.guard_input_reference:
            # Guard (off by default): weight u - u* instead of u in eq 2.27, so that an exact
            # model gives u = u*; see firmware_c/src/core/rac_mmfr.h.
            rhs = rhs + R @ u_star
        return np.linalg.solve(R + cb.T @ Q @ cb, rhs)  # 2.29

    def estimator_update(self, u: Array) -> None:
        d = self.d
        p, m, q = d.p, d.m, d.q
        alpha0, _, _ = split_theta(d.theta0, p, m, q)
        alpha, cb, alpha_p = split_theta(self.theta, p, m, q)
        e = self.Y - self.Yhat
        nxt = np.empty_like(self.Yhat)
        nxt[:p] = alpha @ self.Yhat - alpha_p @ self.W + cb @ u + (alpha - alpha0) @ e
        nxt[p:] = self.Yhat[:-p]
        self.Yhat = nxt + d.L0 @ e  # 2.19 with 2.21

    def step(self, y: Array) -> Array:
        d = self.d
        p, m = d.p, d.m
        y = np.asarray(y[:p], dtype=float)
        if self.mode == MODE_FAULT or not np.all(np.isfinite(y)):
            # the C core's RAC_E_NONFINITE: the state untouched, the last command faded
            self.n_nonfinite += int(not np.all(np.isfinite(y)))
            return self.neutral_or_fade()
        self.Y = np.concatenate([y, self.Y[:-p]])
        self.hist_fill = min(self.hist_fill + 1, d.q)
        if self.phi_prev is not None:
            self.win_phi.append(self.phi_prev)
            self.win_y.append(y)
            if len(self.win_phi) > self.prm.window:
                self.win_phi.pop(0)
                self.win_y.pop(0)
        self.track_envelope(y)
        if self.stfa is not None:
            self.stfa.push(y[:2])  # type: ignore[attr-defined]
        cause = self.switch_on_cause() \
            if self.mode in (MODE_ARMED, MODE_LOGGED_OFF) and not self.diverged else SWITCH_NONE
        if cause != SWITCH_NONE:
            self.switch_cause = cause
            self.mode = MODE_IDENTIFYING
            self.id_state = ID_INITIAL
            self.Yhat = self.Y.copy()
            self.select_pending = self.stfa is not None
            self._clear_pick()
            self.since_on, self.env_ref = 0, 0.0
            self.stable_samples = 0
            self.logoff_sq = 0
            self.mpe_snap = None  # left over from an earlier switched-on period
            self.env_on = self.env
            # gated unless a hit on a wing that was quiet (the C core's reasons)
            hit = cause == SWITCH_IMPACT and len(self.win_phi) >= self._gate_need() \
                and self.osc_samples <= len(self.win_phi)
            self.gate_pending = self.prm.guard_model_gate and not hit
            self.gate_scan = 0
            self.act_n = 0
        if self.select_pending and self.mode in (MODE_IDENTIFYING, MODE_ACTIVE):
            self.select_initial_model()
            d = self.d
        gate_passed = False  # that step begins no MPE update (the C core's step budget)
        if self.gate_pending and self.mode in (MODE_IDENTIFYING, MODE_ACTIVE):
            self.gate_check()
            gate_passed = not self.gate_pending
            d = self.d  # a re-pick changes it
        if self.mode in (MODE_IDENTIFYING, MODE_ACTIVE):
            self.check_divergence()
        u = np.zeros(m)
        if self.mode in (MODE_IDENTIFYING, MODE_ACTIVE) and self.gate_pending:
            # the model gate's wait: surfaces neutral, the window keeps open-loop data
            self.estimator_update(u)
            self.u_last = u.copy()
        elif self.mode in (MODE_IDENTIFYING, MODE_ACTIVE):
            if len(self.win_phi) >= d.nphi // 2 and not gate_passed:
                # block 6 over two steps, like the C core: the solve begun on one (from its
                # window), theta updated on the next: 40 Hz updates
                if self.mpe_snap is None:
                    self.mpe_begin()
                elif self.mpe_finish():
                    self.id_state = ID_CONVERGED if self.id_error < 0.05 else ID_CONVERGING
                    if self.id_error < 0.05:
                        self.mode = MODE_ACTIVE
            u = self.mmfr()
            if self.act_n < self.prm.soft_start_n:
                f = self.prm.soft_start_from
                u = (f + (1.0 - f) * (self.act_n / self.prm.soft_start_n)) * u
                self.act_n += 1
            u = np.clip(u, -self.prm.u_limit_deg, self.prm.u_limit_deg)
            self.estimator_update(u)
            # block 9: log off when stable long enough and the identified open loop is stable
            self.stable_samples = self.stable_samples + 1 if self.env < self.prm.logoff_g else 0
            if self.stable_samples * self.prm.dt < self.prm.logoff_time_s:
                self.logoff_sq = 0  # a test under way is void once the wing is not quiet
            elif self.open_loop_test_step():
                self.mode = MODE_LOGGED_OFF
                self.fade = 1.0
            self.u_last = u.copy()
        else:
            u = self.neutral_or_fade()
        # a regressor with the zero history of a reset is no plant data (C core: hist_fill)
        self.phi_prev = np.concatenate([self.Y, u, self.W]) if self.hist_fill >= d.q else None
        if m * (d.q - 1):
            self.W = np.concatenate([u, self.W[:-m]])
        return u
