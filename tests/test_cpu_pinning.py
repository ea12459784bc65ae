"""`hil run --pin-loop` (hil/cpu_pinning.py): in lockstep the plant and the controller on
the first CPU of the rig's set, the rig's threads on the others, and the rig's affinity as it
was afterwards."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from hil.controller_process import ControllerProcess
from hil.cpu_pinning import LoopPinning, split

ROOT = Path(__file__).resolve().parents[1]
CPUS = os.sched_getaffinity(0)
needs_two = pytest.mark.skipif(len(CPUS) < 2, reason="one CPU: nothing to pin")


def test_split() -> None:
    assert split({0}) is None
    assert split({3, 1, 2}) == ({1}, {2, 3})


@needs_two
def test_the_controller_and_the_rig_are_pinned_and_the_rig_restored(tmp_path: Path) -> None:
    before = os.sched_getaffinity(0)
    pinning = LoopPinning()
    try:
        assert pinning.active
        assert os.sched_getaffinity(0) == before - {min(before)}
        ctrl = ControllerProcess([sys.executable, "-c", "import time; time.sleep(30)"],
                                 tmp_path / "c.log", on_start=pinning.pin_loop_process)
        proc = ctrl.start()
        try:
            assert os.sched_getaffinity(proc.pid) == {min(before)}
        finally:
            proc.kill()
            proc.wait()
    finally:
        pinning.restore()
    assert os.sched_getaffinity(0) == before
    for task in Path("/proc/self/task").iterdir():
        assert os.sched_getaffinity(int(task.name)) == before


@needs_two
def test_a_pinned_run_flies_its_plant_loop_on_one_cpu_and_its_helpers_beside(
        tmp_path: Path) -> None:
    scn = tmp_path / "short.toml"
    scn.write_text((ROOT / "scenarios" / "lco_case2.toml").read_text()
                   .replace("duration_s = 8.0", "duration_s = 1.5"))
    cpus: dict[bool, list[int]] = {}
    helpers: dict[bool, list[int]] = {}
    for pin in (True, False):
        out = tmp_path / f"pin-{pin}"
        r = subprocess.run([sys.executable, "-m", "hil.cli", "run", str(scn), "--link",
                            "mavlink", "--mode", "lockstep", "--no-reference", "--out",
                            str(out), *(["--pin-loop"] if pin else [])],
                           cwd=ROOT, capture_output=True, text=True, timeout=300, check=False)
        assert r.returncode in (0, 1), r.stderr[-2000:]
        timing = json.loads((out / "summary.json").read_text())["timing"]
        cpus[pin], helpers[pin] = timing["plant_cpus"], timing["plant_helper_cpus"]
    assert cpus[True] == [min(CPUS)]
    assert helpers[True] == sorted(CPUS - {min(CPUS)})      # Zenoh's threads, off the loop's
    assert cpus[False] == sorted(CPUS) and helpers[False] == sorted(CPUS)
