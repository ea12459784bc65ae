"""The SocketCAN lane: LCO case 1 over vcan0 (natively where the kernel has vcan, otherwise
inside a virtme-ng VM with Debian's kernel). Assertions on the recorded time series, in plant
time, exactly as for the MAVLink lane.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

from hil import metrics
from hil.timeseries import read_timeseries_csv

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.vm


def test_lco_case1_over_vcan(tmp_path: Path) -> None:
    out = tmp_path / "can"
    res = subprocess.run([str(ROOT / ".venv" / "bin" / "hil"), "run",
                          str(ROOT / "scenarios" / "lco_case1.toml"), "--link", "can",
                          "--mode", "lockstep", "--out", str(out)],
                         capture_output=True, text=True, timeout=2400, cwd=ROOT)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["link"] == "can" and summary["passed"]
    open_ts = read_timeseries_csv(out / "open_loop" / "timeseries.csv")
    env_open = metrics.envelope(np.abs(open_ts["y.tip_accel_le"]), 1 / 80, 0.25)
    assert 0.5 < metrics.lco_sustained(open_ts["t"], env_open, open_ts["t"][-1] - 2).mean < 5.0
    ts = read_timeseries_csv(out / "timeseries.csv")
    tip = np.maximum(np.abs(ts["y.tip_accel_le"]), np.abs(ts["y.tip_accel_te"]))
    env = metrics.envelope(tip, 1 / 80, 0.25)
    t_on = metrics.first_time(ts["t"], ts["ctrl.mode"] >= 2)
    assert t_on is not None
    t_sup = metrics.suppression_time(ts["t"], env, t_on, ratio=0.1)
    assert t_sup is not None and t_sup - t_on <= 2.0
