"""`hil run`: one scenario, end to end, with every output file of DESIGN section 5.

Processes: the telemetry recorder (here), the C controller `ase_rac` and the plant server,
each its own process. The runner engages the controller over MAVLink as a ground station
(COMMAND_LONG MAV_CMD_ASE_ENGAGE, answered by COMMAND_ACK), starts the plant, watches both,
and turns the recording into the time series, metrics, plots and report.
"""

from __future__ import annotations

import json
import os
import shlex
import signal
import subprocess
import sys
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from hil import metrics
from hil.scenario import Scenario, ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parents[1]
CONTROLLER_BIN = ROOT / "build" / "firmware_c" / "ase_rac"
DT = 1.0 / 80.0
ENV_IN_VM = "ASE_HIL_IN_VM"


class RigError(RuntimeError):
    """A rig failure (a process died or stalled, a tool is missing); exit code 2."""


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


@dataclass
class RunResult:
    out: Path
    summary: dict[str, Any]
    series: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def passed(self) -> bool:
        return bool(self.summary["passed"])


def _slow_factor() -> float:
    """Wall-clock timeouts stretch inside the emulated VM (Python there is ~60x slower)."""
    return 40.0 if os.environ.get(ENV_IN_VM) else 1.0


def _say(opts: RunOptions, msg: str) -> None:
    if not opts.quiet:
        print(msg, file=sys.stderr, flush=True)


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


def fly(scn: Scenario, opts: RunOptions, out: Path, open_loop: bool) -> dict[str, Any]:
    """Fly one run into `out`; returns the raw results (samples, events, end, timing)."""
    from hil.links.mavlink_codec import free_udp_port
    from hil.telemetry import TelemetryRecorder, free_tcp_port, read_mcap, tcp_endpoint

    link = opts.link or scn.scenario.link
    mode = opts.mode or scn.scenario.mode
    seed = scn.scenario.seed if opts.seed is None else opts.seed
    out.mkdir(parents=True, exist_ok=True)
    if not CONTROLLER_BIN.is_file():
        raise RigError(f"controller binary {CONTROLLER_BIN} not found: run `make build`")
    slow = _slow_factor()
    run_id = f"{scn.scenario.name}-{uuid.uuid4().hex[:8]}"
    zport = free_tcp_port()
    ctrl_port, plant_port, gcs_port = free_udp_port(), free_udp_port(), free_udp_port()
    mcap_path = out / "recording.mcap"
    recorder = TelemetryRecorder(run_id, tcp_endpoint(zport), mcap_path)
    ctrl: subprocess.Popen[bytes] | None = None
    plant: subprocess.Popen[bytes] | None = None
    failure: str | None = None
    try:
        cmd = [str(CONTROLLER_BIN), "--case", scn.scenario.case, "--link", link,
               "--mode", mode, "--mav-bind", f"127.0.0.1:{ctrl_port}",
               "--gcs-peer", f"127.0.0.1:{gcs_port}", "--idle-timeout-s", "0"]
        if link == "can":
            cmd += ["--iface", opts.iface]
        else:
            cmd += ["--plant-peer", f"127.0.0.1:{plant_port}"]
        for name, value in sorted(scn.controller.params.items()):
            cmd += ["--param", f"{name}={value:g}"]
        ctrl_log = out / "controller.log"
        with ctrl_log.open("wb") as fh:
            ctrl = subprocess.Popen(cmd, stdout=fh, stderr=subprocess.STDOUT)
        if scn.controller.engage and not open_loop:
            try:
                _gcs_engage(gcs_port, ctrl_port, True, 10.0 * slow)
            except RigError as exc:
                if ctrl.poll() is not None:
                    raise RigError(f"{_describe_exit(ctrl, 'controller ase_rac')} at start:\n"
                                   f"    {_tail(ctrl_log)}") from exc
                raise
        cfg = {
            "case": scn.scenario.case, "duration_s": scn.scenario.duration_s, "seed": seed,
            "initial_modal_m": scn.initial.modal_amplitude_m, "mode": mode,
            "run_id": run_id, "zenoh_connect": tcp_endpoint(zport),
            "lockstep_timeout_s": 2.0 * slow, "controller_lost_grace_s": 0.5,
            "link": ({"kind": "can", "iface": opts.iface} if link == "can" else
                     {"kind": "mavlink", "plant_port": plant_port,
                      "controller_port": ctrl_port}),
        }
        cfg_path = out / "plant_config.json"
        cfg_path.write_text(json.dumps(cfg, indent=1) + "\n")
        plant_log = out / "plant.log"
        with plant_log.open("wb") as fh:
            plant = subprocess.Popen([sys.executable, "-m", "plant_server.server",
                                      str(cfg_path)], stdout=fh, stderr=subprocess.STDOUT,
                                     cwd=ROOT)
        budget = (scn.scenario.duration_s * (1.5 if mode == "realtime" else 1.0) + 60.0) * slow
        t_start = time.monotonic()
        ctrl_died_at: float | None = None
        while plant.poll() is None:
            if time.monotonic() - t_start > budget:
                failure = (f"plant_server stalled: no end after {budget:.0f} s of wall time "
                           f"(recorded {recorder.stats().samples} samples)")
                break
            if ctrl_died_at is None and ctrl.poll() is not None:
                ctrl_died_at = time.monotonic()
            time.sleep(0.05)
        recorder.wait_end(5.0 * slow)
        if failure is None and plant.returncode == 3:
            last = recorder.stats().last_k
            what = (_describe_exit(ctrl, "controller ase_rac") if ctrl.poll() is not None
                    else f"controller ase_rac (pid {ctrl.pid}) stopped answering")
            failure = (f"{what}; the plant got no command for sample {last} "
                       f"(t = {0 if last is None else last * DT:.3f} s), commanded the "
                       f"surfaces to neutral and ended the run")
        elif failure is None and plant.returncode != 0:
            failure = (f"{_describe_exit(plant, 'plant_server')}:\n    {_tail(plant_log)}")
    finally:
        _stop(plant)
        _stop(ctrl)
        stats = recorder.close()
    samples, events, end = read_mcap(mcap_path)
    return {"samples": samples, "events": events, "end": end, "failure": failure,
            "recorder": stats.as_dict(), "link": link, "mode": mode, "seed": seed,
            "controller_cmd": shlex.join(cmd)}


# ----------------------------------------------------------------------------- judging

TIP = ("y.tip_accel_le", "y.tip_accel_te")


def compute_metrics(ts: dict[str, np.ndarray], closed: bool) -> dict[str, float]:
    t = ts["t"]
    tip = np.maximum(np.abs(ts[TIP[0]]), np.abs(ts[TIP[1]]))
    env = metrics.envelope(tip, DT, 0.25)
    out: dict[str, float] = {
        "max_tip_accel_g": float(np.nanmax(tip)),
        "max_surface_deg": float(max(np.nanmax(np.abs(ts[f"u.{s}.pos"]))
                                     for s in ("ail", "tef", "ilef", "olef"))),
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


def judge(scn: Scenario, m: dict[str, float], closed: bool) -> list[dict[str, Any]]:
    rows: list[dict[str, Any]] = []
    for e in scn.expect:
        if (e.when == "closed" and not closed) or (e.when == "open" and closed):
            continue
        if e.kind == "suppressed_within":
            meas = m.get("suppression_time_s")
            rows.append({"name": f"suppressed below {e.ratio:.0%} of peak within (s)",
                         "limit": e.seconds, "measured": meas,
                         "passed": meas is not None and e.seconds is not None
                         and meas <= e.seconds})
        elif e.kind == "identified_within":
            meas = m.get("identification_time_s")
            rows.append({"name": "identified (MPE error < 5 %) within (s)", "limit": e.seconds,
                         "measured": meas, "passed": meas is not None
                         and e.seconds is not None and meas <= e.seconds})
        elif e.kind == "switch_on_within":
            meas = m.get("switch_on_t_s")
            rows.append({"name": "switch-on within (s)", "limit": e.seconds, "measured": meas,
                         "passed": meas is not None and e.seconds is not None
                         and meas <= e.seconds})
        elif e.kind == "max_tip_accel_g":
            meas = m["max_tip_accel_g"]
            rows.append({"name": "max wing-tip acceleration (g)", "limit": e.limit,
                         "measured": meas, "passed": e.limit is not None and meas <= e.limit})
        elif e.kind == "max_surface_deg":
            meas = m["max_surface_deg"]
            rows.append({"name": "max surface deflection (deg)", "limit": e.limit,
                         "measured": meas, "passed": e.limit is not None and meas <= e.limit})
        elif e.kind == "lco_amplitude_g":
            meas = m.get("lco_amplitude_g")
            rows.append({"name": "sustained LCO amplitude (g)", "limit": [e.low, e.high],
                         "measured": meas, "passed": meas is not None
                         and (e.low is None or meas >= e.low)
                         and (e.high is None or meas <= e.high)})
    return rows


def _timing(raw: dict[str, Any], ts: dict[str, np.ndarray]) -> dict[str, Any]:
    end = raw["end"] or {}
    keys = ("real_time_factor", "wall_time_s", "latency_us_p50", "latency_us_p99",
            "latency_us_max", "commands_fresh", "commands_stale", "commands_missing",
            "plant_overruns")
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


def run_scenario(opts: RunOptions) -> RunResult:
    from hil.report import write_plots, write_report_html
    from hil.timeseries import read_timeseries_csv, write_timeseries_csv

    scn = load_scenario(opts.scenario_path)
    out = opts.out or (ROOT / "runs" / f"{scn.scenario.name}-{time.strftime('%Y%m%d-%H%M%S')}")
    out.mkdir(parents=True, exist_ok=True)
    closed = not opts.open_loop
    ref_series = None
    if closed and opts.reference:
        _say(opts, f"[{scn.scenario.name}] open-loop reference run ...")
        ref = fly(scn, opts, out / "open_loop", open_loop=True)
        if ref["failure"]:
            raise RigError(f"open-loop reference run: {ref['failure']}")
        write_timeseries_csv(ref["samples"], out / "open_loop" / "timeseries.csv")
        ref_series = read_timeseries_csv(out / "open_loop" / "timeseries.csv")
    _say(opts, f"[{scn.scenario.name}] {'closed' if closed else 'open'}-loop run ...")
    raw = fly(scn, opts, out, open_loop=not closed)
    n = write_timeseries_csv(raw["samples"], out / "timeseries.csv")
    series = read_timeseries_csv(out / "timeseries.csv") if n else {}
    summary: dict[str, Any] = {
        "scenario": scn.scenario.name, "link": raw["link"], "mode": raw["mode"],
        "seed": raw["seed"], "open_loop": not closed,
    }
    if raw["failure"] or not n:
        summary.update({"passed": False, "error": raw["failure"] or "no samples recorded",
                        "metrics": {}, "expectations": [], "timing": _timing(raw, series)})
        (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
        if n:
            write_plots(series, ref_series, raw["events"], out)
        raise RigError(summary["error"])
    m = compute_metrics(series, closed)
    if ref_series is not None:
        ref_m = compute_metrics(ref_series, False)
        m["open_loop_lco_amplitude_g"] = ref_m["lco_amplitude_g"]
    rows = judge(scn, m, closed)
    summary.update({
        "passed": all(r["passed"] for r in rows),
        "metrics": m, "expectations": rows, "timing": _timing(raw, series),
        "settings": {"case": scn.scenario.case, "duration_s": scn.scenario.duration_s,
                     "controller_params": scn.controller.params,
                     "controller_cmd": raw["controller_cmd"],
                     "initial_modal_amplitude_m": scn.initial.modal_amplitude_m},
        "events": raw["events"],
    })
    (out / "summary.json").write_text(json.dumps(summary, indent=1, default=float) + "\n")
    plots = write_plots(series, ref_series, raw["events"], out)
    write_report_html(summary, plots, out / "report.html")
    return RunResult(out=out, summary=summary, series=series)


__all__ = ["RigError", "RunOptions", "RunResult", "ScenarioError", "needs_vm", "run_scenario"]
