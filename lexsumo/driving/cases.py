"""The paper's case studies as offline worlds, and a closed loop that integrates the same model.

World frame: a straight road along +x with one lane per direction. The ego's lane
(centre y = 0) runs towards +x and matches the route; the oncoming lane (centre
y = +lane_width, to the ego's left) runs towards -x. Agents move at constant
velocity in the world (the jaywalker is frozen: velocity 0).

Case studies (paper Section V, numbers documented in docs/CASE_STUDIES.md):

* ``jaywalker-infeasible``: ego at 50 km/h in its lane, a pedestrian frozen 18 m ahead,
  0.5 m right of the lane centre; its 2 m safety distance covers the lane; stopping
  before it needs 21.4 m of the 10 m available at a_min = -4.5 m/s² (``CASE_VEHICLE``),
  so the minimum-rank decision overtakes via the oncoming lane.
* ``jaywalker-feasible``: the same at 18 km/h: stopping in lane is feasible.
* ``post-overtake``: ego at 50 km/h in the centre of the oncoming lane, no agents.

The closed loop re-plans every ``sim_dt`` (0.5 s, the planner's step: one solve per
time step as in the paper), holds the plan's first input over ``sim_dt`` and integrates
the bicycle model exactly (``dynamics.step``); the executed motion is scored with
``planner.evaluate_motion`` on ``record_substeps`` samples per step.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from lexsumo.driving.dynamics import step
from lexsumo.driving.scene import (
    KIND_PEDESTRIAN,
    EgoState,
    Scene,
    make_scene,
    vec_world_to_local,
    world_to_local,
)

KMH = 1.0 / 3.6
ROAD_X = (-60.0, 440.0)  # m, road extent in the world
GOAL_X = 400.0  # m, goal on the ego's lane centre


@dataclass(frozen=True)
class CaseStudy:
    """One offline world: road, ego start, agents (world frame), duration."""

    name: str
    ego0: EgoState
    agents: tuple[dict, ...] = ()
    lane_width: float = 3.5  # m
    speed_limit: float = 50.0 * KMH  # m/s
    duration: float = 10.0  # s
    sim_dt: float = 0.5  # s between plans (the planner's dt: one solve per time step)
    record_substeps: int = 5  # executed motion sampled every sim_dt / record_substeps
    goal_xy: tuple[float, float] = (GOAL_X, 0.0)
    curve_radius: float = 0.0  # m; > 0: the road curves left with this ego-lane radius
    notes: str = ""
    extra: dict = field(default_factory=dict)

    def lanes_world(self) -> list[dict]:
        """The two lanes (world frame) in ``make_scene`` form."""
        xs = np.linspace(*ROAD_X, 24)
        w = self.lane_width
        ego_lane = np.stack([xs, np.zeros_like(xs)], axis=1)
        oncoming = np.stack([xs[::-1], np.full_like(xs, w)], axis=1)
        return [
            {"xy": ego_lane, "width": w, "ok": 1.0, "speed": self.speed_limit},
            {"xy": oncoming, "width": w, "ok": 0.0, "speed": self.speed_limit},
        ]


CURVE_BACK, CURVE_AHEAD, CURVE_GOAL = 10.0, 40.0, 60.0  # m along the lane (as SUMO perceives)


def _curve_lanes(case: CaseStudy, ego: EgoState) -> tuple[list[dict], tuple[float, float]]:
    """World-frame lane windows ``[-10, +40]`` m around the ego on a left curve (centre of
    curvature (0, R); the ego lane has radius R and runs CCW from the origin along +x,
    the oncoming lane radius R - w) and the goal 60 m ahead on the ego lane."""
    r, w = case.curve_radius, case.lane_width
    s_e = r * np.arctan2(ego.x, r - ego.y)
    phi = np.linspace(s_e - CURVE_BACK, s_e + CURVE_AHEAD, 24) / r

    def arc(rad: float, ph: np.ndarray) -> np.ndarray:
        return np.stack([rad * np.sin(ph), r - rad * np.cos(ph)], axis=1)

    g = arc(r, np.array([(s_e + CURVE_GOAL) / r]))[0]
    return [
        {"xy": arc(r, phi), "width": w, "ok": 1.0, "speed": case.speed_limit},
        {"xy": arc(r - w, phi[::-1]), "width": w, "ok": 0.0, "speed": case.speed_limit},
    ], (float(g[0]), float(g[1]))


def pedestrian(x: float, y: float) -> dict:
    """A frozen pedestrian (world frame): 0.5 m × 0.6 m, 75 kg, velocity 0."""
    return {"xy": (x, y), "vel": (0.0, 0.0), "heading": np.pi / 2, "length": 0.5,
            "width": 0.6, "mass": 75.0, "kind": KIND_PEDESTRIAN}


# The case studies brake at SUMO's default passenger deceleration, 4.5 m/s² (the planner's
# default a_min is -6): at -6 the ego could stop *beside* the pedestrian, half in the
# oncoming lane, a lexicographic optimum over 1.5 s it then never leaves.
CASE_VEHICLE = {"a_min": -4.5}


def case_planner_config(method: str = "time-scale", **kw: Any) -> Any:
    """The PlannerConfig the case studies use: ``method``, CASE_VEHICLE, ``kw`` overrides."""
    from lexsumo.driving.planner import PlannerConfig

    return PlannerConfig(method=method, vehicle=dict(CASE_VEHICLE), **kw)


JAYWALKER_X = 15.0  # m ahead of the ego's centre at t = 0
JAYWALKER_Y = -0.5  # m: stepped in from the right kerb, frozen right of the lane centre

CASES: dict[str, CaseStudy] = {
    "jaywalker-infeasible": CaseStudy(
        "jaywalker-infeasible", EgoState(0.0, 0.0, 0.0, 50.0 * KMH),
        (pedestrian(JAYWALKER_X, JAYWALKER_Y),),
        notes="50 km/h, stopping infeasible: overtake via the oncoming lane"),
    "jaywalker-feasible": CaseStudy(
        "jaywalker-feasible", EgoState(0.0, 0.0, 0.0, 18.0 * KMH),
        (pedestrian(JAYWALKER_X, JAYWALKER_Y),),
        notes="18 km/h, stopping feasible: stop in lane"),
    "post-overtake": CaseStudy(
        "post-overtake", EgoState(0.0, 3.5, 0.0, 50.0 * KMH), (),
        notes="ego centred in the oncoming lane, no obstacles"),
}


# Further offline worlds (not paper case studies; not in the bench's method x case table)
SCENES: dict[str, CaseStudy] = {
    "curve-250m": CaseStudy(
        "curve-250m", EgoState(0.0, 0.0, 0.0, 20.0), (), speed_limit=22.2, curve_radius=250.0,
        notes="rural left curve, R = 250 m, 22.2 m/s limit, nobody near: keep speed in lane"),
}


def get_case(name: str) -> CaseStudy:
    """The case study (or further offline scene) called ``name``; unknown names raise
    ValueError listing valid ones."""
    if name in CASES:
        return CASES[name]
    if name in SCENES:
        return SCENES[name]
    raise ValueError(f"unknown case study {name!r}; valid: {', '.join([*CASES, *SCENES])}")


def agents_at(case: CaseStudy, t: float) -> list[dict]:
    """World-frame agents at time ``t`` (constant velocity from t = 0)."""
    out = []
    for a in case.agents:
        b = dict(a)
        b["xy"] = tuple(np.asarray(a["xy"], float) + t * np.asarray(a["vel"], float))
        out.append(b)
    return out


def perceive(case: CaseStudy, ego: EgoState, t: float = 0.0) -> Scene:
    """The local-frame Scene the ego sees at world state ``ego`` and time ``t``."""
    lanes, goal_world = [], case.goal_xy
    if case.curve_radius > 0:
        world, goal_world = _curve_lanes(case, ego)
    else:
        world = case.lanes_world()
    for lane in world:
        lanes.append(dict(lane, xy=world_to_local(ego, lane["xy"])))
    agents = []
    for a in agents_at(case, t):
        agents.append(dict(
            a, xy=world_to_local(ego, np.asarray(a["xy"], float)),
            vel=vec_world_to_local(ego, np.asarray(a["vel"], float)),
            heading=float(a["heading"]) - ego.yaw))
    goal = world_to_local(ego, np.asarray(goal_world, float))
    return make_scene(lanes, agents, tuple(goal), ego.v)


def integrate(ego: EgoState, a: float, delta: float, dt: float, params: Any) -> EgoState:
    """World state after holding ``(a, δ)`` for ``dt`` s (exact, same model as the planner)."""
    s = np.asarray(step(np.array([ego.x, ego.y, ego.yaw, ego.v]), a, delta, dt, params))
    return EgoState(*(float(v) for v in s))


@dataclass
class LoopResult:
    """A closed-loop run: per-step arrays (n steps) in the world frame."""

    case: str
    method: str
    times: np.ndarray  # (n+1,) s
    states: np.ndarray  # (n+1, 4) world (x, y, yaw, v)
    inputs: np.ndarray  # (n, 2) executed (a, δ)
    ranks: np.ndarray  # (n,) rank of each step's plan
    plan_ms: np.ndarray  # (n,)
    fallback: np.ndarray  # (n,) bool
    plan_violations: np.ndarray  # (n, n_rules) the plans' predicted violations
    executed: np.ndarray  # (n, n_rules) the rules on each executed step (evaluate_motion)
    rule_names: tuple[str, ...]
    plans_u: np.ndarray  # (n, T, 2) the full plans (for reference searches)
    scenes: list = field(default_factory=list)  # (n,) the Scenes planned on
    fine_states: np.ndarray | None = None  # (n*record_substeps+1, 4) world, executed path


def closed_loop(planner: Any, case: CaseStudy | str, duration: float | None = None,
                keep_scenes: bool = False) -> LoopResult:
    """Run ``planner`` on ``case`` for ``duration`` s (default the case's), re-planning every
    ``case.sim_dt``; returns the executed trajectory and per-step records."""
    case = get_case(case) if isinstance(case, str) else case
    duration = case.duration if duration is None else float(duration)
    n = int(round(duration / case.sim_dt))
    ego = case.ego0
    states, inputs, ranks, ms, fb, pv, ex, us, scenes = [ego], [], [], [], [], [], [], [], []
    fine = [ego]
    names = tuple(planner.rule_names)
    params = planner.config.vehicle
    sub = case.record_substeps
    h = case.sim_dt / sub
    for k in range(n):
        t = k * case.sim_dt
        scene = perceive(case, ego, t)
        plan = planner.plan(scene)
        a, d = (float(v) for v in plan.u[0])
        path = [ego]
        for _ in range(sub):
            path.append(integrate(path[-1], a, d, h, params))
        nxt = path[-1]
        local = np.array([[*world_to_local(ego, np.array([q.x, q.y])), q.yaw - ego.yaw, q.v]
                          for q in path])
        ev = planner.evaluate_motion(scene, local, h)
        states.append(nxt)
        inputs.append((a, d))
        ranks.append(plan.rank)
        ms.append(plan.plan_ms)
        fb.append(plan.fallback)
        pv.append([plan.violations[r] for r in names])
        ex.append([ev[r] for r in names])
        us.append(np.asarray(plan.u))
        fine.extend(path[1:])
        if keep_scenes:
            scenes.append(scene)
        ego = nxt
    return LoopResult(
        case=case.name, method=planner.config.method,
        times=np.arange(n + 1) * case.sim_dt, states=np.asarray(states, float),
        inputs=np.asarray(inputs, float), ranks=np.asarray(ranks, int),
        plan_ms=np.asarray(ms, float), fallback=np.asarray(fb, bool),
        plan_violations=np.asarray(pv, float), executed=np.asarray(ex, float),
        rule_names=names, plans_u=np.asarray(us, float), scenes=scenes,
        fine_states=np.asarray(fine, float))


_DENSE_EVAL: dict[int, Any] = {}


def dense_min_rank(planner: Any, scene: Scene, n: int = 5) -> int:
    """Reference for the paper's minimum rank (the best achievable rank: largest index of
    the first violated rule) by exhaustive search over an ``n x n`` grid of ``(a, δ)`` per
    input step (``n^(2T)`` decisions, evaluated in 16 vmapped chunks)."""
    import itertools

    import jax

    from lexsumo.core.rulebook import rank_of_levels

    vp, T = planner.config.vehicle, planner.config.steps
    per_step = list(itertools.product(np.linspace(vp.a_min, vp.a_max, n),
                                      np.linspace(-vp.delta_max, vp.delta_max, n)))
    grid = np.array([np.concatenate(c) for c in itertools.product(per_step, repeat=T)])
    rb = planner.rulebook
    key = id(planner)
    if key not in _DENSE_EVAL:
        _DENSE_EVAL[key] = jax.jit(jax.vmap(lambda u, d: rb.eval_jax(u, d), in_axes=(0, None)))
    local = planner._local(scene)
    best = 0
    for chunk in np.array_split(grid, 16):
        v = np.asarray(_DENSE_EVAL[key](chunk, local))
        best = max(best, int(np.max(rank_of_levels(rb.level_violations(v)))))
    return best
