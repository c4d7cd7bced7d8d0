"""Benchmark problems for ``lexsumo bench solvers``: analytic rulebooks + a planning one.

Each ``Case`` has a rulebook, bounds, a sampler of instances ``(x0, data)`` and
optionally the known minimum rank. Rules take ``(x, data)``; ``data`` is a NamedTuple
of arrays so instances never recompile the solver.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NamedTuple

import jax.numpy as jnp
import numpy as np

from lexsumo.core.rulebook import Rule, Rulebook


@dataclass
class Case:
    name: str
    rb: Rulebook
    lo: np.ndarray
    hi: np.ndarray
    sample: Callable[[np.random.Generator], tuple[np.ndarray, Any]]
    min_rank: int | None = None  # known minimum rank (None: estimate from all runs)


class Shift(NamedTuple):
    c: Any  # (2,) a shift of the analytic problems (keeps the structure, changes values)


def _box(n: int, a: float) -> tuple[np.ndarray, np.ndarray]:
    return np.full(n, -a), np.full(n, a)


def _shift_sampler(lo: np.ndarray, hi: np.ndarray) -> Callable:
    def sample(rng: np.random.Generator) -> tuple[np.ndarray, Any]:
        return rng.uniform(lo, hi), Shift(rng.uniform(-0.2, 0.2, size=2))

    return sample


def region_case() -> Case:
    """Top rule satisfiable only in the half-plane x0 >= 1 (+shift); then x close to 0."""
    rb = Rulebook(
        [
            Rule("region", lambda x, d: jnp.maximum(0.0, 1.0 + d.c[0] - x[0]) ** 2),
            Rule("origin", lambda x, d: jnp.sum((x - d.c) ** 2)),
        ]
    )
    lo, hi = _box(2, 5.0)
    return Case("region-2d", rb, lo, hi, _shift_sampler(lo, hi), min_rank=1)


def equal_levels_case() -> Case:
    """Level 0 holds two equal-priority rules; level 1 conflicts with both."""
    rb = Rulebook(
        [
            (
                Rule("left", lambda x, d: jnp.maximum(0.0, x[0] - d.c[0]) ** 2),
                Rule("up", lambda x, d: jnp.maximum(0.0, 1.0 - x[1]) ** 2),
            ),
            Rule("target", lambda x, d: jnp.sum((x - jnp.array([2.0, -1.0])) ** 2)),
            Rule("small", lambda x, d: 0.1 * jnp.sum(x**2)),
        ]
    )
    lo, hi = _box(2, 4.0)
    return Case("equal-levels-2d", rb, lo, hi, _shift_sampler(lo, hi), min_rank=1)


def nonconvex_case() -> Case:
    """Double well: the top rule is satisfiable only near x0 = -1; a violated local
    minimum near x0 = +1 traps single starts from the right; level 1 pulls right."""

    def well(x: Any, d: Any) -> Any:
        g = (x[0] ** 2 - 1.0) ** 2 + 0.3 * x[0] - 0.1 + 0.5 * (x[1] - d.c[1]) ** 2
        return jnp.maximum(0.0, g) ** 2

    rb = Rulebook(
        [
            Rule("well", well),
            Rule("right", lambda x, d: jnp.sum((x - jnp.array([2.0, 0.0])) ** 2)),
        ]
    )
    lo, hi = _box(2, 2.5)

    def sample(rng: np.random.Generator) -> tuple[np.ndarray, Any]:
        x0 = np.array([rng.uniform(0.8, 1.6), rng.uniform(-1.0, 1.0)])
        return x0, Shift(rng.uniform(-0.2, 0.2, size=2))

    return Case("nonconvex-2d", rb, lo, hi, sample, min_rank=1)


# -- the paper-shaped planning problem ------------------------------------------------
class PlanData(NamedTuple):
    v0: Any  # () m/s initial speed
    obs: Any  # (2,) m obstacle centre (local frame)
    obs_r: Any  # () m obstacle radius incl. safety distance
    half_lane: Any  # () m half width of the allowed band
    v_max: Any  # () m/s speed limit
    goal_x: Any  # () m progress reference


DT, WB, T = 0.5, 2.7, 3


def rollout(u: Any, d: PlanData) -> Any:
    """Kinematic bicycle (rear axle), u = [a0, δ0, a1, δ1, a2, δ2] -> states (T+1, 4)."""
    x = y = yaw = jnp.zeros_like(d.v0)
    v = d.v0
    xs, ys, yaws, vs = [x], [y], [yaw], [v]
    for t in range(T):
        a, delta = u[2 * t], u[2 * t + 1]
        v_new = jnp.maximum(0.0, v + a * DT)
        vm = 0.5 * (v + v_new)
        yaw_new = yaw + vm / WB * jnp.tan(delta) * DT
        ym = 0.5 * (yaw + yaw_new)
        x, y, yaw, v = x + vm * jnp.cos(ym) * DT, y + vm * jnp.sin(ym) * DT, yaw_new, v_new
        xs.append(x)
        ys.append(y)
        yaws.append(yaw)
        vs.append(v)
    return jnp.stack([jnp.stack(xs), jnp.stack(ys), jnp.stack(yaws), jnp.stack(vs)], axis=1)


_TAU = jnp.linspace(0.25, 1.0, 4)  # sub-samples per step: the car cannot hop over the disc


def _obstacle(st: Any, d: PlanData) -> Any:
    """Σ v² · max(0, r - distance)² over 4 interpolated points per step (m²·m²/s²)."""
    a, b = st[:-1, None, :], st[1:, None, :]
    p = a + _TAU[None, :, None] * (b - a)  # (T, 4, 4)
    dist = jnp.sqrt(jnp.sum((p[..., :2] - d.obs) ** 2, axis=-1) + 1e-12)
    return jnp.sum(p[..., 3] ** 2 * jnp.maximum(0.0, d.obs_r - dist) ** 2)


def _band(st: Any, d: PlanData) -> Any:
    y = st[1:, 1]
    return jnp.sum(jnp.maximum(0.0, jnp.abs(y) - d.half_lane) ** 2)


def _speed(st: Any, d: PlanData) -> Any:
    return jnp.sum(jnp.maximum(0.0, st[1:, 3] - d.v_max) ** 2)


def _centre(st: Any, d: PlanData) -> Any:
    return jnp.sum(st[1:, 1] ** 2)


def _progress(st: Any, d: PlanData) -> Any:
    return jnp.maximum(0.0, d.goal_x - st[-1, 0]) ** 2 / 100.0


def planning_case() -> Case:
    """6 variables, 5 rules shaped like the paper's jaywalker problem."""
    rb = Rulebook(
        [
            Rule("obstacle", _obstacle),
            Rule("band", _band),
            Rule("speed", _speed),
            Rule("centre", _centre),
            Rule("progress", _progress),
        ],
        prepare=rollout,  # one shared rollout; rules see the states (T+1, 4)
    )
    lo = np.tile([-8.0, -0.5], T)
    hi = np.tile([3.0, 0.5], T)

    def sample(rng: np.random.Generator) -> tuple[np.ndarray, Any]:
        v0 = rng.uniform(5.0, 14.0)
        d = PlanData(
            v0=np.float64(v0),
            obs=np.array([rng.uniform(8.0, 20.0), rng.uniform(-0.5, 0.5)]),
            obs_r=np.float64(rng.uniform(1.5, 2.5)),
            half_lane=np.float64(1.75),
            v_max=np.float64(13.9),
            goal_x=np.float64(40.0),
        )
        return np.zeros(2 * T), d

    return Case("planning-6d", rb, lo, hi, sample, min_rank=None)


def all_cases() -> list[Case]:
    return [region_case(), equal_levels_case(), nonconvex_case(), planning_case()]
