"""Calibrate the store configurations' transonic shock lag (aircraft.STORE_CONFIGS).

For each LCO configuration, find the lag (semichords) at which the least-stable root of the
40-mode model (g-method) crosses zero at the report's onset Mach number (matched point, sea
level), and print the roots around it. The values found are written by hand into
plant_server/aeroelastic/aircraft.py (rounded); rerun after changing the structure.

    .venv/bin/python tools/calibrate_transonic.py [lco1,lco2,...,rbf] [--gain G]

`rbf` is LCO case 1's wing rolling freely (the anti-symmetric root condition of the lco_rbf
case). `--gain G` replaces the correction's circulatory-load gain at M 0.90 (1 in the
database) for an experiment: with G = 0.35 the tip missile cases' hump comes at 5.80, 5.81
and 5.42 Hz (docs/model.md, "Where it does not meet the report", records what that costs).
"""

from __future__ import annotations

import argparse
import dataclasses

from scipy.optimize import brentq

from plant_server.aeroelastic import aircraft as ac
from plant_server.aeroelastic.atmosphere import speed_of_sound
from plant_server.aeroelastic.build import aircraft_model
from plant_server.aeroelastic.reduction import critical_root

ONSET_MACH = {"lco1": 0.88, "lco2": 0.88, "lco3": 0.88, "lco4": 0.89, "lco5": 0.89,
              "rbf": 0.88}


def calibrate(name: str, gain: float | None) -> None:
    a0 = speed_of_sound(0.0)
    cfg = ac.STORE_CONFIGS["lco1" if name == "rbf" else name]
    bc = "antisymmetric" if name == "rbf" else "clamped"
    model, _ = aircraft_model(ac.Aircraft(stores=cfg, bc=bc))

    def root(lag: float, mach: float) -> tuple[float, float]:
        corr = ac.transonic_correction(dataclasses.replace(cfg, shock_lag_semichords=lag))
        if corr is not None and gain is not None:
            corr = dataclasses.replace(corr, gain_peak=gain)
        cr = critical_root(model, 1.225, mach * a0, mach, corr)
        return cr.s.real, cr.freq_hz

    lag = brentq(lambda x: root(x, ONSET_MACH[name])[0], 0.3, 8.0, xtol=0.02)
    around = " ".join(f"M{m}: {root(lag, m)[0]:+.3f}/s @ {root(lag, m)[1]:.2f} Hz"
                      for m in (0.85, 0.9, 0.95))
    print(f"{name}: lag {lag:.2f} semichords; {around}", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("names", nargs="?", default=",".join(k for k in ONSET_MACH if k != "rbf"))
    ap.add_argument("--gain", type=float, default=None)
    args = ap.parse_args()
    for name in args.names.split(","):
        calibrate(name, args.gain)


if __name__ == "__main__":
    main()
