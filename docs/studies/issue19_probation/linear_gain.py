"""Linear root locus in loop gain of the flown law on each campaign wing (theta frozen at theta0,
the design's loop of rac.design_lq with the plant's input scaled by g, the law's own states fed
its unscaled command: the probation's trial, prob_law 1). For each run of a variant's json
(default: the nearest-pick baseline) the slowest root's growth rate sigma(g) = ln(radius)/dt
(1/s) at g = 0 (the open loop with the law's states), 0.1, 0.2, 0.3, 0.5, 0.7, 1.

    .venv/bin/python docs/studies/issue19_probation/linear_gain.py [RESULT.json] [--out FILE]"""
import argparse
import json
from pathlib import Path

import numpy as np
from flown_loop import CACHE, HERE, FlownLoop, case_keys

GAINS = (0.0, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0)
ap = argparse.ArgumentParser()
ap.add_argument("result", type=Path, nargs="?", default=HERE / "out/base_nearest.json")
ap.add_argument("--out", type=Path, default=HERE / "out/linear_gain.json")
ap.add_argument("--cache", type=Path, default=CACHE)
a = ap.parse_args()
res = json.loads(a.result.read_text())
res = res.get("runs", res)
keys = case_keys()
out = {}
for rid, v in res.items():
    if not v:
        continue
    loop = FlownLoop(keys[rid], v["design"], a.cache)
    sig = [float(loop.sigma(np.max(np.abs(loop.roots(g))))) for g in GAINS]
    out[rid] = {"design": v["design"], "sigma": sig,
                "worse": v["closed_peak_g"] > v["open_peak_g"] + 0.05,
                "suppressed": v["suppressed_in_budget"], "refused": v["refused"]}
    print(rid, v["design"], " ".join(f"{s:+6.2f}" for s in sig),
          "WORSE" if out[rid]["worse"] else "sup" if v["suppressed_in_budget"] else "-",
          "refused" if v["refused"] else "", flush=True)
a.out.write_text(json.dumps(out, indent=1))
