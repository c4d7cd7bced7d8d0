"""Scene inputs from SUMO's lane graph without a running simulation: which lanes of the
current edge are drivable (lane-change reserves), the level of a junction lane and the
radius of split junction turns."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from lexsumo.driving.scene import A_LAT_COMFORT, LANE_LEAVE, LANE_ROUTE, LANE_USABLE
from lexsumo.sumo import lanes, zones
from lexsumo.sumo.network import load_network
from lexsumo.sumo.session import sumo_home

ROOT = Path(__file__).resolve().parents[2]
RAMP = sumo_home() / "tools" / "game" / "ramp" / "ramp.net.xml"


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


def test_an_own_lane_to_leave_is_left_from_a_few_seconds_before_its_end_and_stays_left():
    # the ramp game's 110 m acceleration lane gneE7_0, a lane drop (the route goes on from
    # gneE7_1): at 4 m/s after the ramp's kinks it is usable (6 s x 4 m/s < 40 m:
    # accelerate first), at 20 m/s to leave (120 m), and once left it stays so
    best = [("gneE7_0", 110.0, 0.0, 1, False, ()), ("gneE7_1", 800.0, 0.0, 0, True, ())]
    net = load_network(RAMP)
    assert "gneE7_0" not in net.lane_links and net.lane_links["gneE7_1"]  # a lane drop
    sumo, leaving = _Sumo(best, 2.0, "gneE7_0"), set()
    assert lanes.best_lane_ok(sumo, "ego")["gneE7_0"] == LANE_LEAVE  # no speed: 150 m
    assert lanes.best_lane_ok(sumo, "ego", 4.0, leaving, net)["gneE7_0"] == LANE_USABLE
    assert not leaving
    assert lanes.best_lane_ok(sumo, "ego", 20.0, leaving, net)["gneE7_0"] == LANE_LEAVE
    assert leaving == {"gneE7_0"}
    assert lanes.best_lane_ok(sumo, "ego", 4.0, leaving, net)["gneE7_0"] == LANE_LEAVE
    near_end = _Sumo(best, 75.0, "gneE7_0")  # 35 m left: to leave even standing
    assert lanes.best_lane_ok(near_end, "ego", 0.0, set(), net)["gneE7_0"] == LANE_LEAVE
    assert lanes.best_lane_ok(sumo, "ego", 4.0, set(), net)["gneE7_1"] == LANE_ROUTE
    # a lane that leads elsewhere keeps the 150 m (cross's widening at 0.5 s: 0.87x)
    turn = [("gneE7_1", 110.0, 0.0, -1, False, ()), ("gneE7_0", 800.0, 0.0, 0, True, ())]
    on_turn = _Sumo(turn, 2.0, "gneE7_1")
    assert lanes.best_lane_ok(on_turn, "ego", 4.0, set(), net)["gneE7_1"] == LANE_LEAVE


def test_split_turns_use_the_whole_internal_chain():
    net = load_network(ROOT / "networks" / "roundabout" / "roundabout.net.xml")
    vias = net._via[("rErN", "Nout")]  # the exit, split at the crossing's internal junction
    assert len(vias) == 2
    length = sum(net.lanes[net.lane_index[v]].length for v in vias)
    radius = [net.turn_radius("rErN", "Nout", v) for v in vias]
    assert radius == pytest.approx([length / net.turn("rErN", "Nout")] * 2)
    assert 10.0 < radius[0] < 14.0  # was 3.5 m for the 4 m second piece alone
    assert net.junction_speed("rErN", "Nout") == pytest.approx(math.sqrt(A_LAT_COMFORT * radius[0]))
    # a straight run-up piece does not lengthen the turn: the grid's left turn keeps R
    grid = load_network(ROOT / "networks" / "grid" / "grid.net.xml")
    run_up, curve = grid._via[("A0B0", "B0B1")]
    assert math.isinf(grid.turn_radius("A0B0", "B0B1", run_up))
    assert grid.turn_radius("A0B0", "B0B1", curve) == pytest.approx(
        grid.lanes[grid.lane_index[curve]].length / grid.turn("A0B0", "B0B1"))


def test_a_lane_end_line_the_ego_was_inserted_over_is_waived_later_ones_bind():
    """SUMO inserted A10KW's ego with its front past the end line of an exit lane: that
    line is waived for the run; a line ahead binds, and one passed later still does."""
    import numpy as np

    from lexsumo.driving.scene import LANE_LEAVE

    net = load_network(ROOT / "networks" / "junction" / "junction.net.xml")
    lane = next(ln for ln in net.lanes if not ln.internal and "passenger" in ln.allowed
                and ln.length > 20.0)
    end, prev = lane.shape[-1], lane.shape[-2]
    u = (end - prev) / np.hypot(*(end - prev))
    waived: set[str] = set()
    over = end - 0.2 * u  # 0.8 m past the line (1 m before the end)
    assert lanes.lane_end_rows(net, [lane.id], [LANE_LEAVE], over, waived) == []
    assert waived == {lane.id}
    assert lanes.lane_end_rows(net, [lane.id], [LANE_LEAVE], None, waived) == []
    ahead: set[str] = set()
    rows = lanes.lane_end_rows(net, [lane.id], [LANE_LEAVE], end - 10.0 * u, ahead)
    assert len(rows) == 1 and ahead == set()
    # beside the line (another lane's width away) nothing is waived
    side = end - 0.2 * u + 5.0 * np.array([-u[1], u[0]])
    assert len(lanes.lane_end_rows(net, [lane.id], [LANE_LEAVE], side, ahead)) == 1
    # a route lane (not to leave) has no end line
    assert lanes.lane_end_rows(net, [lane.id], [1.0], None, set()) == []


def test_own_continuations_only_off_the_route():
    from lexsumo.driving.scene import LANE_LEAVE, LANE_ROUTE

    net = load_network(ROOT / "networks" / "junction" / "junction.net.xml")
    via, froms = next(iter(net.via_from.items()))
    cur = sorted(froms)[0]
    assert via in lanes.own_continuations(net, cur, {cur: LANE_LEAVE})
    assert lanes.own_continuations(net, cur, {cur: LANE_ROUTE}) == set()
    assert lanes.own_continuations(net, via, {}) == set()  # on a junction already


def test_a_route_junction_lane_has_the_level_of_the_lane_it_leads_to():
    net = load_network(ROOT / "networks" / "grid" / "grid.net.xml")
    via = dict(net.lane_links["A1B1_1"])["s"]  # the straight internal lane at B1
    out = net.exit_lane(via)
    assert out is not None and not out.startswith(":") and out.startswith("B1")
    lane = net.lanes[net.lane_index[via]]
    # into a lane to leave: a lane to leave too, not a route lane one could stand in
    assert lanes.lane_level(net, lane, True, {out: LANE_LEAVE}, False) == LANE_LEAVE
    assert lanes.lane_level(net, lane, True, {}, False) == LANE_ROUTE  # nothing known
    assert lanes.lane_level(net, lane, False, {out: LANE_LEAVE}, False) == 0.0  # off route
    normal = net.lanes[net.lane_index["A1B1_1"]]
    assert lanes.lane_level(net, normal, True, {"A1B1_1": LANE_USABLE}, False) == LANE_USABLE
    assert lanes.lane_level(net, normal, False, {}, True) == LANE_LEAVE


def test_turn_speeds_follow_the_curve_speed_rules_lateral_acceleration(tmp_path) -> None:
    """``--set rules.curve_speed.a_lat_max=6`` on a -c run reaches the planner's rule and
    the route's anticipated turn speeds (sqrt(a_lat R): sqrt(2) times the 3 m/s² ones)."""
    from lexsumo.driving.planner_config import PlannerConfig
    from lexsumo.run.spec import sumocfg_overrides
    from lexsumo.sumo.route import RoutePath, turn_a_lat

    table, _, _ = sumocfg_overrides({"rules.curve_speed.a_lat_max": 6.0},
                                    {"rulebook": "traffic"}, 60.0, "auto")
    cfg = PlannerConfig.from_dict(table)
    assert turn_a_lat(cfg) == 6.0 and turn_a_lat(PlannerConfig(rulebook="traffic")) == 3.0
    assert turn_a_lat(PlannerConfig()) == A_LAT_COMFORT and turn_a_lat(None) == A_LAT_COMFORT
    net = load_network(ROOT / "networks" / "grid" / "grid.net.xml")
    route = RoutePath(net, ["A0B0", "B0B1"], lane_k=0)
    _, v3 = route.speed_profile(turn_a_lat(PlannerConfig(rulebook="traffic")))
    _, v6 = route.speed_profile(turn_a_lat(cfg))
    assert v6.min() == pytest.approx(math.sqrt(2.0) * v3.min()) and v3.min() < 8.0


class _Links:
    """A fake libsumo for ``zones.yield_zones``: the ego's lane and next links, SUMO's
    internal foes of each internal lane."""

    def __init__(self, lane, links, foes):
        self._lane, self._links, self._foes = lane, links, foes
        self.vehicle, self.lane = self, self

    def getLaneID(self, vid):  # noqa: N802 - SUMO's names
        return self._lane

    def getNextLinks(self, vid):  # noqa: N802
        return self._links

    def getInternalFoes(self, lane):  # noqa: N802
        return self._foes.get(lane, ())


def test_a_roundabout_exit_is_not_closed_by_the_car_behind_the_ego():
    # SUMO lists the roundabout's lane on around (:rW_1_0) as a foe of its exit (:rW_0_0):
    # both leave rNrW_1, so a car behind the ego on it closed the exit and the ego stood
    # in the roundabout at 1 s steps. A car entering from Win (:rW_2_0 merges into the
    # circle, not into the exit) is no foe of the exit either: no zone, but the lanes
    # from another lane that SUMO names stay foes
    net = load_network(ROOT / "networks" / "roundabout" / "roundabout.net.xml")
    exit_link = [("Wout_1", False, True, True, ":rW_0_0", "m", "r", 9.8)]
    behind = {"b": ("rNrW_1", -18.0, 19.0, 7.0, 4.5)}
    sumo = _Links("rNrW_1", exit_link, {":rW_0_0": (":rW_1_0",)})
    assert zones.yield_zones(sumo, net, "ego", behind, 60.0, {}) == []
    entering = {"e": ("Win_1", -45.0, -1.8, 8.0, 4.5)}
    sumo = _Links("rNrW_1", exit_link, {":rW_0_0": (":rW_1_0", ":rW_2_0")})
    found = zones.yield_zones(sumo, net, "ego", entering, 60.0, {})
    assert len(found) == 1 and found[0]["t0"] < found[0]["t1"]


def test_an_unregulated_junction_closes_the_crossing_of_a_stream_to_the_ego():
    # grid6's gneJ14 is unregulated: SUMO gives its lanes no foes and its drivers cross
    # without yielding. The ego's turn :gneJ14_1_0 crosses the northbound :gneJ14_3_0
    # (from bottom_in_1) and :gneJ14_4_0 (from bottom_in_2)
    net = load_network(sumo_home() / "tools" / "game" / "grid6" / "grid6.net.xml")
    assert "gneJ14" in net.unregulated
    assert sorted(zones.crossing_lanes(net, ":gneJ14_1_0")) == [":gneJ14_3_0", ":gneJ14_4_0"]
    link = [("bottom_out_2", True, True, False, ":gneJ14_1_0", "M", "s", 3.0)]
    foe = {"n": ("bottom_in_1", 334.8, 0.0, 12.5, 5.0)}  # 59 m before the crossing
    ego = (340.7, 65.7, 8.0, 5.0)
    found = zones.yield_zones(_Links("gneE30_0", link, {}), net, "ego", foe, 60.0, {}, ego)
    assert len(found) == 1
    z = found[0]
    assert z["t0"] < z["t1"] and math.hypot(z["xy"][0] - 333.0, z["xy"][1] - 58.8) < 1.5
    # standing, the ego needs longer to leave the zone: it closes earlier
    still = zones.yield_zones(_Links("gneE30_0", link, {}), net, "ego", foe, 60.0, {},
                              (*ego[:2], 0.0, 5.0))
    assert still[0]["t0"] < z["t0"] and still[0]["t1"] == z["t1"]
    # on the junction, getNextLinks lists only the links after it; the crossing binds on
    inside = zones.yield_zones(_Links(":gneJ14_1_0", [], {}), net, "ego", foe, 60.0, {}, ego)
    assert len(inside) == 1
    # a prioritised link of a junction that regulates its traffic gives no zone
    net.unregulated = frozenset()
    assert zones.yield_zones(_Links("gneE30_0", link, {}), net, "ego", foe, 60.0, {}, ego) == []
