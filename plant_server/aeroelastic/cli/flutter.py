"""`hil flutter WING.toml`: flutter analysis of a uniform wing file.

`--compare` analyses the wing twice, with strip theory and with the doublet-lattice method
(the file's [analysis] aero is overridden, everything else kept), and prints both side by
side; with --json, the document is {"strip": ..., "dlm": ...}; with --plot, one V-g / V-f
figure with both (strip dashed, DLM solid).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from plant_server.aeroelastic.flutter import plot_vg_vf, plot_vg_vf_compare
from plant_server.aeroelastic.wingfile import WingFile, WingFileError, analyse, load_wing

TWO_PI = 6.283185307179586


def _with_aero(wf: WingFile, aero: str) -> WingFile:
    return wf.model_copy(update={"analysis": wf.analysis.model_copy(update={"aero": aero})})


def _aero_label(doc: dict[str, Any]) -> str:
    if doc["aero"] != "dlm":
        return "strip theory"
    d = doc["dlm"]
    return f"DLM {d['boxes_chordwise']} x {d['boxes_spanwise']} boxes, {d['symmetry']} root"


def _flutter_line(fl: dict[str, Any]) -> str:
    return (f"{fl['speed_mps']:.2f} m/s, {fl['frequency_hz']:.3f} Hz "
            f"({TWO_PI * fl['frequency_hz']:.2f} rad/s), mode {fl['mode']}")


def compare_lines(name: str, docs: dict[str, dict[str, Any]]) -> list[str]:
    """The side-by-side text of `--compare` from its two documents (strip, dlm)."""
    s, d = docs["strip"], docs["dlm"]
    lines = [f"{name}: density {s['density_kg_m3']:.4f} kg/m^3, method {s['method']}, "
             f"mach {s['mach'] if s['mach'] is not None else '-'}",
             "natural frequencies (Hz): " + ", ".join(f"{f:.3f}" for f in
                                                      s["natural_frequencies_hz"])]
    w = 48
    lines.append(f"{'':10}{_aero_label(s):<{w}}{_aero_label(d)}")
    for i in range(max(len(s["flutter"]), len(d["flutter"]), 1)):
        cells = [_flutter_line(doc["flutter"][i]) if i < len(doc["flutter"])
                 else ("no flutter in the speed range" if i == 0 else "") for doc in (s, d)]
        lines.append(f"{'flutter:' if i == 0 else '':10}{cells[0]:<{w}}{cells[1]}")
    if s["flutter"] and d["flutter"]:
        ratio = d["flutter"][0]["speed_mps"] / s["flutter"][0]["speed_mps"]
        lines.append(f"first flutter speed, DLM / strip: {ratio:.3f}")
    return lines


def _compare(ns: argparse.Namespace, wf: WingFile) -> int:
    docs = {aero: analyse(_with_aero(wf, aero)) for aero in ("strip", "dlm")}
    results = {aero: doc.pop("result") for aero, doc in docs.items()}
    name = Path(ns.wing).name
    if ns.plot:
        plot_vg_vf_compare({"strip": results["strip"], "DLM": results["dlm"]}, ns.plot,
                           title=f"{name} ({wf.analysis.method})")
    if ns.json:
        print(json.dumps(docs))
        return 0
    print("\n".join(compare_lines(name, docs)))
    return 0


def main(ns: argparse.Namespace) -> int:
    try:
        wf = load_wing(Path(ns.wing))
    except WingFileError as exc:
        print(f"hil flutter: {exc}", file=sys.stderr)
        return 2
    try:
        if getattr(ns, "compare", False):
            return _compare(ns, wf)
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
          f"method {doc['method']}, mach {doc['mach'] if doc['mach'] is not None else '-'}, "
          f"{_aero_label(doc)}")
    print("natural frequencies (Hz): " + ", ".join(f"{f:.3f}" for f in
                                                   doc["natural_frequencies_hz"]))
    if not doc["flutter"]:
        print("no flutter in the speed range")
    for fl in doc["flutter"]:
        print(f"flutter: {_flutter_line(fl)}")
    return 0
