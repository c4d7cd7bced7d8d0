"""The paper's case studies in the offline world (Section V): closed loops of Algorithm 1
(central-path), Algorithm 2 (time-scale) and the lexicographic polish (lex-polish),
checked against a dense search over the inputs for the minimum rank at every step."""

from __future__ import annotations

import numpy as np
import pytest

from lexsumo.core.rulebook import RANK_TOL
from lexsumo.core.scalarise import dws_reward
from lexsumo.driving.cases import (
    JAYWALKER_X,
    case_planner_config,
    closed_loop,
    dense_min_rank,
    get_case,
    perceive,
)
from lexsumo.driving.planner import Planner

W = get_case("jaywalker-infeasible").lane_width
DURATION = {"jaywalker-infeasible": 6.0, "jaywalker-feasible": 4.0, "post-overtake": 4.0}
_PLANNERS: dict[str, Planner] = {}
_LOOPS: dict[tuple[str, str], object] = {}


def _planner(method: str) -> Planner:
    if method not in _PLANNERS:
        _PLANNERS[method] = Planner(case_planner_config(method))
    return _PLANNERS[method]


def _loop(method: str, case: str):
    key = (method, case)
    if key not in _LOOPS:
        _LOOPS[key] = closed_loop(_planner(method), case, DURATION[case], keep_scenes=True)
    return _LOOPS[key]


def _dense_min_rank(planner: Planner, scene) -> int:
    return dense_min_rank(planner, scene, 5)


@pytest.mark.parametrize("method", ["time-scale", "central-path", "lex-polish"])
def test_infeasible_jaywalker_overtakes_via_the_oncoming_lane_and_returns(method: str) -> None:
    r = _loop(method, "jaywalker-infeasible")
    assert not r.fallback.any()
    # satisfied = within the core's rank tolerance (RANK_TOL, kJ·m²)
    assert np.all(r.executed[:, 0] <= RANK_TOL), "avoid_collision violated by the executed motion"
    xy = r.fine_states[:, :2]
    assert np.any(xy[:, 1] > W / 2), "never entered the oncoming lane"
    assert xy[-1, 0] > JAYWALKER_X + 10.0, "did not pass the pedestrian"
    assert abs(r.states[-1, 1]) < 0.3 and abs(r.states[-1, 2]) < 0.1, "did not return"
    assert np.all(r.executed[-3:, 1] == 0.0), "not back inside the matching lane"
    # minimum rank at every step, against a dense search of the same problem
    p = _planner(method)
    for k, scene in enumerate(r.scenes[::2]):  # every other step (the search costs)
        k *= 2
        assert r.ranks[k] >= _dense_min_rank(p, scene), f"step {k}: not minimum rank"


def test_stopping_is_infeasible_at_50_and_feasible_at_18_kmh() -> None:
    p = _planner("time-scale")
    for case, expected in (("jaywalker-infeasible", 1), ("jaywalker-feasible", 4)):
        c = get_case(case)
        assert _dense_min_rank(p, perceive(c, c.ego0)) == expected
    c = get_case("jaywalker-infeasible")
    brake = np.tile([p.config.vehicle.a_min, 0.0], 3)
    assert p.rulebook.violations(brake, p._local(perceive(c, c.ego0)))[0] > 0


@pytest.mark.parametrize("method", ["time-scale", "central-path", "lex-polish"])
def test_feasible_jaywalker_stops_in_lane_before_the_pedestrian(method: str) -> None:
    r = _loop(method, "jaywalker-feasible")
    assert not r.fallback.any()
    # rules 0-3 hold on the executed motion (satisfied = within the core's RANK_TOL:
    # Algorithm 1 stops on the edge of the 0.1 m centering band, up to ~1e-5 m outside;
    # RANK_TOL = 1e-6 m² allows 1e-3 m)
    assert np.all(r.executed[:, :4] <= RANK_TOL), "rules 0-3 must hold on the executed motion"
    assert np.all(r.executed[:, :3] == 0.0)
    assert np.all(r.ranks == 4)
    assert r.states[-1, 3] == 0.0 and r.states[-1, 0] < JAYWALKER_X - 3.0
    assert np.all(np.abs(r.fine_states[:, 1]) < 0.1 + 1e-3)


@pytest.mark.parametrize("method", ["time-scale", "central-path", "lex-polish"])
def test_post_overtake_returns_to_the_matching_lane(method: str) -> None:
    r = _loop(method, "post-overtake")
    assert not r.fallback.any()
    assert r.states[0, 1] == W
    assert abs(r.states[-1, 1]) < 0.3
    assert np.all(r.executed[-2:, 1] == 0.0)
    p = _planner(method)
    for k in (0, 1):
        assert r.ranks[k] >= _dense_min_rank(p, r.scenes[k])


def test_dws_returns_here_because_the_linear_robustness_term_outweighs_one_step() -> None:
    """The paper's DWS goes straight post-overtake (one rule fewer violated). Our DWS
    returns: with violations in m² (drivable_area ≈ 230 going straight vs ≈ 27 returning)
    the linear term ρ_i / N dominates the step terms. With violations 10x smaller the
    step count decides and DWS prefers straight, as in the paper (docs/CASE_STUDIES.md)."""
    p = _planner("time-scale")
    c = get_case("post-overtake")
    scene = perceive(c, c.ego0)
    local = p._local(scene)
    ret = p.plan(scene).u.ravel()
    v_straight = p.rulebook.violations(np.zeros(6), local)
    v_return = p.rulebook.violations(ret, local)
    assert v_straight[3] == 0.0 < v_return[3]  # straight keeps lane_centering satisfied
    assert v_straight[1] > 5 * v_return[1]  # ... but is far worse on drivable_area
    assert dws_reward(v_return) > dws_reward(v_straight)
    assert dws_reward(v_straight / 10) > dws_reward(v_return / 10)


def test_scaled_dws_reward_prefers_straight_but_its_descent_returns() -> None:
    """With every rule scaled by 0.1 the DWS reward prefers going straight, yet the DWS
    descent returns: at the straight decision the saturated lane_centering step has no
    gradient, while drivable_area's linear term pulls back (docs/CASE_STUDIES.md)."""
    from lexsumo.driving.rules.driving import PAPER_RULES

    p = Planner(case_planner_config(
        "dws", rules=[{"name": r, "scale": 0.1} for r in PAPER_RULES]))
    c = get_case("post-overtake")
    scene = perceive(c, c.ego0)
    plan = p.plan(scene)
    v_plan = np.array([plan.violations[n] for n in p.rule_names])
    v_straight = p.rulebook.violations(np.zeros(6), p._local(scene))
    assert plan.states[-1, 1] < 1.0  # heads back to the matching lane
    assert dws_reward(v_straight) > dws_reward(v_plan)  # ... although straight scores higher


def test_curved_road_keeps_speed_in_lane_with_the_lane_following_start() -> None:
    # rural left curve, R = 250 m, limit 22.2 m/s, nobody near (the SUMO rural_traffic
    # ego slowed to 6.5 m/s here: from the braking and random starts alone the descent
    # does not find the steering that follows the curve at speed)
    p = Planner({"method": "time-scale"})  # the planner's defaults (a_min -6, 8 starts)
    r = closed_loop(p, "curve-250m", 6.0)
    case = get_case("curve-250m")
    R = case.curve_radius
    lateral = np.hypot(r.states[:, 0], r.states[:, 1] - R) - R  # left of the lane centre
    assert np.all(r.states[:, 3] > 18.0), r.states[:, 3]
    assert np.all(np.abs(lateral) < 0.3), lateral
    i = r.rule_names.index("drivable_area")
    assert np.all(r.executed[:, i] == 0.0) and not r.fallback.any()
    assert np.all(r.ranks >= 4)  # only progress (the goal 60 m ahead) is violated
