"""Loopback ports for a run, leased so that parallel runs never collide.

Every run leases its loopback ports (Zenoh TCP, controller / plant / ground station UDP)
from a range outside the kernel's ephemeral range, each held by an flock on
``$TMPDIR/ase-hil-ports-<uid>/<port>.lock`` for the run's lifetime (released and removed at
its end; a crashed run's lock goes with its process), so parallel runs (``hil suite --jobs
N``, pytest-xdist, campaign workers on one node) never collide and no OS-assigned port can
take one meanwhile.
"""

from __future__ import annotations

import fcntl
import os
import random
import socket
import tempfile
from pathlib import Path


class PortLeaseError(RuntimeError):
    """No free loopback ports could be leased."""


# Ray's workers bind ports from 10002 to 19999 by default (ray start --min-worker-port):
# campaign runs lease theirs above, so a Ray worker on the same node never takes one.
RAY_WORKER_PORTS_END = 19999


def lease_range() -> tuple[int, int]:
    """A port range the kernel never hands out by itself (outside ip_local_port_range), above
    Ray's default worker ports."""
    try:
        lo, hi = (int(x) for x in
                  Path("/proc/sys/net/ipv4/ip_local_port_range").read_text().split())
    except (OSError, ValueError):
        lo, hi = 32768, 60999
    start = RAY_WORKER_PORTS_END + 1
    if lo - 1 - start >= 2000:
        return start, lo - 1
    if 65535 - (hi + 1) >= 2000:
        return hi + 1, 65535
    return lo, hi          # no room outside: the locks still keep our own runs apart


def _port_free(port: int) -> bool:
    for kind in (socket.SOCK_DGRAM, socket.SOCK_STREAM):
        with socket.socket(socket.AF_INET, kind) as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                return False
    return True


class PortLease:
    """Loopback ports reserved for one run (see the module docs); `release` frees them."""

    def __init__(self, n: int) -> None:
        lock_dir = Path(tempfile.gettempdir()) / f"ase-hil-ports-{os.getuid()}"
        lock_dir.mkdir(mode=0o700, exist_ok=True)
        lo, hi = lease_range()
        rng = random.SystemRandom()
        self._fds: list[int] = []
        self._paths: list[Path] = []
        self.ports: list[int] = []
        for _ in range(5000):
            if len(self.ports) == n:
                return
            port = rng.randint(lo, hi)
            if port in self.ports:
                continue
            path = lock_dir / f"{port}.lock"
            fd = os.open(path, os.O_CREAT | os.O_RDWR, 0o600)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                os.close(fd)
                continue
            try:   # the holder before us may have unlinked it: then this lock is void
                same = os.fstat(fd).st_ino == os.stat(path).st_ino
            except FileNotFoundError:
                same = False
            if not same or not _port_free(port):
                os.close(fd)
                continue
            self._fds.append(fd)
            self._paths.append(path)
            self.ports.append(port)
        self.release()
        raise PortLeaseError(f"could not lease {n} free loopback ports in {lo}..{hi}")

    def release(self) -> None:
        """Unlink the lock files (still holding their locks), then drop the locks."""
        for fd, path in zip(self._fds, self._paths, strict=True):
            try:
                path.unlink()
            except FileNotFoundError:
                pass
            os.close(fd)
        self._fds.clear()
        self._paths.clear()

    def __enter__(self) -> PortLease:
        return self

    def __exit__(self, *_exc: object) -> None:
        self.release()
