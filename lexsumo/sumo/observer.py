"""The ``sumo`` method: SUMO's own driver drives, lexsumo only judges.

The rules are evaluated on the motion reconstructed from two successive SUMO poses
(the step from ``t_prev`` to ``t`` is reported at ``t``, for the pose at ``t_prev``), so
the baseline's records are directly comparable with the planners'.

The rules of the observed steps are evaluated in batches (:class:`MotionBatch`): a
step's record (:class:`DeferredRecord`) gets its ``rank`` and ``violations`` when the
batch is full, when the controller closes, or at the first read of either, whichever
comes first; the values are those of one ``evaluate_motion`` per step. One vmapped call
for ``EVAL_BATCH`` steps costs less than a tenth of as many single calls.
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

EVAL_BATCH = 32  # observed steps evaluated in one call (lexsumo.driving.planner.MOTION_BATCH)
MIN_BATCHED = 8  # fewer steps are evaluated one by one: one padded call costs about as
# much as 7 single ones (the jaywalker's 22-step last batch: 1.5 vs 4.9 ms)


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
    """SUMO's step from ``start`` on: accel m/s², steer rad (bicycle estimate), the
    local-frame motion ``(2, 4)`` sampled ``dt`` s apart (its rules: :class:`MotionBatch`)."""

    start: Sample
    accel: float
    steer: float
    motion: np.ndarray
    dt: float


class DeferredRecord(StepRecord):
    """A :class:`StepRecord` whose ``rank`` and ``violations`` are filled in by its
    :class:`MotionBatch`; reading either evaluates the batch first."""

    _batch: MotionBatch | None = None  # set while queued

    def __getattribute__(self, name: str) -> Any:
        if name in _DEFERRED:
            batch = object.__getattribute__(self, "_batch")
            if batch is not None:
                batch.flush()
        return object.__getattribute__(self, name)


_DEFERRED = frozenset({"rank", "violations", "row"})


class MotionBatch:
    """Observed steps waiting for their rules: one ``planner.evaluate_motions`` call per
    ``size`` steps, or per partial batch of at least ``MIN_BATCHED`` (a planner without
    it, or fewer steps: ``evaluate_motion`` per step). Each Scene is validated when its
    step is added."""

    def __init__(self, planner: PlannerLike, rule_names: tuple[str, ...], size: int) -> None:
        self.planner, self.rule_names = planner, rule_names
        self.size = size if hasattr(planner, "evaluate_motions") else 1
        self._checks = hasattr(planner, "_check_scene")  # lexsumo's Planner
        self._items: list[tuple[DeferredRecord, Any, np.ndarray, float]] = []

    def add(self, rec: DeferredRecord, scene: Any, motion: np.ndarray, dt: float) -> None:
        """Queue ``rec``'s step (``motion (K, 4)`` every ``dt`` s on ``scene``)."""
        if self._checks:  # a bad Scene raises now, in the step that perceived it
            self.planner._check_scene(scene)  # type: ignore[attr-defined]
        object.__setattr__(rec, "_batch", self)
        self._items.append((rec, scene, motion, dt))
        if len(self._items) >= self.size:
            self.flush()

    def flush(self) -> None:
        """Evaluate every queued step and fill in its record."""
        items, self._items = self._items, []
        if not items:
            return
        pl = self.planner
        if self.size > 1 and len(items) >= MIN_BATCHED:  # a partial batch too (padded)
            viols = pl.evaluate_motions([it[1] for it in items],  # type: ignore[attr-defined]
                                        np.stack([it[2] for it in items]),
                                        [it[3] for it in items], checked=self._checks)
        else:
            viols = [pl.evaluate_motion(sc, m, dt) for _, sc, m, dt in items]
        for (rec, *_), v in zip(items, viols, strict=True):
            object.__setattr__(rec, "violations", {n: float(v[n]) for n in self.rule_names})
            object.__setattr__(rec, "rank", int(pl.rank(v)))
            object.__setattr__(rec, "_batch", None)


class Observer:
    """Turns successive :class:`Sample`s into :class:`ObservedStep`s (``prev`` is the last)."""

    def __init__(self, planner: PlannerLike, params: VehicleParams,
                 batch: int = EVAL_BATCH) -> None:
        self.planner = planner
        self.params = params
        self.prev: Sample | None = None
        self.batch = MotionBatch(planner, tuple(planner.rule_names), batch)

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
        return ObservedStep(p, (st.v - pst.v) / dt, self.steer_estimate(pst.v, dyaw / dt),
                            motion, dt)

    def steer_estimate(self, v: float, yaw_rate: float) -> float:
        """Steering angle rad the bicycle model needs for ``yaw_rate`` rad/s at ``v`` m/s."""
        if v < 0.1:
            return 0.0
        p = self.params
        sb = float(min(max(yaw_rate * p.l_r / v, -0.99), 0.99))  # np.clip, NaN kept
        return math.atan(math.tan(math.asin(sb)) * (p.l_f + p.l_r) / p.l_r)


def make_record(rule_names: tuple[str, ...], t: float, st: EgoState, accel: float,
                steer: float, rank: int, per: Perceived, collision: bool,
                sumo_collision: bool, viol: dict[str, float] | None, *, plan_ms: float = 0.0,
                fallback: bool = False, planned: bool = False,
                timing: StepTiming | None = None, center_slack: float = 0.0,
                size: tuple[float, float] = (0.0, 0.0), cls: type = StepRecord) -> StepRecord:
    """The one StepRecord builder: state ``st`` at ``t`` s, the executed input, the
    violations of ``rule_names``; ``size`` the ego's (length, width) m for the TTC;
    ``cls`` :class:`DeferredRecord` for a record whose rules its batch fills in."""
    return cls(
        time=t, x=st.x, y=st.y, heading=st.yaw, speed=st.v, accel=float(accel),
        steer=float(steer), rank=int(rank), plan_ms=plan_ms, n_agents=int(per.n_agents),
        collision=bool(collision),
        violations={} if viol is None else {name: float(viol[name]) for name in rule_names},
        fallback=bool(fallback), sumo_collision=bool(sumo_collision),
        route_s=float(per.route_s), lat=float(per.route_lat), planned=planned,
        ttc_s=ttc(per.scene, *size), center_slack=float(center_slack),
        timing=timing or StepTiming())


def observe_step(ctrl: Any, t: float) -> StepRecord | None:
    """One observed SUMO step of ``ctrl`` (an ``EgoController`` with ``method="sumo"``):
    the record of the step that ended at ``t`` s (None at the first), the new sample."""
    assert ctrl.perception is not None and ctrl.route is not None
    st = ctrl.link.pose()
    if st is None:
        ctrl.finished, ctrl.end_reason = True, "arrived"
        return None
    rec = observe_pose(ctrl._observer, ctrl.perception, ctrl._record, t, st,
                       ctrl.link.collided(), (ctrl.length, ctrl.width))
    ctrl.state = st
    ctrl._update_jaywalkers(t, st)
    ctrl._maybe_extend()
    return rec


def observe_pose(observer: Observer, perception: Any, record: Any, t: float, st: EgoState,
                 sumo_collision: bool, size: tuple[float, float]) -> StepRecord | None:
    """The perception half of an observed step (also run in another process,
    :mod:`lexsumo.sumo.observe_process`): the record of the step that ended at SUMO's
    pose ``st`` at ``t`` s (None at the first; ``record``: the controller's
    :func:`make_record` for its rules and size) and the new sample around ``st``."""
    obs = observer.step_to(t, st)
    rec = None
    if obs is not None:
        s = obs.start
        rec = record(s.t, s.state, obs.accel, obs.steer, -1, s.per, s.collision,
                     s.collision, None, timing=StepTiming(perceive_ms=s.perceive_ms),
                     cls=DeferredRecord)
        observer.batch.add(rec, s.per.scene, obs.motion, obs.dt)
    t0 = time.perf_counter()
    per = perception.perceive(st, t)
    coll = sumo_collision or footprints_overlap(st, *size, per.agents)
    observer.prev = Sample(t, st, per, coll, (time.perf_counter() - t0) * 1e3)
    return rec
