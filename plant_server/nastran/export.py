"""A Nastran SOL 145 (flutter) deck of a wing: written with pyNastran, read back, flown.

`hil models export-bdf CASE --out FILE.bdf` writes the structure and aerodynamics of a
database case (the F/A-18-class wing with its stores, aircraft.py) or of a uniform wing file
(WING.toml, the Goland benchmark) so that a user with Nastran, or another code that reads
Nastran bulk data, can check our flutter result with their own tool. Nobody on this project
has run the deck in Nastran: it is read back by pyNastran (tests/test_export_bdf.py), and the
model rebuilt from the read-back cards is flown by our own solvers.

What the deck holds (SI units, basic frame x aft, y to the right wing tip, z up):

* The beam of structure.py along its swept elastic axis: a GRID at every node, one CBEAM /
  PBEAM per element (MAT1 E, G; I1 = EI / E for vertical bending, J = GJ / G for torsion; the
  section's mass as PBEAM non-structural mass NSM with its centre of gravity offset M2 aft of
  the axis and its pitch inertia about that centre NSI). The grids' displacement frame
  (CORD2R 1) has x normal to the axis (aft), y along it (outboard), z up, so our DOFs are
  T3 = w, R1 = dw/ds, R2 = phi (twist, nose up). The beam has no axial or in-plane DOFs: an
  SPC1 on 1, 2, 6 of every grid removes them (the root grid is clamped, 123456).
* A mass between two beam grids (our point masses sit anywhere along the beam) is on an
  interpolation GRID on the axis whose T3, R1, R2 an MPC ties to the element's end grids with
  structure.py's own shape functions (cubic Hermite w and theta, linear phi): it moves as in
  our model, and the beam keeps the pipeline's 32 equal elements.
* Stores, pylons, the wing-tip launcher and missile: CONM2 in frame 1 (offset X1 aft of the
  axis, I11 roll and I22 pitch inertia about their own centre of gravity). A store on a pylon
  that is flexible in pitch (its own DOF in structure.py) sits on its own GRID at that place,
  tied to it by an RBE2 on every DOF but R2 and a CELAS2 pitch spring on R2.
* The aileron's hinge DOF (structure.HingedSurface: its actuator a hinge spring): an SPOINT
  (the rotation beta, trailing edge down) on a CELAS2 to ground; at the four Gauss stations
  with which structure.py integrates the surface's mass, a hinge-line GRID that moves with
  the section there and rotates by phi + beta (MPC: T3 = w - x_h phi, R1 = theta, R2 = phi +
  beta) carries the station's weight of that mass (CONM2): our surface mass term for term.
* Approximated: the elastic hinge rotation moves no aerodynamic box (the SPLINE2 ties every
  box to the beam, as our DLM path does; our strips do carry it). Structural damping: the
  pipeline's viscous ratio per mode as TABDMP1 (CRIT), PARAM KDAMP 1. Nastran's CBEAM mass
  with PARAM COUPMASS 1 is a consistent mass like ours, but not necessarily the same
  interpolation of the offset centre of gravity and of the pitch inertia; Nastran's SPLINE2
  is a beam spline fitted through the grids, ours interpolates the beam's own shape
  functions on rigid chordwise arms.
* Aerodynamics: the doublet lattice of dlm.py on the exposed wing: one CAERO1 (PAERO1) whose
  AEFACT divisions are dlm.build_mesh's boxes (every hinge line and surface edge a box
  line), AERO with SYMXZ = 1 (the mirror-image left half, our "symmetric" root), REFC = 2
  b_ref so that Nastran's k = omega REFC / 2V is flutter.py's k = omega b_ref / V; a SPLINE2
  beam spline along the y axis of frame 1 (rigid chordwise arms, as dlm.beam_spline);
  AESURF / AELIST for the four control surfaces (hinge frames CORD2R 11-14: y along the
  hinge, rotation positive trailing edge down by the right-hand rule; for the leading-edge
  flaps that is leading edge up, the opposite of the rig's command sign); MKAERO1 at the
  case's Mach number on dlm.K_GRID (k = 0 written as 0.001); FLFACT density ratio 1 (AERO's
  RHOREF is the case's density), Mach, and the velocities; FLUTTER PK; EIGRL (40 modes).
* Not in the deck: the calibrated transonic shock-lag correction of the store cases
  (theodorsen.TransonicCorrection: Nastran's DLM is linear potential flow and has no such
  term), the strip theory the database is built on (the deck's aerodynamics is the DLM, so
  Nastran's answer is to be compared with `dlm_flutter`, not with the database's strip
  flutter speed), the actuators, sensors and friction.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from plant_server import case as case_files
from plant_server.aeroelastic import aircraft as ac
from plant_server.aeroelastic import damage as dmg
from plant_server.aeroelastic import database, dlm, flutter
from plant_server.aeroelastic.aeromodel import AeroelasticModel
from plant_server.aeroelastic.analysis import TRACKED_MODE_HZ
from plant_server.aeroelastic.build import N_MODES, damping_of, model_for, strips
from plant_server.aeroelastic.pipeline import MAX_FLUTTER_HZ, flutter_sweep
from plant_server.aeroelastic.pipeline import N_SPEEDS as PIPELINE_SPEEDS
from plant_server.aeroelastic.pipeline import first_flutter as pipeline_first_flutter
from plant_server.aeroelastic.strip import StripSet
from plant_server.aeroelastic.structure import HingedSurface, PointMass, WingFE, WingSpec
from plant_server.aeroelastic.wingfile import (
    WingFile,
    WingFileError,
    load_wing,
    uniform_model,
    uniform_planform,
)

Array = NDArray[np.float64]

# Chordwise x spanwise boxes of the exposed wing half: the mesh study of this planform
# (tools/dlm_convergence_aircraft.py, docs/dlm/aircraft_convergence.json) chose 12 x 24.
DEFAULT_BOXES = (12, 24)
N_SPEEDS = 82
SPEED_RANGE = (0.3, 3.0)         # the FLFACT velocities, in multiples of the case's speed
K_MIN = 0.001                    # MKAERO1's smallest reduced frequency (k = 0 of dlm.K_GRID)
E_MOD, G_MOD = 7.0e10, 2.7e10    # MAT1 (aluminium): I1 and J carry the stiffness
IN_PLANE = 50.0                  # I2 = IN_PLANE x I1 (in-plane bending; removed by SPC1 126)
# Card ids
BEAM_FRAME, HINGE_FRAME0 = 1, 10
MAT_ID, SPC_ID, EIGRL_ID, FLUTTER_ID, SDAMP_ID = 1, 1, 10, 30, 40
FL_DENS, FL_MACH, FL_VEL = 1, 2, 3
STORE_GRID0, PBEAM0, CBEAM0, CONM2_0, RBE2_0, CELAS2_0 = 1001, 101, 101, 2001, 3001, 4001
CAERO_ID, PAERO_ID, SPAN_AEFACT, CHORD_AEFACT, SET_ID, SPLINE_ID = 10001, 1, 11, 12, 1, 20001
AESURF0 = 30001
MPC_ID, HINGE_SPOINT0, HINGE_GRID0, HINGE_CONM2_0, HINGE_CELAS0 = 2, 9001, 5001, 6001, 7001
INTERP_GRID0 = 8001


class ExportError(ValueError):
    """The case cannot be exported or the deck cannot be read back; the message says why."""


@dataclass(frozen=True)
class StationSpec(WingSpec):
    """A WingSpec whose nodes stand at given stations (a beam read back from a deck's grids)
    instead of equal elements; structure.WingFE assembles it unchanged (it reads nodes_s)."""

    stations: Array | None = None

    @property
    def nodes_s(self) -> Array:
        if self.stations is None:
            return super().nodes_s
        return np.asarray(self.stations, dtype=float)


@dataclass
class WingDeck:
    """Everything the deck says: the beam, the boxes and the flutter analysis's inputs."""

    title: str
    spec: WingSpec                   # the beam as written (clamped root)
    axis_origin: tuple[float, float]  # (x, y) of the beam's root in the basic frame
    mesh: dlm.PanelMesh              # boxes in the basic frame
    mach: float
    density: float
    b_ref: float
    k_grid: Array
    speeds: Array
    damping_ratio: float
    n_modes: int
    notes: list[str] = field(default_factory=list)


# --------------------------------------------------------------------------------------------
# The exported beam
# --------------------------------------------------------------------------------------------
def clamped(spec: WingSpec) -> WingSpec:
    """The beam as the deck writes it: structure.py's, with its clamped root."""
    if spec.bc != "clamped":
        raise ExportError(f"the deck holds a clamped root; this beam's root is {spec.bc}")
    return spec


# --------------------------------------------------------------------------------------------
# A database case, a wing file
# --------------------------------------------------------------------------------------------
def aircraft_mesh(n_chordwise: int, n_spanwise: int) -> tuple[dlm.PanelMesh, tuple[float, float]]:
    """dlm.py's boxes of the F/A-18-class exposed wing (side of body to tip) with the four
    control surfaces as panel groups, in the basic frame; and the beam root's (x, y)."""
    y0 = ac.SIDE_OF_BODY_Y_M
    span = ac.SEMI_SPAN_M - y0
    pf = dlm.Planform(span, float(ac.chord(y0)), float(ac.chord(ac.SEMI_SPAN_M)),
                      float(np.rad2deg(ac.LE_SWEEP_RAD)), float(ac.leading_edge_x(y0)))
    surfaces = []
    for name, (ya, yb, hinge) in ac.SURFACE_SPANS.items():
        kind = "le" if name in ("ilef", "olef") else "te"
        frac = hinge if kind == "le" else 1.0 - hinge
        surfaces.append(dlm.ControlSurface(name, (ya - y0) / span, (yb - y0) / span, frac,
                                           kind))   # type: ignore[arg-type]
    local = dlm.build_mesh(pf, n_chordwise, n_spanwise, surfaces)
    shift = np.array([0.0, y0, 0.0])
    mesh = dlm.PanelMesh(pf, local.corners + shift, local.n_chordwise, local.n_spanwise,
                         dict(local.groups),
                         {k: (a + shift, b + shift) for k, (a, b) in local.hinges.items()},
                         local.surfaces)
    x_axis = float(pf.point(ac.EA_CHORD, np.array(0.0)))
    return mesh, (x_axis, y0)


FLEXIBLE_KINDS = {cd.name: cd for cd in database.CASE_DEFS}


def case_names() -> list[str]:
    names, twins = database.buildable()
    return [n for n in names if n != "lco_rbf"] + sorted(twins)


def case_spec(name: str) -> tuple[WingSpec, ac.Aircraft, str]:
    """The pipeline's beam of a database case and its aircraft; the flown structure noted."""
    base = name.removesuffix("_intact")
    cd = FLEXIBLE_KINDS[base]
    acft = ac.Aircraft(stores=ac.STORE_CONFIGS[cd.stores])
    spec = acft.spec()
    if cd.hole is not None and not name.endswith("_intact"):
        eff = dmg.hole_effect(dmg.CRITICAL_HOLES[cd.hole], acft)
        return dmg.damaged_spec(spec, eff), acft, ("the damaged wing's own structure (the "
                                                  "actual hole; the database flies the pseudo "
                                                  "hole on the intact wing's modes)")
    return spec, acft, "the undamaged wing"


def case_deck(name: str, boxes: tuple[int, int] = DEFAULT_BOXES) -> WingDeck:
    """The deck of a committed database case (ExportError: unknown, or not exportable)."""
    if name == "lco_rbf":
        raise ExportError("lco_rbf is the LCO case 1 wing with the free roll of the fuselage "
                          "and the flight-dynamics states (rbf.py): the deck holds a clamped "
                          "wing only; export lco_case1 for its structure")
    names = case_names()
    path = case_files.case_path(name)
    if name not in names or not path.is_file():
        raise ExportError(f"no case {name!r} (cases: {', '.join(names)})")
    try:
        flight = json.loads(path.read_text())["flight"]
        mach, rho = float(flight["mach"]), float(flight["density_kg_m3"])
        v_op, b_ref = float(flight["speed_mps"]), float(flight["semi_chord_m"])
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise ExportError(f"{path}: no flight condition: {exc}") from exc
    spec, acft, structure = case_spec(name)
    try:
        mesh, origin = aircraft_mesh(*boxes)
    except ValueError as exc:
        raise ExportError(f"{boxes[0]} x {boxes[1]} boxes: {exc} (every hinge line and "
                          "surface edge is a box line)") from exc
    notes = [f"structure: {structure}"]
    if (corr := ac.transonic_correction(acft.stores)) is not None:
        notes.append(f"not in the deck: the transonic shock-lag correction "
                     f"({corr.lag_peak_semichords:g} semichords at M {corr.mach_peak:g})")
    return WingDeck(title=f"ase-hil {name}", spec=clamped(spec), axis_origin=origin,
                    mesh=mesh, mach=mach, density=rho, b_ref=b_ref, k_grid=dlm.K_GRID.copy(),
                    speeds=np.linspace(SPEED_RANGE[0] * v_op, SPEED_RANGE[1] * v_op, N_SPEEDS),
                    damping_ratio=damping_of(acft), n_modes=N_MODES, notes=notes)


def wing_deck(path: Path, boxes: tuple[int, int] | None = None) -> WingDeck:
    """The deck of a uniform wing file (WingFileError: the file's own refusals)."""
    wf = load_wing(path)
    model, _ = uniform_model(wf.wing, wf.analysis.n_modes)
    planform, x_axis = uniform_planform(wf.wing)
    a = wf.analysis
    nx, ny = boxes if boxes is not None else (a.dlm_chordwise, a.dlm_spanwise)
    if a.dlm_symmetry != "symmetric":
        raise ExportError(f"{path}: the deck's AERO card mirrors the wing (SYMXZ = 1); "
                          f"dlm_symmetry = {a.dlm_symmetry!r} is not exported")
    return WingDeck(title=f"ase-hil {path.name}", spec=clamped(model.fe.spec),
                    axis_origin=(x_axis, 0.0), mesh=dlm.build_mesh(planform, nx, ny),
                    mach=wf.flow.mach or 0.0, density=wf.flow.density, b_ref=model.b_ref,
                    k_grid=dlm.K_GRID.copy(),
                    speeds=np.linspace(a.speed_min_mps, a.speed_max_mps, a.n_speeds),
                    damping_ratio=wf.wing.structural_damping, n_modes=a.n_modes)


def make_deck(what: str, boxes: tuple[int, int] | None = None) -> WingDeck:
    """A database case by name, or a WING.toml by path (it ends in .toml)."""
    if what.endswith(".toml"):
        try:
            return wing_deck(Path(what), boxes)
        except WingFileError as exc:
            raise ExportError(str(exc)) from exc
    return case_deck(what, boxes or DEFAULT_BOXES)


# --------------------------------------------------------------------------------------------
# pyNastran
# --------------------------------------------------------------------------------------------
def _pynastran() -> Any:
    """pyNastran's BDF class and CaseControlDeck (ExportError when it is not installed).

    pyNastran 1.4.1 (the newest release) reads numpy.in1d, which numpy 2.4 removed; the one
    alias is put back (np.isin on the flattened input is what in1d returned)."""
    if not hasattr(np, "in1d"):
        np.in1d = lambda a, b, **kw: np.isin(np.ravel(a), b, **kw)  # type: ignore[attr-defined]
    try:
        # lazy: pyNastran takes a second to import and only the export needs it
        from pyNastran.bdf.bdf import BDF, CaseControlDeck
    except ImportError as exc:
        raise ExportError("pyNastran is not installed (make nastran, or pip install --no-deps "
                          "pyNastran cpylog docopt-ng colorama: its wheel asks for numpy < 2, "
                          f"which the project does not use): {exc}") from exc
    return BDF, CaseControlDeck


def _frame(model: Any, cid: int, origin: Array, x_dir: Array, z_dir: Array) -> None:
    model.add_cord2r(cid, origin, origin + z_dir, origin + x_dir)


def _grid_xyz(deck: WingDeck, s: float) -> Array:
    sw = deck.spec.sweep_rad
    x0, y0 = deck.axis_origin
    return np.array([x0 + s * np.sin(sw), y0 + s * np.cos(sw), 0.0])


def _divisions(mesh: dlm.PanelMesh) -> tuple[Array, Array]:
    """The mesh's spanwise (fractions of the span) and chordwise (of the chord) box lines."""
    nx, ny = mesh.n_chordwise, mesh.n_spanwise
    c = mesh.corners
    y = np.append(c[::nx, 0, 1], c[-1, 3, 1])
    eta = (y - y[0]) / (y[-1] - y[0])
    strip = c[:nx]
    le, te = strip[0, 0, 0], strip[-1, 1, 0]
    xi = np.append(strip[:, 0, 0], te)
    assert ny == y.size - 1
    return eta, (xi - le) / (te - le)


def build_bdf(deck: WingDeck) -> Any:
    """The pyNastran BDF model of the deck (module docstring)."""
    BDF, CaseControlDeck = _pynastran()
    m = BDF(debug=None)
    m.sol = 145
    m.executive_control_lines = ["SOL 145", "CEND"]
    m.case_control_deck = CaseControlDeck([
        f"TITLE = {deck.title}", "ECHO = NONE", f"SPC = {SPC_ID}", f"MPC = {MPC_ID}",
        f"METHOD = {EIGRL_ID}",
        f"FMETHOD = {FLUTTER_ID}", f"SDAMP = {SDAMP_ID}", "DISP = ALL", "BEGIN BULK"], log=m.log)
    spec, sw = deck.spec, deck.spec.sweep_rad
    e_n = np.array([np.cos(sw), -np.sin(sw), 0.0])
    z = np.array([0.0, 0.0, 1.0])
    # the beam frame's origin is the basic origin: a tool that transforms a CBEAM's
    # orientation vector or a CONM2's offset as a point (pyNastran 1.4.1's mass properties
    # do) then gets the same as one that transforms them as vectors (Nastran)
    _frame(m, BEAM_FRAME, np.zeros(3), e_n, z)
    ns = spec.nodes_s
    for i, s in enumerate(ns):
        m.add_grid(i + 1, _grid_xyz(deck, float(s)), cd=BEAM_FRAME)
    m.add_mat1(MAT_ID, E_MOD, G_MOD, None, rho=0.0)
    for e in range(spec.n_elements):
        mm, xc = float(spec.mass_per_length[e]), float(spec.x_cg[e])
        i1 = float(spec.ei[e]) / E_MOD
        nsi = float(spec.inertia_per_length[e]) - mm * xc * xc
        m.add_pbeam(PBEAM0 + e, MAT_ID, [0.0], ["YES"], [1.0], [i1], [IN_PLANE * i1], [0.0],
                    [float(spec.gj[e]) / G_MOD], nsm=[mm], nsia=nsi, nsib=nsi, m1a=0.0,
                    m2a=xc, m1b=0.0, m2b=xc)
        m.add_cbeam(CBEAM0 + e, PBEAM0 + e, [e + 1, e + 2], [0.0, 0.0, 1.0], None)
    at = _Stations(m, deck)
    for j, pm in enumerate(spec.point_masses):
        grid = at.grid(pm.s_m)
        if pm.pitch_stiffness_nm_rad is not None:
            store = STORE_GRID0 + j
            m.add_grid(store, m.nodes[grid].xyz, cd=BEAM_FRAME, comment=f"$ {pm.name}\n")
            m.add_rbe2(RBE2_0 + j, grid, "12346", [store])
            m.add_celas2(CELAS2_0 + j, pm.pitch_stiffness_nm_rad, [store, grid], 5, 5)
            grid = store
        m.add_conm2(CONM2_0 + j, grid, pm.mass_kg, cid=BEAM_FRAME, X=[pm.x_m, 0.0, 0.0],
                    I=[pm.i_roll_kgm2, 0.0, pm.i_pitch_kgm2, 0.0, 0.0, 0.0],
                    comment=f"$ {pm.name}\n")
    hinge_grids = _hinged_surfaces(m, deck, at, e_n)
    m.add_spc1(SPC_ID, "123456", [1])
    m.add_spc1(SPC_ID, "126", list(range(2, len(ns) + 1)) + at.interpolated + hinge_grids)
    # aerodynamics
    mesh = deck.mesh
    c = mesh.corners
    m.add_aero(float(deck.speeds[-1]), 2.0 * deck.b_ref, deck.density, sym_xz=1)
    m.add_paero1(PAERO_ID)
    eta, xi = _divisions(mesh)
    m.add_aefact(SPAN_AEFACT, [float(v) for v in eta])
    m.add_aefact(CHORD_AEFACT, [float(v) for v in xi])
    p1, p4 = c[0, 0], c[-mesh.n_chordwise, 3]
    m.add_caero1(CAERO_ID, PAERO_ID, 1, p1, _edge_chord(c, 0, mesh.n_chordwise), p4,
                 _edge_chord(c, -1, mesh.n_chordwise), lspan=SPAN_AEFACT, lchord=CHORD_AEFACT)
    m.add_set1(SET_ID, list(range(1, len(ns) + 1)))
    m.add_spline2(SPLINE_ID, CAERO_ID, CAERO_ID, CAERO_ID + mesh.n - 1, SET_ID, dz=0.0,
                  dtor=1.0, cid=BEAM_FRAME, dthx=0.0, dthy=0.0)
    for i, sf in enumerate(mesh.surfaces):
        a, b = mesh.hinges[sf.name]
        t = (b - a) / np.linalg.norm(b - a)
        _frame(m, HINGE_FRAME0 + 1 + i, a, np.cross(t, z), z)
        m.add_aelist(AESURF0 + i, [int(CAERO_ID + k) for k in mesh.groups[sf.name]])
        m.add_aesurf(AESURF0 + i, sf.name.upper(), HINGE_FRAME0 + 1 + i, AESURF0 + i,
                     crefc=2.0 * deck.b_ref)
    ks = [max(float(k), K_MIN) for k in deck.k_grid]
    for i in range(0, len(ks), 8):
        m.add_mkaero1([deck.mach], ks[i:i + 8])
    m.add_flfact(FL_DENS, [1.0])
    m.add_flfact(FL_MACH, [deck.mach])
    m.add_flfact(FL_VEL, [float(v) for v in deck.speeds])
    m.add_flutter(FLUTTER_ID, "PK", FL_DENS, FL_MACH, FL_VEL, imethod="L", nvalue=deck.n_modes)
    m.add_eigrl(EIGRL_ID, nd=deck.n_modes)
    m.add_tabdmp1(SDAMP_ID, [0.0, 1000.0], [deck.damping_ratio] * 2, Type="CRIT")
    for key, val in (("COUPMASS", 1), ("WTMASS", 1.0), ("LMODES", deck.n_modes),
                     ("KDAMP", 1), ("GRDPNT", 0)):
        m.add_param(key, [val])
    return m


# structure.py integrates a hinged surface's mass with 4-point Gauss-Legendre over its span;
# the deck puts it at those four stations with those weights (the same numbers: exact)
GAUSS_X, GAUSS_W = np.polynomial.legendre.leggauss(4)
COMPONENT = {0: "3", 1: "4", 2: "5"}      # structure.py's node DOFs w, theta, phi in frame 1


class _Stations:
    """The deck's grids at beam stations: a beam grid where a node stands there, otherwise an
    interpolation grid on the axis whose T3, R1, R2 an MPC ties to the element's end grids
    with structure.py's own shape functions (WingFE.interpolation: cubic Hermite w and
    theta, linear phi), so that a mass there moves exactly as in our model."""

    def __init__(self, m: Any, deck: WingDeck) -> None:
        self.m, self.deck = m, deck
        self.fe = WingFE(deck.spec)
        self.nodes = deck.spec.nodes_s
        self.interpolated: list[int] = []
        self.made: dict[float, int] = {}

    def grid(self, s: float) -> int:
        near = int(np.argmin(np.abs(self.nodes - s)))
        if abs(self.nodes[near] - s) <= 1e-9 * self.deck.spec.length_m:
            return near + 1
        if float(s) in self.made:
            return self.made[float(s)]
        gid = INTERP_GRID0 + len(self.interpolated)
        self.m.add_grid(gid, _grid_xyz(self.deck, float(s)), cd=BEAM_FRAME,
                        comment=f"$ the beam at s = {s:.6f} m (MPC: its shape functions)\n")
        for comp, row in zip("345", self.fe.interpolation(float(s)), strict=True):
            nz = np.flatnonzero(row[:3 * len(self.nodes)])
            self.m.add_mpc(MPC_ID, [gid] + [int(k // 3) + 1 for k in nz],
                           [comp] + [COMPONENT[int(k % 3)] for k in nz],
                           [1.0] + [-float(row[k]) for k in nz])
        self.interpolated.append(gid)
        self.made[float(s)] = gid
        return gid


def _hinged_surfaces(m: Any, deck: WingDeck, at: _Stations, e_n: Array) -> list[int]:
    """A hinged surface (the aileron on its actuator's hinge spring): its rotation beta is an
    SPOINT on a CELAS2 to ground (the hinge stiffness). At each of the four Gauss stations of
    its span a hinge-line GRID (frame 1, x_h aft of the axis) moves with the beam's section
    there and rotates by phi + beta (MPC: T3 = w - x_h phi, R1 = theta, R2 = phi + beta) and
    carries the station's weight of the surface's mass as a CONM2 (offset to the surface's
    centre of gravity, pitch inertia mass x radius of gyration squared): structure.py's
    surface mass term for term. Returns the hinge grids (for the in-plane SPC1)."""
    grids: list[int] = []
    for j, hs in enumerate(deck.spec.surfaces):
        beta = HINGE_SPOINT0 + j
        m.add_spoint([beta], comment=f"$ hinge rotation of {hs.name} (trailing edge down)\n")
        m.add_celas2(HINGE_CELAS0 + j, hs.hinge_stiffness_nm_rad, [beta, None], 0, 0)
        span = hs.s1_m - hs.s0_m
        mu, dx = hs.mass_per_length_kg_m, hs.cg_x_m - hs.hinge_x_m
        for i, (gx, gw) in enumerate(zip(GAUSS_X, GAUSS_W, strict=True)):
            beam = at.grid(hs.s0_m + 0.5 * (gx + 1.0) * span)
            w = 0.5 * gw * span
            h = HINGE_GRID0 + 100 * j + i
            m.add_grid(h, m.nodes[beam].xyz + hs.hinge_x_m * e_n, cd=BEAM_FRAME,
                       comment=f"$ {hs.name}: hinge line, Gauss station {i + 1} of 4\n")
            m.add_mpc(MPC_ID, [h, beam, beam], ["3", "3", "5"], [1.0, -1.0, hs.hinge_x_m])
            m.add_mpc(MPC_ID, [h, beam], ["4", "4"], [1.0, -1.0])
            m.add_mpc(MPC_ID, [h, beam, beta], ["5", "5", "0"], [1.0, -1.0, -1.0])
            m.add_conm2(HINGE_CONM2_0 + 100 * j + i, h, mu * w, cid=BEAM_FRAME,
                        X=[dx, 0.0, 0.0],
                        I=[0.0, 0.0, mu * w * hs.radius_of_gyration_m**2, 0.0, 0.0, 0.0])
            grids.append(h)
    return grids


def _edge_chord(c: Array, strip: int, nx: int) -> float:
    """Streamwise chord of the root (strip 0) or tip (strip -1) edge of the lattice."""
    if strip == 0:
        return float(c[nx - 1, 1, 0] - c[0, 0, 0])
    return float(c[-1, 2, 0] - c[-nx, 3, 0])


HEADER = """\
$ {title}: a Nastran SOL 145 deck written by ase-hil (hil models export-bdf).
$ Written with pyNastran. NOT RUN IN NASTRAN by anyone on the project: read back by
$ pyNastran and flown by our own doublet-lattice p-k solver (tests/test_export_bdf.py).
$ SI units (kg, m, s, N).
$ Structure: the beam of plant_server/aeroelastic/structure.py (vertical bending and torsion
$ only: SPC1 126 on every grid), CBEAM/PBEAM with the section mass as NSM, M2 (cg aft of the
$ axis) and NSI; stores as CONM2 (flexible pylons: own GRID, RBE2 + CELAS2 pitch spring).
$ Masses between beam grids: on grids tied to the element ends by MPC (our shape functions).
$ The aileron's hinge: SPOINT 9001 on a CELAS2, hinge-line grids by MPC at the 4 Gauss
$ stations of its span carrying its mass (CONM2). Approximated: the hinge rotation moves no
$ box; damping as TABDMP1 CRIT {zeta:g}. Not in the deck: the transonic shock-lag correction
$ of the store cases, strip theory, actuators, sensors, friction. See docs/model.md,
$ "Nastran export".
"""


def write_deck(deck: WingDeck, path: Path) -> Path:
    """Write the deck (large-field cards: 16 characters a number)."""
    m = build_bdf(deck)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    m.write_bdf(str(path), size=16, close=True)
    lines = path.read_text().splitlines(keepends=True)
    n = next(i for i, ln in enumerate(lines) if not ln.startswith("$pyNastran"))
    ours = HEADER.format(title=deck.title, zeta=deck.damping_ratio)
    ours += "".join(f"$ {note}\n" for note in deck.notes)
    path.write_text("".join(lines[:n]) + ours + "".join(lines[n:]))
    return path


# --------------------------------------------------------------------------------------------
# Read back: the deck's own cards -> our model
# --------------------------------------------------------------------------------------------
def read_bdf(path: Path) -> Any:
    """pyNastran's model of the file, cross-referenced (ExportError on any read error)."""
    BDF, _ = _pynastran()
    m = BDF(debug=None)
    try:
        m.read_bdf(str(path), xref=True)
    except Exception as exc:   # pyNastran raises many kinds; all mean "not a deck we read"
        raise ExportError(f"{path}: pyNastran cannot read it: {exc}") from exc
    return m


def _one(cards: dict[int, Any], what: str) -> Any:
    if len(cards) != 1:
        raise ExportError(f"expected one {what}, found {len(cards)}")
    return next(iter(cards.values()))


def deck_from_bdf(m: Any, title: str = "") -> WingDeck:
    """Rebuild the WingDeck from the cards of a deck this module wrote."""
    spline = _one(m.splines, "SPLINE2")
    e_s = np.asarray(m.coords[spline.cid].j, float)      # the spline's (the beam's) axis
    sweep = float(np.arctan2(e_s[0], e_s[1]))
    beam = [int(n) for n in m.sets[spline.setg].ids]
    root = [spc for spcs in m.spcs.values() for spc in spcs
            if spc.type == "SPC1" and spc.components == "123456"]
    clamped = {int(n) for spc in root for n in spc.node_ids}
    if len(clamped) != 1 or not clamped <= set(beam):
        raise ExportError("the deck's root is not one clamped grid of the spline's beam")
    origin = m.nodes[clamped.pop()].get_position()
    s_of = {n: float((m.nodes[n].get_position() - origin) @ e_s) for n in beam}
    elems = sorted((e for e in m.elements.values() if e.type == "CBEAM"),
                   key=lambda e: s_of[e.nodes[0]] + s_of[e.nodes[1]])
    stations = np.array(sorted(s_of.values()))
    if stations[0] < -1e-9 or len(elems) != stations.size - 1:
        raise ExportError("the beam's grids do not start at its clamped root")
    props: dict[str, list[float]] = {k: [] for k in ("ei", "gj", "m", "xcg", "i")}
    for e in elems:
        p, mat = e.pid_ref, e.pid_ref.mid_ref
        mm = float(p.nsm[0]) + float(mat.rho) * float(p.A[0])
        xc = float(p.m2a)
        props["ei"].append(float(mat.e) * float(p.i1[0]))
        props["gj"].append(float(mat.g) * float(p.j[0]))
        props["m"].append(mm)
        props["xcg"].append(xc)
        props["i"].append(float(p.nsia) + mm * xc * xc)
    e_n = np.array([e_s[1], -e_s[0], 0.0])
    pos = {int(n): node.get_position() - origin for n, node in m.nodes.items()}
    surfaces, hinge_grids = _surfaces_from_bdf(m, pos, e_s, e_n)
    masses = []
    for mass in sorted(m.masses.values(), key=lambda c: c.eid):
        nid = int(mass.nid)
        if nid in hinge_grids:
            continue
        if mass.cid != spline.cid:
            raise ExportError(f"CONM2 {mass.eid}: its frame is not the beam's")
        i11, _, i22 = (float(v) for v in mass.I[:3])
        k = None
        link = [r for r in m.rigid_elements.values() if nid in r.Gmi_node_ids]
        if link:                     # a store on its own grid: RBE2 + CELAS2 pitch spring
            gn = int(link[0].gn)
            k = next(float(el.k) for el in m.elements.values() if el.type == "CELAS2"
                     and set(el.node_ids) == {nid, gn})
        name = mass.comment.strip().lstrip("$").strip() or f"CONM2 {mass.eid}"
        masses.append(PointMass(name, float(pos[nid] @ e_s),
                                float(mass.X[0] + pos[nid] @ e_n), float(mass.mass),
                                i_pitch_kgm2=i22, i_roll_kgm2=i11, pitch_stiffness_nm_rad=k))
    spec = StationSpec(length_m=float(stations[-1]), sweep_rad=sweep,
                       ei=np.array(props["ei"]), gj=np.array(props["gj"]),
                       mass_per_length=np.array(props["m"]),
                       inertia_per_length=np.array(props["i"]), x_cg=np.array(props["xcg"]),
                       point_masses=tuple(masses), surfaces=surfaces, stations=stations)
    return WingDeck(title=title, spec=spec, axis_origin=(float(origin[0]), float(origin[1])),
                    mesh=_mesh_from_caero(_one(m.caeros, "CAERO1")), mach=_flutter_mach(m),
                    density=float(m.aero.rho_ref) * float(m.flfacts[FL_DENS].factors[0]),
                    b_ref=0.5 * float(m.aero.cref), k_grid=_k_grid(m),
                    speeds=np.asarray(m.flfacts[FL_VEL].factors, dtype=float),
                    damping_ratio=_damping(m), n_modes=int(_one(m.methods, "EIGRL").nd))


def _surfaces_from_bdf(m: Any, pos: dict[int, Array], e_s: Array, e_n: Array
                       ) -> tuple[tuple[HingedSurface, ...], set[int]]:
    """The hinged surfaces of `_hinged_surfaces` from their SPOINT, CELAS2, MPC and CONM2
    cards (the deck's one hinged surface is the aileron), and their hinge grids."""
    springs = {int(el.node_ids[0]): float(el.k) for el in m.elements.values()
               if el.type == "CELAS2" and el.node_ids[1] in (None, 0)
               and el.node_ids[0] in m.spoints}
    on_mass = {int(c.nid): c for c in m.masses.values()}
    eqs = [mpc for mpcs in m.mpcs.values() for mpc in mpcs]
    out, grids = [], set()
    for beta, k in sorted(springs.items()):
        rows = []
        for mpc in eqs:
            if beta in mpc.node_ids and str(mpc.components[0]) == "5":
                h, w = int(mpc.node_ids[0]), int(mpc.node_ids[1])
                c = on_mass[h]
                rows.append((float(pos[h] @ e_s), float((pos[h] - pos[w]) @ e_n),
                             float(c.mass), float(c.X[0]), float(c.I[2])))
                grids.add(h)
        if len(rows) != GAUSS_X.size:
            raise ExportError(f"SPOINT {beta}: a hinge spring without its {GAUSS_X.size} "
                              "hinge-line grids")
        st, xh, mass, dx, i22 = (np.array(v) for v in zip(*sorted(rows), strict=True))
        span = float(st[-1] - st[0]) / (0.5 * (GAUSS_X[-1] - GAUSS_X[0]))
        s0 = float(st[0]) - 0.5 * (GAUSS_X[0] + 1.0) * span
        if not np.allclose(st, s0 + 0.5 * (GAUSS_X + 1.0) * span, rtol=0, atol=1e-9 * span):
            raise ExportError(f"SPOINT {beta}: its hinge grids are not at Gauss stations")
        total = float(mass.sum())
        out.append(HingedSurface("ail", s0, s0 + span, float(xh.mean()), total / span,
                                 float(xh.mean() + dx.mean()),
                                 float(np.sqrt(i22.sum() / total)), k))
    return tuple(out), grids


def _flutter_mach(m: Any) -> float:
    fl = _one(m.flutters, "FLUTTER")
    if fl.method != "PK":
        raise ExportError(f"FLUTTER {fl.sid}: method {fl.method}, not PK")
    return float(m.flfacts[fl.mach].factors[0])


def _k_grid(m: Any) -> Array:
    return np.unique(np.concatenate([np.asarray(mk.reduced_freqs, float) for mk in m.mkaeros]))


def _damping(m: Any) -> float:
    tab = _one(m.tables_sdamping, "TABDMP1")
    if tab.Type != "CRIT" or np.ptp(tab.y) > 0:
        raise ExportError("the deck's damping is not one critical-damping ratio")
    return float(tab.y[0])


def _mesh_from_caero(ca: Any) -> dlm.PanelMesh:
    """Boxes of a CAERO1 (planar; AEFACT or equal divisions), in PanelAero's corner order."""
    p1, p4 = np.asarray(ca.p1, float), np.asarray(ca.p4, float)
    eta = (np.asarray(ca.lspan_ref.fractions, float) if ca.lspan
           else np.linspace(0.0, 1.0, ca.nspan + 1))
    xi = (np.asarray(ca.lchord_ref.fractions, float) if ca.lchord
          else np.linspace(0.0, 1.0, ca.nchord + 1))

    def point(e: float, f: float) -> Array:
        le = p1 + e * (p4 - p1)
        c = ca.x12 + e * (ca.x43 - ca.x12)
        return le + np.array([f * c, 0.0, 0.0])

    boxes = [[point(eta[j], xi[i]), point(eta[j], xi[i + 1]), point(eta[j + 1], xi[i + 1]),
              point(eta[j + 1], xi[i])] for j in range(eta.size - 1) for i in range(xi.size - 1)]
    span = float(p4[1] - p1[1])
    pf = dlm.Planform(span, float(ca.x12), float(ca.x43),
                      float(np.rad2deg(np.arctan2(p4[0] - p1[0], span))), float(p1[0]))
    return dlm.PanelMesh(pf, np.asarray(boxes), xi.size - 1, eta.size - 1)


def round_trip(path: Path) -> WingDeck:
    """Read a written deck back and rebuild its model."""
    return deck_from_bdf(read_bdf(path), title=Path(path).name)


# --------------------------------------------------------------------------------------------
# Flying a deck: our doublet-lattice p-k (the `hil flutter` DLM path)
# --------------------------------------------------------------------------------------------
def modal_model(spec: WingSpec, n_modes: int, damping_ratio: float, b_ref: float
                ) -> AeroelasticModel:
    """The beam on its normal modes (mass, stiffness, modal viscous damping; its one strip
    is a placeholder: the doublet lattice does not use strips)."""
    fe = WingFE(spec)
    modes = fe.modes(n_modes)
    one = StripSet(y=[0.0], width=[1.0], b=[b_ref], a=[0.0], c=[np.nan], surface=[-1],
                   cos_sweep=[1.0])
    return AeroelasticModel.from_modes(fe, modes, one, None, np.array([0.0]), (), b_ref,
                                       damping_ratio)


def dlm_system(deck: WingDeck, model: AeroelasticModel | None = None,
               k_grid: Array | None = None) -> flutter.FlutterSystem:
    """The deck's flutter system: its beam (or `model`, e.g. the pipeline's own) on the
    deck's boxes, symmetric root, at its Mach number and density."""
    model = model if model is not None else modal_model(deck.spec, deck.n_modes,
                                                        deck.damping_ratio, deck.b_ref)
    kg = deck.k_grid if k_grid is None else k_grid
    x0, y0 = deck.axis_origin
    local = replace(deck.mesh, corners=deck.mesh.corners - np.array([x0, y0, 0.0]))
    motion = dlm.model_motion(local, model.fe, model.basis, 0.0)
    q = dlm.generalised_forces(deck.mesh, motion, kg, deck.b_ref, deck.mach, "symmetric")
    return flutter.FlutterSystem(M=model.mass(), K=model.stiffness(), C=model.damping(),
                                 k_grid=kg, Q=q, b_ref=deck.b_ref, rho=deck.density,
                                 mach=deck.mach)


def first_flutter(system: flutter.FlutterSystem, speeds: Array
                  ) -> tuple[float, float] | None:
    """The lowest-speed zero-damping crossing below pipeline.MAX_FLUTTER_HZ (p-k, refined),
    the roots of the in-vacuo modes up to analysis.TRACKED_MODE_HZ tracked."""
    omega, _ = system.in_vacuo()
    modes = [int(i) for i in np.flatnonzero(omega <= 2 * np.pi * TRACKED_MODE_HZ)]
    res = flutter.pk_method(system, speeds, modes)
    cross = [c for c in flutter.refine_crossings(system, res) if c[1] < MAX_FLUTTER_HZ]
    return (cross[0][0], cross[0][1]) if cross else None


def pipeline_model(name: str) -> AeroelasticModel:
    """The pipeline's own 40-mode model of a database case's structure (hinge DOF, 32 equal
    elements): what the deck was written from."""
    spec, acft, _ = case_spec(name)
    model, _ = model_for(spec, None, N_MODES, damping_ratio=damping_of(acft))
    return model


def strip_case(name: str, spec: WingSpec | None = None, damping_ratio: float | None = None,
               shock_lag: bool = True
               ) -> tuple[AeroelasticModel, float, float, object | None, Array]:
    """The database's strip-theory flutter problem of a case: its 40-mode model on the
    pipeline's beam (or on `spec`, a beam read back from a deck; its hinge-less aileron is
    then driven by its actuator only) with the case's strips and transonic mask, the Mach
    number, the density, the transonic shock-lag correction (None for the damage cases and
    the clean wing, or when shock_lag is False) and pipeline's speeds."""
    cd = FLEXIBLE_KINDS[name.removesuffix("_intact")]
    own, acft, _ = case_spec(name)
    beam = own if spec is None else spec
    zeta = damping_of(acft) if damping_ratio is None else damping_ratio
    mask = ac.transonic_strips(acft.stores, strips("te")[0].y)
    model, _ = model_for(beam, None, N_MODES, mask, zeta)
    if not beam.surfaces:
        model = replace(model, inputs=tuple(replace(i, hinge_name="") for i in model.inputs))
    path = case_files.case_path(name)
    flight = json.loads(path.read_text())["flight"]
    v_op, mach, rho = flight["speed_mps"], flight["mach"], flight["density_kg_m3"]
    corr = (ac.transonic_correction(acft.stores) if cd.hole is None and shock_lag else None)
    speeds = (np.linspace(40.0, 600.0, PIPELINE_SPEEDS) if cd.hole is not None
              else np.linspace(0.5 * v_op, 1.6 * v_op, PIPELINE_SPEEDS))
    return model, float(mach), float(rho), corr, speeds


def strip_flutter(name: str, spec: WingSpec | None = None, damping_ratio: float | None = None
                  ) -> tuple[float, float] | None:
    """The database's own strip-theory flutter analysis of a case (40 modes, the case's
    strips, transonic mask and correction, pipeline.flutter_sweep's speeds and rule) on the
    pipeline's beam, or on `spec` (`strip_case`). The database's flutter_40_modes, for a
    clean wing."""
    model, mach, rho, corr, speeds = strip_case(name, spec, damping_ratio)
    _, cross = flutter_sweep(model, mach, corr, speeds, rho)
    return pipeline_first_flutter(cross)


def wing_file_from_deck(deck: WingDeck, aero: str = "dlm") -> WingFile:
    """A uniform wing's WING.toml rebuilt from a deck's cards, for `hil flutter`'s own path
    (wingfile.analyse, strip or dlm); ExportError when the deck's beam is not uniform."""
    sp, mesh = deck.spec, deck.mesh
    props = {"EI_Nm2": sp.ei, "GJ_Nm2": sp.gj, "mass_per_length_kg_m": sp.mass_per_length,
             "inertia_per_length_kg_m": sp.inertia_per_length, "x_cg": sp.x_cg}
    if sp.point_masses or any(np.ptp(v) > 1e-9 * np.max(np.abs(v)) + 1e-300
                              for v in props.values()):
        raise ExportError("the deck's beam is not a uniform wing")
    if np.ptp(np.diff(sp.nodes_s)) > 1e-9 * sp.length_m:
        raise ExportError("the deck's beam elements are not of one length")
    pf = mesh.planform
    chord = pf.root_chord_m * np.cos(sp.sweep_rad)
    ea = (deck.axis_origin[0] - pf.x_le_root_m) / pf.root_chord_m
    x_cg = float(sp.x_cg[0])
    wing = {"semi_span_m": pf.semi_span_m, "chord_m": chord, "elastic_axis": ea,
            "cg": ea + x_cg / chord, "mass_per_length_kg_m": float(sp.mass_per_length[0]),
            "inertia_per_length_kg_m": float(sp.inertia_per_length[0]),
            "EI_Nm2": float(sp.ei[0]), "GJ_Nm2": float(sp.gj[0]),
            "n_elements": sp.n_elements, "sweep_deg": float(np.rad2deg(sp.sweep_rad)),
            "structural_damping": deck.damping_ratio}
    flow: dict[str, Any] = {"density_kg_m3": deck.density}
    if deck.mach > 0:
        flow["mach"] = deck.mach
    analysis = {"method": "pk", "n_modes": deck.n_modes, "aero": aero,
                "speed_min_mps": float(deck.speeds[0]), "speed_max_mps": float(deck.speeds[-1]),
                "n_speeds": int(deck.speeds.size), "dlm_chordwise": mesh.n_chordwise,
                "dlm_spanwise": mesh.n_spanwise, "dlm_symmetry": "symmetric"}
    return WingFile.model_validate({"wing": wing, "flow": flow, "analysis": analysis})
