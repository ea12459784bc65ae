"""Smoke of the controller core's benchmark (bench/c/rac_bench.c, `make bench`): it runs over
every shared vector and every design case and produces sane numbers. No timing budget is
asserted here: the budgets are measured by `make bench` (bench/results.md), not tested."""

from __future__ import annotations

import importlib.util
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
BUILD = ROOT / "build" / "firmware_c"
BENCH = BUILD / "bench" / "rac_bench"
DESIGN_JSON = ROOT / "firmware_c" / "generated" / "design" / "rac_design_table.json"
KINDS = ("all", "switch_on", "mpe_begin", "mpe_finish", "logoff_test", "plain")


@pytest.fixture(scope="module")
def bench() -> Path:
    if not (BUILD / "CMakeCache.txt").exists():
        pytest.skip("build/firmware_c is not configured: run `make build`")
    subprocess.run(["cmake", "--build", str(BUILD), "--target", "rac_bench", "-j2"],
                   check=True, capture_output=True, timeout=600)
    assert BENCH.is_file()
    return BENCH


@pytest.fixture(scope="module")
def result(bench: Path) -> dict:
    out = subprocess.run([str(bench), "--repeats", "2"], check=True, capture_output=True,
                         text=True, timeout=120)
    return json.loads(out.stdout)


def _sane(s: dict, what: str) -> None:
    vals = [s["median_us"], s["p99_us"], s["max_us"], s["mean_us"]]
    assert all(math.isfinite(v) and v > 0 for v in vals), f"{what}: {s}"
    assert s["median_us"] <= s["p99_us"] <= s["max_us"], f"{what}: {s}"


def test_runs_cover_every_vector_and_design_case(result: dict) -> None:
    assert result["format"] == "ase-hil-rac-bench/1"
    assert result["repeats"] == 2
    runs = {r["name"]: r for r in result["runs"]}
    vectors = {p.stem for p in (ROOT / "tests" / "vectors").glob("rac_*.json")}
    assert {n for n, r in runs.items() if r["kind"] == "vector"} == vectors
    assert "auto_rac_lco_case1" in runs
    cases = set(json.loads(DESIGN_JSON.read_text())["cases"])
    by_case = {r["design"]: r for r in runs.values() if r["kind"] == "case"}
    assert set(by_case) == cases
    covered = {json.loads((ROOT / "tests" / "vectors" / f"{v}.json").read_text())["case"]
               for v in vectors}
    for name, r in by_case.items():
        want = "vector " if name in covered else "synthetic: decaying sinusoid at the critical"
        assert r["source"].startswith(want), f"{name}: {r['source']}"


def test_numbers_are_sane(result: dict) -> None:
    assert result["timer_overhead_ns"] > 0
    total = 0
    for r in result["runs"]:
        n = r["steps"] * result["repeats"]
        total += n
        assert r["all"]["n"] == n, r["name"]
        _sane(r["all"], r["name"])
        # every run switches on; a run whose design the model gate refuses never commands
        # nor updates its model (rac_model_gate, and design cases flown off their window)
        assert r["switch_on"]["n"] >= result["repeats"], f"{r['name']}: no switch_on step"
        _sane(r["switch_on"], f"{r['name']} switch_on")
        for kind in ("mpe_begin", "mpe_finish"):
            if r[kind]["n"]:
                _sane(r[kind], f"{r['name']} {kind}")
        assert sum(r[k]["n"] for k in ("switch_on", "plain")) <= n
    assert result["summary"]["all"]["n"] == total
    for kind in ("mpe_begin", "mpe_finish"):   # each half of an update timed, over the runs
        assert result["summary"][kind]["n"] >= result["repeats"], f"no {kind} step at all"
    for kind in KINDS:
        _sane(result["summary"][kind], f"summary {kind}")


def test_dumped_inputs_are_the_timed_runs(bench: Path, result: dict) -> None:
    out = subprocess.run([str(bench), "--dump-inputs"], check=True, capture_output=True,
                         text=True, timeout=120)
    dump = {r["name"]: r for r in json.loads(out.stdout)["runs"]}
    assert set(dump) == {r["name"] for r in result["runs"]}
    for r in result["runs"]:
        assert len(dump[r["name"]]["y"]) == r["steps"]
        assert dump[r["name"]]["events"], r["name"]


def test_bad_usage_is_exit_2(bench: Path) -> None:
    for args in (["--repeats", "0"], ["--only", "no_such_run"], ["--bogus"]):
        assert subprocess.run([str(bench), *args], capture_output=True,
                              timeout=30).returncode == 2, args


def test_results_page_lists_sections_in_order_and_misses_last(tmp_path: Path) -> None:
    spec = importlib.util.spec_from_file_location("write_results",
                                                  ROOT / "bench" / "write_results.py")
    assert spec is not None and spec.loader is not None
    wr = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(wr)
    wr.write_section("zeta", "Zeta", "z", {}, [], tmp_path)
    wr.write_section("core", "Core", "c", {}, ["p99: 31 us, budget 30 us"], tmp_path)
    text, misses = wr.assemble(tmp_path)
    assert text.index("## Core") < text.index("## Zeta") < text.index("## Budgets missed")
    assert misses == [("Core", "p99: 31 us, budget 30 us")]
    assert text.rstrip().endswith("- Core: p99: 31 us, budget 30 us")


def test_raw_times_are_every_timed_step(bench: Path) -> None:
    out = subprocess.run([str(bench), "--repeats", "2", "--raw", "--only", "rac_guards_off"],
                         check=True, capture_output=True, text=True, timeout=60)
    (r,) = json.loads(out.stdout)["runs"]
    assert len(r["step_ns"]) == 2 * r["steps"] and len(r["step_kinds"]) == r["steps"]
    assert r["kinds_stable"] and all(v > 0 for v in r["step_ns"])
    assert all(k & 1 for k in r["step_kinds"])  # bit 0: "all"


def test_the_loop_benchmark_runs_and_accounts_for_the_loop(tmp_path: Path) -> None:
    """bench/bench_loop.py at smoke size (one 2 s lockstep and one realtime run over
    MAVLink, one profiled): every figure is there and the breakdown covers the loop."""
    res = subprocess.run([str(ROOT / ".venv" / "bin" / "python"), "bench/bench_loop.py",
                          "--repeats", "1", "--realtime-repeats", "1", "--duration", "2",
                          "--no-vm", "--results-dir", str(tmp_path)], cwd=ROOT, capture_output=True,
                         text=True, timeout=600)
    assert res.returncode == 0, res.stderr[-3000:]
    doc = json.loads((tmp_path / "loop.json").read_text())
    (run,) = doc["lockstep_mavlink"]
    assert run["real_time_factor"] > 1.0 and run["latency_us_p50"] > 0
    assert run["controller"]["steps"] >= 150          # 160 samples, less the engage's
    (rt,) = doc["realtime_mavlink"]
    assert rt["wake_err_us_p99"] is not None and abs(rt["real_time_factor"] - 1.0) < 0.1
    # the plant's loop thread asked for real-time scheduling: granted, or refused with why
    assert (rt["plant_rt"] == "SCHED_FIFO 48, mlockall"
            or rt["plant_rt"].startswith("off: SCHED_FIFO priority 48: ")), rt["plant_rt"]
    for r in (rt, run):                          # the CPU latency hold, in both modes
        assert (r["plant_cpu_latency"] == "0 us"
                or r["plant_cpu_latency"].startswith("not held: ")), r["plant_cpu_latency"]
    assert run["plant_rt"] == "off: lockstep"
    (floor,) = doc["udp_echo_floor"]               # the host's round trip beside it: 160 ticks
    assert floor["n"] == 160 and 0 < floor["p50"] <= floor["p99"] <= floor["max"]
    split = doc["breakdown"]
    assert all(-0.01 <= v <= 1.0 for v in split.values()), split
    assert abs(sum(split.values()) - 1.0) < 1e-9
    # the C calls' own time holds the controller's turn: the largest part of a sample
    assert split["the C calls (block, exchange, kernel: their own time)"] > 0.1, split
    assert split["telemetry (the payloads, JSON, HMAC tag, Zenoh put)"] > 0.0, split
    # the budgets it checks are either met or listed as missed, never silently skipped
    assert isinstance(doc["misses"], list)
    md = (tmp_path / "loop.md").read_text()
    assert "| floor: UDP echo between two processes at 80 Hz |" in md
    assert "| lockstep, mavlink, --pin-loop |" in md and "| lockstep, mavlink, not pinned |" in md
    (pinned,) = doc["lockstep_mavlink_pinned"]
    assert pinned["real_time_factor"] > 1.0 and len(pinned["plant_cpus"]) == 1
    # the Python path's link alone (the same exchange with ase_rac, nothing else): the
    # ceiling of a loop without the C exchange, kept beside it
    (link_floor,) = doc["python_link_floor"]
    assert link_floor["real_time_factor"] > 1.0
    assert "| floor: the plant's link alone, in Python, against ase_rac (one CPU) |" in md
    assert doc["plant_loop_mavlink"] == ["c"]
    # the pinned run's samples by the C calls' own clocks: flown in blocks, every part
    # positive (the Python part is the run's wall time less the C parts)
    assert pinned["plant_exchange"] == "c" and pinned["plant_samples_in_blocks"] > 100
    cs = doc["c_split_us"]
    assert len(cs) == 5 and all(v > 0 for v in cs.values()), cs
    assert "| the whole sample |" in md


def test_the_soak_reads_the_hosts_steal_time_per_cpu() -> None:
    """bench_soak.StealSampler: one window per interval, a total for every CPU, the summary's
    counts consistent (a window over 20 ms is also over 10 ms)."""
    sys.path.insert(0, str(ROOT / "bench"))
    from bench_soak import StealSampler

    with StealSampler(every_s=0.02) as st:
        time.sleep(0.3)
    s = st.summary()
    assert s["windows"] >= 5
    assert set(s["total_s"]) == {f"cpu{i}" for i in range(os.cpu_count() or 1)}
    assert all(v >= 0 for v in s["total_s"].values())
    assert s["windows_over_20ms"] <= s["windows_over_10ms"] <= s["windows"]
    assert 0 <= s["max_window_s"] < 1.0
