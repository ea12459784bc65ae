"""Block 5 (critical-mode identification, report section 6): the Python reference against
synthetic sines, the selection study on the open-loop plant, and the C core
(firmware_c/src/core/rac_stfa.c, built here into a shared library) against the reference.

The synthetic signal is the wing tip's: 80 Hz, window N = 40, white noise 0.003 g. For two
sensors of amplitudes M_j sharing one frequency the Cramer-Rao bound on the frequency is
  std(f) = (fs / 2 pi) sqrt(12 / (N (N^2 - 1) sum_j M_j^2 / (2 sigma^2)))
(0.68 mHz at 0.6 and 0.9 g) and the least-squares amplitude has std sigma sqrt(2/N) (0.67 mg);
the tolerances below are stated against these.
"""

from __future__ import annotations

import ctypes
import dataclasses
import functools
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from ase_wire.names import DT
from hil.scenario import case_start_m
from plant_server.case import load_case
from plant_server.dynamics import PlantDynamics
from rac import stfa_reference as sr

ROOT = Path(__file__).resolve().parents[1]
N = sr.N_WINDOW
SIGMA = 0.003
SWITCH_ON_G = 0.3
REPORT_CASES = ("damage_case1", "damage_case2", "damage_case3",
                "lco_case1", "lco_case2", "lco_case3", "lco_case4", "lco_case5")
SEEDS = (1, 2, 3, 4, 5)


def sine_window(n: int, f_hz: float, amps: list[float], phases: list[float], noise: float,
                rng: np.random.Generator | None = None) -> np.ndarray:
    k = np.arange(n)[:, None]
    y = np.array(amps) * np.sin(2 * np.pi * f_hz * k * DT + np.array(phases))
    if noise:
        assert rng is not None
        y = y + noise * rng.standard_normal(y.shape)
    return y


def crb_freq_hz(amps: list[float], sigma: float, n: int) -> float:
    snr = sum(a * a for a in amps) / (2 * sigma * sigma)
    return math.sqrt(12.0 / (n * (n * n - 1) * snr)) / (2 * math.pi * DT)


def f_of(omega: float | None) -> float:
    assert omega is not None
    return omega / (2 * math.pi * DT)


# --- (a) the single sine wave regression ------------------------------------------------------
@pytest.mark.parametrize("f_hz", [2.3, 5.43, 6.45, 9.91, 17.5, 30.0])
def test_regression_is_exact_for_a_noise_free_sine(f_hz: float) -> None:
    for n in (3, 7, N):
        y = sine_window(n, f_hz, [0.6, 0.9], [0.3, 0.35], 0.0)
        assert f_of(sr.sine_omega(y)) == pytest.approx(f_hz, rel=1e-11)
        assert f_of(sr.sine_omega(y[:, :1])) == pytest.approx(f_hz, rel=1e-11)


def uniform_weight_omega(y: np.ndarray, noise_var: float) -> float:
    """The same regression without the taper (all weights 1), for comparison."""
    n = y.shape[0]
    inner = y[1:-1]
    num = float(np.sum(inner * (y[2:] + y[:-2])))
    den = float(np.sum(inner * inner)) - (n - 2) * y.shape[1] * noise_var
    return math.acos(num / (2 * den))


def test_frequency_error_of_a_noisy_sine_is_near_the_cramer_rao_bound() -> None:
    """400 windows at 6.45 Hz, 0.6 / 0.9 g, sigma 0.003 g: bias below 0.3 mHz, rms within
    1.5x the bound (measured 0.82 vs 0.68 mHz), every window within 5 rms. Uniform weights
    are 3x worse (2.7 mHz): the error of the window's two ends does not cancel."""
    rng = np.random.default_rng(11)
    amps, nv = [0.6, 0.9], [SIGMA**2] * 2
    err, err_uniform = [], []
    for t in range(400):
        y = sine_window(N, 6.45, amps, [0.1 * t, 0.1 * t + 0.02], SIGMA, rng)
        err.append(f_of(sr.sine_omega(y, nv)) - 6.45)
        err_uniform.append(f_of(uniform_weight_omega(y, SIGMA**2)) - 6.45)
    e, eu = np.array(err), np.array(err_uniform)
    bound = crb_freq_hz(amps, SIGMA, N)
    rms = float(np.sqrt(np.mean(e**2)))
    assert bound == pytest.approx(0.684e-3, rel=0.01)
    assert abs(float(e.mean())) < 0.3e-3
    assert rms < 1.5 * bound
    assert float(np.max(np.abs(e))) < 5 * rms
    assert float(np.sqrt(np.mean(eu**2))) > 2.5 * rms


def test_noise_variance_correction_removes_the_upward_bias() -> None:
    """At 0.2 / 0.3 g the noise power pulls c towards 0: +6 mHz without the correction;
    with it the bias is below 0.5 mHz (the rms, 3 mHz, is then the noise's)."""
    rng = np.random.default_rng(12)
    raw, corr = [], []
    for t in range(400):
        y = sine_window(N, 6.45, [0.2, 0.3], [0.1 * t, 0.1 * t + 0.02], SIGMA, rng)
        raw.append(f_of(sr.sine_omega(y)) - 6.45)
        corr.append(f_of(sr.sine_omega(y, [SIGMA**2] * 2)) - 6.45)
    assert 4e-3 < float(np.mean(raw)) < 8e-3
    assert abs(float(np.mean(corr))) < 0.5e-3


def test_regression_reports_no_oscillation() -> None:
    assert sr.sine_omega(np.ones((10, 2))) is None                 # c = 1: no frequency
    assert sr.sine_omega(np.zeros((10, 2))) is None                # no power
    assert sr.sine_omega(0.001 * np.ones((10, 1)), [1.0]) is None  # below the noise
    with pytest.raises(ValueError):
        sr.sine_omega(np.zeros((2, 2)))


# --- (b) the recursive short-time Fourier magnitude ---------------------------------------
@pytest.mark.parametrize("f_hz", [5.43, 6.45, 8.34, 9.91, 17.5])
def test_magnitude_is_exact_after_n_samples_for_any_phase(f_hz: float) -> None:
    """Eq 6.2 converges to the least-squares fit: after N noise-free samples the magnitudes
    are exact to rounding whatever the phase; a plain sliding DFT (2/N sum y e^{j l omega})
    is off by up to the leakage |sin(N omega)/(N sin omega)| (5 % at 6.45 Hz)."""
    omega = 2 * np.pi * f_hz * DT
    leak = abs(math.sin(N * omega) / (N * math.sin(omega)))
    dft_worst = 0.0
    for ph in np.linspace(0.0, 3.0, 7):
        st = sr.Stfa(p=2)
        y = sine_window(N, f_hz, [0.6, 0.9], [ph, ph + 0.05], 0.0)
        for row in y:
            st.push(row)
        assert st.valid
        assert st.freq_hz == pytest.approx(f_hz, rel=1e-11)
        np.testing.assert_allclose(st.mags, [0.6, 0.9], rtol=1e-10)
        lags = np.arange(N)[::-1]
        dft = abs(2.0 / N * np.sum(y[:, 0] * np.exp(1j * lags * omega)))
        dft_worst = max(dft_worst, abs(dft / 0.6 - 1.0))
    assert dft_worst > 0.5 * leak


def test_magnitude_error_of_a_noisy_sine() -> None:
    """rms error within 25 % of sigma sqrt(2/N) = 0.67 mg, every trial within 3 mg."""
    rng = np.random.default_rng(13)
    err = []
    for t in range(300):
        st = sr.Stfa(p=2, noise_var=[SIGMA**2] * 2)
        for row in sine_window(N, 9.91, [0.9, 1.6], [0.2 * t, 0.2 * t - 0.1], SIGMA, rng):
            st.push(row)
        err.extend(st.mags - np.array([0.9, 1.6]))
    e = np.array(err)
    expected = SIGMA * math.sqrt(2.0 / N)
    assert float(np.sqrt(np.mean(e**2))) == pytest.approx(expected, rel=0.25)
    assert float(np.max(np.abs(e))) < 3e-3


def test_stream_tracks_a_frequency_change_and_rejects_bad_samples() -> None:
    """A new sine: the frequency is exact once the window holds only it (N samples), the
    magnitudes a few samples later (each step on the pure window contracts the error by the
    leakage, 0.010 at 9.91 Hz)."""
    st = sr.Stfa(p=2)
    for row in sine_window(3 * N, 6.45, [0.5, 0.7], [0.0, 0.0], 0.0):
        st.push(row)
    new = sine_window(N + 6, 9.91, [0.9, 1.6], [0.0, 0.1], 0.0)
    for row in new[:N]:
        st.push(row)
    assert st.freq_hz == pytest.approx(9.91, rel=1e-10)
    np.testing.assert_allclose(st.mags, [0.9, 1.6], rtol=1e-3)
    for row in new[N:]:
        st.push(row)
    assert st.freq_hz == pytest.approx(9.91, rel=1e-10)
    np.testing.assert_allclose(st.mags, [0.9, 1.6], rtol=1e-9)
    with pytest.raises(ValueError):
        st.push([float("nan"), 0.0])
    assert st.valid and len(st.win) == N
    st.reset()
    assert not st.valid and not st.win


# --- (c), (d) signature and selection ------------------------------------------------------
def test_signature_and_selection_basics() -> None:
    s = sr.make_signature(6.0, [3.0, 4.0])
    np.testing.assert_allclose(s, [6.0, 0.6, 0.8])
    table = np.array([[6.0, 0.6, 0.8], [6.0, 0.6, 0.8], [7.0, 0.6, 0.8]])
    w = sr.default_weights()
    sel = sr.select(s, table, w, 1.0)
    assert (sel.index, sel.nearest, sel.residual, sel.runner_up) == (0, 0, 0.0, 0.0)
    assert sel.second == 1  # the tie goes to the lower index, the twin is the runner-up
    far = sr.select(np.array([6.5, 0.6, 0.8]), table[:1], w, sr.THRESHOLD)
    assert far.index == sr.NO_MATCH and far.nearest == 0
    assert far.residual == pytest.approx(0.5 * sr.WEIGHT_FREQ_PER_HZ)
    assert far.runner_up == math.inf and far.second == sr.NO_MATCH
    with pytest.raises(ValueError):
        sr.make_signature(6.0, [0.0, 0.0])
    with pytest.raises(ValueError):
        sr.select(s, table, -w, 1.0)
    with pytest.raises(ValueError):
        sr.select(s, table[:, :2], w, 1.0)


DATABASE_FREQ_HZ = {  # docs/model_database.md, critical root
    "damage_case1": 9.91, "damage_case2": 7.92, "damage_case3": 9.59, "lco_case1": 6.45,
    "lco_case2": 6.45, "lco_case3": 5.90, "lco_case4": 8.88, "lco_case5": 8.79,
    "lco_rbf": 6.92,
}


@functools.cache
def table() -> np.ndarray:
    return sr.signature_table(sr.SELECTION_CASES)


def test_case_signatures_are_the_database_critical_modes() -> None:
    t = table()
    assert t.shape == (len(sr.SELECTION_CASES), 3)
    for name, row in zip(sr.SELECTION_CASES, t, strict=True):
        assert row[0] == pytest.approx(DATABASE_FREQ_HZ[name], abs=0.006)
        assert float(np.linalg.norm(row[1:])) == pytest.approx(1.0, abs=1e-12)
        assert row[2] > row[1] > 0.3          # TE moves more than LE on every critical mode
    assert sr.case_signature("lco_rbf", p=4).shape == (5,)
    with pytest.raises(ValueError):
        sr.case_signature("lco_case1", p=4)


# --- the selection study -------------------------------------------------------------------
@dataclasses.dataclass
class Flight:
    k_on: int                                   # sample at which |y| first exceeded 0.3 g
    picks: list[sr.Selection | None]            # after 1, 2, ..., N samples from k_on
    sig: np.ndarray                             # signature after N samples
    samples: np.ndarray                         # the tip samples fed in (N, 2)


def fly_open_loop(name: str, seed: int, noise_scale: float = 1.0,
                  weights: np.ndarray | None = None, n_samples: int = N) -> Flight:
    case = load_case(name)
    if noise_scale != 1.0:
        case = dataclasses.replace(case, sensors=tuple(
            dataclasses.replace(s, noise_std=s.noise_std * noise_scale) for s in case.sensors))
    plant = PlantDynamics(case, DT, rng=np.random.default_rng(seed))
    x0 = plant.critical_mode_state(case_start_m(name))
    plant.z[:len(x0)] = x0
    noise_var = (SIGMA * noise_scale) ** 2 + 0.001**2 / 12.0
    st = sr.Stfa(p=sr.P_TIP, n_window=N, dt=DT, noise_var=[noise_var] * sr.P_TIP)
    w = sr.default_weights() if weights is None else weights
    k_on, picks, fed = None, [], []
    for k in range(int(10 / DT)):
        y = plant.sense()[:sr.P_TIP]           # the wing-tip LE and TE accelerometers
        if k_on is None and float(np.max(np.abs(y))) > SWITCH_ON_G:
            k_on = k
        if k_on is not None:
            fed.append(y)
            picks.append(sr.select(st.signature(), table(), w, sr.THRESHOLD)
                         if st.push(y) else None)
            if len(fed) == n_samples:
                return Flight(k_on, picks, st.signature(), np.array(fed))
        plant.step(np.zeros(4))
    raise AssertionError(f"{name}: |y| never exceeded {SWITCH_ON_G} g")


def samples_to_select(picks: list[sr.Selection | None], want: int) -> int | None:
    """Samples after switch-on from which the pick is `want` up to the last one."""
    n_ok = None
    for n in range(len(picks), 0, -1):
        p = picks[n - 1]
        if p is None or p.index != want:
            break
        n_ok = n
    return n_ok


@pytest.mark.parametrize("name", [*REPORT_CASES, "lco_rbf"])
def test_selection_picks_the_flown_case_within_n_samples(name: str) -> None:
    """Open loop from the critical mode, fed from switch-on (0.3 g): after N = 40 samples
    (0.5 s) the selection is the flown case, with a residual of a few estimation errors."""
    want = sr.SELECTION_CASES.index(name)
    for seed in SEEDS:
        fl = fly_open_loop(name, seed)
        last = fl.picks[-1]
        assert last is not None
        assert last.index == want, (name, seed, sr.SELECTION_CASES[last.nearest], last)
        assert last.residual < 0.5 * sr.THRESHOLD
        n_sel = samples_to_select(fl.picks, want)
        assert n_sel is not None and n_sel <= N


def test_lco1_and_lco2_are_told_apart_by_frequency_not_by_magnitude() -> None:
    """lco_case1 and lco_case2 differ by 7.1 mHz in frequency and 1.0e-3 in normalised
    magnitude. The tapered regression resolves the frequency (error < 1 mHz rms), so the
    pick is right with a margin (runner-up minus residual); with the frequency weight set to
    0 the magnitudes alone confuse them. The margin is thin: the friction the wing already
    feels at its start (the signatures are the linear modes') shifts the estimate by a few
    mHz. Measured from the scenarios' 3.5 mm: 0 wrong picks in 40 seeds of each, margin at
    least 0.12 (lco_case2), 0.68 over these 24; from 5.3 mm lco_case2 was picked wrong in 6
    of 40 (docs/block5_stfa.md)."""
    t = table()
    i1, i2 = sr.SELECTION_CASES.index("lco_case1"), sr.SELECTION_CASES.index("lco_case2")
    d = t[i2] - t[i1]
    assert d[0] == pytest.approx(7.12e-3, abs=0.05e-3)
    assert float(np.linalg.norm(d[1:])) < 1.3e-3
    w_mag_only = sr.default_weights() * np.array([0.0, 1.0, 1.0])
    margins, wrong_mag_only = [], 0
    for name, want in (("lco_case1", i1), ("lco_case2", i2)):
        for seed in range(10, 22):
            fl = fly_open_loop(name, seed)
            sel = sr.select(fl.sig, t, sr.default_weights(), sr.THRESHOLD)
            assert sel.index == want, (name, seed, sel)
            margins.append(sel.runner_up - sel.residual)
            wrong_mag_only += sr.select(fl.sig, t, w_mag_only, 1e9).nearest != want
    assert min(margins) > 0.5
    assert wrong_mag_only >= 1


def test_more_noise_never_picks_a_wrong_damage_case() -> None:
    """Sensor noise x10 (0.03 g) with the noise variance known but the rig's weights: a
    damage case is picked right or (residual above the threshold) not at all; with the
    robust weights always right (docs/block5_stfa.md has the lco cases)."""
    for name in ("damage_case1", "damage_case2", "damage_case3"):
        want = sr.SELECTION_CASES.index(name)
        for seed in (1, 2, 3):
            fl = fly_open_loop(name, seed, noise_scale=10.0)
            sel = sr.select(fl.sig, table(), sr.default_weights(), sr.THRESHOLD)
            assert sel.index in (want, sr.NO_MATCH)
            rob = sr.select(fl.sig, table(), sr.default_weights(robust=True), sr.THRESHOLD)
            assert rob.index == want


# --- the C core against the reference -----------------------------------------------------
class SelectResult(ctypes.Structure):
    _fields_ = [("index", ctypes.c_int16), ("nearest", ctypes.c_uint16),
                ("second", ctypes.c_int16),
                ("residual", ctypes.c_double), ("runner_up", ctypes.c_double)]


RAC_OK, RAC_E_RANGE = 0, -4
DBL = ctypes.POINTER(ctypes.c_double)


@pytest.fixture(scope="module")
def clib(tmp_path_factory: pytest.TempPathFactory) -> ctypes.CDLL:
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler")
    so = tmp_path_factory.mktemp("stfa") / "librac_stfa.so"
    subprocess.run([cc, "-std=c11", "-O2", "-ffp-contract=off", "-fPIC", "-shared",
                    "-I", str(ROOT / "firmware_c/include"),
                    str(ROOT / "firmware_c/src/core/rac_stfa.c"), "-o", str(so), "-lm"],
                   check=True)
    lib = ctypes.CDLL(str(so))
    u16, dbl = ctypes.c_uint16, ctypes.c_double
    lib.rac_sine_freq.argtypes = [DBL, u16, u16, u16, DBL, DBL]
    lib.rac_stfa_step.argtypes = [DBL, DBL, u16, u16, dbl, u16]
    lib.rac_signature.argtypes = [dbl, DBL, u16, DBL]
    lib.rac_select.argtypes = [DBL, u16, DBL, u16, u16, DBL, dbl, ctypes.POINTER(SelectResult)]
    lib.rac_stfa_init.argtypes = [ctypes.c_void_p, u16, u16, dbl, DBL]
    lib.rac_stfa_push.argtypes = [ctypes.c_void_p, DBL]
    lib.rac_stfa_estimate.argtypes = [ctypes.c_void_p, DBL, DBL]
    lib.rac_stfa_signature.argtypes = [ctypes.c_void_p, DBL]
    return lib


def arr(x: np.ndarray | list[float]) -> ctypes.Array[ctypes.c_double]:
    a = np.ascontiguousarray(x, dtype=float).ravel()
    return (ctypes.c_double * max(len(a), 1))(*a)


def rel(a: float, b: float) -> float:
    return abs(a - b) / max(abs(b), 1e-300)


def test_c_functions_match_the_reference(clib: ctypes.CDLL) -> None:
    rng = np.random.default_rng(21)
    for trial in range(40):
        n, p = int(rng.integers(3, N + 1)), int(rng.integers(1, 5))
        y = sine_window(n, float(rng.uniform(1, 35)), list(rng.uniform(0.1, 2, p)),
                        list(rng.uniform(0, 6, p)), float(rng.choice([0.0, 0.003, 0.3])), rng)
        nv = rng.uniform(0, 1e-4, p)
        om = ctypes.c_double(0.0)
        st = clib.rac_sine_freq(arr(y), n, p, p, arr(nv), ctypes.byref(om))
        ref = sr.sine_omega(y, nv)
        if ref is None:
            assert st == RAC_E_RANGE
            continue
        assert st == RAC_OK and rel(om.value, ref) < 1e-9, trial
        x = rng.standard_normal(2)
        cx = arr(x)
        assert clib.rac_stfa_step(cx, arr(y), n, p, ref, N) == RAC_OK
        np.testing.assert_allclose(list(cx), sr.stfa_step(x, y[:, 0], ref, N), rtol=1e-9)
        sig = arr(np.zeros(p + 1))
        mags = np.abs(y[0])
        assert clib.rac_signature(6.45, arr(mags), p, sig) == RAC_OK
        np.testing.assert_allclose(list(sig), sr.make_signature(6.45, mags), rtol=1e-9)


@pytest.mark.parametrize(("name", "seed"), [("lco_case1", 1), ("damage_case2", 2),
                                            ("lco_rbf", 3)])
def test_c_stream_and_selection_match_the_reference(clib: ctypes.CDLL, name: str,
                                                    seed: int) -> None:
    """The same plant samples (2 N, so the ring buffer wraps) through both, every sample:
    validity, frequency, magnitudes, signature and selection to 1e-9 relative."""
    fl = fly_open_loop(name, seed, n_samples=2 * N)
    nv = [SIGMA**2 + 0.001**2 / 12.0] * 2
    ref = sr.Stfa(p=2, n_window=N, dt=DT, noise_var=nv)
    state = (ctypes.c_double * 4096)()       # >= sizeof(rac_stfa) (4224 bytes), aligned
    assert clib.rac_stfa_init(state, 2, N, DT, arr(nv)) == RAC_OK
    t = table()
    w = sr.default_weights()
    for y in fl.samples:
        valid = ref.push(y)
        assert clib.rac_stfa_push(state, arr(y)) == RAC_OK
        f, m, sig = ctypes.c_double(0.0), arr([0.0, 0.0]), arr([0.0] * 3)
        st = clib.rac_stfa_estimate(state, ctypes.byref(f), m)
        assert st == (RAC_OK if valid else RAC_E_RANGE)
        if not valid:
            continue
        assert rel(f.value, ref.freq_hz) < 1e-9
        np.testing.assert_allclose(list(m), ref.mags, rtol=1e-9)
        assert clib.rac_stfa_signature(state, sig) == RAC_OK
        np.testing.assert_allclose(list(sig), ref.signature(), rtol=1e-9)
        out = SelectResult()
        assert clib.rac_select(sig, 3, arr(t), t.shape[0], 3, arr(w), sr.THRESHOLD,
                               ctypes.byref(out)) == RAC_OK
        want = sr.select(ref.signature(), t, w, sr.THRESHOLD)
        assert (out.index, out.nearest, out.second) == (want.index, want.nearest, want.second)
        assert rel(out.residual, want.residual) < 1e-9
        assert rel(out.runner_up, want.runner_up) < 1e-9
