"""The one registry of timeline event kinds, for the scenario checker and the plant.

A scenario's ``[[event]]`` names a kind; the rig's schema (hil/scenario.py) checks its fields
and the plant server (plant_server/server.py) acts on it. Both read what a kind is from
here, so a kind cannot be known to one side and not the other (tests/test_events.py checks
that the schema has a model for every kind).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

Acts = Literal["plant", "sensor", "actuator", "link", "controller"]


@dataclass(frozen=True)
class EventKind:
    name: str
    acts_on: Acts
    """plant: the aircraft model or its environment; sensor: a sensor signal before the
    wire; actuator: a surface's input or actuator; link: the bus; controller: the
    controller process or its ground-station commands (skipped in the open-loop run)."""
    interval: bool
    """It lasts (``duration_s``, or to the end of the run) and ends with ``<kind>_end``."""
    can_only: bool = False
    """Only the can link has it (error frames)."""


EVENTS: dict[str, EventKind] = {e.name: e for e in (
    EventKind("damage", "plant", False),
    EventKind("store_change", "plant", False),
    EventKind("gust", "plant", True),
    EventKind("stick", "plant", True),
    EventKind("impulse", "actuator", True),
    EventKind("doublet", "actuator", True),
    EventKind("actuator_stuck", "actuator", True),
    EventKind("loss_of_effectiveness", "actuator", True),
    EventKind("sensor_dropout", "sensor", True),
    EventKind("noise_burst", "sensor", True),
    EventKind("bias", "sensor", True),
    EventKind("can_error_frames", "link", True, can_only=True),
    EventKind("bus_silence", "link", True),
    EventKind("controller_kill", "controller", False),
    EventKind("controller_restart", "controller", False),
    EventKind("pilot_disengage", "controller", False),
    EventKind("pilot_engage", "controller", False),
)}

EVENT_KINDS: tuple[str, ...] = tuple(EVENTS)
INTERVAL_KINDS = frozenset(k for k, e in EVENTS.items() if e.interval)
CONTROLLER_KINDS = frozenset(k for k, e in EVENTS.items() if e.acts_on == "controller")
CAN_ONLY_KINDS = frozenset(k for k, e in EVENTS.items() if e.can_only)
CASE_SWITCH_KINDS = frozenset({"damage", "store_change"})
"""Kinds that switch the plant to another case of the same state size, state kept."""
