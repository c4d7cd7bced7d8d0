"""``lexsumo bench batch [--json FILE] [--quick] [--ray]``: batch throughput, 1 vs 2 workers.

Local: 1 and 2 spawned worker processes. ``--ray``: the same batch on a Ray cluster of 1
and of 2 nodes (1 CPU each) started on loopback (``lexsumo.batch.cluster.LocalCluster``).

A fixed small batch (``post_overtake``, 1 s simulated per run; ``sumo`` and ``time-scale``
with 2 planner starts over 4 seeds = 8 runs, or 4 ``sumo`` runs with ``--quick``) runs once
as a warm-up (JAX compilation cache, file cache), then with 1 and with 2 workers,
alternating (1, 2, 2, 1; once with ``--quick``), keeping the best wall time of each count
so that a load spike from other processes does not decide the speed-up. Each run gets a
fresh worker process, as in production, so process start-up is part of the cost.

Rows: ``workers, runs, wall_s, runs_per_min, speedup`` (vs 1 worker), plus ``cpu_count``
and the 1-minute load average before the measurement (other processes on the machine
distort the speed-up). Target: speedup >= 1.8 with 2 workers on 2 idle cores.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import tempfile
import time
from pathlib import Path
from typing import Any

SCENARIO = Path(__file__).resolve().parents[2] / "scenarios" / "post_overtake.toml"


def _spec(path: Path, quick: bool) -> Path:
    methods = ["sumo"] if quick else ["sumo", "time-scale"]
    path.write_text(f'name = "bench_batch"\nscenarios = ["{SCENARIO}"]\n'
                    f"methods = {json.dumps(methods)}\nseeds = [0, 1, 2, 3]\nduration = 1.0\n"
                    '[overrides]\n"planner.starts" = 2\n')
    return path


def measure(workers_list: tuple[int, ...] = (1, 2), quick: bool = False,
            ray: bool = False) -> list[dict[str, Any]]:
    """Run the fixed batch with each worker (or Ray node) count; one row per count, best
    of the repetitions."""
    from lexsumo.batch.runner import run_batch
    from lexsumo.batch.spec import load_spec, parse_spec

    root = Path(tempfile.mkdtemp(prefix="lexsumo-bench-batch-"))
    rows: list[dict[str, Any]] = []
    try:
        spec = load_spec(_spec(root / "spec.toml", quick))
        warm = parse_spec({**spec.raw, "seeds": [99]}, spec.path)  # one run per method
        run_batch(warm, root / "warm", workers=2, progress=False)
        order = list(workers_list) if quick else [*workers_list, *workers_list[::-1]]
        best: dict[int, dict[str, Any]] = {}
        for i, w in enumerate(order):
            load1 = os.getloadavg()[0]
            wall, res = _timed(spec, root / f"r{i}w{w}", w, ray)
            if res.failed:
                raise RuntimeError(f"bench batch had failed runs:\n{res.summary()}")
            row = {"backend": "ray" if ray else "local", "workers": w, "runs": res.total,
                   "wall_s": round(wall, 2),
                   "runs_per_min": round(res.total / wall * 60, 2),
                   "walls_s": [*best.get(w, {}).get("walls_s", []), round(wall, 2)],
                   "cpu_count": os.cpu_count(), "load_avg_1min": round(load1, 2)}
            if w not in best or wall < best[w]["wall_s"]:
                best[w] = row
            else:
                best[w]["walls_s"] = row["walls_s"]
        rows = [best[w] for w in workers_list]
    finally:
        shutil.rmtree(root, ignore_errors=True)
    base = rows[0]["runs_per_min"] if rows else 0.0
    for r in rows:
        r["speedup"] = round(r["runs_per_min"] / base, 3) if base else None
    return rows


def _timed(spec: Any, out: Path, workers: int, ray: bool) -> tuple[float, Any]:
    """Wall time s and result of one batch: ``workers`` local processes or Ray nodes.

    For Ray the cluster start-up is not timed (a cluster is started once per job)."""
    from lexsumo.batch.runner import run_batch

    if not ray:
        t0 = time.perf_counter()
        res = run_batch(spec, out, workers=workers, progress=False)
        return time.perf_counter() - t0, res
    from lexsumo.batch.cluster import LocalCluster

    with LocalCluster(nodes=workers, cpus_per_node=1) as address:
        t0 = time.perf_counter()
        res = run_batch(spec, out, backend="ray", address=address, progress=False)
        return time.perf_counter() - t0, res


def main(args: argparse.Namespace) -> int:
    """Print the table; write the rows as JSON to ``args.json`` if given."""
    ray = bool(getattr(args, "ray", False))
    rows = measure(quick=bool(getattr(args, "quick", False)), ray=ray)
    unit = "nodes" if ray else "workers"
    print(f"{unit:>7} {'runs':>5} {'wall_s':>8} {'runs/min':>9} {'speedup':>8} {'load':>6}")
    for r in rows:
        print(f"{r['workers']:>7} {r['runs']:>5} {r['wall_s']:>8.1f} {r['runs_per_min']:>9.2f} "
              f"{r['speedup']:>8.2f} {r['load_avg_1min']:>6.1f}")
    if getattr(args, "json", None):
        Path(args.json).write_text(json.dumps(rows, indent=2) + "\n")
    return 0
