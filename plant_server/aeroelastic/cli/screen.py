"""`hil screen`: the massive screening of 32 hole positions (pseudo hole), or its check."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from plant_server.aeroelastic import model_check
from plant_server.aeroelastic.screening import run_screening, write_map


def main(ns: argparse.Namespace) -> int:
    if ns.check:
        committed_path = Path(ns.check) / "screening.json"
        try:       # read first: a bad path fails before a minute of flutter analyses
            committed = json.loads(committed_path.read_text())
        except (OSError, ValueError) as exc:
            print(f"hil screen --check: {committed_path}: {exc}", file=sys.stderr)
            return 2
        rows = run_screening()
        # through JSON, as the committed file was written (tuples become lists)
        diffs, worst = model_check.compare(committed, json.loads(json.dumps(rows)))
        if diffs:
            print(f"{committed_path} is stale ({model_check.summary(diffs)}): run "
                  f"'hil screen --out {ns.check}'", file=sys.stderr)
            return 1
        print(f"{committed_path} is fresh ({len(rows)} holes; the largest difference is "
              f"{worst:.2g} of its tolerance)")
        return 0
    rows = run_screening()
    if ns.out:
        out = Path(ns.out)
        out.mkdir(parents=True, exist_ok=True)
        (out / "screening.json").write_text(json.dumps(rows, indent=1) + "\n")
        write_map(rows, out / "screening_map.png")
    if ns.json:
        print(json.dumps(rows))
        return 0
    for r in rows:
        vf = f"{r['flutter_speed_mps']:.1f} m/s ({r['ratio']:.2f})" if r["flutter_speed_mps"] \
            else "none"
        print(f"{r['hole']}: y {r['y_m']:.2f} m, chord {r['chord_frac']:.2f}: flutter {vf}")
    return 0


