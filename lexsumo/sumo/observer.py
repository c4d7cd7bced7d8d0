"""The ``sumo`` method: SUMO's own driver drives, lexsumo only judges.

The rules are evaluated on the motion reconstructed from two successive SUMO poses
(the step from ``t_prev`` to ``t`` is reported at ``t``, for the pose at ``t_prev``), so
the baseline's records are directly comparable with the planners'.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from lexsumo.driving.dynamics import VehicleParams
from lexsumo.driving.interface import PlannerLike
from lexsumo.driving.scene import EgoState, world_to_local
from lexsumo.driving.surrogate import ttc
from lexsumo.schema import StepRecord, StepTiming
from lexsumo.sumo.footprints import footprints_overlap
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


def make_record(rule_names: tuple[str, ...], t: float, st: EgoState, accel: float,
                steer: float, rank: int, per: Perceived, collision: bool,
                sumo_collision: bool, viol: dict[str, float], *, plan_ms: float = 0.0,
                fallback: bool = False, planned: bool = False,
                timing: StepTiming | None = None,
                size: tuple[float, float] = (0.0, 0.0)) -> StepRecord:
    """The one StepRecord builder: state ``st`` at ``t`` s, the executed input, the
    violations of ``rule_names``; ``size`` the ego's (length, width) m for the TTC."""
    return StepRecord(
        time=t, x=st.x, y=st.y, heading=st.yaw, speed=st.v, accel=float(accel),
        steer=float(steer), rank=int(rank), plan_ms=plan_ms, n_agents=int(per.n_agents),
        collision=bool(collision),
        violations={name: float(viol[name]) for name in rule_names},
        fallback=bool(fallback), sumo_collision=bool(sumo_collision),
        route_s=float(per.route_s), lat=float(per.route_lat), planned=planned,
        ttc_s=ttc(per.scene, *size), timing=timing or StepTiming())


def observe_step(ctrl: Any, t: float) -> StepRecord | None:
    """One observed SUMO step of ``ctrl`` (an ``EgoController`` with ``method="sumo"``):
    the record of the step that ended at ``t`` s (None at the first), the new sample."""
    assert ctrl.perception is not None and ctrl.route is not None
    obs_ = ctrl._observer
    st = ctrl.link.pose()
    obs = None if st is None else obs_.step_to(t, st)
    rec = None
    if obs is not None:
        s = obs.start
        rec = ctrl._record(s.t, s.state, obs.accel, obs.steer, obs.rank, s.per, s.collision,
                           s.collision, obs.violations,
                           timing=StepTiming(perceive_ms=s.perceive_ms))
    if st is None:
        ctrl.finished, ctrl.end_reason = True, "arrived"
        return rec
    coll = ctrl.link.collided()
    t0 = time.perf_counter()
    per = ctrl.perception.perceive(st, t)
    coll = coll or footprints_overlap(st, ctrl.length, ctrl.width, per.agents)
    obs_.prev = Sample(t, st, per, coll, (time.perf_counter() - t0) * 1e3)
    ctrl.state = st
    ctrl._update_jaywalkers(t, np.array([st.x, st.y]))
    ctrl._maybe_extend()
    return rec
