"""The LQ design of the gains K1, K2 (report block 4) on the full-order design model.

The report designs u* = -K1 Y - K2 W by LQR on the I/O-history model (eq 2.17). On our plant
that model is an approximation (pq = 8 history outputs for 7 ASE + 8 actuator states), and a
plain LQR on it leans on directions of the non-minimal realisation that the plant does not
have: closed on the full plant, several cases came out slow or unstable (measured, see
docs/controller_design.md). So the gains are chosen for the loop that actually flies:

    minimise  J(K) = sum_v  E sum_k rho^-2k (y_k' Qy y_k + u_k' Ru u_k + du_k' Rdu du_k)

over the closed loop of the full-order discrete design model (actuators included) with the
on-line law of block 7 at the database model (eqs 2.19-2.29, the estimator included, with the
input-reference guard: u = u* for an exact model), from the critical mode's initial state.
- rho = exp(-sigma dt) discounts the cost: a finite J needs every closed-loop root inside
  |z| < rho, so a design that reaches that rho guarantees a decay rate sigma (a prescribed
  degree of stability) on its design loops.
- du = u_k - u_{k-1} is weighted by 1/(rate limit * dt)^2 per surface, so that the design
  stays within the actuators' rate limits (the LEFs' 15 deg/s is what a plain design breaks).
- v runs over plant variants with extra damping on the friction mode (0, 0.04, 0.08: the range
  the friction law covers, plant_server.case.FRICTION_ZETA_MAX), so that the amplitude-
  dependent friction does not detune the loop.
J and its exact gradient come from two discrete Lyapunov equations; L-BFGS-B minimises it,
starting from K = 0 with the discount relaxed to just above the open loop's spectral radius
and tightened towards rho (continuation), since K = 0 is not stabilising.

What this does not do (measured, bench/bench_design_convergence.py): the rounds are cut at
300 iterations and the continuation makes progress only because they are; run to
convergence, a round leaves some weakly weighted root at the edge of |z| < rho and the
discount goes back up. So the committed gains are where a truncated path stopped: a 1e-12
change of the design model moves them by 2-70 % of their size, and on lco_case3, lco_case5
and lco_rbf the continuation never reaches the target in its 30 rounds (the slowest root of
their design loops decays at 0.4, 0.8 and 0.01 /s, not 3 /s). The loops are judged on the
rig (tests/test_report_cases.py), not by this optimisation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sl
from numpy.typing import NDArray
from scipy.optimize import minimize

from plant_server.case import load_case
from plant_server.dynamics import DEG, linear_plant, zoh
from rac.reference import split_theta

Array = NDArray[np.float64]

FRICTION_VARIANTS = (0.0, 0.04, 0.08)  # extra damping ratio on the friction mode


@dataclass
class Loop:
    """The closed loop, affine in K: M(K) = M0 + Bu Fu(K), u = Fu(K) s, Fu = Fu0 - G2 K Cz."""

    m0: Array
    bu: Array
    cz: Array
    fu0: Array
    g2: Array
    cy: Array
    cu1: Array  # u_{k-1} from the loop state (for du)
    x0: Array   # initial-state covariance (critical mode of the plant)


def _critical_x0(ad: Array, n_loop: int, iso: float = 0.02) -> Array:
    """Covariance of the critical mode's initial state (both phases) plus a little of every
    plant state; the controller's states start at zero."""
    ev, vec = np.linalg.eig(ad)
    v = vec[:, int(np.argmax(np.abs(ev)))]
    v = v / np.linalg.norm(v)
    n = ad.shape[0]
    x0 = np.zeros((n_loop, n_loop))
    x0[:n, :n] = np.outer(v.real, v.real) + np.outer(v.imag, v.imag) + iso * np.eye(n) / n
    return x0


def loop(ad: Array, bd: Array, cd: Array, theta0: Array, l0: Array, p: int, m: int, q: int,
         q_weight: float = 1.0, r_weight: float = 1.0) -> Loop:
    """The loop of plant (ad, bd, cd) and the block-7 law at theta = theta0 with the input
    reference. Loop state s = [x; Y_{k-1}; W_k; Yhat_k]."""
    n, pq, mw = ad.shape[0], p * q, m * (q - 1)
    big_n = n + pq + mw + pq
    alpha0, cb0, ap0 = split_theta(theta0, p, m, q)
    qm, rm = q_weight * np.eye(p), r_weight * np.eye(m)
    h = np.linalg.inv(rm + cb0.T @ qm @ cb0)
    g2 = h @ (cb0.T @ qm @ cb0 + rm)          # u* enters u through (2.29) with the reference
    iw, iyh = slice(n + pq, n + pq + mw), slice(n + pq + mw, big_n)
    cz = np.zeros((pq + mw, big_n))           # z = [Y_k; W_k], Y_k = [C x; Y_{k-1}[:-p]]
    cz[:p, :n] = cd
    cz[p:pq, n:n + pq - p] = np.eye(pq - p)
    cz[pq:, iw] = np.eye(mw)
    c_y, c_w = cz[:pq], cz[pq:]
    yh = np.zeros((pq, big_n))
    yh[:, iyh] = np.eye(pq)
    # y* - alpha Yhat + alpha P W at u* = 0 (eq 2.24 with 2.29's right-hand side)
    fu0 = h @ cb0.T @ qm @ (alpha0 @ c_y - ap0 @ c_w - alpha0 @ yh + ap0 @ c_w)
    m0 = np.zeros((big_n, big_n))
    bu = np.zeros((big_n, m))
    m0[:n, :n] = ad
    bu[:n] = bd
    m0[n:n + pq] = c_y                        # Y_{k-1} of the next sample
    if mw:
        bu[n + pq:n + pq + m] = np.eye(m)     # W shifts in u_k
        m0[n + pq + m:n + pq + mw, n + pq:n + pq + mw - m] = np.eye(mw - m)
    e = c_y - yh                              # estimator (2.19) with the gain L0 (2.21)
    nxt = np.zeros((pq, big_n))
    nxt[:p] = alpha0 @ yh - ap0 @ c_w
    nxt[p:] = yh[:-p]
    m0[iyh] = nxt + l0 @ e
    bu[n + pq + mw:n + pq + mw + p] = cb0
    cy = np.hstack([cd, np.zeros((p, big_n - n))])
    return Loop(m0=m0, bu=bu, cz=cz, fu0=fu0, g2=g2, cy=cy, cu1=cz[pq:pq + m],
                x0=_critical_x0(ad, big_n))


def closed(lp: Loop, k: Array) -> tuple[Array, Array]:
    fu = lp.fu0 - lp.g2 @ k @ lp.cz
    return lp.m0 + lp.bu @ fu, fu


def spectral_radius(lp: Loop, k: Array) -> float:
    return float(np.max(np.abs(np.linalg.eigvals(closed(lp, k)[0]))))


def cost(kvec: Array, lp: Loop, qy: Array, ru: Array, rdu: Array, rho: float
         ) -> tuple[float, Array]:
    """J of one loop and dJ/dK. P: M'PM - P + Qc = 0 (cost-to-go), S: MSM' - S + X0 = 0
    (state covariance), both for M/rho; dJ/dFu = 2 (Ru Fu + Rdu dFu) S + 2 Bu' P M S / rho^2."""
    m = lp.g2.shape[0]
    k = kvec.reshape(m, -1)
    big_m, fu = closed(lp, k)
    md = big_m / rho
    if np.max(np.abs(np.linalg.eigvals(md))) >= 0.9999:
        return 1e12, np.zeros_like(kvec)
    fdu = fu - lp.cu1
    qc = lp.cy.T @ qy @ lp.cy + fu.T @ ru @ fu + fdu.T @ rdu @ fdu
    pm = sl.solve_discrete_lyapunov(md.T, qc)
    sm = sl.solve_discrete_lyapunov(md, lp.x0)
    j = float(np.trace(pm @ lp.x0))
    dfu = 2 * (ru @ fu + rdu @ fdu) @ sm + 2 * lp.bu.T @ pm @ md @ sm / rho
    return j, (-lp.g2.T @ dfu @ lp.cz.T).ravel()


def design_gains(loops: list[Loop], p: int, m: int, q: int, dt: float, sigma: float,
                 ru: Array, rdu: Array, max_rounds: int = 30) -> tuple[Array, Array, float]:
    """K1, K2 minimising the summed discounted cost over `loops`; and the achieved decay rate
    (1/s) of the slowest root over all loops."""
    qy = np.eye(p)
    target = float(np.exp(-sigma * dt))
    k = np.zeros((m, p * q + m * (q - 1)))
    rho = discount(loops, k, target)
    for _ in range(max_rounds):
        res = minimize(total_cost, k.ravel(), args=(loops, qy, ru, rdu, rho), jac=True,
                       method="L-BFGS-B", options={"maxiter": 300})
        k = res.x.reshape(k.shape)
        if rho <= target:
            break
        rho = discount(loops, k, target)
    pq = p * q
    return k[:, :pq].copy(), k[:, pq:].copy(), float(-np.log(loops_radius(loops, k)) / dt)


def total_cost(kvec: Array, loops: list[Loop], qy: Array, ru: Array, rdu: Array, rho: float
               ) -> tuple[float, Array]:
    """J summed over the design loops and its gradient (a loop not stable at rho adds 1e12)."""
    j, g = 0.0, np.zeros_like(kvec)
    for lp in loops:
        jj, gg = cost(kvec, lp, qy, ru, rdu, rho)
        j, g = j + jj, g + gg
    return j, g


def loops_radius(loops: list[Loop], k: Array) -> float:
    """The largest closed-loop spectral radius over the design loops at gains k."""
    return max(spectral_radius(lp, k) for lp in loops)


def discount(loops: list[Loop], k: Array, target: float) -> float:
    """The continuation's discount for gains k: just above their slowest design-loop root,
    never below the target."""
    return max(target, loops_radius(loops, k) * 1.002)


TIP_SENSORS = 2  # the ASE law of the rigid-body case sees the wing tips only (design_model)


def design_model(case: object, dt: float, friction_zeta: float = 0.0, fcs: bool = True
                 ) -> tuple[Array, Array, Array]:
    """(A, B, C) at the sample rate from the ASE controller's surface commands [deg] to the
    sensors it uses: the exact ZOH model with the actuators' linear dynamics, and
    `friction_zeta` extra damping ratio on the friction mode.

    The rigid-body case (n_rigid > 0, report section 9) is the modular RBF + ASE design:
    - with `fcs`, the baseline FCS (case.fcs_k) is closed as the plant closes it, on the
      state at the sample, held over it, in parallel with the ASE command: it is part of the
      plant the ASE law flies (its roll-rate feedback moves the hump mode from +0.3 /s to
      +1.9 /s). Without it: the report's ASE-alone run (section 9.1);
    - the ASE law sees the two wing-tip accelerometers only. The fuselage attitudes are the
      FCS's: fed back by the ASE law the commanded bank angle would be fought, and the
      heading is an integrator no discounted design can meet;
    - the heading psi is dropped: no state derivative depends on it, nor do the tips.
    """
    lin = linear_plant(case)
    nm = case.n_modes
    f = lin.f.copy()
    for fr in case.friction:
        f[nm + fr.mode, nm + fr.mode] -= 2 * friction_zeta * fr.omega_rad_s
    ad, bd = zoh(f, lin.g_u, dt)
    bd = bd * DEG
    if int(case.flight.get("n_rigid", 0)) == 0:
        return ad, bd, lin.c
    n = case.n_states
    if case.fcs_k is None:
        raise ValueError(f"case {case.name}: a rigid-body case needs its baseline FCS")
    k_fcs = np.zeros((bd.shape[1], ad.shape[0]))
    k_fcs[:, :n] = case.fcs_k / DEG                  # deg of surface command per state unit
    if fcs:
        ad = ad + bd @ k_fcs
    psi = n - 1                                      # rigid states (beta, p, r, phi, psi)
    c_tip = lin.c[:TIP_SENSORS]
    if not np.allclose(ad[:, psi], np.eye(ad.shape[0])[:, psi], rtol=0, atol=1e-12) \
            or np.any(c_tip[:, psi]):
        raise ValueError(f"case {case.name}: the heading state is not decoupled")
    keep = np.flatnonzero(np.arange(ad.shape[0]) != psi)
    return ad[np.ix_(keep, keep)], bd[keep], c_tip[:, keep]


def friction_variants(name: str, dt: float) -> list[tuple[Array, Array, Array]]:
    """The plants one design must fly: the case's discrete design model with extra damping
    on its friction mode; for the rigid-body case each of them with the baseline FCS on and
    off, so that one ASE law suppresses the LCO both in parallel with the FCS and alone
    (report sections 9.2 and 9.1; a law designed for one of them diverged on the other on
    the rig)."""
    case = load_case(name)
    fcs_settings = (True, False) if int(case.flight.get("n_rigid", 0)) else (True,)
    return [design_model(case, dt, zeta, fcs) for fcs in fcs_settings
            for zeta in FRICTION_VARIANTS]
