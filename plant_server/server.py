"""The plant server process: steps one case at 80 Hz and serves the sensor/command loop.

    python -m plant_server.server CONFIG.json

CONFIG is written by the rig runner (`hil run`): the case, duration, seed, initial state,
link, mode, Zenoh endpoint, run id, the scenario's timeline (`events`), the ground-station
port and the rig control channel. The plant owns simulation time: sample k is taken at
t = k dt, sent with counter k, and the command that echoes k acts on [t_k, t_{k+1}).

lockstep: after sending sample k the plant waits (bounded by lockstep_timeout_s of wall
  time) for the command echoing k, then integrates. A controller that stays silent gets its
  surfaces commanded to neutral from that very sample on; the run ends after a short grace
  period in plant time and the process exits 3 naming the controller.
realtime: the plant runs its own 80 Hz clock; a command echoing k that arrives before tick
  k+1 is applied, otherwise the last one is held (counted stale), and after
  `neutral_after_missed` (3) misses in a row the surfaces are commanded to neutral (event
  controller_lost). The plant keeps listening: the first command after that is applied
  (event controller_back, with the length of the silence), so a stalled controller or host
  is ridden out. Only a silence of `realtime_lost_end_s` (5 s) ends the run (exit 3).

The timeline (ase_wire/events.py has the kinds, hil/scenario.py their fields): events act at
the first sample k with k dt >= t, before that sample is taken, and each start (and end, as
`<kind>_end`) is published as a telemetry event with its sample. Per sample, in order: events;
sensing with the sensor faults; CAN error frames; the sensor frames (none during bus silence);
the command wait (none during bus silence or while the controller is killed: nobody would
answer, so lockstep does not wait - it keeps integrating with the last command, or neutral for
a killed controller); the actuator faults and excitations; the step.

Ground station: the runner engages the controller, then hands its MAVLink ground-station
port to the plant, which then receives the controller's status (with its CRC, counter and
receive error counts) and heartbeats, and sends the timeline's pilot engage/disengage at
exact samples. Controller kill/restart are asked of the runner (which owns the process)
over the rig control channel (a Unix socket passed as `rig_fd`).

Exit codes: 0 normal end, 2 bad configuration, 3 controller lost, 1 internal error, 143
stopped by SIGTERM (its runner ended: plant_server/lifetime.py; the server closes first).
"""

from __future__ import annotations

import cProfile
import json
import os
import socket
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ase_wire.events import CASE_SWITCH_KINDS, CONTROLLER_KINDS, EVENTS, INTERVAL_KINDS
from ase_wire.ground_station import GroundStation
from ase_wire.names import (
    DT,
    MODE_ACTIVE,
    MODE_IDENTIFYING,
    PICK_FIELDS,
    SENSORS,
    SENSORS_VALID_ALL,
    STATUS_COUNTERS,
    SURFACES,
    mode_name,
    sample_of,
)
from ase_wire.plant_config import CanLinkConfig, PlantConfig, PlantConfigError
from ase_wire.plant_link import CanPlantLink, MavPlantLink, PlantLink, RxCommand
from ase_wire.signing import LINK_ID_PLANT, load_key
from ase_wire.telemetry import TelemetryError, TelemetryPublisher
from plant_server import affinity, lifetime, plant_exchange, plant_kernel, realtime
from plant_server.case import load_case_ref
from plant_server.dynamics import DEG, DrydenGust, PlantDynamics

TELEMETRY_BATCH_LOCKSTEP = 16
"""Samples per telemetry message in lockstep unless the configuration says (PlantConfig.
telemetry_batch): 0.2 s of plant time, a few milliseconds of wall time at the loop's pace."""


@dataclass
class LoopStats:
    commands_fresh: int = 0
    commands_stale: int = 0
    commands_missing: int = 0
    latency_us: list[float] = field(default_factory=list)
    overruns: int = 0
    samples_silent: int = 0
    samples_controller_down: int = 0
    error_frames_sent: int = 0
    error_frames_failed: int = 0
    controller_returns: int = 0     # realtime: the controller answered again after being lost
    lost_samples_max: int = 0       # ... the longest such silence (samples without a command)
    wake_err_us: list[float] = field(default_factory=list)   # realtime: tick wake-up lateness
    exchanges_c: int = 0            # samples whose exchange went through C (plant_exchange)
    samples_in_blocks: int = 0      # ... of which flown in blocks of quiet samples


def _percentiles(name: str, values: list[float]) -> dict[str, float | None]:
    """p50/p99/max of `values` as name_p50, ...; None for an empty list (lockstep)."""
    if not values:
        return {f"{name}_{q}": None for q in ("p50", "p99", "max")}
    a = np.asarray(values)
    return {f"{name}_p50": float(np.percentile(a, 50)), f"{name}_p99": float(np.percentile(a, 99)),
            f"{name}_max": float(a.max())}


def _make_link(cfg: PlantConfig) -> PlantLink:
    lk = cfg.link
    if isinstance(lk, CanLinkConfig):
        return CanPlantLink(lk.iface)
    return MavPlantLink(("127.0.0.1", lk.plant_port), ("127.0.0.1", lk.controller_port))


def _sample_payload(k: int, y_wire: dict[str, float], cmd: list[float], u_in: list[float],
                    pos: list[float], rate: list[float], ctrl: dict[str, Any],
                    counters: dict[str, int], fresh: bool, latency_us: float | None,
                    wake_err_us: float | None, sent: bool, valid: int, active: int,
                    controller_down: bool, gust: float, stick: float, events: int
                    ) -> dict[str, Any]:
    """The telemetry sample of PlantServer._publish's values (ase_wire/telemetry.py has its
    fields): the arrays' floats as Python floats (tolist: float() of each entry)."""
    u_cmd = dict(zip(SURFACES, cmd, strict=True))
    return {
        "k": k, "t": k * DT,
        "y": y_wire,        # every link's wire values: floats, in SENSORS' order, fresh
        "u_cmd": u_cmd,
        "u_pos": dict(zip(SURFACES, pos, strict=True)),
        "u_rate": dict(zip(SURFACES, rate, strict=True)),
        "u_in": u_cmd if u_in is cmd else dict(zip(SURFACES, u_in, strict=True)),
        "ctrl": ctrl,
        "link": {"cmd_fresh": fresh, "cmd_latency_us": latency_us,
                 "wake_err_us": wake_err_us, "sensor_sent": sent,
                 "sensor_valid": valid, "rx_errors": int(sum(counters.values())),
                 **counters},
        "fault": {"active": active, "controller_down": controller_down, "gust_mps": gust},
        "pilot": {"stick_in": stick},
        "ev": events,
    }


def _echo_matches(echo: int, k: int, modulus: int) -> bool:
    return echo == k % modulus


# ----------------------------------------------------------------------------- helpers

class RigControl:
    """Requests to the runner, which owns the controller process (kill, restart)."""

    def __init__(self, fd: int, timeout_s: float) -> None:
        self.sock = socket.socket(fileno=fd)
        self.timeout_s = timeout_s

    def request(self, op: str, k: int) -> dict[str, Any]:
        self.sock.settimeout(self.timeout_s)
        self.sock.sendall(json.dumps({"op": op, "k": k}).encode())
        try:
            data = self.sock.recv(65536)
        except TimeoutError:
            raise RuntimeError(f"rig runner did not answer '{op}' within "
                               f"{self.timeout_s:g} s") from None
        if not data:
            raise RuntimeError(f"rig runner closed the control channel (request '{op}')")
        rep: dict[str, Any] = json.loads(data)
        if not rep.get("ok"):
            raise RuntimeError(f"rig runner could not '{op}': {rep.get('error')}")
        return rep

    def close(self) -> None:
        self.sock.close()


@dataclass
class Active:
    """An interval event in force: samples k0 <= k < k1 (k1 None: to the end)."""

    ev: dict[str, Any]
    k0: int
    k1: int | None

    def on(self, k: int) -> bool:
        return self.k0 <= k and (self.k1 is None or k < self.k1)


def _describe(ev: dict[str, Any]) -> str:
    skip = {"t", "kind", "index"}
    parts = [f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}"
             for k, v in ev.items() if k not in skip and not k.startswith("_") and v is not None]
    return " ".join(parts)


# ----------------------------------------------------------------------------- server

class PlantServer:
    def __init__(self, cfg: PlantConfig) -> None:
        self.cfg = cfg
        self.case = load_case_ref(cfg.case)
        self._sense_case(self.case)
        seed = cfg.seed
        self.dyn = PlantDynamics(self.case, DT, n_sub=cfg.n_sub,
                                 rng=np.random.default_rng(seed), noise=cfg.sensor_noise)
        self.fault_rng = np.random.default_rng([seed, 0xFA17])
        # Initial disturbance: wing-tip LE displacement (m) per mode, and of the critical mode.
        tip = np.zeros(self.case.n_modes)
        init = cfg.initial_modal_m
        if len(init) > self.case.n_modes:
            raise ValueError(f"initial_modal_m: {len(init)} amplitudes, case {self.case.name} "
                             f"has {self.case.n_modes} modes")
        tip[:len(init)] = init
        with np.errstate(over="ignore", invalid="ignore"):    # refused below if not finite
            eta = tip / self.case.mode_tip_m
        self.dyn.set_modal_state(eta, np.zeros(self.case.n_modes))
        if cfg.initial_critical_m:
            self.dyn.z[:self.case.n_states] += self.dyn.critical_mode_state(
                cfg.initial_critical_m)
        if not np.all(np.isfinite(self.dyn.z)):
            # finite amplitudes over a tiny tip displacement per modal unit overflow: a
            # NaN or infinite state would be flown with every sensor marked valid
            raise ValueError(f"initial_modal_m / initial_critical_m: the initial state of case "
                             f"{self.case.name} is not finite")
        self.n_samples = round(cfg.duration_s / DT)
        self.mode = cfg.mode
        self.open_loop = cfg.open_loop
        self.fcs = cfg.fcs   # the case's baseline FCS (if it has one)
        self.link_kind = cfg.link.kind
        self.timeout = cfg.lockstep_timeout_s
        self.events = self._parse_events(cfg.events)
        self.pending = list(self.events)
        self.active: list[Active] = []
        self.tel = TelemetryPublisher(
            cfg.run_id, cfg.zenoh_connect,
            key=None if cfg.telemetry_key_file is None else load_key(cfg.telemetry_key_file),
            batch_samples=cfg.telemetry_batch or (
                TELEMETRY_BATCH_LOCKSTEP if cfg.mode == "lockstep" else 1))
        self.link = _make_link(cfg)
        self.gcs: GroundStation | None = None
        if cfg.gcs is not None:
            # the CAN status frame carries the sample counter's low 16 bits
            key = None if cfg.mav_key_file is None else load_key(cfg.mav_key_file)
            self.gcs = GroundStation(cfg.gcs.port, cfg.gcs.controller_port,
                                     256 * 256 if self.link_kind == "can" else 1 << 32,
                                     key=key, link_id=LINK_ID_PLANT)
        # the sample's MAVLink exchange in C where it was built (plant_exchange.py)
        self.xchg: plant_exchange.Exchange | None = None
        if isinstance(self.link, MavPlantLink) and plant_exchange.status() == "c":
            self.xchg = plant_exchange.Exchange(self.link, self.gcs)
        self.rig: RigControl | None = None
        if cfg.rig_fd is not None:
            self.rig = RigControl(cfg.rig_fd, cfg.rig_timeout_s)
        self.stats = LoopStats()
        self.plant_rt = "off: lockstep"      # run(): what realtime.enter_realtime did
        self.plant_cpu_latency = "not held: not started"   # run(): realtime.hold_cpu_latency
        self.helper_cpus = cfg.helper_cpus
        self._move_helper_threads()
        self.ctrl: dict[str, Any] = {"mode": 0, "id_state": 0, "case_id": 0, "id_error": None,
                                     "step_time_us": None, "deadline_misses": 0,
                                     **{n: 0 for n in STATUS_COUNTERS},
                                     **{n: None for n in PICK_FIELDS}}
        self.last_mode = 0
        self.controller_down = False
        self.gust: DrydenGust | None = None
        self.events_now = 0
        self.param_seen: dict[str, float] = {}

    # ------------------------------------------------------------------ configuration

    def _parse_events(self, raw: list[dict[str, Any]]) -> list[dict[str, Any]]:
        out = []
        for i, ev in enumerate(raw):
            kind = ev.get("kind")
            if kind not in EVENTS:
                raise ValueError(f"event {i}: unknown kind {kind!r}")
            ev = dict(ev)
            ev.setdefault("index", i)
            ev["_k"] = sample_of(float(ev["t"]))
            if kind in CASE_SWITCH_KINDS:
                target = load_case_ref(str(ev["case"]))
                if target.n_states != self.case.n_states:
                    raise ValueError(f"event {i}: case {target.name} has {target.n_states} "
                                     f"states, not {self.case.n_states}")
                ev["_case"] = target
            if kind == "gust" and not self.dyn.gust_supported:
                raise ValueError(f"event {i}: gust: case {self.case.name} has no gust input")
            if kind == "stick" and (not self.fcs or self.case.fcs_k is None):
                why = "is off ([plant] fcs = false)" if self.case.fcs_k is not None else \
                    f"case {self.case.name} does not have"
                raise ValueError(f"event {i}: stick: the pilot's stick acts through the "
                                 f"baseline FCS, which {why}")
            if kind in CONTROLLER_KINDS and not self.open_loop:
                need = "rig_fd" if kind.startswith("controller_") else "gcs"
                if getattr(self.cfg, need) is None:
                    raise ValueError(f"event {i}: {kind} needs '{need}' in the configuration")
            if EVENTS[kind].can_only and self.link_kind != "can":
                raise ValueError(f"event {i}: can_error_frames needs the can link")
            out.append(ev)
        return sorted(out, key=lambda e: (e["_k"], e["index"]))

    # ------------------------------------------------------------------ telemetry

    def _event(self, k: int, kind: str, detail: str, **extra: Any) -> None:
        self.tel.event({"k": k, "t": k * DT, "kind": kind, "detail": detail, **extra})

    def _absorb_status(self, k: int, statuses: list[Any]) -> None:
        for s in statuses:
            self.ctrl.update({"mode": s.mode, "id_state": s.id_state, "case_id": s.case_id,
                              "deadline_misses": s.deadline_misses,
                              "step_time_us": s.step_time_us})
            if s.id_error is not None:
                self.ctrl["id_error"] = s.id_error
            if s.pick is not None:
                self.ctrl.update(s.pick)
        self._mode_event(k)

    def _absorb_status_record(self, k: int, rec: tuple[Any, ...]) -> None:
        """_absorb_status of a group of MAVLink statuses, given its last one's values (the
        C exchange's, plant_exchange.STATUS_KEYS): every field of each status overwrites
        the one before, so the last is what the group leaves."""
        self.ctrl.update(zip(plant_exchange.STATUS_KEYS, rec, strict=True))
        self._mode_event(k)

    def _mode_event(self, k: int) -> None:
        """An event when the controller's mode differs from the last one recorded."""
        if self.ctrl["mode"] is None:
            return
        mode = int(self.ctrl["mode"])
        if mode != self.last_mode:
            label = mode_name(mode)
            # switch-on: armed (or logged off) -> identifying, or straight to active when the
            # initial model already predicts within 5 % in the switch-on step
            on = mode in (MODE_IDENTIFYING, MODE_ACTIVE) and mode_name(self.last_mode) in (
                "armed", "logged_off")
            self._event(k, "switch_on" if on else f"mode_{label}", f"controller mode {label}")
            self.last_mode = mode

    def _param_events(self, k: int) -> None:
        """A PARAM_VALUE the controller sent the ground station: someone set (or tried to
        set) a parameter, or a held change came into force. Recorded when the value is new."""
        if self.gcs is None or not self.gcs.param_values:
            return
        for name, value in self.gcs.take_param_values():
            if self.param_seen.get(name) == value:
                continue
            before = self.param_seen.get(name)
            self.param_seen[name] = value
            was = "" if before is None else f" (was {before:g})"
            self._event(k, "param_value", f"controller parameter {name} = {value:g}{was}",
                        name=name, value=value, before=before)

    def _absorb_gcs(self) -> None:
        if self.gcs is not None:
            self.ctrl.update(self.gcs.counters)
            self.ctrl["step_time_max_us"] = self.gcs.step_time_max_us
            if self.link_kind == "can" and not self.controller_down:
                # the CAN status frame has no MPE error and no block 5 pick (it is full);
                # the ground-station status has them
                self.ctrl["id_error"] = self.gcs.id_error
                if self.gcs.pick is not None:
                    self.ctrl.update(self.gcs.pick)

    def _publish(self, k: int, y_wire: dict[str, float], u_cmd: np.ndarray, u_in: np.ndarray,
                 fresh: bool, latency_us: float | None, sent: bool, valid: int,
                 gust: float, stick: float, wake_err_us: float | None = None,
                 surfaces: tuple[float, ...] | None = None) -> None:
        # what sample k records, taken now (copies of what changes: ctrl is updated in
        # place); the payload is made from it when its batch goes out (_sample_payload).
        # `surfaces`: the positions, then the rates, before the step (a block's record)
        cmd = u_cmd.tolist()
        if surfaces is None:
            pos, rate = self.dyn.surface_state_deg()
        else:
            pos, rate = list(surfaces[:4]), list(surfaces[4:])
        self.tel.sample_later(_sample_payload, (
            k, y_wire, cmd, cmd if u_in is u_cmd else u_in.tolist(), pos, rate,
            dict(self.ctrl), self.link.counters(), fresh, latency_us, wake_err_us, sent, valid,
            sum(1 for a in self.active if a.on(k)) if self.active else 0,
            self.controller_down, gust, stick, self.events_now))

    # ------------------------------------------------------------------ sensing and wire

    def _sense_case(self, case: Any) -> None:
        """The names of PlantDynamics.sense_sensors' values for `case` (its sensors, then
        the fuselage sensors a case without rigid-body states reads as noise) and where each
        stands in SENSORS (a block of samples puts them there in C)."""
        self._sensor_names = [spec.name for spec in case.sensors] + \
            list(SENSORS[case.n_outputs:])
        self._sensor_perm = [SENSORS.index(name) for name in self._sensor_names]

    def _sense(self) -> dict[str, float]:
        vals = dict.fromkeys(SENSORS, 0.0)
        vals.update(zip(self._sensor_names, self.dyn.sense_sensors(len(SENSORS)), strict=True))
        return vals

    def _sensor_faults(self, k: int, y: dict[str, float]) -> tuple[dict[str, float], int]:
        valid = SENSORS_VALID_ALL
        for a in self.active:
            if not a.on(k):
                continue
            ev = a.ev
            kind = ev["kind"]
            if kind == "bias":
                y[ev["sensor"]] += float(ev["magnitude"])
            elif kind == "noise_burst":
                y[ev["sensor"]] += float(self.fault_rng.standard_normal() * ev["magnitude"])
        for a in self.active:   # a dropped-out sensor reads 0 whatever else acts on it
            if a.on(k) and a.ev["kind"] == "sensor_dropout":
                y[a.ev["sensor"]] = 0.0
                valid &= ~(1 << SENSORS.index(a.ev["sensor"]))
        return y, valid

    def _wire(self, k: int, y: dict[str, float], valid: int, send: bool) -> dict[str, float]:
        """Put sample k on the link (unless `send` is False); the values as on the wire."""
        if send:
            return self.link.send_sensors(k, y, valid)
        return self.link.wire_values(k, y, valid)

    def _exchange(self, k: int, y: dict[str, float], valid: int, timeout: float,
                  tick_start: float, status_wait: float
                  ) -> tuple[dict[str, float], RxCommand | None, int]:
        """Send sample k, wait for the command echoing it (absorbing the statuses that come
        with it) and for the ground station's status of k: (the values as sent, the command
        or None, when it was sent). In C where it can (plant_exchange.py), else in Python;
        the C call stops where it meets what only Python takes, and Python goes on from
        there, so both end in the same state."""
        lockstep = self.mode == "lockstep"
        gcs = self.gcs
        gcs_wait = gcs is not None and lockstep and gcs.status_waits_missed < 3
        xchg = self.xchg
        if xchg is not None and xchg.ready():
            r = xchg.sample(k, y, valid, timeout if lockstep else None, tick_start + DT,
                            plant_exchange.GCS_NONE if gcs is None else
                            plant_exchange.GCS_WAIT if gcs_wait else plant_exchange.GCS_DRAIN,
                            status_wait)
            self._take_exchanged(k, r)
            return self._exchange_rest(k, r.phase, r.got, r.sent_ns, r.deadline_s, r.y_wire,
                                       gcs_wait, status_wait)
        sent_ns = time.monotonic_ns()
        y_wire = self.link.send_sensors(k, y, valid)
        deadline = time.monotonic() + timeout if lockstep else tick_start + DT
        return self._exchange_rest(k, 0, None, sent_ns, deadline, y_wire, gcs_wait, status_wait)

    def _take_exchanged(self, k: int, r: plant_exchange.Exchanged,
                        mode_unchanged: bool = False) -> None:
        """Absorb what the C exchange of sample k took, as the Python path absorbs it
        (`mode_unchanged`: a block's sample, whose statuses all have the mode last recorded:
        no mode event to look for)."""
        self.stats.exchanges_c += 1
        for rec in r.status_groups:
            if mode_unchanged:
                self.ctrl.update(zip(plant_exchange.STATUS_KEYS, rec, strict=True))
            else:
                self._absorb_status_record(k, rec)
        gcs = self.gcs
        if gcs is not None:
            if r.gcs_statuses or r.gcs_heartbeats:
                gcs.take_status(r.gcs_statuses, r.gcs_heartbeats, r.gcs_last)
            if r.status_missed:
                gcs.status_waits_missed += 1

    def _exchange_rest(self, k: int, phase: int, got: RxCommand | None, sent_ns: int,
                       deadline: float, y_wire: dict[str, float], gcs_wait: bool,
                       status_wait: float) -> tuple[dict[str, float], RxCommand | None, int]:
        """The exchange of sample k in Python from `phase` on (0: sent, nothing read; else
        where a C call stopped)."""
        gcs = self.gcs
        if phase < plant_exchange.COMMAND:
            if got is not None:
                # the C call took the command and stopped within the same read: what that
                # poll would still have read
                cmds, stats = self.link.poll(0.0)
                self._absorb_status(k, stats)
                for c in cmds:
                    if _echo_matches(c.echo, k, self.link.echo_modulus):
                        got = c
            while got is None:
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    break
                cmds, stats = self.link.poll(remaining)
                self._absorb_status(k, stats)
                for c in cmds:
                    if _echo_matches(c.echo, k, self.link.echo_modulus):
                        got = c
        if got is None:
            return y_wire, None, sent_ns
        if phase < plant_exchange.DRAINED:
            # drain the status that the controller sends with the command
            _, stats = self.link.poll(0.0)
            self._absorb_status(k, stats)
        if gcs is not None and phase < plant_exchange.DONE:
            if phase == plant_exchange.DRAINED and gcs_wait:
                # the C call stopped while it waited for the status of k: the rest of its wait
                gcs.wait_status(k, max(deadline - time.monotonic(), 0.0))
            elif gcs_wait:
                gcs.wait_status(k, status_wait)
            else:
                gcs.drain(0.0)
        return y_wire, got, sent_ns

    def _quiet_samples(self, k: int, lost_at: int | None) -> int:
        """How many samples from k may fly as a block (plant_exchange.Exchange.block): in
        lockstep, over the C exchange and kernel, with nothing acting (no event due, no
        fault, gust or baseline FCS law) and the controller up; 0: one at a time."""
        xchg = self.xchg
        if (xchg is None or self.mode != "lockstep" or self.gcs is None or self.active
                or self.gust is not None or self.controller_down
                or (self.fcs and self.case.fcs_k is not None and self.case.fcs_stick is not None)
                or lost_at is not None or self.dyn.kernel is None
                or len(self._sensor_names) != len(SENSORS) or not xchg.ready()):
            return 0
        n = min(plant_exchange.BLOCK_MAX, self.n_samples - k)
        if self.pending:
            n = min(n, self.pending[0]["_k"] - k)
        return max(n, 0)

    def _run_block(self, k: int, n: int, timeout: float, status_wait: float
                   ) -> tuple[int, np.ndarray | None, plant_exchange.Exchanged | None]:
        """Fly samples k .. k + n - 1 as a block in C (sense, exchange, step each), then
        absorb and publish each as a sample flown alone is: (how many were done, the last
        command, the exchange of the sample it stopped at: sensed and exchanged so far, not
        stepped, or None)."""
        dyn = self.dyn
        kern = dyn.kernel
        assert kern is not None and self.xchg is not None
        kern.z_buffer[:] = dyn.z
        n_out = self.case.n_outputs
        n_fus = len(SENSORS) - n_out
        draws = (n_out if dyn.noise else 0) + n_fus
        noise = dyn.noise_draws.take_address(n * draws)
        done, stop, used = self.xchg.block(
            kern, k, n, self._sensor_perm, n_fus, draws,
            noise, dyn.gust_held, self.last_mode, SENSORS_VALID_ALL, timeout, status_wait,
            dyn.n_sub, DEG, bool(self.fcs))
        dyn.noise_draws.give_back(n * draws - used)
        u = None
        for j, (r, surfaces) in enumerate(done):
            kj = k + j
            self.events_now = 0              # _advance_timeline: nothing due
            self._take_exchanged(kj, r, mode_unchanged=True)
            self._absorb_gcs()
            self._param_events(kj)
            got = r.got
            assert got is not None
            u = np.array(got.u_deg, dtype=float)
            latency = (got.rx_ns - r.sent_ns) / 1e3
            self.stats.latency_us.append(latency)
            self.stats.commands_fresh += 1
            # the run loop's u_in: the command, plus the FCS's zeros when [plant] fcs is on
            # (fcs_step of a case without an FCS law)
            self._publish(kj, r.y_wire, u, u + np.zeros(4) if self.fcs else u, True, latency,
                          True, SENSORS_VALID_ALL, 0.0, 0.0, None, surfaces)
        if done:
            dyn.adopt_kernel_state()
        self.stats.samples_in_blocks += len(done)
        return len(done), u, stop

    def _error_frames(self, k: int, n: int) -> None:
        failed, why = self.link.send_error_frames(n)
        self.stats.error_frames_sent += n - failed
        if failed and self.stats.error_frames_failed == 0:
            self._event(k, "can_error_frames_failed", why or "send failed")
        self.stats.error_frames_failed += failed

    # ------------------------------------------------------------------ the timeline

    def _controller_event(self, k: int, ev: dict[str, Any]) -> str:
        kind = ev["kind"]
        slow = self.cfg.slow_factor
        # _parse_events refused controller events without rig_fd / gcs (closed loop)
        if kind == "controller_kill":
            if self.rig is None:
                raise RuntimeError("controller_kill: no rig control channel")
            rep = self.rig.request("kill", k)
            self.controller_down = True
            if self.gcs is not None:
                self.gcs.drain(0.0)
            # no controller, no status: record none rather than the dead one's last words
            self.ctrl.update({"mode": None, "id_state": None, "id_error": None,
                              "step_time_us": None, **{n: None for n in PICK_FIELDS}})
            self.last_mode = -1
            return str(rep.get("detail", "killed"))
        if kind == "controller_restart":
            if self.rig is None or self.gcs is None:
                raise RuntimeError("controller_restart: no rig control channel or ground station")
            rep = self.rig.request("restart", k)
            if not self.gcs.wait_heartbeat(10.0 * slow):
                raise RuntimeError(f"restarted controller ({rep.get('detail')}) sent no "
                                   f"heartbeat to the ground station within {10 * slow:g} s")
            detail = str(rep.get("detail", "restarted"))
            if ev.get("engage", True):
                detail += f"; engage {self.gcs.engage(True, 10.0 * slow)[1]}"
            self.controller_down = False
            return detail
        if self.gcs is None:
            raise RuntimeError(f"{kind}: no ground station")
        if self.controller_down:
            return "not sent: the controller is killed"
        return self.gcs.engage(kind == "pilot_engage", max(self.timeout, 2.0))[1]

    def _start(self, k: int, ev: dict[str, Any]) -> None:
        kind = ev["kind"]
        detail = _describe(ev)
        extra = {"source": "timeline", "index": int(ev["index"])}
        if kind in CONTROLLER_KINDS:
            if self.open_loop:
                self._event(k, kind, "skipped in the open-loop reference run", skipped=True,
                            **extra)
                return
            detail = (detail + " " if detail else "") + self._controller_event(k, ev)
        elif kind in CASE_SWITCH_KINDS:
            self.dyn.set_case(ev["_case"])
            self.case = ev["_case"]
            self._sense_case(self.case)
            detail = f"plant case -> {self.case.name} (state kept)"
        if kind in INTERVAL_KINDS:
            dur = ev.get("duration_s")
            k1 = None if dur is None else k + max(1, round(float(dur) / DT))
            act = Active(ev, k, k1)
            self.active.append(act)
            if kind == "actuator_stuck":
                i = SURFACES.index(ev["surface"])
                pos = ev.get("position_deg")
                self.dyn.set_stuck(i, float(self.dyn.surface_pos_deg[i]) if pos is None
                                   else float(pos))
                detail += f" at {self.dyn.stuck[i]:.3f} deg"
            elif kind == "gust":
                speed = float(self.case.flight.get("speed_mps", 250.0))
                self.gust = DrydenGust(float(ev["intensity_m_s"]), float(ev["scale_length_m"]),
                                       speed, DT, np.random.default_rng(
                                           [self.cfg.seed, 0x6057, int(ev["index"])]))
            if k1 is not None:
                detail += f" until t = {k1 * DT:.4f} s"
        self.events_now += 1
        self._event(k, kind, detail, **extra)

    def _end(self, k: int, act: Active) -> None:
        ev = act.ev
        if ev["kind"] == "actuator_stuck":
            self.dyn.set_stuck(SURFACES.index(ev["surface"]), None)
        elif ev["kind"] == "gust" and not any(
                a is not act and a.on(k) and a.ev["kind"] == "gust" for a in self.active):
            self.gust = None
        self.events_now += 1
        self._event(k, f"{ev['kind']}_end", f"{ev['kind']} from t = {act.k0 * DT:.4f} s ends",
                    source="timeline", index=int(ev["index"]))

    def _advance_timeline(self, k: int) -> None:
        self.events_now = 0
        if self.active:
            for act in self.active:
                if act.k1 == k:
                    self._end(k, act)
            self.active = [a for a in self.active if a.k1 is None or a.k1 > k]
        while self.pending and self.pending[0]["_k"] <= k:
            self._start(k, self.pending.pop(0))

    def _actuator_input(self, k: int, u: np.ndarray) -> tuple[np.ndarray, float, float]:
        if not self.active and self.gust is None:
            return u, 0.0, 0.0          # nothing acts on the surfaces (u is never changed)
        u_in = np.array(u, dtype=float)
        stick = 0.0
        for a in self.active:
            if not a.on(k):
                continue
            ev = a.ev
            kind = ev["kind"]
            if kind == "loss_of_effectiveness":
                u_in[SURFACES.index(ev["surface"])] *= float(ev["factor"])
            elif kind == "stick":
                stick += float(ev["amplitude_in"])
        for a in self.active:   # excitations add after the effectiveness loss
            if not a.on(k) or a.ev["kind"] not in ("impulse", "doublet"):
                continue
            ev = a.ev
            amp = float(ev["amplitude_deg"])
            if ev["kind"] == "doublet":
                n = (a.k1 or k + 1) - a.k0
                amp = amp if (k - a.k0) < n // 2 else -amp
            u_in[SURFACES.index(ev["surface"])] += amp
        gust = self.gust.step() if self.gust is not None else 0.0
        return u_in, gust, stick

    def _bus(self, k: int) -> tuple[bool, int]:
        if not self.active:
            return False, 0
        silent = any(a.on(k) and a.ev["kind"] == "bus_silence" for a in self.active)
        frames = sum(int(a.ev.get("per_sample", 1)) for a in self.active
                     if a.on(k) and a.ev["kind"] == "can_error_frames")
        return silent, frames

    # ------------------------------------------------------------------ the loop

    def _move_helper_threads(self) -> None:
        """Every thread but the loop's to cfg.helper_cpus (hil run --pin-loop): Zenoh's
        transmit thread, woken by each put, then runs beside the loop instead of taking its
        CPU (measured on the 2-core VM: 45x -> 54x real time in lockstep)."""
        if self.helper_cpus:
            affinity.pin_threads(set(self.helper_cpus), but_this_one=True)

    def run(self) -> int:
        self._move_helper_threads()      # threads started since the constructor's sweep
        # the loop's thread only, after every other thread has started (realtime.py)
        refused = None
        if self.mode == "realtime":
            self.plant_rt, refused = realtime.enter_realtime(self.cfg.rt_priority)
        held = realtime.hold_cpu_latency() if self.cfg.cpu_latency_zero else "not asked"
        self.plant_cpu_latency = "0 us" if held is None else f"not held: {held}"
        if held is not None and self.cfg.cpu_latency_zero and not held.endswith("=off"):
            refused = f"{refused}; {held}" if refused else held
        if refused is not None:
            print(f"plant_server: warning: {self.mode} loop without {refused}; it goes on "
                  f"with more jitter", flush=True)
        reason = "completed"
        rc = 0
        u = np.zeros(4)
        lost_at: int | None = None
        # lockstep: a lost controller ends the run after a short grace; realtime: it may come
        # back (a stall of the process or of the host), so only a long silence ends the run
        grace = round((self.cfg.controller_lost_grace_s if self.mode == "lockstep"
                       else self.cfg.realtime_lost_end_s) / DT)
        timeout = self.timeout
        status_wait = self.cfg.status_wait_s
        missed_run = 0
        neutral_after = self.cfg.neutral_after_missed
        t0 = time.monotonic()
        k = 0
        k_last = 0
        stopped: plant_exchange.Exchanged | None = None
        while k < self.n_samples:
            k_last = k
            n_quiet = self._quiet_samples(k, lost_at)
            if n_quiet:
                n_done, u_last, stopped = self._run_block(k, n_quiet, timeout, status_wait)
                if n_done:
                    u = u_last                  # type: ignore[assignment]
                    missed_run = 0
                    k += n_done
                    k_last = k - 1
                    if stopped is None:
                        continue
                    k_last = k
            if stopped is not None:
                # sample k was sensed and its exchange begun in a block: go on from there
                r, stopped = stopped, None
                self.events_now = 0
                valid, silent, wake_err_us = SENSORS_VALID_ALL, False, None
                gcs_wait = self.gcs is not None and self.gcs.status_waits_missed < 3
                self._take_exchanged(k, r)
                y_wire, got, sent_ns = self._exchange_rest(
                    k, r.phase, r.got, r.sent_ns, r.deadline_s, r.y_wire, gcs_wait,
                    status_wait)
            else:
                self._advance_timeline(k)
                y, valid = self._sensor_faults(k, self._sense())
                silent, err_frames = self._bus(k)
                tick_start = t0 + k * DT
                wake_err_us = None
                if self.mode == "realtime":
                    now = time.monotonic()
                    if now < tick_start:
                        time.sleep(tick_start - now)
                        now = time.monotonic()
                    elif now - tick_start > DT:
                        self.stats.overruns += 1          # the tick began a period late or more
                    wake_err_us = (now - tick_start) * 1e6
                    self.stats.wake_err_us.append(wake_err_us)
                if err_frames:
                    self._error_frames(k, err_frames)
                expect = not silent and not self.controller_down
                got = None
                if expect and (lost_at is None or self.mode == "realtime"):
                    y_wire, got, sent_ns = self._exchange(k, y, valid, timeout, tick_start,
                                                          status_wait)
                else:
                    sent_ns = time.monotonic_ns()
                    y_wire = self._wire(k, y, valid, send=not silent)
                    if self.gcs is not None:
                        self.gcs.drain(0.0)
            self._absorb_gcs()
            self._param_events(k)
            latency = None
            if got is not None:
                u = np.array(got.u_deg, dtype=float)
                latency = (got.rx_ns - sent_ns) / 1e3
                self.stats.latency_us.append(latency)
                self.stats.commands_fresh += 1
                silence, missed_run = missed_run, 0
            elif silent:
                self.stats.samples_silent += 1      # hold the last command
            elif self.controller_down:
                self.stats.samples_controller_down += 1
                u = np.zeros(4)                     # a dead controller commands nothing
            else:
                self.stats.commands_missing += 1
                missed_run += 1
                if self.mode == "lockstep" and lost_at is None:
                    lost_at = k
                    u = np.zeros(4)
                    self._event(k, "controller_lost",
                                f"no command echoing sample {k} within {timeout:g} s; "
                                "surfaces commanded to neutral")
                elif self.mode == "realtime":
                    if missed_run >= neutral_after:
                        if missed_run == neutral_after:
                            self._event(k, "controller_lost",
                                        f"{missed_run} samples without a command; "
                                        "surfaces commanded to neutral")
                        u = np.zeros(4)
                        if lost_at is None:
                            lost_at = k
                    else:
                        self.stats.commands_stale += 1
            u_in, gust, stick = self._actuator_input(k, u)
            if self.fcs:
                u_in = u_in + self.dyn.fcs_step(stick)   # the existing FCS, in parallel
            self._publish(k, y_wire, u, u_in, got is not None, latency, not silent, valid,
                          gust, stick, wake_err_us)
            self.dyn.step(u_in, gust_mps=gust)
            if lost_at is not None and k - lost_at >= grace:
                reason = "controller_lost"
                rc = 3
                break
            if lost_at is not None and self.mode == "realtime" and got is not None:
                self.stats.controller_returns += 1
                self.stats.lost_samples_max = max(self.stats.lost_samples_max, silence)
                self._event(k, "controller_back",
                            f"a command for sample {k} after {silence} samples "
                            f"({silence * DT:.3f} s) without one")
                lost_at = None
            k += 1
        k = k_last
        wall = time.monotonic() - t0
        lat = np.array(self.stats.latency_us or [np.nan])
        self.tel.end({
            "k": k, "t": k * DT, "reason": reason, "samples": k + 1,
            "wall_time_s": wall, "real_time_factor": (k + 1) * DT / max(wall, 1e-9),
            "commands_fresh": self.stats.commands_fresh,
            "commands_stale": self.stats.commands_stale,
            "commands_missing": self.stats.commands_missing,
            "plant_overruns": self.stats.overruns,
            "samples_silent": self.stats.samples_silent,
            "samples_controller_down": self.stats.samples_controller_down,
            "error_frames_sent": self.stats.error_frames_sent,
            "controller_returns": self.stats.controller_returns,
            "lost_samples_max": self.stats.lost_samples_max,
            "latency_us_p50": float(np.nanpercentile(lat, 50)),
            "latency_us_p99": float(np.nanpercentile(lat, 99)),
            "latency_us_max": float(np.nanmax(lat)),
            # realtime: how late each tick began (exact percentiles over the run)
            **_percentiles("wake_err_us", self.stats.wake_err_us),
            "link_counters": self.link.counters(),
            "gcs": None if self.gcs is None else {
                "statuses": self.gcs.statuses, "heartbeats": self.gcs.heartbeats,
                "status_waits_missed": self.gcs.status_waits_missed,
                "foreign_datagrams": self.gcs.ep.foreign, **self.gcs.counters},
            "lost_at_k": lost_at,
            # the sub-step loop's implementation: "c" or "numpy: <why>" (plant_kernel.py)
            "plant_loop": plant_kernel.status(),
            # the MAVLink exchange's: "c" or "python: <why>" (plant_exchange.py), and how
            # many samples went through C
            "plant_exchange": "python: the can link" if self.link_kind == "can" else
            plant_exchange.status(),
            "plant_exchanges_c": self.stats.exchanges_c,
            "plant_exchange_waits": 0 if self.xchg is None else self.xchg.waits,
            "plant_samples_in_blocks": self.stats.samples_in_blocks,
            "plant_exchange_time_ns": None if self.xchg is None else dict(self.xchg.time_ns),
            "plant_rt": self.plant_rt,   # realtime: SCHED_FIFO and mlockall, or why not
            "plant_cpu_latency": self.plant_cpu_latency,   # the PM QoS hold, or why not
            "plant_cpus": sorted(os.sched_getaffinity(0)),   # hil run --pin-loop's doing
            "plant_helper_cpus": affinity.other_threads_cpus(),
        })
        return rc

    def close(self) -> None:
        self.link.close()
        if self.gcs is not None:
            self.gcs.close()
        if self.rig is not None:
            self.rig.close()
        self.tel.close()


ENV_PROFILE = "ASE_HIL_PLANT_PROFILE"
"""If set, the plant's loop runs under cProfile and its stats go to this path
(bench/bench_loop.py's breakdown of a sample's time; a profiled run is slower)."""


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1:
        print("usage: python -m plant_server.server CONFIG.json", file=sys.stderr)
        return 2
    try:
        cfg = PlantConfig.read(Path(args[0]))
    except PlantConfigError as exc:
        print(f"plant_server: bad configuration {exc}", file=sys.stderr)
        return 2
    except (OSError, ValueError, KeyError) as exc:
        print(f"plant_server: bad configuration {args[0]}: {exc}", file=sys.stderr)
        return 2
    lifetime.stop_on_sigterm()
    if cfg.parent_pid is not None:
        try:
            refused = lifetime.exit_with_parent(cfg.parent_pid)
        except lifetime.ParentGoneError as exc:
            print(f"plant_server: {exc}; not flying", file=sys.stderr, flush=True)
            return lifetime.EXIT_SIGTERM
        if refused is not None:
            print(f"plant_server: warning: {refused}; the plant will not end with its runner",
                  file=sys.stderr, flush=True)
    try:
        server = PlantServer(cfg)
    except (OSError, ValueError, KeyError) as exc:
        print(f"plant_server: bad configuration {args[0]}: {exc}", file=sys.stderr)
        return 2
    except TelemetryError as exc:          # the key file, or no recorder listening
        print(f"plant_server: {exc}", file=sys.stderr)
        return 2
    try:
        prof_path = os.environ.get(ENV_PROFILE)
        if not prof_path:
            return server.run()
        prof = cProfile.Profile()          # the loop only: no start-up, no imports
        try:
            return prof.runcall(server.run)
        finally:
            prof.dump_stats(prof_path)
    finally:
        server.close()


if __name__ == "__main__":
    raise SystemExit(main())
