"""The Nastran SOL 145 export (plant_server/nastran/export.py, `hil models export-bdf`).

A deck is written with pyNastran for a store case (lco_case1: the tip launcher and missile
on their pitch spring, the outboard MK-84 on its pylon, the aileron on its hinge spring) and
for the Goland wing, read back by pyNastran (cross-referenced: every card's references
resolve), and the model is rebuilt from the read-back cards alone (grids, CBEAM/PBEAM
properties, CONM2 masses, the pylon springs, the aileron's hinge SPOINT/CELAS2 and its
hinge-line grids, the CAERO1 boxes, the spline axis, AERO/FLFACT/MKAERO1/TABDMP1/EIGRL) and
flown by our own solvers: the flutter speed must be the original's within 0.5 %.

* lco_case1 against the pipeline's own 40-mode model: our doublet-lattice p-k (6 x 12 boxes
  at M 0.9, sea level: the deck's aerodynamics) 675.4835 -> 675.4833 m/s, and the
  database's strip-theory analysis (its strips, transonic mask and shock lag) 253.3504 m/s
  both ways (the database's flutter_40_modes).
* Goland, through `hil flutter`'s own code path (wingfile.analyse): a WING.toml rebuilt from
  the deck, strip theory and DLM (6 x 12), against the original file: equal to 1e-6.
* pyNastran's own mass properties of the deck (its reading of the PBEAM non-structural mass
  offsets and the CONM2 offsets, not ours) against our beam's mass and centre of gravity.
* The command: a deck written, an unknown case and lco_rbf refused with exit 2.
About 15 s on the quiet 2-core machine.
"""

from __future__ import annotations

import contextlib
import io
import json
from pathlib import Path

import numpy as np
import pytest

from plant_server.aeroelastic import wingfile
from plant_server.aeroelastic.structure import WingFE
from plant_server.nastran import export as ex

ROOT = Path(__file__).resolve().parents[1]
BOXES = (6, 12)
ROUND_TRIP = 0.005


@pytest.fixture(scope="module")
def lco1(tmp_path_factory: pytest.TempPathFactory) -> tuple[ex.WingDeck, Path, ex.WingDeck]:
    deck = ex.case_deck("lco_case1", BOXES)
    path = ex.write_deck(deck, tmp_path_factory.mktemp("bdf") / "lco_case1.bdf")
    return deck, path, ex.round_trip(path)


def test_the_deck_reads_back_with_every_card(lco1: tuple[ex.WingDeck, Path, ex.WingDeck]
                                             ) -> None:
    deck, path, _ = lco1
    m = ex.read_bdf(path)                      # xref=True: a dangling id raises
    m.validate()                               # pyNastran's checks of every card's fields
    assert m.sol == 145
    n_el = deck.spec.n_elements
    types = [e.type for e in m.elements.values()]
    # CELAS2: the tip body's and the MK-84's pitch springs, the aileron's hinge spring
    assert types.count("CBEAM") == n_el == 32 and types.count("CELAS2") == 3
    assert len(m.properties) == n_el and len(m.rigid_elements) == 2
    assert len(m.masses) == 4 + 4          # the stores, the aileron at its 4 Gauss stations
    assert sorted(m.spoints) == [ex.HINGE_SPOINT0]
    assert {type(c).__name__ for c in m.caeros.values()} == {"CAERO1"}
    assert [s.type for s in m.splines.values()] == ["SPLINE2"]
    assert sorted(a.label for a in m.aesurf.values()) == ["AIL", "ILEF", "OLEF", "TEF"]
    assert all(len(m.aelists[a.alid1].elements) > 0 for a in m.aesurf.values())
    assert m.aero.sym_xz == 1 and m.aero.cref == pytest.approx(2 * deck.b_ref)
    fl = next(iter(m.flutters.values()))
    assert fl.method == "PK"
    assert m.flfacts[fl.mach].factors[0] == pytest.approx(0.9)
    assert m.aero.rho_ref * m.flfacts[fl.density].factors[0] == pytest.approx(1.225, rel=1e-6)
    assert all(mk.machs[0] == pytest.approx(0.9) for mk in m.mkaeros)
    assert next(iter(m.methods.values())).nd == 40
    assert {"COUPMASS", "WTMASS", "LMODES", "KDAMP"} <= set(m.params)
    assert "NOT RUN IN NASTRAN" in path.read_text()
    assert m.case_control_deck.subcases[0].has_parameter("FMETHOD")


def test_the_cards_rebuild_the_written_model(lco1: tuple[ex.WingDeck, Path, ex.WingDeck]
                                             ) -> None:
    deck, _, back = lco1
    a, b = deck.spec, back.spec
    np.testing.assert_allclose(b.nodes_s, a.nodes_s, rtol=0, atol=1e-12)
    assert b.sweep_rad == pytest.approx(a.sweep_rad, rel=1e-12)
    for key in ("ei", "gj", "mass_per_length", "inertia_per_length", "x_cg"):
        np.testing.assert_allclose(getattr(b, key), getattr(a, key), rtol=1e-12, err_msg=key)
    assert len(b.point_masses) == len(a.point_masses) == 4
    for p, q in zip(a.point_masses, b.point_masses, strict=True):
        assert (q.s_m, q.x_m, q.mass_kg, q.i_pitch_kgm2, q.i_roll_kgm2) == pytest.approx(
            (p.s_m, p.x_m, p.mass_kg, p.i_pitch_kgm2, p.i_roll_kgm2), rel=1e-12, abs=1e-12)
        assert (q.pitch_stiffness_nm_rad is None) == (p.pitch_stiffness_nm_rad is None)
        if p.pitch_stiffness_nm_rad is not None:
            assert q.pitch_stiffness_nm_rad == pytest.approx(p.pitch_stiffness_nm_rad)
    (hs,), (hb,) = a.surfaces, b.surfaces
    assert hb.name == hs.name == "ail"
    for f in ("s0_m", "s1_m", "hinge_x_m", "mass_per_length_kg_m", "cg_x_m",
              "radius_of_gyration_m", "hinge_stiffness_nm_rad"):
        assert getattr(hb, f) == pytest.approx(getattr(hs, f), rel=1e-12), f
    # the assembled structure: the same mass and stiffness matrices
    fa, fb = WingFE(a), WingFE(b)
    assert fa.labels_full == fb.labels_full
    np.testing.assert_allclose(fb.m_full, fa.m_full, rtol=0, atol=1e-9 * np.abs(fa.m_full).max())
    np.testing.assert_allclose(fb.k_full, fa.k_full, rtol=0, atol=1e-9 * np.abs(fa.k_full).max())
    np.testing.assert_allclose(back.mesh.corners, deck.mesh.corners, rtol=0, atol=2e-6)
    assert back.mesh.n == deck.mesh.n == BOXES[0] * BOXES[1]
    assert (back.mach, back.density, back.b_ref, back.damping_ratio, back.n_modes) == \
        pytest.approx((deck.mach, deck.density, deck.b_ref, deck.damping_ratio, deck.n_modes),
                      rel=1e-6)
    np.testing.assert_allclose(back.speeds, deck.speeds, rtol=1e-9)
    assert back.k_grid[0] == ex.K_MIN
    np.testing.assert_allclose(back.k_grid[1:], deck.k_grid[1:], rtol=1e-12)


def test_the_interpolation_mpcs_are_our_shape_functions(
        lco1: tuple[ex.WingDeck, Path, ex.WingDeck]) -> None:
    """A mass between two beam grids sits on a grid whose T3, R1, R2 an MPC ties to the
    element's ends with structure.py's shape functions: read back, they are WingFE's rows."""
    deck, path, _ = lco1
    m = ex.read_bdf(path)
    fe = WingFE(deck.spec)
    x0, y0 = deck.axis_origin
    seen = 0
    for mpc in (e for eqs in m.mpcs.values() for e in eqs):
        g = int(mpc.node_ids[0])
        if not ex.INTERP_GRID0 <= g < ex.HINGE_SPOINT0:
            continue
        p = m.nodes[g].get_position() - np.array([x0, y0, 0.0])
        s = float(p @ np.array([np.sin(deck.spec.sweep_rad), np.cos(deck.spec.sweep_rad), 0]))
        row = fe.interpolation(s)["345".index(str(mpc.components[0]))]
        mine = np.zeros(fe.n_full)
        for n, c, a in zip(mpc.node_ids[1:], mpc.components[1:], mpc.coefficients[1:],
                           strict=True):
            mine[3 * (int(n) - 1) + "345".index(str(c))] = -float(a)
        np.testing.assert_allclose(mine, row, rtol=0, atol=1e-12)
        seen += 1
    assert seen == 3 * 7           # 3 store stations + the aileron's 4 Gauss stations


def test_pynastran_reads_our_masses_where_we_put_them(
        lco1: tuple[ex.WingDeck, Path, ex.WingDeck]) -> None:
    """pyNastran's mass properties (its own reading of PBEAM NSM with its M2 offset and of the
    CONM2 offsets; sym_axis 'no': the half wing, not mirrored by AERO's SYMXZ) against ours."""
    from pyNastran.bdf.mesh_utils.mass_properties import mass_properties

    deck, path, _ = lco1
    sp = deck.spec
    e_s = np.array([np.sin(sp.sweep_rad), np.cos(sp.sweep_rad), 0.0])
    e_n = np.array([np.cos(sp.sweep_rad), -np.sin(sp.sweep_rad), 0.0])
    o = np.array([*deck.axis_origin, 0.0])
    mid, le = 0.5 * (sp.nodes_s[1:] + sp.nodes_s[:-1]), np.diff(sp.nodes_s)
    parts = [(m * ll, o + s * e_s + x * e_n)
             for m, ll, s, x in zip(sp.mass_per_length, le, mid, sp.x_cg, strict=True)]
    parts += [(p.mass_kg, o + p.s_m * e_s + p.x_m * e_n) for p in sp.point_masses]
    parts += [(h.mass_per_length_kg_m * (h.s1_m - h.s0_m),
               o + 0.5 * (h.s0_m + h.s1_m) * e_s + h.cg_x_m * e_n) for h in sp.surfaces]
    total = sum(w for w, _ in parts)
    cg = sum(w * r for w, r in parts) / total
    with pytest.warns(UserWarning, match="inertia method for CID != 0"):
        mass, cg_pn, _ = mass_properties(ex.read_bdf(path), sym_axis="no")
    assert mass == pytest.approx(total, rel=1e-9)
    np.testing.assert_allclose(cg_pn, cg, rtol=0, atol=1e-9)


def test_round_trip_flutter_speed_dlm(lco1: tuple[ex.WingDeck, Path, ex.WingDeck]) -> None:
    deck, _, back = lco1
    original = ex.first_flutter(ex.dlm_system(deck, ex.pipeline_model("lco_case1")),
                                deck.speeds)
    rebuilt = ex.first_flutter(ex.dlm_system(back), back.speeds)
    assert original is not None and rebuilt is not None
    assert rebuilt[0] == pytest.approx(original[0], rel=ROUND_TRIP), (original, rebuilt)
    assert rebuilt[1] == pytest.approx(original[1], rel=ROUND_TRIP)
    # measured (docs/model.md, "Nastran export"): 675.4835 -> 675.4833 m/s, 10.430 Hz; the
    # difference is the CAERO1's 8-character fields
    assert original[0] == pytest.approx(675.48, abs=0.05)
    assert rebuilt[0] == pytest.approx(original[0], rel=1e-5)


def test_round_trip_flutter_speed_strip(lco1: tuple[ex.WingDeck, Path, ex.WingDeck]) -> None:
    """The rebuilt beam through the database's own strip-theory analysis (pipeline's
    flutter_sweep: 40 modes, the case's strips, transonic mask and shock lag): the committed
    case's flutter_40_modes."""
    _, _, back = lco1
    doc = json.loads((ROOT / "plant_server" / "data" / "models" / "lco_case1.json").read_text())
    committed = doc["provenance"]["flutter_40_modes"]["speed_mps"]
    rebuilt = ex.strip_flutter("lco_case1", back.spec, back.damping_ratio)
    assert rebuilt is not None
    assert rebuilt[0] == pytest.approx(committed, rel=1e-6)


@pytest.mark.parametrize("aero", ["strip", "dlm"])
def test_goland_round_trip_through_hil_flutter(tmp_path: Path, aero: str) -> None:
    # examples/goland_dlm.toml on 6 x 12 boxes and 50 speeds (its own: 10 x 20, 140)
    text = (ROOT / "examples" / "goland_dlm.toml").read_text()
    for old, new in (("dlm_chordwise = 10", f"dlm_chordwise = {BOXES[0]}"),
                     ("dlm_spanwise = 20", f"dlm_spanwise = {BOXES[1]}"),
                     ('aero = "dlm"', f'aero = "{aero}"\nn_speeds = 50')):
        assert old in text
        text = text.replace(old, new)
    src = tmp_path / "goland.toml"
    src.write_text(text)
    wf = wingfile.load_wing(src)
    path = ex.write_deck(ex.wing_deck(src), tmp_path / "goland.bdf")
    back = ex.wing_file_from_deck(ex.round_trip(path), aero)
    for section in ("wing", "flow"):
        a, b = getattr(wf, section).model_dump(), getattr(back, section).model_dump()
        assert a.keys() == b.keys()
        for k, v in a.items():
            assert b[k] == (pytest.approx(v, rel=1e-9) if isinstance(v, float) else v), k
    original, rebuilt = wingfile.analyse(wf), wingfile.analyse(back)
    v0, v1 = original["flutter"][0]["speed_mps"], rebuilt["flutter"][0]["speed_mps"]
    assert v1 == pytest.approx(v0, rel=1e-6)
    # strip theory at rho = 1.02: 146.8 m/s; DLM on 6 x 12 boxes: 164.4 (docs/model.md)
    assert v0 == pytest.approx({"strip": 146.80, "dlm": 164.40}[aero], abs=0.05)


def _hil(*argv: str) -> tuple[int, str, str]:
    from hil.cli import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(list(argv))
    return code, out.getvalue(), err.getvalue()


def test_command_writes_a_deck_and_refuses_bad_input(tmp_path: Path) -> None:
    out = tmp_path / "deck" / "baseline.bdf"
    code, text, _ = _hil("models", "export-bdf", "baseline", "--out", str(out), "--boxes", "6",
                         "12", "--json")
    assert code == 0 and out.is_file()
    doc = json.loads(text)
    assert doc["boxes"] == 72 and doc["mach"] == pytest.approx(0.9)
    ex.read_bdf(out)
    # without --boxes: the mesh study's 12 x 24 (export.DEFAULT_BOXES; tests/test_dlm_aircraft.py)
    code, text, _ = _hil("models", "export-bdf", "baseline", "--out", str(out), "--json")
    assert code == 0 and json.loads(text)["boxes"] == 12 * 24 == np.prod(ex.DEFAULT_BOXES)
    ca = next(iter(ex.read_bdf(out).caeros.values()))
    assert (len(ca.lchord_ref.fractions) - 1, len(ca.lspan_ref.fractions) - 1) == (12, 24)
    code, _, err = _hil("models", "export-bdf", "no_such_case", "--out", str(out))
    assert code == 2 and "no case 'no_such_case'" in err and "lco_case1" in err
    code, _, err = _hil("models", "export-bdf", "lco_rbf", "--out", str(out))
    assert code == 2 and "clamped" in err
    code, _, err = _hil("models", "export-bdf", "baseline", "--out", str(out), "--boxes", "2",
                        "12")
    assert code == 2 and "cannot resolve" in err
    code, _, err = _hil("models", "export-bdf", str(tmp_path / "none.toml"), "--out", str(out))
    assert code == 2 and "cannot read" in err
