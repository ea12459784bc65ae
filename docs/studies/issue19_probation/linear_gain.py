"""Linear root locus in loop gain of the flown law on each campaign wing (theta frozen at theta0,
the design's loop of rac.design_lq with the plant's input scaled by g, the law's own states fed
its unscaled command: the probation's trial, prob_law 1). For each run of a variant's json
(default: the nearest-pick baseline) the slowest root's growth rate sigma(g) = ln(radius)/dt
(1/s) at g = 0 (the open loop with the law's states), 0.1, 0.2, 0.3, 0.5, 0.7, 1.

    .venv/bin/python docs/studies/issue19_probation/linear_gain.py [RESULT.json] [--out FILE]"""
import argparse
import dataclasses
import csv
import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
sys.path.insert(0, str(ROOT))
from ase_wire.names import DT  # noqa: E402
from plant_server.case import load_case_ref  # noqa: E402
from rac import design as dsg  # noqa: E402
from rac import design_lq  # noqa: E402

GAINS = (0.0, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0)
ap = argparse.ArgumentParser()
ap.add_argument("result", type=Path, nargs="?", default=HERE / "out/base_nearest.json")
ap.add_argument("--out", type=Path, default=HERE / "out/linear_gain.json")
ap.add_argument("--cache", type=Path, default=Path("/work/main/build/case-cache"))
a = ap.parse_args()
cases = json.loads((ROOT / dsg.DESIGN_JSON).read_text())["cases"]
res = json.loads(a.result.read_text())
res = res.get("runs", res)
keys = {r["run_id"]: r["case_key"] for r in
        csv.DictReader((ROOT / "docs/campaigns/dispersed_wings/runs.csv").open())}
out = {}
for rid, v in res.items():
    if not v:
        continue
    case = load_case_ref(str(sorted(a.cache.glob(f"{keys[rid]}*.json"))[0]))
    d = cases[v["design"]]
    k = np.hstack([np.array(d["K1"]), np.array(d["K2"])])
    fcs = not int(case.flight.get("n_rigid", 0))
    ad, bd, cd = design_lq.design_model(case, DT, 0.0, fcs)
    lp = design_lq.loop(ad, bd, cd, np.array(d["theta0"]), np.array(d["L0"]), d["p"], d["m"],
                        d["q"])
    n = ad.shape[0]
    sig = []
    for g in GAINS:
        bu = lp.bu.copy()
        bu[:n] *= g
        mat, _ = design_lq.closed(dataclasses.replace(lp, bu=bu), k)
        ev = np.linalg.eigvals(mat)
        sig.append(float(np.log(np.max(np.abs(ev))) / DT))
    out[rid] = {"design": v["design"], "sigma": sig,
                "worse": v["closed_peak_g"] > v["open_peak_g"] + 0.05,
                "suppressed": v["suppressed_in_budget"], "refused": v["refused"]}
    print(rid, v["design"], " ".join(f"{s:+6.2f}" for s in sig),
          "WORSE" if out[rid]["worse"] else "sup" if v["suppressed_in_budget"] else "-",
          "refused" if v["refused"] else "", flush=True)
a.out.write_text(json.dumps(out, indent=1))
