"""`WING.toml`: a uniform wing for `hil flutter` (the Goland benchmark and its kin).

    [wing]      semi_span_m, chord_m, elastic_axis, cg (fractions of chord from the leading
                edge), mass_per_length_kg_m, inertia_per_length_kg_m (about the elastic axis),
                EI_Nm2, GJ_Nm2, optional n_elements (default 20), sweep_deg (default 0),
                structural_damping (viscous ratio, default 0)
    [flow]      density_kg_m3 or altitude_m (ISA); optional mach (Prandtl-Glauert applied only
                when given: the Goland check is incompressible)
    [analysis]  method = "pk" | "g", optional n_modes (default 6), speed range

The wing is built and analysed by the very code that builds the aircraft: the beam elements of
structure.py, the strips of strip.py, the solvers of flutter.py.
"""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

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


class WingFile(_Strict):
    wing: WingSection
    flow: FlowSection
    analysis: AnalysisSection = Field(default_factory=AnalysisSection)


def load_wing(path: Path) -> WingFile:
    try:
        text = path.read_text()
        doc = tomllib.loads(text)
    except OSError as exc:
        raise WingFileError(f"{path}: cannot read: {exc.strerror}") from exc
    except tomllib.TOMLDecodeError as exc:
        raise WingFileError(f"{path}: not valid TOML: {exc}") from exc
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
        raise WingFileError(f"{where}: field '{loc}': {err['msg']}") from exc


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


def analyse(wf: WingFile) -> dict[str, Any]:
    """Flutter of a uniform wing: the `hil flutter --json` document."""
    model, omega = uniform_model(wf.wing, wf.analysis.n_modes)
    speeds = np.linspace(wf.analysis.speed_min_mps, wf.analysis.speed_max_mps,
                         wf.analysis.n_speeds)
    res = analyse_model(model, wf.flow.density, speeds, mach=wf.flow.mach or 0.0,
                        method=wf.analysis.method)
    return {
        "flutter": [{"speed_mps": v, "frequency_hz": f, "mode": int(mo)}
                    for v, f, mo in res.crossings()],
        "natural_frequencies_hz": [float(x) for x in omega / (2 * np.pi)],
        "density_kg_m3": wf.flow.density,
        "mach": wf.flow.mach,
        "method": wf.analysis.method,
        "result": res,
    }
