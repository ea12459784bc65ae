"""`hil campaign`: many dispersed-wing runs of the rig on Ray, one table, one report.

    hil campaign CAMPAIGN.toml [--out DIR] [--address ADDR] [--resume] [--workers N]
                               [--cache DIR] [--node-ip IP]

Writes into --out (default runs/campaign-<name>-<time>): runs.csv (one row per run,
hil/campaign/table.py), plan.json (every run's inputs, drawn before any flies),
report.html with its plots, and runs/<run_id>/ per run (its own report). --resume skips the
runs already in runs.csv. Exit codes: 0 every run met its expectations, 1 any did not (or
could not fly), 2 bad input or the campaign itself could not run (Ray unreachable).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from hil import vmlane
from hil.campaign import driver, report
from hil.campaign.runner import ROOT, spec_doc
from hil.campaign.spec import CampaignError, load_campaign
from hil.campaign.table import TableWriter, columns, read_table
from hil.paths import shown

DEFAULT_CACHE = ROOT / "build" / "case-cache"


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    p: argparse.ArgumentParser = subparsers.add_parser(
        "campaign", help="fly a campaign of dispersed-wing runs on Ray (table + report)",
        description="Fly every run of a campaign file (scenarios x dispersed wings) on Ray: "
                    "an embedded local Ray, or a cluster with --address.")
    p.add_argument("campaign", help="the campaign file (TOML)")
    p.add_argument("--out", help="output folder (default runs/campaign-<name>-<time>)")
    p.add_argument("--address", help="a Ray cluster: auto, HOST:PORT or ray://HOST:PORT "
                                     "(default: an embedded local Ray)")
    p.add_argument("--resume", action="store_true",
                   help="continue the campaign in --out: skip the runs in its runs.csv")
    p.add_argument("--workers", type=int, help="embedded Ray's CPUs (default: all cores)")
    p.add_argument("--cache", help=f"the case cache (default {DEFAULT_CACHE})")
    p.add_argument("--node-ip", help=f"this node's Ray address (default {driver.NODE_IP} for "
                                     "the embedded Ray; none for a cluster)")
    return p


def _say(console: Console, msg: str) -> None:
    console.print(msg, highlight=False)


def main(ns: argparse.Namespace) -> int:
    console = Console(stderr=True)
    try:
        camp = load_campaign(Path(ns.campaign))
    except CampaignError as exc:
        print(f"hil campaign: {exc}", file=sys.stderr)
        return 2
    if camp.header.link == "can" and ns.address is None and not vmlane.host_has_vcan():
        print("hil campaign: link = \"can\" needs SocketCAN (vcan) on this host, which has "
              "none: every run would boot its own VM; fly the campaign on link = \"mavlink\" "
              "(the same loop over UDP), or on a host or cluster with vcan", file=sys.stderr)
        return 2
    if ns.workers is not None and ns.workers < 1:
        print("hil campaign: --workers: at least 1", file=sys.stderr)
        return 2
    out = Path(ns.out) if ns.out else ROOT / "runs" / (
        f"campaign-{camp.header.name}-{time.strftime('%Y%m%d-%H%M%S')}")
    out = out.resolve()
    table_path = out / "runs.csv"
    if out.exists() and not out.is_dir():
        print(f"hil campaign: --out {out} is not a folder", file=sys.stderr)
        return 2
    if table_path.is_file() and not ns.resume:
        print(f"hil campaign: {table_path} exists: --resume to continue it, or another --out",
              file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    cols = columns(camp.dispersion_names)
    try:
        writer = TableWriter(table_path, cols)
    except (ValueError, OSError) as exc:
        print(f"hil campaign: {exc}", file=sys.stderr)
        return 2
    done = {r["run_id"] for r in read_table(table_path).rows} if ns.resume else set()
    todo = [r for r in camp.runs if r.run_id not in done]
    (out / "plan.json").write_text(json.dumps(
        {"campaign": shown(camp.path), "header": camp.header.model_dump(),
         "runs": [spec_doc(r) for r in camp.runs]}, indent=1) + "\n")
    settings = {"out": str(out), "cache": str(Path(ns.cache).resolve() if ns.cache
                                               else DEFAULT_CACHE),
                "timeout_s": camp.header.timeout_s, "retries": camp.header.retries,
                "mode": camp.header.mode, "link": camp.header.link,
                "reference": camp.header.reference}
    _say(console, f"campaign {camp.header.name}: {len(camp.runs)} runs"
                  + (f", {len(done)} done before, {len(todo)} to fly" if ns.resume else "")
                  + f" -> {out}")
    if todo:
        try:
            ray = driver.start(ns.address, ns.workers, ns.node_ip)
        except driver.DriverError as exc:
            writer.close()
            print(f"hil campaign: {exc}", file=sys.stderr)
            return 2
        where = ns.address or "embedded local Ray"
        _say(console, f"Ray: {where}, {int(ray.cluster_resources().get('CPU', 0))} CPUs on "
                      f"{len(ray.nodes())} node(s)")
        try:
            _fly(ray, todo, settings, writer, console)
        finally:
            writer.close()
            driver.stop(ray)
    else:
        writer.close()
    table = read_table(table_path)
    page = report.write_report(out, table, camp)
    n_pass = sum(r["status"] == "passed" for r in table.rows)
    n_rig = len(table.rig_failures())
    worse = table.made_worse()
    _say(console, f"{n_pass} of {len(table)} runs passed ({table.success_rate():.1%}), "
                  f"{n_rig} rig failures, {len(worse)} made worse than open loop")
    print(f"table: {table_path}")
    print(f"report: {page}")
    return 0 if n_pass == len(table) else 1


def _fly(ray: Any, todo: list[Any], settings: dict[str, Any], writer: TableWriter,
         console: Console) -> None:
    cols = [TextColumn("[bold]{task.description}"), BarColumn(),
            TextColumn("{task.completed}/{task.total} done, {task.fields[failed]} failed"),
            TimeElapsedColumn(), TextColumn("left"), TimeRemainingColumn()]
    with Progress(*cols, console=console, transient=False,
                  disable=not console.is_terminal) as bar:
        tid = bar.add_task("runs", total=len(todo), failed=0)
        last = [0.0]

        def on_progress(p: driver.Progress) -> None:
            bar.update(tid, completed=p.done, failed=p.failed)
            now = time.monotonic()
            if not console.is_terminal and (now - last[0] >= 10.0 or p.done == p.total):
                last[0] = now   # a log, not a terminal: a line every 10 s
                elapsed = bar.tasks[0].elapsed or 0.0
                eta = (elapsed / p.done * (p.total - p.done)) if p.done else float("nan")
                print(f"campaign: {p.done}/{p.total} runs done, {p.failed} failed, "
                      f"{elapsed:.0f} s elapsed, about {eta:.0f} s left", file=sys.stderr,
                      flush=True)

        driver.run_all(ray, todo, settings, writer.append, on_progress)
