"""Campaign throughput (issue 18; issue 20 deliverable 6): runs per minute of `hil campaign` on
the embedded Ray, against the same number of runs flown one after another by `hil suite
--jobs 1`, and how the campaign scales with Ray workers (1, 2, ... up to the cores).

    .venv/bin/python bench/bench_campaign.py [--runs-per-case 2] [--repeats 1]

The campaign is scenarios/campaigns/smoke.toml's two base scenarios with its dispersions,
`--runs-per-case` draws each; its wings are built once first into a private cache (so the
figures are the flights', Ray's and the rig's, not the model builds': a build is a once per
wing cost, docs/campaigns.md gives its time). The serial baseline flies the base scenarios
themselves as many times (`hil suite --jobs 1`, the same lockstep runs with their open-loop
references). Each figure is the wall time of the whole command, Ray's start and stop
included; the ratio to the serial baseline is measured in the same run of this script.
Writes bench/results/campaign.md and .json (bench/write_results.py assembles results.md).
"""

from __future__ import annotations

import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from write_results import machine_info, write_section

ROOT = Path(__file__).resolve().parents[1]
HIL = [sys.executable, "-m", "hil.cli"]
SMOKE = ROOT / "scenarios" / "campaigns" / "smoke.toml"


def _campaign_file(tmp: Path, runs: int) -> Path:
    text = SMOKE.read_text()
    text = re.sub(r"^runs = \d+", f"runs = {runs}", text, flags=re.M)
    text = text.replace('"../', f'"{ROOT / "scenarios"}/')
    p = tmp / "bench.toml"
    p.write_text(text)
    return p


def _timed(cmd: list[str]) -> float:
    t0 = time.monotonic()
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=False)
    if p.returncode not in (0, 1):
        raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stdout}\n{p.stderr}")
    return time.monotonic() - t0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs-per-case", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=1)
    ns = ap.parse_args()
    cores = os.cpu_count() or 1
    workers = sorted({1, *range(2, cores + 1)})
    with tempfile.TemporaryDirectory() as td:
        tmp = Path(td)
        camp = _campaign_file(tmp, ns.runs_per_case)
        n_runs = 2 * ns.runs_per_case
        cache = tmp / "cache"
        # the wings once (not timed): every timed campaign finds them in the cache
        _timed([*HIL, "campaign", str(camp), "--out", str(tmp / "warm"), "--cache", str(cache)])
        scen = [str(ROOT / "scenarios" / "lco_case1.toml"),
                str(ROOT / "scenarios" / "damage_case1.toml")]
        serial, by_w = [], {w: [] for w in workers}
        for rep in range(ns.repeats):
            copies = tmp / f"serial{rep}"
            copies.mkdir()
            files = []
            for i in range(ns.runs_per_case):
                for s in scen:      # the suite names a run by its file: one copy per run
                    dst = copies / f"{Path(s).stem}_{i}.toml"
                    dst.write_text(Path(s).read_text())
                    files.append(str(dst))
            serial.append(_timed([*HIL, "suite", *files, "--jobs", "1", "--link", "mavlink",
                                  "--out", str(tmp / f"suite{rep}")]))
            for w in workers:
                by_w[w].append(_timed([*HIL, "campaign", str(camp), "--out",
                                       str(tmp / f"c{rep}-{w}"), "--cache", str(cache),
                                       "--workers", str(w)]))

    def rpm(ts: list[float]) -> tuple[float, float, float]:
        r = [60.0 * n_runs / t for t in ts]
        return min(r), statistics.median(r), max(r)

    s_rpm = rpm(serial)
    rows = [f"| `hil suite --jobs 1` (serial) | {s_rpm[0]:.1f} | {s_rpm[1]:.1f} | "
            f"{s_rpm[2]:.1f} | 1.00 |"]
    data: dict[str, object] = {"runs": n_runs, "repeats": ns.repeats, "serial_s": serial,
                               "campaign_s": {str(w): v for w, v in by_w.items()},
                               "machine": machine_info(("hil/", "plant_server/", "firmware_c/"))}
    for w in workers:
        c = rpm(by_w[w])
        rows.append(f"| `hil campaign --workers {w}` (embedded Ray) | {c[0]:.1f} | {c[1]:.1f} "
                    f"| {c[2]:.1f} | {c[1] / s_rpm[1]:.2f} |")
    md = "\n".join([
        f"{n_runs} lockstep runs (each an open-loop reference and a closed-loop flight of 8 s "
        f"over MAVLink), {ns.repeats} repeat(s); wall time of the whole command, Ray's start "
        "and stop included, wings prebuilt in the case cache. Runs per minute (min / median / "
        "max) and the ratio to the serial suite measured in the same run.",
        "",
        "| how | runs/min min | median | max | vs serial |",
        "|---|---|---|---|---|",
        *rows,
        "",
        "What a campaign run costs beyond `hil run`: Ray's start and stop (about 8 s on this "
        "machine), and per run a `hil models build-case` process that finds the wing in the "
        "cache (a Python start and the pipeline's imports, 1-2 s); with a few runs that "
        "overhead is the difference, with hundreds it is Ray's start once and the cache look-"
        "ups. The machine's load at the start is in results.md's header (this figure is "
        "sensitive to it: a run is one core).",
        "",
        "No budget: DESIGN section 6 sets none for a campaign; the figure bounds how many "
        "runs a night on one machine holds. Scaling with workers is bounded by the cores: "
        "each lockstep run keeps about one core busy (the plant, the controller and the "
        "recorder take turns).",
    ])
    write_section("campaign", "Campaign throughput: hil campaign on Ray against hil suite "
                  "serially", md, data, [])
    print(md)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
