"""EgoController: lexsumo drives one vehicle inside any libsumo/traci loop.

Usage (the user's own loop; works with ``import traci as sumo_module`` too)::

    import libsumo
    from lexsumo.sumo.controller import EgoController

    libsumo.start(["sumo", "-c", "my.sumocfg"])
    ctrl = EgoController("ego", {"method": "time-scale"}, sumo_module=libsumo)
    while libsumo.simulation.getMinExpectedNumber() > 0 and not ctrl.finished:
        libsumo.simulationStep()
        row = ctrl.step()          # None until the ego is taken over
    libsumo.close()

``step()`` must be called once after every ``simulationStep()``. At time ``t`` it
perceives the SUMO state (Scene in the ego's local frame), plans, integrates the
first input over one SUMO step with lexsumo's bicycle model and commands the pose
for ``t + dt`` with ``vehicle.moveToXY`` (applied by SUMO during the next step),
plus the speed so that followers react. The ego's continuous state is lexsumo's;
SUMO's read-back (which SUMO recomputes from the jump and clips) is never used.

``method="sumo"`` observes instead: SUMO's driver drives and the same rules are
evaluated on the motion reconstructed from successive SUMO poses.

Faults raise :class:`EgoFault` with ``reason`` in ``{"ego_removed", "teleported",
"off_route"}``; arrival at the route's end sets ``finished`` and ``end_reason =
"arrived"``.
"""

from __future__ import annotations

import contextlib
import math
import time
from typing import Any

import numpy as np

from lexsumo.driving.scene import EgoState, world_to_local
from lexsumo.sumo.kinematics import (  # noqa: F401 - re-exported (public names of this module)
    _vehicle_params,
    bicycle_step,
    make_integrator,
)
from lexsumo.sumo.network import NetworkGeometry, RoutePath, load_network
from lexsumo.sumo.pedestrians import Jaywalker
from lexsumo.sumo.perceive import Perception, angle_from_yaw, footprints_overlap, yaw_from_angle
from lexsumo.sumo.routekeep import (  # noqa: F401 - re-exported (public names of this module)
    EXTEND_AHEAD,
    MAX_ROUTE_TURN,
    RouteExtender,
)

KEEP_ROUTE = 3  # moveToXY: bit0 stay on the route (never replace it), bit1 exact pose / off-road
ARRIVE_MARGIN = 1.0  # m beyond the front bumper reaching the route's end
OFF_ROUTE_LAT = 30.0  # m from the route centreline: the ego has left its route (a fault)
COMFORT_DECEL = 3.0  # m/s², a yellow light is a stop line only if stopping needs less
STOP_WALL_LENGTH = 1.0  # m, the virtual obstacle standing for a red light's stop line
STOP_WALL_WIDTH = 3.0  # m


class EgoFault(RuntimeError):
    """The ego was lost (removed, teleported) or SUMO failed; ``reason`` says which."""

    def __init__(self, reason: str, message: str) -> None:
        super().__init__(message)
        self.reason = reason


def make_planner(planner: Any) -> Any:
    """A Planner from a Planner, a PlannerConfig, a ``[planner]`` dict or None."""
    if hasattr(planner, "plan") and hasattr(planner, "evaluate_motion"):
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
        planner: Any = None,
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
        self.params = _vehicle_params(self.planner)
        self.rule_names = tuple(self.planner.rule_names)
        self.method = method
        self.observe = method == "sumo"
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
        if replan_every is None:
            replan_every = max(1, int(round(self.planner.config.dt / self.dt)))
        self.replan_every = int(replan_every)
        self.integrate = make_integrator(self.params, self.dt)
        self.active = False
        self.finished = False
        self.end_reason: str | None = None
        self.takeover_at: float | None = None
        self.state: EgoState | None = None
        self.length = self.width = 0.0
        self.route: RoutePath | None = None
        self.perception: Perception | None = None
        self._plan: Any = None
        self._plan_t = 0.0
        self._n = 0
        self._prev: Any = None  # sumo method: (t, state, perceived, collision)
        self._present = False
        self._pending_move = False
        self._extender = RouteExtender(sumo_module, self.net, ego_id, vclass)
        self._since_plan = 0

    # ---------------------------------------------------------------- takeover
    def _ego_present(self) -> bool:
        if self._present:
            return True
        self._present = self.ego_id in self.sumo.vehicle.getIDList()
        return self._present

    def _sumo_pose(self) -> tuple[EgoState, str, int]:
        tc = self.sumo.constants
        r = self.sumo.vehicle.getSubscriptionResults(self.ego_id)
        if not r:
            raise KeyError(self.ego_id)
        fx, fy = r[tc.VAR_POSITION][:2]
        yaw = yaw_from_angle(r[tc.VAR_ANGLE])
        x = fx - 0.5 * self.length * math.cos(yaw)
        y = fy - 0.5 * self.length * math.sin(yaw)
        return EgoState(x, y, yaw, float(r[tc.VAR_SPEED])), r[tc.VAR_ROAD_ID], r[tc.VAR_ROUTE_INDEX]

    def _takeover(self, t: float) -> None:
        v, tc = self.sumo.vehicle, self.sumo.constants
        v.subscribe(self.ego_id, [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_ROAD_ID,
                                  tc.VAR_ROUTE_INDEX])
        self.length, self.width = float(v.getLength(self.ego_id)), float(v.getWidth(self.ego_id))
        st, _, idx = self._sumo_pose()
        if self.start_lat:
            st = EgoState(st.x - self.start_lat * math.sin(st.yaw),
                          st.y + self.start_lat * math.cos(st.yaw), st.yaw, st.v)
        if self.init_speed is not None:
            st = st._replace(v=float(self.init_speed))
        self.state = st
        edges = list(v.getRoute(self.ego_id))[max(idx, 0):]
        lane_k = 0
        try:
            lane_id = v.getLaneID(self.ego_id)
            if lane_id and not lane_id.startswith(":"):
                lanes = self.net.edge_lanes[edges[0]]
                usable = [i for i in lanes if self.vclass in self.net.lanes[i].allowed]
                lane_k = usable.index(self.net.lane_index[lane_id])
        except (ValueError, KeyError, IndexError):
            lane_k = 0
        self.route = RoutePath(self.net, edges, lane_k, self.vclass)
        self.route.project(np.array([st.x, st.y]), window=1e9)
        self.perception = Perception(self.sumo, self.net, self.ego_id, self.route, self.radius,
                                     self.vclass)
        self.perception.subscribe()
        if not self.observe:
            v.setSpeedMode(self.ego_id, 0)  # no safe-speed / right-of-way clipping
            v.setLaneChangeMode(self.ego_id, 0)  # SUMO must not change lanes under us
            with contextlib.suppress(Exception):  # colour is cosmetic
                v.setColor(self.ego_id, (255, 0, 255, 255))
        self._maybe_extend()
        self.active = True
        self.takeover_at = t

    def _maybe_extend(self) -> None:
        """Keep at least EXTEND_AHEAD m of route ahead (``extend_route``): see
        :meth:`lexsumo.sumo.routekeep.RouteExtender.extend`."""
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
    def step(self) -> dict | None:
        """Advance the controller by one SUMO step; returns the step record or None."""
        if self.finished:
            return None
        self._pending_move = False  # the step just taken applied it
        sim = self.sumo.simulation
        t = float(sim.getTime())
        if not self.active:
            if self._ego_present() and (self.takeover_time is None
                                        or t >= self.takeover_time - 1e-9):
                self._takeover(t)
            else:
                self._update_jaywalkers(t, None)
                return None
        self._check_faults()
        try:
            return self._observe_step(t) if self.observe else self._control_step(t)
        except EgoFault:
            raise
        except Exception as exc:
            if self.ego_id not in self.sumo.vehicle.getIDList():
                raise EgoFault("ego_removed", f"ego {self.ego_id!r} left the simulation "
                               f"({exc})") from exc
            raise

    def _check_faults(self) -> None:
        sim = self.sumo.simulation
        if self.ego_id in sim.getStartingTeleportIDList():
            raise EgoFault("teleported", f"ego {self.ego_id!r} was teleported by SUMO")
        try:
            present = bool(self.sumo.vehicle.getSubscriptionResults(self.ego_id))
        except Exception:  # noqa: BLE001 - libsumo raises for an unknown (removed) id
            present = False
        if not present:
            if self.observe and self.ego_id in sim.getArrivedIDList():
                return
            raise EgoFault("ego_removed", f"ego {self.ego_id!r} left the simulation")

    def _sumo_collision(self) -> bool:
        for c in self.sumo.simulation.getCollisions():
            if self.ego_id in (c.collider, c.victim):
                return True
        return False

    def _update_jaywalkers(self, t: float, ego_xy: np.ndarray | None) -> None:
        for j in self.jaywalkers:
            j.update(self.sumo, t, self.dt, ego_xy)

    def _control_step(self, t: float) -> dict:
        assert self.state is not None and self.perception is not None and self.route is not None
        st = self.state
        sumo_coll = self._sumo_collision()
        t0 = time.perf_counter()
        per = self.perception.perceive(st, t, self._stop_lines(st))
        own_coll = footprints_overlap(st, self.length, self.width, per.agents)
        t1 = time.perf_counter()
        planned, plan_ms = False, 0.0
        if self._plan is None or self._since_plan >= self.replan_every:
            plan_ms, planned = self._replan(per.scene, t, t1), True
        u0, new_st, viol, t2, t3, t4 = self._execute(st, per.scene, t)
        if not planned and self._surprised(viol):
            # event-triggered re-plan: executing the stored plan would now violate a rule
            # it was planned to satisfy (e.g. a leader braked): plan again at once
            plan_ms, planned = self._replan(per.scene, t, t1), True
            u0, new_st, viol, t2, t3, t4 = self._execute(st, per.scene, t)
        self._since_plan = 1 if planned else self._since_plan + 1
        plan = self._plan
        self._actuate(new_st, float(u0[0]))
        s_new, lat_new = self.route.project(np.array([new_st.x, new_st.y]))
        if abs(lat_new) > OFF_ROUTE_LAT:
            raise EgoFault("off_route", f"ego {self.ego_id!r} is {abs(lat_new):.0f} m off its "
                           f"route at t={t + self.dt:g} s")
        if self.route.length - s_new <= 0.5 * self.length + ARRIVE_MARGIN:
            self.finished, self.end_reason = True, "arrived"
        else:
            self._maybe_extend()
        self._update_jaywalkers(t, np.array([new_st.x, new_st.y]))
        t5 = time.perf_counter()
        self.state = new_st
        self._n += 1
        row = {
            "time": t, "x": st.x, "y": st.y, "heading": st.yaw, "speed": st.v,
            "accel": float(u0[0]), "steer": float(u0[1]), "rank": int(plan.rank),
            "plan_ms": plan_ms, "n_agents": int(per.n_agents),
            "collision": bool(sumo_coll or own_coll),
        }
        for name in self.rule_names:
            row[name] = float(viol[name])
        row["fallback"] = bool(getattr(plan, "fallback", False))
        row["sumo_collision"] = bool(sumo_coll)
        row["route_s"] = float(per.route_s)
        row["lat"] = float(per.route_lat)
        row["_perceive_ms"] = (t1 - t0) * 1e3
        row["_actuate_ms"] = ((t3 - t2) + (t5 - t4)) * 1e3
        row["_eval_ms"] = (t4 - t3) * 1e3
        row["_planned"] = planned
        return row

    def _replan(self, scene: Any, t: float, t_start: float) -> float:
        self._plan = self.planner.plan(scene)
        self._plan_t = t
        return float(getattr(self._plan, "plan_ms", (time.perf_counter() - t_start) * 1e3))

    def _execute(self, st: EgoState, scene: Any, t: float) -> tuple:
        """Input of the stored plan for time t, the state after one SUMO step and the
        violations of that executed step (plus timestamps for the time split)."""
        u = np.asarray(self._plan.u, dtype=float).reshape(-1, 2)
        p_dt = float(getattr(getattr(self.planner, "config", None), "dt", self.dt) or self.dt)
        u0 = u[min(int((t - self._plan_t + 1e-9) // p_dt), len(u) - 1)]
        t2 = time.perf_counter()
        new = self.integrate(np.array([st.x, st.y, st.yaw, st.v]), u0)
        new_st = EgoState(float(new[0]), float(new[1]), float(new[2]), float(new[3]))
        loc = world_to_local(st, np.array([[new_st.x, new_st.y]]))[0]
        motion = np.array([[0.0, 0.0, 0.0, st.v],
                           [loc[0], loc[1], math.remainder(new_st.yaw - st.yaw, 2 * math.pi),
                            new_st.v]])
        t3 = time.perf_counter()
        viol = self.planner.evaluate_motion(scene, motion, self.dt)
        return u0, new_st, viol, t2, t3, time.perf_counter()

    def _surprised(self, viol: dict) -> bool:
        """The executed step violates a rule ranked above the stored plan's rank."""
        rank = getattr(self.planner, "rank", None)
        return callable(rank) and int(rank(viol)) < int(self._plan.rank)

    def _stop_lines(self, st: EgoState) -> list[dict]:
        """A virtual wall at the next traffic light's stop line while it shows red (or
        yellow when stopping comfortably is still possible): the Scene has no signals,
        so the planner sees the stop line as a standing obstacle across the lane."""
        if not self.respect_signals:
            return []
        try:
            tls = self.sumo.vehicle.getNextTLS(self.ego_id)
        except Exception:  # noqa: BLE001 - off-road: no link ahead
            return []
        out = []
        for _tid, _link, dist, state in tls[:1]:
            if dist > self.radius or dist < 0:
                continue
            s = state.lower() if isinstance(state, str) else ""
            red = s in ("r", "u")
            yellow = s == "y" and dist > st.v * st.v / (2 * COMFORT_DECEL)
            if not (red or yellow):
                continue
            assert self.route is not None
            s_stop = self.route._last_s + 0.5 * self.length + dist + 0.5 * STOP_WALL_LENGTH
            p0, p1 = self.route.point(s_stop - 0.5), self.route.point(s_stop + 0.5)
            out.append({"xy": self.route.point(s_stop),
                        "heading": math.atan2(p1[1] - p0[1], p1[0] - p0[0]),
                        "length": STOP_WALL_LENGTH, "width": STOP_WALL_WIDTH})
        return out

    def _actuate(self, st: EgoState, accel: float) -> None:
        """Command the pose ``st`` (centre) for the next step: front bumper + SUMO angle."""
        v = self.sumo.vehicle
        fx = st.x + 0.5 * self.length * math.cos(st.yaw)
        fy = st.y + 0.5 * self.length * math.sin(st.yaw)
        v.moveToXY(self.ego_id, "", -1, fx, fy, angle_from_yaw(st.yaw), KEEP_ROUTE)
        self._pending_move = True
        v.setSpeed(self.ego_id, st.v)
        v.setPreviousSpeed(self.ego_id, st.v, accel)  # followers see lexsumo's speed

    def _observe_step(self, t: float) -> dict | None:
        assert self.perception is not None and self.route is not None
        try:
            gone = not self.sumo.vehicle.getSubscriptionResults(self.ego_id)
        except Exception:  # noqa: BLE001 - arrived: unknown id
            gone = True
        row = None
        if gone:
            st = None
        else:
            st, _, _ = self._sumo_pose()
        if self._prev is not None and st is not None:
            pt, pst, pper, pcoll = self._prev
            loc = world_to_local(pst, np.array([[st.x, st.y]]))[0]
            dyaw = math.remainder(st.yaw - pst.yaw, 2 * math.pi)
            motion = np.array([[0.0, 0.0, 0.0, pst.v], [loc[0], loc[1], dyaw, st.v]])
            dt = max(t - pt, 1e-9)
            viol = self.planner.evaluate_motion(pper.scene, motion, dt)
            row = {
                "time": pt, "x": pst.x, "y": pst.y, "heading": pst.yaw, "speed": pst.v,
                "accel": (st.v - pst.v) / dt, "steer": self._steer_estimate(pst.v, dyaw / dt),
                "rank": self._rank(viol), "plan_ms": 0.0, "n_agents": int(pper.n_agents),
                "collision": bool(pcoll),
            }
            for name in self.rule_names:
                row[name] = float(viol[name])
            row["fallback"] = False
            row["sumo_collision"] = bool(pcoll)
            row["route_s"] = float(pper.route_s)
            row["lat"] = float(pper.route_lat)
            row["_perceive_ms"] = self._prev_perceive_ms
            row["_actuate_ms"] = 0.0
            row["_eval_ms"] = 0.0
        if st is None:
            self.finished, self.end_reason = True, "arrived"
            return row
        coll = self._sumo_collision()
        t0 = time.perf_counter()
        per = self.perception.perceive(st, t)
        coll = coll or footprints_overlap(st, self.length, self.width, per.agents)
        self._prev_perceive_ms = (time.perf_counter() - t0) * 1e3
        self._prev = (t, st, per, coll)
        self.state = st
        self._update_jaywalkers(t, np.array([st.x, st.y]))
        self._maybe_extend()
        return row

    def _rank(self, viol: dict) -> int:
        """Rank of the executed step's violations (-1 if the planner cannot rank)."""
        f = getattr(self.planner, "rank", None)
        return int(f(viol)) if callable(f) else -1

    def _steer_estimate(self, v: float, yaw_rate: float) -> float:
        """Steering angle rad that the bicycle model needs for this yaw rate at speed v."""
        if v < 0.1:
            return 0.0
        p = self.params
        sb = float(np.clip(yaw_rate * p.l_r / v, -0.99, 0.99))
        return math.atan(math.tan(math.asin(sb)) * (p.l_f + p.l_r) / p.l_r)

    def close(self, flush: bool = True) -> None:
        """Drop this controller's subscriptions and, with ``flush``, run one more SUMO step
        if a commanded pose is still pending. Call it before closing libsumo: libsumo
        1.28 keeps a pending ``moveToXY`` across ``close`` and the next simulation in the
        process then crashes (segfault) once another vehicle exists."""
        tc, v = self.sumo.constants, self.sumo.vehicle
        if self.active:
            for domain in (tc.CMD_GET_VEHICLE_VARIABLE, tc.CMD_GET_PERSON_VARIABLE):
                with contextlib.suppress(Exception):
                    v.unsubscribeContext(self.ego_id, domain, self.radius)
            with contextlib.suppress(Exception):
                v.unsubscribe(self.ego_id)
        if flush and self._pending_move:
            with contextlib.suppress(Exception):
                self.sumo.simulationStep()
        self._pending_move = False
        self.finished = True
