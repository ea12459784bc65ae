"""CPU affinity of a process's threads (hil run --pin-loop: hil/cpu_pinning.py).

os.sched_setaffinity(0, ...) moves the calling thread only; a process's other threads (Zenoh's,
a recorder's) are tasks of their own under /proc/self/task."""

from __future__ import annotations

import os
import threading
from pathlib import Path


def pin_task(tid: int, cpus: set[int]) -> bool:
    """Pin one process or thread; False if the kernel refused (it may have just ended)."""
    try:
        os.sched_setaffinity(tid, cpus)
        return True
    except OSError:
        return False


def _other_tasks(all_threads: bool) -> list[int]:
    me = threading.get_native_id()
    return [int(t.name) for t in Path("/proc/self/task").iterdir()
            if all_threads or int(t.name) != me]


def pin_threads(cpus: set[int], *, but_this_one: bool = False) -> None:
    """Every thread of this process (or every one but the calling thread) onto `cpus`."""
    for tid in _other_tasks(not but_this_one):
        pin_task(tid, cpus)


def other_threads_cpus() -> list[int]:
    """The CPUs this process's threads other than the calling one may run on (their union)."""
    cpus: set[int] = set()
    for tid in _other_tasks(False):
        try:
            cpus |= os.sched_getaffinity(tid)
        except OSError:
            pass
    return sorted(cpus)
