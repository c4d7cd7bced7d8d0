"""Run records: steps.parquet (columns from ``lexsumo.schema``), run.json and its summary.

``write_run_json`` is the one writer of run.json (a ``lexsumo.schema.RunRecord``,
atomic: tmp + fsync + rename), used by the closed loop and by batch workers.
"""

from __future__ import annotations

import json
import os
import platform
import uuid
from pathlib import Path
from typing import Any

import numpy as np

from lexsumo.schema import BOOL_COLUMNS, INT_COLUMNS, RunRecord, step_columns


def versions(session: Any = None) -> dict[str, str]:
    """Versions of lexsumo, SUMO (from a started ``session``), JAX, NumPy and Python."""
    import jax

    import lexsumo

    return {"lexsumo": lexsumo.__version__, "sumo": session.version() if session else "",
            "jax": jax.__version__, "numpy": np.__version__,
            "python": platform.python_version()}


def write_steps(path: Path, rows: list[dict[str, Any]], rule_names: tuple[str, ...]) -> None:
    """Write steps.parquet (atomically) from flat rows (``StepRecord.row()``)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    data: dict[str, Any] = {}
    for c in step_columns(rule_names):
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


def _json_default(o: Any) -> Any:
    if isinstance(o, np.generic):
        return o.item()
    return str(o)


def write_run_json(path: Path, record: RunRecord) -> dict[str, Any]:
    """Write ``record`` as ``path`` (run.json) atomically; returns the written dict."""
    data = record.to_json()
    write_json_atomic(path, data)
    return data


def write_json_atomic(path: Path, data: dict[str, Any]) -> None:
    """Write ``data`` as JSON to ``path``: tmp file, fsync, rename."""
    tmp = path.with_name(f".{path.name}.{uuid.uuid4().hex[:8]}")
    with open(tmp, "w", encoding="utf-8") as fh:
        json.dump(data, fh, indent=2, default=_json_default)
        fh.write("\n")
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


def read_run_json(path: Path) -> dict[str, Any]:
    """The JSON object in ``path``, or {} if the file is missing or unreadable."""
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def _median(xs: list[float]) -> float:
    return float(np.median(xs)) if xs else 0.0


def summarise(rows: list[dict[str, Any]], rule_names: tuple[str, ...], dt: float,
              wall_s: float, timings: dict[str, list[float]],
              takeover: float | None) -> dict[str, Any]:
    """run.json's ``summary``: steps, distance, collisions, violation maxima, timings."""
    n = len(rows)
    sim_s = n * dt
    return {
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
        # s of plans with the standstill recovery's slack (lexsumo.driving.recovery)
        "recovery_s": float(sum(r.get("center_slack", 0.0) > 0.0 for r in rows) * dt),
        "distance_m": float(sum(r["speed"] for r in rows) * dt),
        "min_speed": float(min((r["speed"] for r in rows), default=0.0)),
        "mean_speed": float(np.mean([r["speed"] for r in rows])) if rows else 0.0,
        "violation_max": {k: float(max((r[k] for r in rows), default=0.0)) for k in rule_names},
        "violation_sum": {k: float(sum(r[k] for r in rows)) for k in rule_names},
        "final_violation": {k: float(rows[-1][k]) if rows else None for k in rule_names},
        "max_rank": int(max((r["rank"] for r in rows), default=0)),
        "timing_ms": {k: _median(v) for k, v in timings.items()},
    }
