"""The baseline rigid-body flight (RBF) response of a rigid-body case (report section 9.2,
Figure 9.6: "the baseline RBF system response, whereas no LCO is present").

The case's lateral-directional states alone (the rigid rows and columns of its model, the
flexible and aerodynamic-lag states removed) with the same actuators and the same baseline
flight-control law, flown by the same plant code (plant_server.dynamics.PlantDynamics,
noise-free) on the pilot's stick as the run recorded it. A modular ASE controller keeps the
pilot's response when the run's rigid-body signals match this one (rigid_body_match with
reference = "rbf_baseline").
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ase_wire.names import DT
from plant_server.case import AseCase
from plant_server.dynamics import PlantDynamics

Array = NDArray[np.float64]
RIGID_SENSORS = ("fus_roll", "fus_yaw")   # the fuselage attitudes (deg)


def rigid_twin(case: AseCase) -> AseCase:
    """The case without its flexible states: the rigid block, its inputs, the fuselage
    sensors and the FCS on the rigid states. ValueError for a case without rigid states."""
    nr = int(case.flight.get("n_rigid", 0))
    if nr <= 0 or case.fcs_k is None:
        raise ValueError(f"case {case.name} has no rigid-body states and baseline FCS")
    n = case.n_states
    r = slice(n - nr, n)
    names = [s.name for s in case.sensors]
    rows = [names.index(s) for s in RIGID_SENSORS]
    if np.any(case.c[rows, :n - nr]) or np.any(case.d_pos[rows]) or np.any(case.d_rate[rows]):
        raise ValueError(f"case {case.name}: the fuselage sensors see more than the rigid states")
    if np.any(case.fcs_k[:, :n - nr]):
        raise ValueError(f"case {case.name}: the baseline FCS feeds back flexible states")
    # sensors keep the case's order (the format's); the tips see nothing of the rigid twin
    c = np.zeros((len(names), nr))
    c[rows] = case.c[rows, r]
    return replace(case, name=f"{case.name}_rbf_baseline", description="rigid-body twin",
                   n_modes=0, n_lag=0, a=case.a[r, r].copy(), b_pos=case.b_pos[r].copy(),
                   b_rate=case.b_rate[r].copy(), c=c,
                   d_pos=np.zeros_like(case.d_pos), d_rate=np.zeros_like(case.d_rate),
                   friction=(), lco_amplitude_g=None, provenance={}, mode_tip_m=np.ones(0),
                   fcs_k=case.fcs_k[:, r].copy(), b_gust=None, d_gust=None)


def response(case: AseCase, stick_in: ArrayLike) -> dict[str, Array]:
    """The fuselage sensor columns ("y.fus_roll", "y.fus_yaw", deg) of the baseline RBF flight
    sampled like the plant publishes them: y_k before step k, whose stick is stick_in[k]."""
    twin = rigid_twin(case)
    twin.validate()
    stick = np.asarray(stick_in, dtype=float)
    if stick.ndim != 1 or not np.all(np.isfinite(stick)):
        raise ValueError("stick_in must be a finite 1-d series")
    dyn = PlantDynamics(twin, DT, noise=False)
    names = [s.name for s in twin.sensors]
    rows = [names.index(s) for s in RIGID_SENSORS]
    out = np.empty((stick.size, len(rows)))
    for k, s in enumerate(stick):
        out[k] = dyn.outputs_true()[rows]
        dyn.step(dyn.fcs_step(float(s)))
    return {f"y.{name}": out[:, j] for j, name in enumerate(RIGID_SENSORS)}
