"""Batch specification: a TOML file expanded into runs (scenarios x methods x seeds x grid).

A spec (``lexsumo batch SPEC.toml``)::

    name = "smoke"                       # optional, default: the spec file's stem
    scenarios = ["jaywalker_feasible.toml", "/abs/path/straight_traffic.toml"]
    methods = ["time-scale", "sumo"]
    seeds = [0, 1, 2]
    duration = 3.0                       # optional: overrides scenario.duration for every run
    runner = "lexsumo.run.api:run_scenario"  # optional: the run function, "module:function"
    allow_runner = true                  # required with a runner other than the default

    [overrides]                          # optional: dotted scenario keys applied to every run
    "planner.starts" = 4

    [grid]                               # optional: dotted keys -> lists (cartesian product)
    "planner.starts" = [4, 8]

A ``runner`` other than the default runs arbitrary code, so it needs ``allow_runner =
true`` in the spec (or ``lexsumo batch --allow-runner``); its module is imported at load.
Seeds are integers in SUMO's range ``[0, 2**31)``.

Every run's scenario is loaded and its overrides, grid values and planner settings
(for every method) validated here, before any run starts.

Scenario paths are relative to the spec file. ``planner.starts = 4`` (a nested TOML
table) and ``"planner.starts" = 4`` (a quoted dotted key) mean the same.

Run ids are stable: ``<scenario-stem>__<method>__s<seed>`` plus ``__g<hash8>`` when the
spec has a grid, the hash being the first 8 hex digits of the SHA-1 of the run's grid
parameters as sorted JSON. Every error is a one-line ``ValueError`` naming the spec file,
the key and what was expected.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from lexsumo.core.solvers import METHODS as _PLANNER_METHODS
from lexsumo.schema import SUMO_METHOD

__all__ = ["METHODS", "DEFAULT_RUNNER", "BatchTask", "BatchSpec", "load_spec", "parse_spec"]

#: the run methods ``lexsumo.run.api.run_scenario`` accepts (planner solvers + SUMO's own driver)
METHODS = (*_PLANNER_METHODS, SUMO_METHOD)
DEFAULT_RUNNER = "lexsumo.run.api:run_scenario"
VALID_KEYS = ("name", "scenarios", "methods", "seeds", "duration", "runner", "allow_runner",
              "overrides", "grid")
_SAFE = re.compile(r"[^A-Za-z0-9_.-]+")


@dataclass(frozen=True)
class BatchTask:
    """One run of a batch (a task for a worker): everything it needs, picklable plain data.

    Not a ``lexsumo.run.spec.RunSpec`` (the validated input of one closed loop, built in
    the worker from the task's scenario file, method, seed and overrides).

    ``params`` are the run's grid values (dotted key -> value); ``overrides`` are all
    the overrides passed to the run function (spec ``overrides`` + ``duration`` + grid).
    """

    run_id: str
    scenario: str  # scenario name used in ids and reports (the file stem)
    scenario_file: str  # absolute path
    method: str
    seed: int
    params: dict[str, Any] = field(default_factory=dict)
    overrides: dict[str, Any] = field(default_factory=dict)
    runner: str = DEFAULT_RUNNER

    @property
    def variant(self) -> str:
        """Grid parameters as ``key=value,...`` (sorted), ``""`` without a grid."""
        return variant_label(self.params)


@dataclass(frozen=True)
class BatchSpec:
    """A parsed spec: its source file, name, runner and the expanded runs (stable order)."""

    path: Path
    name: str
    runner: str
    runs: tuple[BatchTask, ...]
    raw: dict[str, Any]

    @property
    def digest(self) -> str:
        """SHA-1 of the spec's parsed content (to notice a changed spec on --resume)."""
        return hashlib.sha1(json.dumps(self.raw, sort_keys=True, default=str).encode()).hexdigest()


def variant_label(params: dict[str, Any]) -> str:
    """``{"b": 2, "a": 1}`` -> ``"a=1,b=2"``."""
    return ",".join(f"{k}={params[k]}" for k in sorted(params))


def grid_hash(params: dict[str, Any]) -> str:
    """First 8 hex digits of the SHA-1 of ``params`` as sorted JSON."""
    return hashlib.sha1(json.dumps(params, sort_keys=True).encode()).hexdigest()[:8]


def _flatten(table: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in table.items():
        dotted = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(_flatten(value, dotted + "."))
        else:
            out[dotted] = value
    return out


def load_spec(path: str | Path, allow_runner: bool = False) -> BatchSpec:
    """Read and validate a spec file; see the module docstring for the format.

    ``allow_runner``: accept a custom ``runner`` without ``allow_runner = true``."""
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"{p}: batch spec file not found")
    try:
        raw = tomllib.loads(p.read_text(encoding="utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ValueError(f"{p}: malformed TOML: {str(exc).splitlines()[0]}") from None
    except RecursionError:
        raise ValueError(f"{p}: malformed TOML: nested too deeply") from None
    return parse_spec(raw, p, allow_runner)


def _str_list(raw: dict[str, Any], key: str, where: Path) -> list[str]:
    value = raw.get(key)
    if value is None:
        raise ValueError(f"{where}: missing key '{key}' (a non-empty list of strings)")
    if not isinstance(value, list) or not value:
        raise ValueError(f"{where}: key '{key}' must be a non-empty list of strings, got {value!r}")
    for i, item in enumerate(value):
        if not isinstance(item, str) or not item:
            raise ValueError(f"{where}: key '{key}[{i}]' must be a non-empty string, got {item!r}")
    if len(set(value)) != len(value):
        raise ValueError(f"{where}: key '{key}' has duplicates: {value!r}")
    return value


def _seeds(raw: dict[str, Any], where: Path) -> list[int]:
    value = raw.get("seeds")
    if value is None:
        raise ValueError(f"{where}: missing key 'seeds' (a non-empty list of integers >= 0)")
    if not isinstance(value, list) or not value:
        raise ValueError(
            f"{where}: key 'seeds' must be a non-empty list of integers, got {value!r}"
        )
    for i, s in enumerate(value):
        if isinstance(s, bool) or not isinstance(s, int) or not 0 <= s < 2**31:
            raise ValueError(f"{where}: key 'seeds[{i}]' must be an integer in "
                             f"[0, {2**31 - 1}], got {s!r}")
    if len(set(value)) != len(value):
        raise ValueError(f"{where}: key 'seeds' has duplicates: {value!r}")
    return value


def _scenario_files(raw: dict[str, Any], where: Path) -> list[tuple[str, Path]]:
    files = _str_list(raw, "scenarios", where)
    out: list[tuple[str, Path]] = []
    names: dict[str, int] = {}
    for i, f in enumerate(files):
        sp = Path(f) if Path(f).is_absolute() else where.parent / f
        sp = sp.resolve()
        if not sp.is_file():
            raise ValueError(f"{where}: key 'scenarios[{i}]': scenario file not found: {sp}")
        name = _SAFE.sub("-", sp.stem)
        if name in names:
            raise ValueError(
                f"{where}: key 'scenarios[{i}]': scenario name '{name}' also used by "
                f"'scenarios[{names[name]}]' (run ids need distinct file names)"
            )
        names[name] = i
        out.append((name, sp))
    return out


def _runner(raw: dict[str, Any], where: Path, allow: bool) -> str:
    """The spec's run function: the default, or an opted-in importable one."""
    runner = raw.get("runner", DEFAULT_RUNNER)
    if not isinstance(runner, str) or ":" not in runner:
        raise ValueError(f"{where}: key 'runner' must be 'module:function', got {runner!r}")
    opt_in = raw.get("allow_runner", False)
    if not isinstance(opt_in, bool):
        raise ValueError(f"{where}: key 'allow_runner' must be true or false, got {opt_in!r}")
    if runner != DEFAULT_RUNNER:
        if not (opt_in or allow):
            raise ValueError(f"{where}: key 'runner' {runner!r} runs arbitrary code: add "
                             "allow_runner = true to the spec (or pass --allow-runner)")
        import importlib

        module, _, name = runner.partition(":")
        try:
            getattr(importlib.import_module(module), name)
        except (ImportError, AttributeError) as exc:
            raise ValueError(f"{where}: key 'runner': cannot import {runner!r} ({exc})"
                             ) from None
    return runner


def parse_spec(raw: dict[str, Any], where: str | Path = "<spec>",
               allow_runner: bool = False) -> BatchSpec:
    """Validate a parsed spec table and expand it into runs.

    Raises:
        ValueError: one line naming ``where``, the offending key and the expectation.
    """
    where = Path(where)
    unknown = sorted(set(raw) - set(VALID_KEYS))
    if unknown:
        raise ValueError(f"{where}: unknown key '{unknown[0]}' (valid: {', '.join(VALID_KEYS)})")
    scenarios = _scenario_files(raw, where)
    methods = _str_list(raw, "methods", where)
    for i, m in enumerate(methods):
        if m not in METHODS:
            raise ValueError(
                f"{where}: key 'methods[{i}]': unknown method {m!r} (valid: {', '.join(METHODS)})"
            )
    seeds = _seeds(raw, where)
    name = raw.get("name", where.stem)
    if not isinstance(name, str) or not name:
        raise ValueError(f"{where}: key 'name' must be a non-empty string, got {name!r}")
    runner = _runner(raw, where, allow_runner)

    overrides = raw.get("overrides", {})
    if not isinstance(overrides, dict):
        raise ValueError(
            f"{where}: key 'overrides' must be a table of dotted keys, got {overrides!r}"
        )
    overrides = _flatten(overrides)
    if "duration" in raw:
        d = raw["duration"]
        if isinstance(d, bool) or not isinstance(d, int | float) or d <= 0:
            raise ValueError(f"{where}: key 'duration' must be a positive number (s), got {d!r}")
        overrides["scenario.duration"] = float(d)

    grid = raw.get("grid", {})
    if not isinstance(grid, dict):
        raise ValueError(
            f"{where}: key 'grid' must be a table of dotted keys -> lists, got {grid!r}"
        )
    grid = _flatten(grid)
    for k, values in grid.items():
        if not isinstance(values, list) or not values:
            raise ValueError(f"{where}: key 'grid.{k}' must be a non-empty list, got {values!r}")
    combos = [dict(zip(grid, c, strict=True)) for c in itertools.product(*grid.values())]

    runs: list[BatchTask] = []
    for sc_name, sc_path in scenarios:
        for params in combos:
            run_ov = {**overrides, **params}
            _check_overrides(sc_path, run_ov, methods, where)
            for method in methods:
                for seed in seeds:
                    rid = f"{sc_name}__{method}__s{seed}"
                    if grid:
                        rid += f"__g{grid_hash(params)}"
                    runs.append(
                        BatchTask(rid, sc_name, str(sc_path), method, seed, params, run_ov, runner)
                    )
    return BatchSpec(where, name, runner, tuple(runs), raw)


def _check_overrides(scenario_file: Path, overrides: dict[str, Any], methods: list[str],
                     where: Path) -> None:
    """Load the scenario with the overrides and build each method's run spec now, so a
    bad key or value fails at load, before any run."""
    try:
        from lexsumo.run.overrides import apply_overrides
        from lexsumo.run.scenario import load_scenario
        from lexsumo.run.spec import spec_from_scenario
    except ImportError:  # scenario loader not installed: the run function validates
        return
    try:
        scn = apply_overrides(load_scenario(scenario_file), overrides)
        for method in methods:
            spec_from_scenario(scn, method, None)
    except ValueError as exc:
        raise ValueError(f"{where}: {exc}") from None
