"""Perception: SUMO state around the ego -> local-frame :class:`lexsumo.driving.scene.Scene`.

Lanes come from the cached sumolib geometry (:mod:`lexsumo.sumo.network`), agents from
two context subscriptions on the ego (vehicles and persons within ``radius``): one read.

Speed limits: lanes of the ego's route get the anticipatory limit of
``RoutePath.speed_profile`` (a turn ahead lowers the limit so that a comfortable
deceleration meets it) at the ego's position along them; other lanes SUMO's limit.

SUMO conventions handled here:

* ``getPosition`` of a vehicle is its FRONT bumper centre and SUMO angles are
  navigational degrees: both are converted by :mod:`lexsumo.sumo.convert`.
* A person moved by ``person.moveToXY`` (scripted jaywalker) reports a speed that
  depends on its stage (0 while walking a stage, the jump while waiting), so person
  velocities are finite differences of successive positions when available.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from lexsumo.driving.scene import (
    A_LAT_COMFORT,
    KIND_PEDESTRIAN,
    KIND_VEHICLE,
    LANE_POINTS,
    MAX_AGENTS,
    MAX_AREAS,
    MAX_LANES,
    EgoState,
    Scene,
    area_polygon,
    traffic_fields,
    vec_world_to_local,
    world_to_local,
)
from lexsumo.sumo import lanes as lanegraph
from lexsumo.sumo.agents import DEFAULT_MASS, Agent, person_vars, read_agents, vehicle_vars
from lexsumo.sumo.footprints import followers_keep_distance
from lexsumo.sumo.lanechoice import SpeedGain
from lexsumo.sumo.network import NetworkGeometry
from lexsumo.sumo.route import RoutePath, v_sight
from lexsumo.sumo.windows import extended_lanes, lane_windows, meets
from lexsumo.sumo.zones import crossing_zones, yield_zones

__all__ = ["Perceived", "Perception"]

REQUERY_DIST = 2.0  # m of ego motion before the lane set is queried again
JOINT_RUN = 2.0  # m a lane runs on straight past its joints with the next and previous
# Scene lanes: a corner of a car crossing a kinked joint lies in neither lane (A10KW's
# exits: no motion from standstill stayed on the drivable area, the ego stood for good)
JUNCTION_WIDEN = 1.0  # m added to the width of junction-internal (route) lanes
LANE_BACK = 10.0  # m, lane windows start this far behind the ego ...
LANE_AHEAD = 40.0  # m ... and end this far ahead (capped by the radius): short windows keep
# the LANE_POINTS samples dense enough for curves (the horizon covers ~25 m)


@dataclass
class Perceived:
    """A perception result: the Scene plus what the loop records and checks."""

    scene: Scene
    agents: list[Agent]  # the agents in the Scene (world frame), nearest first
    n_agents: int  # agents within the radius (may exceed MAX_AGENTS)
    route_s: float  # m, ego's arc length along the route centreline
    route_lat: float  # m, ego's lateral offset from it (+ left)
    lane_ids: list[str] = field(default_factory=list)


class Perception:
    """Builds Scenes for one ego from a running SUMO (libsumo or traci module)."""

    def __init__(
        self,
        sumo: Any,
        net: NetworkGeometry,
        ego_id: str,
        route: RoutePath,
        radius: float = 60.0,
        vclass: str = "passenger",
        ego_size: tuple[float, float] = (5.0, 1.8),
        horizon: float = 1.5,
        a_lat: float | None = None,
    ) -> None:
        self.sumo, self.net, self.ego_id, self.route = sumo, net, ego_id, route
        self.radius, self.vclass = float(radius), vclass
        self.a_lat = A_LAT_COMFORT if a_lat is None else float(a_lat)  # m/s², turn speeds
        self.ok_lanes = net.route_lanes(route.edges, strict=True)
        self._route_profile()
        self.stop_walls = True  # pass the controller's red-light walls (paper rulebook)
        self.areas = False  # junction polygons in the Scene (a rule with areas=True reads them)
        self.ego_size = ego_size  # m, (length, width): SUMO's vType's
        self.horizon = horizon  # s, the planner's: agents are predicted over it
        self._tls_cache: dict = {}
        self._tls_memory: dict = {}  # tls id -> (approach, next edge): see stop_line_rows
        self._foe_cache: dict = {}
        self._lane_cache_xy: np.ndarray | None = None
        self._lane_cache: list[dict] = []
        self._pad_cache: dict[tuple, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        self._prev_person: dict[str, tuple[float, float, float]] = {}  # id -> (t, x, y)
        self.lane_choice: SpeedGain | None = None  # the planner's speed-gain lane choice
        self._v = 0.0  # m/s, the ego's speed at the last perceive (lane window length)
        self.v_sight = v_sight(self.radius, ego_size[0])  # m/s, driving on sight
        self._best: dict[str, float] = {}  # best_lane_ok at the last lane query
        self._leaving: set[str] = set()  # the ego's own lanes best_lane_ok made to leave
        self._waived: set[str] | None = None  # lane-end lines passed at takeover
        self._yaw = 0.0  # rad, the ego's heading at the last perception
        self._occ: list[tuple[str, float, float, float]] = []  # vehicles: lane, pos, v, len
        tc = sumo.constants
        self._veh_vars, self._per_vars = vehicle_vars(tc), person_vars(tc)
        self._tc = tc

    def subscribe(self) -> None:
        """Context subscriptions (vehicles, persons) around the ego; call once it exists."""
        v = self.sumo.vehicle
        v.subscribeContext(self.ego_id, self._tc.CMD_GET_VEHICLE_VARIABLE, self.radius,
                           self._veh_vars)
        v.subscribeContext(self.ego_id, self._tc.CMD_GET_PERSON_VARIABLE, self.radius,
                           self._per_vars)

    def route_changed(self) -> None:
        """Recompute the direction flags and speed profile after the route was extended."""
        self.ok_lanes = self.net.route_lanes(self.route.edges, strict=True)
        self._route_profile()
        self._lane_cache_xy = None

    def _route_profile(self) -> None:
        """Anticipatory speed profile of the route (``RoutePath.speed_profile``) and the
        route arc-length spans of its lanes: every lane of a route edge spans that edge's
        piece, every internal lane joining two route edges the junction's piece."""
        self._prof_s, self._prof_v = self.route.speed_profile(self.a_lat)
        spans: dict[int, list[tuple[float, float]]] = {}
        for e, _, s0, s1 in self.route.edge_spans:
            for k in self.net.edge_lanes.get(e, []):
                spans.setdefault(k, []).append((s0, s1))
        areas: dict[str, tuple[float, float]] = {}  # junction id -> route arc span, m
        for a, b, s0, s1 in self.route.junction_spans:
            for v in self.net._via.get((a, b), []):
                spans.setdefault(self.net.lane_index[v], []).append((s0, s1))
                jid = self.net.lanes[self.net.lane_index[v]].junction
                if jid in self.net.junction_shapes:
                    lo, hi = areas.get(jid, (s0, s1))
                    areas[jid] = (min(lo, s0), max(hi, s1))
        self._spans = spans
        self._areas = sorted(areas.items(), key=lambda kv: kv[1])

    def _span(self, lane: int, s_ego: float) -> tuple[float, float]:
        """The route span of ``lane`` nearest the ego's arc length (nan, nan) if none."""
        best, best_d = (math.nan, math.nan), math.inf
        for s0, s1 in self._spans.get(lane, ()):
            d = max(s0 - s_ego, s_ego - s1, 0.0)
            if d < best_d:
                best, best_d = (s0, s1), d
        return best

    def route_speed(self, lw: dict, s_ego: float) -> np.ndarray:
        """Lane speeds (L,) with each route lane's limit replaced by the anticipatory limit
        at the ego's position along it (its route span clipped to the ego's arc length)."""
        speed = lw["speed"].copy()
        on = lw["on_route"]
        if on.any():
            s = np.clip(s_ego, lw["s0"][on], lw["s1"][on])
            speed[on] = np.minimum(speed[on], np.interp(s, self._prof_s, self._prof_v))
        return speed

    # ------------------------------------------------------------------ lanes
    def _select_lanes(self, xy: np.ndarray, yaw: float
                      ) -> tuple[np.ndarray, list[int], dict[str, float], set[str]]:
        """Candidate lane indices near ``xy``, the at most ``MAX_LANES`` of them for the
        Scene in row order, :func:`best_lane_ok` (also kept as ``_best``) and the ids of
        the ego's own continuations."""
        idx, dist = self.net.lanes_near(xy, self.radius, self.vclass)
        best = self._best = lanegraph.best_lane_ok(self.sumo, self.ego_id, self._v,
                                                   self._leaving, self.net)  # continues?
        # junction-internal lanes off the route (turns of other approaches) overlap the
        # ego's path with turning speed limits and crowd out real lanes: leave them out,
        # except where the ego's own lane leads when the route does not continue from it
        # (SUMO inserted A10KW's ego at the end of an exit lane: the merge onto the route
        # lane crosses the exit's internal lane)
        cur = lanegraph.ego_lane(self.sumo, self.ego_id)
        own = lanegraph.own_continuations(self.net, cur, best)
        ok, lanes = self.ok_lanes, self.net.lanes
        keep = [k for k, i in enumerate(idx.tolist())
                if i in ok or not lanes[i].internal or lanes[i].id in own or lanes[i].id == cur]
        idx, dist = idx[keep], dist[keep]
        cand = [lanes[i] for i in idx.tolist()]
        # route lanes (incl. the junction's internal lanes) and the ego's own lane first,
        # then by distance (to 0.1 m: np.round, as round() of a numpy float). The
        # ego's own lane is kept when the route does not continue from it: on A10KW's
        # 4-lane motorway SUMO inserted the ego on the exit lane, the route lanes filled
        # the MAX_LANES rows, and the ego stood outside every Scene lane (rank 1)
        off = [i not in ok and ln.id != cur for i, ln in zip(idx.tolist(), cand, strict=True)]
        # a lane that ends behind the ego's rear bumper covers no part of it: after the
        # lanes ahead (on fokr_bs_demo's 4-lane roads the junction's internal lanes just
        # passed filled the rows, the Scene ended 14 m ahead, and the ego braked from
        # 12 to 2.5 m/s on a free road at every junction)
        h = np.array([math.cos(yaw), math.sin(yaw)])
        rear = -0.5 * self.ego_size[0]
        behind = [float(np.max((ln.shape - xy) @ h)) < rear for ln in cand]
        near = np.round(dist, 1).tolist()
        order = sorted(range(len(idx)), key=lambda k: (off[k], behind[k], near[k]))
        # a wide junction's internal lanes leave rows to the road after it
        spare = lanegraph.spare_junction_lanes(order, cand, own | {cur})
        order = sorted(order, key=lambda k: (off[k], behind[k], spare[k]))[:MAX_LANES]
        return idx, order, best, own

    def _lanes_world(self, xy: np.ndarray, yaw: float | None = None) -> dict:
        """Padded world-frame lane arrays near ``xy`` (cached until the ego moved 2 m);
        ``yaw`` rad the ego's heading (default: at the last perception)."""
        if self._lane_cache_xy is not None and np.hypot(*(xy - self._lane_cache_xy)) < REQUERY_DIST:
            return self._lane_cache
        idx, order, best, own = self._select_lanes(xy, self._yaw if yaw is None else yaw)
        L = MAX_LANES
        c = {"xy": np.zeros((L, LANE_POINTS, 2)), "width": np.full(L, 3.2),
             "ok": np.zeros(L), "speed": np.full(L, 13.89), "mask": np.zeros(L, dtype=bool),
             "ids": [], "s0": np.full(L, np.nan), "s1": np.full(L, np.nan)}
        s_now = self.route._last_s
        # lanes of a route edge ahead that the route does not continue from (a widening:
        # cross's 1 -> 3 lanes) are drivable lanes to leave; undrivable, the ego braked
        # before them, then drove on into one and stood at its end for 45 s (cross at 1 s)
        ahead = {e for e, _, s0, _ in self.route.edge_spans if s0 > s_now}
        if self.lane_choice is not None:
            best = self.lane_choice.levels(best)
        # ahead: what the horizon reaches at the current speed plus a car length (a front
        # corner past a window's end is off the drivable area: at 30 m/s on A10KW the
        # 40 m window capped the ego at 25 m/s)
        reach = self._v * self.horizon + self.ego_size[0] + 10.0
        back, fwd = LANE_BACK, min(max(LANE_AHEAD, reach), self.radius)
        rows = [self.net.lanes[idx[k]] for k in order]
        if rows:
            # joints with the next / previous Scene lane run on straight JOINT_RUN m
            starts = np.array([ln.shape[0] for ln in rows])
            ends = np.array([ln.shape[-1] for ln in rows])
            fwd_runs = np.where(meets(ends, starts), JOINT_RUN, 0.0)
            back_runs = np.where(meets(starts, ends), JOINT_RUN, 0.0)
            # the route ends here: a straight run-out; it starts here: a straight run-in
            # (fokr_bs_demo's ego was inserted at 16.5 m/s with its front at its first
            # edge's start: every corner behind it was off the drivable area, the left
            # lanes started 1.3 m sooner, and the rank-1 plan swerved three lanes left,
            # off its route, and stood in the junction for 50 s)
            first, last = self.route.edges[0], self.route.edges[-1]
            key = tuple((int(idx[k]), fwd + LANE_BACK if ln.edge == last else float(f),
                         LANE_BACK if ln.edge == first else float(b))
                        for k, ln, f, b in zip(order, rows, fwd_runs, back_runs, strict=True))
            c["xy"][:len(rows)] = lane_windows(*self._padded(key), xy, back, fwd, LANE_POINTS)
        for row, (k, lane) in enumerate(zip(order, rows, strict=True)):
            # a junction's internal lanes lie inside its paved polygon (the Scene has no
            # junction shape): widened, so a turn's polyline kinks do not make every
            # motion from standstill leave the drivable area
            c["width"][row] = lane.width + (JUNCTION_WIDEN if lane.internal else 0.0)
            c["ok"][row] = lanegraph.lane_level(self.net, lane, idx[k] in self.ok_lanes, best,
                                                lane.edge in ahead or lane.id in own)
            c["speed"][row] = min(lane.speed, self.v_sight)
            c["mask"][row] = True
            c["ids"].append(lane.id)
            if idx[k] in self.ok_lanes:
                c["s0"][row], c["s1"][row] = self._span(int(idx[k]), s_now)
        c["on_route"] = ~np.isnan(c["s0"])
        # the paved polygons of the route's junctions within the lane window, nearest first
        near = [(max(s0 - s_now, s_now - s1, 0.0), jid) for jid, (s0, s1) in self._areas
                if self.areas and s1 >= s_now - back and s0 <= s_now + fwd]
        c["areas"] = [area_polygon(self.net.junction_shapes[jid])
                      for _, jid in sorted(near)[:MAX_AREAS]]
        self._lane_cache_xy, self._lane_cache = xy.copy(), c
        return c

    def _padded(self, key: tuple[tuple[int, float, float], ...]
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """:func:`extended_lanes` of ``key``, cached: the lane set changes far less often
        than the ego moves 2 m."""
        hit = self._pad_cache.get(key)
        if hit is None:
            if len(self._pad_cache) > 64:
                self._pad_cache.clear()
            hit = self._pad_cache[key] = extended_lanes(self.net.lanes, key)
        return hit

    # ----------------------------------------------------------------- agents
    def agents(self, ego: EgoState, t: float, keep: int | None = None
               ) -> tuple[list[Agent], int]:
        """Agents within the radius (world frame), nearest first (the first ``keep``, all
        if None), and the count of all (:func:`lexsumo.sumo.agents.read_agents`); keeps
        the persons' positions (velocities) and the vehicles' lane occupancy (lane
        choice)."""
        res = self.sumo.vehicle.getContextSubscriptionResults(self.ego_id) or {}
        out, n, self._prev_person, self._occ = read_agents(
            res, self._tc, self.ego_id, ego, t, keep, self._prev_person, self.net,
            self.horizon)
        return out, n

    # ------------------------------------------------------------------ scene
    def perceive(self, ego: EgoState, t: float, extra: list[dict] | None = None) -> Perceived:
        """The local-frame Scene for ego state ``ego`` (world frame, centre) at time t.

        ``extra``: virtual agents in the world frame (e.g. a red light's stop line, see
        ``EgoController``), dicts with ``xy (2,)``, ``heading``, ``length``, ``width``;
        they come first in the Scene but are not counted in ``n_agents``.

        The Scene is filled directly with the padded layout of ``scene.make_scene``
        (same shapes, dtypes and defaults; lanes are already resampled), which is
        several times cheaper than going through lists of dicts every step.
        """
        xy = np.array([ego.x, ego.y])
        s_ego, lat = self.route.project(xy)
        extra = [e for e in (extra or []) if self.stop_walls]
        self._v, self._yaw = ego.v, ego.yaw
        agents, n = self.agents(ego, t, MAX_AGENTS - len(extra))
        if self.lane_choice is not None and self._choose(t, ego):
            self._lane_cache_xy = None  # the lane levels changed: query again
        lw = self._lanes_world(xy)
        lane_xy = world_to_local(ego, lw["xy"]) * lw["mask"][:, None, None]
        A = MAX_AGENTS
        a_xy, a_vel = np.zeros((A, 2)), np.zeros((A, 2))
        a_head, a_len, a_wid = np.zeros(A), np.full(A, 0.5), np.full(A, 0.5)
        a_mass, a_kind = np.full(A, 75.0), np.full(A, KIND_PEDESTRIAN, dtype=np.int64)
        a_mask = np.zeros(A, dtype=bool)
        rows = [(e["xy"][0], e["xy"][1], e["heading"], 0.0, 0.0, e["length"], e["width"],
                 e.get("mass", DEFAULT_MASS), KIND_VEHICLE) for e in extra]
        rows += [(a.x, a.y, a.heading, a.vx, a.vy, a.length, a.width, a.mass, a.kind)
                 for a in agents]
        if rows:
            m = np.asarray(rows, dtype=np.float64)
            k = len(rows)
            a_xy[:k] = world_to_local(ego, m[:, 0:2])
            a_vel[:k] = vec_world_to_local(ego, m[:, 3:5])
            a_head[:k] = np.remainder(m[:, 2] - ego.yaw + np.pi, 2 * np.pi) - np.pi
            a_len[:k], a_wid[:k], a_mass[:k] = m[:, 5], m[:, 6], m[:, 7]
            a_kind[:k] = m[:, 8].astype(np.int64)
            a_mask[:k] = True
        a_on = np.full(A, -1.0)
        a_on[len(extra):len(extra) + len(agents)] = [a.on_road for a in agents]
        goal = world_to_local(ego, self.route.point(s_ego + self.radius))
        scene = Scene(
            lane_xy=lane_xy, lane_width=lw["width"].copy(), lane_ok=lw["ok"].copy(),
            lane_speed=self.route_speed(lw, s_ego), lane_mask=lw["mask"].copy(),
            agent_xy=a_xy, agent_vel=a_vel, agent_heading=a_head, agent_length=a_len,
            agent_width=a_wid, agent_mass=a_mass, agent_kind=a_kind, agent_mask=a_mask,
            goal_xy=np.asarray(goal, dtype=np.float64), ego_v=np.asarray(ego.v, np.float64),
            agent_on_road=a_on, **self.traffic(ego, agents),
        )
        return Perceived(self.keep_followers(scene), agents, n, s_ego, lat, list(lw["ids"]))

    def _choose(self, t: float, ego: EgoState) -> bool:
        """Update the speed-gain lane choice (:mod:`lexsumo.sumo.lanechoice`)."""
        assert self.lane_choice is not None
        try:
            lane = self.sumo.vehicle.getLaneID(self.ego_id)
            pos = float(self.sumo.vehicle.getLanePosition(self.ego_id))
            lat = float(self.sumo.vehicle.getLateralLanePosition(self.ego_id))
        except Exception:  # noqa: BLE001 - off the road network
            return False
        return self.lane_choice.update(t, lane, pos, ego.v, self.ego_size[0], self._best,
                                       self._occ, lat)

    def keep_followers(self, scene: Scene) -> Scene:
        """``scene`` with its followers' predictions capped (:func:`followers_keep_distance`),
        e.g. after :func:`lexsumo.sumo.convert.rebase_scene` moved them closer."""
        vel = scene.agent_vel.copy()
        followers_keep_distance(scene.agent_xy, vel, scene.agent_heading, scene.agent_length,
                                scene.agent_width, scene.agent_kind, scene.agent_mask,
                                self.ego_size, self.horizon)
        return scene._replace(agent_vel=vel)

    def traffic(self, ego: EgoState, agents: list[Agent]) -> dict:
        """The Scene's stop-line and conflict-zone fields in the ego frame (padded)."""
        front = np.array([ego.x + 0.5 * self.ego_size[0] * math.cos(ego.yaw),
                          ego.y + 0.5 * self.ego_size[0] * math.sin(ego.yaw)])
        stops = lanegraph.stop_line_rows(self.sumo, self.net, self.ego_id, self.route.edges,
                                         ego.v, self.radius, self._tls_cache, front,
                                         self._tls_memory)
        first = self._waived is None
        if first:
            self._waived = set()
        stops += lanegraph.lane_end_rows(self.net, self._lane_cache["ids"], self._lane_cache["ok"],
                                         front if first else None, self._waived)
        vehicles = {a.id: (a.lane, a.x, a.y, math.hypot(a.vx, a.vy), a.length)
                    for a in agents if a.kind == KIND_VEHICLE}
        zones = yield_zones(self.sumo, self.net, self.ego_id, vehicles, self.radius,
                            self._foe_cache, (ego.x, ego.y, ego.v, self.ego_size[0]))
        s_ego = self.route._last_s
        sel = (self.route.s >= s_ego - 5.0) & (self.route.s <= s_ego + 40.0)
        persons = {a.id: a.lane for a in agents if a.kind == KIND_PEDESTRIAN and a.lane}
        if persons and sel.sum() >= 2:
            zones += crossing_zones(self.net, self.route.xy[sel], persons)
        for st in stops:
            st["xy"] = world_to_local(ego, st["xy"])
            st["heading"] = math.remainder(st["heading"] - ego.yaw, 2 * math.pi)
        for z in zones:
            z["xy"] = world_to_local(ego, z["xy"])
        zones.sort(key=lambda z: float(np.hypot(*z["xy"])))
        stops.sort(key=lambda st: float(np.hypot(*st["xy"])))
        areas = [world_to_local(ego, p) for p in self._lane_cache["areas"]]
        out = traffic_fields([], stops, zones, areas)
        del out["agent_on_road"]
        return out
