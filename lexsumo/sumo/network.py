"""Network geometry read once with sumolib and cached per network file.

Holds every lane's centre polyline (world frame, m), width, speed limit and
permissions as numpy arrays plus a uniform grid over the lane segments, so that
"lanes within r of a point" costs tens of microseconds even on a city network.
The ego's route centreline built on it is :class:`lexsumo.sumo.route.RoutePath`.

Nothing here talks to a running SUMO: sumolib only parses the ``.net.xml``.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from lexsumo.driving.scene import A_LAT_COMFORT
from lexsumo.sumo.polyline import _point_seg_dist, arc_lengths, join

GRID_CELL = 25.0  # m, side of a spatial-grid cell
MIN_LANE_LENGTH = 0.5  # m, shorter (degenerate internal) lanes are ignored
# anticipatory speed profile along a route (RoutePath.speed_profile): junction turns at
# v <= sqrt(A_LAT_COMFORT R), the curve_speed rule's lateral acceleration (2.5 m/s² held
# cross's right turn at 5.4 m/s where the rule allows 5.9 and SUMO's driver turned at 10)
CURVED_LANE = 0.1  # rad, internal lanes whose shape turns less are straight pieces

#: blinker bits (TraCI VAR_SIGNALS: 1 right, 2 left) -> SUMO link directions, preferred first
TURN_DIRS: dict[int, tuple[str, ...]] = {0: ("s",), 1: ("r", "R"), 2: ("l", "L", "t")}

_CACHE: dict[tuple[str, float], NetworkGeometry] = {}


@dataclass
class LaneGeom:
    """One lane: ``shape (K, 2)`` m world, ``s (K,)`` cumulative arc length m."""

    id: str
    edge: str
    index: int
    shape: np.ndarray
    s: np.ndarray
    width: float
    speed: float
    length: float
    internal: bool
    allowed: frozenset = field(default_factory=frozenset)  # vClasses, empty = sidewalk etc.
    junction: str = ""  # internal lanes: the junction they cross


class NetworkGeometry:
    """Lane geometry + topology of one SUMO network (read-only after construction)."""

    def __init__(self, path: str | os.PathLike) -> None:
        import sumolib  # only this package imports SUMO modules

        self.path = Path(path)
        try:
            net = sumolib.net.readNet(str(self.path), withInternal=True)
        except Exception as exc:  # broken XML, wrong root element, ...
            msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise ValueError(f"{self.path}: cannot read SUMO network: {msg}") from exc
        if not net.getEdges(withInternal=True):
            raise ValueError(f"{self.path}: SUMO network has no edges")
        self.offset = np.asarray(net.getLocationOffset(), dtype=float)
        self.lanes: list[LaneGeom] = []
        self.lane_index: dict[str, int] = {}
        self.edge_lanes: dict[str, list[int]] = {}
        self.edge_next: dict[str, list[str]] = {}  # normal edge -> normal successor edges
        self.edge_allowed: dict[str, frozenset] = {}
        self._via: dict[tuple[str, str], list[str]] = {}  # (from edge, to edge) -> internal lanes
        # (from edge, to edge, internal lane) -> m, length of the connection's whole internal
        # chain (a turn split at an internal junction, e.g. before a crossing, is 2 lanes)
        self._chain_length: dict[tuple[str, str, str], float] = {}
        self.lane_function: dict[str, str] = {}  # crossing / walkingarea lane id -> function
        self.crossings: dict[str, tuple[np.ndarray, float]] = {}  # lane id -> (shape, width)
        self.via_from: dict[str, set[str]] = {}  # internal lane -> normal lanes feeding it
        self.lane_vias: dict[str, set[str]] = {}  # normal lane -> first internal lanes it feeds
        self.lane_next_edges: dict[int, set[str]] = {}  # normal lane -> next normal edges
        # lane -> [(SUMO link direction s/l/r/t/L/R, next lane: internal, else the edge's)]
        self.lane_links: dict[str, list[tuple[str, str]]] = {}
        # junction id -> paved polygon (Q, 2) m world (``junction.getShape``, >= 3 points)
        self.junction_shapes: dict[str, np.ndarray] = {
            n.getID(): np.asarray(n.getShape(), dtype=float)[:, :2] for n in net.getNodes()
            if len(n.getShape()) >= 3}
        # junctions SUMO's drivers cross without yielding (no foes, every link major)
        self.unregulated = frozenset(n.getID() for n in net.getNodes()
                                     if n.getType() == "unregulated")
        self._read_lanes(net)
        self._read_connections(net)
        self._build_grid()

    def _read_lanes(self, net: Any) -> None:
        """Lanes of every edge (internal ones included), crossings and walking areas."""
        for edge in net.getEdges(withInternal=True):
            eid = edge.getID()
            func = edge.getFunction()
            if func in ("crossing", "walkingarea"):
                for lane in edge.getLanes():
                    self.lane_function[lane.getID()] = func
                    if func == "crossing":
                        self.crossings[lane.getID()] = (
                            np.asarray(lane.getShape(), dtype=float)[:, :2], lane.getWidth())
                continue
            self.edge_lanes[eid] = []
            allowed_e: set[str] = set()
            for lane in edge.getLanes():
                shape = np.asarray(lane.getShape(), dtype=float)[:, :2]
                seg = np.linalg.norm(np.diff(shape, axis=0), axis=1)
                s = np.concatenate([[0.0], np.cumsum(seg)])
                allowed = frozenset(lane.getPermissions())
                allowed_e |= allowed
                lg = LaneGeom(
                    id=lane.getID(), edge=eid, index=lane.getIndex(), shape=shape, s=s,
                    width=float(lane.getWidth()), speed=float(lane.getSpeed()),
                    length=float(s[-1]), internal=func == "internal", allowed=allowed,
                    junction=edge.getFromNode().getID() if func == "internal" else "",
                )
                self.lane_index[lg.id] = len(self.lanes)
                self.edge_lanes[eid].append(len(self.lanes))
                self.lanes.append(lg)
            self.edge_allowed[eid] = frozenset(allowed_e)

    def _read_connections(self, net: Any) -> None:
        """Successor edges, the internal lanes between two edges, lanes feeding them."""
        for edge in net.getEdges(withInternal=False):
            eid = edge.getID()
            if eid not in self.edge_lanes:
                continue
            nxt = []
            for to_edge, conns in edge.getOutgoing().items():
                tid = to_edge.getID()
                if tid not in self.edge_lanes:
                    continue
                nxt.append(tid)
                vias: list[str] = []
                for c in conns:
                    via = c.getViaLaneID()
                    k_from = self.lane_index.get(c.getFromLane().getID())
                    if k_from is not None:
                        self.lane_next_edges.setdefault(k_from, set()).add(tid)
                    self.lane_links.setdefault(c.getFromLane().getID(), []).append(
                        (c.getDirection(), via or c.getToLane().getID()))
                    if via:
                        self.via_from.setdefault(via, set()).add(c.getFromLane().getID())
                        self.lane_vias.setdefault(c.getFromLane().getID(), set()).add(via)
                    chain: list[str] = []
                    for _ in range(8):  # follow the internal chain to the next normal edge
                        if not via or via in vias or via not in self.lane_index:
                            break
                        vias.append(via)
                        chain.append(via)
                        nxt_via = ""
                        try:
                            outs = net.getLane(via).getOutgoing()
                        except Exception:  # sumolib without that internal lane
                            outs = []
                        for c2 in outs[:1]:
                            nxt_via = c2.getViaLaneID() or ""
                            self.lane_links.setdefault(via, [(c2.getDirection(), nxt_via or
                                                              c2.getToLane().getID())])
                        via = nxt_via
                    total = sum(self.lanes[self.lane_index[v]].length for v in chain
                                if _bend(self.lanes[self.lane_index[v]].shape) >= CURVED_LANE)
                    for v in chain:
                        self._chain_length[(eid, tid, v)] = total
                self._via[(eid, tid)] = vias
            self.edge_next[eid] = nxt

    # ------------------------------------------------------------------ spatial
    def _build_grid(self) -> None:
        segs, owner = [], []
        for i, lane in enumerate(self.lanes):
            if lane.length < MIN_LANE_LENGTH or len(lane.shape) < 2:
                continue
            segs.append(np.hstack([lane.shape[:-1], lane.shape[1:]]))
            owner.append(np.full(len(lane.shape) - 1, i))
        self.seg = np.concatenate(segs) if segs else np.zeros((0, 4))  # (S, 4) x0 y0 x1 y1
        self.seg_lane = np.concatenate(owner) if owner else np.zeros(0, dtype=int)
        self.allowed_mask: dict[str, np.ndarray] = {}
        lo = np.minimum(self.seg[:, :2], self.seg[:, 2:])
        hi = np.maximum(self.seg[:, :2], self.seg[:, 2:])
        self._origin = lo.min(axis=0) if len(lo) else np.zeros(2)
        c_lo = np.floor((lo - self._origin) / GRID_CELL).astype(int)
        c_hi = np.floor((hi - self._origin) / GRID_CELL).astype(int)
        cells: dict[tuple[int, int], list[int]] = {}
        for k in range(len(self.seg)):
            for cx in range(c_lo[k, 0], c_hi[k, 0] + 1):
                for cy in range(c_lo[k, 1], c_hi[k, 1] + 1):
                    cells.setdefault((cx, cy), []).append(k)
        self._cells = {c: np.asarray(v, dtype=int) for c, v in cells.items()}
        self._near: dict[tuple, np.ndarray] = {}  # (cell box, vclass) -> segment indices

    def _mask_for(self, vclass: str) -> np.ndarray:
        m = self.allowed_mask.get(vclass)
        if m is None:
            m = np.array([vclass in ln.allowed for ln in self.lanes], dtype=bool)
            self.allowed_mask[vclass] = m
        return m

    def _candidates(self, cells: tuple[int, int, int, int], vclass: str) -> np.ndarray:
        """Sorted indices of the ``vclass`` segments in grid cells ``(x0, y0, x1, y1)``
        (inclusive); cached: an ego's query box moves by whole cells."""
        key = (cells, vclass)
        idx = self._near.get(key)
        if idx is None:
            x0, y0, x1, y1 = cells
            parts = [self._cells[(cx, cy)] for cx in range(x0, x1 + 1)
                     for cy in range(y0, y1 + 1) if (cx, cy) in self._cells]
            idx = np.unique(np.concatenate(parts)) if parts else np.zeros(0, dtype=int)
            idx = idx[self._mask_for(vclass)[self.seg_lane[idx]]]
            if len(self._near) > 4096:
                self._near.clear()
            self._near[key] = idx
        return idx

    def lanes_near(
        self, xy: np.ndarray, radius: float, vclass: str = "passenger"
    ) -> tuple[np.ndarray, np.ndarray]:
        """Lanes usable by ``vclass`` with some point within ``radius`` m of ``xy (2,)``.

        Returns ``(lane indices (n,), distances (n,) m)`` sorted by distance.
        """
        x, y = float(xy[0]), float(xy[1])
        c0 = np.floor((np.array([x, y]) - radius - self._origin) / GRID_CELL).astype(int)
        c1 = np.floor((np.array([x, y]) + radius - self._origin) / GRID_CELL).astype(int)
        idx = self._candidates((int(c0[0]), int(c0[1]), int(c1[0]), int(c1[1])), vclass)
        if len(idx) == 0:
            return np.zeros(0, dtype=int), np.zeros(0)
        d = _point_seg_dist(np.array([x, y]), self.seg[idx])
        lanes = self.seg_lane[idx]
        order = np.lexsort((d, lanes))
        lanes, d = lanes[order], d[order]
        first = np.concatenate([[True], lanes[1:] != lanes[:-1]])
        lanes, d = lanes[first], d[first]
        keep = d <= radius
        lanes, d = lanes[keep], d[keep]
        o = np.argsort(d, kind="stable")
        return lanes[o], d[o]

    # ---------------------------------------------------------------- topology
    def check_route(self, edges: list[str], what: str = "ego.route") -> None:
        """Raise ValueError naming the first unknown or disconnected edge."""
        if not edges:
            raise ValueError(f"{what}: empty route")
        for e in edges:
            if e not in self.edge_lanes or e.startswith(":"):
                raise ValueError(f"{what}: edge {e!r} is not in network {self.path.name}")
        for a, b in zip(edges[:-1], edges[1:], strict=True):
            if b not in self.edge_next.get(a, []):
                raise ValueError(f"{what}: edge {b!r} does not follow {a!r} in {self.path.name}")

    def route_lanes(self, edges: list[str], strict: bool = False) -> set[int]:
        """Lane indices whose direction matches the route: the lanes of its edges, the
        internal lanes joining consecutive edges, and the lanes of the last edge's successors.
        ``strict``: of an edge followed by another route edge only the lanes connected to it
        (the route continues from them)."""
        out: set[int] = set()
        for i, e in enumerate(edges):
            lanes = self.edge_lanes.get(e, [])
            if strict and i + 1 < len(edges):
                cont = [k for k in lanes if edges[i + 1] in self.lane_next_edges.get(k, ())]
                lanes = cont or lanes
            out.update(lanes)
        for a, b in zip(edges[:-1], edges[1:], strict=False):
            out.update(self.lane_index[v] for v in self._via.get((a, b), []))
        if edges:
            for nxt in self.edge_next.get(edges[-1], []):
                out.update(self.edge_lanes.get(nxt, []))
                out.update(self.lane_index[v] for v in self._via.get((edges[-1], nxt), []))
        return out

    def drivable_lane(self, edge: str, k: int = 0, vclass: str = "passenger") -> int:
        """Index (into ``lanes``) of the k-th lane of ``edge`` usable by vclass (clipped)."""
        ok = [i for i in self.edge_lanes[edge] if vclass in self.lanes[i].allowed]
        if not ok:
            raise ValueError(f"edge {edge!r} has no lane for vClass {vclass!r}")
        return ok[min(max(k, 0), len(ok) - 1)]

    def main_roads(self, vclass: str = "passenger", min_speed: float = 13.0,
                   min_length: float = 50.0) -> list[tuple[str, np.ndarray]]:
        """Normal edges usable by vclass with speed >= min_speed m/s and length >= min_length
        m, with their end point ``(2,)``, sorted by id (route-extension targets)."""
        cache = self.__dict__.setdefault("_main_cache", {})
        key = (vclass, min_speed, min_length)
        if key in cache:
            return cache[key]
        out = []
        for e, lanes in sorted(self.edge_lanes.items()):
            if e.startswith(":") or not lanes:
                continue
            ln = [self.lanes[i] for i in lanes if vclass in self.lanes[i].allowed]
            if ln and ln[0].speed >= min_speed and ln[0].length >= min_length:
                out.append((e, ln[0].shape[-1].copy()))
        cache[key] = out
        return out

    def turn(self, a: str, b: str) -> float:
        """Absolute heading change (rad) from the end of edge ``a`` to the start of ``b``."""
        s0 = self.lanes[self.edge_lanes[a][0]].shape
        s1 = self.lanes[self.edge_lanes[b][0]].shape
        h0 = math.atan2(s0[-1, 1] - s0[-2, 1], s0[-1, 0] - s0[-2, 0])
        h1 = math.atan2(s1[1, 1] - s1[0, 1], s1[1, 0] - s1[0, 0])
        return abs((h1 - h0 + math.pi) % (2 * math.pi) - math.pi)

    def turn_radius(self, a: str, b: str, via: str) -> float:
        """Mean radius (m) of internal lane ``via`` on the turn from edge ``a`` to ``b``:
        the length of the curved pieces of its connection's internal chain (a turn split at
        an internal junction is several lanes) over the edges' heading change, inf for a
        straight piece (a lane whose own shape turns by less than CURVED_LANE, e.g. the
        run-up of a left turn).
        Each piece's own length over the whole turn made the second piece of a split
        turn (e.g. a roundabout exit) a 3.5 m radius: 2.9 m/s."""
        lane = self.lanes[self.lane_index[via]]
        turn = self.turn(a, b)
        if _bend(lane.shape) < CURVED_LANE or turn < CURVED_LANE:
            return math.inf
        return self._chain_length.get((a, b, via), lane.length) / turn

    def junction_speed(self, a: str, b: str, a_lat: float = A_LAT_COMFORT) -> float:
        """Speed limit (m/s) through the junction from edge ``a`` to ``b``: the minimum
        over its internal lanes of min(SUMO's speed, sqrt(a_lat R)); inf without any."""
        cache = self.__dict__.setdefault("_jspeed", {})
        key = (a, b, a_lat)
        if key not in cache:
            v = math.inf
            for via in self._via.get((a, b), []):
                r = self.turn_radius(a, b, via)
                v = min(v, self.lanes[self.lane_index[via]].speed, math.sqrt(a_lat * r))
            cache[key] = v
        return cache[key]

    def next_lane(self, lane_id: str, signals: int = 0) -> LaneGeom | None:
        """The lane a vehicle on ``lane_id`` drives onto: its only link, else the one its
        blinker ``signals`` shows (TURN_DIRS; SUMO's drivers blink 7 s before a turn); None
        if unknown, both blinkers are on or no link goes the shown way."""
        links = self.lane_links.get(lane_id) or []
        if len(links) > 1:  # the links the blinker shows, in TURN_DIRS' order
            links = [lk for d in TURN_DIRS.get(signals & 3, ()) for lk in links if lk[0] == d]
        k = self.lane_index.get(links[0][1]) if links else None
        return None if k is None else self.lanes[k]

    def exit_lane(self, lane_id: str) -> str | None:
        """The normal lane an internal lane's chain leads to (None if unknown)."""
        nxt = self.next_lane(lane_id)
        while nxt is not None and nxt.internal:  # a chain ends at a normal lane
            nxt = self.next_lane(nxt.id)
        return None if nxt is None else nxt.id

    def path_ahead(self, lane_id: str, signals: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """Centre line ``(xy (K, 2), s (K,))`` of ``lane_id`` + next_lane's (<= 3), cached."""
        cache, key = self.__dict__.setdefault("_paths", {}), (lane_id, signals & 3)
        if key not in cache:
            lane = self.lanes[self.lane_index[lane_id]]
            shapes, cur = [lane.shape], self.next_lane(lane_id, signals)
            while cur is not None and len(shapes) < 4:
                shapes.append(cur.shape)
                cur = self.next_lane(cur.id, signals)
            xy = join(shapes)
            cache[key] = (lane.shape, lane.s) if len(shapes) == 1 else (xy, arc_lengths(xy))
        return cache[key]

    def straightest_next(self, edge: str, vclass: str = "passenger") -> str | None:
        """Successor of ``edge`` usable by vclass with the smallest heading change."""
        best, best_turn = None, math.inf
        a = self.lanes[self.edge_lanes[edge][0]].shape
        h0 = math.atan2(a[-1, 1] - a[-2, 1], a[-1, 0] - a[-2, 0])
        for nxt in self.edge_next.get(edge, []):
            if vclass not in self.edge_allowed.get(nxt, ()):
                continue
            b = self.lanes[self.edge_lanes[nxt][0]].shape
            h1 = math.atan2(b[1, 1] - b[0, 1], b[1, 0] - b[0, 0])
            turn = abs((h1 - h0 + math.pi) % (2 * math.pi) - math.pi)
            if turn < best_turn and turn <= 2.8:  # a U-turn is no continuation
                best, best_turn = nxt, turn
        return best


def _bend(shape: np.ndarray) -> float:
    """Total absolute heading change (rad) along a polyline ``(K, 2)``; 0 below 3 points."""
    d = np.diff(shape, axis=0)
    if len(d) < 2:
        return 0.0
    h = np.arctan2(d[:, 1], d[:, 0])
    return float(np.abs(np.remainder(np.diff(h) + math.pi, 2 * math.pi) - math.pi).sum())


def load_network(path: str | os.PathLike) -> NetworkGeometry:
    """Parse ``path`` once per process (cached by resolved path and mtime)."""
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"network file not found: {p}")
    key = (str(p.resolve()), p.stat().st_mtime)
    if key not in _CACHE:
        _CACHE[key] = NetworkGeometry(p)
    return _CACHE[key]
