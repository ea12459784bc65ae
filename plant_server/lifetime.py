"""The plant ends with the runner that started it (PlantConfig.parent_pid).

`hil run` owns the flight: its recorder takes the telemetry and it writes the run's files. If
it is killed (SIGKILL by a campaign's timeout, a kill -9, a crashed terminal), nothing would
end the plant: a lockstep plant loses its controller (which ends with the runner too,
ase_rac --exit-with-parent) and stops after a grace, but a realtime plant rides out a silent
controller for `realtime_lost_end_s` and then flies on to the scenario's end, a CPU held at
SCHED_FIFO and the PM QoS hold all the while, publishing into the void.

`exit_with_parent` asks the kernel for SIGTERM when the parent ends (prctl
PR_SET_PDEATHSIG, as ase_rac does; the signal comes when the thread that forked the plant
ends, and hil run waits for the plant on that thread) and stops at once if the parent has
already gone (the plant is someone else's child then). `stop_on_sigterm` makes SIGTERM a
clean stop: SystemExit in the loop, so that the server's close() runs (the link, the ground
station, the telemetry session) before the process exits with 128 + SIGTERM.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import signal
from types import FrameType

PR_SET_PDEATHSIG = 1
EXIT_SIGTERM = 128 + signal.SIGTERM


class ParentGoneError(RuntimeError):
    """The runner ended before the plant could ask to end with it."""


def exit_with_parent(parent_pid: int) -> str | None:
    """SIGTERM to this process when `parent_pid` (its parent) ends; None, or why the kernel
    refused. Raises ParentGoneError if the parent is no longer this process's parent."""
    name = ctypes.util.find_library("c") or "libc.so.6"
    try:
        libc = ctypes.CDLL(name, use_errno=True)
    except OSError as exc:
        return f"prctl: {exc}"
    if libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGTERM), 0, 0, 0) != 0:
        return f"prctl(PR_SET_PDEATHSIG): {os.strerror(ctypes.get_errno())}"
    if os.getppid() != parent_pid:        # checked after the request: no window between
        raise ParentGoneError(f"the runner (pid {parent_pid}) has already ended")
    return None


def _raise_exit(signum: int, _frame: FrameType | None) -> None:
    raise SystemExit(128 + signum)


def stop_on_sigterm() -> None:
    """SIGTERM raises SystemExit(143) in the main thread (a clean stop: finally blocks run)."""
    signal.signal(signal.SIGTERM, _raise_exit)
