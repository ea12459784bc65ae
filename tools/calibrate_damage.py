"""Calibrate the hole model's three parameters (damage.py) on the report's critical holes.

Case 1 sets GJ_LOSS_OPEN_BOX (open box only), case 2 then JOINT_LOSS (it reaches the fold):
each the value whose pseudo-hole flutter speed (g-method, M 0.9 aerodynamics, sea level) is the
report's ratio to the undamaged wing's. Case 3 (it reaches the aileron actuator) is scanned over
HINGE_KEPT and printed: its flutter speed is not monotonic in the hinge stiffness (below about
0.7 % a soft 5.3-5.6 Hz aileron mode crosses zero first, at 31 m/s from 0.3 % rising to 88 m/s
at 0.70 %, where it is a hump that barely crosses zero (peak g +0.001) and cannot be flown;
above, the aileron-dominant 17 Hz mode sets it at 0.44-0.5 of the undamaged speed), so the
report's 0.20 is only met on the edge of the soft branch and the value in damage.py (2 %) is
the one with the lowest speed on the aileron-dominant branch (docs/model.md). The values
are written by hand into damage.py (rounded).

    .venv/bin/python tools/calibrate_damage.py
"""

from __future__ import annotations

from scipy.optimize import brentq

from plant_server.aeroelastic import aircraft as ac
from plant_server.aeroelastic import damage as dmg
from plant_server.aeroelastic.build import aircraft_model, model_for
from plant_server.aeroelastic.screening import SPEEDS, flutter_of

RATIOS = {"damage_case1": 14233 / 18000, "damage_case2": 12251 / 18000,
          "damage_case3": 3599 / 18000}


def flutter_speed(model: object) -> float:
    ff = flutter_of(model)
    return ff[0] if ff else float(SPEEDS[-1])


def main() -> None:
    acft = ac.Aircraft(stores=ac.STORE_CONFIGS["clean"])
    base, modes = aircraft_model(acft)
    v0 = flutter_speed(base)
    print(f"undamaged: {v0:.1f} m/s")
    for case, param in (("damage_case1", "GJ_LOSS_OPEN_BOX"), ("damage_case2", "JOINT_LOSS")):
        hole = dmg.CRITICAL_HOLES[case]

        def ratio_error(x: float, param: str = param, hole: dmg.Hole = hole,
                        case: str = case) -> float:
            setattr(dmg, param, x)
            eff = dmg.hole_effect(hole, acft)
            model, _ = model_for(dmg.damaged_spec(acft.spec(), eff), modes)
            return flutter_speed(model) / v0 - RATIOS[case]

        x = brentq(ratio_error, 0.0, 0.97, xtol=1e-3)
        setattr(dmg, param, x)
        print(f"{case}: {param} = {x:.3f} (ratio {ratio_error(x) + RATIOS[case]:.3f})",
              flush=True)
    hole = dmg.CRITICAL_HOLES["damage_case3"]
    for kept in (0.003, 0.005, 0.006, 0.007, 0.0072, 0.01, 0.02, 0.05, 0.1):
        dmg.HINGE_KEPT = kept
        model, _ = model_for(dmg.damaged_spec(acft.spec(), dmg.hole_effect(hole, acft)), modes)
        print(f"damage_case3: HINGE_KEPT = {kept}: ratio {flutter_speed(model) / v0:.3f}",
              flush=True)


if __name__ == "__main__":
    main()
