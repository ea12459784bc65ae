"""The campaign's table, runs.csv: one row per run, appended as runs finish.

Columns (COLUMNS, then one `d.<name>` per dispersion in the campaign's order):
* run_id, group, scenario, base_case, draw, seed: which run;
* status: passed | failed (an expectation not met) | rig_failure (the run could not fly:
  a crash, a hang past the timeout, a case that would not build; after its retries);
  reason: the failed expectations, or the rig failure's message; attempts; wall_s;
* case_key, case_cached, build_s: the dispersed wing's content address, whether the cache
  had it, and its build time;
* the open loop: open_loop_oscillates (its LCO amplitude reached the scenario's open-loop
  expectation's low bound, or 0.3 g without one), open_loop_peak_g, open_loop_lco_g;
* the closed loop: closed_loop_peak_g, peak_ratio (closed / open peak: above 1 the loop made
  the wing worse), switch_on_t_s, identification_time_s, suppression_time_s,
  final_envelope_g, max_surface_deg, peak_<surface>_deg, ctrl_case (block 5's pick);
* run_dir: the run's own folder (report.html), relative to the campaign's --out.

Numbers are written with repr (round-trip exact); an empty cell is None. `read_table` types
them back (int, float, bool, str), so a test can query a campaign like a scenario.
"""

from __future__ import annotations

import csv
import math
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ase_wire.names import SURFACES

COLUMNS = (
    "run_id", "group", "scenario", "base_case", "draw", "seed",
    "status", "reason", "attempts", "wall_s",
    "case_key", "case_cached", "build_s", "not_applied",
    "open_loop_oscillates", "open_loop_peak_g", "open_loop_lco_g",
    "closed_loop_peak_g", "peak_ratio", "switch_on_t_s", "identification_time_s",
    "suppression_time_s", "final_envelope_g", "max_surface_deg",
    *(f"peak_{s}_deg" for s in SURFACES), "ctrl_case", "run_dir",
)
INT_COLUMNS = {"group", "draw", "seed", "attempts"}
BOOL_COLUMNS = {"case_cached", "open_loop_oscillates"}
STR_COLUMNS = {"run_id", "scenario", "base_case", "status", "reason", "case_key",
               "not_applied", "ctrl_case", "run_dir"}
STATUSES = ("passed", "failed", "rig_failure")


def columns(dispersion_names: Iterable[str]) -> list[str]:
    extra: list[str] = []
    for n in dispersion_names:
        for c in (["d.hole.dy_in", "d.hole.dx_in"] if n == "hole.offset_in" else [f"d.{n}"]):
            if c not in extra:
                extra.append(c)
    return [*COLUMNS, *extra]


def _cell(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else str(v)
    return str(v)


class TableWriter:
    """Appends rows to runs.csv (header written once); each row is flushed and synced, so a
    campaign that dies keeps every finished run (and --resume skips them)."""

    def __init__(self, path: Path, cols: list[str]) -> None:
        self.path = path
        self.cols = cols
        new = not path.is_file() or path.stat().st_size == 0
        if not new:
            with path.open(newline="", encoding="utf-8") as fh:
                header = next(csv.reader(fh), [])
            if header != cols:
                raise ValueError(f"{path}: its columns are not this campaign's (another "
                                 "campaign file, or its dispersions changed): use another --out")
        self._fh = path.open("a", newline="", encoding="utf-8")
        self._w = csv.writer(self._fh)
        if new:
            self._w.writerow(cols)
            self._fh.flush()

    def append(self, row: Mapping[str, Any]) -> None:
        self._w.writerow([_cell(row.get(c)) for c in self.cols])
        self._fh.flush()
        os.fsync(self._fh.fileno())

    def close(self) -> None:
        self._fh.close()


def _typed(col: str, text: str) -> Any:
    if text == "":
        return None
    if col in STR_COLUMNS:
        return text
    if col in BOOL_COLUMNS:
        return text == "true"
    if col in INT_COLUMNS:
        return int(text)
    return float(text)


@dataclass
class Table:
    """A campaign's rows, typed; the queries a test (or the report) asks first."""

    rows: list[dict[str, Any]]

    def __len__(self) -> int:
        return len(self.rows)

    def where(self, **eq: Any) -> Table:
        return Table([r for r in self.rows if all(r.get(k) == v for k, v in eq.items())])

    def success_rate(self) -> float:
        return sum(r["status"] == "passed" for r in self.rows) / len(self.rows) if self.rows \
            else float("nan")

    def made_worse(self, tolerance: float = 1.0) -> list[dict[str, Any]]:
        """Runs whose closed-loop peak exceeds the open loop's (peak_ratio > tolerance)."""
        return [r for r in self.rows
                if r.get("peak_ratio") is not None and r["peak_ratio"] > tolerance]

    def rig_failures(self) -> list[dict[str, Any]]:
        return [r for r in self.rows if r["status"] == "rig_failure"]

    def column(self, name: str) -> list[Any]:
        return [r.get(name) for r in self.rows]


def read_table(path: Path) -> Table:
    """runs.csv typed back; for a run flown twice (a resumed campaign never does, but a file
    edited by hand may) the last row counts."""
    with path.open(newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        by_id: dict[str, dict[str, Any]] = {}
        for raw in reader:
            row = {k: _typed(k, v or "") for k, v in raw.items() if k is not None}
            by_id[str(row["run_id"])] = row
    return Table(list(by_id.values()))
