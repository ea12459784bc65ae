"""The aircraft's aeroelastic model: structure, 40 normal modes, strips and control inputs."""

from __future__ import annotations

import numpy as np

from plant_server.aeroelastic import aircraft as ac
from plant_server.aeroelastic.aeromodel import AeroelasticModel, InputSpec
from plant_server.aeroelastic.strip import StripSet
from plant_server.aeroelastic.structure import Modes, WingFE, WingSpec

N_MODES = 40
N_STRIPS = 28
STRUCTURAL_DAMPING = 0.01          # viscous damping ratio of every mode (g = 0.02)
SURFACE_INDEX = {"ail": 0, "tef": 1, "ilef": 2, "olef": 3}


def strips(surface_hinges: str) -> tuple[StripSet, np.ndarray]:
    """Strips normal to the elastic axis; hinges at the TE surfaces or the LE flaps."""
    edges = np.linspace(0.0, ac.AXIS_LENGTH_M, N_STRIPS + 1)
    s_mid = 0.5 * (edges[1:] + edges[:-1])
    y = np.asarray(ac.y_of_s(s_mid))
    b = 0.5 * np.asarray(ac.normal_chord(y))
    a = np.full(N_STRIPS, (ac.EA_CHORD - 0.5) / 0.5)
    c = np.full(N_STRIPS, np.nan)
    surf = np.full(N_STRIPS, -1)
    names = ("ail", "tef") if surface_hinges == "te" else ("ilef", "olef")
    for name in names:
        y0, y1, hinge = ac.SURFACE_SPANS[name]
        on = (y >= y0) & (y <= y1)
        c[on] = (hinge - 0.5) / 0.5
        surf[on] = SURFACE_INDEX[name]
    # Three-dimensional lift effectiveness of the low-aspect-ratio wing (aircraft.py): the
    # strip loads are scaled as a whole (its width), apparent mass included (small here).
    st = StripSet(y=y, width=np.diff(edges) * ac.lift_effectiveness(y), b=b, a=a, c=c, surface=surf,
                  cos_sweep=np.full(N_STRIPS, ac.COS_SWEEP))
    return st, s_mid


def inputs() -> tuple[InputSpec, ...]:
    span = {k: (v[0], v[1]) for k, v in ac.SURFACE_SPANS.items()}
    # The aileron's actuator drives its rotation kinematically (beta = delta + the elastic
    # rotation on its hinge DOF), as the other surfaces' actuators do.
    return (InputSpec("ail", "te", span["ail"], hinge_name="ail"),
            InputSpec("tef", "te", span["tef"]),
            InputSpec("ilef", "le", span["ilef"]),
            InputSpec("olef", "le", span["olef"]))


def model_for(spec: WingSpec, basis_modes: Modes | None = None, n_modes: int = N_MODES,
              transonic_mask: np.ndarray | None = None,
              damping_ratio: float = STRUCTURAL_DAMPING) -> tuple[AeroelasticModel, Modes]:
    """The model of a structure on its own modes, or on given (baseline) modes: pseudo hole."""
    fe = WingFE(spec)
    modes = fe.modes(n_modes) if basis_modes is None else basis_modes
    st_te, s_mid = strips("te")
    st_le, _ = strips("le")
    b_ref = 0.5 * float(ac.normal_chord(ac.y_of_s(0.75 * ac.AXIS_LENGTH_M)))
    model = AeroelasticModel(fe, modes.phi, st_te, st_le, s_mid, inputs(), b_ref,
                             np.full(modes.n, damping_ratio), sweep_tan=np.tan(ac.SWEEP_RAD),
                             transonic_mask=transonic_mask)
    return model, modes


def damping_of(aircraft: ac.Aircraft) -> float:
    """The structural damping ratio of every mode of this aircraft (with its dispersion)."""
    return STRUCTURAL_DAMPING * aircraft.dispersion.damping_scale


def aircraft_model(aircraft: ac.Aircraft, n_modes: int = N_MODES) -> tuple[AeroelasticModel, Modes]:
    return model_for(aircraft.spec(), None, n_modes, ac.transonic_strips(aircraft.stores,
                                                                         strips("te")[0].y),
                     damping_of(aircraft))
