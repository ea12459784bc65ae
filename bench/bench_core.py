"""The controller core's step time: C without Python against the Python reference, in one
run (issue 20, deliverable 2; DESIGN.md section 6).

    .venv/bin/python bench/bench_core.py [--repeats 5] [--c-replays 20] [--m7 run|log|off]

What it does, in order:
1. builds the C benchmark (bench/c/rac_bench.c, CMake target rac_bench in build/firmware_c,
   the build `make build` configures; configured here if it is not) and reads from it every
   run's inputs (--dump-inputs: the shared vectors, the block 5 run, every design case);
2. per repeat (at least 5), run by run: one rac_bench process (every rac_step of
   --c-replays replays of the run timed, warm cache, --raw: every time) and, right after it,
   the Python reference (rac.reference.RacReference, stepped as tests/test_rac_binding.py
   steps it) over --py-replays replays of the same inputs, every step timed with
   time.perf_counter_ns. The C figures pool every timed step of every run; the ratio
   Python / C is the time of the same steps (each step's time its median over the
   replays: preemptions dropped on both sides), within the repeat and the run, so that it
   holds when the machine is shared;
3. the Cortex-M7 instructions per step from the QEMU firmware lanes (mk/firmware.mk): the
   lanes' step_budget test (firmware_c/target/replay.c under qemu-system-arm -icount, which
   prints them) is rerun from its build directory (build/firmware_m7_target,
   build/firmware_m7f_target; rebuilt first, a few seconds) when the lane has been built
   (`make firmware-test`); otherwise the lane's last ctest log is quoted, or the output says
   that it was not measured. Instruction counts are deterministic: no repeats.
4. writes bench/results/core.md and core.json (bench/write_results.py assembles
   bench/results.md from them; `make bench` runs both).
Every figure is min / median / max over the repeats; the budgets are judged on the median:
core step median <= 10 us and p99 <= 30 us (over all steps, and per run), at least 50x the
Python reference (time of the same steps), at most 50 000 M7 instructions per step.
A missed budget is printed, never an error: exit 0 unless a step of the benchmark failed.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import shlex
import shutil
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from write_results import ROOT, machine_info, machine_lines, write_section

BUILD = ROOT / "build" / "firmware_c"
BENCH_BIN_REL = Path("bench") / "rac_bench"
VECTOR_DIR = ROOT / "tests" / "vectors"
# DESIGN.md section 6
BUDGET_MEDIAN_US = 10.0
BUDGET_P99_US = 30.0
BUDGET_RATIO = 50.0
BUDGET_M7_INSN = 50_000
M7_LANES = (("m7", "Cortex-M7 double"), ("m7f", "Cortex-M7 single (as flown)"))
# uncommitted changes under these would change the figures (named in the output)
RELEVANT = ("firmware_c/", "rac/", "bench/c/", "bench/bench_core.py", "tests/vectors/",
            "tools/vectors_to_c.py")
KINDS = ("switch_on", "mpe_begin", "mpe_finish", "logoff_test", "plain")
KIND_LABEL = {
    "all": "every step",
    "switch_on": "switch-on step (block 8 fires)",
    "mpe_begin": "MPE update, 1st half (rac_mpe_begin: snapshot, factor)",
    "mpe_finish": "MPE update, 2nd half (rac_mpe_finish: solve, theta, id_error)",
    "logoff_test": "block 9 stability-test step (one squaring)",
    "plain": "other steps (armed, logged off, faulted)",
}
INSN_RE = re.compile(
    r"insn: rac_step over (\d+) steps: median (\d+), p99 (\d+), max (\d+) \(([^)]*)\); "
    r"steps with an MPE update: (\d+)(?:, median (\d+))?; budget (\d+) \(\+-(\d+)\)")


def log(msg: str) -> None:
    print(f"bench_core: {msg}", flush=True)


# --- the C benchmark ------------------------------------------------------------------------

def build_bench(build_dir: Path = BUILD) -> Path:
    """Configure (if needed) and build rac_bench; its path."""
    if not (build_dir / "CMakeCache.txt").exists():
        subprocess.run(["cmake", "-S", str(ROOT / "firmware_c"), "-B", str(build_dir),
                        "-DCMAKE_BUILD_TYPE=RelWithDebInfo"], check=True,
                       stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", str(build_dir), "--target", "rac_bench", "-j2"],
                   check=True, stdout=subprocess.DEVNULL)
    return build_dir / BENCH_BIN_REL


def run_c(binary: Path, replays: int, only: list[str] | None = None) -> dict:
    """One rac_bench process (--raw: every timed step)."""
    cmd = [str(binary), "--repeats", str(replays), "--raw"]
    for name in only or []:
        cmd += ["--only", name]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True, timeout=600)
    return json.loads(out.stdout)


# --- the Python reference on the same inputs --------------------------------------------------

@dataclass
class PyRun:
    name: str
    kind: str
    design: str
    params: str           # a vector's name (its parameters) or "default"
    auto_select: bool
    events: dict[int, list[dict[str, object]]]
    y: np.ndarray


def load_inputs(binary: Path, only: list[str] | None = None) -> list[PyRun]:
    cmd = [str(binary), "--dump-inputs"]
    for name in only or []:
        cmd += ["--only", name]
    doc = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True,
                                    timeout=120).stdout)
    runs = []
    for r in doc["runs"]:
        events: dict[int, list[dict[str, object]]] = {}
        for ev in r["events"]:
            events.setdefault(int(ev["k"]), []).append(ev)
        y = np.array([[math.nan if v is None else float(v) for v in row] for row in r["y"]])
        runs.append(PyRun(r["name"], r["kind"], r["design"], r["params"], r["auto_select"],
                          events, y))
    return runs


def _reference(run: PyRun) -> object:
    from rac.binding import load_vector
    from rac.design import DESIGN_JSON, load_design
    from rac.reference import Params, RacReference

    prm = Params() if run.params == "default" else \
        load_vector(VECTOR_DIR / f"{run.params}.json").params
    ref = RacReference(load_design(run.design), prm)  # type: ignore[arg-type]
    if run.auto_select:
        names = list(json.loads((ROOT / DESIGN_JSON).read_text())["cases"])
        ref.set_database([load_design(n) for n in names])  # type: ignore[misc]
    return ref


def time_python(run: PyRun, replays: int = 1) -> tuple[np.ndarray, int]:
    """Per-step nanoseconds of `replays` replays of `run` by the reference (replays x steps,
    each replay from a new RacReference); steps that raised."""
    from rac.binding import apply_events

    ns = np.empty((replays, len(run.y)), dtype=np.int64)
    raised = 0
    clock = time.perf_counter_ns
    for i in range(replays):
        ref = _reference(run)
        step = ref.step  # type: ignore[attr-defined]
        for k in range(len(run.y)):
            apply_events(ref, run.events.get(k, []))
            y = run.y[k]
            t0 = clock()
            try:
                step(y)
            except (np.linalg.LinAlgError, FloatingPointError):
                raised += 1
            ns[i, k] = clock() - t0
    return ns, raised


def stats_us(ns: np.ndarray) -> dict[str, float]:
    """median, p99 (nearest rank, as rac_bench), max, mean in microseconds."""
    a = np.sort(np.asarray(ns, dtype=np.float64))
    n = a.size

    def rank(q: float) -> float:
        return float(a[min(max(math.ceil(q * n) - 1, 0), n - 1)])

    return {"n": n, "median_us": rank(0.5) * 1e-3, "p99_us": rank(0.99) * 1e-3,
            "max_us": float(a[-1]) * 1e-3, "mean_us": float(a.mean()) * 1e-3}


# --- the Cortex-M7 instructions per step (QEMU lanes) ----------------------------------------

def _parse_insn(text: str) -> dict[str, object] | None:
    m = INSN_RE.search(text)
    if m is None:
        return None
    return {"steps": int(m[1]), "median": int(m[2]), "p99": int(m[3]), "max": int(m[4]),
            "max_at": m[5], "mpe_steps": int(m[6]),
            "mpe_median": int(m[7]) if m[7] else None, "budget": int(m[8]),
            "resolution": int(m[9])}


def m7_instructions(lane: str, label: str, how: str) -> dict[str, object]:
    """The lane's instruction counts: rerun (how == 'run'), from its last ctest log, or why
    not."""
    d = ROOT / "build" / f"firmware_{lane}_target"
    test = f"{lane}_step_budget"
    out: dict[str, object] = {"lane": lane, "label": label, "dir": str(d.relative_to(ROOT))}
    if how == "off":
        return {**out, "status": "off", "note": "not measured (--m7 off)"}
    notes = []
    if how == "run" and (d / "CTestTestfile.cmake").exists() and shutil.which("qemu-system-arm"):
        try:
            subprocess.run(["cmake", "--build", str(d), "--target", "rac_replay", "-j2"],
                           check=True, capture_output=True, text=True, timeout=900)
            # the test's command from the lane's CTestTestfile.cmake (not through ctest,
            # which would overwrite the lane's Testing/Temporary/LastTest.log)
            cmdline = re.search(rf"^add_test\((?:\[=\[)?{test}(?:\]=\])? (.*)\)$",
                                (d / "CTestTestfile.cmake").read_text(), re.M)
            if cmdline is None:
                raise RuntimeError(f"no test {test} in {d}/CTestTestfile.cmake")
            res = subprocess.run(shlex.split(cmdline[1]), capture_output=True, text=True,
                                 timeout=300, cwd=d)
            got = _parse_insn(res.stdout + res.stderr)
            if got is not None:
                return {**out, **got, "status": "measured", "passed": res.returncode == 0,
                        "note": f"rerun now: `{test}` (firmware_c/target/replay.c under "
                                "qemu-system-arm -icount shift=0) from "
                                f"{out['dir']}"}
            notes.append(f"{test} printed no instruction count (exit {res.returncode})")
        except (OSError, subprocess.SubprocessError, RuntimeError) as e:
            notes.append(f"rerun failed: {e}")
    elif how == "run":
        notes.append(f"{out['dir']} not built (`make firmware-test` builds it)"
                     if not (d / "CTestTestfile.cmake").exists() else "no qemu-system-arm")
    logf = d / "Testing" / "Temporary" / "LastTest.log"
    if logf.exists():
        got = _parse_insn(logf.read_text(errors="replace"))
        if got is not None:
            when = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime(logf.stat().st_mtime))
            notes.append(f"quoted from the lane's last ctest log ({logf.relative_to(ROOT)}, "
                         f"{when}; not rerun, may predate this commit)")
            return {**out, **got, "status": "from_log", "note": "; ".join(notes)}
    notes.append("not measured: no result of the lane found")
    return {**out, "status": "absent", "note": "; ".join(notes)}


# --- figures --------------------------------------------------------------------------------

KIND_BIT = {k: 1 << i for i, k in enumerate(("all", *KINDS))}  # rac_bench's "kinds" order


@dataclass
class RunSample:
    """One run in one repeat: rac_bench's raw times (replays x steps), its steps' kinds, and
    the reference's per-step times (None without Python)."""

    c: dict
    raw: np.ndarray       # (replays, steps) ns
    kinds: np.ndarray     # (steps,) bits
    py: np.ndarray | None  # (Python replays, steps) ns
    py_raised: int

    def c_step(self) -> np.ndarray:
        """Each step's time: its median over the replays."""
        return np.median(self.raw, axis=0)

    def py_step(self) -> np.ndarray:
        assert self.py is not None
        return np.median(self.py, axis=0)


def sample(c_doc: dict, py: tuple[np.ndarray, int] | None) -> RunSample:
    r = c_doc["runs"][0]
    raw = np.asarray(r["step_ns"], dtype=np.int64).reshape(c_doc["repeats"], r["steps"])
    return RunSample(r, raw, np.asarray(r["step_kinds"], dtype=np.int64),
                     None if py is None else py[0], 0 if py is None else py[1])


def repeat_figures(samples: list[RunSample]) -> dict[str, float]:
    """The figures of one repeat (every run), keyed as in the tables."""
    f: dict[str, float] = {}
    c_all = np.concatenate([s.raw.ravel() for s in samples])
    k_all = np.concatenate([np.tile(s.kinds, s.raw.shape[0]) for s in samples])
    for kind in ("all", *KINDS):
        sel = c_all[(k_all & KIND_BIT[kind]) != 0]
        if sel.size:
            for stat, v in stats_us(sel).items():
                if stat != "n":
                    f[f"c.{kind}.{stat}"] = v
    if all(s.py is not None for s in samples):
        py_raw = np.concatenate([s.py.ravel() for s in samples])  # type: ignore[union-attr]
        for stat, v in stats_us(py_raw).items():
            if stat != "n":
                f[f"py.all.{stat}"] = v
        c_step = np.concatenate([s.c_step() for s in samples])
        py_step = np.concatenate([s.py_step() for s in samples])
        k_one = np.concatenate([s.kinds for s in samples])
        f["ratio.total"] = float(py_step.sum() / c_step.sum())
        f["ratio.paired"] = float(np.median(py_step / np.maximum(c_step, 1.0)))
        for kind in KINDS:
            sel = (k_one & KIND_BIT[kind]) != 0
            if sel.any():
                f[f"py.{kind}.median_us"] = float(np.median(py_step[sel])) * 1e-3
                f[f"ratio.{kind}.total"] = float(py_step[sel].sum() / c_step[sel].sum())
    for s in samples:
        name = s.c["name"]
        st = stats_us(s.raw.ravel())
        for stat in ("median_us", "p99_us", "max_us"):
            f[f"run.{name}.c.{stat}"] = st[stat]
        kinds = np.tile(s.kinds, s.raw.shape[0])
        for kind in ("switch_on", "mpe_begin", "mpe_finish"):
            sel = s.raw.ravel()[(kinds & KIND_BIT[kind]) != 0]
            if sel.size:
                f[f"run.{name}.c.{kind}.median_us"] = float(np.median(sel)) * 1e-3
        if s.py is not None:
            f[f"run.{name}.py.median_us"] = float(np.median(s.py)) * 1e-3
            f[f"run.{name}.ratio"] = float(s.py_step().sum() / s.c_step().sum())
    f["c.timer_overhead_ns"] = float(np.median([s_.c.get("_overhead", 0.0)
                                                for s_ in samples]))
    return f


def mmm(values: list[float]) -> dict[str, object]:
    return {"min": min(values), "median": statistics.median(values), "max": max(values),
            "values": values}


def _f(x: object, nd: int = 2) -> str:
    if x is None or not isinstance(x, (int, float)) or not math.isfinite(x):
        return "-"
    return f"{x:.{nd}f}"


def _row(label: str, fig: dict[str, object], nd: int, budget: str = "",
         met: bool | None = None) -> str:
    mark = "" if met is None else ("met" if met else "**MISSED**")
    return (f"| {label} | {_f(fig['min'], nd)} | {_f(fig['median'], nd)} | "
            f"{_f(fig['max'], nd)} | {budget} | {mark} |")


def _drive(source: str) -> str:
    """rac_bench's 'source' of a run, short."""
    m = re.match(r"synthetic: .*? ([0-9.]+) Hz", source)
    if m:
        return f"synthetic, {float(m[1]):.2f} Hz"
    return source.split(" (")[0]


def report(F: dict[str, dict], runs_c: list[dict], build: dict, m7: list[dict], meta: dict,
           nrep: int, replays: int, py_replays: int, n_py: int, py_raised: int,
           unstable: list[str]) -> tuple[str, dict, list[str]]:
    """The section's markdown, its data, the budgets missed."""
    misses: list[str] = []

    def check(label: str, key: str, ok_if: str, bound: float, unit: str) -> bool:
        v = float(F[key]["median"])  # type: ignore[arg-type]
        ok = v <= bound if ok_if == "<=" else v >= bound
        if not ok:
            misses.append(f"{label}: {v:.2f}{unit} (median of {nrep} repeats), budget "
                          f"{'≤' if ok_if == '<=' else '≥'} {bound:g}{unit}")
        return ok

    o2 = "-O2" in build["flags"] and "-fsanitize" not in build["flags"] \
        and "--coverage" not in build["flags"]
    lines = [
        "What: `rac_step` of the C core (firmware_c/src/core, the rac_core library ase_rac "
        "links) timed by bench/c/rac_bench.c without Python, against the Python reference "
        "(rac/reference.py) on the same inputs in the same repeat; `make bench` or "
        "`.venv/bin/python bench/bench_core.py` regenerates it (bench/README.md).",
        "",
        *machine_lines(meta),
        f"- C build: {build['compiler']}, {build['build_type']}, `{build['flags']}`, "
        f"rac_real {build['rac_real']}"
        + ("" if o2 else " (**not the -O2 build the budget is stated for**)"),
        f"- repeats: {nrep}. In each, run by run: one rac_bench process timing every step of "
        f"{replays} replays of the run (after an untimed one: warm cache), then "
        + (f"the Python reference over {py_replays} replays of the same run" if n_py else
           "no Python reference (--no-python)")
        + "; clock_gettime(CLOCK_MONOTONIC) around each rac_step (its own cost, "
        f"{_f(F['c.timer_overhead_ns']['median'], 0)} ns, not subtracted), "
        "time.perf_counter_ns around each RacReference.step. C figures pool every timed step "
        "of every run. The ratio is the reference's time over the C core's for the same "
        "steps (each step's time its median over the replays, which drops the preemptions), "
        "within the repeat; by step kind on the same footing (the kinds are the C core's: "
        "the reference splits an MPE update otherwise, its first half carrying the solve).",
        "- runs: every shared vector (tests/vectors/rac_*.json, its own design, parameters and "
        "events), rac_lco_case1 with block 5 on the whole design table (`auto_`), and every "
        "design case (`case_`: default parameters, engaged at sample 0, driven by the sensor "
        "data of a vector of that case, or by a synthetic decaying sinusoid at the case's "
        "critical frequency where no vector covers it; the per-run table names the source). "
        "Open loop: the controller's commands do not act on the recorded data.",
        "",
        "| figure | min | median | max | budget | |",
        "|---|---:|---:|---:|---|---|",
        _row("C step median, every step (us)", F["c.all.median_us"], 3, "≤ 10 us",
             check("C core step median, every step", "c.all.median_us", "<=",
                   BUDGET_MEDIAN_US, " us")),
        _row("C step p99, every step (us)", F["c.all.p99_us"], 3, "≤ 30 us",
             check("C core step p99, every step", "c.all.p99_us", "<=", BUDGET_P99_US,
                   " us")),
        _row("C step max, every step (us)", F["c.all.max_us"], 1),
        _row("C step mean, every step (us)", F["c.all.mean_us"], 3),
    ]
    for kind in KINDS:
        for stat in ("median_us", "p99_us"):
            key = f"c.{kind}.{stat}"
            if key in F:
                lines.append(_row(f"C {KIND_LABEL[kind]}: {stat[:-3]} (us)", F[key], 3))
    if "ratio.total" in F:
        lines += [
            _row("Python reference step median (us)", F["py.all.median_us"], 1),
            _row("Python reference step p99 (us)", F["py.all.p99_us"], 1),
            _row("Python reference step mean (us)", F["py.all.mean_us"], 1),
            _row("ratio Python / C: time of the same steps", F["ratio.total"], 1, "≥ 50",
                 check("C core against the Python reference (time of the same steps)",
                       "ratio.total", ">=", BUDGET_RATIO, "x")),
            _row("ratio Python / C: median of the step-by-step ratios", F["ratio.paired"], 1),
        ]
        for kind in ("switch_on", "mpe_begin", "mpe_finish", "logoff_test", "plain"):
            if f"ratio.{kind}.total" in F:
                lines.append(_row(f"ratio Python / C: {KIND_LABEL[kind]}",
                                  F[f"ratio.{kind}.total"], 1))
    else:
        misses.append("C core against the Python reference: not measured (--no-python)")
    for lane in m7:
        label = f"{lane['label']}, instructions per step"
        if lane.get("median") is None:
            lines.append(f"| {label} | - | - | - | ≤ 50 000 | not measured |")
            misses.append(f"{label}: not measured ({lane['note']})")
            continue
        ok = int(lane["max"]) <= BUDGET_M7_INSN  # type: ignore[arg-type]
        if not ok:
            misses.append(f"{label}: max {lane['max']}, budget ≤ 50 000 ({lane['note']})")
        for stat in ("median", "p99", "max", "mpe_median"):
            v = lane.get(stat)
            what = "median of the MPE-update steps" if stat == "mpe_median" else stat
            budget, mark = ("≤ 50 000", "met" if ok else "**MISSED**") if stat == "max" \
                else ("", "")
            lines.append(f"| {label}: {what} (deterministic, ±{lane['resolution']}) | {v} | "
                         f"{v} | {v} | {budget} | {mark} |")
    lines.append("")
    for lane in m7:
        extra = ""
        if lane.get("median") is not None:
            extra = (f" {lane['steps']} steps (the shared vectors and the block 5 run, "
                     f"firmware_c/target/replay.c); largest: {lane['max_at']}.")
        lines.append(f"- {lane['label']} ({lane['lane']}): {lane['note']}.{extra}")
    if py_raised:
        lines.append(f"- Python reference: {py_raised} steps raised (LinAlgError), timed all "
                     "the same.")
    if unstable:
        lines.append(f"- step kinds differed between replays in: {', '.join(unstable)}.")
    lines += [
        "",
        "Per run (each figure the median over the repeats; us; ratio as above, over the run; "
        "a run marked MISSED has its median above 10 us or its p99 above 30 us):",
        "",
        "| run | steps | drive | C median | C p99 | C max | switch-on | MPE 1st | MPE 2nd | "
        "Python median | ratio |",
        "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in runs_c:
        name = r["name"]

        def med(key: str, nd: int = 3, _name: str = name) -> str:
            v = F.get(f"run.{_name}.{key}")
            return _f(v["median"], nd) if v else "-"

        okm = check(f"C core step median, run {name}", f"run.{name}.c.median_us", "<=",
                    BUDGET_MEDIAN_US, " us")
        okp = check(f"C core step p99, run {name}", f"run.{name}.c.p99_us", "<=",
                    BUDGET_P99_US, " us")
        flag = "" if okm and okp else " **MISSED**"
        lines.append(
            f"| {name}{flag} | {r['steps']} | {_drive(r['source'])} | {med('c.median_us')} | "
            f"{med('c.p99_us')} | {med('c.max_us', 1)} | {med('c.switch_on.median_us')} | "
            f"{med('c.mpe_begin.median_us')} | {med('c.mpe_finish.median_us')} | "
            f"{med('py.median_us', 1)} | {med('ratio', 1)} |")
    synth = next((r["source"] for r in runs_c if r["source"].startswith("synth")), None)
    if synth:
        lines += ["", f"Synthetic drive (the design cases no vector covers): "
                  f"{re.sub(r'frequency [0-9.]+ Hz', 'frequency', synth.split(': ', 1)[1])}; "
                  "the critical frequency (the drive column above) and the two wing tips' "
                  "magnitudes are the case's block 5 signature (firmware_c/generated/design), "
                  "the second tip 45 deg ahead (the signature holds magnitudes only)."]
    lines += [
        "",
        "Step kinds (rac_bench.c): the switch-on step is the one block 8 fires in "
        "(report.switch_on_sample); an MPE update is spread over two steps "
        "(firmware_c/src/core/rac_mpe.h): rac_mpe_begin (snapshot of the window's sums, the "
        "factor of G + lam I) and rac_mpe_finish on the next step (the solve, theta += kappa "
        "dtheta, the trust region, id_error); a block 9 step carries one squaring of the "
        "stability test; the kinds overlap (a block 9 step is also an MPE step). A max is "
        "one step in tens of thousands on a shared, non-real-time machine: preemption, not "
        "the core; the budgets are on the median and the p99.",
    ]
    data = {"meta": meta, "c_build": build, "repeats": nrep, "c_replays": replays,
            "figures": F, "m7": m7,
            "budgets": {"median_us": BUDGET_MEDIAN_US, "p99_us": BUDGET_P99_US,
                        "ratio": BUDGET_RATIO, "m7_insn": BUDGET_M7_INSN}}
    return "\n".join(lines), data, misses


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeats", type=int, default=5,
                    help="repeats (default 5, the least the results page asks for)")
    ap.add_argument("--c-replays", type=int, default=20,
                    help="timed replays of a run per rac_bench process (default 20)")
    ap.add_argument("--py-replays", type=int, default=3,
                    help="replays of a run by the Python reference per repeat (default 3)")
    ap.add_argument("--only", action="append", help="this run only (repeatable)")
    ap.add_argument("--no-python", action="store_true", help="skip the Python reference")
    ap.add_argument("--m7", choices=("run", "log", "off"), default="run",
                    help="M7 instructions: rerun the lanes' step_budget (default), quote "
                    "their last log, or skip")
    ap.add_argument("--build-dir", type=Path, default=BUILD)
    ap.add_argument("--results-dir", type=Path, default=ROOT / "bench" / "results")
    args = ap.parse_args(argv)
    if min(args.repeats, args.c_replays, args.py_replays) < 1:
        ap.error("--repeats, --c-replays and --py-replays must be positive")
    if args.repeats < 5:
        log(f"{args.repeats} repeats: fewer than the 5 the results page asks for")

    meta = machine_info(RELEVANT)
    log("building rac_bench")
    binary = build_bench(args.build_dir)
    runs = load_inputs(binary, args.only)
    if not args.no_python:
        log(f"Python reference: {len(runs)} runs, {sum(len(r.y) for r in runs)} steps per "
            "repeat (warming up on the first)")
        time_python(runs[0])
    per_repeat: list[dict[str, float]] = []
    last: list[RunSample] = []
    build: dict = {}
    py_raised = 0
    unstable: set[str] = set()
    for i in range(args.repeats):
        t0 = time.monotonic()
        samples = []
        for run in runs:  # C then Python, run by run: the ratio's two halves close in time
            c_doc = run_c(binary, args.c_replays, [run.name])
            c_doc["runs"][0]["_overhead"] = c_doc["timer_overhead_ns"]
            build = {k: c_doc[k] for k in ("compiler", "build_type", "flags", "rac_real")}
            if not c_doc["runs"][0]["kinds_stable"]:
                unstable.add(run.name)
            samples.append(sample(c_doc, None if args.no_python else
                                  time_python(run, args.py_replays)))
        py_raised += sum(s.py_raised for s in samples)
        f = repeat_figures(samples)
        per_repeat.append(f)
        last = samples
        msg = f"repeat {i + 1}/{args.repeats}: C median {f['c.all.median_us']:.3f} us, " \
              f"p99 {f['c.all.p99_us']:.3f} us"
        if "ratio.total" in f:
            msg += f"; Python median {f['py.all.median_us']:.1f} us; ratio " \
                   f"{f['ratio.total']:.1f}x (step by step {f['ratio.paired']:.1f}x)"
        log(f"{msg} ({time.monotonic() - t0:.1f} s)")
    keys = sorted(set().union(*per_repeat))
    F = {k: mmm([f[k] for f in per_repeat if k in f]) for k in keys}
    m7 = []
    for lane, label in M7_LANES:
        got = m7_instructions(lane, label, args.m7)
        log(f"{lane}: {got['status']}"
            + (f", median {got['median']} / p99 {got['p99']} / max {got['max']} instructions"
               if got.get("median") is not None else f" ({got['note']})"))
        m7.append(got)
    runs_c = [{k: v for k, v in s.c.items() if k not in ("step_ns", "step_kinds", "_overhead")}
              for s in last]
    md, data, misses = report(F, runs_c, build, m7, meta, args.repeats, args.c_replays,
                              args.py_replays, 0 if args.no_python else len(runs), py_raised,
                              sorted(unstable))
    mdp, _ = write_section("core", "Controller core step: C without Python, the Python "
                           "reference, the Cortex-M7", md, data, misses, args.results_dir)
    log(f"wrote {mdp.relative_to(ROOT) if mdp.is_relative_to(ROOT) else mdp}"
        f" ({len(misses)} budget(s) missed)")
    for m in misses:
        log(f"MISSED {m}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
