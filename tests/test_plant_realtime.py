"""The plant's realtime scheduling (plant_server/realtime.py): what it asks the kernel for, what
it reports, and that the CPU latency hold ends with the process."""

from __future__ import annotations

import ast
import os
import struct
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
QOS = Path("/dev/cpu_dma_latency")


def _child(code: str, **env: str) -> str:
    """Run `code` in a fresh interpreter (the scheduling class and the locks are the
    process's: they must not leak into pytest's)."""
    res = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                         text=True, timeout=60, env={**os.environ, **env})
    assert res.returncode == 0, res.stderr[-2000:]
    return res.stdout.strip()


def _qos_now() -> int:
    """The kernel's current PM QoS CPU latency target (us): reading the device gives it."""
    fd = os.open(QOS, os.O_RDONLY)
    try:
        return struct.unpack("=i", os.read(fd, 4))[0]
    finally:
        os.close(fd)


PROBE = """
import os, struct
from plant_server import realtime
text, warn = realtime.enter_realtime({prio})
try:
    fd = os.open("/dev/cpu_dma_latency", os.O_RDONLY)
    qos = struct.unpack("=i", os.read(fd, 4))[0]
except OSError:
    qos = None                              # not root, or no PM QoS device
print(repr((text, warn, os.sched_getscheduler(0) & 0xff, qos)))
"""


@pytest.mark.skipif(os.geteuid() != 0 or not QOS.exists(),
                    reason="needs root and the PM QoS device (CI and this rig have both)")
def test_realtime_asks_for_fifo_locked_memory_and_zero_cpu_latency_and_says_so() -> None:
    before = _qos_now()
    assert before > 0                       # nothing else holds it at 0 (no run flying)
    text, warn, policy, qos = ast.literal_eval(_child(PROBE.format(prio=48)))
    assert text == "SCHED_FIFO 48, mlockall, cpu_dma_latency 0" and warn is None
    assert policy == os.SCHED_FIFO and qos == 0
    # the hold is the process's descriptor: gone with it, however it ended
    assert _qos_now() == before


def test_a_refused_class_is_reported_with_why_and_the_rest_still_asked() -> None:
    # priority 100 is out of SCHED_FIFO's range: the kernel refuses it (EINVAL) for anyone
    text, warn, policy, _qos = ast.literal_eval(_child(PROBE.format(prio=100)))
    assert text.startswith("off: ") and "SCHED_FIFO priority 100" in text
    assert warn is not None and "SCHED_FIFO priority 100" in warn
    assert policy == os.SCHED_OTHER


def test_nothing_is_asked_when_switched_off() -> None:
    for code, env in ((PROBE.format(prio=0), {}),
                      (PROBE.format(prio=48), {"ASE_HIL_PLANT_RT": "off"})):
        text, warn, policy, _qos = ast.literal_eval(_child(code, **env))
        assert text.startswith("off: ") and warn is None and policy == os.SCHED_OTHER
