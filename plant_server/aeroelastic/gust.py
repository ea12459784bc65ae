"""The vertical-gust input of a case: its GAF column, its fit, its state-space column.

Gust input. A vertical gust w_g (m/s, positive up), uniform along the chord and along the
span, is for strip theory the same as every strip plunging with h' = -w_g: the downwash at the
three-quarter chord (the circulatory load, Theodorsen's C(k)) and the apparent-mass
acceleration (pi rho b^2 dw_g/dt) are those of that plunge. So the gust is one more GAF column,
a uniform plunge h in metres with no structural motion (AeroelasticModel.gust_gaf), computed
by the very strip code of the structural columns. Representative, stated (docs/model.md):
Theodorsen's function of a plunging section, not Sears' function of a convected gust (the gust
reaches the whole chord at once); no spanwise variation and no sweep delay of the gust front;
the clamped wing (no aircraft heave or pitch response to the gust).

Fit. The case's minimum-state fit (D, the lag R) is kept as it is: refitting D and R with the
gust column would change every case's a, b, c matrices and the controller designs tuned on
them. With D and R fixed the gust column is a linear least-squares fit on the case's own
reduced-frequency grid with the case's frequency weights, of the form the state space flies:

    Q_g(ik) ~ A0g + A1g ik + D (ikI - R)^-1 Eg ik,     A0g = Re Q_g(0) (= 0: a plunge
                                                       has no static force; checked)

A1g (rows: structural coordinates) and Eg (n_lag) are fitted to the force per unit gust
VELOCITY, Q_g(ik)/(ik) (h = -w_g/(i omega)), not to Q_g itself: Q_g vanishes like k at low k,
so a fit of Q_g with the RFA's weights all but ignores the quasi-steady gust force. The
apparent-mass term A2g (ik)^2 is not fitted: the state space cannot carry it (it needs
dw_g/dt), and fitting it only to drop it afterwards leaves the flown column worse (measured:
docs/model.md). Its share of the exact gust force at the critical reduced frequency is
recorded (`a2_share_at_kc`), A2g from the high-k limit of Q_g/(ik)^2.

State column. As for a surface's rate column in statespace.assemble, with h' = -w_g:

    Mbar xi'' = ... + q (b/V) A1g h' + q D x_a,   x_a' = ... + Eg h'
    b_gust    = -[0; Mbar^-1 q (b/V) A1g; Eg]           (state derivative per m/s of w_g)
    d_gust    = rows @ b_gust[xi'' rows] / g0           (sensor feedthrough, g per m/s)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from plant_server.aeroelastic.aeromodel import AeroelasticModel
from plant_server.aeroelastic.rfa import MinStateFit, fit_errors

Array = NDArray[np.float64]
CArray = NDArray[np.complex128]
G0 = 9.80665
K_QUASI_STEADY = 1e-6       # reduced frequency of the exact quasi-steady gust force Q_g/(ik)
K_APPARENT_MASS = 1e3       # reduced frequency of the apparent-mass limit Q_g/(ik)^2
METHOD = ("strip theory (Theodorsen): vertical gust uniform along chord and span as the "
          "uniform plunge h' = -w_g of every strip; gust GAF column Q_g(ik) ~ A0g + A1g ik + "
          "D (ikI - R)^-1 Eg ik with the case's D and lag fixed, A0g = Re Q_g(0), A1g and Eg "
          "by linear least squares on Q_g(ik)/(ik) (force per unit gust velocity) over the "
          "case's reduced-frequency grid with its weights; b_gust = -[0; Mbar^-1 q (b/V) "
          "A1g; Eg], d_gust = sensor rows of b_gust / g0; apparent mass A2g (needs dw_g/dt) "
          "not represented")
ERRORS = ("relative errors of the flown column's force per unit gust velocity Q_g(ik)/(ik): "
          "overall/per_row/worst over the grid's k > 0 (rfa.py's definitions), band over "
          "k <= 2 k_c, quasi_steady at k -> 0")


@dataclass(frozen=True)
class GustFit:
    """The gust column's fit: Q_g(p) ~ A0 + A1 p + D (pI - R)^-1 E p (p = ik)."""

    k: Array              # the case fit's reduced-frequency grid (includes 0)
    Q: CArray             # (nk, n) tabulated gust GAF column, per metre of plunge
    A0: Array             # (n,)
    A1: Array             # (n,)
    E: Array              # (n_lag,)
    D: Array              # (n, n_lag): the case's, fixed
    lags: Array           # (n_lag,): the case's, fixed
    k_c: float            # the critical mode's reduced frequency at the flight speed
    q_static: Array       # (n,) exact quasi-steady force per velocity lim Q_g(ik)/(ik)
    q_kc: CArray          # (n,) exact Q_g(i k_c)
    a2: Array             # (n,) the exact apparent-mass term lim Q_g(ik)/(ik)^2 (not flown)

    def evaluate(self, p: complex | CArray) -> CArray:
        """Q_g,fit(p): shape p.shape + (n,)."""
        pp = np.asarray(p, dtype=complex)[..., None]
        lag = pp / (pp + self.lags)                                  # (..., nl)
        return np.asarray(self.A0 + self.A1 * pp + (lag * self.E) @ self.D.T, dtype=complex)

    def per_velocity(self, k_max: float = np.inf) -> tuple[CArray, CArray]:
        """(fit, exact) Q_g(ik)/(ik) on the grid's points 0 < k <= k_max."""
        sel = (self.k > 0) & (self.k <= k_max)
        ik = 1j * self.k[sel][:, None]
        return self.evaluate(1j * self.k[sel]) / ik, self.Q[sel] / ik

    def quasi_steady(self) -> Array:
        """The fit's lim Q_g(p)/p at p -> 0: A1 + D (-R)^-1 E (what a steady gust feels)."""
        return np.asarray(self.A1 + self.D @ (self.E / self.lags), dtype=float)

    def provenance(self) -> dict[str, Any]:
        fit_v, ex_v = self.per_velocity()
        errs = fit_errors(fit_v[:, :, None], ex_v[:, :, None])
        band_f, band_x = self.per_velocity(2 * self.k_c)
        qs = self.quasi_steady()
        scale = float(np.max(np.abs(self.Q)))
        return {
            "method": METHOD,
            "input": "w_g: vertical gust velocity, m/s, positive up",
            "A0": self.A0.tolist(), "A1": self.A1.tolist(), "E": self.E.tolist(),
            "A2_not_flown": self.a2.tolist(),
            "error_definition": ERRORS,
            "overall_error": errs.overall, "worst_error": errs.worst,
            "per_row_error": errs.per_element[:, 0].tolist(),
            "band_error": float(np.linalg.norm(band_f - band_x) / np.linalg.norm(band_x)),
            "quasi_steady_error": float(np.linalg.norm(qs - self.q_static)
                                        / np.linalg.norm(self.q_static)),
            "a0_max_rel": float(np.max(np.abs(self.A0)) / scale) if scale > 0 else 0.0,
            "a2_share_at_kc": float(np.linalg.norm(self.a2) * self.k_c**2
                                    / np.linalg.norm(self.q_kc)),
            "k_c": self.k_c,
        }


def fit_gust(model: AeroelasticModel, fit: MinStateFit, weights: Array, k_c: float,
             mach: float, correction: object | None) -> GustFit:
    """The gust column of `model` fitted with `fit`'s D and lags fixed, on fit.k and weights."""
    kg = np.asarray(fit.k, dtype=float)
    d = np.asarray(fit.D)
    lags = np.asarray(fit.lags)
    n, nl = d.shape
    q = model.gust_gaf(kg, mach=mach, correction=correction)            # (nk, n)
    i0 = int(np.flatnonzero(kg == 0.0)[0])
    keep = np.arange(kg.size) != i0
    a0 = q[i0].real.copy()
    p = 1j * kg[keep]
    sw = np.sqrt(np.asarray(weights, dtype=float)[keep])
    # Unknowns A1 (n), E (nl): (Q_g - A0)/p = A1 + D E / (p + gamma), row by row, weighted.
    y = (q[keep] - a0[None, :]) / p[:, None]
    frac = 1.0 / (p[:, None] + lags[None, :])                       # (nk, nl)
    blocks, rhs = [], []
    for r in range(n):
        blk = np.zeros((p.size, n + nl), dtype=complex)
        blk[:, r] = 1.0
        blk[:, n:] = frac * d[r][None, :]
        blocks.append(blk * sw[:, None])
        rhs.append(y[:, r] * sw)
    big = np.vstack(blocks)
    b = np.concatenate(rhs)
    sol, *_ = np.linalg.lstsq(np.vstack([big.real, big.imag]), np.concatenate([b.real, b.imag]),
                              rcond=None)
    extra = model.gust_gaf(np.array([K_QUASI_STEADY, k_c, K_APPARENT_MASS]), mach=mach,
                           correction=correction)
    return GustFit(k=kg, Q=q, A0=a0, A1=sol[:n], E=sol[n:], D=d, lags=lags, k_c=float(k_c),
                   q_static=np.asarray((extra[0] / (1j * K_QUASI_STEADY)).real, dtype=float),
                   q_kc=extra[1],
                   a2=np.asarray((extra[2] / (1j * K_APPARENT_MASS) ** 2).real, dtype=float))


def gust_columns(model: AeroelasticModel, fit: MinStateFit, gfit: GustFit, density: float,
                 speed: float, sensor_rows: Array) -> tuple[Array, Array]:
    """(b_gust, d_gust): the state derivative and the sensors' acceleration (g) per m/s of
    vertical gust, for the state [xi, xi', x_a] of statespace.assemble at this flight point."""
    n = model.n
    q = 0.5 * density * speed**2
    tb = model.b_ref / speed
    a2 = np.asarray(fit.A2)
    mbar = model.mass() - q * tb**2 * a2[:n, :n]
    mi = np.linalg.inv(mbar)
    b = np.zeros(2 * n + gfit.E.size)
    b[n:2 * n] = -(mi @ (q * tb * gfit.A1))
    b[2 * n:] = -gfit.E
    d = (sensor_rows / G0) @ b[n:2 * n]
    return b, d


def steady_state(a: Array, b_gust: Array) -> Array:
    """The state a steady 1 m/s gust holds (z' = 0): z = -a^-1 b_gust."""
    return np.asarray(-np.linalg.solve(a, b_gust), dtype=float)
