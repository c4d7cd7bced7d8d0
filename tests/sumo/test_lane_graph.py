"""Scene inputs from SUMO's lane graph without a running simulation: which lanes of the
current edge are drivable (lane-change reserves) and the radius of split junction turns."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from lexsumo.sumo import lanes
from lexsumo.sumo.network import A_LAT_MAX, load_network

ROOT = Path(__file__).resolve().parents[2]


class _Veh:
    def __init__(self, best, pos, lane):
        self.best, self.pos, self.lane = best, pos, lane

    def getBestLanes(self, vid):  # noqa: N802 - SUMO's names
        return self.best

    def getLanePosition(self, vid):  # noqa: N802
        return self.pos

    def getLaneID(self, vid):  # noqa: N802
        return self.lane


class _Sumo:
    def __init__(self, *args):
        self.vehicle = _Veh(*args)


def test_a_non_continuing_lane_is_usable_from_it_left_before_its_end_not_entered_late():
    from lexsumo.driving.scene import LANE_LEAVE, LANE_ROUTE, LANE_USABLE

    # (lane, length drivable without a lane change, occupation, offset, continues, next)
    best = [("e_0", 500.0, 0.0, 0, True, ()), ("e_1", 180.0, 0.0, -1, False, ())]
    pos = 10.0  # 170 m of e_1 remain: less than ENTER_RESERVE, more than CHANGE_RESERVE
    assert lanes.ENTER_RESERVE > 170.0 > lanes.CHANGE_RESERVE
    on_it = lanes.best_lane_ok(_Sumo(best, pos, "e_1"), "ego")
    assert on_it == {"e_0": LANE_ROUTE, "e_1": LANE_USABLE}  # its own lane: usable
    beside = lanes.best_lane_ok(_Sumo(best, pos, "e_0"), "ego")
    assert beside == {"e_0": LANE_ROUTE, "e_1": LANE_LEAVE}  # drivable, to leave at once
    far = [("e_0", 500.0, 0.0, 0, True, ()), ("e_1", 400.0, 0.0, -1, False, ())]
    assert lanes.best_lane_ok(_Sumo(far, pos, "e_0"), "ego")["e_1"] == LANE_USABLE
    end = lanes.best_lane_ok(_Sumo(best, 175.0, "e_1"), "ego")  # 5 m left, still on it:
    assert end == {"e_0": LANE_ROUTE, "e_1": LANE_LEAVE}  # drivable, change back (route_lane)
    # reaches the next edge (continues) but needs a lane change later (offset 1)
    later = [("e_0", 69.1, 0.0, 1, True, ()), ("e_1", 651.5, 0.0, 0, True, ())]
    assert lanes.best_lane_ok(_Sumo(later, 5.0, "e_0"), "ego") == {"e_0": LANE_LEAVE,
                                                                   "e_1": LANE_ROUTE}


def test_split_turns_use_the_whole_internal_chain():
    net = load_network(ROOT / "networks" / "roundabout" / "roundabout.net.xml")
    vias = net._via[("rErN", "Nout")]  # the exit, split at the crossing's internal junction
    assert len(vias) == 2
    length = sum(net.lanes[net.lane_index[v]].length for v in vias)
    radius = [net.turn_radius("rErN", "Nout", v) for v in vias]
    assert radius == pytest.approx([length / net.turn("rErN", "Nout")] * 2)
    assert 10.0 < radius[0] < 14.0  # was 3.5 m for the 4 m second piece alone
    assert net.junction_speed("rErN", "Nout") == pytest.approx(math.sqrt(A_LAT_MAX * radius[0]))
    # a straight run-up piece does not lengthen the turn: the grid's left turn keeps R
    grid = load_network(ROOT / "networks" / "grid" / "grid.net.xml")
    run_up, curve = grid._via[("A0B0", "B0B1")]
    assert math.isinf(grid.turn_radius("A0B0", "B0B1", run_up))
    assert grid.turn_radius("A0B0", "B0B1", curve) == pytest.approx(
        grid.lanes[grid.lane_index[curve]].length / grid.turn("A0B0", "B0B1"))
