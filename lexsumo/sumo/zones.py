"""Conflict zones for the ``right_of_way`` rule from SUMO's junctions. World frame, m, s;
the Scene gets them in the ego frame (``lexsumo.sumo.perceive``).

* ``yield_zones``: the ego's next links (``vehicle.getNextLinks``) without priority:
  each foe internal lane (``lane.getInternalFoes``) with a vehicle approaching on it or
  its incoming lane gives a zone at the crossing point over the foe's predicted time
  in it. At an unregulated junction (no foes in SUMO, nobody yields) every crossing
  internal lane is a foe (``crossing_lanes``), also while the ego is on the junction.
* ``crossing_zones``: pedestrians on a crossing of the route close it for the whole
  horizon.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from lexsumo.sumo.lanes import ego_lane
from lexsumo.sumo.network import NetworkGeometry
from lexsumo.sumo.polyline import project

ZONE_RADIUS = 3.0  # m, conflict zone around a crossing point of two internal lanes
CLEAR_TIME = 2.0  # s, a zone closes this long before a prioritised foe arrives ...
CLEAR_ACCEL = 2.0  # m/s², ... and before that by the time to leave it at this accel


def _crossing(p: np.ndarray, q: np.ndarray) -> np.ndarray | None:
    """First intersection point of polylines ``p (n, 2)`` and ``q (m, 2)``, else None."""
    for i in range(len(p) - 1):
        a, r = p[i], p[i + 1] - p[i]
        for j in range(len(q) - 1):
            c, s = q[j], q[j + 1] - q[j]
            den = r[0] * s[1] - r[1] * s[0]
            if abs(den) < 1e-9:
                continue
            d = c - a
            t = (d[0] * s[1] - d[1] * s[0]) / den
            u = (d[0] * r[1] - d[1] * r[0]) / den
            if 0.0 <= t <= 1.0 and 0.0 <= u <= 1.0:
                return a + t * r
    return None


def clear_time(gap: float, v: float, accel: float = CLEAR_ACCEL) -> float:
    """s the ego needs to drive ``gap`` m from ``v`` m/s at ``accel`` m/s²."""
    return (math.sqrt(v * v + 2.0 * accel * max(gap, 0.0)) - v) / accel


def yield_zones(sumo: Any, net: NetworkGeometry, ego_id: str, vehicles: dict[str, tuple],
                radius: float, cache: dict,
                ego: tuple[float, float, float, float] | None = None) -> list[dict]:
    """World-frame zones (``xy``, ``radius``, ``t0``, ``t1`` s) the ego must keep out of.

    ``vehicles``: id -> (lane id, x, y, speed m/s, length m) of the perceived vehicles;
    ``ego``: its (x, y, speed, length). A zone closes ``CLEAR_TIME`` before the foe
    arrives, and earlier by the time the ego needs to leave it (``clear_time`` from its
    speed over the distance to the zone's far side): the 1.5 s horizon cannot see that a
    standing ego which enters a zone closing in 2 s is still in it then (grid6 at 1 s: it
    crept into the zone of a stream, stood in it and planned collisions)."""
    try:
        links = sumo.vehicle.getNextLinks(ego_id)
    except Exception:  # noqa: BLE001
        return []
    cur = ego_lane(sumo, ego_id)
    # (internal lane, has priority, link length m) of the next two links; on an
    # unregulated junction the crossings of the lane the ego is on still bind
    # (getNextLinks lists only the links after it)
    vias = [(lk[4], bool(lk[1]), float(lk[7]) if len(lk) > 7 else 0.0) for lk in links]
    k = net.lane_index.get(cur)
    if k is not None and net.lanes[k].junction in net.unregulated:
        vias.insert(0, (cur, True, 0.0))
    out: list[dict] = []
    dist = 0.0
    for via, prio, length in vias[:2]:
        dist += length
        if not via or via not in net.lane_index or dist > radius:
            continue
        if prio and net.lanes[net.lane_index[via]].junction not in net.unregulated:
            continue
        foes = cache.get(via)
        if foes is None:
            foes = cache[via] = _foes(sumo, net, via)
        for f, pt, s_pt in foes:
            fl = net.lanes[net.lane_index[f]]
            leave = 0.0 if ego is None else clear_time(
                math.hypot(pt[0] - ego[0], pt[1] - ego[1]) + ZONE_RADIUS + 0.5 * ego[3], ego[2])
            feeders = net.via_from.get(f, ())
            for _vid, (lane, x, y, v, ln) in vehicles.items():
                if lane != f and lane not in feeders:
                    continue
                if lane == f and project(fl.shape, fl.s, np.array([x, y]))[0] - 0.5 * ln > (
                        s_pt + ZONE_RADIUS):
                    continue  # its rear has passed the crossing: it drives away from it
                d = float(np.hypot(x - pt[0], y - pt[1]))
                vv = max(v, 0.1)
                if v < 0.5 and lane != f:
                    continue  # waiting before its stop line: not predicted to enter
                t0 = max(0.0, (d - ZONE_RADIUS - 0.5 * ln) / vv - CLEAR_TIME - leave)
                t1 = (d + ZONE_RADIUS + 0.5 * ln) / vv
                out.append({"xy": pt, "radius": ZONE_RADIUS, "t0": t0, "t1": t1})
    return out


def _foes(sumo: Any, net: NetworkGeometry, via: str) -> list[tuple[str, np.ndarray, float]]:
    """The foe lanes of internal lane ``via`` as (lane id, crossing point (2,) m, its arc
    length m along the foe lane): SUMO's internal foes, every crossing lane at an
    unregulated junction; none that leaves the same lane. Static: cached per ``via``."""
    me = net.lanes[net.lane_index[via]]
    ids = (crossing_lanes(net, via) if me.junction in net.unregulated
           else sumo.lane.getInternalFoes(via))
    out = []
    for f in ids:
        if f not in net.lane_index or _same_source(net, via, f):
            continue
        fl = net.lanes[net.lane_index[f]]
        pt = _crossing(me.shape, fl.shape)
        pt = fl.shape[-1] if pt is None else pt
        out.append((f, pt, project(fl.shape, fl.s, pt)[0]))
    return out


def _same_source(net: NetworkGeometry, a: str, b: str) -> bool:
    """Internal lanes ``a`` and ``b`` leave the same lane: they part, and a car on that
    lane is ahead of the ego or behind it, no crossing foe (SUMO lists a roundabout's
    exit and the lane on around it as foes; a car behind the exiting ego then closed the
    exit, and the ego stood in the roundabout at 1 s steps)."""
    return bool(net.via_from.get(a, set()) & net.via_from.get(b, set()))


def crossing_lanes(net: NetworkGeometry, via: str) -> list[str]:
    """The internal lanes of ``via``'s junction whose centre line crosses ``via``'s, for
    an unregulated junction: SUMO gives it no foes (``lane.getInternalFoes`` is empty) and
    its drivers cross it without yielding, so every crossing path is a foe with
    priority (grid6 at 1 s: the ego turned across a stream it did not see coming until
    it stood in its path). Merging lanes meet at their end: a foe there too."""
    me = net.lanes[net.lane_index[via]]
    return [lane.id for lane in net.lanes
            if lane.internal and lane.junction == me.junction and lane.id != via
            and _crossing(me.shape, lane.shape) is not None]


def crossing_zones(net: NetworkGeometry, route_xy: np.ndarray, persons: dict[str, str]
                   ) -> list[dict]:
    """Zones where the route crosses a crossing with a person on it (``persons``: id ->
    lane id), closed over the whole horizon."""
    out = []
    for lane in set(persons.values()):
        c = net.crossings.get(lane)
        if c is None:
            continue
        shape, width = c
        pt = _crossing(route_xy, shape)
        if pt is not None:
            out.append({"xy": pt, "radius": 0.5 * width + 0.5, "t0": 0.0, "t1": 1e9})
    return out
