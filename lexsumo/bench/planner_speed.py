"""Plan time of the fast evaluation beside the reference (``Planner(hoist=False)``),
measured side by side in one process (interleaved repetitions, wall and process CPU
time), at 16 and 32 agents with 1 and 8 starts, beside the flop count of the compiled
solve (XLA cost analysis; loop bodies are counted once, not per iteration) and the
machine's measured single-core float64 matmul rate."""

from __future__ import annotations

import time
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from lexsumo.driving.cases import case_planner_config, perceive
from lexsumo.driving.planner import Planner


def matmul_gflops(n: int = 256, reps: int = 20) -> float:
    """Measured float64 matmul rate (GFLOP/s, process CPU time) of an ``n x n`` product."""
    a = jnp.asarray(np.random.default_rng(0).standard_normal((n, n)))
    f = jax.jit(lambda x: x @ x)
    f(a).block_until_ready()
    c0 = time.process_time()
    for _ in range(reps):
        f(a).block_until_ready()
    return 2.0 * n**3 * reps / max(time.process_time() - c0, 1e-9) / 1e9


def widen_agents(scene: Any, n: int) -> Any:
    """``scene`` with its agent arrays repeated to ``n`` agents (extra copies shifted
    50 m further along x), to time the planner beyond MAX_AGENTS."""
    a = scene.agent_xy.shape[0]
    reps = -(-n // a)

    def tile(x: np.ndarray) -> np.ndarray:
        return np.concatenate([np.asarray(x)] * reps)[:n]

    xy = tile(scene.agent_xy) + np.repeat(np.arange(reps) * 50.0, a)[:n, None] * [1.0, 0.0]
    keys = ("agent_vel", "agent_heading", "agent_length", "agent_width", "agent_mass",
            "agent_kind", "agent_mask", "agent_on_road")
    return scene._replace(agent_xy=xy, **{k: tile(getattr(scene, k)) for k in keys})


def solve_flops(planner: Planner, scene: Any) -> float:
    """XLA's flop count of the planner's compiled solve on ``scene``."""
    local = planner._local(scene)
    x0 = np.tile([planner.config.vehicle.a_min, 0.0], planner.config.steps)
    if planner.config.starts > 1:
        x0 = np.stack([x0, x0])
    comp = planner.solver._fn.lower(x0, planner.lo, planner.hi, local, np.int64(0)).compile()
    ca = comp.cost_analysis()
    ca = ca[0] if isinstance(ca, list) else ca
    return float(ca.get("flops", np.nan))


def speed_rows(base_scene: Any, reps: int = 20) -> list[dict[str, Any]]:
    """Rows ``agents, starts, variant (reference|fast), median wall/cpu ms, flops``."""
    gf = matmul_gflops()
    rows = []
    for agents in (16, 32):
        scene = base_scene if agents == 16 else widen_agents(base_scene, agents)
        for starts in (1, 8):
            ps = {v: Planner(case_planner_config("time-scale", starts=starts), hoist=v == "fast")
                  for v in ("reference", "fast")}
            plans = {v: p.plan(scene) for v, p in ps.items()}  # compile outside the timing
            t: dict[str, tuple[list[float], list[float]]] = {v: ([], []) for v in ps}
            for _ in range(reps if starts == 1 else max(reps // 4, 3)):
                for v, p in ps.items():
                    w0, c0 = time.perf_counter(), time.process_time()
                    p.plan(scene)
                    t[v][0].append((time.perf_counter() - w0) * 1e3)
                    t[v][1].append((time.process_time() - c0) * 1e3)
            du = float(np.abs(plans["fast"].u - plans["reference"].u).max())
            for v, p in ps.items():
                fl = solve_flops(p, scene)
                rows.append({"agents": agents, "starts": starts, "variant": v,
                             "median_ms": float(np.median(t[v][0])),
                             "cpu_median_ms": float(np.median(t[v][1])), "flops": fl,
                             "flop_ms_at_peak": fl / (gf * 1e6), "matmul_gflops": gf,
                             "max_du": du, "rank": plans[v].rank})
                print(_fmt(rows[-1]), flush=True)
    return rows


def _fmt(r: dict[str, Any]) -> str:
    return (f"speed agents={r['agents']:>2} starts={r['starts']} {r['variant']:>9} "
            f"median={r['median_ms']:7.2f} ms cpu={r['cpu_median_ms']:7.2f} ms "
            f"flops={r['flops']:.3g} ({r['flop_ms_at_peak']:.3f} ms at "
            f"{r['matmul_gflops']:.1f} GFLOP/s) rank={r['rank']} max|du|={r['max_du']:.1e}")


def sixteen_agent_scene() -> Any:
    from lexsumo.bench.planner import _sixteen_agent_case

    case = _sixteen_agent_case()
    return perceive(case, case.ego0)
