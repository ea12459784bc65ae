"""The doublet-lattice mesh study of the F/A-18-class wing (docs/model.md, "Doublet-lattice
aerodynamics", "The aircraft wing on DLM").

The exposed wing of the database cases (side of body to tip, plant_server/nastran/export.py's
`aircraft_mesh`: the four control surfaces' hinge lines and span edges are box lines) on the
pipeline's own 40-mode structure of the case (hinge DOF, 32 beam elements), symmetric root,
at the case's Mach number and density (M 0.9, sea level), without the transonic shock lag
(the doublet lattice is linear potential flow). p-k on the complex GAFs (flutter.py), the
roots of the in-vacuo modes up to 80 Hz tracked over the export's speeds (0.3-3 times the
case's speed), the first crossing below 40 Hz refined to zero damping (export.first_flutter:
what `hil models export-bdf --fly` prints). Two cases: the baseline (clean wing, tip
launcher and missile) and lco_case1 (report Figure 4.1's first LCO store configuration).

* chordwise x spanwise boxes n x 2n from 4 x 8 to 24 x 48, and chordwise and spanwise
  refinements on their own about 12 x 24 (lco_case1);
* the reduced-frequency grid: dlm.K_GRID (12, used) against analysis.K_GRID (20) on 6 x 12;
* the chosen mesh by RULE (below), which the export's default (export.DEFAULT_BOXES) is;
* V-g / V-f, strip theory (the database's own analysis, flutter.plot_vg_vf_compare) against
  the DLM on the chosen mesh, for both cases; for lco_case1 also strip theory without the
  shock lag (the strips' linear aerodynamics, as the DLM's).

Writes docs/dlm/aircraft_convergence.json (with `inputs_digest`: tests/test_dlm_aircraft.py
checks the committed result against the present sources and recomputes its 6 x 12 points),
docs/dlm/aircraft_mesh.png, docs/dlm/baseline_vg.png and docs/dlm/lco_case1_vg.png, and
prints a table. About 12-14 min of CPU (720-840 s measured; 20-33 min wall at nice 10 beside the
other jobs on the 2-core machine; the two 24 x 48 GAFs are 5 min of it):

    nice -n 10 .venv/bin/python tools/dlm_convergence_aircraft.py [--quick] [--out docs/dlm]

--quick stops the series at 12 x 24 and skips the direction series (about 1 min; its JSON
is not the committed one: the test refuses a series that does not reach 24 x 48).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import time
from importlib.metadata import version
from pathlib import Path
from typing import Any

import numpy as np

from plant_server import case as case_files
from plant_server.aeroelastic import analysis, dlm, flutter, pipeline
from plant_server.nastran import export as ex

ROOT = Path(__file__).resolve().parents[1]
CASES = ("baseline", "lco_case1")
SERIES = ((4, 8), (6, 12), (8, 16), (10, 20), (12, 24), (16, 32), (20, 40), (24, 48))
QUICK = SERIES[:5]
DIRECTIONS = ((6, 24), (24, 24), (12, 12), (12, 48))        # about 12 x 24, lco_case1
TOLERANCE = 0.01
RULE = ("the coarsest mesh of the n x 2n series from which on every finer mesh's flutter "
        "speed is within 1 % of the finest mesh's, for both cases")
PLOT_MODE_HZ = 20.0          # V-g / V-f: the roots of the in-vacuo modes up to this
PLOT_SPEEDS = 120


def inputs_digest() -> str:
    """What the study's numbers depend on: the pipeline's source digest (plant_server/
    aeroelastic/*.py: structure, dlm, flutter, aircraft, ...), export.py (mesh, deck, flutter
    point), the two cases' flight conditions, PanelAero's version and the study's series."""
    h = hashlib.sha256()
    h.update(pipeline.source_digest().encode())
    h.update((ROOT / "plant_server" / "nastran" / "export.py").read_bytes())
    for name in CASES:
        flight = json.loads(case_files.case_path(name).read_text())["flight"]
        h.update(json.dumps([name, flight], sort_keys=True).encode())
    h.update(version("panelaero").encode())
    h.update(json.dumps([CASES, SERIES, DIRECTIONS]).encode())
    return h.hexdigest()[:16]


def flutter_point(name: str, boxes: tuple[int, int], k_grid: np.ndarray | None = None,
                  keep: dict[str, Any] | None = None) -> dict[str, Any]:
    """The DLM flutter point of a case on a mesh (export.case_deck / dlm_system /
    first_flutter on the pipeline's own model); `keep` receives the flutter system."""
    deck = ex.case_deck(name, boxes)
    t0 = time.process_time()
    system = ex.dlm_system(deck, ex.pipeline_model(name), k_grid)
    cpu = time.process_time() - t0
    ff = ex.first_flutter(system, deck.speeds)
    if ff is None:
        raise RuntimeError(f"{name} {boxes}: no flutter from {deck.speeds[0]:.0f} to "
                           f"{deck.speeds[-1]:.0f} m/s")
    if keep is not None:
        keep.update(system=system, deck=deck)
    return {"nx": deck.mesh.n_chordwise, "ny": deck.mesh.n_spanwise, "boxes": deck.mesh.n,
            "speed_mps": ff[0], "frequency_hz": ff[1], "gaf_cpu_s": round(cpu, 2)}


def chosen_mesh(series: dict[str, list[dict[str, Any]]], tol: float = TOLERANCE
                ) -> tuple[int, int]:
    """RULE applied to the series of every case (each ordered coarse to fine)."""
    meshes = [(s["nx"], s["ny"]) for s in next(iter(series.values()))]
    ok = np.ones(len(meshes), dtype=bool)
    for pts in series.values():
        assert [(s["nx"], s["ny"]) for s in pts] == meshes
        v = np.array([s["speed_mps"] for s in pts])
        ok &= np.abs(v / v[-1] - 1.0) < tol
    first = len(meshes) - 1              # the finest is within tol of itself
    while first > 0 and ok[first - 1]:
        first -= 1
    return meshes[first]


def extrapolate(pts: list[dict[str, Any]]) -> dict[str, float]:
    """1/n (Richardson) extrapolation from the two finest meshes."""
    a, b = pts[-2], pts[-1]
    r = a["ny"] / b["ny"]
    return {key: (b[key] - r * a[key]) / (1 - r) for key in ("speed_mps", "frequency_hz")}


def richardson(pts: list[dict[str, Any]]) -> dict[str, float]:
    """Three meshes refined by 2 in one direction: the observed order p = log2(d1 / d2) and the
    limit v3 + d2^2 / (d1 - d2) of the flutter speed (d1, d2 the two changes)."""
    v1, v2, v3 = (p["speed_mps"] for p in pts)
    d1, d2 = v2 - v1, v3 - v2
    return {"order": float(np.log2(d1 / d2)), "limit_speed_mps": v3 + d2 * d2 / (d1 - d2)}


def vg_results(name: str, system: flutter.FlutterSystem, v_op: float
               ) -> dict[str, flutter.FlutterResult]:
    """Strip theory (the database's analysis, analysis.analyse_model, with and, for a store
    case, without its shock lag) and the DLM system, over one speed range, the same modes."""
    speeds = np.linspace(ex.SPEED_RANGE[0] * v_op, ex.SPEED_RANGE[1] * v_op, PLOT_SPEEDS)
    omega, _ = system.in_vacuo()
    modes = [int(i) for i in np.flatnonzero(omega <= 2 * np.pi * PLOT_MODE_HZ)]
    out: dict[str, flutter.FlutterResult] = {}
    model, mach, rho, corr, _ = ex.strip_case(name)
    out["strip (database)" if corr is None else "strip + shock lag (database)"] = \
        analysis.analyse_model(model, rho, speeds, mach, "pk", corr,
                               max_mode_hz=PLOT_MODE_HZ)  # type: ignore[assignment]
    if corr is not None:
        out["strip, no shock lag"] = analysis.analyse_model(  # type: ignore[assignment]
            model, rho, speeds, mach, "pk", None, max_mode_hz=PLOT_MODE_HZ)
    out["DLM"] = flutter.pk_method(system, speeds, modes)
    return out


def mesh_plot(out: Path, doc: dict[str, Any]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.5, 3.9))
    chosen = tuple(doc["chosen_mesh"])
    for name, col in zip(CASES, ("C0", "C1"), strict=True):
        pts = doc["cases"][name]["series"]
        inv = np.array([1.0 / s["ny"] for s in pts])
        fin = pts[-1]["speed_mps"]
        for ax, key, scale in ((a1, "speed_mps", 1.0 / fin), (a2, "frequency_hz", 1.0)):
            val = np.array([s[key] for s in pts]) * scale
            ax.plot(inv, val, "o-", color=col, label=f"{name} (finest {fin:.1f} m/s)"
                    if key == "speed_mps" else name)
            for s, x, y in zip(pts, inv, val, strict=True):
                if (s["nx"], s["ny"]) == chosen:
                    ax.plot([x], [y], "s", ms=10, mfc="none", color="k")
                if name == CASES[0]:
                    ax.annotate(f"{s['nx']}x{s['ny']}", (x, y), fontsize=6, xytext=(3, -9),
                                textcoords="offset points")
    a1.axhspan(1 - TOLERANCE, 1 + TOLERANCE, color="0.9", label="finest mesh +- 1 %")
    a1.set_ylabel("flutter speed / finest mesh's")
    a2.set_ylabel("flutter frequency [Hz]")
    for ax in (a1, a2):
        ax.set_xlim(left=0.0)
        ax.set_xlabel("1 / spanwise boxes (chordwise boxes = half of them)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"F/A-18-class exposed wing, DLM p-k, M 0.9 sea level, no shock lag "
                 f"(square: the chosen {chosen[0]} x {chosen[1]})", fontsize=9)
    fig.tight_layout()
    fig.savefig(out / "aircraft_mesh.png", dpi=110)
    plt.close(fig)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=str(ROOT / "docs" / "dlm"))
    ns = ap.parse_args()
    out = Path(ns.out)
    out.mkdir(parents=True, exist_ok=True)
    cpu0, wall0 = time.process_time(), time.monotonic()
    meshes = QUICK if ns.quick else SERIES
    doc: dict[str, Any] = {
        "what": "F/A-18-class exposed wing on DLM: mesh convergence of the first flutter "
                "(p-k, symmetric root, no shock lag) at the case's Mach and density",
        "inputs_digest": inputs_digest(), "panelaero": version("panelaero"),
        "k_grid": dlm.K_GRID.tolist(), "rule": RULE, "tolerance": TOLERANCE,
        "export_default_boxes": list(ex.DEFAULT_BOXES), "cases": {}}
    for name in CASES:
        deck = ex.case_deck(name, meshes[0])
        doc["cases"][name] = {"mach": deck.mach, "density_kg_m3": deck.density,
                              "speeds_mps": [deck.speeds[0], deck.speeds[-1],
                                             int(deck.speeds.size)], "series": []}
        for boxes in meshes:
            p = flutter_point(name, boxes)
            doc["cases"][name]["series"].append(p)
            print(f"{name:10s} {p['nx']:3d} x {p['ny']:3d} ({p['boxes']:4d} boxes): "
                  f"{p['speed_mps']:8.2f} m/s {p['frequency_hz']:7.3f} Hz, GAF "
                  f"{p['gaf_cpu_s']:.1f} s CPU", flush=True)
        pts = doc["cases"][name]["series"]
        doc["cases"][name]["extrapolated_1_over_n"] = extrapolate(pts)
        doc["cases"][name]["finest_pair_change"] = pts[-1]["speed_mps"] / pts[-2]["speed_mps"] - 1
        ff = ex.strip_flutter(name)
        assert ff is not None
        doc["cases"][name]["strip_database"] = {"speed_mps": ff[0], "frequency_hz": ff[1]}
    chosen = chosen_mesh({n: doc["cases"][n]["series"] for n in CASES})
    doc["chosen_mesh"] = list(chosen)
    print(f"chosen mesh ({RULE}): {chosen[0]} x {chosen[1]}; export default "
          f"{ex.DEFAULT_BOXES[0]} x {ex.DEFAULT_BOXES[1]}")
    if not ns.quick:
        doc["directions_lco_case1"] = []
        for boxes in DIRECTIONS:
            p = flutter_point("lco_case1", boxes)
            doc["directions_lco_case1"].append(p)
            print(f"  lco_case1 {boxes[0]} x {boxes[1]}: {p['speed_mps']:.2f} m/s "
                  f"{p['frequency_hz']:.3f} Hz", flush=True)
        at = {(p["nx"], p["ny"]): p for p in doc["directions_lco_case1"]}
        at.update({(p["nx"], p["ny"]): p for p in doc["cases"]["lco_case1"]["series"]})
        chord = richardson([at[(6, 24)], at[(12, 24)], at[(24, 24)]])
        span = richardson([at[(12, 12)], at[(12, 24)], at[(12, 48)]])
        doc["directions_richardson_lco_case1"] = {
            "chordwise_at_24": chord, "spanwise_at_12": span,
            "both_estimate_speed_mps": chord["limit_speed_mps"] + span["limit_speed_mps"]
            - at[(12, 24)]["speed_mps"]}
        print(f"  Richardson: chordwise (at 24 spanwise) order {chord['order']:.2f} -> "
              f"{chord['limit_speed_mps']:.1f} m/s; spanwise (at 12 chordwise) order "
              f"{span['order']:.2f} -> {span['limit_speed_mps']:.1f} m/s; both "
              f"{doc['directions_richardson_lco_case1']['both_estimate_speed_mps']:.1f} m/s")
    doc["k_grids_6x12"] = {}
    for name in CASES:
        doc["k_grids_6x12"][name] = {
            "dlm.K_GRID (12)": flutter_point(name, (6, 12)),
            "analysis.K_GRID (20)": flutter_point(name, (6, 12), analysis.K_GRID)}
        for label, p in doc["k_grids_6x12"][name].items():
            print(f"  {name} 6 x 12, k grid {label}: {p['speed_mps']:.3f} m/s "
                  f"{p['frequency_hz']:.4f} Hz")
    for name in CASES:
        keep: dict[str, Any] = {}
        flutter_point(name, chosen, keep=keep)
        v_op = json.loads(case_files.case_path(name).read_text())["flight"]["speed_mps"]
        res = vg_results(name, keep["system"], v_op)
        doc["cases"][name]["vg_crossings"] = {
            label: [{"speed_mps": v, "frequency_hz": f} for v, f, _ in r.crossings()]
            for label, r in res.items()}
        flutter.plot_vg_vf_compare(
            res, out / f"{name}_vg.png",
            title=f"{name}, M 0.9 sea level: strip theory vs DLM {chosen[0]} x {chosen[1]} "
                  f"(p-k, modes to {PLOT_MODE_HZ:g} Hz)")
    doc["runtime"] = {"cpu_s": round(time.process_time() - cpu0, 1),
                      "wall_s": round(time.monotonic() - wall0, 1)}
    mesh_plot(out, doc)
    name = "aircraft_convergence_quick.json" if ns.quick else "aircraft_convergence.json"
    (out / name).write_text(json.dumps(pipeline.round_doc(doc), indent=1) + "\n")
    print(f"wrote {out / name}, aircraft_mesh.png, {', '.join(f'{n}_vg.png' for n in CASES)} "
          f"({doc['runtime']['cpu_s']:.0f} s CPU, {doc['runtime']['wall_s']:.0f} s wall)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
