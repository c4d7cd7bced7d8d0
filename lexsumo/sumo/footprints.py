"""Agent footprints and predictions in the world / ego frame: vehicles along their lane,
the followers' capped prediction and the ego's footprint overlap test (used by
:mod:`lexsumo.sumo.perceive` and the controller)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from lexsumo.driving.scene import KIND_VEHICLE, EgoState

FOLLOW_GAP = 1.0  # m a follower is predicted to keep behind the ego's rear (StVO §4)


def followers_keep_distance(xy: np.ndarray, vel: np.ndarray, heading: np.ndarray,
                            length: np.ndarray, width: np.ndarray, kind: np.ndarray,
                            mask: np.ndarray, ego_size: tuple[float, float],
                            horizon: float) -> None:
    """Cap, in place, the predicted velocity (A, 2) of a vehicle with the ego ahead in its
    path (in the agent's own frame: a queue at an angle to a skewed ego counts) so that
    it stops ``FOLLOW_GAP`` m behind the ego's current rear within ``horizon`` s.

    The rear vehicle keeps its distance (StVO §4(1); SUMO's car-following does): with
    the constant-velocity prediction a follower closing in on a braking or queued ego
    would otherwise be a collision the ego can only flee from (off the road, into the
    queue ahead), which is what it did at 1 s steps on the game scenarios."""
    ln, w = ego_size
    c, sn = np.cos(heading), np.sin(heading)
    fwd = -(xy[:, 0] * c + xy[:, 1] * sn)  # the ego ahead of the agent along its heading
    lat = xy[:, 0] * sn - xy[:, 1] * c
    behind = (mask & (kind == KIND_VEHICLE) & (fwd > 0.0) & (np.abs(heading) < 0.6)
              & (np.abs(lat) < 0.5 * (w + width) + 0.2))
    if not behind.any():
        return
    gap = fwd - 0.5 * (ln + length) - FOLLOW_GAP
    cap = np.maximum(gap, 0.0) / max(horizon, 1e-6)
    along = vel[:, 0] * c + vel[:, 1] * sn
    fast = behind & (along > cap)
    if fast.any():
        vel[fast] *= (cap[fast] / along[fast])[:, None]


def footprints_overlap(ego: EgoState, length: float, width: float, agents: list[Any]) -> bool:
    """True if the ego's rectangle overlaps any agent's (separating-axis test)."""
    if not agents:
        return False

    def corners(x, y, h, ln, w):
        c, s = math.cos(h), math.sin(h)
        dx = np.array([0.5, 0.5, -0.5, -0.5]) * ln
        dy = np.array([0.5, -0.5, -0.5, 0.5]) * w
        return np.stack([x + c * dx - s * dy, y + s * dx + c * dy], axis=1)

    e = corners(ego.x, ego.y, ego.yaw, length, width)
    for a in agents:
        if a.dist > 0.5 * math.hypot(length, width) + 0.5 * math.hypot(a.length, a.width):
            continue
        b = corners(a.x, a.y, a.heading, a.length, a.width)
        separated = False
        for h in (ego.yaw, ego.yaw + math.pi / 2, a.heading, a.heading + math.pi / 2):
            axis = np.array([math.cos(h), math.sin(h)])
            pe, pb = e @ axis, b @ axis
            if pe.max() < pb.min() or pb.max() < pe.min():
                separated = True
                break
        if not separated:
            return True
    return False


def lane_velocity(net: Any, horizon: float, lane_id: str, pos: float | None, speed: float,
                  heading_vel: tuple[float, float], signals: int = 0) -> tuple[float, float]:
    """A vehicle's predicted velocity (world, m/s): the chord of its path's centre line
    over the distance it drives in ``horizon`` s from its lane position, so that a
    vehicle on a curved or angled lane beside the ego is predicted along its lane, not
    along its momentary heading across the ego's path (as a bus on the lane merging
    beside the ego at fkk_in's red light was). Beyond its lane's end the path goes on
    over the lanes it drives onto (:meth:`NetworkGeometry.path_ahead`, chosen by its
    blinker ``signals``), so a car turning at a junction is predicted into its turn, not
    straight ahead across the junction (grid6 at 1 s: a car turning off beside the
    ego's own turn was predicted into it, and the ego braked off its lane). Its
    heading's velocity when the lane or position is unknown, or the vehicle hardly
    moves."""
    k = net.lane_index.get(lane_id)
    if k is None or pos is None or speed < 0.5 or pos < 0.0:
        return heading_vel
    lane = net.lanes[k]
    shape, sl = lane.shape, lane.s
    d = speed * horizon
    s0, s1 = min(pos, sl[-1]), pos + d
    if s1 > sl[-1]:
        shape, sl = net.path_ahead(lane_id, signals)

    def at(q: float) -> np.ndarray:
        if q <= sl[-1]:
            return np.array([np.interp(q, sl, shape[:, 0]), np.interp(q, sl, shape[:, 1])])
        seg = shape[-1] - shape[-2]
        return shape[-1] + (q - sl[-1]) * seg / max(float(np.hypot(*seg)), 1e-9)

    if s1 <= sl[-1]:  # both on the path: one interpolation per axis (same values)
        q = np.array([s0, s1])
        xs, ys = np.interp(q, sl, shape[:, 0]), np.interp(q, sl, shape[:, 1])
        cx, cy = xs[1] - xs[0], ys[1] - ys[0]
    else:
        cx, cy = at(s1) - at(s0)
    n = float(np.hypot(cx, cy))
    if n < 1e-6:
        return heading_vel
    return speed * cx / n, speed * cy / n

