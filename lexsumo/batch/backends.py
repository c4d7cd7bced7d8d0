"""Scheduling for ``lexsumo.batch.runner``: a local spawn process pool, or Ray tasks.

Each task runs in a worker through ``lexsumo.batch.worker.execute_task``. Both are
generators yielding one outcome dict per finished run (``run_id``, ``status``,
``error``, ``wall_s``), in completion order, after the run directory was committed.
Workers compute single-threaded (one SUMO + one JAX per process, see ``WORKER_ENV``),
so ``N`` workers on ``N`` cores do not oversubscribe them.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import shutil
import signal
import sys
from collections.abc import Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Any

from lexsumo.batch.spec import BatchTask
from lexsumo.batch.worker import TMP_PREFIX, commit_files, execute_task, record_failure
from lexsumo.driving.planner_config import SINGLE_THREAD_ENV

__all__ = ["iter_local", "iter_ray", "WORKER_ENV", "worker_env"]

#: environment of worker processes: single-threaded BLAS/XLA (set before JAX is imported),
#: planner.threads 1: one process per core
WORKER_ENV = SINGLE_THREAD_ENV
MAX_ATTEMPTS = 3  # a run whose worker process dies is retried in a fresh pool


@contextlib.contextmanager
def worker_env() -> Iterator[None]:
    """Set ``WORKER_ENV`` (without overriding the user's values) while the pool lives."""
    saved = {k: os.environ.get(k) for k in WORKER_ENV}
    for k, v in WORKER_ENV.items():
        os.environ.setdefault(k, v)
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _interrupt(signum: int, frame: Any) -> None:
    raise KeyboardInterrupt


@contextlib.contextmanager
def sigterm_as_interrupt() -> Iterator[None]:
    """SIGTERM raises KeyboardInterrupt inside the block (main thread), so a killed
    parent stops its pool as Ctrl-C does instead of leaving the workers running."""
    old = signal.signal(signal.SIGTERM, _interrupt)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)


def terminate_pool(pool: ProcessPoolExecutor) -> None:
    """Cancel ``pool``'s pending work and end its processes at once (no waiting)."""
    procs = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for p in procs:
        with contextlib.suppress(Exception):
            p.terminate()


def iter_local(tasks: list[BatchTask], runs_dir: Path, workers: int,
               isolate: bool = True) -> Iterator[dict[str, Any]]:
    """Run ``tasks`` in a ``spawn`` process pool of ``workers`` processes.

    ``isolate``: a fresh process for every run (``max_tasks_per_child=1``): libsumo keeps
    process-global state, and a second simulation in the same process is not safe.
    A worker process that dies (e.g. SUMO aborts) breaks the pool: the unfinished runs
    are resubmitted to a fresh pool, and a run caught in ``MAX_ATTEMPTS`` broken pools is
    recorded as failed. On interruption the pool is shut down and its processes ended.
    """
    if not tasks:
        return
    attempts = {t.run_id: 0 for t in tasks}
    pending = list(tasks)
    ctx = mp.get_context("spawn")
    with worker_env():
        while pending:
            pool = ProcessPoolExecutor(max_workers=min(workers, len(pending)), mp_context=ctx,
                                       max_tasks_per_child=1 if isolate else None)
            futures: dict[Future, BatchTask] = {}
            broken: list[BatchTask] = []
            try:
                for t in pending:
                    attempts[t.run_id] += 1
                    futures[pool.submit(execute_task, t, str(runs_dir))] = t
                pending = []
                not_done = set(futures)
                while not_done:
                    done, not_done = wait(not_done, return_when=FIRST_COMPLETED)
                    for fut in done:
                        task = futures[fut]
                        try:
                            yield fut.result()
                        except BrokenProcessPool:
                            broken.append(task)
                        except Exception as exc:  # e.g. an unpicklable result
                            yield record_failure(task, runs_dir, exc)
            except BaseException:
                terminate_pool(pool)
                raise
            pool.shutdown(wait=True)
            for task in broken:  # its worker is gone: drop what it left half-written
                for tmp in runs_dir.glob(f"{TMP_PREFIX}{task.run_id}-*"):
                    shutil.rmtree(tmp, ignore_errors=True)
                if attempts[task.run_id] >= MAX_ATTEMPTS:
                    yield record_failure(task, runs_dir, RuntimeError(
                        f"worker process died {attempts[task.run_id]} times"))
                else:
                    pending.append(task)


def _check_reachable(address: str, timeout: float = 5.0) -> None:
    """Fail fast (ValueError) when ``HOST:PORT`` does not accept TCP connections."""
    import socket

    host, sep, port = address.rpartition(":")
    if not sep or "://" in address or not port.isdigit():
        return  # "auto", "ray://..." etc.: leave it to ray.init
    try:
        with socket.create_connection((host, int(port)), timeout=timeout):
            pass
    except OSError as exc:
        raise ValueError(f"--address {address}: cannot connect to a Ray cluster ({exc})"
                         ) from None


def _ray_execute(task: BatchTask) -> dict[str, Any]:
    """Ray task body: run in a node-local temporary directory, return the files."""
    return execute_task(task, None)


def iter_ray(tasks: list[BatchTask], runs_dir: Path, address: str | None,
             workers: int | None = None, isolate: bool = True) -> Iterator[dict[str, Any]]:
    """Submit each task as a Ray task (``num_cpus=1``) and commit results as they finish.

    ``isolate``: each Ray worker process runs one task and exits (``max_calls=1``), for
    the same reason as :func:`iter_local`; a task whose worker dies is retried once.

    ``address`` ``HOST:PORT`` connects to a running cluster; ``None`` starts a local
    instance (``workers`` CPUs). The driver's tasks end with it: on any exit of this
    generator (done, error, Ctrl-C) unfinished tasks are cancelled with ``force=True``
    (their worker processes killed), a Ray started here is shut down, and an ``atexit``
    hook shuts Ray down if the interpreter exits first. Result files travel back through
    the object store, so the driver's ``runs_dir`` need not be visible to the cluster's
    nodes; the scenario files (and networks) must exist at the same paths on every node.
    """
    if not tasks:
        return
    try:
        import ray
    except ImportError:
        raise ValueError("--backend ray: ray is not installed (pip install 'lexsumo[ray]')"
                         ) from None
    started = False
    if address and not ray.is_initialized():
        _check_reachable(address)
    if not ray.is_initialized():
        kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False}
        if address:
            kwargs["address"] = address
        elif workers:
            kwargs["num_cpus"] = int(workers)
        try:
            ray.init(**kwargs)
        except ConnectionError as exc:
            raise ValueError(f"--address {address}: cannot connect to a Ray cluster ({exc})"
                             ) from None
        started = True
        import atexit

        atexit.register(ray.shutdown)  # the job (and its workers) end with the driver
    env = {k: os.environ.get(k, v) for k, v in WORKER_ENV.items()}
    remote = ray.remote(num_cpus=1, max_retries=1, max_calls=1 if isolate else 0)(
        _ray_execute).options(
        runtime_env={"env_vars": env})
    refs: dict[Any, BatchTask] = {}
    try:
        refs = {remote.remote(t): t for t in tasks}
        not_done = list(refs)
        while not_done:
            done, not_done = ray.wait(not_done, num_returns=1)
            for ref in done:
                task = refs.pop(ref)
                try:
                    outcome = ray.get(ref)
                except Exception as exc:  # worker crashed, task error outside the runner
                    yield record_failure(task, runs_dir, exc)
                    continue
                yield commit_files(runs_dir, outcome)
    finally:
        for ref in refs:
            with contextlib.suppress(Exception):
                ray.cancel(ref, force=True)
        if started:
            ray.shutdown()
            sys.stdout.flush()
