"""The ASE model database: every case the rig flies, built by one deterministic pipeline.

For each case: the F/A-18-class wing with its stores (aircraft.py) -> 40 normal modes ->
strip-theory GAF at the case's Mach number (build.py, strip.py) -> 40-mode flutter analysis
(p-k, flutter.py) -> POD reduction to 3 structural coordinates (reduction.py) -> minimum-state
fit with one lag -> the 7-state plant at the flight speed (statespace.py) -> amplitude-dependent
friction on the critical mode -> the vertical-gust input column b_gust / d_gust (gust.py: the
gust column fitted with the case's D and lag fixed, so the plant's matrices are untouched) ->
an `ase-hil-case/1` JSON with its provenance. lco_rbf has no gust input (rbf.GUST_NOTE).

Cases (report sections 3, 4, 8, 9):
* baseline: the undamaged wing (tip launcher + missile) at M 0.9, sea level;
* damage_case1..3: a 20-inch hole (pseudo-hole, eq 3.1) flown where the damaged wing is
  unstable; damage_caseN_intact: the undamaged wing at that same flight condition in the same
  coordinates, so that a damage event mid-run keeps the state continuous;
* lco_case1..5: the store configurations of report Figure 4.1 at M 0.9, sea level;
* lco_rbf: LCO case 1 with the lateral-directional rigid-body states (rbf.py).

Flight conditions. LCO cases fly the matched point M 0.9 at sea level. Damage flutter speeds are
found as the report's are (ZAERO's fixed Mach and density, velocity swept: a non-matched
analysis) at M 0.9 aerodynamics and sea-level density, and each damage case flies at the
speed where its open-loop amplitude doubles in DAMAGE_DOUBLING_S.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq

from plant_server import __version__
from plant_server.aeroelastic import aircraft as ac
from plant_server.aeroelastic import damage as dmg
from plant_server.aeroelastic.aeromodel import AeroelasticModel
from plant_server.aeroelastic.atmosphere import speed_of_sound
from plant_server.aeroelastic.build import aircraft_model, damping_of, model_for
from plant_server.aeroelastic.gust import GustFit, fit_gust, gust_columns, steady_state
from plant_server.aeroelastic.pipeline import (
    ACTUATORS,
    DENSITY,
    N_SPEEDS,
    NOMINAL,
    TIP_SENSORS,
    Flight,
    first_flutter,
    flutter_sweep,
    friction_on_critical,
    round_doc,
    source_digest,
)
from plant_server.aeroelastic.rbf import build_rbf
from plant_server.aeroelastic.reduction import (
    basis_candidates,
    critical_root,
    fit_aero,
    fit_weights,
    plant,
    reduce,
)
from plant_server.aeroelastic.statespace import least_stable
from plant_server.case import AseCase, save_case

Array = NDArray[np.float64]

DAMAGE_DOUBLING_S = 0.7
MAX_DOUBLING_S = 1.2            # the flown plant's doubling time must not exceed this


@dataclass(frozen=True)
class CaseDef:
    name: str
    description: str
    stores: str
    hole: str | None = None
    kind: str = "lco"                 # lco | damage | damage_intact | baseline


CASE_DEFS: tuple[CaseDef, ...] = (
    CaseDef("baseline", "undamaged wing, tip launcher + missile, M 0.9 sea level", "clean",
            kind="baseline"),
    *(CaseDef(f"damage_case{i}", f"critical damage case {i}: 20-inch hole at report (x, y, z) "
              f"= {dmg.CRITICAL_HOLES[f'damage_case{i}'].report_xyz_in} in", "clean",
              hole=f"damage_case{i}", kind="damage") for i in (1, 2, 3)),
    *(CaseDef(f"lco_case{i}", f"LCO case {i}: {ac.STORE_CONFIGS[f'lco{i}'].description}, "
              "M 0.9 sea level", f"lco{i}") for i in range(1, 6)),
)


def _flutter_doc(ff: tuple[float, float] | None) -> dict[str, float] | None:
    return {"speed_mps": ff[0], "frequency_hz": ff[1]} if ff else None


def speed_for_growth(model: AeroelasticModel, mach: float, correction: object | None,
                     v_lo: float, v_hi: float, sigma: float, rho: float = DENSITY) -> float:
    """Speed at which the least-stable root grows at sigma (1/s), by bracketing."""
    def f(v: float) -> float:
        return critical_root(model, rho, v, mach, correction).s.real - sigma
    return float(brentq(f, v_lo, v_hi, xtol=0.05))


# --- one flexible case ---------------------------------------------------------------------------
@dataclass
class Built:
    case: AseCase
    model40: AeroelasticModel
    model7: AeroelasticModel
    fit: object
    extra: dict[str, Any]


POD_SPEED_TOL, POD_FREQUENCY_TOL = 0.02, 0.03     # report Figure 5.1


def _reduced_from_basis(model40: AeroelasticModel, basis: Array, sv: Array, mach: float,
                        corr: object | None, v_op: float, v_f: float, f_op_hz: float,
                        rho: float) -> tuple[AeroelasticModel, object, dict[str, Any]]:
    # the reduced coordinates keep the structure's (uniform) modal damping ratio
    zeta = float(model40.damping_ratio[0]) if model40.damping_ratio is not None else 0.0
    model7 = model40.with_basis(model40.basis @ basis, np.full(basis.shape[1], zeta))
    k_c = 2 * np.pi * f_op_hz * model7.b_ref / v_op
    ref_f = critical_root(model7, rho, v_f, mach, corr)
    ref_op = critical_root(model7, rho, v_op, mach, corr)
    fit, match = fit_aero(model7, mach, corr, k_c, rho, (v_f, ref_f.s), (v_op, ref_op.s))
    # The gust input column, fitted with the case's D and lag fixed (gust.py).
    gust = fit_gust(model7, fit, fit_weights(fit.k, k_c, match["weight_width_kc"]), k_c, mach,
                    corr)
    return model7, fit, {"pod_singular_values": [float(x) for x in sv[:8]],
                         "pod_basis_modal": basis.tolist(), "rfa_match": match, "k_c": k_c,
                         "gust_fit": gust}


def _plant_check(model7: AeroelasticModel, fit: object, speeds: Array, v_op: float,
                 flutter40: tuple[float, float] | None, s40_op: complex, rho: float
                 ) -> tuple[float, dict[str, Any]]:
    """The 7-state plant against the 40-mode analysis: a cost (0 when within Figure 5.1's
    tolerances and no other root grows at the flight speed) and what it measured."""
    ff7 = _flutter_of_plant(model7, fit, speeds, rho)
    ev = plant(model7, fit, rho, v_op, {}).eigenvalues()  # type: ignore[arg-type]
    ev = ev[ev.imag > 2 * np.pi * 0.5]
    hump = int(np.argmin(np.abs(ev - s40_op)))
    others = float(np.sum(np.clip(np.delete(ev, hump).real, 0.0, None)))
    info: dict[str, Any] = {"flutter_7_states": ff7, "spurious_growth_per_s": others}
    if flutter40 is None or ff7 is None:
        # a plant that does not flutter where the 40-mode wing does fails the check outright
        return (0.0 if flutter40 is None and ff7 is None else 1e6), info
    dv = (ff7[0] - flutter40[0]) / flutter40[0]
    df = (ff7[1] - flutter40[1]) / flutter40[1]
    info.update(speed_error=dv, frequency_error=df)
    cost = max(abs(dv) / POD_SPEED_TOL, abs(df) / POD_FREQUENCY_TOL, 1.0) - 1.0 + others / 0.01
    return float(cost), info


def _reduce_and_fit(model40: AeroelasticModel, mach: float, corr: object | None, v_op: float,
                    flutter40: tuple[float, float] | None, speeds: Array, rho: float = DENSITY
                    ) -> tuple[AeroelasticModel, object, dict[str, Any]]:
    """POD + minimum-state fit; the reference snapshots first, other weightings if needed.

    The reference POD (reduction.reduce) is kept wherever its 7-state plant meets the report's
    Figure 5.1 check (flutter speed within 2 %, frequency within 3 % of the 40-mode analysis)
    with no other root growing at the flight speed. Where it does not, the three best-ranked
    weightings of reduction.basis_candidates are fitted too and the plant closest to the check
    is flown; provenance["pod_selection"] records what was tried and why.
    """
    v_f = flutter40[0] if flutter40 else 1.3 * v_op
    cr_op = critical_root(model40, rho, v_op, mach, corr)
    shapes = [cr_op.shape, critical_root(model40, rho, v_f, mach, corr).shape,
              critical_root(model40, rho, 0.9 * v_f, mach, corr).shape]
    basis, sv = reduce(model40, rho, np.array(sorted({0.9 * v_f, v_f, v_op})), mach, corr,
                       shapes, cr_op.freq_hz)
    best = _reduced_from_basis(model40, basis, sv, mach, corr, v_op, v_f, cr_op.freq_hz, rho)
    cost, info = _plant_check(best[0], best[1], speeds, v_op, flutter40, cr_op.s, rho)
    tried: list[dict[str, Any]] = [{"snapshots": "reference", "cost": cost, **info}]
    if cost > 0.0 and flutter40 is not None:
        for cand in basis_candidates(model40, rho, mach, corr, v_op, flutter40, shapes):
            built = _reduced_from_basis(model40, cand.basis, cand.singular_values, mach, corr,
                                        v_op, v_f, cr_op.freq_hz, rho)
            c, inf = _plant_check(built[0], built[1], speeds, v_op, flutter40, cr_op.s, rho)
            tried.append({"snapshots": cand.weights, "exact_gaf": cand.detail, "cost": c, **inf})
            if c < cost:
                best, cost = built, c
    chosen = int(np.argmin([t["cost"] for t in tried]))
    best[2]["pod_selection"] = {"chosen": chosen, "tried": tried}
    return best


def _chosen_flutter(red: dict[str, Any]) -> tuple[float, float] | None:
    """The flown 7-state plant's first flutter, as _plant_check measured it over the sweep."""
    sel = red["pod_selection"]
    return sel["tried"][sel["chosen"]]["flutter_7_states"]  # type: ignore[no-any-return]


def _flutter_of_plant(model7: AeroelasticModel, fit: object, speeds: Array, rho: float
                      ) -> tuple[float, float] | None:
    """First zero-damping crossing of the 7-state plant over a speed sweep (exact eigenvalues)."""
    def root(v: float) -> complex:
        ev = plant(model7, fit, rho, v, {}).eigenvalues()  # type: ignore[arg-type]
        return complex(ev[least_stable(ev)])

    g = [root(float(v)).real for v in speeds]
    for i in range(len(g) - 1):
        if g[i] < 0 <= g[i + 1]:
            v = float(brentq(lambda x: root(x).real, float(speeds[i]), float(speeds[i + 1]),
                             xtol=0.01))
            return v, abs(root(v).imag) / (2 * np.pi)
    return None


def _case_json(name: str, description: str, model7: AeroelasticModel, fit: object,
               v_op: float, flight: Flight, friction: bool, provenance: dict[str, Any],
               gust: GustFit | None = None) -> tuple[AseCase, float | None]:
    rho = flight.density
    pts = ac.sensor_points()
    ss = plant(model7, fit, rho, v_op, pts)  # type: ignore[arg-type]
    rows = model7.point_rows(pts)
    fr, lco_g = friction_on_critical(ss, rows, model7)
    b_gust = d_gust = None
    if gust is not None:
        b_gust, d_gust = gust_columns(model7, fit, gust, rho, v_op,  # type: ignore[arg-type]
                                      rows)
        z = steady_state(ss.a, b_gust)
        provenance = {**provenance, "gust": {
            **gust.provenance(),
            "steady_tip_m_per_m_s": [float(r @ z[:ss.n_struct]) for r in rows]}}
    flight_doc = {"mach": flight.mach, "altitude_m": flight.altitude_m, "speed_mps": v_op,
                  "density_kg_m3": rho, "semi_chord_m": model7.b_ref, "n_rigid": 0}
    case = AseCase(name=name, description=description, n_modes=ss.n_struct, n_lag=ss.n_lag,
                   a=ss.a, b_pos=ss.b_pos, b_rate=ss.b_rate, c=ss.c, d_pos=ss.d_pos,
                   d_rate=ss.d_rate, sensors=TIP_SENSORS, actuators=ACTUATORS,
                   friction=(fr,) if friction else (), flight=flight_doc,
                   lco_amplitude_g=lco_g if friction else None, provenance=provenance,
                   mode_tip_m=rows[0].copy(), b_gust=b_gust, d_gust=d_gust)
    return case, lco_g


def build_lco_or_baseline(cd: CaseDef, aircraft: ac.Aircraft | None = None,
                          flight: Flight = NOMINAL, onset: bool = True) -> Built:
    """An LCO or the baseline case: the wing with its stores, flown at the matched point of
    `flight`. `aircraft` (default: the case's store configuration, no dispersion) may carry a
    dispersion; onset=False skips the hump-onset search (provenance only, about half the
    build time: `hil models build-case`)."""
    cfg = ac.STORE_CONFIGS[cd.stores]
    acft = aircraft if aircraft is not None else ac.Aircraft(stores=cfg)
    corr = ac.transonic_correction(cfg)
    model40, modes = aircraft_model(acft)
    v_op, rho, mach = flight.matched_speed, flight.density, flight.mach
    speeds = np.linspace(0.5 * v_op, 1.6 * v_op, N_SPEEDS)
    res40, cross40 = flutter_sweep(model40, mach, corr, speeds, rho)
    ff40 = first_flutter(cross40, critical_root(model40, rho, v_op, mach, corr).freq_hz
                         if cd.kind == "lco" else None)
    model7, fit, red = _reduce_and_fit(model40, mach, corr, v_op, ff40, speeds, rho)
    ff7 = _chosen_flutter(red)
    extra = {"hump_onset_mach": hump_onset_mach(model40, cfg) if onset else None}
    cr = critical_root(model40, rho, v_op, mach, corr)
    prov = _provenance(cd, acft, flight, None, modes.freq_hz, ff40, ff7, red, fit, cr, extra)
    case, _ = _case_json(cd.name, cd.description, model7, fit, v_op, flight, True, prov,
                         red["gust_fit"])
    return Built(case, model40, model7, fit, {"result40": res40})


def hump_onset_mach(model40: AeroelasticModel, cfg: ac.StoreConfig) -> float | None:
    """Matched-point (sea level) Mach number where the least-stable root turns unstable."""
    corr = ac.transonic_correction(cfg)

    def g(m: float) -> float:
        return critical_root(model40, DENSITY, m * speed_of_sound(0.0), m, corr).s.real

    grid = np.arange(0.70, 0.981, 0.02)
    vals = [g(float(m)) for m in grid]
    for i in range(len(grid) - 1):
        if vals[i] < 0 <= vals[i + 1]:
            return float(brentq(g, float(grid[i]), float(grid[i + 1]), xtol=1e-3))
    return None


def _provenance(cd: CaseDef, acft: ac.Aircraft, flight: Flight, hole: dmg.Hole | None,
                freqs40: Array, ff40: tuple[float, float] | None,
                ff7: tuple[float, float] | None, red: dict[str, Any], fit: object,
                cr: Any, extra: dict[str, Any]) -> dict[str, Any]:
    errs = fit.term_errors()  # type: ignore[attr-defined]
    cfg = acft.stores
    check = None
    if ff40 and ff7:
        check = {"speed_error": (ff7[0] - ff40[0]) / ff40[0],
                 "frequency_error": (ff7[1] - ff40[1]) / ff40[1]}
    inputs = {"stores": asdict(cfg), "box": asdict(acft.box),
              "hole": asdict(hole) if hole else None,
              "mach": flight.mach, "density_kg_m3": flight.density, "n_modes": len(freqs40),
              "structural_damping_ratio": damping_of(acft),
              "transonic_correction": (asdict(c) if (c := ac.transonic_correction(cfg))
                                       else None)}
    if acft.dispersion != ac.Dispersion():
        inputs["dispersion"] = asdict(acft.dispersion)
    return {
        "pipeline": "plant_server.aeroelastic",
        "package_version": __version__,
        "source_sha256": source_digest(),
        "inputs": inputs,
        "natural_frequencies_hz": [float(f) for f in freqs40[:12]],
        "flutter_40_modes": {"speed_mps": ff40[0], "frequency_hz": ff40[1]} if ff40 else None,
        "flutter_7_states": {"speed_mps": ff7[0], "frequency_hz": ff7[1]} if ff7 else None,
        "reduction_check": check,
        "critical_mode_at_flight": {"frequency_hz": cr.freq_hz, "damping_ratio": cr.damping_ratio},
        "rfa": {"n_lag": 1, "lag": float(fit.lags[0]), "overall_error": errs.overall,  # type: ignore[attr-defined]
                "worst_error": errs.worst, "per_term_error": errs.per_element.tolist(),
                "match": red["rfa_match"]},
        "pod_singular_values": red["pod_singular_values"],
        "pod_selection": red["pod_selection"],
        **extra,
    }


def build_damage(cd: CaseDef, aircraft: ac.Aircraft | None = None, hole: dmg.Hole | None = None,
                 flight: Flight = NOMINAL, speed_mps: float | None = None,
                 actual_hole: bool = False, twin: bool = True) -> tuple[Built, ...]:
    """The damaged case (pseudo hole) and its intact twin in the same coordinates.

    The database builds it from the case's critical hole and finds the flight speed where the
    open-loop amplitude doubles in DAMAGE_DOUBLING_S. `hil models build-case` gives its own
    aircraft (dispersion), hole and flight and, with speed_mps, flies the wing at that speed
    (the base case's: the same flight, another wing); then the provenance-only sweeps of the
    intact and actual-hole wings are skipped. actual_hole: the modes are recomputed for the
    damaged structure and flown (no twin: a mid-run damage event needs the pseudo hole).
    """
    if cd.hole is None:
        raise ValueError(f"{cd.name}: not a damage case")
    hole = hole if hole is not None else dmg.CRITICAL_HOLES[cd.hole]
    acft = aircraft if aircraft is not None else ac.Aircraft(stores=ac.STORE_CONFIGS[cd.stores])
    mach, rho = flight.mach, flight.density
    zeta = damping_of(acft)
    intact40, base_modes = aircraft_model(acft)
    eff = dmg.hole_effect(hole, acft)
    pseudo40, _ = model_for(dmg.damaged_spec(acft.spec(), eff), base_modes, damping_ratio=zeta)
    speeds = np.linspace(40.0, 600.0, N_SPEEDS)
    if actual_hole:
        flown40, flown_modes = model_for(dmg.damaged_spec(acft.spec(), eff), damping_ratio=zeta)
        twin = False
    else:
        flown40, flown_modes = pseudo40, base_modes
    res_p, cross_p = flutter_sweep(flown40, mach, None, speeds, rho)
    ff_p = first_flutter(cross_p)
    extra: dict[str, Any] = {}
    if speed_mps is None:
        _, cross_base = flutter_sweep(intact40, mach, None, speeds, rho)
        actual40, actual_modes = model_for(dmg.damaged_spec(acft.spec(), eff),
                                           damping_ratio=zeta)
        _, cross_a = flutter_sweep(actual40, mach, None, speeds, rho)
        extra = {"flutter_actual_hole": _flutter_doc(first_flutter(cross_a)),
                 "flutter_undamaged": _flutter_doc(first_flutter(cross_base)),
                 "actual_hole_natural_frequencies_hz":
                     [float(f) for f in actual_modes.freq_hz[:12]]}
        if ff_p is None:
            raise RuntimeError(f"{cd.name}: the damaged wing does not flutter below 600 m/s")
        sigma = np.log(2.0) / DAMAGE_DOUBLING_S
        v_op = speed_for_growth(flown40, mach, None, ff_p[0], 2.5 * ff_p[0], sigma, rho)
        # The flown (7-state) plant must double within the stated time too: where its flutter
        # speed lies above the 40-mode one (see reduction_check), fly a little faster.
        for _ in range(8):
            model7, fit, red = _reduce_and_fit(flown40, mach, None, v_op, ff_p, speeds, rho)
            ev = plant(model7, fit, rho, v_op, {}).eigenvalues()  # type: ignore[arg-type]
            if ev[least_stable(ev)].real >= np.log(2.0) / MAX_DOUBLING_S:
                break
            v_op *= 1.03
        extra["flight_note"] = ("non-matched: M 0.9 aerodynamics, sea-level density, speed "
                                f"where the open-loop amplitude doubles in {DAMAGE_DOUBLING_S} s")
    else:
        v_op = speed_mps
        model7, fit, red = _reduce_and_fit(flown40, mach, None, v_op, ff_p, speeds, rho)
        extra["flight_note"] = (f"non-matched: M {mach:g} aerodynamics, the density at "
                                f"{flight.altitude_m:g} m, flown at the base case's speed")
        extra["flown_structure"] = "actual hole" if actual_hole else "pseudo hole"
    ff7 = _chosen_flutter(red)
    cr = critical_root(flown40, rho, v_op, mach, None)
    prov = _provenance(cd, acft, flight, hole, base_modes.freq_hz if not actual_hole else
                       flown_modes.freq_hz, ff_p, ff7, red, fit, cr, extra)
    case, _ = _case_json(cd.name, cd.description, model7, fit, v_op, flight, True, prov,
                         red["gust_fit"])
    built = [Built(case, flown40, model7, fit, {"result40": res_p})]
    if twin:
        # The intact twin: the same POD coordinates and aerodynamics, the undamaged structure.
        intact7 = intact40.with_basis(model7.basis, model7.damping_ratio)
        twin_prov = {**prov, "twin_of": cd.name, "note": "undamaged structure in the "
                     f"coordinates of {cd.name}: a damage event switches to it with the state "
                     "kept"}
        twin_case, _ = _case_json(f"{cd.name}_intact", f"undamaged wing flown as {cd.name} "
                                  "(same coordinates, for a damage event mid-run)", intact7, fit,
                                  v_op, flight, True, twin_prov, red["gust_fit"])
        built.append(Built(twin_case, intact40, intact7, fit, {}))
    return tuple(built)


def buildable() -> tuple[list[str], dict[str, str]]:
    """The case names build_all builds by name, and the cases built only with another (the
    damage cases' intact twins: name -> the case that builds it)."""
    names = [cd.name for cd in CASE_DEFS] + ["lco_rbf"]
    twins = {f"{cd.name}_intact": cd.name for cd in CASE_DEFS if cd.kind == "damage"}
    return names, twins


def build_all(out_dir: Path | None = None, names: list[str] | None = None,
              log: Any = print) -> list[AseCase]:
    cases: list[AseCase] = []
    for cd in CASE_DEFS:
        if names and cd.name not in names:
            continue
        log(f"building {cd.name} ...")
        if cd.kind == "damage":
            built = list(build_damage(cd))
        else:
            built = [build_lco_or_baseline(cd)]
        for b in built:
            cases.append(_save(b.case, out_dir, log))
    if not names or "lco_rbf" in names:
        log("building lco_rbf ...")
        cases.append(_save(build_rbf(), out_dir, log))
    return cases


def _save(case: AseCase, out_dir: Path | None, log: Any) -> AseCase:
    """Round for a deterministic JSON, reload (so the saved file is what flies), write."""
    rounded = AseCase.from_json(round_doc(case.to_json()))
    log(f"  wrote {save_case(rounded, out_dir)}")
    return rounded


def summary_table(cases: list[AseCase]) -> list[dict[str, Any]]:
    rows = []
    for c in cases:
        p = c.provenance
        rows.append({"case": c.name, "speed_mps": c.flight["speed_mps"],
                     "flutter40": p.get("flutter_40_modes"), "flutter7": p.get("flutter_7_states"),
                     "check": p.get("reduction_check"), "lco_g": c.lco_amplitude_g,
                     "critical": p.get("critical_mode_at_flight"),
                     "onset": p.get("hump_onset_mach")})
    return rows


def dump(rows: list[dict[str, Any]]) -> str:
    return json.dumps(round_doc(rows, 4), indent=1)
