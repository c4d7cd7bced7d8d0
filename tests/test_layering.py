"""The layering rules of docs/ARCHITECTURE.md, checked on the source and at import time."""

from __future__ import annotations

import ast
import pathlib
import re
import subprocess
import sys
import tokenize

PKG = pathlib.Path(__file__).resolve().parents[1] / "lexsumo"
SUMO_MODULES = {"libsumo", "traci", "sumolib", "sumo"}
GENERIC = {"rulebook.py", "solvers.py", "linesearch.py", "schedules.py", "scalarise.py",
           "descent.py", "preemptive.py"}
DRIVING_WORDS = re.compile(r"(vehicle|lane|pedestrian|(?<!lex)sumo|traffic)")
DRIVING_NO_SUMO = {"dynamics.py", "scene.py", "planner.py", "offline.py"}


def _imports(path: pathlib.Path) -> set[str]:
    tree = ast.parse(path.read_text(), filename=str(path))
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module.split(".")[0] if not node.module.startswith("lexsumo") else
                      node.module)
    return names


def _identifiers(path: pathlib.Path) -> set[str]:
    """Names used in the code (docstrings and comments may mention what the core is not)."""
    with path.open("rb") as fh:
        return {t.string for t in tokenize.tokenize(fh.readline) if t.type == tokenize.NAME}


def test_only_sumo_package_imports_sumo() -> None:
    offenders = []
    for path in PKG.rglob("*.py"):
        rel = path.relative_to(PKG)
        if rel.parts[0] == "sumo":
            continue
        bad = _imports(path) & SUMO_MODULES
        if bad:
            offenders.append(f"{rel}: {sorted(bad)}")
    assert not offenders, "SUMO imported outside lexsumo/sumo/: " + "; ".join(offenders)


def test_generic_core_knows_nothing_of_driving() -> None:
    for name in GENERIC:
        path = PKG / name
        if not path.exists():
            continue
        imported = _imports(path)
        lexsumo_deps = {m for m in imported if m.startswith("lexsumo")}
        allowed = {"lexsumo", "lexsumo._config"} | {f"lexsumo.{g[:-3]}" for g in GENERIC}
        assert lexsumo_deps <= allowed, f"{name} imports {sorted(lexsumo_deps - allowed)}"
        words = {w for w in _identifiers(path) if DRIVING_WORDS.search(w.lower())}
        assert not words, f"{name} mentions {sorted(words)}: the core must stay generic"


def test_driving_layer_does_not_import_sumo_package() -> None:
    for path in list((PKG / "rules").rglob("*.py")) + [PKG / n for n in DRIVING_NO_SUMO]:
        if path.exists():
            deps = {m for m in _imports(path) if m.startswith("lexsumo.sumo")}
            assert not deps, f"{path.name} imports {sorted(deps)}"


def test_import_lexsumo_loads_no_sumo_ray_or_matplotlib() -> None:
    code = (
        "import sys, lexsumo, lexsumo.cli; lexsumo.cli.build_parser();"
        "heavy = {'libsumo', 'traci', 'sumolib', 'ray', 'matplotlib'} & set(sys.modules);"
        "print(sorted(heavy))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout + out.stderr
