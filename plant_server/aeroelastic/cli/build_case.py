"""`hil models build-case`: one case file for a wing the database does not hold.

    hil models build-case --from lco_case2 [--inputs FILE.toml|.json] [--set FIELD=VALUE ...]
                          [--stiffness-scale S] [--mach M] [--altitude-m H] ...
                          [--out FILE.json | --cache DIR] [--json]

The inputs (plant_server/aeroelastic/dispersion.py, documented in docs/campaigns.md) come from
a TOML or JSON file, then the flags, then `--set hole.dy_in=12` (dotted field names, values
as JSON or plain strings) in that order. With --out the case is written there; otherwise into
the content-addressed cache (--cache, default build/case-cache), where identical inputs reuse
the file. Prints the path (and with --json a line of JSON: path, cached, key, seconds).
Exit codes: 0 built (or found), 2 bad input (the message names the field), 3 the pipeline
cannot build this wing (e.g. no single coordinate's friction limits its flutter: a wing
beyond the LCO model's reach).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import tomllib
from pathlib import Path
from typing import Any

from plant_server.aeroelastic import case_builder as cb
from plant_server.aeroelastic import dispersion as dsp

DEFAULT_CACHE = Path("build") / "case-cache"
FLAGS = (("stiffness-scale", "stiffness_scale"), ("damping-scale", "damping_scale"),
         ("mach", "mach"), ("altitude-m", "altitude_m"), ("fuel-state", "fuel_state"),
         ("store-mass-scale", "store_mass_scale"), ("structural-sigma", "structural_sigma"),
         ("actuator-bandwidth-scale", "actuator_bandwidth_scale"))


def add_parser(msub: Any) -> None:
    c = msub.add_parser("build-case", help="build one case for a dispersed wing (from a "
                        "database case and physical inputs)",
                        description="Build one ase-hil-case/1 file for a wing the database "
                                    "does not hold (docs/campaigns.md lists the inputs).")
    c.add_argument("--from", dest="from_case", help="the database case to start from")
    c.add_argument("--inputs", metavar="FILE", help="a TOML or JSON file of inputs")
    for flag, field in FLAGS:
        c.add_argument(f"--{flag}", dest=field, type=float)
    c.add_argument("--seed", type=int, help="seed of the structural scatter")
    c.add_argument("--name", help="the case's name (default: FROM-<key>)")
    c.add_argument("--set", dest="sets", action="append", default=[], metavar="FIELD=VALUE",
                   help="any input by its dotted name, e.g. hole.dy_in=12, "
                        "surface_effectiveness.ail=0.8, stores.outboard.mass_kg=800")
    where = c.add_mutually_exclusive_group()
    where.add_argument("--out", metavar="FILE.json", help="write the case here")
    where.add_argument("--cache", metavar="DIR", help=f"the cache folder (default {DEFAULT_CACHE})")
    c.add_argument("--json", action="store_true", help="print a JSON line")


def _value(text: str) -> Any:
    try:
        return json.loads(text)
    except ValueError:
        return text


def gather(ns: argparse.Namespace) -> dict[str, Any]:
    """The inputs document from --inputs, the flags and --set (ValueError on a bad file)."""
    doc: dict[str, Any] = {}
    if ns.inputs:
        path = Path(ns.inputs)
        try:
            text = path.read_text(encoding="utf-8")
            loaded = tomllib.loads(text) if path.suffix == ".toml" else json.loads(text)
        except (OSError, UnicodeDecodeError, ValueError) as exc:
            raise ValueError(f"{path}: {exc}") from None
        if not isinstance(loaded, dict):
            raise ValueError(f"{path}: the inputs are one table (object), not a "
                             f"{type(loaded).__name__}")
        doc.update(loaded)
    if ns.from_case:
        doc["from"] = ns.from_case
    for _, field in FLAGS:
        if getattr(ns, field) is not None:
            doc[field] = getattr(ns, field)
    if ns.seed is not None:
        doc["seed"] = ns.seed
    if ns.name:
        doc["name"] = ns.name
    for item in ns.sets:
        key, sep, val = item.partition("=")
        if not sep or not key:
            raise ValueError(f"--set {item!r}: expected FIELD=VALUE")
        dsp.set_dotted(doc, key.strip(), _value(val.strip()))
    if "from" not in doc:
        raise ValueError("from: which database case to start from (--from NAME)")
    return doc


def main(ns: argparse.Namespace) -> int:
    t0 = time.monotonic()
    try:
        inputs = dsp.parse_inputs(gather(ns))
        if ns.out:
            path, cached = cb.write_case(cb.build_case(inputs), Path(ns.out)), False
        else:
            path, cached = cb.cached_build(inputs, Path(ns.cache) if ns.cache else DEFAULT_CACHE)
    except (ValueError, OSError) as exc:     # CaseInputsError is a ValueError
        print(f"hil models build-case: {exc}", file=sys.stderr)
        return 2
    except RuntimeError as exc:              # the pipeline's own refusals (database.py, ...)
        print(f"hil models build-case: the pipeline cannot build this wing: {exc}",
              file=sys.stderr)
        return 3
    if ns.json:
        print(json.dumps({"path": str(path), "cached": cached, "key": cb.case_key(inputs),
                          "seconds": round(time.monotonic() - t0, 3)}))
    else:
        print(path)
    return 0
