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
``lexsumo.run.api:run_scenario``) and called as
``fn(scenario_file, method=, seed=, out_dir=, overrides=, quiet=True, progress=False)``.
This module orchestrates (plan, manifest, progress); ``lexsumo.batch.backends`` schedules
the tasks and ``lexsumo.batch.worker`` executes one.
"""

from __future__ import annotations

import dataclasses
import os
import shutil
import sys
import time
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from lexsumo.batch import backends
from lexsumo.batch.lock import batch_lock
from lexsumo.batch.spec import BatchSpec, BatchTask, load_spec
from lexsumo.batch.worker import TMP_PREFIX, batch_versions, load_runner, read_status
from lexsumo.run.paths import check_out_dir
from lexsumo.run.records import read_run_json, write_json_atomic

__all__ = ["BatchResult", "run_batch", "plan_batch", "RUNS"]

RUNS = "runs"
MANIFEST_EVERY_S = 1.0  # batch.json is rewritten at most this often while runs finish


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


def plan_batch(spec: BatchSpec, out_dir: Path, resume: bool, retry_failed: bool = False
               ) -> tuple[list[BatchTask], list[BatchTask]]:
    """Prepare ``out_dir`` and split the spec's runs into (to run, already complete).

    Raises ValueError if ``out_dir`` already holds runs and ``resume`` is false.
    """
    runs_dir = out_dir / RUNS
    existing = [p for p in runs_dir.iterdir() if p.is_dir()] if runs_dir.is_dir() else []
    if existing and not resume:
        tmp = sum(p.name.startswith(TMP_PREFIX) for p in existing)
        note = (f", {tmp} of them unfinished {TMP_PREFIX}* leftovers of an interrupted batch"
                if tmp else "")
        raise ValueError(
            f"{out_dir}: already holds a batch ({len(existing)} run directories{note}); "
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


def _write_manifest(out_dir: Path, spec: BatchSpec, info: dict[str, Any],
                    statuses: dict[str, str] | None = None) -> None:
    """``batch.json``: every planned run with its status (``pending`` until it finished).

    ``statuses``: known statuses by run id (else read from the run directories)."""
    path = out_dir / "batch.json"
    old = read_run_json(path)
    runs_dir = out_dir / RUNS
    runs = []
    for t in spec.runs:
        status = (statuses or {}).get(t.run_id) if statuses is not None else None
        if statuses is None:
            status = read_status(runs_dir / t.run_id)
        runs.append({"run_id": t.run_id, "scenario": t.scenario, "scenario_file": t.scenario_file,
                     "method": t.method, "seed": t.seed, "params": t.params,
                     "overrides": t.overrides, "status": status or "pending"})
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
        "versions": batch_versions(),
        **info,
        "counts": counts,
        "runs": runs,
    }
    write_json_atomic(path, data)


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
    out = check_out_dir(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    with batch_lock(out):
        return _run_locked(spec, out, workers, backend, address, resume, progress,
                           retry_failed, isolate)


def _run_locked(spec: BatchSpec, out: Path, workers: int | None, backend: str,
                address: str | None, resume: bool, progress: bool, retry_failed: bool,
                isolate: bool) -> BatchResult:
    """``run_batch`` while holding ``out/.lock``; batch.json follows each finished run."""
    todo, done = plan_batch(spec, out, resume, retry_failed)
    n_workers = int(workers) if workers else (os.cpu_count() or 1)
    info = {"backend": backend, "workers": n_workers, "address": address}
    statuses = {t.run_id: s for t in done if (s := read_status(out / RUNS / t.run_id))}
    _write_manifest(out, spec, info, statuses)
    res = BatchResult(out, len(spec.runs), skipped=len(done))
    t0 = last = time.perf_counter()
    bar = _progress_bar(len(spec.runs), len(done), progress)
    try:
        if backend == "local":
            outcomes = backends.iter_local(todo, out / RUNS, n_workers, isolate)
        else:
            outcomes = backends.iter_ray(todo, out / RUNS, address, workers, isolate)
        for o in outcomes:
            res.outcomes.append(o)
            statuses[o["run_id"]] = o["status"]
            if o["status"] == "ok":
                res.ok += 1
            else:
                res.failed += 1
            if time.perf_counter() - last >= MANIFEST_EVERY_S:
                _write_manifest(out, spec, info, statuses)
                last = time.perf_counter()
            if bar is not None:
                bar.set_postfix(ok=res.ok, failed=res.failed, refresh=False)
                bar.update(1)
    finally:
        if bar is not None:
            bar.close()
        res.wall_s = time.perf_counter() - t0
        _write_manifest(out, spec, {**info, "last_wall_s": round(res.wall_s, 2)}, statuses)
    return res


def _progress_bar(total: int, initial: int, enabled: bool) -> Any:
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, unit="run", file=sys.stderr, dynamic_ncols=True,
                desc="batch", smoothing=0.1)
