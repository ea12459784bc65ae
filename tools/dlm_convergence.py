"""The doublet-lattice mesh study behind docs/model.md's "Doublet-lattice aerodynamics".

Goland wing (examples/goland.toml's structure), incompressible, rho = 1.02 kg/m^3, symmetric
root (the mirror-image left half), p-k on the complex GAFs (flutter.py), bending and torsion
roots tracked from 100 to 220 m/s and the crossing refined to zero damping:

* boxes of the half wing from 4 x 8 to 20 x 40 (chordwise x spanwise, box aspect ratio 1.67),
  and chordwise and spanwise refinements on their own about 10 x 20;
* the reduced-frequency grid: tests/test_dlm.py's 6 points, dlm.K_GRID's 12 and
  analysis.K_GRID's 20 on 6 x 12 boxes;
* the root conditions: symmetric (used), none (an isolated half wing), and PanelAero's own
  xz_symmetry=True option (its DLM kernel mishandles the mirrored boxes: dlm.py);
* the steady lift slope of the aspect-ratio-3.5 planform (taper 0.35, 25 deg leading-edge
  sweep) at M 0 and 0.8 against the DATCOM / Helmbold-Polhamus estimate.

Writes docs/dlm/convergence.json, docs/dlm/goland_mesh.png and docs/dlm/goland_vg.png (the
strip / DLM V-g and V-f at rho = 1.02) and prints a table. About 1.5 min (1 min CPU).

    .venv/bin/python tools/dlm_convergence.py [--quick] [--out docs/dlm]

--quick stops the mesh series at 12 x 24 and the lift-slope series at 12 x 24 (about 20 s).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from plant_server.aeroelastic import analysis, dlm, flutter
from plant_server.aeroelastic.wingfile import load_wing, uniform_model, uniform_planform

ROOT = Path(__file__).resolve().parents[1]
RHO = 1.02
TEST_K = np.array([0.0, 0.15, 0.3, 0.45, 0.65, 1.0])        # tests/test_dlm.py's GOLAND_K
SPEEDS = np.linspace(100.0, 220.0, 25)


def goland() -> tuple[object, object, float]:
    wf = load_wing(ROOT / "examples" / "goland.toml")
    model, _ = uniform_model(wf.wing, 6)
    pf, x_ea = uniform_planform(wf.wing)
    return model, pf, x_ea


def flutter_point(model: object, q: np.ndarray, k: np.ndarray) -> tuple[float, float]:
    sys_ = flutter.FlutterSystem(model.mass(), model.stiffness(), k, q, model.b_ref, RHO,
                                 C=model.damping())
    res = flutter.pk_method(sys_, SPEEDS, modes=[0, 1])
    v, f, _ = flutter.refine_crossings(sys_, res)[0]
    return float(v), float(2 * np.pi * f)


def dlm_point(model: object, pf: dlm.Planform, x_ea: float, nx: int, ny: int,
              k: np.ndarray = TEST_K, symmetry: str = "symmetric") -> dict[str, float]:
    mesh = dlm.build_mesh(pf, nx, ny)
    t0 = time.process_time()
    q = dlm.generalised_forces(mesh, dlm.model_motion(mesh, model.fe, model.basis, x_ea), k,
                               model.b_ref, symmetry=symmetry)
    cpu = time.process_time() - t0
    v, w = flutter_point(model, q, k)
    return {"nx": nx, "ny": ny, "boxes": mesh.n, "speed_mps": v, "omega_rad_s": w,
            "gaf_cpu_s": cpu}


def xz_symmetry_point(model: object, pf: dlm.Planform, x_ea: float, nx: int, ny: int,
                      k: np.ndarray) -> dict[str, float]:
    """PanelAero's DLM.calc_Qjjs(..., xz_symmetry=True) in place of dlm.panel_aic."""
    import logging

    from panelaero import DLM

    mesh = dlm.build_mesh(pf, nx, ny)
    mot = dlm.model_motion(mesh, model.fe, model.basis, x_ea)
    logging.getLogger().setLevel(logging.ERROR)          # its "flipped panels" warnings
    with np.errstate(all="ignore"):
        aic = DLM.calc_Qjjs(mesh.aerogrid(), [0.0], k / model.b_ref, xz_symmetry=True)[0]
    q = dlm.generalised_forces(mesh, mot, k, model.b_ref, aic=aic)
    v, w = flutter_point(model, q, k)
    return {"nx": nx, "ny": ny, "speed_mps": v, "omega_rad_s": w}


def lift_slopes(meshes: list[tuple[int, int]]) -> list[dict[str, float]]:
    pf = dlm.Planform.from_aspect_ratio(3.5, 0.35, 25.0, semi_span_m=5.0)
    out = []
    for mach in (0.0, 0.8):
        ref = dlm.datcom_lift_slope(pf.aspect_ratio, pf.tan_sweep(0.5), mach)
        for nx, ny in meshes:
            cla = dlm.lift_slope(dlm.build_mesh(pf, nx, ny), mach).real
            out.append({"mach": mach, "nx": nx, "ny": ny, "cl_alpha": cla, "datcom": ref,
                        "error": cla / ref - 1.0})
    return out


def plots(out: Path, series: list[dict[str, float]], vg: dict[str, flutter.FlutterResult]
          ) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.0, 3.8))
    inv = np.array([1.0 / s["ny"] for s in series])
    for ax, key, target, lab in ((a1, "speed_mps", 165.0, "flutter speed [m/s]"),
                                 (a2, "omega_rad_s", 69.5, "flutter frequency [rad/s]")):
        val = np.array([s[key] for s in series])
        ax.axhspan(0.97 * target, 1.03 * target, color="0.88", label=f"{target:g} +- 3 %")
        ax.plot(inv, val, "o-", label="DLM (PanelAero), p-k")
        slope = (val[-1] - val[-2]) / (inv[-1] - inv[-2])      # the 1/n line of the finest two
        lim = val[-1] - slope * inv[-1]
        ax.plot([0.0, inv[-1]], [lim, val[-1]], "k--", lw=1, label=f"1/n limit {lim:.1f}")
        for s, x, y in zip(series, inv, val, strict=True):
            ax.annotate(f"{s['nx']}x{s['ny']}", (x, y), fontsize=6, xytext=(3, 3),
                        textcoords="offset points")
        ax.set_xlim(left=0.0)
        ax.set_xlabel("1 / spanwise boxes (chordwise boxes = half of them)")
        ax.set_ylabel(lab)
        ax.grid(True, alpha=0.3)
    a1.axhline(163.8, color="0.4", ls=":", lw=1, label="UVLM 163.8 / 166, DLM+Roger 164.5")
    a1.axhline(166.0, color="0.4", ls=":", lw=1)
    a1.axhline(164.5, color="0.4", ls=":", lw=1)
    a1.legend(fontsize=6, loc="lower left")
    a2.legend(fontsize=6, loc="upper left")
    fig.suptitle("Goland wing, DLM, rho = 1.02 kg/m^3, incompressible (chordwise x spanwise "
                 "= n x 2n)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out / "goland_mesh.png", dpi=110)
    plt.close(fig)
    flutter.plot_vg_vf_compare(vg, out / "goland_vg.png",
                               title="Goland wing, rho = 1.02 kg/m^3: strip theory vs DLM "
                                     "10 x 20 (p-k)")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=str(ROOT / "docs" / "dlm"))
    ns = ap.parse_args()
    out = Path(ns.out)
    out.mkdir(parents=True, exist_ok=True)
    model, pf, x_ea = goland()
    meshes = [(4, 8), (6, 12), (8, 16), (10, 20), (12, 24)]
    if not ns.quick:
        meshes += [(16, 32), (20, 40)]
    doc: dict[str, object] = {"density_kg_m3": RHO, "mach": 0.0, "k_grid": TEST_K.tolist()}
    series = []
    for nx, ny in meshes:
        series.append(dlm_point(model, pf, x_ea, nx, ny))
        s = series[-1]
        print(f"{nx:3d} x {ny:3d} ({s['boxes']:4d} boxes): {s['speed_mps']:8.2f} m/s "
              f"{s['omega_rad_s']:7.2f} rad/s ({s['omega_rad_s'] / 2 / np.pi:.3f} Hz), "
              f"GAF {s['gaf_cpu_s']:.1f} s CPU", flush=True)
    doc["mesh_series"] = series
    # 1/n extrapolation from the two finest (the flutter speed converges about as 1/n)
    a, b = series[-2], series[-1]
    r = a["nx"] / b["nx"]
    doc["extrapolated_speed_mps"] = (b["speed_mps"] - r * a["speed_mps"]) / (1 - r)
    doc["extrapolated_omega_rad_s"] = (b["omega_rad_s"] - r * a["omega_rad_s"]) / (1 - r)
    print(f"1/n extrapolation: {doc['extrapolated_speed_mps']:.2f} m/s, "
          f"{doc['extrapolated_omega_rad_s']:.2f} rad/s")
    sep = []
    for nx, ny in ((5, 20), (20, 20), (10, 10), (10, 40)):
        sep.append(dlm_point(model, pf, x_ea, nx, ny))
        print(f"  {nx} x {ny}: {sep[-1]['speed_mps']:.2f} m/s {sep[-1]['omega_rad_s']:.2f} "
              "rad/s", flush=True)
    doc["direction_series"] = sep
    grids = {"tests (6)": TEST_K, "dlm.K_GRID (12)": dlm.K_GRID,
             "analysis.K_GRID (20)": analysis.K_GRID}
    doc["k_grids_6x12"] = {}
    for name, k in grids.items():
        p = dlm_point(model, pf, x_ea, 6, 12, k)
        doc["k_grids_6x12"][name] = p
        print(f"k grid {name}: {p['speed_mps']:.3f} m/s {p['omega_rad_s']:.3f} rad/s")
    doc["root_conditions_10x20"] = {
        "symmetric": next(s for s in series if s["nx"] == 10),
        "none": dlm_point(model, pf, x_ea, 10, 20, symmetry="none"),
        "panelaero_xz_symmetry": xz_symmetry_point(model, pf, x_ea, 10, 20, TEST_K),
        "panelaero_xz_symmetry_6x12": xz_symmetry_point(model, pf, x_ea, 6, 12, TEST_K),
    }
    for name, p in doc["root_conditions_10x20"].items():
        print(f"root {name}: {p['speed_mps']:.2f} m/s {p['omega_rad_s']:.2f} rad/s")
    doc["lift_slope_ar35"] = lift_slopes([(6, 12), (12, 24)] if ns.quick
                                         else [(6, 12), (8, 16), (12, 24), (16, 32), (24, 48)])
    for ls in doc["lift_slope_ar35"]:
        print(f"CL_alpha M {ls['mach']}: {ls['nx']} x {ls['ny']} {ls['cl_alpha']:.4f} /rad, "
              f"DATCOM {ls['datcom']:.4f} ({ls['error']:+.2%})")
    # V-g / V-f strip against DLM 10 x 20 at this density
    wide = np.linspace(40.0, 250.0, 106)
    mesh = dlm.build_mesh(pf, 10, 20)
    q = dlm.generalised_forces(mesh, dlm.model_motion(mesh, model.fe, model.basis, x_ea),
                               dlm.K_GRID, model.b_ref)
    sys_d = flutter.FlutterSystem(model.mass(), model.stiffness(), dlm.K_GRID, q, model.b_ref,
                                  RHO, C=model.damping())
    vg = {"strip": analysis.analyse_model(model, RHO, wide, method="pk"),
          "DLM": flutter.pk_method(sys_d, wide)}
    doc["strip_rho_1.02"] = [{"speed_mps": v, "frequency_hz": f, "mode": m}
                             for v, f, m in vg["strip"].crossings()]
    plots(out, series, vg)
    (out / "convergence.json").write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {out / 'convergence.json'}, goland_mesh.png, goland_vg.png")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
