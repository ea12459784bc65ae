"""Build one case for a wing the database does not hold, and cache it by its content.

`build_case(inputs)` runs the database's own pipeline (database.py, rbf.py) on the dispersed
aircraft and flight of `inputs` (dispersion.py), then applies what acts on the control path
only (actuator bandwidth, surface effectiveness). What it leaves out to stay within a minute
on two cores, all provenance: the hump-onset Mach search of the LCO cases and, for damage
cases flown at the base case's speed, the flutter sweeps of the intact and actual-hole wings
and the search for the doubling speed.

`cached_build(inputs, cache_dir)` keys the file by SHA-256 of the inputs (every field, the
defaults included) and the pipeline's source digest: identical inputs reuse the file, a
change of the pipeline's code builds anew. Concurrent builders of one key (campaign workers
on one node) each write a temporary file and rename it into place: the last rename wins, and
every one of them is the same case.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np

from plant_server.aeroelastic import aircraft as ac
from plant_server.aeroelastic import dispersion as dsp
from plant_server.aeroelastic.database import (
    CASE_DEFS,
    build_damage,
    build_lco_or_baseline,
)
from plant_server.aeroelastic.pipeline import round_doc, source_digest
from plant_server.aeroelastic.rbf import build_rbf
from plant_server.case import AseCase, load_case

SURFACE_INDEX = {s: i for i, s in enumerate(dsp.SURFACE_NAMES)}


BUILDER_SOURCES = ("dispersion.py", "case_builder.py")   # pipeline.NOT_PIPELINE: not in the digest


def case_key(inputs: dsp.CaseInputs) -> str:
    """The content address of a build: the inputs and the code version (the pipeline's
    source digest and this builder's own sources)."""
    h = hashlib.sha256(inputs.canonical_json().encode())
    h.update(source_digest().encode())
    here = Path(__file__).resolve().parent
    for name in BUILDER_SOURCES:
        h.update((here / name).read_bytes())
    return h.hexdigest()


def default_name(inputs: dsp.CaseInputs) -> str:
    return inputs.name or f"{inputs.from_case}-{case_key(inputs)[:10]}"


def _control_path(case: AseCase, inputs: dsp.CaseInputs) -> AseCase:
    """Actuator bandwidth and surface effectiveness: the input columns and the actuators."""
    cols = np.ones(len(dsp.SURFACE_NAMES))
    for s, e in inputs.surface_effectiveness.items():
        cols[SURFACE_INDEX[s]] = e
    acts = case.actuators
    if inputs.actuator_bandwidth_scale != 1.0:
        acts = tuple(replace(a, wn_rad_s=a.wn_rad_s * inputs.actuator_bandwidth_scale)
                     for a in acts)
    if np.all(cols == 1.0) and acts is case.actuators:
        return case
    return replace(case, b_pos=case.b_pos * cols, b_rate=case.b_rate * cols,
                   d_pos=case.d_pos * cols, d_rate=case.d_rate * cols, actuators=acts)


def build_case(inputs: dsp.CaseInputs) -> AseCase:
    """The case of `inputs` (checked again here: a CaseInputsError names the field)."""
    dsp.check(inputs)
    kind = dsp.base_kind(inputs.from_case)
    disp, flight = dsp.dispersion(inputs), dsp.flight(inputs)
    if kind == "rbf":
        case = build_rbf(inputs.from_case, disp, flight)
    else:
        cd = next(c for c in CASE_DEFS if c.name == inputs.from_case)
        acft = ac.Aircraft(stores=dsp.store_config(inputs), dispersion=disp)
        if kind == "damage":
            hole = dsp.hole(inputs)
            speed = float(load_case(inputs.from_case).flight["speed_mps"])
            built = build_damage(cd, acft, hole, flight, speed_mps=speed,
                                 actual_hole=(inputs.hole or dsp.HoleInputs()).kind == "actual",
                                 twin=False)[0]
        else:
            built = build_lco_or_baseline(cd, acft, flight, onset=False)
        case = built.case
    case = _control_path(case, inputs)
    name = default_name(inputs)
    prov = {**case.provenance, "build_case": {"from": inputs.from_case, "key": case_key(inputs),
                                              "inputs": inputs.canonical()}}
    case = replace(case, name=name, provenance=prov,
                   description=f"{case.description}; dispersed ({describe(inputs)})")
    case.validate()
    return AseCase.from_json(round_doc(case.to_json()))


def describe(inputs: dsp.CaseInputs) -> str:
    """The inputs that differ from their defaults, as 'field=value, ...' ('as built' if none)."""
    default = dsp.CaseInputs.model_validate({"from": inputs.from_case}).canonical()
    now = inputs.canonical()
    parts = [f"{k}={json.dumps(v, sort_keys=True)}" for k, v in sorted(now.items())
             if k not in ("from", "name") and v != default.get(k)]
    return ", ".join(parts) or "as built"


def write_case(case: AseCase, path: Path) -> Path:
    """Write atomically (a temporary file renamed into place)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w") as fh:
            fh.write(json.dumps(case.to_json(), indent=1, sort_keys=True) + "\n")
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def cached_build(inputs: dsp.CaseInputs, cache_dir: Path) -> tuple[Path, bool]:
    """The case file of `inputs` in cache_dir (built if missing), and whether it was cached."""
    path = cache_dir / f"{case_key(inputs)}.json"
    if path.is_file():
        return path, True
    return write_case(build_case(inputs), path), False
