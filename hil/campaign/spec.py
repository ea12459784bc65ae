"""A campaign file (TOML): which scenarios, which dispersed wings, how many runs.

    [campaign]
    name = "dispersed_wings"
    seed = 2026                 # the dispersions' draws (the same file and seed: the same runs)
    link = "mavlink"            # every run's link (default mavlink; can needs native vcan)
    mode = "lockstep"
    reference = true            # fly the open-loop reference too (open vs closed-loop peak)
    timeout_s = 300             # per run: building its case and both flights
    retries = 1                 # a rig failure (not an expectation failure) is flown again

    [[group]]
    scenarios = ["../lco_case1.toml", "../lco_case2.toml"]   # relative to this file
    runs = 10                   # draws per scenario (and per grid point)
    seeds = [1, 2]              # the scenarios' noise seeds, cycled over the draws
                                # (default: the scenario's seed + the draw's index)
    [group.dispersions]         # build-case inputs by dotted name (docs/campaigns.md)
    stiffness_scale = { uniform = [0.9, 1.1] }
    "surface_effectiveness.ail" = { uniform = [0.6, 1.2] }
    damping_scale = { choice = [0.5, 1.0, 2.0] }
    store_mass_scale = { normal = [1.0, 0.05], clip = [0.85, 1.15] }
    mach = [0.88, 0.9]          # a fixed list: a grid axis (every value, for every draw)
    fuel_state = { grid = [0.0, 1.0, 3] }     # 3 evenly spaced values: a grid axis
    "hole.offset_in" = { disc = 25.0 }         # damage cases: within 25 in of the base hole

A dispersion of a field the base case does not have (a hole on an LCO case, a store on a
station that carries none) is not applied to that scenario's runs (and says so in the row's
`not_applied` column). Every run's inputs follow from (seed, group, scenario, draw) alone, so
a resumed or reordered campaign draws the same wings.
"""

from __future__ import annotations

import itertools
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from hil.scenario import ScenarioError, load_scenario
from plant_server.aeroelastic import dispersion as dsp


class CampaignError(ValueError):
    """A campaign file that cannot run (bad TOML, a bad field, a scenario that fails)."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class Distribution(_Strict):
    """One of: uniform [lo, hi], normal [mean, std] (with an optional clip [lo, hi]), choice
    [values], grid [lo, hi, n] (a grid axis), disc R (a point within R of the origin, for
    hole.offset_in)."""

    uniform: tuple[float, float] | None = None
    normal: tuple[float, float] | None = None
    clip: tuple[float, float] | None = None
    choice: list[float] | None = None
    grid: tuple[float, float, int] | None = None
    disc: float | None = Field(None, gt=0.0)

    @model_validator(mode="after")
    def _one(self) -> Distribution:
        kinds = [k for k in ("uniform", "normal", "choice", "grid", "disc")
                 if getattr(self, k) is not None]
        if len(kinds) != 1:
            raise ValueError("give exactly one of uniform, normal, choice, grid, disc")
        if self.clip is not None and self.normal is None:
            raise ValueError("clip goes with normal")
        if self.uniform is not None and self.uniform[0] > self.uniform[1]:
            raise ValueError("uniform: [low, high] with low <= high")
        if self.normal is not None and self.normal[1] < 0:
            raise ValueError("normal: [mean, std] with std >= 0")
        if self.choice is not None and not self.choice:
            raise ValueError("choice: at least one value")
        if self.grid is not None and self.grid[2] < 1:
            raise ValueError("grid: [low, high, n] with n >= 1")
        return self

    @property
    def kind(self) -> str:
        return next(k for k in ("uniform", "normal", "choice", "grid", "disc")
                    if getattr(self, k) is not None)


class Group(_Strict):
    scenarios: list[str] = Field(min_length=1)
    runs: int = Field(1, ge=1, le=100000)
    seeds: list[int] | None = None
    dispersions: dict[str, list[float] | Distribution] = Field(default_factory=dict)


class Header(_Strict):
    name: str = Field(pattern=r"^[A-Za-z0-9_.-]{1,80}$")
    description: str = ""
    seed: int = Field(0, ge=0)
    link: Literal["can", "mavlink"] = "mavlink"
    mode: Literal["lockstep", "realtime"] = "lockstep"
    reference: bool = True
    timeout_s: float = Field(300.0, gt=0.0, le=86400.0)
    retries: int = Field(1, ge=0, le=5)


class CampaignFile(_Strict):
    campaign: Header
    group: list[Group] = Field(min_length=1)


@dataclass(frozen=True)
class RunSpec:
    """One run of the campaign: a scenario flown on one dispersed wing."""

    run_id: str
    group: int
    scenario: str                  # absolute path of the scenario file
    scenario_name: str
    base_case: str                 # the database case the wing starts from
    draw: int
    seed: int                      # the scenario's noise seed for this run
    inputs: dict[str, Any]         # build-case inputs (dispersion.CaseInputs, by alias)
    dispersed: dict[str, float]    # the dispersed values by dotted name (the table's columns)
    not_applied: tuple[str, ...] = ()


@dataclass
class Campaign:
    path: Path
    header: Header
    runs: list[RunSpec] = field(default_factory=list)
    dispersion_names: list[str] = field(default_factory=list)


def _error(path: Path, exc: ValidationError) -> CampaignError:
    err = exc.errors()[0]
    loc = ".".join(str(p) for p in err["loc"])
    return CampaignError(f"{path}: field '{loc}': {err['msg']}")


def _applies(name: str, kind: str, inputs_cfg: Any) -> bool:
    """Whether a dispersion named `name` means anything for a base case of this kind."""
    head = name.split(".")[0]
    if head == "hole":
        return kind == "damage"
    if head == "stores":
        station = name.split(".")[1] if "." in name else ""
        cfg = inputs_cfg
        if station == "tip":
            return True
        return (cfg.outboard if station == "outboard" else cfg.inboard) is not None
    return True


def _draw(dist: Distribution, rng: np.random.Generator) -> float | tuple[float, float]:
    if dist.uniform is not None:
        return float(rng.uniform(*dist.uniform))
    if dist.normal is not None:
        v = float(rng.normal(*dist.normal))
        return float(np.clip(v, *dist.clip)) if dist.clip is not None else v
    if dist.choice is not None:
        return float(dist.choice[int(rng.integers(len(dist.choice)))])
    if dist.disc is not None:            # uniform over the disc's area
        r = dist.disc * math.sqrt(float(rng.uniform()))
        a = float(rng.uniform(0.0, 2 * math.pi))
        return (r * math.cos(a), r * math.sin(a))
    raise ValueError(f"a {dist.kind} is a grid axis, not a draw")


def _hole_on_wing(dist: Distribution, inputs: dict[str, Any], rng: np.random.Generator
                  ) -> tuple[float, float]:
    """An offset drawn in the disc, drawn again while the hole's centre would be off the wing
    (a disc around a hole near the leading edge reaches past it): its own random stream, so
    the other dispersions' draws do not depend on how often it redraws."""
    for _ in range(1000):
        dy, dx = (_round(x) for x in _draw(dist, rng))  # type: ignore[union-attr]
        trial = {**inputs, "hole": {**inputs.get("hole", {}), "dy_in": dy, "dx_in": dx}}
        try:
            dsp.parse_inputs(trial)
        except dsp.CaseInputsError as exc:
            if str(exc).startswith(("hole.y_in", "hole.chord_frac")):
                continue
            raise
        return dy, dx
    raise CampaignError("hole.offset_in: no offset in the disc puts the hole on the wing")


def _grid_values(spec: list[float] | Distribution) -> list[float] | None:
    if isinstance(spec, list):
        return [float(v) for v in spec]
    if spec.grid is not None:
        lo, hi, n = spec.grid
        return [float(v) for v in np.linspace(lo, hi, n)]
    return None


def _round(v: float) -> float:
    # 6 significant digits: the inputs (and so the cache keys) of a draw are the same on any
    # machine, and no dispersion needs more
    return float(f"{v:.6g}")


def load_campaign(path: Path) -> Campaign:
    """Read, check and expand a campaign file into its runs (CampaignError on bad input)."""
    try:
        text = path.read_text(encoding="utf-8")
        doc = tomllib.loads(text)
    except (OSError, UnicodeDecodeError) as exc:
        raise CampaignError(f"{path}: {exc}") from None
    except tomllib.TOMLDecodeError as exc:
        raise CampaignError(f"{path}: not valid TOML: {exc}") from None
    try:
        cf = CampaignFile.model_validate(doc)
    except ValidationError as exc:
        raise _error(path, exc) from None
    camp = Campaign(path=path.resolve(), header=cf.campaign)
    names: list[str] = []
    for gi, grp in enumerate(cf.group):
        for name in grp.dispersions:
            if name == "hole.offset_in":
                if not (isinstance(grp.dispersions[name], Distribution)
                        and grp.dispersions[name].disc is not None):  # type: ignore[union-attr]
                    raise CampaignError(f"{path}: group[{gi}].dispersions.'hole.offset_in': "
                                        "a disc (e.g. {{ disc = 25.0 }})")
            else:
                spec = grp.dispersions[name]
                if isinstance(spec, Distribution) and spec.disc is not None:
                    raise CampaignError(f"{path}: group[{gi}].dispersions.'{name}': disc is "
                                        "for hole.offset_in only")
                # the name must be a build-case input: checked on a probe
                probe: dict[str, Any] = {"from": "damage_case1"}
                if name.startswith("stores."):
                    probe = {"from": "lco_case2"}
                dsp.set_dotted(probe, name, 1.0)
                try:
                    dsp.CaseInputs.model_validate(probe)
                except ValidationError as exc:
                    # only an unknown name is refused here; the values are checked per draw
                    unknown = [e for e in exc.errors() if e["type"] in (
                        "extra_forbidden", "literal_error", "model_type", "dict_type")]
                    if unknown:
                        raise CampaignError(f"{path}: group[{gi}].dispersions.'{name}': not a "
                                            f"build-case input ({unknown[0]['msg']})") from None
            if name not in names:
                names.append(name)
        camp.runs.extend(_expand(path, gi, grp, camp.header.seed))
    camp.dispersion_names = names
    ids = [r.run_id for r in camp.runs]
    if len(set(ids)) != len(ids):
        raise CampaignError(f"{path}: a scenario appears twice in one group")
    return camp


def _expand(path: Path, gi: int, grp: Group, seed: int) -> list[RunSpec]:
    out: list[RunSpec] = []
    axes = {n: v for n, s in grp.dispersions.items() if (v := _grid_values(s)) is not None}
    draws = {n: s for n, s in grp.dispersions.items()
             if n not in axes and isinstance(s, Distribution)}
    points = [dict(zip(axes, combo, strict=True))
              for combo in itertools.product(*axes.values())] if axes else [{}]
    for si, rel in enumerate(grp.scenarios):
        spath = (path.parent / rel).resolve()
        try:
            scn = load_scenario(spath)
        except ScenarioError as exc:
            raise CampaignError(f"{path}: group[{gi}].scenarios[{si}]: {exc}") from None
        base = scn.scenario.case
        try:
            kind = dsp.base_kind(base)
        except dsp.CaseInputsError:
            raise CampaignError(f"{path}: group[{gi}].scenarios[{si}]: {spath.name} flies "
                                f"{base!r}, not a database case a wing can be built from"
                                ) from None
        cfg = dsp.store_config(dsp.CaseInputs.model_validate({"from": base}))
        n = 0
        for pi, point in enumerate(points):
            for d in range(grp.runs):
                rng = np.random.default_rng([seed, gi, si, pi, d])
                inputs: dict[str, Any] = {"from": base}
                dispersed: dict[str, float] = {}
                skipped: list[str] = []
                values: dict[str, Any] = dict(point)
                for name, dist in draws.items():
                    if name != "hole.offset_in":
                        values[name] = _draw(dist, rng)    # drawn for every run: same stream
                for name, v in values.items():
                    if not _applies(name, kind, cfg):
                        skipped.append(name)
                        continue
                    val = _round(float(v))
                    dsp.set_dotted(inputs, name, val)
                    dispersed[name] = val
                if "hole.offset_in" in draws:
                    if kind == "damage":
                        dy, dx = _hole_on_wing(draws["hole.offset_in"], inputs,
                                               np.random.default_rng([seed, gi, si, pi, d, 1]))
                        dsp.set_dotted(inputs, "hole.dy_in", dy)
                        dsp.set_dotted(inputs, "hole.dx_in", dx)
                        dispersed["hole.dy_in"], dispersed["hole.dx_in"] = dy, dx
                    else:
                        skipped.append("hole.offset_in")
                try:
                    dsp.parse_inputs(inputs)
                except dsp.CaseInputsError as exc:
                    raise CampaignError(f"{path}: group[{gi}] {spath.stem} draw {n}: the "
                                        f"wing's inputs are refused: {exc}") from None
                run_seed = (grp.seeds[n % len(grp.seeds)] if grp.seeds
                            else scn.scenario.seed + n)
                out.append(RunSpec(run_id=f"g{gi}-{spath.stem}-{n:04d}", group=gi,
                                   scenario=str(spath), scenario_name=scn.scenario.name,
                                   base_case=base, draw=n, seed=run_seed, inputs=inputs,
                                   dispersed=dispersed, not_applied=tuple(skipped)))
                n += 1
    return out
