"""Timing assertions on a recorded run, in plant time: the query API of the pytest plugin.

A :class:`Record` is a run's time series (one row per 80 Hz sample, column ``t`` plant time)
and its events. Queries look at a *window* of samples that starts at a reference (``after``)
and only ever see samples at or after it, so a query anchored at an event or at an earlier
result can never be satisfied by a stale sample from before it::

    res = hil_run("scenarios/lco_case1.toml", link="mavlink")
    on = res.first_time(sig("ctrl.mode") >= 2)                     # Hit(k, t)
    res.within(2.0, TIP_ENV < 0.15, after=on)                      # suppressed in 2 s
    res.holds_for(1.0, TIP_ENV < 0.15, after=res.within(2.0, TIP_ENV < 0.15, after=on))
    res.never(TIP > 2.5)                                           # whole record
    res.sequence(3.0, [sig("ctrl.mode") == 5, sig("ctrl.mode") == 1],
                 after=res.event("sensor_dropout"))                # one overall deadline

Anchors (``after=``): None (the first sample), a plant time in s (the first sample at or after
it), an :class:`Event` or an event kind (the sample the event acted on, which already shows
it), a :class:`Hit` (strictly after the hit: the next query must find a *new* sample).

Predicates: :class:`Cond` expressions built from :func:`sig` (``sig("y.tip_accel_le").abs()
> 1.5``, ``&``, ``|``, ``~``, ``.envelope()``, ``.rate()``, ``.rise()``), or a plain callable
on a :class:`Row` (``lambda r: r["ctrl.mode"] >= 2``). A NaN sample makes an expression
*unknown*: it never satisfies ``within``/``first_time`` and always violates ``holds_for``/
``never`` (missing data can only fail a check, never pass one). Derived signals (envelope,
rate, rise) are computed inside the window, so they see no sample before the anchor either.

A query over an empty window (the anchor is past the end of the record, or the window has no
samples) raises :class:`EmptyWindowError`: ``never(...)`` and ``count(...) == 0`` over nothing
prove nothing. A deadline past the end of the record fails ``holds_for`` (the span is not
covered) and makes a ``within`` miss say that the record ended first.

Monitors (:data:`DEFAULT_MONITORS`) scan the whole record for cycle-time violations,
out-of-range signals and rising CRC / counter / receive error counts; the plugin fails the
test on the first trip, naming the sample time.

Every failure is a :class:`ExpectationFailedError` (an AssertionError) whose message says what was
expected, what was seen and at which plant time.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from ase_wire import can_codec
from ase_wire.can_codec import signal_range
from ase_wire.names import DT, SENSORS, SURFACES
from hil import metrics

EPS = 1e-9
Float = NDArray[np.float64]
Bool = NDArray[np.bool_]


class QueryError(AssertionError):
    """A query could not be answered or failed; the message says what, where and when."""


class EmptyWindowError(QueryError):
    """A query window holds no samples: nothing was checked, so nothing passes."""


class ExpectationFailedError(QueryError):
    """The expectation did not hold."""


class MonitorTrippedError(QueryError):
    """A background monitor tripped."""


@dataclass(frozen=True)
class Event:
    k: int
    t: float
    kind: str
    detail: str = ""
    source: str = "plant"
    skipped: bool = False

    def __str__(self) -> str:
        return f"event {self.kind} at t = {self.t:.4f} s"


@dataclass(frozen=True)
class Hit:
    """A sample where a query was satisfied (or, for holds_for, the end of the span)."""

    index: int
    k: int
    t: float
    seen: str = ""

    def __str__(self) -> str:
        return f"t = {self.t:.4f} s (k = {self.k})"


Anchor = None | float | int | Event | Hit | str


# ----------------------------------------------------------------------------- windows

class Window:
    """Samples ``i0 <= i < i1`` of a record; columns are sliced views (no earlier sample)."""

    def __init__(self, rec: Record, i0: int, i1: int, label: str) -> None:
        self.rec = rec
        self.i0 = i0
        self.i1 = i1
        self.label = label
        self._cache: dict[str, Float] = {}

    def __len__(self) -> int:
        return max(0, self.i1 - self.i0)

    @property
    def t(self) -> Float:
        return self.rec.t[self.i0:self.i1]

    def col(self, name: str) -> Float:
        if name not in self._cache:
            self._cache[name] = self.rec.column(name)[self.i0:self.i1]
        return self._cache[name]

    def row(self, j: int) -> Row:
        return Row(self, j)

    def rows(self) -> Iterator[Row]:
        for j in range(len(self)):
            yield Row(self, j)

    def k(self, j: int) -> int:
        return int(self.rec.k[self.i0 + j])

    def hit(self, j: int, seen: str = "") -> Hit:
        return Hit(self.i0 + j, self.k(j), float(self.t[j]), seen)


class Row(Mapping[str, float]):
    """One sample of a window, for callable predicates: ``row["ctrl.mode"]``, ``row.t``."""

    def __init__(self, win: Window, j: int) -> None:
        self._win = win
        self._j = j

    @property
    def t(self) -> float:
        return float(self._win.t[self._j])

    @property
    def k(self) -> int:
        return self._win.k(self._j)

    def __getitem__(self, name: str) -> float:
        return float(self._win.col(name)[self._j])

    def __iter__(self) -> Iterator[str]:
        return iter(self._win.rec.columns)

    def __len__(self) -> int:
        return len(self._win.rec.columns)


# ----------------------------------------------------------------------------- expressions

class Signal:
    """A value per sample of a window, with a text for messages."""

    def __init__(self, fn: Callable[[Window], Float], text: str) -> None:
        self._fn = fn
        self.text = text

    def values(self, win: Window) -> Float:
        return np.asarray(self._fn(win), dtype=np.float64)

    def __repr__(self) -> str:
        return self.text

    # derived signals (computed inside the window)
    def abs(self) -> Signal:
        return Signal(lambda w: np.abs(self.values(w)), f"|{self.text}|")

    def envelope(self, window_s: float = metrics.DEFAULT_WINDOW_S) -> Signal:
        """Trailing running max of |x| over `window_s`, restarted at the window's start."""
        return Signal(lambda w: metrics.envelope(self.values(w), DT, window_s),
                      f"envelope({self.text}, {window_s:g} s)")

    def rate(self) -> Signal:
        """Backward difference per second (0 at the window's first sample)."""
        def fn(w: Window) -> Float:
            v = self.values(w)
            return np.concatenate(([0.0], np.diff(v) / DT)) if v.size else v
        return Signal(fn, f"d/dt {self.text}")

    def rise(self) -> Signal:
        """Increase since the window's first sample (for counters)."""
        def fn(w: Window) -> Float:
            v = self.values(w)
            return v - v[0] if v.size else v
        return Signal(fn, f"rise of {self.text}")

    # arithmetic
    def _bin(self, other: Any, op: Callable[[Any, Any], Any], sym: str) -> Signal:
        o = as_signal(other)
        return Signal(lambda w: op(self.values(w), o.values(w)), f"({self.text} {sym} {o.text})")

    def __add__(self, other: Any) -> Signal:
        return self._bin(other, operator.add, "+")

    def __sub__(self, other: Any) -> Signal:
        return self._bin(other, operator.sub, "-")

    def __mul__(self, other: Any) -> Signal:
        return self._bin(other, operator.mul, "*")

    def __truediv__(self, other: Any) -> Signal:
        return self._bin(other, operator.truediv, "/")

    def __neg__(self) -> Signal:
        return Signal(lambda w: -self.values(w), f"-{self.text}")

    # comparisons
    def _cmp(self, other: Any, sym: str) -> Compare:
        return Compare(self, as_signal(other), sym)

    def __lt__(self, other: Any) -> Compare:
        return self._cmp(other, "<")

    def __le__(self, other: Any) -> Compare:
        return self._cmp(other, "<=")

    def __gt__(self, other: Any) -> Compare:
        return self._cmp(other, ">")

    def __ge__(self, other: Any) -> Compare:
        return self._cmp(other, ">=")

    def __eq__(self, other: Any) -> Compare:  # type: ignore[override]
        return self._cmp(other, "==")

    def __ne__(self, other: Any) -> Compare:  # type: ignore[override]
        return self._cmp(other, "!=")

    __hash__ = object.__hash__


def _const(x: float) -> Signal:
    return Signal(lambda w: np.full(len(w), float(x)), f"{x:g}")


def as_signal(x: Any) -> Signal:
    if isinstance(x, Signal):
        return x
    if isinstance(x, (int, float, np.number)) and not isinstance(x, bool):
        return _const(float(x))
    raise TypeError(f"not a signal or a number: {x!r}")


def sig(name: str) -> Signal:
    """The recorded column `name` (or a derived one: ``tip``, ``tip_env``)."""
    return Signal(lambda w: w.col(name), name)


def maximum(*signals: Signal | str) -> Signal:
    sigs = [sig(s) if isinstance(s, str) else s for s in signals]
    return Signal(lambda w: np.maximum.reduce([s.values(w) for s in sigs]),
                  f"max({', '.join(s.text for s in sigs)})")


TIP = maximum(sig("y.tip_accel_le").abs(), sig("y.tip_accel_te").abs())
"""max(|tip LE|, |tip TE|), g"""
TIP_ENV = TIP.envelope()
"""0.25 s envelope of TIP (restarted at the query window's start)."""
MODE = sig("ctrl.mode")


class Cond:
    """A true/false per sample with an 'unknown' mask (NaN inputs)."""

    text: str = "?"

    def evaluate(self, win: Window) -> tuple[Bool, Bool]:
        """(truth, known) per sample of the window."""
        raise NotImplementedError

    def explain(self, win: Window, j: int) -> str:
        return f"{self.text} is {'true' if self.evaluate(win)[0][j] else 'false'}"

    def closest(self, win: Window) -> str:
        """What came nearest to making it true (for a 'not seen' message)."""
        return ""

    def __and__(self, other: Cond) -> Cond:
        return _Logic(self, as_cond(other), "and")

    def __or__(self, other: Cond) -> Cond:
        return _Logic(self, as_cond(other), "or")

    def __invert__(self) -> Cond:
        return _Not(self)

    def __repr__(self) -> str:
        return self.text


_OPS: dict[str, Callable[[Any, Any], Any]] = {
    "<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge,
    "==": operator.eq, "!=": operator.ne}


class Compare(Cond):
    def __init__(self, lhs: Signal, rhs: Signal, sym: str) -> None:
        self.lhs, self.rhs, self.sym = lhs, rhs, sym
        self.text = f"{lhs.text} {sym} {rhs.text}"

    def evaluate(self, win: Window) -> tuple[Bool, Bool]:
        a, b = self.lhs.values(win), self.rhs.values(win)
        known = np.isfinite(a) & np.isfinite(b)
        with np.errstate(invalid="ignore"):
            truth = np.asarray(_OPS[self.sym](a, b), dtype=bool) & known
        return truth, known

    def explain(self, win: Window, j: int) -> str:
        a = float(self.lhs.values(win)[j])
        return f"{self.lhs.text} = {_num(a)}"

    def closest(self, win: Window) -> str:
        a, b = self.lhs.values(win), self.rhs.values(win)
        known = np.isfinite(a) & np.isfinite(b)
        if not known.any():
            return f"; {self.lhs.text} had no value (NaN) on every sample"
        if self.sym in ("<", "<="):
            gap = a - b
        elif self.sym in (">", ">="):
            gap = b - a
        else:
            gap = np.abs(a - b)
        gap = np.where(known, gap, np.inf)
        j = int(np.argmin(gap))
        return f"; closest: {self.lhs.text} = {_num(float(a[j]))} at t = {win.t[j]:.4f} s"


class _Logic(Cond):
    def __init__(self, a: Cond, b: Cond, op: str) -> None:
        self.a, self.b, self.op = a, b, op
        self.text = f"({a.text}) {op} ({b.text})"

    def evaluate(self, win: Window) -> tuple[Bool, Bool]:
        ta, ka = self.a.evaluate(win)
        tb, kb = self.b.evaluate(win)
        if self.op == "and":   # false if either is known false; known if decided
            truth = ta & tb
            known = (ka & kb) | (ka & ~ta) | (kb & ~tb)
        else:
            truth = ta | tb
            known = (ka & kb) | ta | tb
        return truth, known

    def explain(self, win: Window, j: int) -> str:
        return f"{self.a.explain(win, j)}, {self.b.explain(win, j)}"


class _Not(Cond):
    def __init__(self, a: Cond) -> None:
        self.a = a
        self.text = f"not ({a.text})"

    def evaluate(self, win: Window) -> tuple[Bool, Bool]:
        ta, ka = self.a.evaluate(win)
        return ~ta & ka, ka

    def explain(self, win: Window, j: int) -> str:
        return self.a.explain(win, j)


class _Callable(Cond):
    def __init__(self, fn: Callable[[Row], Any], text: str) -> None:
        self.fn = fn
        self.text = text

    def evaluate(self, win: Window) -> tuple[Bool, Bool]:
        truth = np.zeros(len(win), dtype=bool)
        for j, row in enumerate(win.rows()):
            try:
                truth[j] = bool(self.fn(row))
            except KeyError as exc:
                raise QueryError(f"predicate {self.text}: {exc.args[0]}") from None
        return truth, np.ones(len(win), dtype=bool)


class _Named(Cond):
    """A condition under the caller's own words (``what=``)."""

    def __init__(self, a: Cond, text: str) -> None:
        self.a = a
        self.text = text

    def evaluate(self, win: Window) -> tuple[Bool, Bool]:
        return self.a.evaluate(win)

    def explain(self, win: Window, j: int) -> str:
        return self.a.explain(win, j)

    def closest(self, win: Window) -> str:
        return self.a.closest(win)


def as_cond(pred: Cond | Callable[[Row], Any], what: str | None = None) -> Cond:
    if isinstance(pred, Cond):
        return _Named(pred, what) if what else pred
    if callable(pred):
        name = getattr(pred, "__name__", "predicate")
        return _Callable(pred, what or (name if name != "<lambda>" else "the predicate"))
    raise TypeError(f"a predicate must be a Cond or a callable on a Row, not {pred!r}")


def _num(x: float) -> str:
    return "NaN" if math.isnan(x) else f"{x:.6g}"


# ----------------------------------------------------------------------------- the record

class Record:
    """A run's recorded series and events, queried in plant time."""

    def __init__(self, columns: Mapping[str, np.ndarray],
                 events: Sequence[Mapping[str, Any]] = (), name: str = "run") -> None:
        if "t" not in columns:
            raise ValueError("a record needs a 't' column (plant time)")
        self.columns: dict[str, np.ndarray] = dict(columns)
        self.t = np.asarray(columns["t"], dtype=np.float64)
        n = self.t.size
        self.k = (np.asarray(columns["k"], dtype=np.int64) if "k" in columns
                  else np.rint(self.t / DT).astype(np.int64))
        for c, v in self.columns.items():
            if np.asarray(v).shape != (n,):
                raise ValueError(f"column {c!r} has {np.asarray(v).shape}, not ({n},)")
        if n > 1 and not np.all(np.diff(self.t) > 0):
            raise ValueError("plant time must increase from sample to sample")
        self.name = name
        self.events: list[Event] = [
            Event(int(e.get("k", round(float(e["t"]) / DT))), float(e["t"]), str(e["kind"]),
                  str(e.get("detail", "")), str(e.get("source", "plant")),
                  bool(e.get("skipped", False)))
            for e in events]
        self._derived: dict[str, Float] = {}

    def column(self, name: str) -> Float:
        if name in self.columns:
            return np.asarray(self.columns[name], dtype=np.float64)
        if name in ("tip", "tip_env"):
            if name not in self._derived:
                tip = np.maximum(np.abs(self.column("y.tip_accel_le")),
                                 np.abs(self.column("y.tip_accel_te")))
                self._derived["tip"] = tip
                self._derived["tip_env"] = metrics.envelope(tip, DT)
            return self._derived[name]
        raise QueryError(f"{self.name}: no column {name!r} (known: "
                         f"{', '.join(sorted(self.columns))}, tip, tip_env)")

    # -------------------------------------------------------------- events and anchors

    def events_of(self, kind: str) -> list[Event]:
        return [e for e in self.events if e.kind == kind and not e.skipped]

    def event(self, kind: str, nth: int = 0) -> Event:
        """The nth event of `kind` (0 = first); QueryError naming the kinds seen if none."""
        evs = self.events_of(kind)
        if len(evs) <= nth:
            kinds = ", ".join(sorted({e.kind for e in self.events})) or "none"
            raise QueryError(f"{self.name}: expected {nth + 1} event(s) of kind {kind!r}, "
                             f"saw {len(evs)} (kinds recorded: {kinds})")
        return evs[nth]

    def _start(self, after: Anchor) -> tuple[int, str]:
        """First sample index a query anchored at `after` may see, and the anchor's text."""
        if after is None:
            return 0, "the start of the record"
        if isinstance(after, str):
            after = self.event(after)
        if isinstance(after, Hit):
            return after.index + 1, f"the sample at {after}"
        if isinstance(after, Event):
            i = int(np.searchsorted(self.k, after.k, side="left"))
            return i, str(after)
        if isinstance(after, (int, float)) and not isinstance(after, bool):
            i = int(np.searchsorted(self.t, float(after) - EPS, side="left"))
            return i, f"t = {float(after):.4f} s"
        raise TypeError(f"not an anchor: {after!r} (None, a time, an Event, a Hit, a kind)")

    def window(self, after: Anchor = None, seconds: float | None = None,
               until: Anchor = None, *, query: str = "query") -> Window:
        """Samples from the anchor to `seconds` later (or `until`, or the end); never empty."""
        i0, label = self._start(after)
        n = self.t.size
        if seconds is not None:
            if not seconds > 0:
                raise QueryError(f"{query}: the time span must be positive, got {seconds!r}")
            t0 = self.t[i0] if i0 < n else math.inf
            t_ref = self._anchor_time(after, t0)
            i1 = int(np.searchsorted(self.t, t_ref + seconds + EPS, side="right"))
        elif until is not None:
            j, _ = self._start(until)
            i1 = j
        else:
            i1 = n
        i1 = min(i1, n)
        if i0 >= n or i1 <= i0:
            end = f"{self.t[-1]:.4f} s" if n else "no samples at all"
            raise EmptyWindowError(
                f"{self.name}: {query} after {label} has no samples to look at (the record "
                f"ends at t = {end}): a query over no samples proves nothing")
        return Window(self, i0, i1, label)

    def _anchor_time(self, after: Anchor, fallback: float) -> float:
        if isinstance(after, str):
            after = self.event(after)
        if isinstance(after, (Event, Hit)):
            return after.t
        if isinstance(after, (int, float)) and not isinstance(after, bool):
            return float(after)
        return fallback

    @property
    def t_end(self) -> float:
        return float(self.t[-1]) if self.t.size else -math.inf

    # -------------------------------------------------------------- queries

    def first_time(self, pred: Cond | Callable[[Row], Any], *, after: Anchor = None,
                   until: Anchor = None, what: str | None = None) -> Hit | None:
        """The first sample (at/after the anchor) where `pred` is true, or None."""
        cond = as_cond(pred, what)
        win = self.window(after, until=until, query=f"first_time({cond.text})")
        truth, _ = cond.evaluate(win)
        idx = np.flatnonzero(truth)
        return None if idx.size == 0 else win.hit(int(idx[0]), cond.explain(win, int(idx[0])))

    def within(self, seconds: float, pred: Cond | Callable[[Row], Any], *,
               after: Anchor = None, what: str | None = None) -> Hit:
        """`pred` becomes true at some sample within `seconds` of the anchor: the first one."""
        cond = as_cond(pred, what)
        win = self.window(after, seconds, query=f"within({seconds:g} s, {cond.text})")
        truth, _ = cond.evaluate(win)
        idx = np.flatnonzero(truth)
        if idx.size:
            j = int(idx[0])
            return win.hit(j, cond.explain(win, j))
        deadline = self._anchor_time(after, float(win.t[0])) + seconds
        short = (f"; the record ends at t = {self.t_end:.4f} s, before the deadline "
                 f"t = {deadline:.4f} s" if self.t_end < deadline - EPS else "")
        raise ExpectationFailedError(
            f"{self.name}: expected {cond.text} within {seconds:g} s after {win.label} "
            f"(by t = {deadline:.4f} s); not seen in t = {win.t[0]:.4f} .. {win.t[-1]:.4f} s "
            f"({len(win)} samples){cond.closest(win)}{short}")

    def holds_for(self, seconds: float, pred: Cond | Callable[[Row], Any], *,
                  after: Anchor = None, what: str | None = None) -> Hit:
        """`pred` holds at every sample for `seconds` from the anchor; the span's last sample.

        The record must cover the whole span (a span cut short by the end proves nothing)."""
        cond = as_cond(pred, what)
        win = self.window(after, seconds, query=f"holds_for({seconds:g} s, {cond.text})")
        start = self._anchor_time(after, float(win.t[0]))
        truth, known = cond.evaluate(win)
        bad = np.flatnonzero(~truth | ~known)
        if bad.size:
            j = int(bad[0])
            why = cond.explain(win, j) if known[j] else f"{cond.explain(win, j)} (no data)"
            raise ExpectationFailedError(
                f"{self.name}: expected {cond.text} to hold for {seconds:g} s from {win.label}"
                f"; it did not at t = {win.t[j]:.4f} s (k = {win.k(j)}): {why}")
        if self.t_end < start + seconds - EPS:
            raise ExpectationFailedError(
                f"{self.name}: expected {cond.text} to hold for {seconds:g} s from {win.label}"
                f" (to t = {start + seconds:.4f} s); the record ends at t = {self.t_end:.4f} s")
        j = len(win) - 1
        return win.hit(j, cond.explain(win, j))

    def never(self, pred: Cond | Callable[[Row], Any], *, after: Anchor = None,
              until: Anchor = None, seconds: float | None = None,
              what: str | None = None) -> int:
        """`pred` is false at every sample from the anchor (to `until`, `seconds` or the end).

        Returns the number of samples checked (never 0: an empty window raises)."""
        cond = as_cond(pred, what)
        win = self.window(after, seconds, until, query=f"never({cond.text})")
        truth, known = cond.evaluate(win)
        bad = np.flatnonzero(truth | ~known)
        if bad.size:
            j = int(bad[0])
            why = cond.explain(win, j) if known[j] else f"{cond.explain(win, j)} (no data)"
            raise ExpectationFailedError(
                f"{self.name}: expected never {cond.text} after {win.label}; "
                f"{'it happened' if known[j] else 'unknown'} at t = {win.t[j]:.4f} s "
                f"(k = {win.k(j)}): {why}")
        return len(win)

    def count(self, pred: Cond | Callable[[Row], Any], *, after: Anchor = None,
              until: Anchor = None, seconds: float | None = None,
              what: str | None = None) -> int:
        """Samples where `pred` is true; an empty window raises (so `count(...) == 0` over
        nothing cannot pass), and so does a sample with no data (NaN)."""
        cond = as_cond(pred, what)
        win = self.window(after, seconds, until, query=f"count({cond.text})")
        truth, known = cond.evaluate(win)
        if not known.all():
            j = int(np.flatnonzero(~known)[0])
            raise ExpectationFailedError(
                f"{self.name}: count({cond.text}) after {win.label}: no data at "
                f"t = {win.t[j]:.4f} s (k = {win.k(j)})")
        return int(np.count_nonzero(truth))

    def assert_count(self, expected: int, pred: Cond | Callable[[Row], Any], *,
                     after: Anchor = None, until: Anchor = None, seconds: float | None = None,
                     what: str | None = None) -> None:
        n = self.count(pred, after=after, until=until, seconds=seconds, what=what)
        if n != expected:
            raise ExpectationFailedError(f"{self.name}: expected {expected} samples with "
                                         f"{as_cond(pred, what).text}, saw {n}")

    def within_all(self, seconds: float, preds: Sequence[Cond | Callable[[Row], Any]], *,
                   after: Anchor = None) -> list[Hit]:
        """Every predicate becomes true (in any order) before one overall deadline."""
        conds = [as_cond(p) for p in preds]
        if not conds:
            raise QueryError("within_all: no predicates")
        win = self.window(after, seconds, query=f"within_all({seconds:g} s)")
        deadline = self._anchor_time(after, float(win.t[0])) + seconds
        hits: list[Hit] = []
        missing: list[str] = []
        for c in conds:
            truth, _ = c.evaluate(win)
            idx = np.flatnonzero(truth)
            if idx.size:
                hits.append(win.hit(int(idx[0]), c.explain(win, int(idx[0]))))
            else:
                missing.append(f"{c.text}{c.closest(win)}")
        if missing:
            seen = "; ".join(f"{c.text} at {h}" for c, h in zip(conds, hits, strict=False))
            raise ExpectationFailedError(
                f"{self.name}: expected all of {len(conds)} conditions within {seconds:g} s "
                f"after {win.label} (one deadline, t = {deadline:.4f} s); not seen: "
                f"{' | '.join(missing)}" + (f" (seen: {seen})" if hits else ""))
        return hits

    def sequence(self, seconds: float, preds: Sequence[Cond | Callable[[Row], Any]], *,
                 after: Anchor = None) -> list[Hit]:
        """The predicates become true in order (each strictly after the previous one's
        sample), all before one overall deadline `seconds` after the anchor."""
        conds = [as_cond(p) for p in preds]
        if not conds:
            raise QueryError("sequence: no predicates")
        first = self.window(after, seconds, query=f"sequence({seconds:g} s)")
        deadline = self._anchor_time(after, float(first.t[0])) + seconds
        i_end = first.i1
        i = first.i0
        hits: list[Hit] = []
        for n, c in enumerate(conds, start=1):
            if i >= i_end:
                raise ExpectationFailedError(
                    f"{self.name}: sequence step {n} ({c.text}): no time left before the "
                    f"deadline t = {deadline:.4f} s (step {n - 1} at {hits[-1]})")
            win = Window(self, i, i_end, first.label)
            truth, _ = c.evaluate(win)
            idx = np.flatnonzero(truth)
            if idx.size == 0:
                prev = f" after step {n - 1} at {hits[-1]}" if hits else ""
                raise ExpectationFailedError(
                    f"{self.name}: sequence step {n} of {len(conds)}: expected {c.text}"
                    f"{prev} by t = {deadline:.4f} s ({seconds:g} s after {first.label}); "
                    f"not seen in t = {win.t[0]:.4f} .. {win.t[-1]:.4f} s{c.closest(win)}")
            j = int(idx[0])
            hits.append(win.hit(j, c.explain(win, j)))
            i = win.i0 + j + 1
        return hits

    def value_at(self, name: str, at: Anchor) -> float:
        """The value of a column at the anchor's sample."""
        win = self.window(at, query=f"value_at({name})")
        return float(win.col(name)[0])


# ----------------------------------------------------------------------------- monitors

@dataclass(frozen=True)
class Trip:
    monitor: str
    k: int
    t: float
    message: str

    def __str__(self) -> str:
        return f"monitor {self.monitor} tripped at t = {self.t:.4f} s (k = {self.k}): " \
               f"{self.message}"


class Monitor(Protocol):
    @property
    def name(self) -> str: ...

    def check(self, rec: Record) -> Trip | None: ...


def _trip(rec: Record, name: str, i: int, msg: str) -> Trip:
    return Trip(name, int(rec.k[i]), float(rec.t[i]), msg)


@dataclass(frozen=True)
class CycleTime:
    """The controller's step must fit its 80 Hz cycle: step time above `limit_us`, or a
    rising deadline-miss count, trips. Samples without a status (NaN) are skipped, but a
    record without any controller status at all trips (nothing was checked)."""

    limit_us: float = DT * 1e6
    name: str = "cycle_time"

    def check(self, rec: Record) -> Trip | None:
        if "ctrl.step_time_us" not in rec.columns:
            return _trip(rec, self.name, 0, "no ctrl.step_time_us column: cannot check the "
                         "controller's cycle time (read timing.csv with the series)")
        st = rec.column("ctrl.step_time_us")
        if not np.isfinite(st).any():
            return _trip(rec, self.name, 0, "no controller status with a step time was "
                         "recorded")
        over = np.flatnonzero(np.isfinite(st) & (st > self.limit_us))
        first: Trip | None = None
        if over.size:
            i = int(over[0])
            first = _trip(rec, self.name, i, f"controller step took {st[i]:.1f} us, the "
                          f"cycle allows {self.limit_us:.0f} us")
        if "ctrl.deadline_misses" in rec.columns:
            dm = rec.column("ctrl.deadline_misses")
            rise = _first_rise(dm)
            if rise is not None and (first is None or rise < over[0]):
                first = _trip(rec, self.name, rise, f"controller deadline misses rose from "
                              f"{_num(dm[rise - 1])} to {_num(dm[rise])}")
        return first


def _first_rise(v: Float) -> int | None:
    """First index where a counter increases over the previous known value (a drop - e.g.
    a restarted controller - re-baselines; NaN samples are skipped)."""
    last = math.nan
    for i, x in enumerate(v):
        if math.isnan(x):
            continue
        if not math.isnan(last) and x > last:
            return i
        last = x
    return None


@dataclass(frozen=True)
class CounterRise:
    """Trips when a counter column (errors seen by the controller or the plant) rises."""

    name: str
    column: str
    what: str

    def check(self, rec: Record) -> Trip | None:
        if self.column not in rec.columns:
            return _trip(rec, self.name, 0, f"no {self.column} column: cannot check {self.what}")
        v = rec.column(self.column)
        i = _first_rise(v)
        if i is None:
            return None
        return _trip(rec, self.name, i, f"{self.column} rose from {_num(v[i - 1])} to "
                     f"{_num(v[i])} (expected no {self.what})")


def _default_ranges() -> dict[str, tuple[float, float]]:
    """Sensor ranges of the DBC and each surface's command range (for its command and its
    position): read from contracts/ase_hil.dbc, the one source (a broken DBC fails here,
    loudly, as it fails the links)."""
    out = {f"y.{n}": signal_range(*can_codec.SENSOR_SIGNALS[n]) for n in SENSORS}
    for s in SURFACES:
        rng = signal_range(*can_codec.COMMAND_SIGNALS[s])
        out[f"u.{s}.cmd"] = rng
        out[f"u.{s}.pos"] = rng
    return out


@dataclass(frozen=True)
class OutOfRange:
    """Trips on the first sample outside its column's range, or not finite."""

    ranges: Mapping[str, tuple[float, float]] | None = None
    name: str = "out_of_range"

    def check(self, rec: Record) -> Trip | None:
        ranges = self.ranges if self.ranges is not None else _default_ranges()
        first: Trip | None = None
        for col, (lo, hi) in ranges.items():
            if col not in rec.columns:
                continue
            v = rec.column(col)
            bad = np.flatnonzero(~np.isfinite(v) | (v < lo) | (v > hi))
            if bad.size and (first is None or rec.t[bad[0]] < first.t):
                i = int(bad[0])
                first = _trip(rec, self.name, i, f"{col} = {_num(v[i])}, outside "
                              f"[{lo:g}, {hi:g}]")
        return first


DEFAULT_MONITORS: tuple[Monitor, ...] = (
    CycleTime(),
    OutOfRange(),
    CounterRise("crc_errors", "ctrl.crc_errors", "CRC errors at the controller"),
    CounterRise("counter_errors", "ctrl.counter_errors",
                "counter errors (stale, repeated or skipped samples) at the controller"),
    CounterRise("link_errors", "link.rx_errors", "receive errors at the plant"),
)


def run_monitors(rec: Record, monitors: Sequence[Monitor] = DEFAULT_MONITORS,
                 allow: Sequence[str] = ()) -> list[Trip]:
    """The trips of every monitor not named in `allow`, earliest first."""
    known = {m.name for m in monitors}
    unknown = [a for a in allow if a not in known]
    if unknown:
        raise QueryError(f"allow names unknown monitors {unknown} (known: {sorted(known)})")
    trips = [tr for m in monitors if m.name not in allow and (tr := m.check(rec)) is not None]
    return sorted(trips, key=lambda tr: tr.t)


__all__ = [
    "DEFAULT_MONITORS",
    "MODE",
    "TIP",
    "TIP_ENV",
    "Compare",
    "Cond",
    "CounterRise",
    "CycleTime",
    "EmptyWindowError",
    "Event",
    "ExpectationFailedError",
    "Hit",
    "Monitor",
    "MonitorTrippedError",
    "OutOfRange",
    "QueryError",
    "Record",
    "Row",
    "Signal",
    "Trip",
    "Window",
    "as_cond",
    "maximum",
    "run_monitors",
    "sig",
]
