"""Route keeping for the ego: extend a short demand route as the ego drives it.

:class:`RouteExtender` keeps at least ``EXTEND_AHEAD`` m of route ahead of the ego
(``EgoController(extend_route=True)``), by SUMO's router or, failing that, the
straightest permitted successor edges.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from lexsumo.driving.scene import EgoState
from lexsumo.sumo.network import NetworkGeometry, RoutePath

EXTEND_AHEAD = 150.0  # m of route kept ahead of the ego when extend_route is on
MAX_ROUTE_TURN = 1.2  # rad: sharper turns (and U-turns) are not taken by route extensions;
# OSM junction turns are tighter than the bicycle's ~5 m turning radius and the Scene
# has no junction area, so the min-rank decision there is to stop (see docs/SUMO.md)


class RouteExtender:
    """Extends the route of vehicle ``ego_id``; one per controller (it counts attempts)."""

    def __init__(self, sumo: Any, net: NetworkGeometry, ego_id: str, vclass: str) -> None:
        self.sumo = sumo
        self.net = net
        self.ego_id = ego_id
        self.vclass = vclass
        self._n_ext = 0

    def extend(self, route: RoutePath, state: EgoState | None) -> RoutePath | None:
        """Keep at least EXTEND_AHEAD m of route ahead; the new route (already given to
        SUMO with ``vehicle.setRoute``) or None when the route is kept as it is.

        SUMO's router (``simulation.findRoute``) from the ego's current edge to a main
        road 200-2000 m ahead, nearest the network's centre first, without U-turns, replaces the
        route's tail, so a demand route that ends at the network's fringe is diverted
        before its dead end; failing that, the straightest permitted successor edges are
        appended. The route up to the current edge is kept, so ``route_s`` continues."""
        if route.length - route._last_s >= EXTEND_AHEAD:
            return None
        v = self.sumo.vehicle
        cur = v.getRoadID(self.ego_id)
        if cur.startswith(":") or cur not in route.edges:
            return None  # SUMO refuses a new route on a junction-internal lane: next step
        k = len(route.edges) - 1 - route.edges[::-1].index(cur)
        tail = self._routed_tail(cur, state)
        if tail:
            edges = route.edges[:k] + tail
        else:
            edges = list(route.edges)
            while True:
                nxt = self.net.straightest_next(edges[-1], self.vclass)
                if nxt is None or len(edges) - k > 50:
                    break
                edges.append(nxt)
                probe = RoutePath(self.net, edges, route.lane_k, self.vclass)
                if probe.length - route._last_s >= EXTEND_AHEAD:
                    break
        if edges == route.edges:
            return None
        v.setRoute(self.ego_id, edges[k:])
        return RoutePath(self.net, edges, route.lane_k, self.vclass, last_s=route._last_s)

    def _routed_tail(self, cur: str, state: EgoState | None) -> list[str]:
        """Edges from ``cur`` to a main road ahead, by SUMO's router ([] if none)."""
        assert state is not None
        p = np.array([state.x, state.y])
        h = np.array([math.cos(state.yaw), math.sin(state.yaw)])
        centre = self.net.seg[:, :2].mean(axis=0) if len(self.net.seg) else p
        cands = [(float(np.hypot(*(q - centre))), e) for e, q in self.net.main_roads(self.vclass)
                 if 200.0 <= float(np.hypot(*(q - p))) <= 2000.0
                 and float(np.dot(q - p, h)) > 0.0 and e != cur]
        # targets near the network's centre first: routes there stay inside the network
        cands = [e for _, e in sorted(cands)]
        if not cands:
            return []
        start = self._n_ext % min(len(cands), 3)
        self._n_ext += 1
        for e in (cands[start:] + cands[:start])[:40]:
            try:
                edges = list(self.sumo.simulation.findRoute(cur, e).edges)
            except Exception:  # noqa: BLE001 - unreachable target
                continue
            if len(edges) >= 2 and edges[0] == cur:
                try:
                    self.net.check_route(edges)
                except ValueError:
                    continue
                if max(self.net.turn(a, b) for a, b in zip(edges[:-1], edges[1:],
                                                         strict=False)) > MAX_ROUTE_TURN:
                    continue  # no U-turns: the ego cannot turn on the spot
                return edges
        return []
