"""How well-defined the block-4 gain design is (a measurement, not a test: it prints a table).

    .venv/bin/python bench/bench_design_convergence.py [case,case,...]

For each database case, rac.design.design_case runs twice: once on the case as committed and
once with its discrete design model's A matrix scaled by (1 + 1e-12), a perturbation far
below what another BLAS or a rebuilt database changes. Columns:
* rounds: the discount continuation's rounds (rac.design_lq.design_gains) and whether the
  last one reached the prescribed decay (rho at its target);
* last stop: why L-BFGS-B stopped in the last round (its iteration cap, convergence, or an
  abnormal line search);
* dK1, dK2: the largest change of the gains under the perturbation, relative to the largest
  gain. A well-posed design moves by about the perturbation (1e-12). That the gains do not
  is why `make check-generated` checks them by their cost and decay (rac.design.gain_problems);
* decay: the prescribed decay rate reached on the design loops (1/s; the target is
  DESIGN_DECAY) for the committed and the perturbed run.
"""

from __future__ import annotations

import sys
from typing import Any

import numpy as np
from scipy.optimize import minimize

from rac import design, design_lq

PERTURBATION = 1e-12


def _run(name: str, perturb: bool) -> tuple[dict[str, Any], list[tuple[float, int, str]], float]:
    """One design; the (rho, iterations, message) of every round and the achieved decay."""
    rounds: list[tuple[float, int, str]] = []
    decay: list[float] = []
    real_min, real_model, real_gains = design_lq.minimize, design_lq.design_model, \
        design_lq.design_gains

    def recording_min(*args: Any, **kw: Any) -> Any:
        res = minimize(*args, **kw)
        rounds.append((float(kw["args"][-1]), int(res.nit), str(res.message)))
        return res

    def perturbed_model(*args: Any, **kw: Any) -> Any:
        ad, bd, cd = real_model(*args, **kw)
        return ad * (1.0 + PERTURBATION), bd, cd

    def recording_gains(*args: Any, **kw: Any) -> Any:
        out = real_gains(*args, **kw)
        decay.append(out[2])
        return out

    design_lq.minimize = recording_min
    design_lq.design_gains = recording_gains
    if perturb:
        design_lq.design_model = perturbed_model
    try:
        d = design.design_case(name)
    finally:
        design_lq.minimize, design_lq.design_model, design_lq.design_gains = \
            real_min, real_model, real_gains
    return d, rounds, decay[0]


def _stop(message: str) -> str:
    m = message.upper()
    return "iter cap" if "ITERATIONS" in m else "converged" if "CONVERGENCE" in m else \
        "abnormal" if "ABNORMAL" in m else message[:20]


def main() -> None:
    names = sys.argv[1].split(",") if len(sys.argv) > 1 else design.design_cases()
    target = design.DESIGN_RHO
    print(f"{'case':20s} {'rounds':>10s} {'last stop':>18s} {'dK1':>9s} {'dK2':>9s} "
          f"{'decay (1/s)':>14s}")
    for name in names:
        a, ra, da = _run(name, perturb=False)
        b, rb, db_ = _run(name, perturb=True)
        rel = [float(np.max(np.abs(np.asarray(a[k]) - np.asarray(b[k])))
                     / max(float(np.max(np.abs(np.asarray(a[k])))), 1e-300)) for k in ("K1", "K2")]
        reached = "" if ra[-1][0] <= target * (1 + 1e-12) else " (no)"
        stops = f"{_stop(ra[-1][2])}/{_stop(rb[-1][2])}"
        print(f"{name:20s} {len(ra):>3d}/{len(rb):<3d}{reached:>4s} {stops:>18s} "
              f"{rel[0]:9.1e} {rel[1]:9.1e} {da:6.2f}/{db_:5.2f}", flush=True)


if __name__ == "__main__":
    main()
