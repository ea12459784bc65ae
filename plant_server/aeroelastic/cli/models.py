"""`hil models build [--check | --restamp]`: rebuild the model database, check the committed
one, or re-stamp it after a change of the pipeline's code that changed no number."""

from __future__ import annotations

import argparse
import json
import re
import sys
import tempfile
from pathlib import Path
from typing import Any

from plant_server import case as case_files
from plant_server.aeroelastic import database, model_check
from plant_server.aeroelastic.pipeline import source_digest

DIGEST_RE = re.compile(r'("source_sha256": ")([0-9a-f]{16})(")')


def _read_committed(cmd: str) -> dict[str, Any] | None:
    """Every committed case, read first: a broken file fails at once, not after minutes of
    building (None: the message is printed)."""
    committed: dict[str, Any] = {}
    for path in sorted(case_files.DATA_DIR.glob("*.json")):
        try:
            committed[path.stem] = json.loads(path.read_text())
        except (OSError, ValueError) as exc:
            print(f"hil models build {cmd}: {path}: {exc}", file=sys.stderr)
            return None
    return committed


def _digest_of(doc: Any) -> str | None:
    prov = doc.get("provenance") if isinstance(doc, dict) else None
    return prov.get("source_sha256") if isinstance(prov, dict) else None


def _build_and_compare(committed: dict[str, Any], only: list[str] | None, tmp: Path,
                       ignore_digest: bool) -> tuple[list[str], float, list[str]]:
    """Build into tmp and compare with the committed cases: (stale names, the largest
    difference as a fraction of its tolerance, the names built)."""
    stale, worst = [], 0.0
    cases = database.build_all(tmp, only)
    for c in cases:
        if c.name not in committed:
            stale.append(c.name)
            print(f"{c.name}: not in the committed database", file=sys.stderr)
            continue
        fresh = json.loads((tmp / f"{c.name}.json").read_text())
        old = committed[c.name]
        if ignore_digest and isinstance(old.get("provenance"), dict):
            old = {**old, "provenance": {**old["provenance"],
                                         "source_sha256": _digest_of(fresh)}}
        diffs, w = model_check.compare(old, fresh)
        worst = max(worst, w)
        if diffs:
            stale.append(c.name)
            print(f"{c.name}: {model_check.summary(diffs)}", file=sys.stderr)
    return stale, worst, [c.name for c in cases]


def check_database(only: list[str] | None) -> int:
    """`hil models build --check`: every committed case must carry the present pipeline's
    source digest (checked first, without building: a pipeline change that was not rebuilt
    is found in a second); then the cases (all, or `only`) are built into a temporary
    directory and compared with the committed ones (model_check.py)."""
    committed = _read_committed("--check")
    if committed is None:
        return 2
    digest = source_digest()
    old = sorted(n for n, doc in committed.items() if _digest_of(doc) != digest)
    if old:
        print(f"model database is stale: {', '.join(old)} were built by other pipeline sources "
              f"(digest {digest} now): run 'hil models build', or 'hil models build "
              "--restamp' after a change that moves no number", file=sys.stderr)
        return 1
    with tempfile.TemporaryDirectory() as tmp:
        stale, worst, built = _build_and_compare(committed, only, Path(tmp), False)
    if only is None:
        for name in sorted(set(committed) - set(built)):
            stale.append(name)
            print(f"{name}: committed, but the pipeline no longer builds it", file=sys.stderr)
    if stale:
        print(f"model database is stale: {', '.join(stale)} (run 'hil models build')",
              file=sys.stderr)
        return 1
    scope = (f"{len(built)} cases" if only is None else
             f"{len(built)} of {len(committed)} cases rebuilt ({', '.join(built)}), every "
             "case's source digest current")
    print(f"model database is fresh ({scope}; the largest difference is {worst:.2g} of its "
          "tolerance, plant_server/aeroelastic/model_check.py)")
    return 0


def restamp_database() -> int:
    """`hil models build --restamp`: rebuild every case; where the fresh build equals the
    committed case within the check's tolerance (everything but the source digest), write
    only the new digest into the committed file, so that a refactoring of the pipeline's
    code leaves the flown plants byte for byte as they were. Any case that moved: nothing
    is written, exit 1 (rebuild with 'hil models build' and re-validate)."""
    committed = _read_committed("--restamp")
    if committed is None:
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        stale, worst, built = _build_and_compare(committed, None, Path(tmp), True)
    missing = sorted(set(committed) - set(built))
    if stale or missing:
        print(f"not re-stamped: {', '.join(stale + missing)} moved (run 'hil models build')",
              file=sys.stderr)
        return 1
    digest = source_digest()
    for name in built:
        path = case_files.DATA_DIR / f"{name}.json"
        text, n = DIGEST_RE.subn(lambda m: m.group(1) + digest + m.group(3), path.read_text())
        if n != 1:
            print(f"{path}: {n} source digests, expected one", file=sys.stderr)
            return 2
        path.write_text(text)
    print(f"re-stamped {len(built)} cases with source digest {digest} (the largest difference "
          f"of the rebuild was {worst:.2g} of its tolerance)")
    return 0


def main(ns: argparse.Namespace) -> int:
    only = ns.only.split(",") if ns.only else None
    if only is not None:
        names, twins = database.buildable()
        for name in only:
            if name in twins:
                print(f"hil models build: {name} is built with {twins[name]}: "
                      f"--only {twins[name]}", file=sys.stderr)
                return 2
            if name not in names:
                print(f"hil models build: no case {name!r} (cases: {', '.join(names)})",
                      file=sys.stderr)
                return 2
    if ns.restamp:
        if only is not None:
            print("hil models build: --restamp rebuilds every case (no --only)", file=sys.stderr)
            return 2
        return restamp_database()
    if ns.check:
        return check_database(only)
    database.build_all(Path(ns.out) if ns.out else None, only)
    return 0
