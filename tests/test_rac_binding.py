"""The C core (rac.binding.RacC, through firmware_c/bindings/rac_py.c) against the Python
reference (rac.reference.RacReference) on the shared vectors tests/vectors/rac_*.json.

Tolerance. Both implementations are IEEE double (the library is built with
-ffp-contract=off: no fused multiply-add) and evaluate the same equations, but not in the
same operation order: numpy's BLAS dot products and LU solve against the C loops and
Cholesky. One sample therefore differs by a few ulp times the condition number of its
solves (the regularised MPE matrix has condition <= nphi + 1 = 25, R + CB^T Q CB is well
conditioned), i.e. about 1e-15 relative. We allow

    |u_C - u_ref| <= 1e-9 * max|u_ref| + 1e-12     (deg), and the same form for theta,
    |id_error_C - id_error_ref| <= 1e-9,           modes and id_state exactly equal,

which is about 1e4 above the largest difference seen on a well-conditioned run, and far
below any algorithmic difference (a changed term, an off-by-one sample, a different
guard moves u by 1e-3 or more).

Two replays. Free-running: both controllers start from scratch and see the recorded y.
The adaptive loop is not always well conditioned: on damage_case2 a 1e-12 change of theta
grows by about 2.5x per sample from a few samples after switch-on (in closed loop with the
plant too, where it saturates at about 1e-2 deg), so no two implementations with different
rounding can agree there for long. The free-running comparison therefore stops at the
reference's own predictability horizon: the first sample where the reference, with y
perturbed by one ulp per sample, drifts from itself by 1 % of the tolerance; it must still
cover MIN_UPDATES MPE updates (rac_damage_case2: about 8). State-synchronised: before every
sample the reference is given the C core's state (RacC.load_into), then both step once;
this compares every sample of every vector and cannot accumulate rounding.

Known C/Python mismatches are marked xfail(strict=True) with the reason (KNOWN_MISMATCH).
"""

from __future__ import annotations

import dataclasses
import json
import math
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from rac import binding as rac
from rac.binding import RacC, Vector, apply_events, load_vector, vector_paths
from rac.design import CASE_IDS, DESIGN_JSON, load_design
from rac.reference import (
    ID_DIVERGED,
    ID_REFUSED,
    MODE_ACTIVE,
    MODE_ARMED,
    MODE_FAULT,
    MODE_IDENTIFYING,
    MODE_LOGGED_OFF,
    PICK_PREDICTION,
    PICK_SIGNATURE,
    Params,
    RacReference,
)

U_REL, U_ABS = 1e-9, 1e-12
ID_ERR_ABS = 1e-9
HORIZON_FRACTION = 1e-2  # of the tolerance: where the reference stops being predictable
MIN_UPDATES = 5  # MPE updates a free-running comparison must cover (see the docstring)

REQUIRED = {"rac_lco_case1", "rac_damage_case2", "rac_guards_off", "rac_nan_fault",
            "rac_logoff", "rac_divergence_logoff", "rac_model_gate"}

# Known C/Python mismatches of whole-vector replays (none left: the reference ported the
# C core's fault, non-finite input, disengage fade and block 9 log-off).
KNOWN_MISMATCH: dict[str, str] = {}

VECTORS = {p.stem: p for p in vector_paths()}


# Mismatches of the state-synchronised replay only.
SYNC_MISMATCH = {
    "rac_guards_off": (
        "the plain eq 2.33: Phi Phi^T sits at the Cholesky floor (pivot 1e-12 of the "
        "diagonal), and C's loops and the reference's vectorised factor decide differently on "
        "the same pivot within rounding: one updates theta, the other skips (theta differs by "
        "0.25 at sample 24). A knife-edge of the unguarded algorithm, not of either code."),
}


def _vector_params(marks_for_mismatch: bool = True,
                   extra: dict[str, str] | None = None) -> list[object]:
    out = []
    mismatches = {**KNOWN_MISMATCH, **(extra or {})}
    for name in sorted(VECTORS):
        marks = []
        if marks_for_mismatch and name in mismatches:
            marks.append(pytest.mark.xfail(strict=True, raises=AssertionError,
                                           reason=mismatches[name]))
        out.append(pytest.param(name, marks=marks, id=name))
    return out


def _controllers(vec: Vector) -> tuple[RacC, RacReference]:
    design = load_design(vec.case)
    return RacC(design, vec.params, vec.c_params), RacReference(design, vec.params)


def _scale(u: np.ndarray) -> float:
    finite = np.abs(u[np.isfinite(u)])
    return float(finite.max()) if finite.size else 0.0


def _reference_run(vec: Vector, perturb: bool) -> np.ndarray:
    _, ref = _controllers(vec)
    rng = np.random.default_rng(7)
    us = []
    for k in range(len(vec)):
        apply_events(ref, vec.events.get(k, []))
        y = vec.y[k]
        if perturb:
            y = np.array([np.nextafter(v, math.copysign(np.inf, s)) if np.isfinite(v) else v
                          for v, s in zip(y, rng.choice([-1.0, 1.0], y.size), strict=True)])
        us.append(ref.step(y))
    return np.array(us)


def predictability_horizon(vec: Vector) -> tuple[int, float]:
    """(first sample where the ulp-perturbed reference drifts by HORIZON_FRACTION of the
    tolerance, or len(vec); the u tolerance)."""
    nominal = _reference_run(vec, perturb=False)
    perturbed = _reference_run(vec, perturb=True)
    tol = U_REL * _scale(nominal) + U_ABS
    drift = np.abs(nominal - perturbed).max(axis=1)
    over = np.flatnonzero(drift > HORIZON_FRACTION * tol)  # NaN compares False
    return (int(over[0]) if over.size else len(vec)), tol


# --- the vectors themselves ---------------------------------------------------------------

def test_required_vectors_exist_and_are_small() -> None:
    assert REQUIRED <= set(VECTORS), f"missing: {REQUIRED - set(VECTORS)}; run " \
        "tools/make_rac_vectors.py"
    for name, path in VECTORS.items():
        vec = load_vector(path)
        assert vec.name == name
        assert 100 <= len(vec) <= 1000
        assert path.stat().st_size < 200_000
        assert vec.u.shape == (len(vec), 4)
    guards = load_vector(VECTORS["rac_guards_off"]).params
    assert not guards.guard_regularise and not guards.guard_bound_adaptation
    nan = load_vector(VECTORS["rac_nan_fault"])
    assert np.isnan(nan.y).any()
    assert any("fault" in ev for evs in nan.events.values() for ev in evs)


# --- design table and parameters ------------------------------------------------------------

@pytest.mark.parametrize("name", rac.case_names())
def test_compiled_design_table_is_the_committed_json(name: str) -> None:
    # RacC(Design) compares theta0, L0, K1, K2 element for element (exact equality: both
    # come from the same 12-significant-digit decimal strings).
    ctl = RacC(load_design(name))
    assert ctl.case_id == load_design(name).case_id


def test_every_reference_param_is_settable_in_c() -> None:
    c_names = rac.param_names()
    for f in dataclasses.fields(Params):
        assert f.name in c_names, f"Params.{f.name} missing in rac_py.c's table"
    ctl = RacC("lco_case1", Params(kappa=0.4, window=20, guard_regularise=False,
                                   u_limit_deg=np.array([21.0, 19.0, 9.0, 8.0])))
    assert ctl.get_param("kappa") == 0.4
    assert ctl.get_param("window") == 20
    assert ctl.get_param("guard_regularise") == 0.0
    assert [ctl.get_param(f"u_limit_deg[{i}]") for i in range(4)] == [21.0, 19.0, 9.0, 8.0]


def test_every_c_param_is_in_the_reference() -> None:
    py_names = {f.name for f in dataclasses.fields(Params)}
    missing = sorted(set(rac.param_names()) - py_names)
    assert not missing, f"C parameters without a Params field: {missing}"


def test_unknown_case_is_a_value_error() -> None:
    with pytest.raises(ValueError, match="unknown case 'no_such_case'"):
        RacC("no_such_case")


@pytest.mark.parametrize(("params", "match"), [
    (Params(kappa=1.5), r"'lco_case1'.*RAC_E_RANGE.*kappa=1\.5"),
    (Params(window=64), r"RAC_E_RANGE.*window=64"),
    (Params(u_limit_deg=np.array([25.0, 20.0, 10.0, 45.0])), r"u_limit_deg\[3\]=45"),
    (Params(dt=0.0), r"RAC_E_RANGE.*dt=0"),
    (Params(window=7.5), r"'lco_case1'.*window=7\.5.*not a value"),  # type: ignore[arg-type]
    (Params(kappa=float("nan")), r"kappa=nan.*not a value"),
])
def test_bad_params_are_value_errors_naming_the_case(params: Params, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        RacC("lco_case1", params)


def test_a_python_only_param_is_a_value_error() -> None:
    @dataclasses.dataclass
    class Extra(Params):
        stft_window: int = 64

    with pytest.raises(ValueError, match=r"Params\.stft_window has no C counterpart"):
        RacC("lco_case1", Extra())


def test_a_design_other_than_the_table_is_a_value_error() -> None:
    d = load_design("lco_case1")
    d.K1 = d.K1 * 1.01
    with pytest.raises(ValueError, match=r"'lco_case1'.*K1 differs"):
        RacC(d)


# --- C against the reference on the vectors ------------------------------------------------

def _assert_step_agrees(k: int, ctl: RacC, ref: RacReference, u_c: np.ndarray,
                        u_r: np.ndarray, tol_u: float) -> None:
    """One sample of a replay: commands within tol_u, the same mode and id_state, id_error
    within ID_ERR_ABS."""
    du = float(np.abs(u_c - u_r).max())
    assert du <= tol_u, f"sample {k}: |u_C - u_ref| = {du:.3g} > {tol_u:.3g}; " \
        f"u_C {u_c}, u_ref {u_r}, mode C {ctl.mode} ref {ref.mode}"
    assert ctl.mode == ref.mode, f"sample {k}: mode C {ctl.mode}, reference {ref.mode}"
    assert ctl.id_state == ref.id_state, f"sample {k}: id_state C {ctl.id_state}, " \
        f"reference {ref.id_state}"
    de = abs(ctl.id_error - ref.id_error)
    assert de <= ID_ERR_ABS, f"sample {k}: id_error C {ctl.id_error}, " \
        f"reference {ref.id_error}"


@pytest.mark.parametrize("name", _vector_params())
def test_free_running_replay_agrees(name: str) -> None:
    vec = load_vector(VECTORS[name])
    horizon, tol = predictability_horizon(vec)
    ctl, ref = _controllers(vec)
    nphi = load_design(vec.case).nphi
    updates = 0  # samples with an MPE update in the compared range
    for k in range(horizon):
        apply_events(ctl, vec.events.get(k, []))
        apply_events(ref, vec.events.get(k, []))
        u_c, u_r = ctl.step(vec.y[k]), ref.step(vec.y[k])
        updates += ref.mode in (MODE_IDENTIFYING, MODE_ACTIVE) and \
            len(ref.win_phi) >= nphi // 2
        _assert_step_agrees(k, ctl, ref, u_c, u_r, tol)
    # The comparison must cover the adaptation, not only the armed phase.
    assert horizon == len(vec) or updates >= MIN_UPDATES, \
        f"predictability horizon {horizon} covers {updates} MPE updates (< {MIN_UPDATES})"


@pytest.mark.parametrize("name", _vector_params(extra=SYNC_MISMATCH))
def test_state_synchronised_replay_agrees(name: str) -> None:
    vec = load_vector(VECTORS[name])
    ctl, ref = _controllers(vec)
    tol_u = U_REL * _scale(vec.u) + U_ABS
    for k in range(len(vec)):
        apply_events(ctl, vec.events.get(k, []))
        ctl.load_into(ref)
        u_c, u_r = ctl.step(vec.y[k]), ref.step(vec.y[k])
        _assert_step_agrees(k, ctl, ref, u_c, u_r, tol_u)
        th_c, th_r = ctl.theta, ref.theta
        tol_th = U_REL * float(np.abs(th_r).max()) + U_ABS
        dth = float(np.abs(th_c - th_r).max())
        assert dth <= tol_th, f"sample {k}: |theta_C - theta_ref| = {dth:.3g}"


def test_divergence_logoff_fades_the_last_command_in_c_and_reference() -> None:
    """The divergence guard's log-off (rac_divergence_logoff): both controllers log off on
    the same sample with id_state DIVERGED, then fade the last command to neutral over
    fade_time_s, in equal steps, and stay logged off (latched) to the end."""
    vec = load_vector(VECTORS["rac_divergence_logoff"])
    ctl, ref = _controllers(vec)
    off = None
    u_before = np.zeros(4)
    fade_n = round(vec.params.fade_time_s / vec.params.dt)
    for k in range(len(vec)):
        apply_events(ctl, vec.events.get(k, []))
        apply_events(ref, vec.events.get(k, []))
        ctl.load_into(ref)
        u_c, u_r = ctl.step(vec.y[k]), ref.step(vec.y[k])
        assert ctl.mode == ref.mode, f"sample {k}"
        if off is None and ref.mode == MODE_LOGGED_OFF:
            off = k
            assert ref.id_state == ID_DIVERGED and ctl.id_state == ID_DIVERGED
            assert np.max(np.abs(u_before)) > 1.0   # a real command is faded, not a zero one
        if off is None:
            u_before = u_r.copy()
            continue
        n = k - off + 1                              # samples since the log-off, this one too
        expected = u_before * max(0.0, 1.0 - n / fade_n)
        np.testing.assert_allclose(u_r, expected, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(u_c, expected, rtol=1e-9, atol=1e-12)
        assert ref.mode == MODE_LOGGED_OFF
    assert off is not None and len(vec) - off > fade_n


def test_model_gate_refuses_another_wings_design_in_c_and_reference() -> None:
    """The model gate (rac_model_gate: damage_case1's design on lco_case3's wing): both
    controllers switch on on the same sample, compute the same gate error over the same
    open-loop columns, refuse the design (LOGGED_OFF, ID_REFUSED) on the same sample, never
    command anything, and stay latched; the pilot's engage clears the latch in both."""
    vec = load_vector(VECTORS["rac_model_gate"])
    ctl, ref = _controllers(vec)
    refused = None
    for k in range(len(vec)):
        apply_events(ctl, vec.events.get(k, []))
        apply_events(ref, vec.events.get(k, []))
        ctl.load_into(ref)
        u_c, u_r = ctl.step(vec.y[k]), ref.step(vec.y[k])
        assert ctl.mode == ref.mode and ctl.id_state == ref.id_state, f"sample {k}"
        assert not np.any(u_c) and not np.any(u_r), f"sample {k}: a command was sent"
        if refused is None and ref.mode == MODE_LOGGED_OFF:
            refused = k
            assert ref.id_state == ID_REFUSED
            rep = ctl.report
            assert rep["gate_refusals"] == 1 and ref.gate_refusals == 1
            assert rep["gate_error"] == pytest.approx(ref.gate_error, rel=1e-9)
            assert ref.gate_error > vec.params.gate_max_error
            assert rep["divergences"] == 0
    assert refused is not None and len(vec) - refused > 100
    assert ctl.mode == MODE_LOGGED_OFF and ref.diverged
    ctl.engage(True)
    ref.engage(True)
    assert not ref.diverged and ctl.mode == ref.mode


# --- non-finite input and faults -----------------------------------------------------------

def _active(vec_name: str = "rac_lco_case1") -> tuple[RacC, RacReference, Vector, int]:
    """Both controllers replayed (free-running) up to the first ACTIVE sample."""
    vec = load_vector(VECTORS[vec_name])
    ctl, ref = _controllers(vec)
    for k in range(len(vec)):
        apply_events(ctl, vec.events.get(k, []))
        apply_events(ref, vec.events.get(k, []))
        ctl.step(vec.y[k])
        ref.step(vec.y[k])
        if ctl.mode == MODE_ACTIVE:
            return ctl, ref, vec, k
    raise AssertionError(f"{vec_name}: never ACTIVE")


def test_c_nan_input_commands_neutral_and_is_counted() -> None:
    ctl, _, vec, k = _active()
    theta = ctl.theta
    samples = ctl.samples
    u = ctl.step(np.array([math.nan, 0.1]))
    # ACTIVE has no fade running (fade 0): u_last * fade is neutral.
    assert np.array_equal(u, np.zeros(4))
    assert ctl.last_status == rac.RAC_E_NONFINITE
    assert ctl.n_nonfinite == 1
    assert ctl.mode == MODE_ACTIVE
    assert ctl.samples == samples + 1
    assert np.array_equal(ctl.theta, theta)  # no adaptation on the bad sample
    u = ctl.step(vec.y[k + 1])
    assert ctl.last_status == rac.RAC_OK and np.all(np.isfinite(u))
    assert ctl.n_nonfinite == 1


def test_nan_input_c_and_reference_agree() -> None:
    ctl, ref, vec, k = _active()
    y = np.array([math.nan, 0.1])
    u_c, u_r = ctl.step(y), ref.step(y)
    assert np.all(np.isfinite(u_r)), f"reference u on a NaN sample: {u_r}"
    assert np.array_equal(u_c, u_r)
    for j in range(k + 1, min(k + 40, len(vec))):
        u_c, u_r = ctl.step(vec.y[j]), ref.step(vec.y[j])
        assert np.all(np.isfinite(u_r)), f"reference u {j - k} samples after the NaN: {u_r}"


def test_c_fault_fades_the_last_command_then_rearms() -> None:
    ctl, _, vec, k = _active()
    u_last = ctl.state_vec("u_last")
    assert np.abs(u_last).max() > 0
    ctl.fault(True)
    assert ctl.mode == MODE_FAULT
    n_fade = round(ctl.get_param("fade_time_s") / ctl.get_param("dt"))
    for j in range(1, n_fade + 3):
        u = ctl.step(vec.y[k + j])
        assert ctl.mode == MODE_FAULT
        expect = max(0.0, 1.0 - j / n_fade)
        np.testing.assert_allclose(u, u_last * expect, rtol=1e-12, atol=1e-12)
    ctl.fault(False)
    assert ctl.mode == MODE_ARMED  # engaged: switch-on logic rearmed, histories restarted
    assert np.array_equal(ctl.state_vec("Y"), np.zeros(ctl.p * ctl.q))


def test_fault_c_and_reference_agree() -> None:
    ctl, ref, vec, k = _active()
    ctl.fault(True)
    assert callable(getattr(ref, "fault", None)), "RacReference has no fault()"
    ref.fault(True)  # type: ignore[operator]
    for j in range(1, 25):
        np.testing.assert_allclose(ctl.step(vec.y[k + j]), ref.step(vec.y[k + j]), atol=1e-12)
        assert ctl.mode == ref.mode


def test_disengage_c_and_reference_agree() -> None:
    ctl, ref, vec, k = _active()
    ctl.engage(False)
    ref.engage(False)
    u_c, u_r = ctl.step(vec.y[k + 1]), ref.step(vec.y[k + 1])
    assert ctl.mode == ref.mode
    np.testing.assert_allclose(u_c, u_r, atol=1e-12)


def test_switch_on_uses_the_wing_tips_only() -> None:
    # block 8 looks at y[0], y[1] (wing tips, g); the rigid-body case's frames also carry the
    # fuselage attitudes (deg), which its p = 2 law and block 8 leave alone
    ctl, ref = RacC("lco_rbf"), RacReference(load_design("lco_rbf"), Params())
    ctl.engage(True)
    ref.engage(True)
    y = np.array([0.1, 0.1, 2.0, 0.0])
    ctl.step(y)
    ref.step(y)
    assert ctl.mode == ref.mode == MODE_ARMED


def test_switch_on_just_after_engage_agrees() -> None:
    # the envelope is tracked before engage too: a peak just before engaging still counts
    ctl, ref = RacC("lco_case1"), RacReference(load_design("lco_case1"), Params())
    for c in (ctl, ref):
        c.step(np.array([3.0, 0.0]))  # not engaged yet
        c.engage(True)
        c.step(np.array([0.5, 0.0]))
    assert ctl.mode == ref.mode == MODE_IDENTIFYING
    assert ctl.switch_cause == ref.switch_cause


# --- the library build -----------------------------------------------------------------

def test_library_build_is_cached_and_safe_in_parallel(tmp_path: Path) -> None:
    out = tmp_path / "librac_py.so"
    code = ("import sys; from pathlib import Path; from rac.binding import build_library; "
            "build_library(Path(sys.argv[1]))")
    procs = [subprocess.Popen([sys.executable, "-c", code, str(out)]) for _ in range(3)]
    assert [p.wait(timeout=120) for p in procs] == [0, 0, 0]
    mtime = out.stat().st_mtime_ns
    assert rac.build_library(out) == out
    assert out.stat().st_mtime_ns == mtime  # fresh: not rebuilt
    assert not list(tmp_path.glob(".librac_py.*"))  # no temporaries left behind


def test_library_is_rebuilt_when_a_source_is_newer(tmp_path: Path,
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    import os
    import shutil

    fw = tmp_path / "firmware_c"
    for d in ("src/core", "include/rac", "generated/design", "bindings"):
        shutil.copytree(rac.FW / d, fw / d)
    monkeypatch.setattr(rac, "FW", fw)
    out = tmp_path / "lib" / "librac_py.so"
    rac.build_library(out)
    before = out.stat().st_mtime_ns
    src = fw / "bindings" / "rac_py.c"
    future = out.stat().st_mtime + 10
    os.utime(src, (future, future))
    rac.build_library(out)
    assert out.stat().st_mtime_ns != before


def _on_the_design_table(start: str, prm: Params, vec: Vector
                         ) -> tuple[RacC, RacReference, list[str]]:
    """C and the reference started on `start`'s design, with the whole design table (C
    rac_set_database, reference set_database); and the table's case names in its order."""
    names = list(json.loads((Path(__file__).resolve().parents[1] / DESIGN_JSON)
                            .read_text())["cases"])
    design = load_design(start)
    ctl, ref = RacC(design, prm, vec.c_params), RacReference(design, prm)
    ctl.set_database()
    ref.set_database([load_design(n) for n in names])
    return ctl, ref, names


def _fly_alike(ctl: RacC, ref: RacReference, vec: Vector,
               check: Callable[[int], None]) -> int | None:
    """Both through the vector (its events applied to both): `check(k)` after each step, the
    commands alike to the replay tolerance; returns the first sample the reference commands
    anything (None: never)."""
    tol_u = U_REL * _scale(vec.u) + U_ABS
    first_command = None
    for k in range(len(vec)):
        apply_events(ctl, vec.events.get(k, []))
        apply_events(ref, vec.events.get(k, []))
        u_c, u_r = ctl.step(vec.y[k]), ref.step(vec.y[k])
        check(k)
        du = float(np.abs(u_c - u_r).max())
        assert du <= tol_u, f"sample {k}: |u_C - u_ref| = {du:.3g} > {tol_u:.3g}"
        if first_command is None and np.any(u_r):
            first_command = k
    return first_command


def _same_pick(ctl: RacC, ref: RacReference, k: int) -> None:
    """Block 5's result (rac_report's pick fields) alike: cases and source exactly, the
    signature distances to the short-time Fourier estimate's agreement (tests/test_stfa.py:
    C and the reference estimate the signature alike to 1e-9, not bit for bit)."""
    c, r = ctl.pick, ref.pick
    for key in ("pick_source", "nearest_case_id", "runner_up_case_id"):
        assert c[key] == r[key], f"sample {k}: {key} C {c[key]}, reference {r[key]}"
    for key in ("pick_residual", "select_residual", "runner_up_residual"):
        assert abs(c[key] - r[key]) <= 1e-9 * max(1.0, abs(r[key])), \
            f"sample {k}: {key} C {c[key]}, reference {r[key]}"


@pytest.mark.parametrize("name", ["rac_lco_case1"])
def test_block5_selection_agrees(name: str) -> None:
    """Block 5 over the whole design table (C rac_set_database, reference set_database),
    started on another case's design: both pick the vector's own case at the same sample and
    then command the same, to the replay tolerance. (The LCO vector only: the others carry a
    NaN the reference does not take, a knife-edge of the plain MPE, or with mpe_lambda 1
    rounding differences that grow along the run; see the replay tests above.)"""
    vec = load_vector(VECTORS[name])
    ctl, ref, names = _on_the_design_table("damage_case1", vec.params, vec)
    picked: list[int] = []

    def same_pick(k: int) -> None:
        assert ctl.selected == ref.selected, f"sample {k}: C picks {ctl.selected}, " \
            f"reference {ref.selected}"
        _same_pick(ctl, ref, k)
        if not picked and ref.selected >= 0:
            picked.append(k)

    _fly_alike(ctl, ref, vec, same_pick)
    assert picked and names[ref.selected] == vec.case
    assert ctl.case_id == CASE_IDS[vec.case]
    # the nominal wing is its own nearest design, by signature, a few estimation errors off
    # (select_threshold 10); the runner-up is another case, farther
    pick = ctl.pick
    assert pick["pick_source"] == PICK_SIGNATURE
    assert pick["nearest_case_id"] == CASE_IDS[vec.case]
    assert 0.0 <= pick["select_residual"] == pick["pick_residual"] < vec.params.select_threshold
    assert pick["runner_up_case_id"] not in (0, CASE_IDS[vec.case])
    assert pick["runner_up_residual"] > pick["select_residual"]


def test_model_gate_repick_agrees() -> None:
    """The model gate's re-pick over the whole design table: started on damage_case1's design
    with block 5's signature match off (select_threshold 0: no match keeps it), on the LCO
    vector's wing. Both refuse the design in hand, go through the table one design per step
    with the commands held, re-pick lco_case1 on the same sample, and command the same."""
    vec = load_vector(VECTORS["rac_lco_case1"])
    # gate_pick_best (on by default) off: the re-pick alone
    prm = dataclasses.replace(vec.params, select_threshold=0.0, gate_repick=True,
                              gate_pick_best=0)
    ctl, ref, names = _on_the_design_table("damage_case1", prm, vec)

    def same_mode_and_case(k: int) -> None:
        assert ctl.mode == ref.mode and ctl.case_id == CASE_IDS[ref.d.name], f"sample {k}"

    first_command = _fly_alike(ctl, ref, vec, same_mode_and_case)
    on = int(np.flatnonzero(vec.mode >= MODE_IDENTIFYING)[0])  # the vector's own switch-on
    assert first_command == on + len(names)  # the table looked through, one design a step
    assert ref.gate_repicks == 1 and ctl.report["gate_repicks"] == 1
    assert ref.d.name == vec.case and ctl.case_id == CASE_IDS[vec.case]


def test_the_c_defaults_are_the_references_and_the_checkers() -> None:
    """rac_params_default (C), rac.reference.Params() and hil.controller_params' defaults are
    the same values, field by field (gate_pick_best's three included: a default changed in
    one and not the others fails)."""
    import ctypes

    from hil import controller_params as cp
    from rac.binding import library

    lib = library()
    raw = ctypes.create_string_buffer(lib.rac_py_sizeof() + lib.rac_py_alignof())
    addr = ctypes.addressof(raw)
    buf = ctypes.c_void_p(addr + (-addr) % lib.rac_py_alignof())
    lib.rac_py_defaults(buf)
    ref = Params()
    checked = 0
    for f in dataclasses.fields(ref):
        v = np.asarray(getattr(ref, f.name), dtype=float)
        if v.ndim:
            continue
        out = ctypes.c_double()
        assert lib.rac_py_get_param(buf, f.name.encode(), ctypes.byref(out)) == 0, f.name
        assert out.value == pytest.approx(float(v), rel=1e-6), f.name
        checked += 1
    table = {(p.alias or p.name).lower(): p for p in cp.TABLE if p.kind != "read-only"}
    for name in ("gate_pick_best", "gate_pick_margin", "gate_pick_error", "gate_need_pick"):
        assert table[name].default == pytest.approx(float(getattr(ref, name))), name
    assert checked >= 37


@pytest.mark.parametrize(("mode", "margin", "threshold", "pick_error"),
                         [(1, 0.0, 0.0, 0.0), (1, 0.5, 0.0, 0.0), (1, 0.01, 0.0, 0.0),
                          (1, 0.0, 0.0, 1e-4), (2, 0.0, 1e30, 0.0), (1, 0.0, 1e30, 0.0)])
def test_gate_pick_best_agrees(mode: int, margin: float, threshold: float,
                               pick_error: float) -> None:
    """gate_pick_best (issue 19): the design by its prediction of the open-loop window, on
    the LCO vector's wing, started on damage_case1's design. With block 5's match off
    (select_threshold 0) mode 1 looks through the table; with block 5 picking (threshold
    open) only mode 2 does. C and the reference look on the same samples, pick the same
    design with the same error, runner-up and verdict (gate_pick_margin), and command alike."""
    vec = load_vector(VECTORS["rac_lco_case1"])
    prm = dataclasses.replace(vec.params, select_threshold=threshold, gate_pick_best=mode,
                              gate_pick_margin=margin, gate_pick_error=pick_error)
    ctl, ref, names = _on_the_design_table("damage_case1", prm, vec)

    def same_state(k: int) -> None:
        assert ctl.mode == ref.mode and ctl.id_state == ref.id_state, f"sample {k}"
        assert ctl.case_id == CASE_IDS[ref.d.name], f"sample {k}"
        _same_pick(ctl, ref, k)

    first_command = _fly_alike(ctl, ref, vec, same_state)
    # a design the scan flies was picked by prediction, at its own signature distance
    if ref.gate_refusals == 0 and (threshold == 0.0 or mode == 2):
        assert ctl.pick["pick_source"] == PICK_PREDICTION
        assert ctl.pick["pick_residual"] >= ctl.pick["select_residual"] >= 0.0
    rep = ctl.report
    assert rep["gate_refusals"] == ref.gate_refusals and rep["gate_repicks"] == ref.gate_repicks
    assert abs(rep["gate_error"] - ref.gate_error) <= 1e-9
    on = int(np.flatnonzero(vec.mode >= MODE_IDENTIFYING)[0])  # the vector's own switch-on
    if ref.gate_refusals:
        # refused only by a tight pick error or margin: the best predictor is the wing's own
        assert first_command is None and (margin > 0 or pick_error > 0)
    elif threshold == 0.0 or mode == 2:
        assert first_command == on + len(names)  # the table looked through, one design a step
        assert ref.d.name == vec.case and ref.gate_repicks == int(threshold == 0.0)
    else:
        assert first_command == on and ref.gate_repicks == 0  # block 5's pick, not looked


def test_model_gate_needs_block5s_pick_and_both_refuse_alike() -> None:
    """gate_need_pick (the default): with the design table and block 5's signature match off
    (select_threshold 0: no match), even the wing's own design in hand, which predicts the
    window, is refused. C and the reference refuse on the same sample, with the same gate
    error, and neither commands anything; with gate_need_pick off both fly it alike."""
    vec = load_vector(VECTORS["rac_lco_case1"])
    for need_pick in (True, False):
        prm = dataclasses.replace(vec.params, select_threshold=0.0, gate_need_pick=need_pick,
                                  gate_pick_best=0)  # gate_need_pick alone
        ctl, ref, _ = _on_the_design_table(vec.case, prm, vec)

        def same_state(k: int, ctl: RacC = ctl, ref: RacReference = ref) -> None:
            assert ctl.mode == ref.mode and ctl.id_state == ref.id_state, f"sample {k}"

        commanded = _fly_alike(ctl, ref, vec, same_state) is not None
        assert ref.selected == -1
        assert ctl.report["gate_refusals"] == ref.gate_refusals == int(need_pick)
        assert abs(ctl.report["gate_error"] - ref.gate_error) <= 1e-9
        assert ref.gate_error < 0.05  # its own design: it predicts the window
        if need_pick:
            assert not commanded and ref.mode == MODE_LOGGED_OFF and ref.id_state == ID_REFUSED
        else:
            assert commanded


# --- the QR solve of eq 2.33 (prm.mpe_qr) --------------------------------------------------

@pytest.mark.parametrize("name", ["rac_damage_case2", "rac_logoff"])
def test_qr_solve_c_and_reference_agree(name: str) -> None:
    """State-synchronised replay with mpe_qr on: the C core's Givens rows and numpy's
    Householder QR solve the same regularised least squares; every sample agrees, and the
    updates are the Cholesky path's to rounding (the problem is the same)."""
    vec = load_vector(VECTORS[name])
    prm = dataclasses.replace(vec.params, mpe_qr=True)
    design = load_design(vec.case)
    ctl = RacC(design, prm, vec.c_params)
    ref = RacReference(design, prm)
    ref_chol = RacReference(design, vec.params)
    tol_u = U_REL * _scale(vec.u) + U_ABS
    updates = 0
    for k in range(len(vec)):
        apply_events(ctl, vec.events.get(k, []))
        ctl.load_into(ref)
        ctl.load_into(ref_chol)
        u_c, u_r = ctl.step(vec.y[k]), ref.step(vec.y[k])
        ref_chol.step(vec.y[k])
        _assert_step_agrees(k, ctl, ref, u_c, u_r, tol_u)
        tol_th = U_REL * float(np.abs(ref.theta).max()) + U_ABS
        assert float(np.abs(ctl.theta - ref.theta).max()) <= tol_th, f"sample {k}"
        assert float(np.abs(ref_chol.theta - ref.theta).max()) <= 1e3 * tol_th, f"sample {k}"
        updates += ref.mode in (MODE_IDENTIFYING, MODE_ACTIVE) and \
            len(ref.win_phi) >= design.nphi // 2
    assert updates >= MIN_UPDATES
