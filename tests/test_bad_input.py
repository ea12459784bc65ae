"""Bad input is exit 2 with a message naming the file and the field, never a traceback nor a
silent wrong answer (issue 21, deliverable 5): wing and case files with NaN or infinite
numbers, `hil flutter` asked what it cannot answer, a bad controller parameter, a case file
without a controller model, relative case paths, a reused --out. (The scenario file's own
refusals are in test_events.py.)"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from plant_server.case import DATA_DIR, load_case_ref

ROOT = Path(__file__).resolve().parents[1]
HIL = [sys.executable, "-m", "hil.cli"]
BASE = (ROOT / "scenarios" / "lco_case1.toml").read_text()
GOLAND = (ROOT / "examples" / "goland.toml").read_text()


def hil(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*HIL, *args], cwd=cwd, capture_output=True, text=True, timeout=300)


def refused(res: subprocess.CompletedProcess[str], *needles: str) -> None:
    """Exit 2 (bad input), each needle in the message, no traceback."""
    assert res.returncode == 2, (res.returncode, res.stdout[-2000:], res.stderr[-2000:])
    assert "Traceback" not in res.stderr, res.stderr[-3000:]
    for needle in needles:
        assert needle in res.stderr, (needle, res.stderr[-2000:])


def case_doc(name: str = "lco_case1") -> dict:
    return json.loads((DATA_DIR / f"{name}.json").read_text())


def scenario_on(tmp_path: Path, case: str, text: str = BASE, name: str = "s.toml") -> Path:
    p = tmp_path / name
    p.write_text(text.replace('case = "lco_case1"', f'case = "{case}"', 1))
    return p


# ----------------------------------------------------------------------------- wing files

@pytest.mark.parametrize(("where", "field", "value"), [
    (("friction", 0, "a_ref"), "friction[0].a_ref", float("inf")),
    (("actuators", 0, "wn_rad_s"), "actuators[0].wn_rad_s", float("nan")),
    (("sensors", 1, "noise_std"), "sensors[1].noise_std", float("inf")),
    (("mode_tip_m", 2), "mode_tip_m[2]", float("-inf")),
    (("flight", "mach"), "flight.mach", float("nan")),
])
def test_a_case_file_with_a_non_finite_number_names_the_file_and_field(
        tmp_path: Path, where: tuple, field: str, value: float) -> None:
    doc = case_doc()
    obj = doc
    for key in where[:-1]:
        obj = obj[key]
    obj[where[-1]] = value
    f = tmp_path / "wing.json"
    f.write_text(json.dumps(doc))           # Python writes NaN / Infinity, and reads them back
    with pytest.raises(ValueError, match="is not a finite number") as exc:
        load_case_ref(str(f))
    assert str(f) in str(exc.value) and f"field '{field}'" in str(exc.value)
    # hil run: the checker refuses it before anything flies
    refused(hil("run", str(scenario_on(tmp_path, str(f))), "--link", "mavlink",
                "--out", str(tmp_path / "o")), str(f), f"field '{field}'", "finite")


def test_a_case_file_failing_its_own_checks_names_the_file(tmp_path: Path) -> None:
    doc = case_doc()
    doc["state_space"]["a"][0][0] = 1e999          # json reads it as inf
    f = tmp_path / "big.json"
    f.write_text(json.dumps(doc).replace("Infinity", "1e999"))
    with pytest.raises(ValueError, match=r"state_space\.a") as exc:
        load_case_ref(str(f))
    assert str(f) in str(exc.value)
    doc = case_doc()
    doc["mode_tip_m"] = doc["mode_tip_m"][:-1]
    f.write_text(json.dumps(doc))
    with pytest.raises(ValueError, match="mode_tip_m") as exc:
        load_case_ref(str(f))
    assert str(f) in str(exc.value)


@pytest.mark.parametrize("value", ["inf", "nan", "1e999"])
def test_a_wing_toml_with_a_non_finite_number_is_refused(tmp_path: Path, value: str) -> None:
    wing = tmp_path / "w.toml"
    wing.write_text(GOLAND.replace("mass_per_length_kg_m = 35.71",
                                   f"mass_per_length_kg_m = {value}"))
    refused(hil("flutter", str(wing)), f"{wing}:", "field 'wing.mass_per_length_kg_m'", "finite")
