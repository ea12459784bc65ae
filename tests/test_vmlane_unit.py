"""Unit tests for the pure helpers of hil/vmlane.py (no VM is booted here)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from hil import vmlane


def test_kernel_version_key_orders_numerically() -> None:
    names = [
        "vmlinuz-6.1.0-9-amd64",
        "vmlinuz-6.10.0-1-amd64",
        "vmlinuz-6.1.0-58-amd64",
        "vmlinuz-5.10.0-30-amd64",
    ]
    assert sorted(names, key=vmlane.kernel_version_key) == [
        "vmlinuz-5.10.0-30-amd64",
        "vmlinuz-6.1.0-9-amd64",
        "vmlinuz-6.1.0-58-amd64",
        "vmlinuz-6.10.0-1-amd64",
    ]


def test_kernel_release() -> None:
    assert vmlane.kernel_release("/boot/vmlinuz-6.1.0-58-amd64") == "6.1.0-58-amd64"
    with pytest.raises(vmlane.VmLaneError):
        vmlane.kernel_release("/boot/bzImage")


def test_find_kernel_picks_newest(tmp_path: Path) -> None:
    for rel in ("6.1.0-9-amd64", "6.1.0-58-amd64", "5.10.0-30-amd64"):
        (tmp_path / f"vmlinuz-{rel}").write_bytes(b"\0")
    (tmp_path / "config-9.9.9-amd64").write_text("")
    assert vmlane.find_kernel(tmp_path) == tmp_path / "vmlinuz-6.1.0-58-amd64"


def test_find_kernel_none(tmp_path: Path) -> None:
    with pytest.raises(vmlane.VmLaneError, match="linux-image-amd64"):
        vmlane.find_kernel(tmp_path)


def test_guest_script_list_command(tmp_path: Path) -> None:
    rc = tmp_path / ".vmlane-x" / "rc"
    script = vmlane.build_guest_script(
        ["python", "-c", "print('a b')"], tmp_path, rc, {"FOO": "it's"}
    )
    lines = script.splitlines()
    assert lines[0] == "#!/bin/sh"
    for needle in (
        "modprobe vcan",
        "ip link add dev vcan0 type vcan",
        "ip link set up vcan0",
        "ip link set lo up",
        f"cd {tmp_path}",
        "export FOO='it'\"'\"'s'",
        f"export HOME={vmlane.GUEST_HOME}",
        "python -c 'print('\"'\"'a b'\"'\"')'",
        f'echo "$vmlane_rc" > {rc}',
        'exit "$vmlane_rc"',
    ):
        assert any(needle in line for line in lines), needle
    # vcan must be up before the command runs
    assert script.index("ip link set up vcan0") < script.index("python -c")


def test_guest_script_str_command_and_home_override(tmp_path: Path) -> None:
    script = vmlane.build_guest_script("echo hi; exit 3", tmp_path, tmp_path / "rc", {"HOME": "/w"})
    assert "/bin/sh -c 'echo hi; exit 3'" in script
    assert vmlane.GUEST_HOME not in script
    assert "export HOME=/w" in script


@pytest.mark.skipif(shutil.which("sh") is None, reason="no /bin/sh")
def test_guest_script_is_valid_sh(tmp_path: Path) -> None:
    script = vmlane.build_guest_script(
        "for i in 1 2; do echo $i; done", tmp_path, tmp_path / "rc", {"A": "$(x)"}
    )
    path = tmp_path / "run.sh"
    path.write_text(script)
    assert subprocess.run(["sh", "-n", str(path)], check=False).returncode == 0


@pytest.mark.parametrize(
    ("command", "env"),
    [([], None), ("  ", None), (["true"], {"BAD-NAME": "x"}), (["true"], {"": "x"})],
)
def test_guest_script_rejects_bad_input(
    tmp_path: Path, command: list[str] | str, env: dict[str, str] | None
) -> None:
    with pytest.raises(ValueError):
        vmlane.build_guest_script(command, tmp_path, tmp_path / "rc", env)


def test_vng_argv(tmp_path: Path) -> None:
    argv = vmlane.build_vng_argv(
        "/venv/bin/vng", "/boot/vmlinuz-1", tmp_path, "/bin/sh /x/run.sh", "3G", 4
    )
    assert argv[:3] == ["/venv/bin/vng", "--run", "/boot/vmlinuz-1"]
    assert "--disable-kvm" in argv
    assert argv[argv.index("--user") + 1] == "root"
    assert argv[argv.index("--cpus") + 1] == "4"
    assert argv[argv.index("--memory") + 1] == "3G"
    assert argv[argv.index("--rwdir") + 1] == str(tmp_path)
    assert argv[argv.index("--exec") + 1] == "/bin/sh /x/run.sh"
    assert "--network" not in argv and "-n" not in argv
    with pytest.raises(ValueError):
        vmlane.build_vng_argv("vng", "k", tmp_path, "true", cpus=0)


def test_ensure_vm_tools_returns_strings() -> None:
    missing = vmlane.ensure_vm_tools()
    assert isinstance(missing, list)
    assert all(isinstance(m, str) and m for m in missing)


def test_the_guests_lines_are_handed_on_as_they_come() -> None:
    """run_in_vm streams the guest's stderr (a boot and a slow run are not silent): each
    line reaches on_line while the pipe is still open, and the capture keeps them all."""
    import threading
    import time

    proc = subprocess.Popen(["sh", "-c", "echo one >&2; sleep 0.5; echo two >&2"],
                            stderr=subprocess.PIPE, text=True)
    got: list[tuple[float, str]] = []
    sink: list[str] = []
    seen = [0.0]
    t0 = time.monotonic()
    th = threading.Thread(target=vmlane.pump_lines,
                          args=(proc.stderr, sink, lambda ln: got.append((time.monotonic() - t0,
                                                                          ln)), seen))
    th.start()
    proc.wait()
    th.join(5)
    assert [ln for _, ln in got] == ["one", "two"] and sink == ["one\n", "two\n"]
    assert got[0][0] < got[1][0] - 0.3          # the first line came before the second existed


def test_hil_run_says_its_progress_in_plant_time(capsys: pytest.CaptureFixture[str]) -> None:
    from hil.cli import PlantTimeProgress

    prog = PlantTimeProgress("lco_case1", 8.0, min_interval_s=0.0)
    for frac in (0.0, 0.01, 0.25, 0.5, 1.0):
        prog("open-loop", frac)
    prog("closed-loop", 0.0)
    prog("closed-loop", 1.0)
    lines = capsys.readouterr().err.splitlines()
    assert lines[0] == "[lco_case1] open-loop: plant time  0.00 s of 8 s"
    assert "open-loop: plant time  2.00 s" in lines[1] and "8.00 s of 8 s" in lines[3]
    assert len(lines) == 6 and lines[-1].endswith("closed-loop: plant time  8.00 s of 8 s")
    quiet = PlantTimeProgress("x", 8.0, min_interval_s=3600.0)
    for frac in (0.0, 0.3, 0.6, 1.0):
        quiet("run", frac)
    assert len(capsys.readouterr().err.splitlines()) == 2   # the start and the end only
