"""Linear screen of a design table on the campaign wings: the base case's law (theta frozen
at theta0) closed on each wing's linear design model (friction as extra damping 0 and 0.08);
counts the wings where it is stable (every root inside the unit circle), per base case.

    .venv/bin/python docs/studies/issue19_selection/linear_screen.py [--design FILE] [--only CASE]
"""
import argparse
import csv
import json
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT))
from ase_wire.names import DT  # noqa: E402
from plant_server.case import load_case_ref  # noqa: E402
from rac import design as dsg  # noqa: E402
from rac import design_lq  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--design", type=Path, default=ROOT / dsg.DESIGN_JSON)
    ap.add_argument("--only", default="")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    cases = json.loads(args.design.read_text())["cases"]
    rows = list(csv.DictReader((ROOT / "docs/campaigns/dispersed_wings/runs.csv").open()))
    stab = defaultdict(lambda: [0, 0])
    out = {}
    for r in rows:
        if args.only and r["base_case"] != args.only:
            continue
        found = sorted((ROOT / "build/case-cache").glob(f"{r['case_key']}*.json"))
        if not r["case_key"] or not found:
            continue
        case = load_case_ref(str(found[0]))
        d = cases[r["base_case"]]
        k = np.hstack([np.array(d["K1"]), np.array(d["K2"])])
        th, l0 = np.array(d["theta0"]), np.array(d["L0"])
        fcs = (False,) if int(case.flight.get("n_rigid", 0)) else (True,)
        rad = 0.0
        for z in (0.0, 0.08):
            for f in fcs:
                a, b, c = design_lq.design_model(case, DT, z, f)
                lp = design_lq.loop(a, b, c, th, l0, d["p"], d["m"], d["q"])
                rad = max(rad, design_lq.spectral_radius(lp, k))
        dec = float(-np.log(rad) / DT)
        out[r["run_id"]] = dec
        stab[r["base_case"]][0] += rad < 1
        stab[r["base_case"]][1] += 1
    for c, (s, n) in stab.items():
        print(f"{c:13s} own law stable on {s} of {n}")
    print(f"all: {sum(s for s, _ in stab.values())} of {sum(n for _, n in stab.values())}")
    if args.json:
        args.json.write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
