"""The plant server process: steps one case at 80 Hz and serves the sensor/command loop.

    python -m plant_server.server CONFIG.json

CONFIG is written by the rig runner (`hil run`): the case, duration, seed, initial state,
link, mode, Zenoh endpoint and run id. The plant owns simulation time: sample k is taken at
t = k dt, sent with counter k, and the command that echoes k acts on [t_k, t_{k+1}).

lockstep: after sending sample k the plant waits (bounded by lockstep_timeout_s of wall
  time) for the command echoing k, then integrates. A controller that stays silent gets its
  surfaces commanded to neutral from that very sample on; the run ends after a short grace
  period in plant time and the process exits 3 naming the controller.
realtime: the plant runs its own 80 Hz clock; a command echoing k that arrives before tick
  k+1 is applied, otherwise the last one is held (counted stale), and after
  `neutral_after_missed` misses in a row the surfaces are commanded to neutral.

Exit codes: 0 normal end, 2 bad configuration, 3 controller lost, 1 internal error.
"""

from __future__ import annotations

import json
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from plant_server.case import SENSORS, SURFACES, load_case
from plant_server.dynamics import PlantDynamics

DT = 1.0 / 80.0


@dataclass
class LoopStats:
    commands_fresh: int = 0
    commands_stale: int = 0
    commands_missing: int = 0
    latency_us: list[float] | None = None
    overruns: int = 0


def _make_link(cfg: dict[str, Any]) -> Any:
    kind = cfg["link"]["kind"]
    if kind == "can":
        from hil.links.plant_link import CanPlantLink

        return CanPlantLink(cfg["link"]["iface"])
    if kind == "mavlink":
        from hil.links.plant_link import MavPlantLink

        lk = cfg["link"]
        return MavPlantLink(("127.0.0.1", int(lk["plant_port"])),
                            ("127.0.0.1", int(lk["controller_port"])))
    raise ValueError(f"unknown link kind {kind!r}")


def _echo_matches(echo: int, k: int, modulus: int) -> bool:
    return echo == k % modulus


class PlantServer:
    def __init__(self, cfg: dict[str, Any]) -> None:
        self.cfg = cfg
        self.case = load_case(cfg["case"])
        self.dyn = PlantDynamics(self.case, DT, n_sub=int(cfg.get("n_sub", 16)),
                                 rng=np.random.default_rng(int(cfg["seed"])),
                                 noise=bool(cfg.get("sensor_noise", True)))
        amp = np.zeros(self.case.n_modes)
        init = cfg.get("initial_modal_m", [])
        amp[:len(init)] = init
        self.dyn.set_modal_state(amp, np.zeros(self.case.n_modes))
        self.n_samples = round(float(cfg["duration_s"]) / DT)
        self.mode = cfg["mode"]
        from hil.telemetry import TelemetryPublisher

        self.tel = TelemetryPublisher(cfg["run_id"], cfg["zenoh_connect"])
        self.link = _make_link(cfg)
        self.stats = LoopStats(latency_us=[])
        self.ctrl = {"mode": 0, "id_state": 0, "case_id": 0, "id_error": None,
                     "step_time_us": None, "deadline_misses": 0}
        self.last_mode = 0

    def _event(self, k: int, kind: str, detail: str) -> None:
        self.tel.event({"k": k, "t": k * DT, "kind": kind, "detail": detail})

    def _absorb_status(self, k: int, statuses: list[Any]) -> None:
        for s in statuses:
            self.ctrl.update({"mode": s.mode, "id_state": s.id_state, "case_id": s.case_id,
                              "deadline_misses": s.deadline_misses,
                              "step_time_us": s.step_time_us})
            if s.id_error is not None:
                self.ctrl["id_error"] = s.id_error
        mode = int(self.ctrl["mode"])
        if mode != self.last_mode:
            names = ["off", "armed", "identifying", "active", "logged_off", "fault"]
            label = names[mode] if 0 <= mode < len(names) else str(mode)
            kind = "switch_on" if mode == 2 and self.last_mode in (1, 4) else f"mode_{label}"
            self._event(k, kind, f"controller mode {label}")
            self.last_mode = mode

    def _publish(self, k: int, y_wire: dict[str, float], u_cmd: np.ndarray, fresh: bool,
                 latency_us: float | None) -> None:
        pos = self.dyn.surface_pos_deg
        self.tel.sample({
            "k": k, "t": k * DT,
            "y": {n: float(y_wire[n]) for n in SENSORS},
            "u_cmd": {s: float(u_cmd[i]) for i, s in enumerate(SURFACES)},
            "u_pos": {s: float(pos[i]) for i, s in enumerate(SURFACES)},
            "ctrl": dict(self.ctrl),
            "link": {"cmd_fresh": fresh, "cmd_latency_us": latency_us,
                     **self.link.counters()},
        })

    def _sense(self) -> dict[str, float]:
        y = self.dyn.sense()
        vals = {n: 0.0 for n in SENSORS}
        for i, spec in enumerate(self.case.sensors):
            vals[spec.name] = float(y[i])
        if self.case.n_outputs < len(SENSORS):
            # This case has no rigid-body states: the fuselage sensors read noise about 0.
            rng = self.dyn.rng
            for name in SENSORS[self.case.n_outputs:]:
                vals[name] = float(np.round(rng.standard_normal() * 0.01 / 0.005) * 0.005)
        return vals

    def run(self) -> int:
        reason = "completed"
        rc = 0
        u = np.zeros(4)
        lost_at: int | None = None
        grace = round(float(self.cfg.get("controller_lost_grace_s", 0.5)) / DT)
        timeout = float(self.cfg.get("lockstep_timeout_s", 2.0))
        missed_run = 0
        neutral_after = int(self.cfg.get("neutral_after_missed", 3))
        t0 = time.monotonic()
        k = 0
        for k in range(self.n_samples):
            y = self._sense()
            tick_start = t0 + k * DT
            if self.mode == "realtime":
                now = time.monotonic()
                if now < tick_start:
                    time.sleep(tick_start - now)
                elif now - tick_start > DT:
                    self.stats.overruns += 1
            sent_ns = time.monotonic_ns()
            y_wire = self.link.send_sensors(k, k * DT, y)
            got = None
            if lost_at is None:
                deadline = (time.monotonic() + timeout if self.mode == "lockstep"
                            else tick_start + DT)
                while got is None:
                    remaining = deadline - time.monotonic()
                    if remaining <= 0:
                        break
                    cmds, stats = self.link.poll(remaining)
                    self._absorb_status(k, stats)
                    for c in cmds:
                        if _echo_matches(c.echo, k, self.link.echo_modulus):
                            got = c
                # drain the status that the controller sends with the command
                if got is not None:
                    _, stats = self.link.poll(0.0)
                    self._absorb_status(k, stats)
            latency = None
            if got is not None:
                u = np.array(got.u_deg, dtype=float)
                latency = (got.rx_ns - sent_ns) / 1e3
                assert self.stats.latency_us is not None
                self.stats.latency_us.append(latency)
                self.stats.commands_fresh += 1
                missed_run = 0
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
            self._publish(k, y_wire, u, got is not None, latency)
            self.dyn.step(u)
            if lost_at is not None and k - lost_at >= grace:
                reason = "controller_lost"
                rc = 3
                break
            if lost_at is not None and self.mode == "realtime" and got is not None:
                lost_at = None  # it came back
        wall = time.monotonic() - t0
        lat = np.array(self.stats.latency_us or [np.nan])
        self.tel.end({
            "k": k, "t": k * DT, "reason": reason, "samples": k + 1,
            "wall_time_s": wall, "real_time_factor": (k + 1) * DT / max(wall, 1e-9),
            "commands_fresh": self.stats.commands_fresh,
            "commands_stale": self.stats.commands_stale,
            "commands_missing": self.stats.commands_missing,
            "plant_overruns": self.stats.overruns,
            "latency_us_p50": float(np.nanpercentile(lat, 50)),
            "latency_us_p99": float(np.nanpercentile(lat, 99)),
            "latency_us_max": float(np.nanmax(lat)),
            "link_counters": self.link.counters(),
            "lost_at_k": lost_at,
        })
        return rc

    def close(self) -> None:
        self.link.close()
        self.tel.close()


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1:
        print("usage: python -m plant_server.server CONFIG.json", file=sys.stderr)
        return 2
    try:
        cfg = json.loads(Path(args[0]).read_text())
        server = PlantServer(cfg)
    except (OSError, ValueError, KeyError) as exc:
        print(f"plant_server: bad configuration {args[0]}: {exc}", file=sys.stderr)
        return 2
    try:
        return server.run()
    finally:
        server.close()


if __name__ == "__main__":
    raise SystemExit(main())
