"""The SocketCAN lane: the demo's case over vcan0, flown with the demo's own command (natively
where the kernel has vcan, otherwise inside a virtme-ng VM with Debian's kernel): it must talk
all the way and end on the path of a report that exists. Assertions on the recorded time
series, in plant time, with the budgets of the MAVLink lane (tests/test_report_cases.py); the
12-bit command quantisation (0.0125 deg), the CAN framing and the CAN status frame's case id
are in the loop here.

- lco_case1 (the demo): impact switch-on, its design named; the open loop's LCO checked too.
One case: under TCG Python runs 30-60x slower, and every other report case flies the same
controller and plant code over MAVLink (tests/test_report_cases.py); a second case here
(damage_case2, block 5's pick over CAN) doubled the lane's time for no code path of its own.
Set ASE_HIL_VCAN_CASES=lco_case1,damage_case2 to fly more. One run at a time (each its own
VM): under TCG two parallel lockstep pairs are slow enough for the rig's stall watchdog to end
one (measured: lco_case5 beside damage_case2).
"""

from __future__ import annotations

import json
import os
import subprocess
import threading
import time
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


MAX_SILENCE_S = 15.0
"""The demo talks all the way (VM boot, each run's plant time): no gap between two of its
lines on stderr may be longer (the VM lane says it is still running every 10 s)."""


def _run_like_the_demo(name: str, out: Path) -> tuple[int, list[str], list[tuple[float, str]]]:
    """`hil run SCENARIO --link can --mode lockstep --out OUT --capture-bus`, as `make demo`
    runs it: its
    exit code, its stdout lines and its stderr lines with the wall time each came at."""
    proc = subprocess.Popen([str(ROOT / ".venv" / "bin" / "hil"), "run",
                             str(ROOT / "scenarios" / f"{name}.toml"), "--link", "can",
                             "--mode", "lockstep", "--out", str(out), "--capture-bus"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT)
    err: list[tuple[float, str]] = []
    out: list[str] = []
    t0 = time.monotonic()

    def pump_err() -> None:          # each stderr line with the time it came
        assert proc.stderr is not None
        for line in proc.stderr:
            err.append((time.monotonic() - t0, line.rstrip("\n")))

    def pump_out() -> None:
        assert proc.stdout is not None
        out.extend(line.rstrip("\n") for line in proc.stdout)

    readers = [threading.Thread(target=pump_err, daemon=True),
               threading.Thread(target=pump_out, daemon=True)]
    for th in readers:
        th.start()
    try:
        proc.wait(timeout=2400)
    except subprocess.TimeoutExpired:
        proc.kill()
        raise
    for th in readers:
        th.join(10)
    return proc.returncode, out, err


@pytest.mark.parametrize("name", list(VCAN_CASES))
def test_report_case_over_vcan_as_the_demo_flies_it(name: str, tmp_path: Path) -> None:
    budget, case_id = VCAN_CASES[name]
    out = tmp_path / name
    rc, stdout, err = _run_like_the_demo(name, out)
    text = "\n".join(stdout[-40:]) + "\n" + "\n".join(ln for _, ln in err[-40:])
    assert rc == 0, text
    # talks all the way, and its last line is the path of a report that exists
    times = [0.0] + [t for t, _ in err]
    gaps = np.diff(times)
    assert gaps.max() <= MAX_SILENCE_S, (float(gaps.max()), text)
    assert any(f"[{name}] closed-loop: plant time" in ln for _, ln in err), text
    assert stdout and stdout[-1] == f"report: {out / 'report.html'}", text
    assert (out / "report.html").is_file() and not list((ROOT / "runs").glob(".vm-*"))
    summary = json.loads((out / "summary.json").read_text())
    assert summary["link"] == "can" and summary["passed"], name
    ts = read_timeseries_csv(out / "timeseries.csv")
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
    _check_capture(out)                       # the standard tools read our wire
    open_ts = read_timeseries_csv(out / "open_loop" / "timeseries.csv")
    env_open = metrics.envelope(np.abs(open_ts["y.tip_accel_le"]), DT, 0.25)
    if name.startswith("lco"):
        assert 0.5 < metrics.lco_sustained(open_ts["t"], env_open,
                                           open_ts["t"][-1] - 2).mean < 5.0


def _decoded_capture(path: Path) -> list[tuple[str, dict[str, float]]]:
    """candump.log decoded by cantools' own command line with the contract's .dbc, as a
    test engineer would: (message name, signals) per frame, in capture order."""
    with path.open("rb") as fh:
        res = subprocess.run([str(ROOT / ".venv" / "bin" / "python"), "-m", "cantools", "decode",
                              "--single-line", "--no-decode-choices",
                              str(ROOT / "contracts" / "ase_hil.dbc")],
                             stdin=fh, capture_output=True, text=True, timeout=300, check=True)
    frames = []
    for line in res.stdout.splitlines():
        if " :: " not in line or "(" not in line.split(" :: ", 1)[1]:
            continue
        body = line.split(" :: ", 1)[1]
        name, _, sigs = body.partition("(")
        vals = {}
        for item in sigs.rstrip(")").split(", "):
            key, _, val = item.partition(": ")
            vals[key] = float(val.split()[0])
        frames.append((name, vals))
    return frames


def _check_capture(out: Path) -> None:
    """`candump -L vcan0` captured the run (--capture-bus, as the demo flies) and `cantools
    decode contracts/ase_hil.dbc` decodes the capture into the values timeseries.csv holds:
    every sample's wing-tip accelerations as sent, and every command as received."""
    frames = _decoded_capture(out / "candump.log")
    ts = read_timeseries_csv(out / "timeseries.csv")
    n = len(ts["t"])
    tips = [v for name, v in frames if name == "SENSOR_TIP"]
    assert [int(v["SampleCounter"]) for v in tips] == list(range(n))
    assert np.allclose([v["TipAccelLE"] for v in tips], ts["y.tip_accel_le"], rtol=0, atol=1e-9)
    assert np.allclose([v["TipAccelTE"] for v in tips], ts["y.tip_accel_te"], rtol=0, atol=1e-9)
    # each command echoes its sample's counter (8 bits); in lockstep it follows its sample
    k = -1
    cmds: dict[int, dict[str, float]] = {}
    for name, v in frames:
        if name == "SENSOR_TIP":
            k = int(v["SampleCounter"])
        elif name == "SURFACE_CMD" and k >= 0 and int(v["EchoCounter"]) == k % 256:
            cmds.setdefault(k, v)
    assert len(cmds) == n, (len(cmds), n)
    for sig, col in (("AilCmd", "u.ail.cmd"), ("TefCmd", "u.tef.cmd"), ("IlefCmd", "u.ilef.cmd"),
                     ("OlefCmd", "u.olef.cmd")):
        got = np.array([cmds[i][sig] for i in range(n)])
        assert np.allclose(got, ts[col], rtol=0, atol=1e-9), sig
    assert np.abs([cmds[i]["AilCmd"] for i in range(n)]).max() > 1.0    # the loop acted
