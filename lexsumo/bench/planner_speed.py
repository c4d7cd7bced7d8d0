"""Plan time of the fast evaluation beside the reference (``Planner(hoist=False)``),
measured side by side in one process (interleaved repetitions, wall and process CPU
time), at 16 and 32 agents with 1 and 8 starts (8 starts also on one thread, beside the
default of the CPUs available: ``lexsumo.core.startset``), beside the flop count of the compiled
solve (XLA cost analysis; loop bodies are counted once, not per iteration) and the
machine's measured single-core float64 matmul rate.

``cliff_rows``: the 16 -> 32 agent plan time with ``avoid_collision``'s disc pairs summed
elementwise (now) beside the reduce over the (K, A, 3, 3) array it replaced
(:func:`pre_fix_rules`, which XLA's CPU backend hands to a library kernel from 32
agents on)."""

from __future__ import annotations

import contextlib
import time
from collections.abc import Iterator
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

import lexsumo.driving.rules.driving as _driving
import lexsumo.driving.rules.geometry as _geometry
from lexsumo.driving.cases import case_planner_config, get_case, pedestrian, perceive
from lexsumo.driving.planner import Planner
from lexsumo.driving.scene import KIND_VEHICLE


def _reduce_pairs(ego_c: Any, a_c: Any, reach: Any) -> Any:
    """The disc-pair penetration as it was: one reduce over (K, A, ne, na)."""
    dist = _geometry.safe_norm(ego_c[:, None, :, None, :] - a_c[:, :, None, :, :])
    pen = jnp.maximum(0.0, reach[:, :, None, None] - dist)
    return jnp.sum(pen * pen, axis=(2, 3))


@contextlib.contextmanager
def pre_fix_rules() -> Iterator[None]:
    """Within the block, rules traced (a Planner's first plan/evaluation) use the reduce
    formulations the cliff fix replaced (the disc pairs; ``jnp.sum`` over xy pairs,
    ``jnp.min`` over lane segments)."""
    saved = (_driving.disc_pair_penetration, _driving.dot2, _geometry.dot2,
             _geometry.min_last)

    def dot(a: Any, b: Any) -> Any:
        return jnp.sum(a * b, axis=-1)

    (_driving.disc_pair_penetration, _driving.dot2, _geometry.dot2,
     _geometry.min_last) = _reduce_pairs, dot, dot, lambda x: jnp.min(x, axis=-1)
    try:
        yield
    finally:
        (_driving.disc_pair_penetration, _driving.dot2, _geometry.dot2,
         _geometry.min_last) = saved


def _plain_polyline_distance(p: Any, lane_xy: Any, lane_mask: Any) -> Any:
    """``polyline_distance`` as it was before stop 27: every segment's root, reverse mode
    through all of them and their minimum."""
    a = lane_xy[:, :-1, :]
    d = lane_xy[:, 1:, :] - a
    q = p[..., None, None, :] - a
    t = jnp.clip(_geometry.dot2(q, d) / (_geometry.dot2(d, d) + 1e-12), 0.0, 1.0)
    dist = _geometry.safe_norm(q - t[..., None] * d)
    return jnp.where(lane_mask, _geometry.min_last(dist), _geometry.BIG)


@contextlib.contextmanager
def plain_polyline() -> Iterator[None]:
    """Within the block, rules traced use :func:`_plain_polyline_distance`."""
    saved = _driving.polyline_distance
    _driving.polyline_distance = _plain_polyline_distance
    try:
        yield
    finally:
        _driving.polyline_distance = saved


def rulebook_rows(scene: Any, reps: int = 20) -> list[dict[str, Any]]:
    """Rows ``rulebook (paper|traffic), starts, variant (before|now), median wall/cpu ms,
    flops, max_du``: the 16-agent scene planned with each rulebook (the traffic one is
    what ``-c`` runs plan with), its exact corner distances as before stop 27 beside
    now (:func:`plain_polyline`), interleaved."""
    ps, plans = {}, {}
    for book in ("paper", "traffic"):
        for starts in (1, 8):
            cfg = case_planner_config("time-scale", starts=starts).replace(
                rules=None, rulebook=book)
            for v in ("before", "now"):
                p = Planner(cfg)
                with plain_polyline() if v == "before" else contextlib.nullcontext():
                    plans[book, starts, v] = p.plan(scene)  # compiles
                ps[book, starts, v] = p
    t: dict[Any, tuple[list[float], list[float]]] = {k: ([], []) for k in ps}
    for i in range(reps):
        for k, p in ps.items():
            if k[1] > 1 and i % 4:
                continue
            w0, c0 = time.perf_counter(), time.process_time()
            p.plan(scene)
            t[k][0].append((time.perf_counter() - w0) * 1e3)
            t[k][1].append((time.process_time() - c0) * 1e3)
    rows = []
    for (book, starts, v), (wall, cpu) in t.items():
        du = float(np.abs(plans[book, starts, v].u - plans[book, starts, "now"].u).max())
        rows.append({"rulebook": book, "starts": starts, "variant": v, "agents": 16,
                     "median_ms": float(np.median(wall)), "cpu_median_ms": float(np.median(cpu)),
                     "flops": solve_flops(ps[book, starts, v], scene), "max_du": du})
        r = rows[-1]
        print(f"rulebook={book:>7} starts={starts} {v:>6} median={r['median_ms']:7.2f} ms "
              f"cpu={r['cpu_median_ms']:7.2f} ms flops={r['flops']:.3g} "
              f"max|du| vs now={du:.1e}", flush=True)
    return rows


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
    x0 = np.tile([planner.config.vehicle.a_min, 0.0], (planner.config.starts, planner.config.steps))
    comp = planner.solver._fn.lower(x0, np.int64(1), planner.lo, planner.hi, local,
                                    np.int64(0)).compile()
    ca = comp.cost_analysis()
    ca = ca[0] if isinstance(ca, list) else ca
    return float(ca.get("flops", np.nan))


def speed_rows(base_scene: Any, reps: int = 20) -> list[dict[str, Any]]:
    """Rows ``agents, starts, variant (reference|fast|1-thread), threads, median wall/cpu
    ms, flops``."""
    gf = matmul_gflops()
    rows = []
    for agents in (16, 32):
        scene = base_scene if agents == 16 else widen_agents(base_scene, agents)
        for starts in (1, 8):
            cfg = case_planner_config("time-scale", starts=starts)
            ps = {"reference": Planner(cfg.replace(threads=1), hoist=False),
                  "fast": Planner(cfg)}  # the default threads (the CPUs available)
            if starts > 1 and ps["fast"].solver.threads > 1:
                ps["1-thread"] = Planner(cfg.replace(threads=1))
            plans = {v: p.plan(scene) for v, p in ps.items()}  # compile outside the timing
            t: dict[str, tuple[list[float], list[float]]] = {v: ([], []) for v in ps}
            for _ in range(reps if starts == 1 else max(reps // 4, 3)):
                for v, p in ps.items():
                    w0, c0 = time.perf_counter(), time.process_time()
                    p.plan(scene)
                    t[v][0].append((time.perf_counter() - w0) * 1e3)
                    t[v][1].append((time.process_time() - c0) * 1e3)
            for v, p in ps.items():
                du = float(np.abs(plans[v].u - plans["reference"].u).max())
                fl = solve_flops(p, scene)
                rows.append({"agents": agents, "starts": starts, "variant": v,
                             "threads": p.solver.threads,
                             "median_ms": float(np.median(t[v][0])),
                             "cpu_median_ms": float(np.median(t[v][1])), "flops": fl,
                             "flop_ms_at_peak": fl / (gf * 1e6), "matmul_gflops": gf,
                             "max_du": du, "rank": plans[v].rank})
                print(_fmt(rows[-1]), flush=True)
    return rows


def cliff_rows(base_scene: Any, reps: int = 20, starts: int = 1) -> list[dict[str, Any]]:
    """Rows ``agents, variant (pre-fix|now), median wall/cpu ms, ratio_32_16``: the fast
    planner at 16 and 32 agents, compiled with and without :func:`pre_fix_rules`,
    timed side by side (interleaved repetitions)."""
    scenes = {16: base_scene, 32: widen_agents(base_scene, 32)}
    ps, plans = {}, {}
    for agents, scene in scenes.items():
        for v in ("pre-fix", "now"):
            p = Planner(case_planner_config("time-scale", starts=starts))
            with pre_fix_rules() if v == "pre-fix" else contextlib.nullcontext():
                plans[agents, v] = p.plan(scene)  # compiles
            ps[agents, v] = p
    t: dict[Any, tuple[list[float], list[float]]] = {k: ([], []) for k in ps}
    for _ in range(reps):
        for k, p in ps.items():
            w0, c0 = time.perf_counter(), time.process_time()
            p.plan(scenes[k[0]])
            t[k][0].append((time.perf_counter() - w0) * 1e3)
            t[k][1].append((time.process_time() - c0) * 1e3)
    rows = []
    for (agents, v), (wall, cpu) in t.items():
        du = float(np.abs(plans[agents, v].u - plans[agents, "now"].u).max())
        rows.append({"agents": agents, "starts": starts, "variant": v,
                     "median_ms": float(np.median(wall)), "cpu_median_ms": float(np.median(cpu)),
                     "ratio_32_16": float(np.median(t[32, v][0]) / np.median(t[16, v][0])),
                     "cpu_ratio_32_16": float(np.median(t[32, v][1]) / np.median(t[16, v][1])),
                     "max_du": du})
        r = rows[-1]
        print(f"cliff agents={agents:>2} starts={starts} {v:>7} median={r['median_ms']:7.2f} ms "
              f"cpu={r['cpu_median_ms']:7.2f} ms 32/16={r['ratio_32_16']:.2f} "
              f"(cpu {r['cpu_ratio_32_16']:.2f}) max|du| vs now={du:.1e}", flush=True)
    return rows


def evaluate_motion_rows(scene: Any, reps: int = 30, calls: int = 20) -> list[dict[str, Any]]:
    """Rows ``variant, ms_per_call, cpu_ms_per_call, max_dv``: ``Planner.evaluate_motion``
    on a 5-sample executed motion of the 16-agent ``scene``, side by side (interleaved):
    ``before`` (validate + numpy lane window + jitted rules, rules compiled with
    :func:`pre_fix_rules`), ``new-scene`` (a scene not seen before: one jitted call, as in
    the ``sumo`` method) and ``after-plan`` (the scene :meth:`Planner.plan` just windowed)."""
    motion = np.zeros((6, 4))
    motion[:, 0], motion[:, 1], motion[:, 3] = np.linspace(0.0, 2.0, 6), 0.05, 10.0
    old, new = (Planner(case_planner_config("time-scale", starts=1)) for _ in range(2))
    with pre_fix_rules():
        ref = old._evaluate_motion_host(scene, motion, 0.04)  # compiles
    new.plan(scene)
    fns = {"before": lambda: old._evaluate_motion_host(scene._replace(), motion, 0.04),
           "new-scene": lambda: new.evaluate_motion(scene._replace(), motion, 0.04),
           "after-plan": lambda: new.evaluate_motion(scene, motion, 0.04)}
    dv = {k: max(abs(f()[n] - ref[n]) for n in ref) for k, f in fns.items()}
    t: dict[str, tuple[list[float], list[float]]] = {k: ([], []) for k in fns}
    for _ in range(reps):
        for k, f in fns.items():
            w0, c0 = time.perf_counter(), time.process_time()
            for _ in range(calls):
                f()
            t[k][0].append((time.perf_counter() - w0) * 1e3 / calls)
            t[k][1].append((time.process_time() - c0) * 1e3 / calls)
    rows = []
    for k, (wall, cpu) in t.items():
        rows.append({"variant": k, "agents": 16, "ms_per_call": float(np.median(wall)),
                     "cpu_ms_per_call": float(np.median(cpu)), "max_dv": float(dv[k])})
        print(f"evaluate_motion agents=16 {k:>10} {rows[-1]['ms_per_call']:6.3f} ms/call "
              f"cpu={rows[-1]['cpu_ms_per_call']:6.3f} ms max|dv|={dv[k]:.1e}", flush=True)
    return rows


def _fmt(r: dict[str, Any]) -> str:
    return (f"speed agents={r['agents']:>2} starts={r['starts']} {r['variant']:>9} "
            f"threads={r['threads']} "
            f"median={r['median_ms']:7.2f} ms cpu={r['cpu_median_ms']:7.2f} ms "
            f"flops={r['flops']:.3g} ({r['flop_ms_at_peak']:.3f} ms at "
            f"{r['matmul_gflops']:.1f} GFLOP/s) rank={r['rank']} max|du|={r['max_du']:.1e}")


def sixteen_agent_case() -> Any:
    """The infeasible-jaywalker case with 9 kerb pedestrians and 6 oncoming cars: 16 agents."""
    case = get_case("jaywalker-infeasible")
    agents = list(case.agents)
    for i in range(9):
        agents.append(pedestrian(25.0 + 6.0 * i, -2.6 - 0.2 * (i % 3)))  # on the kerb
    for i in range(6):
        agents.append({"xy": (40.0 + 15.0 * i, case.lane_width), "vel": (-10.0, 0.0),
                       "heading": np.pi, "length": 4.5, "width": 1.8, "mass": 1500.0,
                       "kind": KIND_VEHICLE})
    return case.__class__("jaywalker-16-agents", case.ego0, tuple(agents))


def sixteen_agent_scene() -> Any:

    case = sixteen_agent_case()
    return perceive(case, case.ego0)


def _loop_us(fn: Any, z0: Any, data: Any, n: int = 200, reps: int = 7) -> float:
    """Best per-call µs of ``fn(z, data)`` in a jitted loop of ``n`` calls."""
    out = jax.eval_shape(fn, z0, data)

    @jax.jit
    def loop(z: Any, d: Any) -> Any:
        def body(i: Any, c: Any) -> Any:
            return c + fn(z + 1e-12 * jnp.sum(c), d)
        return jax.lax.fori_loop(0, n, body, jnp.zeros(out.shape))

    loop(z0, data).block_until_ready()
    best = np.inf
    for _ in range(reps):
        t0 = time.perf_counter()
        loop(z0, data).block_until_ready()
        best = min(best, (time.perf_counter() - t0) / n * 1e6)
    return float(best)


def floor_rows(scene: Any, reps: int = 30) -> list[dict[str, Any]]:
    """Row ``iterations, evaluations, value_grad_us, trial_us, floor_ms, evaluations_ms,
    plan_ms``: a
    one-start plan of ``scene`` with its rule evaluations counted (a debug callback in a
    planner of its own), one value-and-gradient and one forward evaluation timed in a
    jitted loop, the schedule's floor ``iterations x (value_grad + trial)`` and the
    counted evaluations' time, beside the plan's median wall time (docs/SOLVERS.md,
    "Where the evaluations go")."""
    counted = Planner(case_planner_config("time-scale", starts=1))
    solver, calls = counted.solver, [0]
    frame = solver._frame

    def counting_frame(lo: Any, hi: Any, data: Any) -> tuple[Any, ...]:
        *head, level_fn = frame(lo, hi, data)

        def fn(z: Any) -> Any:
            jax.debug.callback(lambda: calls.__setitem__(0, calls[0] + 1))
            return level_fn(z)

        return (*head, fn)

    solver._frame = counting_frame  # type: ignore[method-assign]
    counted.plan(scene)  # compiles
    calls[0] = 0
    plan = counted.plan(scene)
    evals = calls[0]
    timed = Planner(case_planner_config("time-scale", starts=1))
    timed.plan(scene)
    wall = []
    for _ in range(reps):
        t0 = time.perf_counter()
        timed.plan(scene)
        wall.append((time.perf_counter() - t0) * 1e3)
    data = timed._local(scene)

    def levels(z: Any, d: Any) -> Any:
        return timed.solver._frame(timed.lo, timed.hi, d)[4](z)

    z0 = jnp.full(timed.lo.shape, 0.5)
    fwd = _loop_us(levels, z0, data)
    vg = _loop_us(jax.grad(lambda z, d: jnp.sum(levels(z, d))), z0, data)
    it = plan.iterations
    row = {"agents": int(np.sum(scene.agent_mask)), "iterations": it, "evaluations": evals,
           "value_grad_us": vg, "trial_us": fwd, "floor_ms": it * (vg + fwd) / 1e3,
           "evaluations_ms": (it * vg + (evals - it) * fwd) / 1e3,
           "plan_ms": float(np.median(wall))}
    print(f"floor agents={row['agents']} iterations={it} evaluations={evals} "
          f"value+grad={vg:.1f} us trial={fwd:.1f} us floor={row['floor_ms']:.2f} ms "
          f"evaluations={row['evaluations_ms']:.2f} ms plan={row['plan_ms']:.2f} ms",
          flush=True)
    return [row]
