"""Fly the committed dispersed-wings campaign offline (tools/offline_campaign.py's fly_row, in
this process, one row at a time) with the probation subclass in place of RacReference.

    .venv/bin/python docs/studies/issue19_probation/run.py --label NAME \
        [--set NAME=VALUE ...] [--rows all|even|odd] [--only SCENARIO]

--set takes rac.reference.Params fields and ProbationParams' prob_* fields. Writes
out/NAME.json (every run's figures) and prints one summary row (and appends it to
out/summary.tsv).
"""
from __future__ import annotations

import argparse
import csv
import json
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(HERE))

import offline_campaign as oc  # noqa: E402
from probation import ProbationParams, ProbationRef  # noqa: E402

oc.RacReference = ProbationRef  # fly_with_pick builds the controller from these names
oc.Params = ProbationParams     # scenario_params / parse_set take their defaults from it

TOL_G = 0.05
LAST: dict = {}
_fly_with_pick = oc.fly_with_pick


def fly_with_pick(*args, **kw):  # type: ignore[no-untyped-def]
    out = _fly_with_pick(*args, **kw)
    LAST["ctrl"] = out[1]  # fly_row's closed-loop flight is its last
    return out


oc.fly_with_pick = fly_with_pick


def summarize(res: dict, label: str, rows: str) -> str:
    flown = {k: v for k, v in res.items() if v}
    worse = sorted(((v["peak_ratio"], k) for k, v in flown.items()
                    if v["peak_ratio"] > 1.0 + 1e-9), reverse=True)
    beyond = [k for k, v in flown.items() if v["closed_peak_g"] > v["open_peak_g"] + TOL_G]
    sup = [v["suppression_time_s"] for v in flown.values() if v["suppression_time_s"] is not None]
    ins = sum(v["suppressed_in_budget"] for v in flown.values())
    ref = sum(v["refused"] for v in flown.values())
    pref = sum(v.get("prob_refused", False) for v in flown.values())
    div = sum(v["logged_off_diverged"] for v in flown.values())
    med = statistics.median(sup) if sup else float("nan")
    w = f"{worse[0][0]:.2f}" if worse else "-"
    return (f"{label}\t{rows}\t{len(flown)}\t{len(worse)}\t{len(beyond)}\t{w}\t{ins}\t{ref}\t"
            f"{pref}\t{div}\t{med:.3f}")


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--label", required=True)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--rows", default="all", choices=["all", "even", "odd"])
    ap.add_argument("--only", default="")
    ap.add_argument("--cache", type=Path, default=ROOT / "build" / "case-cache")
    ap.add_argument("--runs", type=Path, default=ROOT / "docs/campaigns/dispersed_wings/runs.csv")
    a = ap.parse_args()
    over = oc.parse_set(a.set)
    with a.runs.open() as f:
        rows = [r for r in csv.DictReader(f) if not a.only or r["scenario"] == a.only]
    if a.rows != "all":
        par = 0 if a.rows == "even" else 1
        rows = [r for r in rows if int(r["draw"]) % 2 == par]
    t0 = time.monotonic()
    res = {}
    for r in rows:
        rid, v = oc.fly_row((r, over, a.cache, None))
        if v:
            c = LAST["ctrl"]
            v.update(prob_refused=c.pr_refusals > 0, prob_passes=c.pr_passes,
                     prob_log=c.pr_log, prob_nlog=c.pr_nlog, gross_trips=c.gross_trips,
                     open_loop_oscillates=r["open_loop_oscillates"])
        res[rid] = v
    dt = time.monotonic() - t0
    (HERE / "out").mkdir(exist_ok=True)
    (HERE / "out" / f"{a.label}.json").write_text(json.dumps(
        {"settings": a.set, "rows": a.rows, "runs": res}, indent=1))
    line = summarize(res, a.label, a.rows)
    with (HERE / "out" / "summary.tsv").open("a") as f:
        f.write(line + "\t" + " ".join(a.set) + "\n")
    print(line, f"({dt:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
