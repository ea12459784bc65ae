"""`hil run --pin-loop`: in lockstep, the plant and the controller on one CPU, the rig on the
others.

Why: in lockstep the plant and the controller never run at once (the plant sends sample k
and waits for the command that echoes it), so one CPU carries both at no cost, and every
hand-over stays on it: no wake-up across CPUs (an inter-processor interrupt, and in a VM an
exit to the hypervisor) and no cache migration. The rig's process (the telemetry recorder
and Zenoh's threads) is the only work that runs beside the loop, and gets the other CPUs.
Measured on the 2-core VM, 6 interleaved rounds of the 10 s LCO case over MAVLink: real-time
factor median 30.0x unpinned, 36.7x pinned; sensor-to-command latency p99 656 us and 227 us
(bench/results.md's loop section measures both).

Not the default: two pinned runs at once (pytest's workers, a campaign's) would share the
first CPU and leave the others idle.

The plant moves its own helper threads (Zenoh's) to the rig's CPUs once its sessions are
open (PlantConfig.helper_cpus): only its loop stays on the loop's CPU. The realtime lane is
never pinned (it measures the host's scheduling as it is).
"""

from __future__ import annotations

import os

from plant_server.affinity import pin_task, pin_threads


def split(cpus: set[int]) -> tuple[set[int], set[int]] | None:
    """(the loop's CPU, the rig's CPUs) of an affinity set, or None with fewer than two."""
    if len(cpus) < 2:
        return None
    first = min(cpus)
    return {first}, cpus - {first}


class LoopPinning:
    """The pinning of one lockstep flight; restores this process's threads at the end."""

    def __init__(self) -> None:
        self._saved = os.sched_getaffinity(0)
        parts = split(self._saved)
        self.active = parts is not None
        self.loop_cpus, self.rig_cpus = parts if parts is not None else (set(), set())
        if self.active:
            pin_threads(self.rig_cpus)

    def pin_loop_process(self, pid: int) -> None:
        if self.active:
            pin_task(pid, self.loop_cpus)

    def restore(self) -> None:
        if self.active:
            pin_threads(self._saved)
            self.active = False
