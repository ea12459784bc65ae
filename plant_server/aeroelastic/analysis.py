"""Flutter analysis of an AeroelasticModel: p-k, g-method and the state-space root locus.

* `analyse_model(..., method="pk"|"g")` tabulates the GAF of the structural coordinates on a
  reduced-frequency grid and hands it to the solvers of flutter.py.
* `root_locus` solves the eigenvalues of the time-domain ASE model (Roger RFA, several lags)
  over a speed sweep: exact for the fitted aerodynamics, and the same form the plant flies.
Both give a `FlutterResult`-like object with crossings() (speed, frequency, mode).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from plant_server.aeroelastic import flutter
from plant_server.aeroelastic.aeromodel import AeroelasticModel
from plant_server.aeroelastic.rfa import roger_fit

Array = NDArray[np.float64]

K_GRID = np.array([0.0, 0.005, 0.01, 0.02, 0.035, 0.05, 0.075, 0.1, 0.14, 0.18, 0.24, 0.3,
                   0.4, 0.5, 0.65, 0.8, 1.0, 1.3, 1.7, 2.2])
ROGER_LAGS = (0.06, 0.2, 0.5, 1.2)


def structural_gaf(model: AeroelasticModel, k_grid: Array, mach: float,
                   correction: object | None) -> np.ndarray:
    n = model.n
    return model.gaf(k_grid, mach=mach, correction=correction)[:, :n, :n]


# The pipeline's flutter analyses (pipeline.flutter_sweep, reduction.critical_root) track the
# roots of the in-vacuo modes up to TRACKED_MODE_HZ only: twice the highest flutter frequency
# they look at (40 Hz, beyond the aerodynamic grid's reach). Each root is tracked on its own
# (flutter.py: Newton per root, the full-eigenproblem fallback per root), so the tracked
# roots come out the same with or without the others (the database rebuilt with it: the
# largest difference 0 of model_check's tolerance); a mode above 80 Hz in vacuo would have to
# lose half its frequency to the airflow to matter, which no mode of this wing comes near.
# The 32 roots above it were most of a build's time: where they crowd, their tracking falls
# back to the full 80 x 80 eigenproblem up to 60 times per root and speed (measured on an LCO
# case 3 wing at 3000 m under load: the p-k sweep 242 s with all 40 roots, 0.7 s with the 8
# below 60 Hz, the same crossings below 40 Hz).
TRACKED_MODE_HZ = 80.0


def analyse_model(model: AeroelasticModel, density: float, speeds: Array, mach: float = 0.0,
                  method: str = "pk", correction: object | None = None,
                  k_grid: Array | None = None, max_mode_hz: float | None = None) -> object:
    """p-k or g-method flutter analysis (flutter.py) of the model's structural coordinates;
    with max_mode_hz, only the roots of the in-vacuo modes up to it are tracked."""
    kg = K_GRID if k_grid is None else k_grid
    q = structural_gaf(model, kg, mach, correction)
    system = flutter.FlutterSystem(M=model.mass(), K=model.stiffness(), C=model.damping(),
                                   k_grid=kg, Q=q, b_ref=model.b_ref, rho=density, mach=mach)
    modes = None
    if max_mode_hz is not None:
        omega, _ = system.in_vacuo()
        modes = [int(i) for i in np.flatnonzero(omega <= 2 * np.pi * max_mode_hz)]
    if method == "pk":
        return flutter.pk_method(system, speeds, modes)
    if method == "g":
        return flutter.g_method(system, speeds, modes)
    raise ValueError(f"unknown flutter method {method!r} (pk or g)")


@dataclass
class RootLocus:
    velocities: Array
    freq_hz: Array          # (nv, n_modes) tracked aeroelastic roots
    damping: Array          # (nv, n_modes) g = 2 * Re(s) / |Im(s)|
    growth: Array           # (nv, n_modes) Re(s), 1/s

    def crossings(self) -> list[tuple[float, float, int]]:
        out: list[tuple[float, float, int]] = []
        for j in range(self.damping.shape[1]):
            g = self.damping[:, j]
            for i in range(len(g) - 1):
                if g[i] < 0.0 <= g[i + 1]:
                    t = -g[i] / (g[i + 1] - g[i])
                    v = self.velocities[i] + t * (self.velocities[i + 1] - self.velocities[i])
                    f = self.freq_hz[i, j] + t * (self.freq_hz[i + 1, j] - self.freq_hz[i, j])
                    out.append((float(v), float(f), j))
        return sorted(out)


def root_locus(model: AeroelasticModel, density: float, speeds: Array, mach: float = 0.0,
               correction: object | None = None, k_grid: Array | None = None,
               lags: tuple[float, ...] = ROGER_LAGS) -> RootLocus:
    """Aeroelastic roots of the Roger-RFA state space over a speed sweep, tracked by MAC."""
    kg = K_GRID if k_grid is None else k_grid
    q = structural_gaf(model, kg, mach, correction)
    fit = roger_fit(kg, q, lags)
    m, c, k = model.mass(), model.damping(), model.stiffness()
    n = model.n
    nl = len(lags)
    freqs, damps, grow = [], [], []
    prev: np.ndarray | None = None
    for v in speeds:
        qd = 0.5 * density * v**2
        tb = model.b_ref / v
        mbar = m - qd * tb**2 * fit.A2
        mi = np.linalg.inv(mbar)
        ns = 2 * n + nl * n
        a = np.zeros((ns, ns))
        a[:n, n:2 * n] = np.eye(n)
        a[n:2 * n, :n] = -mi @ (k - qd * fit.A0)
        a[n:2 * n, n:2 * n] = -mi @ (c - qd * tb * fit.A1)
        for j, g in enumerate(lags):
            sl = slice(2 * n + j * n, 2 * n + (j + 1) * n)
            a[n:2 * n, sl] = mi @ (qd * fit.A_lag[j])
            a[sl, n:2 * n] = np.eye(n)
            a[sl, sl] = -g / tb * np.eye(n)
        ev, vec = np.linalg.eig(a)
        osc = np.flatnonzero(ev.imag > 1e-3)
        # Structural roots: the n oscillatory roots whose eigenvectors live in xi, not lags.
        w = np.linalg.norm(vec[:n, osc], axis=0) * np.abs(ev[osc])
        w = w / np.linalg.norm(vec[:, osc], axis=0)
        pick = osc[np.argsort(-w)[:n]]
        pick = pick[np.argsort(ev[pick].imag)]
        shapes = vec[:n, pick]
        shapes = shapes / np.linalg.norm(shapes, axis=0)
        if prev is not None:
            mac = np.abs(prev.conj().T @ shapes) ** 2
            order = np.full(shapes.shape[1], -1)
            used: set[int] = set()
            for i in np.argsort(-mac.max(axis=1)):
                cand = [j for j in np.argsort(-mac[i]) if j not in used]
                order[i] = cand[0]
                used.add(cand[0])
            pick = pick[order]
            shapes = shapes[:, order]
        prev = shapes
        s = ev[pick]
        freqs.append(np.abs(s.imag) / (2 * np.pi))
        damps.append(2 * s.real / np.abs(s.imag))
        grow.append(s.real)
    return RootLocus(np.asarray(speeds, dtype=float), np.array(freqs), np.array(damps),
                     np.array(grow))
