"""End-to-end: plant server + C controller over MAVLink/UDP in lockstep, recorded via Zenoh.

Assertions use plant time from the recorded time series (never wall clock).
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from ase_wire.names import DT
from hil import metrics
from hil.timeseries import read_timeseries_csv

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "lco_case1.toml"
OUTPUTS = ("summary.json", "timeseries.csv", "recording.mcap", "report.html",
           "plots/tip_accel.png", "plots/surfaces.png")


def _hil(*args: str, timeout: float = 300) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(ROOT / ".venv" / "bin" / "hil"), *args], capture_output=True,
                          text=True, timeout=timeout, cwd=ROOT)


@pytest.fixture(scope="module")
def closed_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("closed")
    res = _hil("run", str(SCENARIO), "--link", "mavlink", "--mode", "lockstep", "--out", str(out))
    assert res.returncode == 0, res.stdout + res.stderr
    return out


def test_every_output_file_is_written(closed_run: Path) -> None:
    for name in OUTPUTS:
        assert (closed_run / name).is_file(), name
    for name in ("timeseries.csv", "recording.mcap"):
        assert (closed_run / "open_loop" / name).is_file()
    s = json.loads((closed_run / "summary.json").read_text())
    assert {"scenario", "link", "mode", "passed", "metrics", "expectations", "timing"} <= set(s)
    assert s["passed"] and s["link"] == "mavlink" and s["mode"] == "lockstep"
    assert s["timing"]["recorder"]["missing"] == 0


def test_open_loop_sustains_the_lco(closed_run: Path) -> None:
    ts = read_timeseries_csv(closed_run / "open_loop" / "timeseries.csv")
    env = metrics.envelope(np.abs(ts["y.tip_accel_le"]), DT, 0.25)
    late = metrics.lco_sustained(ts["t"], env, ts["t"][-1] - 2.0)
    assert 0.5 < late.mean < 5.0
    assert late.rel_variation < 0.2                 # a steady limit cycle
    assert np.all(ts["ctrl.mode"] <= 1)             # controller never switched on


def test_closed_loop_suppresses_within_two_seconds(closed_run: Path) -> None:
    ts = read_timeseries_csv(closed_run / "timeseries.csv")
    t = ts["t"]
    tip = np.maximum(np.abs(ts["y.tip_accel_le"]), np.abs(ts["y.tip_accel_te"]))
    env = metrics.envelope(tip, DT, 0.25)
    t_on = metrics.first_time(t, ts["ctrl.mode"] >= 2)
    assert t_on is not None
    t_sup = metrics.suppression_time(t, env, t_on, ratio=0.1)
    assert t_sup is not None and t_sup - t_on <= 2.0
    assert np.all(env[t >= t_sup] < 0.1 * env[t <= t_on + 0.5].max())   # and stays there
    assert np.nanmax(np.abs(ts["u.ail.pos"])) <= 25.0


def test_same_seed_same_timeseries(closed_run: Path, tmp_path: Path) -> None:
    res = _hil("run", str(SCENARIO), "--link", "mavlink", "--out", str(tmp_path), "--no-reference")
    assert res.returncode == 0, res.stderr
    again = (tmp_path / "timeseries.csv").read_bytes()
    assert again == (closed_run / "timeseries.csv").read_bytes()


def test_killing_the_controller_neutralises_surfaces_and_exits_2(tmp_path: Path) -> None:
    """Kill ase_rac mid-run: neutral command within one sample, exit 2 naming it."""
    long_run = tmp_path / "long.toml"     # long enough in plant time to kill it mid-run
    # the longest a scenario may be (2.5 s of wall time is about 100 s of plant time at 40x)
    long_run.write_text(SCENARIO.read_text().replace("duration_s = 8.0", "duration_s = 600.0"))
    run_dir = tmp_path / "o"              # its own folder: --out refuses one holding files
    proc = subprocess.Popen([str(ROOT / ".venv" / "bin" / "hil"), "run", str(long_run),
                             "--link", "mavlink", "--out", str(run_dir), "--no-reference"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT)
    deadline = time.monotonic() + 60
    pid = None
    while time.monotonic() < deadline and pid is None:
        out = subprocess.run(["pgrep", "-f", "ase_rac .*--gcs-peer"], capture_output=True,
                             text=True).stdout.split()
        cands = [int(p) for p in out if str(tmp_path) in _cwd_log(int(p), tmp_path)]
        pid = cands[0] if cands else None
        time.sleep(0.05)
    assert pid is not None
    time.sleep(2.5)                       # let the run get going
    os.kill(pid, signal.SIGKILL)
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 2, stdout + stderr
    assert "controller ase_rac" in stderr and "SIGKILL" in stderr
    ts = read_timeseries_csv(run_dir / "timeseries.csv")
    fresh = ts["link.cmd_fresh"]
    k_lost = int(np.argmin(fresh))        # first sample without a command
    assert fresh[:k_lost].all() and not fresh[k_lost]
    for s in ("ail", "tef", "ilef", "olef"):
        assert np.all(ts[f"u.{s}.cmd"][k_lost:] == 0.0)
    from hil.recorder import read_mcap

    samples, events, _ = read_mcap(run_dir / "recording.mcap")
    assert [s["k"] for s in samples] == list(range(len(samples)))
    assert any(e["kind"] == "controller_lost" for e in events)


def _cwd_log(pid: int, tmp_path: Path) -> str:
    try:
        return os.readlink(f"/proc/{pid}/fd/1")
    except OSError:
        return ""


def test_bad_scenario_file_exits_2(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text(SCENARIO.read_text().replace("duration_s = 8.0", "duration_s = -1"))
    res = _hil("run", str(bad), "--link", "mavlink", "--out", str(tmp_path / "o"))
    assert res.returncode == 2
    assert "bad.toml:" in res.stderr and "duration_s" in res.stderr
    assert sys.executable
