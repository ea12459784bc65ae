"""Bad input is exit 2 with a message naming the file and the field, never a traceback nor a
silent wrong answer (issue 21, deliverable 5): wing and case files with NaN or infinite
numbers, `hil flutter` asked what it cannot answer, a bad controller parameter, a case file
without a controller model, relative case paths, a reused --out. (The scenario file's own
refusals are in test_events.py.)"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from plant_server.case import DATA_DIR, load_case_ref

ROOT = Path(__file__).resolve().parents[1]
HIL = [sys.executable, "-m", "hil.cli"]
BASE = (ROOT / "scenarios" / "lco_case1.toml").read_text()
GOLAND = (ROOT / "examples" / "goland.toml").read_text()


def hil(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*HIL, *args], cwd=cwd, capture_output=True, text=True, timeout=300)


def refused(res: subprocess.CompletedProcess[str], *needles: str) -> None:
    """Exit 2 (bad input), each needle in the message, no traceback."""
    assert res.returncode == 2, (res.returncode, res.stdout[-2000:], res.stderr[-2000:])
    assert "Traceback" not in res.stderr, res.stderr[-3000:]
    for needle in needles:
        assert needle in res.stderr, (needle, res.stderr[-2000:])


def case_doc(name: str = "lco_case1") -> dict:
    return json.loads((DATA_DIR / f"{name}.json").read_text())


def scenario_on(tmp_path: Path, case: str, text: str = BASE, name: str = "s.toml") -> Path:
    p = tmp_path / name
    p.write_text(text.replace('case = "lco_case1"', f'case = "{case}"', 1))
    return p


# ----------------------------------------------------------------------------- wing files

@pytest.mark.parametrize(("where", "field", "value"), [
    (("friction", 0, "a_ref"), "friction[0].a_ref", float("inf")),
    (("actuators", 0, "wn_rad_s"), "actuators[0].wn_rad_s", float("nan")),
    (("sensors", 1, "noise_std"), "sensors[1].noise_std", float("inf")),
    (("mode_tip_m", 2), "mode_tip_m[2]", float("-inf")),
    (("flight", "mach"), "flight.mach", float("nan")),
])
def test_a_case_file_with_a_non_finite_number_names_the_file_and_field(
        tmp_path: Path, where: tuple, field: str, value: float) -> None:
    doc = case_doc()
    obj = doc
    for key in where[:-1]:
        obj = obj[key]
    obj[where[-1]] = value
    f = tmp_path / "wing.json"
    f.write_text(json.dumps(doc))           # Python writes NaN / Infinity, and reads them back
    with pytest.raises(ValueError, match="is not a finite number") as exc:
        load_case_ref(str(f))
    assert str(f) in str(exc.value) and f"field '{field}'" in str(exc.value)
    # hil run: the checker refuses it before anything flies
    refused(hil("run", str(scenario_on(tmp_path, str(f))), "--link", "mavlink",
                "--out", str(tmp_path / "o")), str(f), f"field '{field}'", "finite")


def test_a_case_file_failing_its_own_checks_names_the_file(tmp_path: Path) -> None:
    doc = case_doc()
    doc["state_space"]["a"][0][0] = 1e999          # json reads it as inf
    f = tmp_path / "big.json"
    f.write_text(json.dumps(doc).replace("Infinity", "1e999"))
    with pytest.raises(ValueError, match=r"state_space\.a") as exc:
        load_case_ref(str(f))
    assert str(f) in str(exc.value)
    doc = case_doc()
    doc["mode_tip_m"] = doc["mode_tip_m"][:-1]
    f.write_text(json.dumps(doc))
    with pytest.raises(ValueError, match="mode_tip_m") as exc:
        load_case_ref(str(f))
    assert str(f) in str(exc.value)


@pytest.mark.parametrize("value", ["inf", "nan", "1e999"])
def test_a_wing_toml_with_a_non_finite_number_is_refused(tmp_path: Path, value: str) -> None:
    wing = tmp_path / "w.toml"
    wing.write_text(GOLAND.replace("mass_per_length_kg_m = 35.71",
                                   f"mass_per_length_kg_m = {value}"))
    refused(hil("flutter", str(wing)), f"{wing}:", "field 'wing.mass_per_length_kg_m'", "finite")


# ----------------------------------------------------------------------------- initial state

def test_nan_modal_amplitudes_are_refused_before_flying(tmp_path: Path) -> None:
    """They were flown, a NaN state with its sensors marked valid."""
    p = tmp_path / "nan.toml"
    p.write_text(BASE.replace("[initial]", "[initial]\nmodal_amplitude_m = [0.001, nan]", 1))
    line = next(i for i, t in enumerate(p.read_text().splitlines(), 1) if "nan]" in t)
    refused(hil("run", str(p), "--link", "mavlink", "--out", str(tmp_path / "o")),
            f"{p}:{line}: field 'initial.modal_amplitude_m[1]'", "finite")


def test_an_initial_state_the_case_cannot_take_is_refused_by_the_checker(tmp_path: Path) -> None:
    from hil.scenario import ScenarioError, load_scenario

    many = tmp_path / "many.toml"
    many.write_text(BASE.replace("[initial]", "[initial]\nmodal_amplitude_m = [0.001] * 3", 1)
                    .replace("[0.001] * 3", "[" + ", ".join(["0.001"] * 30) + "]"))
    with pytest.raises(ScenarioError, match="modes") as exc:
        load_scenario(many)
    assert f"{many}:" in str(exc.value) and "field 'initial.modal_amplitude_m'" in str(exc.value)
    # finite amplitudes over a tip displacement per modal unit so small the state overflows
    doc = case_doc()
    doc["mode_tip_m"][0] = 1e-320
    wing = tmp_path / "tiny_tip.json"
    wing.write_text(json.dumps(doc))
    p = scenario_on(tmp_path, str(wing), BASE.replace(
        "[initial]", "[initial]\nmodal_amplitude_m = [0.01]", 1))
    with pytest.raises(ScenarioError, match="not a finite") as exc:
        load_scenario(p)
    assert "field 'initial.modal_amplitude_m[0]'" in str(exc.value)


def test_the_plant_refuses_a_non_finite_initial_state(tmp_path: Path) -> None:
    from plant_server.server import main

    doc = case_doc()
    doc["mode_tip_m"][0] = 1e-320
    wing = tmp_path / "tiny_tip.json"
    wing.write_text(json.dumps(doc))
    cfg = {"case": str(wing), "duration_s": 1.0, "seed": 1, "mode": "lockstep",
           "run_id": "x", "zenoh_connect": "tcp/127.0.0.1:1", "initial_modal_m": [0.01],
           "link": {"kind": "mavlink", "plant_port": 1, "controller_port": 2}}
    path = tmp_path / "cfg.json"
    path.write_text(json.dumps(cfg))
    res = subprocess.run([sys.executable, "-m", "plant_server.server", str(path)], cwd=ROOT,
                         capture_output=True, text=True, timeout=60)
    refused(res, "initial_modal_m", "not finite")
    assert main([str(path)]) == 2


# ----------------------------------------------------------------------------- case paths

SHORT = """
[[expect]]
kind = "max_tip_accel_g"
limit = 5.0
"""


def test_a_relative_case_file_is_taken_from_the_scenario_folder_by_checker_and_plant(
        tmp_path: Path) -> None:
    """The checker took it from the working directory, the plant from the repository."""
    folder = tmp_path / "wings"
    folder.mkdir()
    (folder / "wing.json").write_text(json.dumps(case_doc()))
    head = BASE.split("[[expect]]")[0].replace("duration_s = 8.0", "duration_s = 0.5")
    p = scenario_on(folder, "wing.json", head + SHORT)
    elsewhere = tmp_path / "cwd"
    elsewhere.mkdir()
    out = tmp_path / "o"
    res = hil("run", str(p), "--link", "mavlink", "--open-loop", "--out", str(out),
              cwd=elsewhere)
    assert res.returncode == 0, res.stderr[-3000:]
    cfg = json.loads((out / "plant_config.json").read_text())
    assert cfg["case"] == str(folder / "wing.json")


def test_a_case_file_without_a_controller_model_flies_block_5s_pick(tmp_path: Path) -> None:
    """It passed the checker, then died as a rig failure (ase_rac: unknown case '/...json')."""
    wing = tmp_path / "wing.json"
    wing.write_text(json.dumps(case_doc()))
    head = BASE.split("[[expect]]")[0].replace("duration_s = 8.0", "duration_s = 0.5")
    assert "model" not in head
    p = scenario_on(tmp_path, str(wing), head + SHORT)
    out = tmp_path / "o"
    res = hil("run", str(p), "--link", "mavlink", "--no-reference", "--out", str(out))
    assert res.returncode == 0, res.stderr[-3000:]
    summary = json.loads((out / "summary.json").read_text())
    assert "--case auto " in summary["settings"]["controller_cmd"]


# ----------------------------------------------------------------------------- hil flutter

def _wing(tmp_path: Path, *swaps: tuple[str, str]) -> Path:
    text = GOLAND
    for old, new in swaps:
        assert old in text
        text = text.replace(old, new)
    p = tmp_path / "wing.toml"
    p.write_text(text)
    return p


def test_flutter_refuses_more_modes_than_its_elements_have(tmp_path: Path) -> None:
    """It answered 12 modes when 40 were asked with 4 elements."""
    wing = _wing(tmp_path, ("n_elements = 20", "n_elements = 4"), ("n_modes = 6", "n_modes = 40"))
    refused(hil("flutter", str(wing)), str(wing), "field 'analysis.n_modes'", "only 12",
            "at least 14 elements")


def test_flutter_refuses_a_speed_grid_too_coarse_for_the_modes(tmp_path: Path) -> None:
    """10 speeds over 20-2000 m/s answered 31 m/s (and 'no flutter' elsewhere); a fine grid
    finds Goland's 137 m/s."""
    wing = _wing(tmp_path, ("speed_min_mps = 40.0", "speed_min_mps = 20.0"),
                 ("speed_max_mps = 250.0", "speed_max_mps = 2000.0\nn_speeds = 10"))
    refused(hil("flutter", str(wing)), str(wing), "field 'analysis.n_speeds'", "too coarse",
            "twice as fine")
    # the same wing on a coarse grid that gives the fine grid's answer is answered
    wing = _wing(tmp_path, ("speed_min_mps = 40.0", "speed_min_mps = 20.0"),
                 ("speed_max_mps = 250.0", "speed_max_mps = 250.0\nn_speeds = 10"))
    res = hil("flutter", str(wing), "--json")
    assert res.returncode == 0, res.stderr
    assert json.loads(res.stdout)["flutter"][0]["speed_mps"] == pytest.approx(137.0, rel=0.02)


def test_flutter_refuses_non_physical_magnitudes(tmp_path: Path) -> None:
    """A 1e-30 kg/m wing answered 0.0 Hz modes and 'no flutter'."""
    wing = _wing(tmp_path, ("mass_per_length_kg_m = 35.71", "mass_per_length_kg_m = 1e-30"))
    line = next(i for i, t in enumerate(wing.read_text().splitlines(), 1)
                if t.startswith("inertia_per_length_kg_m"))
    refused(hil("flutter", str(wing)), f"{wing}:{line}: field 'wing.inertia_per_length_kg_m'",
            "radius of gyration", "not a physical section")
    wing = _wing(tmp_path, ("speed_max_mps = 250.0", "speed_max_mps = 30.0"))
    refused(hil("flutter", str(wing)), "field 'analysis'", "speed_max_mps must be above")


# ----------------------------------------------------------------------------- controller params

@pytest.mark.parametrize(("params", "field", "says"), [
    ("kappa = 1.0", "kappa", "outside (0, 1)"),
    ("kapa = 0.5", "kapa", "did you mean 'KAPPA'"),
    ("window = 16.5", "window", "an integer in [4, 32]"),
    ("guard_trust = 0.5", "guard_trust", "0 or 1"),
    ("dt = 0.0125", "dt", "read-only"),
    ("u_limit_deg = 31.0", "u_limit_deg", "outside (0, 30]"),
    ("switch_on_g = 1.5, osc_g = 2.0", "osc_g", "OSC_G <= SWITCH_ON_G"),
])
def test_a_bad_controller_parameter_is_refused_by_the_checker(
        tmp_path: Path, params: str, field: str, says: str) -> None:
    from hil.scenario import ScenarioError, load_scenario

    p = tmp_path / "p.toml"
    p.write_text(BASE.replace("params = { switch_on_g = 1.5, osc_g = 1.5 }",
                              f"params = {{ {params} }}"))
    line = next(i for i, t in enumerate(p.read_text().splitlines(), 1) if "params = {" in t)
    with pytest.raises(ScenarioError) as exc:
        load_scenario(p)
    assert f"{p}:{line}: field 'controller.params.{field}'" in str(exc.value)
    assert says in str(exc.value)


def test_a_bad_controller_parameter_is_exit_2_before_flying(tmp_path: Path) -> None:
    """ase_rac refused it at start, and the rig said so only after the 12 s engage timeout."""
    p = tmp_path / "p.toml"
    p.write_text(BASE.replace("osc_g = 1.5 }", "osc_g = 1.5, kappa = 1.0 }"))
    refused(hil("run", str(p), "--link", "mavlink", "--out", str(tmp_path / "o")),
            "field 'controller.params.kappa'", "outside (0, 1)")
    assert not (tmp_path / "o").exists()         # refused before anything flew


def test_a_bad_parameter_in_the_run_overrides_is_refused_too() -> None:
    from hil.scenario import ScenarioError, load_scenario, with_overrides

    scn = load_scenario(ROOT / "scenarios" / "lco_case1.toml")
    with pytest.raises(ScenarioError, match=r"controller\.params\.fade_time_s.*outside"):
        with_overrides(scn, params={"fade_time_s": 0.0})


def test_the_checkers_parameter_table_is_the_firmwares() -> None:
    """hil.controller_params against firmware_c/src/link/param_table.c, entry by entry."""
    import re

    from hil import controller_params as cp

    src = (ROOT / "firmware_c" / "src" / "link" / "param_table.c").read_text()
    body = src[src.index("static const prm_entry table[] = {"):]
    body = body[:body.index("};")]
    consts = {"TIP_G_MAX": cp.TIP_G_MAX, "BIG": cp.BIG, "DT_80HZ": cp.DT,
              "GROWTH_WINDOW_MAX_S": cp.GROWTH_WINDOW_MAX_S, "(double)RAC_S_MAX": 32.0,
              "(double)RAC_STFA_N_MAX": 64.0}

    def num(tok: str) -> float:
        tok = tok.strip()
        return consts[tok] if tok in consts else float(tok)

    whens = {"PRM_WHEN_NOW": "now", "PRM_WHEN_SWITCH_ON": "switch-on",
             "PRM_WHEN_DISENGAGED": "disengaged", "PRM_WHEN_NEVER": "read-only"}

    def alias(tok: str) -> str | None:
        return None if tok.strip() == "NULL" else tok.strip().strip('"')

    firmware = []
    for m in re.finditer(r"^\s*(REAL|U16|FLAG|ULIMIT)\((.*?)\),?\s*$", body, re.M | re.S):
        args = [a.strip() for a in m.group(2).replace("\n", " ").split(",")]
        if m.group(1) == "REAL":
            name, _field, when, lo, lo_open, hi, hi_open = args
            kind = "read-only" if when == "PRM_WHEN_NEVER" else "real"
            firmware.append((name.strip('"'), None, kind, num(lo), lo_open == "OPEN", num(hi),
                             hi_open == "OPEN", whens[when]))
        elif m.group(1) == "U16":
            name, al, _field, when, lo, hi = args
            firmware.append((name.strip('"'), alias(al), "integer", num(lo), False, num(hi),
                             False, whens[when]))
        elif m.group(1) == "FLAG":
            name, al, _field, when = args
            firmware.append((name.strip('"'), alias(al), "flag", 0.0, False, 1.0, False,
                             whens[when]))
        else:
            firmware.append((f"U_LIMIT_{args[0].strip(chr(34))}_DEG", None, "real", 0.0, True,
                             30.0, False, "now"))   # ULIMIT: PRM_WHEN_NOW
    mine = [(p.name, p.alias, p.kind, p.lo, p.lo_open, p.hi, p.hi_open, p.when)
            for p in cp.TABLE]
    assert len(firmware) == 41
    assert mine == [(n, a, k, pytest.approx(lo), lo_o, pytest.approx(hi), hi_o, w)
                    for n, a, k, lo, lo_o, hi, hi_o, w in firmware]
    # the port's two read-only entries after the table (port/linux/app.c)
    app = (ROOT / "firmware_c" / "port" / "linux" / "app.c").read_text()
    assert re.findall(r'put_id\(out->id, "(\w+)"\)', app) == list(cp.PORT_EXTRA)


def test_parameter_ids_follow_the_mavlink_convention_and_any_case_is_the_same() -> None:
    """Upper-case ids of at most 16 characters (MAVProxy, ArduPilot and PX4 work in upper
    case: issue 22), unique in any case; a name written in any case is that parameter."""
    import re

    from hil import controller_params as cp

    ids = [p.name for p in cp.TABLE] + list(cp.PORT_EXTRA)
    assert all(re.fullmatch(r"[A-Z][A-Z0-9_]{0,15}", i) for i in ids), ids
    assert len({i.upper() for i in ids}) == len(ids)
    for p in cp.TABLE:
        assert cp.lookup(p.name) is p and cp.lookup(p.name.lower()) is p
        if p.alias is not None:
            assert len(p.alias) > 16 and cp.lookup(p.alias.upper()) is p
    assert cp.lookup("Osc_G") is cp.lookup("osc_g") is cp.TABLE[6]
    assert cp.lookup("osc_g ") is None and cp.lookup("osc") is None
    assert cp.lookup("u_limit_deg") is cp.lookup("U_LIMIT_DEG") is cp.ALL_SURFACES
    # the checker in either case: the cross rule, a range, an unknown name's hint
    assert [n for n, _ in cp.problems({"OSC_G": 2.0})] == ["OSC_G"]
    assert [n for n, _ in cp.problems({"osc_g": 2.0, "SWITCH_ON_G": 2.5})] == []
    assert [n for n, _ in cp.problems({"Kappa": 1.0})] == ["Kappa"]
    assert "did you mean 'OSC_G'" in dict(cp.problems({"osc_gg": 0.1}))["osc_gg"]
    assert "written twice" in dict(cp.problems({"osc_g": 0.1, "OSC_G": 0.2}))["OSC_G"]
    assert "written twice" in dict(cp.problems({"guard_trust": 1, "guard_bound_adaptation": 0}))[
        "guard_bound_adaptation"]


# ----------------------------------------------------------------------------- --out reuse

def _previous_run(out: Path) -> None:
    """A folder as a failed run leaves it, plus a file no run writes."""
    (out / "plots").mkdir(parents=True)
    (out / "plots" / "stale.png").write_bytes(b"old")
    (out / "open_loop").mkdir()
    (out / "open_loop" / "timeseries.csv").write_text("old\n")
    (out / "report.html").write_text("the last run's report")
    (out / "summary.json").write_text("{}")
    (out / "notes.txt").write_text("mine")


def test_a_non_empty_out_is_refused_unless_force(tmp_path: Path) -> None:
    """A reused --out kept the previous run's report.html beside the new failed summary."""
    out = tmp_path / "o"
    _previous_run(out)
    scn = str(ROOT / "scenarios" / "faults" / "doublet.toml")
    refused(hil("run", scn, "--link", "mavlink", "--out", str(out)),
            f"--out {out} is not empty", "--force")
    assert (out / "report.html").read_text() == "the last run's report"
    # --force with a bad scenario: refused before the folder is touched
    bad = tmp_path / "bad.toml"
    bad.write_text(BASE.replace("duration_s = 8.0", "duration_s = -1.0"))
    refused(hil("run", str(bad), "--link", "mavlink", "--out", str(out), "--force"),
            "field 'scenario.duration_s'")
    assert (out / "report.html").is_file()


def test_force_clears_the_previous_runs_outputs_and_keeps_other_files(tmp_path: Path) -> None:
    from hil.run import RUN_OUTPUTS, claim_out_dir

    out = tmp_path / "o"
    _previous_run(out)
    claim_out_dir(out, force=True)
    assert sorted(p.name for p in out.iterdir()) == ["notes.txt"]
    claim_out_dir(tmp_path / "new", force=False)          # a new or empty folder is taken
    # a real run's folder holds nothing but RUN_OUTPUTS (what --force clears)
    head = BASE.split("[[expect]]")[0].replace("duration_s = 8.0", "duration_s = 0.5")
    p = tmp_path / "short.toml"
    p.write_text(head + SHORT)
    _previous_run(out := tmp_path / "again")
    res = hil("run", str(p), "--link", "mavlink", "--out", str(out), "--force")
    assert res.returncode == 0, res.stderr[-3000:]
    assert not (out / "plots" / "stale.png").exists()
    assert "the last run's report" not in (out / "report.html").read_text()
    assert (out / "notes.txt").read_text() == "mine"
    assert {p.name for p in out.iterdir()} - {"notes.txt"} <= set(RUN_OUTPUTS)
    assert {p.name for p in (out / "open_loop").iterdir()} <= set(RUN_OUTPUTS)


def test_hil_suite_refuses_a_non_empty_out_unless_force(tmp_path: Path) -> None:
    bad = tmp_path / "broken.toml"        # bad input: the suite reports it, flies nothing
    bad.write_bytes(b'[scenario]\nname = "x"\n# r\xe9sum\xe9\n')
    out = tmp_path / "suite"
    (out / "broken").mkdir(parents=True)
    (out / "broken" / "report.html").write_text("the last run's report")
    (out / "index.html").write_text("the last index")
    (out / "notes.txt").write_text("mine")
    refused(hil("suite", str(bad), "--out", str(out)), f"--out {out} is not empty", "--force")
    assert (out / "index.html").read_text() == "the last index"
    res = hil("suite", str(bad), "--out", str(out), "--force")
    assert res.returncode == 2 and "Traceback" not in res.stderr       # the broken file's row
    assert "the last index" not in (out / "index.html").read_text()
    assert not (out / "broken" / "report.html").exists()
    assert (out / "notes.txt").read_text() == "mine"


# ----------------------------------------------------------------------------- expectations

def test_a_scenario_without_expectations_is_refused_unless_it_says_so(tmp_path: Path) -> None:
    """It passed whatever flew: a run judged by nothing reads as a PASS."""
    head = BASE.split("[[expect]]")[0].replace("duration_s = 8.0", "duration_s = 0.5")
    bare = tmp_path / "bare.toml"
    bare.write_text(head)
    refused(hil("run", str(bare), "--link", "mavlink", "--out", str(tmp_path / "o1")),
            "bare.toml", "field 'expect'", "no [[expect]]", "expect_nothing = true")
    assert not (tmp_path / "o1" / "summary.json").exists()
    # said so: flown, judged by nothing, and the summary says there was nothing to judge
    meant = tmp_path / "meant.toml"
    meant.write_text(head.replace("\n[scenario]\n", "\n[scenario]\nexpect_nothing = true\n", 1))
    out = tmp_path / "o2"
    res = hil("run", str(meant), "--link", "mavlink", "--no-reference", "--out", str(out))
    assert res.returncode == 0, res.stderr[-3000:]
    assert json.loads((out / "summary.json").read_text())["expectations"] == []
    # both at once is a contradiction, named by its line
    both = tmp_path / "both.toml"
    both.write_text(meant.read_text() + SHORT)
    refused(hil("run", str(both), "--link", "mavlink", "--out", str(tmp_path / "o3")),
            "both.toml:", "scenario.expect_nothing", "1 [[expect]]")


def test_the_docs_parameter_table_is_generated_from_the_checkers_table() -> None:
    """docs/linux_port.md section 4 is tools/param_table.py's output (make check-generated):
    a parameter, range or default changed here and not there fails."""
    import subprocess
    import sys

    tool = ROOT / "tools" / "param_table.py"
    r = subprocess.run([sys.executable, str(tool), "--check"], capture_output=True, text=True,
                       check=False)
    assert r.returncode == 0, r.stderr
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        import param_table
    finally:
        sys.path.remove(str(ROOT / "tools"))
    doc = (ROOT / "docs" / "linux_port.md").read_text()
    assert "| 6 | `OSC_G` | REAL32 | (0, 32.767], <= `SWITCH_ON_G` | 0.2 | now |" in doc
    stale = doc.replace("| 1 | `WINDOW` | UINT16 | [4, 32] | 32 |",
                        "| 1 | `window` | UINT16 | [4, 32] | 32 |")
    assert stale != doc and param_table.render(stale) == doc


def test_a_run_override_replaces_the_scenarios_parameter_in_any_case() -> None:
    """`hil run --param OSC_G=0.3` over a scenario's ``osc_g = 1.5``: one parameter, the
    override's value (not "written twice")."""
    from hil.scenario import load_scenario, with_overrides

    scn = load_scenario(ROOT / "scenarios" / "lco_case1.toml")
    assert "osc_g" in scn.controller.params
    new = with_overrides(scn, params={"OSC_G": 0.3, "Guard_Bound_Adaptation": 0})
    assert new.controller.params["OSC_G"] == 0.3 and "osc_g" not in new.controller.params
    assert new.controller.params["Guard_Bound_Adaptation"] == 0
    assert {k: v for k, v in new.controller.params.items()
            if k not in ("OSC_G", "Guard_Bound_Adaptation")} == {
        k: v for k, v in scn.controller.params.items() if k != "osc_g"}
