"""``lexsumo bench planner``: plan time and minimum-rank share per method and case study.

For each method (Algorithm 1, Algorithm 2, DWS) and offline case study, run the closed
loop (10 s, ``--quick``: 3 s) with the default planner (8 starts) and report the plan
time (median, p99, ms of host wall time per ``Planner.plan``, compile excluded by a
warm-up plan) and the share of steps whose plan has the minimum rank found by a dense
search over the inputs (``offline.dense_min_rank``). A last row times ``time-scale`` with
one start on the jaywalker scene padded with 15 further agents (16 in all).

First, ``planner_speed.speed_rows``: the fast evaluation beside the reference
(``Planner(hoist=False)``) side by side at 16 and 32 agents, 1 and 8 starts, with the
compiled solve's flop count and the measured matmul rate (rows under ``"speed"``);
``cliff_rows``: the 16 -> 32 agent plan time before/after the avoid_collision fix
(``"cliff"``); ``evaluate_motion_rows``: ms per ``Planner.evaluate_motion`` call on the
16-agent scene before/after (``"evaluate_motion"``); ``rulebook_rows``: the paper and the
traffic rulebook (what ``-c`` runs plan with) on the 16-agent scene, exact corner
distances as before stop 27 beside now (``"rulebooks"``).

Rows: ``method, case, starts, agents, steps, median_ms, p99_ms, min_rank_share,
cpu_median_ms`` (process CPU time per plan, 16-agent row only: the machine is shared, so
wall time alone is noisy; None elsewhere).
"""

from __future__ import annotations

import json
import time
from typing import Any

import numpy as np

from lexsumo.driving.cases import (
    CASES,
    case_planner_config,
    closed_loop,
    dense_min_rank,
    get_case,
    perceive,
)
from lexsumo.driving.planner import Planner

METHODS = ("time-scale", "central-path", "dws")


def _row(method: str, case: str, starts: int, agents: int, ms: np.ndarray,
         share: float, cpu: np.ndarray | None = None) -> dict[str, Any]:
    return {"method": method, "case": case, "starts": starts, "agents": agents,
            "steps": int(len(ms)), "median_ms": float(np.median(ms)),
            "p99_ms": float(np.percentile(ms, 99)), "min_rank_share": float(share),
            "cpu_median_ms": None if cpu is None else float(np.median(cpu))}


def main(args: Any) -> int:
    quick = bool(getattr(args, "quick", False))
    duration = 3.0 if quick else None
    from lexsumo.bench.planner_speed import (
        cliff_rows,
        evaluate_motion_rows,
        floor_rows,
        rulebook_rows,
        sixteen_agent_case,
        sixteen_agent_scene,
        speed_rows,
    )

    speed = speed_rows(sixteen_agent_scene(), reps=10 if quick else 30)
    cliff = cliff_rows(sixteen_agent_scene(), reps=10 if quick else 30)
    evm = evaluate_motion_rows(sixteen_agent_scene(), reps=10 if quick else 30)
    books = rulebook_rows(sixteen_agent_scene(), reps=8 if quick else 24)
    floor = floor_rows(sixteen_agent_scene(), reps=10 if quick else 30)
    rows: list[dict[str, Any]] = []
    for method in METHODS:
        planner = Planner(case_planner_config(method))
        for name in CASES:
            case = get_case(name)
            planner.plan(perceive(case, case.ego0))  # compile outside the timing
            r = closed_loop(planner, case, duration, keep_scenes=True)
            best = np.array([dense_min_rank(planner, s) for s in r.scenes])
            rows.append(_row(method, name, planner.config.starts, len(case.agents),
                             r.plan_ms, np.mean(r.ranks >= best)))
            print(_fmt(rows[-1]), flush=True)
    case = sixteen_agent_case()
    planner = Planner(case_planner_config("time-scale", starts=1))
    scene = perceive(case, case.ego0)
    planner.plan(scene)
    n = 30 if quick else 200
    ms, cpu, ranks = [], [], []
    for _ in range(n):
        t0, c0 = time.perf_counter(), time.process_time()
        plan = planner.plan(scene)
        ms.append((time.perf_counter() - t0) * 1e3)
        cpu.append((time.process_time() - c0) * 1e3)
        ranks.append(plan.rank)
    best = dense_min_rank(planner, scene)
    rows.append(_row("time-scale", case.name, 1, len(case.agents), np.asarray(ms),
                     np.mean(np.asarray(ranks) >= best), np.asarray(cpu)))
    print(_fmt(rows[-1]), flush=True)
    if getattr(args, "json", None):
        with open(args.json, "w") as fh:
            json.dump({"speed": speed, "cliff": cliff, "evaluate_motion": evm,
                       "rulebooks": books, "floor": floor, "cases": rows}, fh, indent=1)
    return 0


def _fmt(r: dict[str, Any]) -> str:
    return (f"{r['method']:>13} {r['case']:>22} starts={r['starts']} agents={r['agents']:>2} "
            f"steps={r['steps']:>3} median={r['median_ms']:8.2f} ms p99={r['p99_ms']:8.2f} ms "
            f"min_rank_share={r['min_rank_share']:.2f}"
            + ("" if r["cpu_median_ms"] is None else f" cpu={r['cpu_median_ms']:.2f} ms"))
