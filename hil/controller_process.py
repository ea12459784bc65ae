"""The controller process of a run (``ase_rac``): start, engage, kill, restart on request.

The runner owns the process; the plant owns time and asks for kills and restarts (timeline
events) over the rig control channel, a Unix socket pair (`ControllerProcess.serve`).
"""

from __future__ import annotations

import json
import signal
import socket
import subprocess
from collections.abc import Callable
from pathlib import Path
from typing import Any

from ase_wire.ground_station import GroundStation
from ase_wire.names import DT
from ase_wire.signing import LINK_ID_RIG


class ControllerError(RuntimeError):
    """The controller could not be engaged, or is not running when asked to stop."""


def engage_controller(gcs_port: int, controller_port: int, engage: bool, timeout_s: float,
                      key: bytes | None = None) -> None:
    """Engage (or disengage) the controller from the ground-station port, signed with `key`
    (ase_wire/signing.py) if given; ControllerError if it refuses or does not acknowledge
    within timeout_s (a controller that wants a signature ignores an unsigned command)."""
    gcs = GroundStation(gcs_port, controller_port, key=key, link_id=LINK_ID_RIG)
    try:
        ok, outcome = gcs.engage(engage, timeout_s)
    finally:
        gcs.close()
    if not ok:
        raise ControllerError(f"controller {outcome} MAV_CMD_ASE_ENGAGE (MAVLink UDP "
                              f"127.0.0.1:{controller_port})" if outcome.startswith("refused")
                              else f"controller did not acknowledge MAV_CMD_ASE_ENGAGE within "
                              f"{timeout_s:g} s (MAVLink UDP 127.0.0.1:{controller_port})")


def describe_exit(proc: subprocess.Popen[bytes], name: str) -> str:
    rc = proc.returncode
    if rc is None:
        return f"{name} (pid {proc.pid}) still running"
    if rc < 0:
        return f"{name} (pid {proc.pid}) was killed by signal {signal.Signals(-rc).name}"
    return f"{name} (pid {proc.pid}) exited with code {rc}"


def stop(proc: subprocess.Popen[bytes] | None, grace_s: float = 3.0) -> None:
    if proc is None or proc.poll() is not None:
        return
    proc.send_signal(signal.SIGTERM)
    try:
        proc.wait(grace_s)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(5.0)


def tail(path: Path, n: int = 6) -> str:
    try:
        lines = path.read_text(errors="replace").strip().splitlines()
    except OSError:
        return ""
    return "\n    ".join(lines[-n:])


class ControllerProcess:
    """The controller process of one run; the plant may ask to kill and restart it."""

    def __init__(self, cmd: list[str], log: Path,
                 on_start: Callable[[int], None] | None = None) -> None:
        self.cmd = cmd
        self.log = log
        self.on_start = on_start     # called with the pid of every start (hil/cpu_pinning.py)
        self.proc: subprocess.Popen[bytes] | None = None
        self.planned_down = False
        self.starts = 0

    def start(self, note: str | None = None) -> subprocess.Popen[bytes]:
        with self.log.open("ab" if self.starts else "wb") as fh:
            if note:
                fh.write(f"--- {note} ---\n".encode())
                fh.flush()
            self.proc = subprocess.Popen(self.cmd, stdout=fh, stderr=subprocess.STDOUT)
        if self.on_start is not None:
            self.on_start(self.proc.pid)
        self.starts += 1
        self.planned_down = False
        return self.proc

    def kill(self) -> str:
        proc = self.proc
        if proc is None or proc.poll() is not None:
            raise ControllerError("the controller is not running")
        proc.send_signal(signal.SIGKILL)
        proc.wait(10.0)
        self.planned_down = True
        return f"controller ase_rac (pid {proc.pid}) killed with SIGKILL"

    def serve(self, sock: socket.socket) -> None:
        """Answer one request of the plant (kill / restart) on the rig control channel."""
        data = sock.recv(65536)
        if not data:
            return
        req = json.loads(data)
        op, k = req.get("op"), int(req.get("k", -1))
        try:
            if op == "kill":
                rep: dict[str, Any] = {"ok": True, "detail": self.kill()}
            elif op == "restart":
                proc = self.start(f"restarted at sample {k} (t = {k * DT:.4f} s)")
                rep = {"ok": True, "detail": f"controller ase_rac restarted (pid {proc.pid})"}
            else:
                rep = {"ok": False, "error": f"unknown request {op!r}"}
        except (ControllerError, OSError, subprocess.TimeoutExpired) as exc:
            rep = {"ok": False, "error": str(exc)}
        sock.sendall(json.dumps(rep).encode())
