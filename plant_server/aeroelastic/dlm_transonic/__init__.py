"""The transonic shock-lag correction of the doublet-lattice pressures (issue 23, item 2).

The doublet lattice (dlm.py) is linear potential flow: it has no shock. On the store cases
the report's ZTAIC results have a hump mode whose onset is at M 0.88-0.89, which the shock's
motion produces: on a transonic section the shock's excursion carries a large part of the
unsteady load, and it follows the section's motion with a lag that grows with the reduced
frequency while its amplitude falls (Tijdeman, NLR TR 77090 U, 1977; Tijdeman & Seebass,
Annu. Rev. Fluid Mech. 12, 1980). This module puts that on the lifting pressure of the boxes
where the shock stands, as a first-order lag of tau local semichords of convected time:

    cp_j -> cp_j / (1 + i omega tau f(M) b_j / V) = cp_j / (1 + i k tau f(M) b_j / b_ref),

k = omega b_ref / V (flutter.py's reduced frequency), b_j the local streamwise semichord of
box j's strip, f(M) the strips' raised-cosine Mach bump (0 for M <= 0.75, 1 at M 0.90, 0 from
M 1.05 on). At low k it is the strips' delay exp(-i k tau) to first order; unlike the delay
its phase stays below 90 deg and its gain falls at high k. Why not the strips' delay: on the
lattice the hump needs about twice the strips' lag, and a pure delay (or an all-pass lag of
unit gain) of that size destabilises the 25-28 Hz torsion mode first (measured: docs/model.md,
"The transonic correction on DLM"). The pressures, not the normalwash, are lagged: cp = D Q_jj
w with D diagonal, so the corrected AIC is D Q_jj (rows scaled) and dlm.generalised_forces
takes it as is (its `aic`).

Where: the boxes whose centre is outboard of the line aircraft.STORE_SHOCK_INBOARD_M inboard
of the outboard pylon, and only on a wing with an outboard store (aircraft.transonic_strips'
region, for the same reason: the store/pylon channel flow makes the shock). Elsewhere, below
M 0.75, from M 1.05 on and on a wing without an outboard store the AIC is returned unchanged
(the GAFs are the plain DLM's bit for bit).

One parameter, tau at the bump's peak, calibrated by tools/calibrate_transonic_dlm.py on the
report's onsets; one value for every store case does not meet them (below), so each store
configuration has its own (LAG_SEMICHORDS). The region and the Mach bump are the strips' and
are not calibrated.

Why a package and not a module beside dlm.py: pipeline.source_digest hashes the *.py files of
plant_server/aeroelastic/ (not its subfolders), the code version of every committed case. The
database is still built on the strips and does not use this correction; kept out of the digest,
calibrating it does not restamp the database nor void the DLM mesh study's content hash. When
the database is built on the DLM (issue 23, item 3) it has to enter the digest.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from plant_server.aeroelastic import aircraft as ac
from plant_server.aeroelastic.dlm import PanelMesh, PanelMotion, Symmetry, panel_aic
from plant_server.aeroelastic.dlm import generalised_forces as dlm_gaf
from plant_server.aeroelastic.theodorsen import TransonicCorrection

FArray = NDArray[np.float64]
CArray = NDArray[np.complex128]
BArray = NDArray[np.bool_]

__all__ = ["LAG_SEMICHORDS", "SHARED_LAG_SEMICHORDS", "DlmShockLag", "for_stores",
           "generalised_forces", "strip_chords"]

# Calibrated by tools/calibrate_transonic_dlm.py on 12 x 24 boxes (docs/dlm/
# transonic_calibration.json; tests/test_dlm_transonic.py checks these against it). One lag
# cannot put every case's onset at the report's: the one value that comes nearest (least
# squares, 4-12 semichords) misses cases 1-3 by up to 0.02 in Mach and leaves cases 4-5
# without an onset below M 0.93, so each store configuration carries its own lag, as the
# strips' do (aircraft.STORE_CONFIGS); SHARED_LAG_SEMICHORDS is for_stores(shared=True).
SHARED_LAG_SEMICHORDS = 6.68
LAG_SEMICHORDS = {"lco1": 5.78, "lco2": 5.83, "lco3": 7.15, "lco4": 20.44, "lco5": 23.42}


@dataclass(frozen=True)
class DlmShockLag:
    """A first-order shock-motion lag of tau local semichords at the bump's peak on the
    boxes at y >= y_from_m (the mesh's own frame: the butt line for export.aircraft_mesh)."""

    lag_semichords: float
    y_from_m: float
    mach_onset: float = 0.75
    mach_peak: float = 0.90
    mach_end: float = 1.05

    def __post_init__(self) -> None:
        if self.lag_semichords < 0.0:
            raise ValueError("lag_semichords must be >= 0 (a lag, not a lead)")
        # the strips' bump; its checks (onset < peak < end) are TransonicCorrection's
        TransonicCorrection(self.mach_onset, self.mach_peak, self.mach_end)

    def bump(self, mach: float) -> float:
        """The strips' raised-cosine Mach bump f(M) in [0, 1]."""
        tc = TransonicCorrection(self.mach_onset, self.mach_peak, self.mach_end)
        return float(tc.bump(mach))

    def region(self, mesh: PanelMesh) -> BArray:
        """The boxes the shock lag acts on (box centre at y >= y_from_m)."""
        yc = mesh.corners[:, :, 1].mean(axis=1)
        return np.asarray(yc >= self.y_from_m, dtype=bool)

    def factors(self, mesh: PanelMesh, k_grid: ArrayLike, b_ref: float, mach: float
                ) -> CArray | None:
        """(nk, n_box) factors on the boxes' pressures at flutter.py's k = omega b_ref / V,
        or None where the correction is zero (M outside the bump, no lag, no box)."""
        f = self.bump(mach)
        on = self.region(mesh)
        if f == 0.0 or self.lag_semichords == 0.0 or not np.any(on):
            return None
        k = np.atleast_1d(np.asarray(k_grid, dtype=float))
        b_loc = 0.5 * strip_chords(mesh)
        delay = np.where(on, self.lag_semichords * f * b_loc / b_ref, 0.0)   # in b_ref / V
        return np.asarray(1.0 / (1.0 + 1j * k[:, None] * delay[None, :]), dtype=complex)

    def correct_aic(self, aic: CArray, mesh: PanelMesh, k_grid: ArrayLike, b_ref: float,
                    mach: float) -> CArray:
        """The corrected Q_jj (nk, n, n): rows (the boxes' pressures) delayed; `aic` itself
        (the same object) where the correction is zero."""
        d = self.factors(mesh, k_grid, b_ref, mach)
        if d is None:
            return aic
        return np.asarray(aic * d[:, :, None], dtype=complex)


def strip_chords(mesh: PanelMesh) -> FArray:
    """Per box, the streamwise chord of its spanwise strip (the sum of the strip's boxes'
    chords: the mesh's strips are n_chordwise consecutive boxes, dlm.build_mesh's order)."""
    c = mesh.corners
    box = 0.5 * ((c[:, 1, 0] - c[:, 0, 0]) + (c[:, 2, 0] - c[:, 3, 0]))
    strips = box.reshape(mesh.n_spanwise, mesh.n_chordwise).sum(axis=1)
    return np.repeat(strips, mesh.n_chordwise)


def for_stores(cfg: ac.StoreConfig, lag_semichords: float | None = None,
               shared: bool = False) -> DlmShockLag | None:
    """The correction of a store configuration: None without an outboard store (the strips'
    rule), else the configuration's calibrated lag (LAG_SEMICHORDS; with shared, the one
    value SHARED_LAG_SEMICHORDS; or `lag_semichords`) from STORE_SHOCK_INBOARD_M inboard of
    the outboard pylon to the tip."""
    if cfg.outboard is None:
        return None
    if lag_semichords is not None:
        tau = float(lag_semichords)
    elif shared:
        tau = SHARED_LAG_SEMICHORDS
    else:
        tau = LAG_SEMICHORDS.get(cfg.name, SHARED_LAG_SEMICHORDS)
    return DlmShockLag(tau, ac.OUTBOARD_PYLON_Y_M - ac.STORE_SHOCK_INBOARD_M)


def generalised_forces(mesh: PanelMesh, motion: PanelMotion, k_grid: ArrayLike, b_ref: float,
                       mach: float, shock: DlmShockLag | None,
                       symmetry: Symmetry = "symmetric") -> CArray:
    """dlm.generalised_forces with the shock lag on the boxes' pressures (None: the plain
    DLM; the same AIC object is passed on where the correction is zero)."""
    k = np.atleast_1d(np.asarray(k_grid, dtype=float))
    aic = panel_aic(mesh, mach, k / b_ref, symmetry)
    if shock is not None:
        aic = shock.correct_aic(aic, mesh, k, b_ref, mach)
    return dlm_gaf(mesh, motion, k, b_ref, mach, symmetry, aic=aic)
