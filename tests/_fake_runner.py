"""A stand-in for ``lexsumo.run.api.run_scenario`` writing the same files (batch tests).

Deterministic in (scenario file, method, seed, overrides); no SUMO, no JAX.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
import tomllib
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

RULES = ["avoid_collision", "drivable_area", "speed_limit", "lane_centering", "progress"]


def run(scenario: Any, *, method: str | None = None, seed: int | None = None, out_dir: Any,
        overrides: dict[str, Any] | None = None, quiet: bool = True,
        progress: bool = False) -> dict[str, Any]:
    """Write steps.parquet, fcd.xml and run.json like ``run_scenario``."""
    overrides = overrides or {}
    path = Path(scenario)
    raw = tomllib.loads(path.read_text()) if path.is_file() else {}
    name = raw.get("scenario", {}).get("name", path.stem)
    duration = float(overrides.get("scenario.duration", 2.0))
    dt = 0.1
    n = int(round(duration / dt))
    key = f"{path.name}|{method}|{seed}|{sorted(overrides.items())}".encode()
    rng = np.random.default_rng(int(hashlib.sha1(key).hexdigest()[:8], 16))
    t = np.arange(n) * dt
    speed = 10 + rng.normal(0, 0.5, n)
    viol = {r: np.where(rng.random(n) < 0.2, rng.random(n), 0.0) for r in RULES}
    v = np.stack([viol[r] for r in RULES], axis=1)
    bad = v > 1e-6
    rank = np.where(bad.any(axis=1), bad.argmax(axis=1), len(RULES))
    df = pd.DataFrame({
        "time": t, "x": np.cumsum(speed) * dt, "y": rng.normal(0, 0.1, n),
        "heading": np.zeros(n), "speed": speed, "accel": rng.normal(0, 1, n),
        "steer": rng.normal(0, 0.01, n), "rank": rank.astype(np.int64),
        "plan_ms": rng.uniform(1, 5, n), "n_agents": rng.integers(0, 5, n),
        "collision": viol["avoid_collision"] > 0.9, **viol, "fallback": np.zeros(n, bool)})
    out = Path(out_dir)
    df.to_parquet(out / "steps.parquet", index=False)
    (out / "fcd.xml").write_text("<fcd-export/>\n")
    sleep = float(os.environ.get("FAKE_RUN_SLEEP", "0"))
    if sleep:
        time.sleep(sleep)
    data = {"scenario": name, "scenario_file": str(path), "method": method, "seed": seed,
            "rules": RULES, "versions": {"fake": "1"}, "end_reason": "duration",
            "status": "ok", "error": None, "summary": {"steps": n}}
    (out / "run.json").write_text(json.dumps(data))
    return data


def failing_run(scenario: Any, *, seed: int | None = None, **kw: Any) -> dict[str, Any]:
    """Like :func:`run`, but raises for seed 1."""
    if seed == 1:
        raise RuntimeError(f"boom in worker pid {os.getpid()} for seed {seed}")
    return run(scenario, seed=seed, **kw)
