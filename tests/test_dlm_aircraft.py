"""The F/A-18-class wing's doublet-lattice mesh study (tools/dlm_convergence_aircraft.py,
docs/model.md "The aircraft wing on DLM"): converged, and its mesh is the export's default.

The study itself (baseline and lco_case1, n x 2n boxes to 24 x 48, 40 modes, p-k at M 0.9) is
about 12 min of CPU, too long for the suite: these tests read its committed result,
docs/dlm/aircraft_convergence.json, behind a content hash (`inputs_digest`: the pipeline's
source digest, export.py, the cases' flight conditions, PanelAero's version and the study's
series; a change to any of them fails the first test until the tool is run again), and
measure two of its points again (6 x 12, both cases: the committed numbers are this code's).
About 9 s of CPU (14 s wall at a load of 8; the two 6 x 12 points are 3-4 s of it).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest

from plant_server.nastran import export as ex

ROOT = Path(__file__).resolve().parents[1]
RESULT = ROOT / "docs" / "dlm" / "aircraft_convergence.json"
RERUN = ("run `nice -n 10 .venv/bin/python tools/dlm_convergence_aircraft.py` (about 12 min "
         "of CPU) and commit docs/dlm")


@pytest.fixture(scope="module")
def tool() -> ModuleType:
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        import dlm_convergence_aircraft
    finally:
        sys.path.remove(str(ROOT / "tools"))
    return dlm_convergence_aircraft


@pytest.fixture(scope="module")
def study() -> dict[str, Any]:
    return json.loads(RESULT.read_text())


def series(study: dict[str, Any]) -> dict[str, list[dict[str, Any]]]:
    return {name: c["series"] for name, c in study["cases"].items()}


def test_the_committed_study_is_of_the_present_sources(tool: ModuleType,
                                                       study: dict[str, Any]) -> None:
    assert study["inputs_digest"] == tool.inputs_digest(), (
        f"{RESULT.name} was computed from other sources (the pipeline, export.py, the cases' "
        f"flight conditions, PanelAero or the study's series changed): {RERUN}")
    assert set(study["cases"]) == set(tool.CASES)
    for pts in series(study).values():
        assert [(p["nx"], p["ny"]) for p in pts] == [tuple(b) for b in tool.SERIES]


@pytest.mark.parametrize("name", ["baseline", "lco_case1"])
def test_its_points_are_measured_again(tool: ModuleType, study: dict[str, Any],
                                       name: str) -> None:
    """6 x 12 boxes recomputed: the committed flutter point to 1e-6 (the JSON keeps 10
    digits); a mismatch with the digest unchanged is a dependency the digest misses."""
    committed = next(p for p in study["cases"][name]["series"] if (p["nx"], p["ny"]) == (6, 12))
    now = tool.flutter_point(name, (6, 12))
    assert now["boxes"] == committed["boxes"] == 72
    assert now["speed_mps"] == pytest.approx(committed["speed_mps"], rel=1e-6)
    assert now["frequency_hz"] == pytest.approx(committed["frequency_hz"], rel=1e-6)


def test_the_aircraft_mesh_converges(study: dict[str, Any]) -> None:
    """Less than 1 % between the two finest meshes, flutter speed and frequency, both cases;
    and the flutter is the same mode on every mesh (its frequency within 5 % of the finest's:
    the other roots are at 3-4 Hz and 14-17 Hz there, docs/dlm/*_vg.png)."""
    for name, pts in series(study).items():
        a, b = pts[-2], pts[-1]
        assert b["speed_mps"] == pytest.approx(a["speed_mps"], rel=0.01), name
        assert b["frequency_hz"] == pytest.approx(a["frequency_hz"], rel=0.01), name
        for p in pts:
            assert p["frequency_hz"] == pytest.approx(b["frequency_hz"], rel=0.05), (name, p)


def test_the_export_default_is_the_chosen_mesh(tool: ModuleType, study: dict[str, Any]) -> None:
    """The study's rule (the coarsest mesh from which on every finer one is within 1 % of the
    finest, both cases) applied to its series gives export.DEFAULT_BOXES, which `hil models
    export-bdf` writes by default."""
    chosen = tool.chosen_mesh(series(study))
    assert chosen == tuple(study["chosen_mesh"]) == ex.DEFAULT_BOXES
    for pts in series(study).values():
        fine = pts[-1]["speed_mps"]
        at = [p["speed_mps"] for p in pts if (p["nx"], p["ny"]) == chosen]
        assert at and abs(at[0] / fine - 1) < tool.TOLERANCE
    deck = ex.make_deck("baseline")
    assert (deck.mesh.n_chordwise, deck.mesh.n_spanwise) == chosen
