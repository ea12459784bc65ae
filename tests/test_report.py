"""Plots and HTML report from synthetic data; CSV determinism."""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Any

import numpy as np

from ase_wire.names import DT
from hil.report import (
    fmt_value,
    key_instants,
    switch_on_time,
    switch_on_times,
    write_plots,
    write_report_html,
)
from hil.timeseries import read_timeseries_csv, write_timeseries_csv

T_ON = 2.0
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def synthetic_samples(closed: bool, n: int = 480) -> list[dict[str, Any]]:
    out = []
    for k in range(n):
        t = k * DT
        amp = 1.5 if not closed or t < T_ON else 1.5 * np.exp(-(t - T_ON) / 0.4)
        phase = 2 * np.pi * 5.6 * t
        cmd = 0.0 if not closed or t < T_ON else 4.0 * amp * np.cos(phase)
        out.append(
            {
                "k": k,
                "t": t,
                "y": {
                    "tip_accel_le": float(amp * np.sin(phase)),
                    "tip_accel_te": float(-0.7 * amp * np.sin(phase + 0.4)),
                    "fus_roll": 0.0,
                    "fus_yaw": 0.0,
                },
                "u_cmd": {
                    s: float(cmd * w)
                    for s, w in zip(
                        ("ail", "tef", "ilef", "olef"), (1.0, 0.5, 0.2, 0.3), strict=True
                    )
                },
                "u_pos": {
                    s: float(0.9 * cmd * w)
                    for s, w in zip(
                        ("ail", "tef", "ilef", "olef"), (1.0, 0.5, 0.2, 0.3), strict=True
                    )
                },
                "ctrl": {"mode": 2 if closed and t >= T_ON else 0, "id_state": 0, "id_error": 0.02},
                "link": {"cmd_fresh": True},
            }
        )
    return out


EVENTS = [
    {"k": 160, "t": T_ON, "kind": "switch_on", "detail": "growing oscillation"},
    {"k": 300, "t": 3.75, "kind": "damage", "detail": "hole 2"},
]


def columns(tmp_path: Path, closed: bool) -> dict[str, np.ndarray]:
    path = tmp_path / f"{'closed' if closed else 'open'}.csv"
    write_timeseries_csv(synthetic_samples(closed), path)
    return read_timeseries_csv(path)


def test_csv_is_deterministic(tmp_path: Path) -> None:
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    write_timeseries_csv(synthetic_samples(True), a)
    write_timeseries_csv(synthetic_samples(True), b)
    assert a.read_bytes() == b.read_bytes()
    digest = hashlib.sha256(a.read_bytes()).hexdigest()
    write_timeseries_csv(synthetic_samples(True), a)
    assert hashlib.sha256(a.read_bytes()).hexdigest() == digest


def test_plots_written(tmp_path: Path) -> None:
    closed, open_ = columns(tmp_path, True), columns(tmp_path, False)
    plots = write_plots(closed, open_, EVENTS, tmp_path / "run",
                        {"identified": T_ON + 0.1, "suppressed": T_ON + 0.9})
    # the fuselage attitudes hold still in these data: no fuselage plot
    assert [p.relative_to(tmp_path / "run").as_posix() for p in plots] == [
        "plots/tip_accel.png",
        "plots/surfaces.png",
        "plots/controller.png",
    ]
    for p in plots:
        data = p.read_bytes()
        assert data.startswith(PNG_MAGIC) and len(data) > 10_000
    assert switch_on_time(EVENTS) == T_ON


def test_every_switch_on_and_the_rigid_body_plot(tmp_path: Path) -> None:
    samples = synthetic_samples(True)
    for s in samples:  # a rigid-body roll of degrees: the fuselage plot appears
        s["y"]["fus_roll"] = 5.0 * min(1.0, s["t"] / 2.0)
    path = tmp_path / "rbf.csv"
    write_timeseries_csv(samples, path)
    events = [*EVENTS, {"k": 400, "t": 5.0, "kind": "switch_on", "detail": "again"}]
    assert switch_on_times(events) == [T_ON, 5.0]
    plots = write_plots(read_timeseries_csv(path), None, events, tmp_path / "run")
    assert [p.name for p in plots][-1] == "fuselage.png"
    assert plots[-1].read_bytes().startswith(PNG_MAGIC)


def test_key_instants_from_metrics() -> None:
    m = {"switch_on_t_s": 2.0, "identification_time_s": 0.05, "suppression_time_s": 0.8}
    assert key_instants({"metrics": m}) == {"identified": 2.05, "suppressed": 2.8}
    assert key_instants({"metrics": {"suppression_time_s": 0.8}}) == {}  # no switch-on
    assert key_instants({"metrics": {"switch_on_t_s": 1.0}}) == {}


def test_plots_without_open_loop_and_many_events(tmp_path: Path) -> None:
    closed = columns(tmp_path, True)
    many = [{"k": k, "t": k * DT, "kind": "crc_error", "detail": ""} for k in range(100)]
    plots = write_plots(closed, None, many, tmp_path)
    assert all(p.read_bytes().startswith(PNG_MAGIC) for p in plots)


def summary(passed: bool) -> dict[str, Any]:
    return {
        "scenario": "lco_case1 <b>",
        "link": "mavlink",
        "mode": "lockstep",
        "passed": passed,
        "events": [{"t": T_ON, "kind": "switch_on", "detail": "controller mode identifying"},
                   {"t": 3.0, "kind": "damage", "source": "timeline", "detail": "hole <2>"}],
        "metrics": {"suppression_time_s": 0.8125, "peak_tip_accel_g": 1.5, "missed": 0,
                    "switch_on_t_s": T_ON},
        "expectations": [
            {"name": "suppression_time_s <= 1.0", "limit": 1.0, "measured": 0.8125, "passed": True},
            {"name": "id_time_s <= 0.2", "limit": 0.2, "measured": 0.3125, "passed": passed},
        ],
        "timing": {"step_time_us": {"p50": 4.2, "p99": 9.75}, "deadline_misses": 0},
        "settings": {"seed": 7, "plant": {"case": "lco_case1", "noise": True}},
    }


def test_report_html(tmp_path: Path) -> None:
    run = tmp_path / "run"
    plots = write_plots(columns(tmp_path, True), columns(tmp_path, False), EVENTS, run)
    out = write_report_html(summary(False), plots, run / "report.html")
    doc = out.read_text()
    assert doc.startswith("<!DOCTYPE html>") and "<script" not in doc
    assert 'src="plots/tip_accel.png"' in doc and 'src="plots/surfaces.png"' in doc
    assert "lco_case1 &lt;b&gt;" in doc and "lco_case1 <b>" not in doc  # escaped
    assert 'class="verdict fail"' in doc
    assert doc.count('<span class="pass">PASS</span>') == 1
    assert doc.count('<span class="fail">FAIL</span>') == 1
    for text in (
        "suppression_time_s",
        "0.8125",
        "step_time_us.p99",
        "9.75",
        "plant.case",
        "mavlink",
        "lockstep",
    ):
        assert text in doc
    # key instants in plant time, in order: the switch-on, the suppression, the damage
    inst = doc[doc.index("Key instants"):doc.index("<h2>Metrics")]
    assert inst.index(">2.0000<") < inst.index(">2.8125<") < inst.index(">3.0000<")
    assert "suppressed" in inst and "hole &lt;2&gt;" in inst
    again = write_report_html(summary(False), plots, tmp_path / "again.html")
    assert 'src="run/plots/tip_accel.png"' in again.read_text()  # relative to the page
    assert doc == write_report_html(summary(False), plots, run / "report.html").read_text()


def test_report_html_pass_and_fmt() -> None:
    assert fmt_value(None) == "–" and fmt_value(True) == "true" and fmt_value(1 / 3) == "0.333333"
    assert fmt_value(np.int64(3)) == "3" and fmt_value([1, 2]) == "[1, 2]"
