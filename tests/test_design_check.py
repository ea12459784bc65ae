"""`make check-generated`'s check of the committed gains (rac.design.gain_problems).

The gain design is not a converged optimum (bench/bench_design_convergence.py): two machines
design gains 2-55 % apart for the same model, at the same cost. So the check judges the
committed K1, K2 by what they do on the freshly built design loops (cost and decay against a
fresh design) instead of entry by entry. These tests hold it to catching what a stale table
would be: gains of another case, no gains, gains off by 20 %; and to passing the committed
gains against themselves. The full check of every case against a fresh design runs in
`make check-generated` (2 min).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from rac import design

ROOT = Path(__file__).resolve().parents[1]
TABLE = json.loads((ROOT / design.DESIGN_JSON).read_text())["cases"]


@pytest.fixture(scope="module", params=["lco_case1", "damage_case2"])
def case(request: pytest.FixtureRequest) -> tuple[str, design.DesignInputs]:
    return request.param, design.design_inputs(request.param)


def _with_gains(d: dict[str, object], k1: np.ndarray, k2: np.ndarray) -> dict[str, object]:
    return {**d, "K1": k1, "K2": k2}


def test_committed_gains_pass_against_themselves(case: tuple[str, design.DesignInputs]) -> None:
    name, ins = case
    assert design.gain_problems(name, ins, TABLE[name], TABLE[name]) == []
    cost, decay = design.gain_merit(ins, np.array(TABLE[name]["K1"]),
                                    np.array(TABLE[name]["K2"]), 1.0)
    assert np.isfinite(cost) and cost > 0 and decay > 1.0


@pytest.mark.parametrize("other", ["lco_case2", "lco_case4", "damage_case1", "damage_case3"])
def test_another_cases_gains_are_caught(case: tuple[str, design.DesignInputs],
                                        other: str) -> None:
    name, ins = case
    problems = design.gain_problems(name, ins, TABLE[other], TABLE[name])
    assert problems and all(p.startswith(f"{name}.K1/K2") for p in problems)


@pytest.mark.parametrize("scale", [0.0, 0.8])
def test_scaled_gains_are_caught(case: tuple[str, design.DesignInputs], scale: float) -> None:
    name, ins = case
    own = TABLE[name]
    stale = _with_gains(own, scale * np.array(own["K1"]), scale * np.array(own["K2"]))
    assert design.gain_problems(name, ins, stale, own)


def test_shape_mismatch_is_a_problem_not_a_crash(case: tuple[str, design.DesignInputs]) -> None:
    name, ins = case
    own = TABLE[name]
    short = _with_gains(own, np.array(own["K1"])[:, :-1], np.array(own["K2"]))
    assert "shapes" in design.gain_problems(name, ins, short, own)[0]
