"""Scenario files (TOML), validated with pydantic.

A scenario names the plant case and its initial state, the run's defaults (link, mode,
seed, duration), the controller's parameters, and the expectations the run is judged by.
Errors name the file, the line (where the key can be found) and the field.
"""

from __future__ import annotations

import re
import tomllib
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator


class ScenarioError(ValueError):
    """A scenario file is unreadable or invalid; the message says where and why."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class ScenarioHeader(_Strict):
    name: str
    description: str = ""
    case: str
    duration_s: float = Field(gt=0.0, le=600.0)
    seed: int = Field(default=1, ge=0)
    link: Literal["can", "mavlink"] = "can"
    mode: Literal["lockstep", "realtime"] = "lockstep"


class Initial(_Strict):
    modal_amplitude_m: list[float] = Field(default_factory=list, max_length=40)

    @field_validator("modal_amplitude_m")
    @classmethod
    def _bounded(cls, v: list[float]) -> list[float]:
        if any(abs(x) > 1.0 for x in v):
            raise ValueError("modal amplitudes above 1 m are not an initial disturbance")
        return v


class Controller(_Strict):
    engage: bool = True
    params: dict[str, float] = Field(default_factory=dict)


class Expectation(_Strict):
    kind: Literal["suppressed_within", "identified_within", "max_tip_accel_g",
                  "lco_amplitude_g", "max_surface_deg", "switch_on_within"]
    when: Literal["closed", "open", "always"] = "always"
    seconds: float | None = Field(default=None, gt=0.0)
    ratio: float = Field(default=0.1, gt=0.0, lt=1.0)
    limit: float | None = None
    low: float | None = None
    high: float | None = None


class Scenario(_Strict):
    scenario: ScenarioHeader
    initial: Initial = Field(default_factory=Initial)
    controller: Controller = Field(default_factory=Controller)
    expect: list[Expectation] = Field(default_factory=list)


def _line_of(text: str, field: str) -> int | None:
    for i, line in enumerate(text.splitlines(), start=1):
        if re.match(rf"\s*{re.escape(field)}\s*=", line) or line.strip() == f"[{field}]":
            return i
    return None


def load_scenario(path: Path) -> Scenario:
    try:
        text = path.read_text()
    except OSError as exc:
        raise ScenarioError(f"{path}: cannot read scenario: {exc.strerror}") from exc
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{path}: not valid TOML: {exc}") from exc
    try:
        return Scenario.model_validate(doc)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = ".".join(str(p) for p in err["loc"])
        leaf = next((str(p) for p in reversed(err["loc"]) if isinstance(p, str)), loc)
        line = _line_of(text, leaf)
        where = f"{path}:{line}" if line else str(path)
        raise ScenarioError(f"{where}: field '{loc}': {err['msg']}") from exc
