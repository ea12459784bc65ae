"""`hil run`: one scenario, end to end, with every output file of DESIGN section 5.

Processes: the telemetry recorder (here), the C controller `ase_rac` and the plant server,
each its own process. The runner engages the controller over MAVLink as a ground station
(COMMAND_LONG MAV_CMD_ASE_ENGAGE, answered by COMMAND_ACK), starts the plant, watches both,
and turns the recording into the time series, metrics, plots and report.

After engaging, the runner hands its ground-station port to the plant, which sends the
timeline's pilot engage/disengage at exact samples and records the controller's status
counters. The runner serves the plant's requests to kill and restart the controller
(timeline events) over a Unix socket pair: the runner owns the processes, the plant owns time.

Ports: every run leases its four loopback ports (hil/ports.py), so parallel runs never collide.
The time-series schema is hil/timeseries.py, the verdict hil/judge.py, the controller
process hil/controller_process.py: this module only orchestrates.
"""

from __future__ import annotations

import json
import os
import select
import shlex
import shutil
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

from ase_wire.names import DT
from ase_wire.plant_config import CanLinkConfig, GroundStationConfig, MavlinkLinkConfig, PlantConfig
from ase_wire.signing import KeyFileError, load_key, new_key_file
from ase_wire.telemetry import tcp_endpoint
from hil import vmlane
from hil.controller_log import read_controller_log
from hil.controller_process import (
    ControllerError,
    ControllerProcess,
    describe_exit,
    engage_controller,
    stop,
    tail,
)
from hil.cpu_pinning import LoopPinning
from hil.judge import compute_metrics, judge, pick_at_switch_on, rbf_baseline_series
from hil.live import LiveView
from hil.ports import PortLease, PortLeaseError
from hil.recorder import TelemetryRecorder, read_mcap
from hil.report import key_instants, write_plots, write_report_html
from hil.scenario import Scenario, ScenarioError, load_scenario, with_overrides
from hil.timeseries import read_series, write_series

ROOT = Path(__file__).resolve().parents[1]
CONTROLLER_BIN = ROOT / "build" / "firmware_c" / "ase_rac"
ENV_IN_VM = "ASE_HIL_IN_VM"


class RigError(RuntimeError):
    """A rig failure (a process died or stalled, a tool is missing); exit code 2."""


class ScenarioRunError(RigError, ScenarioError):
    """The scenario cannot run as asked (e.g. a CAN-only event with --link mavlink): bad
    input, exit code 2 (a RigError too, so callers that catch only RigError exit 2)."""


class OutDirError(ValueError):
    """--out cannot take this run (a file, or a folder holding files without --force): bad
    input, exit code 2."""


RUN_OUTPUTS: tuple[str, ...] = (
    "summary.json", "report.html", "plots", "recording.mcap", "timeseries.csv", "timing.csv",
    "events.csv", "controller.log", "plant.log", "plant_config.json", "open_loop",
    "candump.log")
"""What a run writes into its folder (open_loop/ holds the reference run's own): what --force
clears. tests/test_bad_input.py holds a run's folder to this list."""


def claim_out_dir(out: Path, force: bool, outputs: Sequence[str] = RUN_OUTPUTS) -> None:
    """Take `out` for a run before anything flies: a new or empty folder is taken; one holding
    files is refused unless `force` (a reused folder kept the last run's report.html beside a
    new failed summary), which clears a previous run's `outputs` from it. Other files stay:
    --force on a mistyped folder must not empty it, and the campaign runner keeps its case
    inputs and logs in the run's folder."""
    if out.exists() and not out.is_dir():
        raise OutDirError(f"--out {out} exists and is not a directory")
    held = sorted(p.name for p in out.iterdir()) if out.is_dir() else []
    if not held:
        return
    if not force:
        shown = ", ".join(held[:4]) + (", ..." if len(held) > 4 else "")
        raise OutDirError(f"--out {out} is not empty ({shown}): another folder, or --force to "
                          "replace the previous run's outputs there")
    for name in outputs:
        path = out / name
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path)
        elif path.exists() or path.is_symlink():
            path.unlink()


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
    case: str | None = None                           # fly this plant (name or case file)
    progress: Progress | None = None
    live: LiveView | None = None                      # serve the telemetry live (--live)
    capture_bus: bool = False       # the can lane: `candump -L` of the bus into candump.log
    mav_key: Path | None = None
    """The ground-station link's signing key file (ase_wire/signing.py); None: a fresh
    key per flight, in a private temporary folder removed after it."""
    pin_loop: bool = False
    """Lockstep: the plant and the controller on one CPU, the rig on the others
    (hil/cpu_pinning.py; for a run alone on the machine, e.g. the benchmark)."""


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


def start_candump(iface: str, path: Path, timeout_s: float) -> subprocess.Popen[bytes]:
    """`candump -L IFACE > PATH` (can-utils' log format: ``(time) iface id#data``, which
    canplayer replays and `cantools decode contracts/ase_hil.dbc` decodes), returned once
    its CAN socket is open, so that the run's first frame is in the capture."""
    exe = shutil.which("candump")
    if exe is None:
        raise RigError("--capture-bus needs candump (Debian package can-utils)")
    with path.open("wb") as fh:
        proc = subprocess.Popen([exe, "-L", iface], stdout=fh, stderr=subprocess.STDOUT)
    deadline = time.monotonic() + timeout_s
    fd_dir = Path(f"/proc/{proc.pid}/fd")
    while time.monotonic() < deadline and proc.poll() is None:
        try:
            if any(os.readlink(fd).startswith("socket:") for fd in fd_dir.iterdir()):
                return proc
        except OSError:
            pass
        time.sleep(0.01)
    stop(proc)
    raise RigError(f"candump -L {iface} did not open its socket within {timeout_s:g} s: "
                   f"{tail(path)}")


def fly(scn: Scenario, opts: RunOptions, out: Path, open_loop: bool) -> dict[str, Any]:
    """Fly one run into `out`; returns the raw results (samples, events, end, timing)."""

    link = opts.link or scn.scenario.link
    mode = opts.mode or scn.scenario.mode
    seed = scn.scenario.seed if opts.seed is None else opts.seed
    out.mkdir(parents=True, exist_ok=True)
    if not CONTROLLER_BIN.is_file():
        raise RigError(f"controller binary {CONTROLLER_BIN} not found: run `make build`")
    slow = _slow_factor()
    run_id = f"{scn.scenario.name}-{uuid.uuid4().hex[:8]}"
    try:
        lease = PortLease(4)
    except PortLeaseError as exc:
        raise RigError(str(exc)) from exc
    zport, ctrl_port, plant_port, gcs_port = lease.ports
    mcap_path = out / "recording.mcap"
    recorder: TelemetryRecorder | None = None
    ctrl: ControllerProcess | None = None
    plant: subprocess.Popen[bytes] | None = None
    candump: subprocess.Popen[bytes] | None = None
    failure: str | None = None
    rig_sock, rig_child = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
    n_samples = max(1, round(scn.scenario.duration_s / DT))
    phase = "open-loop" if open_loop else "closed-loop"
    # The flight's keys, in a folder of its own only this user can enter (mkdtemp: 0700; the
    # files 0600), never among the run's world-readable outputs, removed when the flight
    # ends: the ground-station link's signing key (unless --mav-key names one) and the
    # telemetry key the plant tags its messages with (ase_wire/telemetry.py).
    key_dir = Path(tempfile.mkdtemp(prefix="hil-keys-"))
    key_path = (opts.mav_key.resolve() if opts.mav_key is not None
                else new_key_file(key_dir / "mav_key.hex"))
    tel_key_path = new_key_file(key_dir / "telemetry.key")
    try:
        key = load_key(key_path)
        tel_key = load_key(tel_key_path)
    except KeyFileError as exc:
        shutil.rmtree(key_dir, ignore_errors=True)
        lease.release()
        raise RigError(str(exc)) from exc
    cmd = [str(CONTROLLER_BIN), "--case", scn.controller_model,
           "--link", link,
           "--mode", mode, "--mav-bind", f"127.0.0.1:{ctrl_port}",
           "--gcs-peer", f"127.0.0.1:{gcs_port}", "--idle-timeout-s", "0",
           # a SIGKILLed runner (a campaign's timeout, a user's kill -9) leaves no controller
           "--exit-with-parent", str(os.getpid()),
           "--mav-key", str(key_path)]
    if link == "can":
        cmd += ["--iface", opts.iface]
    else:
        cmd += ["--plant-peer", f"127.0.0.1:{plant_port}"]
    for name, value in sorted(scn.controller.params.items()):
        cmd += ["--param", f"{name}={value:g}"]
    pinning = LoopPinning() if opts.pin_loop and mode == "lockstep" else None
    try:
        recorder = TelemetryRecorder(
            run_id, tcp_endpoint(zport), mcap_path, key=tel_key,
            sink=None if opts.live is None else opts.live.sink(
                "open_loop" if open_loop else "closed_loop"))
        ctrl_log = out / "controller.log"
        ctrl = ControllerProcess(cmd, ctrl_log,
                                 on_start=None if pinning is None else pinning.pin_loop_process)
        proc = ctrl.start()
        if scn.controller.engage and not open_loop:
            try:
                engage_controller(gcs_port, ctrl_port, True, 10.0 * slow, key=key)
            except ControllerError as exc:
                if proc.poll() is not None:
                    raise RigError(f"{describe_exit(proc, 'controller ase_rac')} at start:\n"
                                   f"    {tail(ctrl_log)}") from exc
                raise RigError(str(exc)) from exc
        cfg = PlantConfig(
            case=scn.case_ref(scn.scenario.case), duration_s=scn.scenario.duration_s, seed=seed,
            initial_modal_m=scn.initial.modal_amplitude_m,
            initial_critical_m=scn.initial.critical_mode_m, mode=mode, fcs=scn.plant.fcs,
            run_id=run_id, zenoh_connect=tcp_endpoint(zport),
            telemetry_key_file=str(tel_key_path),
            lockstep_timeout_s=2.0 * slow, controller_lost_grace_s=0.5,
            status_wait_s=0.05 * slow, slow_factor=slow,
            link=(CanLinkConfig(iface=opts.iface) if link == "can" else
                  MavlinkLinkConfig(plant_port=plant_port, controller_port=ctrl_port)),
            gcs=GroundStationConfig(port=gcs_port, controller_port=ctrl_port),
            mav_key_file=str(key_path),
            helper_cpus=None if pinning is None else sorted(pinning.rig_cpus),
            # not in the emulated VM: a guest's polling idle CPU is a host CPU spinning in TCG
            cpu_latency_zero=not os.environ.get(ENV_IN_VM),
            rig_fd=rig_child.fileno(), rig_timeout_s=30.0 * slow,
            parent_pid=os.getpid(),       # the plant ends if this runner is killed
            open_loop=open_loop, events=scn.plant_events())
        cfg_path = out / "plant_config.json"
        cfg.write(cfg_path)
        if link == "can" and opts.capture_bus:
            candump = start_candump(opts.iface, out / "candump.log", 10.0 * slow)
        plant_log = out / "plant.log"
        with plant_log.open("wb") as fh:
            plant = subprocess.Popen([sys.executable, "-m", "plant_server.server",
                                      str(cfg_path)], stdout=fh, stderr=subprocess.STDOUT,
                                     cwd=ROOT, pass_fds=(rig_child.fileno(),))
        if pinning is not None:
            pinning.pin_loop_process(plant.pid)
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
        if cur is None:
            raise RigError("the controller process was never started")
        if failure is None and plant.returncode == 3:
            last = recorder.stats().last_k
            what = (describe_exit(cur, "controller ase_rac") if cur.poll() is not None
                    else f"controller ase_rac (pid {cur.pid}) stopped answering")
            failure = (f"{what}; the plant got no command for sample {last} "
                       f"(t = {0 if last is None else last * DT:.3f} s), commanded the "
                       f"surfaces to neutral and ended the run")
        elif failure is None and plant.returncode != 0:
            failure = (f"{describe_exit(plant, 'plant_server')}:\n    {tail(plant_log)}")
    finally:
        stop(plant)
        if ctrl is not None:
            stop(ctrl.proc)
        stop(candump)
        rig_sock.close()
        rig_child.close()
        stats = recorder.close() if recorder is not None else None
        if pinning is not None:
            pinning.restore()
        lease.release()
        shutil.rmtree(key_dir, ignore_errors=True)
    if stats is not None and stats.conflicts and failure is None:
        failure = (f"the recording holds {stats.conflicts} sample(s) received twice with "
                   "different contents: which copy flew cannot be told, so the run is not "
                   "judged")
    if opts.progress is not None:
        opts.progress(phase, 1.0)
    samples, events, end = read_mcap(mcap_path)
    clog = read_controller_log(out / "controller.log")
    events = events + clog["refusals"]   # no plant time: the controller's own clock
    return {"samples": samples, "events": events, "end": end, "failure": failure,
            "controller_link": {"signing": clog["signing"], **clog["counters"],
                                "param_changes": clog["param_changes"]},
            "recorder": stats.as_dict() if stats is not None else {}, "link": link,
            "mode": mode, "seed": seed, "controller_cmd": shlex.join(cmd),
            "controller_end": clog["stop"]}


def _timing(raw: dict[str, Any], ts: dict[str, np.ndarray]) -> dict[str, Any]:
    end = raw["end"] or {}
    keys = ("real_time_factor", "wall_time_s", "latency_us_p50", "latency_us_p99",
            "latency_us_max", "wake_err_us_p50", "wake_err_us_p99", "wake_err_us_max",
            "commands_fresh", "commands_stale", "commands_missing",
            "plant_overruns", "samples_silent", "samples_controller_down", "error_frames_sent",
            "controller_returns", "lost_samples_max", "plant_loop", "plant_exchange",
            "plant_exchanges_c", "plant_exchange_waits", "plant_samples_in_blocks",
            "plant_exchange_time_ns", "plant_rt",
            "plant_cpu_latency", "plant_cpus", "plant_helper_cpus")
    out: dict[str, Any] = {k: end.get(k) for k in keys}
    out["recorder"] = raw["recorder"]
    # the controller's side: its deadline misses, wake-up error and step time, its stale,
    # late and bad frames (None if it printed no stop line: killed, or never started)
    out["controller"] = raw.get("controller_end")
    return out


# ----------------------------------------------------------------------------- top level

def vm_reexec(opts: RunOptions, argv: list[str]) -> int:
    """Run `hil ARGV` inside the virtme-ng VM with vcan0 (hosts without CAN); the guest's
    progress is printed as it comes."""
    missing = vmlane.ensure_vm_tools()
    if missing:
        raise RigError("the can lane needs SocketCAN; this kernel has none and the VM lane "
                       "is missing: " + "; ".join(missing))
    kernel = vmlane.find_kernel()
    _say(opts, f"host kernel has no CAN support: running the can lane inside a virtme-ng VM "
               f"({kernel.name}, vcan0); booting it takes about 30 s, and Python runs 30-60x "
               "slower there")

    def relay(line: str) -> None:
        _say(opts, f"  vm| {line}")

    cmd = [str(ROOT / ".venv" / "bin" / "hil"), *argv]
    res = vmlane.run_in_vm(cmd, cwd=ROOT, timeout_s=3000.0, env={ENV_IN_VM: "1"},
                           on_line=None if opts.quiet else relay)
    if opts.quiet:
        sys.stderr.write(res.stderr)
        sys.stderr.flush()
    sys.stdout.write(res.stdout)
    return int(res.returncode)


def needs_vm(link: str) -> bool:
    if link != "can" or os.environ.get(ENV_IN_VM):
        return False
    return not vmlane.host_has_vcan()


def prepare_scenario(opts: RunOptions) -> Scenario:
    """The scenario as it will be flown: the file with the run's overrides, checked against
    the run's link (ScenarioError / ScenarioRunError with file, line and field)."""
    scn = load_scenario(opts.scenario_path)
    if opts.duration_s is not None or opts.params or opts.events or opts.case:
        scn = with_overrides(scn, duration_s=opts.duration_s, params=opts.params,
                             events=opts.events, case=opts.case)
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
                        "controller_link": raw["controller_link"],
                        "events": raw["events"]})
        (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
        if n:
            write_plots(series, ref_series, raw["events"], out)
        raise RigError(summary["error"])
    m = compute_metrics(series, closed)
    if ref_series is not None:
        ref_m = compute_metrics(ref_series, False)
        m["open_loop_lco_amplitude_g"] = ref_m["lco_amplitude_g"]
        m["open_loop_max_tip_accel_g"] = ref_m["max_tip_accel_g"]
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
        "pick": pick_at_switch_on(series) if closed else None,
        "settings": settings,
        "controller_link": raw["controller_link"],
        "events": raw["events"],
    })
    (out / "summary.json").write_text(json.dumps(summary, indent=1, default=float) + "\n")
    plots = write_plots(series, ref_series, raw["events"], out, key_instants(summary),
                        baseline=rbf[0])
    write_report_html(summary, plots, out / "report.html")
    return RunResult(out=out, summary=summary, series=series, events=raw["events"],
                     reference=ref_series, scenario=scn)


__all__ = ["RUN_OUTPUTS", "OutDirError", "RigError", "RunOptions", "RunResult", "ScenarioError",
           "ScenarioRunError", "claim_out_dir", "needs_vm", "prepare_scenario", "run_scenario"]
