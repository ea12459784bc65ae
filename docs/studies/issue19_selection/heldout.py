"""The design-set wings (docs/studies/issue19_selection/design_set.toml, seed 7: not the campaign's 207) that were
built (docs/studies/issue19_selection/nb/<case>-d<draw>.json), flown offline open and closed loop with given settings:
a small held-out check of the selection's thresholds.
    .venv/bin/python docs/studies/issue19_selection/heldout.py [--set NAME=VALUE ...] [--design FILE]"""
import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))
from offline_campaign import BUDGET_S, fly, parse_set, scenario_params, suppressed_after  # noqa: E402

from hil.campaign.spec import load_campaign  # noqa: E402
from hil.scenario import load_scenario  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("--set", action="append", default=[])
ap.add_argument("--design", type=Path)
a = ap.parse_args()
over = parse_set(a.set)
for r in load_campaign(ROOT / "docs/studies/issue19_selection/design_set.toml").runs:
    wing = ROOT / f"docs/studies/issue19_selection/nb/{r.base_case}-d{r.draw}.json"
    if not wing.exists():
        continue
    scn = load_scenario(Path(r.scenario))
    prm = scenario_params(scn, over)
    model = scn.controller.model or scn.scenario.case
    sec = scn.scenario.duration_s
    eo, _, _ = fly(wing, r.scenario_name, model, prm, sec, r.seed, False)
    ec, c, on = fly(wing, r.scenario_name, model, prm, sec, r.seed, True, a.design)
    peak, sup = float(ec.max()), suppressed_after(ec, on)
    kind = "damage" if r.base_case.startswith("damage") else "lco"
    ok = sup is not None and sup <= BUDGET_S[kind]
    print(f"{r.base_case} d{r.draw}: open {eo.max():.2f} g closed {peak:.2f} g "
          f"(worse by {peak - eo.max():+.2f} g) design {c.d.name} refused {c.gate_refusals} "
          f"suppressed in budget {ok}")
