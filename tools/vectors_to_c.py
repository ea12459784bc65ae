"""Convert the shared RAC test vectors (tests/vectors/rac_*.json) into C arrays.

    python3 tools/vectors_to_c.py --out DIR tests/vectors/rac_*.json

writes DIR/rac_vectors.h and DIR/rac_vectors.c (build artefacts, never committed) for the
target-side replay (firmware_c/target/replay.c): per vector the controller input y, the
events, the parameters, and the reference's recorded u, mode, id_state and id_error.

Python standard library only (no venv needed), so the firmware lane converts at build
time. Every value goes through unchanged: floats as the shortest repr that reads back to
the same double (so the double build sees the JSON's exact values), null (a corrupted
sample) as NAN. Parameters become assignments on top of rac_params_default(), one per
JSON key, so a key the C struct lacks is a compile error, not a silently ignored value.
An unknown event or format is an error here.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from pathlib import Path

FORMAT = "ase-hil-rac-vector/1"
IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
P_MAX = 4  # RAC_P_MAX (checked by the generated code with a _Static_assert)
M = 4  # RAC_M


class VectorError(ValueError):
    pass


def real(x: object) -> str:
    if x is None:
        return "RV_NAN"
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise VectorError(f"not a number: {x!r}")
    v = float(x)
    if not math.isfinite(v):
        return "RV_NAN"
    return f"RV_R({v!r})"


def assignment(name: str, value: object) -> list[str]:
    if not IDENT.match(name):
        raise VectorError(f"parameter name {name!r} is not a C identifier")
    field = f"prm->{name}"
    if isinstance(value, list):
        out = [f"    _Static_assert(sizeof {field} / sizeof {field}[0] == {len(value)}u, "
               f"\"{name}: length differs from the JSON\");"]
        for i, v in enumerate(value):
            out.append(f"    {field}[{i}] = {scalar(name, v)};")
        return out
    return [f"    {field} = {scalar(name, value)};"]


def scalar(name: str, v: object) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        # an integer literal: exact in every field type; a negative value for an unsigned
        # field is a -Wconversion error
        return f"{v}" if v < 0 else f"{v}u"
    if isinstance(v, float):
        if not math.isfinite(v):
            raise VectorError(f"parameter {name}: {v} is not finite")
        return real(v)
    raise VectorError(f"parameter {name}: unsupported value {v!r}")


def convert(path: Path, index: int) -> tuple[list[str], str]:
    doc = json.loads(path.read_text())
    if doc.get("format") != FORMAT:
        raise VectorError(f"{path}: format {doc.get('format')!r}, expected {FORMAT!r}")
    name = str(doc["name"])
    samples = doc["samples"]
    if not samples:
        raise VectorError(f"{path}: no samples")
    p = len(samples[0]["y"])
    if not 1 <= p <= P_MAX:
        raise VectorError(f"{path}: p = {p}")
    n = len(samples)
    tag = f"v{index}"
    lines: list[str] = [f"/* {path.name}: {n} samples, case {doc['case']} */"]

    lines.append(f"static void {tag}_params(rac_params *prm)\n{{")
    lines.append("    rac_params_default(prm);")
    for key, value in doc.get("params", {}).items():
        lines += assignment(key, value)
    for key, value in doc.get("c_params", {}).items():
        lines += assignment(key, value)
    lines.append("}")

    events: list[str] = []
    for ev in doc.get("events", []):
        k = int(ev["k"])
        if not 0 <= k < n:
            raise VectorError(f"{path}: event at sample {k} outside 0..{n - 1}")
        for key, value in ev.items():
            if key == "k":
                continue
            if key in ("engage", "fault"):
                events.append(f"    {{{k}u, RV_EV_{key.upper()}, {'true' if value else 'false'}}},")
            elif key == "nan":
                # documentation of the corrupted channels: they must be null in y
                for ch in value:
                    if samples[k]["y"][int(ch)] is not None:
                        raise VectorError(f"{path}: nan event at {k} but y[{ch}] is a number")
            else:
                raise VectorError(f"{path}: unknown event {key!r} at sample {k}")
    if events:
        lines.append(f"static const rv_event {tag}_events[] = {{")
        lines += events
        lines.append("};")

    lines.append(f"static const rac_real {tag}_y[{n}][RAC_P_MAX] = {{")
    for s in samples:
        if len(s["y"]) != p:
            raise VectorError(f"{path}: samples with different p")
        lines.append("    {" + ", ".join(real(v) for v in s["y"]) + "},")
    lines.append("};")
    lines.append(f"static const rac_real {tag}_u[{n}][RAC_M] = {{")
    for s in samples:
        if len(s["u"]) != M:
            raise VectorError(f"{path}: u with {len(s['u'])} values")
        lines.append("    {" + ", ".join(real(v) for v in s["u"]) + "},")
    lines.append("};")
    for fld in ("mode", "id_state"):
        vals = [int(s[fld]) for s in samples]
        if any(not 0 <= v <= 255 for v in vals):
            raise VectorError(f"{path}: {fld} out of range")
        lines.append(f"static const uint8_t {tag}_{fld}[{n}] = {{")
        for i in range(0, n, 32):
            lines.append("    " + ", ".join(f"{v}u" for v in vals[i:i + 32]) + ",")
        lines.append("};")
    lines.append(f"static const rac_real {tag}_id_error[{n}] = {{")
    for i in range(0, n, 8):
        lines.append("    " + ", ".join(real(s["id_error"]) for s in samples[i:i + 8]) + ",")
    lines.append("};")

    entry = (f"    {{\"{name}\", \"{doc['case']}\", {n}u, {p}u, {tag}_params, "
             f"{tag + '_events' if events else 'NULL'}, {len(events)}u, {tag}_y, {tag}_u, "
             f"{tag}_mode, {tag}_id_state, {tag}_id_error}},")
    return lines, entry


HEADER = """\
/* Generated by tools/vectors_to_c.py from tests/vectors/rac_NAME.json. Do not edit or commit. */
#ifndef RAC_VECTORS_H
#define RAC_VECTORS_H

#include <stdbool.h>
#include <stdint.h>

#include "rac/rac_controller.h"

#define RV_EV_ENGAGE 1u
#define RV_EV_FAULT 2u

typedef struct {
    uint16_t k;    /* applied before step k */
    uint8_t kind;  /* RV_EV_* */
    bool on;       /* rac_engage / rac_fault argument */
} rv_event;

typedef struct {
    const char *name;
    const char *case_name;
    uint16_t n;                           /* samples */
    uint8_t p;                            /* sensors per sample */
    void (*params)(rac_params *prm);      /* rac_params_default + the vector's values */
    const rv_event *events;
    uint16_t n_events;
    const rac_real (*y)[RAC_P_MAX];       /* controller input; NaN where corrupted */
    const rac_real (*u)[RAC_M];           /* the reference's command after step k */
    const uint8_t *mode;                  /* ... its rac_mode */
    const uint8_t *id_state;              /* ... its rac_id_state */
    const rac_real *id_error;             /* ... its one-step prediction error */
} rv_vector;

extern const rv_vector rv_vectors[];
extern const unsigned rv_vector_count;

#endif
"""


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", type=Path, required=True, help="output directory")
    ap.add_argument("vectors", type=Path, nargs="+")
    args = ap.parse_args(argv)
    body = [
        "/* Generated by tools/vectors_to_c.py from tests/vectors/rac_NAME.json. Do not edit. */",
        "#include \"rac_vectors.h\"",
        "",
        "#include <math.h>",
        "#include <stddef.h>",
        "",
        "#define RV_R(x) ((rac_real)(x))",
        "#define RV_NAN ((rac_real)NAN)",
        f"_Static_assert(RAC_P_MAX == {P_MAX}u && RAC_M == {M}u, \"vectors_to_c.py sizes\");",
        "",
    ]
    entries = []
    try:
        for i, path in enumerate(sorted(args.vectors)):
            lines, entry = convert(path, i)
            body += [*lines, ""]
            entries.append(entry)
    except (VectorError, KeyError, TypeError) as e:
        print(f"vectors_to_c.py: {e}", file=sys.stderr)
        return 1
    body.append("const rv_vector rv_vectors[] = {")
    body += entries
    body.append("};")
    body.append(f"const unsigned rv_vector_count = {len(entries)}u;")
    args.out.mkdir(parents=True, exist_ok=True)
    for fname, text in (("rac_vectors.h", HEADER), ("rac_vectors.c", "\n".join(body) + "\n")):
        out = args.out / fname
        if not out.exists() or out.read_text() != text:  # unchanged: no rebuild
            out.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
