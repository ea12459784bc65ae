"""One campaign run, as a Ray task would fly it: build (or fetch) its wing, fly it, make its row.

`fly_run` runs where Ray puts it (an embedded local Ray or a cluster's node). It does its work
in child processes, each with the run's remaining time as its timeout, so that a crash or a
hang of the rig is a row, never a dead campaign:
1. `hil models build-case --inputs FILE --cache DIR --json` (the content-addressed cache:
   identical inputs on one node build once);
2. `hil run SCENARIO --case FILE --seed N --out RUN_DIR --force` (plant server and the C
   controller as their own processes, loopback ports leased collision-free: hil/ports.py).
A rig failure (exit 2, a signal, the timeout) is flown again up to `retries` times; a bad
input (the build refuses the wing), a wing the pipeline cannot build (build-case exit 3) and
an expectation failure are not.

The verdict (status) of a run whose open loop oscillates is the scenario's closed-loop
expectations. On a wing whose open loop does not oscillate (a stable dispersed wing: below
the hump's onset Mach, a stiffer wing) switch-on and suppression mean nothing, and it is
judged on doing no harm: the closed-loop peak at most the open loop's plus NOISE_G, and the
scenario's max_* expectations met.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from ase_wire.names import MODE_ACTIVE, MODE_IDENTIFYING, SURFACES
from hil.campaign.spec import RunSpec
from hil.paths import portable
from hil.scenario import load_scenario
from hil.timeseries import read_series
from rac.design import CASE_IDS

ROOT = Path(__file__).resolve().parents[2]
OSCILLATES_G = 0.3          # open-loop LCO amplitude that counts as oscillating, without an
                            # open-loop expectation of the scenario's own
NOISE_G = 0.05              # the sensors' noise and quantisation on a peak (3 x 0.003 g std,
                            # with margin): a closed-loop peak within it did no harm
CASE_NAMES = {v: k for k, v in CASE_IDS.items()}


def _child(cmd: list[str], log: Path, timeout_s: float,
           out: Path | None = None) -> tuple[int | None, str]:
    """Run a child process (its own process group) with a timeout; (exit code or None on
    timeout, the last lines of its output, paths in `out` and in the repository written
    relative to them). A negative code is the signal that ended it."""
    log.parent.mkdir(parents=True, exist_ok=True)
    with log.open("ab") as fh:
        fh.write(f"$ {' '.join(cmd)}\n".encode())
        fh.flush()
        p = subprocess.Popen(cmd, stdout=fh, stderr=subprocess.STDOUT, cwd=ROOT,
                             start_new_session=True, env={**os.environ, "PYTHONUNBUFFERED": "1"})
        try:
            rc: int | None = p.wait(timeout=max(timeout_s, 1.0))
        except subprocess.TimeoutExpired:
            rc = None
        try:     # the child on a timeout, and whatever it left (its plant, its controller)
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        if rc is None:
            p.wait()
    tail = log.read_text(errors="replace").strip().splitlines()[-3:]
    # the table travels (committed, shared): no machine's folders in it
    return rc, portable(" | ".join(tail), *([out] if out is not None else []))


def _failure_text(rc: int | None, timeout_s: float, what: str, tail: str) -> str:
    if rc is None:
        return f"{what}: timed out after {timeout_s:.0f} s"
    if rc < 0:
        return f"{what}: killed by signal {-rc} ({signal.Signals(-rc).name})"
    return f"{what}: exit {rc}: {tail[-300:]}"


def _open_low(scenario: str) -> float:
    scn = load_scenario(Path(scenario))
    lows = [e.low for e in scn.expect if e.kind == "lco_amplitude_g" and e.when == "open"
            and e.low is not None]
    return float(lows[0]) if lows else OSCILLATES_G


def _pick(ts: dict[str, np.ndarray]) -> str | None:
    """The design case the controller flew with at its first switch-on (the case id in the
    first sample identifying or active; before switch-on and after a log-off the id is the
    configured default, not a pick). Block 5's settled pick, some samples later, is the
    summary's "pick" (the pick_* columns)."""
    ids, mode = ts.get("ctrl.case_id"), ts.get("ctrl.mode")
    if ids is None or mode is None:
        return None
    on = np.flatnonzero((mode == MODE_IDENTIFYING) | (mode == MODE_ACTIVE))
    if not len(on):
        return None
    cid = int(ids[on[0]])
    return CASE_NAMES.get(cid, str(cid)) if cid > 0 else None


def row_from_summary(spec: RunSpec, summary: dict[str, Any], run_dir: Path) -> dict[str, Any]:
    """The table's measured columns from a finished run (its summary.json and series)."""
    m = summary.get("metrics", {})
    row: dict[str, Any] = {
        "open_loop_peak_g": m.get("open_loop_max_tip_accel_g"),
        "open_loop_lco_g": m.get("open_loop_lco_amplitude_g"),
        "closed_loop_peak_g": m.get("max_tip_accel_g"),
        "switch_on_t_s": m.get("switch_on_t_s"),
        "identification_time_s": m.get("identification_time_s"),
        "suppression_time_s": m.get("suppression_time_s"),
        "final_envelope_g": m.get("final_envelope_g"),
        "max_surface_deg": m.get("max_surface_deg"),
        "refused_t_s": m.get("model_refused_t_s"),
    }
    if row["open_loop_peak_g"] and row["closed_loop_peak_g"] is not None:
        row["peak_ratio"] = row["closed_loop_peak_g"] / row["open_loop_peak_g"]
    try:
        ts = read_series(run_dir)
    except (OSError, ValueError, KeyError):
        ts = {}
    for s in SURFACES:
        col = ts.get(f"u.{s}.pos")
        # (the recorded surface positions are in degrees)
        row[f"peak_{s}_deg"] = float(np.max(np.abs(col))) if col is not None and len(col) \
            else None
    row["ctrl_case"] = _pick(ts)
    pick = summary.get("pick") or {}
    row.update({"pick_source": pick.get("source"), "pick_case": pick.get("case"),
                "pick_distance": pick.get("distance"), "nearest_case": pick.get("nearest_case"),
                "nearest_distance": pick.get("nearest_distance"),
                "runner_up_case": pick.get("runner_up_case"),
                "runner_up_distance": pick.get("runner_up_distance")})
    lco = row["open_loop_lco_g"]
    osc = lco is not None and lco >= _open_low(spec.scenario)
    row["open_loop_oscillates"] = osc if lco is not None else None
    bad = [e for e in summary.get("expectations", []) if not e.get("passed")]
    if osc or lco is None:
        row["status"] = "passed" if summary.get("passed") else "failed"
        row["reason"] = "; ".join(f"{e['name']}: limit {e['limit']}, measured {e['measured']}"
                                  for e in bad)
    else:
        peak_o, peak_c = row["open_loop_peak_g"], row["closed_loop_peak_g"]
        harm = peak_c is None or peak_o is None or peak_c > peak_o + NOISE_G
        limits = [e for e in bad if e["name"].startswith("max ")]
        ok = not harm and not limits
        row["status"] = "passed" if ok else "failed"
        row["reason"] = (f"open loop does not oscillate (LCO {lco:.3g} g): judged on doing no "
                         "harm" + ("" if ok else f": closed-loop peak {peak_c} g against "
                                   f"{peak_o} g open loop" if harm else
                                   ": " + "; ".join(e["name"] for e in limits)))
    return row


def _build_info(log: Path) -> dict[str, Any] | None:
    """The JSON line `build-case --json` printed last (path, cached, key, seconds)."""
    try:
        info = json.loads(log.read_text(errors="replace").strip().splitlines()[-1])
    except (OSError, ValueError, IndexError):
        return None
    return info if isinstance(info, dict) and {"path", "key", "cached", "seconds"} <= set(info) \
        else None


def fly_run(spec_doc: dict[str, Any], settings: dict[str, Any]) -> dict[str, Any]:
    """Fly one run (module docs); returns its row. Never raises for a rig failure."""
    spec = RunSpec(**{**spec_doc, "not_applied": tuple(spec_doc.get("not_applied", ()))})
    out = Path(settings["out"])
    run_dir = out / "runs" / spec.run_id
    cache = Path(settings["cache"])
    timeout = float(settings["timeout_s"])
    retries = int(settings["retries"])
    py = sys.executable
    row: dict[str, Any] = {
        "run_id": spec.run_id, "group": spec.group, "scenario": spec.scenario_name,
        "base_case": spec.base_case, "draw": spec.draw, "seed": spec.seed,
        "not_applied": ",".join(spec.not_applied),
        "run_dir": str(run_dir.relative_to(out)),
        **{f"d.{k}": v for k, v in spec.dispersed.items()},
    }
    t_start = time.monotonic()
    attempt = 0
    while True:
        attempt += 1
        row["attempts"] = attempt
        t0 = time.monotonic()
        deadline = t0 + timeout
        run_dir.mkdir(parents=True, exist_ok=True)
        inputs_path = run_dir / "case_inputs.json"
        inputs_path.write_text(json.dumps(spec.inputs, indent=1, sort_keys=True) + "\n")
        rc, tail = _child([py, "-m", "hil.cli", "models", "build-case", "--inputs",
                           str(inputs_path), "--cache", str(cache), "--json"],
                          run_dir / "build.log", deadline - time.monotonic(), out)
        retry = False
        info = _build_info(run_dir / "build.log") if rc == 0 else None
        if rc == 0 and info is None:
            row.update(status="rig_failure", reason=f"case build: no result line: {tail}")
            retry = True
        elif info is not None:
            row.update(case_key=info["key"][:16], case_cached=info["cached"],
                       build_s=info["seconds"])
            case_path = info["path"]
            (run_dir / "summary.json").unlink(missing_ok=True)   # a failed attempt's
            # --force: the run's folder holds this runner's inputs and logs (kept), and a
            # failed attempt's outputs (cleared)
            cmd = [py, "-m", "hil.cli", "run", spec.scenario, "--case", case_path, "--seed",
                   str(spec.seed), "--out", str(run_dir), "--force", "--mode", settings["mode"]]
            if settings.get("link"):
                cmd += ["--link", settings["link"]]
            if not settings.get("reference", True):
                cmd.append("--no-reference")
            left = deadline - time.monotonic()
            rc, tail = _child(cmd, run_dir / "hil.log", left, out)
            summary_path = run_dir / "summary.json"
            if rc in (0, 1) and summary_path.is_file():
                summary = json.loads(summary_path.read_text())
                row.update(row_from_summary(spec, summary, run_dir))
                break
            row.update(status="rig_failure", reason=_failure_text(rc, left, "run", tail))
            retry = True
        elif rc == 2:
            row.update(status="rig_failure", reason=f"case build refused the wing: {tail}")
        elif rc == 3:       # the same inputs would fail the same way: no retry
            row.update(status="rig_failure", reason=f"case build: {tail}")
        else:
            row.update(status="rig_failure",
                       reason=_failure_text(rc, timeout, "case build", tail))
            retry = True
        if not retry or attempt > retries:
            break
    row["wall_s"] = round(time.monotonic() - t_start, 3)
    return row


def spec_doc(spec: RunSpec) -> dict[str, Any]:
    """A RunSpec as plain data (what a Ray task receives)."""
    d = asdict(spec)
    d["not_applied"] = list(spec.not_applied)
    return d
