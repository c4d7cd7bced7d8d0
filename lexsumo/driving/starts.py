"""Start decisions that cover the choices that matter (the planner's default starts).

``build_starts(scene, cfg, prev_u) -> (m, 2T)``, m <= ``cfg.starts``, in this order:

  1. brake straight: ``(a_min, 0)`` at every step (the paper's start; the in-lane stop);
  2. one lane-following start per drivable lane the ego could change into, by distance:
     every valid route lane (``lane_mask & lane_ok``) within ``LANE_REACH`` m of the ego,
     then the nearest valid oncoming lane (``lane_ok = 0``: the overtake) — pure pursuit
     on that lane's centre line at its speed limit (``follow_lane``);
  3. the previous plan shifted by one step (its last input repeated), when given;
  4. the remaining ``cfg.starts - m`` starts are drawn uniformly in the input box by the
     core's solver (from ``cfg.seed``), as with the default starts.

Duplicates (e.g. the same lane twice) are dropped. ``Planner.plan`` uses this set
(docs/SOLVERS.md, "Starts for the driving planner").
"""

from __future__ import annotations

from typing import Any

import numpy as np

from lexsumo.driving.dynamics import VehicleParams, step_np
from lexsumo.driving.scene import Scene

__all__ = ["LANE_REACH", "build_starts", "drivable_lanes", "follow_lane", "lane_follow_start",
           "shift_plan"]

LANE_REACH = 8.0  # m: route lanes whose centre line is at most this far from the ego


def drivable_lanes(scene: Scene, reach: float = LANE_REACH) -> list[int]:
    """Lane indices worth a start: route lanes within ``reach`` m (nearest first), then
    the nearest oncoming lane within ``reach`` m."""
    mask = np.asarray(scene.lane_mask, bool)
    ok = np.asarray(scene.lane_ok) > 0.5
    dist = np.min(np.linalg.norm(np.asarray(scene.lane_xy, np.float64), axis=-1), axis=1)
    near = mask & (dist <= reach)
    route = [int(i) for i in np.argsort(dist) if near[i] and ok[i]]
    onc = [int(i) for i in np.argsort(dist) if near[i] and not ok[i]]
    return route + onc[:1]


def follow_lane(scene: Scene, lane: int, dt: float, steps: int, p: VehicleParams,
                lookahead_s: float = 1.0, lookahead_min: float = 6.0) -> np.ndarray:
    """Pure pursuit on lane ``lane``'s centre line: ``u (2T,)`` (see ``lane_follow_start``).

    Per step the look-ahead point ``max(lookahead_min, v·lookahead_s)`` m along the lane
    from the ego's projection sets the curvature ``κ = 2 sin α / d``; δ from the bicycle's
    ``sin β / l_r``; the acceleration brings the speed to the lane's limit over the horizon.
    """
    xy = np.asarray(scene.lane_xy, np.float64)[lane]
    seg = np.diff(xy, axis=0)
    seg_len = np.linalg.norm(seg, axis=1)
    if seg_len.sum() <= 1e-6:
        return np.tile([p.a_min, 0.0], steps)
    cum = np.concatenate([[0.0], np.cumsum(seg_len)])
    v_target = min(float(np.asarray(scene.lane_speed)[lane]), p.v_max)
    s = np.array([0.0, 0.0, 0.0, float(np.asarray(scene.ego_v))])
    u = []
    for _ in range(steps):
        q = s[:2] - xy[:-1]
        t = np.clip(np.sum(q * seg, axis=1) / np.maximum(seg_len**2, 1e-12), 0.0, 1.0)
        j = int(np.argmin(np.linalg.norm(q - t[:, None] * seg, axis=1)))
        s_t = cum[j] + t[j] * seg_len[j] + max(lookahead_min, s[3] * lookahead_s)
        if s_t <= cum[-1]:
            target = np.array([np.interp(s_t, cum, xy[:, 0]), np.interp(s_t, cum, xy[:, 1])])
        else:  # beyond the lane's end: extend its last segment
            target = xy[-1] + (s_t - cum[-1]) * (seg[-1] / max(seg_len[-1], 1e-12))
        rel = target - s[:2]
        kappa = 2.0 * np.sin(np.arctan2(rel[1], rel[0]) - s[2]) / max(float(np.hypot(*rel)),
                                                                       1e-6)
        beta = np.arcsin(np.clip(kappa * p.l_r, -1.0, 1.0))
        delta = float(np.clip(np.arctan(np.tan(beta) * (p.l_f + p.l_r) / p.l_r),
                              -p.delta_max, p.delta_max))
        a = float(np.clip((v_target - s[3]) / (steps * dt), p.a_min, p.a_max))
        u.extend([a, delta])
        s = step_np(s, a, delta, dt, p, libm=False)
    return np.asarray(u, np.float64)


def lane_follow_start(scene: Scene, dt: float, steps: int, p: VehicleParams,
                      lookahead_s: float = 1.0, lookahead_min: float = 6.0) -> np.ndarray:
    """A deterministic start ``u (2T,)``: follow the route lane nearest the ego.

    Pure pursuit on the centre line of the nearest lane matching the route (any lane if
    none does): per step, the look-ahead point ``max(lookahead_min, v·lookahead_s)`` m
    along the lane from the ego's projection sets the path curvature
    ``κ = 2 sin α / d`` (α its bearing, d its distance), the CoM-curvature of the
    bicycle ``sin β / l_r`` gives δ; the acceleration brings the speed to the lane's
    limit (capped by v_max) over the horizon. Brake straight if there is no lane.
    """
    mask = np.asarray(scene.lane_mask, bool)
    ok = mask & (np.asarray(scene.lane_ok) > 0.5)
    sel = ok if ok.any() else mask
    brake = np.tile([p.a_min, 0.0], steps)
    if not sel.any():
        return brake
    xy_all = np.asarray(scene.lane_xy, np.float64)
    dist0 = np.where(sel, np.min(np.linalg.norm(xy_all, axis=-1), axis=1), np.inf)
    lane = int(np.argmin(dist0))
    return follow_lane(scene, lane, dt, steps, p, lookahead_s, lookahead_min)


def shift_plan(prev_u: Any, steps: int) -> np.ndarray:
    """The previous plan ``(T, 2)`` or ``(2T,)`` advanced one step: ``(2T,)``, last input
    repeated."""
    u = np.asarray(prev_u, np.float64).reshape(steps, 2)
    return np.concatenate([u[1:], u[-1:]]).reshape(-1)


def build_starts(scene: Scene, cfg: Any, prev_u: Any = None) -> np.ndarray:
    """Starts ``(m, 2T)``, ``1 <= m <= cfg.starts``, for a ``PlannerConfig`` ``cfg`` on the
    (lane-windowed) local ``scene``; ``prev_u`` the previous plan or None (module doc)."""
    T, p = cfg.steps, cfg.vehicle
    lo = np.tile([p.a_min, -p.delta_max], T)
    hi = np.tile([p.a_max, p.delta_max], T)
    out = [np.tile([p.a_min, 0.0], T)]
    if cfg.starts == 1:  # brake only: no lane is followed (0.5 ms of numpy per plan saved)
        return np.stack(out)
    cands: list[Any] = [lambda i=i: follow_lane(scene, i, cfg.dt, T, p)
                        for i in drivable_lanes(scene)]
    if prev_u is not None:
        cands.append(lambda: np.clip(shift_plan(prev_u, T), lo, hi))
    for make in cands:  # built only while starts remain
        if len(out) >= cfg.starts:
            break
        c = make()
        if all(np.max(np.abs(c - o)) > 1e-9 for o in out):
            out.append(c)
    return np.stack(out)
