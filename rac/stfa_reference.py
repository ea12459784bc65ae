"""Python reference of block 5: critical-mode identification by short-time Fourier analysis.

Report section 6.1 (eqs 6.1-6.5) and Figure 1.5: when the switch-on logic (block 8) fires, block
5 looks at the wing-tip signals, assumes that one (the critical) mode is excited, estimates its
frequency and the magnitude of that sine in every sensor, and picks from the model database
(block 4) the case whose stored signature is nearest in a weighted norm ("least of norm
error"); that case's matrices are the initial model of the parameter estimation (block 6).
The C core (firmware_c/src/core/rac_stfa.c) implements the same steps in the same order of
operations; tests/test_stfa.py compares the two.

Notation: p sensors, sample time dt, window of N samples, omega = w dt (rad per sample).

  y_j(k) ~ M_j sin(w k dt + Phi_j)                                                      (6.1)

(a) single sine wave regression (the frequency, common to all sensors): a sine satisfies
    y(k+1) + y(k-1) = 2 cos(w dt) y(k) exactly, so the weighted least squares of that relation
    over the window (samples k = 0..n-1, oldest first, interior k = 1..n-2) gives
      c = sum_j sum_k t_k y_j(k) [y_j(k+1) + y_j(k-1)]
          / (2 sum_j sum_k t_k [y_j(k)^2 - sigma_j^2]),   t_k = min(k, n-1-k),
      omega = acos(c).
    Any weights keep it exact for a noise-free sine. Uniform weights leave a first-order noise
    error from the two ends of the window only (the interior terms cancel between numerator
    and denominator), of order sigma / (M N) (about 5 mHz at 0.6 g, N = 40, and a bias of
    +6 mHz on a growing mode); the triangular taper t_k spreads that over the window, order
    sigma / (M N^1.5) (about 1 mHz, near the Cramer-Rao bound of 0.7 mHz): see
    docs/block5_stfa.md. White noise of variance sigma_j^2 adds sigma_j^2 per term to the
    denominator (it would pull c towards 0, the frequency up, by about sigma^2 / (M^2/2),
    0.006 Hz at 0.3 g): the known sensor noise variance is subtracted.
(b) the recursive short-time Fourier magnitude, per sensor, at that omega. The phasor
    x_hat(k) = [M sin(theta_{k+1}); M cos(theta_{k+1})] is referenced to time k+1, so that
      y_hat(k) = [1 0] x_hat(k-1)                                                       (6.3)
    is the model's value of sample k. With C^l = cos(l omega), S^l = sin(l omega)       (6.4)
    and R = [C S; -S C] (one sample of rotation),
      x_hat(k) = R x_hat(k-1)
                 + sum_{l=1}^{n} (2/N) [C^l; -S^l] {y(k-l+1) - y_hat(k-l+1)}            (6.2)
    where y_hat(k-l+1) = C^l x1 - S^l x2 of the prior R x_hat(k-1) (its model value at that
    sample) and n = min(samples seen, N). The correction is the short-time Fourier transform
    (2/N sum over the window) of the prior's residuals: its fixed point is residuals
    orthogonal to cos and sin over the window, i.e. the least-squares sine fit, and each step
    contracts the error by the window's leakage |sin(N omega) / (N sin omega)| (< 0.07 for
    every case here), so a full window of N samples gives the least-squares magnitude with no
    leakage ripple, whatever the phase. The report prints the upper limit as N+1; here the
    window holds N samples, the gain 2/N of a window of N.
      M_j(k) = sqrt(x_hat1(k)^2 + x_hat2(k)^2)                                          (6.5)
(c) signature: s = [f, m_1, ..., m_p] with f = omega / (2 pi dt) in Hz and the normalised
    magnitudes m_j = M_j / sqrt(sum_i M_i^2) (unit vector: independent of the amplitude of
    the disturbance, which the database cannot know).
(d) least-norm selection: r_i = sqrt(sum_e (w_e (s_e - d_ie))^2) over the database rows d_i,
    pick argmin r_i; "no match" (-1) when the least r_i exceeds the threshold.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ase_wire.names import DT
from plant_server.aeroelastic.statespace import least_stable
from plant_server.case import load_case

Array = NDArray[np.float64]

N_WINDOW = 40            # report: N = 40 at 80 Hz (0.5 s)
N_WINDOW_MAX = 64        # RAC_STFA_N_MAX in rac_stfa.h
P_TIP = 2                # the wing-tip LE and TE accelerometers (the first two outputs)
NO_MATCH = -1
# Sensor noise of the tip accelerometers (plant_server/aeroelastic/database.py TIP_SENSORS):
# white noise 0.003 g plus the uniform quantisation error of the 0.001 g quantum.
TIP_NOISE_VAR = 0.003**2 + 0.001**2 / 12.0
# Cases with a growing (critical) mode that block 5 chooses among: the report's 8 and lco_rbf,
# matched by its wing-tip sensors only (its roll/yaw sensors are not used by block 5).
SELECTION_CASES: tuple[str, ...] = (
    "damage_case1", "damage_case2", "damage_case3",
    "lco_case1", "lco_case2", "lco_case3", "lco_case4", "lco_case5", "lco_rbf",
)
# Weights of the signature elements (frequency per Hz, then each normalised magnitude), so
# that the residual is in units of an expected deviation. Two sets (docs/block5_stfa.md):
#  - estimation weights (the default): 1 / the estimation error after N = 40 samples from
#    0.3 g at the tip (measured: frequency 0.4-1.8 mHz, normalised magnitudes 0.2-1.0e-3).
#    They tell every case apart at its design point, lco_case1 from lco_case2 by their
#    7.1 mHz frequency difference, and give "no match" for a case flown 1 % off its speed
#    (its critical frequency moves 0.1-0.2 Hz per %).
#  - robust weights: 1 / a modelling tolerance (0.1 Hz, 0.003): a damage case flown up to
#    3 % off its speed (damage_case3: 5 %) still selects itself (its mode shape moves little
#    with speed, its frequency a lot), but lco_case1 and lco_case2 are then inside each
#    other's tolerance.
WEIGHT_FREQ_PER_HZ = 1.0 / 0.002
WEIGHT_MAG = 1.0 / 0.001
ROBUST_WEIGHT_FREQ_PER_HZ = 1.0 / 0.1
ROBUST_WEIGHT_MAG = 1.0 / 0.003
# No match above this residual (with either set): 10 expected deviations. The right case's
# residual at its design point stays below 4 (estimation weights, 9 cases x 20 seeds).
THRESHOLD = 10.0


def default_weights(p: int = P_TIP, robust: bool = False) -> Array:
    """[w_f, w_m, ..., w_m] of length 1 + p: the estimation weights, or the robust ones."""
    if robust:
        return np.array([ROBUST_WEIGHT_FREQ_PER_HZ] + [ROBUST_WEIGHT_MAG] * p)
    return np.array([WEIGHT_FREQ_PER_HZ] + [WEIGHT_MAG] * p)


def _check_window(y: Array, n_min: int) -> tuple[int, int]:
    if y.ndim != 2:
        raise ValueError("the window must be (n samples, p sensors)")
    n, p = y.shape
    if n < n_min or not 1 <= p <= 4:
        raise ValueError(f"window of {n} x {p}: need n >= {n_min} and 1 <= p <= 4")
    return n, p


def sine_cos(y: Array, noise_var: Sequence[float] | Array | None = None) -> float | None:
    """(a) Single sine wave regression: c = cos(omega) from the window y (n, p), oldest first.

    noise_var: per sensor noise variance subtracted from the power (None: no correction).

    None when there is no oscillation to fit: the noise-corrected power is not positive, or
    |c| >= 1 (no frequency strictly between 0 and Nyquist). Same order of sums as the C.
    """
    y = np.asarray(y, dtype=float)
    n, p = _check_window(y, 3)
    nv = np.zeros(p) if noise_var is None else np.asarray(noise_var, dtype=float)
    num = 0.0
    den = 0.0
    for j in range(p):
        tsum = 0.0
        for k in range(1, n - 1):
            t = float(min(k, n - 1 - k))             # triangular taper
            yk = float(y[k, j])
            num += t * (yk * (float(y[k + 1, j]) + float(y[k - 1, j])))
            den += t * (yk * yk)
            tsum += t
        den -= tsum * float(nv[j])
    if not (math.isfinite(num) and math.isfinite(den)) or den <= 0.0:
        return None
    c = num / (2.0 * den)
    if not -1.0 < c < 1.0:
        return None
    return c


def sine_omega(y: Array, noise_var: Sequence[float] | Array | None = None) -> float | None:
    """(a) The frequency in radians per sample, acos(c), or None (see sine_cos)."""
    c = sine_cos(y, noise_var)
    return None if c is None else math.acos(c)


def stfa_step(x_prev: Array, y_win: Array, omega: float, n_window: int) -> Array:
    """(b) One step of eq 6.2 for one sensor.

    x_prev: phasor x_hat(k-1) (2,); y_win: that sensor's last n <= n_window samples, oldest
    first (y_win[-1] = y(k)); omega in radians per sample. Returns x_hat(k).
    """
    y_win = np.asarray(y_win, dtype=float)
    n = y_win.shape[0]
    if n < 1 or n > n_window:
        raise ValueError("need 1 <= len(y_win) <= n_window")
    c1 = math.cos(omega)
    s1 = math.sin(omega)
    x0, x1 = float(x_prev[0]), float(x_prev[1])
    p0 = c1 * x0 + s1 * x1                # prior R x_hat(k-1), referenced to k+1
    p1 = -s1 * x0 + c1 * x1
    a0 = 0.0
    a1 = 0.0
    cl, sl = c1, s1                       # C^l, S^l for l = 1
    for lag in range(1, n + 1):
        r = float(y_win[n - lag]) - (cl * p0 - sl * p1)   # y(k-l+1) - y_hat(k-l+1)
        a0 += cl * r
        a1 -= sl * r
        cl, sl = cl * c1 - sl * s1, sl * c1 + cl * s1    # rotate on to l+1
    g = 2.0 / float(n_window)
    return np.array([p0 + g * a0, p1 + g * a1])


def magnitude(x: Array) -> float:
    """Eq 6.5."""
    return math.sqrt(float(x[0]) * float(x[0]) + float(x[1]) * float(x[1]))


def make_signature(freq_hz: float, mags: Sequence[float] | Array) -> Array:
    """(c) s = [f, M_1/|M|, ..., M_p/|M|]."""
    m = np.asarray(mags, dtype=float)
    ss = 0.0
    for v in m:
        ss += float(v) * float(v)
    if not ss > 0.0:
        raise ValueError("all magnitudes are zero")
    norm = math.sqrt(ss)
    return np.array([float(freq_hz)] + [float(v) / norm for v in m])


class Selection(NamedTuple):
    """Result of `select` (the C rac_select_result)."""

    index: int          # the selected row, or NO_MATCH when residual > threshold
    nearest: int        # the least-residual row, whatever the threshold
    residual: float     # its residual
    runner_up: float    # the second least residual (inf with one row): the margin of the pick
    second: int = NO_MATCH  # the runner-up's row (NO_MATCH with one row)


def select(sig: Array, table: Array, weights: Array, threshold: float) -> Selection:
    """(d) Least-norm selection of sig among the rows of table (n_cases, 1 + p).

    r_i = sqrt(sum_e (w_e (s_e - d_ie))^2); ties go to the lower index.
    """
    sig = np.asarray(sig, dtype=float)
    table = np.atleast_2d(np.asarray(table, dtype=float))
    w = np.asarray(weights, dtype=float)
    if table.shape[1] != sig.shape[0] or w.shape != sig.shape or table.shape[0] < 1:
        raise ValueError("signature, table rows and weights must have the same length")
    if not (np.all(np.isfinite(sig)) and np.all(np.isfinite(w)) and np.all(np.isfinite(table))
            and math.isfinite(threshold)):
        raise ValueError("non-finite signature, weights, table or threshold")
    if np.any(w < 0) or threshold < 0:
        raise ValueError("weights and threshold must be >= 0")
    best, best_r, second, second_r = 0, math.inf, 0, math.inf
    for i in range(table.shape[0]):
        acc = 0.0
        for e in range(sig.shape[0]):
            d = float(w[e]) * (float(sig[e]) - float(table[i, e]))
            acc += d * d
        r = math.sqrt(acc)
        if r < best_r:
            best, best_r, second, second_r = i, r, best, best_r
        elif r < second_r:
            second, second_r = i, r
    return Selection(best if best_r <= threshold else NO_MATCH, best, best_r, second_r,
                     second if second_r < math.inf else NO_MATCH)


@dataclass
class StfaResult:
    """What block 5 knows after one sample."""

    n: int                      # samples in the window
    valid: bool                 # a frequency and magnitudes exist
    freq_hz: float
    mags: Array                 # M_j (eq 6.5), sensor units
    phases_rad: Array           # Phi_j at the newest sample (for the study; not in the signature)


class Stfa:
    """Streaming block 5 (the C rac_stfa state): push one sample of p sensors per call."""

    def __init__(self, p: int = P_TIP, n_window: int = N_WINDOW, dt: float = DT,
                 noise_var: Sequence[float] | Array | None = None) -> None:
        if not 1 <= p <= 4 or not 3 <= n_window <= N_WINDOW_MAX or not dt > 0:
            raise ValueError("need 1 <= p <= 4, 3 <= n_window <= 64, dt > 0")
        self.p = p
        self.n_window = n_window
        self.dt = dt
        self.noise_var = np.zeros(p) if noise_var is None else np.asarray(noise_var, float)
        if self.noise_var.shape != (p,):
            raise ValueError("noise_var needs one value per sensor")
        self.reset()

    def reset(self) -> None:
        """Forget the window and the estimates (e.g. at switch-on)."""
        self.win: list[Array] = []
        self.x = np.zeros((self.p, 2))
        self._clear()

    def push(self, y: Sequence[float] | Array) -> bool:
        """Append sample y (p,), re-estimate the frequency, one eq 6.2 step per sensor.

        Returns whether an estimate exists (the C's s->valid): from the third sample on,
        while the window holds an oscillation; without one the phasors are cleared (and the
        sample still stored). A non-finite sample raises ValueError and changes nothing
        (the C returns RAC_E_NONFINITE).
        """
        yv = np.asarray(y, dtype=float)[: self.p]
        if yv.shape != (self.p,) or not np.all(np.isfinite(yv)):
            raise ValueError("a sample needs p finite values")
        self.win.append(yv.copy())
        if len(self.win) > self.n_window:
            self.win.pop(0)
        if len(self.win) < 3:
            self._clear()
            return False
        w = np.array(self.win)
        om = sine_omega(w, self.noise_var)
        if om is None:
            self._clear()
            return False
        for j in range(self.p):
            self.x[j] = stfa_step(self.x[j], w[:, j], om, self.n_window)
        self.omega = om
        self.valid = True
        return True

    def _clear(self) -> None:
        self.x[:] = 0.0
        self.omega = 0.0
        self.valid = False

    @property
    def freq_hz(self) -> float:
        return self.omega / (2.0 * math.pi * self.dt)

    @property
    def mags(self) -> Array:
        return np.array([magnitude(self.x[j]) for j in range(self.p)])

    def result(self) -> StfaResult:
        # x_hat(k) is referenced to k+1: theta_{k+1} = atan2(x1, x2); the phase at k is one
        # sample earlier.
        ph = np.array([math.atan2(self.x[j, 0], self.x[j, 1]) - self.omega
                       for j in range(self.p)])
        return StfaResult(len(self.win), self.valid, self.freq_hz, self.mags, ph)

    def signature(self) -> Array:
        if not self.valid:
            raise ValueError("no frequency estimate yet")
        return make_signature(self.freq_hz, self.mags)


# --- the database signatures (offline) ---------------------------------------------------------
def mode_signature(a: Array, c: Array, p: int = P_TIP) -> tuple[Array, complex, Array]:
    """(signature, critical eigenvalue, complex sensor response C v) of a state space (A, C).

    The critical mode is the least-stable oscillatory root (the plant's own `least_stable`).
    Its free response is y(t) = Re(a C v e^{lambda t}): every sensor oscillates at the damped
    frequency Im(lambda) with magnitude proportional to |(C v)_j|.
    """
    ev, vec = np.linalg.eig(np.asarray(a, dtype=float))
    i = least_stable(ev)
    cv = np.asarray(c, dtype=float)[:p] @ vec[:, i]
    f = abs(ev[i].imag) / (2.0 * math.pi)
    return make_signature(f, np.abs(cv)), complex(ev[i]), cv


def case_signature(case_name: str, p: int = P_TIP) -> Array:
    """The database signature [f (Hz), m_1, ..., m_p] of a case, offline, from the model.

    From the critical eigenvector of the case's ASE state space at its first p sensors (the
    wing-tip accelerometers): exact, deterministic (no noise seed, no run length, no trigger
    level), and it is what the on-line estimator converges to for a response along the
    critical mode (block 2 of the report: the database of critical modes). The estimator's
    own biases (growth within the window, noise, friction) are small and measured by the
    selection study of tests/test_stfa.py (docs/block5_stfa.md).
    """
    case = load_case(case_name)
    if p > case.n_outputs:
        raise ValueError(f"case {case_name} has {case.n_outputs} outputs, not {p}")
    sig, _, _ = mode_signature(case.a, case.c, p)
    return sig


def signature_table(names: Sequence[str] = SELECTION_CASES, p: int = P_TIP) -> Array:
    """(len(names), 1 + p): one database signature per case, in order."""
    return np.array([case_signature(n, p) for n in names])
