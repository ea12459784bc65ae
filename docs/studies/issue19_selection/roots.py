"""Slowest closed-loop roots of a design's law on a wing (theta frozen at theta0).
    .venv/bin/python docs/studies/issue19_selection/roots.py WING.json DESIGN [--design FILE]"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT))
from ase_wire.names import DT  # noqa: E402
from plant_server.case import load_case_ref  # noqa: E402
from rac import design as dsg  # noqa: E402
from rac import design_lq  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("wing")
ap.add_argument("name")
ap.add_argument("--design", type=Path, default=ROOT / dsg.DESIGN_JSON)
a = ap.parse_args()
d = json.loads(a.design.read_text())["cases"][a.name]
case = load_case_ref(a.wing)
fcs = not int(case.flight.get("n_rigid", 0))
for z in (0.0, 0.08):
    ad, bd, cd = design_lq.design_model(case, DT, z, fcs)
    lp = design_lq.loop(ad, bd, cd, np.array(d["theta0"]), np.array(d["L0"]), d["p"], d["m"],
                        d["q"])
    m, _ = design_lq.closed(lp, np.hstack([np.array(d["K1"]), np.array(d["K2"])]))
    for lab, ev in (("OL", np.linalg.eigvals(ad)), ("CL", np.linalg.eigvals(m))):
        s = np.log(ev.astype(complex)) / DT
        s = s[s.imag >= -1e-9]
        s = s[np.argsort(-s.real)][:4]
        print(f"zeta {z} {lab}: "
              + ", ".join(f"{x.real:+.2f}/s {x.imag / 2 / np.pi:.2f}Hz" for x in s))
