"""Run a campaign's runs on Ray: an embedded local Ray, or an existing cluster.

* No address: `ray.init(address="local")` starts our own Ray on this machine's cores (never
  one RAY_ADDRESS or a running `ray start` advertises; nothing to start by
  hand) and stops it at the end. Its node address is NODE_IP (127.0.0.2, a loopback address:
  Ray replaces 127.0.0.1 and localhost by the host's routable address, see
  ray._private.services.resolve_ip_for_localhost, and the rig keeps its traffic on loopback).
* `--address auto` (the cluster this machine's `ray start` joined) or `HOST:PORT` or
  `ray://HOST:PORT` (Ray Client): the runs go to that cluster's nodes. Their repository, venv
  and --out must be at the same paths on every node (a shared file system); the rows come
  back to the driver, which writes the table.
Each run is one task (num_cpus = 1) calling runner.fly_run; the runs' own timeouts bound
them, and a task whose worker died (Ray's max_retries spent) is a rig_failure row. Usage
statistics are off (RAY_USAGE_STATS_ENABLED=0): no traffic leaves the machine.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from hil.campaign.runner import fly_run, spec_doc
from hil.campaign.spec import RunSpec

NODE_IP = "127.0.0.2"
OBJECT_STORE_BYTES = 100 * 1024 * 1024     # rows and specs are small: keep /dev/shm free


class DriverError(RuntimeError):
    """Ray could not be started or reached."""


@dataclass
class Progress:
    done: int = 0
    failed: int = 0
    total: int = 0


def _ray() -> Any:
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    os.environ.setdefault("RAY_DISABLE_IMPORT_WARNING", "1")
    try:
        # imported when a campaign runs, not with the CLI: Ray takes about a second to import
        import ray
    except ImportError as exc:
        raise DriverError("Ray is not installed: pip install 'ray>=2.9' (make test's venv "
                          f"has it) ({exc})") from None
    return ray


def start(address: str | None, workers: int | None, node_ip: str | None) -> Any:
    """ray.init for the embedded Ray (address None) or a cluster; returns the ray module."""
    ray = _ray()
    kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False,
                              "configure_logging": False, "ignore_reinit_error": True}
    try:
        if address is None:
            # "local", not None: with None, ray.init joins any Ray it finds running on this
            # machine (RAY_ADDRESS, /tmp/ray/ray_current_cluster, a live gcs_server) and then
            # refuses num_cpus; CI saw exactly that. The embedded Ray is always our own.
            ray.init(address="local", num_cpus=workers or os.cpu_count() or 1,
                     _node_ip_address=node_ip or NODE_IP,
                     object_store_memory=OBJECT_STORE_BYTES, **kwargs)
        else:
            if node_ip and not address.startswith("ray://"):
                kwargs["_node_ip_address"] = node_ip
            ray.init(address=address, **kwargs)
    except Exception as exc:   # Ray raises ConnectionError, RuntimeError, ValueError ...
        what = "start an embedded Ray" if address is None else f"reach the Ray cluster at {address}"
        raise DriverError(f"could not {what}: {type(exc).__name__}: {exc}") from None
    return ray


def run_all(ray: Any, runs: list[RunSpec], settings: dict[str, Any],
            on_row: Callable[[dict[str, Any]], None],
            on_progress: Callable[[Progress], None] | None = None) -> Progress:
    """Submit every run, hand each row to on_row as it comes (in completion order)."""
    task = ray.remote(num_cpus=1, max_retries=1, retry_exceptions=False)(fly_run)
    pending: dict[Any, RunSpec] = {task.remote(spec_doc(r), settings): r for r in runs}
    prog = Progress(total=len(runs))
    if on_progress:
        on_progress(prog)
    while pending:
        ready, _ = ray.wait(list(pending), num_returns=1, timeout=5.0)
        for ref in ready:
            spec = pending.pop(ref)
            try:
                row = ray.get(ref)
            except Exception as exc:        # the worker died, twice: a failed row, go on
                row = {"run_id": spec.run_id, "group": spec.group,
                       "scenario": spec.scenario_name, "base_case": spec.base_case,
                       "draw": spec.draw, "seed": spec.seed, "status": "rig_failure",
                       "reason": f"Ray task failed: {type(exc).__name__}: "
                                 f"{str(exc).splitlines()[0][:300] if str(exc) else ''}",
                       **{f"d.{k}": v for k, v in spec.dispersed.items()}}
            prog.done += 1
            prog.failed += row.get("status") != "passed"
            on_row(row)
        if on_progress:
            on_progress(prog)
    return prog


def stop(ray: Any) -> None:
    try:
        ray.shutdown()
    except Exception as exc:    # a shutdown that fails loses nothing: the table is written
        print(f"hil campaign: Ray shutdown: {exc}", file=sys.stderr)
