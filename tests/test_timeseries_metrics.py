"""timeseries.csv writing/reading and the metric definitions."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ase_wire.names import DT
from hil.metrics import (
    doubling_time,
    envelope,
    first_time,
    lco_sustained,
    suppression_time,
    window_samples,
)
from hil.timeseries import COLUMNS, format_cell, read_timeseries_csv, write_timeseries_csv

EXPECTED_COLUMNS = (
    "t,k,y.tip_accel_le,y.tip_accel_te,y.fus_roll,y.fus_yaw,u.ail.cmd,u.ail.pos,u.tef.cmd,"
    "u.tef.pos,u.ilef.cmd,u.ilef.pos,u.olef.cmd,u.olef.pos,ctrl.mode,ctrl.id_state,ctrl.id_error,"
    "link.cmd_fresh"
)


def sample(k: int, x: float = 0.1) -> dict[str, Any]:
    return {
        "k": k,
        "t": k * DT,
        "y": {"tip_accel_le": x, "tip_accel_te": -x / 3, "fus_roll": 1e-9, "fus_yaw": 123456.789},
        "u_cmd": {"ail": 1.5, "tef": -0.2, "ilef": 0.0, "olef": 2.0 / 3.0},
        "u_pos": {"ail": 1.4, "tef": -0.1, "ilef": 0.0, "olef": 0.6},
        "ctrl": {"mode": 2, "id_state": 1, "case_id": 4, "id_error": 0.031},
        "link": {"cmd_fresh": k % 2 == 0},
    }


# ------------------------------------------------------------------ timeseries


def test_columns_are_the_contract() -> None:
    assert ",".join(COLUMNS) == EXPECTED_COLUMNS


def test_csv_roundtrip_is_exact(tmp_path: Path) -> None:
    samples = [sample(k, math.sin(k * 0.37) * 3.3) for k in range(200)]
    path = tmp_path / "ts.csv"
    assert write_timeseries_csv(samples, path) == 200
    assert path.read_text().splitlines()[0] == EXPECTED_COLUMNS
    cols = read_timeseries_csv(path)
    assert list(cols) == list(COLUMNS)
    assert cols["k"].dtype == np.int64 and list(cols["k"]) == list(range(200))
    assert all(cols[c].shape == (200,) for c in COLUMNS)
    assert np.array_equal(cols["y.tip_accel_le"], [s["y"]["tip_accel_le"] for s in samples])
    assert np.array_equal(cols["t"], [k * DT for k in range(200)])
    assert cols["u.olef.cmd"][0] == 2.0 / 3.0
    assert list(cols["link.cmd_fresh"][:4]) == [1.0, 0.0, 1.0, 0.0]
    assert np.all(cols["ctrl.mode"] == 2)


def test_csv_missing_and_nonfinite_values(tmp_path: Path) -> None:
    s0 = sample(0)
    s0["y"]["tip_accel_le"] = None
    s0["y"]["tip_accel_te"] = float("nan")
    s0["y"]["fus_roll"] = float("-inf")
    del s0["link"]
    path = tmp_path / "ts.csv"
    write_timeseries_csv([s0], path)
    line = path.read_text().splitlines()[1].split(",")
    assert line[2:5] == ["", "nan", "-inf"] and line[-1] == ""
    cols = read_timeseries_csv(path)
    assert math.isnan(cols["y.tip_accel_le"][0]) and math.isnan(cols["link.cmd_fresh"][0])
    assert cols["y.fus_roll"][0] == -math.inf


def test_csv_rejects_non_numbers(tmp_path: Path) -> None:
    s0 = sample(0)
    s0["ctrl"]["mode"] = "ENGAGED"
    with pytest.raises(ValueError, match=r"ctrl\.mode"):
        write_timeseries_csv([s0], tmp_path / "ts.csv")
    bad = tmp_path / "bad.csv"
    bad.write_text("t,k\n0.0,0\n0.1\n")
    with pytest.raises(ValueError, match=r"bad\.csv:3"):
        read_timeseries_csv(bad)


@settings(max_examples=60, deadline=None)
@given(st.floats(allow_nan=False))
def test_float_cells_read_back_exactly(x: float) -> None:
    assert float(format_cell(x)) == x


# ------------------------------------------------------------------ envelope

signals = st.lists(st.floats(-1e6, 1e6, allow_nan=False), min_size=1, max_size=300)


@settings(max_examples=80, deadline=None)
@given(signals, st.floats(0.001, 2.0))
def test_envelope_bounds_the_signal(x: list[float], window_s: float) -> None:
    env = envelope(x, DT, window_s)
    assert np.all(env >= np.abs(x))


@settings(max_examples=80, deadline=None)
@given(signals, st.floats(0.001, 2.0), st.floats(0.001, 2.0))
def test_envelope_monotone_in_window(x: list[float], w1: float, w2: float) -> None:
    lo, hi = sorted((w1, w2))
    assert np.all(envelope(x, DT, hi) >= envelope(x, DT, lo))


@settings(max_examples=80, deadline=None)
@given(signals, st.floats(0.001, 2.0))
def test_envelope_is_trailing_window_max(x: list[float], window_s: float) -> None:
    n = window_samples(DT, window_s)
    a = np.abs(np.asarray(x))
    brute = [a[max(0, i - n + 1) : i + 1].max() for i in range(a.size)]
    assert np.array_equal(envelope(x, DT, window_s), brute)


def test_envelope_of_steady_sine_is_its_amplitude() -> None:
    t = np.arange(0, 5, DT)
    env = envelope(2.0 * np.sin(2 * np.pi * 5.6 * t + 0.3), DT)
    assert np.all(env[20:] <= 2.0) and np.all(env[20:] > 1.9)


def test_envelope_nan_poisons_one_window_and_inputs_checked() -> None:
    x = np.ones(100)
    x[10] = np.nan
    env = envelope(x, DT, 0.25)  # 20 samples
    assert np.all(np.isnan(env[10:30])) and np.all(env[30:] == 1.0)
    with pytest.raises(ValueError):
        envelope(x, 0.0)
    with pytest.raises(ValueError):
        envelope(np.ones((2, 2)), DT)


# ------------------------------------------------------------------ metrics


def lco_then_decay(t_on: float, tau: float, regrow_at: float | None = None) -> tuple[Any, Any]:
    t = np.arange(0, 8, DT)
    amp = np.where(t < t_on, 1.0, np.exp(-(t - t_on) / tau))
    if regrow_at is not None:
        amp = np.where(t >= regrow_at, 0.5, amp)
    return t, envelope(amp * np.sin(2 * np.pi * 5.6 * t), DT)


def test_suppression_time_of_exponential_decay() -> None:
    t, env = lco_then_decay(t_on=2.0, tau=0.3)
    ts = suppression_time(t, env, 2.0)
    assert ts is not None
    # |x| < 0.1 * peak once exp(-(t - 2)/0.3) < 0.1, plus up to one envelope window
    ideal = 2.0 + 0.3 * math.log(10)
    assert ideal <= ts <= ideal + 0.25 + DT


def test_suppression_none_when_it_regrows_or_never_decays() -> None:
    t, env = lco_then_decay(t_on=2.0, tau=0.3, regrow_at=6.0)
    assert suppression_time(t, env, 2.0) is None
    t, env = lco_then_decay(t_on=2.0, tau=1e9)
    assert suppression_time(t, env, 2.0) is None
    assert suppression_time(t, np.zeros_like(t), 2.0) is None  # no peak, nothing to suppress


def test_suppression_late_nan_is_not_suppressed() -> None:
    t, env = lco_then_decay(t_on=2.0, tau=0.3)
    env = env.copy()
    env[-1] = np.nan
    assert suppression_time(t, env, 2.0) is None


def test_lco_sustained_and_growth() -> None:
    t = np.arange(0, 10, DT)
    steady = envelope(1.2 * np.sin(2 * np.pi * 8.8 * t), DT)
    stats = lco_sustained(t, steady, 5.0)
    assert 1.15 < stats.min <= stats.mean <= stats.max <= 1.2
    assert stats.rel_variation < 0.05 and stats.n == int(np.sum(t >= 5.0))
    growing = envelope(np.exp(0.5 * t) * np.sin(2 * np.pi * 8.8 * t), DT)
    assert lco_sustained(t, growing, 5.0).rel_variation > 1.0
    with pytest.raises(ValueError):
        lco_sustained(t, steady, 11.0)


def test_first_time_and_doubling() -> None:
    t = np.arange(0, 4, DT)
    assert first_time(t, t >= 1.5) == pytest.approx(1.5)
    assert first_time(t, t > 99) is None
    sigma = math.log(2) / 0.6  # amplitude doubles every 0.6 s
    env = np.exp(sigma * t)
    dtime = doubling_time(t, env, 1.0)
    assert dtime is not None and 0.6 - 1e-9 <= dtime <= 0.6 + DT
    assert doubling_time(t, np.ones_like(t), 1.0) is None
