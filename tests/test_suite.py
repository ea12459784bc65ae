"""`hil suite`: parallel lockstep runs, JUnit XML, the HTML index, exit codes, port leases,
and the fault scenarios of scenarios/faults/ passing with the present controller."""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import threading
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from hil import suite
from hil.ports import PortLease, lease_range

ROOT = Path(__file__).resolve().parents[1]
BASE = (ROOT / "scenarios" / "lco_case1.toml").read_text()
HEAD = BASE.split("[[expect]]")[0].replace("duration_s = 8.0", "duration_s = 3.0")


def _scenario(name: str, body: str, head: str = HEAD) -> str:
    head = head.replace('name = "lco_case1"', f'name = "{name}"')
    if "[[expect]]" not in body:          # the checker refuses it unless it says so
        head = head.replace("\n[scenario]\n", "\n[scenario]\nexpect_nothing = true\n", 1)
    return head + body


def _suite(*args: str, timeout: float = 300) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "hil.suite", *args], capture_output=True,
                          text=True, timeout=timeout, cwd=ROOT)


def test_suite_runs_in_parallel_and_writes_junit_and_index(tmp_path: Path) -> None:
    src = tmp_path / "scn"
    (src / "sub").mkdir(parents=True)
    (src / "good.toml").write_text(_scenario("good", """
[[event]]
t = 1.0
kind = "impulse"
surface = "ail"
amplitude_deg = 1.0

[[expect]]
kind = "max_tip_accel_g"
limit = 5.0
"""))
    (src / "sub" / "tight.toml").write_text(_scenario("tight", """
[[expect]]
kind = "max_tip_accel_g"
limit = 0.1
"""))
    (src / "sub" / "broken.toml").write_text(_scenario("broken", """
[[event]]
t = 1.0
kind = "bias"
sensor = "pitot"
magnitude = 1.0
"""))
    (src / "can_only.toml").write_text(_scenario("can_only", """
[[event]]
t = 1.0
kind = "can_error_frames"
duration_s = 0.5
"""))
    out = tmp_path / "out"
    junit = tmp_path / "reports" / "junit.xml"
    res = _suite(str(src), "--link", "mavlink", "--jobs", "2", "--no-reference",
                 "--out", str(out), "--junit", str(junit))
    assert res.returncode == 2, res.stdout + res.stderr          # a broken file: bad input
    assert "broken.toml:" in res.stderr and "field 'event[0].sensor'" in res.stderr

    root = ET.parse(junit).getroot()
    assert (root.get("tests"), root.get("failures"), root.get("errors"),
            root.get("skipped")) == ("4", "1", "1", "1")
    cases = {c.get("name"): c for c in root.iter("testcase")}
    assert set(cases) == {"good", "tight", "broken", "can_only"}
    assert cases["tight"].get("classname") == "scenarios.sub"
    fail = cases["tight"].find("failure")
    assert fail is not None and "max wing-tip acceleration (g): limit 0.1, measured" in (
        fail.text or "")
    err = cases["broken"].find("error")
    assert err is not None and "bad scenario" in (err.get("message") or "")
    skip = cases["can_only"].find("skipped")
    assert skip is not None and "needs the can link" in (skip.get("message") or "")
    assert cases["good"].find("failure") is None and cases["good"].find("error") is None
    props = {p.get("name"): p.get("value") for p in cases["good"].iter("property")}
    assert props["link"] == "mavlink" and "metric.max_tip_accel_g" in props

    index = (out / "index.html").read_text()
    for rid in ("good", "sub/tight"):
        assert (out / rid / "report.html").is_file()
        assert f'href="{rid}/report.html"' in index
    assert "PASSED" in index and "FAILED" in index and "SKIPPED" in index
    results = json.loads((out / "results.json").read_text())
    assert {r["id"]: r["status"] for r in results["runs"]} == {
        "good": "passed", "sub/tight": "failed", "sub/broken": "error", "can_only": "skipped"}
    assert results["exit_code"] == 2
    good = json.loads((out / "good" / "summary.json").read_text())
    assert any(e["kind"] == "impulse" for e in good["events"])


def test_exit_codes_and_collect(tmp_path: Path) -> None:
    def spec(status: str) -> suite.Spec:
        return suite.Spec(id=status, path=f"{status}.toml", status=status)

    assert suite.exit_code([spec("passed"), spec("skipped")]) == 0
    assert suite.exit_code([spec("passed"), spec("failed")]) == 1
    assert suite.exit_code([spec("failed"), spec("error")]) == 2
    files, problems = suite.collect([str(tmp_path / "nothing"), str(tmp_path)])
    assert files == [] and len(problems) == 2
    res = _suite(str(tmp_path / "nothing"))
    assert res.returncode == 2 and "no such file or folder" in res.stderr


def test_a_broken_file_is_its_own_error_and_the_rest_runs(tmp_path: Path) -> None:
    """A scenario that is not UTF-8 used to kill the whole suite (no JUnit, no index)."""
    bad = tmp_path / "latin1.toml"
    bad.write_bytes(b'[scenario]\nname = "x"\n# r\xe9sum\xe9\n')
    out = tmp_path / "suite"
    res = subprocess.run([str(ROOT / ".venv" / "bin" / "hil"), "suite", str(bad),
                          str(ROOT / "scenarios" / "faults" / "doublet.toml"), "--link", "mavlink",
                          "--jobs", "1", "--out", str(out)], capture_output=True, text=True,
                         timeout=300, cwd=ROOT)
    assert res.returncode == 2 and "Traceback" not in res.stdout + res.stderr
    results = json.loads((out / "results.json").read_text())
    status = {Path(r["path"]).name: (r["status"], r["message"]) for r in results["runs"]}
    assert status["latin1.toml"][0] == "error" and "not UTF-8" in status["latin1.toml"][1]
    assert status["doublet.toml"][0] == "passed"
    assert (out / "junit.xml").is_file() and (out / "index.html").is_file()


def test_add_parser_registers_suite() -> None:
    ap = argparse.ArgumentParser(prog="hil")
    sub = ap.add_subparsers(dest="cmd", required=True)
    suite.add_parser(sub)
    ns = ap.parse_args(["suite", "scenarios/faults", "--jobs", "3", "--junit", "j.xml"])
    assert ns.cmd == "suite" and ns.paths == ["scenarios/faults"] and ns.jobs == 3
    assert ns.junit == "j.xml" and ns.out is None and not ns.in_vm


def test_port_leases_never_collide() -> None:
    leases: list[PortLease] = []
    lock = threading.Lock()

    def take() -> None:
        for _ in range(5):
            lease = PortLease(4)
            with lock:
                leases.append(lease)

    threads = [threading.Thread(target=take) for _ in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    ports = [p for lease in leases for p in lease.ports]
    assert len(ports) == 8 * 5 * 4 and len(set(ports)) == len(ports)
    eph_lo, eph_hi = (int(x) for x in
                      Path("/proc/sys/net/ipv4/ip_local_port_range").read_text().split())
    a, b = lease_range()
    assert b < eph_lo or a > eph_hi        # this host has room outside the ephemeral range
    assert all(a <= p <= b for p in ports)  # so the kernel never hands one out meanwhile
    for lease in leases:
        lease.release()


def test_fault_scenarios_pass_with_the_present_controller(tmp_path: Path) -> None:
    """Every scenario of scenarios/faults/ (their expectations are measured behaviour, see
    each file's header); can_error_frames needs the can link and is skipped here."""
    out = tmp_path / "faults"
    res = _suite(str(ROOT / "scenarios" / "faults"), "--link", "mavlink", "--jobs", "2",
                 "--out", str(out), timeout=600)
    results = json.loads((out / "results.json").read_text())
    status = {r["id"]: (r["status"], r["message"]) for r in results["runs"]}
    assert res.returncode == 0, status
    assert status.pop("can_error_frames")[0] == "skipped"
    files = sorted((ROOT / "scenarios" / "faults").glob("*.toml"))
    assert len(status) == len(files) - 1 and all(s == "passed" for s, _ in status.values()), \
        status
    for rid in status:                       # the open-loop reference was flown for each
        assert (out / rid / "open_loop" / "timeseries.csv").is_file()
        summary = json.loads((out / rid / "summary.json").read_text())
        assert "timeline" in summary["settings"]


@pytest.mark.vm
def test_can_error_frames_scenario_over_vcan(tmp_path: Path) -> None:
    out = tmp_path / "can"
    res = subprocess.run([str(ROOT / ".venv" / "bin" / "hil"), "run",
                          str(ROOT / "scenarios" / "faults" / "can_error_frames.toml"),
                          "--no-reference", "--out", str(out)], capture_output=True, text=True,
                         timeout=2400,
                         cwd=ROOT)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["link"] == "can" and summary["timing"]["error_frames_sent"] == 80
