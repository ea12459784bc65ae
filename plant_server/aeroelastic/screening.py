"""Massive failure screening (report section 3.1, Figures 3.2-3.4).

A 20-inch hole at each of 32 locations over the wing (damage.screening_grid), each flown by the
pseudo-hole approach: the baseline modes are kept and only dM and dK of the elements in the hole
change (eq 3.1), so no structural model is rebuilt. The flutter speed of each (g-method, M 0.9
aerodynamics, sea-level density) and its ratio to the undamaged wing's make the map.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from plant_server.aeroelastic import aircraft as ac
from plant_server.aeroelastic import damage as dmg
from plant_server.aeroelastic.analysis import analyse_model
from plant_server.aeroelastic.build import aircraft_model, model_for

SPEEDS = np.linspace(20.0, 600.0, 59)
DENSITY = 1.225
MACH = 0.9


def flutter_of(model: Any) -> tuple[float, float] | None:
    """(speed, frequency) of the first flutter crossing over SPEEDS, g-method, M 0.9, sea level."""
    res = analyse_model(model, DENSITY, SPEEDS, mach=MACH, method="g")
    c = res.crossings()  # type: ignore[attr-defined]
    return (float(c[0][0]), float(c[0][1])) if c else None


def run_screening(holes: list[dmg.Hole] | None = None) -> list[dict[str, Any]]:
    """Flutter speed of the wing with each hole (pseudo hole); rows sorted as the grid."""
    acft = ac.Aircraft(stores=ac.STORE_CONFIGS["clean"])
    base, modes = aircraft_model(acft)
    ref = flutter_of(base)
    if ref is None:
        raise RuntimeError("the undamaged wing does not flutter in the speed range")
    rows = []
    for hole in holes if holes is not None else dmg.screening_grid():
        eff = dmg.hole_effect(hole, acft)
        model, _ = model_for(dmg.damaged_spec(acft.spec(), eff), modes)
        ff = flutter_of(model)
        rows.append({"hole": hole.name, "y_m": hole.y_m, "chord_frac": hole.chord_frac,
                     "flutter_speed_mps": ff[0] if ff else None,
                     "flutter_frequency_hz": ff[1] if ff else None,
                     "ratio": ff[0] / ref[0] if ff else None,
                     "undamaged_speed_mps": ref[0]})
    return rows


def write_map(rows: list[dict[str, Any]], path: Path) -> None:
    """The planform with each hole coloured by its flutter-speed ratio."""
    # matplotlib only when a plot is asked for: the pipeline itself runs without it
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # after use("Agg"): no display backend is ever loaded

    y = np.linspace(ac.SIDE_OF_BODY_Y_M, ac.SEMI_SPAN_M, 50)
    le = np.asarray(ac.leading_edge_x(y))
    te = le + np.asarray(ac.chord(y))
    fig, ax = plt.subplots(figsize=(6.4, 5.2))
    ax.plot(y, -le, "k-", lw=1)
    ax.plot(y, -te, "k-", lw=1)
    ax.plot([y[0], y[0]], [-le[0], -te[0]], "k-", lw=1)
    ax.plot([y[-1], y[-1]], [-le[-1], -te[-1]], "k-", lw=1)
    ax.axvline(ac.FOLD_Y_M, color="0.6", ls=":", lw=1)
    hy = np.array([r["y_m"] for r in rows])
    hx = np.array([float(ac.leading_edge_x(r["y_m"]) + r["chord_frac"] * ac.chord(r["y_m"]))
                   for r in rows])
    ratio = np.array([r["ratio"] if r["ratio"] is not None else np.nan for r in rows])
    sc = ax.scatter(hy, -hx, c=ratio, cmap="viridis_r", s=260, vmin=np.nanmin(ratio),
                    vmax=1.0, edgecolors="k")
    for yy, xx, rr in zip(hy, hx, ratio, strict=True):
        ax.annotate(f"{rr:.2f}" if np.isfinite(rr) else "-", (yy, -xx), ha="center",
                    va="center", fontsize=6, color="w")
    fig.colorbar(sc, ax=ax, label="flutter speed / undamaged")
    ax.set_xlabel("butt line y (m)")
    ax.set_ylabel("- streamwise x (m)")
    ax.set_aspect("equal")
    ax.set_title("Massive screening: 20-inch holes, pseudo-hole flutter speeds")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
