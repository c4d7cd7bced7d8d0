"""Agent footprints in the world / ego frame: the followers' capped prediction and the
ego's footprint overlap test (used by :mod:`lexsumo.sumo.perceive` and the controller)."""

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
