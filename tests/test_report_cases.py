"""The report's cases as scenarios (scenarios/*.toml), flown in lockstep over MAVLink with
sensor noise and actuator limits on, judged by DESIGN.md section 6's budgets through the
pytest plugin: block 8 switches on by itself, then the wing-tip envelope falls below 10 % of
its peak within 1.0 s (LCO) or 2.0 s (damage) and stays there.

With the full-order LQ design (hil/design_lq.py, docs/controller_design.md) the wing-tip
budget and identification (the MPE error below 5 %) hold on every flexible report case; the
mid-flight hit is not identified, and the rigid-body case has no design yet. Those are strict
xfails with the measured numbers, so that a better controller turns them into failures to be
removed (XPASS), and a worse one shows up at once on the cases that pass.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from hil.design import CASE_IDS
from hil.pytest_plugin import RunScenario
from hil.query import MODE, TIP_ENV, ExpectationFailedError

ROOT = Path(__file__).resolve().parents[1]
DT = 1 / 80

# case -> (suppression budget s, strict-xfail reason measured on main or None)
CASES: dict[str, tuple[float, str | None]] = {
    "damage_case1": (2.0, None),   # the impact switches on; block 5 picks 16 samples later
    "damage_case2": (2.0, None),
    "damage_case3": (2.0, None),
    "lco_case1": (1.0, None),
    "lco_case2": (1.0, None),
    "lco_case3": (1.0, None),
    "lco_case4": (1.0, None),      # its own surface weight (hil/design.py LQ_R_SCALE)
    "lco_case5": (1.0, None),
    "lco_rbf": (1.0, "no full-order design for the rigid-body case yet (eq 2.17 LQR): not "
                     "suppressed, roll response 22 % RMS off the FCS-only run"),
    "damage_midflight": (2.0, "suppressed in 0.42 s after switch-on, but the MPE error never "
                              "below 5 %: the hit's aileron impulse is an input the model "
                              "does not see, then closed-loop data it predicts to 15-50 %"),
}


def _params() -> list[object]:
    out = []
    for name, (budget, reason) in CASES.items():
        marks = [pytest.mark.xfail(strict=True, reason=reason,
                                   raises=(AssertionError, ExpectationFailedError))] \
            if reason else []
        out.append(pytest.param(name, budget, id=name, marks=marks))
    return out


@pytest.mark.parametrize(("name", "budget"), _params())
def test_report_case_within_budget(hil_run: RunScenario, name: str, budget: float) -> None:
    res = hil_run(ROOT / "scenarios" / f"{name}.toml", link="mavlink", reference=True)
    on = res.first_time(MODE >= 2)
    assert on is not None, f"{name}: block 8 never switched on"
    peak = float(res.column("tip_env").max())
    assert peak > 0
    # block 5 (scenario model = "auto"): the design case it flies is the plant's, picked
    # from the wing-tip signature alone (the damage scenario's plant ends on damage_case1)
    flown = {"damage_midflight": "damage_case1"}.get(name, name)
    case_id = res.column("ctrl.case_id")
    assert int(case_id[-1]) == CASE_IDS[flown], \
        f"{name}: block 5 flies case id {int(case_id[-1])}, the plant is {flown}"
    hit = res.within(budget, TIP_ENV < 0.1 * peak, after=on)
    res.never(TIP_ENV >= 0.1 * peak, after=hit)
    res.assert_expectations()
