"""Lateral-directional rigid-body flight dynamics and their coupling to the flexible wing.

Report section 7: the ASE model's anti-symmetric rigid-body DOF (here the roll of the
half-aircraft, R_x) is expressed in the airframe states x_FD = [beta, p, r, phi, psi] by the
transformations T_A, T_B, T_C (eq 7.9, level flight theta = 0), and the rigid-body block is
replaced by the flight-dynamics matrices A_FD, B_FD (eq 7.10). The coupling blocks (A_Re: roll
moment from the elastic states; A_eR: generalised forces on the elastic modes from the roll
rate) come from the same strip aerodynamics as the flexible model.

A_FD: a representative F/A-18-class lateral-directional model at M 0.9, sea level. Mass and
inertias are public-order values; the sideslip and yaw derivatives are representative fighter
values (strip theory has no sideslip). The roll damping and the surfaces' roll power come from
our strip aerodynamics (both wings), so they are consistent with the flexible model. Rudder and
stabilator are not modelled (as in the report's section 8 runs).

The baseline flight-control law (the "existing FCS" of section 9): roll-rate command from the
lateral stick through the aileron and differential trailing-edge flap, and roll-attitude hold
to bring the bank back after the stick is released. It acts on the true states in the plant.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]
G0 = 9.80665
STATES = ("beta", "p", "r", "phi", "psi")


@dataclass(frozen=True)
class LateralAirframe:
    mass_kg: float = 15000.0
    ixx_kgm2: float = 31000.0
    izz_kgm2: float = 205000.0
    ixz_kgm2: float = -2800.0
    area_m2: float = 37.16
    span_m: float = 11.40
    cy_beta: float = -0.90
    cl_beta: float = -0.08
    cn_beta: float = 0.14
    cn_p: float = -0.02
    cl_r: float = 0.10
    cn_r: float = -0.30
    cn_delta_per_cl_delta: float = -0.10    # adverse yaw of the roll surfaces


def transformation_matrices(speed: float, theta: float = 0.0) -> tuple[Array, Array, Array]:
    """T_A, T_B, T_C of report eq 7.9 (rows: R_x, R_z, T_y', R_x', R_z'; cols: x_FD)."""
    t, s = np.tan(theta), 1.0 / np.cos(theta)
    ta = np.array([[0, 0, 0, -1, 0], [0, 0, 0, 0, 0], [speed, 0, 0, 0, 0],
                   [0, -1, -t, 0, 0], [0, 0, -s, 0, 0]], dtype=float)
    tb = np.array([[0, 0, 0, -1, 0], [0, 0, 0, 0, -1], [speed, 0, 0, 0, 0],
                   [0, -1, -t, 0, 0], [0, 0, -s, 0, 0]], dtype=float)
    tc = np.zeros((5, 5))
    tc[2, 2] = speed
    tc[2, 3] = -G0 * np.cos(theta)
    return ta, tb, tc


def lateral_matrices(af: LateralAirframe, speed: float, density: float, roll_damping_lp: float,
                     roll_power: Array) -> tuple[Array, Array]:
    """A_FD (5x5) and B_FD (5 x n_surfaces) in x_FD = [beta, p, r, phi, psi] (rad, rad/s).

    roll_damping_lp: dp/dt per unit p (1/s) and roll_power: dp/dt per rad of each surface
    (anti-symmetric deflection), both from the strip aerodynamics of the two wings.
    """
    q = 0.5 * density * speed**2
    qs, qsb = q * af.area_m2, q * af.area_m2 * af.span_m
    b2v = af.span_m / (2 * speed)
    yb = qs * af.cy_beta / af.mass_kg
    lb = qsb * af.cl_beta / af.ixx_kgm2
    nb = qsb * af.cn_beta / af.izz_kgm2
    lr = qsb * af.cl_r * b2v / af.ixx_kgm2
    np_ = qsb * af.cn_p * b2v / af.izz_kgm2
    nr = qsb * af.cn_r * b2v / af.izz_kgm2
    # Inertia coupling I_xz (primed derivatives, Etkin).
    g = 1.0 - af.ixz_kgm2**2 / (af.ixx_kgm2 * af.izz_kgm2)
    ex, ez = af.ixz_kgm2 / af.ixx_kgm2, af.ixz_kgm2 / af.izz_kgm2

    def primed(l_: float, n_: float) -> tuple[float, float]:
        return (l_ + ex * n_) / g, (n_ + ez * l_) / g

    lbp, nbp = primed(lb, nb)
    lpp, npp = primed(roll_damping_lp, np_)
    lrp, nrp = primed(lr, nr)
    a = np.array([
        [yb / speed, 0.0, -1.0, G0 / speed, 0.0],
        [lbp, lpp, lrp, 0.0, 0.0],
        [nbp, npp, nrp, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0, 0.0],
    ])
    b = np.zeros((5, len(roll_power)))
    for j, lp_d in enumerate(roll_power):
        ld = float(lp_d)
        nd = af.cn_delta_per_cl_delta * ld * af.ixx_kgm2 / af.izz_kgm2
        b[1, j], b[2, j] = primed(ld, nd)
    return a, b


@dataclass(frozen=True)
class BaselineFcs:
    """Representative roll-rate-command / attitude-hold law on ail and differential tef."""

    stick_to_p_deg_s_per_in: float = 40.0   # roll-rate command per inch of lateral stick
    kp_deg_per_deg_s: float = 0.25          # aileron per roll-rate error
    kphi_deg_per_deg: float = 0.30          # bank-angle hold when the stick is neutral
    tef_share: float = 0.5                  # differential flap as a fraction of the aileron
    # Command prefilter on the stick (first order): a stick step becomes a smooth aileron
    # command instead of a surface step that rings the wing's modes, as production roll
    # command paths do (representative value, not the F/A-18's).
    stick_prefilter_s: float = 0.15

    def gains(self, n_states: int, i_p: int, i_phi: int, roll_sign: float
              ) -> tuple[Array, Array]:
        """(K (4 x n_states) on the plant state in rad, stick column (4,) in rad per inch).

        roll_sign: the sign of the aileron's roll power dp'/d(delta), so that a positive
        stick commands a positive roll rate and the feedback damps it.
        """
        share = np.sign(roll_sign) * np.array([1.0, self.tef_share, 0.0, 0.0])
        k = np.zeros((4, n_states))
        k[:, i_p] = -self.kp_deg_per_deg_s * share
        k[:, i_phi] = -self.kphi_deg_per_deg * share
        stick = self.kp_deg_per_deg_s * np.deg2rad(self.stick_to_p_deg_s_per_in) * share
        return k, stick
