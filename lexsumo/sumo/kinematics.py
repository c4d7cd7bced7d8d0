"""The ego's own motion in the SUMO loop: vehicle parameters and the bicycle integrator.

``bicycle_step`` is ``lexsumo.driving.dynamics.step`` in plain numpy, used by
:class:`lexsumo.sumo.controller.EgoController` once per SUMO step.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np


def _vehicle_params(planner: Any) -> Any:
    from lexsumo.driving.dynamics import VehicleParams

    for obj in (planner, getattr(planner, "config", None)):
        for name in ("params", "vehicle"):
            p = getattr(obj, name, None)
            if isinstance(p, VehicleParams):
                return p
            if isinstance(p, dict):
                return VehicleParams.from_dict(p)
    return VehicleParams()


def bicycle_step(s: np.ndarray, a: float, delta: float, dt: float, params: Any) -> np.ndarray:
    """``lexsumo.driving.dynamics.step`` in plain numpy (same exact integration, ~20x cheaper
    per call than a jitted JAX call): state ``s (4,)`` after holding ``(a, δ)`` for dt."""
    from lexsumo.driving.dynamics import _A_EPS

    x, y, yaw, v0 = (float(c) for c in s)
    vmax = params.v_max

    def g(w: float) -> float:  # antiderivative of clip(w, 0, v_max)
        if w <= 0.0:
            return 0.0
        return 0.5 * w * w if w <= vmax else 0.5 * vmax * vmax + vmax * (w - vmax)

    v1 = v0 + a * dt
    small = abs(a) < _A_EPS
    dist = min(max(v0 + 0.5 * a * dt, 0.0), vmax) * dt if small else (g(v1) - g(v0)) / a
    beta = math.atan(params.l_r / (params.l_f + params.l_r) * math.tan(delta))
    dyaw = math.sin(beta) / params.l_r * dist
    chord = dist * float(np.sinc(dyaw / (2.0 * math.pi)))
    ang = yaw + beta + 0.5 * dyaw
    return np.array([x + chord * math.cos(ang), y + chord * math.sin(ang), yaw + dyaw,
                     min(max(v1, 0.0), vmax)])


def make_integrator(params: Any, dt: float) -> Any:
    """``f(state (4,), u (2,)) -> state (4,)``: exact bicycle step over ``dt`` s."""
    return lambda s, u: bicycle_step(s, float(u[0]), float(u[1]), float(dt), params)
