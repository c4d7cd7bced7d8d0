"""Run records: steps.parquet columns and writing, run.json (atomic) and its summary."""

from __future__ import annotations

import json
import os
import platform
from pathlib import Path
from typing import Any

import numpy as np

BASE_COLUMNS = ("time", "x", "y", "heading", "speed", "accel", "steer", "rank", "plan_ms",
                "n_agents", "collision")
EXTRA_COLUMNS = ("fallback", "sumo_collision", "route_s", "lat")
BOOL_COLUMNS = {"collision", "fallback", "sumo_collision"}
INT_COLUMNS = {"rank", "n_agents"}


def _versions(session: Any) -> dict[str, str]:
    import jax

    import lexsumo

    return {"lexsumo": lexsumo.__version__, "sumo": session.version() if session else "",
            "jax": jax.__version__, "numpy": np.__version__,
            "python": platform.python_version()}


def _write_parquet(path: Path, rows: list[dict], rule_names: tuple[str, ...]) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    cols = list(BASE_COLUMNS) + list(rule_names) + list(EXTRA_COLUMNS)
    data: dict[str, Any] = {}
    for c in cols:
        vals = [r.get(c) for r in rows]
        if c in BOOL_COLUMNS:
            data[c] = pa.array([bool(v) for v in vals], type=pa.bool_())
        elif c in INT_COLUMNS:
            data[c] = pa.array([int(v) for v in vals], type=pa.int64())
        else:
            data[c] = pa.array([float("nan") if v is None else float(v) for v in vals],
                               type=pa.float64())
    tmp = path.with_suffix(".parquet.tmp")
    pq.write_table(pa.table(data), tmp)
    os.replace(tmp, path)


def _write_json_atomic(path: Path, obj: dict) -> None:
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(obj, indent=2, default=_json_default) + "\n")
    os.replace(tmp, path)


def _json_default(o: Any) -> Any:
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, Path):
        return str(o)
    return str(o)


def _median(xs: list[float]) -> float:
    return float(np.median(xs)) if xs else 0.0


def _summary(rows: list[dict], rule_names: tuple[str, ...], dt: float, wall_s: float,
             timings: dict[str, list[float]], takeover: float | None) -> dict[str, Any]:
    n = len(rows)
    sim_s = n * dt
    out: dict[str, Any] = {
        "steps": n,
        "takeover_time": takeover,
        "end_time": rows[-1]["time"] + dt if rows else None,
        "sim_s": sim_s,
        "wall_s": wall_s,
        "realtime_factor": sim_s / wall_s if wall_s > 0 else None,
        "collision": any(r["collision"] for r in rows),
        "collision_steps": int(sum(r["collision"] for r in rows)),
        "sumo_collision": any(r["sumo_collision"] for r in rows),
        "fallback_steps": int(sum(r["fallback"] for r in rows)),
        "distance_m": float(sum(r["speed"] for r in rows) * dt),
        "min_speed": float(min((r["speed"] for r in rows), default=0.0)),
        "mean_speed": float(np.mean([r["speed"] for r in rows])) if rows else 0.0,
        "violation_max": {k: float(max((r[k] for r in rows), default=0.0)) for k in rule_names},
        "violation_sum": {k: float(sum(r[k] for r in rows)) for k in rule_names},
        "final_violation": {k: float(rows[-1][k]) if rows else None for k in rule_names},
        "max_rank": int(max((r["rank"] for r in rows), default=0)),
        "timing_ms": {k: _median(v) for k, v in timings.items()},
    }
    return out
