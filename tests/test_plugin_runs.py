"""Real lockstep runs (plant + C controller over MAVLink/UDP, Zenoh recording) with timeline
events, asserted through the pytest plugin's fixture and queries in plant time."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from ase_wire.names import DT, SURFACES
from hil.pytest_plugin import RunScenario
from hil.query import MODE, TIP_ENV, ExpectationFailedError, MonitorTrippedError, sig
from hil.timeseries import read_series
from plant_server.case import load_case, save_case

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "lco_case1.toml"


def test_dropout_faults_fades_and_rearms(hil_run: RunScenario) -> None:
    res = hil_run(SCENARIO, link="mavlink", duration=7.5,
                  events=[{"t": 5.5, "kind": "sensor_dropout", "sensor": "tip_accel_le",
                           "duration_s": 0.5}])
    on = res.first_time(MODE >= 2)
    assert on is not None and 3.0 < on.t < 4.0                # measured 3.41 s
    res.within(2.0, TIP_ENV < 0.15, after=on)                 # suppressed before the fault
    drop = res.event("sensor_dropout")
    assert drop.t == 5.5 and drop.k == 440
    hit = res.within(DT, MODE == 5, after=drop)               # faulted on that very sample
    assert hit.k == 440
    assert res.value_at("link.sensor_valid", drop) == 0b1110  # LE flagged invalid
    assert res.value_at("y.tip_accel_le", drop) == 0.0
    faded = res.within(0.3, sig("u.ail.cmd").abs() < 1e-9, after=drop)
    res.holds_for(0.15, sig("u.ail.cmd").abs() < 1e-9, after=faded)
    back = res.within(DT, MODE == 1, after=res.event("sensor_dropout_end"))
    res.never(MODE >= 2, after=back)                           # re-armed, waiting (a gap)
    res.never(TIP_ENV > 2.5)                                   # measured peak 2.03 g
    assert res.passed                                          # the file's expectations too
    assert any(ev.kind == "switch_on" for ev in res.events)


def test_bus_silence_trips_the_counter_monitor_with_its_time(hil_run: RunScenario) -> None:
    events = [{"t": 4.0, "kind": "bus_silence", "duration_s": 0.25}]
    with pytest.raises(MonitorTrippedError) as exc:
        hil_run(SCENARIO, link="mavlink", duration=5.0, events=events)
    assert ("monitor counter_errors tripped at t = 4.2500 s (k = 340): ctrl.counter_errors "
            "rose from 0 to 1") in str(exc.value)
    res = hil_run(SCENARIO, link="mavlink", duration=5.0, events=events,
                  allow=("counter_errors",))
    silence = res.event("bus_silence")
    res.holds_for(0.2375, sig("link.sensor_sent") == 0, after=silence)
    res.holds_for(0.2375, sig("u.ail.in").rise() == 0, after=silence)   # last command held
    res.holds_for(0.2375, sig("link.cmd_fresh") == 0, after=silence)
    end = res.event("bus_silence_end")
    res.within(DT, (sig("link.sensor_sent") == 1) & (sig("link.cmd_fresh") == 1), after=end)
    res.never(MODE != 3, after=res.first_time(MODE == 3))      # suppression not interrupted
    assert res.summary["timing"]["samples_silent"] == 20


def test_pilot_and_process_events_at_exact_samples(hil_run: RunScenario) -> None:
    res = hil_run(SCENARIO, link="mavlink", duration=6.0, events=[
        {"t": 3.0, "kind": "pilot_disengage"}, {"t": 3.5, "kind": "pilot_engage"},
        {"t": 4.0, "kind": "controller_kill"},
        {"t": 4.5, "kind": "controller_restart", "engage": True}])
    off = res.event("pilot_disengage")
    assert "accepted" in off.detail
    assert res.within(DT, MODE == 0, after=off).k == off.k     # acknowledged before sample k
    res.within(0.3, sig("u.ail.cmd").abs() < 1e-9, after=off)
    on = res.event("pilot_engage")
    assert res.within(DT, MODE == 1, after=on).k == on.k
    kill = res.event("controller_kill")
    assert "SIGKILL" in kill.detail
    down = res.holds_for(0.4875, (sig("fault.controller_down") == 1)
                         & (sig("link.cmd_fresh") == 0), after=kill)
    for s in SURFACES:
        res.holds_for(0.4875, sig(f"u.{s}.cmd") == 0, after=kill)
    # no controller, no status: the mode is recorded as missing, not as the dead one's last
    res.holds_for(0.4875, lambda r: math.isnan(r["ctrl.mode"]), after=kill, what="no status")
    with pytest.raises(ExpectationFailedError, match="no data"):   # and counts refuse NaN
        res.count(MODE >= 0, after=kill, until=res.event("controller_restart"))
    restart = res.event("controller_restart")
    assert "restarted" in restart.detail and "engage accepted" in restart.detail
    # answering at once, engaged: armed, or already switched on by the wing's oscillation
    res.sequence(DT, [(sig("link.cmd_fresh") == 1) & (MODE >= 1) & (MODE <= 3)], after=restart)
    assert down.k < restart.k
    log = (res.out / "controller.log").read_text()
    assert "--- restarted at sample 360 (t = 4.5000 s) ---" in log


def test_damage_keeps_the_state_and_store_change_switches_the_model(
        hil_run: RunScenario, tmp_path: Path) -> None:
    base = hil_run(SCENARIO, link="mavlink", duration=4.0)
    same = hil_run(SCENARIO, link="mavlink", duration=4.0,
                   events=[{"t": 1.0, "kind": "damage", "case": "lco_case1"}])
    for c in ("y.tip_accel_le", "y.tip_accel_te", "u.ail.cmd", "u.tef.pos", "ctrl.mode"):
        np.testing.assert_array_equal(base.column(c), same.column(c))  # continuous state
    assert same.event("damage").detail == "plant case -> lco_case1 (state kept)"
    # a store change to a case with a stronger hump-mode instability (tmp case file)
    case = load_case("lco_case1")
    a = case.a.copy()
    nm = case.n_modes
    a[nm + 1, nm + 1] += 2.0                  # less damping on the hump mode
    save_case(dataclasses.replace(case, name="stores_b", a=a), tmp_path)
    scn = tmp_path / "store.toml"
    scn.write_text(SCENARIO.read_text().replace("[[expect]]", f"""[[event]]
t = 1.0
kind = "store_change"
case = "{tmp_path / 'stores_b.json'}"

[[expect]]""", 1))
    changed = hil_run(scn, link="mavlink", duration=4.0,
                      params={"switch_on_g": 9.0, "osc_g": 9.0})
    ev = changed.event("store_change")
    assert ev.k == 80 and "stores_b" in ev.detail
    le = changed.column("y.tip_accel_le")
    np.testing.assert_array_equal(le[:81], base.column("y.tip_accel_le")[:81])
    assert not np.array_equal(le[81:], base.column("y.tip_accel_le")[81:])
    changed.never(MODE >= 2)                       # switch_on_g override took effect
    changed.within(3.0, TIP_ENV > 2.5, after=ev)   # grows faster than the 1.9 g LCO


def test_excitations_add_at_the_actuator_input(hil_run: RunScenario) -> None:
    res = hil_run(SCENARIO, link="mavlink", duration=2.0, events=[
        {"t": 0.5, "kind": "doublet", "surface": "ail", "amplitude_deg": 2.0,
         "duration_s": 0.1},
        {"t": 1.0, "kind": "impulse", "surface": "tef", "amplitude_deg": -3.0,
         "duration_s": 0.05},
        {"t": 1.5, "kind": "loss_of_effectiveness", "surface": "olef", "factor": 0.25}])
    exc = res.column("u.ail.in") - res.column("u.ail.cmd")   # controller is armed: cmd 0
    k = np.arange(exc.size)
    np.testing.assert_array_equal(exc, np.where((k >= 40) & (k < 44), 2.0,
                                                np.where((k >= 44) & (k < 48), -2.0, 0.0)))
    tef = res.column("u.tef.in") - res.column("u.tef.cmd")
    np.testing.assert_array_equal(tef, np.where((k >= 80) & (k < 84), -3.0, 0.0))
    assert np.max(np.abs(res.column("u.ail.pos"))) > 0.3     # the surface moved
    np.testing.assert_array_equal(res.column("ev.count")[[40, 48, 80, 84, 120]], 1)


def test_the_stick_rolls_the_aircraft_through_the_fcs(hil_run: RunScenario) -> None:
    """lco_rbf: a 0.1 s stick pulse at 1.2 s, then the scenario's own 0.2-inch step at 2 s;
    the pilot's stick is recorded sample-exactly and rolls the aircraft (a stick on a case
    without the FCS is refused: tests/test_events.py)."""
    res = hil_run(ROOT / "scenarios" / "lco_rbf.toml", link="mavlink", duration=3.0,
                  reference=False, events=[
                      {"t": 1.2, "kind": "stick", "amplitude_in": 0.2, "duration_s": 0.1}])
    k = np.arange(res.column("t").size)
    stick = res.column("pilot.stick_in")
    np.testing.assert_array_equal(stick, np.where((k >= 96) & (k < 104), 0.2,
                                                  np.where(k >= 160, 0.2, 0.0)))
    roll = res.column("y.fus_roll")
    assert np.max(np.abs(roll[:96])) < 0.3                   # LCO-induced roll only
    assert roll[-1] > 2.0                                    # 1 s into the bank command


def test_same_seed_same_series_with_random_faults(hil_run: RunScenario,
                                                  tmp_path: Path) -> None:
    events = [{"t": 1.0, "kind": "noise_burst", "sensor": "tip_accel_le", "duration_s": 0.5,
               "magnitude": 0.2}, {"t": 1.5, "kind": "bias", "sensor": "tip_accel_te",
                                   "magnitude": 0.1}]
    a = hil_run(SCENARIO, link="mavlink", duration=3.0, events=events, out=tmp_path / "a")
    b = hil_run(SCENARIO, link="mavlink", duration=3.0, events=events, out=tmp_path / "b")
    assert (a.out / "timeseries.csv").read_bytes() == (b.out / "timeseries.csv").read_bytes()
    plain = read_series(hil_run(SCENARIO, link="mavlink", duration=3.0).out)
    # the fault noise has its own random stream: the sensor noise is unchanged before it
    np.testing.assert_array_equal(a.column("y.tip_accel_le")[:80], plain["y.tip_accel_le"][:80])


def test_a_failing_query_reports_plant_time(hil_run: RunScenario) -> None:
    res = hil_run(SCENARIO, link="mavlink", duration=3.0)
    with pytest.raises(ExpectationFailedError) as exc:
        res.never(TIP_ENV > 1.0)
    assert "expected never" in str(exc.value) and "it happened at t = " in str(exc.value)
