"""`hil flutter WING.toml`: flutter analysis of a uniform wing file."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from plant_server.aeroelastic.flutter import plot_vg_vf
from plant_server.aeroelastic.wingfile import WingFileError, analyse, load_wing


def main(ns: argparse.Namespace) -> int:
    try:
        wf = load_wing(Path(ns.wing))
    except WingFileError as exc:
        print(f"hil flutter: {exc}", file=sys.stderr)
        return 2
    try:
        doc = analyse(wf)
    except WingFileError as exc:          # a question it cannot answer: said, not guessed
        print(f"hil flutter: {ns.wing}: {exc}", file=sys.stderr)
        return 2
    res = doc.pop("result")
    if ns.plot:
        plot_vg_vf(res, ns.plot, title=f"{Path(ns.wing).name} ({doc['method']})")
    if ns.json:
        print(json.dumps(doc))
        return 0
    print(f"{Path(ns.wing).name}: density {doc['density_kg_m3']:.4f} kg/m^3, "
          f"method {doc['method']}, mach {doc['mach'] if doc['mach'] is not None else '-'}")
    print("natural frequencies (Hz): " + ", ".join(f"{f:.3f}" for f in
                                                   doc["natural_frequencies_hz"]))
    if not doc["flutter"]:
        print("no flutter in the speed range")
    for fl in doc["flutter"]:
        print(f"flutter: {fl['speed_mps']:.2f} m/s, {fl['frequency_hz']:.3f} Hz "
              f"({2 * 3.141592653589793 * fl['frequency_hz']:.2f} rad/s), mode {fl['mode']}")
    return 0


