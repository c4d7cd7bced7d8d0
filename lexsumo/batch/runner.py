"""Batch traffic evaluations: run a spec's runs in a local process pool or on Ray.

Layout of a batch directory ``DIR`` (see docs/REPORTS.md)::

    DIR/batch.json             manifest: spec, backend, runs with their status, counts
    DIR/runs/<run_id>/         one complete run: steps.parquet, run.json, fcd.xml
    DIR/runs/.tmp-<run_id>-*   a run in progress (removed by --resume)

A run is written into a temporary directory and renamed to ``runs/<run_id>`` only when
its ``run.json`` (written last) is complete, so a run directory either is complete or
does not exist: a killed batch loses nothing finished, and ``resume=True`` skips every
run whose ``run.json`` has a ``status`` and redoes the others. A run whose function
raises is recorded with ``status = "failed"``, the error message and a traceback
excerpt, and the batch goes on.

The run function is named by a dotted path ``"module:function"`` (default
``lexsumo.run.loop:run``) and called as
``fn(scenario_file, method=, seed=, out_dir=, overrides=, quiet=True, progress=False)``.
"""

from __future__ import annotations

import dataclasses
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
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from lexsumo.batch.spec import BatchSpec, RunTask, load_spec

__all__ = ["BatchResult", "run_batch", "execute_run", "read_status", "plan_batch", "RUNS"]

RUNS = "runs"
TMP_PREFIX = ".tmp-"
RESULT_FILES = ("steps.parquet", "run.json", "fcd.xml")


@dataclass
class BatchResult:
    """What ``run_batch`` did: counts, per-run outcomes and the wall time (s)."""

    out_dir: Path
    total: int
    ok: int = 0
    failed: int = 0
    skipped: int = 0
    wall_s: float = 0.0
    outcomes: list[dict[str, Any]] = dataclasses.field(default_factory=list)

    def summary(self) -> str:
        """One human-readable summary line (+ one line per failed run)."""
        done = self.ok + self.failed
        rate = done / (self.wall_s / 60) if self.wall_s > 0 and done else 0.0
        lines = [
            f"batch {self.out_dir}: {self.total} runs: {self.ok} ok, {self.failed} failed, "
            f"{self.skipped} skipped (already complete) in {self.wall_s:.1f} s "
            f"({rate:.1f} runs/min)"
        ]
        lines += [
            f"  failed {o['run_id']}: {o['error']}" for o in self.outcomes if o["status"] != "ok"
        ]
        return "\n".join(lines)


def _versions() -> dict[str, str]:
    from lexsumo import __version__

    return {"lexsumo": __version__, "python": platform.python_version()}


def _write_json_atomic(path: Path, data: dict[str, Any]) -> None:
    tmp = path.with_name(f".{path.name}.{uuid.uuid4().hex[:8]}")
    with open(tmp, "w", encoding="utf-8") as fh:
        json.dump(data, fh, indent=2, default=str)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


def read_status(run_dir: Path) -> str | None:
    """The ``status`` of a complete run directory, ``None`` if it is not complete."""
    try:
        data = json.loads((Path(run_dir) / "run.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    status = data.get("status") if isinstance(data, dict) else None
    return status if isinstance(status, str) and status else None


def load_runner(dotted: str) -> Callable[..., Any]:
    """Import ``"module:function"``."""
    module, _, name = dotted.partition(":")
    try:
        fn = getattr(importlib.import_module(module), name)
    except (ImportError, AttributeError) as exc:
        raise ValueError(f"runner {dotted!r}: cannot import ({exc})") from None
    return fn


def _read_json(path: Path) -> dict[str, Any]:
    """The JSON object in ``path``, or {} if the file is missing or unreadable."""
    if not path.is_file():
        return {}
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except ValueError:
        return {}
    return data if isinstance(data, dict) else {}


def _finish_run_json(tmp: Path, task: RunTask, result: Any, error: BaseException | None,
                     tb: str, wall_s: float) -> dict[str, Any]:
    """Complete ``tmp/run.json`` (the runner's, or a new one) with the batch's metadata."""
    path = tmp / "run.json"
    data = _read_json(path)
    if not data and isinstance(result, dict):
        data = dict(result)
    data.setdefault("scenario", task.scenario)
    data.setdefault("scenario_file", task.scenario_file)
    data.setdefault("method", task.method)
    data.setdefault("seed", task.seed)
    data.setdefault("rules", [])
    data.setdefault("versions", _versions())
    data.setdefault("summary", {})
    if error is not None:
        data.update(status="failed", end_reason="error",
                    error=f"{type(error).__name__}: {error}"[:2000], traceback=tb[-4000:])
    else:
        data.setdefault("status", "ok")
        data.setdefault("error", None)
    data["batch"] = {
        "run_id": task.run_id,
        "scenario": task.scenario,
        "params": task.params,
        "variant": task.variant,
        "overrides": task.overrides,
        "runner": task.runner,
        "wall_s": round(wall_s, 3),
        "host": platform.node(),
        "pid": os.getpid(),
        "python": sys.executable,
    }
    _write_json_atomic(path, data)
    return data


def execute_run(task: RunTask, runs_dir: str | None) -> dict[str, Any]:
    """Run one task (in a worker). Never raises for a failing run.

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
    names = sorted(files, key=lambda n: n == "run.json")  # run.json last
    for name in names:
        with open(tmp / name, "wb") as fh:
            fh.write(files[name])
            fh.flush()
            os.fsync(fh.fileno())
    _commit_dir(tmp, runs_dir / outcome["run_id"], outcome)
    return outcome


def plan_batch(spec: BatchSpec, out_dir: Path, resume: bool, retry_failed: bool = False
               ) -> tuple[list[RunTask], list[RunTask]]:
    """Prepare ``out_dir`` and split the spec's runs into (to run, already complete).

    Raises ValueError if ``out_dir`` already holds runs and ``resume`` is false.
    """
    runs_dir = out_dir / RUNS
    existing = [p for p in runs_dir.iterdir() if p.is_dir()] if runs_dir.is_dir() else []
    if existing and not resume:
        raise ValueError(
            f"{out_dir}: already holds a batch ({len(existing)} run directories); "
            "pass --resume to continue it or choose another --out"
        )
    runs_dir.mkdir(parents=True, exist_ok=True)
    for p in existing:
        if p.name.startswith(TMP_PREFIX):  # an interrupted run: redo it
            shutil.rmtree(p, ignore_errors=True)
    todo, done = [], []
    for task in spec.runs:
        final = runs_dir / task.run_id
        status = read_status(final)
        if status is not None and not (retry_failed and status != "ok"):
            done.append(task)
            continue
        if final.exists():  # incomplete (or a failure to retry): redo from scratch
            shutil.rmtree(final)
        todo.append(task)
    return todo, done


def _write_manifest(out_dir: Path, spec: BatchSpec, info: dict[str, Any]) -> None:
    path = out_dir / "batch.json"
    old = _read_json(path)
    runs_dir = out_dir / RUNS
    runs = []
    for t in spec.runs:
        runs.append({"run_id": t.run_id, "scenario": t.scenario, "scenario_file": t.scenario_file,
                     "method": t.method, "seed": t.seed, "params": t.params,
                     "overrides": t.overrides, "status": read_status(runs_dir / t.run_id)
                     or "pending"})
    counts: dict[str, int] = {}
    for r in runs:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    if old.get("spec_digest") not in (None, spec.digest):
        print(f"lexsumo batch: warning: {spec.path} changed since {path} was written",
              file=sys.stderr)
    data = {
        "name": spec.name,
        "spec": str(spec.path.resolve()),
        "spec_digest": spec.digest,
        "spec_content": spec.raw,
        "runner": spec.runs[0].runner if spec.runs else spec.runner,
        "created": old.get("created", datetime.now(UTC).isoformat(timespec="seconds")),
        "updated": datetime.now(UTC).isoformat(timespec="seconds"),
        "versions": _versions(),
        **info,
        "counts": counts,
        "runs": runs,
    }
    _write_json_atomic(path, data)


def run_batch(spec: BatchSpec | str | Path, out_dir: str | Path, *, workers: int | None = None,
              backend: str = "local", address: str | None = None, resume: bool = False,
              runner: str | None = None, progress: bool = True, retry_failed: bool = False,
              isolate: bool = True) -> BatchResult:
    """Run every run of ``spec`` into ``out_dir`` (see the module docstring).

    Args:
        workers: local processes (default: CPU count); for Ray, the CPUs of a local
            cluster started here (ignored with ``address``).
        backend: ``"local"`` (process pool, spawn) or ``"ray"``.
        address: Ray cluster ``HOST:PORT``; ``None`` starts a local Ray instance.
        resume: skip complete runs, redo incomplete ones.
        runner: ``"module:function"`` replacing the spec's run function.
        retry_failed: with ``resume``, also redo runs recorded as failed.
        isolate: a fresh worker process per run (local ``max_tasks_per_child=1``, Ray
            ``max_calls=1``); libsumo cannot safely run two simulations in one process.
    """
    from lexsumo.batch import backends
    if not isinstance(spec, BatchSpec):
        spec = load_spec(spec)
    if backend not in ("local", "ray"):
        raise ValueError(f"backend: expected 'local' or 'ray', got {backend!r}")
    if workers is not None and (isinstance(workers, bool) or int(workers) < 1):
        raise ValueError(f"--workers: expected an integer >= 1, got {workers!r}")
    if runner is not None:
        load_runner(runner)
        spec = dataclasses.replace(
            spec, runner=runner, runs=tuple(dataclasses.replace(t, runner=runner)
                                            for t in spec.runs))
    out = Path(out_dir)
    todo, done = plan_batch(spec, out, resume, retry_failed)
    n_workers = int(workers) if workers else (os.cpu_count() or 1)
    info = {"backend": backend, "workers": n_workers, "address": address}
    _write_manifest(out, spec, info)
    res = BatchResult(out, len(spec.runs), skipped=len(done))
    t0 = time.perf_counter()
    bar = _progress_bar(len(spec.runs), len(done), progress)
    try:
        if backend == "local":
            outcomes = backends.iter_local(todo, out / RUNS, n_workers, isolate)
        else:
            outcomes = backends.iter_ray(todo, out / RUNS, address, workers, isolate)
        for o in outcomes:
            res.outcomes.append(o)
            if o["status"] == "ok":
                res.ok += 1
            else:
                res.failed += 1
            if bar is not None:
                bar.set_postfix(ok=res.ok, failed=res.failed, refresh=False)
                bar.update(1)
    finally:
        if bar is not None:
            bar.close()
        res.wall_s = time.perf_counter() - t0
        _write_manifest(out, spec, {**info, "last_wall_s": round(res.wall_s, 2)})
    return res


def _progress_bar(total: int, initial: int, enabled: bool) -> Any:
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, unit="run", file=sys.stderr, dynamic_ncols=True,
                desc="batch", smoothing=0.1)
