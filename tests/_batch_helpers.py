"""Shared pieces of the batch tests: spec files, the run function, result comparison.

``RUNNER`` is the real ``lexsumo.run.api:run_scenario`` unless ``LEXSUMO_TEST_BATCH_RUNNER``
names another (``_fake_runner:run`` while the simulator is being built).
"""

from __future__ import annotations

import functools
import hashlib
import importlib
import json
import os
import tempfile
from pathlib import Path
from typing import Any

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
TESTS = Path(__file__).resolve().parent
SCENARIOS = ROOT / "scenarios"
RUNNER = os.environ.get("LEXSUMO_TEST_BATCH_RUNNER", "lexsumo.run.api:run_scenario")
TIMING_COLUMNS = ("plan_ms",)  # wall-clock measurements: not part of a run's result


def write_spec(path: Path, scenarios: list[str], methods: list[str], seeds: list[int],
               duration: float, extra: str = "") -> Path:
    """A spec file with absolute scenario paths and a short duration."""
    files = ", ".join(f'"{SCENARIOS / s}.toml"' for s in scenarios)
    path.write_text(f"scenarios = [{files}]\nmethods = {json.dumps(methods)}\n"
                    f"seeds = {json.dumps(seeds)}\nduration = {duration}\n{extra}")
    return path


def eight_run_spec(path: Path, duration: float = 1.0) -> Path:
    """post_overtake x {time-scale, sumo} x seeds 0-3 = 8 short runs (2 planner starts)."""
    return write_spec(path, ["post_overtake"], ["time-scale", "sumo"], [0, 1, 2, 3], duration,
                      '[overrides]\n"planner.starts" = 2\n')


def sumo_spec(path: Path, duration: float = 2.0) -> Path:
    """{jaywalker_infeasible, post_overtake} x sumo x seeds 0-2 = 6 quick runs."""
    return write_spec(path, ["jaywalker_infeasible", "post_overtake"], ["sumo"], [0, 1, 2],
                      duration)


def expected_ids(spec: Path) -> list[str]:
    """The run ids of a spec, sorted."""
    from lexsumo.batch.spec import load_spec

    return sorted(t.run_id for t in load_spec(spec).runs)


@functools.lru_cache(maxsize=1)
def local_batch() -> tuple[Path, Any]:
    """The 8-run batch with 2 local workers (run once per test session)."""
    from lexsumo.batch.runner import run_batch

    root = Path(tempfile.mkdtemp(prefix="lexsumo-batch-local-"))
    spec = eight_run_spec(root / "spec.toml")
    res = run_batch(spec, root / "out", workers=2, runner=RUNNER, progress=False)
    return root / "out", res


def run_result(run_dir: Path) -> tuple[pd.DataFrame, dict[str, Any]]:
    """A run's result without wall-clock timings: steps table + status/end_reason/rules."""
    steps = pd.read_parquet(run_dir / "steps.parquet")
    steps = steps.drop(columns=[c for c in TIMING_COLUMNS if c in steps.columns])
    meta = json.loads((run_dir / "run.json").read_text())
    keep = {k: meta.get(k) for k in ("scenario", "method", "seed", "status", "end_reason",
                                     "rules")}
    return steps, keep


def snapshot(run_dir: Path) -> dict[str, tuple[int, str]]:
    """file name -> (mtime_ns, sha256) of every file of a run directory."""
    return {p.name: (p.stat().st_mtime_ns, hashlib.sha256(p.read_bytes()).hexdigest())
            for p in sorted(run_dir.iterdir())}


def failing_run(scenario: Any, *, seed: int | None = None, **kw: Any) -> dict[str, Any]:
    """``RUNNER``, but raising inside the worker for seed 1."""
    if seed == 1:
        raise RuntimeError(f"injected failure for seed {seed} (worker pid {os.getpid()})")
    module, _, name = RUNNER.partition(":")
    return getattr(importlib.import_module(module), name)(scenario, seed=seed, **kw)
