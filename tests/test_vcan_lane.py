"""The SocketCAN lane: the demo's case over vcan0 (natively where the kernel has vcan,
otherwise inside a virtme-ng VM with Debian's kernel). Assertions on the recorded time series,
in plant time, with the budgets of the MAVLink lane (tests/test_report_cases.py); the 12-bit
command quantisation (0.0125 deg), the CAN framing and the CAN status frame's case id are in
the loop here.

- lco_case1 (the demo): impact switch-on, its design named; the open loop's LCO checked too.
One case: under TCG Python runs 30-60x slower, and every other report case flies the same
controller and plant code over MAVLink (tests/test_report_cases.py); a second case here
(damage_case2, block 5's pick over CAN) doubled the lane's time for no code path of its own.
Set ASE_HIL_VCAN_CASES=lco_case1,damage_case2 to fly more. One run at a time: under TCG two
parallel lockstep pairs are slow enough for the rig's stall watchdog to end one (measured:
lco_case5 beside damage_case2).
"""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from ase_wire.names import DT
from hil import metrics
from hil.timeseries import read_timeseries_csv

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.vm


# case -> (suppression budget after switch-on s, design case id flown)
KNOWN_CASES = {"lco_case1": (1.0, 11), "damage_case2": (2.0, 2)}
VCAN_CASES = {n: KNOWN_CASES[n] for n in
              os.environ.get("ASE_HIL_VCAN_CASES", "lco_case1").split(",")}


def test_report_cases_over_vcan(tmp_path: Path) -> None:
    out = tmp_path / "suite"
    res = subprocess.run([str(ROOT / ".venv" / "bin" / "hil"), "suite",
                          *[str(ROOT / "scenarios" / f"{n}.toml") for n in VCAN_CASES],
                          "--link", "can", "--jobs", "1", "--out", str(out)],
                         capture_output=True, text=True, timeout=2400, cwd=ROOT)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    assert (out / "junit.xml").is_file() and (out / "index.html").is_file()
    for name, (budget, case_id) in VCAN_CASES.items():
        summary = json.loads((out / name / "summary.json").read_text())
        assert summary["link"] == "can" and summary["passed"], name
        ts = read_timeseries_csv(out / name / "timeseries.csv")
        tip = np.maximum(np.abs(ts["y.tip_accel_le"]), np.abs(ts["y.tip_accel_te"]))
        env = metrics.envelope(tip, DT, 0.25)
        t_on = metrics.first_time(ts["t"], ts["ctrl.mode"] >= 2)
        assert t_on is not None, name
        t_sup = metrics.suppression_time(ts["t"], env, t_on, ratio=0.1)
        # in samples: plant time is k / 80, and a float difference of two such times can
        # exceed an exactly met budget by an ulp (lco_case1: 4.4125 - 3.4125 > 1.0)
        assert t_sup is not None and round((t_sup - t_on) * 80) <= round(budget * 80), \
            (name, t_on, t_sup)
        assert int(ts["ctrl.case_id"][-1]) == case_id, name
    open_ts = read_timeseries_csv(out / "lco_case1" / "open_loop" / "timeseries.csv")
    env_open = metrics.envelope(np.abs(open_ts["y.tip_accel_le"]), DT, 0.25)
    assert 0.5 < metrics.lco_sustained(open_ts["t"], env_open, open_ts["t"][-1] - 2).mean < 5.0
