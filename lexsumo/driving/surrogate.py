"""Surrogate safety measures of one Scene (numpy, host side): time to collision.

``ttc(scene, length, width) -> float`` s: the smallest time until the ego's front bumper
reaches the rear of an agent ahead in its corridor, both keeping their velocities (the
leader-follower TTC of SUMO's SSM device and of nuPlan's metrics). An agent counts when
its centre is ahead of the ego's (local ``x > 0``) and the two footprints overlap
laterally (``|y| < (w_ego + w_agent) / 2``); the gap is bumper to bumper
``x - (l_ego + l_agent) / 2``; the closing speed ``ego_v - v_agent,x``. ``inf`` when no
agent is closing in; 0 when a footprint already overlaps.
"""

from __future__ import annotations

import math

import numpy as np

from lexsumo.driving.scene import Scene

__all__ = ["ttc"]


def ttc(scene: Scene, length: float, width: float) -> float:
    """Time to collision s of the ego (``length`` x ``width`` m) in ``scene`` (module doc)."""
    mask = np.asarray(scene.agent_mask, bool)
    xy = np.asarray(scene.agent_xy, np.float64)
    half_w = 0.5 * (width + np.asarray(scene.agent_width, np.float64))
    ahead = mask & (xy[:, 0] > 0.0) & (np.abs(xy[:, 1]) < half_w)
    if not ahead.any():
        return math.inf
    gap = xy[ahead, 0] - 0.5 * (length + np.asarray(scene.agent_length, np.float64)[ahead])
    if (gap <= 0.0).any():
        return 0.0
    closing = float(np.asarray(scene.ego_v)) - np.asarray(scene.agent_vel, np.float64)[ahead, 0]
    with np.errstate(divide="ignore"):
        t = np.where(closing > 1e-9, gap / np.maximum(closing, 1e-12), np.inf)
    return float(t.min())
