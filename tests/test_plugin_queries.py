"""The plugin's query API on synthetic series: plant time, fresh samples only, no vacuous
passes, one deadline per composite wait, and messages that say what, what was seen and when."""

from __future__ import annotations

import math
import re
from typing import Any

import numpy as np
import pytest

from ase_wire.names import DT
from hil.query import (
    MODE,
    TIP,
    TIP_ENV,
    Cond,
    CounterRise,
    CycleTime,
    EmptyWindowError,
    ExpectationFailedError,
    Hit,
    OutOfRange,
    QueryError,
    Record,
    run_monitors,
    sig,
)


def record(n: int = 400, **cols: np.ndarray) -> Record:
    """t = k dt; x = k (a ramp), unless given; events at k = 100 (step) and k = 200 (fault)."""
    k = np.arange(n)
    base: dict[str, np.ndarray] = {"t": k * DT, "k": k, "x": k.astype(float)}
    base.update(cols)
    events = [{"k": 100, "t": 100 * DT, "kind": "step", "source": "timeline"},
              {"k": 200, "t": 200 * DT, "kind": "fault", "source": "timeline"},
              {"k": 300, "t": 300 * DT, "kind": "fault", "source": "timeline"}]
    return Record(base, events, name="synthetic")


X = sig("x")


def first(rec: Record, cond: Cond, **kw: Any) -> Hit:
    hit = rec.first_time(cond, **kw)
    assert hit is not None, cond
    return hit


# ----------------------------------------------------------------------------- basics

def test_first_time_and_within_return_the_first_sample_in_plant_time() -> None:
    rec = record()
    hit = rec.first_time(X >= 50)
    assert hit is not None and hit.k == 50 and hit.t == pytest.approx(50 * DT)
    assert "x = 50" in hit.seen
    h = rec.within(1.0, X > 120, after=1.0)            # window 1.0 .. 2.0 s = k 80..160
    assert h.k == 121
    assert rec.first_time(X > 1e9) is None             # never true over a real window


def test_within_failure_says_expected_seen_closest_and_when() -> None:
    rec = record()
    with pytest.raises(ExpectationFailedError) as exc:
        rec.within(0.5, X > 500, after="step")
    msg = str(exc.value)
    assert "expected x > 500 within 0.5 s after event step at t = 1.2500 s" in msg
    assert "by t = 1.7500 s" in msg and "not seen in t = 1.2500 .. 1.7500 s (41 samples)" in msg
    assert "closest: x = 140 at t = 1.7500 s" in msg


def test_within_past_the_end_says_the_record_ended_first() -> None:
    rec = record(400)
    with pytest.raises(ExpectationFailedError, match=r"record ends at t = 4\.9875 s, before the "
                                                     r"deadline t = 13\.7500 s"):
        rec.within(10.0, X > 1000, after=3.75)


def test_holds_for_names_the_first_violating_sample() -> None:
    rec = record(400, y=np.where(np.arange(400) == 250, 5.0, 0.0))
    end = rec.holds_for(1.0, sig("y") < 1, after="step")
    assert isinstance(end, Hit) and end.k == 180
    with pytest.raises(ExpectationFailedError) as exc:
        rec.holds_for(2.0, sig("y") < 1, after="fault")
    assert "it did not at t = 3.1250 s (k = 250): y = 5" in str(exc.value)


def test_holds_for_must_cover_the_whole_span() -> None:
    rec = record(400)
    with pytest.raises(ExpectationFailedError, match=r"the record ends at t = 4\.9875 s"):
        rec.holds_for(3.0, X >= 0, after=4.0)


def test_never_reports_the_time_and_value() -> None:
    rec = record()
    assert rec.never(X > 1000) == 400                  # samples checked, never zero
    with pytest.raises(ExpectationFailedError) as exc:
        rec.never(X > 150, after="step")
    assert "expected never x > 150 after event step" in str(exc.value)
    assert "it happened at t = 1.8875 s (k = 151): x = 151" in str(exc.value)


# ----------------------------------------------------------------------------- fresh samples

def test_a_query_anchored_at_an_event_never_sees_earlier_samples() -> None:
    rec = record(400, y=np.where(np.arange(400) < 100, 1.0, 0.0))
    assert rec.first_time(sig("y") > 0) is not None           # true before the event...
    assert rec.first_time(sig("y") > 0, after="step") is None  # ...but not after it
    with pytest.raises(ExpectationFailedError):
        rec.within(1.0, sig("y") > 0, after=rec.event("step"))


def test_a_query_anchored_at_a_hit_needs_a_new_sample() -> None:
    rec = record(400, y=np.where(np.arange(400) == 60, 1.0, 0.0))
    hit = rec.first_time(sig("y") > 0)
    assert hit is not None and hit.k == 60
    assert rec.first_time(sig("y") > 0, after=hit) is None    # the stale sample is not reused
    with pytest.raises(ExpectationFailedError):
        rec.within(2.0, sig("y") > 0, after=hit)


def test_derived_signals_restart_at_the_anchor() -> None:
    # a big spike before the event: the envelope after the event must not remember it
    y = np.zeros(400)
    y[95:100] = 9.0
    rec = record(400, **{"y.tip_accel_le": y, "y.tip_accel_te": np.zeros(400)})
    assert rec.never(TIP_ENV > 1.0, after="step") == 300
    with pytest.raises(ExpectationFailedError):
        rec.never(TIP_ENV > 1.0, after=1.2)                   # 1.2 s < event: sees the spike


def test_nth_event_and_missing_event() -> None:
    rec = record()
    assert rec.event("fault", 1).k == 300
    with pytest.raises(QueryError, match=r"expected 1 event\(s\) of kind 'damage', saw 0 "
                                         r"\(kinds recorded: fault, step\)"):
        rec.event("damage")


# ----------------------------------------------------------------------------- no vacuous passes

def test_an_empty_window_is_an_error_not_a_pass() -> None:
    rec = record(400)
    for call in (lambda: rec.never(X > 0, after=10.0),
                 lambda: rec.count(X > 0, after=10.0),
                 lambda: rec.assert_count(0, X > 0, after=10.0),
                 lambda: rec.holds_for(1.0, X >= 0, after=10.0),
                 lambda: rec.within(1.0, X >= 0, after=10.0),
                 lambda: rec.first_time(X >= 0, after=10.0),
                 lambda: rec.never(X > 0, after="step", until="step")):
        with pytest.raises(EmptyWindowError, match="proves nothing"):
            call()
    last = Hit(399, 399, 399 * DT)
    with pytest.raises(EmptyWindowError):
        rec.never(X > 1e9, after=last)                        # nothing after the last sample


def test_assert_count_zero_counts_real_samples() -> None:
    rec = record()
    rec.assert_count(0, X > 1000, after="step")
    with pytest.raises(ExpectationFailedError, match="expected 0 samples with x > 300, saw 99"):
        rec.assert_count(0, X > 300)


def test_nan_never_passes_a_check() -> None:
    y = np.zeros(400)
    y[150] = math.nan
    rec = record(400, y=y)
    with pytest.raises(ExpectationFailedError,
                       match=r"unknown at t = 1\.8750 s \(k = 150\).*no data"):
        rec.never(sig("y") > 1)
    with pytest.raises(ExpectationFailedError, match=r"k = 150"):
        rec.holds_for(3.0, sig("y") < 1)
    with pytest.raises(ExpectationFailedError, match="no data"):
        rec.count(sig("y") > 1)
    assert rec.first_time(sig("y") == sig("y"), after=1.87) is not None  # NaN != NaN skipped
    assert rec.first_time(~(sig("y") < 1), after=1.8) is None            # unknown stays unknown


# ----------------------------------------------------------------------------- composites

def test_sequence_shares_one_deadline_and_steps_strictly_after() -> None:
    rec = record()
    hits = rec.sequence(1.0, [X >= 110, X >= 110, X >= 150], after="step")
    assert [h.k for h in hits] == [110, 111, 150]             # the second needs a new sample
    with pytest.raises(ExpectationFailedError) as exc:
        rec.sequence(1.0, [X >= 150, X >= 190], after="step")  # each alone fits in 1 s
    msg = str(exc.value)
    assert "sequence step 2 of 2: expected x >= 190 after step 1 at t = 1.8750 s" in msg
    assert "by t = 2.2500 s" in msg


def test_within_all_one_deadline_any_order() -> None:
    rec = record()
    hits = rec.within_all(1.0, [X >= 150, X >= 120], after="step")
    assert [h.k for h in hits] == [150, 120]
    with pytest.raises(ExpectationFailedError, match=r"not seen: x >= 300.*seen: x >= 120"):
        rec.within_all(1.0, [X >= 120, X >= 300], after="step")


def test_callable_predicates_and_row_access() -> None:
    rec = record()
    hit = rec.within(1.0, lambda r: r["x"] > 130 and r.t > 1.5, after="step", what="late x")
    assert hit.k == 131
    with pytest.raises(ExpectationFailedError, match="expected late x within"):
        rec.within(0.1, lambda r: r["x"] > 300, after="step", what="late x")
    with pytest.raises(QueryError, match="no column 'nope'"):
        rec.first_time(lambda r: r["nope"] > 0)


def test_signal_algebra() -> None:
    rec = record(400, y=-np.arange(400, dtype=float))
    assert first(rec, (sig("y").abs() > 10) & (X < 20)).k == 11
    assert first(rec, (X > 390) | (sig("y") > 0)).k == 391
    assert first(rec, X.rate() > 79.9, after=1.0).k == 81      # 1 per sample = 80 / s
    assert first(rec, X.rise() >= 5, after="step").k == 105
    assert first(rec, X * 2 - 4 >= 10).k == 7


def test_value_at_and_bad_span() -> None:
    rec = record()
    assert rec.value_at("x", "fault") == 200
    with pytest.raises(QueryError, match="must be positive"):
        rec.within(0.0, X > 0)


def test_record_rejects_non_monotonic_time() -> None:
    with pytest.raises(ValueError, match="increase"):
        Record({"t": np.array([0.0, 0.1, 0.05])})


# ----------------------------------------------------------------------------- monitors

def _ctrl_record(**over: np.ndarray) -> Record:
    n = 200
    cols = {"t": np.arange(n) * DT, "k": np.arange(n),
            "ctrl.step_time_us": np.full(n, 5.0), "ctrl.deadline_misses": np.zeros(n),
            "ctrl.crc_errors": np.zeros(n), "ctrl.counter_errors": np.zeros(n),
            "link.rx_errors": np.zeros(n), "y.tip_accel_le": np.zeros(n),
            "y.tip_accel_te": np.zeros(n), "u.ail.pos": np.zeros(n), "ctrl.mode": np.ones(n)}
    cols.update(over)
    return Record(cols, name="ctrl")


def test_clean_record_trips_nothing() -> None:
    assert run_monitors(_ctrl_record()) == []


def test_counter_monitor_names_the_sample_time() -> None:
    crc = np.zeros(200)
    crc[120:] = 1
    trips = run_monitors(_ctrl_record(**{"ctrl.crc_errors": crc}))
    assert len(trips) == 1
    assert str(trips[0]) == ("monitor crc_errors tripped at t = 1.5000 s (k = 120): "
                             "ctrl.crc_errors rose from 0 to 1 (expected no CRC errors at the "
                             "controller)")
    assert run_monitors(_ctrl_record(**{"ctrl.crc_errors": crc}), allow=["crc_errors"]) == []


def test_counter_monitor_rebaselines_after_a_restart_and_skips_nan() -> None:
    c = np.full(200, 3.0)
    c[100:110] = math.nan          # controller down: no status
    c[110:] = 0.0                  # a new process counts from zero
    c[150:] = 1.0
    trip = CounterRise("counter_errors", "ctrl.counter_errors", "counter errors").check(
        _ctrl_record(**{"ctrl.counter_errors": c}))
    assert trip is not None and trip.k == 150


def test_cycle_time_monitor() -> None:
    st = np.full(200, 5.0)
    st[50] = 20000.0
    trip = CycleTime().check(_ctrl_record(**{"ctrl.step_time_us": st}))
    assert trip is not None and trip.k == 50 and "20000.0 us" in trip.message
    dm = np.zeros(200)
    dm[30:] = 1
    trip = CycleTime().check(_ctrl_record(**{"ctrl.deadline_misses": dm}))
    assert trip is not None and trip.k == 30 and "deadline misses" in trip.message
    nostatus = CycleTime().check(_ctrl_record(**{"ctrl.step_time_us": np.full(200, math.nan)}))
    assert nostatus is not None and "no controller status" in nostatus.message


def test_out_of_range_monitor() -> None:
    y = np.zeros(200)
    y[77] = 40.0                   # beyond the DBC range of +-32.767 g
    trip = OutOfRange().check(_ctrl_record(**{"y.tip_accel_le": y}))
    assert trip is not None and trip.k == 77
    assert re.search(r"y\.tip_accel_le = 40, outside", trip.message)
    u = np.zeros(200)
    u[10] = math.nan
    trip = OutOfRange().check(_ctrl_record(**{"u.ail.pos": u}))
    assert trip is not None and trip.k == 10


def test_monitor_without_its_column_trips_rather_than_passing() -> None:
    rec = Record({"t": np.arange(10) * DT})
    names = {t.monitor for t in run_monitors(rec)}
    assert {"cycle_time", "crc_errors", "counter_errors", "link_errors"} <= names


def test_allow_rejects_unknown_monitor_names() -> None:
    with pytest.raises(QueryError, match="unknown monitors"):
        run_monitors(_ctrl_record(), allow=["crc_error"])


def test_mode_and_tip_helpers() -> None:
    n = 100
    rec = Record({"t": np.arange(n) * DT, "ctrl.mode": np.r_[np.ones(50), np.full(50, 3.0)],
                  "y.tip_accel_le": np.full(n, 0.5), "y.tip_accel_te": np.full(n, -0.7)})
    assert first(rec, MODE >= 2).k == 50
    assert first(rec, TIP > 0.6).k == 0
