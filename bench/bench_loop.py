"""The loop (issue 20 deliverable 3): lockstep real-time factor and sensor-to-command latency
of a 10 s LCO case over MAVLink (and over vcan where the host has it), the realtime lane's
latency and wake-up figures, and where a sample's time goes.

    .venv/bin/python bench/bench_loop.py [--repeats 5] [--duration 10] [--realtime-repeats 2]

Each run is `hil run` of scenarios/lco_case2.toml stretched to --duration seconds, closed loop
only (--no-reference), its figures read from summary.json's timing (the plant measures the
real-time factor over its loop and the latency from a sensor frame's send to the command that
echoes it; the controller's step time and wake-up error come from its own stop line). min /
median / max over the repeats. Each lockstep repeat flies twice, with `--pin-loop` (the plant
and the controller on one CPU, the rig on the others: hil/cpu_pinning.py) and without, one
after the other; the budget is judged on the pinned loop, a run alone on the machine. The
breakdown: the pinned run at the median by the C calls' own clocks (the plant's exchange and
kernel time their parts: plant_server/plant_exchange.py), the plant's Python the rest of its
wall time; then one more lockstep run (pinned) with the plant under cProfile
(ASE_HIL_PLANT_PROFILE, plant_server/server.py) for the Python side's split, as fractions of
the loop (a profiled run is slower; its split, not its total, is the figure). The can lane
is budgeted only where vcan is native; on a host without it
(this one) one can lockstep run goes through the VM lane (`hil run --link can` re-executes in
a virtme-ng guest under TCG, where Python runs about 30x slower): reported, not budgeted
(`--no-vm` skips it).

Beside each realtime run, the machine's floor for the same exchange: a UDP round trip between
two processes at 80 Hz (a 40-byte datagram sent on an absolute-time tick, echoed by a second
process, the first waiting in select), nothing else in it (`udp_echo_floor`). What the loop's
latency adds to it is the rig's; what the floor itself shows is the host's (a shared VM's
wake-ups are 0.2 ms and their p99 0.3-9 ms run to run).

Beside each lockstep pair, the ceiling the Python path's link sets (`python_link_floor`):
the plant's own Python link code (MavPlantLink, GroundStation) exchanging with a real ase_rac
on one CPU, as the loop did before the exchange went to C (plant_exchange.py; it still does
with ASE_HIL_PLANT_EXCHANGE=off), with no dynamics, telemetry or timeline: what a loop can
reach while its link is Python's, however fast the rest of the plant gets.

Budgets (DESIGN section 6 and issue 20): lockstep at least 100x real time; realtime p99
latency at most 1 ms. Writes bench/results/loop.md and .json (bench/write_results.py).
"""

from __future__ import annotations

import argparse
import json
import os
import pstats
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
from write_results import machine_info, write_section

ROOT = Path(__file__).resolve().parents[1]
HIL = [sys.executable, "-m", "hil.cli"]
SCENARIO = ROOT / "scenarios" / "lco_case2.toml"
LOCKSTEP_RTF_MIN = 100.0
REALTIME_P99_US_MAX = 1000.0

# The Python side of a lockstep sample under cProfile, by the loop's callees (they do not
# nest in each other but where cum_outer counts a part once); the C calls' own time is
# their caller's self time (ctypes calls are not profiled apart).
TELEMETRY_PARTS = (("server.py", "_publish"), ("telemetry.py", "event"))   # flush inside them
C_CALL_PARTS = (("plant_exchange.py", "block"), ("plant_exchange.py", "sample"),
                ("plant_kernel.py", "sample"), ("plant_kernel.py", "sense"))
ABSORB_PARTS = (("plant_exchange.py", "_decoded"), ("server.py", "_take_exchanged"),
                ("server.py", "_absorb_gcs"), ("server.py", "_absorb_status"),
                ("server.py", "_param_events"))


def udp_echo_floor(duration_s: float, period_s: float = 0.0125) -> dict[str, float]:
    """Round-trip times (us: p50, p99, max) of a datagram echoed by another process, sent
    every period_s on an absolute-time tick for duration_s: the host's floor under the
    realtime loop's latency (no codec, no controller, no plant). Scheduled as the loop is:
    the sender as the plant (SCHED_FIFO 48, holding the CPU latency at 0), the echo as the
    controller (49), each with memory locked, where permitted (plant_server/realtime.py;
    ASE_HIL_PLANT_RT=off and ASE_HIL_CPU_LATENCY=off take each away, as from the plant)."""
    import select
    import socket
    import time

    from plant_server.realtime import enter_realtime, hold_cpu_latency

    a = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    b = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    a.bind(("127.0.0.1", 0))
    b.bind(("127.0.0.1", 0))
    echo = os.fork()
    if echo == 0:                           # the echo: its own process, as the controller
        try:
            enter_realtime(49)
            while True:
                data, addr = b.recvfrom(64)
                if data == b"stop":
                    break
                b.sendto(data, addr)
        finally:
            os._exit(0)
    rfd, wfd = os.pipe()
    sender = os.fork()
    if sender == 0:                         # the sender: its own process, as the plant
        try:
            enter_realtime(48)
            hold_cpu_latency()
            rtt: list[float] = []
            t0 = time.monotonic()
            for k in range(max(1, round(duration_s / period_s))):
                delay = t0 + k * period_s - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
                sent = time.monotonic_ns()
                a.sendto(bytes(40), b.getsockname())
                if select.select([a], [], [], 1.0)[0]:
                    a.recvfrom(64)
                    rtt.append((time.monotonic_ns() - sent) / 1e3)
            with os.fdopen(wfd, "w") as fh:
                json.dump(rtt, fh)
        finally:
            os._exit(0)
    os.close(wfd)
    try:
        with os.fdopen(rfd) as fh:
            text = fh.read()
    finally:
        os.waitpid(sender, 0)
        a.sendto(b"stop", b.getsockname())
        os.waitpid(echo, 0)
        a.close()
        b.close()
    rtt = json.loads(text) if text else []
    if not rtt:
        raise RuntimeError("udp_echo_floor: the sender measured nothing")
    rtt.sort()
    return {"p50": statistics.median(rtt), "p99": rtt[min(len(rtt) - 1, int(0.99 * len(rtt)))],
            "max": rtt[-1], "n": float(len(rtt))}


def python_link_floor(duration_s: float) -> dict[str, float]:
    """`_python_link_floor` in a child process holding the CPU latency at 0, as the plant
    does (plant_server/realtime.py: the hold lasts as long as its process)."""
    from plant_server.realtime import hold_cpu_latency

    rfd, wfd = os.pipe()
    child = os.fork()
    if child == 0:
        try:
            os.close(rfd)
            hold_cpu_latency()
            out: dict[str, Any] = {}
            try:
                out = _python_link_floor(duration_s)
            except Exception as exc:        # reported by the parent
                out = {"error": f"{type(exc).__name__}: {exc}"}
            with os.fdopen(wfd, "w") as fh:
                json.dump(out, fh)
        finally:
            os._exit(0)
    os.close(wfd)
    with os.fdopen(rfd) as fh:
        text = fh.read()
    os.waitpid(child, 0)
    got = json.loads(text) if text else {"error": "the child wrote nothing"}
    if "error" in got:
        raise RuntimeError(f"python_link_floor: {got['error']}")
    return got


def _python_link_floor(duration_s: float) -> dict[str, float]:
    """The lockstep exchange with nothing else in it: the plant's own link code in Python
    (MavPlantLink, GroundStation: a sensor frame sent, the command echoing it and the
    controller's status on both links waited for, as the plant's loop does), against the real
    C controller (ase_rac, lockstep over MAVLink, engaged), both on one CPU as `hil run
    --pin-loop` places them; no plant dynamics, no telemetry, no timeline. Its real-time
    factor bounds the lockstep loop's from above for as long as the link is done in Python:
    what the loop flies below it is the plant's own work."""
    import subprocess
    import time

    from ase_wire.ground_station import GroundStation
    from ase_wire.mavlink_codec import free_udp_port
    from ase_wire.plant_link import MavPlantLink
    from ase_wire.signing import LINK_ID_PLANT, load_key, new_key_file
    from hil.controller_process import engage_controller
    from hil.cpu_pinning import split
    from hil.run import CONTROLLER_BIN

    saved = os.sched_getaffinity(0)
    parts = split(saved)
    with tempfile.TemporaryDirectory() as td:
        key_path = new_key_file(Path(td) / "mav_key.hex")
        key = load_key(key_path)
        ctrl_port, plant_port, gcs_port = free_udp_port(), free_udp_port(), free_udp_port()
        if parts is not None:
            os.sched_setaffinity(0, parts[0])          # the loop's CPU: ase_rac inherits it
        ctrl = subprocess.Popen(
            [str(CONTROLLER_BIN), "--case", "lco_case2", "--link", "mavlink", "--mode",
             "lockstep", "--mav-bind", f"127.0.0.1:{ctrl_port}", "--gcs-peer",
             f"127.0.0.1:{gcs_port}", "--plant-peer", f"127.0.0.1:{plant_port}",
             "--idle-timeout-s", "0", "--mav-key", str(key_path)],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        link = gcs = None
        try:
            engage_controller(gcs_port, ctrl_port, True, 10.0, key=key)
            link = MavPlantLink(("127.0.0.1", plant_port), ("127.0.0.1", ctrl_port))
            gcs = GroundStation(gcs_port, ctrl_port, key=key, link_id=LINK_ID_PLANT)
            y = {"tip_accel_le": 0.0, "tip_accel_te": 0.0, "fus_roll": 0.0, "fus_yaw": 0.0}
            n = max(1, round(duration_s * 80.0))
            t0 = time.perf_counter()
            for k in range(n):
                y["tip_accel_le"] = 0.5 if k % 2 else -0.5     # a signal, not a constant
                link.send_sensors(k, y)
                got = False
                while not got:
                    cmds, _ = link.poll(2.0)
                    if not cmds and not got:
                        raise RuntimeError(f"python_link_floor: no command for sample {k}")
                    got = any(c.echo == k for c in cmds)
                link.poll(0.0)
                gcs.wait_status(k, 0.05)
            wall = time.perf_counter() - t0
        finally:
            ctrl.terminate()
            ctrl.wait(10.0)
            for ep in (link, gcs):
                if ep is not None:
                    ep.close()
            os.sched_setaffinity(0, saved)
    return {"real_time_factor": n / 80.0 / wall, "us_per_sample": wall / n * 1e6}


def _scenario(tmp: Path, duration_s: float) -> Path:
    text = SCENARIO.read_text().replace("duration_s = 8.0", f"duration_s = {duration_s:g}")
    p = tmp / "lco_case2_bench.toml"
    p.write_text(text)
    return p


def _run(scn: Path, out: Path, link: str, mode: str,
         env: dict[str, str] | None = None, pin: bool = False) -> dict[str, Any]:
    cmd = [*HIL, "run", str(scn), "--link", link, "--mode", mode, "--no-reference",
           "--out", str(out), "--force", *(["--pin-loop"] if pin else [])]
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=False,
                       env={**os.environ, **(env or {})})
    if p.returncode not in (0, 1):
        raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stderr[-3000:]}")
    return json.loads((out / "summary.json").read_text())["timing"]


def _stats(values: list[float]) -> tuple[float, float, float]:
    return min(values), statistics.median(values), max(values)


def breakdown(prof: Path) -> tuple[dict[str, float], float]:
    """Fractions of the plant loop's time under cProfile (the profile holds the loop only:
    plant_server.server runs PlantServer.run under cProfile) by what its Python does, and
    the loop's total (s)."""
    raw: dict[tuple[str, int, str], tuple[Any, ...]] = pstats.Stats(str(prof)).stats  # type: ignore[attr-defined]

    def match(key: tuple[str, int, str], parts: tuple[tuple[str, str], ...]) -> bool:
        return any(key[0].endswith(suffix) and key[2] == name for suffix, name in parts)

    def cum_outer(parts: tuple[tuple[str, str], ...]) -> float:
        """Cumulative time of the parts' calls from outside the parts (flush inside
        _publish: counted once)."""
        return sum(ct for key, v in raw.items() if match(key, parts)
                   for caller, (_nc, _cc, _tt, ct) in v[4].items() if not match(caller, parts))

    def self_time(parts: tuple[tuple[str, str], ...]) -> float:
        return sum(v[2] for key, v in raw.items() if match(key, parts))

    loop = sum(v[3] for key, v in raw.items() if match(key, (("server.py", "run"),)))
    split = {
        "the C calls (block, exchange, kernel: their own time)": self_time(C_CALL_PARTS),
        "telemetry (the payloads, JSON, HMAC tag, Zenoh put)": cum_outer(TELEMETRY_PARTS),
        "absorbing what came (statuses, ground station, counters)": cum_outer(ABSORB_PARTS),
    }
    split["the rest of the loop (timeline, faults, bookkeeping)"] = loop - sum(split.values())
    return {k: v / loop for k, v in split.items()}, loop


def c_split(run: dict[str, Any], samples: int) -> dict[str, float]:
    """Where one unprofiled lockstep run's samples went, in us per sample: the C calls' own
    clocks (plant_exchange.Exchange.time_ns: CLOCK_MONOTONIC around each part), the rest the
    plant's Python (its wall time less those)."""
    t = run.get("plant_exchange_time_ns") or {}
    if not t or samples <= 0:
        return {}
    ctrl = (run.get("controller") or {}).get("step_us_p50")
    per = {
        "sensors and step, in C (the kernel, in blocks)":
            (t["block_sense"] + t["block_step"]) / 1e3 / samples,
        "sensor frame encode, in C": t["encode"] / 1e3 / samples,
        "send to command: the controller's turn (its step p50 "
        + (f"{ctrl:.1f}" if ctrl is not None else "?") + " us), system calls, hand-overs":
            t["controller"] / 1e3 / samples,
        "after the command: drain, the ground station's status, in C":
            t["receive"] / 1e3 / samples,
    }
    per["the plant's Python (absorbing, telemetry, bookkeeping, C call overheads)"] = \
        run["wall_time_s"] * 1e6 / samples - sum(per.values())
    return per


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--realtime-repeats", type=int, default=3)
    ap.add_argument("--duration", type=float, default=10.0)
    ap.add_argument("--results-dir", type=Path, default=ROOT / "bench" / "results")
    ap.add_argument("--no-vm", action="store_true",
                    help="no can run through the VM lane where the host has no vcan")
    ns = ap.parse_args()
    from hil.vmlane import host_has_vcan

    links = ["mavlink", *(["can"] if host_has_vcan() else [])]
    data: dict[str, Any] = {"duration_s": ns.duration, "repeats": ns.repeats,
                            "machine": machine_info(("hil/", "plant_server/", "ase_wire/",
                                                     "firmware_c/"))}
    misses: list[str] = []
    rows: list[str] = []
    with tempfile.TemporaryDirectory() as td:
        tmp = Path(td)
        scn = _scenario(tmp, ns.duration)
        for link in links:
            # pinned (hil run --pin-loop: the plant and the controller on one CPU, the rig
            # on the other) and not, interleaved so that both see the same machine; the
            # budget (a run alone on an idle machine) is judged on the pinned loop
            flown: dict[bool, list[dict[str, Any]]] = {True: [], False: []}
            link_floor: list[dict[str, float]] = []
            for i in range(ns.repeats):
                for pin in (True, False):
                    flown[pin].append(_run(scn, tmp / f"{link}-{pin}-{i}", link, "lockstep",
                                           pin=pin))
                if link == "mavlink":           # beside each pair, on the same machine
                    link_floor.append(python_link_floor(ns.duration))
            for pin in (True, False):
                runs = flown[pin]
                rtf = _stats([r["real_time_factor"] for r in runs])
                p50 = _stats([r["latency_us_p50"] for r in runs])
                p99 = _stats([r["latency_us_p99"] for r in runs])
                mx = _stats([r["latency_us_max"] for r in runs])
                step = _stats([r["controller"]["step_us_p50"] for r in runs
                               if r.get("controller")])
                data[f"lockstep_{link}{'_pinned' if pin else ''}"] = runs
                label = f"lockstep, {link}, " + ("--pin-loop" if pin else "not pinned")
                rows.append(f"| {label} | {rtf[0]:.1f} / {rtf[1]:.1f} / {rtf[2]:.1f} | "
                            f"{p50[1]:.0f} | {p99[1]:.0f} | {mx[1]:.0f} | {step[1]:.1f} | "
                            + (f">= {LOCKSTEP_RTF_MIN:g}x |" if pin else "|"))
                if pin and rtf[1] < LOCKSTEP_RTF_MIN:
                    misses.append(f"lockstep over {link} (--pin-loop): {rtf[1]:.1f}x real "
                                  f"time (median), budget >= {LOCKSTEP_RTF_MIN:g}x")
            if link_floor:
                data["python_link_floor"] = link_floor
                lf = _stats([f["real_time_factor"] for f in link_floor])
                rows.append(f"| floor: the plant's link alone, in Python, against ase_rac "
                            f"(one CPU) | {lf[0]:.1f} / {lf[1]:.1f} / {lf[2]:.1f} | | | | | "
                            "the Python path's ceiling |")
            loops = {r.get("plant_loop") for r in flown[True] + flown[False]}
            data[f"plant_loop_{link}"] = sorted(str(x) for x in loops)
            if link == "mavlink":
                # the pinned run at the median real-time factor, by its own clocks
                mid = sorted(flown[True], key=lambda r: r["real_time_factor"])[
                    len(flown[True]) // 2]
                n_samples = round(ns.duration / 0.0125)
                data["c_split_us"] = c_split(mid, n_samples)
                data["c_split_run"] = {k: mid.get(k) for k in (
                    "real_time_factor", "plant_exchange", "plant_exchanges_c",
                    "plant_samples_in_blocks", "plant_exchange_waits")}
        vm_note = ""
        if "can" not in links and not ns.no_vm:
            try:
                vm = _run(scn, tmp / "can-vm", "can", "lockstep")
            except RuntimeError as exc:       # no VM tools, no kernel: say so, go on
                vm_note = f" The can lane through the VM did not run: {str(exc)[-300:]}"
            else:
                data["lockstep_can_vm"] = vm
                rows.append(f"| lockstep, can, in the VM lane (TCG: not budgeted) | "
                            f"{vm['real_time_factor']:.2f} | {vm['latency_us_p50']:.0f} | "
                            f"{vm['latency_us_p99']:.0f} | {vm['latency_us_max']:.0f} | "
                            f"{(vm.get('controller') or {}).get('step_us_p50', float('nan')):.1f}"
                            " | |")
        rt: list[dict[str, Any]] = []
        floor: list[dict[str, float]] = []
        for i in range(ns.realtime_repeats):    # interleaved: both see the same machine
            rt.append(_run(scn, tmp / f"rt-{i}", "mavlink", "realtime"))
            floor.append(udp_echo_floor(ns.duration))
        data["realtime_mavlink"] = rt
        data["udp_echo_floor"] = floor
        if rt:
            p50 = _stats([r["latency_us_p50"] for r in rt])
            p99 = _stats([r["latency_us_p99"] for r in rt])
            mx = _stats([r["latency_us_max"] for r in rt])
            rows.append(f"| realtime, mavlink | 1.0 | {p50[1]:.0f} | {p99[0]:.0f} / {p99[1]:.0f}"
                        f" / {p99[2]:.0f} | {mx[1]:.0f} | "
                        f"{statistics.median(r['controller']['step_us_p50'] for r in rt):.1f} |"
                        f" p99 <= {REALTIME_P99_US_MAX:g} us |")
            f50 = _stats([f["p50"] for f in floor])
            f99 = _stats([f["p99"] for f in floor])
            fmx = _stats([f["max"] for f in floor])
            rows.append(f"| floor: UDP echo between two processes at 80 Hz | | {f50[1]:.0f} | "
                        f"{f99[0]:.0f} / {f99[1]:.0f} / {f99[2]:.0f} | {fmx[1]:.0f} | | |")
            if p99[1] > REALTIME_P99_US_MAX:
                misses.append(f"realtime over mavlink: latency p99 {p99[1]:.0f} us (median), "
                              f"budget <= {REALTIME_P99_US_MAX:g} us (the host's UDP echo "
                              f"floor beside it: p99 {f99[1]:.0f} us)")
            wake = [(r["wake_err_us_p99"], r["wake_err_us_max"], r["plant_overruns"],
                     (r.get("controller") or {}).get("deadline_misses")) for r in rt]
        prof = tmp / "plant.prof"
        _run(scn, tmp / "profiled", "mavlink", "lockstep", {"ASE_HIL_PLANT_PROFILE": str(prof)},
             pin=True)
        split, loop_s = breakdown(prof)
    data["breakdown"] = split
    md = [
        f"scenarios/lco_case2.toml stretched to {ns.duration:g} s, closed loop only, "
        f"{ns.repeats} lockstep repeat(s) per link and {ns.realtime_repeats} realtime; "
        "min / median / max where three figures stand, else the median. Latency: a sensor "
        "frame's send to the command echoing it (us, the plant's clock); step: the "
        "controller's own step time p50 (us, its stop line). The plant's sub-step loop: "
        + ", ".join(data.get("plant_loop_mavlink", [])) + " (plant_server/plant_kernel.py)."
        + ("" if "can" in links else " This kernel has no vcan: the can lane's row, where "
           "there is one, is a run inside the VM lane (virtme-ng, TCG, Python about 30x "
           "slower), a figure of that emulator and not of the rig; not budgeted.") + vm_note,
        "",
        "| run | real-time factor | latency p50 | p99 | max | step p50 | budget |",
        "|---|---|---|---|---|---|---|",
        *rows,
    ]
    if rt:
        md += ["", "Realtime wake-ups (plant tick lateness p99 / max us, plant overruns, "
               "controller deadline misses), per run: " + "; ".join(
                   f"{a:.0f} / {b:.0f}, {c}, {d}" for a, b, c, d in wake) + ". The plant's "
               "loop thread in realtime (plant_server/realtime.py; the controller asks for "
               "SCHED_FIFO 49 and mlockall itself): "
               + "; ".join(sorted({str(r.get("plant_rt")) for r in rt}))
               + "; the CPU latency (PM QoS) while the plant runs, in both modes: "
               + "; ".join(sorted({str(r.get("plant_cpu_latency"))
                                   for r in rt + data.get("lockstep_mavlink", [])})) + "."]
    cs = data.get("c_split_us") or {}
    if cs:
        run = data["c_split_run"]
        md += ["", "Where a lockstep sample's time goes (the pinned run at the median, "
               f"{run['real_time_factor']:.1f}x: the C calls' own clocks, us per sample; "
               f"{run['plant_samples_in_blocks']} of {round(ns.duration / 0.0125)} samples "
               "flown in blocks of quiet samples, plant_server/plant_exchange.py; "
               f"{run['plant_exchange_waits']} waits for the controller):", "",
               "| what | us per sample |", "|---|---|",
               *(f"| {k} | {v:.1f} |" for k, v in cs.items()),
               f"| the whole sample | {sum(cs.values()):.1f} |"]
    md += ["", f"The plant's Python under cProfile (one more pinned run, its loop "
           f"{loop_s:.2f} s; its own cost inflates the Python parts, so the shares, not the "
           "total, are the figure):", "", "| what | share of the loop |", "|---|---|",
           *(f"| {k} | {v * 100:.0f} % |" for k, v in sorted(split.items(),
                                                            key=lambda kv: -kv[1])),
           "", "The plant is one Python process beside the controller on one CPU; the "
           "controller's turn is its step, its sockets and the scheduler's hand-overs."]
    text = "\n".join(md)
    write_section("loop", "The loop: lockstep speed, latency, and where a sample's time goes",
                  text, data, misses, ns.results_dir)
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
