"""A runner killed mid-flight leaves no controller and no plant behind (`hil run` starts
ase_rac with `--exit-with-parent` its own pid and gives the plant its pid as `parent_pid`:
the kernel's parent-death signal, firmware_c/port/linux/main.c and plant_server/lifetime.py).
Before it, an `ase_rac` of a SIGKILLed `hil run` (a campaign's timeout, a kill -9) ran on for
hours: the rig starts it with `--idle-timeout-s 0`, so nothing else ends it; and a realtime
plant flew on to its scenario's end, publishing into the void."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HIL = ROOT / ".venv" / "bin" / "hil"


def _children(pid: int) -> dict[int, str]:
    """pid -> command line of the processes whose parent is `pid`."""
    out: dict[int, str] = {}
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            stat = (d / "stat").read_text()
            cmd = (d / "cmdline").read_bytes().replace(b"\0", b" ").decode()
        except OSError:
            continue
        if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
            out[int(d.name)] = cmd
    return out


def _ended(pid: int) -> bool:
    """Gone, or a zombie its new parent has not reaped yet (it has stopped running)."""
    try:
        return (Path("/proc") / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()[0] == "Z"
    except OSError:
        return True


def test_a_killed_runner_leaves_no_controller_and_no_plant_running(tmp_path: Path) -> None:
    out = tmp_path / "run"
    runner = subprocess.Popen([str(HIL), "run", "scenarios/lco_case2.toml", "--link", "mavlink",
                               "--mode", "realtime", "--no-reference", "--out", str(out)],
                              cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                              start_new_session=True)
    ctrl = plant = None
    try:
        t_end = time.monotonic() + 60.0
        while time.monotonic() < t_end and runner.poll() is None:
            kids = _children(runner.pid)
            ctrl = next((p for p, c in kids.items() if "ase_rac" in c), None)
            plant = next((p for p, c in kids.items() if "plant_server" in c), None)
            if ctrl is not None and plant is not None:
                break
            time.sleep(0.1)
        assert ctrl is not None and plant is not None and runner.poll() is None, \
            "the flight never started"
        assert f"--exit-with-parent {runner.pid}" in _children(runner.pid)[ctrl]
        assert json.loads((out / "plant_config.json").read_text())["parent_pid"] == runner.pid
        time.sleep(1.0)                                   # flying
        os.kill(runner.pid, signal.SIGKILL)
        t_kill = time.monotonic()
        runner.wait()
        t_end = time.monotonic() + 10.0
        while time.monotonic() < t_end and not _ended(ctrl):
            time.sleep(0.05)
        assert _ended(ctrl), "the controller outlived its killed runner"
        # it stopped as on SIGTERM, cleanly: its stop line is the log's last
        last = (out / "controller.log").read_text().strip().splitlines()[-1]
        assert last.startswith("ase_rac: stop") and "reason=signal" in last, last
        # without its runner's death signal the realtime plant rides out the controller's
        # silence for realtime_lost_end_s (5 s) before it ends: it must end well before
        while time.monotonic() < t_kill + 2.0 and not _ended(plant):
            time.sleep(0.05)
        assert _ended(plant), "the plant outlived its killed runner"
        assert "Traceback" not in (out / "plant.log").read_text()    # a clean stop
    finally:
        try:
            os.killpg(runner.pid, signal.SIGKILL)         # the plant, if it still flies
        except ProcessLookupError:
            pass


def test_a_plant_whose_runner_has_already_gone_does_not_fly(tmp_path: Path) -> None:
    """The parent named in the configuration is not the plant's parent (it ended before the
    plant could ask to end with it): the plant stops at once, as if the kernel had sent it
    SIGTERM, before it opens a session or a socket."""
    cfg = {"case": "lco_case2", "duration_s": 1.0, "seed": 1, "mode": "lockstep",
           "run_id": "orphan", "zenoh_connect": "tcp/127.0.0.1:9",
           "link": {"kind": "mavlink", "plant_port": 9, "controller_port": 9},
           "parent_pid": 1}
    path = tmp_path / "plant_config.json"
    path.write_text(json.dumps(cfg))
    p = subprocess.run([str(ROOT / ".venv" / "bin" / "python"), "-m", "plant_server.server",
                        str(path)], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert p.returncode == 128 + signal.SIGTERM, p.stderr
    assert "the runner (pid 1) has already ended; not flying" in p.stderr
