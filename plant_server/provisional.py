"""Provisional LCO case 1 (walking skeleton), built from stated modal parameters.

This is NOT the aeroelastic pipeline (that is the model-database work, which replaces this
file's output with cases built from a finite-element wing, strip-theory aerodynamics and a
minimum-state fit). It is a representative 7-state ASE model of the report's LCO case 1
(wing tip launcher + missile, MK-84 on the outboard pylon, M 0.9, sea level):

* 3 anti-symmetric structural modes (mass-normalised, coordinates in metres of wing-tip
  leading-edge displacement): 1st bending with stores, the store-pitch/wing-torsion hump
  mode near 5.6 Hz, and 1st torsion;
* 1 aerodynamic lag state (Karpel minimum-state form with one lag). Its frequency-selective
  destabilising damping on the hump mode plays the role of the transonic shock effect the
  report obtains from ZTAIC: the hump mode ends up with slightly negative damping;
* surface forces through position and rate terms, wing-tip accelerometer outputs;
* amplitude-dependent friction damping on the hump mode, sized so that the LCO settles at
  a stated wing-tip acceleration amplitude.

Every number below is a representative engineering choice, documented as such.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import fsolve

from plant_server import __version__
from plant_server.case import Actuator, AseCase, Friction, SensorSpec, save_case

G0 = 9.80665

# Flight condition of the report's runs.
FLIGHT = {"mach": 0.9, "altitude_m": 0.0, "speed_mps": 306.0, "density_kg_m3": 1.225,
          "semi_chord_m": 1.755, "n_rigid": 0}

# Structural modes: in-vacuo frequency (Hz) and structural damping ratio.
MODE_FREQ_HZ = np.array([4.1, 5.95, 9.4])
MODE_ZETA = np.array([0.015, 0.015, 0.015])
# Linear aerodynamic damping (quasi-steady A1 term) as a damping ratio per mode.
AERO_ZETA = np.array([0.035, 0.012, 0.045])
# Aerodynamic stiffness coupling (A0 term), modal acceleration per metre.
AERO_STIFF = np.array([[-20.0, 45.0, 0.0],
                       [30.0, -60.0, 25.0],
                       [0.0, 40.0, -120.0]])
# One aerodynamic lag at reduced lag beta = lag * b / V.
LAG_BETA = 0.18
LAG_DRIVE = np.array([0.15, 1.0, 0.1])       # E: x_lag' = -lag x_lag + E eta_dot
LAG_FORCE = np.array([4.0, 49.0, -3.0])    # D: modal acceleration per unit lag state
# Calibration targets: the hump mode's frequency and (negative) linear damping ratio, and the
# LCO amplitude at the tip LE accelerometer. The structural frequency and lag-force
# coefficient of the hump mode are solved for so that the model meets them (as the report
# calibrates its transonic aerodynamics against flight-test LCO frequencies).
HUMP_MODE = 1
HUMP_TARGET_HZ = 5.6
HUMP_TARGET_ZETA = -0.02
LCO_TIP_G = 2.0
FRICTION_A_REF = 0.01                       # m

# Surface effectiveness: modal acceleration per radian of deflection (rows: modes).
B_POS = np.array([[60.0, 90.0, 15.0, 20.0],
                  [130.0, 70.0, 10.0, 18.0],
                  [150.0, -40.0, -20.0, -35.0]])
B_RATE_FACTOR = 0.004                        # rate term ~ position term * (b/V) scale
LAG_DRIVE_RATE = np.array([0.02, 0.01, 0.0, 0.0])

# Mode shapes at the sensors: wing-tip LE / TE displacement per unit modal coordinate.
PHI_TIP = np.array([[1.0, 1.0, 0.8],
                    [1.0, 0.45, -0.9]])

ACTUATORS = (
    Actuator("ail", 2 * np.pi * 9.0, 0.7, 25.0, 100.0),
    Actuator("tef", 2 * np.pi * 7.0, 0.7, 20.0, 40.0),
    Actuator("ilef", 2 * np.pi * 5.0, 0.7, 10.0, 15.0),
    Actuator("olef", 2 * np.pi * 5.0, 0.7, 10.0, 15.0),
)
SENSOR_SPECS = (
    SensorSpec("tip_accel_le", "g", 0.003, 0.0, 0.001),
    SensorSpec("tip_accel_te", "g", 0.003, 0.0, 0.001),
)


def _assemble(friction: tuple[Friction, ...], lco_g: float | None,
              hump: tuple[float, float] | None = None) -> AseCase:
    """Assemble the case; ``hump`` = (structural Hz, lag-force coefficient) of the hump mode."""
    nm = len(MODE_FREQ_HZ)
    freq = MODE_FREQ_HZ.copy()
    lag_force = LAG_FORCE.copy()
    if hump is not None:
        freq[HUMP_MODE], lag_force[HUMP_MODE] = hump
    w = 2 * np.pi * freq
    lag = LAG_BETA * FLIGHT["speed_mps"] / FLIGHT["semi_chord_m"]
    n = 2 * nm + 1
    a = np.zeros((n, n))
    a[:nm, nm:2 * nm] = np.eye(nm)
    a[nm:2 * nm, :nm] = -np.diag(w**2) + AERO_STIFF
    a[nm:2 * nm, nm:2 * nm] = -np.diag(2 * (MODE_ZETA + AERO_ZETA) * w)
    a[nm:2 * nm, 2 * nm] = lag_force
    a[2 * nm, nm:2 * nm] = LAG_DRIVE
    a[2 * nm, 2 * nm] = -lag
    b_pos = np.zeros((n, 4))
    b_pos[nm:2 * nm] = B_POS
    b_rate = np.zeros((n, 4))
    b_rate[nm:2 * nm] = B_POS * B_RATE_FACTOR
    b_rate[2 * nm] = LAG_DRIVE_RATE
    # Accelerometers: tip acceleration = Phi * eta_ddot, in g.
    acc_rows = slice(nm, 2 * nm)
    c = PHI_TIP @ a[acc_rows] / G0
    d_pos = PHI_TIP @ b_pos[acc_rows] / G0
    d_rate = PHI_TIP @ b_rate[acc_rows] / G0
    return AseCase(
        name="lco_case1",
        description=("Provisional LCO case 1: tip launcher + missile, MK-84 outboard; "
                     "anti-symmetric hump mode near 5.6 Hz, M 0.9, sea level"),
        n_modes=nm, n_lag=1, a=a, b_pos=b_pos, b_rate=b_rate, c=c, d_pos=d_pos,
        d_rate=d_rate, sensors=SENSOR_SPECS, actuators=ACTUATORS, friction=friction,
        flight=dict(FLIGHT), lco_amplitude_g=lco_g,
        provenance={"builder": "plant_server.provisional", "version": __version__,
                    "status": "provisional (walking skeleton); replaced by the model pipeline"},
    )


def hump_mode(case: AseCase) -> tuple[float, float, int]:
    """Frequency (Hz), damping ratio and modal index of the least-damped oscillatory mode."""
    ev = np.linalg.eigvals(case.a)
    osc = ev[np.imag(ev) > 1e-6]
    zeta = -np.real(osc) / np.abs(osc)
    i = int(np.argmin(zeta))
    return float(np.abs(osc[i]) / (2 * np.pi)), float(zeta[i]), HUMP_MODE


def calibrate_hump() -> tuple[float, float]:
    """Solve (structural frequency, lag force) of the hump mode for the calibration targets."""

    def residual(v: np.ndarray) -> list[float]:
        f_hz, zeta, _ = hump_mode(_assemble((), None, (float(v[0]), float(v[1]))))
        return [f_hz - HUMP_TARGET_HZ, 100.0 * (zeta - HUMP_TARGET_ZETA)]

    sol, _, ier, msg = fsolve(residual, [MODE_FREQ_HZ[HUMP_MODE], LAG_FORCE[HUMP_MODE]],
                              full_output=True, xtol=1e-12)
    if ier != 1:
        raise RuntimeError(f"provisional model: hump calibration failed: {msg}")
    return float(sol[0]), float(sol[1])


def build() -> AseCase:
    hump = calibrate_hump()
    linear = _assemble((), None, hump)
    f_hz, zeta, mode = hump_mode(linear)
    if zeta >= 0:
        raise RuntimeError(f"provisional model: hump mode not unstable (zeta={zeta:.4f})")
    omega = 2 * np.pi * f_hz
    # Size the friction so that the hump-mode amplitude balances at the target tip level:
    # a_lco = a_ref sqrt(-zeta / zeta_ref), tip accel ~ |phi_le| omega^2 a_lco / g0.
    a_lco = LCO_TIP_G * G0 / (abs(PHI_TIP[0, mode]) * omega**2)
    zeta_ref = -zeta * (FRICTION_A_REF / a_lco) ** 2
    friction = (Friction(mode=mode, omega_rad_s=omega, zeta_ref=zeta_ref,
                         a_ref=FRICTION_A_REF),)
    case = _assemble(friction, LCO_TIP_G, hump)
    case.provenance.update({"hump_mode_hz": f_hz, "hump_mode_zeta": zeta})
    return case


def main() -> None:
    case = build()
    path = save_case(case)
    f, z, _ = hump_mode(case)
    print(f"wrote {path}: hump mode {f:.3f} Hz, zeta {z:+.4f}")


if __name__ == "__main__":
    main()
