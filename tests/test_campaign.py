"""`hil campaign` on Ray: the CI smoke campaign on the embedded Ray and on a two-node cluster
started here, a run killed mid-campaign, --resume, the same draws from the same file.

All Ray traffic stays on loopback (127.0.0.2/.3: hil/campaign/driver.py says why not .1).
The tests share one case cache (the smoke campaign's four wings are built once).
"""

from __future__ import annotations

import os
import signal
import subprocess
import threading
import time
from pathlib import Path

import pytest

from hil.campaign.spec import CampaignError, load_campaign
from hil.ports import PortLease
from hil.pytest_plugin import CampaignResult, fly_campaign

ROOT = Path(__file__).resolve().parents[1]
SMOKE = ROOT / "scenarios" / "campaigns" / "smoke.toml"
RAY = ROOT / ".venv" / "bin" / "ray"
BUDGET_S = {"lco": 1.0, "damage": 2.0}


@pytest.fixture(scope="module")
def cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("case-cache")


@pytest.fixture(scope="module")
def smoke(cache: Path, tmp_path_factory: pytest.TempPathFactory) -> CampaignResult:
    """The smoke campaign, flown once for the module (the tests below query it)."""
    return fly_campaign(SMOKE, tmp_path_factory.mktemp("smoke") / "out", cache=cache,
                        timeout_s=900, cwd=ROOT)


def test_the_same_file_and_seed_draw_the_same_runs() -> None:
    a, b = load_campaign(SMOKE), load_campaign(SMOKE)
    assert [(r.run_id, r.inputs, r.seed) for r in a.runs] == \
        [(r.run_id, r.inputs, r.seed) for r in b.runs]
    assert len(a.runs) == 4
    # the hole dispersion is applied to the damage case only, and says so on the LCO runs
    lco = [r for r in a.runs if r.base_case == "lco_case1"]
    assert all("hole" not in r.inputs and r.not_applied == ("hole.offset_in",) for r in lco)
    dmg = [r for r in a.runs if r.base_case == "damage_case1"]
    assert all(r.inputs["hole"]["dy_in"] ** 2 + r.inputs["hole"]["dx_in"] ** 2 <= 100.0
               for r in dmg)


def test_the_embedded_ray_smoke_campaign_flies_every_run_and_its_table_answers(
        smoke: CampaignResult) -> None:
    assert smoke.returncode in (0, 1), smoke.output
    t = smoke.table
    assert len(t) == 4 and not t.rig_failures(), smoke.output
    assert (smoke.out / "report.html").is_file() and (smoke.out / "plots" / "peaks.png").is_file()
    for r in t.rows:
        assert (smoke.out / r["run_dir"] / "report.html").is_file()
        assert r["open_loop_oscillates"] and r["open_loop_peak_g"] > 0.5
        # the row is the run's own measurement: its verdict agrees with its numbers
        if r["status"] == "passed":
            kind = "damage" if r["base_case"].startswith("damage") else "lco"
            assert r["suppression_time_s"] <= BUDGET_S[kind]
    # do no harm, on these four wings: the closed loop's peak never above the open loop's
    assert not t.made_worse(), [(r["run_id"], r["peak_ratio"]) for r in t.made_worse()]
    # the LCO case flies within its budgets on +-5 % stiffness and 0.8-1.1 aileron
    assert t.where(base_case="lco_case1").success_rate() == 1.0
    assert "runs passed" in smoke.output and "report:" in smoke.output


def test_resume_reruns_nothing(smoke: CampaignResult, hil_campaign, cache: Path) -> None:  # type: ignore[no-untyped-def]
    before = (smoke.out / "runs.csv").read_bytes()
    t0 = time.monotonic()
    res = hil_campaign(SMOKE, out=smoke.out, cache=cache, resume=True)
    assert res.returncode == smoke.returncode, res.output
    assert "4 done before, 0 to fly" in res.output
    assert (smoke.out / "runs.csv").read_bytes() == before
    assert time.monotonic() - t0 < 60.0        # no Ray, no flight: the report only


def test_an_existing_table_without_resume_is_refused(smoke: CampaignResult, hil_campaign,  # type: ignore[no-untyped-def]
                                                     cache: Path) -> None:
    res = hil_campaign(SMOKE, out=smoke.out, cache=cache)
    assert res.returncode == 2 and "--resume" in res.output


def _killer(needle: str, stop: threading.Event, killed: list[int]) -> None:
    """SIGKILL every plant_server process whose command line names `needle` (the run's
    folder), for as long as the campaign runs."""
    while not stop.is_set():
        for pid in os.listdir("/proc"):
            if not pid.isdigit():
                continue
            try:
                cmd = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
            except OSError:
                continue
            if "plant_server.server" in cmd and needle in cmd and int(pid) not in killed:
                try:
                    os.kill(int(pid), signal.SIGKILL)
                    killed.append(int(pid))
                except ProcessLookupError:
                    pass
        time.sleep(0.05)


def test_a_run_killed_mid_campaign_is_a_failed_row_and_the_campaign_completes(
        tmp_path: Path, hil_campaign, cache: Path) -> None:  # type: ignore[no-untyped-def]
    camp = tmp_path / "two.toml"
    camp.write_text(f"""
[campaign]
name = "kill"
seed = 3
timeout_s = 240
retries = 1

[[group]]
scenarios = ["{ROOT / 'scenarios' / 'lco_case2.toml'}", "{ROOT / 'scenarios' / 'lco_case3.toml'}"]
runs = 1
""")
    stop, killed = threading.Event(), []
    th = threading.Thread(target=_killer, args=("g0-lco_case2-0000", stop, killed), daemon=True)
    th.start()
    try:
        res = hil_campaign(camp, out=tmp_path / "out", cache=cache, workers=2)
    finally:
        stop.set()
        th.join()
    assert res.returncode == 1, res.output
    rows = {r["run_id"]: r for r in res.table.rows}
    # (once seen empty under heavy load, rc 1: the campaign's output says why, next time)
    assert set(rows) == {"g0-lco_case2-0000", "g0-lco_case3-0000"}, res.output[-4000:]
    dead = rows["g0-lco_case2-0000"]
    assert dead["status"] == "rig_failure" and dead["attempts"] == 2, dead
    assert "plant_server" in dead["reason"]
    assert len(killed) >= 2                                  # both attempts were killed
    assert rows["g0-lco_case3-0000"]["status"] in ("passed", "failed")
    assert rows["g0-lco_case3-0000"]["closed_loop_peak_g"] is not None


def test_bad_campaign_files_are_refused(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text('[campaign]\nname = "x"\n[[group]]\nscenarios = ["%s"]\n'
                   '[group.dispersions]\nstiffness_scale = { uniform = [0.2, 0.3] }\n'
                   % (ROOT / "scenarios" / "lco_case2.toml"))
    with pytest.raises(CampaignError, match="stiffness_scale: Input should be greater"):
        load_campaign(bad)
    bad.write_text('[campaign]\nname = "x"\n[[group]]\nscenarios = ["%s"]\n'
                   '[group.dispersions]\nstifness = [1.0]\n'
                   % (ROOT / "scenarios" / "lco_case2.toml"))
    with pytest.raises(CampaignError, match="'stifness': not a build-case input"):
        load_campaign(bad)


def _ray(*args: str) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0"}
    return subprocess.run([str(RAY), *args], capture_output=True, text=True, env=env,
                          timeout=180, check=False)


def test_the_embedded_ray_is_our_own_when_another_ray_is_advertised() -> None:
    # A stale /tmp/ray/ray_current_cluster (a run killed before `ray stop`) or RAY_ADDRESS made
    # ray.init(address=None) join that cluster and refuse num_cpus: CI lost 4 tests to it.
    # RAY_ADDRESS is the advertisement a test can set without touching the machine's /tmp.
    code = ("from hil.campaign import driver\n"
            "r = driver.start(None, 1, None)\n"
            "print('cpus', r.cluster_resources().get('CPU'))\n"
            "driver.stop(r)\n")
    env = {**os.environ, "RAY_ADDRESS": "127.0.0.9:1", "RAY_USAGE_STATS_ENABLED": "0"}
    r = subprocess.run([str(ROOT / ".venv" / "bin" / "python"), "-c", code], cwd=ROOT, env=env,
                       capture_output=True, text=True, timeout=180, check=False)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "cpus 1.0" in r.stdout, r.stdout + r.stderr


def test_a_two_node_ray_cluster_on_loopback_flies_the_smoke_campaign(
        smoke: CampaignResult, tmp_path: Path, hil_campaign, cache: Path) -> None:  # type: ignore[no-untyped-def]
    with PortLease(1) as lease:
        port = lease.ports[0]
    head = f"127.0.0.2:{port}"
    common = ["--num-cpus=1", "--object-store-memory=100000000"]
    try:
        r = _ray("start", "--head", f"--port={port}", "--node-ip-address=127.0.0.2",
                 "--disable-usage-stats", "--include-dashboard=false", *common)
        assert r.returncode == 0, r.stdout + r.stderr
        r = _ray("start", f"--address={head}", "--node-ip-address=127.0.0.3", *common)
        assert r.returncode == 0, r.stdout + r.stderr
        res = hil_campaign(SMOKE, out=tmp_path / "cluster", cache=cache, address=head,
                           node_ip="127.0.0.2", timeout_s=900)
    finally:
        _ray("stop", "--force")
    assert "2 CPUs on 2 node(s)" in res.output, res.output
    assert res.returncode == smoke.returncode, res.output
    assert len(res.table) == 4 and not res.table.rig_failures()
    # the same runs: the same inputs and wings (cache keys), the same verdicts
    mine = {r["run_id"]: (r["case_key"], r["status"]) for r in res.table.rows}
    theirs = {r["run_id"]: (r["case_key"], r["status"]) for r in smoke.table.rows}
    assert mine == theirs
    assert all(r["case_cached"] for r in res.table.rows)


def test_a_scenario_flown_on_another_case_keeps_the_design_it_was_told(tmp_path: Path) -> None:
    from hil.scenario import load_scenario, with_overrides
    case = tmp_path / "wing.json"
    case.write_text((ROOT / "plant_server" / "data" / "models" / "lco_case1.json").read_text())
    told = with_overrides(load_scenario(ROOT / "scenarios" / "lco_case1.toml"), case=str(case))
    assert told.scenario.case == str(case) and told.controller.model == "lco_case1"
    auto = with_overrides(load_scenario(ROOT / "scenarios" / "lco_case2.toml"), case=str(case))
    assert auto.controller.model == "auto"


def test_campaign_command_line_refusals(tmp_path: Path, hil_campaign) -> None:  # type: ignore[no-untyped-def]
    can = tmp_path / "can.toml"
    can.write_text(SMOKE.read_text().replace('mode = "lockstep"', 'mode = "lockstep"\nlink = "can"')
                   .replace('"../', f'"{ROOT / "scenarios"}/'))
    from hil.vmlane import host_has_vcan
    if not host_has_vcan():      # (with vcan the campaign would fly, over CAN)
        res = hil_campaign(can)
        assert res.returncode == 2 and "needs SocketCAN" in res.output
    res = hil_campaign(SMOKE, workers=0)
    assert res.returncode == 2 and "--workers" in res.output
    res = hil_campaign(tmp_path / "missing.toml")
    assert res.returncode == 2 and "missing.toml" in res.output
