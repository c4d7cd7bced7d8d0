"""Read run results (one run directory, a batch directory, or a tree of runs) into pandas.

Each run directory holds ``steps.parquet`` (one row per simulation step) and
``run.json`` (metadata, written last); see docs/REPORTS.md for the full schema.

* :func:`load_runs` -> one row per run: ``run_id, scenario, method, seed, variant,
  status, error, end_reason, n_steps, rules, path, network`` (the .net.xml or ""),
  ``compile_s`` and the ``tripinfo`` columns of :data:`TRIPINFO` (NaN when run.json lacks
  them) + one column per grid parameter (named by its dotted key, e.g. ``planner.starts``).
* :func:`load_steps` -> the steps of every run concatenated, with the run metadata
  columns ``run_id, scenario, method, seed, variant`` (+ grid parameters) and ``step``
  (0-based index within the run) in front of the ``steps.parquet`` columns.
  Bool columns are bool; ``planned`` is ``plan_ms > 0`` for runs written before it.

Only pandas/pyarrow are used; the same files read with duckdb as
``SELECT * FROM read_parquet('DIR/runs/*/steps.parquet', filename=true)``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pandas as pd

from lexsumo.schema import BOOL_COLUMNS, DEFAULT_RULES, META_COLUMNS, STEP_COLUMNS

__all__ = ["STEP_COLUMNS", "DEFAULT_RULES", "TRIPINFO", "find_run_dirs", "network_of",
           "read_meta", "load_runs",
           "load_steps", "rule_names"]

def find_run_dirs(path: str | Path) -> list[Path]:
    """Run directories under ``path`` (itself, ``path/runs/*`` or any ``*/run.json``), sorted.

    Temporary directories of runs in progress (``.tmp-*``) are ignored.

    Raises:
        ValueError: ``path`` does not exist or holds no run.
    """
    p = Path(path)
    if not p.exists():
        raise ValueError(f"{p}: no such run or batch directory")
    if (p / "run.json").is_file():
        return [p]
    found = sorted(f.parent for f in p.rglob("run.json")
                   if not any(part.startswith(".") for part in f.relative_to(p).parts[:-1]))
    if not found:
        raise ValueError(f"{p}: holds no run (no run.json found)")
    return found


def _rules_of(meta: dict[str, Any]) -> list[str]:
    rules = meta.get("rules") or []
    names = []
    for r in rules:
        if isinstance(r, str):
            names.append(r)
        elif isinstance(r, dict) and isinstance(r.get("name"), str):
            names.append(r["name"])
    return names


def _existing(path: Any, *bases: Path) -> str:
    """``path`` as an existing file (absolute, or relative to one of ``bases``), else ""."""
    if not isinstance(path, str) or not path:
        return ""
    p = Path(path)
    for cand in [p] if p.is_absolute() else [b / p for b in bases]:
        if cand.is_file():
            return str(cand.resolve())
    return ""


def network_of(data: dict[str, Any], run_dir: Path) -> str:
    """The run's .net.xml: run.json ``network``, else its scenario file's; "" if unknown."""
    net = _existing(data.get("network"), run_dir, Path.cwd())
    sf = data.get("scenario_file")
    if net or not isinstance(sf, str) or not Path(sf).is_file():
        return net
    import tomllib

    try:
        spec = tomllib.loads(Path(sf).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return ""
    return _existing((spec.get("scenario") or {}).get("network"), Path(sf).parent)


def _num(v: Any) -> float:
    try:
        return float(v)
    except (TypeError, ValueError):
        return float("nan")


#: run.json ``tripinfo`` keys (SUMO's tripinfo attributes) -> runs table columns (SI)
TRIPINFO = {"duration": "travel_time_s", "timeLoss": "time_loss_s",
            "waitingTime": "trip_waiting_time_s", "waitingCount": "trip_waiting_count"}


def read_meta(run_dir: str | Path) -> dict[str, Any]:
    """The run's metadata as a flat dict (``run.json`` + the batch's id, parameters)."""
    d = Path(run_dir)
    try:
        data = json.loads((d / "run.json").read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise ValueError(f"{d / 'run.json'}: unreadable run metadata ({exc})") from None
    b = data.get("batch") or {}
    scenario = b.get("scenario") or data.get("scenario") or d.name
    if isinstance(scenario, dict):  # a run.json may embed the scenario; keep its name
        scenario = scenario.get("name", d.name)
    return {
        "run_id": b.get("run_id") or d.name,
        "scenario": str(scenario),
        "method": str(data.get("method")),
        "seed": int(data["seed"]) if data.get("seed") is not None else -1,
        "variant": b.get("variant", ""),
        "params": dict(b.get("params") or {}),
        "status": data.get("status", "unknown"),
        "error": data.get("error"),
        "end_reason": data.get("end_reason"),
        "rules": _rules_of(data),
        "summary": data.get("summary") or {},
        "path": str(d),
        "network": network_of(data, d),
        "compile_s": _num(data.get("compile_s")),
        "tripinfo": {**{col: _num((data.get("tripinfo") or {}).get(key))
                        for key, col in TRIPINFO.items()},
                     "others_time_loss_s": _num((data.get("traffic") or {}).get(
                         "others_time_loss_s")),
                     "min_pet_s": _num((data.get("ssm") or {}).get("min_pet_s")),
                     "ssm_min_ttc_s": _num((data.get("ssm") or {}).get("min_ttc_s"))},
    }


def rule_names(steps: pd.DataFrame, rules: list[str] | None = None) -> list[str]:
    """Rule columns of a steps table: ``rules`` if given, else the known/float extra columns."""
    if rules:
        return [r for r in rules if r in steps.columns]
    known = [r for r in DEFAULT_RULES if r in steps.columns]
    extra = [c for c in steps.columns if c not in STEP_COLUMNS and c not in known
             and c not in META_COLUMNS and c != "step" and "." not in c
             and pd.api.types.is_float_dtype(steps[c])]
    return known + extra


def load_runs(path: str | Path) -> pd.DataFrame:
    """One row per run found under ``path`` (see the module docstring)."""
    rows = []
    for d in find_run_dirs(path):
        m = read_meta(d)
        steps_file = d / "steps.parquet"
        n_steps = 0
        if steps_file.is_file():
            import pyarrow.parquet as pq

            n_steps = pq.ParquetFile(steps_file).metadata.num_rows
        row = {k: m[k] for k in ("run_id", "scenario", "method", "seed", "variant", "status",
                                 "error", "end_reason")}
        row.update(n_steps=n_steps, rules=",".join(m["rules"]), path=m["path"],
                   network=m["network"], compile_s=m["compile_s"], **m["tripinfo"])
        row.update(m["params"])
        rows.append(row)
    df = pd.DataFrame(rows)
    if df["run_id"].duplicated().any():
        dup = df.loc[df["run_id"].duplicated(), "run_id"].iloc[0]
        raise ValueError(f"{path}: run id {dup!r} appears in more than one directory")
    return df.sort_values(["scenario", "variant", "method", "seed"], kind="stable",
                          ignore_index=True)


def _with_planned(df: pd.DataFrame) -> pd.DataFrame:
    """Bool columns as bool; ``planned`` added (``plan_ms > 0``) for runs older than it."""
    for c in BOOL_COLUMNS & set(df.columns):
        df[c] = df[c].fillna(False).astype(bool)
    if "planned" not in df.columns and "plan_ms" in df.columns:
        df["planned"] = df["plan_ms"].fillna(0).to_numpy(float) > 0
    return df


def load_steps(path: str | Path, *, status: str | None = "ok",
               columns: list[str] | None = None) -> pd.DataFrame:
    """Concatenated steps of the runs under ``path`` whose status is ``status`` (None: all).

    ``columns`` limits the steps.parquet columns read (metadata columns always come).
    """
    frames = []
    param_keys: set[str] = set()
    for d in find_run_dirs(path):
        m = read_meta(d)
        if (status is not None and m["status"] != status) or not (d / "steps.parquet").is_file():
            continue
        df = _with_planned(pd.read_parquet(d / "steps.parquet", columns=columns))
        meta = {k: m[k] for k in META_COLUMNS}
        meta.update(m["params"])
        param_keys.update(m["params"])
        head = pd.DataFrame({k: [v] * len(df) for k, v in meta.items()}, index=df.index)
        head["step"] = range(len(df))
        frames.append(pd.concat([head, df], axis=1))
    if not frames:
        return pd.DataFrame(columns=[*META_COLUMNS, "step", *(columns or STEP_COLUMNS)])
    out = pd.concat(frames, ignore_index=True)
    out["seed"] = out["seed"].astype("int64")
    return out
