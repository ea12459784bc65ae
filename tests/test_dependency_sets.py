"""The demo installs only what it needs (issue 22 item 1).

pyproject.toml's dependency sets: the runtime and `demo` carry no Ray and no test tool; `test`
(and its old name `dev`) holds every set the lanes need. The Makefile: `make demo` installs
`.[demo]`, builds only the controller and asks for no test-only Debian package; `make test`
installs `.[test]` itself (CI runs it on a fresh clone). Both read with `make -n -B` (a dry run
with every target out of date): nothing is built or installed.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
PROJECT = PYPROJECT["project"]
EXTRAS = PROJECT["optional-dependencies"]

# what only the tests, the campaigns or the benchmarks need
NOT_FOR_THE_DEMO = {"ray", "pytest", "pytest-xdist", "hypothesis", "ruff", "gcovr", "websockets",
                    "mavproxy"}


def names(reqs: list[str]) -> set[str]:
    """Distribution names of requirement strings, normalised (PEP 503)."""
    out = set()
    for req in reqs:
        m = re.match(r"\s*([A-Za-z0-9][A-Za-z0-9._-]*)", req)
        assert m, req
        out.add(re.sub(r"[-_.]+", "-", m.group(1)).lower())
    return out


def test_the_runtime_and_the_demo_set_carry_no_ray_and_no_test_tool() -> None:
    demo = names(PROJECT["dependencies"]) | names(EXTRAS["demo"])
    assert not demo & NOT_FOR_THE_DEMO, demo & NOT_FOR_THE_DEMO
    # the can lane in a VM on a host whose kernel has no CAN
    assert "virtme-ng" in names(EXTRAS["demo"])


def test_the_test_set_holds_the_demo_and_campaign_sets_and_dev_is_test() -> None:
    test = names(EXTRAS["test"])
    assert names(EXTRAS["demo"]) <= test
    assert names(EXTRAS["campaign"]) <= test
    assert {"ray", "pytest", "pytest-xdist", "hypothesis", "ruff", "gcovr", "websockets"} <= test
    assert names(EXTRAS["dev"]) == test


def test_every_set_is_pinned_in_the_constraints() -> None:
    pinned = names([ln for ln in (ROOT / "constraints.txt").read_text().splitlines()
                    if ln.strip() and not ln.startswith("#")])
    for key, reqs in [("dependencies", PROJECT["dependencies"]), *EXTRAS.items()]:
        assert names(reqs) <= pinned, (key, names(reqs) - pinned)


def dry_run(target: str) -> str:
    if shutil.which("make") is None:
        pytest.skip("no make")
    res = subprocess.run(["make", "-n", "-B", "--no-print-directory", target], cwd=ROOT,
                         capture_output=True, text=True, timeout=60)
    assert res.returncode == 0, res.stdout[-2000:] + res.stderr[-2000:]
    return res.stdout


def test_make_demo_installs_the_demo_set_only() -> None:
    out = dry_run("demo")
    assert "venv_install.sh demo" in out
    assert "venv_install.sh test" not in out and ".[test]" not in out and ".[dev]" not in out
    assert "MAVProxy" not in out and "pyNastran" not in out
    # only the controller is built, and no test-only Debian package is asked for
    assert "--target ase_rac" in out
    for pkg in ("clang", "cppcheck", "gcc-multilib", "gcc-arm-none-eabi", "qemu-system-arm",
                "chromium"):
        assert pkg not in out, pkg
    # its Debian set without the recommends (a headless VM: no GTK, Mesa, OVMF, ...)
    assert "apt-get install -y -qq --no-install-recommends" in out
    assert "hil run scenarios/lco_case1.toml --link can" in out


def test_make_test_installs_the_test_set_itself() -> None:
    out = dry_run("test")
    assert "venv_install.sh test" in out
    assert "gcc-multilib" in out and "chromium-headless-shell" in out


def test_the_venv_stamps_follow_pyproject_and_the_test_set_serves_the_demo(tmp_path: Path) -> None:
    """In a copy of the Makefile with a stand-in .venv: `make demo` after `make test` installs
    nothing (the test set's stamp satisfies the demo's), an edit of pyproject.toml installs
    again, and so does a deleted .venv."""
    if shutil.which("make") is None:
        pytest.skip("no make")
    for rel in ("Makefile", "mk/firmware.mk", "pyproject.toml", "constraints.txt"):
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(ROOT / rel, tmp_path / rel)
    py = tmp_path / ".venv" / "bin" / "python"
    py.parent.mkdir(parents=True)
    py.write_text("#!/bin/sh\nexit 0\n")
    py.chmod(0o755)

    def make(*args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(["make", "--no-print-directory", *args], cwd=tmp_path,
                              capture_output=True, text=True, timeout=60)

    def up_to_date(target: str) -> bool:
        return make("-q", target).returncode == 0

    assert not up_to_date("venv-demo") and not up_to_date("venv")
    key = make("-s", "-p", "-q", "venv-demo").stdout
    m = re.search(r"^DEPS_KEY := (\w+)$", key, re.M)
    assert m, key[-2000:]
    stamps = tmp_path / "build" / ".stamps"
    stamps.mkdir(parents=True)
    (stamps / f"venv-test-{m.group(1)}").touch()  # as `make venv` leaves it
    # the demo's stamp is made without pip: the test set holds the demo set
    res = make("venv-demo")
    assert res.returncode == 0 and "holds the demo set" in res.stdout, res.stdout + res.stderr
    assert up_to_date("venv-demo") and up_to_date("venv")
    # a deleted .venv installs again
    py.rename(tmp_path / "python.away")
    assert not up_to_date("venv-demo") and not up_to_date("venv")
    (tmp_path / "python.away").rename(py)
    assert up_to_date("venv-demo")
    # an edited pyproject.toml (or constraints.txt) installs again
    with open(tmp_path / "pyproject.toml", "a") as fh:
        fh.write("# edited\n")
    assert not up_to_date("venv-demo") and not up_to_date("venv")
