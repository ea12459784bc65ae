"""Block 5's pick as the rig reports it (issue 19 item 4): which design case the controller
picked at a switch-on, how (by signature, unmatched, by prediction), and how far the wing's
signature is from it and from the nearest design, so that a campaign can show how picks
degrade with the distance from the database.

The C core's side (the pick and its distances on known wings, bit for bit on the Cortex-M
lanes) is firmware_c/tests/test_core_controller.c and target/replay.c; C against the
reference is tests/test_rac_binding.py. Here: the wire and the recording (a lockstep run over
MAVLink records the pick, summary.json has it), the summary's reading of the series, the
campaign table's columns and report, and tools/offline_campaign.py's columns.
"""

from __future__ import annotations

import csv
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from ase_wire.names import PICK_FIELDS, PICK_SOURCES
from hil.campaign.report import write_report
from hil.campaign.runner import row_from_summary
from hil.campaign.spec import RunSpec, load_campaign
from hil.campaign.table import COLUMNS, PICK_COLUMNS, TableWriter, by_distance, read_table
from hil.judge import pick_at_switch_on
from hil.pytest_plugin import RunScenario
from hil.query import MODE
from hil.timeseries import read_timeseries_csv
from plant_server.case import case_path
from rac.design import CASE_IDS
from rac.reference import Params

ROOT = Path(__file__).resolve().parents[1]
THRESHOLD = Params().select_threshold  # block 5 picks below it


def test_lockstep_run_records_the_pick(hil_run: RunScenario) -> None:
    """lco_case2 (`model = "auto"`) in lockstep over MAVLink: the nominal wing is block 5's
    pick by signature, its own design nearest at a distance of a few estimation errors, the
    runner-up lco_case1 (7 mHz away: about 3.5) farther; recorded per sample in
    timeseries.csv (the pick fields of ASE_CTRL_STATUS's extension) and, settled, in the
    summary."""
    res = hil_run(ROOT / "scenarios" / "lco_case2.toml", link="mavlink", mode="lockstep",
                  reference=False)
    pick = res.summary["pick"]
    assert pick is not None
    assert pick["source"] == "signature"
    assert pick["case"] == pick["nearest_case"] == "lco_case2"
    assert 0.0 <= pick["nearest_distance"] == pick["distance"] < THRESHOLD
    assert pick["runner_up_case"] == "lco_case1"
    assert pick["runner_up_distance"] > pick["nearest_distance"]
    on = res.first_time(MODE >= 2)
    assert on is not None and on.t <= pick["t_s"] <= on.t + 0.25  # block 5's window at most
    header = (res.out / "timeseries.csv").read_text().splitlines()[0].split(",")
    assert {f"ctrl.{n}" for n in PICK_FIELDS} <= set(header)
    ts = read_timeseries_csv(res.out / "timeseries.csv")
    src = ts["ctrl.pick_source"]
    k_on = int(np.flatnonzero(ts["ctrl.mode"] >= 2)[0])
    # none before the first switch-on, the settled pick after, with the right case
    assert np.all(src[:k_on] == PICK_SOURCES.index("none"))
    assert src[-1] == PICK_SOURCES.index("signature")
    assert ts["ctrl.nearest_case_id"][-1] == CASE_IDS["lco_case2"]
    assert ts["ctrl.case_id"][-1] == CASE_IDS["lco_case2"]


def _series(modes: list[int], sources: list[int], dist: list[float]) -> dict[str, np.ndarray]:
    n = len(modes)
    return {"t": np.arange(n) / 80.0, "ctrl.mode": np.array(modes, dtype=float),
            "ctrl.case_id": np.full(n, 12.0), "ctrl.pick_source": np.array(sources, float),
            "ctrl.pick_distance": np.array(dist), "ctrl.nearest_case_id": np.full(n, 12.0),
            "ctrl.nearest_distance": np.array(dist), "ctrl.runner_up_case_id": np.full(n, 11.0),
            "ctrl.runner_up_distance": np.full(n, 3.5)}


def test_the_summarys_pick_is_the_first_switch_ons_settled_pick() -> None:
    """The pick settles after the switch-on (block 5's window, the gate's scan) and holds to
    the next switch-on, which resets it: the summary takes the first period's last values and
    says when they were reached; a run that never switched on has none."""
    modes = [1, 1, 2, 2, 2, 3, 4, 4, 2, 2]          # on at 2, logged off at 6, on again at 8
    sources = [0, 0, 0, 2, 3, 3, 3, 3, 0, 1]         # unmatched, then by prediction
    dist = [-1, -1, -1, 12.0, 20.0, 20.0, 20.0, 20.0, -1, 1.0]
    pick = pick_at_switch_on(_series(modes, sources, dist))
    assert pick is not None
    assert pick["source"] == "prediction" and pick["case"] == "lco_case2"
    assert pick["distance"] == 20.0 and pick["t_s"] == 4 / 80.0
    assert pick["runner_up_case"] == "lco_case1" and pick["runner_up_distance"] == 3.5
    # none yet at the end of the period: no distance (-1 on the wire)
    none = pick_at_switch_on(_series([1, 2, 2], [0, 0, 0], [-1, -1, -1]))
    assert none is not None and none["source"] == "none" and none["distance"] is None
    assert pick_at_switch_on(_series([1, 1, 1], [0, 0, 0], [-1, -1, -1])) is None
    # a series recorded before the pick fields existed
    old = _series(modes, sources, dist)
    del old["ctrl.pick_source"]
    assert pick_at_switch_on(old) is None


def _spec() -> RunSpec:
    return RunSpec(run_id="g0-lco_case2-0000", group=0, scenario=str(ROOT / "scenarios" /
                   "lco_case2.toml"), scenario_name="lco_case2", base_case="lco_case2",
                   draw=0, seed=1, inputs={}, dispersed={}, not_applied=())


def test_campaign_table_has_the_pick_and_reports_by_distance(tmp_path: Path) -> None:
    """The table's pick columns come from summary.json's pick; read back typed; the report
    bins the runs by their distance from the database (an old table, without the columns,
    reports them as none)."""
    assert set(PICK_COLUMNS) <= set(COLUMNS)
    summary = {"passed": True, "expectations": [],
               "metrics": {"open_loop_lco_amplitude_g": 1.9, "open_loop_max_tip_accel_g": 2.0,
                           "max_tip_accel_g": 1.0, "suppression_time_s": 0.9},
               "pick": {"source": "signature", "case": "lco_case2", "distance": 2.5,
                        "nearest_case": "lco_case2", "nearest_distance": 2.5,
                        "runner_up_case": "lco_case1", "runner_up_distance": 5.0, "t_s": 1.0}}
    row = row_from_summary(_spec(), summary, tmp_path / "no_run")
    assert (row["pick_source"], row["pick_case"], row["nearest_distance"]) == \
        ("signature", "lco_case2", 2.5)
    far = {**summary, "passed": False,
           "metrics": {**summary["metrics"], "suppression_time_s": None},
           "pick": {**summary["pick"], "source": "unmatched", "nearest_distance": 40.0}}
    row2 = row_from_summary(_spec(), far, tmp_path / "no_run")
    assert row["refused_t_s"] is None
    refused = {**far, "metrics": {**far["metrics"], "model_refused_t_s": 1.25}}
    assert row_from_summary(_spec(), refused, tmp_path / "no_run")["refused_t_s"] == 1.25
    w = TableWriter(tmp_path / "runs.csv", list(COLUMNS))
    base = {"group": 0, "scenario": "lco_case2", "base_case": "lco_case2", "draw": 0,
            "seed": 1, "attempts": 1}
    w.append({**base, **row, "run_id": "a"})
    w.append({**base, **row2, "run_id": "b"})
    w.close()
    table = read_table(tmp_path / "runs.csv")
    assert table.rows[0]["pick_case"] == "lco_case2" and table.rows[0]["pick_distance"] == 2.5
    bins = {b["bin"]: b for b in table.by_pick_distance()}
    assert bins["1-3"]["runs"] == 1 and bins["1-3"]["suppressed"] == 1
    assert bins["1-3"]["by_source"] == {"signature": 1}
    assert bins["30-100"]["runs"] == 1 and bins["30-100"]["suppressed"] == 0
    assert bins["30-100"]["asked"] == 1 and bins["30-100"]["passed"] == 0
    page = write_report(tmp_path, table, load_campaign(ROOT / "scenarios" / "campaigns" /
                                                       "smoke.toml"))
    text = page.read_text()
    assert "Against the distance from the database" in text and "unmatched 1" in text
    old = read_table(ROOT / "docs" / "campaigns" / "dispersed_wings" / "runs.csv")
    none = by_distance([{"distance": r.get("nearest_distance")} for r in old.rows])
    assert none[-1]["bin"] == "none" and none[-1]["runs"] == len(old)


def test_offline_campaign_has_the_pick_columns(tmp_path: Path) -> None:
    """tools/offline_campaign.py on two committed design wings (the cache holding their own
    case files): each run's figures carry the pick columns, the design wing is its own
    nearest design by signature, and the summary has the table by distance."""
    cache = tmp_path / "cache"
    cache.mkdir()
    with (ROOT / "docs" / "campaigns" / "dispersed_wings" / "runs.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    picked = []
    for i, case in enumerate(("lco_case2", "damage_case1")):
        key = f"{i + 1:016x}"
        shutil.copyfile(case_path(case), cache / f"{key}.json")
        picked.append({**next(r for r in rows if r["scenario"] == case), "case_key": key})
    runs = tmp_path / "runs.csv"
    with runs.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(picked)
    out = subprocess.run([sys.executable, str(ROOT / "tools" / "offline_campaign.py"),
                          "--runs", str(runs), "--cache", str(cache), "--jobs", "1",
                          "--json", str(tmp_path / "out.json")],
                         capture_output=True, text=True, timeout=300, check=True)
    assert "by distance from the database" in out.stdout
    res = json.loads((tmp_path / "out.json").read_text())
    for r in picked:
        fig = res[r["run_id"]]
        assert set(PICK_COLUMNS) <= set(fig)
        assert fig["pick_source"] == "signature"
        assert fig["pick_case"] == fig["nearest_case"] == r["scenario"]
        assert 0.0 <= fig["nearest_distance"] == fig["pick_distance"] < THRESHOLD
        assert fig["runner_up_distance"] > fig["nearest_distance"]


@pytest.mark.parametrize("name", PICK_FIELDS)
def test_the_pick_fields_are_on_the_wire(name: str) -> None:
    """ASE_CTRL_STATUS carries every pick field as a MAVLink 2 extension (an old reader
    parses the message without them), generated from contracts/ase_hil.xml."""
    from ase_wire.generated import ase_hil_mavlink as mav

    cls = mav.MAVLink_ase_ctrl_status_message
    assert name in cls.fieldnames
    assert name in cls.fieldnames[-len(PICK_FIELDS):]  # the extensions come last
