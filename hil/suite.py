"""`hil suite`: many scenarios, in parallel, with a progress display, JUnit XML and an index.

    hil suite [DIR|FILES ...] [--jobs N] [--junit FILE] [--out DIR [--force]]
              [--link can|mavlink] [--mode lockstep|realtime] [--no-reference] [--iface IF]

Every ``*.toml`` under each DIR (recursively) and every FILE is one run of `hil run`: its own
worker process, its own loopback ports (leased collision-free, see hil/ports.py) and its own
directory ``OUT/<path relative to the common folder, without .toml>/`` with summary.json,
timeseries.csv, recording.mcap, report.html, plots/. The suite writes ``OUT/index.html``
(linking every run's report), ``OUT/junit.xml`` (or --junit FILE) and ``OUT/results.json``.
An --out holding files is refused unless --force, which clears those and each planned run's
previous outputs (as `hil run --force` does).

Runs on the can link where the host has no SocketCAN go together into one virtme-ng VM (this
same command inside it, see hil/vmlane.py) after the native runs, one after another: the VM
is emulated (TCG, about 30x slower), and sharing the host's cores with other runs, or two
runs inside it, starved lockstep runs into the plant's stall watchdog (measured: "controller
stopped answering" with --jobs 2). A scenario whose
timeline needs the can link (CAN error frames) is skipped when --link mavlink forces another
link. Exit codes: 0 every run passed (or was skipped), 1 an expectation failed, 2 bad input
or a rig failure in any run.

The CLI registers it with ``add_parser(subparsers)`` and dispatches ``main(ns)``; it also runs
as ``python -m hil.suite ...``.
"""

from __future__ import annotations

import argparse
import html
import json
import multiprocessing
import os
import queue
import shutil
import socket
import sys
import threading
import time
import traceback
import uuid
import xml.etree.ElementTree as ET
from concurrent.futures import Future, ProcessPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.progress import (
    BarColumn,
    Progress,
    SpinnerColumn,
    TaskProgressColumn,
    TextColumn,
    TimeElapsedColumn,
)
from rich.table import Table

from hil import vmlane
from hil.run import (
    ENV_IN_VM,
    OutDirError,
    RigError,
    RunOptions,
    claim_out_dir,
    needs_vm,
    run_scenario,
)
from hil.scenario import ScenarioError, load_scenario

ROOT = Path(__file__).resolve().parents[1]
INDEX_METRICS = ("switch_on_t_s", "identification_time_s", "suppression_time_s",
                 "max_tip_accel_g", "max_surface_deg", "open_loop_lco_amplitude_g")


@dataclass
class Spec:
    """One run of the suite."""

    id: str                      # OUT-relative directory, e.g. "faults/bus_silence"
    path: str                    # the scenario file
    name: str = ""               # the scenario's own name ([scenario] name)
    link: str = "can"
    mode: str = "lockstep"
    out: str = ""
    reference: bool = True
    iface: str = "vcan0"
    status: str = "queued"       # queued | passed | failed | error | skipped
    message: str = ""
    wall_s: float = 0.0
    summary: dict[str, Any] = field(default_factory=dict)
    in_vm: bool = False


SUITE_OUTPUTS = ("index.html", "junit.xml", "results.json")
"""What the suite itself writes into --out (each run has its folder: hil.run.RUN_OUTPUTS)."""


def default_jobs() -> int:
    return max(1, min(8, os.cpu_count() or 1))


def _add_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("paths", nargs="*", default=["scenarios"], metavar="DIR|FILES",
                   help="scenario folders (searched recursively) and files (default: scenarios)")
    p.add_argument("--jobs", "-j", type=int, default=default_jobs(),
                   help=f"parallel runs (default {default_jobs()})")
    p.add_argument("--junit", metavar="FILE", help="JUnit XML (default OUT/junit.xml)")
    p.add_argument("--out", metavar="DIR", help="output folder (default runs/suite-<time>); "
                   "a folder holding files is refused unless --force")
    p.add_argument("--force", action="store_true",
                   help="reuse a non-empty --out: clear the previous suite's outputs there")
    p.add_argument("--link", choices=["can", "mavlink"], help="override every scenario's link")
    p.add_argument("--mode", choices=["lockstep", "realtime"], help="override the mode")
    p.add_argument("--no-reference", action="store_true",
                   help="skip the open-loop reference runs")
    p.add_argument("--iface", default="vcan0")
    p.add_argument("--in-vm", action="store_true", help=argparse.SUPPRESS)


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register `suite` on the CLI's subparsers (argparse's _SubParsersAction)."""
    p: argparse.ArgumentParser = subparsers.add_parser(
        "suite", help="run scenarios in parallel (JUnit XML, HTML index)",
        description="Run many scenarios in parallel lockstep runs; write every run's report, "
                    "an HTML index and JUnit XML.")
    _add_args(p)
    return p


# ----------------------------------------------------------------------------- collecting

def collect(paths: list[str]) -> tuple[list[Path], list[str]]:
    """Scenario files (sorted, unique) and the problems (missing paths, empty folders)."""
    files: list[Path] = []
    problems: list[str] = []
    for raw in paths:
        p = Path(raw)
        if p.is_dir():
            found = sorted(q for q in p.rglob("*.toml")
                           if not any(part.startswith(".") for part in q.relative_to(p).parts))
            if not found:
                problems.append(f"{p}: no *.toml scenario files")
            files.extend(found)
        elif p.is_file():
            files.append(p)
        else:
            problems.append(f"{p}: no such file or folder")
    seen: set[Path] = set()
    unique = []
    for f in files:
        r = f.resolve()
        if r not in seen:
            seen.add(r)
            unique.append(f)
    return unique, problems


def _ids(files: list[Path]) -> list[str]:
    res = [f.resolve() for f in files]
    common = Path(os.path.commonpath([str(r.parent) for r in res])) if res else Path(".")
    return [r.relative_to(common).with_suffix("").as_posix() for r in res]


def plan(files: list[Path], ns: argparse.Namespace, out: Path) -> list[Spec]:
    """Validate every file and decide how it runs (native, VM, skipped, bad input)."""
    specs = []
    for f, rid in zip(files, _ids(files), strict=True):
        spec = Spec(id=rid, path=str(f), out=str(out / rid), reference=not ns.no_reference,
                    iface=ns.iface, name=f.stem)
        try:
            scn = load_scenario(f)
        except ScenarioError as exc:
            spec.status, spec.message = "error", f"bad scenario: {exc}"
            specs.append(spec)
            continue
        spec.name = scn.scenario.name
        spec.link = ns.link or scn.scenario.link
        spec.mode = ns.mode or scn.scenario.mode
        try:
            scn.check_link(spec.link)
        except ScenarioError as exc:
            spec.status, spec.message = "skipped", str(exc)
        else:
            spec.in_vm = needs_vm(spec.link)
        specs.append(spec)
    return specs


# ----------------------------------------------------------------------------- running

def _run_one(spec: Spec, progress_q: Any) -> Spec:
    """Worker process: fly one scenario (open-loop reference + closed loop)."""
    phases = ["open-loop", "closed-loop"] if spec.reference else ["closed-loop"]
    last = [-1.0]

    def progress(phase: str, frac: float) -> None:
        i = phases.index(phase) if phase in phases else 0
        total = (i + frac) / len(phases)
        if total - last[0] >= 0.01 or frac >= 1.0:
            last[0] = total
            progress_q.put((spec.id, phase, total))

    t0 = time.monotonic()
    out = Path(spec.out)
    try:
        res = run_scenario(RunOptions(scenario_path=Path(spec.path), link=spec.link,
                                      mode=spec.mode, out=out, reference=spec.reference,
                                      iface=spec.iface, quiet=True, progress=progress))
        spec.summary = res.summary
        spec.status = "passed" if res.passed else "failed"
        bad = [e for e in res.summary.get("expectations", []) if not e.get("passed")]
        spec.message = "; ".join(f"{e['name']}: limit {_fmt(e['limit'])}, measured "
                                 f"{_fmt(e['measured'])}" for e in bad)
    except ScenarioError as exc:
        spec.status, spec.message = "error", f"bad input: {exc}"
    except RigError as exc:
        spec.status, spec.message = "error", f"rig failure: {exc}"
    except Exception as exc:  # a bug must become a red line, not a dead suite
        spec.status = "error"
        spec.message = f"internal error: {type(exc).__name__}: {exc}\n{traceback.format_exc()}"
    if not spec.summary and (out / "summary.json").is_file():
        try:
            spec.summary = json.loads((out / "summary.json").read_text())
        except (OSError, ValueError):
            pass
    spec.wall_s = time.monotonic() - t0
    progress_q.put((spec.id, "done", 1.0))
    return spec


def _run_vm_group(specs: list[Spec], ns: argparse.Namespace, out: Path,
                  jobs: int) -> list[Spec]:
    """Run the can-link specs inside one VM (this command, there), then copy the outputs."""
    inner = ROOT / "runs" / f".vm-suite-{uuid.uuid4().hex[:8]}"
    cmd = [str(ROOT / ".venv" / "bin" / "python"), "-m", "hil.suite", *[s.path for s in specs],
           "--out", str(inner), "--jobs", str(jobs), "--link", "can", "--in-vm",
           "--iface", ns.iface]
    if ns.mode:
        cmd += ["--mode", ns.mode]
    if ns.no_reference:
        cmd += ["--no-reference"]
    try:
        missing = vmlane.ensure_vm_tools()
        if missing:
            raise vmlane.VmLaneError("missing: " + "; ".join(missing))
        res = vmlane.run_in_vm(cmd, cwd=ROOT, timeout_s=600.0 + 900.0 * len(specs),
                               env={ENV_IN_VM: "1"})
        results = json.loads((inner / "results.json").read_text())
    except Exception as exc:
        for s in specs:
            s.status, s.message = "error", f"rig failure: the VM lane failed: {exc}"
        return specs
    by_path = {str(Path(r["path"]).resolve()): r for r in results.get("runs", [])}
    for s in specs:
        r = by_path.get(str(Path(s.path).resolve()))
        if r is None:
            s.status = "error"
            s.message = f"not run in the VM (rc {res.returncode}): {res.stderr[-500:]}"
            continue
        src = Path(r["out"])
        if src.is_dir():
            shutil.copytree(src, s.out, dirs_exist_ok=True)
        s.status, s.message, s.wall_s = r["status"], r["message"], float(r["wall_s"])
        s.summary = r.get("summary", {})
    shutil.rmtree(inner, ignore_errors=True)
    return specs


class _Display:
    """rich progress: one bar per run (plant time recorded) and one for the suite."""

    def __init__(self, specs: list[Spec]) -> None:
        self.console = Console(stderr=True)
        self.progress = Progress(SpinnerColumn(), TextColumn("{task.description}"),
                                 BarColumn(), TaskProgressColumn(), TimeElapsedColumn(),
                                 TextColumn("{task.fields[status]}"), console=self.console)
        runnable = [s for s in specs if s.status == "queued"]
        self.total = self.progress.add_task("[bold]suite", total=max(1, len(runnable)),
                                            status=f"0/{len(runnable)} done")
        self.tasks: dict[str, Any] = {}
        width = max((len(s.id) for s in specs), default=10)
        for s in runnable:
            where = " (VM)" if s.in_vm else ""
            self.tasks[s.id] = self.progress.add_task(f"{s.id:<{width}}", total=1.0,
                                                      status=f"queued{where}")
        self.done = 0
        self.n = len(runnable)

    def __enter__(self) -> _Display:
        self.progress.start()
        return self

    def __exit__(self, *_exc: object) -> None:
        self.progress.stop()

    def update(self, rid: str, phase: str, frac: float) -> None:
        task = self.tasks.get(rid)
        if task is not None and phase != "done":
            self.progress.update(task, completed=frac, status=phase)

    def finished(self, spec: Spec) -> None:
        task = self.tasks.get(spec.id)
        style = {"passed": "green", "failed": "red", "error": "bold red"}.get(spec.status, "")
        if task is not None:
            self.progress.update(task, completed=1.0,
                                 status=f"[{style}]{spec.status.upper()}[/] {spec.wall_s:.1f} s")
        self.done += 1
        self.progress.update(self.total, completed=self.done, status=f"{self.done}/{self.n} done")
        first = spec.message.splitlines()[0] if spec.message else ""
        self.console.log(f"[{style}]{spec.status.upper():7}[/] {spec.id} "
                         f"({spec.link}, {spec.wall_s:.1f} s){': ' + first if first else ''}")


def run_specs(specs: list[Spec], ns: argparse.Namespace, out: Path) -> list[Spec]:
    jobs = max(1, int(ns.jobs))
    native = [s for s in specs if s.status == "queued" and not s.in_vm]
    in_vm = [s for s in specs if s.status == "queued" and s.in_vm]
    ctx = multiprocessing.get_context("spawn")
    with _Display(specs) as disp, ctx.Manager() as mgr:
        progress_q = mgr.Queue()
        vm_result: list[Spec] = []
        for s in in_vm:
            disp.update(s.id, "waits for the VM", 0.0)
        futures: dict[Future[Spec], Spec] = {}
        if native:
            with ProcessPoolExecutor(max_workers=min(jobs, len(native)), mp_context=ctx) as ex:
                for s in native:
                    futures[ex.submit(_run_one, s, progress_q)] = s
                pending = set(futures)
                while pending:
                    _drain(progress_q, disp)
                    for f in [f for f in pending if f.done()]:
                        pending.discard(f)
                        try:
                            done = f.result()
                        except Exception as exc:   # the worker process died
                            done = futures[f]
                            done.status, done.message = "error", f"worker died: {exc}"
                        _merge(specs, done)
                        disp.finished(done)
                    time.sleep(0.1)
        if in_vm:   # after the native runs, one run at a time (module docstring)
            for s in in_vm:
                disp.update(s.id, "in the VM", 0.0)
            vm_thread = threading.Thread(target=lambda: vm_result.extend(
                _run_vm_group(in_vm, ns, out, 1)), daemon=True)
            vm_thread.start()
            while vm_thread.is_alive():
                _drain(progress_q, disp)
                time.sleep(0.2)
            vm_thread.join()
            for s in vm_result:
                _merge(specs, s)
                disp.finished(s)
        _drain(progress_q, disp)
    return specs


def _drain(q: Any, disp: _Display) -> None:
    while True:
        try:
            rid, phase, frac = q.get_nowait()
        except queue.Empty:
            return
        disp.update(rid, phase, frac)


def _merge(specs: list[Spec], done: Spec) -> None:
    for i, s in enumerate(specs):
        if s.id == done.id:
            specs[i].__dict__.update(done.__dict__)


# ----------------------------------------------------------------------------- outputs

def _fmt(v: Any) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, list):
        return "[" + ", ".join(_fmt(x) for x in v) + "]"
    return str(v)


def write_junit(specs: list[Spec], path: Path, suite_wall_s: float) -> Path:
    counts = {k: sum(1 for s in specs if s.status == k)
              for k in ("failed", "error", "skipped")}
    root = ET.Element("testsuites", name="ase-hil", tests=str(len(specs)),
                      failures=str(counts["failed"]), errors=str(counts["error"]),
                      skipped=str(counts["skipped"]), time=f"{suite_wall_s:.3f}")
    ts = ET.SubElement(root, "testsuite", name="hil suite", tests=str(len(specs)),
                       failures=str(counts["failed"]), errors=str(counts["error"]),
                       skipped=str(counts["skipped"]), time=f"{suite_wall_s:.3f}",
                       timestamp=time.strftime("%Y-%m-%dT%H:%M:%S"),
                       hostname=socket.gethostname())
    for s in specs:
        parent = Path(s.id).parent.as_posix()
        classname = "scenarios" + ("." + parent.replace("/", ".") if parent != "." else "")
        tc = ET.SubElement(ts, "testcase", classname=classname, name=s.name or s.id,
                           time=f"{s.wall_s:.3f}", file=s.path)
        props = ET.SubElement(tc, "properties")
        for k, v in (("link", s.link), ("mode", s.mode), ("report",
                                                          str(Path(s.out) / "report.html"))):
            ET.SubElement(props, "property", name=k, value=v)
        for k, v in sorted((s.summary.get("metrics") or {}).items()):
            ET.SubElement(props, "property", name=f"metric.{k}", value=_fmt(v))
        if s.status == "failed":
            bad = [e for e in s.summary.get("expectations", []) if not e.get("passed")]
            el = ET.SubElement(tc, "failure", type="ExpectationFailed",
                               message=f"{len(bad)} expectation(s) failed")
            el.text = "\n".join(f"{e['name']}: limit {_fmt(e['limit'])}, measured "
                                f"{_fmt(e['measured'])}" for e in bad)
        elif s.status == "error":
            el = ET.SubElement(tc, "error", type="RigError" if "rig" in s.message else "Error",
                               message=s.message.splitlines()[0] if s.message else "error")
            el.text = s.message
        elif s.status == "skipped":
            ET.SubElement(tc, "skipped", message=s.message)
        out = ET.SubElement(tc, "system-out")
        rows = [f"{e['name']}: limit {_fmt(e['limit'])}, measured {_fmt(e['measured'])}, "
                f"{'pass' if e.get('passed') else 'FAIL'}"
                for e in s.summary.get("expectations", [])]
        out.text = "\n".join([f"report: {Path(s.out) / 'report.html'}", *rows])
    path.parent.mkdir(parents=True, exist_ok=True)
    ET.ElementTree(root).write(path, encoding="utf-8", xml_declaration=True)
    return path


_INDEX_CSS = """
body{font-family:Georgia,'Times New Roman',serif;max-width:75rem;margin:2rem auto;
padding:0 1rem;color:#111}h1{font-size:1.5rem}table{border-collapse:collapse;font-size:.9rem}
th,td{border:1px solid #ccc;padding:.25rem .5rem;text-align:left;vertical-align:top}
th{background:#f2f2f2}td.num{text-align:right;font-variant-numeric:tabular-nums}
.passed{color:#0a6b1f;font-weight:bold}.failed,.error{color:#b00020;font-weight:bold}
.skipped{color:#666;font-weight:bold}td.msg{font-size:.8rem;color:#444;max-width:28rem}
""".strip()


def write_index(specs: list[Spec], out: Path, suite_wall_s: float) -> Path:
    counts = {k: sum(1 for s in specs if s.status == k)
              for k in ("passed", "failed", "error", "skipped")}
    head = "".join(f"<th>{html.escape(h)}</th>" for h in
                   ("scenario", "file", "link", "mode", "result", "expectations",
                    *INDEX_METRICS, "wall (s)", "notes"))
    rows = []
    for s in specs:
        report = Path(s.out) / "report.html"
        rel = os.path.relpath(report, out)
        name = html.escape(s.id)
        cell = (f'<a href="{html.escape(Path(rel).as_posix())}">{name}</a>'
                if report.is_file() else name)
        exps = s.summary.get("expectations") or []
        n_ok = sum(1 for e in exps if e.get("passed"))
        m = s.summary.get("metrics") or {}
        nums = "".join(f'<td class="num">{html.escape(_fmt(m.get(k)))}</td>'
                       for k in INDEX_METRICS)
        msg = html.escape(s.message.splitlines()[0] if s.message else "")
        rows.append(f"<tr><td>{cell}</td><td>{html.escape(s.path)}</td>"
                    f"<td>{html.escape(s.link)}</td><td>{html.escape(s.mode)}</td>"
                    f'<td class="{s.status}">{s.status.upper()}</td>'
                    f'<td class="num">{n_ok}/{len(exps)}</td>{nums}'
                    f'<td class="num">{s.wall_s:.1f}</td><td class="msg">{msg}</td></tr>')
    summary = ", ".join(f"{v} {k}" for k, v in counts.items() if v)
    doc = f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>ase-hil suite</title>
<style>
{_INDEX_CSS}
</style>
</head>
<body>
<h1>ase-hil suite: {len(specs)} scenarios ({html.escape(summary)})</h1>
<p>Wall time {suite_wall_s:.1f} s. Each name links to the run's report; times are plant
seconds (switch-on from the start, identification and suppression after switch-on).</p>
<table><thead><tr>{head}</tr></thead><tbody>
{chr(10).join(rows)}
</tbody></table>
</body>
</html>
"""
    path = out / "index.html"
    path.write_text(doc, encoding="utf-8")
    return path


def print_table(specs: list[Spec], out: Path) -> None:
    con = Console()
    tab = Table(title=f"hil suite: {out}")
    for col in ("scenario", "link", "result", "switch-on", "ident.", "suppr.", "max tip g",
                "wall s"):
        tab.add_column(col, justify="left" if col in ("scenario", "link", "result")
                       else "right")
    style = {"passed": "green", "failed": "red", "error": "bold red", "skipped": "dim"}
    for s in specs:
        m = s.summary.get("metrics") or {}
        tab.add_row(s.id, s.link, f"[{style.get(s.status, '')}]{s.status.upper()}[/]",
                    _fmt(m.get("switch_on_t_s")), _fmt(m.get("identification_time_s")),
                    _fmt(m.get("suppression_time_s")), _fmt(m.get("max_tip_accel_g")),
                    f"{s.wall_s:.1f}")
    con.print(tab)


def exit_code(specs: list[Spec]) -> int:
    if any(s.status == "error" for s in specs):
        return 2
    if any(s.status == "failed" for s in specs):
        return 1
    return 0


def main(ns: argparse.Namespace) -> int:
    t0 = time.monotonic()
    files, problems = collect(list(ns.paths))
    if problems:
        for p in problems:
            print(f"hil suite: {p}", file=sys.stderr)
        return 2
    out = Path(ns.out).resolve() if ns.out else (
        ROOT / "runs" / f"suite-{time.strftime('%Y%m%d-%H%M%S')}")
    if not ns.in_vm:                    # (inside the VM --out is a new folder of the host's)
        try:
            claim_out_dir(out, ns.force, SUITE_OUTPUTS)
        except OutDirError as exc:
            print(f"hil suite: {exc}", file=sys.stderr)
            return 2
    out.mkdir(parents=True, exist_ok=True)
    specs = plan(files, ns, out)
    if ns.force:
        for s in specs:                 # each run's folder: its previous run's outputs
            claim_out_dir(Path(s.out), force=True)
    if not ns.in_vm:
        for s in specs:
            if s.status == "error":
                print(f"hil suite: {s.message}", file=sys.stderr)
    specs = run_specs(specs, ns, out)
    wall = time.monotonic() - t0
    junit = write_junit(specs, Path(ns.junit).resolve() if ns.junit else out / "junit.xml",
                        wall)
    index = write_index(specs, out, wall)
    (out / "results.json").write_text(json.dumps(
        {"runs": [asdict(s) for s in specs], "wall_s": wall, "exit_code": exit_code(specs)},
        indent=1, default=str) + "\n")
    if not ns.in_vm:
        print_table(specs, out)
        print(f"index: {index}\njunit: {junit}")
    return exit_code(specs)


def _cli(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="hil suite", description=add_parser.__doc__)
    _add_args(ap)
    try:
        ns = ap.parse_args(sys.argv[1:] if argv is None else argv)
    except SystemExit as exc:
        return 2 if exc.code else 0
    return main(ns)


if __name__ == "__main__":
    raise SystemExit(_cli())
