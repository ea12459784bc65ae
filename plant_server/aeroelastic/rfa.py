"""Rational function approximations of tabulated generalised aerodynamic forces.

References
----------
[Rog]  K.L. Roger, "Airplane math modeling methods for active control design", AGARD-CP-228,
       1977 (Q(p) ~ A0 + A1 p + A2 p^2 + sum_j A_{j+2} p/(p + gamma_j)).
[Kar]  M. Karpel, "Design for active flutter suppression and gust alleviation using
       state-space aeroelastic modeling", J. Aircraft 19(3), 1982, 221-227 (the minimum-state
       form Q(p) ~ A0 + A1 p + A2 p^2 + D (pI - R)^-1 E p, D and E by alternating least squares).
[Jon]  R.T. Jones, "Operational treatment of the nonuniform-lift theory in airplane dynamics",
       NACA Report 667, 1938 (C(p) ~ 1 - 0.165 p/(p + 0.0455) - 0.335 p/(p + 0.3)).

Conventions
-----------
* Data: k (nk,) reduced frequencies k = omega b_ref / V, which MUST include k = 0, and Q
  (nk, nr, nc) complex with Q[i] = Q(i k_i). p = s b_ref / V is the nondimensional Laplace
  variable (p = ik on the imaginary axis).
* Both fits are exact at k = 0: A0 = Re Q(0) is imposed, and every lag term vanishes at p = 0.
  (Im Q(0) must be ~0 for a physical GAF; it is ignored.)
* Lags gamma_j > 0 (nondimensional, in units of V/b_ref); R = -diag(gamma) (stable).
* The unknowns are real; the fit minimises sum over k > 0 and elements of
  w_k s_ij^2 |Q_fit_ij(ik) - Q_ij(ik)|^2 with optional frequency weights w_k and (for the
  minimum-state fit) element normalisation s_ij (see `minimum_state_fit`).
* `term_errors()` reports, per element, the relative RMS error over the grid
      e_ij = sqrt(sum_k |Q_fit_ij - Q_ij|^2) / max(sqrt(sum_k |Q_ij|^2), 0.01 * max_ij(same)),
  (unweighted; elements smaller than 1 % of the largest are measured against 1 % of the
  largest), and overall = ||Q_fit - Q||_F / ||Q||_F over all k and elements.

Physical-time state space of a fit (`to_state_space`), with q_dyn = rho V^2 / 2 and b = b_ref:
    generalised aerodynamic force   f(t) = q_dyn [A0 eta + A1 (b/V) eta' + A2 (b/V)^2 eta''
                                                  + D x_a]
    aerodynamic lag states          x_a' = (V/b) R x_a + E eta'
This follows from x_a = (pI - R)^-1 E p eta with p = s b/V: (s b/V) x_a - R x_a = E (s b/V) eta.
A Roger fit is the same with D = [A_3 ... A_{nl+2}] (nr x nl nc), E = [I; ...; I] (nl nc x nc)
and R = -blockdiag(gamma_j I_nc): one set of nc lag states per lag.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import minimize_scalar

FArray = NDArray[np.float64]
CArray = NDArray[np.complex128]

__all__ = [
    "AeroStateSpace",
    "FitErrors",
    "MinStateFit",
    "RogerFit",
    "aeroelastic_state_space",
    "minimum_state_fit",
    "roger_fit",
    "to_state_space",
]

ERROR_FLOOR = 0.01   # element errors are measured against >= 1 % of the largest element's RMS


# --------------------------------------------------------------------------------------------
# Shared pieces
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class FitErrors:
    """Fit errors over the data grid (definitions in the module docstring)."""

    per_element: FArray          # (nr, nc) relative RMS error of each element
    overall: float               # ||Q_fit - Q||_F / ||Q||_F over all k and elements
    worst: float                 # max of per_element
    worst_index: tuple[int, int]

    def as_dict(self) -> dict[str, object]:
        return {"overall": self.overall, "worst": self.worst,
                "worst_index": list(self.worst_index),
                "per_element": self.per_element.tolist()}


def fit_errors(q_fit: CArray, q: CArray) -> FitErrors:
    diff = np.sqrt(np.sum(np.abs(q_fit - q) ** 2, axis=0))
    norm = np.sqrt(np.sum(np.abs(q) ** 2, axis=0))
    floor = ERROR_FLOOR * float(np.max(norm)) if np.max(norm) > 0 else 1.0
    per = diff / np.maximum(norm, floor)
    tot = float(np.linalg.norm(q))
    overall = float(np.linalg.norm(q_fit - q) / tot) if tot > 0 else 0.0
    idx = np.unravel_index(int(np.argmax(per)), per.shape)
    return FitErrors(per, overall, float(per[idx]), (int(idx[0]), int(idx[1])))


def _check_data(k: ArrayLike, q: ArrayLike) -> tuple[FArray, CArray, int]:
    kk = np.asarray(k, dtype=float)
    qq = np.asarray(q, dtype=complex)
    if qq.ndim == 1:
        qq = qq[:, None, None]
    if kk.ndim != 1 or qq.ndim != 3 or qq.shape[0] != kk.shape[0]:
        raise ValueError("need k (nk,) and Q (nk, nr, nc)")
    if np.any(kk < 0):
        raise ValueError("reduced frequencies must be >= 0")
    zero = np.flatnonzero(kk == 0.0)
    if zero.size != 1:
        raise ValueError("the k grid must contain k = 0 exactly once (the fits are exact there)")
    if kk.size - 1 < 2:
        raise ValueError("need at least two k > 0 points")
    return kk, qq, int(zero[0])


def _lag_basis(k: FArray, lags: FArray) -> FArray:
    """Real stacked basis of p/(p + gamma) at p = ik: rows [Re(k); Im(k)], (2 nk, nl)."""
    g = lags[None, :]
    kk = k[:, None]
    den = g * g + kk * kk
    return np.vstack([kk * kk / den, g * kk / den])


def _poly_basis(k: FArray, order: int) -> FArray:
    """Real stacked basis of [p, p^2][:order] at p = ik: (2 nk, order)."""
    cols = []
    if order >= 1:
        cols.append(np.concatenate([np.zeros_like(k), k]))        # p   = ik
    if order >= 2:
        cols.append(np.concatenate([-k * k, np.zeros_like(k)]))   # p^2 = -k^2
    if not cols:
        return np.zeros((2 * k.size, 0))
    return np.stack(cols, axis=1)


def _stack(y: CArray) -> FArray:
    """(nk, nr, nc) complex -> (2 nk, nr, nc) real [Re; Im]."""
    return np.concatenate([y.real, y.imag], axis=0)


def _as_p(p: ArrayLike) -> CArray:
    return np.asarray(p, dtype=complex)


# --------------------------------------------------------------------------------------------
# Roger
# --------------------------------------------------------------------------------------------
@dataclass
class RogerFit:
    """Q(p) ~ A0 + A1 p + A2 p^2 + sum_j A_lag[j] p/(p + lags[j])  ([Rog])."""

    k: FArray
    Q: CArray
    lags: FArray
    A0: FArray
    A1: FArray
    A2: FArray
    A_lag: list[FArray]

    def evaluate(self, p: ArrayLike) -> CArray:
        """Q_fit(p) for complex p (scalar -> (nr, nc); shape S -> S + (nr, nc))."""
        pp = _as_p(p)
        x = pp[..., None, None]
        out = self.A0 + self.A1 * x + self.A2 * x * x
        for g, a in zip(self.lags, self.A_lag, strict=True):
            out = out + a * (x / (x + g))
        return np.asarray(out, dtype=complex)

    def term_errors(self) -> FitErrors:
        return fit_errors(self.evaluate(1j * self.k), self.Q)

    @property
    def n_lag(self) -> int:
        return len(self.lags)

    # The minimum-state-like view (used by to_state_space): one block of nc states per lag.
    @property
    def D(self) -> FArray:
        return np.hstack(self.A_lag) if self.A_lag else np.zeros((self.A0.shape[0], 0))

    @property
    def E(self) -> FArray:
        nc = self.A0.shape[1]
        return np.vstack([np.eye(nc)] * len(self.lags)) if len(self.lags) else np.zeros((0, nc))

    @property
    def R(self) -> FArray:
        nc = self.A0.shape[1]
        return -np.diag(np.repeat(self.lags, nc))


def roger_fit(k: ArrayLike, Q: ArrayLike, lags: Sequence[float], weights: ArrayLike | None = None,
              poly_order: int = 2) -> RogerFit:
    """Roger's least-squares RFA, element by element, exact at k = 0 (A0 = Re Q(0)).

    poly_order 2 (default) fits A1 and A2; 1 fits A1 only (A2 = 0); 0 neither (as in R.T.
    Jones' fit of C(k)). weights (nk,) are optional frequency weights (the k = 0 weight is
    irrelevant: that point is matched exactly).
    """
    kk, qq, i0 = _check_data(k, Q)
    gam = np.asarray(lags, dtype=float)
    if np.any(gam <= 0):
        raise ValueError("lags must be positive")
    a0 = qq[i0].real.copy()
    keep = np.arange(kk.size) != i0
    kp = kk[keep]
    y = _stack(qq[keep] - a0[None])                                # (2m, nr, nc)
    basis = np.hstack([_poly_basis(kp, poly_order), _lag_basis(kp, gam)])
    if weights is not None:
        w = np.sqrt(np.asarray(weights, dtype=float)[keep])
        ws = np.concatenate([w, w])
        basis = basis * ws[:, None]
        y = y * ws[:, None, None]
    nr, nc = a0.shape
    coef, *_ = np.linalg.lstsq(basis, y.reshape(y.shape[0], nr * nc), rcond=None)
    coef = coef.reshape(-1, nr, nc)
    a1 = coef[0] if poly_order >= 1 else np.zeros_like(a0)
    a2 = coef[1] if poly_order >= 2 else np.zeros_like(a0)
    off = min(poly_order, 2)
    a_lag = [coef[off + j] for j in range(gam.size)]
    return RogerFit(kk, qq, gam, a0, a1, a2, a_lag)


# --------------------------------------------------------------------------------------------
# Karpel's minimum state
# --------------------------------------------------------------------------------------------
@dataclass
class MinStateFit:
    """Q(p) ~ A0 + A1 p + A2 p^2 + D (pI - R)^-1 E p, R = -diag(lags)  ([Kar]).

    With gamma = lags: D (pI - R)^-1 E p = sum_l D[:, l] E[l, :] p/(p + gamma_l).
    """

    k: FArray
    Q: CArray
    lags: FArray
    A0: FArray
    A1: FArray
    A2: FArray
    D: FArray
    E: FArray
    cost_history: list[float] = field(default_factory=list)
    iterations: int = 0

    @property
    def R(self) -> FArray:
        return -np.diag(self.lags)

    @property
    def n_lag(self) -> int:
        return int(self.lags.size)

    def evaluate(self, p: ArrayLike) -> CArray:
        """Q_fit(p) for complex p (scalar -> (nr, nc); shape S -> S + (nr, nc))."""
        pp = _as_p(p)
        x = pp[..., None, None]
        out = self.A0 + self.A1 * x + self.A2 * x * x
        frac = pp[..., None] / (pp[..., None] + self.lags)            # S + (nl,)
        out = out + np.einsum("il,...l,lj->...ij", self.D, frac, self.E)
        return np.asarray(out, dtype=complex)

    def term_errors(self) -> FitErrors:
        return fit_errors(self.evaluate(1j * self.k), self.Q)


@dataclass
class _MsData:
    """The minimum-state problem with the A1/A2 columns projected out (weighted space)."""

    kp: FArray
    a0: FArray
    y_hat: FArray        # (2m, nr, nc) weighted data minus A0
    b_hat: FArray        # (2m, order) weighted polynomial basis
    proj: FArray         # (2m, 2m) projector onto the complement of b_hat
    s2: FArray           # (nr, nc) element normalisation squared
    ws: FArray           # (2m,) sqrt weights
    y_norm2: float       # sum s2 ||P y_hat||^2


def _ms_prepare(kk: FArray, qq: CArray, i0: int, weights: ArrayLike | None, poly_order: int,
                normalize: bool) -> _MsData:
    a0 = qq[i0].real.copy()
    keep = np.arange(kk.size) != i0
    kp = kk[keep]
    if weights is None:
        w = np.ones(kp.size)
    else:
        w = np.asarray(weights, dtype=float)[keep]
        if np.any(w < 0):
            raise ValueError("weights must be >= 0")
    ws = np.sqrt(np.concatenate([w, w]))
    y_hat = _stack(qq[keep] - a0[None]) * ws[:, None, None]
    b_hat = _poly_basis(kp, poly_order) * ws[:, None]
    if b_hat.shape[1]:
        proj = np.eye(b_hat.shape[0]) - b_hat @ np.linalg.pinv(b_hat)
    else:
        proj = np.eye(b_hat.shape[0])
    if normalize:
        mag = np.max(np.abs(qq), axis=0)
        s = 1.0 / np.maximum(mag, ERROR_FLOOR * float(np.max(mag)) if np.max(mag) > 0 else 1.0)
    else:
        s = np.ones(a0.shape)
    s2 = s * s
    py = np.einsum("ab,bij->aij", proj, y_hat)
    return _MsData(kp, a0, y_hat, b_hat, proj, s2, ws, float(np.sum(s2 * np.sum(py * py, 0))))


def _ms_als(data: _MsData, lags: FArray, iterations: int, tol: float,
            d0: FArray | None = None, e0: FArray | None = None
            ) -> tuple[FArray, FArray, list[float]]:
    """Alternating least squares for D, E at fixed lags; returns D, E and the cost history."""
    phi_hat = _lag_basis(data.kp, lags) * data.ws[:, None]
    phi_t = data.proj @ phi_hat                                   # projected lag basis
    h = phi_t.T @ phi_t                                           # (nl, nl)
    g = np.einsum("al,aij->ijl", phi_t, data.y_hat)               # Phi~^T P y (P symmetric)
    nl = lags.size
    s2 = data.s2
    reg = 1e-12 * max(float(np.trace(h)), 1e-300)
    if d0 is None or e0 is None:
        # Start from Roger's lag matrices with these lags (the unconstrained per-element LS),
        # one rank-1 term per lag.
        c = np.linalg.solve(h + reg * np.eye(nl), g.reshape(-1, nl).T).T.reshape(g.shape)
        d = np.zeros((s2.shape[0], nl))
        e = np.zeros((nl, s2.shape[1]))
        for j in range(nl):
            u, sv, vt = np.linalg.svd(c[:, :, j], full_matrices=False)
            d[:, j] = u[:, 0] * np.sqrt(sv[0])
            e[j, :] = vt[0] * np.sqrt(sv[0])
    else:
        d, e = d0.copy(), e0.copy()
    eye = np.eye(nl)

    def cost(d: FArray, e: FArray) -> float:
        de = d[:, None, :] * e.T[None, :, :]                      # (nr, nc, nl) D_il E_lj
        lin = np.sum(s2 * np.einsum("ijl,ijl->ij", de, g))
        quad = np.sum(s2 * np.einsum("ijl,lm,ijm->ij", de, h, de))
        return float(data.y_norm2 - 2.0 * lin + quad)

    hist = [cost(d, e)]
    for _ in range(iterations):
        # E step: column j: [sum_i s2_ij (D_i D_i^T) o H] E_j = sum_i s2_ij D_i o G_ij
        n_e = np.einsum("ij,il,im,lm->jlm", s2, d, d, h) + reg * eye
        r_e = np.einsum("ij,il,ijl->jl", s2, d, g)
        e = np.linalg.solve(n_e, r_e[..., None])[..., 0].T
        # D step: row i: [sum_j s2_ij (E_j E_j^T) o H] D_i = sum_j s2_ij E_j o G_ij
        n_d = np.einsum("ij,lj,mj,lm->ilm", s2, e, e, h) + reg * eye
        r_d = np.einsum("ij,lj,ijl->il", s2, e, g)
        d = np.linalg.solve(n_d, r_d[..., None])[..., 0]
        # Remove the D S, S^-1 E scaling freedom (unit columns of D).
        sc = np.linalg.norm(d, axis=0)
        sc = np.where(sc > 0, sc, 1.0)
        d, e = d / sc, e * sc[:, None]
        hist.append(cost(d, e))
        if abs(hist[-2] - hist[-1]) <= tol * max(hist[-2], 1e-300):
            break
    return d, e, hist


def _ms_finish(kk: FArray, qq: CArray, data: _MsData, lags: FArray, d: FArray, e: FArray,
               poly_order: int, hist: list[float]) -> MinStateFit:
    """Recover A1, A2 for the final D, E (weighted LS per element)."""
    nr, nc = data.a0.shape
    a1 = np.zeros((nr, nc))
    a2 = np.zeros((nr, nc))
    if poly_order:
        phi_hat = _lag_basis(data.kp, lags) * data.ws[:, None]
        de = d[:, None, :] * e.T[None, :, :]
        resid = data.y_hat - np.einsum("al,ijl->aij", phi_hat, de)
        coef = np.einsum("ca,aij->cij", np.linalg.pinv(data.b_hat), resid)
        a1 = coef[0]
        if poly_order >= 2:
            a2 = coef[1]
    return MinStateFit(kk, qq, lags.copy(), data.a0, a1, a2, d, e, hist, len(hist) - 1)


def minimum_state_fit(k: ArrayLike, Q: ArrayLike, n_lag: int = 1,
                      lags: Sequence[float] | None = None, iterations: int = 200,
                      weights: ArrayLike | None = None, poly_order: int = 2,
                      normalize: bool = True, lag_bounds: tuple[float, float] = (0.05, 2.0),
                      tol: float = 1e-10) -> MinStateFit:
    """Karpel's minimum-state RFA by alternating least squares ([Kar]); exact at k = 0.

    Q(p) ~ A0 + A1 p + A2 p^2 + D (pI - R)^-1 E p, R = -diag(gamma), D (nr, n_lag),
    E (n_lag, nc); A0 = Re Q(0) (imposed). At fixed lags the cost (module docstring) is
    minimised alternately over E (D fixed: a linear LS per column, A1/A2 eliminated by
    projection) and over D (E fixed: per row), starting from the rank-1 parts of Roger's lag
    matrices, until the relative cost change is below `tol` or after `iterations` sweeps.

    lags None: the lags are optimised, each by a bounded 1-D search of the converged cost over
    log(gamma) in `lag_bounds` (cyclically, twice, for n_lag > 1). normalize=True weights each
    element by 1/max_k|Q_ij| (floored at 1 % of the largest), so that small terms are fitted
    relatively as well as large ones (Karpel's normalisation); weights (nk,) are frequency
    weights.
    """
    kk, qq, i0 = _check_data(k, Q)
    data = _ms_prepare(kk, qq, i0, weights, poly_order, normalize)
    if lags is not None:
        gam = np.asarray(lags, dtype=float)
        if gam.size != n_lag and n_lag != 1:
            raise ValueError("len(lags) must equal n_lag")
        if np.any(gam <= 0):
            raise ValueError("lags must be positive")
    else:
        lo, hi = lag_bounds
        if not (0 < lo < hi):
            raise ValueError("lag_bounds must satisfy 0 < lo < hi")
        gam = np.geomspace(lo * 2.0, hi / 2.0, n_lag) if n_lag > 1 else np.array([0.3])
        gam = np.clip(gam, lo, hi)
        search_iter = max(20, iterations // 4)

        def cost_of(j: int, log_g: float) -> float:
            trial = gam.copy()
            trial[j] = np.exp(log_g)
            return _ms_als(data, trial, search_iter, 1e-8)[2][-1]

        for _ in range(2 if n_lag > 1 else 1):
            for j in range(n_lag):
                res = minimize_scalar(lambda x, j=j: cost_of(j, x),
                                      bounds=(np.log(lo), np.log(hi)), method="bounded",
                                      options={"xatol": 1e-3})
                gam[j] = float(np.exp(res.x))
    d, e, hist = _ms_als(data, gam, iterations, tol)
    return _ms_finish(kk, qq, data, gam, d, e, poly_order, hist)


# --------------------------------------------------------------------------------------------
# Physical-time state space
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class AeroStateSpace:
    """Physical-time aerodynamic model of a fit at speed V (q_dyn NOT included).

        f(t)  = q_dyn [K_a eta + C_a eta' + M_a eta'' + C_lag x_a]
        x_a'  = A_lag x_a + B_lag eta'

    K_a = A0, C_a = A1 b/V, M_a = A2 (b/V)^2, A_lag = (V/b) R, B_lag = E, C_lag = D.
    """

    K_a: FArray
    C_a: FArray
    M_a: FArray
    A_lag: FArray
    B_lag: FArray
    C_lag: FArray

    @property
    def n_lag_states(self) -> int:
        return int(self.A_lag.shape[0])

    def transfer(self, s: complex) -> CArray:
        """f/q_dyn per eta at the Laplace variable s (physical, 1/s)."""
        nl = self.A_lag.shape[0]
        lag = self.C_lag @ np.linalg.solve(s * np.eye(nl) - self.A_lag, self.B_lag * s) \
            if nl else 0.0
        return np.asarray(self.K_a + self.C_a * s + self.M_a * s * s + lag, dtype=complex)


def to_state_space(fit: MinStateFit | RogerFit, b_ref: float, V: float) -> AeroStateSpace:
    """The fit in physical time at speed V (exact relations in `AeroStateSpace`'s docstring).

    From x_a = (pI - R)^-1 E p eta with p = s b/V: x_a' = (V/b) R x_a + E eta', and
    Q(p) eta = A0 eta + A1 (b/V) eta' + A2 (b/V)^2 eta'' + D x_a.
    """
    if V <= 0 or b_ref <= 0:
        raise ValueError("V and b_ref must be positive")
    tb = b_ref / V
    return AeroStateSpace(np.asarray(fit.A0), np.asarray(fit.A1) * tb,
                          np.asarray(fit.A2) * tb * tb, np.asarray(fit.R) / tb,
                          np.asarray(fit.E), np.asarray(fit.D))


def aeroelastic_state_space(M: ArrayLike, K: ArrayLike, fit: MinStateFit | RogerFit,
                            b_ref: float, V: float, rho: float,
                            C: ArrayLike | None = None) -> FArray:
    """Open-loop aeroelastic system matrix for the state z = [eta, eta', x_a] (square Q).

    (M - q_dyn M_a) eta'' + (C - q_dyn C_a) eta' + (K - q_dyn K_a) eta - q_dyn C_lag x_a = 0,
    x_a' = A_lag x_a + B_lag eta'. A reference assembly for checks (the ASE model with
    control inputs is built in statespace.py).
    """
    m = np.asarray(M, dtype=float)
    k = np.asarray(K, dtype=float)
    n = m.shape[0]
    c = np.zeros((n, n)) if C is None else np.asarray(C, dtype=float)
    ss = to_state_space(fit, b_ref, V)
    q = 0.5 * rho * V * V
    mi = np.linalg.inv(m - q * ss.M_a)
    nl = ss.n_lag_states
    a = np.zeros((2 * n + nl, 2 * n + nl))
    a[:n, n:2 * n] = np.eye(n)
    a[n:2 * n, :n] = -mi @ (k - q * ss.K_a)
    a[n:2 * n, n:2 * n] = -mi @ (c - q * ss.C_a)
    a[n:2 * n, 2 * n:] = q * mi @ ss.C_lag
    a[2 * n:, n:2 * n] = ss.B_lag
    a[2 * n:, 2 * n:] = ss.A_lag
    return a
