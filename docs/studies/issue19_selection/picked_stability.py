"""For each run of an offline_campaign --json: is the flown design's law (theta0 frozen)
linearly stable on the run's wing? Cross-tabulated with made worse / suppressed.
    .venv/bin/python docs/studies/issue19_selection/picked_stability.py RESULT.json [--design FILE]"""
import argparse
import csv
import json
import sys
from collections import Counter
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT))
from ase_wire.names import DT  # noqa: E402
from plant_server.case import load_case_ref  # noqa: E402
from rac import design as dsg  # noqa: E402
from rac import design_lq  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("result", type=Path)
ap.add_argument("--design", type=Path, default=ROOT / dsg.DESIGN_JSON)
a = ap.parse_args()
cases = json.loads(a.design.read_text())["cases"]
res = json.loads(a.result.read_text())
keys = {r["run_id"]: r["case_key"] for r in
        csv.DictReader((ROOT / "docs/campaigns/dispersed_wings/runs.csv").open())}
tab = Counter()
for rid, v in res.items():
    if not v or v["refused"]:
        continue
    case = load_case_ref(str(sorted((ROOT / "build/case-cache").glob(f"{keys[rid]}*.json"))[0]))
    d = cases[v["design"]]
    k = np.hstack([np.array(d["K1"]), np.array(d["K2"])])
    fcs = not int(case.flight.get("n_rigid", 0))
    rad = 0.0
    for z in (0.0, 0.08):
        ad, bd, cd = design_lq.design_model(case, DT, z, fcs)
        lp = design_lq.loop(ad, bd, cd, np.array(d["theta0"]), np.array(d["L0"]), d["p"], d["m"],
                            d["q"])
        rad = max(rad, design_lq.spectral_radius(lp, k))
    worse = v["closed_peak_g"] - v["open_peak_g"] > 0.05
    tab[("stable" if rad < 1 else "unstable", "worse" if worse else
         "suppressed" if v["suppressed_in_budget"] else "neither")] += 1
for k in sorted(tab):
    print(k, tab[k])
