"""Local-frame scene: plain fixed-size arrays the planner consumes.

Frame: the ego's geometric centre sits at the origin, heading along +x, y to the
left. Units: metres, seconds, radians, m/s, kg.

All arrays are padded to fixed sizes (``MAX_LANES`` lanes of ``LANE_POINTS``
points, ``MAX_AGENTS`` agents) with boolean masks, so the jitted planner never
recompiles as lanes and agents come and go. A ``Scene`` is a NamedTuple and hence
a JAX pytree: it is passed to jitted functions as data, never closed over.

This module is the contract between the driving layer (``rules/``, ``planner``)
and the SUMO layer (``sumo/perceive``): the SUMO layer builds Scenes with
``make_scene``; nothing here knows about SUMO.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from lexsumo.driving.scene_checks import check_inputs, select_agents

MAX_LANES = 8
LANE_POINTS = 24
MAX_AGENTS = 16
MAX_STOPS = 8  # stop-line segments (traffic lights)
MAX_ZONES = 8  # right-of-way conflict zones
MAX_AREAS = 2  # paved junction polygons (drivable as a whole)
AREA_POINTS = 24  # vertices per polygon (padded by repeating the last one)

KIND_PEDESTRIAN = 0
KIND_VEHICLE = 1

# lane_ok levels: the route continues from the lane / drivable, the route does not
# continue from it but its end is far / drivable, the ego must change to a route lane
# before it ends (``route_lane`` rule) / not drivable (oncoming). Rules test
# ``> LANE_DRIVABLE``; ``route_lane`` pulls off ``LANE_LEAVE`` and ``LANE_SLOW`` lanes (a
# speed-gain change chosen by ``lexsumo.sumo.lanechoice``: no stop at its end) to
# ``> LANE_PREFERRED``.
LANE_ROUTE = 1.0
LANE_USABLE = 0.75
LANE_SLOW = 0.7
LANE_LEAVE = 0.6
LANE_DRIVABLE = 0.5  # threshold: drivable
LANE_PREFERRED = 0.9  # threshold: a route lane
#: m/s², the lateral acceleration a comfortable driver keeps to: the ``curve_speed`` rule's
#: default and the anticipatory turn limit of SUMO routes (``v <= sqrt(a R)``)
A_LAT_COMFORT = 3.0

ON_ROAD_UNKNOWN = -1.0  # agent_on_road: decide by distance to the lanes (paper)


class EgoState(NamedTuple):
    """Continuous ego state, world or local frame. Scalars (float64)."""

    x: float  # m, geometric centre
    y: float  # m
    yaw: float  # rad, counter-clockwise from +x
    v: float  # m/s, along the heading


class Scene(NamedTuple):
    """Everything the rules see, in the ego's local frame.

    Shapes: L = MAX_LANES, P = LANE_POINTS, A = MAX_AGENTS.
    """

    lane_xy: np.ndarray  # (L, P, 2) centre polyline, ordered along the lane's travel direction
    lane_width: np.ndarray  # (L,) m
    lane_ok: np.ndarray  # (L,) 1 route lane, 0.75 usable, 0.6 leave soon, 0 oncoming (above)
    lane_speed: np.ndarray  # (L,) m/s speed limit
    lane_mask: np.ndarray  # (L,) bool, valid lanes
    agent_xy: np.ndarray  # (A, 2) m, footprint centre at t = 0
    agent_vel: np.ndarray  # (A, 2) m/s, constant-velocity prediction
    agent_heading: np.ndarray  # (A,) rad
    agent_length: np.ndarray  # (A,) m
    agent_width: np.ndarray  # (A,) m
    agent_mass: np.ndarray  # (A,) kg
    agent_kind: np.ndarray  # (A,) int, KIND_PEDESTRIAN | KIND_VEHICLE
    agent_mask: np.ndarray  # (A,) bool, valid agents
    goal_xy: np.ndarray  # (2,) m, the route reference point progress is measured towards
    ego_v: np.ndarray  # () m/s, ego speed at t = 0 (local state is (0, 0, 0, ego_v))
    # --- traffic rulebook inputs (defaults: none; the paper rules ignore them) ---
    agent_on_road: np.ndarray = np.full(MAX_AGENTS, ON_ROAD_UNKNOWN)  # (A,) 1 road/crossing,
    # 0 sidewalk (by SUMO lane type), -1 unknown (distance band)
    stop_xy: np.ndarray = np.zeros((MAX_STOPS, 2))  # (S, 2) m, stop-line centre
    stop_heading: np.ndarray = np.zeros(MAX_STOPS)  # (S,) rad, approach travel direction
    stop_half_width: np.ndarray = np.zeros(MAX_STOPS)  # (S,) m, half the lane width
    stop_active: np.ndarray = np.zeros(MAX_STOPS)  # (S,) 1.0 red / stoppable yellow, else 0
    zone_xy: np.ndarray = np.zeros((MAX_ZONES, 2))  # (Z, 2) m, conflict-zone centre
    zone_radius: np.ndarray = np.zeros(MAX_ZONES)  # (Z,) m
    zone_t0: np.ndarray = np.zeros(MAX_ZONES)  # (Z,) s, a foe with priority predicted in
    zone_t1: np.ndarray = np.zeros(MAX_ZONES)  # (Z,) s, the zone over [t0, t1]
    zone_mask: np.ndarray = np.zeros(MAX_ZONES, dtype=bool)  # (Z,) bool, valid zones
    area_xy: np.ndarray = np.zeros((MAX_AREAS, AREA_POINTS, 2))  # (J, Q, 2) m, the paved
    # polygon of a junction on the route (closed: the last vertex joins the first)
    area_mask: np.ndarray = np.zeros(MAX_AREAS, dtype=bool)  # (J,) bool, valid polygons
    center_slack: np.ndarray = np.zeros(())  # () m added to lane_centering's tolerance
    # (0; a standstill recovery widens it, lexsumo.driving.recovery)


def _pad(a: np.ndarray, n: int, fill: float = 0.0) -> np.ndarray:
    a = np.asarray(a, dtype=np.float64)
    out = np.full((n,) + a.shape[1:], fill, dtype=np.float64)
    out[: min(n, len(a))] = a[:n]
    return out


def resample_polyline(xy: np.ndarray, n: int = LANE_POINTS) -> np.ndarray:
    """Resample a polyline (K, 2), K >= 1, to n points equally spaced by arc length."""
    xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    if len(xy) == 1:
        return np.repeat(xy, n, axis=0)
    seg = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if s[-1] <= 0:
        return np.repeat(xy[:1], n, axis=0)
    t = np.linspace(0.0, s[-1], n)
    return np.stack([np.interp(t, s, xy[:, 0]), np.interp(t, s, xy[:, 1])], axis=1)


def make_scene(
    lanes: list[dict],
    agents: list[dict],
    goal_xy: tuple[float, float],
    ego_v: float,
    stops: list[dict] | None = None,
    zones: list[dict] | None = None,
    areas: list[np.ndarray] | None = None,
) -> Scene:
    """Build a padded Scene from plain lists (local frame).

    lanes: dicts with ``xy`` (K, 2) polyline along travel direction, ``width`` m,
        ``ok`` bool (direction matches the route), ``speed`` m/s limit.
    agents: dicts with ``xy`` (2,), ``vel`` (2,), ``heading`` rad, ``length`` m,
        ``width`` m, ``mass`` kg, ``kind`` KIND_*.
    Lanes beyond MAX_LANES are dropped (callers sort by distance); beyond MAX_AGENTS
    agents the nearest are kept. NaN/inf or absurd values (negative speed, zero
    sizes, unknown kind) raise ValueError naming the field (``scene_checks``).
    Traffic inputs (see :func:`traffic_fields`): agents' optional ``on_road``, ``stops``,
    ``zones`` and ``areas``.
    """
    L, A = MAX_LANES, MAX_AGENTS
    lanes, agents = list(lanes), list(agents)
    check_inputs(lanes, agents, goal_xy, ego_v)  # a ValueError naming the bad field
    lanes, agents = lanes[:L], select_agents(agents, A)
    lane_xy = np.zeros((L, LANE_POINTS, 2))
    for i, lane in enumerate(lanes):
        lane_xy[i] = resample_polyline(lane["xy"])
    lane_mask = np.zeros(L, dtype=bool)
    lane_mask[: len(lanes)] = True
    agent_mask = np.zeros(A, dtype=bool)
    agent_mask[: len(agents)] = True

    def col(items, key, n, default, shape=()):
        vals = [np.asarray(it.get(key, default), dtype=np.float64) for it in items]
        arr = np.stack(vals) if vals else np.zeros((0,) + shape)
        return _pad(arr, n, default if np.isscalar(default) else 0.0)

    return Scene(
        lane_xy=lane_xy,
        lane_width=col(lanes, "width", L, 3.2),
        lane_ok=col(lanes, "ok", L, 0.0),
        lane_speed=col(lanes, "speed", L, 13.89),
        lane_mask=lane_mask,
        agent_xy=col(agents, "xy", A, (0.0, 0.0), (2,)),
        agent_vel=col(agents, "vel", A, (0.0, 0.0), (2,)),
        agent_heading=col(agents, "heading", A, 0.0),
        agent_length=col(agents, "length", A, 0.5),
        agent_width=col(agents, "width", A, 0.5),
        agent_mass=col(agents, "mass", A, 75.0),
        agent_kind=col(agents, "kind", A, KIND_PEDESTRIAN).astype(np.int64),
        agent_mask=agent_mask,
        goal_xy=np.asarray(goal_xy, dtype=np.float64),
        ego_v=np.asarray(ego_v, dtype=np.float64),
        **traffic_fields(agents, stops or [], zones or [], areas or []),
    )


def traffic_fields(agents: list[dict], stops: list[dict], zones: list[dict],
                   areas: list[np.ndarray] = ()) -> dict:
    """The padded traffic-rule fields of a Scene from plain lists (local frame).

    agents: optional ``on_road`` (1 road/crossing, 0 sidewalk, -1 unknown).
    stops: ``xy (2,)`` m stop-line centre, ``heading`` rad (travel direction),
        ``half_width`` m, ``active`` (1 must stop, 0 may pass). At most MAX_STOPS.
    zones: ``xy (2,)`` m, ``radius`` m, ``t0``/``t1`` s (a foe with priority predicted in
        the zone over [t0, t1]). At most MAX_ZONES.
    areas: junction polygons ``(n, 2)`` m, n >= 3 (:func:`area_polygon` fits them to
        AREA_POINTS vertices). At most MAX_AREAS.
    """
    on_road = np.full(MAX_AGENTS, ON_ROAD_UNKNOWN)
    for i, a in enumerate(list(agents)[:MAX_AGENTS]):
        on_road[i] = float(a.get("on_road", ON_ROAD_UNKNOWN))
    S, Z = MAX_STOPS, MAX_ZONES
    out = {"agent_on_road": on_road, "stop_xy": np.zeros((S, 2)), "stop_heading": np.zeros(S),
           "stop_half_width": np.zeros(S), "stop_active": np.zeros(S),
           "zone_xy": np.zeros((Z, 2)), "zone_radius": np.zeros(Z), "zone_t0": np.zeros(Z),
           "zone_t1": np.zeros(Z), "zone_mask": np.zeros(Z, dtype=bool)}
    for i, st in enumerate(list(stops)[:S]):
        out["stop_xy"][i] = st["xy"]
        out["stop_heading"][i] = st["heading"]
        out["stop_half_width"][i] = st["half_width"]
        out["stop_active"][i] = float(st.get("active", 1.0))
    for i, z in enumerate(list(zones)[:Z]):
        out["zone_xy"][i] = z["xy"]
        out["zone_radius"][i] = z["radius"]
        out["zone_t0"][i], out["zone_t1"][i] = z["t0"], z["t1"]
        out["zone_mask"][i] = True
    out["area_xy"] = np.zeros((MAX_AREAS, AREA_POINTS, 2))
    out["area_mask"] = np.zeros(MAX_AREAS, dtype=bool)
    for i, poly in enumerate(list(areas)[:MAX_AREAS]):
        out["area_xy"][i] = area_polygon(poly)
        out["area_mask"][i] = True
    return out


def area_polygon(poly: np.ndarray, n: int = AREA_POINTS) -> np.ndarray:
    """A polygon ``(k, 2)`` as ``n`` vertices ``(n, 2)``: padded by repeating its last
    vertex (a zero-length edge); with more than ``n`` its convex hull, decimated evenly
    if that is still too long (a junction's paved area is nearly convex)."""
    p = np.asarray(poly, dtype=np.float64).reshape(-1, 2)
    if len(p) > 1 and np.allclose(p[0], p[-1]):
        p = p[:-1]  # SUMO closes some shapes
    if len(p) > n:
        p = _hull(p)
        if len(p) > n:
            p = p[np.linspace(0, len(p) - 1, n).round().astype(int)]
    return np.concatenate([p, np.repeat(p[-1:], n - len(p), axis=0)])


def _hull(p: np.ndarray) -> np.ndarray:
    """Convex hull (counter-clockwise, monotone chain) of points ``(k, 2)``."""
    pts = sorted(map(tuple, p))

    def half(seq: list) -> list:
        out: list = []
        for q in seq:
            while len(out) >= 2 and ((out[-1][0] - out[-2][0]) * (q[1] - out[-2][1])
                                     - (out[-1][1] - out[-2][1]) * (q[0] - out[-2][0])) <= 0:
                out.pop()
            out.append(q)
        return out

    lower, upper = half(pts), half(pts[::-1])
    return np.asarray(lower[:-1] + upper[:-1], dtype=np.float64)


def _rotate(c: Any, s: Any, d: np.ndarray) -> np.ndarray:
    """``(c·d_x + s·d_y, −s·d_x + c·d_y)`` of ``d (..., 2)`` (filled in place of a stack)."""
    out = np.empty(d.shape[:-1] + (2,), dtype=np.float64)
    out[..., 0] = c * d[..., 0] + s * d[..., 1]
    out[..., 1] = -s * d[..., 0] + c * d[..., 1]
    return out


def world_to_local(ego: EgoState, xy: np.ndarray) -> np.ndarray:
    """World points (..., 2) -> ego-local points (..., 2)."""
    c, s = np.cos(ego.yaw), np.sin(ego.yaw)
    return _rotate(c, s, np.asarray(xy, dtype=np.float64) - np.array([ego.x, ego.y]))


def local_to_world(ego: EgoState, xy: np.ndarray) -> np.ndarray:
    """Ego-local points (..., 2) -> world points (..., 2)."""
    c, s = np.cos(ego.yaw), np.sin(ego.yaw)
    p = np.asarray(xy, dtype=np.float64)
    return np.stack(
        [ego.x + c * p[..., 0] - s * p[..., 1], ego.y + s * p[..., 0] + c * p[..., 1]], axis=-1
    )


def vec_world_to_local(ego: EgoState, v: np.ndarray) -> np.ndarray:
    """Rotate world vectors (..., 2) (e.g. velocities) into the ego frame."""
    c, s = np.cos(ego.yaw), np.sin(ego.yaw)
    return _rotate(c, s, np.asarray(v, dtype=np.float64))
