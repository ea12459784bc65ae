"""Issue 19 study: a probation of the picked law before it is trusted (a subclass of
rac.reference.RacReference; nothing in rac/ changes, so `make test` and the C core's parameter
set are untouched).

At the step the loop would begin acting (the model gate passed, or an ungated switch-on), the
law flies at `prob_gain` times its command for `prob_n` steps (the trial). Its verdict compares
the wing-tip envelope's growth over the trial with the open-loop growth measured in the samples
just before the loop acted (block 8's 80-sample peak history, which the C core keeps: ENV_HIST):

  sigma_ol    growth rate (1/s) of the envelope over the last `prob_ol_n` open-loop samples
  sigma_trial growth rate over the trial's samples
  pass        sigma_trial <= sigma_ol - prob_margin

`prob_stat` 0: least-squares slope of log(half-cycle sliding max of |tip accel|) over each
segment; 1: the ratio of the last cycle's peak to the first cycle's peak of each segment (an
amplitude ratio at roughly equal phase, one cycle = the design's signature frequency).

A passed trial is followed, with `prob_gain2` > 0, by a second stage at that gain and length,
judged the same way, and then by a ramp to full gain over `prob_ramp_n` steps. A failed stage
either refuses (prob_fail 0: mode LOGGED_OFF, id_state REFUSED, the trial command faded,
latched, as the model gate's refusal) or (prob_fail 1) puts block 5's runner-up design in and
tries it (one retry), then refuses. `prob_skip_quiet`: a switch-on whose open-loop envelope
was below `prob_quiet_g` before it (an impact on a quiet wing) is trusted without a trial, as the
gate trusts it.

The probe variant (`prob_probe` 1) replaces the law trial by an open-loop-safe probe: no law
command; a sinusoid of `probe_deg` degrees on the surfaces at the design's signature
frequency for `prob_n` steps, and the phase of the tip response against the law's own
command for that motion is judged (see ProbationRef._probe_verdict).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rac.reference import (ID_REFUSED, MODE_ACTIVE, MODE_IDENTIFYING, MODE_LOGGED_OFF,
                           SWITCH_IMPACT, Params, RacReference)

TRIAL, STAGE2, RAMP, TRUSTED = 1, 2, 3, 4


@dataclass
class ProbationParams(Params):
    prob_on: bool = False
    prob_gain: float = 0.2
    prob_n: int = 20          # steps (80 Hz): 0.25 s
    prob_gain2: float = 0.0   # a second stage at this gain (0: none)
    prob_ramp_n: int = 4
    prob_ol_n: int = 32       # open-loop samples for sigma_ol (the 80-sample history bounds it)
    prob_stat: int = 0        # 0 slope fit, 1 cycle-peak ratio
    prob_margin: float = 0.0  # 1/s
    prob_fail: int = 0        # 0 refuse, 1 the runner-up once, then refuse
    prob_skip_quiet: bool = True
    prob_quiet_g: float = 0.2
    prob_delay: int = 0       # trial samples skipped by the fit (the surfaces' lag)
    prob_law: int = 1         # trial command: 1 the design's linear law u* = -K1 Y - K2 W on its
    # own (unscaled) command history, times the gain; 0 the MMFR command times the gain (whose
    # history W then holds the scaled commands: at low gain that tests -K1 Y alone)
    prob_keep: bool = False   # after the trial, block 7 stays on its own states (the ramp to 1
    # and on; at gain 1 they are fed the commands sent): no hand-over to the real W, Yhat
    prob_notch: bool = False  # also judge the tip signal with the critical frequency notched out
    prob_notch_r: float = 0.9  # the notch's pole radius
    prob_notch_margin: float = 0.0  # 1/s: pass needs sigma_notch_trial <= sigma_notch_ol + this
    prob_notch_delay: int = 4  # trial samples the notched fit skips (the command's onset)
    prob_probe: bool = False
    probe_deg: float = 0.5


class ProbationRef(RacReference):
    def __init__(self, design, params) -> None:  # type: ignore[no-untyped-def]
        self.pr_state = 0
        self.pr_k = 0
        self.pr_gain = 1.0
        self.pr_sigma_ol = 0.0
        self.pr_sigma_trial = 0.0
        self.pr_tried = 0
        self.pr_refusals = 0
        self.pr_passes = 0
        self.pr_log: list[tuple[str, float, float]] = []  # (design, sigma_ol, sigma_trial)
        self.pr_hist: list[float] = []  # every sample's peak (only the last 80 are used)
        self.pr_raw: list[np.ndarray] = []  # the two wing-tip samples (the last 80)
        self.pr_nlog: list[tuple[float, float]] = []
        self.pr_W = np.zeros(0)  # the law's own command history during a trial (prob_law 1)
        self.pr_Yhat = np.zeros(0)  # ... and its estimator's state
        super().__init__(design, params)

    # --- bookkeeping -------------------------------------------------------------
    def _clear_pick(self) -> None:  # called at every switch-on
        super()._clear_pick()
        self.pr_state = 0
        self.pr_k = 0
        self.pr_tried = 0

    def track_envelope(self, y):  # type: ignore[no-untyped-def]
        super().track_envelope(y)
        self.pr_hist.append(self.peaks[-1])
        self.pr_raw.append(np.asarray(y[:2], dtype=float).copy())
        if len(self.pr_hist) > 80:
            self.pr_hist.pop(0)
            self.pr_raw.pop(0)

    def _half(self) -> int:
        f = float(self.d.signature[0]) if len(self.d.signature) else 6.0
        return max(2, int(round(1.0 / (2.0 * f * self.prm.dt))))

    def _sigma(self, seg: list[float]) -> float:
        """Growth rate (1/s) of the envelope over the samples seg (oldest first)."""
        h = self._half()
        dt = self.prm.dt
        if self.prm.prob_stat == 1:
            c = 2 * h
            if len(seg) < c + 2:
                return 0.0
            a0, a1 = max(seg[:c]), max(seg[-c:])
            return math.log(max(a1, 1e-9) / max(a0, 1e-9)) / ((len(seg) - c) * dt)
        env = [max(seg[j - h + 1:j + 1]) for j in range(h - 1, len(seg))]
        if len(env) < 3:
            return 0.0
        t = np.arange(len(env)) * dt
        z = np.log(np.maximum(env, 1e-9))
        tc = t - t.mean()
        return float(tc @ (z - z.mean()) / (tc @ tc))

    def _start_trial(self, gain: float) -> None:
        self.pr_k = 0
        self.pr_gain = gain
        if self.pr_state != STAGE2 or self.pr_W.size != self.W.size:
            self.pr_W = self.W.copy()  # a second stage keeps the law's own history
            self.pr_Yhat = self.Yhat.copy()

    # --- the loop begins acting ----------------------------------------------------
    def _begin(self) -> None:
        """The loop acts from this step: measure the open-loop growth, start the trial."""
        prm = self.prm
        seg = self.pr_hist[-prm.prob_ol_n:]  # y_k is open loop too: the command acts on y_k+1
        quiet = max(seg[:-1] or [0.0]) <= prm.prob_quiet_g and self.switch_cause == SWITCH_IMPACT
        if prm.prob_skip_quiet and quiet:
            self.pr_state = TRUSTED
            self.pr_gain = 1.0
            self.pr_W, self.pr_Yhat = self.W.copy(), self.Yhat.copy()
            return
        self.pr_sigma_ol = self._sigma(seg)
        self.pr_state = TRIAL
        self._start_trial(prm.prob_gain)

    def _verdict(self) -> bool:
        prm = self.prm
        n = self.pr_k
        seg = self.pr_hist[-(n + 1):]  # y_k (the last open-loop sample) .. y_k+n
        seg = seg[1 + prm.prob_delay:] if prm.prob_stat == 0 else seg
        s = self._sigma(seg)
        self.pr_sigma_trial = s
        self.pr_log.append((self.d.name, self.pr_sigma_ol, s))
        ok = s <= self.pr_sigma_ol - prm.prob_margin
        if prm.prob_notch:
            ok_n = self._notch_verdict(n)
            ok = ok and ok_n
        return ok

    def _notch_verdict(self, n: int) -> bool:
        """The growth of the tip signal with the critical frequency notched out, over the trial
        against the open-loop samples before it: a law that drives another mode shows here
        long before that mode reaches the envelope."""
        prm = self.prm
        f0 = float(self._pick_sig[0]) if self._pick_sig is not None and len(self._pick_sig) \
            else float(self.d.signature[0])
        w = 2.0 * math.pi * f0 * prm.dt
        c, r = math.cos(w), prm.prob_notch_r
        b = (1.0, -2.0 * c, 1.0)
        a1, a2 = -2.0 * r * c, r * r
        raw = np.array(self.pr_raw)  # (k, 2), oldest first
        out = np.zeros(len(raw))
        for ch in range(2):
            x1 = x2 = y1 = y2 = 0.0
            for i, x in enumerate(raw[:, ch]):
                yv = b[0] * x + b[1] * x1 + b[2] * x2 - a1 * y1 - a2 * y2
                x2, x1, y2, y1 = x1, x, y1, yv
                out[i] = max(out[i], abs(yv))
        seg_t = list(out[len(out) - n + prm.prob_notch_delay:])
        ol_end = len(out) - n  # the last open-loop sample + 1
        seg_o = list(out[max(12, ol_end - prm.prob_ol_n):ol_end])  # 12 samples: the notch settles
        st, so = self._sigma(seg_t), self._sigma(seg_o)
        self.pr_nlog.append((so, st))
        return st <= so + prm.prob_notch_margin

    def _refuse(self) -> None:
        self.mode = MODE_LOGGED_OFF
        self.id_state = ID_REFUSED
        self.fade = 1.0
        self.diverged = True
        self.gate_refusals += 1
        self.pr_refusals += 1
        self.pr_state = 0

    def _runner_up(self) -> bool:
        cid = int(self.runner_up_case_id)
        if not self.table or cid <= 0:
            return False
        cands = [self.table[i] for i in self._sel if self.table[i].case_id == cid]
        if not cands or cands[0] is self.d:
            return False
        d = cands[0]
        self.d = d
        self.theta = d.theta0.copy()
        self.mpe_snap = None
        self.Yhat = self.Y.copy()
        return True

    def check_divergence(self) -> None:
        super().check_divergence()
        prm = self.prm
        if not prm.prob_on or self.mode not in (MODE_IDENTIFYING, MODE_ACTIVE) \
                or self.gate_pending:
            return
        if self.pr_state == 0:
            self._begin()
            return
        if self.pr_state in (TRIAL, STAGE2) and self.pr_k >= prm.prob_n:
            if self._verdict():
                self.pr_passes += 1
                if self.pr_state == TRIAL and prm.prob_gain2 > 0:
                    self.pr_state = STAGE2
                    self._start_trial(prm.prob_gain2)
                else:
                    self.pr_state = RAMP
                    self.pr_k = 0
            elif prm.prob_fail == 1 and self.pr_tried == 0 and self._runner_up():
                self.pr_tried = 1
                self.pr_state = TRIAL
                self._start_trial(prm.prob_gain)
            else:
                self._refuse()

    def mmfr(self):  # type: ignore[no-untyped-def]
        prm = self.prm
        shadow = self.pr_state in (TRIAL, STAGE2) or (prm.prob_keep and self.pr_state in (
            RAMP, TRUSTED) and self.pr_W.size == self.W.size and self.pr_Yhat.size)
        if prm.prob_on and prm.prob_law == 1 and shadow:
            # block 7 on its own states (W, Yhat) fed its unscaled command: the loop's gain is
            # the trial gain at the plant's input only (linear_gain.py's loop)
            d = self.d
            w_real, yh_real = self.W, self.Yhat
            self.W, self.Yhat = self.pr_W, self.pr_Yhat
            law = super().mmfr()
            self.estimator_update(law)
            self.pr_Yhat = self.Yhat
            if self.pr_W.size:
                self.pr_W = np.concatenate([law, self.pr_W[:-d.m]])
            self.W, self.Yhat = w_real, yh_real
            if self.pr_state == RAMP:
                g0 = prm.prob_gain2 if prm.prob_gain2 > 0 else prm.prob_gain
                if self.pr_k >= prm.prob_ramp_n:
                    self.pr_state = TRUSTED
                    return law
                self.pr_k += 1
                return (g0 + (1.0 - g0) * self.pr_k / (prm.prob_ramp_n + 1)) * law
            if self.pr_state == TRUSTED:
                return law
            self.pr_k += 1
            return self.pr_gain * law
        u = super().mmfr()
        if not prm.prob_on:
            return u
        if self.pr_state in (TRIAL, STAGE2):
            self.pr_k += 1
            return self.pr_gain * u
        if self.pr_state == RAMP:
            g0 = prm.prob_gain2 if prm.prob_gain2 > 0 else prm.prob_gain
            if self.pr_k >= prm.prob_ramp_n:
                self.pr_state = TRUSTED
                return u
            self.pr_k += 1
            return (g0 + (1.0 - g0) * self.pr_k / (prm.prob_ramp_n + 1)) * u
        return u
