"""The plant configuration: what the rig (`hil run`) tells the plant server to fly.

The rig writes one `PlantConfig` as JSON (``plant_config.json`` in the run's folder) and
starts ``python -m plant_server.server plant_config.json``; the server reads it back with
`PlantConfig.read`. Every default is here and only here. Unknown keys are refused (a typo
would otherwise fly a default silently).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator


class PlantConfigError(ValueError):
    """The configuration file is unreadable or does not describe a flyable run."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class CanLinkConfig(_Strict):
    kind: Literal["can"] = "can"
    iface: str = "vcan0"


class MavlinkLinkConfig(_Strict):
    kind: Literal["mavlink"] = "mavlink"
    plant_port: int = Field(ge=1, le=65535)        # the plant's UDP port on 127.0.0.1
    controller_port: int = Field(ge=1, le=65535)   # the controller's


class GroundStationConfig(_Strict):
    port: int = Field(ge=1, le=65535)              # the ground-station port the rig engaged from
    controller_port: int = Field(ge=1, le=65535)


Finite = Annotated[float, Field(allow_inf_nan=False)]
Positive = Annotated[float, Field(gt=0, allow_inf_nan=False)]


class PlantConfig(_Strict):
    case: str
    """A database case name, or the absolute path of a case JSON file."""
    duration_s: Positive
    seed: int
    mode: Literal["lockstep", "realtime"]
    run_id: str
    zenoh_connect: str
    """The recorder's Zenoh endpoint, ``tcp/127.0.0.1:PORT``."""
    telemetry_key_file: str | None = None
    """The run's telemetry key (ase_wire.telemetry.write_key_file, mode 0600): every message
    is tagged with it, and the recorder records only tagged ones. None: untagged."""
    telemetry_batch: int | None = Field(None, ge=1, le=256)
    """Samples per telemetry message (ase_wire/telemetry.py, Batches). None: 16 in
    lockstep (a put per sample was a tenth of a lockstep sample's time), 1 in realtime (each
    sample published as it is taken, for a live view)."""
    link: Annotated[CanLinkConfig | MavlinkLinkConfig, Field(discriminator="kind")]
    initial_modal_m: list[Finite] = []
    """Initial wing-tip LE displacement (m) of each structural mode."""
    initial_critical_m: Finite = 0.0
    """Initial wing-tip LE displacement (m) along the critical aeroelastic mode."""
    open_loop: bool = False
    fcs: bool = True
    """The case's baseline flight-control system (if it has one) in the loop."""
    sensor_noise: bool = True
    n_sub: int = Field(16, ge=1, le=1024)
    """Sub-steps per sample for friction and actuator limits (plant_server/dynamics.py)."""
    lockstep_timeout_s: Positive = 2.0
    """Lockstep: wall time to wait for the command echoing a sample."""
    controller_lost_grace_s: Annotated[float, Field(ge=0, allow_inf_nan=False)] = 0.5
    """Lockstep: plant time flown on after the controller is declared lost, before the run
    ends."""
    rt_priority: int = Field(48, ge=0, le=99)
    """Realtime: the plant's loop thread at SCHED_FIFO this priority, with memory locked,
    where the kernel permits (plant_server/realtime.py; one below the controller's 49). 0:
    the default scheduler. Lockstep never asks: the two processes take turns there."""
    cpu_latency_zero: bool = True
    """Both modes: hold the kernel's PM QoS CPU latency at 0 while the plant runs, where
    permitted (plant_server/realtime.py: idle CPUs poll, so no wake-up of the loop first
    leaves an idle state)."""
    realtime_lost_end_s: Positive = 5.0
    """Realtime: a silence of the controller this long (plant time) ends the run; shorter
    ones (a stalled process, a late wake-up on a loaded host) are ridden out."""
    status_wait_s: Annotated[float, Field(ge=0, allow_inf_nan=False)] = 0.05
    neutral_after_missed: int = Field(3, ge=1)
    """Realtime: samples without a command after which the surfaces go to neutral."""
    slow_factor: Positive = 1.0
    """Wall-clock timeouts are stretched by this (the emulated VM lane)."""
    gcs: GroundStationConfig | None = None
    mav_key_file: str | None = None
    """The ground-station link's MAVLink signing key file (ase_wire/signing.py): the plant's
    engage and disengage are signed with it. None: unsigned (a controller run with
    --mav-unsigned)."""
    parent_pid: int | None = Field(None, ge=1)
    """The runner's pid (hil run's): the plant ends when that process does (SIGTERM from
    the kernel, plant_server/lifetime.py), as ase_rac does with --exit-with-parent. None:
    it flies to its end whatever becomes of the process that started it."""
    rig_fd: int | None = None
    """The rig control channel (a Unix socket the runner passes), for controller events."""
    rig_timeout_s: Positive = 30.0
    helper_cpus: list[Annotated[int, Field(ge=0)]] | None = None
    """CPUs for the plant's threads other than its loop (Zenoh's), which the plant moves
    there once its sessions are open (hil run --pin-loop: the loop's thread keeps the CPU
    the rig pinned the process to; hil/cpu_pinning.py). None: left where they are."""
    events: list[dict[str, Any]] = []
    """The scenario's timeline, each with ``t`` and ``kind`` (ase_wire.events)."""

    @field_validator("events")
    @classmethod
    def _events_have_time_and_kind(cls, v: list[dict[str, Any]]) -> list[dict[str, Any]]:
        for i, ev in enumerate(v):
            if not isinstance(ev.get("kind"), str):
                raise ValueError(f"event {i}: no kind")
            t = ev.get("t")
            if not isinstance(t, int | float) or isinstance(t, bool) or not t >= 0:
                raise ValueError(f"event {i}: 't' must be a number >= 0")
        return v

    def write(self, path: Path) -> None:
        path.write_text(json.dumps(self.model_dump(), indent=1) + "\n")

    @classmethod
    def read(cls, path: Path) -> PlantConfig:
        try:
            doc = json.loads(path.read_text())
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise PlantConfigError(f"{path}: {exc}") from exc
        return cls.parse(doc, str(path))

    @classmethod
    def parse(cls, doc: Any, where: str = "plant configuration") -> PlantConfig:
        try:
            return cls.model_validate(doc)
        except ValidationError as exc:
            err = exc.errors()[0]
            loc = ".".join(str(x) for x in err["loc"]) or "(top)"
            raise PlantConfigError(f"{where}: {loc}: {err['msg']}") from None
