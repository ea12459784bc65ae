"""Scheduling of the plant's loop: real-time class and locked memory (realtime mode), and the
CPU latency hold (both modes).

The plant keeps its own 80 Hz clock in realtime mode. On a non-RT kernel under the default
scheduler its loop thread shares the CPUs fairly with everything else the rig runs (the
recorder's thread, Zenoh's, a report being written): a wake-up from `time.sleep` or from the
command socket's poll waits behind them. The controller (ase_rac) has asked for SCHED_FIFO and
locked memory since it was written (firmware_c/port/linux/rt_loop.c); `enter_realtime` does
the same for the plant's loop thread, so both ends of the loop are scheduled the same way.

- Only the calling thread is moved (Linux applies sched_setscheduler(0, ...) to the calling
  thread): Zenoh's threads stay SCHED_OTHER, so a burst of telemetry cannot hold a CPU.
- SCHED_RESET_ON_FORK: a child process does not inherit the class.
- mlockall(MCL_CURRENT | MCL_FUTURE): the loop's pages, and what the run allocates later (its
  growing lists), are resident, so no tick waits on a page fault.
- The kernel's RT throttling (sched_rt_runtime_us) still bounds a runaway FIFO thread; the loop
  sleeps every period, so it never comes near it.

`hold_cpu_latency`, in both modes: /dev/cpu_dma_latency held at 0 (the kernel's PM QoS, as
cyclictest does by default). While a flight runs, an idle CPU polls instead of halting, so a
wake-up (the command's arrival, the next tick, the other process's turn in lockstep) does not
first pay the exit from an idle state. On this shared VM (cpuidle haltpoll, halt polling off)
that exit is most of an exchange's cost: the bench's bare UDP echo between two processes at
80 Hz measured p99 254-337 us held against 1.3-3.0 ms not, and lockstep over MAVLink ran
30-33x against 20-25x real time (not pinned; 40-63x against 36-40x pinned). The hold is the
process's file descriptor: it ends with the process, however the process ends. The price is
idle CPUs that spin while a flight runs.

Where the kernel refuses (not root, no CAP_SYS_NICE, RLIMIT_RTPRIO 0, a container without the
device), the loop goes on as it was, and says why in one line and in summary.json
(`timing.plant_rt`, `timing.plant_cpu_latency`). ASE_HIL_PLANT_RT=off forces the default
scheduler, ASE_HIL_CPU_LATENCY=off leaves the CPU latency alone (bench/bench_loop.py's A/B).
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import struct

ENV_PLANT_RT = "ASE_HIL_PLANT_RT"
ENV_CPU_LATENCY = "ASE_HIL_CPU_LATENCY"
_MCL_CURRENT = 1
_MCL_FUTURE = 2


def _mlockall() -> str | None:
    """None if memory is locked, else why not."""
    name = ctypes.util.find_library("c") or "libc.so.6"
    try:
        libc = ctypes.CDLL(name, use_errno=True)
    except OSError as exc:
        return f"mlockall: {exc}"
    if libc.mlockall(_MCL_CURRENT | _MCL_FUTURE) != 0:
        return f"mlockall: {os.strerror(ctypes.get_errno())}"
    return None


_latency_hold: list[int] = []      # the open /dev/cpu_dma_latency (one per process)


def hold_cpu_latency() -> str | None:
    """Hold the PM QoS CPU latency request at 0 us for the rest of the process: None if held,
    else why not. ASE_HIL_CPU_LATENCY=off: not asked (the A/B of bench/bench_loop.py)."""
    if _latency_hold:
        return None
    if os.environ.get(ENV_CPU_LATENCY, "").lower() == "off":
        return f"{ENV_CPU_LATENCY}=off"
    try:
        fd = os.open("/dev/cpu_dma_latency", os.O_WRONLY | os.O_CLOEXEC)
    except OSError as exc:
        return f"/dev/cpu_dma_latency: {exc.strerror}"
    try:
        os.write(fd, struct.pack("=i", 0))
    except OSError as exc:
        os.close(fd)
        return f"/dev/cpu_dma_latency: {exc.strerror}"
    _latency_hold.append(fd)
    return None


def enter_realtime(priority: int) -> tuple[str, str | None]:
    """Move the calling thread to SCHED_FIFO `priority` and lock memory, each where permitted.

    Returns what was done, for the run's summary ("SCHED_FIFO <p>, mlockall"; "off: <why>"
    when the class was refused, mlockall still asked for), and a warning naming what the
    kernel refused, or None. priority 0 or ASE_HIL_PLANT_RT=off: nothing is asked, and no
    warning."""
    if priority <= 0:
        return "off: not asked (rt_priority 0)", None
    if os.environ.get(ENV_PLANT_RT, "").lower() == "off":
        return f"off: {ENV_PLANT_RT}=off", None
    done: list[str] = []
    why: list[str] = []
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO | os.SCHED_RESET_ON_FORK,
                              os.sched_param(priority))
        done.append(f"SCHED_FIFO {priority}")
    except (OSError, AttributeError) as exc:
        why.append(f"SCHED_FIFO priority {priority}: {exc}")
    refused = _mlockall()
    if refused is None:
        done.append("mlockall")
    else:
        why.append(refused)
    text = ", ".join(done) + ("; " if done and why else "") + "; ".join(why)
    if not (done and done[0].startswith("SCHED_FIFO")):
        text = f"off: {text}"
    return text, (None if not why else "; ".join(why))
