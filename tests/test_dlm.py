"""Doublet-lattice aerodynamics (plant_server/aeroelastic/dlm.py, PanelAero's kernels).

* The half-wing reduction (symmetric / antisymmetric images) against meshing both halves, and
  PanelAero's own xz_symmetry option against both.
* PanelAero's AIC at k ~ 0 against its steady VLM lift slope (flat rectangular wing).
* The lift slope of a swept trapezoidal planform (aspect ratio 3.5, 25 deg sweep) at M 0 and
  M 0.8 against the DATCOM / Helmbold-Polhamus lifting-surface estimate (within 5 %).
* The unsteady lift of an aspect-ratio-20 wing against Theodorsen's strips (the k convention).
* The mesh builder, the beam spline and the control-surface columns.
* The Goland wing with DLM, incompressible, rho = 1.02 kg/m^3 (the density of SHARPy's Goland
  flutter test, ../shared/reference/benchmarks.md): flutter within 3 % of 165 m/s and
  69.5 rad/s, and the flutter speed moving less than 1 % between the two finest meshes of the
  study (8 x 16 and 10 x 20 boxes a half; the study itself, to 16 x 32, is
  tools/dlm_convergence.py and docs/model.md).
* `hil flutter --compare` (strip and DLM side by side; the strip check unchanged).
Each test is a few seconds at most (the Goland pair shares one fixture: about 4 s).
"""

from __future__ import annotations

import contextlib
import io
import json
import logging
from pathlib import Path

import numpy as np
import pytest

from plant_server.aeroelastic import dlm, flutter
from plant_server.aeroelastic.strip import StripSet, strip_gaf
from plant_server.aeroelastic.wingfile import load_wing, uniform_model, uniform_planform

ROOT = Path(__file__).resolve().parents[1]


def _rect(nx: int = 4, ny: int = 8) -> dlm.PanelMesh:
    return dlm.build_mesh(dlm.Planform(2.0, 1.0, 1.0), nx, ny)


# --- symmetry ----------------------------------------------------------------------------------
@pytest.mark.parametrize("k", [0.0, 0.4, 1.5])
def test_half_wing_images_equal_both_halves(k: float) -> None:
    half = _rect()
    both = half.mirrored_both_halves()
    n = half.n
    w = np.random.default_rng(3).normal(size=n)
    full = dlm.panel_aic(both, 0.5, [k], symmetry="none")[0]
    for sym, left in (("symmetric", w), ("antisymmetric", -w)):
        cp_full = full @ np.concatenate([left, w])
        cp_half = dlm.panel_aic(half, 0.5, [k], symmetry=sym)[0] @ w
        np.testing.assert_allclose(cp_half, cp_full[n:], rtol=0, atol=1e-10 * abs(cp_full).max())
        # and the left half's pressures are the mirror image (or its negative)
        np.testing.assert_allclose(cp_full[:n], cp_full[n:] * np.sign(left @ w), atol=1e-10
                                   * abs(cp_full).max())


def test_panelaero_xz_symmetry_against_both_halves(caplog: pytest.LogCaptureFixture) -> None:
    """PanelAero's xz_symmetry=True: exact for the steady VLM, off for the DLM's oscillatory
    part (its mirrored boxes are right to left and the DLM kernel takes their dihedral as 0,
    not 180 deg). Measured on this 4 x 8 rectangle (chord 1 m) at M 0.5, as the largest
    pressure error over the largest pressure: 0 at k = 0, 6.3 % at k = 0.4 /m, 23 % at
    k = 1.5 /m. If a PanelAero release fixes it, the last assertion fails: revisit dlm.py's
    docstring (the option could then be used)."""
    from panelaero import DLM, VLM

    half = _rect()
    w = np.random.default_rng(4).normal(size=half.n)
    ours = dlm.panel_aic(half, 0.5, [0.0, 0.4, 1.5])
    with np.errstate(all="ignore"):                   # its kernels meet expected 1/0
        vlm_sym, _ = VLM.calc_Qjj(half.aerogrid(), 0.5, xz_symmetry=True)
        with caplog.at_level(logging.WARNING):
            pa = DLM.calc_Qjjs(half.aerogrid(), [0.5], [0.4, 1.5], xz_symmetry=True)[0]
    np.testing.assert_allclose(vlm_sym @ w, ours[0] @ w, atol=1e-10 * abs(ours[0] @ w).max())
    assert "flipped" in caplog.text                     # PanelAero warns about its own mirror
    err = [np.abs(pa[i] @ w - ours[i + 1] @ w).max() / np.abs(ours[i + 1] @ w).max()
           for i in range(2)]
    assert 0.03 < err[0] < err[1], err


# --- steady lift --------------------------------------------------------------------------------
def test_dlm_aic_at_small_k_matches_vlm_lift_slope() -> None:
    """A flat rectangular wing (aspect ratio 4, both halves meshed, PanelAero's own functions):
    the DLM AIC at k -> 0 gives the VLM's steady lift slope."""
    from panelaero import DLM, VLM

    both = _rect(6, 12).mirrored_both_halves()
    g = both.aerogrid()
    area = both.area
    with np.errstate(all="ignore"):                   # its kernels meet expected 1/0
        q_vlm, _ = VLM.calc_Qjj(g, 0.0)
        q = DLM.calc_Qjjs(g, [0.0], [0.0, 1e-4])[0]
    cl_vlm = float(np.sum((q_vlm @ np.ones(both.n)) * area) / area.sum())
    cl = [complex(np.sum((qk @ np.ones(both.n)) * area) / area.sum()) for qk in q]
    assert cl[0] == pytest.approx(cl_vlm, rel=1e-12)    # k = 0 is the VLM itself
    assert cl[1].real == pytest.approx(cl_vlm, rel=1e-5)   # the oscillatory increment -> 0
    assert abs(cl[1].imag) < 1e-3 * cl_vlm
    # the half-wing symmetric AIC of dlm.py: the same
    assert dlm.lift_slope(_rect(6, 12), 0.0, k_pa=1e-4).real == pytest.approx(cl_vlm, rel=1e-5)
    # and a plausible 3-D value: Helmbold's A = 4 rectangle 3.88 /rad, lifting-surface ~3.7
    assert 3.5 < cl_vlm < 3.9


def _swept(half_chord: bool) -> dlm.Planform:
    """Aspect ratio 3.5, taper 0.35 (F/A-18-class), 25 deg sweep of the leading edge or of
    the half-chord line (the line of the DATCOM formula)."""
    pf = dlm.Planform.from_aspect_ratio(3.5, 0.35, 25.0, semi_span_m=5.0)
    if not half_chord:
        return pf
    t = np.tan(np.deg2rad(25.0)) + 0.5 * (pf.root_chord_m - pf.tip_chord_m) / pf.semi_span_m
    return dlm.Planform(pf.semi_span_m, pf.root_chord_m, pf.tip_chord_m,
                        float(np.rad2deg(np.arctan(t))))


@pytest.mark.parametrize("half_chord", [False, True], ids=["le25", "halfchord25"])
@pytest.mark.parametrize("mach", [0.0, 0.8])
def test_swept_planform_lift_slope_against_datcom(mach: float, half_chord: bool) -> None:
    """Within 5 % of the lifting-surface estimate, on the 12 x 24 mesh and on the 1/n
    extrapolation of the 6 x 12 and 12 x 24 meshes (the VLM lift slope falls as 1/n; the
    measured values are in docs/model.md: -2.7 / -1.5 % at 12 x 24 for the LE-swept wing at
    M 0 / 0.8, +/- 2 % for the half-chord one)."""
    pf = _swept(half_chord)
    assert pf.aspect_ratio == pytest.approx(3.5)
    tan_c2 = pf.tan_sweep(0.5)
    if half_chord:
        assert tan_c2 == pytest.approx(np.tan(np.deg2rad(25.0)))
    ref = dlm.datcom_lift_slope(pf.aspect_ratio, tan_c2, mach)
    coarse = dlm.lift_slope(dlm.build_mesh(pf, 6, 12), mach).real
    fine = dlm.lift_slope(dlm.build_mesh(pf, 12, 24), mach).real
    limit = 2.0 * fine - coarse                          # V(n) = V_inf + C / n
    for cla in (fine, limit):
        assert cla == pytest.approx(ref, rel=0.05), (cla, ref)
    assert fine < coarse                                 # converging from above, as measured


def test_datcom_formula_values() -> None:
    # 2-D limit (A -> inf, M 0): 2 pi; elliptic-wing-like A = 6: 2 pi 6 / (2 + sqrt(40))
    assert dlm.datcom_lift_slope(1e6, 0.0, 0.0) == pytest.approx(2 * np.pi, rel=1e-5)
    assert dlm.datcom_lift_slope(6.0, 0.0, 0.0) == pytest.approx(
        2 * np.pi * 6 / (2 + np.sqrt(40.0)))
    # issue 23's number: A 3.5, 25 deg half-chord sweep, M 0.9: about 4.4 /rad
    assert dlm.datcom_lift_slope(3.5, np.tan(np.deg2rad(25.0)), 0.9) == pytest.approx(4.40,
                                                                                       abs=0.01)


# --- unsteady: the 2-D limit ------------------------------------------------------------------
def test_high_aspect_ratio_wing_approaches_theodorsen_strips() -> None:
    """A rigid rectangle of aspect ratio 20 (chord 1 m, both halves), plunging and pitching
    about its quarter chord: the DLM's lift (the plunge row of Q) against strip theory
    (Theodorsen, no tip loss) on flutter.py's k. The lift is 3-D-reduced a little and in
    phase with Theodorsen's: measured on 4 x 20 boxes a half, |DLM / strip| 0.94-0.99 and
    phases within 3.1 deg for k = 0.1-1, 0.876 for the steady lift due to pitch (lifting-line
    A / (A + 2) = 0.91). A reduced frequency mis-scaled by PanelAero's omega / V in 1/m
    against omega b / V would shift the phases by tens of degrees."""
    c, b, x_ea = 1.0, 0.5, 0.25
    m = dlm.build_mesh(dlm.Planform(10.0, c, c), 4, 20)

    def rigid(which: str) -> np.ndarray:
        return np.stack([np.ones(m.n), -(m.points(which)[:, 0] - x_ea)], axis=1)   # w, -x th

    mot = dlm.PanelMotion(rigid("l"), rigid("j"),
                          np.stack([np.zeros(m.n), -np.ones(m.n)], axis=1))
    k = np.array([0.0, 0.1, 0.3, 0.6, 1.0])
    q_dlm = dlm.generalised_forces(m, mot, k, b)
    ns = 40
    edges = np.linspace(0.0, 10.0, ns + 1)
    strips = StripSet(y=0.5 * (edges[1:] + edges[:-1]), width=np.diff(edges), b=np.full(ns, b),
                      a=np.full(ns, (x_ea / c - 0.5) / 0.5), c=np.full(ns, np.nan),
                      surface=np.full(ns, -1), cos_sweep=np.ones(ns))
    shapes = np.zeros((ns, 3, 2))
    shapes[:, 0, 0] = 1.0 / b                        # plunge: w / b per metre
    shapes[:, 1, 1] = 1.0                            # pitch: alpha, nose up
    q_strip = strip_gaf(strips, shapes, k, ref_semichord=b)
    assert q_dlm[0, 0, 1].real / q_strip[0, 0, 1].real == pytest.approx(0.876, abs=0.02)
    ratio = q_dlm[1:, 0, :] / q_strip[1:, 0, :]      # lift due to plunge and to pitch
    assert np.all((np.abs(ratio) > 0.90) & (np.abs(ratio) < 1.0)), np.abs(ratio)
    assert np.all(np.abs(np.angle(ratio, deg=True)) < 4.0), np.angle(ratio, deg=True)


# --- mesh, spline, surfaces ---------------------------------------------------------------------
def test_mesh_with_surfaces_has_hinge_lines_and_groups() -> None:
    pf = dlm.Planform.from_aspect_ratio(3.5, 0.35, 26.7, semi_span_m=5.7)
    surfs = (dlm.ControlSurface("flap", 0.1, 0.55, 0.25, "te"),
             dlm.ControlSurface("aileron", 0.6, 0.95, 0.22, "te"),
             dlm.ControlSurface("lef", 0.1, 0.95, 0.15, "le"))
    m = dlm.build_mesh(pf, 12, 24, surfs)
    assert m.n == 12 * 24
    assert m.area.sum() == pytest.approx(pf.area_half_m2, rel=1e-12)
    c = m.corners
    assert np.all(c[:, 3, 1] > c[:, 0, 1]) and np.all(c[:, 1, 0] > c[:, 0, 0])  # left to right
    for s in surfs:
        idx = m.groups[s.name]
        assert idx.size > 0
        y = m.points("l")[idx, 1] / pf.semi_span_m
        assert np.all((y > s.eta0) & (y < s.eta1))
        # every box of the group lies on the surface's side of the hinge, the nearest of its
        # edges on the hinge line; no box of the wing straddles a hinge (it is a mesh line)
        h0, h1 = m.hinges[s.name]
        frac = (c[:, :, 0] - pf.leading_edge_x(c[:, :, 1])) / pf.chord(c[:, :, 1])   # (n, 4)
        hf = s.hinge_fraction
        if s.kind == "te":
            assert np.all(frac[idx] >= hf - 1e-12)
            assert frac[idx].min() == pytest.approx(hf, abs=1e-12)
        else:
            assert np.all(frac[idx] <= hf + 1e-12)
            assert frac[idx].max() == pytest.approx(hf, abs=1e-12)
        assert not np.any((frac.min(axis=1) < hf - 1e-12) & (frac.max(axis=1) > hf + 1e-12))
        # and the group is every box on that side within the surface's span
        mid_f, mid_eta = frac.mean(axis=1), c[:, :, 1].mean(axis=1) / pf.semi_span_m
        side = mid_f > hf if s.kind == "te" else mid_f < hf
        np.testing.assert_array_equal(
            np.sort(idx), np.flatnonzero(side & (mid_eta > s.eta0) & (mid_eta < s.eta1)))
        assert h0[0] == pytest.approx(pf.point(hf, h0[1]))
        assert h0[1] == pytest.approx(s.eta0 * pf.semi_span_m)
        assert h1[1] == pytest.approx(s.eta1 * pf.semi_span_m)
    # a trailing-edge surface down lifts the wing; the leading-edge flap down lowers the lift
    # (it cambers the nose down: at the same alpha its lift is negative in linear theory)
    mot = dlm.surface_motion(m)
    q0 = dlm.panel_aic(m, 0.0, [0.0])[0]
    lift = [float(np.sum((q0 @ (-mot.slope_j[:, i])) * m.area).real) for i in range(3)]
    assert lift[0] > 0 and lift[1] > 0 and lift[2] < 0
    # off the group the surfaces do not move
    for i, s in enumerate(surfs):
        off = np.setdiff1d(np.arange(m.n), m.groups[s.name])
        assert not np.any(mot.z_l[off, i]) and not np.any(mot.slope_j[off, i])


def test_beam_spline_rigid_motions() -> None:
    """Unit heave of every node: z = 1, slope 0. Unit twist of every node (nose up): z = -d
    (d aft of the axis, normal to it), streamwise slope -cos(sweep). A linear bending: the
    bending slope enters the streamwise slope with sin(sweep)."""
    wf = load_wing(ROOT / "examples" / "goland.toml")
    for sweep in (0.0, 20.0):
        w = wf.wing.model_copy(update={"sweep_deg": sweep})
        model, _ = uniform_model(w, 4)
        pf, x_ea = uniform_planform(w)
        mesh = dlm.build_mesh(pf, 4, 8)
        fe = model.fe
        sp = dlm.beam_spline(mesh, fe, x_ea)
        lab = fe.labels_full
        heave = np.array([1.0 if lbl[0] == "w" else 0.0 for lbl in lab])      # w0, w1, ...
        twist = np.array([1.0 if lbl.startswith("phi") else 0.0 for lbl in lab])
        assert heave.sum() == fe.n_nodes and twist.sum() == fe.n_nodes
        lam = np.deg2rad(sweep)
        for pts, z in (("l", sp.z_l), ("j", sp.z_j)):
            p = mesh.points(pts)
            d = (p[:, 0] - x_ea) * np.cos(lam) - p[:, 1] * np.sin(lam)
            np.testing.assert_allclose(z @ heave, 1.0, atol=1e-12)
            np.testing.assert_allclose(z @ twist, -d, atol=1e-12)
        np.testing.assert_allclose(sp.slope_j @ heave, 0.0, atol=1e-9)
        np.testing.assert_allclose(sp.slope_j @ twist, -np.cos(lam), atol=1e-9)
        # a linear bending w = s (theta = 1: exact in the Hermite elements, and so is its rigid
        # continuation beyond the ends): z = s of the arm's root, streamwise slope sin(sweep)
        # (bending up washes a swept-back wing's streamwise sections out)
        nodes = fe.spec.nodes_s
        ramp = np.zeros(fe.n_full)
        ramp[[lab.index(f"w{i}") for i in range(fe.n_nodes)]] = nodes
        ramp[[lab.index(f"th{i}") for i in range(fe.n_nodes)]] = 1.0
        pj = mesh.points("j")
        np.testing.assert_allclose(sp.z_j @ ramp, (pj[:, 0] - x_ea) * np.sin(lam)
                                   + pj[:, 1] * np.cos(lam), atol=1e-9)
        np.testing.assert_allclose(sp.slope_j @ ramp, np.sin(lam), atol=1e-9)


# --- Goland --------------------------------------------------------------------------------------
# 5 kernel evaluations per mesh; on 6 x 12 boxes the flutter point moves 1e-4 from dlm.K_GRID's
GOLAND_K = np.array([0.0, 0.15, 0.3, 0.45, 0.65, 1.0])
GOLAND_RHO = 1.02


@pytest.fixture(scope="module")
def goland_dlm() -> dict[tuple[int, int], tuple[float, float]]:
    """(flutter speed m/s, frequency rad/s) of the Goland wing with DLM per mesh (boxes a
    half, chordwise x spanwise), p-k on the complex GAFs, bending and torsion roots."""
    wf = load_wing(ROOT / "examples" / "goland.toml")
    model, _ = uniform_model(wf.wing, 6)
    pf, x_ea = uniform_planform(wf.wing)
    out = {}
    for nx, ny in ((8, 16), (10, 20)):
        mesh = dlm.build_mesh(pf, nx, ny)
        q = dlm.generalised_forces(mesh, dlm.model_motion(mesh, model.fe, model.basis, x_ea),
                                   GOLAND_K, model.b_ref)
        sys_ = flutter.FlutterSystem(model.mass(), model.stiffness(), GOLAND_K, q,
                                     model.b_ref, GOLAND_RHO, C=model.damping())
        res = flutter.pk_method(sys_, np.linspace(100.0, 220.0, 25), modes=[0, 1])
        assert res.converged.all() and not res.extrapolated.any()
        (v, f, mode), = flutter.refine_crossings(sys_, res)
        assert mode == 1                                    # the torsion root
        out[(nx, ny)] = (v, 2 * np.pi * f)
    return out


def test_goland_dlm_flutter(goland_dlm: dict) -> None:
    # measured: 166.91 m/s, 69.91 rad/s (11.13 Hz) on 10 x 20; published 3-D: UVLM 163.8-166,
    # DLM + Roger 164.5-164.8 m/s at 11.3 Hz (benchmarks.md)
    v, w = goland_dlm[(10, 20)]
    assert v == pytest.approx(165.0, rel=0.03)
    assert w == pytest.approx(69.5, rel=0.03)


def test_goland_dlm_mesh_convergence(goland_dlm: dict) -> None:
    # measured: 166.02 -> 166.91 m/s (0.54 %); 69.91 vs 70.22 rad/s
    (v1, w1), (v2, w2) = goland_dlm[(8, 16)], goland_dlm[(10, 20)]
    assert abs(v2 - v1) < 0.01 * v2
    assert abs(w2 - w1) < 0.01 * w2


# --- hil flutter --compare --------------------------------------------------------------------
def test_hil_flutter_compare(tmp_path: Path) -> None:
    """Strip theory unchanged (137 m/s at sea level), the DLM side on a coarse mesh (6 x 12,
    a fast smoke of the command; the accuracy is the tests above): higher than strip theory,
    as 3-D methods are (benchmarks.md)."""
    from hil.cli import main
    from plant_server.aeroelastic.cli.flutter import compare_lines

    wing = tmp_path / "goland.toml"
    text = (ROOT / "examples" / "goland.toml").read_text()
    wing.write_text(text.replace('method = "pk"', 'method = "pk"\ndlm_chordwise = 6\n'
                                 'dlm_spanwise = 12\nn_speeds = 60')
                    .replace("n_modes = 6", "n_modes = 3"))
    buf = io.StringIO()
    png = tmp_path / "cmp.png"
    with contextlib.redirect_stdout(buf):
        assert main(["flutter", str(wing), "--compare", "--json", "--plot", str(png)]) == 0
    doc = json.loads(buf.getvalue())
    strip, dl = doc["strip"]["flutter"][0], doc["dlm"]["flutter"][0]
    assert doc["strip"]["aero"] == "strip" and doc["dlm"]["aero"] == "dlm"
    assert doc["dlm"]["dlm"]["boxes_chordwise"] == 6
    assert strip["speed_mps"] == pytest.approx(137.0, rel=0.02)
    assert 1.05 * strip["speed_mps"] < dl["speed_mps"] < 1.25 * strip["speed_mps"]
    assert png.stat().st_size > 10_000
    text_out = "\n".join(compare_lines("goland.toml", doc))
    assert "strip theory" in text_out and "DLM 6 x 12 boxes, symmetric root" in text_out
    assert f"{strip['speed_mps']:.2f} m/s" in text_out and f"{dl['speed_mps']:.2f} m/s" in text_out
    assert "DLM / strip" in text_out


def test_wing_file_refuses_unknown_aero_and_meshes(tmp_path: Path) -> None:
    from plant_server.aeroelastic.wingfile import WingFileError

    text = (ROOT / "examples" / "goland_dlm.toml").read_text()
    for old, new, field in (('aero = "dlm"', 'aero = "vlm"', "analysis.aero"),
                            ("dlm_spanwise = 20", "dlm_spanwise = 1", "analysis.dlm_spanwise"),
                            ('dlm_symmetry = "symmetric"', 'dlm_symmetry = "mirror"',
                             "analysis.dlm_symmetry")):
        wing = tmp_path / "w.toml"
        wing.write_text(text.replace(old, new))
        with pytest.raises(WingFileError, match=field):
            load_wing(wing)
    wf = load_wing(ROOT / "examples" / "goland_dlm.toml")
    assert (wf.analysis.aero, wf.analysis.dlm_chordwise, wf.analysis.dlm_spanwise) == \
        ("dlm", 10, 20)
    assert load_wing(ROOT / "examples" / "goland.toml").analysis.aero == "strip"   # default
