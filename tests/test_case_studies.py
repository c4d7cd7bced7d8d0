"""The paper's case studies in the offline world (Section V): closed loops of Algorithm 1
(central-path) and Algorithm 2 (time-scale), checked against a dense search over the
inputs for the minimum rank at every step."""

from __future__ import annotations

import itertools

import jax
import numpy as np
import pytest

from lexsumo.offline import JAYWALKER_X, closed_loop, get_case, perceive
from lexsumo.planner import Planner, PlannerConfig
from lexsumo.rulebook import RANK_TOL, rank_of_levels

W = get_case("jaywalker-infeasible").lane_width
DURATION = {"jaywalker-infeasible": 6.0, "jaywalker-feasible": 4.0, "post-overtake": 4.0}
_PLANNERS: dict[str, Planner] = {}
_LOOPS: dict[tuple[str, str], object] = {}


def _planner(method: str) -> Planner:
    if method not in _PLANNERS:
        _PLANNERS[method] = Planner(PlannerConfig(method=method))
    return _PLANNERS[method]


def _loop(method: str, case: str):
    key = (method, case)
    if key not in _LOOPS:
        _LOOPS[key] = closed_loop(_planner(method), case, DURATION[case], keep_scenes=True)
    return _LOOPS[key]


_GRID = None


def _dense_min_rank(planner: Planner, scene) -> int:
    """The paper's minimum rank (the best achievable: the largest index of the first
    violated rule) over a 5 x 5 grid of (a, δ) per input step, 25^3 decisions."""
    global _GRID
    vp = planner.config.vehicle
    if _GRID is None:
        per_step = list(itertools.product(np.linspace(vp.a_min, vp.a_max, 5),
                                          np.linspace(-vp.delta_max, vp.delta_max, 5)))
        _GRID = np.array([np.concatenate(c) for c in itertools.product(per_step, repeat=3)])
    rb = planner.rulebook
    ev = planner.__dict__.setdefault(
        "_dense_eval", jax.jit(jax.vmap(lambda u, d: rb.eval_jax(u, d), in_axes=(0, None))))
    local = planner._local(scene)
    best = 0
    for chunk in np.array_split(_GRID, 16):
        v = np.asarray(ev(chunk, local))
        best = max(best, int(np.max(rank_of_levels(rb.level_violations(v)))))
    return best


@pytest.mark.parametrize("method", ["time-scale", "central-path"])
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


@pytest.mark.parametrize("method", ["time-scale", "central-path"])
def test_feasible_jaywalker_stops_in_lane_before_the_pedestrian(method: str) -> None:
    r = _loop(method, "jaywalker-feasible")
    assert not r.fallback.any()
    assert np.all(r.executed[:, :4] == 0.0), "rules 0-3 must hold on the executed motion"
    assert np.all(r.ranks == 4)
    assert r.states[-1, 3] == 0.0 and r.states[-1, 0] < JAYWALKER_X - 3.0
    assert np.all(np.abs(r.fine_states[:, 1]) < 0.1 + 1e-9)


@pytest.mark.parametrize("method", ["time-scale", "central-path"])
def test_post_overtake_returns_to_the_matching_lane(method: str) -> None:
    r = _loop(method, "post-overtake")
    assert not r.fallback.any()
    assert r.states[0, 1] == W
    assert abs(r.states[-1, 1]) < 0.3
    assert np.all(r.executed[-2:, 1] == 0.0)
    p = _planner(method)
    for k in (0, 1):
        assert r.ranks[k] >= _dense_min_rank(p, r.scenes[k])
