"""The offline model pipeline: the Goland benchmark, the structure, damage and the database.

The Goland check runs through `hil flutter` and so through the very beam elements, strips and
flutter solvers that build the aircraft. The database tests read the committed cases (built by
`hil models build`) and check what the issue asks of each; one case is rebuilt to show the
build is deterministic.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from ase_wire.names import DT
from plant_server.aeroelastic import aircraft as ac
from plant_server.aeroelastic import damage as dmg
from plant_server.aeroelastic import model_check
from plant_server.aeroelastic.analysis import analyse_model, root_locus
from plant_server.aeroelastic.build import aircraft_model, model_for
from plant_server.aeroelastic.structure import WingFE
from plant_server.case import DATA_DIR, load_case
from plant_server.dynamics import PlantDynamics

ROOT = Path(__file__).resolve().parents[1]
HIL = [sys.executable, "-m", "hil.cli"]
FLEXIBLE = ["baseline", "damage_case1", "damage_case2", "damage_case3",
            "lco_case1", "lco_case2", "lco_case3", "lco_case4", "lco_case5"]
LCO = [f"lco_case{i}" for i in range(1, 6)]
DAMAGE = ["damage_case1", "damage_case2", "damage_case3"]


def hil(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*HIL, *args], cwd=ROOT, capture_output=True, text=True, timeout=900)


# --- Goland (benchmarks.md) ----------------------------------------------------------------
@pytest.mark.parametrize("method", ["pk", "g"])
def test_goland_flutter_and_frequencies(tmp_path: Path, method: str) -> None:
    wing = tmp_path / "goland.toml"
    wing.write_text((ROOT / "examples" / "goland.toml").read_text()
                    .replace('method = "pk"', f'method = "{method}"'))
    res = hil("flutter", str(wing), "--json")
    assert res.returncode == 0, res.stderr
    doc = json.loads(res.stdout)
    assert doc["density_kg_m3"] == pytest.approx(1.225)
    first = doc["flutter"][0]
    assert first["speed_mps"] == pytest.approx(137.0, rel=0.02)
    assert 2 * np.pi * first["frequency_hz"] == pytest.approx(70.0, rel=0.03)
    f = doc["natural_frequencies_hz"]
    assert f[0] == pytest.approx(7.66, rel=0.01)
    assert f[1] == pytest.approx(15.23, rel=0.01)
    speeds = [fl["speed_mps"] for fl in doc["flutter"]]
    assert speeds == sorted(speeds)


def test_goland_state_space_root_locus_agrees() -> None:
    from plant_server.aeroelastic.wingfile import load_wing, uniform_model

    wf = load_wing(ROOT / "examples" / "goland.toml")
    model, _ = uniform_model(wf.wing, 6)
    v, f, _ = root_locus(model, 1.225, np.linspace(100, 180, 81)).crossings()[0]
    assert v == pytest.approx(137.0, rel=0.02)
    assert 2 * np.pi * f == pytest.approx(70.0, rel=0.03)


def test_bad_wing_file_names_file_line_and_field(tmp_path: Path) -> None:
    wing = tmp_path / "bad.toml"
    wing.write_text((ROOT / "examples" / "goland.toml").read_text()
                    .replace("GJ_Nm2 = 9.875e5", "GJ_Nm2 = -1"))
    res = hil("flutter", str(wing))
    assert res.returncode == 2
    line = next(i for i, t in enumerate(wing.read_text().splitlines(), 1) if "GJ_Nm2" in t)
    assert f"{wing}:{line}: field 'wing.GJ_Nm2'" in res.stderr


# --- structure -------------------------------------------------------------------------------
@pytest.mark.parametrize("bc,n_rigid", [("clamped", 0), ("antisymmetric", 1), ("symmetric", 2)])
def test_boundary_conditions_give_their_rigid_body_modes(bc: str, n_rigid: int) -> None:
    fe = WingFE(ac.Aircraft(stores=ac.STORE_CONFIGS["lco1"], bc=bc).spec())
    assert np.allclose(fe.m, fe.m.T) and np.allclose(fe.k, fe.k.T)
    assert np.all(np.linalg.eigvalsh(fe.m) > 0)
    f = fe.modes(n_rigid + 3, elastic_only=False).freq_hz
    assert np.all(f[:n_rigid] < 1e-3)
    assert np.all(f[n_rigid:] > 1.0)


def test_forty_modes_are_mass_normalised() -> None:
    model, modes = aircraft_model(ac.Aircraft(stores=ac.STORE_CONFIGS["lco1"]))
    assert modes.n == 40
    np.testing.assert_allclose(model.mass(), np.eye(40), atol=1e-9)
    np.testing.assert_allclose(np.diag(model.stiffness()), modes.omega**2, rtol=1e-9)


# --- damage ----------------------------------------------------------------------------------
@pytest.mark.parametrize("case", DAMAGE)
def test_pseudo_hole_and_actual_hole_flutter_within_two_percent(case: str) -> None:
    acft = ac.Aircraft(stores=ac.STORE_CONFIGS["clean"])
    _, base_modes = aircraft_model(acft)
    spec = dmg.damaged_spec(acft.spec(), dmg.hole_effect(dmg.CRITICAL_HOLES[case], acft))
    speeds = np.linspace(40.0, 600.0, 57)
    pseudo, _ = model_for(spec, base_modes)
    actual, _ = model_for(spec)
    vp = analyse_model(pseudo, 1.225, speeds, mach=0.9, method="g").crossings()[0][0]
    va = analyse_model(actual, 1.225, speeds, mach=0.9, method="g").crossings()[0][0]
    assert vp == pytest.approx(va, rel=0.02)


def test_screening_grid_has_32_holes_over_the_wing() -> None:
    holes = dmg.screening_grid()
    assert len(holes) == 32 and len({h.name for h in holes}) == 32
    assert all(ac.SIDE_OF_BODY_Y_M < h.y_m < ac.SEMI_SPAN_M for h in holes)


def test_a_hole_outside_the_box_and_joints_changes_nothing_structural() -> None:
    far = dmg.Hole("te_tip", 5.3, 0.92)       # aft of the rear spar, outboard of the actuator
    eff = dmg.hole_effect(far, ac.Aircraft())
    assert not np.any(eff.f_ei) and not np.any(eff.f_gj) and eff.hinge_factor == 1.0


# --- the committed database -----------------------------------------------------------------
# Known misses of the 7-state reduction, measured and documented (docs/model.md, "Where it
# does not meet the report"); strict, so a fix shows up as an unexpected pass.
@pytest.mark.parametrize("name", FLEXIBLE)
def test_reduced_model_keeps_the_forty_mode_flutter(name: str) -> None:
    """Report Figure 5.1: 7 states within 2 % in speed and 3 % in frequency of 40 modes."""
    case = load_case(name)
    assert case.n_states == 7 and case.n_modes == 3 and case.n_lag == 1
    chk = case.provenance["reduction_check"]
    assert chk is not None, "no flutter crossing to compare"
    assert abs(chk["speed_error"]) <= 0.02
    assert abs(chk["frequency_error"]) <= 0.03
    errs = np.array(case.provenance["rfa"]["per_term_error"])
    assert errs.shape == (3, 7) and np.all(np.isfinite(errs))


@pytest.mark.parametrize("name", FLEXIBLE)
def test_pod_selection_keeps_the_reference_unless_it_misses_the_check(name: str) -> None:
    """The reference snapshots are flown wherever their plant meets Figure 5.1; a searched
    weighting only where it does not, and then the best of those tried (database.py)."""
    sel = load_case(name).provenance["pod_selection"]
    tried, chosen = sel["tried"], sel["chosen"]
    assert tried[0]["snapshots"] == "reference"
    costs = [t["cost"] for t in tried]
    assert chosen == int(np.argmin(costs))
    if costs[0] == 0.0:
        assert len(tried) == 1 and chosen == 0
    else:           # the reference missed: its miss is on record, the flown one is better
        assert len(tried) > 1 and costs[chosen] < costs[0]
        assert max(abs(tried[0]["speed_error"]) / 0.02,
                   abs(tried[0]["frequency_error"]) / 0.03,
                   tried[0]["spurious_growth_per_s"] / 0.01 + 1) > 1.0
    flown = tried[chosen]
    chk = load_case(name).provenance["reduction_check"]
    assert flown["speed_error"] == pytest.approx(chk["speed_error"], abs=1e-9)
    assert flown["spurious_growth_per_s"] == 0.0      # no other root grows at the flight speed


def _critical(case_name: str) -> complex:
    ev = np.linalg.eigvals(load_case(case_name).a)
    osc = ev[ev.imag > 2 * np.pi * 0.5]
    return complex(osc[np.argmax(osc.real)])


@pytest.mark.parametrize("name", LCO)
def test_lco_cases_have_a_hump_mode_unstable_at_mach_point_nine(name: str) -> None:
    case = load_case(name)
    s = _critical(name)
    assert s.real > 0, "the hump mode must be (mildly) unstable at M 0.9, sea level"
    assert -s.real / abs(s) > -0.05, "an LCO case is mildly unstable, not violent"
    assert case.flight["mach"] == pytest.approx(0.9) and case.flight["altitude_m"] == 0.0
    assert case.provenance["hump_onset_mach"] == pytest.approx(
        0.88 if name in LCO[:3] else 0.89, abs=0.015)


@pytest.mark.parametrize("name", LCO + DAMAGE)
def test_friction_limited_amplitude_is_stated_and_in_range(name: str) -> None:
    case = load_case(name)
    assert case.friction and case.lco_amplitude_g is not None
    assert 0.5 <= case.lco_amplitude_g <= 5.0 or name in DAMAGE


@pytest.mark.parametrize("name", DAMAGE)
def test_damage_cases_double_in_the_stated_time_and_twins_are_stable(name: str) -> None:
    doubling = np.log(2.0) / _critical(name).real
    assert 0.3 <= doubling <= 1.5
    assert _critical(f"{name}_intact").real < 0
    twin, dmgd = load_case(f"{name}_intact"), load_case(name)
    assert twin.n_states == dmgd.n_states
    np.testing.assert_allclose(twin.a[-1], dmgd.a[-1])     # same aerodynamic lag state


def test_damage_flutter_speeds_fall_in_the_report_order() -> None:
    base = load_case("baseline").provenance["flutter_40_modes"]["speed_mps"]
    ratios = [load_case(n).provenance["flutter_40_modes"]["speed_mps"] / base for n in DAMAGE]
    assert ratios[0] == pytest.approx(0.79, abs=0.02)
    assert ratios[1] == pytest.approx(0.68, abs=0.02)
    assert ratios[2] < ratios[1]           # case 3 is the most severe (report: 0.20; see docs)


# DESIGN section 3 targets the model does not meet (docs/model.md, "Where it does not meet the
# report"): strict xfails with the measured values, so a recalibration shows up as a pass.
REPORT_LCO_HZ = {"lco_case1": 5.6, "lco_case2": 5.6, "lco_case3": 5.6, "lco_case4": 8.8,
                 "lco_case5": 8.8}
# Cases 4-5 (8.88 and 8.79 Hz) meet it; cases 1-3 not yet.
KNOWN_LCO_HZ_MISS = {"lco_case1": 6.45, "lco_case2": 6.45, "lco_case3": 5.90}


@pytest.mark.parametrize("name", [
    pytest.param(n, marks=pytest.mark.xfail(
        strict=True, reason=f"measured {KNOWN_LCO_HZ_MISS[n]} Hz: the store estimates do not "
        "put the missile cases' hump there (docs/model.md)")) if n in KNOWN_LCO_HZ_MISS else n
    for n in LCO])
def test_lco_frequency_is_the_reports(name: str) -> None:
    """DESIGN section 3: 5.6 Hz for cases 1-3 and 8.8 Hz for cases 4-5, within 0.3 Hz."""
    f = abs(_critical(name).imag) / (2 * np.pi)
    assert abs(f - REPORT_LCO_HZ[name]) <= 0.3, f"{f:.2f} Hz"


@pytest.mark.xfail(strict=True, reason="measured 0.44: below about 0.7 % hinge stiffness a soft "
                   "aileron mode's barely unstable hump comes first (31-88 m/s; "
                   "tools/calibrate_damage.py, docs/model.md)")
def test_damage_case3_flutter_speed_ratio_is_the_reports() -> None:
    base = load_case("baseline").provenance["flutter_40_modes"]["speed_mps"]
    ratio = load_case("damage_case3").provenance["flutter_40_modes"]["speed_mps"] / base
    assert ratio == pytest.approx(0.20, rel=0.10)


def test_lco_case1_open_loop_settles_at_the_stated_amplitude() -> None:
    case = load_case("lco_case1")
    plant = PlantDynamics(case, DT, noise=False)
    eta = np.zeros(case.n_modes)
    mode = case.friction[0].mode
    eta[mode] = 0.004 / case.mode_tip_m[mode]
    plant.set_modal_state(eta, np.zeros(case.n_modes))
    tip = []
    for _ in range(int(40 / DT)):
        tip.append(abs(plant.sense()[0]))
        plant.step(np.zeros(4))
    late = max(tip[-int(4 / DT):])
    mid = max(tip[-int(8 / DT):-int(4 / DT)])
    assert case.lco_amplitude_g is not None
    assert abs(late - mid) / late < 0.03                        # steady
    assert late == pytest.approx(case.lco_amplitude_g, rel=0.15)


def test_rbf_case_couples_five_lateral_states_and_carries_the_fcs() -> None:
    case = load_case("lco_rbf")
    assert case.n_states == 12 and case.flight["n_rigid"] == 5
    assert [s.name for s in case.sensors] == ["tip_accel_le", "tip_accel_te", "fus_roll",
                                              "fus_yaw"]
    assert case.fcs_k is not None and case.fcs_stick is not None
    # The baseline FCS: a held 0.2-inch stick rolls the aircraft (roll rate, then bank), and
    # its bank-angle hold takes the bank back once the stick is released.
    plant = PlantDynamics(case, DT, noise=False)
    p_max = 0.0
    for _ in range(int(2.0 / DT)):
        plant.step(plant.fcs_step(0.2))
        p_max = max(p_max, plant.z[7 + 1])
    phi_held = plant.z[7 + 3]
    assert p_max > np.deg2rad(3.0) and phi_held > np.deg2rad(3.0)
    for _ in range(int(1.0 / DT)):
        plant.step(plant.fcs_step(0.0))
    assert plant.z[7 + 3] < 0.6 * phi_held
    # the flexible and rigid blocks are coupled both ways (report eq 7.10)
    assert np.any(np.abs(case.a[:7, 7:]) > 0) and np.any(np.abs(case.a[7:, :7]) > 0)


def test_database_build_is_deterministic(tmp_path: Path) -> None:
    """The cheapest case (about 10 s) rebuilt equals the committed one; `make check-generated`
    rebuilds a smoke set covering every builder (the POD-candidate path on damage_case2) and
    `make check-models` all of them."""
    res = hil("models", "build", "--only", "baseline", "--out", str(tmp_path))
    assert res.returncode == 0, res.stderr
    new = json.loads((tmp_path / "baseline.json").read_text())
    old = json.loads((DATA_DIR / "baseline.json").read_text())
    diffs, _ = model_check.compare(old, new)     # the committed database's own check
    assert diffs == [], model_check.summary(diffs)
    np.testing.assert_allclose(new["state_space"]["b_gust"], old["state_space"]["b_gust"],
                               rtol=1e-6, atol=1e-9)


def test_screening_rows_and_map(tmp_path: Path) -> None:
    from plant_server.aeroelastic.screening import run_screening, write_map

    holes = [dmg.screening_grid()[0], dmg.CRITICAL_HOLES["damage_case1"]]
    rows = run_screening(holes)
    assert [r["hole"] for r in rows] == ["hole01", "damage_case1"]
    assert rows[1]["ratio"] == pytest.approx(0.79, abs=0.02)
    assert all(0.0 < r["ratio"] <= 1.05 for r in rows)
    write_map(rows, tmp_path / "map.png")
    assert (tmp_path / "map.png").stat().st_size > 10_000


def test_committed_database_was_built_by_the_present_pipeline() -> None:
    """Every case records the SHA of the pipeline sources that built it: edit the pipeline,
    rebuild the database (`hil models build`) and commit both together."""
    from plant_server.aeroelastic.database import source_digest

    digest = source_digest()
    stale = [n for n in FLEXIBLE + ["lco_rbf"] + [f"{d}_intact" for d in DAMAGE]
             if load_case(n).provenance.get("source_sha256") != digest]
    assert not stale, f"built by other pipeline sources: {stale}; run 'hil models build'"
