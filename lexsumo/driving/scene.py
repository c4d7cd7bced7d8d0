"""Local-frame scene: plain fixed-size arrays the planner consumes.

Frame: the ego's geometric centre sits at the origin, heading along +x, y to the
left. Units: metres, seconds, radians, m/s, kg.

All arrays are padded to fixed sizes (``MAX_LANES`` lanes of ``LANE_POINTS``
points, ``MAX_AGENTS`` agents) with boolean masks, so the jitted planner never
recompiles as lanes and agents come and go. A ``Scene`` is a NamedTuple and hence
a JAX pytree: it is passed to jitted functions as data, never closed over.

This module is the contract between the driving layer (``rules/``, ``planner``)
and the SUMO layer (``sumo/perceive``): the SUMO layer builds Scenes with
``make_scene``; nothing here knows about SUMO.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

MAX_LANES = 8
LANE_POINTS = 24
MAX_AGENTS = 16

KIND_PEDESTRIAN = 0
KIND_VEHICLE = 1


class EgoState(NamedTuple):
    """Continuous ego state, world or local frame. Scalars (float64)."""

    x: float  # m, geometric centre
    y: float  # m
    yaw: float  # rad, counter-clockwise from +x
    v: float  # m/s, along the heading


class Scene(NamedTuple):
    """Everything the rules see, in the ego's local frame.

    Shapes: L = MAX_LANES, P = LANE_POINTS, A = MAX_AGENTS.
    """

    lane_xy: np.ndarray  # (L, P, 2) centre polyline, ordered along the lane's travel direction
    lane_width: np.ndarray  # (L,) m
    lane_ok: np.ndarray  # (L,) 1.0 if the lane's direction matches the ego's route, 0.0 oncoming
    lane_speed: np.ndarray  # (L,) m/s speed limit
    lane_mask: np.ndarray  # (L,) bool, valid lanes
    agent_xy: np.ndarray  # (A, 2) m, footprint centre at t = 0
    agent_vel: np.ndarray  # (A, 2) m/s, constant-velocity prediction
    agent_heading: np.ndarray  # (A,) rad
    agent_length: np.ndarray  # (A,) m
    agent_width: np.ndarray  # (A,) m
    agent_mass: np.ndarray  # (A,) kg
    agent_kind: np.ndarray  # (A,) int, KIND_PEDESTRIAN | KIND_VEHICLE
    agent_mask: np.ndarray  # (A,) bool, valid agents
    goal_xy: np.ndarray  # (2,) m, the route reference point progress is measured towards
    ego_v: np.ndarray  # () m/s, ego speed at t = 0 (local state is (0, 0, 0, ego_v))


def _pad(a: np.ndarray, n: int, fill: float = 0.0) -> np.ndarray:
    a = np.asarray(a, dtype=np.float64)
    out = np.full((n,) + a.shape[1:], fill, dtype=np.float64)
    out[: min(n, len(a))] = a[:n]
    return out


def resample_polyline(xy: np.ndarray, n: int = LANE_POINTS) -> np.ndarray:
    """Resample a polyline (K, 2), K >= 1, to n points equally spaced by arc length."""
    xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    if len(xy) == 1:
        return np.repeat(xy, n, axis=0)
    seg = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if s[-1] <= 0:
        return np.repeat(xy[:1], n, axis=0)
    t = np.linspace(0.0, s[-1], n)
    return np.stack([np.interp(t, s, xy[:, 0]), np.interp(t, s, xy[:, 1])], axis=1)


def make_scene(
    lanes: list[dict],
    agents: list[dict],
    goal_xy: tuple[float, float],
    ego_v: float,
) -> Scene:
    """Build a padded Scene from plain lists (local frame).

    lanes: dicts with ``xy`` (K, 2) polyline along travel direction, ``width`` m,
        ``ok`` bool (direction matches the route), ``speed`` m/s limit.
    agents: dicts with ``xy`` (2,), ``vel`` (2,), ``heading`` rad, ``length`` m,
        ``width`` m, ``mass`` kg, ``kind`` KIND_*.
    Lanes/agents beyond MAX_LANES/MAX_AGENTS are dropped (callers sort by distance).
    """
    L, A = MAX_LANES, MAX_AGENTS
    lanes = list(lanes)[:L]
    agents = list(agents)[:A]
    lane_xy = np.zeros((L, LANE_POINTS, 2))
    for i, lane in enumerate(lanes):
        lane_xy[i] = resample_polyline(lane["xy"])
    lane_mask = np.zeros(L, dtype=bool)
    lane_mask[: len(lanes)] = True
    agent_mask = np.zeros(A, dtype=bool)
    agent_mask[: len(agents)] = True

    def col(items, key, n, default, shape=()):
        vals = [np.asarray(it.get(key, default), dtype=np.float64) for it in items]
        arr = np.stack(vals) if vals else np.zeros((0,) + shape)
        return _pad(arr, n, default if np.isscalar(default) else 0.0)

    return Scene(
        lane_xy=lane_xy,
        lane_width=col(lanes, "width", L, 3.2),
        lane_ok=col(lanes, "ok", L, 0.0),
        lane_speed=col(lanes, "speed", L, 13.89),
        lane_mask=lane_mask,
        agent_xy=col(agents, "xy", A, (0.0, 0.0), (2,)),
        agent_vel=col(agents, "vel", A, (0.0, 0.0), (2,)),
        agent_heading=col(agents, "heading", A, 0.0),
        agent_length=col(agents, "length", A, 0.5),
        agent_width=col(agents, "width", A, 0.5),
        agent_mass=col(agents, "mass", A, 75.0),
        agent_kind=col(agents, "kind", A, KIND_PEDESTRIAN).astype(np.int64),
        agent_mask=agent_mask,
        goal_xy=np.asarray(goal_xy, dtype=np.float64),
        ego_v=np.asarray(ego_v, dtype=np.float64),
    )


def world_to_local(ego: EgoState, xy: np.ndarray) -> np.ndarray:
    """World points (..., 2) -> ego-local points (..., 2)."""
    c, s = np.cos(ego.yaw), np.sin(ego.yaw)
    d = np.asarray(xy, dtype=np.float64) - np.array([ego.x, ego.y])
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], axis=-1)


def local_to_world(ego: EgoState, xy: np.ndarray) -> np.ndarray:
    """Ego-local points (..., 2) -> world points (..., 2)."""
    c, s = np.cos(ego.yaw), np.sin(ego.yaw)
    p = np.asarray(xy, dtype=np.float64)
    return np.stack(
        [ego.x + c * p[..., 0] - s * p[..., 1], ego.y + s * p[..., 0] + c * p[..., 1]], axis=-1
    )


def vec_world_to_local(ego: EgoState, v: np.ndarray) -> np.ndarray:
    """Rotate world vectors (..., 2) (e.g. velocities) into the ego frame."""
    c, s = np.cos(ego.yaw), np.sin(ego.yaw)
    v = np.asarray(v, dtype=np.float64)
    return np.stack([c * v[..., 0] + s * v[..., 1], -s * v[..., 0] + c * v[..., 1]], axis=-1)
