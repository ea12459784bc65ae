"""The algorithms on their own: MPE converging on a known system, MMFR on the design model."""

from __future__ import annotations

import numpy as np

from ase_wire.names import DT
from plant_server.case import load_case
from plant_server.dynamics import PlantDynamics, discrete_design_model
from rac.design import arx_fit, load_design
from rac.reference import Params, RacReference


def test_identified_form_fits_the_design_model() -> None:
    ad, bd, cd = discrete_design_model(load_case("lco_case1"), DT)
    _, err = arx_fit(ad, bd, cd, 4)
    assert err < 0.005


def test_mpe_converges_to_a_known_system_from_a_wrong_start() -> None:
    """Plain MPE (guards off) on data of a known identified-form system recovers theta."""
    design = load_design("lco_case1")
    rng = np.random.default_rng(4)
    true_theta = design.theta0
    start = design.theta0 * (1 + 0.05 * rng.standard_normal(design.theta0.shape))
    prm = Params(kappa=0.5, window=32, guard_regularise=False, guard_bound_adaptation=False)
    ctl = RacReference(design, prm)
    ctl.theta = start.copy()
    p, m, q = design.p, design.m, design.q
    Y = np.zeros(p * q)
    W = np.zeros(m * (q - 1))
    for _ in range(400):
        u = rng.standard_normal(m)
        phi = np.concatenate([Y, u, W])
        y = true_theta @ phi
        ctl.win_phi.append(phi)
        ctl.win_y.append(y)
        if len(ctl.win_phi) > prm.window:
            ctl.win_phi.pop(0)
            ctl.win_y.pop(0)
        if len(ctl.win_phi) == prm.window:
            ctl.mpe_update()
        Y = np.concatenate([y, Y[:-p]]) * 0.5      # keep the regressors bounded
        W = np.concatenate([u, W[:-m]])
    err0 = np.linalg.norm(start - true_theta)
    assert np.linalg.norm(ctl.theta - true_theta) < 1e-3 * err0
    assert ctl.id_error < 1e-6


def test_mmfr_suppresses_the_lco_on_the_plant_model() -> None:
    case = load_case("lco_case1")
    design = load_design("lco_case1")
    for seed in (1, 2):
        plant = PlantDynamics(case, DT, rng=np.random.default_rng(seed))
        # 6.9 mm of wing-tip displacement: 4.7 g at once, above the open-loop LCO (1.6 g).
        # From twice that (8.7 g) the surfaces saturate and the loop settles into a 3.4 g
        # limit cycle (measured): the design is linear and holds within the actuators'
        # authority, not beyond it.
        plant.z[:case.n_states] = plant.critical_mode_state(0.0069)
        ctl = RacReference(design, Params())
        ctl.engage(True)
        tip, k_on = [], None
        for k in range(int(8 / DT)):
            y = plant.sense()
            plant.step(ctl.step(y))
            tip.append(np.abs(y[:2]).max())
            if k_on is None and ctl.mode >= 2:
                k_on = k
        assert k_on is not None
        tip_a = np.array(tip)
        peak = tip_a[: k_on + 40].max()
        after = tip_a[k_on + int(2.0 / DT):]
        assert after.max() < 0.1 * peak
