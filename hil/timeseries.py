"""The time-series schema of a run: ``timeseries.csv`` (one row per 80 Hz sample, fixed
columns, deterministic text), ``timing.csv`` (the wall-clock columns), ``events.csv``, and
the derived signals expectations may name.

Cell format: floats are written with ``repr`` (shortest text that reads back to the
same double, so the file is exact and byte-identical for identical runs), integers as
integers, booleans as ``1``/``0``, absent or ``null`` values as an empty cell, and
non-finite floats as ``nan``/``inf``/``-inf``.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from ase_wire.names import DT, PICK_FIELDS, SENSORS, STATUS_COUNTERS, SURFACES, TIP_SENSORS
from hil import metrics

# (column, path into the sample payload)
_LAYOUT: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("t", ("t",)),
    ("k", ("k",)),
    *((f"y.{s}", ("y", s)) for s in SENSORS),
    *(
        pair
        for s in SURFACES
        for pair in ((f"u.{s}.cmd", ("u_cmd", s)), (f"u.{s}.pos", ("u_pos", s)))
    ),
    ("ctrl.mode", ("ctrl", "mode")),
    ("ctrl.id_state", ("ctrl", "id_state")),
    ("ctrl.id_error", ("ctrl", "id_error")),
    ("link.cmd_fresh", ("link", "cmd_fresh")),
)

COLUMNS: tuple[str, ...] = tuple(name for name, _ in _LAYOUT)


def lookup(sample: Mapping[str, Any], path: tuple[str, ...]) -> Any:
    node: Any = sample
    for part in path:
        if not isinstance(node, Mapping):
            return None
        node = node.get(part)
    return node


def format_cell(value: Any, column: str = "?") -> str:
    """Deterministic, exact text of one cell (see the module docs)."""
    if value is None:
        return ""
    if isinstance(value, (bool, np.bool_)):
        return "1" if value else "0"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return repr(float(value))  # shortest round-trip text; 'nan', 'inf', '-inf'
    raise ValueError(f"timeseries column {column!r}: value {value!r} is not a number")


def write_timeseries_csv(samples: Iterable[Mapping[str, Any]], path: str | Path) -> int:
    """Write one row per sample in the given order; returns the number of rows."""
    rows = 0
    with open(path, "w", newline="", encoding="ascii") as f:
        f.write(",".join(COLUMNS) + "\n")
        for sample in samples:
            cells = [format_cell(lookup(sample, p), name) for name, p in _LAYOUT]
            f.write(",".join(cells) + "\n")
            rows += 1
    return rows


def read_timeseries_csv(path: str | Path) -> dict[str, np.ndarray]:
    """Columns of a timeseries CSV, in file order.

    ``k`` is int64; every other column is float64 (empty cells are NaN, booleans 0/1,
    integer-valued columns such as ``ctrl.mode`` exact as floats).  Extra columns are
    kept, so files with more columns than :data:`COLUMNS` read too.
    """
    with open(path, newline="", encoding="ascii") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            raise ValueError(f"{path}: empty timeseries file (no header)") from None
        if "t" not in header:
            raise ValueError(f"{path}: timeseries header has no 't' column: {header}")
        table: list[list[float]] = [[] for _ in header]
        for lineno, row in enumerate(reader, start=2):
            if len(row) != len(header):
                raise ValueError(
                    f"{path}:{lineno}: {len(row)} cells, header has {len(header)} columns"
                )
            for col, cell in zip(table, row, strict=True):
                try:
                    col.append(float(cell) if cell else math.nan)
                except ValueError:
                    raise ValueError(f"{path}:{lineno}: not a number: {cell!r}") from None
    out: dict[str, np.ndarray] = {}
    for name, values in zip(header, table, strict=True):
        arr = np.asarray(values, dtype=np.float64)
        if name == "k":
            if not np.all(np.isfinite(arr)):
                raise ValueError(f"{path}: column 'k' has empty or non-finite cells")
            out[name] = arr.astype(np.int64)
        else:
            out[name] = arr
    return out


# ----------------------------------------------------------------------------- a run's files

EXTRA_LAYOUT: tuple[tuple[str, tuple[str, ...]], ...] = (
    *((f"u.{s}.rate", ("u_rate", s)) for s in SURFACES),
    *((f"u.{s}.in", ("u_in", s)) for s in SURFACES),
    *((f"ctrl.{c}", ("ctrl", c)) for c in STATUS_COUNTERS),
    ("ctrl.case_id", ("ctrl", "case_id")),
    *((f"ctrl.{c}", ("ctrl", c)) for c in PICK_FIELDS),
    ("link.sensor_sent", ("link", "sensor_sent")),
    ("link.sensor_valid", ("link", "sensor_valid")),
    ("link.rx_errors", ("link", "rx_errors")),
    ("fault.active", ("fault", "active")),
    ("fault.controller_down", ("fault", "controller_down")),
    ("fault.gust_mps", ("fault", "gust_mps")),
    ("pilot.stick_in", ("pilot", "stick_in")),
    ("ev.count", ("ev",)),
)
"""Columns appended to timeseries.csv after COLUMNS (all deterministic in lockstep): surface
rates (deg/s) and actuator inputs (controller command after the
effectiveness loss plus excitations), the controller's status counters, its case id and block
5's pick at the last switch-on (`ctrl.pick_source`, `ctrl.pick_distance`, `ctrl.nearest_case_id`,
`ctrl.nearest_distance`, `ctrl.runner_up_case_id`, `ctrl.runner_up_distance`: ase_wire.names
PICK_FIELDS; empty before the controller's first status), whether the sensor
frame went out and its validity mask, the plant side's receive errors, the number of faults
in force, the gust velocity, the roll stick, and the number of timeline events at the sample
(the events themselves: summary.json "events", events.csv)."""
TIMING_LAYOUT: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("t", ("t",)), ("k", ("k",)),
    ("ctrl.step_time_us", ("ctrl", "step_time_us")),
    ("ctrl.step_time_max_us", ("ctrl", "step_time_max_us")),
    ("ctrl.deadline_misses", ("ctrl", "deadline_misses")),
    ("link.cmd_latency_us", ("link", "cmd_latency_us")),
    ("link.wake_err_us", ("link", "wake_err_us")),
)
"""timing.csv: the wall-clock dependent columns, kept out of the deterministic series."""
DERIVED = ("tip", "tip_env")
"""Derived signals expectations can name: max(|tip LE|, |tip TE|) and its 0.25 s envelope."""


def known_columns() -> tuple[str, ...]:
    """Every column a scenario's expectations may name (recorded or derived)."""
    return (*COLUMNS, *(c for c, _ in EXTRA_LAYOUT), *(c for c, _ in TIMING_LAYOUT[2:]),
            *DERIVED)


def write_series(samples: list[dict[str, Any]], events: list[dict[str, Any]], out: Path) -> int:
    """timeseries.csv (hil.timeseries columns + EXTRA_LAYOUT), timing.csv and events.csv."""
    path = out / "timeseries.csv"
    n = write_timeseries_csv(samples, path)
    lines = path.read_text(encoding="ascii").splitlines()
    extra_head = ",".join(c for c, _ in EXTRA_LAYOUT)
    rows = [lines[0] + "," + extra_head]
    for line, smp in zip(lines[1:], samples, strict=True):
        rows.append(line + "," + ",".join(format_cell(lookup(smp, p), c)
                                          for c, p in EXTRA_LAYOUT))
    path.write_text("\n".join(rows) + "\n", encoding="ascii")
    with (out / "timing.csv").open("w", encoding="ascii") as fh:
        fh.write(",".join(c for c, _ in TIMING_LAYOUT) + "\n")
        for smp in samples:
            fh.write(",".join(format_cell(lookup(smp, p), c) for c, p in TIMING_LAYOUT)
                     + "\n")
    with (out / "events.csv").open("w", encoding="utf-8") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["t", "k", "kind", "source", "detail"])
        for ev in events:
            w.writerow([format_cell(ev.get("t")), ev.get("k", ""), ev.get("kind", ""),
                        ev.get("source", "plant"), ev.get("detail", "")])
    return n


def read_series(out: Path) -> dict[str, np.ndarray]:
    """timeseries.csv with timing.csv's columns merged in (same samples)."""
    ts = read_timeseries_csv(out / "timeseries.csv")
    tpath = out / "timing.csv"
    if tpath.is_file():
        tm = read_timeseries_csv(tpath)
        if tm["k"].shape == ts["k"].shape and np.array_equal(tm["k"], ts["k"]):
            for c, v in tm.items():
                ts.setdefault(c, v)
    return ts


def column(ts: Mapping[str, np.ndarray], name: str) -> np.ndarray:
    """A recorded column or a derived one (`tip`, `tip_env`); KeyError names the known ones."""
    if name in ts:
        return np.asarray(ts[name], dtype=float)
    if name in ("tip", "tip_env"):
        tip = np.maximum(np.abs(ts[f"y.{TIP_SENSORS[0]}"]), np.abs(ts[f"y.{TIP_SENSORS[1]}"]))
        return tip if name == "tip" else metrics.envelope(tip, DT, 0.25)
    raise KeyError(f"no column {name!r} in the time series (known: "
                   f"{', '.join([*ts, *DERIVED])})")
