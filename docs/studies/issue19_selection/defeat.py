"""tests/test_do_no_harm.py's defeat wings flown offline (offline_campaign's loop), open and
closed loop, with given settings: closed / open peak.
    .venv/bin/python docs/studies/issue19_selection/defeat.py [--set NAME=VALUE ...]"""
import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(ROOT / "tests"))
from offline_campaign import fly, parse_set, scenario_params  # noqa: E402
from test_do_no_harm import DEFEAT_WINGS, _wing  # noqa: E402

from hil.scenario import SCENARIO_DIR, load_scenario  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("--set", action="append", default=[])
ap.add_argument("--design", type=Path)
a = ap.parse_args()
over = parse_set(a.set)
for name, (base, changes) in sorted(DEFEAT_WINGS.items()):
    wing = _wing(base, changes)
    scn = load_scenario(SCENARIO_DIR / f"{base}.toml")
    prm = scenario_params(scn, over)
    model = scn.controller.model or scn.scenario.case
    eo, _, _ = fly(wing, base, model, prm, scn.scenario.duration_s, scn.scenario.seed, False)
    ec, ctrl, on = fly(wing, base, model, prm, scn.scenario.duration_s, scn.scenario.seed, True,
                       a.design)
    print(f"{name:30s} open {eo.max():6.2f} g closed {ec.max():6.2f} g design {ctrl.d.name} "
          f"refused {ctrl.gate_refusals} diverged {ctrl.divergences}")
