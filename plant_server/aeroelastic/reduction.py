"""From the 40-mode aeroelastic model to the 7-state plant of one flight condition.

reduce(): POD basis of the structural coordinates (3 kept), Galerkin projection, rotation to
the reduced structure's normal modes. fit_aero(): Karpel's minimum-state fit with one lag of
the reduced GAF. plant(): the continuous state space at the flight speed. critical_root():
the least-stable aeroelastic root and its mode shape, used for the POD snapshots and to pick
the mode that carries the friction. basis_candidates(): other snapshot weightings, ranked on
the reduced model's exact-GAF flutter, for a case whose reference POD misses the check.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from plant_server.aeroelastic.aeromodel import AeroelasticModel
from plant_server.aeroelastic.analysis import K_GRID, TRACKED_MODE_HZ, analyse_model
from plant_server.aeroelastic.pod import forced_snapshots, pod_basis, to_normal_modes
from plant_server.aeroelastic.rfa import MinStateFit, minimum_state_fit
from plant_server.aeroelastic.statespace import AseStateSpace, assemble

Array = NDArray[np.float64]
N_KEEP = 3
SNAPSHOT_BAND = (0.6, 1.5)      # snapshot frequencies, as multiples of the critical frequency
N_SNAPSHOT_FREQS = 19
CRITICAL_WEIGHT = 10.0     # the critical shapes outweigh the forced responses


@dataclass
class CriticalRoot:
    s: complex                  # eigenvalue, 1/s
    shape: NDArray[np.complex128]   # structural coordinates of its eigenvector

    @property
    def freq_hz(self) -> float:
        return float(abs(self.s.imag) / (2 * np.pi))

    @property
    def damping_ratio(self) -> float:
        return float(-self.s.real / abs(self.s))


def critical_root(model: AeroelasticModel, density: float, speed: float, mach: float,
                  correction: object | None, min_hz: float = 1.0,
                  max_hz: float = 40.0) -> CriticalRoot:
    """The least-stable oscillatory root at one speed, by Chen's g-method.

    The g-method's roots are exact at zero damping and first-order accurate near it, which is
    where the critical modes of every case live; the roots are tracked from half the speed.
    """
    res = aeroelastic_roots(model, density, speed, mach, correction)
    f = res.freq_hz[-1]  # type: ignore[attr-defined]
    ok = (f > min_hz) & (f < max_hz) & ~res.extrapolated[-1]  # type: ignore[attr-defined]
    g = np.where(ok, res.damping[-1], -np.inf)  # type: ignore[attr-defined]
    j = int(np.argmax(g))
    p = complex(res.p[-1, j])  # type: ignore[attr-defined]
    s = p * speed / model.b_ref
    shape = np.asarray(res.eigenvectors[-1, j], dtype=complex)  # type: ignore[attr-defined]
    return CriticalRoot(s, shape / np.linalg.norm(shape))


def aeroelastic_roots(model: AeroelasticModel, density: float, speed: float, mach: float,
                      correction: object | None) -> object:
    """g-method roots of every mode at one speed (tracked from half the speed); the result's
    last row is at `speed`."""
    return analyse_model(model, density, np.linspace(0.5 * speed, speed, 6), mach=mach,
                         method="g", correction=correction, max_mode_hz=TRACKED_MODE_HZ)


def reduce(model: AeroelasticModel, density: float, speeds: Array, mach: float,
           correction: object | None, critical_shapes: list[NDArray[np.complex128]],
           critical_hz: float, n_keep: int = N_KEEP) -> tuple[Array, Array]:
    """POD basis (in the model's coordinates, rotated to normal modes) and singular values.

    The snapshots are the forced responses in the band around the critical mode (what the
    controller must see and act on) at the given speeds, and the critical modes' shapes.
    """
    freqs = critical_hz * np.linspace(*SNAPSHOT_BAND, N_SNAPSHOT_FREQS)
    snaps = forced_snapshots(model, speeds, density, mach, correction, freqs)
    # The critical modes' shapes enter with the weight of a whole frequency sweep, so the
    # basis holds them exactly enough for the flutter check.
    weight = CRITICAL_WEIGHT * np.sqrt(snaps.shape[1])
    extra = np.array([weight * s / np.linalg.norm(s) for s in critical_shapes]).T
    basis, sv = pod_basis(np.hstack([snaps, extra]), model.mass(), n_keep)
    rotated, _ = to_normal_modes(basis, model.mass(), model.stiffness())
    return rotated, sv


# --- other snapshot weightings, for a case the reference POD does not reduce well -------------
# Three real coordinates cannot hold every complex aeroelastic shape of a crowded band: the
# reference snapshots (forced responses around the hump, its shapes weighted heavily) can leave
# out what keeps a neighbouring mode stable (LCO case 4: its 5 Hz mode turns unstable in the
# reduced model though it is stable in the 40-mode one) or shift the flutter point (damage
# case 2: +3.5 %). The family below adds, with weights from FAMILY_WEIGHTS, the neighbouring
# aeroelastic modes' shapes at the flight speed and the lowest in-vacuo normal modes (modal
# truncation's basis) to the critical shapes, and rescales the forced responses; each basis is
# ranked by how well its reduced model, with the exact GAF, keeps the 40-mode flutter point,
# the critical root at the flight speed and the stability of every other mode.
FAMILY_WEIGHTS = (0.0, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0)
NEIGHBOUR_BAND = (0.5, 1.6)     # neighbouring modes: within this x the critical frequency
N_LOW_MODES = 4                 # normal modes offered as snapshots
N_RANK_SPEEDS = 16
NEIGHBOUR_GROWTH_TOL = 0.3      # 1/s: how far another root's growth may stray from its 40-mode one


@dataclass
class BasisCandidate:
    """One snapshot weighting, its basis (normal-mode rotated) and its exact-GAF score."""

    weights: dict[str, float]
    basis: Array
    singular_values: Array
    cost: float
    detail: dict[str, object] = field(default_factory=dict)


def _unit(x: NDArray[np.complex128]) -> NDArray[np.complex128]:
    return x / np.linalg.norm(x)


def _score_basis(model: AeroelasticModel, basis: Array, density: float, mach: float,
                 correction: object | None, speeds: Array, i_op: int,
                 flutter40: tuple[float, float], roots40_op: NDArray[np.complex128],
                 s40_op: complex) -> tuple[float, dict[str, object]]:
    """How far the reduced model (exact GAF, g-method) is from the 40-mode analysis.

    Cost terms (each 1 at its tolerance, squared): flutter speed error / 2 %, frequency
    error / 3 % (report Figure 5.1), the critical root's growth at the flight speed / 0.1 per
    s, every other root's growth against the 40-mode root nearest in frequency /
    NEIGHBOUR_GROWTH_TOL; then penalties for every other root at the flight speed that grows
    where that 40-mode root does not (/ 0.1 per s), and 100 for every crossing below the
    critical one. A basis whose reduced model has no crossing of the critical mode is inf.
    """
    v_f, f_f = flutter40
    # The reduced coordinates get the structure's (uniform) modal damping, as in the build.
    zeta = 0.0 if model.damping_ratio is None else float(np.mean(model.damping_ratio))
    reduced = model.with_basis(model.basis @ basis, np.full(basis.shape[1], zeta))
    res = analyse_model(reduced, density, speeds, mach=mach, method="g", correction=correction)
    crossings = [c for c in res.crossings() if c[1] < 40.0]  # type: ignore[attr-defined]
    hump = [c for c in crossings if abs(c[1] - f_f) < 0.25 * f_f]
    if not hump:
        return np.inf, {"reason": "no crossing of the critical mode"}
    dv, df = (hump[0][0] - v_f) / v_f, (hump[0][1] - f_f) / f_f
    s_op = np.asarray(res.p[i_op]) * speeds[i_op] / model.b_ref  # type: ignore[attr-defined]
    j = int(np.argmin(np.abs(s_op - s40_op)))
    cost = (dv / 0.02) ** 2 + (df / 0.03) ** 2 + ((s_op[j].real - s40_op.real) / 0.1) ** 2
    spurious, neighbour = 0.0, 0.0
    for i, s in enumerate(s_op):
        if i == j:
            continue
        ref = roots40_op[int(np.argmin(np.abs(np.abs(roots40_op.imag) - abs(s.imag))))]
        spurious += max(0.0, s.real - max(ref.real, 0.0))
        neighbour += ((s.real - ref.real) / NEIGHBOUR_GROWTH_TOL) ** 2
    early = sum(1 for c in crossings if c[0] < hump[0][0] - 1e-9)
    cost += (spurious / 0.1) ** 2 + neighbour + 100.0 * early
    return float(cost), {"speed_error": float(dv), "frequency_error": float(df),
                         "growth_at_flight_per_s": float(s_op[j].real),
                         "spurious_growth_per_s": float(spurious),
                         "other_roots_per_s": [[float(x.real), float(abs(x.imag) / (2 * np.pi))]
                                               for i, x in enumerate(s_op) if i != j],
                         "early_crossings": early}


def basis_candidates(model: AeroelasticModel, density: float, mach: float,
                     correction: object | None, v_op: float, flutter40: tuple[float, float],
                     critical_shapes: list[NDArray[np.complex128]], top: int = 3,
                     n_keep: int = N_KEEP) -> list[BasisCandidate]:
    """The `top` best snapshot weightings of the family above, best first.

    Complexity: one 40-mode g-method solve at the flight speed, the forced snapshots once,
    then per weighting an SVD and a g-method sweep of the n_keep-mode model
    (len(FAMILY_WEIGHTS)^3 weightings; about 20 ms each).
    """
    v_f, _ = flutter40
    r40 = aeroelastic_roots(model, density, v_op, mach, correction)
    f40 = r40.freq_hz[-1]  # type: ignore[attr-defined]
    roots40 = np.asarray(r40.p[-1]) * v_op / model.b_ref  # type: ignore[attr-defined]
    ok = (f40 > 1.0) & (f40 < 40.0) & ~r40.extrapolated[-1]  # type: ignore[attr-defined]
    jc = int(np.argmax(np.where(ok, r40.damping[-1], -np.inf)))  # type: ignore[attr-defined]
    f_c = float(f40[jc])
    shapes = r40.eigenvectors[-1]  # type: ignore[attr-defined]
    neighbours = [_unit(shapes[j]) for j in range(len(f40)) if ok[j] and j != jc
                  and NEIGHBOUR_BAND[0] * f_c < f40[j] < NEIGHBOUR_BAND[1] * f_c]
    forced = forced_snapshots(model, np.array(sorted({0.9 * v_f, v_f, v_op})), density, mach,
                              correction, f_c * np.linspace(*SNAPSHOT_BAND, N_SNAPSHOT_FREQS))
    forced = forced / np.sqrt(forced.shape[1])          # the whole sweep weighs 1
    crit = np.array([_unit(s) for s in critical_shapes]).T
    low = np.eye(model.n)[:, :N_LOW_MODES].astype(complex)
    speeds = np.linspace(0.5 * v_op, 1.15 * max(v_f, v_op), N_RANK_SPEEDS)
    i_op = int(np.argmin(np.abs(speeds - v_op)))
    speeds[i_op] = v_op
    out: list[BasisCandidate] = []
    for w_forced, w_neigh, w_low in itertools.product(FAMILY_WEIGHTS, repeat=3):
        parts = [crit]
        if w_forced:
            parts.append(w_forced * forced)
        if w_neigh and neighbours:
            parts.append(w_neigh * np.array(neighbours).T)
        if w_low:
            parts.append(w_low * low)
        basis, sv = pod_basis(np.hstack(parts), model.mass(), n_keep)
        rotated, _ = to_normal_modes(basis, model.mass(), model.stiffness())
        cost, detail = _score_basis(model, rotated, density, mach, correction, speeds, i_op,
                                    flutter40, roots40, complex(roots40[jc]))
        out.append(BasisCandidate({"forced": w_forced, "neighbours": w_neigh,
                                   "low_modes": w_low}, rotated, sv, cost, detail))
    out.sort(key=lambda c: c.cost)
    return out[:top]


def _fit_with_lag(kg: Array, q: NDArray[np.complex128], w: Array, n: int,
                  lags: list[float] | None) -> MinStateFit:
    """Structural block by Karpel's ALS, then the control columns by linear least squares."""
    fs = minimum_state_fit(kg, q[:, :, :n], n_lag=len(lags) if lags else 1, lags=lags,
                           weights=w, normalize=False)
    ni = q.shape[2] - n
    a0, a1, a2 = (np.zeros((n, n + ni)) for _ in range(3))
    e = np.zeros((fs.n_lag, n + ni))
    a0[:, :n], a1[:, :n], a2[:, :n], e[:, :n] = fs.A0, fs.A1, fs.A2, fs.E
    i0 = int(np.flatnonzero(kg == 0.0)[0])
    keep = np.arange(kg.size) != i0
    p = 1j * kg[keep]
    sw = np.sqrt(w[keep])
    lag = p[:, None] / (p[:, None] + fs.lags[None, :])            # (nk, nl)
    for j in range(ni):
        col = q[:, :, n + j]
        a0[:, n + j] = col[i0].real
        y = col[keep] - col[i0].real[None, :]                      # (nk, n)
        # Unknowns A1[:, j], A2[:, j], E[:, j]: y = A1 p + A2 p^2 + D lag(p) E.
        blocks, rhs = [], []
        for r in range(n):
            blk = np.zeros((kg.size - 1, 2 * n + fs.n_lag), dtype=complex)
            blk[:, r] = p
            blk[:, n + r] = p * p
            blk[:, 2 * n:] = lag * fs.D[r][None, :]
            blocks.append(blk * sw[:, None])
            rhs.append(y[:, r] * sw)
        big = np.vstack(blocks)
        b = np.concatenate(rhs)
        sol, *_ = np.linalg.lstsq(np.vstack([big.real, big.imag]),
                                  np.concatenate([b.real, b.imag]), rcond=None)
        a1[:, n + j], a2[:, n + j], e[:, n + j] = sol[:n], sol[n:2 * n], sol[2 * n:]
    return MinStateFit(k=kg, Q=q, lags=fs.lags, A0=a0, A1=a1, A2=a2, D=fs.D, E=e,
                       cost_history=fs.cost_history, iterations=fs.iterations)


def fit_weights(kg: Array, k_critical: float, width: float) -> Array:
    """The fit's frequency weights: a Gaussian around k_c (width x k_c) on a floor of 0.05."""
    return 0.05 + np.exp(-(((kg - k_critical) / (width * k_critical)) ** 2))


LAG_CANDIDATES = np.geomspace(0.05, 2.0, 25)
WIDTH_CANDIDATES = (0.25, 0.5, 1.0, 100.0)
BAND_CANDIDATES = (2.0, 3.0, 5.0, 100.0)     # fitted band: k <= this x k_c


def _critical_growth(model: AeroelasticModel, fit: MinStateFit, density: float, speed: float,
                     near: complex) -> complex:
    ev = plant(model, fit, density, speed, {}).eigenvalues()
    return complex(ev[np.argmin(np.abs(ev - near))])


def fit_aero(model: AeroelasticModel, mach: float, correction: object | None,
             k_critical: float, density: float, flutter: tuple[float, complex],
             operating: tuple[float, complex]) -> tuple[MinStateFit, dict[str, float]]:
    """Karpel's minimum-state fit with one lag of the reduced GAF (n rows, n + inputs columns).

    One lag cannot fit everything equally well, and the lightly damped critical root is
    sensitive to the aerodynamic damping terms. So:
    * the structural block (n x n) is fitted by alternating least squares, weighted around
      the critical reduced frequency k_c (a Gaussian on a floor of 0.05); with its lag and D
      fixed, each control column's A0 (exact at k = 0), A1, A2 and E entries are a linear
      least-squares fit with the same weights;
    * the lag (log-spaced candidates in [0.05, 2]), the weights' width (k_c x 0.25 ... 100)
      and the fitted band (k <= 2 ... 100 k_c) are chosen so that the 7-state model best
      reproduces the reduced basis's flutter speed (relative error, units of 1 %) and its
      critical root at the flight speed (growth error in units of 0.1/s, frequency error in
      units of 1 %), both from the g-method, with a heavy penalty on any other root less
      stable than the critical one at the flight speed or unstable at 0.9 x the flutter
      speed: the minimum-state lag chosen for the physics it must carry.
    Returns the fit and the match it achieved.
    """
    n = model.n
    v_f, s_f = flutter
    v_op, s_op = operating
    kg_all = np.unique(np.concatenate([K_GRID, k_critical * np.linspace(0.75, 1.25, 11)]))
    q_all = model.gaf(kg_all, mach=mach, correction=correction)[:, :n, :]
    best: tuple[float, MinStateFit, dict[str, float]] | None = None
    for band, width, gamma in ((b, wd, g) for b in BAND_CANDIDATES for wd in WIDTH_CANDIDATES
                               for g in LAG_CANDIDATES):
        sel = kg_all <= band * k_critical
        kg, q = kg_all[sel], q_all[sel]
        w = fit_weights(kg, k_critical, width)
        fit = _fit_with_lag(kg, q, w, n, [float(gamma)])
        s7 = _critical_growth(model, fit, density, v_op, s_op)
        # the 7-state model's growth at the reference flutter speed, as a speed error
        g_f = _critical_growth(model, fit, density, v_f, s_f)
        g_f2 = _critical_growth(model, fit, density, 1.02 * v_f, s_f)
        slope = (g_f2.real - g_f.real) / (0.02 * v_f)
        dv = -g_f.real / slope / v_f if slope > 0 else 1.0
        cost = (dv / 0.01) ** 2 + ((s7.real - s_op.real) / 0.1) ** 2 \
            + ((s7.imag - s_op.imag) / (0.01 * abs(s_op.imag))) ** 2
        # No other root may be less stable than the critical one (a fit can create a
        # spurious instability in another mode): at the flight speed and below flutter.
        for speed, keep in ((v_op, s7), (0.9 * v_f, None)):
            ev = plant(model, fit, density, speed, {}).eigenvalues()
            ev = ev[ev.imag > 2 * np.pi * 0.5]
            others = ev if keep is None else ev[np.abs(ev - keep) > 1e-9]
            bound = max(s7.real, 0.0) if keep is not None else 0.0
            cost += float(np.sum(np.clip(others.real - bound, 0.0, None) ** 2)) / 1e-4
        if best is None or cost < best[0]:
            best = (cost, fit, {"lag": float(gamma), "weight_width_kc": width,
                                "band_kc": band,
                                "flutter_speed_error": float(dv),
                                "growth_error_per_s": float(s7.real - s_op.real),
                                "frequency_error": float((s7.imag - s_op.imag) / s_op.imag)})
    assert best is not None
    return best[1], best[2]


def plant(model: AeroelasticModel, fit: MinStateFit, density: float, speed: float,
          sensor_points: dict[str, tuple[float, float]]) -> AseStateSpace:
    n = model.n

    class _Square:
        """The fit padded to square (input rows are never used by assemble)."""

        A0 = np.vstack([fit.A0, np.zeros((fit.A0.shape[1] - n, fit.A0.shape[1]))])
        A1 = np.vstack([fit.A1, np.zeros((fit.A1.shape[1] - n, fit.A1.shape[1]))])
        A2 = np.vstack([fit.A2, np.zeros((fit.A2.shape[1] - n, fit.A2.shape[1]))])
        D = np.vstack([fit.D, np.zeros((fit.A0.shape[1] - n, fit.D.shape[1]))])
        E = fit.E
        R = fit.R

    return assemble(model.mass(), model.damping(), model.stiffness(), model.input_stiffness(),
                    _Square, model.b_ref, speed, density, model.point_rows(sensor_points))
