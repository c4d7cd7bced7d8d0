"""One batch task in a worker process: run it, complete its run.json, commit its directory.

``execute_task`` runs a :class:`lexsumo.batch.spec.BatchTask` with its run function
(``"module:function"``) in a temporary directory and renames it to ``runs/<run_id>``
once run.json (written last, ``lexsumo.run.records.write_run_json``) is complete, or
returns the files for the driver to commit (``commit_files``, Ray). It never raises for
a failing run: the failure is recorded in run.json.
"""

from __future__ import annotations

import importlib
import json
import os
import platform
import shutil
import sys
import tempfile
import time
import traceback
import uuid
from collections.abc import Callable
from pathlib import Path
from typing import Any

from lexsumo.batch.spec import BatchTask
from lexsumo.run.records import read_run_json, write_run_json
from lexsumo.schema import STATUS_FAILED, STATUS_OK, RunRecord

__all__ = ["TMP_PREFIX", "batch_versions", "commit_files", "execute_task", "load_runner",
           "read_status", "record_failure"]

TMP_PREFIX = ".tmp-"


def batch_versions() -> dict[str, str]:
    """Versions recorded by the batch itself (the run function records its own)."""
    from lexsumo import __version__

    return {"lexsumo": __version__, "python": platform.python_version()}


def read_status(run_dir: Path) -> str | None:
    """The ``status`` of a complete run directory, ``None`` if it is not complete."""
    status = read_run_json(Path(run_dir) / "run.json").get("status")
    return status if isinstance(status, str) and status else None


def load_runner(dotted: str) -> Callable[..., Any]:
    """Import ``"module:function"``; a one-line ValueError if it cannot."""
    module, _, name = dotted.partition(":")
    try:
        return getattr(importlib.import_module(module), name)
    except (ImportError, AttributeError) as exc:
        raise ValueError(f"runner {dotted!r}: cannot import ({exc})") from None


def _batch_info(task: BatchTask, wall_s: float | None = None) -> dict[str, Any]:
    info: dict[str, Any] = {"run_id": task.run_id, "scenario": task.scenario,
                            "params": task.params, "variant": task.variant,
                            "overrides": task.overrides, "runner": task.runner}
    if wall_s is not None:
        info.update(wall_s=round(wall_s, 3), host=platform.node(), pid=os.getpid(),
                    python=sys.executable)
    return info


def _task_record(task: BatchTask, data: dict[str, Any]) -> RunRecord:
    """``data`` (a run.json dict) as a RunRecord, the task filling what it lacks."""
    return RunRecord.from_json(data, scenario=task.scenario, scenario_file=task.scenario_file,
                               method=task.method, seed=task.seed, versions=batch_versions())


def _finish_run_json(tmp: Path, task: BatchTask, result: Any, error: BaseException | None,
                     tb: str, wall_s: float) -> dict[str, Any]:
    """Complete ``tmp/run.json`` (the run function's, or a new one) with the batch's part."""
    data = read_run_json(tmp / "run.json")
    if not data and isinstance(result, dict):
        data = dict(result)
    rec = _task_record(task, data)
    if error is not None:
        rec.status, rec.end_reason = STATUS_FAILED, "error"
        rec.error = f"{type(error).__name__}: {error}"[:2000]
        rec.extra["traceback"] = tb[-4000:]
    elif "status" not in data:
        rec.status, rec.error = STATUS_OK, None
    rec.extra["batch"] = _batch_info(task, wall_s)
    return write_run_json(tmp / "run.json", rec)


def execute_task(task: BatchTask, runs_dir: str | None) -> dict[str, Any]:
    """Run one task (in a worker); the outcome ``run_id, status, error, wall_s``.

    With ``runs_dir`` the run is written to ``runs_dir/.tmp-<id>-*`` and renamed to
    ``runs_dir/<id>``; with ``None`` (Ray, where the driver may be on another machine)
    it runs in a local temporary directory and the result files are returned as bytes
    under ``"files"`` for the driver to commit with :func:`commit_files`.
    """
    if runs_dir is None:
        tmp = Path(tempfile.mkdtemp(prefix=f"lexsumo-{task.run_id}-"))
    else:
        tmp = Path(runs_dir) / f"{TMP_PREFIX}{task.run_id}-{os.getpid()}-{uuid.uuid4().hex[:6]}"
        tmp.mkdir(parents=True)
    t0 = time.perf_counter()
    result, error, tb = None, None, ""
    try:
        fn = load_runner(task.runner)
        result = fn(task.scenario_file, method=task.method, seed=task.seed, out_dir=tmp,
                    overrides=dict(task.overrides), quiet=True, progress=False)
    except Exception as exc:  # recorded, the batch goes on
        error, tb = exc, traceback.format_exc()
    data = _finish_run_json(tmp, task, result, error, tb, time.perf_counter() - t0)
    outcome = {"run_id": task.run_id, "status": data["status"], "error": data.get("error"),
               "wall_s": data["batch"]["wall_s"]}
    if runs_dir is None:
        outcome["files"] = {p.name: p.read_bytes() for p in tmp.iterdir() if p.is_file()}
        shutil.rmtree(tmp, ignore_errors=True)
    else:
        _commit_dir(tmp, Path(runs_dir) / task.run_id, outcome)
    return outcome


def _commit_dir(tmp: Path, final: Path, outcome: dict[str, Any]) -> None:
    try:
        os.rename(tmp, final)  # atomic; fails if `final` exists and is not empty
    except OSError:  # another process finished the same run first: keep that one
        shutil.rmtree(tmp, ignore_errors=True)
        outcome["status"] = read_status(final) or outcome["status"]
        outcome["duplicate"] = True


def commit_files(runs_dir: Path, outcome: dict[str, Any]) -> dict[str, Any]:
    """Write an outcome's ``files`` (from a remote worker) atomically as ``runs_dir/<id>``."""
    files = outcome.pop("files")
    tmp = runs_dir / f"{TMP_PREFIX}{outcome['run_id']}-{os.getpid()}-{uuid.uuid4().hex[:6]}"
    tmp.mkdir(parents=True)
    for name in sorted(files, key=lambda n: n == "run.json"):  # run.json last
        with open(tmp / name, "wb") as fh:
            fh.write(files[name])
            fh.flush()
            os.fsync(fh.fileno())
    _commit_dir(tmp, runs_dir / outcome["run_id"], outcome)
    return outcome


def record_failure(task: BatchTask, runs_dir: Path, exc: BaseException) -> dict[str, Any]:
    """Commit a failed run for a task whose worker could not report by itself."""
    rec = RunRecord.failed(scenario=task.scenario, scenario_file=task.scenario_file,
                           method=task.method, seed=task.seed,
                           error=f"{type(exc).__name__}: {exc}", versions=batch_versions(),
                           batch=_batch_info(task))
    data = rec.to_json()
    outcome = {"run_id": task.run_id, "status": STATUS_FAILED, "error": data["error"],
               "wall_s": 0.0,
               "files": {"run.json": json.dumps(data, indent=2, default=str).encode()}}
    return commit_files(runs_dir, outcome)
