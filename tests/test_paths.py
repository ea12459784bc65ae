"""What travels names no machine's folders (hil/paths.py): a campaign's failure reasons, its
plan and its report write paths relative to the campaign's out folder or the repository."""

from __future__ import annotations

import sys
from pathlib import Path

from hil.campaign.runner import _child
from hil.paths import ROOT, portable, shown


def test_shown_is_relative_inside_the_repository_only(tmp_path: Path) -> None:
    assert shown(ROOT / "scenarios" / "lco_case2.toml") == "scenarios/lco_case2.toml"
    assert shown(tmp_path / "x.toml") == str(tmp_path / "x.toml")


def test_portable_writes_the_out_folder_and_the_repository_relative(tmp_path: Path) -> None:
    out = tmp_path / "camp"
    text = f"refused {out}/runs/r1/case_inputs.json; see {ROOT}/docs/model.md"
    assert portable(text, out) == "refused runs/r1/case_inputs.json; see docs/model.md"


def test_a_childs_failure_lines_come_back_without_the_machines_folders(tmp_path: Path) -> None:
    out = tmp_path / "camp"
    log = out / "runs" / "r1" / "build.log"
    rc, tail = _child([sys.executable, "-c",
                       f"import sys; print('cannot write {out}/runs/r1/x.json'); sys.exit(3)"],
                      log, 30.0, out)
    assert rc == 3
    assert tail.endswith("cannot write runs/r1/x.json") and str(tmp_path) not in tail
