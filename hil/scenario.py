"""Scenario files (TOML), validated with pydantic.

A scenario names the plant case and its initial state, the run's defaults (link, mode,
seed, duration), the controller's parameters, a timeline of events at plant times, and the
expectations the run is judged by (at least one ``[[expect]]``: a scenario with none passes
whatever flies, so it is refused unless its ``[scenario]`` says ``expect_nothing = true``).
Errors name the file, the line (of the offending key,
found inside the right table: the third ``[[event]]`` for ``event[2].surface``) and the field:
``scenarios/x.toml:31: field 'event[2].surface': Input should be 'ail', 'tef', ...``.

The timeline (``[[event]]`` tables, ``t`` in plant seconds, ``kind`` one of :data:`EVENT_KINDS`):

=====================  ==================================================================
damage, store_change   ``case``: switch the plant to that case at ``t`` with the state kept
                       continuous (a database name, or a case JSON file relative to the
                       scenario). The state dimension must match the scenario's case.
impulse, doublet       ``surface``, ``amplitude_deg``, ``duration_s``: a pulse (doublet:
                       +A for the first half of ``duration_s``, -A for the second) added to
                       the controller's command at the actuator input.
gust                   Dryden vertical gust, ``intensity_m_s`` (RMS), ``scale_length_m``,
                       optional ``duration_s``. Needs a case with a gust input column
                       (``b_gust``): every flexible database case has one; ``lco_rbf``
                       (anti-symmetric half-aircraft) has none, so it is rejected there.
stick                  roll stick command ``amplitude_in`` (inches), optional ``duration_s``:
                       recorded (``pilot.stick_in``); it acts on cases with a rigid-body
                       stick input only.
sensor_dropout         ``sensor``, ``duration_s``: the sensor is flagged invalid on the wire
                       and reads 0.
noise_burst            ``sensor``, ``duration_s``, ``magnitude`` (RMS, sensor units).
bias                   ``sensor``, ``magnitude`` (sensor units), optional ``duration_s``.
actuator_stuck         ``surface``, optional ``position_deg`` (default: where it is),
                       optional ``duration_s``.
loss_of_effectiveness  ``surface``, ``factor`` in [0, 1): the actuator achieves ``factor``
                       times its input; optional ``duration_s``.
can_error_frames       ``duration_s``, ``per_sample``: CAN error frames on the bus (can link
                       only: a scenario on the mavlink link is rejected).
bus_silence            ``duration_s``: the plant sends no sensor frames; it keeps integrating
                       with the last command and does not wait for commands meanwhile.
controller_kill        the controller process is killed (SIGKILL); the plant commands the
                       surfaces to neutral and keeps flying without waiting for it.
controller_restart     the controller process is started again (``engage``: re-engage it
                       over the ground-station link once it is up, default true).
pilot_disengage,       MAV_CMD_ASE_ENGAGE 0 / 1 over the MAVLink ground-station link, sent at
pilot_engage           exactly sample ``t`` (acknowledged before that sample goes out).
=====================  ==================================================================

Durations are optional where shown (absent: to the end of the run).

``[plant] fcs = false`` switches the case's baseline flight-control law off (the rigid-body
case's roll/yaw FCS; the report's section 9.1 ASE-alone run). A ``stick`` event needs it on.
"""

from __future__ import annotations

import re
import tomllib
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    PrivateAttr,
    ValidationError,
    field_validator,
    model_validator,
)

from ase_wire import events
from ase_wire.names import DT, sample_of
from hil import controller_params
from hil.timeseries import known_columns
from plant_server.case import load_case_ref

SURFACE_NAMES: tuple[str, ...] = ("ail", "tef", "ilef", "olef")
SENSOR_NAMES: tuple[str, ...] = ("tip_accel_le", "tip_accel_te", "fus_roll", "fus_yaw")

Surface = Literal["ail", "tef", "ilef", "olef"]
Sensor = Literal["tip_accel_le", "tip_accel_te", "fus_roll", "fus_yaw"]


class ScenarioError(ValueError):
    """A scenario file is unreadable or invalid; the message says where and why."""


class _Strict(BaseModel):
    # every number finite: TOML has nan and inf, and a NaN limit would be judged (every
    # comparison with it false) instead of refused
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class ScenarioHeader(_Strict):
    # the name becomes the run's folder and its telemetry key: no "/" nor other characters
    # a path or a Zenoh key would read
    name: str = Field(pattern=r"^[A-Za-z0-9_.-]+$", min_length=1, max_length=80)
    description: str = ""
    case: str
    duration_s: float = Field(gt=0.0, le=600.0)
    seed: int = Field(default=1, ge=0)
    link: Literal["can", "mavlink"] = "can"
    mode: Literal["lockstep", "realtime"] = "lockstep"
    # A scenario without [[expect]] would pass whatever flies: it must say that it means it
    # (a recording or a demonstration flight, judged by nobody).
    expect_nothing: bool = False


class Initial(_Strict):
    """The initial disturbance, as wing-tip leading-edge displacement (m).

    critical_mode_m: of the case's critical mode (the one its friction acts on: the hump or
    flutter mode); modal_amplitude_m: of each structural mode in turn. Both may be given.
    """

    critical_mode_m: float = Field(default=0.0, ge=-1.0, le=1.0)
    modal_amplitude_m: list[float] = Field(default_factory=list, max_length=40)

    @field_validator("modal_amplitude_m")
    @classmethod
    def _bounded(cls, v: list[float]) -> list[float]:
        if any(abs(x) > 1.0 for x in v):
            raise ValueError("modal amplitudes above 1 m are not an initial disturbance")
        return v


class Plant(_Strict):
    """Plant-side settings beyond the case itself."""

    fcs: bool = Field(default=True, description="fly the case's baseline flight-control law "
                      "(the rigid-body case's roll/yaw FCS) in parallel with the ASE "
                      "controller; false: the report's section 9.1 ASE-alone run")


class Controller(_Strict):
    engage: bool = True
    params: dict[str, float] = Field(default_factory=dict, description="ase_rac --param "
                                     "NAME=VALUE, checked against hil.controller_params")
    model: str | None = Field(default=None, description="the design-table case the controller "
                              "starts from (block 4); default: the scenario's case. Needed "
                              "when the plant starts on a case the table does not hold (an "
                              "intact twin before a damage event). 'auto': block 5 picks it "
                              "at switch-on from the wing-tip signature (ctrl.case_id); the "
                              "default when the scenario's case is a case file.")


# ----------------------------------------------------------------------------- events

Duration = Annotated[float, Field(gt=0.0, le=600.0)]


class _Event(_Strict):
    t: float = Field(ge=0.0, le=600.0, description="plant time, s")


class DamageEvent(_Event):
    kind: Literal["damage"]
    case: str = Field(min_length=1)


class StoreChangeEvent(_Event):
    kind: Literal["store_change"]
    case: str = Field(min_length=1)


class ImpulseEvent(_Event):
    kind: Literal["impulse"]
    surface: Surface
    amplitude_deg: float = Field(ge=-30.0, le=30.0)
    duration_s: Duration = DT


class DoubletEvent(_Event):
    kind: Literal["doublet"]
    surface: Surface
    amplitude_deg: float = Field(ge=-30.0, le=30.0)
    duration_s: Duration = Field(description="whole doublet: +A for half, -A for half")

    @field_validator("duration_s")
    @classmethod
    def _two_samples(cls, v: float) -> float:
        if v < 2 * DT - 1e-9:
            raise ValueError(f"a doublet needs at least two samples ({2 * DT:g} s)")
        return v


class GustEvent(_Event):
    kind: Literal["gust"]
    model: Literal["dryden"] = "dryden"
    intensity_m_s: float = Field(gt=0.0, le=30.0, description="RMS vertical gust velocity")
    scale_length_m: float = Field(default=533.4, gt=0.0, le=5000.0)
    duration_s: Duration | None = None


class StickEvent(_Event):
    kind: Literal["stick"]
    amplitude_in: float = Field(ge=-5.0, le=5.0, description="roll stick, inches")
    duration_s: Duration | None = None


class SensorDropoutEvent(_Event):
    kind: Literal["sensor_dropout"]
    sensor: Sensor
    duration_s: Duration


class NoiseBurstEvent(_Event):
    kind: Literal["noise_burst"]
    sensor: Sensor
    duration_s: Duration
    magnitude: float = Field(gt=0.0, le=30.0, description="RMS, sensor units (g or deg)")


class BiasEvent(_Event):
    kind: Literal["bias"]
    sensor: Sensor
    magnitude: float = Field(ge=-30.0, le=30.0, description="sensor units (g or deg)")
    duration_s: Duration | None = None


class ActuatorStuckEvent(_Event):
    kind: Literal["actuator_stuck"]
    surface: Surface
    position_deg: float | None = Field(default=None, ge=-30.0, le=30.0)
    duration_s: Duration | None = None


class LossOfEffectivenessEvent(_Event):
    kind: Literal["loss_of_effectiveness"]
    surface: Surface
    factor: float = Field(ge=0.0, lt=1.0, description="fraction of the input achieved")
    duration_s: Duration | None = None


class CanErrorFramesEvent(_Event):
    kind: Literal["can_error_frames"]
    duration_s: Duration
    per_sample: int = Field(default=1, ge=1, le=8)


class BusSilenceEvent(_Event):
    kind: Literal["bus_silence"]
    duration_s: Duration


class ControllerKillEvent(_Event):
    kind: Literal["controller_kill"]


class ControllerRestartEvent(_Event):
    kind: Literal["controller_restart"]
    engage: bool = True


class PilotDisengageEvent(_Event):
    kind: Literal["pilot_disengage"]


class PilotEngageEvent(_Event):
    kind: Literal["pilot_engage"]


Event = Annotated[
    DamageEvent | StoreChangeEvent | ImpulseEvent | DoubletEvent | GustEvent | StickEvent
    | SensorDropoutEvent | NoiseBurstEvent | BiasEvent | ActuatorStuckEvent
    | LossOfEffectivenessEvent | CanErrorFramesEvent | BusSilenceEvent | ControllerKillEvent
    | ControllerRestartEvent | PilotDisengageEvent | PilotEngageEvent,
    Field(discriminator="kind"),
]

EVENT_KINDS = events.EVENT_KINDS
CONTROLLER_EVENT_KINDS = events.CONTROLLER_KINDS
"""Events acting on the controller (skipped in the open-loop reference run)."""
CAN_ONLY_EVENT_KINDS = events.CAN_ONLY_KINDS


def event_sample(t: float) -> int:
    """Sample index k at which an event at plant time t acts (the first k with k*dt >= t)."""
    return sample_of(t)


def duration_samples(duration_s: float) -> int:
    return max(1, round(duration_s / DT))


# ----------------------------------------------------------------------------- expectations

ExpectKind = Literal["suppressed_within", "identified_within", "max_tip_accel_g",
                     "lco_amplitude_g", "max_surface_deg", "max_surface_rate_deg_s",
                     "switch_on_within", "rigid_body_match", "signal"]

_NEEDS: dict[str, tuple[str, ...]] = {
    "suppressed_within": ("seconds",), "identified_within": ("seconds",),
    "switch_on_within": ("seconds",), "max_tip_accel_g": ("limit",),
    "max_surface_deg": ("limit",), "max_surface_rate_deg_s": ("limit",),
    "rigid_body_match": ("signal", "limit"), "signal": ("signal",),
}


class Expectation(_Strict):
    kind: ExpectKind
    when: Literal["closed", "open", "always"] = "always"
    seconds: float | None = Field(default=None, gt=0.0)
    ratio: float = Field(default=0.1, gt=0.0, lt=1.0)
    limit: float | None = None
    low: float | None = None
    high: float | None = None
    after: str = Field(default="switch_on", description="suppressed/identified_within: "
                       "'switch_on', the kind of a timeline event, or '<kind>_end' (the end "
                       "of an event with a duration)")
    surface: Surface | None = Field(default=None, description="max_surface_*: one surface")
    signal: str | None = Field(default=None, description="a time-series column")
    reference: str = Field(default="open_loop", description="rigid_body_match: 'open_loop' "
                           "(the same column of the open-loop reference run), 'rbf_baseline' "
                           "(the baseline rigid-body flight without the flexible states, "
                           "report Figure 9.6: hil.rbf_baseline) or a column")
    stat: Literal["max", "min", "max_abs", "mean", "rms", "span", "final"] = "max"
    from_s: float | None = Field(default=None, ge=0.0, description="window start (plant s) "
                                 "of max_*, signal and rigid_body_match")
    to_s: float | None = Field(default=None, gt=0.0, description="window end (plant s); for "
                               "suppressed_within after switch_on: the envelope stays below "
                               "until to_s instead of to the end of the record")

    @model_validator(mode="after")
    def _complete(self) -> Expectation:
        missing = [f for f in _NEEDS.get(self.kind, ()) if getattr(self, f) is None]
        if missing:
            raise ValueError(f"'{self.kind}' needs {' and '.join(repr(m) for m in missing)}")
        if self.kind in ("lco_amplitude_g", "signal") and self.low is None and self.high is None:
            raise ValueError(f"'{self.kind}' needs 'low' or 'high'")
        if self.from_s is not None and self.to_s is not None and self.to_s <= self.from_s:
            raise ValueError("'to_s' must be after 'from_s'")
        return self


class Scenario(_Strict):
    scenario: ScenarioHeader
    initial: Initial = Field(default_factory=Initial)
    plant: Plant = Field(default_factory=Plant)
    controller: Controller = Field(default_factory=Controller)
    event: list[Event] = Field(default_factory=list, max_length=200)
    expect: list[Expectation] = Field(default_factory=list)

    _path: Path | None = PrivateAttr(default=None)
    _text: str = PrivateAttr(default="")

    @property
    def path(self) -> Path | None:
        return self._path

    @property
    def base_dir(self) -> Path:
        return self._path.parent if self._path is not None else Path.cwd()

    @property
    def controller_model(self) -> str:
        """The design case the controller starts from: ``[controller] model``, else the
        scenario's case; a case file is in no design table, so block 5 picks (``auto``)."""
        if self.controller.model is not None:
            return self.controller.model
        return "auto" if self.scenario.case.endswith(".json") else self.scenario.case

    def timeline(self) -> list[Any]:
        """The events ordered by plant time (stable for equal times)."""
        return sorted(self.event, key=lambda e: e.t)

    def case_ref(self, ref: str) -> str:
        """A case reference (the scenario's own or a damage/store event's) resolved for the
        checker and the plant alike: a name, or an absolute path (a relative one is taken
        from the scenario file's folder)."""
        return resolve_case_ref(ref, self.base_dir)

    def plant_events(self) -> list[dict[str, Any]]:
        """The timeline as the plant server's config wants it (case files resolved)."""
        out = []
        for i, ev in enumerate(self.event):
            d = ev.model_dump()
            d["index"] = i
            if "case" in d:
                d["case"] = self.case_ref(d["case"])
            out.append(d)
        return sorted(out, key=lambda d: (d["t"], d["index"]))

    def check_link(self, link: str) -> None:
        """Raise ScenarioError if an event cannot run on `link` (e.g. CAN error frames)."""
        if link == "can":
            return
        for i, ev in enumerate(self.event):
            if ev.kind in CAN_ONLY_EVENT_KINDS:
                raise ScenarioError(_format(self._path, self._text, ("event", i, "kind"),
                                            f"'{ev.kind}' needs the can link; this run uses "
                                            f"--link {link}"))


# ----------------------------------------------------------------------------- locating

_HEADER_RE = re.compile(r"^\s*(\[\[?)\s*([A-Za-z0-9_.\-]+)\s*\]\]?\s*(#.*)?$")


def _sections(text: str) -> list[tuple[str, int | None, int, int]]:
    """(table name, array index or None, first line, last line) of each table, 1-based."""
    lines = text.splitlines()
    heads: list[tuple[str, int | None, int]] = []
    counts: dict[str, int] = {}
    for i, line in enumerate(lines, start=1):
        m = _HEADER_RE.match(line)
        if not m:
            continue
        name = m.group(2)
        if m.group(1) == "[[":
            n = counts.get(name, 0)
            counts[name] = n + 1
            heads.append((name, n, i))
        else:
            heads.append((name, None, i))
    out: list[tuple[str, int | None, int, int]] = []
    for j, (name, idx, start) in enumerate(heads):
        end = heads[j + 1][2] - 1 if j + 1 < len(heads) else len(lines)
        out.append((name, idx, start, end))
    return out


def _key_line(lines: list[str], key: str, start: int, end: int) -> int | None:
    pat = re.compile(rf"^\s*{re.escape(key)}\s*=")
    inline = re.compile(rf"[{{,]\s*{re.escape(key)}\s*=")
    for i in range(start, end + 1):
        if pat.match(lines[i - 1]):
            return i
    for i in range(start, end + 1):
        if inline.search(lines[i - 1]):
            return i
    return None


def locate(text: str, loc: Sequence[str | int]) -> int | None:
    """Line (1-based) of the value at pydantic location `loc` in the TOML text, if found."""
    if not loc:
        return None
    lines = text.splitlines()
    top = str(loc[0])
    rest = list(loc[1:])
    idx = rest.pop(0) if rest and isinstance(rest[0], int) else None
    keys = [str(p) for p in rest if isinstance(p, str)]
    for name, sidx, start, end in _sections(text):
        if name != top or (idx is not None and sidx != idx):
            continue
        if idx is None and sidx is not None:
            continue
        for key in reversed(keys):
            line = _key_line(lines, key, start, end)
            if line is not None:
                return line
        return start
    # a top-level key, an inline table or an unknown table: first match anywhere
    for key in reversed([top, *keys]):
        line = _key_line(lines, key, 1, len(lines))
        if line is not None:
            return line
    return None


def _loc_text(loc: Sequence[str | int]) -> str:
    parts: list[str] = []
    for p in loc:
        if isinstance(p, int):
            parts.append(f"[{p}]")
        else:
            parts.append(("." if parts else "") + p)
    return "".join(parts)


def _clean_loc(loc: Sequence[str | int]) -> tuple[str | int, ...]:
    """Drop pydantic's discriminator tag (event, 2, 'impulse', 'surface' -> event, 2, surface)."""
    out = list(loc)
    if len(out) >= 3 and out[0] == "event" and isinstance(out[1], int) and out[2] in EVENT_KINDS:
        del out[2]
    return tuple(out)


def _format(path: Path | None, text: str, loc: Sequence[str | int], msg: str) -> str:
    name = str(path) if path is not None else "<scenario>"
    line = locate(text, loc) if text else None
    where = f"{name}:{line}" if line else name
    return f"{where}: field '{_loc_text(loc)}': {msg}"


def _first_error(exc: ValidationError) -> tuple[tuple[str | int, ...], str]:
    err = exc.errors()[0]
    loc = _clean_loc(err["loc"])
    msg = str(err["msg"])
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, "):]
    return loc, msg


# ----------------------------------------------------------------------------- semantics

def resolve_case_ref(ref: str, base_dir: Path) -> str:
    """A case name stays a name; ``something.json`` becomes an absolute path."""
    if ref.endswith(".json"):
        p = Path(ref)
        return str(p if p.is_absolute() else (base_dir / p).resolve())
    return ref


def _semantic_problems(scn: Scenario) -> Iterable[tuple[tuple[str | int, ...], str]]:
    hdr = scn.scenario
    cases: dict[str, Any] = {}

    def case(ref: str) -> Any:
        if ref not in cases:
            cases[ref] = load_case_ref(ref)
        return cases[ref]

    try:
        base = case(scn.case_ref(hdr.case))    # a case file: from the scenario's folder
    except (OSError, ValueError, KeyError) as exc:
        yield ("scenario", "case"), str(exc).strip('"')
        return
    yield from _initial_problems(scn.initial, base)
    for name, why in controller_params.problems(scn.controller.params):
        yield ("controller", "params", name), why     # ase_rac would refuse it at start
    down = False
    kinds_seen: set[str] = set()
    for i, ev in sorted(enumerate(scn.event), key=lambda p: p[1].t):
        if ev.t >= hdr.duration_s:
            yield ("event", i, "t"), (f"t = {ev.t:g} s is not inside the run "
                                      f"(duration_s = {hdr.duration_s:g} s)")
        kinds_seen.add(ev.kind)
        if getattr(ev, "duration_s", None) is not None:
            kinds_seen.add(f"{ev.kind}_end")
        if ev.kind in ("damage", "store_change"):
            try:
                target = case(scn.case_ref(ev.case))
            except (OSError, ValueError, KeyError) as exc:
                yield ("event", i, "case"), str(exc).strip('"')
                continue
            if target.n_states != base.n_states:
                yield ("event", i, "case"), (
                    f"case {target.name!r} has {target.n_states} states, the scenario's case "
                    f"{base.name!r} has {base.n_states}: a mid-run switch keeps the state, "
                    "so the dimensions must match")
        elif ev.kind == "gust":
            if getattr(base, "b_gust", None) is None:
                yield ("event", i, "kind"), (
                    f"gust: case {base.name!r} has no gust input column (b_gust); Dryden gusts "
                    "need a case built with one (every flexible database case; see "
                    "docs/model.md)")
        elif ev.kind == "stick":
            if getattr(base, "fcs_k", None) is None:
                yield ("event", i, "kind"), (
                    f"stick: the pilot's stick acts through the baseline flight-control law, "
                    f"and case {base.name!r} has none (only the rigid-body case does)")
            elif not scn.plant.fcs:
                yield ("event", i, "kind"), ("stick: the pilot's stick acts through the "
                                             "baseline flight-control law, which [plant] fcs = "
                                             "false switches off")
        elif ev.kind in CAN_ONLY_EVENT_KINDS and hdr.link != "can":
            yield ("event", i, "kind"), (f"'{ev.kind}' needs the can link; this scenario's "
                                         f"link is {hdr.link!r}")
        elif ev.kind == "controller_kill":
            if down:
                yield ("event", i, "kind"), "controller_kill: the controller is already killed"
            down = True
        elif ev.kind == "controller_restart":
            if not down:
                yield ("event", i, "kind"), ("controller_restart without an earlier "
                                             "controller_kill")
            down = False
    if not scn.expect and not hdr.expect_nothing:
        yield ("expect",), ("no [[expect]]: a scenario without expectations passes whatever "
                            "flies; add one, or say so with expect_nothing = true in "
                            "[scenario]")
    elif scn.expect and hdr.expect_nothing:
        yield ("scenario", "expect_nothing"), (f"expect_nothing = true, but the scenario has "
                                               f"{len(scn.expect)} [[expect]]")
    for i, e in enumerate(scn.expect):
        if e.kind in ("suppressed_within", "identified_within") and e.after != "switch_on" \
                and e.after not in kinds_seen:
            yield ("expect", i, "after"), (f"'{e.after}' is neither 'switch_on' nor the kind of "
                                           "an event of this scenario (or '<kind>_end' of one "
                                           "with a duration)")
        if e.signal is not None and e.signal not in known_columns():
            yield ("expect", i, "signal"), (f"no column {e.signal!r} in the time series (see "
                                            "hil.timeseries.known_columns())")
        if e.kind == "rigid_body_match" and e.reference == "rbf_baseline":
            if getattr(base, "fcs_k", None) is None:
                yield ("expect", i, "reference"), (
                    f"rbf_baseline: case {base.name!r} has no rigid-body states and baseline FCS")
            elif e.signal not in ("y.fus_roll", "y.fus_yaw"):
                yield ("expect", i, "signal"), ("rbf_baseline has the fuselage attitudes only: "
                                                "'y.fus_roll' or 'y.fus_yaw'")
        elif e.kind == "rigid_body_match" and e.reference != "open_loop" \
                and e.reference not in known_columns():
            yield ("expect", i, "reference"), (f"'{e.reference}' is neither 'open_loop', "
                                               "'rbf_baseline' nor a column of the time series")


def _initial_problems(init: Initial, case: Any) -> Iterable[tuple[tuple[str | int, ...], str]]:
    """The initial disturbance must fit the case and make a finite modal state: the plant
    would fly a NaN or infinite state with its sensors marked valid."""
    amps = init.modal_amplitude_m
    if len(amps) > case.n_modes:
        yield ("initial", "modal_amplitude_m"), (f"{len(amps)} amplitudes, case {case.name!r} "
                                                 f"has {case.n_modes} modes")
        return
    with np.errstate(over="ignore", invalid="ignore"):
        eta = np.asarray(amps, dtype=float) / case.mode_tip_m[:len(amps)]
    for i in np.flatnonzero(~np.isfinite(eta)):
        yield ("initial", "modal_amplitude_m", int(i)), (
            f"{amps[i]:g} m of wing-tip displacement is not a finite modal state: case "
            f"{case.name!r} moves the tip by {case.mode_tip_m[i]:g} m per unit of mode {i}")


def _check(scn: Scenario) -> None:
    for loc, msg in _semantic_problems(scn):
        raise ScenarioError(_format(scn._path, scn._text, loc, msg))


def parse_scenario(doc: Mapping[str, Any], text: str = "", path: Path | None = None) -> Scenario:
    """Validate a scenario document (as from TOML); errors as ``file:line: field 'x': msg``."""
    try:
        scn = Scenario.model_validate(doc)
    except ValidationError as exc:
        loc, msg = _first_error(exc)
        raise ScenarioError(_format(path, text, loc, msg)) from exc
    scn._path = path
    scn._text = text
    _check(scn)
    return scn


def load_scenario(path: Path) -> Scenario:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ScenarioError(f"{path}: cannot read scenario: {exc.strerror}") from exc
    except UnicodeDecodeError as exc:
        line = path.read_bytes()[:exc.start].count(b"\n") + 1
        raise ScenarioError(f"{path}:{line}: not UTF-8 text (byte 0x{exc.object[exc.start]:02x} "
                            f"at offset {exc.start}); a scenario file is UTF-8 TOML") from None
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{path}: not valid TOML: {exc}") from exc
    except RecursionError:            # tomllib recurses per nesting level
        raise ScenarioError(f"{path}: not valid TOML: arrays or tables nested too "
                            "deeply") from None
    return parse_scenario(doc, text, path)


SCENARIO_DIR = Path(__file__).resolve().parents[1] / "scenarios"


def case_start_m(case_name: str) -> float:
    """The initial critical-mode wing-tip displacement (m) of a report case's own scenario
    (scenarios/<case>.toml): where the offline studies (tests, bench) start that case."""
    return float(load_scenario(SCENARIO_DIR / f"{case_name}.toml").initial.critical_mode_m)


def with_overrides(scn: Scenario, *, duration_s: float | None = None, seed: int | None = None,
                   params: Mapping[str, float] | None = None,
                   events: Sequence[Mapping[str, Any]] | None = None,
                   engage: bool | None = None, case: str | None = None) -> Scenario:
    """A copy of `scn` with run overrides applied and validated like the file itself.

    ``params`` are merged over the scenario's controller parameters (by parameter, in any
    case: ``OSC_G`` replaces the file's ``osc_g``); ``events`` are appended
    to its timeline; ``case`` flies another plant (a database name, or a case file: a relative
    path is taken from the working directory), the controller still told the scenario's
    case (``Scenario.controller_model``, when the scenario names none). An invalid override names
    ``<overrides>`` and the field (``event[3].surface`` counts the file's events first).
    """
    doc = scn.model_dump(exclude_none=True)
    if duration_s is not None:
        doc["scenario"]["duration_s"] = duration_s
    if seed is not None:
        doc["scenario"]["seed"] = seed
    if params:
        # an override replaces the scenario's value of that parameter however either is
        # written (osc_g, OSC_G, an alias): names are matched in any case
        def target(name: str) -> str:
            p = controller_params.lookup(name)
            return p.name if p is not None else controller_params.canonical(name)

        over = {target(n) for n in params}
        base = {n: v for n, v in doc["controller"].get("params", {}).items()
                if target(n) not in over}
        doc["controller"]["params"] = {**base, **params}
    if engage is not None:
        doc["controller"]["engage"] = engage
    if case is not None:
        # The controller keeps the design it was told (the scenario's own case) unless the
        # scenario names one: a dispersed wing is not in its design table.
        if doc["controller"].get("model") is None:
            doc["controller"]["model"] = scn.controller_model
        doc["scenario"]["case"] = resolve_case_ref(case, Path.cwd())
    if events:
        doc["event"] = [*doc.get("event", []), *[dict(e) for e in events]]
    try:
        new = Scenario.model_validate(doc)
    except ValidationError as exc:
        loc, msg = _first_error(exc)
        raise ScenarioError(f"{scn._path or '<scenario>'} <overrides>: field "
                            f"'{_loc_text(loc)}': {msg}") from exc
    new._path = scn._path
    new._text = scn._text
    n_file = len(scn.event)
    for loc, msg in _semantic_problems(new):
        if loc[0] == "event" and isinstance(loc[1], int) and loc[1] >= n_file:
            raise ScenarioError(f"{scn._path or '<scenario>'} <overrides>: field "
                                f"'{_loc_text(loc)}': {msg}")
        raise ScenarioError(_format(new._path, new._text, loc, msg) + " (with the run's "
                            "overrides)")
    return new


__all__ = ["CAN_ONLY_EVENT_KINDS", "CONTROLLER_EVENT_KINDS", "EVENT_KINDS", "Event",
           "Expectation", "Scenario", "ScenarioError", "duration_samples", "event_sample",
           "load_scenario", "locate", "parse_scenario", "resolve_case_ref", "with_overrides"]
