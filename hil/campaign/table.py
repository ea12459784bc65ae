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
  final_envelope_g, max_surface_deg, peak_<surface>_deg, ctrl_case (the design case the
  controller flew at its first switch-on's first sample), refused_t_s (when the model gate
  refused the design and the wing flew open loop, latched; empty if it never did, and in a
  table flown before the column);
* block 5's result at the first switch-on (summary.json "pick"): pick_source (signature,
  unmatched, prediction; none without a database), pick_case and pick_distance (the design
  flown once the pick settled, and its weighted signature distance), nearest_case and
  nearest_distance (the design nearest the wing's signature, picked or not: how far the wing
  is from the database), runner_up_case and runner_up_distance; empty in a table flown before
  them (read_table gives None);
* run_dir: the run's own folder (report.html), relative to the campaign's --out.

Numbers are written with repr (round-trip exact); an empty cell is None. `read_table` types
them back (int, float, bool, str), so a test can query a campaign like a scenario.
"""

from __future__ import annotations

import csv
import itertools
import math
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ase_wire.names import SURFACES

PICK_COLUMNS = ("pick_source", "pick_case", "pick_distance", "nearest_case",
                "nearest_distance", "runner_up_case", "runner_up_distance")
"""Block 5's result at the first switch-on (summary.json "pick", hil.judge.pick_at_switch_on)."""
COLUMNS = (
    "run_id", "group", "scenario", "base_case", "draw", "seed",
    "status", "reason", "attempts", "wall_s",
    "case_key", "case_cached", "build_s", "not_applied",
    "open_loop_oscillates", "open_loop_peak_g", "open_loop_lco_g",
    "closed_loop_peak_g", "peak_ratio", "switch_on_t_s", "identification_time_s",
    "suppression_time_s", "final_envelope_g", "max_surface_deg",
    *(f"peak_{s}_deg" for s in SURFACES), "ctrl_case", "refused_t_s", *PICK_COLUMNS,
    "run_dir",
)
INT_COLUMNS = {"group", "draw", "seed", "attempts"}
BOOL_COLUMNS = {"case_cached", "open_loop_oscillates"}
STR_COLUMNS = {"run_id", "scenario", "base_case", "status", "reason", "case_key",
               "not_applied", "ctrl_case", "pick_source", "pick_case", "nearest_case",
               "runner_up_case", "run_dir"}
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

    def by_pick_distance(self) -> list[dict[str, Any]]:
        """`by_distance` of the runs by nearest_distance (how far each wing is from the
        database, as block 5 measured it at the first switch-on): the verdict, and for the
        wings whose open loop oscillates, suppression within budget (LCO 1.0 s, damage
        2.0 s after switch-on)."""
        recs = []
        for r in self.rows:
            osc = r.get("open_loop_oscillates")
            sup = r.get("suppression_time_s")
            recs.append({
                "distance": r.get("nearest_distance"), "source": r.get("pick_source"),
                "passed": r["status"] == "passed",
                "suppressed": (sup is not None and sup <= budget_s(r["base_case"]))
                if osc else None,
                "worse": r.get("peak_ratio") is not None and r["peak_ratio"] > 1.0,
                "suppression_s": sup})
        return by_distance(recs)


BUDGET_S = {"lco": 1.0, "damage": 2.0}
"""Suppression budgets after switch-on (DESIGN section 6)."""
DISTANCE_EDGES = (0.0, 1.0, 3.0, 10.0, 30.0, 100.0)
"""Bins of the weighted signature distance from the wing to its nearest design (rac_select's
residual: 500 per Hz, 1000 per unit of normalised mode shape): 10 is the default
select_threshold, below which block 5 picks; below 3 a wing sits about as close as the
nominal scenarios (0.8 for lco_case2) and nearer than lco_case1 and lco_case2 are to each
other (3.4); the last bin is open."""


def budget_s(base_case: str) -> float:
    return BUDGET_S["damage" if base_case.startswith("damage") else "lco"]


def median(xs: list[float]) -> float | None:
    """The median, None of nothing (a table column with no value)."""
    xs = sorted(xs)
    if not xs:
        return None
    n = len(xs)
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def by_distance(records: Iterable[Mapping[str, Any]],
                edges: tuple[float, ...] = DISTANCE_EDGES) -> list[dict[str, Any]]:
    """How the runs fare against their distance from the database: one row per bin of
    `distance` (DISTANCE_EDGES, the last open), then one for the runs without one (never
    switched on, no signature, no database, a rig failure) if any. A record is one run:
    `distance` (float or None), `source` (block 5's pick_source), `passed` (its verdict, or
    None where there is none), `suppressed` (suppressed within budget; None: not asked, e.g.
    a wing whose open loop does not oscillate), `worse` (closed-loop peak above the open
    loop's), `suppression_s`. Each row: `bin` (its label), `lo`, `hi`, `runs`, `by_source`
    (pick_source -> runs), `passed` and `judged` (runs with a verdict), `suppressed` and
    `asked`, `worse`, `median_suppression_s`."""
    recs = list(records)
    bins: list[tuple[str, float | None, float | None]] = [
        (f"{lo:g}-{hi:g}", lo, hi) for lo, hi in itertools.pairwise(edges)]
    bins.append((f">= {edges[-1]:g}", edges[-1], None))
    out = []
    for label, lo, hi in [*bins, ("none", None, None)]:
        if lo is None:
            sel = [r for r in recs if r.get("distance") is None]
            if not sel:
                continue
        else:
            sel = [r for r in recs if r.get("distance") is not None and r["distance"] >= lo
                   and (hi is None or r["distance"] < hi)]
        sources: dict[str, int] = {}
        for r in sel:
            key = str(r.get("source") or "none")
            sources[key] = sources.get(key, 0) + 1
        judged = [r for r in sel if r.get("passed") is not None]
        asked = [r for r in sel if r.get("suppressed") is not None]
        out.append({
            "bin": label, "lo": lo, "hi": hi, "runs": len(sel), "by_source": sources,
            "judged": len(judged), "passed": sum(bool(r["passed"]) for r in judged),
            "asked": len(asked), "suppressed": sum(bool(r["suppressed"]) for r in asked),
            "worse": sum(bool(r.get("worse")) for r in sel),
            "median_suppression_s": median([float(r["suppression_s"]) for r in sel
                                             if r.get("suppression_s") is not None]),
        })
    return out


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
