"""Plant simulator: exact discretisation against scipy, actuator limits, the FCS hook.

The model targets of the database cases are tested in test_model_pipeline.py.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from scipy.signal import cont2discrete

from ase_wire.names import DT
from plant_server.case import load_case
from plant_server.dynamics import DEG, PlantDynamics, linear_plant


def test_substepped_plant_equals_scipy_zoh_without_nonlinearity() -> None:
    case = dataclasses.replace(load_case("lco_case1"), friction=())
    lin = linear_plant(case)
    ad, bd, *_ = cont2discrete((lin.f, lin.g_u, lin.c, np.zeros((2, 4))), DT, method="zoh")
    plant = PlantDynamics(case, DT, n_sub=16, noise=False)
    rng = np.random.default_rng(0)
    z = rng.standard_normal(lin.f.shape[0]) * 1e-3
    z[case.n_states:] = 0.0
    plant.z = z.copy()
    for _ in range(40):
        u = rng.standard_normal(4) * 0.5   # deg, far inside the rate limits
        z = ad @ z + bd @ (u * DEG)
        plant.step(u, limits=False)
    np.testing.assert_allclose(plant.z, z, rtol=1e-9, atol=1e-12)


def test_rate_and_position_limits_hold() -> None:
    case = load_case("lco_case1")
    plant = PlantDynamics(case, DT, noise=False)
    rates = []
    for k in range(80):
        plant.step(np.array([40.0, -40.0, 30.0, -30.0]) * (1 if k < 40 else -1))
        rates.append(np.abs(plant.surface_rate_deg_s))
        assert np.all(np.abs(plant.surface_pos_deg) <= [25.0, 20.0, 10.0, 10.0])
    assert np.all(np.max(rates, axis=0) <= np.array([100.0, 40.0, 15.0, 15.0]) + 1e-9)
