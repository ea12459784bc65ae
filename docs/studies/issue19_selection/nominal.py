"""The eight report scenarios on their own (database) wings, offline, as tools/offline_campaign.py
flies a campaign row: ratio to open loop, suppression time after switch-on, budget.

    .venv/bin/python docs/studies/issue19_selection/nominal.py [--design FILE] [--set NAME=VALUE ...]
"""
import argparse
import sys
from pathlib import Path


ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

from offline_campaign import BUDGET_S, fly, parse_set, scenario_params, suppressed_after  # noqa: E402

from hil.scenario import SCENARIO_DIR, load_scenario  # noqa: E402

SCN = ["damage_case1", "damage_case2", "damage_case3", "lco_case1", "lco_case2", "lco_case3",
       "lco_case4", "lco_case5"]


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--design", type=Path)
    ap.add_argument("--set", action="append", default=[])
    args = ap.parse_args()
    over = parse_set(args.set)
    bad = 0
    for name in SCN:
        scn = load_scenario(SCENARIO_DIR / f"{name}.toml")
        prm = scenario_params(scn, over)
        model = scn.controller.model or scn.scenario.case
        seed, sec = scn.scenario.seed, scn.scenario.duration_s
        eo, _, _ = fly(Path(scn.scenario.case), name, model, prm, sec, seed, False, args.design)
        ec, ctrl, on = fly(Path(scn.scenario.case), name, model, prm, sec, seed, True,
                           args.design)
        peak, sup = float(ec.max()), suppressed_after(ec, on)
        budget = BUDGET_S["damage" if name.startswith("damage") else "lco"]
        ok = sup is not None and sup <= budget and peak <= float(eo.max()) + 0.05
        bad += not ok
        print(f"{name:13s} design {ctrl.d.name:13s} ratio {peak / float(eo.max()):5.2f} "
              f"supp {sup if sup is None else round(sup, 3)} (budget {budget}) "
              f"refused {ctrl.gate_refusals} {'ok' if ok else 'FAIL'}")
    print(f"{8 - bad} of 8 within budget and not worse")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
