"""Assemble bench/results.md from the benchmarks' sections (issue 20; `make bench`).

    .venv/bin/python bench/write_results.py [--results-dir bench/results] [--out bench/results.md]

Each benchmark script writes its own section, bench/results/<name>.md (markdown, starting
with a level-2 heading) and bench/results/<name>.json (what it measured, with the budgets it
checked: write_section below). This script puts them under one header (the machine, the
date and the commit of this assembly; each section states its own measurement's), known
sections first in SECTION_ORDER, any other by name, and lists last every budget a section
missed; it prints that list last too and exits 0 (a measurement, not a test: a miss is a
line of output, not a failure). Exit 1 only when there is no section at all.

A new benchmark (loop latency, soak, campaign throughput) adds a section by calling
write_section(name, title, markdown, data, misses) and, if it should come in a fixed place,
its name to SECTION_ORDER. machine_info() is the header every section quotes.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import platform
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS_DIR = ROOT / "bench" / "results"
RESULTS_MD = ROOT / "bench" / "results.md"
SECTION_FORMAT = "ase-hil-bench-section/1"
# Known sections, in this order (issue 20's deliverables); others follow by name.
SECTION_ORDER = ("core", "loop", "soak", "soak_short", "campaign")


def _run(cmd: list[str]) -> str:
    try:
        return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=True,
                              timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def machine_info(relevant: tuple[str, ...] = ()) -> dict[str, object]:
    """The machine and the tree a measurement ran on. relevant: path prefixes whose
    uncommitted changes would change the measured figures (named in 'dirty_relevant')."""
    status = _run(["git", "status", "--porcelain"]).splitlines()
    changed = [line[3:] for line in status if line.strip()]
    return {
        "uname": _run(["uname", "-a"]) or " ".join(platform.uname()),
        "cpu": cpu_model(),
        "cpus": os.cpu_count(),
        "loadavg": Path("/proc/loadavg").read_text().split()[:3]
        if Path("/proc/loadavg").exists() else [],
        "date": dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M:%S UTC"),
        "commit": _run(["git", "rev-parse", "HEAD"]) or "unknown",
        "dirty": len(changed),
        "dirty_relevant": sorted(p for p in changed if relevant and p.startswith(relevant)),
        "python": platform.python_version(),
    }


def machine_lines(m: dict[str, object]) -> list[str]:
    dirty = "clean tree" if not m.get("dirty") else \
        f"{m['dirty']} uncommitted path(s)"
    rel = m.get("dirty_relevant") or []
    if m.get("dirty"):
        dirty += (", of which measured code: " + ", ".join(f"`{p}`" for p in rel)) if rel \
            else ", none in the measured code"  # type: ignore[union-attr]
    load = m.get("loadavg") or []
    return [
        f"- machine: `{m.get('uname')}`",
        f"- cpu: {m.get('cpu')}, {m.get('cpus')} logical CPUs; load average at start "
        f"{' '.join(str(x) for x in load)}",  # type: ignore[union-attr]
        f"- date: {m.get('date')}",
        f"- commit: `{m.get('commit')}` ({dirty})",
    ]


def write_section(name: str, title: str, markdown: str, data: dict[str, object],
                  misses: list[str], results_dir: Path = RESULTS_DIR) -> tuple[Path, Path]:
    """bench/results/<name>.md (a '## title' heading, then markdown) and <name>.json."""
    results_dir.mkdir(parents=True, exist_ok=True)
    md = results_dir / f"{name}.md"
    js = results_dir / f"{name}.json"
    md.write_text(f"## {title}\n\n{markdown.strip()}\n")
    doc = {"format": SECTION_FORMAT, "name": name, "title": title, "misses": misses, **data}
    js.write_text(json.dumps(doc, indent=1, sort_keys=False) + "\n")
    return md, js


def _order(name: str) -> tuple[int, str]:
    return (SECTION_ORDER.index(name) if name in SECTION_ORDER else len(SECTION_ORDER), name)


def assemble(results_dir: Path = RESULTS_DIR) -> tuple[str, list[tuple[str, str]]]:
    """(results.md's text, [(section title, missed budget)])."""
    names = sorted((p.stem for p in results_dir.glob("*.md")), key=_order)
    misses: list[tuple[str, str]] = []
    parts: list[str] = []
    for n in names:
        parts.append((results_dir / f"{n}.md").read_text().strip())
        js = results_dir / f"{n}.json"
        if js.exists():
            doc = json.loads(js.read_text())
            misses += [(str(doc.get("title", n)), str(x)) for x in doc.get("misses", [])]
    head = [
        "# Benchmarks",
        "",
        "Generated by `make bench` (bench/write_results.py from bench/results/*.md); do not "
        "edit by hand: rerun it. How to run each benchmark: bench/README.md. Budgets: "
        "DESIGN.md section 6. Figures are min / median / max over repeats; a ratio is measured "
        "within each repeat, so that it holds on a shared machine. Each section names the "
        "date and commit it was measured at; this page was assembled on:",
        "",
        *machine_lines(machine_info()),
        "",
        f"Sections: {', '.join(names) if names else 'none'}.",
    ]
    tail = ["## Budgets missed", ""]
    tail += [f"- {t}: {x}" for t, x in misses] if misses else ["None: every budget checked is met."]
    text = "\n\n".join(["\n".join(head), *parts, "\n".join(tail)]) + "\n"
    return text, misses


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--results-dir", type=Path, default=RESULTS_DIR)
    ap.add_argument("--out", type=Path, default=RESULTS_MD)
    args = ap.parse_args(argv)
    if not any(args.results_dir.glob("*.md")):
        print(f"write_results: no section in {args.results_dir}", file=sys.stderr)
        return 1
    text, misses = assemble(args.results_dir)
    args.out.write_text(text)
    shown = args.out.relative_to(ROOT) if args.out.is_relative_to(ROOT) else args.out
    print(f"bench: wrote {shown}")
    if misses:
        print(f"bench: {len(misses)} budget(s) missed:")
        for t, x in misses:
            print(f"  MISSED  {t}: {x}")
    else:
        print("bench: every budget checked is met")
    return 0


if __name__ == "__main__":
    sys.exit(main())
