"""Study B: each case's K1, K2 designed over a set of plants (the case and its dispersed
neighbours: stiffness x0.9 / x1.1, aileron and TEF effectiveness 0.7), theta0 and L0 kept.
The summed discounted LQ cost of rac/design_lq.py over every loop, warm-started from the
committed gains, the discount continued from their worst loop's root towards the target.

    .venv/bin/python docs/studies/issue19_selection/robust_design.py CASE [CASE ...] --out docs/studies/issue19_selection/designs/NAME.json
"""
import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
from scipy.optimize import minimize

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT))

from ase_wire.names import DT  # noqa: E402
from plant_server.case import load_case_ref  # noqa: E402
from rac import design as dsg  # noqa: E402
from rac import design_lq  # noqa: E402

NB = ROOT / "docs/studies/issue19_selection/nb"


def neighbour_loops(name: str, ins, kinds: list[str], zetas) -> list:
    loops = []
    for kind in kinds:
        f = NB / f"{name}-{kind}.json"
        if not f.exists():
            print(f"  {name}: no neighbour {kind}", flush=True)
            continue
        case = load_case_ref(str(f))
        rbf = int(case.flight.get("n_rigid", 0)) > 0
        for fcs in ((True, False) if rbf else (True,)):
            for z in zetas:
                a, b, c = design_lq.design_model(case, DT, z, fcs)
                loops.append(design_lq.loop(a, b, c, ins.theta0, ins.l0, ins.p, ins.m, ins.q))
    return loops


def robust(name: str, kinds: list[str], zetas, rounds: int, nb_weight: float) -> dict:
    doc = json.loads((ROOT / dsg.DESIGN_JSON).read_text())["cases"][name]
    ins = dsg.design_inputs(name)
    nb = neighbour_loops(name, ins, kinds, zetas)
    loops = ins.loops + nb
    k = np.hstack([np.array(doc["K1"]), np.array(doc["K2"])])
    target = float(np.exp(-dsg.DESIGN_DECAY * DT))
    r_nom0 = design_lq.loops_radius(ins.loops, k)
    r_nb0 = design_lq.loops_radius(nb, k) if nb else 0.0
    qy = np.eye(ins.p)
    w = [1.0] * len(ins.loops) + [nb_weight] * len(nb)

    def tot(kv, rho):
        j, g = 0.0, np.zeros_like(kv)
        for wi, lp in zip(w, loops, strict=True):
            jj, gg = design_lq.cost(kv, lp, qy, ins.ru, ins.rdu, rho)
            j, g = j + wi * jj, g + wi * gg
        return j, g

    rho = design_lq.discount(loops, k, target)
    t0 = time.monotonic()
    for _ in range(rounds):
        res = minimize(tot, k.ravel(), args=(rho,), jac=True, method="L-BFGS-B",
                       options={"maxiter": 300})
        k = res.x.reshape(k.shape)
        if rho <= target:
            break
        rho = design_lq.discount(loops, k, target)
    r_nom, r_nb = design_lq.loops_radius(ins.loops, k), design_lq.loops_radius(nb, k) if nb else 0
    dec = lambda r: -np.log(r) / DT  # noqa: E731
    print(f"{name}: {len(nb)} neighbour loops; decay nominal {dec(r_nom0):.2f} -> {dec(r_nom):.2f}"
          f" /s, neighbours {dec(r_nb0):.2f} -> {dec(r_nb):.2f} /s; |K| "
          f"{np.linalg.norm(np.hstack([doc['K1'], doc['K2']])):.2f} -> {np.linalg.norm(k):.2f}"
          f" ({time.monotonic() - t0:.0f} s)", flush=True)
    pq = ins.p * ins.q
    out = dict(doc)
    out["K1"] = [[float(f"{v:.12g}") for v in row] for row in k[:, :pq]]
    out["K2"] = [[float(f"{v:.12g}") for v in row] for row in k[:, pq:]]
    out["gain_design"] = "lq_full_order_robust_study"
    return out


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("cases", nargs="+")
    ap.add_argument("--kinds", default="k0.9,k1.1,e0.7")
    ap.add_argument("--zetas", default="0,0.08")
    ap.add_argument("--rounds", type=int, default=12)
    ap.add_argument("--nb-weight", type=float, default=1.0)
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    base = json.loads((ROOT / dsg.DESIGN_JSON).read_text())
    if args.out.exists():
        base = json.loads(args.out.read_text())
    zetas = [float(z) for z in args.zetas.split(",")]
    for name in args.cases:
        base["cases"][name] = robust(name, args.kinds.split(","), zetas, args.rounds,
                                     args.nb_weight)
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(base, indent=1, sort_keys=True) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
