"""The link to the ego vehicle in SUMO: takeover, commands, faults, route extension.

:class:`EgoLink` takes the ego over (subscriptions, speed / lane-change modes off),
reads its pose, commands the next one (``moveToXY`` + speed) and detects faults
(:class:`EgoFault`: ``ego_removed``, ``teleported``, ``off_route``).
:class:`RouteExtender` keeps at least ``EXTEND_AHEAD`` m of route ahead of the ego
(``EgoController(extend_route=True)``), by SUMO's router or, failing that, the
straightest permitted successor edges. Pose conventions: :mod:`lexsumo.sumo.convert`.
"""

from __future__ import annotations

import contextlib
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from lexsumo.driving.dynamics import VehicleParams
from lexsumo.driving.interface import PlannerLike
from lexsumo.driving.scene import EgoState
from lexsumo.sumo.convert import ego_from_sumo, sumo_from_ego
from lexsumo.sumo.network import NetworkGeometry
from lexsumo.sumo.route import RoutePath

KEEP_ROUTE = 3  # moveToXY: bit0 stay on the route (never replace it), bit1 exact pose / off-road
OFF_ROUTE_LAT = 30.0  # m from the route centreline: the ego has left its route (a fault)
EXTEND_AHEAD = 150.0  # m of route kept ahead of the ego when extend_route is on
MAX_ROUTE_TURN = 1.2  # rad: sharper turns (and U-turns) are not taken by route extensions;
# OSM junction turns are tighter than the bicycle's ~5 m turning radius and the Scene
# has no junction area, so the min-rank decision there is to stop (see docs/SUMO.md)


#: SUMO vehicle classes lexsumo can plan for (road vehicles on the bicycle model)
PLANNABLE = ("passenger", "private", "taxi", "hov", "bus", "coach", "delivery", "truck",
             "trailer", "emergency", "authority", "army", "vip", "motorcycle", "moped",
             "evehicle", "custom1", "custom2")
WHEELBASE_SHARE = 0.6  # wheelbase / length: lexsumo's default car (2.7 m of 4.5 m)


def ego_vars(tc: Any) -> list[int]:
    """The ego's subscription's variables (``tc``: the module's constants)."""
    return [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_ROAD_ID, tc.VAR_ROUTE_INDEX]


@dataclass(frozen=True)
class VType:
    """The ego's SUMO vType, read at takeover: class, size m, accel / decel m/s², m/s, kg."""

    type_id: str
    vclass: str
    length: float
    width: float
    accel: float
    decel: float
    emergency_decel: float
    max_speed: float
    min_gap: float
    mass: float

    @classmethod
    def read(cls, sumo: Any, ego_id: str) -> VType:
        """The vType of vehicle ``ego_id`` (libsumo / traci getters)."""
        v = sumo.vehicle
        mass = 1500.0
        with contextlib.suppress(Exception):  # getMass: SUMO >= 1.13
            mass = float(v.getMass(ego_id))
        return cls(str(v.getTypeID(ego_id)), str(v.getVehicleClass(ego_id)),
                   float(v.getLength(ego_id)), float(v.getWidth(ego_id)),
                   float(v.getAccel(ego_id)), float(v.getDecel(ego_id)),
                   float(v.getEmergencyDecel(ego_id)), float(v.getMaxSpeed(ego_id)),
                   float(v.getMinGap(ego_id)), mass)

    def check_plannable(self, ego_id: str) -> None:
        """One-line ValueError for a class lexsumo cannot drive (bicycle, tram, rail ...)."""
        if self.vclass not in PLANNABLE:
            raise ValueError(f"ego {ego_id!r} is a {self.vclass!r} (vType {self.type_id!r}): "
                             f"lexsumo plans road vehicles: {', '.join(PLANNABLE)}")

    def vehicle_params(self, base: VehicleParams | None = None) -> VehicleParams:
        """``VehicleParams`` of this vType: footprint ``length x width``, axles at
        ``WHEELBASE_SHARE / 2`` of the length each side of the centre, ``a_max = accel``,
        ``a_min = -min(emergencyDecel, max(decel, -base.a_min))`` (the strongest braking
        lies between SUMO's comfortable and emergency decelerations), ``v_max = maxSpeed``,
        mass; ``delta_max`` from ``base`` (default ``VehicleParams()``)."""
        base = base or VehicleParams()
        half = 0.5 * WHEELBASE_SHARE * self.length
        brake = min(max(self.emergency_decel, self.decel), max(self.decel, -base.a_min))
        return VehicleParams(l_f=half, l_r=half, length=self.length, width=self.width,
                             mass=self.mass if self.mass > 0 else base.mass,
                             a_min=-brake, a_max=self.accel if self.accel > 0 else base.a_max,
                             delta_max=base.delta_max,
                             v_max=self.max_speed if self.max_speed > 0 else base.v_max)


def make_planner(planner: Any, vehicle: VehicleParams | None = None) -> PlannerLike:
    """A planner from a ``PlannerLike`` (returned as is), a ``PlannerConfig``, a
    ``[planner]`` dict or None (defaults); ``vehicle`` replaces the config's vehicle."""
    if isinstance(planner, PlannerLike):
        return planner
    from lexsumo.driving.planner import Planner, PlannerConfig

    if planner is None:
        planner = {}
    if isinstance(planner, dict):
        planner = PlannerConfig.from_dict(planner)
    if vehicle is not None:
        planner = planner.replace(vehicle=vehicle)
    return Planner(planner)


def vehicle_explicit(planner: Any) -> bool:
    """The user set the planner's vehicle (a dict with ``vehicle``, a ``PlannerConfig``
    whose ``vehicle_explicit`` field says so or, without that field, whose vehicle is
    not the default)."""
    if planner is None:
        return False
    if isinstance(planner, dict):
        return "vehicle" in planner
    flag = getattr(planner, "vehicle_explicit", None)
    return bool(flag) if flag is not None else planner.vehicle != VehicleParams()


class EgoFault(RuntimeError):
    """The ego was lost (removed, teleported) or SUMO failed; ``reason`` says which."""

    def __init__(self, reason: str, message: str) -> None:
        super().__init__(message)
        self.reason = reason


class EgoLink:
    """SUMO-side handle of vehicle ``ego_id``: every libsumo/traci call on the ego.

    ``vtype`` (:class:`VType`), ``length``, ``width`` m and ``vclass`` (``vclass`` given,
    else the vType's) are read at :meth:`attach`; ``pending_move`` is True while a
    commanded pose has not been applied by a ``simulationStep`` yet.
    """

    def __init__(self, sumo: Any, net: NetworkGeometry, ego_id: str,
                 vclass: str | None = None) -> None:
        self.sumo = sumo
        self.net = net
        self.ego_id = ego_id
        self.vclass = vclass or ""
        self._vclass_given = vclass
        self.vtype: VType | None = None
        self.length = self.width = 0.0
        self.pending_move = False
        self._present = False

    # ---------------------------------------------------------------- takeover
    def present(self) -> bool:
        """The ego has entered the simulation (sticky once True)."""
        if not self._present:
            self._present = self.ego_id in self.sumo.vehicle.getIDList()
        return self._present

    def attach(self) -> tuple[EgoState, int]:
        """Read the ego's vType (ValueError if lexsumo cannot plan its class) and subscribe
        to it; its pose and current route index."""
        v, tc = self.sumo.vehicle, self.sumo.constants
        self.vtype = VType.read(self.sumo, self.ego_id)
        self.vtype.check_plannable(self.ego_id)
        self.vclass = self._vclass_given or self.vtype.vclass
        v.subscribe(self.ego_id, ego_vars(tc))
        self.length, self.width = self.vtype.length, self.vtype.width
        r = self._results()
        return self._pose(r), r[tc.VAR_ROUTE_INDEX]

    def route_from(self, idx: int) -> RoutePath:
        """The ego's SUMO route from route index ``idx`` on, on the ego's current lane."""
        v = self.sumo.vehicle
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
        return RoutePath(self.net, edges, lane_k, self.vclass)

    def take_control(self) -> None:
        """SUMO stops clipping the ego's speed and changing its lane (control mode)."""
        v = self.sumo.vehicle
        v.setSpeedMode(self.ego_id, 0)  # no safe-speed / right-of-way clipping
        v.setLaneChangeMode(self.ego_id, 0)  # SUMO must not change lanes under us
        with contextlib.suppress(Exception):  # colour is cosmetic
            v.setColor(self.ego_id, (255, 0, 255, 255))

    # -------------------------------------------------------------------- pose
    def _results(self) -> dict:
        r = self.sumo.vehicle.getSubscriptionResults(self.ego_id)
        if not r:
            raise KeyError(self.ego_id)
        return r

    def _pose(self, r: dict) -> EgoState:
        tc = self.sumo.constants
        return ego_from_sumo(r[tc.VAR_POSITION], r[tc.VAR_ANGLE], r[tc.VAR_SPEED], self.length)

    def pose(self) -> EgoState | None:
        """SUMO's pose of the ego (centre, yaw, speed), None once it has left."""
        try:
            r = self.sumo.vehicle.getSubscriptionResults(self.ego_id)
        except Exception:  # noqa: BLE001 - arrived: unknown id
            r = None
        return self._pose(r) if r else None

    def command(self, st: EgoState, accel: float) -> None:
        """Command the pose ``st`` (centre) for the next step, and its speed so that
        followers react (``accel`` m/s² as the previous step's acceleration)."""
        v = self.sumo.vehicle
        fx, fy, angle = sumo_from_ego(st, self.length)
        v.moveToXY(self.ego_id, "", -1, fx, fy, angle, KEEP_ROUTE)
        self.pending_move = True
        v.setSpeed(self.ego_id, st.v)
        v.setPreviousSpeed(self.ego_id, st.v, accel)  # followers see lexsumo's speed

    # ------------------------------------------------------------------ faults
    def check_faults(self, observe: bool) -> None:
        """Raise :class:`EgoFault` if SUMO teleported or removed the ego (in observe mode
        an arrival is no fault)."""
        sim = self.sumo.simulation
        if self.ego_id in sim.getStartingTeleportIDList():
            raise EgoFault("teleported", f"ego {self.ego_id!r} was teleported by SUMO")
        try:
            present = bool(self.sumo.vehicle.getSubscriptionResults(self.ego_id))
        except Exception:  # noqa: BLE001 - libsumo raises for an unknown (removed) id
            present = False
        if not present:
            if observe and self.ego_id in sim.getArrivedIDList():
                return
            raise EgoFault("ego_removed", f"ego {self.ego_id!r} left the simulation")

    def check_on_route(self, lat: float, t: float) -> None:
        """Raise ``off_route`` when the ego is ``|lat|`` > OFF_ROUTE_LAT m off its route."""
        if abs(lat) > OFF_ROUTE_LAT:
            raise EgoFault("off_route", f"ego {self.ego_id!r} is {abs(lat):.0f} m off its "
                           f"route at t={t:g} s")

    def lost(self, exc: Exception) -> EgoFault | None:
        """``ego_removed`` if ``exc`` was raised because the ego left SUMO, else None."""
        if self.ego_id in self.sumo.vehicle.getIDList():
            return None
        return EgoFault("ego_removed", f"ego {self.ego_id!r} left the simulation ({exc})")

    def collided(self) -> bool:
        """SUMO reports a collision of the ego at this step."""
        return any(self.ego_id in (c.collider, c.victim)
                   for c in self.sumo.simulation.getCollisions())

    def release(self, radius: float, active: bool, flush: bool) -> None:
        """Drop the subscriptions (``active``: they exist) and, with ``flush``, run one
        more SUMO step if a commanded pose is still pending."""
        tc, v = self.sumo.constants, self.sumo.vehicle
        if active:
            for domain in (tc.CMD_GET_VEHICLE_VARIABLE, tc.CMD_GET_PERSON_VARIABLE):
                with contextlib.suppress(Exception):
                    v.unsubscribeContext(self.ego_id, domain, radius)
            with contextlib.suppress(Exception):
                v.unsubscribe(self.ego_id)
        if flush and self.pending_move:
            with contextlib.suppress(Exception):
                self.sumo.simulationStep()
        self.pending_move = False


class RouteExtender:
    """Extends the route of vehicle ``ego_id``; one per controller (it counts attempts)."""

    def __init__(self, sumo: Any, net: NetworkGeometry, ego_id: str, vclass: str) -> None:
        self.sumo = sumo
        self.net = net
        self.ego_id = ego_id
        self.vclass = vclass
        self._n_ext = 0

    def extend(self, route: RoutePath, state: EgoState | None) -> RoutePath | None:
        """Keep at least EXTEND_AHEAD m of route ahead; the new route (already given to
        SUMO with ``vehicle.setRoute``) or None when the route is kept as it is.

        SUMO's router (``simulation.findRoute``) from the ego's current edge to a main
        road 200-2000 m ahead, nearest the network's centre first, without U-turns, replaces the
        route's tail, so a demand route that ends at the network's fringe is diverted
        before its dead end; failing that, the straightest permitted successor edges are
        appended. The route up to the current edge is kept, so ``route_s`` continues."""
        if route.length - route._last_s >= EXTEND_AHEAD:
            return None
        v = self.sumo.vehicle
        cur = v.getRoadID(self.ego_id)
        if cur.startswith(":") or cur not in route.edges:
            return None  # SUMO refuses a new route on a junction-internal lane: next step
        k = len(route.edges) - 1 - route.edges[::-1].index(cur)
        tail = self._routed_tail(cur, state)
        if tail:
            edges = route.edges[:k] + tail
        else:
            edges = list(route.edges)
            while True:
                nxt = self.net.straightest_next(edges[-1], self.vclass)
                if nxt is None or len(edges) - k > 50:
                    break
                edges.append(nxt)
                probe = RoutePath(self.net, edges, route.lane_k, self.vclass)
                if probe.length - route._last_s >= EXTEND_AHEAD:
                    break
        if edges == route.edges:
            return None
        v.setRoute(self.ego_id, edges[k:])
        return RoutePath(self.net, edges, route.lane_k, self.vclass, last_s=route._last_s)

    def _routed_tail(self, cur: str, state: EgoState | None) -> list[str]:
        """Edges from ``cur`` to a main road ahead, by SUMO's router ([] if none)."""
        assert state is not None
        p = np.array([state.x, state.y])
        h = np.array([math.cos(state.yaw), math.sin(state.yaw)])
        centre = self.net.seg[:, :2].mean(axis=0) if len(self.net.seg) else p
        cands = [(float(np.hypot(*(q - centre))), e) for e, q in self.net.main_roads(self.vclass)
                 if 200.0 <= float(np.hypot(*(q - p))) <= 2000.0
                 and float(np.dot(q - p, h)) > 0.0 and e != cur]
        # targets near the network's centre first: routes there stay inside the network
        cands = [e for _, e in sorted(cands)]
        if not cands:
            return []
        start = self._n_ext % min(len(cands), 3)
        self._n_ext += 1
        for e in (cands[start:] + cands[:start])[:40]:
            try:
                edges = list(self.sumo.simulation.findRoute(cur, e).edges)
            except Exception:  # noqa: BLE001 - unreachable target
                continue
            if len(edges) >= 2 and edges[0] == cur:
                try:
                    self.net.check_route(edges)
                except ValueError:
                    continue
                if max(self.net.turn(a, b) for a, b in zip(edges[:-1], edges[1:],
                                                         strict=False)) > MAX_ROUTE_TURN:
                    continue  # no U-turns: the ego cannot turn on the spot
                return edges
        return []
