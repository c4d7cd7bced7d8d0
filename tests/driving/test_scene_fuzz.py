"""Property test: >= 1,000 fuzzed scenes through make_scene and Planner.plan.

Valid scenes give finite commands within the vehicle's bounds; invalid ones (NaN/inf,
negative speed, zero sizes, unknown kind) a one-line ValueError naming the field. One
Planner (1 start, small iteration budget) is compiled once; a fixed ``derandomize`` seed
keeps the test reproducible.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lexsumo.driving.planner import Planner, PlannerConfig
from lexsumo.driving.scene import make_scene

FUZZ_EXAMPLES = 1000
PLAN_EVERY = 10  # every 10th valid scene is also solved (the solve dominates the time)

_PLANNER: list[Planner] = []
_COUNT = {"scenes": 0, "planned": 0, "rejected": 0}


def _planner() -> Planner:
    if not _PLANNER:
        _PLANNER.append(Planner(PlannerConfig(starts=1, max_iter=3)))
    return _PLANNER[0]


weird = st.sampled_from([math.nan, math.inf, -math.inf, -1.0, 0.0, 1e9])
coord = st.floats(-80, 80, allow_nan=False)
size = st.floats(0.3, 20, allow_nan=False)


@st.composite
def scenes(draw):
    n_lanes = draw(st.integers(0, 10))
    lanes = []
    for _ in range(n_lanes):
        k = draw(st.integers(1, 6))
        x0, y0 = draw(coord), draw(coord)
        xy = np.c_[x0 + np.arange(k) * draw(st.floats(0.0, 20.0)), np.full(k, y0)]
        lanes.append({"xy": xy, "width": draw(st.floats(1.0, 6.0)),
                      "ok": float(draw(st.booleans())), "speed": draw(st.floats(0.0, 40.0))})
    agents = [{"xy": (draw(coord), draw(coord)),
               "vel": (draw(st.floats(-30, 30)), draw(st.floats(-30, 30))),
               "heading": draw(st.floats(-7, 7)), "length": draw(size), "width": draw(size),
               "mass": draw(st.floats(50, 40000)), "kind": draw(st.sampled_from([0, 1]))}
              for _ in range(draw(st.integers(0, 20)))]
    goal = (draw(coord), draw(coord))
    ego_v = draw(st.floats(0.0, 40.0))
    bad = None
    if draw(st.integers(0, 3)) == 0:  # a quarter of the scenes get one invalid field
        where = draw(st.sampled_from(["ego_v", "goal", "lane_width", "agent_length",
                                      "agent_xy", "agent_kind", "agent_heading"]))
        value = draw(weird)
        if where == "ego_v" and value not in (0.0, 1e9):
            ego_v, bad = value, "ego_v"
        elif where == "goal" and not math.isfinite(value):
            goal, bad = (value, 0.0), "goal_xy"
        elif where == "lane_width" and lanes and (value <= 0 or not math.isfinite(value)):
            lanes[-1]["width"], bad = value, "width"
        elif where == "agent_length" and agents and (value <= 0 or not math.isfinite(value)):
            agents[0]["length"], bad = value, "length"
        elif where == "agent_xy" and agents and not math.isfinite(value):
            agents[-1]["xy"], bad = (0.0, value), "xy"
        elif where == "agent_kind" and agents:
            agents[0]["kind"], bad = 5, "kind"
        elif where == "agent_heading" and agents and not math.isfinite(value):
            agents[0]["heading"], bad = value, "heading"
    return lanes, agents, goal, ego_v, bad


@settings(max_examples=FUZZ_EXAMPLES, deadline=None, derandomize=True, database=None,
          suppress_health_check=list(HealthCheck))
@given(scenes())
def test_fuzzed_scenes(case) -> None:
    lanes, agents, goal, ego_v, bad = case
    _COUNT["scenes"] += 1
    if bad is not None:
        with pytest.raises(ValueError) as exc:
            make_scene(lanes, agents, goal, ego_v)
        msg = str(exc.value)
        assert "\n" not in msg and bad in msg, (bad, msg)
        _COUNT["rejected"] += 1
        return
    scene = make_scene(lanes, agents, goal, ego_v)
    assert int(scene.agent_mask.sum()) == min(len(agents), len(scene.agent_mask))
    p = _planner()
    if _COUNT["scenes"] % PLAN_EVERY:
        p._check_scene(scene)  # validated like plan() does
        return
    plan = p.plan(scene)
    _COUNT["planned"] += 1
    v = p.config.vehicle
    assert np.isfinite(plan.u).all() and np.isfinite(plan.states).all()
    assert (plan.u[:, 0] >= v.a_min - 1e-9).all() and (plan.u[:, 0] <= v.a_max + 1e-9).all()
    assert (np.abs(plan.u[:, 1]) <= v.delta_max + 1e-9).all()
    assert all(np.isfinite(x) for x in plan.violations.values())


def test_fuzz_budget_was_spent() -> None:
    """Run after the property: >= 1,000 scenes, some rejected, some planned."""
    if _COUNT["scenes"] == 0:
        pytest.skip("property test not run in this session (-k / -m)")
    assert _COUNT["scenes"] >= FUZZ_EXAMPLES
    assert _COUNT["rejected"] > 0 and _COUNT["planned"] > 0


def test_more_agents_than_padding_keeps_the_nearest() -> None:
    agents = [{"xy": (float(d), 0.0), "kind": 1} for d in range(40, 0, -1)]  # far first
    scene = make_scene([], agents, (10.0, 0.0), 5.0)
    kept = np.sort(scene.agent_xy[scene.agent_mask][:, 0])
    assert kept.tolist() == [float(d) for d in range(1, 17)]
