"""The report's plain algorithm against the guarded default, over the report's eight cases
(a comparison, not a test: it prints a table).

    .venv/bin/python bench/bench_guards.py [--seconds 8]

Each case is flown in closed loop on the plant model (plant_server.dynamics: friction,
actuator limits, sensor noise) with the Python reference of the controller (rac/reference,
the same algorithm as the C core, checked step by step in tests/test_rac_binding.py), from the
scenario's start (its critical-mode wing-tip displacement, scenarios/<case>.toml), for
three settings:
* default: the guards on (regularised MPE with mpe_lambda = 1000, bounded adaptation, the
  input reference in eq 2.29, closed-loop divergence log-off);
* adaptive: the same with mpe_lambda = 1 (the MPE refines theta on the closed-loop data);
* plain: every guard off, the report's eqs 2.29-2.34 as printed.
Columns: switch-on time, suppression time after switch-on (envelope below 10 % of its peak
and staying there; '-' never), peak and final wing-tip envelope, largest surface command.
"""

from __future__ import annotations

import argparse
import dataclasses

import numpy as np

from ase_wire.names import DT
from hil import metrics
from hil.scenario import case_start_m
from plant_server.case import load_case
from plant_server.dynamics import PlantDynamics
from rac.design import load_design
from rac.reference import MODE_IDENTIFYING, Params, RacReference

CASES = ("damage_case1", "damage_case2", "damage_case3",
         "lco_case1", "lco_case2", "lco_case3", "lco_case4", "lco_case5")
SETTINGS = {
    "default": Params(),
    "adaptive": Params(mpe_lambda=1.0),
    "plain": Params(guard_regularise=False, guard_bound_adaptation=False,
                    guard_input_reference=False, guard_divergence=False),
}


def fly(name: str, prm: Params, seconds: float) -> dict[str, float | None]:
    plant = PlantDynamics(load_case(name), DT, rng=np.random.default_rng(1))
    x0 = plant.critical_mode_state(case_start_m(name))   # the case's own scenario start
    plant.z[:len(x0)] = x0
    ctrl = RacReference(load_design(name), dataclasses.replace(prm))
    ctrl.engage(True)
    tip, umax, on = [], 0.0, None
    for k in range(round(seconds / DT)):
        y = plant.sense()
        try:
            u = ctrl.step(y)
        except np.linalg.LinAlgError:     # the plain eq 2.33 on a singular Phi Phi^T
            u = np.zeros(4)
        if not np.all(np.isfinite(u)):
            u = np.zeros(4)
        if on is None and ctrl.mode >= MODE_IDENTIFYING:
            on = k
        plant.step(u)
        tip.append(float(np.max(np.abs(y[:2]))))
        umax = max(umax, float(np.max(np.abs(u))))
    env = metrics.envelope(np.array(tip), DT)  # the rig's 0.25 s trailing peak
    peak = float(env.max())
    sup = None
    if on is not None:
        above = np.nonzero(env[on:] >= 0.1 * peak)[0]
        last = on + (int(above[-1]) if above.size else -1)
        if last < env.size - 1:
            sup = (last + 1 - on) * DT
    return {"on": None if on is None else on * DT, "sup": sup, "peak": peak,
            "final": float(env[-1]), "umax": umax}


def _num(v: float | None, w: int = 6) -> str:
    return f"{v:{w}.2f}" if v is not None else f"{'-':>{w}s}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=8.0)
    args = ap.parse_args()
    print(f"{'case':14s} {'setting':9s} {'on s':>6s} {'supp s':>7s} {'peak g':>8s} "
          f"{'final g':>8s} {'max u deg':>9s}")
    for name in CASES:
        for label, prm in SETTINGS.items():
            r = fly(name, prm, args.seconds)
            print(f"{name:14s} {label:9s} {_num(r['on'])} {_num(r['sup'], 7)} {r['peak']:8.2f} "
                  f"{r['final']:8.3f} {r['umax']:9.1f}")


if __name__ == "__main__":
    main()
