"""SUMO's lane graph for the traffic rules: drivable lanes, stop lines, pedestrians by
lane type (conflict zones: :mod:`lexsumo.sumo.zones`). World frame, m, s, rad; the Scene
gets these in the ego frame.

* ``best_lane_ok``: ``vehicle.getBestLanes`` - a lane of the current edge is a route
  lane if the route continues from it; one it does not continue from is usable if the
  ego is on it (to be left ``CHANGE_RESERVE`` m before its end) or while
  ``ENTER_RESERVE`` m remain for a change into it.
* ``stop_line_rows``: every lane of the approach to the next traffic light gets a stop
  line at its end with the state of its link towards the route (any red link when the
  route does not continue from it); active on red, or on yellow while a stop at
  ``COMFORT_DECEL`` is still possible.
* ``person_on_road``: 1 on a crossing or a vehicle lane, 0 on a sidewalk /
  walking area, -1 when the person stands off its SUMO lane (a scripted jaywalker).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from lexsumo.driving.scene import LANE_LEAVE, LANE_ROUTE, LANE_USABLE
from lexsumo.sumo.network import NetworkGeometry
from lexsumo.sumo.polyline import project

CHANGE_RESERVE = 150.0  # m before its end from which the ego leaves a non-continuing lane
CHANGE_TIME, CHANGE_MIN = 6.0, 40.0  # s, m: ... at most this long at its speed, at least
ENTER_RESERVE = 200.0  # m of a non-continuing lane needed to change lanes into it
STICKY_PAST = 1.0  # m past its line up to which a light SUMO dropped still binds
STOP_BACK = 1.0  # m: a stop line lies this far before its lane's end (SUMO maps a front
# bumper at the very end onto the junction and counts the light as passed)
COMFORT_DECEL = 3.0  # m/s², a yellow light binds only if stopping needs less
RED = ("r", "u")
JUNCTION_LANES = 3  # internal lanes of one junction kept before the lanes beyond it


def lane_level(net: NetworkGeometry, lane: Any, on_route: bool, best: dict[str, float],
               leave: bool) -> float:
    """``lane_ok`` of a Scene lane (``LaneGeom``): its level in ``best``
    (:func:`best_lane_ok`); a route junction's internal lane the level of the lane it
    leads to (fokr_bs_demo at 0.1 s: the one into a lane to leave stayed a route lane, and
    the ego stood just past it for 23 s, every motion leaving it for the lane to leave);
    else ``LANE_ROUTE`` on the route (``on_route``), ``LANE_LEAVE`` for a lane to leave
    (``leave``), 0."""
    lvl = best.get(lane.id)
    if lvl is None and lane.internal and on_route:
        lvl = best.get(net.exit_lane(lane.id) or "")
    if lvl is not None:
        return lvl
    return LANE_ROUTE if on_route else LANE_LEAVE if leave else 0.0


def best_lane_ok(sumo: Any, ego_id: str, v: float | None = None,
                 leaving: set[str] | None = None, net: NetworkGeometry | None = None
                 ) -> dict[str, float]:
    """Lane id -> ``lane_ok`` level for the lanes of the ego's current (or, on a junction,
    next) edge from ``vehicle.getBestLanes``.

    A lane the route continues from without a lane change (``allowsContinuation`` and
    ``offset`` 0) is a route lane (``LANE_ROUTE``); a lane that reaches the next edge
    but needs a change later counts as not continuing (on the wheel's ``A10KW`` the
    right lane leads onto a 2.3 m edge whose right lane does not go on: the ego kept
    it into the junction and stood at its end). One it does not continue from: the ego's
    own lane (on a junction: the lane its internal lane leads
    to) is ``LANE_USABLE`` while more than ``CHANGE_RESERVE`` m of it remain, then
    ``LANE_LEAVE`` (drivable, and the ``route_lane`` rule asks for the change back: no
    flag flip under the ego, no stop at its end); another such lane is ``LANE_USABLE``
    while ``ENTER_RESERVE`` m remain, then ``LANE_LEAVE`` too: still drivable (the ego
    may have to cross it to reach the route lane: on A10KW's jammed motorway it was
    marked undrivable and the ego drove to the end of its own lane and off the road),
    but entering it violates ``route_lane``, so only a higher rule (a swerve) does, and
    :func:`lane_end_rows` stops the ego before its end.

    Given the ego's speed ``v`` m/s and ``net``, its own lane, if it ends without a
    successor (a lane drop, an acceleration lane: no connection in ``net``), is left
    from ``CHANGE_TIME`` s at that speed before its end (between ``CHANGE_MIN`` and
    ``CHANGE_RESERVE`` m), and once left (``leaving``: the ids, kept by the caller) it
    stays so: on the wheel's ramp game the 110 m acceleration lane was to leave from its
    start, where the ego entered it at 4 m/s; the change that asked for crept sideways at
    walking pace towards the 30 m/s traffic and stood (0.42x SUMO's driver, who
    accelerates first and merges at speed). A lane that leads elsewhere (a turn lane
    of a widening) keeps ``CHANGE_RESERVE``: on cross at 0.5 s the shorter reserve let
    the route lane queue up first (0.87x)."""
    try:
        best = sumo.vehicle.getBestLanes(ego_id)
        pos = float(sumo.vehicle.getLanePosition(ego_id))
        cur = sumo.vehicle.getLaneID(ego_id)
    except Exception:  # noqa: BLE001 - off the road network (e.g. oncoming lane)
        return {}
    if cur.startswith(":"):  # on a junction: best lanes are the next edge's
        try:
            links = sumo.lane.getLinks(cur)
        except Exception:  # noqa: BLE001
            links = []
        cur, pos = (links[0][0] if links else cur), 0.0
    out = {}
    reserve = CHANGE_RESERVE
    if v is not None and net is not None and not net.lane_links.get(cur):  # a lane drop
        reserve = min(CHANGE_RESERVE, max(CHANGE_MIN, CHANGE_TIME * v))
    for b in best:
        left = float(b[1]) - pos
        if bool(b[4]) and int(b[3]) == 0:
            out[b[0]] = LANE_ROUTE
        elif b[0] == cur:
            leave = left <= reserve or (leaving is not None and cur in leaving)
            out[b[0]] = LANE_LEAVE if leave else LANE_USABLE
            if leave and leaving is not None:
                leaving.add(cur)
        else:
            out[b[0]] = LANE_USABLE if left > ENTER_RESERVE else LANE_LEAVE
    return out


def _link_state(links: list, state: str, lane: str, to_edge: str | None) -> str:
    """The signal of ``lane`` towards ``to_edge`` (any red link when none goes there)."""
    own = [state[i].lower() for i, ls in enumerate(links) for (a, b, _v) in ls
           if a == lane and i < len(state)]
    towards = [state[i].lower() for i, ls in enumerate(links) for (a, b, _v) in ls
               if a == lane and i < len(state) and b.rsplit("_", 1)[0] == to_edge]
    pick = towards or own
    if any(s in RED for s in pick):
        return "r"
    return "y" if "y" in pick else (pick[0] if pick else "g")


def _approach_rows(net: NetworkGeometry, links: list, state: str, approach: str,
                   nxt: str | None, dist: float, v: float) -> list[dict]:
    """The stop lines of every lane of ``approach`` (see :func:`stop_line_rows`)."""
    out = []
    for k in net.edge_lanes.get(approach, []):
        lane = net.lanes[k]
        s = _link_state(links, state, lane.id, nxt)
        active = s in RED or (s == "y" and dist > v * v / (2 * COMFORT_DECEL))
        out.append(_line_row(lane, active))
    return out


def _line_row(lane: Any, active: bool) -> dict:
    """The stop line of ``lane`` (``STOP_BACK`` m before its end), world frame."""
    a, b = lane.shape[-2], lane.shape[-1]
    h = math.atan2(b[1] - a[1], b[0] - a[0])
    back = min(STOP_BACK, 0.5 * float(np.hypot(*(b - a))))
    return {"xy": b - back * np.array([math.cos(h), math.sin(h)]), "heading": h,
            "half_width": 0.5 * lane.width, "active": float(active)}


def ego_lane(sumo: Any, ego_id: str) -> str:
    """SUMO's lane of the ego ("" off the road network)."""
    try:
        return str(sumo.vehicle.getLaneID(ego_id))
    except Exception:  # noqa: BLE001 - off the road network
        return ""


def own_continuations(net: NetworkGeometry, cur: str, best: dict[str, float]) -> set[str]:
    """Ids of the internal lanes the ego's current lane ``cur`` leads to when the route
    does not continue from it (``best``: :func:`best_lane_ok`); empty otherwise."""
    if not cur or cur.startswith(":") or best.get(cur, LANE_ROUTE) == LANE_ROUTE:
        return set()
    return set(net.lane_vias.get(cur, ()))


def spare_junction_lanes(order: list[int], lanes: list[Any], keep: set[str],
                         cap: int = JUNCTION_LANES) -> list[bool]:
    """Per candidate ``lanes[k]``: True for a junction-internal lane beyond the nearest
    ``cap`` of its junction, counted in the candidates' ``order`` (ids in ``keep``: never).
    Perception puts those after the other lanes of their class: on fokr_bs_demo a 3-lane
    approach and its junction's 5 route lanes filled the 8 rows, the 5-lane edge after it
    was left out, the Scene ended 15 m ahead and the ego braked at 6 m/s² before a free
    junction."""
    count: dict[str, int] = {}
    spare = [False] * len(lanes)
    for k in order:
        ln = lanes[k]
        if ln.internal and ln.id not in keep:
            count[ln.junction] = count.get(ln.junction, 0) + 1
            spare[k] = count[ln.junction] > cap
    return spare


def lane_end_rows(net: NetworkGeometry, lane_ids: list[str], levels: Any,
                  front: np.ndarray | None = None, waived: set[str] | None = None
                  ) -> list[dict]:
    """Always-active stop lines at the end of each Scene lane to leave (``levels`` the
    Scene's ``lane_ok``, ``LANE_LEAVE``): an ego that found no gap to change lanes stops
    before its lane ends, as SUMO's driver waits there, instead of meeting the end (or
    the queue before it) at speed and swerving off the road (A10KW's ramp at 0.1 s).
    Given the ego's ``front (2,)`` (world m, at takeover), a line it is already past is
    added to ``waived`` (the lane ids kept by the caller) and left out from then on: SUMO
    inserted A10KW's ego with its front past the end of an exit lane, and the line held
    it there for the whole run (SUMO's driver changes lanes standing; the planner
    cannot). Later, an overshoot at 1 s steps keeps its line (dropped, the ego drove
    into a ramp's merge and stood there)."""
    out = []
    for lid, level in zip(lane_ids, levels, strict=False):
        k = net.lane_index.get(lid)
        if (k is None or abs(float(level) - LANE_LEAVE) > 1e-9 or net.lanes[k].internal
                or (waived is not None and lid in waived)):
            continue
        row = _line_row(net.lanes[k], True)
        if front is not None and waived is not None and _over(row, front):
            waived.add(lid)
            continue
        out.append(row)
    return out


def _line_offset(row: dict, p: np.ndarray) -> tuple[float, float]:
    """``p (2,)`` in the frame of the stop line ``row``: (m past it, m to its left)."""
    c, s = math.cos(row["heading"]), math.sin(row["heading"])
    d = p - row["xy"]
    return float(d[0] * c + d[1] * s), float(-d[0] * s + d[1] * c)


def _over(row: dict, front: np.ndarray, reach: float = 5.0) -> bool:
    """Whether ``front (2,)`` is at most ``reach`` m past the stop line ``row``, within its
    lane's width (a line further ahead along a curved lane can project behind)."""
    along, lat = _line_offset(row, front)
    return 0.0 <= along <= reach and abs(lat) <= row["half_width"]


def _past(rows: list[dict], front: np.ndarray) -> float:
    """How far (m) ``front (2,)`` is past the nearest of the stop lines ``rows``."""
    return _line_offset(min(rows, key=lambda r: float(np.hypot(*(front - r["xy"])))), front)[0]


def stop_line_rows(sumo: Any, net: NetworkGeometry, ego_id: str, route_edges: list[str],
                   v: float, radius: float, cache: dict, front: np.ndarray | None = None,
                   memory: dict | None = None) -> list[dict]:
    """World-frame stop lines (``xy``, ``heading``, ``half_width``, ``active``) of every
    lane of the approach to each traffic light within ``radius`` m (``cache``: tls id ->
    controlled links).

    ``memory`` (tls id -> (approach, next edge), kept by the caller) and ``front`` (the
    ego's front bumper, world m): a light SUMO no longer lists while the front is at most
    ``STICKY_PAST`` m past its line keeps its lines with the current state. SUMO maps the
    commanded pose by the front bumper; a front a few cm past the line is on the
    junction for SUMO, ``getNextTLS`` drops the light and, on red, nothing held the ego
    (bs3d at 1 s steps: it drove on through red)."""
    try:
        tls = sumo.vehicle.getNextTLS(ego_id)
    except Exception:  # noqa: BLE001
        return []
    out, seen = [], set()
    for tid, link, dist, _st in tls:
        if dist > radius or dist < 0:
            continue
        links = cache.get(tid)
        if links is None:
            links = cache[tid] = [list(x) for x in sumo.trafficlight.getControlledLinks(tid)]
        if link >= len(links) or not links[link]:
            continue
        approach = links[link][0][0].rsplit("_", 1)[0]
        nxt = None
        if approach in route_edges:
            i = route_edges.index(approach)
            nxt = route_edges[i + 1] if i + 1 < len(route_edges) else None
        state = sumo.trafficlight.getRedYellowGreenState(tid)
        out += _approach_rows(net, links, state, approach, nxt, dist, v)
        seen.add(tid)
        if memory is not None:
            memory[tid] = (approach, nxt)
    if memory is None or front is None:
        return out
    for tid in [t for t in memory if t not in seen]:
        approach, nxt = memory[tid]
        state = sumo.trafficlight.getRedYellowGreenState(tid)
        rows = _approach_rows(net, cache[tid], state, approach, nxt, 0.0, v)
        if rows and _past(rows, front) <= STICKY_PAST:
            out += rows
        else:
            del memory[tid]
    return out


def person_on_road(net: NetworkGeometry, lane_id: str, xy: np.ndarray) -> float:
    """1 crossing / vehicle lane, 0 sidewalk or walking area, -1 off its lane."""
    func = net.lane_function.get(lane_id)
    if func == "crossing":
        return 1.0
    if func == "walkingarea":
        return 0.0
    k = net.lane_index.get(lane_id)
    if k is None:
        return -1.0
    lane = net.lanes[k]
    _, lat = project(lane.shape, lane.s, xy)
    if abs(lat) > 0.5 * lane.width + 0.3:
        return -1.0  # moved off its lane (scripted jaywalker): decide by distance
    return 0.0 if lane.allowed <= {"pedestrian"} else 1.0
