"""`hil models build-case`: a dispersed wing from physical inputs, through the database's own
pipeline; reproduces the database, moves the flutter speed as the screening map says, refuses
bad input naming the field, and reuses its content-addressed cache."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

from hil.cli import main as hil_main
from plant_server.aeroelastic import aircraft as ac
from plant_server.aeroelastic import case_builder as cb
from plant_server.aeroelastic import dispersion as dsp
from plant_server.aeroelastic import model_check
from plant_server.case import DATA_DIR

ROOT = Path(__file__).resolve().parents[1]


def _plant_doc(doc: dict) -> dict:
    """What flies: everything but the provenance and the names."""
    return {k: v for k, v in doc.items() if k not in ("provenance", "name", "description")}


@pytest.mark.parametrize("name", ["lco_case2", "damage_case1"])
def test_build_case_reproduces_the_database_case_from_its_own_inputs(name: str) -> None:
    t0 = time.monotonic()
    case = cb.build_case(dsp.parse_inputs({"from": name}))
    took = time.monotonic() - t0
    committed = json.loads((DATA_DIR / f"{name}.json").read_text())
    diffs, worst = model_check.compare(_plant_doc(committed), _plant_doc(case.to_json()))
    assert not diffs, model_check.summary(diffs)
    assert worst <= 1.0
    assert case.provenance["build_case"]["from"] == name
    # the budget is 60 s for one case on two cores; these two take 5-10 s alone:
    # a bound at 5x that catches a build that went back to the full database search
    assert took < 60.0


def test_a_hole_moved_off_the_critical_position_moves_the_flutter_speed_as_the_screening_says(
        tmp_path: Path) -> None:
    screening = {h["hole"]: h for h in json.loads(
        (ROOT / "docs" / "screening" / "screening.json").read_text())}
    # hole05 (front spar, inner wing: the screening's ratio 0.80) and hole06 (mid-box, same
    # station: 0.98), built from damage case 1 by moving its hole there
    speeds = {}
    for key in ("hole05", "hole06"):
        h = screening[key]
        inputs = dsp.parse_inputs({"from": "damage_case1", "hole": {
            "y_in": h["y_m"] / ac.INCH, "chord_frac": h["chord_frac"]}})
        path, _ = cb.cached_build(inputs, tmp_path)
        doc = json.loads(path.read_text())
        speeds[key] = doc["provenance"]["flutter_40_modes"]["speed_mps"]
        # the screening's g-method and the build's p-k on the same pseudo-hole wing: within 3 %
        assert speeds[key] == pytest.approx(h["flutter_speed_mps"], rel=0.03)
    assert speeds["hole05"] < speeds["hole06"]


@pytest.mark.parametrize(("args", "field"), [
    (["--from", "damage_case1", "--set", "hole.y_in=20"], "hole.y_in: the centre at butt line"),
    (["--from", "damage_case1", "--set", "hole.chord_frac=1.2"], "hole.chord_frac"),
    (["--from", "lco_case2", "--mach", "1.2"], "mach: Input should be less than or equal to "
                                               "0.95 (the aerodynamics"),
    (["--from", "lco_case2", "--set", "stores.outboard.mass_kg=-100"],
     "stores.outboard.mass_kg: Input should be greater than 0"),
    (["--from", "lco_case1", "--set", "stores.inboard.mass_scale=1.1"],
     "stores.inboard: lco_case1 carries no inboard store"),
    (["--from", "lco_case2", "--set", "hole.dy_in=5"], "hole: lco_case2 is no damage case"),
    (["--from", "lco_case9"], "from: no database case 'lco_case9'"),
    (["--from", "lco_case2", "--set", "stiffnes_scale=1.1"], "stiffnes_scale: Extra inputs"),
    (["--from", "lco_case2", "--stiffness-scale", "nan"], "stiffness_scale: Input should be "
                                                          "a finite number"),
    (["--set", "mach=0.9"], "from: which database case"),
])
def test_build_case_refuses_bad_input_naming_the_field(
        args: list[str], field: str, capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    rc = hil_main(["models", "build-case", *args, "--cache", str(tmp_path)])
    err = capsys.readouterr().err
    assert rc == 2
    assert field in err
    assert not list(tmp_path.iterdir())           # nothing built, nothing cached


def test_build_case_reuses_identical_inputs_and_builds_changed_ones(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["models", "build-case", "--from", "damage_case3", "--cache", str(tmp_path),
            "--json", "--set", "surface_effectiveness.ail=0.7", "--set",
            "actuator_bandwidth_scale=0.8"]
    assert hil_main(argv) == 0
    first = json.loads(capsys.readouterr().out)
    assert hil_main(argv) == 0
    second = json.loads(capsys.readouterr().out)
    assert (first["cached"], second["cached"]) == (False, True)
    assert first["path"] == second["path"] and second["seconds"] < 2.0
    case = json.loads(Path(first["path"]).read_text())
    base = json.loads((DATA_DIR / "damage_case3.json").read_text())
    # the control path only: the aileron's column scaled, its actuator 20 % slower
    b, b0 = case["state_space"]["b_pos"], base["state_space"]["b_pos"]
    assert all(r[0] == pytest.approx(0.7 * r0[0], rel=1e-9, abs=1e-12)
               and r[1] == pytest.approx(r0[1], rel=1e-9, abs=1e-12)
               for r, r0 in zip(b, b0, strict=True))
    assert case["actuators"][0]["wn_rad_s"] == pytest.approx(
        0.8 * base["actuators"][0]["wn_rad_s"])
    assert hil_main([*argv[:-2], "--set", "actuator_bandwidth_scale=0.9"]) == 0
    third = json.loads(capsys.readouterr().out)
    assert third["cached"] is False and third["key"] != first["key"]


def test_dispersion_defaults_change_nothing() -> None:
    """Every dispersion default is exactly the database's wing (the restamp relies on it)."""
    base = ac.Aircraft(stores=ac.STORE_CONFIGS["lco2"]).spec()
    same = ac.Aircraft(stores=ac.STORE_CONFIGS["lco2"],
                       dispersion=dsp.dispersion(dsp.parse_inputs({"from": "lco_case2"}))).spec()
    for f in ("ei", "gj", "mass_per_length", "inertia_per_length", "x_cg"):
        assert (getattr(base, f) == getattr(same, f)).all()
    assert base.point_masses == same.point_masses and base.surfaces == same.surfaces


def test_stiffness_scale_moves_every_frequency_by_its_square_root() -> None:
    from plant_server.aeroelastic.structure import WingFE
    f0 = WingFE(ac.Aircraft().spec()).modes(6).freq_hz
    f1 = WingFE(ac.Aircraft(dispersion=ac.Dispersion(stiffness_scale=1.21)).spec()
                ).modes(6).freq_hz
    assert f1 == pytest.approx(1.1 * f0, rel=1e-9)
