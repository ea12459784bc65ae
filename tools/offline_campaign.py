"""A committed campaign re-flown offline, in minutes: the controller's Python reference on each
run's own wing, to compare controller settings before a rig campaign (issue 19's inner loop).

    .venv/bin/python tools/offline_campaign.py                          # the default settings
    .venv/bin/python tools/offline_campaign.py --set select_threshold=1e9 --set gross_ratio=1.5
    .venv/bin/python tools/offline_campaign.py --set gate_need_pick=0   # the default before it
    .venv/bin/python tools/offline_campaign.py --only damage_case3 --json out.json
    .venv/bin/python tools/offline_campaign.py --design my_table.json   # gains under study

Each row of a campaign's runs.csv (docs/campaigns/dispersed_wings/ by default) is flown twice
on its own wing (the case file `hil campaign` built, build/case-cache/<case_key...>.json; a
row whose wing is not in the cache is skipped and counted): open loop, and closed loop with
`rac.reference.RacReference` on the whole design table (block 5 picks at switch-on, as the
rig's `model = "auto"`), from the scenario's own start, for its duration, with the run's
noise seed. The plant is `plant_server.dynamics.PlantDynamics` without the rig (no link, no
scenario events: lco_rbf's stick and FCS are not flown). The peaks are the rig's envelope
(`hil.metrics.envelope`). Each run's figures carry block 5's result at its first switch-on in
the campaign table's pick columns (pick_source, pick_case, pick_distance, nearest_case,
nearest_distance, runner_up_case, runner_up_distance), and the summary ends with the runs by
their distance from the database, in the campaign report's bins.

How far it reproduces the rig: on the 207-run campaign of 2026-12-21, at that campaign's
settings (`--set gate_need_pick=0`), it finds 3 of the rig's 4 runs worse than open loop,
with the same ratios to 0.05 (damage_case3 draws 0 and 11, damage_case1 draw 14); the rig's
fourth, lco_case1 draw 7 at 1.02x, is 1.00x here. About 2.5 minutes on two cores (two
processes). It judges no budget the way `hil campaign` does: "suppressed" below is the
envelope under 10 % of its peak within the budget after switch-on (DESIGN section 6: LCO
1.0 s, damage 2.0 s) and staying there, the bench's own measure (bench/bench_guards.py). A
setting that looks better here is then flown on the rig (`hil campaign`), which is the
measurement of record.

A guard under study goes into the reference (and the C core) as a parameter, default off,
and is compared here with `--set`; that is how `gate_need_pick` was measured.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import functools
import json
import sys
import time
from multiprocessing import Pool
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from ase_wire.names import DT, PICK_SOURCES  # noqa: E402
from hil import metrics  # noqa: E402
from hil.campaign.table import BUDGET_S, PICK_COLUMNS, by_distance  # noqa: E402
from hil.paths import shown  # noqa: E402
from hil.scenario import SCENARIO_DIR, case_start_m, load_scenario  # noqa: E402
from plant_server.case import load_case_ref  # noqa: E402
from plant_server.dynamics import PlantDynamics  # noqa: E402
from rac.design import CASE_IDS, DESIGN_JSON, load_design  # noqa: E402
from rac.reference import MODE_ACTIVE, MODE_IDENTIFYING, Design, Params, RacReference  # noqa: E402

CASE_NAMES = {v: k for k, v in CASE_IDS.items()}



@functools.cache
def design_table(path: Path | None = None) -> tuple[Any, ...]:
    """The design table (the committed one, or `path`: another ase-hil-design/1 file, e.g. a
    gain design under study), read once per process (every closed-loop flight uses it)."""
    if path is None:
        names = json.loads((ROOT / DESIGN_JSON).read_text())["cases"]
        return tuple(load_design(n) for n in names)
    cases = json.loads(path.read_text())["cases"]
    return tuple(Design(name=n, case_id=d["case_id"], p=d["p"], m=d["m"], q=d["q"],
                        theta0=np.array(d["theta0"]), L0=np.array(d["L0"]),
                        K1=np.array(d["K1"]), K2=np.array(d["K2"]),
                        signature=np.array(d.get("signature", []))) for n, d in cases.items())


def design_of(name: str, path: Path | None) -> Any:
    return next(d for d in design_table(path) if d.name == name)


def fly(case_file: Path, scenario: str, model: str, prm: Params, seconds: float, seed: int,
        closed: bool, design: Path | None = None) -> tuple[np.ndarray, RacReference, int | None]:
    """One flight; `model` is the design the scenario tells the controller, or "auto"."""
    env, ctrl, on, _ = fly_with_pick(case_file, scenario, model, prm, seconds, seed, closed,
                                     design)
    return env, ctrl, on


def fly_with_pick(case_file: Path, scenario: str, model: str, prm: Params, seconds: float,
                  seed: int, closed: bool, design: Path | None = None
                  ) -> tuple[np.ndarray, RacReference, int | None, dict[str, Any] | None]:
    """`fly`, and block 5's result for the first switch-on (RacReference.pick as it stands
    until the next switch-on, which resets it, and the design then in use, "design": the
    rig's summary "pick"); None: never on."""
    plant = PlantDynamics(load_case_ref(str(case_file)), DT, rng=np.random.default_rng(seed))
    x0 = plant.critical_mode_state(case_start_m(scenario))
    plant.z[:len(x0)] = x0
    if model == "auto":
        table = design_table(design)
        ctrl = RacReference(table[0], dataclasses.replace(prm))
        ctrl.set_database(list(table))
    else:
        ctrl = RacReference(design_of(model, design), dataclasses.replace(prm))
    ctrl.engage(closed)
    tip, on = [], None
    pick: dict[str, Any] | None = None
    was_on, switch_ons = False, 0
    for k in range(round(seconds / DT)):
        y = plant.sense()
        u = ctrl.step(y) if closed else np.zeros(4)
        now_on = closed and ctrl.mode in (MODE_IDENTIFYING, MODE_ACTIVE)
        switch_ons += int(now_on and not was_on)
        was_on = now_on
        if on is None and closed and ctrl.mode >= MODE_IDENTIFYING:
            on = k
        if switch_ons == 1:
            pick = {**ctrl.pick, "design": ctrl.d.name}
        plant.step(u)
        tip.append(float(np.max(np.abs(y[:2]))))
    return metrics.envelope(np.array(tip), DT), ctrl, on, pick


def pick_columns(pick: dict[str, Any] | None) -> dict[str, Any]:
    """The campaign table's pick columns (hil.campaign.table.PICK_COLUMNS) of a reference's
    pick (the rig's summary "pick", from the same report fields)."""
    if pick is None:
        return dict.fromkeys(PICK_COLUMNS)
    def case(cid: float) -> str | None:
        return CASE_NAMES.get(int(cid), str(int(cid))) if cid > 0 else None
    def dist(d: float) -> float | None:
        return float(d) if d >= 0 else None
    near = case(pick["nearest_case_id"])
    source = PICK_SOURCES[int(pick["pick_source"])]
    return {"pick_source": source,
            "pick_case": pick["design"] if source != "none" else None,
            "pick_distance": dist(pick["pick_residual"]), "nearest_case": near,
            "nearest_distance": dist(pick["select_residual"]) if near else None,
            "runner_up_case": case(pick["runner_up_case_id"]),
            "runner_up_distance": dist(pick["runner_up_residual"])}


def scenario_params(scn: Any, overrides: dict[str, Any]) -> Params:
    """The scenario's own controller parameters (e.g. lco_case1's impact-only switch-on) over
    the defaults, then `overrides` (--set's) over them."""
    own = {k.lower(): v for k, v in scn.controller.params.items()}
    return dataclasses.replace(Params(), **{**parse_set([f"{k}={v}" for k, v in own.items()]),
                                            **overrides})


def suppressed_after(env: np.ndarray, on: int | None) -> float | None:
    """Seconds after switch-on (sample `on`) from which the envelope stays below 10 % of its
    peak; None: never (or never switched on)."""
    if on is None:
        return None
    above = np.nonzero(env[on:] >= 0.1 * float(env.max()))[0]
    last = on + (int(above[-1]) if above.size else -1)
    return (last + 1 - on) * DT if last < env.size - 1 else None


def fly_row(job: tuple[dict[str, str], dict[str, Any], Path, Path | None]) -> tuple[str, Any]:
    row, overrides, cache, design = job
    found = sorted(cache.glob(f"{row['case_key']}*.json"))
    if not row["case_key"] or not found:
        return row["run_id"], None
    scenario = row["scenario"]
    scn = load_scenario(SCENARIO_DIR / f"{scenario}.toml")
    seconds = scn.scenario.duration_s
    prm = scenario_params(scn, overrides)
    model = scn.controller.model or scn.scenario.case
    seed = int(row["seed"])
    env_open, _, _ = fly(found[0], scenario, model, prm, seconds, seed, closed=False)
    env, ctrl, on, pick = fly_with_pick(found[0], scenario, model, prm, seconds, seed,
                                        closed=True, design=design)
    peak, sup = float(env.max()), suppressed_after(env, on)
    kind = "damage" if scenario.startswith("damage") else "lco"
    return row["run_id"], {
        **pick_columns(pick),
        "scenario": scenario, "open_peak_g": float(env_open.max()), "closed_peak_g": peak,
        "peak_ratio": peak / max(float(env_open.max()), 1e-12),
        "switch_on_t_s": None if on is None else on * DT, "suppression_time_s": sup,
        "suppressed_in_budget": sup is not None and sup <= BUDGET_S[kind],
        "design": ctrl.d.name, "block5_pick": ctrl.selected, "gate_error": ctrl.gate_error,
        "refused": ctrl.gate_refusals > 0, "logged_off_diverged": ctrl.divergences > 0,
        "rig_peak_ratio": float(row["peak_ratio"]) if row["peak_ratio"] else None}


def distance_text(runs: Any) -> str:
    """The flown runs by their distance from the database (hil.campaign.table.by_distance:
    the bins of the campaign report), as text. "suppressed" is this tool's measure, asked of
    every run that switched on."""
    recs = [{"distance": v["nearest_distance"], "source": v["pick_source"], "passed": None,
             "suppressed": v["suppressed_in_budget"] if v["switch_on_t_s"] is not None
             else None,
             "worse": v["peak_ratio"] > 1.0 + 1e-9, "suppression_s": v["suppression_time_s"]}
            for v in runs]
    lines = ["by distance from the database (block 5's nearest design, weighted signature "
             "distance):",
             f"  {'distance':>9} {'runs':>5} {'suppressed':>11} {'worse':>6} {'median s':>9}"
             "  picked"]
    for b in by_distance(recs):
        med = b["median_suppression_s"]
        lines.append(f"  {b['bin']:>9} {b['runs']:>5} {b['suppressed']:>5} / {b['asked']:<3} "
                     f"{b['worse']:>6} {'-' if med is None else f'{med:.2f}':>9}  "
                     + ", ".join(f"{k} {n}" for k, n in sorted(b["by_source"].items())))
    return "\n".join(lines)


def parse_set(items: list[str]) -> dict[str, Any]:
    """NAME=VALUE pairs of rac.reference.Params, each of its default's type."""
    defaults = Params()
    out: dict[str, Any] = {}
    for item in items:
        name, _, value = item.partition("=")
        default = getattr(defaults, name, None)
        if not isinstance(default, (bool, int, float)) or not value:
            raise SystemExit(f"--set {item!r}: expected NAME=VALUE, NAME a scalar field of "
                             f"rac.reference.Params")
        try:
            if isinstance(default, bool):
                out[name] = value.lower() in ("1", "true", "yes", "on")
            else:
                out[name] = type(default)(float(value))
        except ValueError:
            raise SystemExit(f"--set {item!r}: {value!r} is not a number") from None
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=Path,
                    default=ROOT / "docs/campaigns/dispersed_wings/runs.csv")
    ap.add_argument("--cache", type=Path, default=ROOT / "build/case-cache")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="a controller parameter (rac.reference.Params field)")
    ap.add_argument("--only", default="", help="fly only the rows of this scenario")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--design", type=Path,
                    help="fly this design table (ase-hil-design/1 JSON) instead of the committed")
    ap.add_argument("--json", type=Path, help="write every run's figures here")
    args = ap.parse_args()
    overrides = parse_set(args.set)
    with args.runs.open() as f:
        rows = [r for r in csv.DictReader(f) if not args.only or r["scenario"] == args.only]
    t0 = time.monotonic()
    jobs = [(r, overrides, args.cache, args.design) for r in rows]
    with Pool(max(1, args.jobs)) as pool:
        res = dict(pool.map(fly_row, jobs, chunksize=4))
    flown = {k: v for k, v in res.items() if v}
    worse = sorted(((v["peak_ratio"], k) for k, v in flown.items()
                    if v["peak_ratio"] > 1.0 + 1e-9), reverse=True)
    print(f"{len(flown)} of {len(rows)} runs flown ({len(rows) - len(flown)} without their "
          f"wing in {shown(args.cache)}) in {time.monotonic() - t0:.0f} s; settings "
          f"{overrides or 'default'}")
    print(f"suppressed within budget: {sum(v['suppressed_in_budget'] for v in flown.values())}; "
          f"refused by the model gate: {sum(v['refused'] for v in flown.values())}; "
          f"logged off diverged: {sum(v['logged_off_diverged'] for v in flown.values())}")
    print(f"worse than open loop: {len(worse)}"
          + "".join(f"\n  {k}: {r:.2f}x ({flown[k]['design']})" for r, k in worse))
    print(distance_text(flown.values()))
    if args.json:
        args.json.write_text(json.dumps(res, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
