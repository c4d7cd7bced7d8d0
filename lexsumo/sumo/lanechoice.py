"""Tactical lane choice for speed: SUMO's speed-gain lane change, as a lane preference.

The rulebook alone never changes lanes for progress: a change crosses between two centre
lines, which ``lane_centering`` (ranked above ``progress_rate``) forbids, so the ego
queues behind a long line where SUMO's driver moves to the shorter queue next to it (the
wheel's ``bs3d`` at 1 s: 65 m against SUMO's 103 m in 60 s). Ranking progress above
centering instead made the ego weave between lanes (fkk_in and fokr_bs_demo at the
collision rank in ~30 % of steps).

:class:`SpeedGain` makes the choice outside the rulebook, as SUMO's LC2013 model does, and
hands it to the rulebook as lane levels: the chosen lane becomes the route lane
(``LANE_ROUTE``), the lane the ego leaves ``LANE_SLOW`` (drivable; ``route_lane`` pulls
off it, ranked above ``lane_centering``), the edge's other route lanes ``LANE_USABLE``.
Every rule above ``route_lane`` (collision, safe distance, lights) still decides whether
and how the change happens.

A lane's expected speed is ``min(v_max, v_leader + max(0, gap - MIN_GAP) / CLOSE_TIME)``
(m/s; ``gap`` m from the ego's front to its leader's back on that lane of the ego's edge,
``v_max`` the lane's limit without a leader). The ego changes to an adjacent route lane
whose expected speed beats its own lane's by ``GAIN`` m/s for ``PERSIST`` s (a gain g >
``2 GAIN``: for ``PERSIST · 2 GAIN / g`` s), when the
target lane has room beside the ego and at least ``ROOM_AHEAD`` m of the edge remain; the
choice is kept ``HOLD`` s at least and dropped once the ego is in the target lane, the
gain falls below half, or the target lane is no longer a route lane.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from lexsumo.driving.scene import LANE_ROUTE, LANE_SLOW, LANE_USABLE
from lexsumo.sumo.network import NetworkGeometry

__all__ = ["SpeedGain", "expected_speed"]

GAIN = 2.0  # m/s of expected speed a change must gain
PERSIST = 1.0  # s the gain must last before the change is chosen
HOLD = 3.0  # s a choice is kept at least
MIN_GAP = 2.5  # m, a standing queue's gap (SUMO's default minGap)
CLOSE_TIME = 4.0  # s to close the gap to a leader (the expected-speed estimate)
ROOM_AHEAD = 10.0  # m of the edge left ahead of the ego to start a change (20 lost bs3d's)
DONE_LAT = 0.5  # m from the target lane's centre at which the change is done
SIDE_GAP = 2.0  # m of free lane needed beside the ego (plus 0.5 s at the agent's speed)


def expected_speed(v_max: float, gap: float | None, v_leader: float) -> float:
    """m/s a lane lets the ego drive soon: ``v_max`` without a leader (``gap`` None)."""
    if gap is None:
        return v_max
    return min(v_max, v_leader + max(0.0, gap - MIN_GAP) / CLOSE_TIME)


@dataclass
class _Lane:
    v_exp: float  # m/s
    room: bool  # free beside the ego


class SpeedGain:
    """The ego's speed-gain lane choice (see the module doc); one per ego."""

    def __init__(self, net: NetworkGeometry) -> None:
        self.net = net
        self.target: str | None = None  # lane id chosen
        self.leave: str | None = None  # the lane it leaves
        self._since = -math.inf  # s, time the target was chosen
        self._gain_since: dict[str, float] = {}  # lane id -> s the gain has lasted since

    def levels(self, levels: dict[str, float]) -> dict[str, float]:
        """``levels`` (lane id -> lane_ok) with the choice applied."""
        if self.target is None:
            return levels
        out = dict(levels)
        edge = self.net.lanes[self.net.lane_index[self.target]].edge
        for k in self.net.edge_lanes.get(edge, []):
            lid = self.net.lanes[k].id
            if out.get(lid) == LANE_ROUTE:
                out[lid] = LANE_USABLE
        out[self.target] = LANE_ROUTE
        if self.leave is not None:
            out[self.leave] = LANE_SLOW
        return out

    def update(self, t: float, lane: str, pos: float, v: float, ego_len: float,
               levels: dict[str, float], occ: list[tuple[str, float, float, float]],
               lat: float = 0.0) -> bool:
        """Update the choice at time ``t`` (s) for the ego on SUMO lane ``lane`` at ``pos``
        m (front bumper) and ``lat`` m from its centre, with speed ``v`` m/s; ``levels``
        :func:`best_lane_ok`'s, ``occ`` the vehicles near the ego as (lane id, lane
        position m of the front, speed m/s, length m). Returns whether the choice changed.
        The change is done once the ego is within ``DONE_LAT`` of the target's centre: SUMO
        maps it onto the target lane half-way, and dropping the choice there left the ego
        between two lanes behind the old queue (bs3d at 0.5 s)."""
        before = self.target
        k = self.net.lane_index.get(lane)
        if k is None or self.net.lanes[k].internal:
            return False  # on a junction: keep the choice
        if self.target is not None:
            done = lane == self.target and abs(lat) < DONE_LAT
            if done or levels.get(self.target) != LANE_ROUTE:
                self._drop()
            elif t - self._since >= HOLD:
                lanes = self._lanes(lane, pos, v, ego_len, occ, [self.target])
                if lanes[self.target].v_exp - lanes[lane].v_exp < 0.5 * GAIN:
                    self._drop()
            return self.target != before
        me = self.net.lanes[k]
        if levels.get(lane) != LANE_ROUTE or me.length - pos < ROOM_AHEAD:
            self._gain_since.clear()
            return False
        side = [self.net.lanes[j].id for j in self.net.edge_lanes.get(me.edge, [])
                if abs(self.net.lanes[j].index - me.index) == 1
                and levels.get(self.net.lanes[j].id) == LANE_ROUTE]
        lanes = self._lanes(lane, pos, v, ego_len, occ, side)
        best, best_gain = None, GAIN
        for lid in side:
            gain = lanes[lid].v_exp - lanes[lane].v_exp
            if gain <= GAIN:
                self._gain_since.pop(lid, None)
                continue
            since = self._gain_since.setdefault(lid, t)
            # a larger gain decides sooner (LC2013 sums the relative gain per step): on
            # bs3d a free lane beside a queue (12 m/s more) was seen 1 s before the edge's
            # last ROOM_AHEAD m, and the ego queued 7 m behind SUMO's driver
            need = PERSIST * min(1.0, 2.0 * GAIN / gain)
            if t - since >= need - 1e-9 and lanes[lid].room and gain > best_gain:
                best, best_gain = lid, gain
        if best is not None:
            self.target, self.leave, self._since = best, lane, t
            self._gain_since.clear()
        return self.target != before

    def _drop(self) -> None:
        self.target = self.leave = None
        self._gain_since.clear()

    def _lanes(self, lane: str, pos: float, v: float, ego_len: float,
               occ: list[tuple[str, float, float, float]], side: list[str]) -> dict[str, _Lane]:
        """Expected speed and room beside the ego of ``lane`` and each of ``side``."""
        out = {}
        for lid in [lane, *side]:
            k = self.net.lane_index.get(lid)
            v_max = self.net.lanes[k].speed if k is not None else v
            gap, v_lead, room = None, 0.0, True
            for o_lane, o_pos, o_v, o_len in occ:
                if o_lane != lid:
                    continue
                d = o_pos - o_len - pos  # m, its back ahead of the ego's front
                if d >= 0.0 and (gap is None or d < gap):
                    gap, v_lead = d, o_v
                back = pos - ego_len - o_pos  # m, the ego's back ahead of its front
                if lid != lane and d < SIDE_GAP + 0.5 * v and back < SIDE_GAP + 0.5 * o_v:
                    room = False
            out[lid] = _Lane(expected_speed(v_max, gap, v_lead), room)
        return out
