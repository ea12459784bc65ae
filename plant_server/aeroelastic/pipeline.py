"""What every case of the model database shares: the flight condition, actuators and
sensors, the friction law, the flutter sweep and the code version (source digest).

database.py builds the flexible cases and rbf.py the rigid-body one; both take these from
here (and do not import each other's internals).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq

from plant_server.aeroelastic.aeromodel import AeroelasticModel
from plant_server.aeroelastic.analysis import TRACKED_MODE_HZ, analyse_model
from plant_server.aeroelastic.atmosphere import isa, speed_of_sound
from plant_server.aeroelastic.statespace import AseStateSpace, least_stable
from plant_server.case import Actuator, Friction, SensorSpec

Array = NDArray[np.float64]
G0 = 9.80665

MACH = 0.9
ALTITUDE_M = 0.0
DENSITY = isa(ALTITUDE_M)[2]
SPEED_M09 = MACH * speed_of_sound(ALTITUDE_M)
# Friction: the added damping ratio grows with the square of the critical mode's wing-tip
# displacement amplitude d: zeta_f = FRICTION_ZETA_REF * (d / FRICTION_D_REF)^2. One law for
# every case (a property of the structure's joints, not of the flight condition); d is the
# whole critical mode shape's tip LE motion (friction_for).
FRICTION_ZETA_REF = 0.01
FRICTION_D_REF_M = 0.010
N_SPEEDS = 60
# The range of Mach numbers the aerodynamics are built for: strip theory with Prandtl-Glauert
# and the calibrated shock lag (theodorsen.TransonicCorrection) is no method beyond M 0.95
# (PG's factor is 3.2 there and grows without bound towards M 1), and below M 0.3 the rig has
# no case that flutters inside the speed sweeps.
MACH_RANGE = (0.3, 0.95)
ALTITUDE_RANGE_M = (0.0, 15000.0)


@dataclass(frozen=True)
class Flight:
    """A flight condition: the aerodynamics' Mach number and the altitude (air density).

    The LCO and baseline cases fly its matched point (speed = Mach x speed of sound); the
    damage cases fly at a speed of their own (non-matched, as the report's damage analyses)."""

    mach: float = MACH
    altitude_m: float = ALTITUDE_M

    @property
    def density(self) -> float:
        return float(isa(self.altitude_m)[2])

    @property
    def matched_speed(self) -> float:
        return float(self.mach * speed_of_sound(self.altitude_m))


NOMINAL = Flight()

ACTUATORS = (
    Actuator("ail", 2 * np.pi * 9.0, 0.7, 25.0, 100.0),
    Actuator("tef", 2 * np.pi * 7.0, 0.7, 20.0, 40.0),
    Actuator("ilef", 2 * np.pi * 5.0, 0.7, 10.0, 15.0),
    Actuator("olef", 2 * np.pi * 5.0, 0.7, 10.0, 15.0),
)
TIP_SENSORS = (
    SensorSpec("tip_accel_le", "g", 0.003, 0.0, 0.001),
    SensorSpec("tip_accel_te", "g", 0.003, 0.0, 0.001),
)


# --- helpers ------------------------------------------------------------------------------------
def round_doc(x: Any, digits: int = 10) -> Any:
    """Round floats for a deterministic, diffable JSON (10 significant digits)."""
    if isinstance(x, float):
        return float(f"{x:.{digits}g}")
    if isinstance(x, dict):
        return {k: round_doc(v, digits) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [round_doc(v, digits) for v in x]
    return x


NOT_PIPELINE = frozenset({"model_check.py", "dispersion.py", "case_builder.py"})
"""Modules of this folder that build no database case (the database check; the dispersed
cases of `hil models build-case`, whose cache key hashes them on top of the digest): not in
the digest, so that a change to them does not call every committed case stale. The commands
(cli/) are a subfolder and not in it either."""


def source_digest() -> str:
    """SHA-256 of the pipeline's sources: the 'code version' of a built case."""
    h = hashlib.sha256()
    here = Path(__file__).resolve().parent
    for p in sorted(here.glob("*.py")):
        if p.name in NOT_PIPELINE:
            continue
        h.update(p.name.encode())
        h.update(p.read_bytes())
    return h.hexdigest()[:16]


MAX_FLUTTER_HZ = 40.0     # crossings above this are beyond the aerodynamic grid's reach
def flutter_sweep(model: AeroelasticModel, mach: float, correction: object | None,
                  speeds: Array, density: float = DENSITY
                  ) -> tuple[object, list[tuple[float, float, int]]]:
    res = analyse_model(model, density, speeds, mach=mach, method="pk", correction=correction,
                        max_mode_hz=TRACKED_MODE_HZ)   # (analysis.py says why)
    return res, res.crossings()  # type: ignore[attr-defined]


def first_flutter(crossings: list[tuple[float, float, int]],
                  near_hz: float | None = None) -> tuple[float, float] | None:
    """The lowest-speed crossing below MAX_FLUTTER_HZ; with near_hz, of that mode only
    (within 25 % in frequency): an LCO case's flutter speed is that of its hump mode."""
    ok = [c for c in crossings if c[1] < MAX_FLUTTER_HZ
          and (near_hz is None or abs(c[1] - near_hz) < 0.25 * near_hz)]
    return (ok[0][0], ok[0][1]) if ok else None


def friction_for(ss: AseStateSpace, tip_rows: Array, omegas: Array, prefer: int
                 ) -> tuple[Friction, float | None]:
    """The friction law on the mode it limits best, and the LCO wing-tip LE amplitude (g).

    The friction acts on one structural coordinate of the plant; it goes on `prefer` (the
    coordinate with the largest share of the critical eigenvector) when that one can stop the
    growth, otherwise on the coordinate that needs the least added damping to do so. The LCO
    is where the added damping just neutralises the critical root (describing function).

    The law's amplitude scale is the LCO's own wing-tip displacement: a_ref is the friction
    coordinate's amplitude at which the critical mode shape moves the tip LE by
    FRICTION_D_REF_M. So every case's LCO moves the tip by FRICTION_D_REF_M *
    sqrt(zeta* / FRICTION_ZETA_REF), whatever share of the tip motion the friction coordinate
    itself carries (a store-pitch coordinate barely moves the tip; scaled by its own tip
    motion, LCO case 4's law engaged only at 5.9 g).
    """
    n = ss.n_struct

    def growth(mode: int, zeta_add: float) -> tuple[float, NDArray[np.complex128], complex]:
        a = ss.a.copy()
        a[n + mode, n + mode] -= 2 * zeta_add * omegas[mode]
        ev, vec = np.linalg.eig(a)
        j = least_stable(ev, 1.0)
        return float(ev[j].real), vec[:, j], complex(ev[j])

    def law(mode: int, zeta_add: float) -> tuple[Friction, NDArray[np.complex128], complex]:
        _, vec, s = growth(mode, zeta_add)
        eta_per_unit = vec[:n] / vec[mode]          # the shape per unit friction coordinate
        d_tip = abs(complex(tip_rows[0] @ eta_per_unit))
        fr = Friction(mode=mode, omega_rad_s=float(omegas[mode]), zeta_ref=FRICTION_ZETA_REF,
                      a_ref=FRICTION_D_REF_M / max(d_tip, 1e-9))
        return fr, eta_per_unit, s

    if growth(prefer, 0.0)[0] <= 0:
        return law(prefer, 0.0)[0], None
    candidates = []
    for mode in [prefer] + [m for m in range(n) if m != prefer]:
        if growth(mode, 2.0)[0] < 0:
            z = float(brentq(lambda x, mo=mode: growth(mo, x)[0], 0.0, 2.0, xtol=1e-7))
            candidates.append((mode != prefer, z, mode))
    if not candidates:
        raise RuntimeError("no single structural coordinate's friction limits this case")
    _, z_star, mode = min(candidates)
    fr, eta_per_unit, s = law(mode, z_star)
    amp = fr.a_ref * np.sqrt(z_star / FRICTION_ZETA_REF)   # modal amplitude in the LCO
    tip_acc = abs(complex(tip_rows[0] @ eta_per_unit)) * amp * abs(s) ** 2 / G0
    return fr, float(tip_acc)


def friction_on_critical(ss: AseStateSpace, tip_rows: Array, model: AeroelasticModel
                         ) -> tuple[Friction, float | None]:
    """friction_for, preferring the structural coordinate with the largest (mass-weighted)
    share of the plant's critical eigenvector."""
    omega = np.sqrt(np.diag(np.linalg.solve(model.mass(), model.stiffness())))
    ev, vec = np.linalg.eig(ss.a)
    j = least_stable(ev, 1.0)
    share = np.abs(vec[:ss.n_struct, j]) * np.sqrt(np.diag(model.mass()))
    return friction_for(ss, tip_rows, omega, int(np.argmax(share)))
