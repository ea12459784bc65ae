"""Real time, for a long time (issue 20 deliverable 5): the plant and the C controller in the
realtime lane over MAVLink for --duration seconds (`make bench-soak`: 600 s; `make bench`: a
60 s version), on this non-RT kernel with the machine otherwise idle.

    .venv/bin/python bench/bench_soak.py [--duration 600]

One `hil run` of scenarios/lco_case2.toml stretched to the duration (closed loop only), its
figures from summary.json's timing: the plant's tick lateness p50/p99/max (exact over every
tick) and its overruns (a tick begun a period late), the controller's deadline misses, skipped
ticks and wake-up error p50/p99/max (its own clock, from its stop line), the commands the plant
held or missed, the samples the controller found stale or late, and the sensor-to-command
latency, and beside them the hypervisor's steal time over the run (StealSampler: how often the
host took a CPU from this VM for 10 ms or a whole period). Budget (DESIGN section 6): zero
missed deadlines on either side. The machine's load
at the start is in results.md's header: a soak on a busy machine measures the machine.
Writes bench/results/soak.md and .json (bench/write_results.py).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import threading
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_loop import _run, _scenario
from write_results import machine_info, write_section

ROOT = Path(__file__).resolve().parents[1]


class StealSampler:
    """The hypervisor's steal time over the soak, per CPU, from /proc/stat (its 8th column:
    time this VM's vCPU was runnable and the host ran something else), read every `every_s`.
    /proc/stat counts in USER_HZ ticks (10 ms), so a stall shorter than that may show as none;
    a deadline miss needs a stall of about a period (12.5 ms) or more, which it does see."""

    def __init__(self, every_s: float = 0.05) -> None:
        self.every_s = every_s
        self.hz = os.sysconf("SC_CLK_TCK")
        self.windows: list[float] = []      # the largest CPU's steal (s) in each window
        self.total_s: dict[str, float] = {}
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, daemon=True)

    @staticmethod
    def _read() -> dict[str, int]:
        out: dict[str, int] = {}
        with open("/proc/stat") as fh:
            for line in fh:
                f = line.split()
                if f and f[0].startswith("cpu") and f[0] != "cpu" and len(f) > 8:
                    out[f[0]] = int(f[8])
        return out

    def _loop(self) -> None:
        first = last = self._read()
        while not self._stop.wait(self.every_s):
            now = self._read()
            self.windows.append(max((now[c] - last.get(c, now[c])) for c in now) / self.hz)
            last = now
        self.total_s = {c: (last[c] - first.get(c, last[c])) / self.hz for c in last}

    def __enter__(self) -> StealSampler:
        self._thread.start()
        return self

    def __exit__(self, *_exc: object) -> None:
        self._stop.set()
        self._thread.join()

    def summary(self) -> dict[str, Any]:
        w = self.windows
        return {"total_s": self.total_s, "windows": len(w), "every_s": self.every_s,
                "windows_over_10ms": sum(x >= 0.0099 for x in w),
                "windows_over_20ms": sum(x >= 0.0199 for x in w),
                "max_window_s": max(w, default=0.0)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=600.0)
    ap.add_argument("--results-dir", type=Path, default=ROOT / "bench" / "results")
    ns = ap.parse_args()
    with tempfile.TemporaryDirectory() as td, StealSampler() as steal:
        t = _run(_scenario(Path(td), ns.duration), Path(td) / "soak", "mavlink", "realtime")
    st = steal.summary()
    c = t.get("controller") or {}
    load = os.getloadavg()
    misses = []
    if c.get("deadline_misses") != 0 or t["plant_overruns"] != 0:
        misses.append(f"soak {ns.duration:g} s: controller deadline misses "
                      f"{c.get('deadline_misses')}, plant overruns {t['plant_overruns']}; "
                      "budget zero")
    rows = [
        ("plant tick lateness p50 / p99 / max (us)",
         f"{t['wake_err_us_p50']:.0f} / {t['wake_err_us_p99']:.0f} / {t['wake_err_us_max']:.0f}"),
        ("plant overruns (ticks begun a period late)", f"{t['plant_overruns']}"),
        ("controller wake-up error p50 / p99 / max (us)",
         f"{c.get('wake_err_us_p50')} / {c.get('wake_err_us_p99')} / {c.get('wake_err_us_max')}"),
        ("controller deadline misses, ticks skipped",
         f"{c.get('deadline_misses')}, {c.get('ticks_skipped')}"),
        ("controller step p50 / p99 / max (us)",
         f"{c.get('step_us_p50')} / {c.get('step_us_p99')} / {c.get('step_us_max')}"),
        ("sensor-to-command latency p50 / p99 / max (us)",
         f"{t['latency_us_p50']:.0f} / {t['latency_us_p99']:.0f} / {t['latency_us_max']:.0f}"),
        ("commands fresh / held (stale) / missing",
         f"{t['commands_fresh']} / {t['commands_stale']} / {t['commands_missing']}"),
        ("controller: samples stale, late (sensor timeouts), repeated",
         f"{c.get('stale')}, {c.get('sensor_timeouts')}, {c.get('repeated')}"),
        ("controller lost and back (plant's view)",
         f"{t['controller_returns']} return(s), longest silence {t['lost_samples_max']} "
         "samples"),
        ("the host's steal time over the run (s, per CPU; /proc/stat)",
         " / ".join(f"{v:.2f}" for _c, v in sorted(st["total_s"].items()))),
        (f"{st['every_s'] * 1e3:.0f} ms windows with steal on a CPU >= 10 ms / >= 20 ms "
         "(one / two USER_HZ ticks) / the largest (ms)",
         f"{st['windows_over_10ms']} / {st['windows_over_20ms']} / "
         f"{st['max_window_s'] * 1e3:.0f}"),
    ]
    md = "\n".join([
        f"scenarios/lco_case2.toml stretched to {ns.duration:g} s of plant time, realtime, "
        f"over MAVLink, closed loop only; one run (load average at its end "
        f"{load[0]:.2f} / {load[1]:.2f} / {load[2]:.2f}). Budget: zero missed deadlines "
        "(DESIGN section 6).", "",
        "| figure | value |", "|---|---|",
        *(f"| {k} | {v} |" for k, v in rows)])
    # the 10-minute soak (make bench-soak) and make bench's short one are two sections: one
    # does not overwrite the other's figures
    write_section("soak" if ns.duration >= 600 else "soak_short",
                  f"Real time for {ns.duration:g} s: deadlines and wake-ups", md,
                  {"duration_s": ns.duration, "timing": t, "load_avg_end": load, "steal": st,
                   "machine": machine_info(("plant_server/", "firmware_c/", "hil/"))},
                  misses, ns.results_dir)
    print(md)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
