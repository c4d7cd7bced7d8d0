"""The fast evaluation (vectorised rollout, rules split into scene-only and decision
parts, one lane projection shared by the lane rules) gives the reference's values and
decisions: ``Planner(hoist=False)`` evaluates every rule on its own on the scan rollout,
as the planner did before."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from lexsumo.driving.cases import CASES, get_case, pedestrian, perceive
from lexsumo.driving.dynamics import VehicleParams, input_bounds, rollout_fine, rollout_vec
from lexsumo.driving.planner import Planner
from lexsumo.driving.scene import KIND_VEHICLE

BOOKS = ("paper", "traffic")


def _random_scenes(n: int = 3) -> list:
    rng = np.random.default_rng(7)
    case = get_case("jaywalker-infeasible")
    out = []
    for _ in range(n):
        agents = [pedestrian(rng.uniform(5, 40), rng.uniform(-4, 4)) for _ in range(6)]
        agents += [{"xy": (rng.uniform(10, 60), rng.choice([0.0, 3.2])),
                    "vel": (rng.uniform(-10, 10), 0.0), "heading": 0.0, "length": 4.5,
                    "width": 1.8, "mass": 1500.0, "kind": KIND_VEHICLE} for _ in range(4)]
        out.append(perceive(case.__class__("random", case.ego0, tuple(agents)), case.ego0))
    return out


def _scenes() -> list:
    return [perceive(get_case(n), get_case(n).ego0) for n in CASES] + _random_scenes()


@pytest.fixture(scope="module", params=BOOKS)
def pair(request) -> tuple[Planner, Planner]:
    # Algorithm 2 (time-scale): the hoisting's reassociation moves its descent path least;
    # lex-polish's pseudo-inverses amplify the last bits (0.2 % on drivable_area)
    cfg = {"rulebook": request.param, "starts": 2, "method": "time-scale"}
    return Planner(cfg, hoist=False), Planner(cfg)


def test_vectorised_rollout_equals_the_scan() -> None:
    p, rng = VehicleParams(), np.random.default_rng(0)
    lo, hi = input_bounds(3, p)
    for i in range(200):
        u = rng.uniform(lo, hi)
        if i % 2:  # saturation and the small-|a| branch
            u[::2] = rng.choice([0.0, 1e-5, p.a_min, p.a_max], 3)
        s0 = jnp.array([0.0, 0.0, 0.0, rng.uniform(0.0, p.v_max)])
        np.testing.assert_allclose(rollout_vec(s0, u, 0.5, p, 5), rollout_fine(s0, u, 0.5, p, 5),
                                   rtol=0, atol=1e-11)


def test_rule_values_equal_the_reference(pair) -> None:
    old, new = pair
    rng = np.random.default_rng(3)
    for scene in _scenes():
        local = old._local(scene)
        for _ in range(4):
            u = rng.uniform(old.lo, old.hi)
            a, b = old.rulebook.violations(u, local), new.rulebook.violations(u, local)
            np.testing.assert_allclose(b, a, rtol=1e-9, atol=1e-12)


def test_decisions_equal_the_reference(pair) -> None:
    old, new = pair
    for scene in _scenes():
        po, pn = old.plan(scene), new.plan(scene)
        assert pn.rank == po.rank and not pn.fallback
        if np.abs(pn.u - po.u).max() > 1e-9:  # reassociation changed the descent path
            for k, v in po.violations.items():
                assert abs(pn.violations[k] - v) <= 1e-6 + 1e-3 * abs(v), k


@pytest.mark.parametrize("footprint", ["discs", "capsule"])
def test_collision_pairs_equal_the_reduce(footprint) -> None:
    """avoid_collision's elementwise disc-pair sum and xy dot products (the 16 -> 32 agent
    cliff fix) give the values of the reduce formulations they replaced."""
    from lexsumo.bench.planner_speed import pre_fix_rules, widen_agents
    from lexsumo.core.rulebook import get_rule

    fn = get_rule("avoid_collision", footprint=footprint).fn
    times = jnp.arange(1, 16, dtype=jnp.float64) * 0.2
    rng = np.random.default_rng(11)
    for n, scene in enumerate(_random_scenes(2)):
        scene = widen_agents(scene, 32) if n else scene
        with pre_fix_rules():
            old = jax.jit(fn)
            states = jnp.asarray(np.column_stack([
                rng.uniform(0, 40, 15), rng.uniform(-3, 3, 15), rng.uniform(-0.5, 0.5, 15),
                rng.uniform(0, 15, 15)]))
            a = float(old(states, times, scene))
        b = float(jax.jit(fn)(states, times, scene))
        assert a > 0 or n == 0
        np.testing.assert_allclose(b, a, rtol=1e-12, atol=1e-12)


def test_traced_lane_window_equals_window_lanes() -> None:
    from lexsumo.driving.planner import window_lanes
    from lexsumo.driving.rules.geometry import window_polylines

    win = jax.jit(window_polylines, static_argnums=2)
    rng = np.random.default_rng(5)
    scenes = _scenes()
    for _ in range(20):  # curved polylines of uneven spacing, a degenerate (padded) lane
        ang = np.cumsum(rng.normal(0, 0.2, (8, 24)), axis=1)
        step = rng.uniform(0, 5, (8, 24))
        xy = np.cumsum(np.stack([np.cos(ang) * step, np.sin(ang) * step], -1), axis=1)
        xy = xy - rng.uniform(0, 50, (8, 1, 2))
        xy[0] = 0.0
        scenes.append(scenes[0]._replace(lane_xy=xy))
    for scene in scenes:
        for radius in (5.0, 30.0, 80.0, 500.0):
            np.testing.assert_allclose(win(jnp.asarray(scene.lane_xy), radius, 16),
                                       window_lanes(scene, radius, 16).lane_xy,
                                       rtol=0, atol=1e-11)


@pytest.mark.parametrize("book", BOOKS)
def test_evaluate_motion_equals_the_host_path(book) -> None:
    """One jitted call (a new scene), the window plan() made (the same scene) and a
    repeated call give the values of the former path (validate, numpy window, rules
    compiled before the cliff fix)."""
    from lexsumo.bench.planner_speed import pre_fix_rules, widen_agents

    cfg = {"rulebook": book, "starts": 2}
    old, new = Planner(cfg), Planner(cfg)
    rng = np.random.default_rng(2)
    scenes = _scenes()
    scenes[-1] = widen_agents(scenes[-1], 32)
    checked = set()
    for scene in scenes:
        t = np.linspace(0.0, 0.5, 6)
        for _ in range(3):
            y0, v = rng.uniform(-3, 3), rng.uniform(0, 15)
            st = np.stack([v * t, y0 + 0 * t, rng.uniform(-0.3, 0.3) + 0 * t, v + 0 * t], 1)
            with pre_fix_rules():
                ref = old._evaluate_motion_host(scene, st, 0.1)
            fresh = new.evaluate_motion(scene._replace(), st, 0.1)
            again = new.evaluate_motion(scene, st, 0.1)
            for got in (fresh, again):
                for k, val in ref.items():
                    assert abs(got[k] - val) <= 1e-12 + 1e-12 * abs(val), (k, got[k], val)
                    checked |= {k} if val > 0 else set()
    scene = scenes[0]  # the window plan() made (one compile: 16 agents)
    with pre_fix_rules():
        ref = old._evaluate_motion_host(scene, st, 0.1)
    new.plan(scene)
    after = new.evaluate_motion(scene, st, 0.1)
    for k, val in ref.items():
        assert abs(after[k] - val) <= 1e-12 + 1e-12 * abs(val), (k, after[k], val)
    assert "avoid_collision" in checked and "drivable_area" in checked


def test_traffic_decisions_equal_those_of_the_plain_corner_distances() -> None:
    """drivable_area's exact corner distances with the custom derivative (stop 27) plan
    what reverse mode through every segment and their minimum planned."""
    from lexsumo.bench.planner_speed import plain_polyline

    cfg = {"rulebook": "traffic", "starts": 2}
    old, new = Planner(cfg), Planner(cfg)
    for scene in _scenes()[:2]:
        with plain_polyline():
            a = old.plan(scene)
        b = new.plan(scene)
        assert a.rank == b.rank
        np.testing.assert_allclose(b.u, a.u, rtol=0, atol=1e-9)


def test_floor_row_counts_every_evaluation_of_a_plan() -> None:
    """``bench planner``'s floor row: each iteration is one value with its gradient and
    1 to max_ls line-search trials, and the plan's iterations are the schedule's."""
    from lexsumo.bench.planner_speed import floor_rows
    from lexsumo.driving.cases import get_case, perceive

    case = get_case("jaywalker-infeasible")
    (row,) = floor_rows(perceive(case, case.ego0), reps=1)
    it = row["iterations"]
    assert 12 <= it <= 30  # rho = 5 from 1 to 1e8: 12 raises, then at most max_iter
    assert 2 * it <= row["evaluations"] <= 5 * it + 1
    assert row["value_grad_us"] > row["trial_us"] > 0
    assert row["floor_ms"] <= row["evaluations_ms"]
