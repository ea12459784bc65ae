"""The plant's sub-step loop in C (plant_server/kernel/plant_step.c, plant_kernel.py) is an
accelerator of the numpy loop, never a second model: bit for bit the same states on every
database case, and a seeded lockstep run records the same bytes with it and without it
(issue 20: "without changing a recorded value")."""

from __future__ import annotations

import ctypes
from pathlib import Path

import numpy as np
import pytest

from ase_wire.names import DT
from plant_server import plant_kernel
from plant_server.case import load_case
from plant_server.dynamics import NormalStream, PlantDynamics

ROOT = Path(__file__).resolve().parents[1]
CASES = sorted(p.stem for p in (ROOT / "plant_server" / "data" / "models").glob("*.json"))


def test_the_kernel_is_built_and_in_use() -> None:
    # make test builds it (Makefile: plant-kernel, a prerequisite of build); a plant that
    # silently fell back to numpy would pass every other test, only slower
    assert plant_kernel.status() == "c", plant_kernel.status()


@pytest.mark.parametrize("name", CASES)
def test_the_c_loop_is_the_numpy_loop_bit_for_bit(name: str) -> None:
    case = load_case(name)
    fast = PlantDynamics(case, DT, rng=np.random.default_rng(3))
    ref = PlantDynamics(case, DT, rng=np.random.default_rng(3))
    assert fast._kernel is not None
    ref._kernel = None                      # the numpy loop
    x0 = fast.critical_mode_state(0.05)
    for p in (fast, ref):
        p.z[:len(x0)] = x0
    rng = np.random.default_rng(7)
    m = len(case.actuators)
    hits = 0
    for k in range(400):
        # mostly inside the limits, every 50th sample far beyond them; a gust; a surface
        # stuck from 150 to 250; the limits off for the last 50 samples
        u = rng.normal(0.0, 8.0, m) if k % 50 < 40 else rng.normal(0.0, 60.0, m)
        gust = float(rng.normal(0.0, 3.0)) if k >= 100 else 0.0
        if k in (150, 250):
            for p in (fast, ref):
                p.set_stuck(1 % m, 3.0 if k == 150 else None)
        limits = k < 350
        for p in (fast, ref):
            p.step(u, limits=limits, gust_mps=gust)
        assert fast.z.tobytes() == ref.z.tobytes(), (name, k, np.abs(fast.z - ref.z).max())
        # the sensors (and the fuselage's noise of a case without rigid-body states), from
        # the same noise stream: C against numpy and Python
        ys = [np.array(p.sense_sensors(4)).tobytes() for p in (fast, ref)]
        assert ys[0] == ys[1], (name, k)
        hits += int(np.any(np.abs(fast.surface_pos_deg) >= 0.999 * fast._pos_lim / (np.pi / 180)))
    assert hits > 0, "the trajectory never reached a position limit: the test tests less"
    assert fast.sense().tobytes() == ref.sense().tobytes()


def test_a_seeded_lockstep_run_records_the_same_bytes_with_and_without_the_kernel(
        hil_run, monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    runs = {}
    for kernel in ("c", "off"):
        if kernel == "off":
            monkeypatch.setenv(plant_kernel.ENV, "off")
        res = hil_run("scenarios/damage_case1.toml", link="mavlink", mode="lockstep",
                      duration=3.0, reference=False, out=tmp_path / kernel)
        runs[kernel] = (res.out / "timeseries.csv").read_bytes()
        loop = res.summary["timing"]["plant_loop"]
        assert loop == "c" if kernel == "c" else loop.startswith("numpy"), loop
    assert len(runs["c"]) > 10_000
    assert runs["c"] == runs["off"]


def test_the_noise_stream_is_the_generators_own_sequence() -> None:
    # sensor noise drawn in blocks must be the very draws one call per sample gives (the
    # recorded noise of a seed does not change): numpy's Generator fills one at a time
    a, b = np.random.default_rng(11), NormalStream(np.random.default_rng(11))
    b.BLOCK = 7                              # blocks that end inside a sample's draws
    for n in [2, 4, 0, 3, 1, 4] * 50:
        want = a.standard_normal(n)
        assert b.take(n).tobytes() == want.tobytes()
    addr_draws = np.random.default_rng(12).standard_normal(40)
    c = NormalStream(np.random.default_rng(12))
    got = [ctypes.c_double.from_address(c.take_address(1)).value for _ in range(40)]
    assert np.array(got).tobytes() == addr_draws.tobytes()
