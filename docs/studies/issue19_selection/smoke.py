"""The CI smoke campaign (scenarios/campaigns/smoke.toml) offline: its 4 wings, open and
closed loop, with given settings (tests/test_campaign.py asserts none made worse).
    .venv/bin/python docs/studies/issue19_selection/smoke.py [--set NAME=VALUE ...]"""
import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))
from offline_campaign import fly, parse_set, scenario_params  # noqa: E402

from hil.campaign.spec import load_campaign  # noqa: E402
from hil.scenario import load_scenario  # noqa: E402
from plant_server.aeroelastic import case_builder as cb  # noqa: E402
from plant_server.aeroelastic import dispersion as dsp  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("--set", action="append", default=[])
a = ap.parse_args()
over = parse_set(a.set)
for r in load_campaign(ROOT / "scenarios/campaigns/smoke.toml").runs:
    wing, _ = cb.cached_build(dsp.parse_inputs(r.inputs), ROOT / "build/case-cache")
    scn = load_scenario(Path(r.scenario))
    prm = scenario_params(scn, over)
    model = scn.controller.model or scn.scenario.case
    eo, _, _ = fly(wing, r.scenario_name, model, prm, scn.scenario.duration_s, r.seed, False)
    ec, c, on = fly(wing, r.scenario_name, model, prm, scn.scenario.duration_s, r.seed, True)
    print(f"{r.run_id}: open {eo.max():.3f} g closed {ec.max():.3f} g design {c.d.name} "
          f"selected {c.selected} refused {c.gate_refusals} repicks {c.gate_repicks}")
