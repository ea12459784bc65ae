"""pytest plugin (entry point `pytest11`): run scenarios from tests and query the result.

    def test_lco(hil_run):
        res = hil_run("scenarios/lco_case1.toml", link="mavlink")
        assert res.passed

The richer query API on plant time (within / holds_for / never / first_time) and the
background monitors are the scenario-language work; this is the fixture they build on.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest


@pytest.fixture
def hil_run(tmp_path: Path) -> Callable[..., Any]:
    from hil.run import RunOptions, run_scenario

    def _run(scenario: str | Path, **kw: Any) -> Any:
        out = kw.pop("out", None) or tmp_path / Path(scenario).stem
        opts = RunOptions(scenario_path=Path(scenario), out=Path(out), quiet=True, **kw)
        return run_scenario(opts)

    return _run
