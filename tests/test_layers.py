"""The layering rules of docs/architecture.md, checked on the source (a new back-arrow fails).

Layers, lowest first; each imports only those below it:
  ase_wire (the wire contract) -> plant_server (the aircraft) -> rac (the controller's Python
  side) -> hil (the rig).
Inside hil the record analysis never imports the orchestration. Project imports stand at
module top (the dependency graph is what the file says); only heavy optional dependencies
may be imported inside a function, with a comment why. No module reads another module's
underscore names. The graph of project modules has no circle.
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("ase_wire", "plant_server", "rac", "hil")
ALLOWED = {
    "ase_wire": {"ase_wire"},
    "plant_server": {"ase_wire", "plant_server"},
    "rac": {"ase_wire", "plant_server", "rac"},
    "hil": {"ase_wire", "plant_server", "rac", "hil"},
}
HIL_ANALYSIS = {"hil.metrics", "hil.timeseries", "hil.judge", "hil.query", "hil.report",
                "hil.rbf_baseline", "hil.scenario"}
"""The rig's record analysis (schema, metrics, queries, verdict, report)."""
HIL_ORCHESTRATION = {"hil.run", "hil.suite", "hil.cli", "hil.pytest_plugin", "hil.vmlane",
                     "hil.controller_process", "hil.ports", "hil.recorder", "hil.cpu_pinning"}
LAZY_OK = {"matplotlib", "can", "zenoh", "ray", "pyNastran"}
"""Heavy optional dependencies a function may import (with a comment saying why)."""


@dataclass(frozen=True)
class Import:
    module: str          # the importing module, dotted
    path: Path
    line: int
    target: str          # the imported module, dotted (for `from a import b`: a.b if a
    names: tuple[str, ...]  # module b exists, else a), and the names taken
    in_function: bool


def _module_name(path: Path) -> str:
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _is_module(dotted: str) -> bool:
    p = ROOT.joinpath(*dotted.split("."))
    return p.with_suffix(".py").is_file() or (p / "__init__.py").is_file()


def _sources(roots: tuple[str, ...] = PACKAGES) -> Iterator[Path]:
    for root in roots:
        for p in sorted((ROOT / root).rglob("*.py")):
            if "generated" not in p.relative_to(ROOT).parts:
                yield p


def _imports(path: Path) -> Iterator[Import]:
    mod = _module_name(path)
    tree = ast.parse(path.read_text(), str(path))

    def walk(node: ast.AST, in_fn: bool) -> Iterator[Import]:
        for ch in ast.iter_child_nodes(node):
            fn = in_fn or isinstance(ch, ast.FunctionDef | ast.AsyncFunctionDef | ast.Lambda)
            if isinstance(ch, ast.Import):
                for a in ch.names:
                    yield Import(mod, path, ch.lineno, a.name, (), in_fn)
            elif isinstance(ch, ast.ImportFrom) and ch.module and ch.level == 0:
                for a in ch.names:
                    sub = f"{ch.module}.{a.name}"
                    target = sub if _is_module(sub) else ch.module
                    yield Import(mod, path, ch.lineno, target, (a.name,), in_fn)
            yield from walk(ch, fn)

    yield from walk(tree, False)


def _project(target: str) -> str | None:
    top = target.split(".")[0]
    return top if top in PACKAGES else None


ALL = [imp for p in _sources() for imp in _imports(p)]


def _where(imp: Import) -> str:
    return f"{imp.path.relative_to(ROOT)}:{imp.line}: {imp.module} imports {imp.target}"


@pytest.mark.parametrize("layer", PACKAGES)
def test_each_layer_imports_only_the_layers_below(layer: str) -> None:
    bad = [_where(i) for i in ALL if i.module.split(".")[0] == layer
           and (p := _project(i.target)) is not None and p not in ALLOWED[layer]]
    assert not bad, "back-arrows:\n" + "\n".join(bad)


def test_the_rigs_analysis_never_imports_its_orchestration() -> None:
    bad = [_where(i) for i in ALL if i.module in HIL_ANALYSIS and i.target in HIL_ORCHESTRATION]
    assert not bad, "\n".join(bad)


def test_project_imports_stand_at_module_top() -> None:
    bad = [_where(i) for i in ALL if i.in_function and _project(i.target)]
    assert not bad, "imports inside functions hide the dependency graph:\n" + "\n".join(bad)


def test_only_heavy_optional_dependencies_are_imported_lazily_with_a_reason() -> None:
    bad = []
    for i in ALL:
        if not i.in_function:
            continue
        if i.target.split(".")[0] not in LAZY_OK:
            bad.append(_where(i) + " (not a heavy optional dependency)")
            continue
        lines = i.path.read_text().splitlines()
        near = " ".join(lines[max(0, i.line - 3):i.line])
        if "#" not in near:
            bad.append(_where(i) + " (no comment saying why it is lazy)")
    assert not bad, "\n".join(bad)


def test_no_module_reads_another_modules_underscore_names() -> None:
    bad = [_where(i) + f" ({', '.join(i.names)})" for i in ALL
           if _project(i.target) and any(n.startswith("_") and not n.startswith("__")
                                         for n in i.names)]
    for path in _sources():
        tree = ast.parse(path.read_text())
        aliases = {}
        for node in ast.walk(tree):   # `import a.b as m` / `from a import b` (b a module)
            if isinstance(node, ast.Import):
                for a in node.names:
                    if _project(a.name):
                        aliases[a.asname or a.name.split(".")[0]] = a.name
            elif isinstance(node, ast.ImportFrom) and node.module and _project(node.module):
                for a in node.names:
                    if _is_module(f"{node.module}.{a.name}"):
                        aliases[a.asname or a.name] = f"{node.module}.{a.name}"
        for node in ast.walk(tree):
            if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                    and node.value.id in aliases and node.attr.startswith("_")
                    and not node.attr.startswith("__")):
                bad.append(f"{path.relative_to(ROOT)}:{node.lineno}: "
                           f"{aliases[node.value.id]}.{node.attr}")
    assert not bad, "\n".join(bad)


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(n: str) -> list[str] | None:
        state[n] = 1
        stack.append(n)
        for m in sorted(graph.get(n, ())):
            if state.get(m) == 1:
                return [*stack[stack.index(m):], m]
            if m not in state and (found := visit(m)):
                return found
        stack.pop()
        state[n] = 2
        return None

    for n in sorted(graph):
        if n not in state and (found := visit(n)):
            return found
    return None


def test_the_module_graph_has_no_circle() -> None:
    graph: dict[str, set[str]] = {}
    for i in ALL:
        if _project(i.target) and i.target != i.module:
            # a package's __init__ is not an edge into its own submodules' way back
            if i.module and i.target.startswith(i.module + "."):
                continue
            graph.setdefault(i.module, set()).add(i.target)
    cyc = _cycle(graph)
    assert cyc is None, "import circle: " + " -> ".join(cyc or [])


def test_the_rules_can_fail() -> None:
    """The checks see a back-arrow, a lazy project import and a circle when there is one."""
    fake = Import("plant_server.server", ROOT / "plant_server" / "server.py", 1, "hil.run",
                  ("RunOptions",), True)
    assert _project(fake.target) not in ALLOWED["plant_server"]
    assert fake.in_function and _project(fake.target)
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": {"c"}}) is None
