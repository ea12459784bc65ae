"""Run commands inside a throw-away VM that has real SocketCAN (``vcan0``).

The host kernel of the development/CI box may lack CAN support entirely.  This
module boots the distribution kernel (Debian ``linux-image-amd64``) under QEMU
via virtme-ng (``vng``), which exposes the host root filesystem read-only to the
guest (with copy-on-write overlays on /etc, /usr, /var, /tmp, ...), makes the
working directory read-write (changes appear on the host), creates ``vcan0``
and runs a command there.  The command's exit status becomes the result's
``returncode``.

Typical use::

    from hil import vmlane

    if not vmlane.host_has_vcan():
        missing = vmlane.ensure_vm_tools()
        if missing:
            raise SystemExit("cannot run CAN lane: missing " + ", ".join(missing))
        res = vmlane.run_in_vm([".venv/bin/python", "-m", "pytest", "tests"],
                               cwd=repo, timeout_s=600)

Notes:
* KVM is never used (``--disable-kvm``); QEMU TCG makes the guest roughly
  10-30x slower than the host; boot to the command takes ~20 s.
* The guest has no network except loopback (``-net none``).
* The guest environment is minimal (PATH, HOME=/root, TERM); host variables are
  NOT inherited -- pass what you need via ``env``.  /root is read-only in the
  guest, so HOME defaults to a writable tmpfs directory unless ``env`` sets it.
"""

from __future__ import annotations

import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import uuid
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import IO

__all__ = [
    "VmLaneError",
    "build_guest_script",
    "build_vng_argv",
    "ensure_vm_tools",
    "find_busybox",
    "find_kernel",
    "find_qemu",
    "find_vng",
    "host_has_vcan",
    "kernel_release",
    "kernel_version_key",
    "run_in_vm",
]

#: Exit code the guest script uses when VM-side setup (vcan, cd) fails.
SETUP_FAILED_RC = 125
#: Default HOME inside the guest (the host's /root is mounted read-only).
GUEST_HOME = "/tmp/vmlane-home"

_ENV_NAME_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_BUSYBOX_CANDIDATES = ("busybox-static", "busybox.static", "busybox")


class VmLaneError(RuntimeError):
    """Raised when the VM lane cannot be set up or the VM dies unexpectedly.

    ``result`` carries the captured vng process output when available.
    """

    def __init__(
        self, message: str, result: subprocess.CompletedProcess[str] | None = None
    ) -> None:
        super().__init__(message)
        self.result = result


# --------------------------------------------------------------------------
# host capability probe
# --------------------------------------------------------------------------


def _ip_vcan_roundtrip(ip: str, name: str) -> bool:
    add = subprocess.run(
        [ip, "link", "add", "dev", name, "type", "vcan"],
        capture_output=True,
        timeout=10,
        check=False,
    )
    if add.returncode != 0:
        return False
    subprocess.run(
        [ip, "link", "delete", "dev", name],
        capture_output=True,
        timeout=10,
        check=False,
    )
    return True


def host_has_vcan() -> bool:
    """Return True if this host kernel can create a vcan interface right now.

    Tries ``ip link add <tmp> type vcan`` (after ``modprobe vcan`` if needed)
    and removes the interface again.  If this call had to load the vcan module
    it unloads it afterwards, so nothing is left behind.  Needs CAP_NET_ADMIN;
    without it the answer is False.
    """
    ip = shutil.which("ip") or next(
        (p for p in ("/usr/sbin/ip", "/sbin/ip", "/bin/ip") if os.access(p, os.X_OK)),
        None,
    )
    if ip is None:
        return False
    name = "vlprobe" + uuid.uuid4().hex[:8]  # 15 chars == IFNAMSIZ - 1
    try:
        if _ip_vcan_roundtrip(ip, name):
            return True
        modprobe = shutil.which("modprobe") or next(
            (p for p in ("/usr/sbin/modprobe", "/sbin/modprobe") if os.access(p, os.X_OK)),
            None,
        )
        if modprobe is None:
            return False
        was_loaded = Path("/sys/module/vcan").exists()
        loaded = subprocess.run(
            [modprobe, "-q", "vcan"], capture_output=True, timeout=20, check=False
        )
        if loaded.returncode != 0:
            return False
        try:
            return _ip_vcan_roundtrip(ip, name)
        finally:
            if not was_loaded:
                subprocess.run(
                    [modprobe, "-q", "-r", "vcan"],
                    capture_output=True,
                    timeout=20,
                    check=False,
                )
    except (OSError, subprocess.SubprocessError):
        return False


# --------------------------------------------------------------------------
# tool discovery
# --------------------------------------------------------------------------


def kernel_version_key(path: Path | str) -> tuple[tuple[int, int | str], ...]:
    """Sort key for ``vmlinuz-<release>`` names (numeric-aware, like ``sort -V``)."""
    name = Path(path).name
    release = name.split("-", 1)[1] if name.startswith("vmlinuz-") else name
    parts = re.findall(r"\d+|[^\d.\-+_~]+", release)
    return tuple((0, int(p)) if p.isdigit() else (1, p) for p in parts)


def kernel_release(kernel: Path | str) -> str:
    """``/boot/vmlinuz-6.1.0-58-amd64`` -> ``6.1.0-58-amd64``."""
    name = Path(kernel).name
    if not name.startswith("vmlinuz-"):
        raise VmLaneError(f"not a vmlinuz-<release> kernel image name: {kernel}")
    return name[len("vmlinuz-") :]


def find_kernel(boot_dir: Path = Path("/boot")) -> Path:
    """Return the newest readable ``/boot/vmlinuz-*`` (Debian linux-image-amd64)."""
    candidates = [p for p in boot_dir.glob("vmlinuz-*") if p.is_file() and os.access(p, os.R_OK)]
    if not candidates:
        raise VmLaneError(
            f"no readable kernel image {boot_dir}/vmlinuz-* found; "
            "install one with: apt-get install linux-image-amd64"
        )
    return max(candidates, key=kernel_version_key)


def find_vng() -> Path | None:
    """Locate the ``vng`` launcher, preferring the running interpreter's venv."""
    local = Path(sys.executable).parent / "vng"
    if local.is_file() and os.access(local, os.X_OK):
        return local
    found = shutil.which("vng")
    return Path(found) if found else None


def find_qemu() -> Path | None:
    found = shutil.which("qemu-system-x86_64")
    return Path(found) if found else None


def find_busybox() -> Path | None:
    for name in _BUSYBOX_CANDIDATES:
        found = shutil.which(name)
        if found:
            return Path(found)
    for cand in (
        "/bin/busybox",
        "/usr/bin/busybox",
        "/usr/lib/initramfs-tools/bin/busybox",
    ):
        if os.access(cand, os.X_OK):
            return Path(cand)
    return None


def ensure_vm_tools() -> list[str]:
    """Return human-readable descriptions of what is missing (empty list: all ok)."""
    missing: list[str] = []
    vng = find_vng()
    if vng is None:
        missing.append("vng (pip install virtme-ng)")
    elif not (vng.parent / "virtme-run").exists() and shutil.which("virtme-run") is None:
        missing.append("virtme-run (part of virtme-ng; expected next to vng)")
    if find_qemu() is None:
        missing.append("qemu-system-x86_64 (apt-get install qemu-system-x86)")
    try:
        kernel = find_kernel()
    except VmLaneError:
        missing.append("kernel /boot/vmlinuz-* (apt-get install linux-image-amd64)")
    else:
        moddir = Path("/lib/modules") / kernel_release(kernel)
        if not moddir.is_dir():
            missing.append(f"kernel modules {moddir} (for modprobe vcan in the guest)")
    if find_busybox() is None:
        missing.append("busybox (apt-get install busybox-static)")
    return missing


# --------------------------------------------------------------------------
# pure builders
# --------------------------------------------------------------------------


def build_guest_script(
    command: Sequence[str] | str,
    cwd: Path,
    rc_file: Path,
    env: Mapping[str, str] | None = None,
) -> str:
    """Return the /bin/sh script run inside the guest.

    It brings up ``lo`` and ``vcan0``, ``cd``s to *cwd*, exports *env*, runs
    *command* (a list is shell-quoted; a str is a shell snippet run by a
    separate ``sh -c``) and records its exit status in *rc_file* before
    exiting with it.  Setup failures exit with :data:`SETUP_FAILED_RC`
    without writing *rc_file*.
    """
    env = dict(env or {})
    for key in env:
        if not _ENV_NAME_RE.match(key):
            raise ValueError(f"invalid environment variable name: {key!r}")
    if isinstance(command, str):
        if not command.strip():
            raise ValueError("empty command")
        cmd_line = "/bin/sh -c " + shlex.quote(command)
    else:
        if not command:
            raise ValueError("empty command")
        cmd_line = shlex.join(list(command))
    q_cwd = shlex.quote(str(cwd))
    q_rc = shlex.quote(str(rc_file))
    fail = f"exit {SETUP_FAILED_RC}"
    lines = [
        "#!/bin/sh",
        "# generated by hil/vmlane.py -- runs inside the virtme-ng guest",
        'vmlane_fail() { echo "vmlane: guest setup failed: $*" >&2; ' + fail + "; }",
        "ip link set lo up || vmlane_fail 'ip link set lo up'",
        "modprobe vcan || vmlane_fail 'modprobe vcan'",
        "ip link add dev vcan0 type vcan || vmlane_fail 'ip link add vcan0'",
        "ip link set up vcan0 || vmlane_fail 'ip link set up vcan0'",
        f"cd {q_cwd} || vmlane_fail {shlex.quote('cd ' + str(cwd))}",
    ]
    if "HOME" not in env:
        lines.append(f"mkdir -p {GUEST_HOME} && export HOME={GUEST_HOME}")
    lines += [f"export {k}={shlex.quote(v)}" for k, v in env.items()]
    lines += [
        cmd_line,
        "vmlane_rc=$?",
        f'echo "$vmlane_rc" > {q_rc}',
        'exit "$vmlane_rc"',
        "",
    ]
    return "\n".join(lines)


def build_vng_argv(
    vng: Path | str,
    kernel: Path | str,
    cwd: Path,
    guest_exec: str,
    memory: str = "2G",
    cpus: int = 2,
) -> list[str]:
    """Return the vng command line (no KVM, no network, *cwd* read-write)."""
    if cpus < 1:
        raise ValueError("cpus must be >= 1")
    return [
        str(vng),
        "--run",
        str(kernel),
        "--disable-kvm",
        "--user",
        "root",
        "--cpus",
        str(cpus),
        "--memory",
        memory,
        "--rwdir",
        str(cwd),
        "--cwd",
        str(cwd),
        "--exec",
        guest_exec,
    ]


# --------------------------------------------------------------------------
# runner
# --------------------------------------------------------------------------


def _group_pids(pgid: int, comm_prefix: str = "") -> list[int]:
    """PIDs in process group *pgid* (optionally only those whose comm matches)."""
    pids: list[int] = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        # /proc/PID/stat: "pid (comm) state ppid pgrp ..."; comm may contain spaces.
        comm = stat[stat.find("(") + 1 : stat.rfind(")")]
        fields = stat[stat.rfind(")") + 2 :].split()
        if len(fields) > 2 and int(fields[2]) == pgid and comm.startswith(comm_prefix):
            pids.append(int(entry.name))
    return pids


def _kill_group(proc: subprocess.Popen[str]) -> None:
    """Kill the vng/virtme-run/QEMU process group started for *proc*.

    QEMU is killed first so that its parents notice, exit and get reaped in
    order (no orphaned zombies); whatever is still alive after a grace period
    gets SIGKILL via the process group.
    """
    for pid in _group_pids(proc.pid, "qemu"):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        pass
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def pump_lines(stream: IO[str], sink: list[str], on_line: Callable[[str], None] | None,
          seen: list[float]) -> None:
    """Read a pipe to its end into `sink`, handing each line to `on_line` as it comes."""
    for line in stream:
        sink.append(line)
        seen[0] = time.monotonic()
        if on_line is not None:
            on_line(line.rstrip("\n"))


def run_in_vm(
    command: list[str] | str,
    cwd: Path,
    timeout_s: float,
    env: dict[str, str] | None = None,
    memory: str = "2G",
    cpus: int = 2,
    on_line: Callable[[str], None] | None = None,
    quiet_s: float = 10.0,
) -> subprocess.CompletedProcess[str]:
    """Boot a VM with ``vcan0`` up, run *command* in *cwd*, return its result.

    *cwd* is shared read-write with the guest (files written there appear on
    the host).  ``returncode`` is the command's exit status; stdout/stderr are
    captured as text.  *env* is exported on top of the guest's minimal
    environment.  Raises :class:`VmLaneError` if tools are missing, guest setup
    fails, or the VM dies before the command finishes, and
    :class:`subprocess.TimeoutExpired` after killing the whole vng/QEMU process
    group if *timeout_s* elapses (boot time counts).

    With *on_line*, every line the guest writes to stderr is handed to it as it comes
    (the guest boots in about 30 s and Python runs 30-60x slower there, so a caller that
    waited for the end would say nothing for minutes), and whenever nothing came for
    *quiet_s* seconds it gets a line saying the VM is still running.
    """
    cwd = Path(cwd).resolve()
    if not cwd.is_dir():
        raise VmLaneError(f"cwd does not exist or is not a directory: {cwd}")
    missing = ensure_vm_tools()
    if missing:
        raise VmLaneError("VM lane unavailable, missing: " + "; ".join(missing))
    vng = find_vng()
    assert vng is not None  # guaranteed by ensure_vm_tools()
    kernel = find_kernel()

    # matplotlib's font cache in the shared tree, not the guest's throw-away HOME: built once
    # (about 25 s under TCG), not at every boot
    mpl = cwd / "build" / "vm-mplconfig"
    mpl.mkdir(parents=True, exist_ok=True)
    env = {"MPLCONFIGDIR": str(mpl), **(env or {})}
    work = Path(tempfile.mkdtemp(prefix=".vmlane-", dir=cwd))  # visible in guest
    host_tmp = Path(tempfile.mkdtemp(prefix="vmlane-host-"))  # vng's own temp files
    try:
        script = work / "run.sh"
        rc_file = work / "rc"
        script.write_text(build_guest_script(command, cwd, rc_file, env))
        argv = build_vng_argv(vng, kernel, cwd, "/bin/sh " + shlex.quote(str(script)), memory, cpus)
        host_env = dict(os.environ)
        # vng spawns virtme-run through the shell, so its dir must be on PATH.
        host_env["PATH"] = str(vng.parent) + os.pathsep + host_env.get("PATH", "")
        host_env["TMPDIR"] = str(host_tmp)
        proc = subprocess.Popen(
            argv,
            cwd=cwd,
            env=host_env,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            errors="replace",
            start_new_session=True,
        )
        out_lines: list[str] = []
        err_lines: list[str] = []
        t0 = time.monotonic()
        seen = [t0]
        if proc.stdout is None or proc.stderr is None:     # both are pipes (Popen above)
            raise VmLaneError("vng was started without its output pipes")
        readers = [threading.Thread(target=pump_lines, args=(proc.stdout, out_lines, None, seen),
                                    daemon=True),
                   threading.Thread(target=pump_lines, args=(proc.stderr, err_lines, on_line, seen),
                                    daemon=True)]
        for r in readers:
            r.start()
        try:
            while proc.poll() is None:
                now = time.monotonic()
                if now - t0 > timeout_s:
                    raise subprocess.TimeoutExpired(argv, timeout_s)
                if on_line is not None and now - seen[0] >= quiet_s:
                    seen[0] = now
                    on_line(f"(VM lane: still running, {now - t0:.0f} s since boot began)")
                time.sleep(0.2)
        except subprocess.TimeoutExpired as exc:
            _kill_group(proc)
            proc.wait()
            for r in readers:
                r.join(5.0)
            raise subprocess.TimeoutExpired(argv, timeout_s, output="".join(out_lines),
                                            stderr="".join(err_lines)) from exc
        except BaseException:
            _kill_group(proc)
            proc.wait()
            raise
        for r in readers:
            r.join(10.0)
        stdout, stderr = "".join(out_lines), "".join(err_lines)
        result = subprocess.CompletedProcess(argv, proc.returncode, stdout, stderr)
        if rc_file.is_file():
            text = rc_file.read_text().strip()
            if text.isdigit():
                result.returncode = int(text)
                return result
        if proc.returncode == SETUP_FAILED_RC:
            raise VmLaneError(f"VM guest setup failed: {stderr.strip()[-2000:]}", result)
        raise VmLaneError(
            f"VM exited (vng rc={proc.returncode}) before the command finished "
            f"(kernel panic, OOM or boot failure?); stderr: {stderr.strip()[-2000:]}",
            result,
        )
    finally:
        shutil.rmtree(work, ignore_errors=True)
        shutil.rmtree(host_tmp, ignore_errors=True)
