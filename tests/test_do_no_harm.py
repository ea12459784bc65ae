"""Do no harm, on wings made to defeat the controller (issue 19): on each, the closed loop's
peak wing-tip acceleration never exceeds the open loop's (within the campaign's 0.05 g: the
sensor noise and quantum on one sample), the controller switches on at most once (no cycling
between identify, active and log-off while the oscillation grows), and a log-off after it
acted is latched to the end of the run with its command faded.

The wings are built from database cases by the campaign's builder (hil models build-case, its
content-addressed cache in build/case-cache) and flown over the real rig (plant server, C
controller process, MAVLink, lockstep), open loop and closed loop on the same seed:
- lco_case2 with the aileron and trailing-edge flap acting the other way (effectiveness -1):
  the open-loop window cannot see it (the model gate passes), the law then pushes the LCO up;
- damage_case1 with the structure 15 % softer: the issue's "5 g driven to 30 g" was this
  case at -10 %;
- lco_case4 with the structure 15 % stiffer: block 5's table holds no design for it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from ase_wire.names import CTRL_MODES
from plant_server.aeroelastic import case_builder as cb
from plant_server.aeroelastic import dispersion as dsp

ROOT = Path(__file__).resolve().parents[1]
CACHE = ROOT / "build" / "case-cache"
NO_HARM_G = 0.05  # the campaign's do-no-harm tolerance (hil/campaign/runner.py)
IDENTIFYING = CTRL_MODES.index("identifying")
LOGGED_OFF = CTRL_MODES.index("logged_off")
FAULT = CTRL_MODES.index("fault")

DEFEAT_WINGS = {
    "lco_case2_reversed_surfaces": ("lco_case2", {"surface_effectiveness": {"ail": -1.0,
                                                                            "tef": -1.0}}),
    "damage_case1_softer_15": ("damage_case1", {"stiffness_scale": 0.85}),
    "lco_case4_stiffer_15": ("lco_case4", {"stiffness_scale": 1.15}),
}


def _wing(base: str, changes: dict) -> Path:
    inputs = dsp.parse_inputs({"from": base, **changes})
    path, _ = cb.cached_build(inputs, CACHE)
    return path


def _peak(res) -> float:  # type: ignore[no-untyped-def]
    s = res.series
    return float(np.nanmax(np.maximum(np.abs(s["y.tip_accel_le"]), np.abs(s["y.tip_accel_te"]))))


# Known to fail (strict: a fix flips it): the open-loop window cannot see a reversed control
# path, so the model gate passes lco_case2's design; its law then drives the LCO up within
# 0.1 s of acting, faster than the gross guard (3x) can see, and the LCO, friction-limited,
# stays at the larger amplitude after the faded log-off (measured 2026-12-21: closed 7.8 g
# against 1.9 g open loop). Needs an identification of the control path before the loop
# trusts its gains (a persistent excitation within the surfaces' budget, or a check of the
# first commands' effect): issue 19, left open.
KNOWN_HARM = {"lco_case2_reversed_surfaces"}


@pytest.mark.parametrize("name", [
    pytest.param(n, marks=pytest.mark.xfail(strict=True, reason="reversed control path: "
                                            "see KNOWN_HARM")) if n in KNOWN_HARM else n
    for n in sorted(DEFEAT_WINGS)])
def test_the_closed_loop_never_makes_a_defeat_wing_worse(name: str, hil_run) -> None:  # type: ignore[no-untyped-def]
    base, changes = DEFEAT_WINGS[name]
    CACHE.mkdir(parents=True, exist_ok=True)
    case = _wing(base, changes)
    scenario = ROOT / "scenarios" / f"{base}.toml"
    opened = hil_run(scenario, link="mavlink", case=case, open_loop=True, check_monitors=False)
    closed = hil_run(scenario, link="mavlink", case=case, check_monitors=False)
    p_open, p_closed = _peak(opened), _peak(closed)
    assert p_closed <= p_open + NO_HARM_G, f"{name}: closed {p_closed:.3f} g, open {p_open:.3f} g"
    mode = np.asarray(closed.series["ctrl.mode"])
    on = np.flatnonzero((mode[1:] == IDENTIFYING) & (mode[:-1] != IDENTIFYING))
    assert len(on) <= 1, f"{name}: switched on {len(on)} times"
    off = np.flatnonzero(mode == LOGGED_OFF)
    if len(off):
        # latched: logged off to the end, or in FAULT while the open-loop wing is beyond the
        # sensors' range (the latch outlives the fault: rac_fault), never armed or acting
        after = mode[off[0]:]
        assert np.all((after == LOGGED_OFF) | (after == FAULT)), \
            f"{name}: a log-off that did not latch"
