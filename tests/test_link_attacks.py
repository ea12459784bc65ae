"""Attacks on the loop, on loopback only (issue: trust the links). Each test reproduces a
finding with the real processes and asserts that the attack is refused and counted.

- A sensor datagram whose sample counter jumps far ahead (sample = 2^31 - 5) used to make the
  controller's freshness check drop every genuine frame after it, and the run ended with the
  controller blamed for "stopped answering". Two rules now: on the MAVLink lane the controller
  takes sensor messages only from the plant peer's address and port (anything else is counted
  as foreign_sensor and dropped, so such a datagram sent before the plant starts cannot become
  the first sample either); and a counter far from the last one is held, not adopted, until
  consecutive samples confirm it (firmware_c/src/link/frame_guard.h, FG_JUMP_WINDOW), which
  also covers the CAN lane, where a frame has no sender address (firmware_c/tests/
  test_frame_guard.c has the jump itself, test_mav_udp.c the address rule).
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import time
from pathlib import Path

import pytest

from ase_wire.generated import ase_hil_mavlink as mav
from ase_wire.mavlink_codec import COMPID_PLANT, SYSID_PLANT
from hil.timeseries import read_series

ROOT = Path(__file__).resolve().parents[1]
HIL = ROOT / ".venv" / "bin" / "hil"


class _Sink:
    def write(self, _data: bytes) -> None:
        pass


def _forged_sensor(sample: int) -> bytes:
    """An ASE_HIL_SENSOR as the plant would send it (its system id), from another socket."""
    link = mav.MAVLink(_Sink(), srcSystem=SYSID_PLANT, srcComponent=COMPID_PLANT)
    return bytes(link.ase_hil_sensor_encode(0, sample, 3.0, 3.0, 0.0, 0.0, 0xF).pack(link))


def _controller_counters(log: Path) -> dict[str, str]:
    last = log.read_text().strip().splitlines()[-1]
    return dict(kv.split("=", 1) for kv in last.split() if "=" in kv)


def _fly(out: Path, mode: str = "realtime") -> tuple[subprocess.Popen[str], dict]:
    """`hil run` of lco_case2 over MAVLink into `out` (closed loop only), returned once the
    plant's configuration is written (the run's ports, run id and key files are known)."""
    proc = subprocess.Popen([str(HIL), "run", str(ROOT / "scenarios" / "lco_case2.toml"),
                             "--link", "mavlink", "--mode", mode, "--no-reference",
                             "--out", str(out)],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    cfg_path = out / "plant_config.json"
    deadline = time.monotonic() + 60
    while not cfg_path.is_file() and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.02)
    return proc, json.loads(cfg_path.read_text())


@pytest.mark.parametrize("mode", ["once", "throughout"])
def test_a_forged_counter_jump_does_not_stop_the_loop(tmp_path: Path, mode: str) -> None:
    """The forged datagram once, at once (before the plant's first sample), or every 20 ms
    from then until the run ends (mid-run too, whatever the machine's speed)."""
    out = tmp_path / "run"
    proc, cfg = _fly(out, "lockstep")
    port = cfg["link"]["controller_port"]
    sent = 0
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        while True:
            s.sendto(_forged_sensor(2**31 - 5), ("127.0.0.1", port))
            sent += 1
            if mode == "once" or proc.poll() is not None:
                break
            time.sleep(0.02)
    stdout, _ = proc.communicate(timeout=180)
    assert proc.returncode == 0, stdout[-3000:]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["passed"] and summary["timing"]["commands_missing"] == 0
    ts = read_series(out)
    assert ts["ctrl.counter_errors"][-1] == 0 and ts["ctrl.crc_errors"][-1] == 0
    counters = _controller_counters(out / "controller.log")
    refused = int(counters["foreign_sensor"])          # refused, and counted
    assert refused == 1 if mode == "once" else 10 <= refused <= sent, (refused, sent)


def _controller_pid(port: int) -> int:
    """The ase_rac process bound to 127.0.0.1:port (the run's controller)."""
    for proc in Path("/proc").iterdir():
        try:
            argv = (proc / "cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if argv and argv[0].endswith(b"ase_rac") and f"127.0.0.1:{port}".encode() in argv:
            return int(proc.name)
    raise AssertionError(f"no ase_rac on port {port}")


@pytest.mark.parametrize("stall_s", [0.06, 2.0])
def test_the_realtime_lane_rides_out_a_stalled_controller(tmp_path: Path,
                                                          stall_s: float) -> None:
    """SIGSTOP of the controller for 60 ms and for 2 s, mid-run, in realtime: the plant
    commands neutral after 3 missing samples, keeps listening, takes the controller back
    when it answers again (events controller_lost, controller_back) and flies to the end."""
    out = tmp_path / "run"
    proc, cfg = _fly(out)
    pid = _controller_pid(cfg["link"]["controller_port"])
    time.sleep(3.0)                            # the plant is up and flying (t about 2 s)
    os.kill(pid, signal.SIGSTOP)
    time.sleep(stall_s)
    os.kill(pid, signal.SIGCONT)
    stdout, _ = proc.communicate(timeout=120)
    assert proc.returncode in (0, 1), stdout[-3000:]      # flown to the end, judged
    summary = json.loads((out / "summary.json").read_text())
    kinds = [e["kind"] for e in summary["events"]]
    assert "controller_lost" in kinds and "controller_back" in kinds, kinds
    assert kinds.index("controller_lost") < kinds.index("controller_back")
    tm = summary["timing"]
    assert tm["controller_returns"] >= 1
    # the silence the plant saw is the stall (within 1 s: the loop's period, its wake-ups
    # and the host's other load)
    assert 3 <= tm["lost_samples_max"] <= round(stall_s / 0.0125) + 80, tm
    assert round(summary["metrics"]["duration_s"] / 0.0125) == 640
    # both sides' timing is in the summary: the plant's tick lateness (exact percentiles,
    # per sample in timing.csv) and the controller's own account (its stop line)
    assert 0.0 <= tm["wake_err_us_p50"] <= tm["wake_err_us_p99"] <= tm["wake_err_us_max"], tm
    ctrl = tm["controller"]
    # it stepped for every sample but those of the stall (it cannot step while stopped) and
    # the 80 of the lost-and-back margin above
    assert ctrl is not None and ctrl["reason"] == "signal", ctrl
    assert ctrl["steps"] >= 640 - round(stall_s / 0.0125) - 80, ctrl
    for key in ("deadline_misses", "ticks_skipped", "stale", "sensor_timeouts", "counter_errors"):
        assert isinstance(ctrl[key], int) and ctrl[key] >= 0, (key, ctrl)
    assert ctrl["wake_err_us_p50"] <= ctrl["wake_err_us_p99"] <= ctrl["wake_err_us_max"], ctrl
    # the stalled controller's own clock saw the stall. Stopped while asleep, its longest
    # wake-up is the stall (past the 4.096 ms where the histogram saturated before); stopped
    # while awake (waiting for a sample, most of a period), that step ends late, a missed
    # deadline, and its next tick is re-based past the stall's ticks, skipped (rt_loop.c):
    # CI saw that once, a 2 s stall with a 2.2 ms longest wake-up
    skipped = ctrl["deadline_misses"] >= 1 and ctrl["ticks_skipped"] >= 0.5 * stall_s / 0.0125
    assert ctrl["wake_err_us_max"] >= 0.5 * stall_s * 1e6 or skipped, ctrl
    timing = (out / "timing.csv").read_text().splitlines()
    head = timing[0].split(",")
    late = [float(r.split(",")[head.index("link.wake_err_us")]) for r in timing[1:]]
    assert len(late) == 640 and max(late) == pytest.approx(tm["wake_err_us_max"])


def test_injected_telemetry_does_not_enter_the_record(tmp_path: Path) -> None:
    """A local process read the run id from plant_config.json, connected to the recorder
    and published 100 future samples of 50 g: the recorder kept the first copy of each k,
    so they replaced the genuine ones and flipped the verdict. Now every genuine message
    carries the run key's tag: the forged ones are refused and counted, the run is judged
    on what the plant sent."""
    from ase_wire.telemetry import TelemetryPublisher

    out = tmp_path / "run"
    proc, cfg = _fly(out)
    key_file = Path(cfg["telemetry_key_file"])
    assert key_file.stat().st_mode & 0o777 == 0o600 and key_file.parent != out
    with TelemetryPublisher(cfg["run_id"], cfg["zenoh_connect"]) as forger:
        for k in range(400, 500):                  # ahead of the plant (realtime, t < 5 s)
            forger.sample({"k": k, "t": k / 80, "y": {"tip_accel_le": 50.0,
                                                      "tip_accel_te": 50.0}})
    stdout, _ = proc.communicate(timeout=120)
    # judged (0 or 1: a realtime flight on a loaded 2-core host may miss a budget), on the
    # plant's samples only: no 50 g in the record, every genuine sample in it
    assert proc.returncode in (0, 1), stdout[-3000:]
    summary = json.loads((out / "summary.json").read_text())
    rec = summary["timing"]["recorder"]
    assert rec["unauthenticated"] == 100 and rec["samples"] == 640, rec
    assert rec["conflicts"] == 0 and rec["duplicates"] == 0, rec
    assert summary["metrics"]["max_tip_accel_g"] < 10.0, summary["expectations"]
    series = read_series(out)
    assert float(abs(series["y.tip_accel_le"]).max()) < 10.0
    assert not key_file.exists()                   # the key is gone with the run
