"""Couples the finite-element wing to strip-theory aerodynamics: the generalised forces.

An `AeroelasticModel` holds a wing's structure (WingFE), a set of structural coordinates
(normal modes, or any basis of them such as the POD basis), the aerodynamic strips and the
control inputs. Its `gaf` gives the generalised aerodynamic forces Q(ik) on the columns
[structural coordinates..., inputs...] so that the generalised force is q_dyn * Q @ [xi; delta];
`gust_gaf` the column of a vertical gust (a uniform plunge of the strips, gust.py).

Control inputs:
* a trailing-edge surface (aileron, flap): the actuator position delta rotates it
  kinematically, a unit rotation beta = 1 on its strips. A surface that is also a structural
  DOF (the aileron, on its actuator's hinge spring) adds its elastic rotation from the modes'
  beta component on the same strips: beta = delta + beta_elastic. Neglected, for every surface:
  the inertial forces of the surfaces' own accelerations.
* a leading-edge flap (leading edge down), hinge at c_h: by linearity it is a nose-down pitch of
  the section about the hinge plus a trailing-edge-down rotation of the part aft of the hinge,
  i.e. the section motion [w/b, alpha, beta] = [a - c_h, -1, +1] with the flap hinge at c_h.
  Its strips form a second strip set (hinge at the leading-edge flap hinge). Neglected: the
  effect of the leading-edge flap's motion on the aileron's hinge moment (far apart).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from plant_server.aeroelastic.strip import StripSet, strip_gaf
from plant_server.aeroelastic.structure import Modes, WingFE

Array = NDArray[np.float64]
CArray = NDArray[np.complex128]


@dataclass(frozen=True)
class InputSpec:
    """One control input: how it enters (TE strips, LE strips); hinge_name: its elastic DOF."""

    name: str
    kind: str                         # "te" | "le" | "none"
    y_range: tuple[float, float] = (0.0, 0.0)   # in strip y (the strips' own coordinate)
    hinge_name: str = ""


@dataclass
class AeroelasticModel:
    fe: WingFE
    basis: Array                      # (n_full, n) structural coordinates: full DOFs = basis @ xi
    strips_te: StripSet               # hinge c at the trailing-edge surfaces (nan elsewhere)
    strips_le: StripSet | None        # hinge c at the leading-edge flaps (nan elsewhere)
    strip_s: Array                    # beam station of each strip centre
    inputs: tuple[InputSpec, ...] = ()
    b_ref: float = 1.0
    damping_ratio: Array | None = None   # structural viscous damping per basis vector (modes)
    sweep_tan: float = 0.0            # tan(sweep): the bending slope's quasi-steady wash-out
    transonic_mask: Array | None = None   # strips where the transonic correction acts (bool)
    _cache: dict[str, Array] = field(default_factory=dict, repr=False)

    @staticmethod
    def from_modes(fe: WingFE, modes: Modes, strips_te: StripSet, strips_le: StripSet | None,
                   strip_s: Array, inputs: tuple[InputSpec, ...], b_ref: float,
                   damping_ratio: float) -> AeroelasticModel:
        return AeroelasticModel(fe, modes.phi, strips_te, strips_le, strip_s, inputs, b_ref,
                                np.full(modes.n, damping_ratio), float(np.tan(fe.spec.sweep_rad)))

    @property
    def n(self) -> int:
        return int(self.basis.shape[1])

    @property
    def n_inputs(self) -> int:
        return len(self.inputs)

    def with_basis(self, basis: Array, damping_ratio: Array | None = None) -> AeroelasticModel:
        return AeroelasticModel(self.fe, basis, self.strips_te, self.strips_le, self.strip_s,
                                self.inputs, self.b_ref, damping_ratio, self.sweep_tan,
                                self.transonic_mask)

    # --- structure in the basis ------------------------------------------------------------
    def mass(self) -> Array:
        return self.basis.T @ self.fe.m_full @ self.basis

    def stiffness(self) -> Array:
        return self.basis.T @ self.fe.k_full @ self.basis

    def damping(self) -> Array:
        """Viscous structural damping 2*zeta*omega, defined on the modes and carried along."""
        if "c" in self._cache:
            return self._cache["c"]
        m, k = self.mass(), self.stiffness()
        zeta = self.damping_ratio if self.damping_ratio is not None else np.zeros(self.n)
        # Modal damping in the basis's own normal modes, mapped back.
        lam, v = np.linalg.eig(np.linalg.solve(m, k))
        order = np.argsort(lam.real)
        lam, v = lam.real[order], v.real[:, order]
        mv = v.T @ m @ v
        v = v / np.sqrt(np.diag(mv))
        om = np.sqrt(np.clip(lam, 0.0, None))
        z = zeta if len(zeta) == self.n else np.full(self.n, float(np.mean(zeta)))
        c_modal = np.diag(2 * z * om)
        vinv = np.linalg.inv(v)
        c = vinv.T @ c_modal @ vinv
        self._cache["c"] = c
        return c

    def input_stiffness(self) -> Array:
        """(n, n_inputs) structural force per unit input: zero, the actuators are kinematic."""
        return np.zeros((self.n, self.n_inputs))

    # --- aerodynamics --------------------------------------------------------------------
    def _section_shapes(self) -> tuple[Array, Array]:
        """(n_strip, n) plunge w and angle of attack of every basis vector at the strips.

        The angle is the twist phi less tan(sweep) times the bending slope: on a swept-back
        wing, bending up washes the streamwise sections out (the quasi-steady sweep term of
        modified strip theory, Barmby et al. NACA 1014).
        """
        rows_w, rows_p = [], []
        for s in self.strip_s:
            rw, rt, rp = self.fe.interpolation(float(s))
            rows_w.append(rw)
            rows_p.append(rp - self.sweep_tan * rt)
        return np.array(rows_w) @ self.basis, np.array(rows_p) @ self.basis

    def shapes(self) -> tuple[Array, Array | None]:
        """Strip motions [w/b, alpha, beta] per unit column, for the TE and LE strip sets."""
        w, p = self._section_shapes()
        st = self.strips_te
        ns, n, ni = len(self.strip_s), self.n, self.n_inputs
        te = np.zeros((ns, 3, n + ni))
        te[:, 0, :n] = w / st.b[:, None]
        te[:, 1, :n] = p
        le = np.zeros((ns, 3, n + ni)) if self.strips_le is not None else None
        if le is not None:
            le[:, 0, :n] = w / st.b[:, None]
            le[:, 1, :n] = p
        for j, inp in enumerate(self.inputs):
            on = (st.y >= inp.y_range[0]) & (st.y <= inp.y_range[1])
            if inp.kind == "te":
                te[on, 2, n + j] = 1.0
                if inp.hinge_name:
                    dof = self.fe.labels_full.index(f"hinge:{inp.hinge_name}")
                    te[on, 2, :n] = self.basis[dof][None, :]
            elif inp.kind == "le" and le is not None and self.strips_le is not None:
                c_h = self.strips_le.c[on]
                le[on, 0, n + j] = self.strips_le.a[on] - c_h
                le[on, 1, n + j] = -1.0
                le[on, 2, n + j] = 1.0
        return te, le

    def _strip_sum(self, strips: StripSet, shapes: Array, k_grid: Array, mach: float,
                   correction: object | None) -> CArray:
        """Strip GAF with the transonic correction only on the masked strips (Q is a sum)."""
        mask = self.transonic_mask
        if correction is None or mask is None or bool(np.all(mask)):
            return strip_gaf(strips, shapes, k_grid, mach=mach,
                             correction=correction if mask is None or np.any(mask) else None,
                             ref_semichord=self.b_ref)
        out = np.zeros((len(k_grid), shapes.shape[2], shapes.shape[2]), dtype=complex)
        for sel, corr in ((~mask, None), (mask, correction)):
            if np.any(sel):
                sub = StripSet(y=strips.y[sel], width=strips.width[sel], b=strips.b[sel],
                               a=strips.a[sel], c=strips.c[sel], surface=strips.surface[sel],
                               cos_sweep=strips.cos_sweep[sel])
                out += strip_gaf(sub, shapes[sel], k_grid, mach=mach, correction=corr,
                                 ref_semichord=self.b_ref)
        return out

    def gaf(self, k_grid: Array, mach: float = 0.0, correction: object | None = None) -> CArray:
        """Q(ik) on [xi; delta] columns, rows [xi; delta] (input rows are not used)."""
        k_grid = np.atleast_1d(np.asarray(k_grid, dtype=float))
        te, le = self.shapes()
        q = self._strip_sum(self.strips_te, te, k_grid, mach, correction)
        if le is not None and self.strips_le is not None:
            le_cols = [self.n + j for j, inp in enumerate(self.inputs) if inp.kind == "le"]
            if le_cols:
                q_le = self._strip_sum(self.strips_le, le, k_grid, mach, correction)
                q[:, :self.n, le_cols] = q_le[:, :self.n, le_cols]
        return q

    def gust_gaf(self, k_grid: Array, mach: float = 0.0,
                 correction: object | None = None) -> CArray:
        """(nk, n): Q(ik) of the gust input column on the structural rows, per metre of h.

        The gust column is a uniform plunge h (metres, positive up) of every strip with no
        structural motion: shape [w/b, alpha, beta] = [1/b_s, 0, 0]. A vertical gust w_g
        (positive up) uniform along the chord is, in strip theory, the section plunging with
        h' = -w_g (the same downwash, the same apparent-mass acceleration). Computed by the
        same strip sum as the structural columns (TE strips, transonic mask), so it shares
        their conventions. Q(0) is zero: a displaced plunge has no force.
        """
        k_grid = np.atleast_1d(np.asarray(k_grid, dtype=float))
        te, _ = self.shapes()
        n = self.n
        cols = np.zeros((te.shape[0], 3, n + 1))
        cols[:, :, :n] = te[:, :, :n]
        cols[:, 0, n] = 1.0 / self.strips_te.b
        q = self._strip_sum(self.strips_te, cols, k_grid, mach, correction)
        return np.asarray(q[:, :n, n], dtype=complex)

    # --- sensors -------------------------------------------------------------------------
    def point_rows(self, points: dict[str, tuple[float, float]]) -> Array:
        """(n_points, n): vertical displacement per unit coordinate at each (s, x)."""
        rows = []
        for s, x in points.values():
            rw, _, rp = self.fe.interpolation(s)
            rows.append((rw - x * rp) @ self.basis)
        return np.array(rows).reshape(len(rows), self.n)
