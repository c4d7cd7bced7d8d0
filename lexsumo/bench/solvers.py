"""``lexsumo bench solvers [--json FILE] [--quick]``: speed and minimum-rank share per method.

For every case in ``lexsumo.bench.problems`` the same seeded instances (x0, data) are
solved by every method (time-scale with the geometric and the adaptive λ schedule,
central-path, preemptive, weighted-sum, dws; the planner's time-scale options, lex-polish)
with 1 and 16 starts. The first call of
each solver (compilation) is timed separately and excluded. ``min_rank_share`` is the
share of instances whose returned rank equals the minimum rank: the case's known
minimum rank, else the lowest-violating rank any run reached on that instance.

Row keys: method, schedule, case, starts, n, median_ms, p99_ms (wall time per solve),
cpu_median_ms (process CPU time per solve: less sensitive to a loaded machine), min_rank_share,
mean_iterations, compile_s, speedup_vs_preemptive (median of preemptive with 1 start
on the same case / this median), load_avg_1m (1-minute load average after the config ran).
"""

from __future__ import annotations

import json
import os
import pathlib
import time
from typing import Any

import numpy as np

from lexsumo.bench.problems import Case, all_cases
from lexsumo.core.solvers import make_solver

CONFIGS: list[tuple[str, str, dict[str, Any]]] = [
    ("time-scale", "geometric", {}),
    ("time-scale", "adaptive", {"schedule": "adaptive"}),
    ("central-path", "central-path", {}),
    ("preemptive", "-", {}),
    ("weighted-sum", "-", {}),
    ("dws", "-", {}),
    # the planner's time-scale (two initial λ, kept starts; 1 start: λ0 = 1 only) and the
    # new lex-polish method
    ("time-scale", "2 lam0 + keep", {"lam0_starts": [1.0, 10.0], "keep_start": True}),
    ("lex-polish", "geometric", {}),
]


def _run_config(
    case: Case, method: str, opts: dict[str, Any], starts: int, inst: list
) -> tuple[list[float], list[float], list[int], list[int], float]:
    if starts % len(opts.get("lam0_starts", [1.0])):
        opts = {k: v for k, v in opts.items() if k != "lam0_starts"}
    solver = make_solver(case.rb, method, len(case.lo), starts=starts, **opts)
    x0, d = inst[0]
    t0 = time.perf_counter()
    solver(x0, case.lo, case.hi, data=d, seed=0)
    compile_s = time.perf_counter() - t0
    ms, cpu, ranks, its = [], [], [], []
    for k, (x0, d) in enumerate(inst):
        c0 = time.process_time()
        r = solver(x0, case.lo, case.hi, data=d, seed=k)
        cpu.append((time.process_time() - c0) * 1e3)
        ms.append(r.wall_ms)
        ranks.append(r.rank)
        its.append(r.iterations)
    return ms, cpu, ranks, its, compile_s


def run_bench(quick: bool = False, cases: list[Case] | None = None) -> list[dict[str, Any]]:
    """Run every case x config x starts; returns the JSON rows."""
    n = 8 if quick else 30
    n_slow = 4 if quick else 6  # preemptive with 16 starts (sequential scipy solves)
    rows: list[dict[str, Any]] = []
    for case in cases or all_cases():
        rng = np.random.default_rng(12345)
        inst = [case.sample(rng) for _ in range(n)]
        raw, loads = [], []
        for method, schedule, opts in CONFIGS:
            for starts in (1, 16):
                sub = inst[:n_slow] if (method == "preemptive" and starts > 1) else inst
                ms, cpu, ranks, its, comp = _run_config(case, method, opts, starts, sub)
                raw.append((method, schedule, starts, ms, cpu, ranks, its, comp))
                loads.append(os.getloadavg()[0])
        # reference minimum rank: known, else the best (highest) rank reached by any run
        ref = np.full(n, case.min_rank if case.min_rank is not None else -1)
        if case.min_rank is None:
            for *_, ranks, _its, _c in raw:
                ref[: len(ranks)] = np.maximum(ref[: len(ranks)], ranks)
        pre = next((np.median(r[3]) for r in raw if r[0] == "preemptive" and r[2] == 1), None)
        for (method, schedule, starts, ms, cpu, ranks, its, comp), load in zip(
            raw, loads, strict=True
        ):
            med = float(np.median(ms))
            rows.append(
                {
                    "method": method,
                    "schedule": schedule,
                    "case": case.name,
                    "starts": starts,
                    "n": len(ms),
                    "median_ms": round(med, 4),
                    "p99_ms": round(float(np.percentile(ms, 99)), 4),
                    "cpu_median_ms": round(float(np.median(cpu)), 4),
                    "min_rank_share": round(
                        float(np.mean(np.asarray(ranks) >= ref[: len(ranks)])), 4
                    ),
                    "mean_iterations": round(float(np.mean(its)), 1),
                    "compile_s": round(comp, 3),
                    "speedup_vs_preemptive": round(pre / med, 1) if pre and med > 0 else None,
                    "load_avg_1m": round(load, 2),  # machine load while measured
                }
            )
    return rows


def format_table(rows: list[dict[str, Any]]) -> str:
    cols = ["case", "method", "schedule", "starts", "n", "median_ms", "p99_ms", "cpu_median_ms",
            "min_rank_share", "mean_iterations", "speedup_vs_preemptive", "compile_s"]
    head = ["case", "method", "schedule", "K", "n", "median ms", "p99 ms", "cpu ms", "min-rank",
            "iters", "x preempt", "compile s"]
    table = [head] + [[str(r[c]) for c in cols] for r in rows]
    widths = [max(len(row[i]) for row in table) for i in range(len(head))]
    lines = ["  ".join(v.rjust(w) for v, w in zip(row, widths, strict=True)) for row in table]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def main(args: Any) -> int:
    rows = run_bench(quick=bool(getattr(args, "quick", False)))
    print(format_table(rows))
    out = getattr(args, "json", None)
    if out:
        path = pathlib.Path(out)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(rows, indent=1))
        print(f"wrote {len(rows)} rows to {path}")
    return 0
