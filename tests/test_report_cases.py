"""The report's cases as scenarios (scenarios/*.toml), flown in lockstep over MAVLink with
sensor noise and actuator limits on, judged by DESIGN.md section 6's budgets through the
pytest plugin: block 8 switches on by itself, then the wing-tip envelope falls below 10 % of
its peak within 1.0 s (LCO) or 2.0 s (damage) and stays there.

With the full-order LQ design (rac/design_lq.py, docs/controller_design.md) the wing-tip
budget and identification (the MPE error below 5 %) hold on every report case, the rigid-body
case with and without its baseline FCS included, but one: after a mid-flight hit the MPE
error never falls below 5 % (the scenario expects block 5's pick instead). That is a strict
xfail with the measured numbers, so that a better controller turns it into a failure to be
removed (XPASS), and a worse one shows up at once on the cases that pass.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from hil.pytest_plugin import RunScenario
from hil.query import MODE, TIP_ENV, ExpectationFailedError, sig
from rac.design import CASE_IDS

ROOT = Path(__file__).resolve().parents[1]

# case -> (suppression budget s, strict-xfail reason measured on main or None)
CASES: dict[str, tuple[float, str | None]] = {
    "damage_case1": (2.0, None),   # the impact switches on; block 5 picks 16 samples later
    "damage_case2": (2.0, None),
    "damage_case3": (2.0, None),
    "lco_case1": (1.0, None),
    "lco_case2": (1.0, None),
    "lco_case3": (1.0, None),
    "lco_case4": (1.0, None),      # its own theta0 ridge (rac/design.py)
    "lco_case5": (1.0, None),      # its own surface weight (rac/design.py)
    "lco_rbf": (1.0, None),        # with the baseline FCS; the pilot's stick at t = 2 s
    "lco_rbf_ase_alone": (1.0, None),  # the FCS off (report section 9.1)
    "damage_midflight": (2.0, None),  # its scenario expects no MPE identification (below)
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
    flown = {"damage_midflight": "damage_case1", "lco_rbf_ase_alone": "lco_rbf"}.get(name, name)
    case_id = res.column("ctrl.case_id")
    assert int(case_id[-1]) == CASE_IDS[flown], \
        f"{name}: block 5 flies case id {int(case_id[-1])}, the plant is {flown}"
    hit = res.within(budget, TIP_ENV < 0.1 * peak, after=on)
    # staying there: to the end, or to the pilot's stick (the tips feel the roll it commands)
    stick = [e.t for e in res.events_of("stick")]
    res.never(TIP_ENV >= 0.1 * peak, after=hit, until=stick[0] if stick else None)
    res.assert_expectations()


def _assert_identified_within(hil_run: RunScenario, name: str, seconds: float) -> None:
    """The MPE error below 5 % within `seconds` of switch-on, as an AssertionError (the
    strict xfails below state that assertion, not the plugin's expectation error)."""
    res = hil_run(ROOT / "scenarios" / f"{name}.toml", link="mavlink", reference=False)
    on = res.first_time(MODE >= 2)
    assert on is not None
    try:
        res.within(seconds, sig("ctrl.id_error") < 0.05, after=on)
    except ExpectationFailedError as exc:
        raise AssertionError(str(exc)) from exc


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="measured 13-16 % at best (0.13 s after the hit): the window holds the "
                          "hit's aileron kick, an input the model does not see, then closed-loop "
                          "data the q = 4 form predicts to 20-50 % even on the linear plant")
def test_damage_midflight_mpe_identifies_the_damaged_wing(hil_run: RunScenario) -> None:
    """The report's identification after a hit (about 1 s): the MPE error of the picked
    model below 5 % within 0.5 s of switch-on. Not met (docs/controller_design.md)."""
    _assert_identified_within(hil_run, "damage_midflight", 0.5)
