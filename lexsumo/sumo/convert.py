"""SUMO pose <-> lexsumo pose: the one definition of both conventions.

* SUMO's vehicle position is its FRONT bumper centre; lexsumo's (``EgoState``, Scene
  agents) is the footprint centre: ``centre = front - length/2 · (cos ψ, sin ψ)``.
* SUMO angles are navigational degrees (0 = north, clockwise); lexsumo's yaw ψ is rad
  CCW from +x: ``ψ = radians(90 - angle)``.
"""

from __future__ import annotations

import math

from lexsumo.driving.scene import EgoState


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
