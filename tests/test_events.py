"""The scenario timeline: validation errors ("file:line: field 'x': msg", exit 2), overrides,
and the plant-side fault mechanics (stuck actuator, Dryden gust, case switch)."""

from __future__ import annotations

import dataclasses
import json
import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from ase_wire.names import DT
from hil.run import RunOptions, ScenarioRunError, prepare_scenario
from hil.scenario import (
    EVENT_KINDS,
    ScenarioError,
    event_sample,
    load_scenario,
    with_overrides,
)
from plant_server.case import load_case, save_case
from plant_server.dynamics import DrydenGust, PlantDynamics

ROOT = Path(__file__).resolve().parents[1]
BASE = (ROOT / "scenarios" / "lco_case1.toml").read_text()
HEAD = BASE.split("[[expect]]")[0]          # header, initial state, controller


def judged_by_nothing(head: str, body: str) -> str:
    """A test scenario without [[expect]] says so (the checker refuses it otherwise)."""
    if "[[expect]]" not in body:
        head = head.replace("\n[scenario]\n", "\n[scenario]\nexpect_nothing = true\n", 1)
    return head + body


def write(tmp_path: Path, body: str, head: str = HEAD, name: str = "s.toml") -> Path:
    p = tmp_path / name
    p.write_text(judged_by_nothing(head, body))
    return p


def error_of(path: Path) -> str:
    with pytest.raises(ScenarioError) as exc:
        load_scenario(path)
    return str(exc.value)


def line_of(path: Path, text: str, nth: int = 0) -> int:
    lines = [i for i, ln in enumerate(path.read_text().splitlines(), 1) if text in ln]
    return lines[nth]


TWO_EVENTS = """
[[event]]
t = 3.0
kind = "impulse"
surface = "ail"
amplitude_deg = 1.0

[[event]]
t = 4.0
kind = "doublet"
surface = "flap"
amplitude_deg = 1.0
duration_s = 0.2
"""


def test_error_names_file_line_and_field_of_the_right_event(tmp_path: Path) -> None:
    p = write(tmp_path, TWO_EVENTS)
    msg = error_of(p)
    # the second [[event]]'s surface, not the first one's
    assert msg.startswith(f"{p}:{line_of(p, 'surface = ', 1)}: field 'event[1].surface': ")
    assert "'ail', 'tef', 'ilef' or 'olef'" in msg


def test_unknown_kind_lists_the_kinds(tmp_path: Path) -> None:
    p = write(tmp_path, '\n[[event]]\nt = 1.0\nkind = "earthquake"\n')
    msg = error_of(p)
    assert msg.startswith(f"{p}:{line_of(p, '[[event]]')}: field 'event[0]': ")
    assert "earthquake" in msg and "sensor_dropout" in msg


@pytest.mark.parametrize(("body", "field", "needle"), [
    ('t = 1.0\nkind = "sensor_dropout"\nsensor = "tip_accel_le"\n', "event[0].duration_s",
     "Field required"),
    ('t = 1.0\nkind = "noise_burst"\nsensor = "tip_accel_le"\nduration_s = 0.5\n'
     'magnitude = -1.0\n', "event[0].magnitude", "greater than 0"),
    ('t = 1.0\nkind = "loss_of_effectiveness"\nsurface = "ail"\nfactor = 1.5\n',
     "event[0].factor", "less than 1"),
    ('t = -1.0\nkind = "pilot_engage"\n', "event[0].t", "greater than or equal to 0"),
    ('t = 1.0\nkind = "bias"\nsensor = "tip_accel_le"\nmagnitude = 0.1\nsize = 2\n',
     "event[0].size", "Extra inputs are not permitted"),
    ('t = 1.0\nkind = "doublet"\nsurface = "ail"\namplitude_deg = 1.0\nduration_s = 0.0125\n',
     "event[0].duration_s", "at least two samples"),
])
def test_field_errors(tmp_path: Path, body: str, field: str, needle: str) -> None:
    p = write(tmp_path, "\n[[event]]\n" + body)
    msg = error_of(p)
    assert f"field '{field}'" in msg and needle in msg
    assert msg.startswith(f"{p}:")


@pytest.mark.parametrize(("body", "key", "needle"), [
    ('t = 9.0\nkind = "pilot_disengage"\n', "t = 9.0", "not inside the run (duration_s = 8 s)"),
    ('t = 1.0\nkind = "damage"\ncase = "no_such_case"\n', 'case = "no_such',
     "no model case 'no_such_case'"),
    ('t = 1.0\nkind = "controller_restart"\n', 'kind = "controller_restart"',
     "without an earlier controller_kill"),
])
def test_semantic_errors(tmp_path: Path, body: str, key: str, needle: str) -> None:
    p = write(tmp_path, "\n[[event]]\n" + body)
    msg = error_of(p)
    assert needle in msg
    assert msg.startswith(f"{p}:{line_of(p, key)}: field 'event[0].")


def test_gust_is_rejected_on_a_case_without_a_gust_input(tmp_path: Path) -> None:
    # lco_rbf (the anti-symmetric half-aircraft) has no vertical-gust input column
    p = write(tmp_path, '\n[[event]]\nt = 1.0\nkind = "gust"\nintensity_m_s = 3.0\n',
              HEAD.replace('case = "lco_case1"', 'case = "lco_rbf"'))
    msg = error_of(p)
    assert "has no gust input column" in msg
    line = line_of(p, 'kind = "gust"')
    assert msg.startswith(f"{p}:{line}: field 'event[0].kind'")


def test_can_error_frames_are_rejected_on_the_mavlink_link(tmp_path: Path) -> None:
    body = '\n[[event]]\nt = 1.0\nkind = "can_error_frames"\nduration_s = 0.5\n'
    p = write(tmp_path, body, HEAD.replace('link = "can"', 'link = "mavlink"'))
    assert "needs the can link; this scenario's link is 'mavlink'" in error_of(p)
    # on a can scenario it loads, but --link mavlink rejects it at run time (exit 2)
    q = write(tmp_path, body, name="can.toml")
    load_scenario(q)
    with pytest.raises(ScenarioRunError, match=r"can\.toml:\d+: field 'event\[0\]\.kind': "
                                                "'can_error_frames' needs the can link"):
        prepare_scenario(RunOptions(scenario_path=q, link="mavlink"))


def test_damage_case_must_keep_the_state_dimension(tmp_path: Path) -> None:
    case = load_case("lco_case1")
    n = case.n_states
    small = dataclasses.replace(
        case, name="small", n_lag=0, a=case.a[:n - 1, :n - 1], b_pos=case.b_pos[:n - 1],
        b_rate=case.b_rate[:n - 1], c=case.c[:, :n - 1], b_gust=None, d_gust=None)
    save_case(small, tmp_path)
    p = write(tmp_path, '\n[[event]]\nt = 1.0\nkind = "store_change"\ncase = "small.json"\n')
    msg = error_of(p)
    assert "field 'event[0].case'" in msg and f"has {n - 1} states" in msg
    line = line_of(p, 'case = "small.json"')
    assert msg.startswith(f"{p}:{line}:")


def test_expectation_errors(tmp_path: Path) -> None:
    p = write(tmp_path, '\n[[expect]]\nkind = "suppressed_within"\nratio = 0.1\n')
    assert "field 'expect[0]': 'suppressed_within' needs 'seconds'" in error_of(p)
    p = write(tmp_path, '\n[[expect]]\nkind = "signal"\nsignal = "y.nope"\nhigh = 1.0\n')
    msg = error_of(p)
    assert "field 'expect[0].signal': no column 'y.nope'" in msg
    assert msg.startswith(f"{p}:{line_of(p, 'signal = ')}:")
    p = write(tmp_path, '\n[[expect]]\nkind = "suppressed_within"\nseconds = 2.0\n'
                        'after = "damage"\n')
    assert "'damage' is neither 'switch_on' nor the kind of an event" in error_of(p)


def test_every_kind_loads_in_a_full_timeline(tmp_path: Path) -> None:
    save_case(dataclasses.replace(load_case("lco_case1"), name="other"), tmp_path)
    body = """
[[event]]
t = 0.5
kind = "damage"
case = "lco_case1"
[[event]]
t = 0.6
kind = "store_change"
case = "other.json"
[[event]]
t = 1.0
kind = "impulse"
surface = "tef"
amplitude_deg = 2.0
duration_s = 0.05
[[event]]
t = 1.1
kind = "doublet"
surface = "ail"
amplitude_deg = 1.0
duration_s = 0.2
[[event]]
t = 1.25
kind = "gust"
intensity_m_s = 2.0
duration_s = 0.5
[[event]]
t = 1.3
kind = "sensor_dropout"
sensor = "tip_accel_le"
duration_s = 0.1
[[event]]
t = 1.4
kind = "noise_burst"
sensor = "tip_accel_te"
duration_s = 0.1
magnitude = 0.1
[[event]]
t = 1.5
kind = "bias"
sensor = "fus_roll"
magnitude = 0.5
duration_s = 1.0
[[event]]
t = 1.6
kind = "actuator_stuck"
surface = "olef"
duration_s = 0.5
[[event]]
t = 1.7
kind = "loss_of_effectiveness"
surface = "ilef"
factor = 0.5
[[event]]
t = 1.8
kind = "can_error_frames"
duration_s = 0.1
[[event]]
t = 1.9
kind = "bus_silence"
duration_s = 0.1
[[event]]
t = 2.0
kind = "controller_kill"
[[event]]
t = 2.5
kind = "controller_restart"
[[event]]
t = 3.0
kind = "pilot_disengage"
[[event]]
t = 3.5
kind = "pilot_engage"

[[expect]]
kind = "suppressed_within"
seconds = 2.0
after = "bus_silence_end"
"""
    scn = load_scenario(write(tmp_path, body))
    kinds = {e.kind for e in scn.event}
    assert kinds == set(EVENT_KINDS) - {"stick"}   # stick: test_stick_needs_the_fcs
    ev = scn.plant_events()
    assert [e["t"] for e in ev] == sorted(e["t"] for e in ev)
    assert Path(next(e["case"] for e in ev if e["kind"] == "store_change")).is_absolute()


def test_stick_needs_the_fcs(tmp_path: Path) -> None:
    """The pilot's stick acts through the baseline FCS: on a case without one, or with it
    switched off, a stick event is an error naming the event, not a silent no-op."""
    stick = '\n[[event]]\nt = 1.0\nkind = "stick"\namplitude_in = 0.2\n'
    msg = error_of(write(tmp_path, stick))
    assert "field 'event[0].kind': stick:" in msg and "'lco_case1' has none" in msg
    rbf = (ROOT / "scenarios" / "lco_rbf.toml").read_text().split("[[event]]")[0]
    scn = load_scenario(write(tmp_path, stick, head=rbf))
    assert scn.plant.fcs and [e.kind for e in scn.event] == ["stick"]
    off = rbf.replace("[controller]", "[plant]\nfcs = false\n\n[controller]")
    assert "which [plant] fcs = false switches off" in error_of(write(tmp_path, stick, off))
    p = write(tmp_path, '\n[[expect]]\nkind = "rigid_body_match"\nsignal = "y.fus_roll"\n'
                        'limit = 0.1\nreference = "rbf_baseline"\n')
    assert "rbf_baseline: case 'lco_case1' has no rigid-body states" in error_of(p)


def test_overrides_are_validated_like_the_file(tmp_path: Path) -> None:
    scn = load_scenario(ROOT / "scenarios" / "lco_case1.toml")
    new = with_overrides(scn, duration_s=4.0, params={"fade_time_s": 0.5},
                         events=[{"t": 1.0, "kind": "pilot_disengage"}])
    assert new.scenario.duration_s == 4.0 and new.controller.params == {
        "switch_on_g": 1.5, "osc_g": 1.5, "fade_time_s": 0.5}
    assert [e.kind for e in new.event] == ["pilot_disengage"]
    with pytest.raises(ScenarioError, match=r"<overrides>: field 'event\[0\]\.sensor'"):
        with_overrides(scn, events=[{"t": 1.0, "kind": "bias", "sensor": "pitot",
                                     "magnitude": 1.0}])
    with pytest.raises(ScenarioError, match=r"<overrides>: field 'event\[0\]\.t': t = 5 s is "
                                            r"not inside the run"):
        with_overrides(scn, duration_s=4.0, events=[{"t": 5.0, "kind": "pilot_engage"}])


def test_event_sample_is_the_first_sample_at_or_after_t() -> None:
    assert event_sample(0.0) == 0
    assert event_sample(3.0) == 240
    assert event_sample(3.001) == 241
    assert event_sample(2.9999999) == 240       # float noise from a text value


def test_broken_event_exits_2_with_one_clear_message(tmp_path: Path) -> None:
    p = write(tmp_path, TWO_EVENTS)
    res = subprocess.run([str(ROOT / ".venv" / "bin" / "hil"), "run", str(p), "--link",
                          "mavlink", "--out", str(tmp_path / "o")], capture_output=True,
                         text=True, timeout=60, cwd=ROOT)
    assert res.returncode == 2
    assert res.stderr.strip().splitlines() == [
        f"hil run: {p}:{line_of(p, 'surface = ', 1)}: field 'event[1].surface': Input should "
        "be 'ail', 'tef', 'ilef' or 'olef'"]


def test_can_only_event_on_mavlink_override_exits_2(tmp_path: Path) -> None:
    p = write(tmp_path, '\n[[event]]\nt = 1.0\nkind = "can_error_frames"\nduration_s = 0.5\n')
    res = subprocess.run([str(ROOT / ".venv" / "bin" / "hil"), "run", str(p), "--link",
                          "mavlink", "--out", str(tmp_path / "o")], capture_output=True,
                         text=True, timeout=60, cwd=ROOT)
    assert res.returncode == 2
    assert "needs the can link" in res.stderr and "Traceback" not in res.stderr


# ----------------------------------------------------------------------------- plant mechanics



def test_stuck_surface_holds_and_releases() -> None:
    plant = PlantDynamics(load_case("lco_case1"), DT, noise=False)
    for _ in range(10):
        plant.step(np.array([5.0, 0, 0, 0]))
    pos = float(plant.surface_pos_deg[0])
    plant.set_stuck(0, pos)
    for _ in range(20):
        plant.step(np.array([-20.0, 3.0, 0, 0]))
        assert plant.surface_pos_deg[0] == pytest.approx(pos, abs=1e-12)
        assert plant.surface_rate_deg_s[0] == 0.0
    assert plant.surface_pos_deg[1] > 0.5                   # the others still move
    plant.set_stuck(0, None)
    plant.step(np.array([-20.0, 0, 0, 0]))
    assert plant.surface_pos_deg[0] < pos


def test_set_case_keeps_the_state() -> None:
    case = load_case("lco_case1")
    a, b = PlantDynamics(case, DT, noise=False), PlantDynamics(case, DT, noise=False)
    for p in (a, b):
        p.set_modal_state(np.array([0.0, 0.004, 0.0]), np.zeros(3))
    for k in range(200):
        if k == 100:
            b.set_case(case)                                 # lco_case1 -> lco_case1
        a.step(np.zeros(4))
        b.step(np.zeros(4))
    np.testing.assert_allclose(a.z, b.z, rtol=1e-12, atol=1e-15)


def test_dryden_gust_has_its_intensity_and_drives_a_gust_column() -> None:
    g = DrydenGust(2.0, 533.4, 306.0, DT, np.random.default_rng(3))
    w = np.array([g.step() for _ in range(80 * 600)])
    assert abs(w.std() / 2.0 - 1) < 0.1 and abs(w.mean()) < 0.3
    assert PlantDynamics(load_case("lco_case1"), DT).gust_supported
    assert not PlantDynamics(load_case("lco_rbf"), DT).gust_supported
    case = dataclasses.replace(load_case("lco_case1"), b_gust=None, d_gust=None)
    assert not PlantDynamics(case, DT).gust_supported
    col = np.zeros(case.n_states)
    col[case.n_modes + 1] = 0.05                             # the hump mode's acceleration
    gusty = dataclasses.replace(case)
    object.__setattr__(gusty, "b_gust", col)                 # a case built with a gust input
    plant = PlantDynamics(gusty, DT, noise=False)
    assert plant.gust_supported
    for _ in range(40):
        plant.step(np.zeros(4), gust_mps=3.0)
    assert abs(plant.z[case.n_modes + 1]) > 1e-4


def test_plant_rejects_events_it_cannot_fly(tmp_path: Path) -> None:
    cfg = {"case": "lco_case1", "duration_s": 1.0, "seed": 1, "mode": "lockstep",
           "run_id": "x", "zenoh_connect": "tcp/127.0.0.1:1",
           "link": {"kind": "mavlink", "plant_port": 1, "controller_port": 2},
           "events": [{"t": 0.5, "kind": "can_error_frames", "duration_s": 0.1}]}
    path = tmp_path / "cfg.json"
    path.write_text(json.dumps(cfg))
    from plant_server.server import main

    assert main([str(path)]) == 2


# ----------------------------------------------------------------------------- expectations

def _judge(expect: list[dict[str, Any]], ts: dict[str, np.ndarray],
           events: list[dict[str, Any]] | None = None,
           ref: dict[str, np.ndarray] | None = None) -> list[dict[str, Any]]:
    from hil.judge import compute_metrics, judge
    from hil.scenario import parse_scenario

    doc = {"scenario": {"name": "x", "case": "lco_case1", "duration_s": 10.0},
           "event": [{"t": 4.0, "kind": "bias", "sensor": "tip_accel_le", "magnitude": 0.1,
                      "duration_s": 1.0}],
           "expect": expect}
    scn = parse_scenario(doc)
    return judge(scn, compute_metrics(ts, True), True, ts, events or [], ref)


def _series(n: int = 800) -> dict[str, np.ndarray]:
    k = np.arange(n)
    t = k / 80
    amp = np.where(t < 2.0, 1.0, np.where(t < 4.0, 0.05, np.where(t < 6.0, 1.0, 0.02)))
    ts = {"t": t, "k": k, "y.tip_accel_le": amp * np.sin(2 * np.pi * 5.6 * t),
          "y.tip_accel_te": np.zeros(n), "y.fus_roll": np.sin(t), "ctrl.mode": np.full(n, 3.0),
          "ctrl.id_error": np.where(t < 4.5, 0.5, 0.01)}
    for s in ("ail", "tef", "ilef", "olef"):
        ts[f"u.{s}.pos"] = np.where(t > 5, 2.0, 0.0) if s == "tef" else np.zeros(n)
        ts[f"u.{s}.rate"] = np.where((t > 5) & (t < 5.1), 30.0, 0.0) if s == "tef" \
            else np.zeros(n)
    return ts


def test_suppression_window_and_ratio() -> None:
    """suppressed_within after switch-on: `to_s` ends the "staying there" (a later event's
    own response does not undo it), and the expectation's ratio is the one judged."""
    ts = _series()     # switched on from t = 0; quiet from 2 s, again 1 g in 4..6 s, then quiet
    whole, until, strict = _judge([
        {"kind": "suppressed_within", "seconds": 3.0},
        {"kind": "suppressed_within", "seconds": 3.0, "to_s": 3.9},
        {"kind": "suppressed_within", "seconds": 3.0, "to_s": 3.9, "ratio": 0.04}], ts)
    assert whole["measured"] > 6.0 and not whole["passed"]          # the second burst
    assert 2.0 < until["measured"] < 3.0 and until["passed"] and "t in [start, 3.9]" in \
        until["name"]
    # the quiet part is 5 % of the peak: below 10 %, not below 4 %
    assert strict["measured"] is None and not strict["passed"] and "below 4%" in strict["name"]


def test_signal_expectations_use_windows_and_statistics() -> None:
    ts = _series()
    rows = _judge([
        {"kind": "signal", "signal": "u.tef.pos", "stat": "max", "to_s": 5.0, "high": 0.0},
        {"kind": "signal", "signal": "u.tef.pos", "stat": "span", "high": 1.0},
        {"kind": "signal", "signal": "tip_env", "stat": "final", "high": 0.05},
        {"kind": "signal", "signal": "u.tef.pos", "stat": "mean", "from_s": 20.0, "high": 1.0},
        {"kind": "max_surface_deg", "surface": "tef", "from_s": 5.5, "limit": 2.0},
        {"kind": "max_surface_rate_deg_s", "limit": 25.0},
        {"kind": "max_tip_accel_g", "from_s": 6.5, "limit": 0.05},
    ], ts)
    assert [r["passed"] for r in rows] == [True, False, True, False, True, False, True]
    assert rows[1]["measured"] == 2.0 and rows[5]["measured"] == 30.0
    assert rows[3]["measured"] is None and rows[3]["note"] == "no samples in the window"
    assert rows[0]["name"] == "max(u.tef.pos), t in [start, 5] s"


def test_suppression_and_identification_after_an_event() -> None:
    ts = _series()
    events = [{"t": 4.0, "k": 320, "kind": "bias", "source": "timeline"},
              {"t": 5.0, "k": 400, "kind": "bias_end", "source": "timeline"}]
    rows = _judge([
        {"kind": "suppressed_within", "after": "bias", "seconds": 2.5},
        {"kind": "identified_within", "after": "bias", "seconds": 0.4},
        {"kind": "suppressed_within", "after": "bias_end", "seconds": 0.5},
    ], ts, events)
    assert rows[0]["passed"] and abs(float(rows[0]["measured"]) - 2.25) < 0.05  # peak: 4..6 s
    assert not rows[1]["passed"] and rows[1]["measured"] == 0.5            # error < 5 % at 4.5
    assert not rows[2]["passed"]
    missing = _judge([{"kind": "suppressed_within", "after": "bias", "seconds": 2.0}], ts, [])
    assert missing[0]["passed"] is False and "no bias event" in str(missing[0]["note"])


def test_rigid_body_match_compares_rms_against_the_reference() -> None:
    ts = _series()
    ref = dict(ts)
    ref["y.fus_roll"] = ts["y.fus_roll"] * 1.05          # 5 % different
    rows = _judge([
        {"kind": "rigid_body_match", "signal": "y.fus_roll", "limit": 0.1},
        {"kind": "rigid_body_match", "signal": "y.fus_roll", "limit": 0.01},
        {"kind": "rigid_body_match", "signal": "y.tip_accel_le", "reference": "y.tip_accel_te",
         "limit": 0.1},
    ], ts, ref=ref)
    assert rows[0]["passed"] and abs(float(rows[0]["measured"]) - 0.05 / 1.05) < 1e-9
    assert not rows[1]["passed"]
    assert rows[2]["measured"] == float("inf") and not rows[2]["passed"]
    no_ref = _judge([{"kind": "rigid_body_match", "signal": "y.fus_roll", "limit": 0.1}], ts)
    assert not no_ref[0]["passed"] and "no open-loop reference" in str(no_ref[0]["note"])


def test_metrics_helpers() -> None:
    from hil import metrics

    assert metrics.rms_ratio([1.0, 1.0], [1.0, 1.0]) == 0.0
    assert metrics.rms_ratio([], []) is None
    assert metrics.statistic([1.0, -3.0, 2.0], "max_abs") == 3.0
    assert metrics.statistic([1.0, -3.0, 2.0], "span") == 5.0
    assert metrics.statistic([], "max") is None
    assert np.isnan(metrics.statistic([1.0, float("nan")], "max") or 0.0)
    with pytest.raises(ValueError, match="unknown statistic"):
        metrics.statistic([1.0], "median")
    t = np.arange(10) / 80
    assert metrics.window_mask(t, 0.05, 0.075).sum() == 3


def test_the_schema_and_the_plant_know_the_same_event_kinds() -> None:
    """One registry (ase_wire.events): the scenario schema has a model for exactly its
    kinds, with an end time where the kind lasts; the plant refuses a kind it does not know."""
    import typing

    from ase_wire import events
    from hil import scenario

    models = typing.get_args(typing.get_args(scenario.Event)[0])
    by_kind = {typing.get_args(m.model_fields["kind"].annotation)[0]: m for m in models}
    assert set(by_kind) == set(events.EVENT_KINDS)
    for kind, model in by_kind.items():
        assert ("duration_s" in model.model_fields) == events.EVENTS[kind].interval, kind


def test_plant_refuses_an_unknown_event_kind(tmp_path: Path) -> None:
    cfg = {"case": "lco_case1", "duration_s": 1.0, "seed": 1, "mode": "lockstep",
           "run_id": "x", "zenoh_connect": "tcp/127.0.0.1:1",
           "link": {"kind": "mavlink", "plant_port": 1, "controller_port": 2},
           "events": [{"t": 0.5, "kind": "meteor_strike"}]}
    path = tmp_path / "cfg.json"
    path.write_text(json.dumps(cfg))
    from plant_server.server import main

    assert main([str(path)]) == 2


def test_plant_config_refuses_unknown_keys_and_bad_values(tmp_path: Path) -> None:
    from ase_wire.plant_config import PlantConfig, PlantConfigError

    good = {"case": "lco_case1", "duration_s": 1.0, "seed": 1, "mode": "lockstep",
            "run_id": "x", "zenoh_connect": "tcp/127.0.0.1:1",
            "link": {"kind": "mavlink", "plant_port": 1, "controller_port": 2}}
    cfg = PlantConfig.parse(good)
    assert cfg.n_sub == 16 and cfg.lockstep_timeout_s == 2.0 and cfg.events == []
    for bad, field in ((dict(good, lockstep_timout_s=1.0), "lockstep_timout_s"),
                       (dict(good, duration_s=float("nan")), "duration_s"),
                       (dict(good, link={"kind": "can", "iface": "vcan0", "x": 1}), "link"),
                       (dict(good, events=[{"kind": "bias"}]), "events")):
        with pytest.raises(PlantConfigError, match=field):
            PlantConfig.parse(bad)
    path = tmp_path / "plant_config.json"
    cfg.write(path)
    assert PlantConfig.read(path) == cfg


def test_a_scenario_that_is_not_utf8_is_bad_input_with_its_line(tmp_path: Path) -> None:
    p = tmp_path / "latin1.toml"
    p.write_bytes((HEAD + '\n[[expect]]\nkind = "switch_on_within"\nseconds = 1.0\n'
                   '# r\xe9sum\xe9\n').encode("latin-1"))
    msg = error_of(p)
    assert "not UTF-8 text (byte 0xe9" in msg and f":{len(p.read_bytes().splitlines())}:" in msg
    res = subprocess.run([str(ROOT / ".venv" / "bin" / "hil"), "run", str(p)],
                         capture_output=True, text=True, timeout=60)
    assert res.returncode == 2 and "not UTF-8" in res.stderr and "Traceback" not in res.stderr


@pytest.mark.parametrize("value", ["nan", "inf", "-inf"])
def test_non_finite_numbers_are_refused_with_their_field(tmp_path: Path, value: str) -> None:
    p = write(tmp_path, f'\n[[expect]]\nkind = "max_tip_accel_g"\nlimit = {value}\n')
    msg = error_of(p)
    assert "expect[0].limit" in msg or "'expect[0]'" in msg or "limit" in msg, msg
    assert "finite" in msg, msg


def _hil_run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(ROOT / ".venv" / "bin" / "hil"), "run", *args],
                          capture_output=True, text=True, timeout=120)


def test_bad_run_inputs_are_exit_2_with_a_message_not_a_traceback(tmp_path: Path) -> None:
    """Each of these used to end in a Python traceback: a case file holding `[]`, a
    scenario name with a '/', an --out that is a file."""
    listed = tmp_path / "list.json"
    listed.write_text("[]")
    p = write(tmp_path, "", head=HEAD.replace('case = "lco_case1"', f'case = "{listed}"'),
              name="listcase.toml")
    assert 'case = "lco_case1"' in HEAD
    res = _hil_run(str(p), "--link", "mavlink")
    assert res.returncode == 2 and "not a JSON list" in res.stderr, res.stderr[-2000:]
    assert "Traceback" not in res.stderr
    p = write(tmp_path, "", head=HEAD.replace('name = "lco_case1"', 'name = "a/b"'),
              name="slash.toml")
    res = _hil_run(str(p), "--link", "mavlink")
    assert res.returncode == 2 and "field 'scenario.name'" in res.stderr, res.stderr[-2000:]
    assert "Traceback" not in res.stderr
    afile = tmp_path / "afile"
    afile.write_text("")
    res = _hil_run(str(ROOT / "scenarios" / "faults" / "doublet.toml"), "--link", "mavlink",
                   "--out", str(afile))
    assert res.returncode == 2 and "is not a directory" in res.stderr, res.stderr[-2000:]
    assert "Traceback" not in res.stderr


def test_a_case_file_that_is_not_a_case_is_a_value_error_naming_it(tmp_path: Path) -> None:
    from plant_server.case import load_case_ref

    for text, says in (("[]", "not a JSON list"), ("{", "not a JSON case file"),
                       ('{"format": "ase-hil-case/1"}', "not a valid ase-hil-case/1 case")):
        f = tmp_path / "c.json"
        f.write_text(text)
        with pytest.raises(ValueError, match=says) as exc:
            load_case_ref(str(f))
        assert str(f) in str(exc.value)
