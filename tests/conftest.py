"""Shared fixtures for the SUMO tests: a stand-in planner (no JAX compile) and tmp nets."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pytest

RULES = ("avoid_collision", "drivable_area", "speed_limit", "lane_centering", "progress")


@dataclass
class _StubConfig:
    dt: float = 0.5
    horizon: float = 1.5
    vehicle: object = None


@dataclass
class _StubPlan:
    u: np.ndarray
    states: np.ndarray
    violations: dict = field(default_factory=dict)
    rank: int = 4
    iterations: int = 0
    lam: float = 0.0
    plan_ms: float = 0.0
    fallback: bool = False
    reason: str = ""


class StubPlanner:
    """Lane keeping at a target speed: steers towards the nearest route lane's centre.

    Satisfies ``lexsumo.driving.interface.PlannerLike`` (plan, evaluate_motion, rank,
    reset, rule_names, config.dt, config.vehicle) so the runtime can be tested without JAX
    solves; ``evaluate_motion`` reports |lateral offset from the nearest ok lane|
    as ``lane_centering`` and 0 elsewhere.
    """

    rule_names = RULES

    def __init__(self, speed: float | None = None, target_lat: float = 0.0) -> None:
        from lexsumo.driving.dynamics import VehicleParams

        self.config = _StubConfig(vehicle=VehicleParams())
        self.speed = speed
        self.target_lat = target_lat
        self.scenes: list = []

    def _lane(self, scene) -> tuple[float, float]:
        """(lateral offset m, heading rad) of the nearest route lane's centre, local frame."""
        best, off, head = np.inf, 0.0, 0.0
        for i in np.flatnonzero(scene.lane_mask & (scene.lane_ok > 0.5)):
            xy = scene.lane_xy[i]
            d = np.hypot(xy[:, 0], xy[:, 1])
            j = int(np.argmin(d))
            j0, j1 = max(j - 1, 0), min(j + 1, len(xy) - 1)
            seg = xy[j1] - xy[j0]
            if j1 == j0 or np.hypot(*seg) < 1e-6:
                continue
            h = float(np.arctan2(seg[1], seg[0]))
            # signed offset of the ego (origin) from the lane line, + = lane is to the left
            lat = float((seg[0] * (0 - xy[j0, 1]) - seg[1] * (0 - xy[j0, 0])) / np.hypot(*seg))
            if abs(lat) < best:
                best, off, head = abs(lat), -lat, h
        return (off, head) if np.isfinite(best) else (0.0, 0.0)

    def _offset(self, scene) -> float:
        return self._lane(scene)[0]

    def plan(self, scene) -> _StubPlan:
        self.scenes.append(scene)
        v = float(scene.ego_v)
        target = v if self.speed is None else self.speed
        ahead = scene.agent_mask & (scene.agent_xy[:, 0] > 0) & (np.abs(scene.agent_xy[:, 1]) < 2.0)
        if ahead.any():  # simple car following: stop 3 m behind anything in the lane
            gap = np.min(scene.agent_xy[ahead, 0] - 0.5 * scene.agent_length[ahead]) - 2.25
            target = min(target, float(np.sqrt(2 * 3.0 * max(gap - 3.0, 0.0))))
        a = float(np.clip((target - v) / 1.0, -6.0, 3.0))
        off, head = self._lane(scene)
        d = float(np.clip(0.08 * (off + self.target_lat) + 1.0 * head, -0.5, 0.5))
        u = np.tile([a, d], (3, 1))
        return _StubPlan(u=u, states=np.zeros((4, 4)))

    def evaluate_motion(self, scene, states, dt) -> dict:
        out = dict.fromkeys(RULES, 0.0)
        out["lane_centering"] = abs(self._offset(scene))
        return out

    def rank(self, v) -> int:
        return 4

    def reset(self) -> None:
        self.scenes.clear()


@pytest.fixture
def stub_planner() -> StubPlanner:
    return StubPlanner()
