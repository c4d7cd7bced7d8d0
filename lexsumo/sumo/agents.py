"""Agents around the ego from SUMO's context subscription results (world frame).

The subscribed variables (:func:`vehicle_vars`, :func:`person_vars`) and their reading
into :class:`Agent` records: a vehicle's position is its FRONT bumper (converted to the
footprint centre), a person's its body centre.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from lexsumo.driving.scene import KIND_PEDESTRIAN, KIND_VEHICLE, EgoState
from lexsumo.sumo import lanes as lanegraph
from lexsumo.sumo.convert import yaw_from_angle
from lexsumo.sumo.footprints import lane_velocity
from lexsumo.sumo.network import NetworkGeometry

__all__ = ["Agent", "person_vars", "read_agents", "vehicle_vars"]

PERSON_MASS = 75.0  # kg
PERSON_SIZE = 0.5  # m, footprint side used when SUMO reports a smaller person
MASS_BY_VCLASS = {
    "passenger": 1500.0, "taxi": 1500.0, "private": 1500.0, "evehicle": 1600.0,
    "delivery": 3500.0, "truck": 12000.0, "trailer": 20000.0, "bus": 12000.0,
    "coach": 14000.0, "tram": 40000.0, "rail_urban": 40000.0, "motorcycle": 250.0,
    "moped": 120.0, "bicycle": 90.0, "emergency": 3000.0, "army": 5000.0,
}
DEFAULT_MASS = 1500.0


def vehicle_vars(tc: Any) -> list[int]:
    """The vehicle context subscription's variables (``tc``: the module's constants)."""
    return [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_LENGTH, tc.VAR_WIDTH,
            tc.VAR_VEHICLECLASS, tc.VAR_LANE_ID, tc.VAR_LANEPOSITION, tc.VAR_SIGNALS]


def person_vars(tc: Any) -> list[int]:
    """The person context subscription's variables. No VAR_LENGTH/VAR_WIDTH: libsumo
    1.28 files them under the person's type id in context results; the Scene uses
    PERSON_SIZE instead."""
    return [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_LANE_ID, tc.VAR_VEHICLE]


@dataclass
class Agent:
    """One perceived agent, world frame: footprint centre m, heading rad, velocity m/s."""

    id: str
    x: float
    y: float
    heading: float
    vx: float
    vy: float
    length: float
    width: float
    mass: float
    kind: int
    dist: float = 0.0
    lane: str = ""  # SUMO lane id ("" unknown)
    on_road: float = -1.0  # persons: 1 road / crossing, 0 sidewalk, -1 unknown


def read_agents(res: dict, tc: Any, ego_id: str, ego: EgoState, t: float, keep: int | None,
                prev_person: dict[str, tuple[float, float, float]], net: NetworkGeometry,
                horizon: float) -> tuple[list[Agent], int, dict, list]:
    """The agents of the context subscription results ``res`` (world frame), nearest
    first (the first ``keep``, all if None): ``(agents, count of all, persons' (t, x, y)
    for the next call, vehicles' (lane, lane position m, speed m/s, length m))``.

    A vehicle's lane-following velocity (:func:`lane_velocity` over ``horizon`` s) and a
    person's ``on_road`` are computed for the kept ones only; a person's velocity is the
    finite difference to ``prev_person`` when it has one; persons inside a vehicle are
    dropped."""
    k_pos, k_class = tc.VAR_POSITION, tc.VAR_VEHICLECLASS
    out: list[Agent] = []
    lazy: dict[str, tuple] = {}  # vehicle id -> _lane_velocity's arguments
    occ: list[tuple[str, float, float, float]] = []
    seen: dict[str, tuple[float, float, float]] = {}
    for aid, r in res.items():
        if aid == ego_id or k_pos not in r:
            continue
        px, py = r[k_pos][:2]
        yaw = yaw_from_angle(r[tc.VAR_ANGLE])
        c, s = math.cos(yaw), math.sin(yaw)
        speed = r[tc.VAR_SPEED]
        lane_id = r.get(tc.VAR_LANE_ID, "")
        if k_class in r:  # a vehicle: front bumper -> centre (convert.centre_from_front)
            length, width = r[tc.VAR_LENGTH], r[tc.VAR_WIDTH]
            x, y = px - 0.5 * length * c, py - 0.5 * length * s
            vx, vy = speed * c, speed * s
            lazy[aid] = (lane_id, r.get(tc.VAR_LANEPOSITION), speed, (vx, vy),
                         int(r.get(tc.VAR_SIGNALS, 0)))
            occ.append((lane_id, r.get(tc.VAR_LANEPOSITION, 0.0), speed, length))
            mass = MASS_BY_VCLASS.get(r[k_class], DEFAULT_MASS)
            kind = KIND_VEHICLE
        else:  # a person: position is the body centre
            if r.get(tc.VAR_VEHICLE, ""):
                continue  # riding in a vehicle: not a pedestrian
            x, y = px, py
            prev = prev_person.get(aid)
            if prev is not None and t - prev[0] > 1e-9:
                vx, vy = (x - prev[1]) / (t - prev[0]), (y - prev[2]) / (t - prev[0])
            else:
                vx, vy = speed * c, speed * s
            seen[aid] = (t, x, y)
            length = width = PERSON_SIZE
            mass, kind = PERSON_MASS, KIND_PEDESTRIAN
        d = math.hypot(x - ego.x, y - ego.y)
        out.append(Agent(aid, x, y, yaw, vx, vy, length, width, mass, kind, d, lane_id))
    out.sort(key=lambda a: (a.dist, a.id))
    n = len(out)
    out = out if keep is None else out[:keep]
    for a in out:
        if a.kind == KIND_VEHICLE:
            a.vx, a.vy = lane_velocity(net, horizon, *lazy[a.id])
        else:
            a.on_road = lanegraph.person_on_road(net, a.lane, np.array([a.x, a.y]))
    return out, n, seen, occ
