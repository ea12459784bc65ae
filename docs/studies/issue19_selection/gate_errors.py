"""The window errors of every table design at the model gate, for given campaign runs.
    .venv/bin/python docs/studies/issue19_selection/gate_errors.py RUN_ID [...] [--set NAME=VALUE]"""
import argparse
import csv
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))
import offline_campaign as oc  # noqa: E402

from rac import reference  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("runs", nargs="+")
ap.add_argument("--set", action="append", default=[])
a = ap.parse_args()
over = oc.parse_set(a.set)
rows = {r["run_id"]: r for r in csv.DictReader(
    (ROOT / "docs/campaigns/dispersed_wings/runs.csv").open())}


class Probe(reference.RacReference):
    def gate_check(self):
        if self.gate_scan == 0 and not self.select_pending and \
                len(self.win_phi) >= self._gate_need() and self.table:
            errs = sorted((self._window_error(d), d.name) for d in self.table)
            print("   gate at", round(self.since_on * self.prm.dt, 3), "block5",
                  self.selected, round(self.select_residual, 1), " ".join(
                      f"{n}:{e:.3f}" for e, n in errs))
        super().gate_check()


oc.RacReference = Probe
for rid in a.runs:
    r = rows[rid]
    print(rid, {k: r[k] for k in r if k.startswith("d.") and r[k]})
    res = oc.fly_row((r, over, ROOT / "build/case-cache", None))[1]
    print("  ", {k: res[k] for k in ("design", "peak_ratio", "suppression_time_s", "refused")})
