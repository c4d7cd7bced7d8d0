"""EgoController: lexsumo drives one vehicle inside any libsumo/traci loop.

Usage in the user's own loop (libsumo or traci): docs/PLUGIN.md. ``step()`` must be
called once after every ``simulationStep()``. At time ``t`` it perceives the SUMO state
(Scene in the ego's local frame), plans, integrates the plan's inputs over one SUMO step
with lexsumo's bicycle model and commands the pose for ``t + dt`` (``vehicle.moveToXY``,
applied in the next step) and the speed so that followers react. The ego's continuous
state is lexsumo's; SUMO's read-back (recomputed from the jump and clipped) is not used.

Schedule (SUMO step ``dt``, planner step ``planner.dt``, independent):

* ``dt <= planner.dt``: one plan every ``replan_every`` SUMO steps (default
  ``round(planner.dt / dt)``), the stored plan's input for the elapsed time is held over
  each SUMO step; a plan is made at once when the executed step would violate a rule
  ranked above the plan's rank (event-triggered re-plan).
* ``dt > planner.dt``: the SUMO step is split into ``n = ceil(dt / planner.dt)``
  sub-steps of ``dt / n`` s; at each sub-step (every ``replan_every`` sub-steps, default
  1) a plan is made on the step's Scene re-expressed in the ego's frame at that sub-step
  with the agents advanced by their constant-velocity prediction
  (:func:`lexsumo.sumo.convert.rebase_scene`) and its inputs are integrated in sequence;
  one pose is written per SUMO step; the rules are scored on the motion sampled every
  ``<= EVAL_DT`` s over the whole SUMO step. (A step neither a multiple nor a divisor
  of ``planner.dt`` warns once.) The perception radius is grown for a fast route.

The ego's class and size come from its SUMO vType (read at takeover,
:class:`lexsumo.sumo.egolink.VType`); a planner given as a config is built at takeover
with the vType's ``VehicleParams`` unless the config sets ``vehicle``. Before the ego is
controlled the planner plans once on the takeover Scene (discarded) so that JIT
compilation is not in ``plan_ms``: ``compile_s`` s.

``method="sumo"`` observes instead: SUMO's driver drives and the same rules are
evaluated on the motion reconstructed from successive SUMO poses.

Each step returns a :class:`lexsumo.schema.StepRecord` (``rec.row()`` is the
steps.parquet row, ``rec.timing`` the time split, ``rec.planned`` whether a plan was
made). Faults raise :class:`EgoFault` with ``reason`` in ``{"ego_removed",
"teleported", "off_route"}``; arrival at the route's end sets ``finished`` and
``end_reason = "arrived"``. In sumo-gui (traci) :mod:`lexsumo.sumo.gui` shows the plans.

Modules: docs/SUMO.md (``egolink``, ``perceive``, ``signals``, ``observer``, ``convert``).
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np

from lexsumo.core.rulebook import RANK_TOL
from lexsumo.driving.dynamics import VehicleParams, step_np
from lexsumo.driving.interface import PlannerLike
from lexsumo.driving.recovery import StandstillRecovery
from lexsumo.driving.scene import EgoState, Scene
from lexsumo.schema import SUMO_METHOD, StepRecord, StepTiming
from lexsumo.sumo.convert import local_pose, schedule, sub_scene
from lexsumo.sumo.egolink import EgoFault, EgoLink, RouteExtender, make_planner, vehicle_explicit
from lexsumo.sumo.footprints import footprints_overlap
from lexsumo.sumo.gui import GuiView
from lexsumo.sumo.lanechoice import SpeedGain
from lexsumo.sumo.network import NetworkGeometry, load_network
from lexsumo.sumo.observe_process import RemoteObserver
from lexsumo.sumo.observer import Observer, make_record, observe_step
from lexsumo.sumo.pedestrians import Jaywalker
from lexsumo.sumo.perceive import Perception
from lexsumo.sumo.route import RoutePath, sight_radius, turn_a_lat
from lexsumo.sumo.signals import stop_lines

__all__ = ["EgoController", "EgoFault", "make_planner"]

ARRIVE_MARGIN = 1.0  # m beyond the front bumper reaching the route's end
EVAL_DT = 0.1  # s, longest sample interval of the scored motion over a long SUMO step


class EgoController:
    """Takes over (or observes) vehicle ``ego_id`` in a running SUMO.

    Args:
        ego_id: SUMO vehicle id.
        planner: a ``lexsumo.driving.planner.Planner``, a ``PlannerConfig``, a ``[planner]`` dict
            or None (defaults; a config is rebuilt at takeover with the ego's vType
            ``VehicleParams`` unless it sets ``vehicle``). With ``method="sumo"`` only
            its rules are used.
        sumo_module: the ``libsumo`` or ``traci`` module driving the simulation.
        network: the ``.net.xml`` (default: SUMO's ``net-file`` option).
        radius: m, perception radius for lanes and agents, at least (route.sight_radius).
        method: None (plan with the planner) or ``"sumo"`` (observe SUMO's driver).
        takeover_time: s, take over at the first step at or after this time with the ego
            present; None: as soon as it is present (on insertion).
        start_lat: m, lateral offset (+ left) added to the pose at takeover.
        init_speed: m/s, continuous speed at takeover (default: SUMO's speed).
        extend_route: append the straightest successor edge whenever less than
            ``EXTEND_AHEAD`` m of route remain (for demand vehicles with short routes).
        jaywalkers: ``JaywalkerSpec``s (scenario schema) scripted by this controller.
        replan_every: plan every k SUMO steps (SUMO step <= ``planner.dt``) or every k
            sub-steps (longer SUMO steps); None: see the module doc's schedule.
        vclass: SUMO vehicle class for the route's lanes; None: the ego's vType's.
        respect_signals: a red light ahead becomes a standing obstacle at its stop line.
        gui_delay_ms: sumo-gui only: ms of wall time per SUMO step (``gui.setDelay`` where
            the module has it, else the controller sleeps; None: sumo-gui's own delay).
        observe_process: with ``method="sumo"`` and lexsumo's Planner: perception and
            rules in a second process (:mod:`lexsumo.sumo.observe_process`).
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
        vclass: str | None = None,
        respect_signals: bool = True,
        gui_delay_ms: float | None = None,
        observe_process: bool = False,
    ) -> None:
        if sumo_module is None:
            import libsumo as sumo_module
        if replan_every is not None and replan_every < 1:
            raise ValueError(f"replan_every: expected an integer >= 1, got {replan_every}")
        self.sumo = sumo_module
        self.ego_id = ego_id
        self._planner_spec = planner
        self.planner = make_planner(planner)
        self._vtype_planner = (not isinstance(planner, PlannerLike)
                               and not vehicle_explicit(planner))
        self.params = VehicleParams.from_dict(self.planner.config.vehicle)
        self.rule_names = tuple(self.planner.rule_names)
        self.recovery = StandstillRecovery(self.rule_names)
        self.method = method
        self.observe = method == SUMO_METHOD
        self.radius = float(radius)
        self.takeover_time, self.start_lat = takeover_time, float(start_lat)
        self.init_speed, self.extend_route = init_speed, extend_route
        self.respect_signals = respect_signals
        if network is None:
            from lexsumo.sumo.session import resolve_option_path

            network = resolve_option_path(sumo_module, "net-file")
            if network is None:
                raise ValueError("network: not given and SUMO's net-file option is unknown")
        self.network = str(network)  # the .net.xml's path (the observe worker loads it)
        self.net: NetworkGeometry = load_network(network)
        self.jaywalkers = [Jaywalker(j, self.net, i) for i, j in enumerate(jaywalkers)]
        self.dt = float(sumo_module.simulation.getDeltaT())
        self.plan_dt = float(self.planner.config.dt)
        self.substeps, self.replan_every = schedule(self.dt, self.plan_dt, replan_every,
                                                   warn=not self.observe)
        h = self.dt / self.substeps
        self._eval_n = 1 if self.substeps == 1 else max(1, math.ceil(h / EVAL_DT - 1e-9))
        self.link = EgoLink(sumo_module, self.net, ego_id, vclass)
        self.active = False
        self.finished = False
        self.end_reason: str | None = None
        self.takeover_at: float | None = None
        self.compile_s = 0.0
        self.state: EgoState | None = None
        self.route: RoutePath | None = None
        self.perception: Perception | None = None
        self._plan: Any = None
        self._plan_t = 0.0
        self._n = 0
        self._observer = Observer(self.planner, self.params)
        self._extender = RouteExtender(sumo_module, self.net, ego_id, vclass or "")
        self._since_plan = 0
        self.gui = GuiView(sumo_module, ego_id, gui_delay_ms)
        self.remote = RemoteObserver.start(self) if observe_process and self.observe else None

    vclass = property(lambda self: self.link.vclass, doc="the ego's SUMO vehicle class")
    length = property(lambda self: self.link.length, doc="m, the ego's length (vType)")
    width = property(lambda self: self.link.width, doc="m, the ego's width (vType)")

    # ---------------------------------------------------------------- takeover
    def _takeover(self, t: float) -> None:
        st, idx = self.link.attach()
        if self._vtype_planner:
            assert self.link.vtype is not None
            base = VehicleParams.from_dict(self.planner.config.vehicle)
            self.planner = make_planner(self._planner_spec, self.link.vtype.vehicle_params(base))
            self.params = self.planner.config.vehicle
            self._observer = Observer(self.planner, self.params)
        self._extender.vclass = self.vclass
        if self.start_lat:
            st = EgoState(st.x - self.start_lat * math.sin(st.yaw),
                          st.y + self.start_lat * math.cos(st.yaw), st.yaw, st.v)
        if self.init_speed is not None:
            st = st._replace(v=float(self.init_speed))
        self.state = st
        self.route = self.link.route_from(idx)
        self.route.project(np.array([st.x, st.y]), window=1e9)
        cfg = getattr(self.planner, "config", None)
        self.radius = sight_radius(self.radius, self.route, self.length, self.params.v_max)
        self.perception = Perception(self.sumo, self.net, self.ego_id, self.route, self.radius,
                                     self.vclass, (self.length, self.width),
                                     float(getattr(cfg, "horizon", 1.5)), turn_a_lat(cfg))
        self.perception.stop_walls = "traffic_light" not in self.rule_names  # paper: walls
        self.perception.areas = any(r.get("name") == "drivable_area" and r.get("areas")
                                    for r in getattr(cfg, "rule_specs", ()))
        if not self.observe and "route_lane" in self.rule_names:  # speed-gain lane choice
            self.perception.lane_choice = SpeedGain(self.net)
        self.perception.subscribe()
        if self.remote is None:
            self._compile(t)
        else:
            self.remote.takeover(t)  # the worker perceives and compiles: compile_s
        if not self.observe:
            self.link.take_control()
        self.gui.takeover()
        self._maybe_extend()
        self.active = True
        self.takeover_at = t

    def _compile(self, t: float) -> None:
        """Plan once on the takeover Scene (discarded, the planner reset) and score one
        executed step, so that JIT compilation is out of ``plan_ms``: ``compile_s``."""
        assert self.state is not None and self.perception is not None
        t0 = time.perf_counter()
        per = self.perception.perceive(self.state, t, self._walls(self.state))
        if not self.observe:
            self.planner.plan(per.scene)
            self.planner.reset()
        k = 1 if self.observe else self.substeps * self._eval_n
        motion = np.zeros((k + 1, 4))
        motion[:, 3] = self.state.v
        self.planner.evaluate_motion(per.scene, motion, self.dt / k)
        if self.observe and hasattr(self.planner, "evaluate_motions"):  # the batched call
            self.planner.evaluate_motions([per.scene], motion[None], [self.dt])
        self.compile_s = time.perf_counter() - t0

    def _walls(self, st: EgoState) -> list[dict]:
        if not self.respect_signals or self.observe or self.route is None:
            return []
        return stop_lines(self.sumo, self.ego_id, self.route, st, self.length, self.radius)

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
        if self.remote is not None:
            self.remote.route_changed()

    # -------------------------------------------------------------------- step
    def step(self) -> StepRecord | None:
        """Advance the controller by one SUMO step: the record of the step executed
        (control) or completed (observe) at this SUMO time, or None (not taken over
        yet, first observed step, finished)."""
        if self.finished:
            return None
        self.link.pending_move = False  # the step just taken applied it
        self.gui.pace()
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
            if not self.observe:
                return self._control_step(t)
            return observe_step(self, t) if self.remote is None else self.remote.step(t)
        except EgoFault:
            raise
        except Exception as exc:
            fault = self.link.lost(exc)
            if fault is not None:
                raise fault from exc
            raise

    def _update_jaywalkers(self, t: float, ego: EgoState | None) -> None:
        xy = None if ego is None or not self.jaywalkers else np.array([ego.x, ego.y])
        for j in self.jaywalkers:  # the ego's position built only when there are any
            j.update(self.sumo, t, self.dt, xy)

    def _record(self, *args: Any, **kw: Any) -> StepRecord:
        return make_record(self.rule_names, *args, size=(self.length, self.width), **kw)

    def _control_step(self, t: float) -> StepRecord:
        assert self.state is not None and self.perception is not None and self.route is not None
        st = self.state
        sumo_coll = self.link.collided()
        t0 = time.perf_counter()
        per = self.perception.perceive(st, t, self._walls(st))
        own_coll = footprints_overlap(st, self.length, self.width, per.agents)
        t1 = time.perf_counter()
        # plans see the standstill recovery's slack; the record scores the plain Scene
        scene = self.recovery.apply(per.scene)
        ex = self._execute(st, scene, t, force=False)
        t2 = time.perf_counter()
        viol = self.planner.evaluate_motion(per.scene, ex["motion"], ex["sample_dt"])
        t3 = time.perf_counter()
        # (not while recovering: the plan's rank is on the widened rule, viol's on the plain)
        if (self.substeps == 1 and not ex["planned"] and scene is per.scene
                and self._surprised(viol)):
            # event-triggered re-plan: executing the stored plan would now violate a rule
            # it was planned to satisfy (e.g. a leader braked): plan again at once
            ex = self._execute(st, scene, t, force=True)
            t2 = time.perf_counter()
            viol = self.planner.evaluate_motion(per.scene, ex["motion"], ex["sample_dt"])
            t3 = time.perf_counter()
        self._since_plan = ex["since"]
        self.recovery.update(t, st.v, ex["plan"].rank,
                             viol.get("lane_centering", 0.0) <= RANK_TOL)
        new_st = ex["state"]
        self.link.command(new_st, ex["accel_cmd"])
        s_new, lat_new = self.route.project(np.array([new_st.x, new_st.y]))
        self.link.check_on_route(lat_new, t + self.dt)
        if self.route.length - s_new <= 0.5 * self.length + ARRIVE_MARGIN:
            self.finished, self.end_reason = True, "arrived"
        else:
            self._maybe_extend()
        self._update_jaywalkers(t, new_st)
        t4 = time.perf_counter()
        self.state = new_st
        self._n += 1
        plan, u0 = ex["plan"], ex["u0"]
        timing = StepTiming(perceive_ms=(t1 - t0) * 1e3, eval_ms=(t3 - t2) * 1e3,
                            actuate_ms=((t2 - t1) - ex["plan_ms"] * 1e-3 + (t4 - t3)) * 1e3)
        return self._record(t, st, u0[0], u0[1], plan.rank, per, sumo_coll or own_coll,
                            sumo_coll, viol, plan_ms=ex["plan_ms"], fallback=ex["fallback"],
                            planned=ex["planned"], timing=timing,
                            center_slack=float(np.asarray(scene.center_slack)))

    def _replan(self, scene: Scene, t: float) -> float:
        """Plan from ``scene`` at ``t`` s; the plan's solve time ms."""
        self._plan, self._plan_t = self.planner.plan(scene), t
        return float(self._plan.plan_ms)

    def _input(self, t: float) -> np.ndarray:
        """The stored plan's input ``(accel m/s², steer rad)`` for time ``t`` s."""
        u = np.asarray(self._plan.u, dtype=float).reshape(-1, 2)
        return u[min(int((t - self._plan_t + 1e-9) // self.plan_dt), len(u) - 1)]

    def _execute(self, st: EgoState, scene: Scene, t: float, force: bool) -> dict[str, Any]:
        """Integrate the plan's inputs over one SUMO step from ``st`` (planning at the
        sub-steps due; ``force``: at ``t`` in any case): the new state, the motion
        ``(substeps * eval_n + 1, 4)`` in the frame of ``st`` sampled every
        ``sample_dt`` s, the first input ``u0``, the plan in effect at ``t``, plan ms."""
        n, m = self.substeps, self._eval_n
        h = self.dt / n
        x = np.array([st.x, st.y, st.yaw, st.v])
        rows = [np.array([0.0, 0.0, 0.0, st.v])]
        since, plan_ms, planned, fallback = self._since_plan, 0.0, False, False
        first_plan, u0, a_sum = None, None, 0.0
        for k in range(n):
            if force or self._plan is None or since >= self.replan_every:
                cur = EgoState(*map(float, x))
                sub = scene if k == 0 else sub_scene(self.perception, scene, st, cur, k * h)
                plan_ms += self._replan(sub, t + k * h)
                self.gui.show_plan(self._plan, cur)
                planned, since, force = True, 0, False
                fallback = fallback or bool(self._plan.fallback)
            u = self._input(t + k * h)
            if k == 0:
                first_plan, u0 = self._plan, u
            for _ in range(m):
                x = step_np(x, float(u[0]), float(u[1]), h / m, self.params)
                rows.append(np.array([*local_pose(st, *x[:3]), x[3]]))
            a_sum += float(u[0])
            since += 1
        new_st = EgoState(*map(float, x))
        if not planned:
            fallback = bool(first_plan.fallback)
        return {"state": new_st, "motion": np.array(rows), "sample_dt": h / m, "u0": u0,
                "plan": first_plan, "plan_ms": plan_ms, "planned": planned,
                "fallback": fallback, "since": since,
                "accel_cmd": float(u0[0]) if n == 1 else a_sum / n}

    def _surprised(self, viol: dict[str, float]) -> bool:
        """The executed step violates a rule ranked above the stored plan's rank."""
        return int(self.planner.rank(viol)) < int(self._plan.rank)

    def close(self, flush: bool = True) -> None:
        """Drop the subscriptions, stop the observe worker; ``flush``: one more SUMO step if
        a commanded pose is pending (call before closing libsumo: libsumo 1.28 keeps it
        across ``close``, and the next simulation in the process segfaults)."""
        self._observer.batch.flush()  # the observed steps' rules (sumo method)
        if self.remote is not None:
            self.remote.close()
        self.link.release(self.radius, self.active, flush)
        self.finished = True
