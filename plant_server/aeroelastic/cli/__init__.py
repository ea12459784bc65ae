"""The model pipeline's commands, kept apart from the library they drive (as cantools keeps
its subparsers): `hil flutter`, `hil screen`, `hil models build`.

    hil flutter WING.toml [--json] [--plot FILE.png] [--compare]   (--compare: strip and DLM)
    hil screen [--json] [--out DIR | --check DIR]   massive hole screening (32 holes, pseudo hole)
    hil models build [--out DIR] [--only NAME,...] [--check | --restamp]
    hil models build-case --from NAME [inputs ...] [--out FILE | --cache DIR]   a dispersed wing
    hil models export-bdf CASE --out FILE.bdf [--boxes NX NY] [--fly]   a Nastran SOL 145 deck

Exit codes: 0 done, 1 `--check` found the committed database (or screening) stale, 2 bad
input. `add_parsers` adds them to a command line's subparsers; `run` runs the one parsed.
"""

from __future__ import annotations

import argparse
from typing import Any

from plant_server.aeroelastic.cli import build_case, export_bdf, flutter, models, screen

COMMANDS = {"flutter": flutter.main, "screen": screen.main, "models": models.main}
MODELS_COMMANDS = {"build": models.main, "build-case": build_case.main,
                   "export-bdf": export_bdf.main}


def add_parsers(sub: Any) -> None:
    f = sub.add_parser("flutter", help="flutter analysis of a uniform wing (WING.toml)")
    f.add_argument("wing")
    f.add_argument("--json", action="store_true", help="print the result as JSON")
    f.add_argument("--plot", help="write the V-g / V-f plot to this PNG")
    f.add_argument("--compare", action="store_true",
                   help="analyse with strip theory and with the doublet-lattice method and "
                        "print both side by side (the file's [analysis] aero is overridden)")
    s = sub.add_parser("screen", help="massive screening of 32 hole locations (pseudo hole)")
    s.add_argument("--json", action="store_true")
    what = s.add_mutually_exclusive_group()      # a check writes nothing
    what.add_argument("--out", help="directory for screening.json and the flutter-speed map")
    what.add_argument("--check", metavar="DIR",
                      help="compare with DIR/screening.json instead of writing (as `models "
                           "build --check` compares: numbers within model_check.RTOL)")
    m = sub.add_parser("models", help="the ASE model database")
    msub = m.add_subparsers(dest="models_cmd", required=True)
    b = msub.add_parser("build", help="rebuild the model database deterministically")
    b.add_argument("--out", help="directory (default: plant_server/data/models)")
    b.add_argument("--only", help="comma-separated case names")
    what = b.add_mutually_exclusive_group()
    what.add_argument("--check", action="store_true",
                      help="build into a temporary directory and compare with the committed "
                           "one (every case's source digest, then structure exactly and "
                           "numbers within model_check.RTOL; with --only, those cases)")
    what.add_argument("--restamp", action="store_true",
                      help="rebuild every case; if none moved beyond the check's tolerance, "
                           "write only the new source digest into the committed cases")
    build_case.add_parser(msub)
    export_bdf.add_parser(msub)


def run(ns: argparse.Namespace) -> int:
    """Run the parsed command (ns.cmd one of COMMANDS)."""
    if ns.cmd == "models":
        return MODELS_COMMANDS[ns.models_cmd](ns)
    return COMMANDS[ns.cmd](ns)
