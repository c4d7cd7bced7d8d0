"""The ego's route centreline on the network: arc length, projection, speed profile.

:class:`RoutePath` is used for the goal point, the anticipatory speed limit,
arrival detection and route extension. World frame, m; speeds m/s.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from lexsumo.driving.scene import A_LAT_COMFORT
from lexsumo.sumo.network import NetworkGeometry
from lexsumo.sumo.polyline import arc_lengths, join, point_at, project

B_COMFORT = 2.5  # m/s², comfortable deceleration towards a lower limit ahead
LOOKAHEAD = 80.0  # m of route ahead considered
PROFILE_DS = 0.5  # m, sample spacing of the profile
SIGHT_DECEL = 6.0  # m/s², the braking that sets the speed on sight (``v_sight``): a_min
SIGHT_RADIUS_MAX = 150.0  # m: the radius grows at most to this (41.6 m/s on sight)


def turn_a_lat(config: Any) -> float:
    """m/s², the lateral acceleration of the route's anticipated turn speeds: the planner
    config's ``curve_speed`` rule's ``a_lat_max`` (``rule_params`` included), else
    ``A_LAT_COMFORT`` (no such rule, or a planner without a PlannerConfig)."""
    get = getattr(config, "rule_param", None)
    v = get("curve_speed", "a_lat_max") if get is not None else None
    return A_LAT_COMFORT if v is None else float(v)


def v_sight(radius: float, length: float) -> float:
    """m/s: driving on sight (StVO §3 (1)), able to stop at ``SIGHT_DECEL`` within the
    perception ``radius`` m (less the ego's ``length`` + 1 m). At 27 m/s on A10KW a slow
    leader appeared 60 m ahead and the ego, braking hard, swerved into the next lane."""
    return math.sqrt(2.0 * SIGHT_DECEL * max(radius - length - 1.0, 1.0))


def sight_radius(radius: float, route: RoutePath, length: float, v_max: float) -> float:
    """The perception radius m: at least ``radius``, grown (up to ``SIGHT_RADIUS_MAX``)
    until :func:`v_sight` reaches the fastest lane speed on ``route`` (at most the ego's
    ``v_max`` m/s). With 60 m alone the ego could not go above 25.5 m/s: on the wheel's
    ramp game (120 km/h) it drove 0.76x the distance of SUMO's driver on the same ego."""
    v = min(max((route.net.lanes[k].speed for _, k, _, _ in route.edge_spans), default=0.0),
            v_max)
    return max(float(radius), min(v * v / (2.0 * SIGHT_DECEL) + length + 2.0,
                                  SIGHT_RADIUS_MAX))


class RoutePath:
    """Centreline of a route (a drivable lane per edge plus the internal lanes between).

    ``xy (K, 2)`` m world, ``s (K,)`` arc length. ``project`` tracks the ego's arc
    length monotonically (a window around the last value) so loops cannot jump.
    """

    def __init__(self, net: NetworkGeometry, edges: list[str], lane_k: int = 0,
                 vclass: str = "passenger", last_s: float = 0.0) -> None:
        self.net, self.vclass, self.lane_k = net, vclass, lane_k
        self.edges: list[str] = []
        self.xy = np.zeros((0, 2))
        self.s = np.zeros(0)
        self.edge_spans: list[tuple[str, int, float, float]] = []
        self.junction_spans: list[tuple[str, str, float, float]] = []
        self._last_s = last_s
        self._seg, self._seg_of = np.zeros((0, 4)), None  # xy's segments (project)
        self.extend(edges)

    def extend(self, edges: list[str]) -> None:
        """Append ``edges`` (already checked to be connected) to the centreline.

        Also records where each piece lies on it: ``edge_spans`` ``(edge, lane index, s0,
        s1)`` per edge and ``junction_spans`` ``(from edge, to edge, s0, s1)`` from the end
        of one edge's lane to the start of the next (used by :meth:`speed_profile`)."""
        pieces = [self.xy] if len(self.xy) else []
        s_end = self.length if len(self.xy) else 0.0
        last = self.xy[-1] if len(self.xy) else None
        prev = self.edges[-1] if self.edges else None
        for e in edges:
            j0 = s_end
            if prev is not None:
                for v in self.net._via.get((prev, e), [])[:1]:
                    lv = self.net.lanes[self.net.lane_index[v]]
                    s_end += float(np.hypot(*(lv.shape[0] - last))) + lv.length
                    last = lv.shape[-1]
                    pieces.append(lv.shape)
            k = self.net.drivable_lane(e, self.lane_k, self.vclass)
            lane = self.net.lanes[k]
            s0 = s_end + (float(np.hypot(*(lane.shape[0] - last))) if last is not None else 0.0)
            if prev is not None:
                self.junction_spans.append((prev, e, j0, s0))
            pieces.append(lane.shape)
            s_end, last = s0 + lane.length, lane.shape[-1]
            self.edge_spans.append((e, k, s0, s_end))
            self.edges.append(e)
            prev = e
        xy = join(pieces)
        if len(xy) == 1:
            xy = np.vstack([xy, xy + [0.01, 0.0]])
        self.xy, self.s = xy, arc_lengths(xy)

    def speed_profile(self, a_lat: float = A_LAT_COMFORT, b: float = B_COMFORT,
                      lookahead: float = LOOKAHEAD, ds: float = PROFILE_DS
                      ) -> tuple[np.ndarray, np.ndarray]:
        """Anticipatory speed limit along the route: ``(s (N,), v_eff (N,))`` m, m/s.

        ``v_lim(s)`` is the speed of the edge's lane, and on a junction span
        ``min(SUMO's internal-lane speeds, sqrt(a_lat R))`` over its internal lanes
        (:meth:`NetworkGeometry.turn_radius`). ``v_eff(s) = min over s' in [s, s +
        lookahead] of sqrt(v_lim(s')² + 2 b (s' - s))``: the fastest speed from which a
        comfortable deceleration ``b`` still meets every limit ahead."""
        n = int(math.ceil(self.length / ds)) + 1
        grid = np.arange(n) * ds
        vlim = np.full(n, np.inf)
        for _, k, s0, s1 in self.edge_spans:
            sel = (grid >= s0 - 1e-9) & (grid <= s1 + 1e-9)
            vlim[sel] = np.minimum(vlim[sel], self.net.lanes[k].speed)
        for a, e, s0, s1 in self.junction_spans:
            v = self.net.junction_speed(a, e, a_lat)
            if math.isfinite(v):
                sel = (grid >= s0 - 1e-9) & (grid <= s1 + 1e-9)
                if not sel.any():  # a span shorter than ds: the nearest sample
                    sel = np.abs(grid - 0.5 * (s0 + s1)) == np.abs(grid - 0.5 * (s0 + s1)).min()
                vlim[sel] = np.minimum(vlim[sel], v)
        w = int(round(lookahead / ds))
        cost = np.concatenate([vlim**2 + 2.0 * b * grid, np.full(w, np.inf)])
        win = np.lib.stride_tricks.sliding_window_view(cost, w + 1)[:n].min(axis=1)
        v_eff = np.sqrt(np.maximum(win - 2.0 * b * grid, 0.0))
        return grid, v_eff

    @property
    def length(self) -> float:
        return float(self.s[-1])

    def project(self, p: np.ndarray, window: float = 60.0) -> tuple[float, float]:
        """Arc length and lateral offset of ``p``, searched near the last projection."""
        lo = np.searchsorted(self.s, self._last_s - window) - 1
        hi = np.searchsorted(self.s, self._last_s + window) + 2
        lo, hi = max(int(lo), 0), min(int(hi), len(self.s))
        if hi - lo < 2:
            lo, hi = 0, len(self.s)
        if self._seg_of is not self.xy:  # xy is replaced by extend
            self._seg, self._seg_of = np.hstack([self.xy[:-1], self.xy[1:]]), self.xy
        s_loc, lat = project(self.xy[lo:hi], self.s[lo:hi], p, self._seg[lo:hi - 1])
        self._last_s = s_loc
        return s_loc, lat

    def point(self, pos: float) -> np.ndarray:
        """World point ``(2,)`` on the centreline at arc length ``pos`` (clipped)."""
        return point_at(self.xy, self.s, pos)[:2]
