"""The ``sumo`` method: SUMO's own driver drives, lexsumo only judges.

The rules are evaluated on the motion reconstructed from two successive SUMO poses
(the step from ``t_prev`` to ``t`` is reported at ``t``, for the pose at ``t_prev``), so
the baseline's records are directly comparable with the planners'.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from lexsumo.driving.dynamics import VehicleParams
from lexsumo.driving.interface import PlannerLike
from lexsumo.driving.scene import EgoState, world_to_local
from lexsumo.sumo.perceive import Perceived


@dataclass(frozen=True)
class Sample:
    """What was seen at time ``t`` s: the ego's SUMO pose and the perception around it."""

    t: float
    state: EgoState
    per: Perceived
    collision: bool  # SUMO's or lexsumo's footprint check
    perceive_ms: float


@dataclass(frozen=True)
class ObservedStep:
    """SUMO's step from ``start`` on: accel m/s², steer rad (bicycle estimate), rules."""

    start: Sample
    accel: float
    steer: float
    violations: dict[str, float]
    rank: int


class Observer:
    """Turns successive :class:`Sample`s into :class:`ObservedStep`s (``prev`` is the last)."""

    def __init__(self, planner: PlannerLike, params: VehicleParams) -> None:
        self.planner = planner
        self.params = params
        self.prev: Sample | None = None

    def step_to(self, t: float, st: EgoState) -> ObservedStep | None:
        """The step from the previous sample to pose ``st`` at ``t`` s (None at the first)."""
        p = self.prev
        if p is None:
            return None
        pst = p.state
        loc = world_to_local(pst, np.array([[st.x, st.y]]))[0]
        dyaw = math.remainder(st.yaw - pst.yaw, 2 * math.pi)
        motion = np.array([[0.0, 0.0, 0.0, pst.v], [loc[0], loc[1], dyaw, st.v]])
        dt = max(t - p.t, 1e-9)
        viol = self.planner.evaluate_motion(p.per.scene, motion, dt)
        return ObservedStep(p, (st.v - pst.v) / dt, self.steer_estimate(pst.v, dyaw / dt),
                            viol, int(self.planner.rank(viol)))

    def steer_estimate(self, v: float, yaw_rate: float) -> float:
        """Steering angle rad the bicycle model needs for ``yaw_rate`` rad/s at ``v`` m/s."""
        if v < 0.1:
            return 0.0
        p = self.params
        sb = float(np.clip(yaw_rate * p.l_r / v, -0.99, 0.99))
        return math.atan(math.tan(math.asin(sb)) * (p.l_f + p.l_r) / p.l_r)
