"""The layering of docs/ARCHITECTURE.md, checked by folder on the source and at import time.

Every folder named here must exist (a rename fails the test instead of silently
passing it), and every rule is checked on every module inside that folder.
"""

from __future__ import annotations

import ast
import pathlib
import re
import subprocess
import sys
import tokenize

import pytest

PKG = pathlib.Path(__file__).resolve().parents[1] / "lexsumo"
STAGES = ("core", "driving", "sumo", "run", "batch", "report", "cli")
SUMO_MODULES = {"libsumo", "traci", "sumolib", "sumo"}
DRIVING_WORDS = re.compile(r"(vehicle|lane|pedestrian|(?<!lex)sumo|traffic)")
# folder -> lexsumo folders it must not import
FORBIDDEN = {
    "core": {"driving", "sumo", "run", "batch", "report", "cli", "bench", "schema"},
    "driving": {"sumo", "run", "batch", "report", "cli", "bench"},
    "report": {"sumo", "run", "batch", "cli", "bench"},
    "sumo": {"run", "batch", "report", "cli", "bench"},
    "run": {"batch", "report", "cli", "bench"},
    "batch": {"report", "cli", "bench"},
}
MAX_TOP_MODULES = 4


def _modules(folder: str) -> list[pathlib.Path]:
    path = PKG / folder
    assert path.is_dir(), f"lexsumo/{folder}/ is missing: the layering names it"
    files = sorted(path.rglob("*.py"))
    assert files, f"lexsumo/{folder}/ holds no module"
    return files


def _imports(path: pathlib.Path) -> set[str]:
    """Dotted names imported by a module (absolute imports, any nesting depth)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
            if node.module.startswith("lexsumo"):
                names.update(f"{node.module}.{a.name}" for a in node.names)
    return names


def _lexsumo_folders(names: set[str]) -> set[str]:
    return {n.split(".")[1] for n in names if n.startswith("lexsumo.") and n.count(".") >= 1}


def _identifiers(path: pathlib.Path) -> set[str]:
    """Names used in the code (docstrings and comments may mention what the core is not)."""
    with path.open("rb") as fh:
        return {t.string for t in tokenize.tokenize(fh.readline) if t.type == tokenize.NAME}


def test_stage_folders_exist_and_top_level_is_small() -> None:
    for stage in STAGES:
        _modules(stage)
    top = sorted(p.name for p in PKG.glob("*.py"))
    assert len(top) <= MAX_TOP_MODULES, f"modules directly in lexsumo/: {top}"


def test_only_sumo_package_imports_sumo() -> None:
    offenders = []
    for path in PKG.rglob("*.py"):
        rel = path.relative_to(PKG)
        if rel.parts[0] == "sumo":
            continue
        bad = {n.split(".")[0] for n in _imports(path)} & SUMO_MODULES
        if bad:
            offenders.append(f"{rel}: {sorted(bad)}")
    assert not offenders, "SUMO imported outside lexsumo/sumo/: " + "; ".join(offenders)


@pytest.mark.parametrize("folder", sorted(FORBIDDEN))
def test_folder_imports_respect_layering(folder: str) -> None:
    offenders = []
    for path in _modules(folder):
        bad = _lexsumo_folders(_imports(path)) & FORBIDDEN[folder]
        if bad:
            offenders.append(f"{path.relative_to(PKG)} imports {sorted(bad)}")
    assert not offenders, "; ".join(offenders)


def test_generic_core_knows_nothing_of_driving() -> None:
    for path in _modules("core"):
        deps = {n for n in _imports(path) if n.startswith("lexsumo")}
        allowed = {"lexsumo", "lexsumo._config"}
        assert all(d in allowed or d.startswith("lexsumo.core") for d in deps), (
            f"{path.name} imports {sorted(deps)}")
        words = {w for w in _identifiers(path) if DRIVING_WORDS.search(w.lower())}
        assert not words, f"{path.name} mentions {sorted(words)}: the core must stay generic"


def test_no_import_cycle_between_modules() -> None:
    graph: dict[str, set[str]] = {}
    for path in PKG.rglob("*.py"):
        rel = path.relative_to(PKG.parent).with_suffix("")
        name = ".".join(rel.parts).removesuffix(".__init__")
        graph[name] = {n for n in _imports(path) if n.startswith("lexsumo.")}
    names = set(graph)

    def resolve(dep: str) -> str | None:
        while dep and dep not in names:
            dep = dep.rpartition(".")[0]
        return dep or None

    edges = {a: {d for d in map(resolve, deps) if d and d != a and not a.startswith(d + ".")}
             for a, deps in graph.items()}
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(n: str) -> None:
        state[n] = 1
        stack.append(n)
        for m in edges.get(n, ()):  # noqa: B007
            if state.get(m) == 1:
                cycle = stack[stack.index(m):] + [m]
                raise AssertionError("import cycle: " + " -> ".join(cycle))
            if m not in state:
                visit(m)
        stack.pop()
        state[n] = 2

    for n in sorted(edges):
        if n not in state:
            visit(n)


def test_import_lexsumo_loads_no_sumo_ray_or_matplotlib() -> None:
    code = (
        "import sys, lexsumo, lexsumo.cli.main as m; m.build_parser();"
        "heavy = {'libsumo', 'traci', 'sumolib', 'ray', 'matplotlib'} & set(sys.modules);"
        "print(sorted(heavy))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout + out.stderr


MAX_MODULE_LINES = 400
MAX_FUNCTION_LINES = 80


def _own_lines(node: ast.AST) -> int:
    """Lines of a function body, minus those of functions/classes nested inside it."""
    total = node.end_lineno - node.lineno + 1
    for child in ast.walk(node):
        if child is not node and isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef
                                            | ast.ClassDef | ast.Lambda):
            if isinstance(child, ast.Lambda):
                continue
            total -= child.end_lineno - child.lineno + 1
    return total


def test_modules_and_functions_stay_small() -> None:
    long_modules, long_functions = [], []
    for path in sorted(PKG.rglob("*.py")):
        rel = path.relative_to(PKG)
        src = path.read_text()
        if src.count("\n") > MAX_MODULE_LINES:
            long_modules.append(f"{rel} ({src.count(chr(10))} lines)")
        for node in ast.walk(ast.parse(src)):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                n = _own_lines(node)
                if n > MAX_FUNCTION_LINES:
                    long_functions.append(f"{rel}:{node.lineno} {node.name} ({n} lines)")
    assert not long_modules, f"modules over {MAX_MODULE_LINES} lines: {long_modules}"
    assert not long_functions, f"functions over {MAX_FUNCTION_LINES} lines: {long_functions}"


SUMO_CALL = re.compile(r"\.(vehicle|vehicletype|simulation|person|edge|lane|route|trafficlight|"
                       r"gui|polygon|junction)\.(get|set|add|remove|subscribe|unsubscribe|move|"
                       r"copy|slowDown|change)\w*\(|\.simulationStep\(")


def test_sumo_is_called_only_from_the_sumo_package() -> None:
    """Only lexsumo/sumo/ talks to SUMO: no TraCI-style call chains anywhere else."""
    offenders = []
    for path in PKG.rglob("*.py"):
        rel = path.relative_to(PKG)
        if rel.parts[0] == "sumo":
            continue
        for i, line in enumerate(path.read_text().splitlines(), 1):
            if SUMO_CALL.search(line.split("#")[0]):
                offenders.append(f"{rel}:{i}")
    assert not offenders, "SUMO called outside lexsumo/sumo/: " + ", ".join(offenders)
