"""A tiny hand-made batch directory (steps.parquet + run.json written by hand).

Three runs of scenario ``s`` with rules ``r1`` (level 0) and ``r2`` (level 1), dt = 0.1 s:

* ``A`` method m1 seed 0: r1 = [0, .5, .7, 0, .2, 1e-7], r2 = .3 everywhere,
  rank [1, 0, 0, 1, 0, 1], collision [F, F, T, T, F, T], plan_ms 1..6
* ``B`` method m2 seed 0: r1 = 0, r2 = [0, 0, .4, .4, 0, 0], rank [2, 2, 1, 1, 2, 2],
  plan_ms 10
* ``C`` method m1 seed 1: no violation, rank 2, plan_ms 7
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

RULES = ["r1", "r2"]
RUNS = {
    "A": ("m1", 0, [0, 0.5, 0.7, 0, 0.2, 1e-7], [0.3] * 6, [1, 0, 0, 1, 0, 1],
          [0, 0, 1, 1, 0, 1], [1, 2, 3, 4, 5, 6]),
    "B": ("m2", 0, [0.0] * 6, [0, 0, 0.4, 0.4, 0, 0], [2, 2, 1, 1, 2, 2], [0] * 6, [10] * 6),
    "C": ("m1", 1, [0.0] * 6, [0.0] * 6, [2] * 6, [0] * 6, [7] * 6),
}


def write_run(run_dir: Path, run_id: str, method: str, seed: int, r1, r2, rank, coll, plan,
              scenario: str = "s") -> None:
    """Write one run directory like ``lexsumo.batch.runner`` would."""
    run_dir.mkdir(parents=True)
    n = len(r1)
    t = np.arange(n) * 0.1
    pd.DataFrame({
        "time": t, "x": t * 10.0, "y": np.zeros(n), "heading": np.zeros(n),
        "speed": np.full(n, 10.0), "accel": np.zeros(n), "steer": np.zeros(n),
        "rank": np.asarray(rank, np.int64), "plan_ms": np.asarray(plan, float),
        "n_agents": np.ones(n, np.int64), "collision": np.asarray(coll, bool),
        "r1": np.asarray(r1, float), "r2": np.asarray(r2, float),
        "fallback": np.zeros(n, bool),
    }).to_parquet(run_dir / "steps.parquet", index=False)
    meta = {"scenario": scenario, "scenario_file": f"/x/{scenario}.toml", "method": method,
            "seed": seed, "rules": RULES, "versions": {}, "end_reason": "time_limit",
            "status": "ok", "error": None, "summary": {},
            "batch": {"run_id": run_id, "scenario": scenario, "params": {}, "variant": ""}}
    (run_dir / "run.json").write_text(json.dumps(meta))


def make_batch(root: Path, failed: bool = True) -> Path:
    """``root/runs/{A,B,C}`` (+ a failed run ``F`` without steps)."""
    for rid, spec in RUNS.items():
        write_run(root / "runs" / rid, rid, *spec)
    if failed:
        (root / "runs" / "F").mkdir(parents=True)
        (root / "runs" / "F" / "run.json").write_text(json.dumps({
            "scenario": "s", "method": "m2", "seed": 1, "status": "failed",
            "error": "RuntimeError: boom", "batch": {"run_id": "F", "scenario": "s"}}))
    return root
