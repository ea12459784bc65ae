"""A run's metrics and its verdict: every expectation of the scenario judged on the series.

`compute_metrics` turns a run's time series into the summary's metrics (switch-on,
identification and suppression times in plant time, peaks); `judge` gives one row per
expectation that applies to the run (closed or open loop) with its limit, measured value
and verdict. Pure functions of the recorded data: the orchestrator (run.py) calls them, they
never call it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ase_wire.names import (
    DT,
    ID_STATE_REFUSED,
    MODE_ACTIVE,
    MODE_IDENTIFYING,
    PICK_SOURCES,
    SURFACES,
)
from hil import metrics, rbf_baseline
from hil.scenario import Scenario
from hil.timeseries import column
from plant_server.case import load_case_ref
from rac.design import CASE_IDS


def _surface_rate(ts: Mapping[str, np.ndarray], s: str) -> np.ndarray:
    if f"u.{s}.rate" in ts:
        return np.asarray(ts[f"u.{s}.rate"], dtype=float)
    pos = np.asarray(ts[f"u.{s}.pos"], dtype=float)
    return np.concatenate(([0.0], np.diff(pos) / DT))


def compute_metrics(ts: dict[str, np.ndarray], closed: bool) -> dict[str, float]:
    t = ts["t"]
    tip = column(ts, "tip")
    env = metrics.envelope(tip, DT, 0.25)
    out: dict[str, float] = {
        "max_tip_accel_g": float(np.nanmax(tip)),
        "max_surface_deg": float(max(np.nanmax(np.abs(ts[f"u.{s}.pos"])) for s in SURFACES)),
        "max_surface_rate_deg_s": float(max(np.nanmax(np.abs(_surface_rate(ts, s)))
                                            for s in SURFACES)),
        "duration_s": float(t[-1] + DT),
    }
    final = metrics.lco_sustained(t, env, t[-1] - 2.0)
    out["final_envelope_g"] = float(final.mean)
    if not closed:
        out["lco_amplitude_g"] = float(final.mean)
        out["lco_amplitude_variation"] = float(final.rel_variation)
        return out
    mode = ts["ctrl.mode"]
    # The model gate refused the design (id_state REFUSED): a switch-on that commanded nothing
    t_refused = (metrics.first_time(t, ts["ctrl.id_state"] == ID_STATE_REFUSED)
                 if "ctrl.id_state" in ts else None)
    if t_refused is not None:
        out["model_refused_t_s"] = float(t_refused)
    t_on = metrics.first_time(t, (mode == 2) | (mode == 3))
    if t_on is None:
        return out
    out["switch_on_t_s"] = float(t_on)
    ts_abs = metrics.suppression_time(t, env, t_on, ratio=0.1)
    if ts_abs is not None:
        out["suppression_time_s"] = float(ts_abs - t_on)
    err = ts["ctrl.id_error"]
    t_id = metrics.first_time(t, (t >= t_on) & (err < 0.05))
    if t_id is not None:
        out["identification_time_s"] = float(t_id - t_on)
    return out


CASE_NAMES = {v: k for k, v in CASE_IDS.items()}


def _case_name(cid: float) -> str | None:
    if not np.isfinite(cid) or cid <= 0:
        return None
    return CASE_NAMES.get(int(cid), str(int(cid)))


def _distance(d: float) -> float | None:
    # -1 on the wire: no distance (no signature, no runner-up); an empty cell: no status
    return float(d) if np.isfinite(d) and d >= 0 else None


def pick_at_switch_on(ts: Mapping[str, np.ndarray]) -> dict[str, Any] | None:
    """Block 5's result for the run's first switch-on (summary.json "pick"): how the design
    was chosen (`source`: PICK_SOURCES), the design flown (`case`) and its signature distance,
    the design nearest the signature and its distance (how far the wing is from the
    database), the runner-up and its, and `t_s`, when the pick took that value. The
    controller resets its pick at a switch-on only, so the values are those of the last
    sample before the next switch-on (the pick settles some samples after the switch-on:
    block 5's window, the model gate's scan). None: never switched on, or no pick recorded
    (a controller without the extension fields sends source 0, none)."""
    if "ctrl.pick_source" not in ts or "ctrl.mode" not in ts:
        return None
    mode = np.asarray(ts["ctrl.mode"])
    on = (mode == MODE_IDENTIFYING) | (mode == MODE_ACTIVE)
    idx = np.flatnonzero(on)
    if not idx.size:
        return None
    k0 = int(idx[0])
    starts = np.flatnonzero(on[1:] & ~on[:-1]) + 1
    later = starts[starts > k0]
    end = int(later[0]) if later.size else len(mode)
    src = np.asarray(ts["ctrl.pick_source"])[k0:end]
    known = np.flatnonzero(np.isfinite(src))
    if not known.size:
        return None
    k = k0 + int(known[-1])
    cols = ("ctrl.pick_source", "ctrl.case_id", "ctrl.pick_distance", "ctrl.nearest_case_id",
            "ctrl.nearest_distance", "ctrl.runner_up_case_id", "ctrl.runner_up_distance")
    vals = [np.asarray(ts[c])[k] if c in ts else np.nan for c in cols]
    # when it took this value: the first sample of the period from which every field holds it
    same = np.ones(end - k0, dtype=bool)
    for c, v in zip(cols, vals, strict=True):
        if c in ts:
            col = np.asarray(ts[c])[k0:end]
            same &= (col == v) | (np.isnan(col) & np.isnan(v))
    differ = np.flatnonzero(~same[: k - k0 + 1])
    k_set = k0 + (int(differ[-1]) + 1 if differ.size else 0)
    source = int(vals[0])
    return {
        "source": PICK_SOURCES[source] if 0 <= source < len(PICK_SOURCES) else str(source),
        "t_s": float(np.asarray(ts["t"])[k_set]),
        "case": _case_name(vals[1]), "distance": _distance(vals[2]),
        "nearest_case": _case_name(vals[3]), "nearest_distance": _distance(vals[4]),
        "runner_up_case": _case_name(vals[5]), "runner_up_distance": _distance(vals[6]),
    }


def _event_time(events: Sequence[Mapping[str, Any]], kind: str) -> float | None:
    for ev in events:
        if ev.get("kind") == kind and ev.get("source") == "timeline" and not ev.get("skipped"):
            return float(ev["t"])
    return None


def _window_text(e: Any) -> str:
    if e.from_s is None and e.to_s is None:
        return ""
    lo = "start" if e.from_s is None else f"{e.from_s:g}"
    hi = "end" if e.to_s is None else f"{e.to_s:g}"
    return f", t in [{lo}, {hi}] s"


def _within_row(e: Any, label: str, meas: float | None, note: str | None = None
                ) -> dict[str, Any]:
    row = {"name": label, "limit": e.seconds, "measured": meas,
           "passed": meas is not None and e.seconds is not None and meas <= e.seconds}
    if note:
        row["note"] = note
    return row


def judge(scn: Scenario, m: dict[str, float], closed: bool,
          ts: Mapping[str, np.ndarray] | None = None,
          events: Sequence[Mapping[str, Any]] = (),
          ref: Mapping[str, np.ndarray] | None = None,
          rbf: tuple[Mapping[str, np.ndarray] | None, str] | None = None
          ) -> list[dict[str, Any]]:
    """One row per expectation that applies to this run (closed/open), with its verdict.

    `ts` is the run's series (needed by windows, events and signal expectations), `events`
    its events, `ref` the open-loop reference series, `rbf` the baseline rigid-body flight
    (rigid_body_match; `rbf_baseline_series`, computed here if needed and not given)."""
    rows: list[dict[str, Any]] = []
    for e in scn.expect:
        if (e.when == "closed" and not closed) or (e.when == "open" and closed):
            continue
        win = None
        if ts is not None:
            win = metrics.window_mask(ts["t"], e.from_s, e.to_s)
        if e.kind in ("suppressed_within", "identified_within") and e.after != "switch_on":
            rows.append(_after_event(e, ts, events))
        elif e.kind == "suppressed_within":
            meas = m.get("suppression_time_s")
            t_on = m.get("switch_on_t_s")
            if ts is not None and t_on is not None and (e.to_s is not None or e.ratio != 0.1):
                # the expectation's own ratio, and staying below until to_s (not the end)
                sel = metrics.window_mask(ts["t"], None, e.to_s)
                t_sup = metrics.suppression_time(ts["t"][sel], column(ts, "tip_env")[sel],
                                                 t_on, ratio=e.ratio)
                meas = None if t_sup is None else t_sup - t_on
            rows.append(_within_row(e, f"suppressed below {e.ratio:.0%} of peak within (s)"
                                       f"{_window_text(e)}", meas))
        elif e.kind == "identified_within":
            rows.append(_within_row(e, "identified (MPE error < 5 %) within (s)",
                                    m.get("identification_time_s")))
        elif e.kind == "switch_on_within":
            rows.append(_within_row(e, "switch-on within (s)", m.get("switch_on_t_s")))
        elif e.kind == "max_tip_accel_g":
            meas = (m["max_tip_accel_g"] if win is None or ts is None or win.all() else
                    metrics.statistic(column(ts, "tip")[win], "max"))
            rows.append({"name": f"max wing-tip acceleration (g){_window_text(e)}",
                         "limit": e.limit, "measured": meas,
                         "passed": meas is not None and e.limit is not None and meas <= e.limit})
        elif e.kind in ("max_surface_deg", "max_surface_rate_deg_s"):
            rows.append(_surface_row(e, m, ts, win))
        elif e.kind == "lco_amplitude_g":
            meas = m.get("lco_amplitude_g")
            rows.append({"name": "sustained LCO amplitude (g)", "limit": [e.low, e.high],
                         "measured": meas, "passed": meas is not None
                         and (e.low is None or meas >= e.low)
                         and (e.high is None or meas <= e.high)})
        elif e.kind == "rigid_body_match":
            if rbf is None and e.reference == "rbf_baseline" and ts is not None:
                rbf = rbf_baseline_series(scn, ts)
            rows.append(_rigid_body_row(e, ts, ref, win, rbf or (None, "")))
        elif e.kind == "signal":
            rows.append(_signal_row(e, ts, win))
    return rows


def _after_event(e: Any, ts: Mapping[str, np.ndarray] | None,
                 events: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    what = (f"suppressed below {e.ratio:.0%} of peak" if e.kind == "suppressed_within"
            else "identified (MPE error < 5 %)")
    label = f"{what} within (s) after {e.after}"
    t_ref = _event_time(events, e.after)
    if ts is None or t_ref is None:
        return _within_row(e, label, None, f"no {e.after} event in the run")
    t = ts["t"]
    if e.kind == "suppressed_within":
        t_sup = metrics.suppression_after(t, column(ts, "tip_env"), t_ref, e.ratio)
        return _within_row(e, label, None if t_sup is None else t_sup - t_ref)
    mode = ts["ctrl.mode"]
    on = (mode == 2) | (mode == 3)
    t_id = metrics.first_time(t, (t >= t_ref - 1e-9) & on & (ts["ctrl.id_error"] < 0.05))
    return _within_row(e, label, None if t_id is None else t_id - t_ref)


def _surface_row(e: Any, m: Mapping[str, float], ts: Mapping[str, np.ndarray] | None,
                 win: np.ndarray | None) -> dict[str, Any]:
    rate = e.kind == "max_surface_rate_deg_s"
    surfaces = (e.surface,) if e.surface else SURFACES
    label = (f"max surface {'rate (deg/s)' if rate else 'deflection (deg)'}"
             f"{' ' + e.surface if e.surface else ''}{_window_text(e)}")
    if ts is None:
        meas: float | None = m.get(e.kind)
    else:
        vals = [np.abs(_surface_rate(ts, s) if rate else np.asarray(ts[f"u.{s}.pos"]))
                for s in surfaces]
        if win is not None:
            vals = [v[win] for v in vals]
        meas = None if vals[0].size == 0 else float(max(np.max(v) for v in vals))
    return {"name": label, "limit": e.limit, "measured": meas,
            "passed": meas is not None and e.limit is not None and meas <= e.limit}


def rbf_baseline_series(scn: Scenario, ts: Mapping[str, np.ndarray]
                        ) -> tuple[dict[str, np.ndarray] | None, str]:
    """The baseline rigid-body flight on this run's stick (hil.rbf_baseline) with its time
    column, or None and why: computed once per run, for rigid_body_match and the plots."""
    if not scn.plant.fcs:
        return None, "the baseline FCS is off ([plant] fcs = false)"
    try:
        case = load_case_ref(scn.case_ref(scn.scenario.case))
        if case.fcs_k is None:
            return None, f"case {case.name} has no baseline FCS"
        out = rbf_baseline.response(case, column(ts, "pilot.stick_in"))
    except (OSError, ValueError, KeyError) as exc:
        return None, str(exc)
    out["t"] = np.asarray(ts["t"], dtype=float)
    return out, ""


def _rigid_body_row(e: Any, ts: Mapping[str, np.ndarray] | None,
                    ref: Mapping[str, np.ndarray] | None, win: np.ndarray | None,
                    rbf: tuple[Mapping[str, np.ndarray] | None, str]) -> dict[str, Any]:
    what = {"open_loop": "the open-loop reference",
            "rbf_baseline": "the baseline rigid-body flight"}.get(e.reference, e.reference)
    label = f"rigid-body response {e.signal}: RMS difference from {what} (ratio){_window_text(e)}"
    row: dict[str, Any] = {"name": label, "limit": e.limit, "measured": None, "passed": False}
    if ts is None:
        row["note"] = "no time series"
        return row
    y = column(ts, e.signal)
    if e.reference == "open_loop":
        if ref is None:
            row["note"] = "no open-loop reference run (flown without --no-reference only)"
            return row
        r = column(ref, e.signal)
    elif e.reference == "rbf_baseline":
        base, why = rbf
        if base is None or e.signal not in base:   # judged failed, with the reason
            row["note"] = f"no baseline rigid-body flight: {why or e.signal}"
            return row
        r = base[e.signal]
    else:
        r = column(ts, e.reference)
    n = min(y.size, r.size)
    sel = np.ones(n, dtype=bool) if win is None else win[:n]
    meas = metrics.rms_ratio(y[:n][sel], r[:n][sel])
    row.update({"measured": meas,
                "passed": meas is not None and e.limit is not None and meas <= e.limit})
    return row


def _signal_row(e: Any, ts: Mapping[str, np.ndarray] | None, win: np.ndarray | None
                ) -> dict[str, Any]:
    label = f"{e.stat}({e.signal}){_window_text(e)}"
    row: dict[str, Any] = {"name": label, "limit": [e.low, e.high], "measured": None,
                           "passed": False}
    if ts is None:
        row["note"] = "no time series"
        return row
    y = column(ts, e.signal)
    meas = metrics.statistic(y if win is None else y[win], e.stat)
    row.update({"measured": meas, "passed": meas is not None and not np.isnan(meas)
                and (e.low is None or meas >= e.low) and (e.high is None or meas <= e.high)})
    if meas is None:
        row["note"] = "no samples in the window"
    return row
