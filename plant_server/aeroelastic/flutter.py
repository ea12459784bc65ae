"""Flutter solvers on tabulated generalised aerodynamic forces: p-k (Hassig) and g (Chen).

References
----------
[Has]  H.J. Hassig, "An approximate true damping solution of the flutter equation by determinant
       iteration", J. Aircraft 8(11), 1971, 885-889 (the British p-k method).
[Chen] P.C. Chen, "Damping perturbation method for flutter solution: the g-method", AIAA J.
       38(9), 2000, 1519-1524 (first-order damping perturbation of Q about p = ik; exact at
       zero damping).
[HP]   D.H. Hodges, G.A. Pierce, "Introduction to Structural Dynamics and Aeroelasticity",
       2nd ed., Cambridge 2011, sections 5.5-5.6 (typical-section p-k example).

Equation of motion and conventions
----------------------------------
    M eta'' + C eta' + K (1 + i g_s) eta = q_dyn Q(p) eta,    q_dyn = rho V^2 / 2,
with p = s b_ref / V the nondimensional Laplace variable and Q tabulated on the imaginary axis,
Q(ik) on k_grid (k = omega b_ref / V), interpolated per element with a cubic spline in k
(scipy CubicSpline, not-a-knot). Outside [k_grid[0], k_grid[-1]] it is continued by the
spline's second-order Taylor polynomial at the end point (so that q_dyn Q stays bounded as
V -> 0, like the apparent mass) and the point is flagged in `FlutterResult.extrapolated`.

Hysteretic damping g_struct (per mode): the matrix D_h = diag(g_struct) K, entered as the
equivalent viscous damping D_h / omega at the root's own frequency omega = k V / b_ref (exact
on the imaginary axis; dropped for aperiodic roots, k < 1e-9).

p-k [Has]: at the root's current k, with Q(ik) = Q_R + i Q_I,
    [ (V/b)^2 M p^2 + ((V/b)(C + D_h/omega) - q_dyn Q_I/k) p + K - q_dyn Q_R ] x = 0
(Q_I/k -> dQ_I/dk at k = 0), a real quadratic eigenproblem; k is iterated to k = Im p.

g-method [Chen]: p = g + ik with the first-order damping perturbation
    Q(p) ~ Q(ik) + g Q'(ik),    Q'(ik) = dQ/dp at p = ik = -i dQ/dk,
    [ (V/b)^2 M p^2 + (V/b)(C + D_h/omega) p + K - q_dyn (Q(ik) + (p - ik) Q'(ik)) ] x = 0,
a complex quadratic eigenproblem at each k (Chen's g-method equation with g = Re p). Roots are
the k where the eigenvalue g is real: here they are found per mode by driving Im(p) - k to zero
(the fixed point k <- Im p, which converges quadratically in the damping), instead of Chen's
linear interpolation between sweep points; `g_method_sweep` gives Chen's raw sweep.
At zero damping both equations are exact, so both methods give the same flutter points.

Reported per root (both methods): p = s b/V, frequency f = Im(s)/(2 pi) [Hz],
damping g = 2 Re(p)/Im(p) = 2 sigma/omega (Hassig's 2 gamma; ~ 2 zeta for light damping;
POSITIVE = UNSTABLE). For an aperiodic root (Im p = 0) the frequency is 0 and the damping is
reported as 2 Re(p)/|p| = +-2 (the 2 zeta limit), so it stays bounded.

Mode tracking: each in-vacuo mode is followed from the first speed (reached from the in-vacuo
root by ramping q_dyn in five steps) along the speeds: a linear predictor in the physical s,
then Newton's method on the bordered system [T(p) x = 0, v^H x = 1] with k updated to Im p at
every step (v = the previous eigenvector). A root whose eigenvector correlates poorly with the
previous one (MAC < 0.3), or that coincides with another mode's root, or that does not converge,
is recomputed by the classical full-eigenproblem iteration, choosing the root by MAC and
distance to the prediction.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray
from scipy.interpolate import CubicSpline
from scipy.optimize import brentq

FArray = NDArray[np.float64]
CArray = NDArray[np.complex128]
BArray = NDArray[np.bool_]

__all__ = [
    "FlutterResult",
    "FlutterSystem",
    "g_method",
    "g_method_sweep",
    "pk_method",
    "plot_vg_vf",
    "plot_vg_vf_compare",
    "refine_crossings",
]

K_TINY = 1e-9          # below this k a root is aperiodic
MAC_MIN = 0.3          # eigenvector correlation below which a tracked root is re-identified
RAMP = (0.1, 0.3, 0.55, 0.8, 1.0)


# --------------------------------------------------------------------------------------------
# Tabulated aerodynamics
# --------------------------------------------------------------------------------------------
class GafInterpolator:
    """Cubic-spline interpolation of Q(ik) in k, element by element, with its k-derivative."""

    def __init__(self, k: FArray, q: CArray) -> None:
        self.x = np.asarray(k, dtype=float)
        sp = CubicSpline(self.x, np.asarray(q, dtype=complex), axis=0)
        self.c = np.asarray(sp.c, dtype=complex)                  # (4, nint, n, m)
        self.nint = self.c.shape[1]
        self._ends: list[tuple[float, CArray, CArray, CArray]] = []
        for x0 in (self.x[0], self.x[-1]):
            self._ends.append((float(x0), sp(x0), sp(x0, 1), sp(x0, 2)))

    def __call__(self, k: ArrayLike) -> tuple[CArray, CArray, BArray]:
        """(Q(k), dQ/dk(k), extrapolated) for k of shape (m,): arrays (m, n, n)."""
        kq = np.atleast_1d(np.asarray(k, dtype=float))
        idx = np.clip(np.searchsorted(self.x, kq, side="right") - 1, 0, self.nint - 1)
        dx = (kq - self.x[idx])[:, None, None]
        c = self.c[:, idx]
        q = ((c[0] * dx + c[1]) * dx + c[2]) * dx + c[3]
        dq = (3.0 * c[0] * dx + 2.0 * c[1]) * dx + c[2]
        lo = kq < self.x[0]
        hi = kq > self.x[-1]
        for mask, (x0, v, d1, d2) in ((lo, self._ends[0]), (hi, self._ends[1])):
            if np.any(mask):
                h = (kq[mask] - x0)[:, None, None]
                q[mask] = v + d1 * h + 0.5 * d2 * h * h
                dq[mask] = d1 + d2 * h
        return q, dq, lo | hi


@dataclass
class FlutterSystem:
    """Structure + tabulated aerodynamics for a flutter analysis.

    M, K        (n, n) generalised mass and stiffness,
    k_grid      (nk,) increasing reduced frequencies k = omega b_ref / V (include 0),
    Q           (nk, n, n) complex GAF: generalised aerodynamic force = q_dyn Q(ik) eta,
    b_ref       reference semichord [m] of k_grid,
    rho         air density [kg/m^3],
    C           (n, n) viscous structural damping (optional),
    g_struct    (n,) hysteretic structural damping per coordinate: D_h = diag(g_struct) K
                (for modal coordinates with diagonal K: g per mode) (optional),
    mach        Mach number of the aerodynamics (label only),
    mode_names  names of the coordinates (labels only).
    """

    M: FArray
    K: FArray
    k_grid: FArray
    Q: CArray
    b_ref: float
    rho: float
    C: FArray | None = None
    g_struct: FArray | None = None
    mach: float | None = None
    mode_names: Sequence[str] | None = None
    _interp: GafInterpolator | None = field(default=None, init=False, repr=False)

    def __post_init__(self) -> None:
        self.M = np.asarray(self.M, dtype=float)
        self.K = np.asarray(self.K, dtype=float)
        self.k_grid = np.asarray(self.k_grid, dtype=float)
        self.Q = np.asarray(self.Q, dtype=complex)
        n = self.M.shape[0]
        if self.M.shape != (n, n) or self.K.shape != (n, n):
            raise ValueError("M and K must be square and of one size")
        if self.Q.shape != (self.k_grid.size, n, n):
            raise ValueError(f"Q must have shape ({self.k_grid.size}, {n}, {n})")
        if self.k_grid.size < 4 or np.any(np.diff(self.k_grid) <= 0):
            raise ValueError("k_grid must be strictly increasing with at least 4 points")
        if self.b_ref <= 0 or self.rho <= 0:
            raise ValueError("b_ref and rho must be positive")
        if self.C is not None:
            self.C = np.asarray(self.C, dtype=float)
            if self.C.shape != (n, n):
                raise ValueError("C must be (n, n)")
        if self.g_struct is not None:
            g = np.asarray(self.g_struct, dtype=float)
            self.g_struct = np.full(n, float(g)) if g.ndim == 0 else g
            if self.g_struct.shape != (n,):
                raise ValueError("g_struct must be a scalar or (n,)")
        self._interp = GafInterpolator(self.k_grid, self.Q)

    @property
    def n(self) -> int:
        return int(self.M.shape[0])

    def gaf(self, k: ArrayLike) -> tuple[CArray, CArray, BArray]:
        """Interpolated (Q(ik), dQ/dk, extrapolated) at reduced frequencies k, (m, n, n)."""
        assert self._interp is not None
        return self._interp(k)

    def viscous(self) -> FArray:
        return np.zeros_like(self.M) if self.C is None else self.C

    def hysteretic(self) -> FArray:
        return np.zeros_like(self.K) if self.g_struct is None else self.g_struct[:, None] * self.K

    def in_vacuo(self) -> tuple[FArray, FArray]:
        """Undamped natural frequencies [rad/s] (ascending) and mode shapes (n, n) columns."""
        lam, vec = sla.eig(self.K, self.M)
        lam = lam.real
        order = np.argsort(lam)
        vec = np.real(vec[:, order])
        vec = vec / np.linalg.norm(vec, axis=0)
        return np.sqrt(np.clip(lam[order], 0.0, None)), vec


# --------------------------------------------------------------------------------------------
# Results
# --------------------------------------------------------------------------------------------
@dataclass
class FlutterResult:
    """Roots per speed and tracked mode.

    velocities (nv,) [m/s]; freq_hz, damping (nv, nm) (damping g = 2 Re p / Im p, positive
    unstable); p (nv, nm) complex nondimensional roots p = s b_ref/V; k = Im p;
    eigenvectors (nv, nm, n); converged, extrapolated (nv, nm) flags; modes (nm,) the in-vacuo
    mode index of each tracked root (ascending in-vacuo frequency); method "pk" or "g".
    """

    velocities: FArray
    freq_hz: FArray
    damping: FArray
    p: CArray
    eigenvectors: CArray
    converged: BArray
    extrapolated: BArray
    modes: NDArray[np.int64]
    method: str
    b_ref: float
    mach: float | None = None

    @property
    def k(self) -> FArray:
        return np.abs(self.p.imag)

    def crossings(self, include_aperiodic: bool = False) -> list[tuple[float, float, int]]:
        """Zero-damping crossings from stable (g < 0) to unstable (g >= 0), lowest speed first.

        Each is (speed_mps, frequency_hz, mode) with speed and frequency linearly interpolated
        between the bracketing speeds and `mode` the in-vacuo mode index. A crossing into an
        aperiodic root (frequency 0 on the unstable side: divergence) is left out unless
        include_aperiodic. `refine_crossings` converges them to the exact zero-damping speed.
        """
        out: list[tuple[float, float, int]] = []
        v = self.velocities
        for j in range(self.damping.shape[1]):
            g = self.damping[:, j]
            f = self.freq_hz[:, j]
            for i in range(len(v) - 1):
                if not (np.isfinite(g[i]) and np.isfinite(g[i + 1])):
                    continue
                if g[i] < 0.0 <= g[i + 1]:
                    if not include_aperiodic and (f[i + 1] <= 0.0):
                        continue
                    t = -g[i] / (g[i + 1] - g[i])
                    out.append((float(v[i] + t * (v[i + 1] - v[i])),
                                float(f[i] + t * (f[i + 1] - f[i])), int(self.modes[j])))
        out.sort(key=lambda c: c[0])
        return out

    def as_dict(self) -> dict[str, object]:
        """Plain-JSON summary (lists and floats) for provenance records."""
        return {
            "method": self.method, "b_ref_m": self.b_ref, "mach": self.mach,
            "velocities_mps": self.velocities.tolist(), "modes": self.modes.tolist(),
            "freq_hz": self.freq_hz.tolist(), "damping": self.damping.tolist(),
            "converged": self.converged.tolist(), "extrapolated": self.extrapolated.tolist(),
            "crossings": [{"speed_mps": v, "frequency_hz": f, "mode": m}
                          for v, f, m in self.crossings()],
        }


def _damping_freq(p: CArray, v: float | FArray, b: float) -> tuple[FArray, FArray]:
    kk = np.abs(p.imag)
    osc = kk > K_TINY
    absp = np.abs(p)
    with np.errstate(divide="ignore", invalid="ignore"):
        g = np.where(osc, 2.0 * p.real / np.where(osc, kk, 1.0),
                     np.where(absp > 0, 2.0 * p.real / np.where(absp > 0, absp, 1.0), 0.0))
    f = np.where(osc, kk * v / (2.0 * np.pi * b), 0.0)
    return np.asarray(g, dtype=float), np.asarray(f, dtype=float)


# --------------------------------------------------------------------------------------------
# The two eigenproblems as quadratic matrix polynomials in p: T(p) = A2 p^2 + A1 p + A0
# --------------------------------------------------------------------------------------------
def _coeffs(sys_: FlutterSystem, method: str, v: float, q_dyn: float, k: FArray
            ) -> tuple[FArray, CArray, CArray, BArray]:
    vb = v / sys_.b_ref
    qk, dq, extra = sys_.gaf(k)
    kk = k[:, None, None]
    osc = kk > K_TINY
    omega = np.where(osc, kk * vb, 1.0)
    ceff = sys_.viscous()[None] + np.where(osc, sys_.hysteretic()[None] / omega, 0.0)
    a2 = vb * vb * sys_.M
    if method == "pk":
        # [Has]: aerodynamic damping Q_I/k acting on p; Q_I/k -> dQ_I/dk as k -> 0.
        qik = np.where(osc, qk.imag / np.where(osc, kk, 1.0), dq.imag)
        a1 = (vb * ceff - q_dyn * qik).astype(complex)
        a0 = (sys_.K[None] - q_dyn * qk.real).astype(complex)
    elif method == "g":
        # [Chen]: Q(p) ~ Q(ik) + (p - ik) Q'(ik), Q' = dQ/dp = -i dQ/dk.
        qp = -1j * dq
        a1 = vb * ceff - q_dyn * qp
        a0 = sys_.K[None] - q_dyn * qk + q_dyn * (1j * kk) * qp
    else:
        raise ValueError(f"unknown method {method!r}")
    return a2, a1, a0, extra


def _mac(x: CArray, y: CArray) -> FArray:
    """Modal assurance criterion |x^H y|^2/(|x|^2 |y|^2) along the last axis."""
    num = np.abs(np.sum(np.conj(x) * y, axis=-1)) ** 2
    den = np.sum(np.abs(x) ** 2, axis=-1) * np.sum(np.abs(y) ** 2, axis=-1)
    return np.asarray(num / np.where(den > 0, den, 1.0), dtype=float)


def _newton(sys_: FlutterSystem, method: str, v: float, q_dyn: float, p: CArray, x: CArray,
            vref: CArray, maxit: int = 40, tol: float = 1e-10
            ) -> tuple[CArray, CArray, BArray]:
    """Batched Newton on [T(p) x = 0, vref^H x = 1] with k = |Im p| refreshed every step."""
    p = p.astype(complex).copy()
    x = x.astype(complex).copy()
    m, n = x.shape
    done = np.zeros(m, dtype=bool)
    vh = np.conj(vref)
    x = x / np.sum(vh * x, axis=1)[:, None]
    for _ in range(maxit):
        act = np.flatnonzero(~done)
        if act.size == 0:
            break
        pa, xa = p[act], x[act]
        a2, a1, a0, _ = _coeffs(sys_, method, v, q_dyn, np.abs(pa.imag))
        pp = pa[:, None, None]
        t = a2[None] * pp * pp + a1 * pp + a0
        tp = 2.0 * a2[None] * pp + a1
        jac = np.zeros((act.size, n + 1, n + 1), dtype=complex)
        jac[:, :n, :n] = t
        jac[:, :n, n] = np.einsum("mij,mj->mi", tp, xa)
        jac[:, n, :n] = vh[act]
        rhs = np.zeros((act.size, n + 1), dtype=complex)
        rhs[:, :n] = -np.einsum("mij,mj->mi", t, xa)
        rhs[:, n] = 1.0 - np.sum(vh[act] * xa, axis=1)
        try:
            sol = np.linalg.solve(jac, rhs[..., None])[..., 0]
        except np.linalg.LinAlgError:
            break
        dx, dp = sol[:, :n], sol[:, n]
        lim = np.maximum(0.5 * np.abs(pa), 0.05)
        big = np.abs(dp) > lim
        scale = np.where(big, lim / np.where(big, np.abs(dp), 1.0), 1.0)
        pa = pa + scale * dp
        xa = xa + scale[:, None] * dx
        neg = pa.imag < 0.0
        if np.any(neg):
            pa = np.where(neg, np.conj(pa), pa)
            xa = np.where(neg[:, None], np.conj(xa), xa)
            xa = xa / np.sum(vh[act] * xa, axis=1)[:, None]
        p[act], x[act] = pa, xa
        conv = (~big) & (np.abs(dp) <= tol * np.maximum(np.abs(pa), 1e-6))
        done[act[conv]] = True
    return p, x, done


def _full_track(sys_: FlutterSystem, method: str, v: float, q_dyn: float, p_pred: complex,
                x_ref: CArray, maxit: int = 60, tol: float = 1e-10
                ) -> tuple[complex, CArray, bool]:
    """Classical iteration: full quadratic eigenproblem at k, pick the root, k <- Im p."""
    n = x_ref.size
    k = abs(p_pred.imag)
    best_p, best_x = p_pred, x_ref
    scale_p = abs(p_pred) + 0.05
    for it in range(maxit):
        a2, a1, a0, _ = _coeffs(sys_, method, v, q_dyn, np.array([k]))
        a2i = np.linalg.inv(a2)
        comp = np.zeros((2 * n, 2 * n), dtype=complex)
        comp[:n, n:] = np.eye(n)
        comp[n:, :n] = -a2i @ a0[0]
        comp[n:, n:] = -a2i @ a1[0]
        lam, vec = np.linalg.eig(comp)
        cand = lam.imag >= -1e-12 * (np.abs(lam) + 1.0)
        if not np.any(cand):
            return best_p, best_x, False
        lam, vec = lam[cand], vec[:n, cand].T
        score = _mac(vec, x_ref[None, :]) - 0.5 * np.abs(lam - p_pred) / scale_p
        j = int(np.argmax(score))
        best_p, best_x = complex(lam[j]), vec[j]
        k_new = abs(best_p.imag)
        if abs(k_new - k) <= tol * max(k_new, 1e-6):
            return best_p, best_x, True
        # Plain fixed point; relax if it starts to oscillate.
        k = k_new if it < 20 else 0.5 * (k + k_new)
    return best_p, best_x, False


def _solve_speed(sys_: FlutterSystem, method: str, v: float, q_dyn: float, p_pred: CArray,
                 x_prev: CArray) -> tuple[CArray, CArray, BArray]:
    """All tracked roots at one speed: Newton, then checks, then the full-eig fallback."""
    vref = x_prev / np.linalg.norm(x_prev, axis=1)[:, None]
    p, x, ok = _newton(sys_, method, v, q_dyn, p_pred, x_prev, vref)
    bad = ~ok | (_mac(x, x_prev) < MAC_MIN) | ~np.isfinite(p)
    bad |= _duplicates(p, x)
    for j in np.flatnonzero(bad):
        pj, xj, okj = _full_track(sys_, method, v, q_dyn, complex(p_pred[j]), x_prev[j])
        p[j], x[j], ok[j] = pj, xj, okj
    dup = _duplicates(p, x)
    if np.any(dup):
        mac_prev = _mac(x, x_prev)
        for i, j in _dup_pairs(p, x):
            worse = i if mac_prev[i] < mac_prev[j] else j
            ok[worse] = False
    return p, x, ok


def _dup_pairs(p: CArray, x: CArray) -> list[tuple[int, int]]:
    m = p.size
    pairs = []
    for i in range(m):
        for j in range(i + 1, m):
            tol = 1e-6 * max(abs(p[i]), abs(p[j]), 1e-6)
            if abs(p[i] - p[j]) <= tol and _mac(x[i], x[j]) > 0.99:
                pairs.append((i, j))
    return pairs


def _duplicates(p: CArray, x: CArray) -> BArray:
    out = np.zeros(p.size, dtype=bool)
    if p.size < 2:
        return out
    order = np.argsort(np.abs(p))
    ps = p[order]
    close = np.abs(np.diff(ps)) <= 1e-6 * np.maximum(np.abs(ps[1:]), 1e-6)
    if not np.any(close):
        return out
    for i, j in _dup_pairs(p, x):
        out[i] = out[j] = True
    return out


def _sweep(sys_: FlutterSystem, method: str, velocities: ArrayLike,
           modes: Sequence[int] | None) -> FlutterResult:
    vel = np.atleast_1d(np.asarray(velocities, dtype=float))
    if vel.size < 1 or np.any(vel <= 0) or np.any(np.diff(vel) <= 0):
        raise ValueError("velocities must be positive and strictly increasing")
    omega, phi = sys_.in_vacuo()
    sel = np.arange(sys_.n) if modes is None else np.asarray(modes, dtype=int)
    nm, nv, n, b = sel.size, vel.size, sys_.n, sys_.b_ref
    p_all = np.zeros((nv, nm), dtype=complex)
    x_all = np.zeros((nv, nm, n), dtype=complex)
    ok_all = np.zeros((nv, nm), dtype=bool)
    ex_all = np.zeros((nv, nm), dtype=bool)
    # First speed: from the in-vacuo roots by ramping the dynamic pressure.
    v0 = float(vel[0])
    p = (1j * omega[sel] * b / v0).astype(complex)
    p = np.where(np.abs(p) > 0, p, 1e-6 + 0j)
    x = phi[:, sel].T.astype(complex)
    for lam in RAMP:
        p, x, ok = _solve_speed(sys_, method, v0, lam * 0.5 * sys_.rho * v0 * v0, p, x)
    s_hist: list[CArray] = []
    for iv, v in enumerate(vel):
        q_dyn = 0.5 * sys_.rho * v * v
        if iv > 0:
            if len(s_hist) >= 2:
                v1, v2 = vel[iv - 2], vel[iv - 1]
                s_pred = s_hist[-1] + (s_hist[-1] - s_hist[-2]) * (v - v2) / (v2 - v1)
            else:
                s_pred = s_hist[-1]
            p_pred = s_pred * b / v
            p_pred = np.where(p_pred.imag < 0, np.conj(p_pred), p_pred)
            p, x, ok = _solve_speed(sys_, method, float(v), q_dyn, p_pred, x)
        p_all[iv], x_all[iv], ok_all[iv] = p, x, ok
        ex_all[iv] = sys_.gaf(np.abs(p.imag))[2]
        s_hist.append(p * v / b)
    g, f = _damping_freq(p_all, vel[:, None], b)
    return FlutterResult(vel, f, g, p_all, x_all, ok_all, ex_all, sel, method, b, sys_.mach)


def pk_method(system: FlutterSystem, velocities: ArrayLike,
              modes: Sequence[int] | None = None) -> FlutterResult:
    """The British p-k method [Has] at each speed (m/s), every in-vacuo mode tracked.

    modes: the in-vacuo mode indices (ascending frequency) to track; default all.
    Damping g = 2 Re(p)/Im(p) (positive unstable), frequency in Hz (module docstring).
    """
    return _sweep(system, "pk", velocities, modes)


def g_method(system: FlutterSystem, velocities: ArrayLike,
             modes: Sequence[int] | None = None) -> FlutterResult:
    """Chen's g-method [Chen] at each speed (m/s); same output conventions as `pk_method`.

    The zero-damping (flutter) points are exact and coincide with those of the p-k method;
    away from them the damping is the first-order damping-perturbation value g = Re p.
    """
    return _sweep(system, "g", velocities, modes)


def g_method_sweep(system: FlutterSystem, velocity: float, k_values: ArrayLike) -> CArray:
    """Chen's reduced-frequency sweep at one speed: the 2n eigenvalues g(k) of the g-method
    equation (g^2 A2 + g (2ik A2 + A1) + (A2 (ik)^2 + A1 ik + A0)) x = 0 at each k,
    shape (nk, 2n), sorted by Re g. Physical roots are where Im g(k) crosses zero."""
    ks = np.atleast_1d(np.asarray(k_values, dtype=float))
    q_dyn = 0.5 * system.rho * velocity**2
    n = system.n
    out = np.zeros((ks.size, 2 * n), dtype=complex)
    for i, k in enumerate(ks):
        a2, a1, a0, _ = _coeffs(system, "g", float(velocity), q_dyn, np.array([k]))
        ik = 1j * k
        c2, c1, c0 = a2, 2.0 * ik * a2 + a1[0], a2 * ik * ik + a1[0] * ik + a0[0]
        c2i = np.linalg.inv(c2)
        comp = np.zeros((2 * n, 2 * n), dtype=complex)
        comp[:n, n:] = np.eye(n)
        comp[n:, :n] = -c2i @ c0
        comp[n:, n:] = -c2i @ c1
        lam = np.linalg.eigvals(comp)
        out[i] = lam[np.argsort(lam.real)]
    return out


def refine_crossings(system: FlutterSystem, result: FlutterResult,
                     include_aperiodic: bool = False, xtol: float = 1e-6
                     ) -> list[tuple[float, float, int]]:
    """The crossings of `result` converged to zero damping (Brent on the tracked root).

    Each bracket [V_i, V_i+1] of `result.crossings()` is searched with the root continued from
    V_i (same method as the result). Returns (speed_mps, frequency_hz, mode), lowest first.
    """
    out: list[tuple[float, float, int]] = []
    v = result.velocities
    b = result.b_ref
    method = result.method
    col = {int(mo): j for j, mo in enumerate(result.modes)}
    for vc, fc, mode in result.crossings(include_aperiodic):
        j = col[mode]
        i = int(np.searchsorted(v, vc, side="right") - 1)
        i = min(max(i, 0), len(v) - 2)
        s0 = result.p[i, j] * v[i] / b
        s1 = result.p[i + 1, j] * v[i + 1] / b
        x0 = result.eigenvectors[i, j][None, :]

        def solve(vv: float, s0: complex = s0, s1: complex = s1, x0: CArray = x0,
                  i: int = i) -> tuple[complex, bool]:
            t = (vv - v[i]) / (v[i + 1] - v[i])
            pp = np.array([(s0 + t * (s1 - s0)) * b / vv])
            pr, _, ok = _solve_speed(system, method, vv, 0.5 * system.rho * vv * vv, pp, x0)
            return complex(pr[0]), bool(ok[0])

        def damp(vv: float) -> float:
            pr, _ = solve(vv)
            return float(_damping_freq(np.array([pr]), vv, b)[0][0])

        try:
            lo, hi = float(v[i]), float(v[i + 1])
            if damp(lo) >= 0.0 or damp(hi) < 0.0:
                raise ValueError("bracket lost")
            vf = float(brentq(damp, lo, hi, xtol=xtol * max(lo, 1.0)))
            pf, _ = solve(vf)
            ff = float(_damping_freq(np.array([pf]), vf, b)[1][0])
            out.append((vf, ff, mode))
        except (ValueError, RuntimeError):
            out.append((vc, fc, mode))
    out.sort(key=lambda c: c[0])
    return out


# --------------------------------------------------------------------------------------------
# Plot
# --------------------------------------------------------------------------------------------
def plot_vg_vf(result: FlutterResult, path: str | Path, title: str = "",
               mode_names: Sequence[str] | None = None, damping_limits: tuple[float, float]
               = (-0.6, 0.3)) -> Path:
    """V-g (top) and V-f (bottom) panels, one line per tracked mode; crossings marked.

    Written with the Agg backend to `path` (format from its suffix). Damping is clipped to
    `damping_limits` for display only.
    """
    # matplotlib only when a plot is asked for: the pipeline itself runs without it
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # after use("Agg"): no display backend is ever loaded

    out = Path(path)
    fig, (ax_g, ax_f) = plt.subplots(2, 1, sharex=True, figsize=(7.5, 7.0))
    v = result.velocities
    for j, mode in enumerate(result.modes):
        name = (mode_names[j] if mode_names is not None and j < len(mode_names)
                else f"mode {int(mode) + 1}")
        (line,) = ax_g.plot(v, result.damping[:, j], lw=1.4, label=name)
        ax_f.plot(v, result.freq_hz[:, j], lw=1.4, color=line.get_color())
    for vc, fc, _ in result.crossings():
        ax_g.plot([vc], [0.0], "kx", ms=8)
        ax_f.plot([vc], [fc], "kx", ms=8)
    ax_g.axhline(0.0, color="k", lw=0.8)
    ax_g.set_ylim(*damping_limits)
    ax_g.set_ylabel("damping g = 2 Re(p)/Im(p)")
    ax_f.set_ylabel("frequency [Hz]")
    ax_f.set_xlabel("speed [m/s]")
    method = {"pk": "p-k", "g": "g-method"}.get(result.method, result.method)
    ax_g.set_title(f"{title} ({method})" if title else method)
    ax_g.grid(True, alpha=0.3)
    ax_f.grid(True, alpha=0.3)
    if len(result.modes) <= 12:
        ax_g.legend(fontsize=8, ncol=2, loc="lower left")
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def plot_vg_vf_compare(results: dict[str, FlutterResult], path: str | Path, title: str = "",
                       damping_limits: tuple[float, float] = (-0.6, 0.3)) -> Path:
    """V-g and V-f of several analyses of one wing on one figure: a colour per in-vacuo mode,
    a line style per analysis (the first dashed, the second solid, ...), the crossings marked
    with the analysis's own marker. Agg backend, format from the suffix of `path`."""
    # matplotlib only when a plot is asked for: the pipeline itself runs without it
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # after use("Agg")

    out = Path(path)
    fig, (ax_g, ax_f) = plt.subplots(2, 1, sharex=True, figsize=(7.5, 7.0))
    styles, marks = ("--", "-", ":", "-."), ("o", "x", "s", "^")
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, (label, res) in enumerate(results.items()):
        ls, mk = styles[i % len(styles)], marks[i % len(marks)]
        for j, mode in enumerate(res.modes):
            col = colours[int(mode) % len(colours)]
            ax_g.plot(res.velocities, res.damping[:, j], ls, lw=1.3, color=col,
                      label=f"{label}, mode {int(mode) + 1}" if len(res.modes) <= 6 else None)
            ax_f.plot(res.velocities, res.freq_hz[:, j], ls, lw=1.3, color=col)
        for vc, fc, _ in res.crossings():
            ax_g.plot([vc], [0.0], mk, color="k", ms=7, mfc="none")
            ax_f.plot([vc], [fc], mk, color="k", ms=7, mfc="none")
        ax_g.plot([], [], ls, color="k", label=f"{label}")
    ax_g.axhline(0.0, color="k", lw=0.8)
    ax_g.set_ylim(*damping_limits)
    ax_g.set_ylabel("damping g = 2 Re(p)/Im(p)")
    ax_f.set_ylabel("frequency [Hz]")
    ax_f.set_xlabel("speed [m/s]")
    ax_g.set_title(title or " / ".join(results))
    ax_g.grid(True, alpha=0.3)
    ax_f.grid(True, alpha=0.3)
    ax_g.legend(fontsize=7, ncol=2, loc="lower left")
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out
