"""EgoController: lexsumo drives one vehicle inside any libsumo/traci loop.

Usage (the user's own loop; works with ``import traci as sumo_module`` too)::

    import libsumo
    from lexsumo.sumo.controller import EgoController

    libsumo.start(["sumo", "-c", "my.sumocfg"])
    ctrl = EgoController("ego", {"method": "time-scale"}, sumo_module=libsumo)
    while libsumo.simulation.getMinExpectedNumber() > 0 and not ctrl.finished:
        libsumo.simulationStep()
        rec = ctrl.step()          # a StepRecord; None until the ego is taken over
    libsumo.close()

``step()`` must be called once after every ``simulationStep()``. At time ``t`` it
perceives the SUMO state (Scene in the ego's local frame), plans, integrates the
first input over one SUMO step with lexsumo's bicycle model and commands the pose
for ``t + dt`` with ``vehicle.moveToXY`` (applied by SUMO during the next step),
plus the speed so that followers react. The ego's continuous state is lexsumo's;
SUMO's read-back (which SUMO recomputes from the jump and clips) is never used.

``method="sumo"`` observes instead: SUMO's driver drives and the same rules are
evaluated on the motion reconstructed from successive SUMO poses.

Each step returns a :class:`lexsumo.schema.StepRecord` (``rec.row()`` is the
steps.parquet row, ``rec.timing`` the time split, ``rec.planned`` whether a plan was
made). Faults raise :class:`EgoFault` with ``reason`` in ``{"ego_removed",
"teleported", "off_route"}``; arrival at the route's end sets ``finished`` and
``end_reason = "arrived"``.

Modules: :mod:`~lexsumo.sumo.egolink` (takeover, commands, faults, route extension),
:mod:`~lexsumo.sumo.perceive` (Scene), :mod:`~lexsumo.sumo.signals` (red lights),
:mod:`~lexsumo.sumo.observer` (the ``sumo`` method), :mod:`~lexsumo.sumo.convert`
(pose conventions); the bicycle step is ``lexsumo.driving.dynamics.step_np``.
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np

from lexsumo.driving.dynamics import VehicleParams, step_np
from lexsumo.driving.interface import PlannerLike
from lexsumo.driving.scene import EgoState, Scene, world_to_local
from lexsumo.schema import SUMO_METHOD, StepRecord, StepTiming
from lexsumo.sumo.egolink import EgoFault, EgoLink, RouteExtender
from lexsumo.sumo.network import NetworkGeometry, load_network
from lexsumo.sumo.observer import Observer, Sample
from lexsumo.sumo.pedestrians import Jaywalker
from lexsumo.sumo.perceive import Perceived, Perception, footprints_overlap
from lexsumo.sumo.route import RoutePath
from lexsumo.sumo.signals import stop_lines

__all__ = ["EgoController", "EgoFault", "make_planner"]

ARRIVE_MARGIN = 1.0  # m beyond the front bumper reaching the route's end


def make_planner(planner: Any) -> PlannerLike:
    """A planner from a ``PlannerLike`` (returned as is), a ``PlannerConfig``, a
    ``[planner]`` dict or None (defaults)."""
    if isinstance(planner, PlannerLike):
        return planner
    from lexsumo.driving.planner import Planner, PlannerConfig

    if planner is None:
        planner = {}
    if isinstance(planner, dict):
        planner = PlannerConfig.from_dict(planner)
    return Planner(planner)


class EgoController:
    """Takes over (or observes) vehicle ``ego_id`` in a running SUMO.

    Args:
        ego_id: SUMO vehicle id.
        planner: a ``lexsumo.driving.planner.Planner``, a ``PlannerConfig``, a ``[planner]`` dict
            or None (defaults). With ``method="sumo"`` only its rules are used.
        sumo_module: the ``libsumo`` or ``traci`` module driving the simulation.
        network: the ``.net.xml`` (default: SUMO's ``net-file`` option).
        radius: m, perception radius for lanes and agents.
        method: None (plan with the planner) or ``"sumo"`` (observe SUMO's driver).
        takeover_time: s, take over at the first step at or after this time with the ego
            present; None: as soon as it is present (on insertion).
        start_lat: m, lateral offset (+ left) added to the pose at takeover.
        init_speed: m/s, continuous speed at takeover (default: SUMO's speed).
        extend_route: append the straightest successor edge whenever less than
            ``EXTEND_AHEAD`` m of route remain (for demand vehicles with short routes).
        jaywalkers: ``JaywalkerSpec``s (scenario schema) scripted by this controller.
        replan_every: plan every k SUMO steps, executing the stored plan in between;
            None (default): one plan per planner step ``planner.config.dt`` (0.5 s: k = 5
            at 0.1 s SUMO steps, the paper's receding horizon). A plan is made at once
            when executing the stored one would violate a rule ranked above the plan's
            rank (event-triggered re-plan).
        respect_signals: a red light ahead becomes a standing obstacle at its stop line.
    """

    def __init__(
        self,
        ego_id: str,
        planner: PlannerLike | Any = None,
        *,
        sumo_module: Any = None,
        network: str | None = None,
        radius: float = 60.0,
        method: str | None = None,
        takeover_time: float | None = None,
        start_lat: float = 0.0,
        init_speed: float | None = None,
        extend_route: bool = False,
        jaywalkers: Any = (),
        replan_every: int | None = None,
        vclass: str = "passenger",
        respect_signals: bool = True,
    ) -> None:
        if sumo_module is None:
            import libsumo as sumo_module
        if replan_every is not None and replan_every < 1:
            raise ValueError(f"replan_every: expected an integer >= 1, got {replan_every}")
        self.sumo = sumo_module
        self.ego_id = ego_id
        self.planner = make_planner(planner)
        self.params = VehicleParams.from_dict(self.planner.config.vehicle)
        self.rule_names = tuple(self.planner.rule_names)
        self.method = method
        self.observe = method == SUMO_METHOD
        self.radius = float(radius)
        self.takeover_time = takeover_time
        self.start_lat = float(start_lat)
        self.init_speed = init_speed
        self.extend_route = extend_route
        self.vclass = vclass
        self.respect_signals = respect_signals
        if network is None:
            from lexsumo.sumo.session import resolve_option_path

            network = resolve_option_path(sumo_module, "net-file")
            if network is None:
                raise ValueError("network: not given and SUMO's net-file option is unknown")
        self.net: NetworkGeometry = load_network(network)
        self.jaywalkers = [Jaywalker(j, self.net, i) for i, j in enumerate(jaywalkers)]
        self.dt = float(sumo_module.simulation.getDeltaT())
        self.plan_dt = float(self.planner.config.dt)
        if replan_every is None:
            replan_every = max(1, int(round(self.plan_dt / self.dt)))
        self.replan_every = int(replan_every)
        self.link = EgoLink(sumo_module, self.net, ego_id, vclass)
        self.active = False
        self.finished = False
        self.end_reason: str | None = None
        self.takeover_at: float | None = None
        self.state: EgoState | None = None
        self.route: RoutePath | None = None
        self.perception: Perception | None = None
        self._plan: Any = None
        self._plan_t = 0.0
        self._n = 0
        self._observer = Observer(self.planner, self.params)
        self._extender = RouteExtender(sumo_module, self.net, ego_id, vclass)
        self._since_plan = 0

    @property
    def length(self) -> float:
        """m, the ego's length (SUMO's, read at takeover)."""
        return self.link.length

    @property
    def width(self) -> float:
        """m, the ego's width (SUMO's, read at takeover)."""
        return self.link.width

    # ---------------------------------------------------------------- takeover
    def _takeover(self, t: float) -> None:
        st, idx = self.link.attach()
        if self.start_lat:
            st = EgoState(st.x - self.start_lat * math.sin(st.yaw),
                          st.y + self.start_lat * math.cos(st.yaw), st.yaw, st.v)
        if self.init_speed is not None:
            st = st._replace(v=float(self.init_speed))
        self.state = st
        self.route = self.link.route_from(idx)
        self.route.project(np.array([st.x, st.y]), window=1e9)
        self.perception = Perception(self.sumo, self.net, self.ego_id, self.route, self.radius,
                                     self.vclass)
        self.perception.subscribe()
        if not self.observe:
            self.link.take_control()
        self._maybe_extend()
        self.active = True
        self.takeover_at = t

    def _maybe_extend(self) -> None:
        """Keep at least EXTEND_AHEAD m of route ahead (``extend_route``): see
        :meth:`lexsumo.sumo.egolink.RouteExtender.extend`."""
        if not self.extend_route or self.route is None:
            return
        route = self._extender.extend(self.route, self.state)
        if route is None:
            return
        self.route = route
        assert self.perception is not None
        self.perception.route = self.route
        self.perception.route_changed()

    # -------------------------------------------------------------------- step
    def step(self) -> StepRecord | None:
        """Advance the controller by one SUMO step: the record of the step executed
        (control) or completed (observe) at this SUMO time, or None (not taken over
        yet, first observed step, finished)."""
        if self.finished:
            return None
        self.link.pending_move = False  # the step just taken applied it
        t = float(self.sumo.simulation.getTime())
        if not self.active:
            if self.link.present() and (self.takeover_time is None
                                        or t >= self.takeover_time - 1e-9):
                self._takeover(t)
            else:
                self._update_jaywalkers(t, None)
                return None
        self.link.check_faults(self.observe)
        try:
            return self._observe_step(t) if self.observe else self._control_step(t)
        except EgoFault:
            raise
        except Exception as exc:
            fault = self.link.lost(exc)
            if fault is not None:
                raise fault from exc
            raise

    def _update_jaywalkers(self, t: float, ego_xy: np.ndarray | None) -> None:
        for j in self.jaywalkers:
            j.update(self.sumo, t, self.dt, ego_xy)

    def _record(self, t: float, st: EgoState, accel: float, steer: float, rank: int,
                per: Perceived, collision: bool, sumo_collision: bool,
                viol: dict[str, float], *, plan_ms: float = 0.0, fallback: bool = False,
                planned: bool = False, timing: StepTiming | None = None) -> StepRecord:
        """The one StepRecord builder: state ``st`` at ``t`` s, the executed input."""
        return StepRecord(
            time=t, x=st.x, y=st.y, heading=st.yaw, speed=st.v, accel=float(accel),
            steer=float(steer), rank=int(rank), plan_ms=plan_ms, n_agents=int(per.n_agents),
            collision=bool(collision),
            violations={name: float(viol[name]) for name in self.rule_names},
            fallback=bool(fallback), sumo_collision=bool(sumo_collision),
            route_s=float(per.route_s), lat=float(per.route_lat), planned=planned,
            timing=timing or StepTiming())

    def _control_step(self, t: float) -> StepRecord:
        assert self.state is not None and self.perception is not None and self.route is not None
        st = self.state
        sumo_coll = self.link.collided()
        t0 = time.perf_counter()
        walls = (stop_lines(self.sumo, self.ego_id, self.route, st, self.length, self.radius)
                 if self.respect_signals else [])
        per = self.perception.perceive(st, t, walls)
        own_coll = footprints_overlap(st, self.length, self.width, per.agents)
        t1 = time.perf_counter()
        planned, plan_ms = False, 0.0
        if self._plan is None or self._since_plan >= self.replan_every:
            plan_ms, planned = self._replan(per.scene, t), True
        u0, new_st, viol, t2, t3, t4 = self._execute(st, per.scene, t)
        if not planned and self._surprised(viol):
            # event-triggered re-plan: executing the stored plan would now violate a rule
            # it was planned to satisfy (e.g. a leader braked): plan again at once
            plan_ms, planned = self._replan(per.scene, t), True
            u0, new_st, viol, t2, t3, t4 = self._execute(st, per.scene, t)
        self._since_plan = 1 if planned else self._since_plan + 1
        plan = self._plan
        self.link.command(new_st, float(u0[0]))
        s_new, lat_new = self.route.project(np.array([new_st.x, new_st.y]))
        self.link.check_on_route(lat_new, t + self.dt)
        if self.route.length - s_new <= 0.5 * self.length + ARRIVE_MARGIN:
            self.finished, self.end_reason = True, "arrived"
        else:
            self._maybe_extend()
        self._update_jaywalkers(t, np.array([new_st.x, new_st.y]))
        t5 = time.perf_counter()
        self.state = new_st
        self._n += 1
        timing = StepTiming(perceive_ms=(t1 - t0) * 1e3,
                            actuate_ms=((t3 - t2) + (t5 - t4)) * 1e3, eval_ms=(t4 - t3) * 1e3)
        return self._record(t, st, u0[0], u0[1], plan.rank, per, sumo_coll or own_coll,
                            sumo_coll, viol, plan_ms=plan_ms, fallback=plan.fallback,
                            planned=planned, timing=timing)

    def _replan(self, scene: Scene, t: float) -> float:
        """Plan from ``scene`` at ``t`` s; the plan's solve time ms."""
        self._plan = self.planner.plan(scene)
        self._plan_t = t
        return float(self._plan.plan_ms)

    def _execute(self, st: EgoState, scene: Scene, t: float) -> tuple:
        """Input ``u0 (2,)`` of the stored plan for time t, the state after one SUMO step,
        the violations of that executed step, and timestamps for the time split."""
        u = np.asarray(self._plan.u, dtype=float).reshape(-1, 2)
        u0 = u[min(int((t - self._plan_t + 1e-9) // self.plan_dt), len(u) - 1)]
        t2 = time.perf_counter()
        new = step_np(np.array([st.x, st.y, st.yaw, st.v]), float(u0[0]), float(u0[1]),
                      self.dt, self.params)
        new_st = EgoState(float(new[0]), float(new[1]), float(new[2]), float(new[3]))
        loc = world_to_local(st, np.array([[new_st.x, new_st.y]]))[0]
        motion = np.array([[0.0, 0.0, 0.0, st.v],
                           [loc[0], loc[1], math.remainder(new_st.yaw - st.yaw, 2 * math.pi),
                            new_st.v]])
        t3 = time.perf_counter()
        viol = self.planner.evaluate_motion(scene, motion, self.dt)
        return u0, new_st, viol, t2, t3, time.perf_counter()

    def _surprised(self, viol: dict[str, float]) -> bool:
        """The executed step violates a rule ranked above the stored plan's rank."""
        return int(self.planner.rank(viol)) < int(self._plan.rank)

    def _observe_step(self, t: float) -> StepRecord | None:
        assert self.perception is not None and self.route is not None
        st = self.link.pose()
        obs = None if st is None else self._observer.step_to(t, st)
        rec = None
        if obs is not None:
            s = obs.start
            rec = self._record(s.t, s.state, obs.accel, obs.steer, obs.rank, s.per,
                               s.collision, s.collision, obs.violations,
                               timing=StepTiming(perceive_ms=s.perceive_ms))
        if st is None:
            self.finished, self.end_reason = True, "arrived"
            return rec
        coll = self.link.collided()
        t0 = time.perf_counter()
        per = self.perception.perceive(st, t)
        coll = coll or footprints_overlap(st, self.length, self.width, per.agents)
        self._observer.prev = Sample(t, st, per, coll, (time.perf_counter() - t0) * 1e3)
        self.state = st
        self._update_jaywalkers(t, np.array([st.x, st.y]))
        self._maybe_extend()
        return rec

    def close(self, flush: bool = True) -> None:
        """Drop this controller's subscriptions and, with ``flush``, run one more SUMO step
        if a commanded pose is still pending. Call it before closing libsumo: libsumo
        1.28 keeps a pending ``moveToXY`` across ``close`` and the next simulation in the
        process then crashes (segfault) once another vehicle exists."""
        self.link.release(self.radius, self.active, flush)
        self.finished = True
