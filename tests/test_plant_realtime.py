"""The plant's scheduling (plant_server/realtime.py): what it asks the kernel for, what it
reports, and that the CPU latency hold ends with the process."""

from __future__ import annotations

import ast
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
QOS = Path("/dev/cpu_dma_latency")
ROOT_WITH_QOS = pytest.mark.skipif(
    os.geteuid() != 0 or not QOS.exists(),
    reason="needs root and the PM QoS device (CI and this rig have both)")


def _child(code: str, **env: str) -> tuple:
    """Run `code` in a fresh interpreter (the scheduling class, the locks and the hold are
    the process's: they must not leak into pytest's); it prints a Python literal."""
    res = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                         text=True, timeout=60, env={**os.environ, **env})
    assert res.returncode == 0, res.stderr[-2000:]
    return ast.literal_eval(res.stdout.strip())


RT = """
import os
from plant_server import realtime
text, warn = realtime.enter_realtime({prio})
print(repr((text, warn, os.sched_getscheduler(0) & 0xff)))
"""

HOLD = """
import os, struct
from plant_server import realtime
why = realtime.hold_cpu_latency()
again = realtime.hold_cpu_latency()          # once per process: a second call holds nothing new
def target(n):
    try:
        return os.readlink("/proc/self/fd/" + n)
    except OSError:                          # listdir's own descriptor, closed by now
        return None
held = sum(target(n) == "/dev/cpu_dma_latency" for n in os.listdir("/proc/self/fd"))
try:
    fd = os.open("/dev/cpu_dma_latency", os.O_RDONLY)
    qos = struct.unpack("=i", os.read(fd, 4))[0]
    os.close(fd)
except OSError:
    qos = None                               # not root, or no PM QoS device
print(repr((why, again, held, qos)))
"""


@pytest.mark.skipif(os.geteuid() != 0, reason="SCHED_FIFO needs root or CAP_SYS_NICE")
def test_realtime_asks_for_fifo_and_locked_memory_and_says_so() -> None:
    text, warn, policy = _child(RT.format(prio=48))
    assert text == "SCHED_FIFO 48, mlockall" and warn is None
    assert policy == os.SCHED_FIFO


def test_a_refused_class_is_reported_with_why_and_mlockall_still_asked() -> None:
    # priority 100 is out of SCHED_FIFO's range: the kernel refuses it (EINVAL) for anyone
    text, warn, policy = _child(RT.format(prio=100))
    assert text.startswith("off: ") and "SCHED_FIFO priority 100" in text
    assert warn is not None and "SCHED_FIFO priority 100" in warn
    assert policy == os.SCHED_OTHER


def test_no_class_is_asked_for_when_switched_off() -> None:
    for code, env in ((RT.format(prio=0), {}), (RT.format(prio=48), {"ASE_HIL_PLANT_RT": "off"})):
        text, warn, policy = _child(code, **env)
        assert text.startswith("off: ") and warn is None and policy == os.SCHED_OTHER


@ROOT_WITH_QOS
def test_the_cpu_latency_is_held_at_zero_by_one_descriptor_of_the_process() -> None:
    # (the hold ends with the descriptor, so with the process however it ends: the kernel's
    # PM QoS drops a request when its file is released; other flights of a parallel test
    # run may hold it too, so the value after is not compared here)
    why, again, held, qos = _child(HOLD)
    assert why is None and again is None and held == 1 and qos == 0


@ROOT_WITH_QOS
def test_the_cpu_latency_hold_can_be_switched_off() -> None:
    why, _again, held, _qos = _child(HOLD, ASE_HIL_CPU_LATENCY="off")
    assert why == "ASE_HIL_CPU_LATENCY=off" and held == 0
