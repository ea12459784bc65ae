"""LCO + rigid-body flight (report sections 7 and 9): the lco_rbf case.

The wing of LCO case 1 with the anti-symmetric root condition (the half-aircraft rolls
freely with half the fuselage's roll inertia). Its rigid roll mode and the 3 POD coordinates of
the elastic modes are the structural coordinates of one ASE model (one aerodynamic lag), so the
strip aerodynamics couple them both ways. Then, as report eq 7.10 does:
* the rigid-body DOF R_x is expressed in the airframe states by T_A and T_B (eq 7.9, theta = 0):
  R_x = -phi, R_x' = -p;
* the rigid-body rows are replaced by the flight-dynamics model A_FD, B_FD (rigidbody.py), whose
  roll damping and roll power are those of the same strips; the coupling blocks A_Re, A_eR are
  kept from the ASE model.

State: [eta (3), eta' (3), x_a (1), beta, p, r, phi, psi]; outputs: the wing-tip accelerations
(g, including the rigid roll acceleration at the sensor) and the fuselage roll and yaw attitude
(deg). The baseline flight-control law (rigidbody.BaselineFcs) is stored with the case; the
plant applies it in parallel with the ASE controller on the shared surfaces.
"""

from __future__ import annotations

from dataclasses import asdict
from typing import Any

import numpy as np
from numpy.typing import NDArray

from plant_server.aeroelastic import aircraft as ac
from plant_server.aeroelastic import pipeline as pl
from plant_server.aeroelastic import rigidbody as rb
from plant_server.aeroelastic.build import aircraft_model, damping_of
from plant_server.aeroelastic.reduction import critical_root, fit_aero, plant, reduce
from plant_server.case import AseCase, SensorSpec

Array = NDArray[np.float64]
DEG = np.pi / 180.0

# Why this case has no vertical-gust input (b_gust): its coordinates are the anti-symmetric
# motions of the aircraft (the half wing with the anti-symmetric root condition, rolling), and
# a vertical gust uniform across the span is symmetric: it does no work on any of them, so its
# exact gust column is zero. A gust that rolls the aircraft is the anti-symmetric part of the
# spanwise gust field (a rolling gust, another spectrum), which the rig does not model.
GUST_NOTE = ("anti-symmetric half-aircraft: a vertical gust uniform across the span is "
             "symmetric and does no work on its coordinates (its gust column is zero); a "
             "rolling gust (the anti-symmetric part of the gust field) is not modelled")

FUS_SENSORS = (SensorSpec("fus_roll", "deg", 0.01, 0.0, 0.005),
               SensorSpec("fus_yaw", "deg", 0.01, 0.0, 0.005))


def build_rbf(name: str = "lco_rbf", dispersion: ac.Dispersion | None = None,
              flight: pl.Flight = pl.NOMINAL) -> AseCase:
    """The lco_rbf case; `hil models build-case --from lco_rbf` gives its own dispersion of the
    structure and flight (matched point)."""
    cfg = ac.STORE_CONFIGS["lco1"]
    corr = ac.transonic_correction(cfg)
    free = ac.Aircraft(stores=cfg, bc="antisymmetric",
                       dispersion=dispersion if dispersion is not None else ac.Dispersion())
    zeta = damping_of(free)
    model40, _ = aircraft_model(free)                      # elastic (mean-axis) modes
    all_modes = model40.fe.modes(1, elastic_only=False)    # the rigid roll mode first
    roll_dof = model40.fe.labels_full.index("rigid:roll")
    roll_shape = all_modes.phi[:, 0]
    r0 = float(roll_shape[roll_dof])                       # roll angle per unit roll coordinate
    v_op, mach, rho = flight.matched_speed, flight.mach, flight.density
    speeds = np.linspace(0.5 * v_op, 1.6 * v_op, pl.N_SPEEDS)
    _, cross = pl.flutter_sweep(model40, mach, corr, speeds, rho)
    ff40 = pl.first_flutter(cross, critical_root(model40, rho, v_op, mach, corr).freq_hz)
    v_f = ff40[0] if ff40 else 1.3 * v_op
    cr = critical_root(model40, rho, v_op, mach, corr)
    shapes = [cr.shape, critical_root(model40, rho, v_f, mach, corr).shape]
    basis, sv = reduce(model40, rho, np.array(sorted({0.9 * v_f, v_f, v_op})), mach, corr,
                       shapes, cr.freq_hz)
    full_basis = np.hstack([model40.basis @ basis, roll_shape[:, None]])
    model = model40.with_basis(full_basis, np.array([zeta] * 3 + [0.0]))
    model._cache["c"] = _damping_without_roll(model, zeta)
    k_c = 2 * np.pi * cr.freq_hz * model.b_ref / v_op
    elastic = model40.with_basis(model40.basis @ basis, np.full(3, zeta))
    ref_f = critical_root(elastic, rho, v_f, mach, corr)
    ref_op = critical_root(elastic, rho, v_op, mach, corr)
    fit, match = fit_aero(model, mach, corr, k_c, rho, (v_f, ref_f.s), (v_op, ref_op.s))
    pts = ac.sensor_points()
    ss = plant(model, fit, rho, v_op, pts)
    a_fd, b_fd, a, b_pos, b_rate, c, d_pos, d_rate = _to_airframe_states(
        ss, model.point_rows(pts), r0, v_op, rho)
    # Sensors: tip accelerations, then roll and yaw attitude in degrees.
    c_fus = np.zeros((2, a.shape[0]))
    c_fus[0, 7 + 3] = 1.0 / DEG
    c_fus[1, 7 + 4] = 1.0 / DEG
    c = np.vstack([c, c_fus])
    d_pos = np.vstack([d_pos, np.zeros((2, 4))])
    d_rate = np.vstack([d_rate, np.zeros((2, 4))])
    fcs = rb.BaselineFcs()
    k_fcs, stick = fcs.gains(a.shape[0], 7 + 1, 7 + 3, roll_sign=float(b_fd[1, 0]))
    elastic_ss = plant(elastic, fit_aero(elastic, mach, corr, k_c, rho, (v_f, ref_f.s),
                                            (v_op, ref_op.s))[0], rho, v_op, pts)
    fr, lco_g = pl.friction_on_critical(elastic_ss, elastic.point_rows(pts), elastic)
    flight_doc = {"mach": mach, "altitude_m": flight.altitude_m, "speed_mps": v_op,
                  "density_kg_m3": rho, "semi_chord_m": model.b_ref, "n_rigid": 5}
    prov: dict[str, Any] = {
        "pipeline": "plant_server.aeroelastic.rbf", "source_sha256": pl.source_digest(),
        "inputs": {"stores": asdict(cfg), "bc": "antisymmetric",
                   "airframe": asdict(rb.LateralAirframe()), "fcs": asdict(fcs)},
        "a_fd": a_fd.tolist(), "b_fd": b_fd.tolist(),
        "flutter_40_modes": {"speed_mps": ff40[0], "frequency_hz": ff40[1]} if ff40 else None,
        "pod_singular_values": [float(x) for x in sv[:8]], "rfa_match": match,
        "rigid_states": list(rb.STATES),
        "gust": {"supported": False, "reason": GUST_NOTE},
    }
    if free.dispersion != ac.Dispersion():
        prov["inputs"]["dispersion"] = asdict(free.dispersion)
    return AseCase(name=name, description="LCO case 1 with the lateral-directional rigid-body "
                   "states and the baseline roll/yaw flight-control law (report section 9)",
                   n_modes=3, n_lag=1, a=a, b_pos=b_pos, b_rate=b_rate, c=c, d_pos=d_pos,
                   d_rate=d_rate, sensors=pl.TIP_SENSORS + FUS_SENSORS, actuators=pl.ACTUATORS,
                   friction=(fr,), flight=flight_doc, lco_amplitude_g=lco_g, provenance=prov,
                   mode_tip_m=elastic.point_rows(pts)[0].copy(), fcs_k=k_fcs, fcs_stick=stick,
                   fcs_stick_prefilter_s=fcs.stick_prefilter_s)


def _damping_without_roll(model: Any, zeta: float) -> Array:
    """Structural damping on the elastic coordinates only (a rigid mode has none)."""
    c = np.zeros((4, 4))
    k = model.stiffness()
    m = model.mass()
    om = np.sqrt(np.clip(np.diag(np.linalg.solve(m[:3, :3], k[:3, :3])), 0.0, None))
    c[:3, :3] = np.diag(2 * zeta * om) @ m[:3, :3]
    return c


def _to_airframe_states(ss: Any, rows: Array, r0: float, speed: float, rho: float
                        ) -> tuple[Array, ...]:
    """Report eq 7.10: rigid roll coordinate -> airframe states, A_FD in place of A_RR.

    rows: (n_points, 4) vertical displacement at the sensors per structural coordinate (three
    elastic, then roll). Returns A_FD, B_FD and the case's a, b_pos, b_rate, c, d_pos, d_rate
    (c, d for the wing-tip accelerometers, g).
    """
    n = ss.n_struct                       # 4: three elastic + roll
    nl = ss.n_lag
    ie = np.r_[0:3, n:n + 3, 2 * n:2 * n + nl]     # elastic positions, rates, lag
    iq, iqd = 3, n + 3                             # roll coordinate and its rate
    ne = len(ie)
    a = np.zeros((ne + 5, ne + 5))
    # Flexible rows: the roll states enter through T_A (q = -phi/r0, q' = -p/r0).
    a[:ne, :ne] = ss.a[np.ix_(ie, ie)]
    a[:ne, ne + 3] = -ss.a[ie, iq] / r0
    a[:ne, ne + 1] = -ss.a[ie, iqd] / r0
    # Rigid rows: A_FD, whose roll damping and roll power are those of the same strips
    # (p' = -r0 q'', T_B); A_Re, the roll acceleration from the elastic states, is kept.
    lp = float(ss.a[iqd, iqd])
    roll_power = -r0 * ss.b_pos[iqd]
    a_fd, b_fd = rb.lateral_matrices(rb.LateralAirframe(), speed, rho, lp, roll_power)
    a[ne:, ne:] = a_fd
    a[ne + 1, :ne] = -r0 * ss.a[iqd, ie]
    b_pos = np.zeros((ne + 5, 4))
    b_rate = np.zeros((ne + 5, 4))
    b_pos[:ne] = ss.b_pos[ie]
    b_rate[:ne] = ss.b_rate[ie]
    b_pos[ne:] = b_fd
    b_rate[ne + 1] = -r0 * ss.b_rate[iqd]
    # Tip accelerations: elastic accelerations (rows 3..5 of the new state derivative) and
    # the rigid roll acceleration at the sensor (q'' = -p'/r0).
    acc = np.vstack([a[3:6], -a[ne + 1] / r0])
    acc_b = np.vstack([b_pos[3:6], -b_pos[ne + 1] / r0])
    acc_r = np.vstack([b_rate[3:6], -b_rate[ne + 1] / r0])
    c = rows @ acc / pl.G0
    d_pos = rows @ acc_b / pl.G0
    d_rate = rows @ acc_r / pl.G0
    return a_fd, b_fd, a, b_pos, b_rate, c, d_pos, d_rate
