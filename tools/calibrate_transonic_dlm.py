"""Calibrate the doublet-lattice shock lag (plant_server/aeroelastic/dlm_transonic/).

The lco cases' wing (the pipeline's own 40-mode structure, export.pipeline_model) on the DLM
boxes of export.aircraft_mesh, symmetric root, sea level, with dlm_transonic's shock lag of
tau semichords on the boxes from just inboard of the outboard pylon to the tip. The onset of a
case is the strip calibration's (tools/calibrate_transonic.py, database.hump_onset_mach): the
matched-point Mach number (speed M a0, sea level) at which the least-stable oscillatory root
(1-40 Hz, g-method, tracked from half the speed; the roots of the in-vacuo modes to 80 Hz)
turns unstable. One tau for every case is fitted (least squares on the onsets' misses against
M 0.88 for cases 1-3 and M 0.89 for cases 4-5, tau in SHARED_RANGE; a case without an onset
counts as one at the grid's top Mach number), and per case are reported: the onset, the
critical root's frequency at the flight point (M 0.9, 306 m/s: the LCO's frequency, issue 3's
5.6 / 8.8 Hz targets, not fitted), and the p-k flutter point at M 0.9 sea level with the speed
swept (the database's `flutter_40_modes` definition). --per-case also fits a tau per case
(OWN_RANGE: how far one tau is from each case's own; the values dlm_transonic carries).
About 200-260 s of CPU on 12 x 24 boxes (7-10 min wall at nice 10 beside other jobs), 90 s of it the
AICs on the first run.

The AIC depends on the Mach number only (not on the case): it is computed on a Mach grid and
cached (build/dlm_aic/, not committed); the pressures Q_jj w of each case are interpolated
between the grid's Mach numbers with a cubic spline (checked against a direct AIC at the
onsets: --check).

    nice -n 10 .venv/bin/python tools/calibrate_transonic_dlm.py --per-case --check \
        --out docs/dlm/transonic_calibration.json          (the committed calibration)
    ... --boxes 8 16 --own-from docs/dlm/transonic_calibration.json   (a coarser mesh's
        onsets at the calibrated lags)
    ... --scan 4,6,8 [--cases lco_case1,...]    (onsets over a list of lags)
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
import time
from dataclasses import dataclass, replace
from importlib.metadata import version
from pathlib import Path
from typing import Any

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.optimize import brentq, minimize_scalar

from plant_server.aeroelastic import aircraft as ac
from plant_server.aeroelastic import dlm, dlm_transonic, flutter, pipeline
from plant_server.aeroelastic.analysis import TRACKED_MODE_HZ
from plant_server.aeroelastic.atmosphere import speed_of_sound
from plant_server.nastran import export as ex

ROOT = Path(__file__).resolve().parents[1]
CACHE = ROOT / "build" / "dlm_aic"
TARGETS = {"lco_case1": 0.88, "lco_case2": 0.88, "lco_case3": 0.88, "lco_case4": 0.89,
           "lco_case5": 0.89}
# the Mach grid of the cached AICs (the onsets are searched between its ends)
MACHS = (0.82, 0.84, 0.86, 0.87, 0.88, 0.89, 0.90, 0.91, 0.93)
A0 = speed_of_sound(0.0)
RHO = pipeline.DENSITY
FLIGHT_MACH = pipeline.MACH
# where one lag for every case is searched (the tip-missile cases' onsets lie in it; the
# launcher-only cases have none in it) and where each case's own lag is searched
SHARED_RANGE = (4.0, 12.0)
OWN_RANGE = {"lco_case1": (4.0, 10.0), "lco_case2": (4.0, 10.0), "lco_case3": (4.0, 10.0),
             "lco_case4": (14.0, 32.0), "lco_case5": (14.0, 32.0)}


def inputs_digest() -> str:
    """What the calibration depends on: the pipeline's source digest (structure, dlm, flutter,
    aircraft, ...), export.py (mesh, deck, model), the correction's source (dlm_transonic,
    without the lines of its calibrated values, which are this tool's output), this tool and
    PanelAero's version."""
    h = hashlib.sha256()
    h.update(pipeline.source_digest().encode())
    h.update((ROOT / "plant_server" / "nastran" / "export.py").read_bytes())
    src = Path(dlm_transonic.__file__).read_text()
    h.update(re.sub(r"(?m)^(SHARED_)?LAG_SEMICHORDS = .*$", "", src).encode())
    h.update(Path(__file__).read_bytes())
    h.update(version("panelaero").encode())
    return h.hexdigest()[:16]


def aic(mesh: dlm.PanelMesh, mach: float, b_ref: float) -> np.ndarray:
    """Q_jj of the mesh on dlm.K_GRID at `mach` (symmetric), cached on disk by content."""
    key = hashlib.sha256(mesh.corners.tobytes() + np.float64(mach).tobytes()
                         + np.float64(b_ref).tobytes() + dlm.K_GRID.tobytes()
                         + version("panelaero").encode()).hexdigest()[:16]
    path = CACHE / f"aic_{mesh.n_chordwise}x{mesh.n_spanwise}_M{mach:.4f}_{key}.npy"
    if path.is_file():
        return np.load(path)
    q = dlm.panel_aic(mesh, mach, dlm.K_GRID / b_ref, "symmetric")
    CACHE.mkdir(parents=True, exist_ok=True)
    np.save(path, q)
    return q


@dataclass
class Case:
    """One case on one mesh: structure, boxes, the box loads' work rows and the pressures
    Q_jj w per unit coordinate on the Mach grid (spline in Mach)."""

    name: str
    deck: ex.WingDeck
    shock: dlm_transonic.DlmShockLag
    M: np.ndarray
    K: np.ndarray
    C: np.ndarray
    wl: np.ndarray
    w: np.ndarray
    cp: CubicSpline

    def system(self, mach: float, tau: float, direct: np.ndarray | None = None
               ) -> flutter.FlutterSystem:
        """The flutter system at `mach` with a lag of tau (the pressures interpolated, or
        `direct`: the AIC computed at that Mach number)."""
        if direct is None:
            cp = self.cp(mach)
        else:
            cp = direct @ self.w
        sh = replace(self.shock, lag_semichords=tau)
        d = sh.factors(self.deck.mesh, dlm.K_GRID, self.deck.b_ref, mach)
        if d is not None:
            cp = cp * d[:, :, None]
        q = np.einsum("pa,kpb->kab", self.wl, cp)
        return flutter.FlutterSystem(M=self.M, K=self.K, C=self.C, k_grid=dlm.K_GRID, Q=q,
                                     b_ref=self.deck.b_ref, rho=RHO, mach=mach)


def load_case(name: str, boxes: tuple[int, int]) -> Case:
    deck = ex.case_deck(name, boxes)
    model = ex.pipeline_model(name)
    x0, y0 = deck.axis_origin
    local = replace(deck.mesh, corners=deck.mesh.corners - np.array([x0, y0, 0.0]))
    motion = dlm.model_motion(local, model.fe, model.basis, 0.0)
    kb = dlm.K_GRID / deck.b_ref
    w = -(motion.slope_j[None] + 1j * kb[:, None, None] * motion.z_j[None])
    wl = motion.z_l * deck.mesh.area[:, None]          # as dlm.generalised_forces
    cps = np.array([aic(deck.mesh, m, deck.b_ref) @ w for m in MACHS])
    shock = dlm_transonic.for_stores(ac.STORE_CONFIGS[ex.FLEXIBLE_KINDS[name].stores])
    assert shock is not None, name
    return Case(name, deck, shock, model.mass(), model.stiffness(), model.damping(), wl, w,
                CubicSpline(np.array(MACHS), cps, axis=0))


def critical(system: flutter.FlutterSystem, speed: float) -> tuple[float, float]:
    """(growth rate 1/s, frequency Hz) of the least-stable oscillatory root at `speed`:
    reduction.critical_root's definition (g-method tracked from half the speed)."""
    omega, _ = system.in_vacuo()
    modes = [int(i) for i in np.flatnonzero(omega <= 2 * np.pi * TRACKED_MODE_HZ)]
    res = flutter.g_method(system, np.linspace(0.5 * speed, speed, 6), modes)
    f = res.freq_hz[-1]
    ok = (f > 1.0) & (f < 40.0) & ~res.extrapolated[-1]
    g = np.where(ok, res.damping[-1], -np.inf)
    j = int(np.argmax(g))
    s = complex(res.p[-1, j]) * speed / system.b_ref
    return s.real, float(f[j])


def growth(case: Case, mach: float, tau: float) -> float:
    return critical(case.system(mach, tau), mach * A0)[0]


def onset(case: Case, tau: float) -> float | None:
    """The lowest Mach on the grid's span where the critical root turns unstable."""
    grid = np.linspace(MACHS[0], MACHS[-1], 9)
    vals = [growth(case, float(m), tau) for m in grid]
    for i in range(grid.size - 1):
        if vals[i] < 0 <= vals[i + 1]:
            return float(brentq(lambda m: growth(case, m, tau), grid[i], grid[i + 1],
                                xtol=1e-5))
    return None


def fit_one_tau(cases: list[Case], bracket: tuple[float, float]) -> float:
    """The lag that minimises the onsets' squared misses (no onset counts as an onset at the
    grid's top Mach number)."""
    def cost(tau: float) -> float:
        err = 0.0
        for c in cases:
            m = onset(c, tau)
            err += ((MACHS[-1] if m is None else m) - TARGETS[c.name]) ** 2
        print(f"    tau {tau:.4f}: rms miss {np.sqrt(err / len(cases)):.5f}", flush=True)
        return err

    r = minimize_scalar(cost, bounds=bracket, method="bounded",
                        options={"xatol": 2e-3})
    return float(r.x)


def flight_point(case: Case, tau: float) -> dict[str, float | None]:
    """The LCO frequency (critical root at M 0.9, matched speed) and the p-k flutter point at
    M 0.9 with the speed swept (0.5-1.6 times the flight speed, the database's sweep)."""
    v_op = FLIGHT_MACH * A0
    sysm = case.system(FLIGHT_MACH, tau)
    gr, fr = critical(sysm, v_op)
    speeds = np.linspace(0.5 * v_op, 1.6 * v_op, pipeline.N_SPEEDS)
    ff = ex.first_flutter(sysm, speeds)
    return {"growth_at_flight_1_s": gr, "frequency_at_flight_hz": fr,
            "flutter_speed_mps": ff[0] if ff else None,      # None: no flutter in the sweep
            "flutter_frequency_hz": ff[1] if ff else None}


def evaluate(case: Case, tau: float, check: bool) -> dict[str, Any]:
    """A case's onset (and its speed and frequency) and flight point at a lag of tau."""
    m = onset(case, tau)
    row: dict[str, Any] = {"onset_mach": m}
    if m is not None:
        _, f0 = critical(case.system(m, tau), m * A0)
        row.update(onset_speed_mps=m * A0, onset_frequency_hz=f0)
        if check:       # the Mach interpolation against the AIC computed at the onset
            direct = aic(case.deck.mesh, m, case.deck.b_ref)
            row["onset_growth_direct_aic_1_s"] = critical(case.system(m, tau, direct),
                                                          m * A0)[0]
    row.update(flight_point(case, tau))
    return row


def strip_figures(name: str) -> dict[str, Any]:
    p = json.loads((ROOT / "plant_server" / "data" / "models" / f"{name}.json").read_text())
    pr = p["provenance"]
    cfg = ac.STORE_CONFIGS[ex.FLEXIBLE_KINDS[name].stores]
    return {"tau_semichords": cfg.shock_lag_semichords, "onset_mach": pr["hump_onset_mach"],
            "frequency_at_flight_hz": pr["critical_mode_at_flight"]["frequency_hz"],
            "flutter_speed_mps": pr["flutter_40_modes"]["speed_mps"],
            "flutter_frequency_hz": pr["flutter_40_modes"]["frequency_hz"]}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--boxes", nargs=2, type=int, default=list(ex.DEFAULT_BOXES))
    ap.add_argument("--tau", type=float, default=None, help="evaluate this tau, no fit")
    ap.add_argument("--scan", type=str, default=None, help="comma list of tau: onsets only")
    ap.add_argument("--per-case", action="store_true")
    ap.add_argument("--check", action="store_true",
                    help="recompute each onset's growth with a direct AIC at that Mach")
    ap.add_argument("--own-from", default=None, metavar="JSON",
                    help="evaluate each case at its own lag of a written calibration (no fit): "
                         "the mesh check, e.g. with --boxes 8 16")
    ap.add_argument("--cases", default=",".join(TARGETS))
    ap.add_argument("--out", default=None)
    ns = ap.parse_args()
    boxes = (int(ns.boxes[0]), int(ns.boxes[1]))
    cpu0, wall0 = time.process_time(), time.monotonic()
    digest = inputs_digest()           # of the sources as they are when the run starts
    cases = [load_case(n, boxes) for n in ns.cases.split(",")]
    print(f"{boxes[0]} x {boxes[1]} boxes: tables ready ({time.process_time() - cpu0:.0f} s "
          "CPU)", flush=True)
    if ns.scan:
        for tau in (float(t) for t in ns.scan.split(",")):
            row = []
            for c in cases:
                m = onset(c, tau)
                row.append(f"{c.name} {m:.4f}" if m else f"{c.name} none")
            print(f"tau {tau:5.2f}: " + ", ".join(row), flush=True)
        return 0
    if ns.own_from:
        ref = json.loads(Path(ns.own_from).read_text())
        rows = {}
        for c in cases:
            r = ref["cases"][c.name]["own"]
            rows[c.name] = {"lag_semichords": r["lag_semichords"],
                            f"onset_mach_{ref['boxes'][0]}x{ref['boxes'][1]}": r["onset_mach"],
                            **evaluate(c, r["lag_semichords"], False)}
            print(json.dumps({c.name: rows[c.name]}), flush=True)
        if ns.out:
            Path(ns.out).write_text(json.dumps(pipeline.round_doc(
                {"boxes": list(boxes), "reference": ns.own_from, "cases": rows}), indent=1)
                + "\n")
        return 0
    tau = ns.tau if ns.tau is not None else fit_one_tau(cases, SHARED_RANGE)
    doc: dict[str, Any] = {"inputs_digest": digest, "panelaero": version("panelaero"),
                           "boxes": list(boxes), "shared_lag_semichords": tau,
                           "shared_range": list(SHARED_RANGE), "cases": {}}
    for c in cases:
        row: dict[str, Any] = {"target_onset_mach": TARGETS[c.name],
                               "shared": evaluate(c, tau, ns.check)}
        if ns.per_case:
            own = fit_one_tau([c], OWN_RANGE[c.name])
            row["own"] = {"lag_semichords": own, "range": list(OWN_RANGE[c.name]),
                          **evaluate(c, own, ns.check)}
        row["strip"] = strip_figures(c.name)
        doc["cases"][c.name] = row
        print(json.dumps({c.name: row}), flush=True)
    doc["runtime"] = {"cpu_s": round(time.process_time() - cpu0, 1),
                      "wall_s": round(time.monotonic() - wall0, 1)}
    if ns.out:
        Path(ns.out).write_text(json.dumps(pipeline.round_doc(doc), indent=1) + "\n")
    print(json.dumps(doc["runtime"]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
