"""A wing the database does not hold: the physical inputs of `hil models build-case`.

A dispersed case starts from a database case (`from`: its store loading, its hole, its kind)
and changes what a real wing, a real flight or a real battle changes:
* the flight condition: Mach number (the aerodynamics, the transonic correction) and
  altitude (the density); LCO and baseline cases fly the matched point, damage cases the
  base case's speed (pipeline.Flight);
* the hole (damage cases): its centre (butt line and chord fraction, or an offset in inches
  from the base case's critical hole), its diameter, pseudo or actual hole (damage.py);
* the stores: mass (absolute or scaled), centre of gravity and inertias per station, or every
  store's mass at once; the wing fuel state;
* the structure: a stiffness and a damping scale, and seeded random element-by-element
  scatter of the beam's stiffness and mass (aircraft.Dispersion);
* the control path: actuator bandwidth, and each surface's effectiveness (its whole input
  column scaled, aerodynamic and inertial, as the loss_of_effectiveness event does).

Every input is checked where it is read; bad input is a CaseInputsError naming the field
(`hole.y_in: ...`). The default of every field changes nothing: `from = "lco_case2"` alone
rebuilds lco_case2 (tests/test_case_builder.py checks it against the committed case).
"""

from __future__ import annotations

import json
from dataclasses import replace
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from plant_server.aeroelastic import aircraft as ac
from plant_server.aeroelastic import damage as dmg
from plant_server.aeroelastic.database import CASE_DEFS
from plant_server.aeroelastic.pipeline import ALTITUDE_RANGE_M, MACH, MACH_RANGE, Flight

STATIONS = ("tip", "outboard", "inboard")
SURFACE_NAMES = ("ail", "tef", "ilef", "olef")
RBF_CASE = "lco_rbf"


class CaseInputsError(ValueError):
    """Bad build-case input: the message starts with the field it is about."""


# Why a range is what it is, added to the schema's message for that field.
HINTS = {
    "mach": f"the aerodynamics (strip theory with Prandtl-Glauert and the calibrated shock "
            f"lag) are built for M {MACH_RANGE[0]} to {MACH_RANGE[1]}",
    "altitude_m": f"the atmosphere runs from {ALTITUDE_RANGE_M[0]:g} to "
                  f"{ALTITUDE_RANGE_M[1]:g} m",
    "stiffness_scale": "a scale of every stiffness of the structure, 0.5 to 2",
}


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class StoreInputs(_Strict):
    """One station's store: the tip body (launcher, with its missile) or the pylon's store."""

    mass_kg: float | None = Field(None, gt=0.0, le=5000.0,
                                  description="the store's mass (all parts of the tip body)")
    mass_scale: float = Field(1.0, gt=0.0, le=5.0)
    cg_shift_chord: float = Field(0.0, ge=-0.5, le=0.5,
                                  description="centre of gravity moved aft, local chords")
    inertia_scale: float = Field(1.0, gt=0.0, le=5.0)


class HoleInputs(_Strict):
    """The hole of a damage case; unset position fields keep the base case's critical hole."""

    y_in: float | None = Field(None, description="butt line of the centre, inches")
    chord_frac: float | None = Field(None, description="chordwise centre, local chords")
    dy_in: float = Field(0.0, ge=-100.0, le=100.0, description="moved outboard, inches")
    dx_in: float = Field(0.0, ge=-100.0, le=100.0, description="moved aft, inches")
    diameter_in: float = Field(20.0, gt=0.0, le=60.0)
    kind: Literal["pseudo", "actual"] = "pseudo"


class CaseInputs(_Strict):
    """Everything `hil models build-case` builds one case from (module docs)."""

    from_case: str = Field(alias="from", min_length=1)
    name: str | None = Field(None, pattern=r"^[A-Za-z0-9_.-]{1,80}$")
    mach: float = Field(MACH, ge=MACH_RANGE[0], le=MACH_RANGE[1])
    altitude_m: float = Field(0.0, ge=ALTITUDE_RANGE_M[0], le=ALTITUDE_RANGE_M[1])
    hole: HoleInputs | None = None
    stores: dict[Literal["tip", "outboard", "inboard"], StoreInputs] = Field(default_factory=dict)
    store_mass_scale: float = Field(1.0, gt=0.0, le=5.0, description="every store's mass")
    fuel_state: float = Field(1.0, ge=0.0, le=1.0)
    stiffness_scale: float = Field(1.0, ge=0.5, le=2.0)
    damping_scale: float = Field(1.0, ge=0.0, le=10.0)
    structural_sigma: float = Field(0.0, ge=0.0, le=0.2)
    seed: int = Field(0, ge=0, le=2**63 - 1)
    actuator_bandwidth_scale: float = Field(1.0, ge=0.25, le=4.0)
    surface_effectiveness: dict[Literal["ail", "tef", "ilef", "olef"], float] = Field(
        default_factory=dict)

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False,
                              populate_by_name=True)

    @field_validator("surface_effectiveness")
    @classmethod
    def _effectiveness(cls, v: dict[str, float]) -> dict[str, float]:
        for k, e in v.items():
            if not -2.0 <= e <= 2.0:
                raise ValueError(f"{k}: {e} is outside -2..2 (1 nominal, 0 no effect, "
                                 "negative reversed)")
        return v

    def canonical(self) -> dict[str, Any]:
        """Every field with its value (defaults included), JSON-ready: what the cache key and
        the provenance hold."""
        return self.model_dump(mode="json", by_alias=True)

    def canonical_json(self) -> str:
        return json.dumps(self.canonical(), sort_keys=True, separators=(",", ":"))


def parse_inputs(doc: dict[str, Any]) -> CaseInputs:
    """CaseInputs from a mapping (a TOML table, JSON, command-line flags), checked: a
    CaseInputsError names the first bad field."""
    try:
        inputs = CaseInputs.model_validate(doc)
    except ValidationError as exc:
        err = exc.errors()[0]
        field = ".".join(str(p) for p in err["loc"]) or "(inputs)"
        field = "from" if field == "from_case" else field
        hint = f" ({HINTS[field]})" if field in HINTS else ""
        raise CaseInputsError(f"{field}: {err['msg']}{hint}") from None
    check(inputs)
    return inputs


def set_dotted(doc: dict[str, Any], dotted: str, value: Any) -> None:
    """An input by its dotted name (`hole.dy_in`), as the command line and campaigns give them:
    doc[a][b][c] = value for 'a.b.c' (the tables made as needed); a ValueError if a part
    of the path is a value already."""
    parts = dotted.split(".")
    cur = doc
    for i, p in enumerate(parts[:-1]):
        nxt = cur.setdefault(p, {})
        if not isinstance(nxt, dict):
            raise ValueError(f"{'.'.join(parts[:i + 1])}: is a value, not a table")
        cur = nxt
    cur[parts[-1]] = value


# --- what the inputs mean for the structure and the flight --------------------------------------
def base_kind(name: str) -> str:
    """lco | baseline | damage | rbf of a database case name (CaseInputsError if none)."""
    if name == RBF_CASE:
        return "rbf"
    for cd in CASE_DEFS:
        if cd.name == name:
            return cd.kind
    known = ", ".join([cd.name for cd in CASE_DEFS] + [RBF_CASE])
    raise CaseInputsError(f"from: no database case {name!r} to start from (one of {known})")


def store_config(inputs: CaseInputs) -> ac.StoreConfig:
    if inputs.from_case == RBF_CASE:
        return ac.STORE_CONFIGS["lco1"]
    cd = next(c for c in CASE_DEFS if c.name == inputs.from_case)
    return ac.STORE_CONFIGS[cd.stores]


def _station_mass(cfg: ac.StoreConfig, station: str) -> float | None:
    if station == "tip":
        return sum(ac.STORES[k].mass_kg for k in cfg.tip)
    key = cfg.outboard if station == "outboard" else cfg.inboard
    return ac.STORES[key].mass_kg if key is not None else None


def dispersion(inputs: CaseInputs) -> ac.Dispersion:
    cfg = store_config(inputs)
    per: dict[str, ac.StoreDispersion] = {}
    for station in STATIONS:
        si = inputs.stores.get(station, StoreInputs())
        scale = si.mass_scale * inputs.store_mass_scale
        nominal = _station_mass(cfg, station)
        if si.mass_kg is not None and nominal is not None:   # (check: a store is there)
            scale = si.mass_kg / nominal
        per[station] = ac.StoreDispersion(mass_scale=scale, cg_shift_chord=si.cg_shift_chord,
                                          inertia_scale=si.inertia_scale)
    return ac.Dispersion(stiffness_scale=inputs.stiffness_scale,
                         damping_scale=inputs.damping_scale, fuel_state=inputs.fuel_state,
                         element_sigma=inputs.structural_sigma, seed=inputs.seed, **per)


def flight(inputs: CaseInputs) -> Flight:
    return Flight(mach=inputs.mach, altitude_m=inputs.altitude_m)


def hole(inputs: CaseInputs) -> dmg.Hole | None:
    """The hole of a damage case (the base case's critical hole moved and resized), or None."""
    if base_kind(inputs.from_case) != "damage":
        return None
    base = dmg.CRITICAL_HOLES[inputs.from_case]
    hi = inputs.hole or HoleInputs()
    y0 = hi.y_in * ac.INCH if hi.y_in is not None else base.y_m
    f0 = hi.chord_frac if hi.chord_frac is not None else base.chord_frac
    x = float(ac.leading_edge_x(y0) + f0 * ac.chord(y0)) + hi.dx_in * ac.INCH
    y = y0 + hi.dy_in * ac.INCH
    frac = (x - float(ac.leading_edge_x(y))) / float(ac.chord(y))
    return replace(base, name=f"{base.name}-moved" if (y, frac) != (base.y_m, base.chord_frac)
                   else base.name, y_m=y, chord_frac=frac, diameter_m=hi.diameter_in * ac.INCH)


def check(inputs: CaseInputs) -> None:
    """What the schema alone cannot say (CaseInputsError naming the field)."""
    kind = base_kind(inputs.from_case)
    if inputs.hole is not None and kind != "damage":
        raise CaseInputsError(f"hole: {inputs.from_case} is no damage case; a hole is built "
                              "from damage_case1, damage_case2 or damage_case3")
    h = hole(inputs)
    if h is not None:
        lo, hi = ac.SIDE_OF_BODY_Y_M, ac.SEMI_SPAN_M
        if not lo < h.y_m < hi:
            raise CaseInputsError(
                f"hole.y_in: the centre at butt line {h.y_m / ac.INCH:.1f} in is off the wing "
                f"(the exposed wing spans {lo / ac.INCH:.1f} to {hi / ac.INCH:.1f} in)")
        if not 0.0 < h.chord_frac < 1.0:
            raise CaseInputsError(
                f"hole.chord_frac: the centre at {h.chord_frac:.3f} of the local chord is off "
                "the wing (between 0, the leading edge, and 1, the trailing edge)")
    cfg = store_config(inputs)
    for station, si in inputs.stores.items():
        if _station_mass(cfg, station) is None:
            raise CaseInputsError(f"stores.{station}: {inputs.from_case} carries no "
                                  f"{station} store")
        if si.mass_kg is not None and si.mass_scale != 1.0:
            raise CaseInputsError(f"stores.{station}: give mass_kg or mass_scale, not both")
