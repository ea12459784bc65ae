"""Write the shared RAC test vectors tests/vectors/rac_*.json.

    .venv/bin/python tools/make_rac_vectors.py            # all vectors
    .venv/bin/python tools/make_rac_vectors.py rac_lco_case1

Each vector is one closed-loop run of the Python reference (rac.reference.RacReference)
on the plant simulator (plant_server.dynamics.PlantDynamics, sensor noise on, fixed seed),
started on the case's critical mode (PlantDynamics.critical_mode_state). Per sample k it
records the events applied before step k, the controller input y (NaN where the vector
corrupts a sample), and the reference's u, mode, id_state and id_error after step k.
tests/test_rac_binding.py replays the recorded y into the C core (rac.binding.RacC) and the
reference and compares them; the recorded outputs document what the reference did.

Events a controller has no method for are recorded in
"unsupported_by_reference" and not applied to it. A non-finite command is applied to the
plant as neutral (the reference, like the C core, answers a non-finite input with the
last command faded, so none occurs).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from plant_server.case import load_case
from plant_server.dynamics import PlantDynamics
from rac.binding import (
    VECTOR_DIR,
    VECTOR_FORMAT,
    apply_events,
    params_to_json,
)
from rac.design import DT, load_design
from rac.reference import Params, RacReference


@dataclass
class Spec:
    name: str
    case: str
    samples: int
    description: str
    critical_mode_m: float = 0.002  # initial wing-tip LE displacement on the critical mode
    seed: int = 1
    plant_case: str | None = None   # the wing flown, where it is not the design's own
    params: dict[str, object] = field(default_factory=dict)
    events: list[dict[str, object]] = field(default_factory=lambda: [{"k": 0, "engage": True}])


SPECS = [
    Spec("rac_lco_case1", "lco_case1", 400,
         "LCO case 1, default params: armed, block 8 switches on as the LCO grows, "
         "identification converges (ACTIVE), LCO suppressed.", critical_mode_m=0.0035),
    Spec("rac_damage_case2", "damage_case2", 400,
         "Damage case 2 (flutter), default params: armed, switch-on, ACTIVE, suppressed. The "
         "adaptive loop is sensitive here: rounding-level differences grow by about 2.5x per "
         "sample from a few samples after switch-on (see docs/rac_binding.md).",
         critical_mode_m=0.0015),
    Spec("rac_guards_off", "lco_case1", 300,
         "LCO case 1, guard_regularise and guard_bound_adaptation off (the report's plain "
         "MPE), and the do-no-harm guards (model gate, gross divergence) and the soft start "
         "off: the report's plain form. Started large so that switch-on is at sample 0: with "
         "a later switch-on the "
         "reference's first MPE update raises LinAlgError (the window's u rows are all zero).",
         critical_mode_m=0.014,
         params={"guard_regularise": False, "guard_bound_adaptation": False,
                 "guard_model_gate": False, "guard_gross": False, "soft_start_n": 0}),
    Spec("rac_nan_fault", "lco_case1", 400,
         "LCO case 1, default params, switched on at sample 0; a NaN in y[0] at sample 80 "
         "(ACTIVE), an input fault from sample 200 to 229, cleared at 230.",
         critical_mode_m=0.014,
         events=[{"k": 0, "engage": True}, {"k": 80, "nan": [0]},
                 {"k": 200, "fault": True}, {"k": 230, "fault": False}]),
    Spec("rac_logoff", "damage_case1", 480,
         "A false alarm: damage case 1's design on its undamaged wing (damage_case1_intact, "
         "stable), adaptive MPE (mpe_lambda 1: at the default 1000 theta stays at the "
         "unstable database model and block 9 never finds the identified open loop stable), "
         "an impact on the wing's least-stable mode switches on at sample 0, the oscillation "
         "decays; long enough for block 9 (log-off) of the C core. (Before the launcher-only "
         "rail spring this vector flew lco_case5, whose hump was then neutral at M 0.9.) "
         "Block 9 is this vector's subject: the do-no-harm guards are off (with the model "
         "gate's wait after the impact the loop does not settle within the vector).",
         plant_case="damage_case1_intact",
         params={"mpe_lambda": 1.0, "guard_model_gate": False, "guard_gross": False}),
    Spec("rac_divergence_logoff", "lco_case5", 480,
         "LCO case 5, adaptive MPE (mpe_lambda 1) from a large start (switch-on at sample 0): "
         "the MPE refines theta on the closed-loop data away from the database model, the loop "
         "makes the wing worse, and the divergence guard logs off (id_state DIVERGED), fades "
         "the last command out over fade_time_s and latches. The gross guard is off (it would "
         "log off first, at 87 instead of 104: test_core_controller has it).",
         critical_mode_m=0.01, params={"mpe_lambda": 1.0, "guard_gross": False}),
    Spec("rac_model_gate", "damage_case1", 300,
         "Damage case 1's design on LCO case 3's wing (mechanism C of docs/controller_design.md: "
         "today's block 5 keeps this design on a wing it does not match, and its law blows the "
         "wing up): block 8 switches on as the LCO grows, the model gate finds that the design "
         "does not predict the open-loop window, and refuses it (LOGGED_OFF, id_state REFUSED, "
         "latched): no command is ever sent.",
         plant_case="lco_case3", critical_mode_m=0.0035),
]


def _num(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


def generate(spec: Spec) -> dict[str, object]:
    case = load_case(spec.plant_case or spec.case)
    design = load_design(spec.case)
    prm = Params(**spec.params)  # type: ignore[arg-type]
    plant = PlantDynamics(case, DT, rng=np.random.default_rng(spec.seed))
    plant.z[: case.n_states] = plant.critical_mode_state(spec.critical_mode_m)
    ref = RacReference(design, prm)
    events: dict[int, list[dict[str, object]]] = {}
    for ev in spec.events:
        events.setdefault(int(ev["k"]), []).append(ev)  # type: ignore[call-overload]
    unsupported: set[str] = set()
    rows = []
    for k in range(spec.samples):
        unsupported.update(apply_events(ref, events.get(k, [])))
        y = plant.sense()[: design.p].astype(float)
        for ev in events.get(k, []):
            for ch in ev.get("nan", []):  # type: ignore[attr-defined]
                y[int(ch)] = math.nan
        u = np.asarray(ref.step(y), dtype=float)
        plant.step(np.where(np.isfinite(u), u, 0.0))
        rows.append({"y": [_num(v) for v in y], "u": [_num(v) for v in u],
                     "mode": int(ref.mode), "id_state": int(ref.id_state),
                     "id_error": _num(float(ref.id_error))})
    return {
        "format": VECTOR_FORMAT, "name": spec.name, "description": spec.description,
        "generator": "tools/make_rac_vectors.py", "case": spec.case, "dt": DT,
        "params": params_to_json(prm), "c_params": {},
        "plant": {"case": spec.plant_case or spec.case, "seed": spec.seed,
                  "critical_mode_m": spec.critical_mode_m, "noise": True},
        "events": spec.events, "unsupported_by_reference": sorted(unsupported),
        "summary": {
            "reference_modes": sorted({int(r["mode"]) for r in rows}),  # type: ignore[call-overload]
            "reference_switch_on_sample": next(
                (k for k, r in enumerate(rows) if r["mode"] >= 2), None),  # type: ignore[operator]
        },
        "samples": rows,
    }


def dump(doc: dict[str, object]) -> str:
    """Metadata indented, then one sample per line (diffable, compact)."""
    rows = doc["samples"]
    meta = {k: v for k, v in doc.items() if k != "samples"}
    head = json.dumps(meta, indent=1)[:-2]
    body = ",\n  ".join(json.dumps(r, separators=(",", ":")) for r in rows)  # type: ignore[attr-defined]
    return f'{head},\n "samples": [\n  {body}\n ]\n}}\n'


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("names", nargs="*", help="vectors to write (default: all)")
    ap.add_argument("--out", type=Path, default=VECTOR_DIR)
    args = ap.parse_args(argv)
    specs = [s for s in SPECS if not args.names or s.name in args.names]
    unknown = set(args.names) - {s.name for s in SPECS}
    if unknown:
        ap.error(f"unknown vector(s): {', '.join(sorted(unknown))}")
    args.out.mkdir(parents=True, exist_ok=True)
    for spec in specs:
        doc = generate(spec)
        path = args.out / f"{spec.name}.json"
        path.write_text(dump(doc))
        modes = sorted({r["mode"] for r in doc["samples"]})  # type: ignore[attr-defined]
        print(f"wrote {path.relative_to(Path.cwd()) if path.is_relative_to(Path.cwd()) else path}"
              f": {spec.samples} samples, reference modes {modes}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
