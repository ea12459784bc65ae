"""`hil models export-bdf CASE --out FILE.bdf`: a Nastran SOL 145 deck of a case's wing.

    hil models export-bdf lco_case1 --out lco_case1.bdf [--boxes NX NY] [--fly [--no-shock-lag]]
        [--json]
    hil models export-bdf examples/goland_dlm.toml --out goland.bdf

CASE is a database case (the flexible ones: lco_rbf's free fuselage is not in a deck) or a
uniform wing file (WING.toml). What the deck holds and what it approximates:
plant_server/nastran/export.py and docs/model.md, "Nastran export". With --fly the written
deck is read back (pyNastran) and its model flown by our doublet-lattice p-k: the flutter
point a Nastran run of the deck is to be compared with; on a store case with an outboard store
--fly also flies it with the DLM's transonic shock lag (dlm_transonic.py, not in the deck:
the hump mode), unless --no-shock-lag. Exit codes: 0 written, 2 bad input
(an unknown case, an invalid wing file, a mesh the planform cannot take, an unwritable
path, pyNastran not installed).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from plant_server.aeroelastic import aircraft as ac
from plant_server.aeroelastic import dlm, dlm_transonic, flutter
from plant_server.nastran import export as ex

DESCRIPTION = """\
Write a Nastran SOL 145 (flutter, PK) bulk-data deck of a database case's wing, or of a
uniform WING.toml, with pyNastran. The deck holds: the beam of our structural model (GRID,
CBEAM/PBEAM: EI, GJ, the section mass as non-structural mass with its centre-of-gravity
offset and pitch inertia; vertical bending and torsion only, SPC1 126 on every grid, the
root clamped), the stores as CONM2 (a store on a pitch-flexible pylon on its own GRID with
RBE2 + CELAS2), one CAERO1 of doublet-lattice boxes (our dlm.py mesh: AEFACT divisions), a
SPLINE2 beam spline, AESURF/AELIST for the four control surfaces, AERO (SYMXZ = 1, REFC = 2
b_ref), MKAERO1 at the case's Mach number, FLFACT (density ratio 1 at the case's density,
Mach, velocities), FLUTTER PK, EIGRL, TABDMP1 and PARAMs; masses between beam grids on grids
tied to the element ends by MPC with our shape functions; the aileron's hinge DOF as an
SPOINT on a CELAS2 spring with hinge-line grids (MPC) carrying its mass. Approximated: the
aileron's elastic hinge rotation moves no box (as in our DLM), Nastran's own beam mass
matrix and SPLINE2, damping as the modal critical ratio. Not in the deck: the transonic
shock-lag correction of the store cases (Nastran's DLM has none), strip theory, actuators,
sensors, friction. Nobody on this project has run the deck in Nastran: it is read back by
pyNastran and flown by our own doublet-lattice p-k solver in the tests (docs/model.md,
"Nastran export"). A Nastran run of the deck is to be compared with that DLM flutter point
(--fly), not with the database's strip-theory flutter speed. On a store case with an outboard
store --fly also prints the DLM's flutter with its transonic shock lag (dlm_transonic: a
first-order lag on the pressures of the outer wing's boxes, calibrated on the report's hump
onsets; not in the deck); --no-shock-lag leaves it out."""


def add_parser(msub: Any) -> None:
    e = msub.add_parser("export-bdf", help="write a Nastran SOL 145 deck of a case's wing "
                        "(pyNastran; not run in Nastran here)", description=DESCRIPTION,
                        formatter_class=argparse.RawDescriptionHelpFormatter)
    e.add_argument("case", metavar="CASE",
                   help="a database case name (e.g. lco_case1) or a WING.toml path")
    e.add_argument("--out", required=True, metavar="FILE.bdf", help="the deck to write")
    e.add_argument("--boxes", nargs=2, type=int, metavar=("NX", "NY"),
                   help="chordwise and spanwise doublet-lattice boxes of the half wing "
                        f"(default {ex.DEFAULT_BOXES[0]} x {ex.DEFAULT_BOXES[1]} for a case, "
                        "the wing file's dlm_chordwise x dlm_spanwise for a WING.toml)")
    e.add_argument("--fly", action="store_true",
                   help="read the written deck back and fly it with our doublet-lattice p-k "
                        "(the flutter point to compare a Nastran run with)")
    e.add_argument("--no-shock-lag", action="store_true",
                   help="with --fly: no transonic shock lag on the DLM (linear potential flow "
                        "only, what the deck itself holds)")
    e.add_argument("--json", action="store_true", help="print a line of JSON")


def shock_lag_of(case: str) -> dlm_transonic.DlmShockLag | None:
    """The DLM shock lag of a database case (its store configuration's, dlm_transonic), None
    for a wing file, a damage case (the database's strips give those none either) or a wing
    without an outboard store."""
    if case.endswith(".toml"):
        return None
    cd = ex.FLEXIBLE_KINDS.get(case.removesuffix("_intact"))
    if cd is None or cd.hole is not None:
        return None
    return dlm_transonic.for_stores(ac.STORE_CONFIGS[cd.stores])


def lagged_system(deck: ex.WingDeck, shock: dlm_transonic.DlmShockLag) -> flutter.FlutterSystem:
    """export.dlm_system of a (read-back) deck with the shock lag on the boxes' pressures."""
    plain = ex.modal_model(deck.spec, deck.n_modes, deck.damping_ratio, deck.b_ref)
    x0, y0 = deck.axis_origin
    local = replace(deck.mesh, corners=deck.mesh.corners - np.array([x0, y0, 0.0]))
    motion = dlm.model_motion(local, plain.fe, plain.basis, 0.0)
    q = dlm_transonic.generalised_forces(deck.mesh, motion, deck.k_grid, deck.b_ref,
                                         deck.mach, shock)
    return flutter.FlutterSystem(M=plain.mass(), K=plain.stiffness(), C=plain.damping(),
                                 k_grid=deck.k_grid, Q=q, b_ref=deck.b_ref, rho=deck.density,
                                 mach=deck.mach)


def main(ns: argparse.Namespace) -> int:
    t0 = time.monotonic()
    boxes = tuple(ns.boxes) if ns.boxes else None
    if boxes is not None and not (2 <= boxes[0] <= 40 and 2 <= boxes[1] <= 80):
        print("hil models export-bdf: --boxes needs 2-40 chordwise and 2-80 spanwise",
              file=sys.stderr)
        return 2
    try:
        deck = ex.make_deck(ns.case, boxes)  # type: ignore[arg-type]
        path = ex.write_deck(deck, Path(ns.out))
        doc: dict[str, Any] = {"path": str(path), "case": ns.case, "boxes": deck.mesh.n,
                               "beam_grids": len(deck.spec.nodes_s),
                               "point_masses": len(deck.spec.point_masses),
                               "hinged_surfaces": len(deck.spec.surfaces), "mach": deck.mach,
                               "density_kg_m3": deck.density, "notes": deck.notes}
        if ns.fly:
            back = ex.round_trip(path)
            ff = ex.first_flutter(ex.dlm_system(back), back.speeds)
            doc["dlm_flutter"] = ({"speed_mps": ff[0], "frequency_hz": ff[1]} if ff else None)
            shock = None if ns.no_shock_lag else shock_lag_of(ns.case)
            if shock is not None:
                fs = ex.first_flutter(lagged_system(back, shock), back.speeds)
                doc["dlm_shock_lag"] = {"lag_semichords": shock.lag_semichords,
                                        "y_from_m": shock.y_from_m}
                doc["dlm_flutter_shock_lag"] = ({"speed_mps": fs[0], "frequency_hz": fs[1]}
                                                if fs else None)
    except ValueError as exc:             # ExportError and the mesh builder's refusals
        print(f"hil models export-bdf: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"hil models export-bdf: cannot write {ns.out}: {exc.strerror or exc}",
              file=sys.stderr)
        return 2
    doc["seconds"] = round(time.monotonic() - t0, 2)
    if ns.json:
        print(json.dumps(doc))
        return 0
    print(f"wrote {path}: SOL 145, {doc['beam_grids']} beam grids, {doc['point_masses']} "
          f"point masses, {doc['hinged_surfaces']} hinged surface(s), {doc['boxes']} CAERO1 "
          f"boxes, M {deck.mach:g}, rho {deck.density:.4g} kg/m^3 (not run in Nastran here)")
    for note in deck.notes:
        print(f"  {note}")
    if ns.fly:
        ff = doc["dlm_flutter"]
        print("  our DLM p-k of the read-back deck: " + (
            f"flutter {ff['speed_mps']:.2f} m/s, {ff['frequency_hz']:.3f} Hz" if ff else
            f"no flutter from {deck.speeds[0]:.0f} to {deck.speeds[-1]:.0f} m/s"))
        if "dlm_flutter_shock_lag" in doc:
            fs, sh = doc["dlm_flutter_shock_lag"], doc["dlm_shock_lag"]
            print(f"  with the DLM shock lag ({sh['lag_semichords']:g} semichords from y = "
                  f"{sh['y_from_m']:g} m at M {deck.mach:g}; --no-shock-lag: without): " + (
                      f"flutter {fs['speed_mps']:.2f} m/s, {fs['frequency_hz']:.3f} Hz" if fs
                      else f"no flutter from {deck.speeds[0]:.0f} to {deck.speeds[-1]:.0f} m/s"))
    return 0
