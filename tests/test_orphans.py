"""A runner killed mid-flight leaves no controller behind (`hil run` starts ase_rac with
`--exit-with-parent` its own pid: the kernel's parent-death signal, firmware_c/port/linux/
main.c). Before it, an `ase_rac` of a SIGKILLed `hil run` (a campaign's timeout, a kill -9)
ran on for hours: the rig starts it with `--idle-timeout-s 0`, so nothing else ends it."""

from __future__ import annotations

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


def test_a_killed_runner_leaves_no_controller_running(tmp_path: Path) -> None:
    out = tmp_path / "run"
    runner = subprocess.Popen([str(HIL), "run", "scenarios/lco_case2.toml", "--link", "mavlink",
                               "--mode", "realtime", "--no-reference", "--out", str(out)],
                              cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                              start_new_session=True)
    ctrl = None
    try:
        t_end = time.monotonic() + 60.0
        while time.monotonic() < t_end and runner.poll() is None:
            kids = _children(runner.pid)
            ctrl = next((p for p, c in kids.items() if "ase_rac" in c), None)
            if ctrl is not None and any("plant_server" in c for c in kids.values()):
                break
            time.sleep(0.1)
        assert ctrl is not None and runner.poll() is None, "the flight never started"
        assert f"--exit-with-parent {runner.pid}" in _children(runner.pid)[ctrl]
        time.sleep(1.0)                                   # flying
        os.kill(runner.pid, signal.SIGKILL)
        runner.wait()
        t_end = time.monotonic() + 10.0
        while time.monotonic() < t_end and not _ended(ctrl):
            time.sleep(0.05)
        assert _ended(ctrl), "the controller outlived its killed runner"
        # it stopped as on SIGTERM, cleanly: its stop line is the log's last
        last = (out / "controller.log").read_text().strip().splitlines()[-1]
        assert last.startswith("ase_rac: stop") and "reason=signal" in last, last
    finally:
        try:
            os.killpg(runner.pid, signal.SIGKILL)         # the plant, if it still flies
        except ProcessLookupError:
            pass
