"""`hil models build --check`'s comparison (plant_server/aeroelastic/model_check.py), on
the committed database.

CI runs the check itself on a full rebuild (`make check-generated`); these hold the comparison
to what it must catch and what it must let through, on real case documents."""

from __future__ import annotations

import copy
import json
import subprocess
from pathlib import Path
from typing import Any

import pytest

from plant_server.aeroelastic import model_check
from plant_server.case import DATA_DIR

HIL = Path(__file__).resolve().parents[1] / ".venv" / "bin" / "hil"


def _doc(name: str) -> dict[str, Any]:
    return json.loads((DATA_DIR / f"{name}.json").read_text())


@pytest.fixture(scope="module")
def lco1() -> dict[str, Any]:
    return _doc("lco_case1")


def test_a_case_is_its_own_fresh_build(lco1: dict[str, Any]) -> None:
    assert model_check.compare(lco1, copy.deepcopy(lco1)) == ([], 0.0)


def _largest(a: list[list[float]]) -> tuple[int, int]:
    return max(((i, j) for i, row in enumerate(a) for j in range(len(row))),
               key=lambda ij: abs(a[ij[0]][ij[1]]))


def test_last_digit_rounding_passes_and_is_reported(lco1: dict[str, Any]) -> None:
    """What another machine's BLAS does (1e-9 to 1e-8 relative, measured) is not stale, and
    the largest such difference is reported, as a fraction of its tolerance."""
    fresh = copy.deepcopy(lco1)
    i, j = _largest(fresh["state_space"]["a"])
    fresh["state_space"]["a"][i][j] *= 1 + 3e-9
    diffs, worst = model_check.compare(lco1, fresh)
    assert diffs == []
    # 3e-9 of the entry against a tolerance of 1e-6 of it plus 1e-7 of the largest (itself)
    assert worst == pytest.approx(3e-9 / 1.1e-6, rel=0.01)


def test_a_zero_up_to_rounding_in_a_large_matrix_is_zero(lco1: dict[str, Any]) -> None:
    fresh = copy.deepcopy(lco1)
    a = fresh["state_space"]["a"]
    assert a[0][0] == 0.0
    a[0][0] = 1e-8 * max(abs(v) for row in a for v in row)
    assert model_check.compare(lco1, fresh)[0] == []


def test_the_rbf_cases_zero_by_physics_entries_are_noise() -> None:
    """lco_rbf's flexible rows of the bank-angle column, as one machine built them (-1.4e-4,
    -1.3e-4, -9.2e-5) and another (exactly 0): the same model."""
    committed = _doc("lco_rbf")
    fresh = copy.deepcopy(committed)
    for row in (3, 4, 5):
        fresh["state_space"]["a"][row][10] = 0.0
    assert model_check.compare(committed, fresh)[0] == []


def test_a_changed_number_is_found_where_it_is(lco1: dict[str, Any]) -> None:
    """1e-5 of the largest entry, and 5 % of a coupling term 5e-6 of it, are a change."""
    fresh = copy.deepcopy(lco1)
    a = fresh["state_space"]["a"]
    i, j = _largest(a)
    a[i][j] *= 1 + 1e-5
    diffs, _ = model_check.compare(lco1, fresh)
    assert [d.path for d in diffs] == [f"state_space.a[{i}][{j}]"]
    assert diffs[0].relative == pytest.approx(1e-5, rel=0.01)
    assert f"state_space.a[{i}][{j}]" in str(diffs[0])
    small = copy.deepcopy(lco1)
    b = small["state_space"]["a"]
    # a coupling term 5e-6 of the largest: small, but above the floor's 1e-7 by far
    assert 2e-6 * abs(b[i][j]) < abs(b[3][4]) < 1e-5 * abs(b[i][j])
    b[3][4] *= 1.05
    assert [d.path for d in model_check.compare(lco1, small)[0]] == ["state_space.a[3][4]"]


def test_structure_and_text_are_compared_exactly(lco1: dict[str, Any]) -> None:
    digest = copy.deepcopy(lco1)
    digest["provenance"]["source_sha256"] = "0" * 16
    missing = copy.deepcopy(lco1)
    del missing["state_space"]["c"]
    shorter = copy.deepcopy(lco1)
    shorter["state_space"]["a"] = shorter["state_space"]["a"][:-1]
    retyped = copy.deepcopy(lco1)
    retyped["state_space"]["a"][0] = "0"
    count = copy.deepcopy(lco1)
    count["n_modes"] = float(count["n_modes"])      # 3.0: the same value, not the same field
    for fresh, what, path in ((digest, "value", "provenance.source_sha256"),
                              (missing, "keys", "state_space"),
                              (shorter, "length", "state_space.a"),
                              (retyped, "type", "state_space.a[0]"),
                              (count, "type", "n_modes")):
        diffs, _ = model_check.compare(lco1, fresh)
        assert [(d.what, d.path) for d in diffs] == [(what, path)]


def test_another_case_is_not_the_same_model(lco1: dict[str, Any]) -> None:
    """Two real models one store apart (lco_case2 adds an inboard MK-84) differ all over."""
    diffs, _ = model_check.compare(lco1, _doc("lco_case2"))
    assert len(diffs) > 50
    assert any(d.path.startswith("state_space.a") for d in diffs)


def test_a_small_relative_error_is_compared_absolutely(lco1: dict[str, Any]) -> None:
    """speed_error = v7 / v40 - 1 (8.1e-5 on lco_case1): another machine's rounding of v7
    (1e-9 relative) moves it by 1e-9 absolutely, 1.2e-5 of itself. That is not stale; a
    change of the reduction (1e-6 absolute, 1 % of itself) is."""
    check = lco1["provenance"]["reduction_check"]
    assert 1e-5 < check["speed_error"] < 1e-3
    rounded = copy.deepcopy(lco1)
    rounded["provenance"]["reduction_check"]["speed_error"] += 1e-9 * (1 + check["speed_error"])
    assert model_check.compare(lco1, rounded)[0] == []
    changed = copy.deepcopy(lco1)
    changed["provenance"]["reduction_check"]["speed_error"] += 1e-6
    assert [d.path for d in model_check.compare(lco1, changed)[0]] == \
        ["provenance.reduction_check.speed_error"]


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf")])
def test_a_number_that_is_not_finite_is_equal_only_to_itself(lco1: dict[str, Any],
                                                             bad: float) -> None:
    fresh = copy.deepcopy(lco1)
    fresh["state_space"]["a"][3][4] = bad
    diffs, _ = model_check.compare(lco1, fresh)
    assert [d.path for d in diffs] == ["state_space.a[3][4]"]
    assert model_check.compare(fresh, copy.deepcopy(fresh))[0] == []


def test_screen_check_refuses_a_missing_or_broken_file_at_once(tmp_path: Path) -> None:
    """`hil screen --check DIR` reads DIR/screening.json before the minute of flutter runs:
    a missing or broken file is bad input (exit 2), said in one line."""
    # 20 s: a start of the command and the read, not the screening's minute of analyses
    missing = subprocess.run([str(HIL), "screen", "--check", str(tmp_path)],
                             capture_output=True, text=True, timeout=20)
    (tmp_path / "screening.json").write_text("{not json")
    broken = subprocess.run([str(HIL), "screen", "--check", str(tmp_path)],
                            capture_output=True, text=True, timeout=20)
    for res in (missing, broken):
        assert res.returncode == 2, res.stderr
        assert "screening.json" in res.stderr and "Traceback" not in res.stderr


def test_models_check_refuses_a_broken_committed_case_before_building(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
        ) -> None:
    """A committed case that is not JSON (a merge left its markers in it) is bad input, said
    at once: the check reads the committed database before its minutes of building."""
    import plant_server.aeroelastic.database as database
    import plant_server.case as case
    from plant_server.aeroelastic.cli import models as models_cli

    (tmp_path / "lco_case1.json").write_text("<<<<<<< HEAD\n{")
    monkeypatch.setattr(case, "DATA_DIR", tmp_path)

    def no_build(*args: object, **kwargs: object) -> None:
        raise AssertionError("built before the committed database was read")

    monkeypatch.setattr(database, "build_all", no_build)
    assert models_cli.check_database(None) == 2
    err = capsys.readouterr().err
    assert "lco_case1.json" in err


@pytest.mark.parametrize("only, says", [("lco_case9", "no case 'lco_case9'"),
                                        ("damage_case2_intact", "built with damage_case2")])
def test_models_build_refuses_a_case_it_cannot_build(only: str, says: str) -> None:
    res = subprocess.run([str(HIL), "models", "build", "--only", only, "--check"],
                         capture_output=True, text=True, timeout=20)
    assert res.returncode == 2 and says in res.stderr, res.stderr


def _fake_database(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, names: list[str],
                   digest: str) -> Path:
    """A committed database of `names` (copies of the real cases) with the given digest."""
    import re

    import plant_server.case as case

    data = tmp_path / "models"
    data.mkdir()
    for n in names:
        text = (case.DATA_DIR / f"{n}.json").read_text()
        (data / f"{n}.json").write_text(
            re.sub(r'"source_sha256": "[0-9a-f]{16}"', f'"source_sha256": "{digest}"', text))
    monkeypatch.setattr(case, "DATA_DIR", data)
    return data


def test_models_check_finds_a_stale_digest_without_building(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
        ) -> None:
    import plant_server.aeroelastic.database as database
    from plant_server.aeroelastic.cli import models as models_cli

    _fake_database(tmp_path, monkeypatch, ["lco_case1"], "0123456789abcdef")

    def no_build(*args: object, **kwargs: object) -> None:
        raise AssertionError("built although a digest was already stale")

    monkeypatch.setattr(database, "build_all", no_build)
    assert models_cli.check_database(["lco_case1"]) == 1
    assert "lco_case1 were built by other pipeline sources" in capsys.readouterr().err


def _fake_build(names: list[str], change: str | None) -> object:
    """build_all writing the committed cases again (the present digest), `change` altered."""
    import plant_server.case as case
    from plant_server.aeroelastic.pipeline import source_digest

    def build_all(out: Path, only: list[str] | None = None) -> list[object]:
        built = []
        for n in names:
            doc = json.loads((case.DATA_DIR / f"{n}.json").read_text())
            doc["provenance"]["source_sha256"] = source_digest()
            if n == change:
                doc["lco_amplitude_g"] *= 1.01           # 1 %: far beyond the tolerance
            (out / f"{n}.json").write_text(json.dumps(doc))
            built.append(type("Built", (), {"name": n})())
        return built

    return build_all


@pytest.mark.parametrize("moved", [None, "lco_case2"])
def test_restamp_writes_only_the_digest_and_only_when_nothing_moved(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, moved: str | None) -> None:
    import plant_server.aeroelastic.database as database
    from plant_server.aeroelastic.cli import models as models_cli
    from plant_server.aeroelastic.pipeline import source_digest

    names = ["lco_case1", "lco_case2"]
    data = _fake_database(tmp_path, monkeypatch, names, "0123456789abcdef")
    before = {n: (data / f"{n}.json").read_text() for n in names}
    monkeypatch.setattr(database, "build_all", _fake_build(names, moved))
    rc = models_cli.restamp_database()
    after = {n: (data / f"{n}.json").read_text() for n in names}
    if moved is None:
        assert rc == 0
        for n in names:   # byte for byte the same but the digest
            assert after[n] == before[n].replace("0123456789abcdef", source_digest())
    else:
        assert rc == 1 and after == before
