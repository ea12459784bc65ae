"""Every variant's rows (out/*.json written by run.py or tools/offline_campaign.py --json) on all
206 wings and on the even / odd draws (tune on even, report odd): runs worse than open loop (any,
beyond the 0.05 g tolerance, worst ratio), suppressed within budget, refused, median suppression.
    .venv/bin/python docs/studies/issue19_probation/split.py [LABEL ...]"""
import json
import statistics
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def row(runs: dict, part: str) -> str:
    sel = {k: v for k, v in runs.items() if v and (
        part == "all" or int(k.rsplit("-", 1)[1]) % 2 == (0 if part == "even" else 1))}
    worse = [v["peak_ratio"] for v in sel.values() if v["peak_ratio"] > 1 + 1e-9]
    beyond = sum(v["closed_peak_g"] > v["open_peak_g"] + 0.05 for v in sel.values())
    sup = [v["suppression_time_s"] for v in sel.values() if v["suppression_time_s"] is not None]
    ins = sum(v["suppressed_in_budget"] for v in sel.values())
    ref = sum(v["refused"] for v in sel.values())
    pref = sum(bool(v.get("prob_refused")) for v in sel.values())
    med = f"{statistics.median(sup):.2f}" if sup else "-"
    w = f"{max(worse):.2f}" if worse else "-"
    return f"{len(sel):4d} {len(worse):5d} {beyond:6d} {w:>6s} {ins:5d} {ref:6d} {pref:6d} {med:>6s}"


labels = sys.argv[1:] or sorted(p.stem for p in (HERE / "out").glob("*.json")
                                if p.stem not in ("linear_gain",))
print(f"{'variant':28s} {'part':5s} {'runs':>4s} {'worse':>5s} {'>0.05g':>6s} {'worst':>6s} "
      f"{'supp':>5s} {'refus':>6s} {'trialR':>6s} {'median':>6s}")
for lab in labels:
    d = json.loads((HERE / "out" / f"{lab}.json").read_text())
    runs = d.get("runs", d)
    for part in ("all", "even", "odd"):
        print(f"{lab:28s} {part:5s} {row(runs, part)}")
