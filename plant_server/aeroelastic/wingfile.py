"""`WING.toml`: a uniform wing for `hil flutter` (the Goland benchmark and its kin).

    [wing]      semi_span_m, chord_m, elastic_axis, cg (fractions of chord from the leading
                edge), mass_per_length_kg_m, inertia_per_length_kg_m (about the elastic axis),
                EI_Nm2, GJ_Nm2, optional n_elements (default 20), sweep_deg (default 0),
                structural_damping (viscous ratio, default 0)
    [flow]      density_kg_m3 or altitude_m (ISA); optional mach (Prandtl-Glauert applied only
                when given: the Goland check is incompressible)
    [analysis]  method = "pk" | "g", optional n_modes (default 6), speed range;
                aero = "strip" (default) | "dlm"; for "dlm" optional dlm_chordwise,
                dlm_spanwise (boxes of the half wing, default 10 x 20) and dlm_symmetry
                ("symmetric" default: the mirror-image left half; "antisymmetric"; "none")

The wing is built and analysed by the very code that builds the aircraft: the beam elements of
structure.py, the strips of strip.py (or the doublet lattice of dlm.py), the solvers of
flutter.py. For the DLM the uniform wing's planform is a parallelogram: the semi-span
semi_span_m across the stream, the leading edge swept by sweep_deg, the streamwise chord
chord_m / cos(sweep) (chord_m is normal to the elastic axis, as the strips take it), the
beam along the elastic axis at its chord fraction.
"""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    ValidationInfo,
    field_validator,
    model_validator,
)

from plant_server.aeroelastic import dlm, flutter
from plant_server.aeroelastic.aeromodel import AeroelasticModel
from plant_server.aeroelastic.analysis import analyse_model
from plant_server.aeroelastic.atmosphere import isa
from plant_server.aeroelastic.strip import StripSet
from plant_server.aeroelastic.structure import WingFE, uniform_wing


class WingFileError(ValueError):
    """The wing file is unreadable or invalid; the message says where and why."""


class _Strict(BaseModel):
    # every number finite: TOML has inf and nan, and inf passes a bound like gt=0 (an
    # infinite mass ended in the eigensolver's traceback)
    model_config = ConfigDict(extra="forbid", populate_by_name=True, allow_inf_nan=False)


class WingSection(_Strict):
    semi_span_m: float = Field(gt=0)
    chord_m: float = Field(gt=0)
    elastic_axis: float = Field(gt=0, lt=1)
    cg: float = Field(gt=0, lt=1)
    mass_per_length_kg_m: float = Field(gt=0)
    inertia_per_length_kg_m: float = Field(gt=0)
    EI_Nm2: float = Field(gt=0)
    GJ_Nm2: float = Field(gt=0)
    n_elements: int = Field(default=20, ge=4, le=200)
    n_strips: int = Field(default=30, ge=4, le=400)
    sweep_deg: float = Field(default=0.0, ge=-60, le=60)
    structural_damping: float = Field(default=0.0, ge=0, le=0.2)

    @field_validator("inertia_per_length_kg_m")
    @classmethod
    def _physical_mass(cls, inertia: float, info: ValidationInfo) -> float:
        # The section's mass lies within its chord: about the elastic axis its radius of
        # gyration is at least the centre of gravity's offset (parallel axes) and at most the
        # farther edge. Outside that the numbers are no wing (a 1e-30 kg/m mass with a real
        # inertia gave 0.0 Hz modes and "no flutter").
        d = info.data
        if not all(k in d for k in ("mass_per_length_kg_m", "chord_m", "elastic_axis", "cg")):
            return inertia                      # one of them is refused on its own
        r = (inertia / d["mass_per_length_kg_m"]) ** 0.5
        lo = abs(d["cg"] - d["elastic_axis"]) * d["chord_m"]
        hi = max(d["elastic_axis"], 1.0 - d["elastic_axis"]) * d["chord_m"]
        if not lo <= r <= hi:
            raise ValueError(
                f"with mass_per_length_kg_m = {d['mass_per_length_kg_m']:g}, {inertia:g} puts "
                f"the section's radius of gyration about the elastic axis at {r:.3g} m, "
                f"outside [{lo:.3g}, {hi:.3g}] m (the cg's offset to the farther edge of the "
                "chord): not a physical section")
        return inertia


class FlowSection(_Strict):
    density_kg_m3: float | None = Field(default=None, gt=0)
    altitude_m: float | None = Field(default=None, ge=0, le=20000)
    mach: float | None = Field(default=None, ge=0, lt=0.98)

    @model_validator(mode="after")
    def _one_density(self) -> FlowSection:
        if (self.density_kg_m3 is None) == (self.altitude_m is None):
            raise ValueError("give exactly one of density_kg_m3 or altitude_m")
        return self

    @property
    def density(self) -> float:
        if self.density_kg_m3 is not None:
            return self.density_kg_m3
        assert self.altitude_m is not None
        return isa(self.altitude_m)[2]


class AnalysisSection(_Strict):
    method: Literal["pk", "g"] = "pk"
    n_modes: int = Field(default=6, ge=1, le=40)
    speed_min_mps: float = Field(default=20.0, gt=0)
    speed_max_mps: float = Field(default=300.0, gt=0)
    n_speeds: int = Field(default=140, ge=10, le=2000)
    aero: Literal["strip", "dlm"] = "strip"
    # 10 x 20: the Goland wing's flutter speed moves 0.5 % from 8 x 16 and 0.3 % on to 12 x 24,
    # but the series converges as 1/n: its limit (about 170 m/s) is 1.9 % above 10 x 20
    # (docs/model.md, "Doublet-lattice aerodynamics"); each k costs ~0.3 s at this size.
    dlm_chordwise: int = Field(default=10, ge=2, le=40)
    dlm_spanwise: int = Field(default=20, ge=2, le=80)
    dlm_symmetry: Literal["symmetric", "antisymmetric", "none"] = "symmetric"

    @model_validator(mode="after")
    def _a_range(self) -> AnalysisSection:
        if self.speed_max_mps <= self.speed_min_mps:
            raise ValueError("speed_max_mps must be above speed_min_mps")
        return self


class WingFile(_Strict):
    wing: WingSection
    flow: FlowSection
    analysis: AnalysisSection = Field(default_factory=AnalysisSection)


def load_wing(path: Path) -> WingFile:
    try:
        text = path.read_text(encoding="utf-8")
        doc = tomllib.loads(text)
    except OSError as exc:
        raise WingFileError(f"{path}: cannot read: {exc.strerror}") from exc
    except UnicodeDecodeError as exc:
        line = path.read_bytes()[:exc.start].count(b"\n") + 1
        raise WingFileError(f"{path}:{line}: not UTF-8 text (byte 0x{exc.object[exc.start]:02x} "
                            f"at offset {exc.start}); a wing file is UTF-8 TOML") from None
    except tomllib.TOMLDecodeError as exc:
        raise WingFileError(f"{path}: not valid TOML: {exc}") from exc
    except RecursionError:            # tomllib recurses per nesting level
        raise WingFileError(f"{path}: not valid TOML: arrays or tables nested too "
                            "deeply") from None
    try:
        return WingFile.model_validate(doc)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = ".".join(str(p) for p in err["loc"])
        leaf = next((str(p) for p in reversed(err["loc"]) if isinstance(p, str)), loc)
        line = next((i for i, ln in enumerate(text.splitlines(), 1)
                     if ln.strip().startswith(f"{leaf} ") or ln.strip().startswith(f"{leaf}=")
                     or ln.strip() == f"[{leaf}]"), None)
        where = f"{path}:{line}" if line else str(path)
        msg = str(err["msg"]).removeprefix("Value error, ")
        raise WingFileError(f"{where}: field '{loc}': {msg}") from exc


def uniform_model(w: WingSection, n_modes: int) -> tuple[AeroelasticModel, np.ndarray]:
    """Beam + strips of a uniform wing; returns the model on its normal modes and omega."""
    c = w.chord_m
    b = 0.5 * c
    sweep = np.deg2rad(w.sweep_deg)
    spec = uniform_wing(w.semi_span_m / np.cos(sweep), w.n_elements, w.EI_Nm2, w.GJ_Nm2,
                        w.mass_per_length_kg_m, w.inertia_per_length_kg_m,
                        (w.cg - w.elastic_axis) * c, sweep_rad=sweep)
    fe = WingFE(spec)
    modes = fe.modes(n_modes)
    ns = w.n_strips
    edges = np.linspace(0.0, spec.length_m, ns + 1)
    s_mid = 0.5 * (edges[1:] + edges[:-1])
    strips = StripSet(y=s_mid, width=np.diff(edges), b=np.full(ns, b),
                      a=np.full(ns, (w.elastic_axis - 0.5) / 0.5), c=np.full(ns, np.nan),
                      surface=np.full(ns, -1), cos_sweep=np.full(ns, np.cos(sweep)))
    model = AeroelasticModel.from_modes(fe, modes, strips, None, s_mid, (), b,
                                        w.structural_damping)
    return model, modes.omega


# The first flutter speed on the asked grid and on one twice as fine must agree this closely
# (relative), or the grid is too coarse for the wing's modes: p-k and g track each root from
# speed to speed, and a step too long for the modes' frequencies loses a root or steps over
# a hump (Goland on 10 speeds from 20 to 2000 m/s: first flutter at 31 m/s, 137 on a fine
# grid). 2 %: the accuracy the Goland benchmark is held to.
GRID_AGREEMENT = 0.02


def _check_modes(wf: WingFile, omega: np.ndarray) -> None:
    """The beam must have the modes asked, each a finite, non-zero frequency."""
    asked, n_el = wf.analysis.n_modes, wf.wing.n_elements
    if omega.size < asked:
        per_element = omega.size / n_el
        raise WingFileError(
            f"field 'analysis.n_modes': {asked} modes asked, but a beam of {n_el} elements "
            f"(wing.n_elements) has only {omega.size}: at least "
            f"{int(np.ceil(asked / per_element))} elements, or fewer modes")
    if not np.all(np.isfinite(omega) & (omega > 0)):
        raise WingFileError(
            f"field 'wing': the beam's modes come out at "
            f"{', '.join(f'{w / (2 * np.pi):.3g}' for w in omega)} Hz: its masses and "
            "stiffnesses are no wing the eigensolver can answer for")


def _first_flutter(res: Any) -> float | None:
    cross = res.crossings()
    return cross[0][0] if cross else None


def _said(v: float | None) -> str:
    return "no flutter" if v is None else f"first flutter at {v:.1f} m/s"


def _check_grid(wf: WingFile, coarse: Any, fine: Any) -> None:
    a = wf.analysis
    v_coarse, v_fine = _first_flutter(coarse), _first_flutter(fine)
    if v_coarse is None and v_fine is None:
        return
    if v_coarse is not None and v_fine is not None and \
            abs(v_coarse - v_fine) <= GRID_AGREEMENT * v_fine:
        return
    step = (a.speed_max_mps - a.speed_min_mps) / (a.n_speeds - 1)
    raise WingFileError(
        f"field 'analysis.n_speeds': {a.n_speeds} speeds from {a.speed_min_mps:g} to "
        f"{a.speed_max_mps:g} m/s (steps of {step:.3g} m/s) are too coarse for this wing's "
        f"modes: {_said(v_coarse)}, on a grid twice as fine {_said(v_fine)}; more speeds or a "
        "narrower range")


def uniform_planform(w: WingSection) -> tuple[dlm.Planform, float]:
    """The DLM planform of a uniform wing and the x of its elastic axis at the root (module
    docstring): a parallelogram of streamwise chord chord_m / cos(sweep)."""
    sweep = np.deg2rad(w.sweep_deg)
    c = w.chord_m / np.cos(sweep)
    return dlm.Planform(w.semi_span_m, c, c, w.sweep_deg), w.elastic_axis * c


def dlm_system(wf: WingFile, model: AeroelasticModel,
               k_grid: np.ndarray | None = None) -> tuple[flutter.FlutterSystem, dlm.PanelMesh]:
    """The uniform wing's flutter system on doublet-lattice GAFs (dlm.py) and its mesh."""
    a = wf.analysis
    kg = dlm.K_GRID if k_grid is None else np.asarray(k_grid, dtype=float)
    planform, x_axis = uniform_planform(wf.wing)
    mesh = dlm.build_mesh(planform, a.dlm_chordwise, a.dlm_spanwise)
    motion = dlm.model_motion(mesh, model.fe, model.basis, x_axis)
    mach = wf.flow.mach or 0.0
    q = dlm.generalised_forces(mesh, motion, kg, model.b_ref, mach, a.dlm_symmetry)
    system = flutter.FlutterSystem(M=model.mass(), K=model.stiffness(), C=model.damping(),
                                   k_grid=kg, Q=q, b_ref=model.b_ref, rho=wf.flow.density,
                                   mach=mach)
    return system, mesh


def analyse(wf: WingFile) -> dict[str, Any]:
    """Flutter of a uniform wing: the `hil flutter --json` document. What it cannot answer
    is a WingFileError naming the field: fewer modes than asked, modes at 0 Hz, a speed grid
    whose answer changes on a grid twice as fine."""
    model, omega = uniform_model(wf.wing, wf.analysis.n_modes)
    _check_modes(wf, omega)
    a = wf.analysis
    extra: dict[str, Any] = {}
    if a.aero == "dlm":
        system, mesh = dlm_system(wf, model)
        extra = {"dlm": {"boxes_chordwise": mesh.n_chordwise,
                         "boxes_spanwise": mesh.n_spanwise, "symmetry": a.dlm_symmetry,
                         "k_grid": [float(k) for k in system.k_grid]}}
        solve = flutter.pk_method if a.method == "pk" else flutter.g_method

    def sweep(n: int) -> Any:
        speeds = np.linspace(a.speed_min_mps, a.speed_max_mps, n)
        if a.aero == "dlm":
            return solve(system, speeds)
        return analyse_model(model, wf.flow.density, speeds, mach=wf.flow.mach or 0.0,
                             method=a.method)

    res = sweep(a.n_speeds)
    _check_grid(wf, res, sweep(2 * a.n_speeds - 1))
    return {
        "flutter": [{"speed_mps": v, "frequency_hz": f, "mode": int(mo)}
                    for v, f, mo in res.crossings()],
        "natural_frequencies_hz": [float(x) for x in omega / (2 * np.pi)],
        "density_kg_m3": wf.flow.density,
        "mach": wf.flow.mach,
        "method": wf.analysis.method,
        "aero": a.aero,
        **extra,
        "result": res,
    }
