"""pytest plugin (entry point `pytest11`): run scenarios from tests and query them in plant time.

    from hil.query import MODE, TIP_ENV, sig

    def test_dropout_fades_to_neutral(hil_run):
        res = hil_run("scenarios/lco_case1.toml", link="mavlink", duration=8.0,
                      events=[{"t": 4.0, "kind": "sensor_dropout", "sensor": "tip_accel_le",
                               "duration_s": 0.5}])
        drop = res.event("sensor_dropout")
        res.within(0.05, MODE == 5, after=drop)                  # faulted at once
        res.within(0.3, sig("u.ail.cmd").abs() < 1e-6, after=drop)  # faded to neutral
        res.never(TIP_ENV > 2.5)

`hil_run(scenario, **overrides)` flies the scenario in lockstep (its own ports, so tests may
run in parallel) into the test's tmp_path and returns a :class:`ScenarioResult`, a
:class:`hil.query.Record` over the recorded series with the run's summary. Overrides: ``link``,
``mode``, ``seed``, ``params`` (merged over the controller parameters), ``duration`` (s),
``events`` (appended to the timeline, validated like the file), ``open_loop``, ``reference``
(fly the open-loop reference too; default: only when an expectation needs it), ``out``,
``iface``, ``case`` (fly this plant: a database case or a case file). The background monitors
(:data:`hil.query.DEFAULT_MONITORS`: cycle time, out-of-range signals, CRC / counter / receive
errors) run on the whole record before it is returned and fail the test at the first trip with
its sample time; ``allow=("counter_errors",)`` accepts a monitor's trips (e.g. a bus-silence
test), ``monitors=`` replaces the set, and ``check_monitors=False`` only records them in
``res.trips``.

`hil_campaign(campaign, **options)` flies a campaign (`hil campaign` in its own process, on an
embedded Ray or ``address=``) into the test's tmp_path and returns a :class:`CampaignResult`:
its exit code, its folder and its table (:class:`hil.campaign.table.Table`: ``rows``,
``success_rate()``, ``made_worse()``, ``rig_failures()``, ``where(base_case=...)``), so a
campaign's verdicts gate CI as a scenario's do::

    def test_smoke_campaign(hil_campaign):
        res = hil_campaign("scenarios/campaigns/smoke.toml")
        assert not res.table.made_worse()          # never worse than the open loop
        assert res.table.where(base_case="lco_case1").success_rate() == 1.0

The can link needs SocketCAN: where the host has none, the test is skipped with the reason
(the VM lane runs the CAN tests; `hil run --link can` re-executes inside the VM by itself).
A bad scenario or override raises :class:`hil.scenario.ScenarioError`; a rig failure (a dead
or stalled process) raises :class:`hil.run.RigError`.
"""

from __future__ import annotations

import json
import subprocess
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import pytest

from hil.campaign.table import Table, read_table
from hil.query import (
    DEFAULT_MONITORS,
    ExpectationFailedError,
    Monitor,
    MonitorTrippedError,
    Record,
    Trip,
    run_monitors,
)
from hil.run import RunOptions, needs_vm, prepare_scenario, run_scenario
from hil.timeseries import read_series


class ScenarioResult(Record):
    """A flown scenario: the record (queries in plant time), its summary and its files."""

    def __init__(self, out: Path, summary: Mapping[str, Any], series: Mapping[str, np.ndarray],
                 events: Sequence[Mapping[str, Any]],
                 reference: Mapping[str, np.ndarray] | None = None,
                 name: str | None = None) -> None:
        super().__init__(series, events, name or str(summary.get("scenario", "run")))
        self.out = out
        self.summary = dict(summary)
        self.reference = (Record(reference, (), f"{self.name} (open-loop reference)")
                          if reference is not None else None)
        self.trips: list[Trip] = []

    @property
    def passed(self) -> bool:
        """Every expectation of the scenario file held."""
        return bool(self.summary.get("passed"))

    @property
    def series(self) -> dict[str, np.ndarray]:
        """The recorded columns (as RunResult.series: timeseries.csv + timing.csv)."""
        return self.columns

    @property
    def metrics(self) -> dict[str, float]:
        return dict(self.summary.get("metrics", {}))

    @property
    def expectations(self) -> list[dict[str, Any]]:
        return list(self.summary.get("expectations", []))

    @property
    def report(self) -> Path:
        return self.out / "report.html"

    def assert_expectations(self) -> None:
        """Fail listing every expectation of the scenario file that did not hold."""
        bad = [e for e in self.expectations if not e.get("passed")]
        if bad:
            lines = "; ".join(f"{e['name']}: limit {e['limit']}, measured {e['measured']}"
                              + (f" ({e['note']})" if e.get("note") else "") for e in bad)
            raise ExpectationFailedError(f"{self.name}: {len(bad)} of "
                                         f"{len(self.expectations)} expectations failed: "
                                         f"{lines} (report: {self.report})")

    def check_monitors(self, monitors: Sequence[Monitor] = DEFAULT_MONITORS,
                       allow: Sequence[str] = ()) -> None:
        """Run the monitors; raise MonitorTrippedError on the first trip (all listed)."""
        self.trips = run_monitors(self, monitors, allow)
        if self.trips:
            more = "" if len(self.trips) == 1 else " (also: " + "; ".join(
                str(t) for t in self.trips[1:]) + ")"
            raise MonitorTrippedError(f"{self.name}: {self.trips[0]}{more}")


def load_run(out: Path) -> ScenarioResult:
    """A ScenarioResult from a run directory written by `hil run` (summary, series, events)."""
    out = Path(out)
    summary = json.loads((out / "summary.json").read_text())
    ref = read_series(out / "open_loop") if (out / "open_loop" / "timeseries.csv").is_file() \
        else None
    return ScenarioResult(out, summary, read_series(out), summary.get("events", []), ref)


class RunScenario(Protocol):
    def __call__(self, scenario: str | Path, *, link: str | None = ...,
                 mode: str | None = ..., seed: int | None = ...,
                 params: Mapping[str, float] | None = ..., duration: float | None = ...,
                 events: Sequence[Mapping[str, Any]] | None = ..., open_loop: bool = ...,
                 reference: bool | None = ..., out: Path | None = ..., iface: str = ...,
                 monitors: Sequence[Monitor] = ..., allow: Sequence[str] = ...,
                 check_monitors: bool = ...,
                 case: str | Path | None = ...) -> ScenarioResult: ...


def _resolve(scenario: str | Path, root: Path) -> Path:
    p = Path(scenario)
    if not p.is_absolute() and not p.exists() and (root / p).exists():
        return root / p
    return p


@pytest.fixture
def hil_run(request: pytest.FixtureRequest, tmp_path: Path) -> RunScenario:
    counter = {"n": 0}

    def _run(scenario: str | Path, *, link: str | None = None, mode: str | None = None,
             seed: int | None = None, params: Mapping[str, float] | None = None,
             duration: float | None = None,
             events: Sequence[Mapping[str, Any]] | None = None, open_loop: bool = False,
             reference: bool | None = None, out: Path | None = None, iface: str = "vcan0",
             monitors: Sequence[Monitor] = DEFAULT_MONITORS, allow: Sequence[str] = (),
             check_monitors: bool = True, case: str | Path | None = None) -> ScenarioResult:
        path = _resolve(scenario, Path(request.config.rootpath))
        counter["n"] += 1
        target = Path(out) if out is not None else tmp_path / f"{path.stem}-{counter['n']}"
        opts = RunOptions(scenario_path=path, link=link, mode=mode, open_loop=open_loop,
                          seed=seed, out=target, reference=False, iface=iface, quiet=True,
                          duration_s=duration, params=params, events=events,
                          case=None if case is None else str(case))
        scn = prepare_scenario(opts)
        if needs_vm(opts.link or scn.scenario.link):
            pytest.skip(f"{path.name}: the can link needs SocketCAN and this host has no vcan "
                        "(run it in the VM lane, or pass link='mavlink')")
        if reference is None:
            reference = not open_loop and any(e.kind == "rigid_body_match"
                                              and e.reference == "open_loop"
                                              for e in scn.expect)
        opts.reference = bool(reference)
        res = run_scenario(opts)
        result = ScenarioResult(res.out, res.summary, res.series, res.events, res.reference)
        if check_monitors:
            result.check_monitors(monitors, allow)
        else:
            result.trips = run_monitors(result, monitors, allow)
        return result

    return _run


@dataclass
class CampaignResult:
    """A flown campaign: `hil campaign`'s exit code and output, its folder, its table."""

    returncode: int
    out: Path
    table: Table
    output: str

    @property
    def report(self) -> Path:
        return self.out / "report.html"


class RunCampaign(Protocol):
    def __call__(self, campaign: str | Path, *, out: Path | None = ...,
                 address: str | None = ..., workers: int | None = ..., cache: Path | None = ...,
                 resume: bool = ..., node_ip: str | None = ..., timeout_s: float = ...
                 ) -> CampaignResult: ...


def fly_campaign(campaign: Path, out: Path, *, address: str | None = None,
                 workers: int | None = None, cache: Path | None = None, resume: bool = False,
                 node_ip: str | None = None, timeout_s: float = 1800.0,
                 cwd: Path | None = None) -> CampaignResult:
    """`hil campaign CAMPAIGN --out OUT ...` in its own process (Ray stays out of pytest's)."""
    cmd = [sys.executable, "-m", "hil.cli", "campaign", str(campaign), "--out", str(out)]
    for flag, val in (("--address", address), ("--workers", workers), ("--cache", cache),
                      ("--node-ip", node_ip)):
        if val is not None:
            cmd += [flag, str(val)]
    if resume:
        cmd.append("--resume")
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s, cwd=cwd,
                       check=False)
    table_path = out / "runs.csv"
    table = read_table(table_path) if table_path.is_file() else Table([])
    return CampaignResult(p.returncode, out, table, p.stdout + p.stderr)


@pytest.fixture
def hil_campaign(request: pytest.FixtureRequest, tmp_path: Path) -> RunCampaign:
    def _run(campaign: str | Path, *, out: Path | None = None, address: str | None = None,
             workers: int | None = None, cache: Path | None = None, resume: bool = False,
             node_ip: str | None = None, timeout_s: float = 1800.0) -> CampaignResult:
        root = Path(request.config.rootpath)
        path = _resolve(campaign, root)
        target = Path(out) if out is not None else tmp_path / f"campaign-{path.stem}"
        return fly_campaign(path, target, address=address, workers=workers, cache=cache,
                            resume=resume, node_ip=node_ip, timeout_s=timeout_s, cwd=root)

    return _run


__all__ = ["CampaignResult", "RunCampaign", "RunScenario", "ScenarioResult", "fly_campaign",
           "hil_campaign", "hil_run", "load_run"]
