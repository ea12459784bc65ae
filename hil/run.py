"""`hil run`: one scenario, end to end, with every output file of DESIGN section 5.

Processes: the telemetry recorder (here), the C controller `ase_rac` and the plant server,
each its own process. The runner engages the controller over MAVLink as a ground station
(COMMAND_LONG MAV_CMD_ASE_ENGAGE, answered by COMMAND_ACK), starts the plant, watches both,
and turns the recording into the time series, metrics, plots and report.

After engaging, the runner hands its ground-station port to the plant, which sends the
timeline's pilot engage/disengage at exact samples and records the controller's status
counters. The runner serves the plant's requests to kill and restart the controller
(timeline events) over a Unix socket pair: the runner owns the processes, the plant owns time.

Ports: every run leases its four loopback ports (Zenoh TCP, controller / plant / ground
station UDP) from a range outside the kernel's ephemeral range, each held by an flock on
``$TMPDIR/ase-hil-ports-<uid>/<port>.lock`` for the run's lifetime (released and removed at
its end; a crashed run's lock goes with its process), so parallel runs (``hil suite --jobs
N``, pytest-xdist) never collide and no OS-assigned port can take one meanwhile.
"""

from __future__ import annotations

import fcntl
import json
import os
import random
import select
import shlex
import signal
import socket
import subprocess
import sys
import tempfile
import time
import uuid
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from hil import metrics
from hil.scenario import Scenario, ScenarioError, load_scenario, with_overrides

ROOT = Path(__file__).resolve().parents[1]
CONTROLLER_BIN = ROOT / "build" / "firmware_c" / "ase_rac"
DT = 1.0 / 80.0
ENV_IN_VM = "ASE_HIL_IN_VM"


class RigError(RuntimeError):
    """A rig failure (a process died or stalled, a tool is missing); exit code 2."""


class ScenarioRunError(RigError, ScenarioError):
    """The scenario cannot run as asked (e.g. a CAN-only event with --link mavlink): bad
    input, exit code 2 (a RigError too, so callers that catch only RigError exit 2)."""


Progress = Callable[[str, float], None]
"""progress(phase, fraction of the run's plant time recorded)"""


@dataclass
class RunOptions:
    scenario_path: Path
    link: str | None = None
    mode: str | None = None
    open_loop: bool = False
    seed: int | None = None
    out: Path | None = None
    reference: bool = True          # closed-loop runs also fly the open-loop reference
    iface: str = "vcan0"
    quiet: bool = False
    duration_s: float | None = None                   # override the scenario's duration
    params: Mapping[str, float] | None = None         # merged over the controller params
    events: Sequence[Mapping[str, Any]] | None = None  # appended to the timeline
    progress: Progress | None = None


@dataclass
class RunResult:
    out: Path
    summary: dict[str, Any]
    series: dict[str, np.ndarray] = field(default_factory=dict)
    events: list[dict[str, Any]] = field(default_factory=list)
    reference: dict[str, np.ndarray] | None = None      # the open-loop reference series
    scenario: Scenario | None = None                    # as flown (overrides applied)

    @property
    def passed(self) -> bool:
        return bool(self.summary["passed"])


def _slow_factor() -> float:
    """Wall-clock timeouts stretch inside the emulated VM (Python there is ~60x slower)."""
    return 40.0 if os.environ.get(ENV_IN_VM) else 1.0


def _say(opts: RunOptions, msg: str) -> None:
    if not opts.quiet:
        print(msg, file=sys.stderr, flush=True)


# ----------------------------------------------------------------------------- ports

def _lease_range() -> tuple[int, int]:
    """A port range the kernel never hands out by itself (outside ip_local_port_range)."""
    try:
        lo, hi = (int(x) for x in
                  Path("/proc/sys/net/ipv4/ip_local_port_range").read_text().split())
    except (OSError, ValueError):
        lo, hi = 32768, 60999
    if lo - 1 - 10000 >= 2000:
        return 10000, lo - 1
    if 65535 - (hi + 1) >= 2000:
        return hi + 1, 65535
    return lo, hi          # no room outside: the locks still keep our own runs apart


def _port_free(port: int) -> bool:
    for kind in (socket.SOCK_DGRAM, socket.SOCK_STREAM):
        with socket.socket(socket.AF_INET, kind) as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                return False
    return True


class PortLease:
    """Loopback ports reserved for one run (see the module docs); `release` frees them."""

    def __init__(self, n: int) -> None:
        lock_dir = Path(tempfile.gettempdir()) / f"ase-hil-ports-{os.getuid()}"
        lock_dir.mkdir(mode=0o700, exist_ok=True)
        lo, hi = _lease_range()
        rng = random.SystemRandom()
        self._fds: list[int] = []
        self._paths: list[Path] = []
        self.ports: list[int] = []
        for _ in range(5000):
            if len(self.ports) == n:
                return
            port = rng.randint(lo, hi)
            if port in self.ports:
                continue
            path = lock_dir / f"{port}.lock"
            fd = os.open(path, os.O_CREAT | os.O_RDWR, 0o600)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                os.close(fd)
                continue
            try:   # the holder before us may have unlinked it: then this lock is void
                same = os.fstat(fd).st_ino == os.stat(path).st_ino
            except FileNotFoundError:
                same = False
            if not same or not _port_free(port):
                os.close(fd)
                continue
            self._fds.append(fd)
            self._paths.append(path)
            self.ports.append(port)
        self.release()
        raise RigError(f"could not lease {n} free loopback ports in {lo}..{hi}")

    def release(self) -> None:
        """Unlink the lock files (still holding their locks), then drop the locks."""
        for fd, path in zip(self._fds, self._paths, strict=True):
            try:
                path.unlink()
            except FileNotFoundError:
                pass
            os.close(fd)
        self._fds.clear()
        self._paths.clear()

    def __enter__(self) -> PortLease:
        return self

    def __exit__(self, *_exc: object) -> None:
        self.release()


# ----------------------------------------------------------------------------- series files

SURFACES = ("ail", "tef", "ilef", "olef")
EXTRA_LAYOUT: tuple[tuple[str, tuple[str, ...]], ...] = (
    *((f"u.{s}.rate", ("u_rate", s)) for s in SURFACES),
    *((f"u.{s}.in", ("u_in", s)) for s in SURFACES),
    *((f"ctrl.{c}", ("ctrl", c)) for c in ("crc_errors", "counter_errors", "rx_errors",
                                             "sensor_timeouts")),
    ("ctrl.case_id", ("ctrl", "case_id")),
    ("link.sensor_sent", ("link", "sensor_sent")),
    ("link.sensor_valid", ("link", "sensor_valid")),
    ("link.rx_errors", ("link", "rx_errors")),
    ("fault.active", ("fault", "active")),
    ("fault.controller_down", ("fault", "controller_down")),
    ("fault.gust_mps", ("fault", "gust_mps")),
    ("pilot.stick_in", ("pilot", "stick_in")),
    ("ev.count", ("ev",)),
)
"""Columns appended to timeseries.csv after hil.timeseries.COLUMNS (all deterministic in
lockstep): surface rates (deg/s) and actuator inputs (controller command after the
effectiveness loss plus excitations), the controller's status counters, whether the sensor
frame went out and its validity mask, the plant side's receive errors, the number of faults
in force, the gust velocity, the roll stick, and the number of timeline events at the sample
(the events themselves: summary.json "events", events.csv)."""
TIMING_LAYOUT: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("t", ("t",)), ("k", ("k",)),
    ("ctrl.step_time_us", ("ctrl", "step_time_us")),
    ("ctrl.step_time_max_us", ("ctrl", "step_time_max_us")),
    ("ctrl.deadline_misses", ("ctrl", "deadline_misses")),
    ("link.cmd_latency_us", ("link", "cmd_latency_us")),
)
"""timing.csv: the wall-clock dependent columns, kept out of the deterministic series."""
DERIVED = ("tip", "tip_env")
"""Derived signals expectations can name: max(|tip LE|, |tip TE|) and its 0.25 s envelope."""


def known_columns() -> tuple[str, ...]:
    from hil.timeseries import COLUMNS

    return (*COLUMNS, *(c for c, _ in EXTRA_LAYOUT), *(c for c, _ in TIMING_LAYOUT[2:]),
            *DERIVED)


def write_series(samples: list[dict[str, Any]], events: list[dict[str, Any]], out: Path) -> int:
    """timeseries.csv (hil.timeseries columns + EXTRA_LAYOUT), timing.csv and events.csv."""
    from hil.timeseries import format_cell, lookup, write_timeseries_csv

    path = out / "timeseries.csv"
    n = write_timeseries_csv(samples, path)
    lines = path.read_text(encoding="ascii").splitlines()
    extra_head = ",".join(c for c, _ in EXTRA_LAYOUT)
    rows = [lines[0] + "," + extra_head]
    for line, smp in zip(lines[1:], samples, strict=True):
        rows.append(line + "," + ",".join(format_cell(lookup(smp, p), c)
                                          for c, p in EXTRA_LAYOUT))
    path.write_text("\n".join(rows) + "\n", encoding="ascii")
    with (out / "timing.csv").open("w", encoding="ascii") as fh:
        fh.write(",".join(c for c, _ in TIMING_LAYOUT) + "\n")
        for smp in samples:
            fh.write(",".join(format_cell(lookup(smp, p), c) for c, p in TIMING_LAYOUT)
                     + "\n")
    with (out / "events.csv").open("w", encoding="utf-8") as fh:
        import csv

        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["t", "k", "kind", "source", "detail"])
        for ev in events:
            w.writerow([format_cell(ev.get("t")), ev.get("k", ""), ev.get("kind", ""),
                        ev.get("source", "plant"), ev.get("detail", "")])
    return n


def read_series(out: Path) -> dict[str, np.ndarray]:
    """timeseries.csv with timing.csv's columns merged in (same samples)."""
    from hil.timeseries import read_timeseries_csv

    ts = read_timeseries_csv(out / "timeseries.csv")
    tpath = out / "timing.csv"
    if tpath.is_file():
        tm = read_timeseries_csv(tpath)
        if tm["k"].shape == ts["k"].shape and np.array_equal(tm["k"], ts["k"]):
            for c, v in tm.items():
                ts.setdefault(c, v)
    return ts


# ----------------------------------------------------------------------------- processes

def _gcs_engage(gcs_port: int, controller_port: int, engage: bool, timeout_s: float) -> None:
    from hil.links.mavlink_codec import COMPID_GCS, SYSID_CONTROLLER, SYSID_GCS, MavEndpoint

    ep = MavEndpoint(("127.0.0.1", gcs_port), ("127.0.0.1", controller_port), SYSID_GCS,
                     COMPID_GCS)
    try:
        from hil.generated import ase_hil_mavlink as mav

        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            ep.send(ep.mav.command_long_encode(SYSID_CONTROLLER, 0, mav.MAV_CMD_ASE_ENGAGE, 0,
                                               1.0 if engage else 0.0, 0, 0, 0, 0, 0, 0))
            t_end = time.monotonic() + 0.5
            while time.monotonic() < t_end:
                for m in ep.poll(0.1):
                    if m.get_type() == "COMMAND_ACK" and m.command == mav.MAV_CMD_ASE_ENGAGE:
                        if m.result != mav.MAV_RESULT_ACCEPTED:
                            raise RigError(f"controller refused MAV_CMD_ASE_ENGAGE "
                                           f"(result {m.result})")
                        return
        raise RigError(f"controller did not acknowledge MAV_CMD_ASE_ENGAGE within "
                       f"{timeout_s:g} s (MAVLink UDP 127.0.0.1:{controller_port})")
    finally:
        ep.close()


def _describe_exit(proc: subprocess.Popen[bytes], name: str) -> str:
    rc = proc.returncode
    if rc is None:
        return f"{name} (pid {proc.pid}) still running"
    if rc < 0:
        return f"{name} (pid {proc.pid}) was killed by signal {signal.Signals(-rc).name}"
    return f"{name} (pid {proc.pid}) exited with code {rc}"


def _stop(proc: subprocess.Popen[bytes] | None, grace_s: float = 3.0) -> None:
    if proc is None or proc.poll() is not None:
        return
    proc.send_signal(signal.SIGTERM)
    try:
        proc.wait(grace_s)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(5.0)


def _tail(path: Path, n: int = 6) -> str:
    try:
        lines = path.read_text(errors="replace").strip().splitlines()
    except OSError:
        return ""
    return "\n    ".join(lines[-n:])


class _Controller:
    """The controller process of one run; the plant may ask to kill and restart it."""

    def __init__(self, cmd: list[str], log: Path) -> None:
        self.cmd = cmd
        self.log = log
        self.proc: subprocess.Popen[bytes] | None = None
        self.planned_down = False
        self.starts = 0

    def start(self, note: str | None = None) -> subprocess.Popen[bytes]:
        with self.log.open("ab" if self.starts else "wb") as fh:
            if note:
                fh.write(f"--- {note} ---\n".encode())
                fh.flush()
            self.proc = subprocess.Popen(self.cmd, stdout=fh, stderr=subprocess.STDOUT)
        self.starts += 1
        self.planned_down = False
        return self.proc

    def kill(self) -> str:
        proc = self.proc
        if proc is None or proc.poll() is not None:
            raise RigError("the controller is not running")
        proc.send_signal(signal.SIGKILL)
        proc.wait(10.0)
        self.planned_down = True
        return f"controller ase_rac (pid {proc.pid}) killed with SIGKILL"

    def serve(self, sock: socket.socket) -> None:
        """Answer one request of the plant (kill / restart) on the rig control channel."""
        data = sock.recv(65536)
        if not data:
            return
        req = json.loads(data)
        op, k = req.get("op"), int(req.get("k", -1))
        try:
            if op == "kill":
                rep: dict[str, Any] = {"ok": True, "detail": self.kill()}
            elif op == "restart":
                proc = self.start(f"restarted at sample {k} (t = {k * DT:.4f} s)")
                rep = {"ok": True, "detail": f"controller ase_rac restarted (pid {proc.pid})"}
            else:
                rep = {"ok": False, "error": f"unknown request {op!r}"}
        except (RigError, OSError, subprocess.TimeoutExpired) as exc:
            rep = {"ok": False, "error": str(exc)}
        sock.sendall(json.dumps(rep).encode())


def fly(scn: Scenario, opts: RunOptions, out: Path, open_loop: bool) -> dict[str, Any]:
    """Fly one run into `out`; returns the raw results (samples, events, end, timing)."""
    from hil.telemetry import TelemetryRecorder, read_mcap, tcp_endpoint

    link = opts.link or scn.scenario.link
    mode = opts.mode or scn.scenario.mode
    seed = scn.scenario.seed if opts.seed is None else opts.seed
    out.mkdir(parents=True, exist_ok=True)
    if not CONTROLLER_BIN.is_file():
        raise RigError(f"controller binary {CONTROLLER_BIN} not found: run `make build`")
    slow = _slow_factor()
    run_id = f"{scn.scenario.name}-{uuid.uuid4().hex[:8]}"
    lease = PortLease(4)
    zport, ctrl_port, plant_port, gcs_port = lease.ports
    mcap_path = out / "recording.mcap"
    recorder: TelemetryRecorder | None = None
    ctrl: _Controller | None = None
    plant: subprocess.Popen[bytes] | None = None
    failure: str | None = None
    rig_sock, rig_child = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
    n_samples = max(1, round(scn.scenario.duration_s / DT))
    phase = "open-loop" if open_loop else "closed-loop"
    cmd = [str(CONTROLLER_BIN), "--case", scn.controller.model or scn.scenario.case,
           "--link", link,
           "--mode", mode, "--mav-bind", f"127.0.0.1:{ctrl_port}",
           "--gcs-peer", f"127.0.0.1:{gcs_port}", "--idle-timeout-s", "0"]
    if link == "can":
        cmd += ["--iface", opts.iface]
    else:
        cmd += ["--plant-peer", f"127.0.0.1:{plant_port}"]
    for name, value in sorted(scn.controller.params.items()):
        cmd += ["--param", f"{name}={value:g}"]
    try:
        recorder = TelemetryRecorder(run_id, tcp_endpoint(zport), mcap_path)
        ctrl_log = out / "controller.log"
        ctrl = _Controller(cmd, ctrl_log)
        proc = ctrl.start()
        if scn.controller.engage and not open_loop:
            try:
                _gcs_engage(gcs_port, ctrl_port, True, 10.0 * slow)
            except RigError as exc:
                if proc.poll() is not None:
                    raise RigError(f"{_describe_exit(proc, 'controller ase_rac')} at start:\n"
                                   f"    {_tail(ctrl_log)}") from exc
                raise
        cfg = {
            "case": scn.scenario.case, "duration_s": scn.scenario.duration_s, "seed": seed,
            "initial_modal_m": scn.initial.modal_amplitude_m,
            "initial_critical_m": scn.initial.critical_mode_m, "mode": mode,
            "fcs": scn.plant.fcs,
            "run_id": run_id, "zenoh_connect": tcp_endpoint(zport),
            "lockstep_timeout_s": 2.0 * slow, "controller_lost_grace_s": 0.5,
            "status_wait_s": 0.05 * slow, "slow_factor": slow,
            "link": ({"kind": "can", "iface": opts.iface} if link == "can" else
                     {"kind": "mavlink", "plant_port": plant_port,
                      "controller_port": ctrl_port}),
            "gcs": {"port": gcs_port, "controller_port": ctrl_port},
            "rig_fd": rig_child.fileno(), "rig_timeout_s": 30.0 * slow,
            "open_loop": open_loop,
            "events": scn.plant_events(),
        }
        cfg_path = out / "plant_config.json"
        cfg_path.write_text(json.dumps(cfg, indent=1) + "\n")
        plant_log = out / "plant.log"
        with plant_log.open("wb") as fh:
            plant = subprocess.Popen([sys.executable, "-m", "plant_server.server",
                                      str(cfg_path)], stdout=fh, stderr=subprocess.STDOUT,
                                     cwd=ROOT, pass_fds=(rig_child.fileno(),))
        rig_child.close()
        budget = (scn.scenario.duration_s * (1.5 if mode == "realtime" else 1.0) + 60.0) * slow
        t_start = time.monotonic()
        while plant.poll() is None:
            if time.monotonic() - t_start > budget:
                failure = (f"plant_server stalled: no end after {budget:.0f} s of wall time "
                           f"(recorded {recorder.stats().samples} samples)")
                break
            ready, _, _ = select.select([rig_sock], [], [], 0.05)
            if ready:
                ctrl.serve(rig_sock)
            if opts.progress is not None:
                opts.progress(phase, min(1.0, recorder.stats().samples / n_samples))
        recorder.wait_end(5.0 * slow)
        cur = ctrl.proc
        assert cur is not None
        if failure is None and plant.returncode == 3:
            last = recorder.stats().last_k
            what = (_describe_exit(cur, "controller ase_rac") if cur.poll() is not None
                    else f"controller ase_rac (pid {cur.pid}) stopped answering")
            failure = (f"{what}; the plant got no command for sample {last} "
                       f"(t = {0 if last is None else last * DT:.3f} s), commanded the "
                       f"surfaces to neutral and ended the run")
        elif failure is None and plant.returncode != 0:
            failure = (f"{_describe_exit(plant, 'plant_server')}:\n    {_tail(plant_log)}")
    finally:
        _stop(plant)
        if ctrl is not None:
            _stop(ctrl.proc)
        rig_sock.close()
        rig_child.close()
        stats = recorder.close() if recorder is not None else None
        lease.release()
    if opts.progress is not None:
        opts.progress(phase, 1.0)
    samples, events, end = read_mcap(mcap_path)
    return {"samples": samples, "events": events, "end": end, "failure": failure,
            "recorder": stats.as_dict() if stats is not None else {}, "link": link,
            "mode": mode, "seed": seed, "controller_cmd": shlex.join(cmd)}


# ----------------------------------------------------------------------------- judging

TIP = ("y.tip_accel_le", "y.tip_accel_te")


def column(ts: Mapping[str, np.ndarray], name: str) -> np.ndarray:
    """A recorded column or a derived one (`tip`, `tip_env`); KeyError names the known ones."""
    if name in ts:
        return np.asarray(ts[name], dtype=float)
    if name in ("tip", "tip_env"):
        tip = np.maximum(np.abs(ts[TIP[0]]), np.abs(ts[TIP[1]]))
        return tip if name == "tip" else metrics.envelope(tip, DT, 0.25)
    raise KeyError(f"no column {name!r} in the time series (known: "
                   f"{', '.join([*ts, *DERIVED])})")


def _surface_rate(ts: Mapping[str, np.ndarray], s: str) -> np.ndarray:
    if f"u.{s}.rate" in ts:
        return np.asarray(ts[f"u.{s}.rate"], dtype=float)
    pos = np.asarray(ts[f"u.{s}.pos"], dtype=float)
    return np.concatenate(([0.0], np.diff(pos) / DT))


def compute_metrics(ts: dict[str, np.ndarray], closed: bool) -> dict[str, float]:
    t = ts["t"]
    tip = column(ts, "tip")
    env = metrics.envelope(tip, DT, 0.25)
    out: dict[str, float] = {
        "max_tip_accel_g": float(np.nanmax(tip)),
        "max_surface_deg": float(max(np.nanmax(np.abs(ts[f"u.{s}.pos"])) for s in SURFACES)),
        "max_surface_rate_deg_s": float(max(np.nanmax(np.abs(_surface_rate(ts, s)))
                                            for s in SURFACES)),
        "duration_s": float(t[-1] + DT),
    }
    final = metrics.lco_sustained(t, env, t[-1] - 2.0)
    out["final_envelope_g"] = float(final.mean)
    if not closed:
        out["lco_amplitude_g"] = float(final.mean)
        out["lco_amplitude_variation"] = float(final.rel_variation)
        return out
    mode = ts["ctrl.mode"]
    t_on = metrics.first_time(t, (mode == 2) | (mode == 3))
    if t_on is None:
        return out
    out["switch_on_t_s"] = float(t_on)
    ts_abs = metrics.suppression_time(t, env, t_on, ratio=0.1)
    if ts_abs is not None:
        out["suppression_time_s"] = float(ts_abs - t_on)
    err = ts["ctrl.id_error"]
    t_id = metrics.first_time(t, (t >= t_on) & (err < 0.05))
    if t_id is not None:
        out["identification_time_s"] = float(t_id - t_on)
    return out


def _event_time(events: Sequence[Mapping[str, Any]], kind: str) -> float | None:
    for ev in events:
        if ev.get("kind") == kind and ev.get("source") == "timeline" and not ev.get("skipped"):
            return float(ev["t"])
    return None


def _window_text(e: Any) -> str:
    if e.from_s is None and e.to_s is None:
        return ""
    lo = "start" if e.from_s is None else f"{e.from_s:g}"
    hi = "end" if e.to_s is None else f"{e.to_s:g}"
    return f", t in [{lo}, {hi}] s"


def _within_row(e: Any, label: str, meas: float | None, note: str | None = None
                ) -> dict[str, Any]:
    row = {"name": label, "limit": e.seconds, "measured": meas,
           "passed": meas is not None and e.seconds is not None and meas <= e.seconds}
    if note:
        row["note"] = note
    return row


def judge(scn: Scenario, m: dict[str, float], closed: bool,
          ts: Mapping[str, np.ndarray] | None = None,
          events: Sequence[Mapping[str, Any]] = (),
          ref: Mapping[str, np.ndarray] | None = None,
          rbf: tuple[Mapping[str, np.ndarray] | None, str] | None = None
          ) -> list[dict[str, Any]]:
    """One row per expectation that applies to this run (closed/open), with its verdict.

    `ts` is the run's series (needed by windows, events and signal expectations), `events`
    its events, `ref` the open-loop reference series, `rbf` the baseline rigid-body flight
    (rigid_body_match; `rbf_baseline_series`, computed here if needed and not given)."""
    rows: list[dict[str, Any]] = []
    for e in scn.expect:
        if (e.when == "closed" and not closed) or (e.when == "open" and closed):
            continue
        win = None
        if ts is not None:
            win = metrics.window_mask(ts["t"], e.from_s, e.to_s)
        if e.kind in ("suppressed_within", "identified_within") and e.after != "switch_on":
            rows.append(_after_event(e, ts, events))
        elif e.kind == "suppressed_within":
            meas = m.get("suppression_time_s")
            t_on = m.get("switch_on_t_s")
            if ts is not None and t_on is not None and (e.to_s is not None or e.ratio != 0.1):
                # the expectation's own ratio, and staying below until to_s (not the end)
                sel = metrics.window_mask(ts["t"], None, e.to_s)
                t_sup = metrics.suppression_time(ts["t"][sel], column(ts, "tip_env")[sel],
                                                 t_on, ratio=e.ratio)
                meas = None if t_sup is None else t_sup - t_on
            rows.append(_within_row(e, f"suppressed below {e.ratio:.0%} of peak within (s)"
                                       f"{_window_text(e)}", meas))
        elif e.kind == "identified_within":
            rows.append(_within_row(e, "identified (MPE error < 5 %) within (s)",
                                    m.get("identification_time_s")))
        elif e.kind == "switch_on_within":
            rows.append(_within_row(e, "switch-on within (s)", m.get("switch_on_t_s")))
        elif e.kind == "max_tip_accel_g":
            meas = (m["max_tip_accel_g"] if win is None or ts is None or win.all() else
                    metrics.statistic(column(ts, "tip")[win], "max"))
            rows.append({"name": f"max wing-tip acceleration (g){_window_text(e)}",
                         "limit": e.limit, "measured": meas,
                         "passed": meas is not None and e.limit is not None and meas <= e.limit})
        elif e.kind in ("max_surface_deg", "max_surface_rate_deg_s"):
            rows.append(_surface_row(e, m, ts, win))
        elif e.kind == "lco_amplitude_g":
            meas = m.get("lco_amplitude_g")
            rows.append({"name": "sustained LCO amplitude (g)", "limit": [e.low, e.high],
                         "measured": meas, "passed": meas is not None
                         and (e.low is None or meas >= e.low)
                         and (e.high is None or meas <= e.high)})
        elif e.kind == "rigid_body_match":
            if rbf is None and e.reference == "rbf_baseline" and ts is not None:
                rbf = rbf_baseline_series(scn, ts)
            rows.append(_rigid_body_row(e, ts, ref, win, rbf or (None, "")))
        elif e.kind == "signal":
            rows.append(_signal_row(e, ts, win))
    return rows


def _after_event(e: Any, ts: Mapping[str, np.ndarray] | None,
                 events: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    what = (f"suppressed below {e.ratio:.0%} of peak" if e.kind == "suppressed_within"
            else "identified (MPE error < 5 %)")
    label = f"{what} within (s) after {e.after}"
    t_ref = _event_time(events, e.after)
    if ts is None or t_ref is None:
        return _within_row(e, label, None, f"no {e.after} event in the run")
    t = ts["t"]
    if e.kind == "suppressed_within":
        t_sup = metrics.suppression_after(t, column(ts, "tip_env"), t_ref, e.ratio)
        return _within_row(e, label, None if t_sup is None else t_sup - t_ref)
    mode = ts["ctrl.mode"]
    on = (mode == 2) | (mode == 3)
    t_id = metrics.first_time(t, (t >= t_ref - 1e-9) & on & (ts["ctrl.id_error"] < 0.05))
    return _within_row(e, label, None if t_id is None else t_id - t_ref)


def _surface_row(e: Any, m: Mapping[str, float], ts: Mapping[str, np.ndarray] | None,
                 win: np.ndarray | None) -> dict[str, Any]:
    rate = e.kind == "max_surface_rate_deg_s"
    surfaces = (e.surface,) if e.surface else SURFACES
    label = (f"max surface {'rate (deg/s)' if rate else 'deflection (deg)'}"
             f"{' ' + e.surface if e.surface else ''}{_window_text(e)}")
    if ts is None:
        meas: float | None = m.get(e.kind)
    else:
        vals = [np.abs(_surface_rate(ts, s) if rate else np.asarray(ts[f"u.{s}.pos"]))
                for s in surfaces]
        if win is not None:
            vals = [v[win] for v in vals]
        meas = None if vals[0].size == 0 else float(max(np.max(v) for v in vals))
    return {"name": label, "limit": e.limit, "measured": meas,
            "passed": meas is not None and e.limit is not None and meas <= e.limit}


def rbf_baseline_series(scn: Scenario, ts: Mapping[str, np.ndarray]
                        ) -> tuple[dict[str, np.ndarray] | None, str]:
    """The baseline rigid-body flight on this run's stick (hil.rbf_baseline) with its time
    column, or None and why: computed once per run, for rigid_body_match and the plots."""
    from hil import rbf_baseline
    from hil.scenario import _load_case_ref

    if not scn.plant.fcs:
        return None, "the baseline FCS is off ([plant] fcs = false)"
    try:
        case = _load_case_ref(scn.case_ref(scn.scenario.case))
        if case.fcs_k is None:
            return None, f"case {case.name} has no baseline FCS"
        out = rbf_baseline.response(case, column(ts, "pilot.stick_in"))
    except (OSError, ValueError, KeyError) as exc:
        return None, str(exc)
    out["t"] = np.asarray(ts["t"], dtype=float)
    return out, ""


def _rigid_body_row(e: Any, ts: Mapping[str, np.ndarray] | None,
                    ref: Mapping[str, np.ndarray] | None, win: np.ndarray | None,
                    rbf: tuple[Mapping[str, np.ndarray] | None, str]) -> dict[str, Any]:
    what = {"open_loop": "the open-loop reference",
            "rbf_baseline": "the baseline rigid-body flight"}.get(e.reference, e.reference)
    label = f"rigid-body response {e.signal}: RMS difference from {what} (ratio){_window_text(e)}"
    row: dict[str, Any] = {"name": label, "limit": e.limit, "measured": None, "passed": False}
    if ts is None:
        row["note"] = "no time series"
        return row
    y = column(ts, e.signal)
    if e.reference == "open_loop":
        if ref is None:
            row["note"] = "no open-loop reference run (flown without --no-reference only)"
            return row
        r = column(ref, e.signal)
    elif e.reference == "rbf_baseline":
        base, why = rbf
        if base is None or e.signal not in base:   # judged failed, with the reason
            row["note"] = f"no baseline rigid-body flight: {why or e.signal}"
            return row
        r = base[e.signal]
    else:
        r = column(ts, e.reference)
    n = min(y.size, r.size)
    sel = np.ones(n, dtype=bool) if win is None else win[:n]
    meas = metrics.rms_ratio(y[:n][sel], r[:n][sel])
    row.update({"measured": meas,
                "passed": meas is not None and e.limit is not None and meas <= e.limit})
    return row


def _signal_row(e: Any, ts: Mapping[str, np.ndarray] | None, win: np.ndarray | None
                ) -> dict[str, Any]:
    label = f"{e.stat}({e.signal}){_window_text(e)}"
    row: dict[str, Any] = {"name": label, "limit": [e.low, e.high], "measured": None,
                           "passed": False}
    if ts is None:
        row["note"] = "no time series"
        return row
    y = column(ts, e.signal)
    meas = metrics.statistic(y if win is None else y[win], e.stat)
    row.update({"measured": meas, "passed": meas is not None and not np.isnan(meas)
                and (e.low is None or meas >= e.low) and (e.high is None or meas <= e.high)})
    if meas is None:
        row["note"] = "no samples in the window"
    return row


def _timing(raw: dict[str, Any], ts: dict[str, np.ndarray]) -> dict[str, Any]:
    end = raw["end"] or {}
    keys = ("real_time_factor", "wall_time_s", "latency_us_p50", "latency_us_p99",
            "latency_us_max", "commands_fresh", "commands_stale", "commands_missing",
            "plant_overruns", "samples_silent", "samples_controller_down", "error_frames_sent")
    out: dict[str, Any] = {k: end.get(k) for k in keys}
    out["recorder"] = raw["recorder"]
    return out


# ----------------------------------------------------------------------------- top level

def _vm_reexec(opts: RunOptions, argv: list[str]) -> int:
    from hil import vmlane

    missing = vmlane.ensure_vm_tools()
    if missing:
        raise RigError("the can lane needs SocketCAN; this kernel has none and the VM lane "
                       "is missing: " + "; ".join(missing))
    kernel = vmlane.find_kernel()
    print(f"host kernel has no CAN support: running the can lane inside a virtme-ng VM "
          f"({kernel.name}, vcan0)", file=sys.stderr, flush=True)
    cmd = [str(ROOT / ".venv" / "bin" / "hil"), *argv]
    res = vmlane.run_in_vm(cmd, cwd=ROOT, timeout_s=3000.0, env={ENV_IN_VM: "1"})
    sys.stderr.write(res.stderr)
    sys.stderr.flush()
    sys.stdout.write(res.stdout)
    return int(res.returncode)


def needs_vm(link: str) -> bool:
    if link != "can" or os.environ.get(ENV_IN_VM):
        return False
    from hil import vmlane

    return not vmlane.host_has_vcan()


def prepare_scenario(opts: RunOptions) -> Scenario:
    """The scenario as it will be flown: the file with the run's overrides, checked against
    the run's link (ScenarioError / ScenarioRunError with file, line and field)."""
    scn = load_scenario(opts.scenario_path)
    if opts.duration_s is not None or opts.params or opts.events:
        scn = with_overrides(scn, duration_s=opts.duration_s, params=opts.params,
                             events=opts.events)
    try:
        scn.check_link(opts.link or scn.scenario.link)
    except ScenarioError as exc:
        raise ScenarioRunError(str(exc)) from exc
    return scn


def _timeline_settings(scn: Scenario) -> dict[str, str]:
    out: dict[str, str] = {}
    for i, ev in enumerate(scn.timeline(), start=1):
        d = ev.model_dump(exclude_none=True)
        rest = " ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}"
                        for k, v in d.items() if k not in ("t", "kind"))
        out[f"event {i}"] = f"t = {ev.t:.4f} s {ev.kind} {rest}".strip()
    return out


def run_scenario(opts: RunOptions) -> RunResult:
    from hil.report import key_instants, write_plots, write_report_html

    scn = prepare_scenario(opts)
    out = opts.out or (ROOT / "runs" / f"{scn.scenario.name}-{time.strftime('%Y%m%d-%H%M%S')}")
    out.mkdir(parents=True, exist_ok=True)
    closed = not opts.open_loop
    ref_series = None
    if closed and opts.reference:
        _say(opts, f"[{scn.scenario.name}] open-loop reference run ...")
        ref = fly(scn, opts, out / "open_loop", open_loop=True)
        if ref["failure"]:
            raise RigError(f"open-loop reference run: {ref['failure']}")
        write_series(ref["samples"], ref["events"], out / "open_loop")
        ref_series = read_series(out / "open_loop")
    _say(opts, f"[{scn.scenario.name}] {'closed' if closed else 'open'}-loop run ...")
    raw = fly(scn, opts, out, open_loop=not closed)
    n = write_series(raw["samples"], raw["events"], out)
    series = read_series(out) if n else {}
    summary: dict[str, Any] = {
        "scenario": scn.scenario.name, "link": raw["link"], "mode": raw["mode"],
        "seed": raw["seed"], "open_loop": not closed,
    }
    if raw["failure"] or not n:
        summary.update({"passed": False, "error": raw["failure"] or "no samples recorded",
                        "metrics": {}, "expectations": [], "timing": _timing(raw, series),
                        "events": raw["events"]})
        (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
        if n:
            write_plots(series, ref_series, raw["events"], out)
        raise RigError(summary["error"])
    m = compute_metrics(series, closed)
    if ref_series is not None:
        ref_m = compute_metrics(ref_series, False)
        m["open_loop_lco_amplitude_g"] = ref_m["lco_amplitude_g"]
    rbf = rbf_baseline_series(scn, series)
    rows = judge(scn, m, closed, series, raw["events"], ref_series, rbf)
    settings: dict[str, Any] = {
        "case": scn.scenario.case, "duration_s": scn.scenario.duration_s,
        "controller_params": scn.controller.params, "controller_cmd": raw["controller_cmd"],
        "initial_modal_amplitude_m": scn.initial.modal_amplitude_m,
        "initial_critical_mode_m": scn.initial.critical_mode_m,
        "baseline_fcs": scn.plant.fcs,
    }
    if scn.event:
        settings["timeline"] = _timeline_settings(scn)
    summary.update({
        "passed": all(r["passed"] for r in rows),
        "metrics": m, "expectations": rows, "timing": _timing(raw, series),
        "settings": settings,
        "events": raw["events"],
    })
    (out / "summary.json").write_text(json.dumps(summary, indent=1, default=float) + "\n")
    plots = write_plots(series, ref_series, raw["events"], out, key_instants(summary),
                        baseline=rbf[0])
    write_report_html(summary, plots, out / "report.html")
    return RunResult(out=out, summary=summary, series=series, events=raw["events"],
                     reference=ref_series, scenario=scn)


__all__ = ["EXTRA_LAYOUT", "PortLease", "RigError", "RunOptions", "RunResult", "ScenarioError",
           "ScenarioRunError", "column", "known_columns", "needs_vm", "prepare_scenario",
           "read_series", "run_scenario", "write_series"]
