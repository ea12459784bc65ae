"""The vertical-gust input of the model database (plant_server/aeroelastic/gust.py).

What is checked, against what (numbers measured on the committed database, docs/model.md):
* the gust column's physics on the strips: a rigid wing in a steady upward gust lifts up by
  q S CL_alpha w_g / V, CL_alpha being the strips' own lift slope;
* every flexible case has b_gust / d_gust, consistent with its sensors, with no position
  entries (a gust has no displacement input) and a recorded fit whose errors are bounded;
* the steady gust response of each flown case: the wing tip goes up, and by about what the
  40-mode quasi-steady static aeroelastic solution of the same structure gives;
* the plant: d_gust is felt by the sensors at once, a Dryden gust gives the RMS the case's
  own discrete-time model predicts, and a scenario with a gust runs closed loop.
"""

from __future__ import annotations

import dataclasses
import json
import subprocess
from pathlib import Path

import numpy as np
import pytest
from scipy.linalg import solve_discrete_lyapunov

from ase_wire.names import DT
from hil.timeseries import read_timeseries_csv
from plant_server.aeroelastic import aircraft as ac
from plant_server.aeroelastic import damage as dmg
from plant_server.aeroelastic import database as db
from plant_server.aeroelastic import pipeline as pl
from plant_server.aeroelastic.build import aircraft_model, model_for, strips
from plant_server.aeroelastic.gust import steady_state
from plant_server.aeroelastic.strip import strip_gaf
from plant_server.case import load_case
from plant_server.dynamics import DrydenGust, PlantDynamics, linear_plant, zoh

ROOT = Path(__file__).resolve().parents[1]
DAMAGE = ["damage_case1", "damage_case2", "damage_case3"]
LCO = [f"lco_case{i}" for i in range(1, 6)]
FLEXIBLE = ["baseline", *DAMAGE, *(f"{d}_intact" for d in DAMAGE), *LCO]
K_SMALL = 1e-6


# --- the strips ----------------------------------------------------------------------------
def test_rigid_wing_in_a_steady_gust_lifts_up_by_the_strips_lift_slope() -> None:
    """Total lift of the rigid wing in a steady 1 m/s upward gust (the gust column with a
    uniform virtual plunge as its row) against q S CL_alpha (w_g / V). CL_alpha is computed
    independently of the section code from the strips' definition: 2 pi cos(Lambda) /
    sqrt(1 - (M cos Lambda)^2) times the lift effectiveness, so the check holds the plunge
    column's sign, its 1/b scaling, and the k and speed scalings of the strip sum. At
    k = 1e-6 Theodorsen's C(k) differs from 1 by ~2e-5: tolerance 1e-3."""
    st, _ = strips("te")
    b_ref = 0.5 * float(ac.normal_chord(ac.y_of_s(0.75 * ac.AXIS_LENGTH_M)))
    shape = np.zeros((st.n, 3, 1))
    shape[:, 0, 0] = 1.0 / st.b
    speed, rho, mach = pl.SPEED_M09, pl.DENSITY, pl.MACH
    q = 0.5 * rho * speed**2
    qgg = strip_gaf(st, shape, [K_SMALL], mach=mach, ref_semichord=b_ref)[0, 0, 0]
    # h' = -w_g: lift = q Q(ik) h = -q (b/V) w_g Q(ik)/(ik) for a steady gust
    lift = -q * (b_ref / speed) * (qgg / (1j * K_SMALL)).real
    cs = st.cos_sweep
    area = float(np.sum(st.width / ac.lift_effectiveness(st.y) * 2 * st.b))   # exposed wing
    assert area == pytest.approx(ac.AREA_M2 / 2 - ac.SIDE_OF_BODY_Y_M
                                 * float(ac.chord(0.5 * ac.SIDE_OF_BODY_Y_M)), rel=0.01)
    cla = float(np.sum(st.width * 2 * st.b * 2 * np.pi * cs / np.sqrt(1 - (mach * cs) ** 2))
                ) / area
    estimate = q * area * cla * 1.0 / speed
    assert lift > 0
    assert lift == pytest.approx(estimate, rel=1e-3)


# --- the committed cases --------------------------------------------------------------------
@pytest.mark.parametrize("name", FLEXIBLE)
def test_every_flexible_case_has_a_consistent_gust_input(name: str) -> None:
    case = load_case(name)
    assert case.b_gust is not None and case.d_gust is not None
    n = case.n_modes
    assert case.b_gust.shape == (case.n_states,) and case.d_gust.shape == (case.n_outputs,)
    assert np.all(case.b_gust[:n] == 0.0)                 # no displacement input
    assert np.any(case.b_gust[n:2 * n] != 0.0) and np.any(case.b_gust[2 * n:] != 0.0)
    # d_gust is the sensors' acceleration of b_gust's structural rows: the LE sensor's row is
    # the case's mode_tip_m (wing-tip LE displacement per modal coordinate)
    assert case.d_gust[0] == pytest.approx(
        float(case.mode_tip_m @ case.b_gust[n:2 * n]) / pl.G0, rel=1e-8)
    p = case.provenance["gust"]
    assert "Theodorsen" in p["method"] and "m/s" in p["input"]
    assert len(p["A1"]) == n and len(p["E"]) == case.n_lag


# Bounds on the recorded gust-fit errors (relative errors of the force per unit gust velocity,
# gust.ERRORS; measured per case in docs/model_database.md, "Gust input"). The fit keeps the
# case's D and lag, so it is no better than the one-lag structural fit it shares them with;
# each bound sits above the worst case measured (in brackets) so that a regression shows up.
BAND_ERROR_MAX = {"lco": 0.55, "other": 0.25}  # k <= 2 k_c, where the sensed modes are:
#                     LCO cases 0.48 (lco_case5; their shock-lag correction is a delay one lag
#                     fits poorly), the baseline and damage cases 0.17 (damage_case2)
OVERALL_ERROR_MAX = 0.75      # the whole grid, to k = 2.2: apparent mass not flown (0.60)
QUASI_STEADY_MAX = 0.8        # the steady gust force (0.71, lco_case5)
A2_SHARE_MAX = 0.3            # the apparent mass left out, at k_c (0.21, baseline)


@pytest.mark.parametrize("name", FLEXIBLE)
def test_gust_fit_is_recorded_with_bounded_errors(name: str) -> None:
    p = load_case(name).provenance["gust"]
    assert p["a0_max_rel"] < 1e-12                        # a plunge has no static force
    assert 0.0 < p["band_error"] <= BAND_ERROR_MAX["lco" if name in LCO else "other"]
    assert 0.0 < p["overall_error"] <= OVERALL_ERROR_MAX
    assert len(p["per_row_error"]) == 3 and p["worst_error"] == max(p["per_row_error"])
    assert p["quasi_steady_error"] <= QUASI_STEADY_MAX
    assert 0.0 < p["a2_share_at_kc"] <= A2_SHARE_MAX


def test_rbf_case_has_no_gust_input_and_says_why() -> None:
    case = load_case("lco_rbf")
    assert case.b_gust is None and case.d_gust is None
    assert case.provenance["gust"]["supported"] is False
    assert "anti-symmetric" in case.provenance["gust"]["reason"]


def _forty_mode(name: str) -> tuple[object, object]:
    """The 40-mode model the case was reduced from (the flown structure) and its correction."""
    base = name.removesuffix("_intact")
    if base in DAMAGE:
        acft = ac.Aircraft(stores=ac.STORE_CONFIGS["clean"])
        intact, modes = aircraft_model(acft)
        if name.endswith("_intact"):
            return intact, None
        eff = dmg.hole_effect(dmg.CRITICAL_HOLES[base], acft)
        return model_for(dmg.damaged_spec(acft.spec(), eff), modes)[0], None
    cfg = ac.STORE_CONFIGS["clean" if name == "baseline" else f"lco{name[-1]}"]
    return aircraft_model(ac.Aircraft(stores=cfg))[0], ac.transonic_correction(cfg)


def quasi_steady_tip(name: str) -> tuple[float, float]:
    """(flexible, rigid-load) steady wing-tip LE deflection per m/s of upward gust of the
    40-mode model: (K - q Q(0)) xi = -q (b/V) lim Q_g(ik)/(ik), exact strip aerodynamics."""
    case = load_case(name)
    model, corr = _forty_mode(name)
    speed, rho, mach = case.flight["speed_mps"], pl.DENSITY, pl.MACH
    q = 0.5 * rho * speed**2
    n = model.n  # type: ignore[attr-defined]
    q0 = model.gaf(np.array([0.0]), mach=mach, correction=corr)[0][:n, :n].real  # type: ignore[attr-defined]
    qs = (model.gust_gaf(np.array([K_SMALL]), mach=mach,  # type: ignore[attr-defined]
                         correction=corr)[0] / (1j * K_SMALL)).real
    force = -q * (model.b_ref / speed) * qs  # type: ignore[attr-defined]
    k = model.stiffness()  # type: ignore[attr-defined]
    row = model.point_rows(ac.sensor_points())[0]  # type: ignore[attr-defined]
    return float(row @ np.linalg.solve(k - q * q0, force)), float(row @ np.linalg.solve(k, force))


# The flown (3-mode, one-lag) case against the 40-mode quasi-steady estimate. The POD basis is
# built around the critical mode, not for static loads, and the fit's quasi-steady error adds
# to that; measured ratios 0.55 ... 0.93 (docs/model.md). Bound: 0.5 ... 1.5, the right sign
# and size. Known misses, strict (a better basis shows up as a pass): the cases whose 3 POD
# coordinates hold little of the static bending shape (ratios 0.035 ... 0.38), among them
# LCO cases 4 and 5 (0.035 and 0.33): their bases hold the tip launcher's and the stores'
# pitch modes around the hump, and neither the reference POD nor reduction.basis_candidates
# ranks the static response.
STEADY_RATIO = (0.5, 1.5)
KNOWN_STATIC_MISS = {"damage_case3", "damage_case3_intact", "lco_case3", "lco_case4",
                     "lco_case5"}


def _steady_tip(name: str) -> float:
    case = load_case(name)
    assert case.b_gust is not None
    z = steady_state(case.a, case.b_gust)
    tip = float(case.mode_tip_m @ z[:case.n_modes])
    assert case.provenance["gust"]["steady_tip_m_per_m_s"][0] == pytest.approx(tip, rel=1e-6)
    return tip


@pytest.mark.parametrize("name", FLEXIBLE)
def test_steady_upward_gust_bends_the_tip_up(name: str) -> None:
    flexible, rigid_load = quasi_steady_tip(name)
    assert flexible > 0 and rigid_load > flexible            # up; the bending wash-out unloads
    assert _steady_tip(name) > 0


@pytest.mark.parametrize("name", [
    pytest.param(n, marks=pytest.mark.xfail(strict=True, reason="3 POD coordinates hold "
                                            "little of the static bending shape"))
    if n in KNOWN_STATIC_MISS else n for n in FLEXIBLE])
def test_steady_gust_deflection_is_about_the_forty_mode_quasi_steady_one(name: str) -> None:
    ratio = _steady_tip(name) / quasi_steady_tip(name)[0]
    assert STEADY_RATIO[0] <= ratio <= STEADY_RATIO[1], f"ratio {ratio:.2f}"


# --- the plant ------------------------------------------------------------------------------
def test_the_sensors_feel_the_held_gust_at_once() -> None:
    case = load_case("baseline")
    plant = PlantDynamics(case, DT, noise=False)
    assert plant.gust_supported
    y0 = plant.outputs_true()
    plant.step(np.zeros(4), gust_mps=2.0)
    after = plant.outputs_true()
    z1 = plant.z.copy()
    direct = case.d_gust * 2.0  # type: ignore[operator]
    lin = linear_plant(case)
    np.testing.assert_allclose(after, lin.c @ plant.z + direct, rtol=1e-12, atol=1e-15)
    assert np.all(y0 == 0.0) and np.all(np.abs(direct) > 0)
    plant.step(np.zeros(4))                               # the gust gone: no feedthrough
    np.testing.assert_allclose(plant.outputs_true(), lin.c @ plant.z, rtol=1e-12, atol=1e-15)
    # a case without d_gust (the older format) flies the gust without the feedthrough
    old = dataclasses.replace(case, d_gust=None)
    p2 = PlantDynamics(old, DT, noise=False)
    p2.step(np.zeros(4), gust_mps=2.0)
    np.testing.assert_allclose(p2.outputs_true(), lin.c @ p2.z, rtol=1e-12)
    np.testing.assert_allclose(p2.z, z1, rtol=1e-12)


def _predicted_rms(case: object, sigma: float, scale: float, n_sub: int) -> np.ndarray:
    """Stationary RMS of the sensors' true outputs at the samples, from the exact discrete
    model the plant flies: DrydenGust's filter (per sample) in series with the ZOH plant."""
    lin = linear_plant(case)  # type: ignore[arg-type]
    nz = lin.f.shape[0]
    g = np.zeros((nz, 1))
    g[:case.n_states, 0] = case.b_gust  # type: ignore[attr-defined]
    h = DT / n_sub
    phi, gam = zoh(lin.f, g, h)
    # n_sub sub-steps with the gust held: z+ = P z + G w over the sample
    p_s, g_s = np.eye(nz), np.zeros((nz, 1))
    for _ in range(n_sub):
        p_s, g_s = phi @ p_s, phi @ g_s + gam
    gust = DrydenGust(sigma, scale, case.flight["speed_mps"], DT,  # type: ignore[attr-defined]
                      np.random.default_rng(0))
    ad, bd, c = gust._ad, gust._bd, gust._c * gust._scale
    # joint state [z; x_d]: w_k = c x_d,k; z_{k+1} = P z_k + G w_k; x_d,k+1 = Ad x_d + Bd n
    big_a = np.block([[p_s, g_s @ c[None, :]], [np.zeros((2, nz)), ad]])
    big_b = np.concatenate([np.zeros(nz), bd])[:, None]
    cov = solve_discrete_lyapunov(big_a, big_b @ big_b.T)
    # y_k = C z_k + d_gust w_{k-1}: the output at sample k feels the gust of the period
    # before; with the state [z_k; x_d,k] and w_{k-1} correlated with both, use the lagged
    # joint state: [z_k; x_d,k-1] with z_k = P z_{k-1} + G c x_d,k-1
    lag_a = np.block([[p_s, g_s @ c[None, :]], [np.zeros((2, nz)), np.eye(2)]])
    cov_lag = lag_a @ cov @ lag_a.T        # covariance of [z_k; x_d,k-1]
    out = np.hstack([lin.c, np.outer(case.d_gust, c)])  # type: ignore[attr-defined]
    return np.sqrt(np.diag(out @ cov_lag @ out.T))


def test_a_dryden_gust_gives_the_rms_the_case_predicts() -> None:
    """Open loop on the (stable) baseline case without its friction (the
    plant is then linear): the simulated RMS of both wing-tip accelerometers in a 1.5 m/s
    Dryden gust within 8 % of the exact stationary RMS of the same discrete-time model
    (the Dryden filter in series with the plant's held-gust sub-steps and the feedthrough of
    the gust held before each sample). 200 s: the lightly damped modes make the variance
    estimate converge slowly: measured over five seeds, 0.97 ... 1.02 of the prediction)."""
    case = dataclasses.replace(load_case("baseline"), friction=())
    assert max(np.linalg.eigvals(case.a).real) < 0
    sigma, scale = 1.5, 533.4
    plant = PlantDynamics(case, DT, noise=False)
    gust = DrydenGust(sigma, scale, case.flight["speed_mps"], DT, np.random.default_rng(11))
    n = int(200 / DT)
    y = np.zeros((n, case.n_outputs))
    w = np.zeros(n)
    for k in range(n):
        y[k] = plant.outputs_true()
        w[k] = gust.step()
        plant.step(np.zeros(4), gust_mps=w[k])
    pred = _predicted_rms(case, sigma, scale, plant.n_sub)
    got = y[int(5 / DT):].std(axis=0)
    np.testing.assert_allclose(got, pred, rtol=0.08)
    # plausible: tenths of a g per m/s of gust at the wing tip, not micro-g, not tens of g
    assert 0.02 < got[0] / sigma < 2.0


# --- a rebuilt case: determinism, and the flown column against exact strip aerodynamics ------
@pytest.fixture(scope="module")
def baseline_rebuilt() -> object:
    """The baseline case rebuilt in-process (its 7-state model, fit and case; about 1 min)."""
    return db.build_lco_or_baseline(next(cd for cd in db.CASE_DEFS if cd.name == "baseline"))


def test_gust_input_build_is_deterministic(baseline_rebuilt: object) -> None:
    old = load_case("baseline")
    new = baseline_rebuilt.case  # type: ignore[attr-defined]
    np.testing.assert_allclose(new.b_gust, old.b_gust, rtol=1e-6, atol=1e-12)
    np.testing.assert_allclose(new.d_gust, old.d_gust, rtol=1e-6, atol=1e-12)
    for key in ("band_error", "quasi_steady_error", "overall_error"):
        assert new.provenance["gust"][key] == pytest.approx(old.provenance["gust"][key],
                                                            rel=1e-6)


def test_steady_gust_of_the_flown_column_matches_exact_strip_aerodynamics(
        baseline_rebuilt: object) -> None:
    """The committed case's steady gust response (z = -a^-1 b_gust: the fit's quasi-steady
    gust force through the state space, lag state included) against the static aeroelastic
    solution with the exact quasi-steady strip aerodynamics on the same 3 coordinates,
    (K - q Q(0)) xi = -q (b/V) lim Q_g(ik)/(ik). Tolerance 15 %: about twice the fit's
    recorded quasi-steady error (6.4 %); measured 0.2 %."""
    model = baseline_rebuilt.model7  # type: ignore[attr-defined]
    case = load_case("baseline")
    speed = case.flight["speed_mps"]
    q = 0.5 * pl.DENSITY * speed**2
    n = model.n
    q0 = model.gaf(np.array([0.0]), mach=pl.MACH)[0][:n, :n].real
    qs = (model.gust_gaf(np.array([K_SMALL]), mach=pl.MACH)[0] / (1j * K_SMALL)).real
    xi = np.linalg.solve(model.stiffness() - q * q0, -q * (model.b_ref / speed) * qs)
    exact = float(model.point_rows(ac.sensor_points())[0] @ xi)
    assert case.b_gust is not None
    flown = float(case.mode_tip_m @ steady_state(case.a, case.b_gust)[:n])
    assert exact > 0 and flown > 0
    assert flown == pytest.approx(exact, rel=0.15)


# --- the scenario --------------------------------------------------------------------------------
@pytest.mark.parametrize("loop", ["closed", "open"])
def test_gust_scenario_is_accepted_and_meets_its_expectations(tmp_path: Path, loop: str) -> None:
    """scenarios/faults/gust.toml over MAVLink in lockstep: closed loop (the LCO suppressed,
    the loop active through the gust, surfaces and tip within their limits, the residual
    suppressed after it) and the open-loop run (the gust rides on the LCO)."""
    scn = ROOT / "scenarios" / "faults" / "gust.toml"
    out = tmp_path / loop
    res = subprocess.run([str(ROOT / ".venv" / "bin" / "hil"), "run", str(scn), "--out",
                          str(out), *(["--open-loop"] if loop == "open" else ["--no-reference"])],
                         cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stdout + res.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["passed"], summary["expectations"]
    assert [e["kind"] for e in summary["events"] if e.get("source") == "timeline"] == [
        "gust", "gust_end"]
    ts = read_timeseries_csv(out / "timeseries.csv")
    in_gust = (ts["t"] >= 4.0) & (ts["t"] < 14.0)
    assert np.all(ts["fault.gust_mps"][~in_gust] == 0.0)
    # plausible: the wing-tip response is tenths of a g to a few g, not micro-g or tens of g
    rms = float(np.std(ts["y.tip_accel_te"][in_gust]))
    assert (0.2 < rms < 1.0) if loop == "closed" else (1.0 < rms < 5.0)
