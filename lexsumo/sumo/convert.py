"""SUMO pose <-> lexsumo pose: the one definition of both conventions.

* SUMO's vehicle position is its FRONT bumper centre; lexsumo's (``EgoState``, Scene
  agents) is the footprint centre: ``centre = front - length/2 · (cos ψ, sin ψ)``.
* SUMO angles are navigational degrees (0 = north, clockwise); lexsumo's yaw ψ is rad
  CCW from +x: ``ψ = radians(90 - angle)``.

:func:`rebase_scene` re-expresses a local-frame Scene in the frame of a later ego pose
and :func:`sub_scene` adds the lanes there (the controller's re-plans inside a SUMO step
longer than ``planner.dt``);
:func:`schedule` relates SUMO's step to the planner's.
"""

from __future__ import annotations

import math
import warnings
from typing import Any

import numpy as np

from lexsumo.driving.scene import EgoState, Scene, world_to_local


def yaw_from_angle(angle_deg: float) -> float:
    """SUMO navigational degrees -> yaw rad CCW from +x, wrapped to (-pi, pi]."""
    return math.remainder(math.radians(90.0 - angle_deg), 2 * math.pi)


def angle_from_yaw(yaw: float) -> float:
    """yaw rad CCW from +x -> SUMO navigational degrees in [0, 360)."""
    return (90.0 - math.degrees(yaw)) % 360.0


def centre_from_front(fx: float, fy: float, yaw: float, length: float) -> tuple[float, float]:
    """Footprint centre (m) of a vehicle whose front bumper is at ``(fx, fy)`` m."""
    return fx - 0.5 * length * math.cos(yaw), fy - 0.5 * length * math.sin(yaw)


def ego_from_sumo(position: tuple[float, ...], angle_deg: float, speed: float,
                  length: float) -> EgoState:
    """``EgoState`` (centre m, yaw rad, m/s) from SUMO's front bumper ``position`` m,
    navigational ``angle_deg`` and ``speed`` m/s of a vehicle ``length`` m long."""
    fx, fy = position[:2]
    yaw = yaw_from_angle(angle_deg)
    x, y = centre_from_front(fx, fy, yaw, length)
    return EgoState(x, y, yaw, float(speed))


def sumo_from_ego(st: EgoState, length: float) -> tuple[float, float, float]:
    """SUMO's ``(front x m, front y m, angle deg)`` for the centre pose ``st``."""
    fx = st.x + 0.5 * length * math.cos(st.yaw)
    fy = st.y + 0.5 * length * math.sin(st.yaw)
    return fx, fy, angle_from_yaw(st.yaw)


def local_pose(ref: EgoState, x: float, y: float, yaw: float) -> tuple[float, float, float]:
    """World pose ``(x m, y m, yaw rad)`` in the local frame of ``ref`` (yaw wrapped)."""
    c, s = math.cos(ref.yaw), math.sin(ref.yaw)
    dx, dy = x - ref.x, y - ref.y
    return c * dx + s * dy, -s * dx + c * dy, math.remainder(yaw - ref.yaw, 2 * math.pi)


def rebase_scene(scene: Scene, pose: tuple[float, float, float], v: float,
                 tau: float) -> Scene:
    """``scene`` (local frame of the ego at time 0) seen from the ego at ``pose = (x m,
    y m, yaw rad)`` of that frame, ``tau`` s later, at speed ``v`` m/s: lanes and goal
    moved rigidly, agents advanced by their constant-velocity prediction (``agent_xy +
    tau · agent_vel``) and then moved, stop lines and junction polygons moved,
    right-of-way zones moved with
    their time windows shifted by ``tau`` (a window already over is dropped); padded rows
    stay zero. Lane speeds are kept."""
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    rot = np.array([[c, -s], [s, c]])  # p_new = (p_old - (x, y)) @ rot

    def move(p: np.ndarray) -> np.ndarray:
        return (np.asarray(p, dtype=np.float64) - np.array([x, y])) @ rot

    lm, am = scene.lane_mask, scene.agent_mask
    lane_xy = move(scene.lane_xy) * lm[:, None, None]
    agent_xy = move(scene.agent_xy + tau * scene.agent_vel) * am[:, None]
    agent_vel = (scene.agent_vel @ rot) * am[:, None]
    head = np.where(am, np.remainder(scene.agent_heading - yaw + np.pi, 2 * np.pi) - np.pi,
                    scene.agent_heading)
    out = scene._replace(lane_xy=lane_xy, agent_xy=agent_xy, agent_vel=agent_vel,
                         agent_heading=head, goal_xy=move(scene.goal_xy),
                         ego_v=np.asarray(v, dtype=np.float64))
    if hasattr(scene, "stop_xy"):  # traffic rulebook fields
        sm = scene.stop_half_width > 0
        out = out._replace(stop_xy=move(scene.stop_xy) * sm[:, None],
                           stop_heading=np.where(sm, scene.stop_heading - yaw, 0.0))
    if hasattr(scene, "area_xy"):  # junction polygons: rigid
        out = out._replace(area_xy=move(scene.area_xy) * scene.area_mask[:, None, None])
    if hasattr(scene, "zone_xy"):
        zm = scene.zone_mask & (scene.zone_t1 - tau > 0)
        out = out._replace(zone_xy=move(scene.zone_xy) * zm[:, None], zone_mask=zm,
                           zone_t0=np.where(zm, np.maximum(scene.zone_t0 - tau, 0.0), 0.0),
                           zone_t1=np.where(zm, scene.zone_t1 - tau, 0.0))
    return out


def schedule(dt: float, plan_dt: float, replan_every: int | None, warn: bool = True
             ) -> tuple[int, int]:
    """``(substeps, replan_every)`` for SUMO step ``dt`` s and planner step ``plan_dt``
    s (see the module doc); warns once (``warn``: the ``sumo`` method makes no plans)
    when ``dt`` is neither a multiple nor a divisor of ``plan_dt``."""
    r = plan_dt / dt if dt <= plan_dt else dt / plan_dt
    if warn and abs(r - round(r)) > 1e-6:
        warnings.warn(f"SUMO step {dt:g} s is neither a multiple nor a divisor of the "
                      f"planner step {plan_dt:g} s: plans are made every "
                      f"{f'{max(1, round(r))} SUMO steps' if dt <= plan_dt else 'sub-step'}",
                      RuntimeWarning, stacklevel=3)
    n = 1 if dt <= plan_dt + 1e-9 else int(math.ceil(dt / plan_dt - 1e-9))
    if replan_every is None:
        replan_every = 1 if n > 1 else max(1, int(round(plan_dt / dt)))
    return n, int(replan_every)


def sub_scene(perception: Any, scene: Scene, st: EgoState, cur: EgoState, tau: float
              ) -> Scene:
    """``scene`` (perceived at ``st``) re-expressed at the sub-step state ``cur``, ``tau``
    s later (:func:`rebase_scene`), with ``perception``'s lanes around ``cur`` (network
    geometry, no SUMO read) and the route lanes' anticipatory limit at ``cur``'s arc
    length; ``perception`` a :class:`lexsumo.sumo.perceive.Perception`."""
    sub = perception.keep_followers(
        rebase_scene(scene, local_pose(st, cur.x, cur.y, cur.yaw), cur.v, tau))
    xy = np.array([cur.x, cur.y])
    s_sub, _ = perception.route.project(xy)
    lw = perception._lanes_world(xy, cur.yaw)
    return sub._replace(lane_xy=world_to_local(cur, lw["xy"]) * lw["mask"][:, None, None],
                        lane_width=lw["width"].copy(), lane_ok=lw["ok"].copy(),
                        lane_speed=perception.route_speed(lw, s_sub),
                        lane_mask=lw["mask"].copy())
