"""The F/A-18-class wing: planform, wing box, control surfaces, stores and sensors.

Representative, not Boeing's model: the planform is the public F/A-18 data (semi-span 5.70 m,
reference area 37.16 m^2, aspect ratio 3.5, taper 0.35, leading-edge sweep 26.7 deg); the
stiffness and mass distributions, the surface and store properties are engineering estimates
(chosen so that the store cases show the report's 5.6 Hz and 8.8 Hz hump modes). Every number
below is documented as such in docs/model.md.

Coordinates: y is the lateral (butt-line) distance from the plane of symmetry, streamwise
chord fractions are measured from the local leading edge. The structural beam runs along the
40 %-chord line, which is straight for a straight-tapered wing; its sections and strips are
normal to it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from plant_server.aeroelastic.structure import Fuselage, HingedSurface, PointMass, WingSpec
from plant_server.aeroelastic.theodorsen import TransonicCorrection

Array = NDArray[np.float64]
INCH = 0.0254

# --- planform (public data) -----------------------------------------------------------------
SEMI_SPAN_M = 5.70
AREA_M2 = 37.16
TAPER = 0.35
LE_SWEEP_RAD = np.deg2rad(26.7)
ROOT_CHORD_M = 2 * AREA_M2 / (2 * SEMI_SPAN_M * (1 + TAPER))       # 4.82 m at the centreline
SIDE_OF_BODY_Y_M = 1.00       # exposed wing root (estimate: fuselage + LEX half-width)
EA_CHORD = 0.40               # elastic axis (wing box centroid) in fractions of chord
FRONT_SPAR, REAR_SPAR = 0.15, 0.65
FOLD_Y_M = 3.30               # wing fold: inner panel / outer panel joint

# --- control surfaces (spans in y, hinge in chord fractions; estimates) ----------------------
SURFACE_SPANS = {
    "ilef": (SIDE_OF_BODY_Y_M, FOLD_Y_M, 0.15),
    "olef": (FOLD_Y_M, 5.45, 0.15),
    "tef": (SIDE_OF_BODY_Y_M + 0.15, FOLD_Y_M, 0.78),
    "ail": (FOLD_Y_M + 0.10, 5.30, 0.78),
}
AILERON_ACTUATOR_Y_M = 4.15   # where the aileron's actuator attaches (outer panel)


def chord(y: float | Array) -> float | Array:
    """Streamwise chord at butt line y."""
    return ROOT_CHORD_M * (1 - (1 - TAPER) * np.asarray(y) / SEMI_SPAN_M)


def leading_edge_x(y: float | Array) -> float | Array:
    """Streamwise position of the leading edge aft of the apex."""
    return np.asarray(y) * np.tan(LE_SWEEP_RAD)


def axis_sweep_rad(frac: float = EA_CHORD) -> float:
    c_r, c_t = ROOT_CHORD_M, ROOT_CHORD_M * TAPER
    return float(np.arctan(np.tan(LE_SWEEP_RAD) - frac * (c_r - c_t) / SEMI_SPAN_M))


SWEEP_RAD = axis_sweep_rad()
COS_SWEEP = float(np.cos(SWEEP_RAD))
AXIS_LENGTH_M = (SEMI_SPAN_M - SIDE_OF_BODY_Y_M) / COS_SWEEP


def y_of_s(s: float | Array) -> float | Array:
    return SIDE_OF_BODY_Y_M + np.asarray(s) * COS_SWEEP


def s_of_y(y: float | Array) -> float | Array:
    return (np.asarray(y) - SIDE_OF_BODY_Y_M) / COS_SWEEP


def normal_chord(y: float | Array) -> float | Array:
    return chord(y) * COS_SWEEP


def x_from_axis(y: float, frac: float) -> float:
    """Distance aft of the elastic axis, normal to it, of the point at chord fraction frac."""
    return float((frac - EA_CHORD) * normal_chord(y))


# --- wing box: stiffness and mass (estimates) ------------------------------------------------
@dataclass(frozen=True)
class WingBox:
    # At the exposed root; both scale with chord^4 (box depth^2 x width x skin thickness).
    ei_root_nm2: float = 1.6e7
    gj_root_nm2: float = 3.0e7
    mass_root_kg_m: float = 500.0    # structure, systems and wing fuel; scales with chord^2
    radius_gyration_chord: float = 0.24   # about the elastic axis, in normal chords
    cg_chord: float = 0.44           # section centre of gravity (chord fraction)
    n_elements: int = 32


# The wing fuel's share of the section mass inboard of the fold, tanks full (estimate: the
# F/A-18's wing tanks are in the inner panels); Dispersion.fuel_state empties them.
FUEL_SHARE_INBOARD = 0.30


# --- dispersions: a wing the database does not hold (hil models build-case) -------------------
@dataclass(frozen=True)
class StoreDispersion:
    """One station's store (all parts of the tip body, or the underwing store; not the pylon)."""

    mass_scale: float = 1.0
    cg_shift_chord: float = 0.0      # its centre of gravity moved aft, in local chords
    inertia_scale: float = 1.0       # its inertias about its own centre of gravity


@dataclass(frozen=True)
class Dispersion:
    """How a wing differs from its database configuration; the default changes nothing (every
    factor 1.0, every shift 0.0: the database's numbers are exactly those without it).

    stiffness_scale multiplies every stiffness of the structure (EI, GJ, the store pitch
    springs, the aileron hinge): all natural frequencies move by its square root, the mode
    shapes stay. damping_scale multiplies the structural damping ratio of every mode.
    element_sigma and seed: independent log-normal factors exp(sigma N(0, 1)) on each beam
    element's EI, GJ and mass (the mass factor on its pitch inertia too), drawn from
    numpy's default_rng(seed): the manufacturing scatter of a real wing.
    """

    stiffness_scale: float = 1.0
    damping_scale: float = 1.0
    fuel_state: float = 1.0          # 1 full, 0 empty (FUEL_SHARE_INBOARD)
    element_sigma: float = 0.0
    seed: int = 0
    tip: StoreDispersion = field(default_factory=StoreDispersion)
    outboard: StoreDispersion = field(default_factory=StoreDispersion)
    inboard: StoreDispersion = field(default_factory=StoreDispersion)


# --- stores (public masses; inertias as slender bodies; pylon positions estimates) -----------
@dataclass(frozen=True)
class Store:
    name: str
    mass_kg: float
    length_m: float
    cg_chord: float          # store cg in fractions of the local chord (< 0: ahead of the LE)


STORES = {
    "mk84": Store("MK-84", 907.0, 3.84, 0.10),
    "mk83": Store("MK-83", 447.0, 3.00, 0.15),
    "agm88": Store("AGM-88", 355.0, 4.17, 0.05),
    "aim9": Store("AIM-9 missile", 85.0, 2.87, -0.35),
    "lau7": Store("LAU-7 tip launcher", 45.0, 2.70, 0.10),
}
INBOARD_PYLON_Y_M = 2.15
OUTBOARD_PYLON_Y_M = 3.55
PYLON_MASS_KG = 120.0
PYLON_PITCH_STIFFNESS = 2.6e6       # N m/rad: store-pylon pitch attachment (estimate)
# The wing-tip body's pitch attachment: the launcher on its wing-tip rail, and the missile on
# the launcher's hangers, two springs in series (estimates; see docs/model.md). With the missile
# the body pitches on both (1.0e5 N m/rad); the launcher alone only on its rail, which is stiffer.
# The two values are calibrated so that the launcher-only cases' hump is at the report's 8.8 Hz
# while the missile cases keep theirs.
LAUNCHER_RAIL_PITCH_STIFFNESS = 1.25e5
MISSILE_HANGER_PITCH_STIFFNESS = 5.0e5


@dataclass(frozen=True)
class StoreConfig:
    """A store loading of report Figure 4.1 (or clean)."""

    name: str
    tip: tuple[str, ...] = ("lau7", "aim9")
    outboard: str | None = None
    inboard: str | None = None
    description: str = ""
    shock_lag_semichords: float = 0.0   # strength of the store-induced transonic shock lag


STORE_CONFIGS = {
    "clean": StoreConfig("clean", ("lau7", "aim9"), None, None,
                         "wing tip launcher + missile, no underwing stores"),
    "lco1": StoreConfig("lco1", ("lau7", "aim9"), "mk84", None,
                        "tip launcher + missile; outboard MK-84; inboard none",
                        shock_lag_semichords=2.1),
    "lco2": StoreConfig("lco2", ("lau7", "aim9"), "mk84", "mk84",
                        "tip launcher + missile; outboard MK-84; inboard MK-84",
                        shock_lag_semichords=2.1),
    "lco3": StoreConfig("lco3", ("lau7", "aim9"), "agm88", "mk84",
                        "tip launcher + missile; outboard AGM-88; inboard MK-84",
                        shock_lag_semichords=3.4),
    "lco4": StoreConfig("lco4", ("lau7",), "mk83", None,
                        "tip launcher only; outboard MK-83; inboard none",
                        shock_lag_semichords=3.8),
    "lco5": StoreConfig("lco5", ("lau7",), "mk83", "mk83",
                        "tip launcher only; outboard MK-83; inboard MK-83",
                        shock_lag_semichords=2.9),
}


def _tip_body(cfg: StoreConfig, disp: StoreDispersion, k_scale: float) -> PointMass:
    """The wing-tip launcher (with its missile) as one rigid body pitching on the rail.

    Its pitch attachment is flexible: with the missile the body's pitch inertia is several
    times the launcher's alone and it pitches on the rail and the missile's hangers in series;
    the launcher alone pitches on its rail only. That is what separates the hump modes of the
    report's two families of store cases (5.6 Hz and 8.8 Hz).
    """
    tip_y = SEMI_SPAN_M - 0.05
    parts = [STORES[k] for k in cfg.tip]
    xs = [x_from_axis(tip_y, st.cg_chord + disp.cg_shift_chord) for st in parts]
    ms = [st.mass_kg * disp.mass_scale for st in parts]
    mass = sum(ms)
    x_cg = sum(m * x for m, x in zip(ms, xs, strict=True)) / mass
    i_cg = sum(m * (st.length_m**2 / 12.0 * disp.inertia_scale + (x - x_cg) ** 2)
               for st, m, x in zip(parts, ms, xs, strict=True))
    k = LAUNCHER_RAIL_PITCH_STIFFNESS
    if "aim9" in cfg.tip:
        k = k * MISSILE_HANGER_PITCH_STIFFNESS / (k + MISSILE_HANGER_PITCH_STIFFNESS)
    return PointMass(" + ".join(st.name for st in parts), float(s_of_y(tip_y)), x_cg, mass,
                     i_pitch_kgm2=i_cg, pitch_stiffness_nm_rad=k * k_scale)


def _store_masses(cfg: StoreConfig, disp: Dispersion) -> tuple[PointMass, ...]:
    k_scale = disp.stiffness_scale
    out: list[PointMass] = [_tip_body(cfg, disp.tip, k_scale)]
    for y, key, d in ((OUTBOARD_PYLON_Y_M, cfg.outboard, disp.outboard),
                      (INBOARD_PYLON_Y_M, cfg.inboard, disp.inboard)):
        s = float(s_of_y(y))
        out.append(PointMass(f"pylon@{y:.2f}", s, x_from_axis(y, 0.35), PYLON_MASS_KG,
                             i_pitch_kgm2=PYLON_MASS_KG * 1.5**2 / 12))
        if key is not None:
            st = STORES[key]
            m = st.mass_kg * d.mass_scale
            out.append(PointMass(f"{st.name}@{y:.2f}", s,
                                 x_from_axis(y, st.cg_chord + d.cg_shift_chord), m,
                                 i_pitch_kgm2=m * st.length_m**2 / 12.0 * d.inertia_scale,
                                 i_roll_kgm2=m * 0.25**2 * d.inertia_scale,
                                 pitch_stiffness_nm_rad=PYLON_PITCH_STIFFNESS * k_scale))
    return tuple(out)


AILERON_HINGE_STIFFNESS = 1.5e5     # N m/rad: actuator + backup structure (estimate; ~40 Hz)
AILERON_CG_AFT_OF_HINGE = 0.05      # chord fraction: partly mass balanced (estimate)


def aileron(k_scale: float = 1.0) -> HingedSurface:
    y0, y1, hinge = SURFACE_SPANS["ail"]
    ym = 0.5 * (y0 + y1)
    cn = float(normal_chord(ym))
    return HingedSurface("ail", float(s_of_y(y0)), float(s_of_y(y1)),
                         hinge_x_m=x_from_axis(ym, hinge), mass_per_length_kg_m=14.0,
                         cg_x_m=x_from_axis(ym, hinge + AILERON_CG_AFT_OF_HINGE),
                         radius_of_gyration_m=0.05 * cn,
                         hinge_stiffness_nm_rad=AILERON_HINGE_STIFFNESS * k_scale)


FUSELAGE = Fuselage(half_mass_kg=5500.0, half_pitch_inertia_kgm2=8.0e4,
                    half_roll_inertia_kgm2=1.6e4, root_x_m=0.0, root_y_m=SIDE_OF_BODY_Y_M)


@dataclass(frozen=True)
class Aircraft:
    """One configuration: wing box, store loading, boundary condition."""

    stores: StoreConfig = STORE_CONFIGS["clean"]
    box: WingBox = field(default_factory=WingBox)
    bc: str = "clamped"
    dispersion: Dispersion = field(default_factory=Dispersion)

    def element_stations(self) -> tuple[Array, Array]:
        """Element mid-stations s and butt lines y."""
        n = self.box.n_elements
        s_nodes = np.linspace(0.0, AXIS_LENGTH_M, n + 1)
        s_mid = 0.5 * (s_nodes[1:] + s_nodes[:-1])
        return s_mid, np.asarray(y_of_s(s_mid))

    def spec(self) -> WingSpec:
        box, disp = self.box, self.dispersion
        _, y = self.element_stations()
        cn = np.asarray(normal_chord(y))
        ratio = cn / float(normal_chord(SIDE_OF_BODY_Y_M))
        m = box.mass_root_kg_m * ratio**2
        if disp.fuel_state != 1.0:
            m = m * np.where(y < FOLD_Y_M, 1 - FUEL_SHARE_INBOARD * (1 - disp.fuel_state), 1)
        x_cg = (box.cg_chord - EA_CHORD) * cn
        i_alpha = m * (box.radius_gyration_chord * cn) ** 2
        ei = box.ei_root_nm2 * ratio**4 * disp.stiffness_scale
        gj = box.gj_root_nm2 * ratio**4 * disp.stiffness_scale
        if disp.element_sigma > 0:
            f = np.exp(disp.element_sigma
                       * np.random.default_rng(disp.seed).standard_normal((3, len(y))))
            ei, gj, m, i_alpha = ei * f[0], gj * f[1], m * f[2], i_alpha * f[2]
        return WingSpec(length_m=AXIS_LENGTH_M, sweep_rad=SWEEP_RAD, ei=ei, gj=gj,
                        mass_per_length=m, inertia_per_length=i_alpha, x_cg=x_cg,
                        point_masses=_store_masses(self.stores, disp),
                        surfaces=(aileron(disp.stiffness_scale),),
                        bc=self.bc, fuselage=FUSELAGE)  # type: ignore[arg-type]


# --- three-dimensional effects on the strips ---------------------------------------------------
ASPECT_RATIO = (2 * SEMI_SPAN_M) ** 2 / AREA_M2
LIFT_TIP_EXPONENT = 0.5


def lift_effectiveness(y: float | Array) -> Array:
    """Local lift-slope factor on the strips: 3-D lift slope and tip loss.

    Strip theory gives every section the 2-D lift slope 2 pi cos(Lambda). A wing of aspect
    ratio 3.5 has far less: Helmbold-Diederich, a = 2 pi AR / (2 + sqrt(AR^2 (1 + tan^2
    Lambda_half) + 4)), times a spanwise tip-loss shape sqrt(1 - (y/s)^2) scaled to keep the
    span-average at a / (2 pi cos Lambda). Not used for the Goland check (strip theory as is).
    """
    tan_half = np.tan(axis_sweep_rad(0.5))
    a3d = ASPECT_RATIO / (2 + np.sqrt(ASPECT_RATIO**2 * (1 + tan_half**2) + 4))
    ratio = a3d / COS_SWEEP
    yy = np.asarray(y, dtype=float)
    shape = np.sqrt(np.clip(1 - (yy / SEMI_SPAN_M) ** 2, 0.0, 1.0)) ** (2 * LIFT_TIP_EXPONENT)
    grid = np.linspace(SIDE_OF_BODY_Y_M, SEMI_SPAN_M, 200)
    mean = np.mean(np.sqrt(1 - (grid / SEMI_SPAN_M) ** 2) ** (2 * LIFT_TIP_EXPONENT))
    return np.asarray(ratio * shape / mean)


# --- where the transonic correction acts ------------------------------------------------------
STORE_SHOCK_INBOARD_M = 0.6     # the store-induced shock starts this far inboard of the pylon


def transonic_strips(cfg: StoreConfig, strip_y: Array) -> Array:
    """Strips where the transonic shock-lag correction acts (bool per strip).

    Why a region, not the whole wing: in the report's ZTAIC results the shocks that trigger
    the LCO are those of the wing with its underwing stores (the pylon/store channel flow
    strengthens the shock on the outer wing). A wing without an outboard store gets no
    correction; with one, the strips from just inboard of the outboard pylon to the tip.
    """
    if cfg.outboard is None:
        return np.zeros(len(strip_y), dtype=bool)
    return np.asarray(strip_y) >= OUTBOARD_PYLON_Y_M - STORE_SHOCK_INBOARD_M


def transonic_correction(cfg: StoreConfig) -> TransonicCorrection | None:
    """The configuration's shock-lag correction (theodorsen.TransonicCorrection), or None.

    One Mach shape for all (onset 0.75, peak 0.90, gone by 1.05: the report's ZTAIC hump
    disappears in low supersonic flow); the lag's strength per configuration stands in for
    ZTAIC's per-configuration steady background flow. Calibrated so that the hump's onset is
    at M 0.88 (tip missile cases) and M 0.89 (tip launcher only) at sea level by the g-method
    (the calibration script is tools/calibrate_transonic.py).
    """
    if cfg.outboard is None or cfg.shock_lag_semichords <= 0:
        return None
    return TransonicCorrection(mach_onset=0.75, mach_peak=0.90, mach_end=1.05, gain_peak=1.0,
                               lag_peak_semichords=cfg.shock_lag_semichords,
                               ac_shift_peak_semichords=0.0)


# --- sensors ---------------------------------------------------------------------------------
TIP_SENSOR_Y_M = 5.35
TIP_SENSOR_CHORD = {"tip_accel_le": 0.05, "tip_accel_te": 0.95}


def sensor_points() -> dict[str, tuple[float, float]]:
    """(s, x) on the beam of each wing-tip accelerometer."""
    s = float(s_of_y(TIP_SENSOR_Y_M))
    return {k: (s, x_from_axis(TIP_SENSOR_Y_M, f)) for k, f in TIP_SENSOR_CHORD.items()}
