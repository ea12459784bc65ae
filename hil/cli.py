"""The `hil` command line.

    hil run SCENARIO.toml [--link can|mavlink] [--mode lockstep|realtime] [--open-loop]
            [--seed N] [--out DIR [--force]] [--no-reference] [--mav-key FILE]
            [--live [PORT]] [--capture-bus]
    hil flutter WING.toml [--json] [--plot FILE]
    hil screen [--json] [--out DIR | --check DIR]
    hil models build [--out DIR] [--only NAMES] [--check]
    hil models build-case --from CASE [inputs ...]     one dispersed wing (docs/campaigns.md)
    hil models export-bdf CASE --out FILE.bdf          a Nastran SOL 145 deck (docs/model.md)
    hil suite [DIR|FILES ...] [--jobs N]
    hil campaign CAMPAIGN.toml [--out DIR] [--address ADDR] [--resume]

Exit codes: 0 every expectation held, 1 an expectation failed, 2 bad input or rig failure.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time
import uuid
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from ase_wire.signing import KeyFileError, load_key
from hil import suite
from hil.campaign import cli as campaign_cli
from hil.live import LiveView
from hil.run import (
    ROOT,
    OutDirError,
    RigError,
    RunOptions,
    claim_out_dir,
    needs_vm,
    prepare_scenario,
    run_scenario,
    vm_reexec,
)
from hil.scenario import ScenarioError, load_scenario
from plant_server.aeroelastic import cli as models_cli


def _fmt(v: Any) -> str:
    if v is None:
        return "-"
    if isinstance(v, list):
        return "[" + ", ".join(_fmt(x) for x in v) + "]"
    if isinstance(v, float):
        return f"{v:.3f}"
    return str(v)


def print_summary(summary: dict[str, Any], out: Path, report: bool = True) -> None:
    con = Console(stderr=False)
    verdict = "[green]PASSED[/]" if summary["passed"] else "[red]FAILED[/]"
    title = (f"{summary['scenario']}  link={summary['link']} mode={summary['mode']} "
             f"{'open loop' if summary.get('open_loop') else 'closed loop'}  {verdict}")
    tab = Table(title=title)
    tab.add_column("expectation")
    tab.add_column("limit", justify="right")
    tab.add_column("measured", justify="right")
    tab.add_column("result")
    for row in summary.get("expectations", []):
        # escaped: a window "t in [2, end] s" is text, not rich markup
        tab.add_row(escape(row["name"]), escape(_fmt(row["limit"])), _fmt(row["measured"]),
                    "[green]pass[/]" if row["passed"] else "[red]FAIL[/]")
    con.print(tab)
    m = summary.get("metrics", {})
    keys = ("switch_on_t_s", "identification_time_s", "suppression_time_s", "max_tip_accel_g",
            "max_surface_deg", "lco_amplitude_g", "open_loop_lco_amplitude_g")
    con.print("  ".join(f"{k}={_fmt(m[k])}" for k in keys if k in m))
    tm = summary.get("timing", {})
    con.print(f"timing: real-time factor {_fmt(tm.get('real_time_factor'))}, "
              f"sensor->command latency p50 {_fmt(tm.get('latency_us_p50'))} us, "
              f"p99 {_fmt(tm.get('latency_us_p99'))} us, max {_fmt(tm.get('latency_us_max'))} us")
    if tm.get("wake_err_us_p99") is not None:       # realtime: both sides' clocks
        c = tm.get("controller") or {}
        con.print(f"realtime: plant tick lateness p99 {_fmt(tm['wake_err_us_p99'])} us, max "
                  f"{_fmt(tm.get('wake_err_us_max'))} us, {tm.get('plant_overruns')} overruns; "
                  f"controller deadline misses {c.get('deadline_misses')}, wake-up error p99 "
                  f"{_fmt(c.get('wake_err_us_p99'))} us, max {_fmt(c.get('wake_err_us_max'))} us")
    cl = summary.get("controller_link") or {}
    refused = {k: int(cl.get(f"mav_{k}", 0)) for k in ("unsigned", "bad_signature", "replayed",
                                                          "streams_full")}
    if any(refused.values()) or cl.get("param_changes"):
        what = ", ".join(f"{v} {k}" for k, v in refused.items() if v) or "none"
        sets = "; ".join(f"{p['name']}={p['value']}" for p in cl.get("param_changes", []))
        con.print(f"[yellow]ground-station link[/]: refused {what}"
                  + (f"; parameters set over MAVLink: {escape(sets)}" if sets else ""))
    if report:
        con.print(f"report: {out / 'report.html'}")


class PlantTimeProgress:
    """`hil run`'s progress on stderr, in plant time: a line when a run starts, then at most
    one a second of wall time as the recording grows, and one when it is complete."""

    def __init__(self, name: str, duration_s: float, min_interval_s: float = 1.0) -> None:
        self.name = name
        self.duration_s = duration_s
        self.min_interval_s = min_interval_s
        self._last: tuple[str, float] = ("", -1.0)
        self._last_wall = 0.0

    def __call__(self, phase: str, frac: float) -> None:
        now = time.monotonic()
        t = frac * self.duration_s
        new_phase = phase != self._last[0]
        done = frac >= 1.0 and self._last[1] < self.duration_s
        if not (new_phase or done or (now - self._last_wall >= self.min_interval_s
                                      and t >= self._last[1] + 0.5)):
            return
        self._last, self._last_wall = (phase, t), now
        print(f"[{self.name}] {phase}: plant time {t:5.2f} s of {self.duration_s:g} s",
              file=sys.stderr, flush=True)


def cmd_run(ns: argparse.Namespace, argv: list[str]) -> int:
    path = Path(ns.scenario)
    try:
        scn = load_scenario(path)
    except ScenarioError as exc:
        print(f"hil run: {exc}", file=sys.stderr)
        return 2
    link = ns.link or scn.scenario.link
    opts = RunOptions(scenario_path=path, link=link, mode=ns.mode, open_loop=ns.open_loop,
                      seed=ns.seed, out=Path(ns.out).resolve() if ns.out else None,
                      reference=not ns.no_reference, iface=ns.iface, case=ns.case,
                      capture_bus=ns.capture_bus,
                      mav_key=Path(ns.mav_key) if ns.mav_key else None,
                      pin_loop=ns.pin_loop,
                      progress=PlantTimeProgress(scn.scenario.name, scn.scenario.duration_s))
    if ns.case:
        try:
            prepare_scenario(opts)        # a bad --case is bad input (exit 2), said at once
        except ScenarioError as exc:
            print(f"hil run: --case {ns.case}: {exc}", file=sys.stderr)
            return 2
    if opts.mav_key is not None:
        try:
            load_key(opts.mav_key)
        except KeyFileError as exc:
            print(f"hil run: --mav-key: {exc}", file=sys.stderr)
            return 2
    if opts.out is not None:
        try:        # after every input check: a refused run leaves the last one's outputs
            claim_out_dir(opts.out, ns.force)
        except OutDirError as exc:
            print(f"hil run: {exc}", file=sys.stderr)
            return 2
    if ns.capture_bus and link != "can":
        print(f"hil run: --capture-bus records the CAN bus; this run's link is {link}",
              file=sys.stderr)
        return 2
    if ns.live is not None:
        if needs_vm(link):
            print("hil run: --live: the can lane runs inside a VM on this host, whose ports "
                  "the host cannot reach; fly --link mavlink to watch it live", file=sys.stderr)
            return 2
        try:
            opts.live = LiveView(ns.live)
        except Exception as exc:        # foxglove-sdk raises its own error for a taken port
            print(f"hil run: --live {ns.live}: cannot serve on 127.0.0.1:{ns.live}: {exc}",
                  file=sys.stderr)
            return 2
        print(f"live view: {opts.live.url} (Foxglove: Open connection, Foxglove WebSocket; "
              "channels /closed_loop/sample, /closed_loop/controller, ...)", file=sys.stderr,
              flush=True)
    try:
        if needs_vm(link):
            # Only the repository is shared with the VM: run there, then copy to --out.
            final = opts.out or (ROOT / "runs" /
                                 f"{scn.scenario.name}-{time.strftime('%Y%m%d-%H%M%S')}")
            inner = ROOT / "runs" / f".vm-{uuid.uuid4().hex[:8]}"
            argv = [a for i, a in enumerate(argv) if a != "--out" and
                    (i == 0 or argv[i - 1] != "--out")]
            rc = vm_reexec(opts, [*argv, "--out", str(inner), "--report-path-as", str(final)])
            if inner.exists():
                if inner.resolve() != final.resolve():
                    shutil.copytree(inner, final, dirs_exist_ok=True)
                    shutil.rmtree(inner, ignore_errors=True)
                if (final / "report.html").is_file():
                    print(f"report: {final / 'report.html'}")
                else:
                    print(f"outputs: {final} (no report: the run did not complete)")
            return rc
        res = run_scenario(opts)
    except RigError as exc:
        print(f"hil run: rig failure: {exc}", file=sys.stderr)
        return 2
    finally:
        if opts.live is not None:
            opts.live.close()
    # inside the VM the outputs are copied to their final folder afterwards: the host says
    # where the report is, last
    print_summary(res.summary, res.out, report=ns.report_path_as is None)
    return 0 if res.passed else 1


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    ap = argparse.ArgumentParser(prog="hil", description="ase-hil rig")
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="run one scenario")
    r.add_argument("scenario")
    r.add_argument("--link", choices=["can", "mavlink"])
    r.add_argument("--mode", choices=["lockstep", "realtime"])
    r.add_argument("--open-loop", action="store_true")
    r.add_argument("--seed", type=int)
    r.add_argument("--case", help="fly this plant instead of the scenario's: a database case "
                                  "name or a case file (e.g. from `hil models build-case`)")
    r.add_argument("--out", help="output folder (default runs/<scenario>-<time>); a folder "
                                 "holding files is refused unless --force")
    r.add_argument("--force", action="store_true",
                   help="reuse a non-empty --out: clear the previous run's outputs there")
    r.add_argument("--iface", default="vcan0")
    r.add_argument("--mav-key", metavar="FILE",
                   help="the ground-station link's MAVLink signing key (64 hex digits, mode "
                        "0600; default: a fresh key for each flight)")
    r.add_argument("--no-reference", action="store_true",
                   help="closed loop only: skip the open-loop reference run")
    r.add_argument("--pin-loop", action="store_true",
                   help="lockstep: the plant and the controller on one CPU, the rig on the "
                        "others (faster for a run alone on the machine; hil/cpu_pinning.py)")
    r.add_argument("--live", nargs="?", const=8765, type=int, metavar="PORT",
                   help="serve the run's telemetry live as a Foxglove WebSocket server on "
                        "127.0.0.1:PORT (default 8765; 0: any free port, printed); see "
                        "hil/live.py for the channels")
    r.add_argument("--capture-bus", action="store_true",
                   help="the can lane: record the bus with `candump -L` into candump.log "
                        "(decode: cantools decode contracts/ase_hil.dbc < candump.log)")
    r.add_argument("--report-path-as", help=argparse.SUPPRESS)   # the VM lane's final folder
    suite.add_parser(sub)
    campaign_cli.add_parser(sub)
    models_cli.add_parsers(sub)
    try:
        ns = ap.parse_args(args)
    except SystemExit as exc:
        return 2 if exc.code else 0
    if ns.cmd == "run":
        return cmd_run(ns, args)
    if ns.cmd == "suite":
        return suite.main(ns)
    if ns.cmd == "campaign":
        return campaign_cli.main(ns)
    if ns.cmd in models_cli.COMMANDS:
        return models_cli.run(ns)
    return 2


if __name__ == "__main__":
    raise SystemExit(main())
