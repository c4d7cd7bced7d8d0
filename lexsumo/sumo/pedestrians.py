"""Scripted jaywalkers: SUMO does not model jaywalking, so lexsumo moves them.

A jaywalker is added with ``person.add`` and a long waiting stage when its trigger
fires (a time, or the ego's centre within a distance of its start point), then
placed every step with ``person.moveToXY(..., keepRoute=2)`` (exact position,
off the sidewalk) on the straight line from start to target at its speed. At the
target it freezes (``after = "freeze"``) or keeps walking the same heading
(``"continue"``). Its true position is lexsumo's; SUMO shows and reports it, and
the perception reads it back like any other person.

Note: SUMO keeps a moved person on its edge's sidewalk lane, so SUMO's own
collision check never sees a vehicle hitting a jaywalker on the road; the run
loop therefore also checks footprint overlap itself.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from lexsumo.sumo.network import NetworkGeometry
from lexsumo.sumo.polyline import point_at

WAIT_FOREVER = 1e7  # s, the waiting stage that keeps a scripted person alive


def lane_point(net: NetworkGeometry, lp: Any, what: str) -> tuple[np.ndarray, str]:
    """World point ``(2,)`` of a schema LanePoint ``(lane, pos, lat)`` and its edge id."""
    if lp.lane not in net.lane_index:
        raise ValueError(f"{what}.lane: lane {lp.lane!r} is not in network {net.path.name}")
    lane = net.lanes[net.lane_index[lp.lane]]
    if not 0.0 <= lp.pos <= lane.length + 1e-6:
        raise ValueError(f"{what}.pos: {lp.pos} is outside lane {lp.lane!r} "
                         f"(length {lane.length:.1f} m)")
    return point_at(lane.shape, lane.s, lp.pos, lp.lat)[:2], lane.edge


class Jaywalker:
    """One scripted pedestrian. ``update`` is called once per step, after perception."""

    def __init__(self, spec: Any, net: NetworkGeometry, index: int = 0) -> None:
        what = f"jaywalker[{index}]"
        self.id = spec.id
        self.start, self.edge = lane_point(net, spec.start, f"{what}.start")
        self.edge_pos = float(spec.start.pos)
        self.target, _ = lane_point(net, spec.target, f"{what}.target")
        self.speed = float(spec.speed)
        self.trigger_time = spec.trigger_time
        self.trigger_distance = spec.trigger_distance
        self.after = spec.after
        d = self.target - self.start
        self.dist = float(np.hypot(*d))
        self.dir = d / self.dist if self.dist > 1e-9 else np.array([1.0, 0.0])
        self.heading = math.atan2(self.dir[1], self.dir[0])
        self.t0: float | None = None  # time it was placed at its start point
        self.added = False
        self.pos = self.start.copy()

    def triggered(self, t: float, ego_xy: np.ndarray | None) -> bool:
        if self.trigger_time is not None and t >= self.trigger_time - 1e-9:
            return True
        return bool(self.trigger_distance is not None and ego_xy is not None
                    and np.hypot(*(ego_xy - self.start)) <= self.trigger_distance)

    def position(self, t: float) -> np.ndarray:
        """Scripted world position ``(2,)`` at time ``t`` (after appearing)."""
        if self.t0 is None:
            return self.start.copy()
        walked = self.speed * max(t - self.t0, 0.0)
        if self.after == "freeze":
            walked = min(walked, self.dist)
        return self.start + walked * self.dir

    def update(self, sumo: Any, t: float, dt: float, ego_xy: np.ndarray | None) -> None:
        """Add the person when triggered; then command its position for time ``t + dt``."""
        if not self.added:
            if not self.triggered(t, ego_xy):
                return
            sumo.person.add(self.id, self.edge, self.edge_pos, depart=-3)  # -3: now
            sumo.person.appendWaitingStage(self.id, WAIT_FOREVER)
            self.added = True
            self.t0 = t + dt  # it appears after the next step, at its start point
        angle = (90.0 - math.degrees(self.heading)) % 360.0
        self.pos = self.position(t + dt)
        sumo.person.moveToXY(self.id, self.edge, float(self.pos[0]), float(self.pos[1]),
                             angle, 2)
