"""Doublet-lattice aerodynamics (DLM) of a trapezoidal wing, with DLR's PanelAero.

PanelAero (PyPI `panelaero`, BSD-3, DLR-AE; A. Voss) computes the aerodynamic influence
coefficients of the vortex-lattice (VLM, steady) and doublet-lattice (DLM, the oscillatory
increment: Rodden, Giesing & Kalman 1971, parabolic kernel with Laschka's approximation) methods
on a lattice of trapezoidal boxes. It has no mesh builder and no spline; this module adds them:

* `Planform` / `build_mesh`: a trapezoidal wing half (root at y = 0, tip at the semi-span),
  divided into chordwise x spanwise boxes along constant-chord-fraction and constant-y lines,
  with control surfaces as panel groups whose hinge lines are mesh lines.
* `beam_spline`: a beam along a swept elastic axis (structure.WingFE) carries the boxes on
  rigid arms normal to the axis (the convention of structure.py: a point x aft of the axis moves
  up by w - x phi): the displacement and its streamwise slope at the boxes per structural DOF.
* `panel_aic` / `generalised_forces`: the pressure-coefficient AIC Q_jj(ik, M) and the
  generalised aerodynamic forces Q(ik, M) in the conventions of flutter.py.

Conventions
-----------
Axes: x aft (the free stream), y to the right (the right wing half is meshed), z up. Each box
has the corners 1 (leading edge, inboard), 2 (trailing edge, inboard), 3 (trailing edge,
outboard), 4 (leading edge, outboard): PanelAero's "left to right" order, normal +z. The
doublet (bound vortex) line is the box's quarter-chord line P1-P3, whose midpoint l is where
the box's load acts; the normalwash is satisfied at the three-quarter-chord midpoint j.

PanelAero's AIC: cp_j = Q_jj w_j, where cp is the lifting pressure coefficient (lower minus
upper, positive along +z) and w_j the normalwash of the free stream relative to the box over
V (a nose-up angle of attack alpha gives w = +alpha). For a box moving with z(x, t) = Re(z e^{i
omega t}), w_j = -(dz/dx + i k_pa z), with PanelAero's reduced frequency k_pa = omega / V in
1/m (NOT Nastran's omega c_ref / 2V). The generalised force on coordinate h is the work of the
box loads q_dyn cp_l A_l on the displacement at l:

    f = q_dyn Q(ik) eta,   Q(ik) = -Z_l^T diag(A) Q_jj(k / b_ref) (S_j + i (k / b_ref) Z_j),

with flutter.py's reduced frequency k = omega b_ref / V (so k_pa = k / b_ref), Z the
displacements (m per unit coordinate) and S the streamwise slopes at the boxes' points.

Symmetry: only the right half is meshed and its work counted (the structural model is the
half wing). The left half is the mirror image; its boxes act on the right half's points as the
right half's boxes act on the mirrored points, so the half-wing influence matrix is
A_RR +- A_R'R, where A_R'R are the influences of the right boxes on the mirror images of the
right boxes' points (+: symmetric motion, -: antisymmetric). This equals meshing both halves
and solving the full lattice (tests/test_dlm.py checks it to round-off) at half the kernel
evaluations. PanelAero's own `xz_symmetry=True` option mirrors the boxes as right-to-left
boxes with flipped normals; its VLM part handles that, but the DLM kernel takes the mirrored
boxes' dihedral as 0 instead of 180 deg, so their oscillatory increment enters with the wrong
sign: on the Goland wing it gives 155.3 m/s on 6 x 12 boxes where both halves give 164.4
(tests/test_dlm.py, tools/dlm_convergence.py, docs/model.md). It is not used here. Only
planar lattices (z = 0) are built, as the mirror images of non-planar boxes would need their
own dihedral.
"""

from __future__ import annotations

import copy
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

# panelaero.DLM calls np.seterr(all="ignore") for the whole process on import (its kernels meet
# expected singularities), which would silence every other module's float warnings: the state
# is put back at once, and the kernels run under np.errstate(all="ignore") instead (`_ajj`).
_NP_ERR = np.geterr()
from panelaero import DLM, VLM  # noqa: E402

np.seterr(**_NP_ERR)

from plant_server.aeroelastic.structure import WingFE  # noqa: E402

FArray = NDArray[np.float64]
CArray = NDArray[np.complex128]
IArray = NDArray[np.int64]
Symmetry = Literal["symmetric", "antisymmetric", "none"]

__all__ = [
    "ControlSurface",
    "PanelMesh",
    "Planform",
    "beam_spline",
    "build_mesh",
    "datcom_lift_slope",
    "generalised_forces",
    "lift_slope",
    "panel_aic",
    "surface_motion",
]


# --------------------------------------------------------------------------------------------
# Planform and mesh
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ControlSurface:
    """A control surface: a panel group on [eta0, eta1] of the semi-span (fractions of it),
    aft of the hinge at chord fraction 1 - chord_fraction (kind "te", trailing edge) or ahead
    of it at chord_fraction (kind "le", leading-edge flap)."""

    name: str
    eta0: float
    eta1: float
    chord_fraction: float
    kind: Literal["te", "le"] = "te"

    def __post_init__(self) -> None:
        if not 0.0 <= self.eta0 < self.eta1 <= 1.0:
            raise ValueError(f"surface {self.name}: need 0 <= eta0 < eta1 <= 1")
        if not 0.0 < self.chord_fraction < 1.0:
            raise ValueError(f"surface {self.name}: chord_fraction must be in (0, 1)")

    @property
    def hinge_fraction(self) -> float:
        """Chord fraction of the hinge line from the leading edge."""
        return 1.0 - self.chord_fraction if self.kind == "te" else self.chord_fraction


@dataclass(frozen=True)
class Planform:
    """A trapezoidal wing half: root chord at y = 0 with its leading edge at x_le_root, tip
    chord at y = semi_span_m, leading edge swept back by le_sweep_deg."""

    semi_span_m: float
    root_chord_m: float
    tip_chord_m: float
    le_sweep_deg: float = 0.0
    x_le_root_m: float = 0.0

    def __post_init__(self) -> None:
        if min(self.semi_span_m, self.root_chord_m, self.tip_chord_m) <= 0:
            raise ValueError("semi-span and chords must be positive")
        if abs(self.le_sweep_deg) >= 70.0:
            raise ValueError("leading-edge sweep must be within +-70 deg")

    @staticmethod
    def from_aspect_ratio(aspect_ratio: float, taper: float, le_sweep_deg: float,
                          semi_span_m: float = 1.0) -> Planform:
        """The planform of a (full-wing) aspect ratio (2 s)^2 / S and taper ratio."""
        area = (2.0 * semi_span_m) ** 2 / aspect_ratio          # both halves
        root = area / (semi_span_m * (1.0 + taper))
        return Planform(semi_span_m, root, taper * root, le_sweep_deg)

    @property
    def taper(self) -> float:
        return self.tip_chord_m / self.root_chord_m

    @property
    def area_half_m2(self) -> float:
        return 0.5 * (self.root_chord_m + self.tip_chord_m) * self.semi_span_m

    @property
    def aspect_ratio(self) -> float:
        """Of the whole wing (both halves)."""
        return (2.0 * self.semi_span_m) ** 2 / (2.0 * self.area_half_m2)

    @property
    def mean_aerodynamic_chord_m(self) -> float:
        t = self.taper
        return 2.0 / 3.0 * self.root_chord_m * (1 + t + t * t) / (1 + t)

    def tan_sweep(self, chord_fraction: float) -> float:
        """tan of the sweep of the line at chord_fraction (0: leading edge, 1: trailing)."""
        return float(np.tan(np.deg2rad(self.le_sweep_deg))
                     + chord_fraction * (self.tip_chord_m - self.root_chord_m)
                     / self.semi_span_m)

    def leading_edge_x(self, y: FArray) -> FArray:
        return self.x_le_root_m + np.tan(np.deg2rad(self.le_sweep_deg)) * np.asarray(y)

    def chord(self, y: FArray) -> FArray:
        eta = np.asarray(y) / self.semi_span_m
        return self.root_chord_m + eta * (self.tip_chord_m - self.root_chord_m)

    def point(self, chord_fraction: FArray, y: FArray) -> FArray:
        """x of the point at chord_fraction of the local chord at span station y."""
        return self.leading_edge_x(y) + np.asarray(chord_fraction) * self.chord(y)


@dataclass
class PanelMesh:
    """Boxes of one wing half, corners (n, 4, 3) in PanelAero's order (module docstring),
    spanwise strip by strip from the root, chordwise from the leading edge within a strip."""

    planform: Planform
    corners: FArray
    n_chordwise: int
    n_spanwise: int
    groups: dict[str, IArray] = field(default_factory=dict)
    hinges: dict[str, tuple[FArray, FArray]] = field(default_factory=dict)
    surfaces: tuple[ControlSurface, ...] = ()

    @property
    def n(self) -> int:
        return int(self.corners.shape[0])

    def _quarter(self, frac: float) -> tuple[FArray, FArray]:
        c = self.corners
        inner = c[:, 0] + frac * (c[:, 1] - c[:, 0])
        outer = c[:, 3] + frac * (c[:, 2] - c[:, 3])
        return inner, outer

    def aerogrid(self) -> dict[str, object]:
        """PanelAero's aerogrid dict of these boxes (keys as DLR's Loads Kernel builds them)."""
        p1, p3 = self._quarter(0.25)
        j1, j3 = self._quarter(0.75)
        c = self.corners
        chord = 0.5 * ((c[:, 1, 0] - c[:, 0, 0]) + (c[:, 2, 0] - c[:, 3, 0]))
        span = c[:, 3, 1] - c[:, 0, 1]
        area = chord * span                   # a trapezoid with streamwise sides
        mid_l = 0.5 * (p1 + p3)
        return {"n": self.n, "l": chord, "A": area,
                "N": np.tile([0.0, 0.0, 1.0], (self.n, 1)),
                "offset_P1": p1, "offset_P3": p3, "offset_l": mid_l, "offset_k": mid_l.copy(),
                "offset_j": 0.5 * (j1 + j3)}

    @property
    def area(self) -> FArray:
        return np.asarray(self.aerogrid()["A"], dtype=float)

    def points(self, which: Literal["l", "j"]) -> FArray:
        """(n, 3) load points l (quarter chord) or normalwash points j (three-quarter chord)."""
        return np.asarray(self.aerogrid()[f"offset_{which}"], dtype=float)

    def mirrored_both_halves(self) -> PanelMesh:
        """The whole wing: the mirrored left half (boxes still left to right, normal +z,
        box i of the left half the image of box i of the right) followed by this half."""
        m = self.corners.copy()
        m[:, :, 1] *= -1.0
        left = m[:, [3, 2, 1, 0], :]          # inboard/outboard swap keeps left-to-right
        both = np.concatenate([left, self.corners])
        groups = {k: np.concatenate([v, v + self.n]) for k, v in self.groups.items()}
        return PanelMesh(self.planform, both, self.n_chordwise, 2 * self.n_spanwise, groups,
                         dict(self.hinges), self.surfaces)


def _divide(breaks: Sequence[float], n: int) -> FArray:
    """n intervals on [breaks[0], breaks[-1]] with every break a node: each segment gets a
    share of n proportional to its length (at least one)."""
    b = np.unique(np.clip(np.asarray(breaks, dtype=float), breaks[0], breaks[-1]))
    lengths = np.diff(b)
    if n < lengths.size:
        raise ValueError(f"{n} divisions cannot resolve {lengths.size} segments")
    share = np.maximum(1, np.floor(n * lengths / lengths.sum()).astype(int))
    while share.sum() < n:               # largest remaining boxes split first
        share[np.argmax(lengths / share)] += 1
    while share.sum() > n:
        cand = np.flatnonzero(share > 1)
        share[cand[np.argmin(lengths[cand] / share[cand])]] -= 1
    nodes = [np.linspace(b[i], b[i + 1], share[i] + 1)[:-1] for i in range(lengths.size)]
    return np.concatenate([*nodes, b[-1:]])


def build_mesh(planform: Planform, n_chordwise: int, n_spanwise: int,
               surfaces: Sequence[ControlSurface] = ()) -> PanelMesh:
    """Boxes on constant-chord-fraction and constant-y lines of the right wing half.

    Uniform divisions (the DLM's usual practice: box aspect ratio near one or two, chordwise
    box length well under the shortest wavelength V/f), except that every surface's hinge and
    span edges are mesh lines: the divisions are shared out between them (`_divide`).
    """
    if n_chordwise < 1 or n_spanwise < 1:
        raise ValueError("need at least one box in each direction")
    xb = [0.0, 1.0, *[s.hinge_fraction for s in surfaces]]
    yb = [0.0, 1.0, *[e for s in surfaces for e in (s.eta0, s.eta1)]]
    xf = _divide(sorted(xb), n_chordwise)
    eta = _divide(sorted(yb), n_spanwise)
    y = eta * planform.semi_span_m
    boxes = []
    for iy in range(eta.size - 1):
        y0, y1 = y[iy], y[iy + 1]
        for ix in range(xf.size - 1):
            f0, f1 = xf[ix], xf[ix + 1]
            boxes.append([[planform.point(f0, y0), y0, 0.0], [planform.point(f1, y0), y0, 0.0],
                          [planform.point(f1, y1), y1, 0.0], [planform.point(f0, y1), y1, 0.0]])
    corners = np.asarray(boxes, dtype=float)
    nxc = xf.size - 1
    groups: dict[str, IArray] = {}
    hinges: dict[str, tuple[FArray, FArray]] = {}
    xc = 0.5 * (xf[1:] + xf[:-1])
    ec = 0.5 * (eta[1:] + eta[:-1])
    for s in surfaces:
        on_x = xc > s.hinge_fraction if s.kind == "te" else xc < s.hinge_fraction
        on_y = (ec > s.eta0) & (ec < s.eta1)
        idx = [iy * nxc + ix for iy in np.flatnonzero(on_y) for ix in np.flatnonzero(on_x)]
        groups[s.name] = np.asarray(idx, dtype=np.int64)
        ya, yb_ = s.eta0 * planform.semi_span_m, s.eta1 * planform.semi_span_m
        hinges[s.name] = (np.array([planform.point(s.hinge_fraction, ya), ya, 0.0]),
                          np.array([planform.point(s.hinge_fraction, yb_), yb_, 0.0]))
    return PanelMesh(planform, corners, nxc, eta.size - 1, groups, hinges, tuple(surfaces))


# --------------------------------------------------------------------------------------------
# Splines: displacements and slopes at the boxes' points
# --------------------------------------------------------------------------------------------
@dataclass
class PanelMotion:
    """Per column (DOF or coordinate): z at the load points l, z and dz/dx at the normalwash
    points j; arrays (n_box, n_col)."""

    z_l: FArray
    z_j: FArray
    slope_j: FArray

    def __matmul__(self, basis: FArray) -> PanelMotion:
        return PanelMotion(self.z_l @ basis, self.z_j @ basis, self.slope_j @ basis)

    def hstack(self, other: PanelMotion) -> PanelMotion:
        return PanelMotion(np.hstack([self.z_l, other.z_l]), np.hstack([self.z_j, other.z_j]),
                           np.hstack([self.slope_j, other.slope_j]))


def _beam_rows(fe: WingFE, pts: FArray, x_axis_root: float, sweep_rad: float
               ) -> tuple[FArray, FArray]:
    """(n_pt, n_full) rows of z and dz/dx at points (x, y) carried by the beam on rigid arms
    normal to its axis: the arm's root at s = (p - r0).e_s, the point d = (p - r0).e_n aft of
    the axis, z = w(s) - d phi(s), and beyond the beam's ends the end section continued
    rigidly (w + theta (s - s_end) - d phi)."""
    sl, cl = np.sin(sweep_rad), np.cos(sweep_rad)
    length = fe.spec.length_m
    rz = np.zeros((pts.shape[0], fe.n_full))
    rs = np.zeros_like(rz)
    h = 1e-7 * length
    for i, (x, y) in enumerate(pts[:, :2]):
        dx = x - x_axis_root
        s = dx * sl + y * cl
        d = dx * cl - y * sl
        se = float(np.clip(s, 0.0, length))
        rw, rt, rp = fe.interpolation(se)
        # phi is linear on an element: its slope from a centred difference inside the element
        a, b = max(se - h, 0.0), min(se + h, length)
        dphi = (fe.interpolation(b)[2] - fe.interpolation(a)[2]) / (b - a)
        if se == s:
            rz[i] = rw - d * rp
            rs[i] = rt * sl - rp * cl - d * dphi * sl
        else:                                    # rigid continuation of the end section
            rz[i] = rw + rt * (s - se) - d * rp
            rs[i] = rt * sl - rp * cl
    return rz, rs


def beam_spline(mesh: PanelMesh, fe: WingFE, x_axis_root: float,
                sweep_rad: float | None = None) -> PanelMotion:
    """The beam-with-rigid-arms spline, per full DOF of `fe` (multiply by a basis: `@`).

    The elastic axis starts at (x_axis_root, 0) and is swept back by sweep_rad (default the
    beam's own fe.spec.sweep_rad); the beam's s runs along it.
    """
    sw = fe.spec.sweep_rad if sweep_rad is None else float(sweep_rad)
    zl, _ = _beam_rows(fe, mesh.points("l"), x_axis_root, sw)
    zj, sj = _beam_rows(fe, mesh.points("j"), x_axis_root, sw)
    return PanelMotion(zl, zj, sj)


def surface_motion(mesh: PanelMesh, names: Sequence[str] | None = None) -> PanelMotion:
    """Columns of unit rotations of the control surfaces about their hinge lines (trailing
    edge down positive for "te", leading edge down positive for "le"); the rest of the wing
    at rest. A point a distance d aft of the hinge line (normal to it, d > 0 aft) moves by
    -d delta on a trailing-edge surface and by +d delta on a leading-edge flap (d < 0 there:
    down), so the streamwise slope is -/+ cos(hinge sweep) delta on the surface."""
    sel = [s for s in mesh.surfaces if names is None or s.name in names]
    cols = [np.zeros((mesh.n, len(sel))) for _ in range(3)]
    for c, s in enumerate(sel):
        p0, p1 = mesh.hinges[s.name]
        t = (p1 - p0)[:2] / np.linalg.norm((p1 - p0)[:2])
        nrm = np.array([t[1], -t[0]])             # in-plane normal pointing aft
        idx = mesh.groups[s.name]
        sign = -1.0 if s.kind == "te" else 1.0
        for out, pts in ((0, mesh.points("l")), (1, mesh.points("j"))):
            d = (pts[idx, :2] - p0[:2]) @ nrm
            cols[out][idx, c] = sign * d
        cols[2][idx, c] = sign * nrm[0]
    return PanelMotion(*cols)


# --------------------------------------------------------------------------------------------
# Influence coefficients and generalised forces
# --------------------------------------------------------------------------------------------
def _ajj(grid: dict[str, object], mach: float, k_pa: float) -> CArray:
    """PanelAero's normalwash AIC, steady VLM part plus the DLM's oscillatory increment
    (as DLM.calc_Qjjs assembles it; both modify their input, hence the copies)."""
    with np.errstate(all="ignore"):
        a_vlm, _ = VLM.calc_Ajj(aerogrid=copy.deepcopy(grid), Ma=mach)
        if k_pa == 0.0:
            a = np.asarray(a_vlm, dtype=complex)
        else:
            a = np.asarray(a_vlm + DLM.calc_Ajj(aerogrid=copy.deepcopy(grid), Ma=mach, k=k_pa,
                                                method="parabolic"), dtype=complex)
    if not np.all(np.isfinite(a)):
        raise ValueError("the doublet-lattice AIC is not finite: a degenerate box or a "
                         "normalwash point on a vortex line")
    return a


def _mirror_receivers(grid: dict[str, object]) -> dict[str, object]:
    """The same boxes as senders, the mirror images (y -> -y) of their points as receivers."""
    g = copy.deepcopy(grid)
    for key in ("offset_j",):
        p = np.array(g[key], dtype=float)
        p[:, 1] *= -1.0
        g[key] = p
    return g


def panel_aic(mesh: PanelMesh, mach: float, k_pa: ArrayLike,
              symmetry: Symmetry = "symmetric") -> CArray:
    """Q_jj(ik, M) of the right half, (nk, n, n): cp_j = Q_jj w_j (module docstring).

    k_pa: PanelAero's reduced frequencies omega / V in 1/m. symmetry: the left half moving as
    the mirror image ("symmetric"), opposite ("antisymmetric"), or absent ("none": an isolated
    half wing, as a wing on a wall-less root).
    """
    if not 0.0 <= mach < 1.0:
        raise ValueError("the doublet-lattice method here is subsonic: 0 <= mach < 1")
    if not np.allclose(mesh.corners[:, :, 2], 0.0):
        raise ValueError("only planar meshes (z = 0) are supported")
    ks = np.atleast_1d(np.asarray(k_pa, dtype=float))
    grid = mesh.aerogrid()
    mirror = _mirror_receivers(grid) if symmetry != "none" else None
    sign = {"symmetric": 1.0, "antisymmetric": -1.0, "none": 0.0}[symmetry]
    out = np.zeros((ks.size, mesh.n, mesh.n), dtype=complex)
    for i, k in enumerate(ks):
        a = _ajj(grid, mach, float(k))
        if mirror is not None:
            a = a + sign * _ajj(mirror, mach, float(k))
        out[i] = -np.linalg.inv(a)
    return out


def generalised_forces(mesh: PanelMesh, motion: PanelMotion, k_grid: ArrayLike, b_ref: float,
                       mach: float = 0.0, symmetry: Symmetry = "symmetric",
                       aic: CArray | None = None) -> CArray:
    """Q(ik, M), (nk, n_col, n_col), on flutter.py's grid k = omega b_ref / V:
    f = q_dyn Q eta (rows: the work on each column's displacement at the load points).
    aic: the Q_jj of `panel_aic` at k_grid / b_ref, when already computed."""
    k = np.atleast_1d(np.asarray(k_grid, dtype=float))
    qjj = panel_aic(mesh, mach, k / b_ref, symmetry) if aic is None else aic
    wl = motion.z_l * mesh.area[:, None]                         # (n_box, n_col)
    w = -(motion.slope_j[None] + 1j * (k / b_ref)[:, None, None] * motion.z_j[None])
    return np.asarray(np.einsum("pa,kpq,kqb->kab", wl, qjj, w), dtype=complex)


# --------------------------------------------------------------------------------------------
# Steady lift slope and the lifting-surface estimate it is checked against
# --------------------------------------------------------------------------------------------
def lift_slope(mesh: PanelMesh, mach: float, k_pa: float = 0.0,
               symmetry: Symmetry = "symmetric", aic: CArray | None = None) -> complex:
    """dC_L/d(alpha) per radian of the whole wing (symmetric) from the AIC: a uniform
    normalwash w = alpha on every box, C_L = sum(cp A) / sum(A)."""
    q = panel_aic(mesh, mach, [k_pa], symmetry)[0] if aic is None else aic
    cp = q @ np.ones(mesh.n)
    return complex(np.sum(cp * mesh.area) / np.sum(mesh.area))


def datcom_lift_slope(aspect_ratio: float, tan_half_chord_sweep: float, mach: float,
                      kappa: float = 1.0) -> float:
    """Lifting-surface estimate of a straight-tapered wing's lift slope per radian:

        C_L_alpha = 2 pi A / (2 + sqrt(A^2 beta^2 / kappa^2 (1 + tan^2(Lambda_c/2) / beta^2)
                    + 4)),   beta = sqrt(1 - M^2),

    the Helmbold (1942) equation extended to sweep and compressibility by Polhamus, as USAF
    DATCOM (Hoak et al., 1978 rev., section 4.1.3.2, eq. 4.1.3.2-a; also Polhamus, NACA TN
    3911, 1957) gives it for subsonic speeds; kappa = c_l_alpha / (2 pi / beta), 1 for thin
    aerofoil theory. DATCOM quotes it within a few per cent of lifting-surface theory and test
    for such wings.
    """
    beta2 = 1.0 - mach * mach
    a = aspect_ratio
    root = np.sqrt(a * a * beta2 / kappa**2 * (1.0 + tan_half_chord_sweep**2 / beta2) + 4.0)
    return float(2.0 * np.pi * a / (2.0 + root))


# --------------------------------------------------------------------------------------------
# A structural model's generalised forces
# --------------------------------------------------------------------------------------------
# The reduced frequencies (k = omega b_ref / V) at which `hil flutter` tabulates the DLM's
# GAF: fewer than analysis.K_GRID's 20 (each k costs a kernel evaluation of every box pair:
# 0.3 s at 10 x 20 boxes); flutter.py interpolates between them with a cubic spline. On the
# Goland wing (6 x 12 boxes) this grid and analysis.K_GRID give the same flutter point within
# 3e-5, the 6-point grid of tests/test_dlm.py within 7e-5 (tools/dlm_convergence.py).
K_GRID = np.array([0.0, 0.02, 0.05, 0.1, 0.2, 0.3, 0.45, 0.65, 0.9, 1.2, 1.6, 2.2])


def model_motion(mesh: PanelMesh, fe: WingFE, basis: FArray, x_axis_root: float
                 ) -> PanelMotion:
    """The boxes' motion per structural coordinate (columns of `basis`, full DOFs)."""
    return beam_spline(mesh, fe, x_axis_root) @ basis
