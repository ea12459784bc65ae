"""Property-based fuzzing (hypothesis) of the three input parsers a user feeds (issue 21,
deliverable 6): the scenario parser (hil/scenario.py), the wing-file parser
(plant_server/aeroelastic/wingfile.py) and the case loader (plant_server/case.py).

The bad-input contract (docs/quality.md "Fuzzing"): whatever the file holds, any byte string
or a real file made structurally wrong (a value of another type, a key removed or added, a
table turned into a list, NaN, huge numbers, nesting), the loader either accepts it or
raises its module's own error, ScenarioError, WingFileError or ValueError, with a message
naming the file, so the CLI says it and exits 2; never another exception (a traceback,
exit 1). The seeds are the committed scenarios, examples/goland.toml and the model
database's cases.

Bounded for `make test`: ASE_FUZZ_EXAMPLES examples per test (default 60, about a second or
two each); ASE_FUZZ_PROFILE=long runs 2000 each (minutes), e.g.
    ASE_FUZZ_PROFILE=long .venv/bin/pytest -q tests/test_fuzz_parsers.py
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import tomllib
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hil.scenario import ScenarioError, load_scenario
from plant_server.aeroelastic.wingfile import WingFileError, load_wing
from plant_server.case import DATA_DIR, load_case_ref

ROOT = Path(__file__).resolve().parents[1]
_LONG = os.environ.get("ASE_FUZZ_PROFILE", "") == "long"
EXAMPLES = int(os.environ.get("ASE_FUZZ_EXAMPLES", "2000" if _LONG else "60"))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                       HealthCheck.function_scoped_fixture])

SCENARIOS = sorted((ROOT / "scenarios").glob("*.toml")) + \
    sorted((ROOT / "scenarios" / "faults").glob("*.toml"))
SCENARIO_DOCS = [tomllib.loads(p.read_text()) for p in SCENARIOS]
WING_DOC = tomllib.loads((ROOT / "examples" / "goland.toml").read_text())
CASE_DOCS = [json.loads((DATA_DIR / f"{n}.json").read_text())
             for n in ("lco_case1", "damage_case2", "lco_rbf")]


# ---- documents back to text ---------------------------------------------------------------

def _toml_value(v: Any) -> str:
    """One value as TOML (inline tables and arrays: any nesting stays one line)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf") if math.isinf(v) \
            else repr(v)
    if isinstance(v, str):
        return json.dumps(v)          # a JSON string is a TOML basic string (\\uXXXX escapes)
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{json.dumps(k)} = {_toml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(type(v))


def to_toml(doc: dict[str, Any]) -> str:
    return "".join(f"{json.dumps(k)} = {_toml_value(v)}\n" for k, v in doc.items())


def test_the_toml_writer_round_trips_every_seed() -> None:
    for doc in [*SCENARIO_DOCS, WING_DOC]:
        assert tomllib.loads(to_toml(doc)) == doc


# ---- structured mutations -----------------------------------------------------------------

def _leaf_values(toml: bool) -> st.SearchStrategy[Any]:
    scalars = st.one_of(
        st.booleans(), st.integers(min_value=-2**70, max_value=2**70),
        st.floats(allow_nan=True, allow_infinity=True),
        st.sampled_from([0, -1, 1e308, -1e-320, 2**63, 1e30, 0.0, -0.0]),
        st.text(max_size=12), st.sampled_from(["", "auto", "lco_case1", "x.json", "../x.json",
                                               "/", "nan", "\x00", "é"]))
    if not toml:
        scalars = st.one_of(scalars, st.none())
    return st.recursive(scalars, lambda inner: st.one_of(
        st.lists(inner, max_size=3), st.dictionaries(st.text(max_size=8), inner, max_size=3)),
        max_leaves=6)


def _paths(doc: Any, here: tuple = ()) -> list[tuple]:
    out = [here]
    if isinstance(doc, dict):
        for k, v in doc.items():
            out += _paths(v, (*here, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            out += _paths(v, (*here, i))
    return out


def _get(doc: Any, path: tuple) -> Any:
    for key in path:
        doc = doc[key]
    return doc


@st.composite
def mutated(draw: st.DrawFn, seeds: list[dict[str, Any]], toml: bool) -> dict[str, Any]:
    """A seed document with 1..3 structural mutations."""
    doc = json.loads(json.dumps(draw(st.sampled_from(seeds))))    # a deep copy
    for _ in range(draw(st.integers(min_value=1, max_value=3))):
        path = draw(st.sampled_from(_paths(doc)[1:]))
        parent, key = _get(doc, path[:-1]), path[-1]
        op = draw(st.sampled_from(["replace", "replace", "delete", "add", "wrap", "nest"]))
        if op == "replace":
            parent[key] = draw(_leaf_values(toml))
        elif op == "delete" and isinstance(parent, dict):
            del parent[key]
        elif op == "add" and isinstance(parent, dict):
            parent[draw(st.text(min_size=1, max_size=10))] = draw(_leaf_values(toml))
        elif op == "wrap":
            parent[key] = [parent[key]]
        elif op == "nest":
            v: Any = parent[key]
            for _ in range(draw(st.integers(min_value=1, max_value=40))):
                v = [v]
            parent[key] = v
    return doc


# ---- the contract ---------------------------------------------------------------------------

def _check(load: Callable[[Path], Any], error: type[Exception], path: Path,
           field: bool = False) -> None:
    """The loader accepts the file or raises `error` naming it (and a field, for a document
    that is valid TOML or JSON: `field`); nothing else escapes."""
    try:
        load(path)
    except error as exc:
        assert str(path) in str(exc), str(exc)
        if field:
            assert "field '" in str(exc) or "not valid TOML" in str(exc), str(exc)
        return
    except Exception as exc:      # the point: no other exception type escapes
        text = path.read_bytes()[:3000]
        pytest.fail(f"{type(exc).__name__} escaped, not {error.__name__}: {exc!r}\n{text!r}")


def _file(folder: Path, name: str, data: bytes) -> Path:
    p = folder / name
    p.write_bytes(data)
    return p


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("fuzz")


def _case(path: Path) -> Any:
    return load_case_ref(str(path))


# any bytes: random, and random edits of a real file's bytes
def _bytes_like(seed: bytes) -> st.SearchStrategy[bytes]:
    edits = st.tuples(st.integers(min_value=0, max_value=len(seed)),
                      st.integers(min_value=0, max_value=64), st.binary(max_size=16))

    def edit(pos_len_data: tuple[int, int, bytes]) -> bytes:
        pos, cut, data = pos_len_data
        return seed[:pos] + data + seed[pos + cut:]
    return st.one_of(st.binary(max_size=512), edits.map(edit))


_SCN_BYTES = SCENARIOS[0].read_bytes()
_WING_BYTES = (ROOT / "examples" / "goland.toml").read_bytes()
_CASE_BYTES = (DATA_DIR / "lco_case1.json").read_bytes()


@FUZZ
@given(data=_bytes_like(_SCN_BYTES))
def test_a_scenario_file_of_any_bytes_is_a_scenario_error(folder: Path, data: bytes) -> None:
    _check(load_scenario, ScenarioError, _file(folder, "bytes.toml", data))


@FUZZ
@given(doc=mutated(SCENARIO_DOCS, toml=True))
def test_a_wrongly_structured_scenario_is_a_scenario_error_naming_the_field(
        folder: Path, doc: dict[str, Any]) -> None:
    path = _file(folder, "structured.toml", to_toml(doc).encode())
    _check(load_scenario, ScenarioError, path, field=True)


@FUZZ
@given(data=_bytes_like(_WING_BYTES))
def test_a_wing_file_of_any_bytes_is_a_wing_file_error(folder: Path, data: bytes) -> None:
    _check(load_wing, WingFileError, _file(folder, "bytes_wing.toml", data))


@FUZZ
@given(doc=mutated([WING_DOC], toml=True))
def test_a_wrongly_structured_wing_file_is_a_wing_file_error_naming_the_field(
        folder: Path, doc: dict[str, Any]) -> None:
    path = _file(folder, "structured_wing.toml", to_toml(doc).encode())
    _check(load_wing, WingFileError, path, field=True)


@FUZZ
@given(data=_bytes_like(_CASE_BYTES))
def test_a_case_file_of_any_bytes_is_a_value_error(folder: Path, data: bytes) -> None:
    _check(_case, ValueError, _file(folder, "bytes_case.json", data))


@FUZZ
@given(doc=mutated(CASE_DOCS, toml=False))
def test_a_wrongly_structured_case_file_is_a_value_error(
        folder: Path, doc: dict[str, Any]) -> None:
    _check(_case, ValueError, _file(folder, "structured_case.json",
                                    json.dumps(doc, allow_nan=True).encode()))


# ---- what the fuzzing found (regressions) ---------------------------------------------------

@pytest.mark.parametrize(("load", "error", "name", "data"), [
    # a wing file that is not UTF-8: was a bare UnicodeDecodeError naming no file
    (load_wing, WingFileError, "latin1.toml", "[wing]\nsemi_span_m = 6.0 # é\n".encode("latin-1")),
    # nesting deeper than Python's recursion limit: was a RecursionError traceback
    (load_wing, WingFileError, "deep.toml", b"[wing]\nchord_m = " + b"[" * 5000),
    (load_scenario, ScenarioError, "deep.toml", b"[scenario]\nname = " + b"[" * 5000),
    (_case, ValueError, "deep.json", b"[" * 100000),
    (_case, ValueError, "deep2.json", b'{"format": "ase-hil-case/1", "name": '
     + b"[" * 100000 + b"]" * 100000 + b"}"),
])
def test_the_parsers_refuse_what_the_fuzzing_found(tmp_path: Path, load: Callable[[Path], Any],
                                                   error: type[Exception], name: str,
                                                   data: bytes) -> None:
    path = _file(tmp_path, name, data)
    with pytest.raises(error) as info:
        load(path)
    assert type(info.value) is error          # the module's own type, not a subclass
    assert str(path) in str(info.value)


@pytest.mark.parametrize(("args", "name", "data"), [
    (("flutter",), "latin1.toml", "[wing]\nchord_m = 1.0 # \xe9\n".encode("latin-1")),
    (("flutter",), "deep.toml", b"[wing]\nchord_m = " + b"[" * 5000),
    (("run",), "deep.toml", b"[scenario]\nname = " + b"[" * 5000),
])
def test_the_cli_says_what_the_fuzzing_found_and_exits_2(tmp_path: Path, args: tuple[str, ...],
                                                         name: str, data: bytes) -> None:
    path = _file(tmp_path, name, data)
    res = subprocess.run([sys.executable, "-m", "hil.cli", *args, str(path)], cwd=ROOT,
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 2, (res.returncode, res.stderr[-2000:])
    assert "Traceback" not in res.stderr, res.stderr[-3000:]
    assert str(path) in res.stderr, res.stderr[-2000:]


@pytest.mark.parametrize("depth", [100, 400, 900])
def test_a_case_nested_near_the_recursion_limit_is_a_value_error(tmp_path: Path,
                                                                 depth: int) -> None:
    """Nested arrays where numbers are expected, at depths json.load takes: a ValueError
    naming the file, whatever walks the document (the non-finite check, numpy)."""
    doc = json.loads(json.dumps(CASE_DOCS[0]))
    v: Any = 1.0
    for _ in range(depth):
        v = [v]
    doc["friction"] = v
    path = _file(tmp_path, "nested.json", json.dumps(doc).encode())
    with pytest.raises(ValueError) as info:
        load_case_ref(str(path))
    assert str(path) in str(info.value)
