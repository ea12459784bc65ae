"""Run report: journal-style plots (matplotlib, Agg) and one static HTML page.

Plots are drawn on :class:`matplotlib.figure.Figure` with an Agg canvas, never through
pyplot, so no global backend state is touched and nothing needs a display.
"""

from __future__ import annotations

import html
import json
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any
from urllib.parse import quote

import matplotlib
import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ase_wire.names import DT
from hil import metrics
from hil.timeseries import SURFACES

Arrays = Mapping[str, np.ndarray]

SWITCH_ON_KINDS: frozenset[str] = frozenset({"switch_on", "engage"})
"""Event kinds drawn as the controller switch-on line."""

MAX_EVENT_LINES = 24
"""More events than this (e.g. one per bad frame) are not drawn one by one."""

_RC = {
    "font.family": "serif",
    "font.size": 9.0,
    "axes.labelsize": 9.0,
    "axes.titlesize": 9.0,
    "legend.fontsize": 8.0,
    "xtick.labelsize": 8.0,
    "ytick.labelsize": 8.0,
    "axes.linewidth": 0.8,
    "lines.linewidth": 0.9,
    "xtick.direction": "in",
    "ytick.direction": "in",
    "xtick.top": True,
    "ytick.right": True,
}

_PLOT_CAPTIONS = {
    "tip_accel.png": "Wing-tip accelerations (leading and trailing edge), open vs closed loop "
                     "(report Figures 8.2-8.16).",
    "surfaces.png": "Control-surface commands (dashed) and positions (solid), closed loop "
                    "(report Figures 8.3-8.17).",
    "controller.png": "The controller: wing-tip envelope against 10 % of its peak (the "
                      "suppression criterion), the MPE one-step prediction error against 5 % "
                      "(identification), and the mode.",
    "fuselage.png": "Fuselage roll and yaw attitude, open vs closed loop, and the baseline "
                    "rigid-body flight where the FCS flies (report Figures "
                    "9.x, the rigid-body case).",
}

"""The plant's sample time (80 Hz)."""

ENVELOPE_WINDOW_S = 0.25
"""The envelope of the rig's metrics (hil.judge.compute_metrics): the trailing 0.25 s peak."""

MODE_NAMES = ("off", "armed", "identifying", "active", "logged off", "fault")
"""CTRL_STATUS.Mode values 0..5 (firmware_c/include/rac/rac_types.h)."""

MARK_STYLE = {
    "identified": ("tab:green", "--"),
    "suppressed": ("tab:blue", "--"),
}
"""Instants from the run's metrics drawn on the time plots (plant time)."""

FUSELAGE_MIN_RANGE = 0.5
"""Below this range (deg) in both runs the fuselage attitudes hold still (their sensor noise
alone spans 0.06 deg): no fuselage plot. The rigid-body case moves them by degrees."""

_SURFACE_NAMES = {
    "ail": "aileron",
    "tef": "trailing-edge flap",
    "ilef": "inboard LE flap",
    "olef": "outboard LE flap",
}


def switch_on_times(events: Sequence[Mapping[str, Any]]) -> list[float]:
    """Plant times of every switch-on event (kind in :data:`SWITCH_ON_KINDS`), in order: a
    run that logs off (block 9) or is re-engaged switches on again."""
    return [float(ev["t"]) for ev in events
            if ev.get("kind") in SWITCH_ON_KINDS and _is_num(ev.get("t"))]


def switch_on_time(events: Sequence[Mapping[str, Any]]) -> float | None:
    """Plant time of the first switch-on event (kind in :data:`SWITCH_ON_KINDS`)."""
    times = switch_on_times(events)
    return times[0] if times else None


def key_instants(summary: Mapping[str, Any]) -> dict[str, float]:
    """Plant times of identification and suppression from a run's metrics (which state them
    after the first switch-on)."""
    m = summary.get("metrics") or {}
    t_on = m.get("switch_on_t_s")
    out: dict[str, float] = {}
    if not _is_num(t_on):
        return out
    for name, key in (("identified", "identification_time_s"),
                      ("suppressed", "suppression_time_s")):
        if _is_num(m.get(key)):
            out[name] = float(t_on) + float(m[key])
    return out


def _is_num(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def _figure(rows: int, height_in: float) -> tuple[Figure, list[Axes]]:
    fig = Figure(figsize=(6.5, height_in), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
    return fig, list(axes)


def _mark_events(axes: list[Axes], events: Sequence[Mapping[str, Any]],
                 marks: Mapping[str, float] | None = None) -> None:
    ons = switch_on_times(events)
    others = [e for e in events if e.get("kind") not in SWITCH_ON_KINDS and _is_num(e.get("t"))]
    for i, ax in enumerate(axes):
        for j, t_on in enumerate(ons):
            ax.axvline(t_on, color="tab:red", lw=1.0,
                       label="switch-on" if i == 0 and j == 0 else None)
        for name, t in (marks or {}).items():
            color, ls = MARK_STYLE.get(name, ("0.2", "--"))
            ax.axvline(t, color=color, lw=1.0, ls=ls, label=name if i == 0 else None)
        if len(others) <= MAX_EVENT_LINES:
            for j, ev in enumerate(others):
                ax.axvline(
                    float(ev["t"]),
                    color="0.45",
                    lw=0.8,
                    ls=":",
                    label="events" if i == 0 and j == 0 else None,
                )
    if others and len(others) <= MAX_EVENT_LINES:
        top = axes[0]
        for ev in others:
            top.annotate(
                str(ev.get("kind", "")),
                xy=(float(ev["t"]), 1.0),
                xycoords=("data", "axes fraction"),
                xytext=(2, -2),
                textcoords="offset points",
                rotation=90,
                va="top",
                fontsize=6.5,
                color="0.3",
            )


def _legend(fig: Figure, ax: Axes) -> None:
    handles, labels = ax.get_legend_handles_labels()
    if handles:  # above the panels, clear of the data and the event labels
        fig.legend(handles, labels, loc="outside upper center", ncol=min(len(handles), 4),
                   frameon=False)


def _save(fig: Figure, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=150, metadata={"Software": None})
    return path


def _tip_columns(data: Arrays) -> list[str]:
    return [c for c in data if c.startswith("y.") and "tip" in c]


def plot_tip_accel(
    closed: Arrays, open_: Arrays | None, events: Sequence[Mapping[str, Any]], path: Path,
    marks: Mapping[str, float] | None = None,
) -> Path:
    """Open- vs closed-loop wing-tip accelerations, one panel per tip sensor."""
    cols = _tip_columns(closed) or _tip_columns(open_ or {})
    if not cols:
        raise ValueError("no wing-tip accelerometer column (y.*tip*) to plot")
    with matplotlib.rc_context(_RC):
        fig, axes = _figure(len(cols), 1.9 * len(cols) + 0.6)
        for ax, col in zip(axes, cols, strict=True):
            if open_ is not None and col in open_:
                ax.plot(open_["t"], open_[col], color="0.55", lw=0.8, label="open loop")
            if col in closed:
                ax.plot(closed["t"], closed[col], color="black", lw=0.9, label="closed loop")
            edge = (
                "leading edge"
                if col.endswith("_le")
                else ("trailing edge" if col.endswith("_te") else col[2:])
            )
            ax.set_ylabel(f"tip accel., {edge} [g]")
            ax.grid(True, lw=0.3, color="0.85")
        _mark_events(axes, events, marks)
        _legend(fig, axes[0])
        axes[-1].set_xlabel("plant time [s]")
        return _save(fig, path)


def plot_surfaces(closed: Arrays, events: Sequence[Mapping[str, Any]], path: Path) -> Path:
    """The four surfaces' commands and positions in degrees, closed loop."""
    with matplotlib.rc_context(_RC):
        fig, axes = _figure(len(SURFACES), 6.4)
        for ax, s in zip(axes, SURFACES, strict=True):
            if f"u.{s}.cmd" in closed:
                ax.plot(
                    closed["t"],
                    closed[f"u.{s}.cmd"],
                    color="tab:blue",
                    ls="--",
                    lw=0.8,
                    label="command",
                )
            if f"u.{s}.pos" in closed:
                ax.plot(closed["t"], closed[f"u.{s}.pos"], color="black", lw=0.9, label="position")
            ax.set_ylabel(f"{s.upper()} [deg]")
            ax.set_title(_SURFACE_NAMES[s], loc="left", pad=2)
            ax.grid(True, lw=0.3, color="0.85")
        _mark_events(axes, events)
        _legend(fig, axes[0])
        axes[-1].set_xlabel("plant time [s]")
        return _save(fig, path)


def _tip_envelope(data: Arrays) -> np.ndarray | None:
    cols = _tip_columns(data)
    if not cols:
        return None
    tip = np.max(np.abs(np.vstack([np.asarray(data[c], dtype=float) for c in cols])), axis=0)
    return metrics.envelope(tip, DT, ENVELOPE_WINDOW_S)


def plot_controller(closed: Arrays, open_: Arrays | None, events: Sequence[Mapping[str, Any]],
                    path: Path, marks: Mapping[str, float] | None = None) -> Path:
    """What the metrics are read from: the wing-tip envelope (trailing 0.25 s peak of the
    larger tip) with 10 % of its peak, the MPE prediction error with 5 %, and the mode."""
    t = np.asarray(closed["t"], dtype=float)
    with matplotlib.rc_context(_RC):
        fig, axes = _figure(3, 5.6)
        ax = axes[0]
        env_open = _tip_envelope(open_) if open_ is not None else None
        if env_open is not None:
            ax.plot(open_["t"], env_open, color="0.55", lw=0.8, label="open loop")  # type: ignore[index]
        env = _tip_envelope(closed)
        if env is not None:
            ax.plot(t, env, color="black", lw=0.9, label="closed loop")
            peak = float(np.nanmax(env)) if env.size else 0.0
            if peak > 0:
                ax.axhline(0.1 * peak, color="tab:blue", lw=0.7, ls=":",
                           label="10 % of the closed-loop peak")
        ax.set_ylabel("tip envelope [g]")
        ax.grid(True, lw=0.3, color="0.85")
        ax = axes[1]
        if "ctrl.id_error" in closed:
            err = np.asarray(closed["ctrl.id_error"], dtype=float)
            ax.semilogy(t, np.clip(err, 1e-4, None), color="black", lw=0.9)
            ax.axhline(0.05, color="tab:green", lw=0.7, ls=":")
        ax.set_ylabel("MPE error [-]")
        ax.grid(True, lw=0.3, color="0.85")
        ax = axes[2]
        if "ctrl.mode" in closed:
            ax.step(t, np.asarray(closed["ctrl.mode"], dtype=float), where="post",
                    color="black", lw=0.9)
        ax.set_yticks(range(len(MODE_NAMES)), MODE_NAMES)
        ax.set_ylim(-0.5, len(MODE_NAMES) - 0.5)
        ax.set_ylabel("mode")
        ax.grid(True, lw=0.3, color="0.85")
        _mark_events(axes, events, marks)
        _legend(fig, axes[0])
        axes[-1].set_xlabel("plant time [s]")
        return _save(fig, path)


def _fuselage_columns(closed: Arrays, open_: Arrays | None) -> list[str]:
    out = []
    for c in ("y.fus_roll", "y.fus_yaw"):
        ranges = [float(np.ptp(d[c])) for d in (closed, open_ or {}) if c in d and len(d[c])]
        if ranges and max(ranges) > FUSELAGE_MIN_RANGE:
            out.append(c)
    return out


def plot_fuselage(closed: Arrays, open_: Arrays | None, events: Sequence[Mapping[str, Any]],
                  path: Path, cols: Sequence[str], baseline: Arrays | None = None) -> Path:
    """Fuselage roll and yaw attitude, open vs closed loop (the rigid-body case), and the
    baseline rigid-body flight without the flexible states (report Figure 9.6) if given."""
    with matplotlib.rc_context(_RC):
        fig, axes = _figure(len(cols), 1.9 * len(cols) + 0.6)
        for ax, col in zip(axes, cols, strict=True):
            if open_ is not None and col in open_:
                ax.plot(open_["t"], open_[col], color="0.55", lw=0.8, label="open loop")
            if baseline is not None and col in baseline:
                ax.plot(baseline["t"], baseline[col], color="tab:blue", lw=0.9, ls="--",
                        label="baseline RBF (no flexible states)")
            ax.plot(closed["t"], closed[col], color="black", lw=0.9, label="closed loop")
            ax.set_ylabel(f"{col[6:]} [deg]")
            ax.grid(True, lw=0.3, color="0.85")
        _mark_events(axes, events)
        _legend(fig, axes[0])
        axes[-1].set_xlabel("plant time [s]")
        return _save(fig, path)


def write_plots(
    closed: Arrays,
    open_: Arrays | None,
    events: Sequence[Mapping[str, Any]],
    out_dir: str | Path,
    marks: Mapping[str, float] | None = None,
    baseline: Arrays | None = None,
) -> list[Path]:
    """Write ``<out_dir>/plots/``: ``tip_accel.png``, ``surfaces.png``, ``controller.png``
    (when the closed-loop run recorded the controller) and ``fuselage.png`` (when the
    fuselage attitudes move: the rigid-body case).

    ``closed`` / ``open_`` are column dicts as from :func:`hil.timeseries.read_timeseries_csv`
    (``open_`` None when no open-loop run was made); ``events`` are event payloads, every
    one of kind ``switch_on``/``engage`` drawn as a switch-on line; ``marks`` are named
    plant times (:func:`key_instants`: identified, suppressed) drawn as lines too;
    ``baseline`` the baseline rigid-body flight's fuselage columns (hil.rbf_baseline) for
    ``fuselage.png``.
    """
    plots = Path(out_dir) / "plots"
    out = [
        plot_tip_accel(closed, open_, events, plots / "tip_accel.png", marks),
        plot_surfaces(closed, events, plots / "surfaces.png"),
    ]
    if "ctrl.mode" in closed and "t" in closed:
        out.append(plot_controller(closed, open_, events, plots / "controller.png", marks))
    fus = _fuselage_columns(closed, open_)
    if fus:
        out.append(plot_fuselage(closed, open_, events, plots / "fuselage.png", fus, baseline))
    return out


# --------------------------------------------------------------------------- HTML

_CSS = """
body{font-family:Georgia,'Times New Roman',serif;max-width:60rem;margin:2rem auto;
padding:0 1rem;color:#111;line-height:1.4}
h1{font-size:1.5rem;margin-bottom:.2rem}h2{font-size:1.15rem;margin-top:2rem;
border-bottom:1px solid #ccc}
table{border-collapse:collapse;margin:.5rem 0;font-size:.92rem}
th,td{border:1px solid #ccc;padding:.25rem .6rem;text-align:left;vertical-align:top}
th{background:#f2f2f2}td.num{text-align:right;font-variant-numeric:tabular-nums}
.pass{color:#0a6b1f;font-weight:bold}.fail{color:#b00020;font-weight:bold}
.verdict{display:inline-block;padding:.15rem .6rem;border-radius:.25rem;color:#fff}
.verdict.pass{background:#0a6b1f;color:#fff}.verdict.fail{background:#b00020;color:#fff}
figure{margin:1rem 0}img{max-width:100%}figcaption{font-size:.9rem;color:#444}
""".strip()


def fmt_value(x: Any) -> str:
    """Text of a value in the report (floats to 6 significant digits)."""
    if x is None:
        return "–"
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    if isinstance(x, (float, np.floating)):
        return f"{float(x):.6g}"
    if isinstance(x, (dict, list, tuple)):
        return json.dumps(x, sort_keys=True, default=str)
    return str(x)


CONTROLLER_TIMING = ("steps", "deadline_misses", "ticks_skipped", "wake_err_us_p50",
                     "wake_err_us_p99", "wake_err_us_max", "step_us_p50", "step_us_p99",
                     "step_us_max", "sensor_timeouts", "stale", "counter_errors", "crc_errors",
                     "foreign_sensor", "param_sets", "param_refused")
"""What the report shows of the controller's stop line (summary.json keeps all of it)."""


def _report_timing(timing: dict[str, Any]) -> dict[str, Any]:
    ctrl = timing.get("controller")
    if not isinstance(ctrl, dict):
        return timing
    return {**timing, "controller": {k: ctrl[k] for k in CONTROLLER_TIMING if k in ctrl}}


def _flatten(d: Mapping[str, Any], prefix: str = "") -> list[tuple[str, Any]]:
    out: list[tuple[str, Any]] = []
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, Mapping) and v:
            out.extend(_flatten(v, key + "."))
        else:
            out.append((key, v))
    return out


def _td(x: Any) -> str:
    num = isinstance(x, (int, float, np.number)) and not isinstance(x, bool)
    return (
        f'<td class="num">{html.escape(fmt_value(x))}</td>'
        if num
        else (f"<td>{html.escape(fmt_value(x))}</td>")
    )


def _kv_table(rows: list[tuple[str, Any]], head: tuple[str, str]) -> str:
    if not rows:
        return "<p>None.</p>"
    body = "".join(f"<tr><th>{html.escape(k)}</th>{_td(v)}</tr>" for k, v in rows)
    return (
        f"<table><thead><tr><th>{html.escape(head[0])}</th><th>{html.escape(head[1])}"
        f"</th></tr></thead><tbody>{body}</tbody></table>"
    )


def _verdict(passed: Any) -> str:
    return '<span class="pass">PASS</span>' if passed is True else '<span class="fail">FAIL</span>'


def _expectations_table(exps: Sequence[Mapping[str, Any]]) -> str:
    if not exps:
        return "<p>No expectations.</p>"
    rows = "".join(
        f"<tr><td>{html.escape(str(e.get('name', '?')))}</td>{_td(e.get('limit'))}"
        f"{_td(e.get('measured'))}<td>{_verdict(e.get('passed'))}</td></tr>"
        for e in exps
    )
    return (
        "<table><thead><tr><th>expectation</th><th>limit</th><th>measured</th>"
        f"<th>result</th></tr></thead><tbody>{rows}</tbody></table>"
    )


def _instants_table(summary: Mapping[str, Any]) -> str:
    """Timeline events, every switch-on, identification and suppression, in time order."""
    rows: list[tuple[float, str, str]] = []
    for ev in summary.get("events") or []:
        if not _is_num(ev.get("t")):
            continue
        if ev.get("kind") in SWITCH_ON_KINDS:
            rows.append((float(ev["t"]), "switch-on", str(ev.get("detail", ""))))
        elif ev.get("source") == "timeline":
            rows.append((float(ev["t"]), str(ev.get("kind", "")), str(ev.get("detail", ""))))
    m = summary.get("metrics") or {}
    for name, t in key_instants(summary).items():
        key = "identification_time_s" if name == "identified" else "suppression_time_s"
        rows.append((t, name, f"{float(m[key]):.4f} s after the first switch-on"))
    if not rows:
        return "<p>No events.</p>"
    rows.sort(key=lambda r: r[0])
    body = "".join(f'<tr><td class="num">{t:.4f}</td><td>{html.escape(k)}</td>'
                   f"<td>{html.escape(d)}</td></tr>" for t, k, d in rows)
    return f"<table><tr><th>t (s)</th><th>what</th><th>detail</th></tr>{body}</table>"


def _figures(plots: Sequence[Path], base: Path) -> str:
    parts = []
    for p in plots:
        rel = Path(os.path.relpath(Path(p).resolve(), base.resolve())).as_posix()
        cap = _PLOT_CAPTIONS.get(Path(p).name, Path(p).stem.replace("_", " "))
        parts.append(
            f'<figure><img src="{html.escape(quote(rel))}" alt="{html.escape(cap)}">'
            f"<figcaption>{html.escape(cap)}</figcaption></figure>"
        )
    return "\n".join(parts) if parts else "<p>No plots.</p>"


def write_report_html(
    summary: Mapping[str, Any], plots: Sequence[Path], out_path: str | Path
) -> Path:
    """Write a self-contained static HTML report (inline CSS, no JavaScript).

    Plots are linked with paths relative to the page, so the run directory can be moved
    or archived as a whole.  Output depends only on the inputs (no timestamps).
    """
    out = Path(out_path)
    out.parent.mkdir(parents=True, exist_ok=True)
    scenario = str(summary.get("scenario", "?"))
    passed = summary.get("passed") is True
    title = f"ase-hil run report: {scenario}"
    verdict_cls = "pass" if passed else "fail"
    doc = f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{html.escape(title)}</title>
<style>
{_CSS}
</style>
</head>
<body>
<h1>{html.escape(title)}</h1>
<p><span class="verdict {verdict_cls}">{"PASS" if passed else "FAIL"}</span>
 link <b>{html.escape(fmt_value(summary.get("link")))}</b>,
 mode <b>{html.escape(fmt_value(summary.get("mode")))}</b></p>
<h2>Expectations</h2>
{_expectations_table(summary.get("expectations") or [])}
<h2>Key instants (plant time)</h2>
{_instants_table(summary)}
<h2>Metrics</h2>
{_kv_table(sorted((summary.get("metrics") or {}).items()), ("metric", "value"))}
<h2>Plots</h2>
{_figures(plots, out.parent)}
<h2>Timing</h2>
{_kv_table(_flatten(_report_timing(summary.get("timing") or {})), ("statistic", "value"))}
<h2>Settings</h2>
{_kv_table(_flatten(summary.get("settings") or {}), ("setting", "value"))}
</body>
</html>
"""
    out.write_text(doc, encoding="utf-8")
    return out
