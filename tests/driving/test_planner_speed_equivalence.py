"""The fast evaluation (vectorised rollout, rules split into scene-only and decision
parts, one lane projection shared by the lane rules) gives the reference's values and
decisions: ``Planner(hoist=False)`` evaluates every rule on its own on the scan rollout,
as the planner did before."""

from __future__ import annotations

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
    cfg = {"rulebook": request.param, "starts": 2}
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
