"""The plant case: one entry of the aeroservoelastic (ASE) model database.

A case is everything the simulator needs to fly one configuration, in an open format (JSON):
the continuous ASE state space of the flexible aircraft (structural modes + aerodynamic lag
states), how the four control surfaces enter it, the sensor output equations, the
amplitude-dependent friction that limits the LCO, the actuators and the sensors. The
simulator never holds model numbers of its own: it loads a case through `load_case`.

State ordering of the ASE part: [eta (n_modes), eta_dot (n_modes), x_aero (n_lag), (x_rigid)].
The surfaces enter through their position delta and rate delta_dot (in radians), so the
actuators stay outside the ASE matrices and keep their own limits. A case may also carry a
vertical-gust input (`b_gust`, `d_gust`: one column per m/s of gust velocity), which a
scenario's Dryden gust event drives.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ase_wire.names import SENSORS, SURFACES

DATA_DIR = Path(__file__).resolve().parent / "data" / "models"

Array = NDArray[np.float64]


@dataclass(frozen=True)
class Actuator:
    """Second-order surface actuator with position and rate limits (about trim)."""

    name: str
    wn_rad_s: float
    zeta: float
    pos_limit_deg: float
    rate_limit_deg_s: float


@dataclass(frozen=True)
class Friction:
    """Amplitude-dependent friction damping on one structural mode.

    The law is stated by the damping ratio it adds in a harmonic oscillation of modal
    amplitude a at omega:  zeta_f(a) = zeta_ref * (a / a_ref)^2. Against a slightly negative
    linear damping zeta_lin < 0 it balances at the LCO amplitude
    a_lco = a_ref * sqrt(-zeta_lin / zeta_ref).
    The plant realises it as velocity-cubed damping, f = -k eta_dot^3 with
    k = (8/3) zeta_ref / (omega a_ref^2), which has exactly that describing function
    (c_eq = 3/4 k (a omega)^2 = 2 zeta_f(a) omega). It depends on the vibration velocity only:
    a static deflection of the mode (trim, a held surface command) adds no damping.
    The instantaneous damping ratio k eta_dot^2 / (2 omega) is capped at FRICTION_ZETA_MAX: joint
    friction stops adding damping once the joints slip through the whole cycle. The cap
    (0.08) is twice the largest value any case reaches in its open-loop LCO (0.039, damage
    case 2), so the stated LCO amplitudes are untouched; without it a control transient
    that drives the friction mode hard met a cubic damper of zeta 0.5 (measured), which no
    linear design model represents.
    """

    mode: int
    omega_rad_s: float
    zeta_ref: float
    a_ref: float


# The friction law's cap on the instantaneous damping ratio (see Friction).
FRICTION_ZETA_MAX = 0.08


@dataclass(frozen=True)
class SensorSpec:
    name: str
    unit: str
    noise_std: float
    bias: float
    quantum: float


@dataclass(frozen=True)
class AseCase:
    name: str
    description: str
    n_modes: int
    n_lag: int
    a: Array            # (n, n) continuous ASE dynamics
    b_pos: Array        # (n, 4) influence of surface positions [rad]
    b_rate: Array       # (n, 4) influence of surface rates [rad/s]
    c: Array            # (p, n) sensor outputs (g, deg) from the ASE state
    d_pos: Array        # (p, 4) sensor feedthrough of surface positions
    d_rate: Array       # (p, 4) sensor feedthrough of surface rates
    sensors: tuple[SensorSpec, ...]
    actuators: tuple[Actuator, ...]
    friction: tuple[Friction, ...]
    flight: dict[str, float]
    lco_amplitude_g: float | None
    provenance: dict[str, Any] = field(default_factory=dict)
    # Wing-tip LE displacement (m) per unit of each modal coordinate (1 if in metres already):
    # how a scenario's initial disturbance in metres becomes a modal state.
    mode_tip_m: Array = field(default_factory=lambda: np.ones(0))
    # The existing flight-control system (rigid-body cases): surface commands (rad) added to
    # the ASE controller's, u_fcs = fcs_k @ x + fcs_stick * stick_f, on the true state, where
    # stick_f is the pilot's stick through a first-order command prefilter (time constant
    # fcs_stick_prefilter_s; 0: none).
    fcs_k: Array | None = None
    fcs_stick: Array | None = None
    # Vertical-gust input (optional; aeroelastic/gust.py): the ASE state derivative per m/s of
    # vertical gust velocity w_g (positive up), and the sensors' direct feedthrough of w_g
    # (their unit per m/s: the accelerations feel the gust force at once). A case without
    # b_gust has no gust input; d_gust needs b_gust.
    b_gust: Array | None = None
    d_gust: Array | None = None
    fcs_stick_prefilter_s: float = 0.0

    def __post_init__(self) -> None:
        if self.mode_tip_m.size == 0:
            object.__setattr__(self, "mode_tip_m", np.ones(self.n_modes))

    @property
    def n_states(self) -> int:
        return int(self.a.shape[0])

    @property
    def n_outputs(self) -> int:
        return int(self.c.shape[0])

    def to_json(self) -> dict[str, Any]:
        def arr(x: Array) -> list[list[float]]:
            return [[float(v) for v in row] for row in np.atleast_2d(x)]

        return {
            "format": "ase-hil-case/1",
            "name": self.name,
            "description": self.description,
            "n_modes": self.n_modes,
            "n_lag": self.n_lag,
            "state_space": {
                "a": arr(self.a), "b_pos": arr(self.b_pos), "b_rate": arr(self.b_rate),
                "c": arr(self.c), "d_pos": arr(self.d_pos), "d_rate": arr(self.d_rate),
                **({"b_gust": [float(v) for v in self.b_gust]} if self.b_gust is not None
                   else {}),
                **({"d_gust": [float(v) for v in self.d_gust]} if self.d_gust is not None
                   else {}),
            },
            "sensors": [s.__dict__ for s in self.sensors],
            "actuators": [a.__dict__ for a in self.actuators],
            "friction": [f.__dict__ for f in self.friction],
            "flight": self.flight,
            "lco_amplitude_g": self.lco_amplitude_g,
            "mode_tip_m": [float(v) for v in self.mode_tip_m],
            **({"fcs": {"k": arr(self.fcs_k),
                        "stick_rad_per_in": [float(v) for v in self.fcs_stick],
                        "stick_prefilter_s": float(self.fcs_stick_prefilter_s)}}
               if self.fcs_k is not None and self.fcs_stick is not None else {}),
            "provenance": self.provenance,
        }

    @staticmethod
    def from_json(doc: dict[str, Any]) -> AseCase:
        if doc.get("format") != "ase-hil-case/1":
            raise ValueError(f"unknown case format {doc.get('format')!r}")
        # JSON as Python reads it has NaN and Infinity (and 1e999): a non-finite friction,
        # actuator, sensor or tip value would be flown (NaN sensors marked valid), so every
        # number the plant uses is refused here, by its field; provenance is notes only
        bad = next(_non_finite({k: v for k, v in doc.items() if k != "provenance"}), None)
        if bad is not None:
            raise ValueError(f"field '{bad[0]}': {bad[1]} is not a finite number")
        ss = doc["state_space"]
        case = AseCase(
            name=doc["name"],
            description=doc["description"],
            n_modes=int(doc["n_modes"]),
            n_lag=int(doc["n_lag"]),
            a=np.array(ss["a"], dtype=float),
            b_pos=np.array(ss["b_pos"], dtype=float),
            b_rate=np.array(ss["b_rate"], dtype=float),
            c=np.array(ss["c"], dtype=float),
            d_pos=np.array(ss["d_pos"], dtype=float),
            d_rate=np.array(ss["d_rate"], dtype=float),
            sensors=tuple(SensorSpec(**s) for s in doc["sensors"]),
            actuators=tuple(Actuator(**a) for a in doc["actuators"]),
            friction=tuple(Friction(**f) for f in doc["friction"]),
            flight={k: float(v) for k, v in doc["flight"].items()},
            lco_amplitude_g=doc.get("lco_amplitude_g"),
            provenance=doc.get("provenance", {}),
            mode_tip_m=np.array(doc.get("mode_tip_m", []), dtype=float),
            fcs_k=np.array(doc["fcs"]["k"], dtype=float) if "fcs" in doc else None,
            fcs_stick=(np.array(doc["fcs"]["stick_rad_per_in"], dtype=float) if "fcs" in doc
                       else None),
            b_gust=np.array(ss["b_gust"], dtype=float) if "b_gust" in ss else None,
            d_gust=np.array(ss["d_gust"], dtype=float) if "d_gust" in ss else None,
            fcs_stick_prefilter_s=(float(doc["fcs"].get("stick_prefilter_s", 0.0))
                                   if "fcs" in doc else 0.0),
        )
        case.validate()
        return case

    def validate(self) -> None:
        n = self.n_states
        p = self.n_outputs
        shapes = {"a": (n, n), "b_pos": (n, 4), "b_rate": (n, 4), "c": (p, n),
                  "d_pos": (p, 4), "d_rate": (p, 4)}
        for key, shape in shapes.items():
            got = getattr(self, key).shape
            if got != shape:
                raise ValueError(f"case {self.name}: {key} has shape {got}, expected {shape}")
            if not np.all(np.isfinite(getattr(self, key))):
                raise ValueError(f"case {self.name}: {key} has non-finite entries")
        if tuple(s.name for s in self.sensors) != SENSORS[:p]:
            raise ValueError(f"case {self.name}: sensors must be {SENSORS[:p]}")
        if tuple(a.name for a in self.actuators) != SURFACES:
            raise ValueError(f"case {self.name}: actuators must be {SURFACES}")
        if n != 2 * self.n_modes + self.n_lag + int(self.flight.get("n_rigid", 0)):
            raise ValueError(f"case {self.name}: state count {n} does not match modes/lags")
        if self.fcs_k is not None and (self.fcs_k.shape != (4, n) or self.fcs_stick is None
                                       or self.fcs_stick.shape != (4,)):
            raise ValueError(f"case {self.name}: fcs needs k (4 x {n}) and stick_rad_per_in (4)")
        if self.b_gust is not None and (self.b_gust.shape != (n,)
                                        or not np.all(np.isfinite(self.b_gust))):
            raise ValueError(f"case {self.name}: b_gust must hold {n} finite numbers")
        if self.d_gust is not None and (self.b_gust is None or self.d_gust.shape != (p,)
                                        or not np.all(np.isfinite(self.d_gust))):
            raise ValueError(f"case {self.name}: d_gust needs b_gust and {p} finite numbers")
        if not (np.isfinite(self.fcs_stick_prefilter_s) and 0.0 <= self.fcs_stick_prefilter_s
                <= 5.0):
            raise ValueError(f"case {self.name}: fcs stick_prefilter_s must be in [0, 5] s")
        if self.mode_tip_m.shape != (self.n_modes,) or not np.all(np.abs(self.mode_tip_m) > 0):
            raise ValueError(f"case {self.name}: mode_tip_m must hold {self.n_modes} non-zero "
                             "tip displacements per unit modal coordinate")


def _non_finite(doc: Any, where: str = "") -> Iterator[tuple[str, float]]:
    """(field, value) of every non-finite number in a JSON document, in document order."""
    if isinstance(doc, float) and not math.isfinite(doc):
        yield where, doc
    elif isinstance(doc, dict):
        for key, value in doc.items():
            yield from _non_finite(value, f"{where}.{key}" if where else str(key))
    elif isinstance(doc, list):
        for i, value in enumerate(doc):
            yield from _non_finite(value, f"{where}[{i}]")


def case_path(name: str, data_dir: Path | None = None) -> Path:
    return (data_dir or DATA_DIR) / f"{name}.json"


def available_cases(data_dir: Path | None = None) -> list[str]:
    return sorted(p.stem for p in (data_dir or DATA_DIR).glob("*.json"))


def load_case(name: str, data_dir: Path | None = None) -> AseCase:
    """Load one case of the model database by name (e.g. ``lco_case1``)."""
    path = case_path(name, data_dir)
    if not path.is_file():
        known = ", ".join(available_cases(data_dir)) or "none"
        raise FileNotFoundError(f"no model case {name!r} in {path.parent} (known: {known})")
    with path.open() as fh:
        return AseCase.from_json(json.load(fh))


def load_case_ref(ref: str) -> AseCase:
    """A case by database name, or from a case JSON file (a path ending in .json; a
    relative path is taken as it is, from the working directory: callers that read it
    from a file resolve it against that file's folder first). A file that is not a case
    (not JSON, not an object, fields missing or of the wrong type, a NaN or infinite
    number, a check of `AseCase.validate` failing) is a ValueError naming the file (and
    the field, where one is to blame)."""
    if not ref.endswith(".json"):
        return load_case(ref)
    with open(ref, encoding="utf-8") as fh:
        try:
            doc = json.load(fh)
        except (json.JSONDecodeError, UnicodeDecodeError, RecursionError) as exc:
            raise ValueError(f"{ref}: not a JSON case file: {exc}") from None
    if not isinstance(doc, dict):
        raise ValueError(f"{ref}: a case file holds one JSON object (ase-hil-case/1), not a "
                         f"JSON {type(doc).__name__}")
    try:
        return AseCase.from_json(doc)
    except (KeyError, TypeError, AttributeError, IndexError, RecursionError) as exc:
        raise ValueError(f"{ref}: not a valid ase-hil-case/1 case: {type(exc).__name__} "
                         f"{exc}") from None
    except ValueError as exc:         # the case's own checks: said with the file's name
        raise ValueError(f"{ref}: {exc}") from None


def save_case(case: AseCase, data_dir: Path | None = None) -> Path:
    case.validate()
    path = case_path(case.name, data_dir)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(case.to_json(), indent=1, sort_keys=True) + "\n")
    return path
