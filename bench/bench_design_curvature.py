"""The shape of the block-4 design cost at the committed gains (a measurement: it prints a table).

    .venv/bin/python bench/bench_design_curvature.py [case,case,...]

bench_design_convergence.py shows that a 1e-12 change of the design model moves the gains by
2-70 %. This says why: for each case it takes the committed K1, K2, the discount
rac.design_lq.discount gives them, and the Hessian of the summed design cost
(rac.design_lq.total_cost) there, by central differences of its exact gradient. Columns:
* J: the cost; |g|/J: the gradient's size relative to it (0 at a converged minimum);
* lambda max, lambda min: the Hessian's extreme eigenvalues (a negative one: not a minimum,
  the point is a saddle or on a slope);
* negative, flat: how many of the gains' directions curve down by more than FLAT (1e-6) of
  lambda max, and how many curve by less than that either way (directions the cost cannot
  see, which no optimiser pins down). Checked with steps of 1e-4 and 1e-5: the counts move
  by at most 1, lambda min by a few % where it is large (damage_case1, lco_case1-2, -4e3 to
  -7e3) and by up to 3x where it is near the flat ones (lco_case5: -18 to -56).
A well-posed design would show a positive definite Hessian with a moderate spread.
"""

from __future__ import annotations

import sys

import numpy as np

from rac import design, design_lq

STEP = 1e-6  # central-difference step, relative to each gain (at least 1e-3 of the largest)
FLAT = 1e-6  # an eigenvalue below FLAT * lambda max counts as flat


def hessian(ins: design.DesignInputs, k: np.ndarray, rho: float) -> tuple[float, np.ndarray,
                                                                          np.ndarray]:
    """(J, gradient, symmetrised Hessian) of the summed design cost at gains k."""
    qy = np.eye(ins.p)
    x = k.ravel()
    j, g = design_lq.total_cost(x, ins.loops, qy, ins.ru, ins.rdu, rho)
    h = STEP * np.maximum(np.abs(x), 1e-3 * float(np.max(np.abs(x))))
    hess = np.zeros((x.size, x.size))
    for i in range(x.size):
        e = np.zeros(x.size)
        e[i] = h[i]
        hess[:, i] = (design_lq.total_cost(x + e, ins.loops, qy, ins.ru, ins.rdu, rho)[1]
                      - design_lq.total_cost(x - e, ins.loops, qy, ins.ru, ins.rdu, rho)[1]
                      ) / (2 * h[i])
    return j, g, 0.5 * (hess + hess.T)


def main() -> None:
    names = sys.argv[1].split(",") if len(sys.argv) > 1 else design.design_cases()
    target = design.DESIGN_RHO
    print(f"{'case':14s} {'gains':>5s} {'J':>10s} {'|g|/J':>8s} {'lambda max':>11s} "
          f"{'lambda min':>11s} {'negative':>8s} {'flat':>5s}")
    for name in names:
        ins = design.design_inputs(name)
        d = design.load_design(name)
        k = np.hstack([d.K1, d.K2])
        j, g, hess = hessian(ins, k, design_lq.discount(ins.loops, k, target))
        ev = np.linalg.eigvalsh(hess)
        top = float(ev[-1])
        print(f"{name:14s} {k.size:5d} {j:10.2f} {np.linalg.norm(g) / j:8.1e} {top:11.3e} "
              f"{float(ev[0]):11.3e} {int(np.sum(ev < -FLAT * top)):8d} "
              f"{int(np.sum(np.abs(ev) < FLAT * top)):5d}", flush=True)


if __name__ == "__main__":
    main()
