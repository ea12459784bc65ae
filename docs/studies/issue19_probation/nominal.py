"""The report scenarios (the nine cases) on their own database wings, offline, as
tools/offline_campaign.py flies a campaign row, with the probation subclass: ratio to open loop,
suppression time after switch-on, budget.

    .venv/bin/python docs/studies/issue19_probation/nominal.py [--set NAME=VALUE ...]
"""
import argparse
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(HERE))

import offline_campaign as oc  # noqa: E402
from probation import ProbationParams, ProbationRef  # noqa: E402

from hil.scenario import SCENARIO_DIR, load_scenario  # noqa: E402

oc.RacReference = ProbationRef
oc.Params = ProbationParams
SCN = ["damage_case1", "damage_case2", "damage_case3", "lco_case1", "lco_case2", "lco_case3",
       "lco_case4", "lco_case5", "lco_rbf"]


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--set", action="append", default=[])
    args = ap.parse_args()
    over = oc.parse_set(args.set)
    bad = 0
    for name in SCN:
        scn = load_scenario(SCENARIO_DIR / f"{name}.toml")
        prm = oc.scenario_params(scn, over)
        model = scn.controller.model or scn.scenario.case
        seed, sec = scn.scenario.seed, scn.scenario.duration_s
        eo, _, _ = oc.fly(Path(scn.scenario.case), name, model, prm, sec, seed, False)
        ec, ctrl, on = oc.fly(Path(scn.scenario.case), name, model, prm, sec, seed, True)
        peak, sup = float(ec.max()), oc.suppressed_after(ec, on)
        budget = oc.BUDGET_S["damage" if name.startswith("damage") else "lco"]
        ok = sup is not None and sup <= budget and peak <= float(eo.max()) + 0.05
        bad += not ok
        log = " ".join(f"{d}:{a:+.2f}/{b:+.2f}" for d, a, b in ctrl.pr_log)
        print(f"{name:13s} design {ctrl.d.name:13s} ratio {peak / float(eo.max()):5.2f} "
              f"supp {sup if sup is None else round(sup, 3)} (budget {budget}) "
              f"refused {ctrl.gate_refusals} trial {log or '-'} {'ok' if ok else 'FAIL'}")
    print(f"{len(SCN) - bad} of {len(SCN)} within budget and not worse")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
