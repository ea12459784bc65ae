"""The baseline rigid-body flight of the rigid-body case (hil.rbf_baseline): the reference
of lco_rbf's rigid_body_match (report Figure 9.6, "no LCO present")."""

from __future__ import annotations

import numpy as np
import pytest

from ase_wire.names import DT
from hil import rbf_baseline
from plant_server.aeroelastic.rigidbody import BaselineFcs
from plant_server.case import load_case


def _stick(n: int, t0: float, amp: float) -> np.ndarray:
    return np.where(np.arange(n) * DT >= t0, amp, 0.0)


def test_rigid_twin_keeps_the_rigid_block_and_the_fcs() -> None:
    case = load_case("lco_rbf")
    twin = rbf_baseline.rigid_twin(case)
    twin.validate()
    nr = int(case.flight["n_rigid"])
    assert twin.n_states == nr and twin.n_modes == 0 and not twin.friction
    np.testing.assert_array_equal(twin.a, case.a[-nr:, -nr:])
    np.testing.assert_array_equal(twin.fcs_k, case.fcs_k[:, -nr:])
    assert twin.fcs_stick_prefilter_s == case.fcs_stick_prefilter_s > 0
    with pytest.raises(ValueError, match="no rigid-body states"):
        rbf_baseline.rigid_twin(load_case("lco_case1"))


def test_a_held_stick_banks_to_the_fcs_steady_state() -> None:
    """The baseline law is a roll-rate command with bank-angle hold: with the stick held, p
    settles at 0 where kp * p_cmd = kphi * phi, so phi = kp * 40 deg/s/in * stick / kphi
    (6.67 deg for 0.2 in). 20 s: the slowest FCS root (about 1.1 /s) has long settled."""
    fcs = BaselineFcs()
    n = int(20.0 / DT)
    r = rbf_baseline.response(load_case("lco_rbf"), _stick(n, 1.0, 0.2))
    roll = r["y.fus_roll"]
    want = fcs.kp_deg_per_deg_s * fcs.stick_to_p_deg_s_per_in * 0.2 / fcs.kphi_deg_per_deg
    assert roll[-1] == pytest.approx(want, rel=0.01)
    assert np.all(roll[: int(1.0 / DT) + 1] == 0.0)     # nothing before the stick
    # the prefilter: no surface step, the bank builds up smoothly (no overshoot above 5 %)
    assert roll.max() < 1.05 * want


def test_the_response_is_linear_in_the_stick() -> None:
    case = load_case("lco_rbf")
    n = int(4.0 / DT)
    a = rbf_baseline.response(case, _stick(n, 0.5, 0.2))
    b = rbf_baseline.response(case, _stick(n, 0.5, -0.4))
    np.testing.assert_allclose(b["y.fus_roll"], -2.0 * a["y.fus_roll"], atol=1e-9)
    np.testing.assert_allclose(b["y.fus_yaw"], -2.0 * a["y.fus_yaw"], atol=1e-9)
    with pytest.raises(ValueError, match="finite"):
        rbf_baseline.response(case, np.array([0.0, np.nan]))


def test_a_record_without_the_stick_is_judged_failed_with_the_reason() -> None:
    """rigid_body_match against rbf_baseline on a record that lacks the pilot's stick (an
    older recording): a failed row naming the reason, not a crash of the judge."""
    from pathlib import Path

    from hil.judge import judge
    from hil.scenario import load_scenario

    scn = load_scenario(Path(__file__).resolve().parents[1] / "scenarios" / "lco_rbf.toml")
    scn = scn.model_copy(update={"expect": [e for e in scn.expect
                                            if e.kind == "rigid_body_match"]})
    n = 200
    ts = {"t": np.arange(n) * DT, "y.fus_roll": np.zeros(n)}
    rows = [r for r in judge(scn, {}, True, ts, [], None) if "baseline" in r["name"]]
    assert len(rows) == 1 and not rows[0]["passed"] and rows[0]["measured"] is None
    assert "pilot.stick_in" in rows[0]["note"]
