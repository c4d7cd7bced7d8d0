"""Perception's prediction of other vehicles and the stop lines it keeps, without a running
SUMO: followers keep their distance, vehicles move along their lane and into the turn
their blinker shows, a light SUMO drops
while the ego's front touches its line still binds."""

from __future__ import annotations

import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from lexsumo.driving.scene import KIND_PEDESTRIAN, KIND_VEHICLE
from lexsumo.sumo import lanes
from lexsumo.sumo.footprints import FOLLOW_GAP, followers_keep_distance, lane_velocity
from lexsumo.sumo.network import load_network

ROOT = Path(__file__).resolve().parents[2]


def _agents(rows):
    """(x, y, heading, vx, vy, length, width, kind) rows -> padded arrays."""
    a = np.asarray(rows, float)
    return (a[:, 0:2].copy(), a[:, 3:5].copy(), a[:, 2].copy(), a[:, 5].copy(),
            a[:, 6].copy(), a[:, 7].astype(np.int64), np.ones(len(a), bool))


def test_a_follower_is_capped_to_stop_behind_the_ego_others_are_not():
    rows = [(-15.0, 0.3, 0.0, 14.0, 0.0, 5.0, 1.8, KIND_VEHICLE),  # behind, in the path
            (-15.0, 3.2, 0.0, 14.0, 0.0, 5.0, 1.8, KIND_VEHICLE),  # next lane
            (20.0, 0.0, math.pi, -14.0, 0.0, 5.0, 1.8, KIND_VEHICLE),  # oncoming ahead
            (-4.0, 0.0, 0.0, 3.0, 0.0, 0.5, 0.5, KIND_PEDESTRIAN),  # a person behind
            (-40.0, 0.0, 0.0, 2.0, 0.0, 5.0, 1.8, KIND_VEHICLE)]  # far and slow: as is
    xy, vel, head, ln, w, kind, mask = _agents(rows)
    before = vel.copy()
    followers_keep_distance(xy, vel, head, ln, w, kind, mask, (5.0, 1.8), 1.5)
    gap = 15.0 - 2.5 - 2.5 - FOLLOW_GAP
    assert vel[0, 0] == pytest.approx(gap / 1.5)  # stops FOLLOW_GAP behind within 1.5 s
    np.testing.assert_array_equal(vel[1:], before[1:])
    # a queue at an angle to a skewed ego: judged in the follower's own frame
    h = -0.32
    rows = [(-25.0 * math.cos(h), -25.0 * math.sin(h), h, 12.0 * math.cos(h),
             12.0 * math.sin(h), 16.2, 2.6, KIND_VEHICLE)]
    xy, vel, head, ln, w, kind, mask = _agents(rows)
    followers_keep_distance(xy, vel, head, ln, w, kind, mask, (5.0, 1.8), 1.5)
    assert np.hypot(*vel[0]) < 12.0 * 0.9


def test_a_vehicle_is_predicted_along_its_lane_not_its_heading():
    net = load_network(ROOT / "networks" / "roundabout" / "roundabout.net.xml")
    k = max((i for i, la in enumerate(net.lanes) if not la.internal and len(la.shape) > 3),
            key=lambda i: len(net.lanes[i].shape))
    lane = net.lanes[k]
    me = SimpleNamespace(net=net, horizon=1.5)
    pos, v = 0.3 * float(lane.s[-1]), 8.0
    got = lane_velocity(me.net, me.horizon, lane.id, pos, v, (v, 0.0))
    assert np.hypot(*got) == pytest.approx(v)
    p0 = np.array([np.interp(pos, lane.s, lane.shape[:, i]) for i in (0, 1)])
    p1 = np.array([np.interp(pos + v * 1.5, lane.s, lane.shape[:, i]) for i in (0, 1)])
    chord = (p1 - p0) / np.linalg.norm(p1 - p0)
    np.testing.assert_allclose(np.asarray(got) / v, chord, atol=1e-9)
    assert lane_velocity(me.net, me.horizon, "no-such-lane", pos, v, (1.0, 2.0)) == (1.0, 2.0)
    assert lane_velocity(me.net, me.horizon, lane.id, pos, 0.2, (0.2, 0.0)) == (0.2, 0.0)


def test_a_vehicle_at_its_lane_end_is_predicted_into_the_turn_its_blinker_shows():
    net = load_network(ROOT / "networks" / "grid" / "grid.net.xml")
    lane = net.lanes[net.lane_index["A1B1_1"]]  # links right, straight, left at B1
    dirs = {d: v for d, v in net.lane_links[lane.id]}
    assert net.next_lane(lane.id, 0).id == dirs["s"]
    assert net.next_lane(lane.id, 1).id == dirs["r"]
    assert net.next_lane(lane.id, 2).id == dirs["l"]
    assert net.next_lane(lane.id, 3) is None  # hazard lights: no turn shown
    only = net.lane_links[dirs["l"]]  # an internal lane: its one link, whatever blinks
    assert len(only) == 1 and net.next_lane(dirs["l"], 1).id == only[0][1]
    v, pos = 12.0, float(lane.s[-1]) - 3.0  # 3 m before the stop line, 18 m to go
    seg = lane.shape[-1] - lane.shape[-2]
    fwd = seg / np.linalg.norm(seg)
    straight = lane_velocity(net, 1.5, lane.id, pos, v, (0.0, 0.0), 0)
    left = lane_velocity(net, 1.5, lane.id, pos, v, (0.0, 0.0), 2)
    right = lane_velocity(net, 1.5, lane.id, pos, v, (0.0, 0.0), 1)
    for got in (straight, left, right):
        assert np.hypot(*got) == pytest.approx(v)

    def side(u):  # > 0: to the left of the lane's direction
        return fwd[0] * u[1] - fwd[1] * u[0]

    assert abs(side(straight)) < 0.05 * v
    assert side(left) > 0.2 * v and side(right) < -0.2 * v


class _FakeSumo:
    """getNextTLS lists the light until ``drop`` is set (SUMO mapped the ego onto the
    junction); the light stays red."""

    def __init__(self):
        self.drop = False
        self.vehicle = SimpleNamespace(getNextTLS=lambda _v: [] if self.drop
                                       else [("tl", 0, 12.0, "r")])
        self.trafficlight = SimpleNamespace(
            getControlledLinks=lambda _t: [[("in_0", "out_0", ":c_0")]],
            getRedYellowGreenState=lambda _t: "r")


def test_a_light_dropped_at_the_line_keeps_binding_until_the_front_is_past_it():
    shape = np.array([[0.0, 0.0], [50.0, 0.0]])
    lane = SimpleNamespace(id="in_0", shape=shape, width=3.2)
    net = SimpleNamespace(edge_lanes={"in": [0]}, lanes=[lane])
    sumo, cache, memory = _FakeSumo(), {}, {}
    rows = lanes.stop_line_rows(sumo, net, "ego", ["in", "out"], 5.0, 60.0, cache,
                                np.array([40.0, 0.0]), memory)
    assert len(rows) == 1 and rows[0]["active"] == 1.0
    assert rows[0]["xy"][0] == pytest.approx(50.0 - lanes.STOP_BACK)  # before the lane end
    sumo.drop = True
    front = np.array([49.5, 0.0])  # 0.5 m past the line: SUMO no longer lists the light
    kept = lanes.stop_line_rows(sumo, net, "ego", ["in", "out"], 0.0, 60.0, cache, front,
                                memory)
    assert len(kept) == 1 and kept[0]["active"] == 1.0
    far = np.array([50.0 - lanes.STOP_BACK + lanes.STICKY_PAST + 0.5, 0.0])
    assert lanes.stop_line_rows(sumo, net, "ego", ["in", "out"], 5.0, 60.0, cache, far,
                                memory) == []
    assert memory == {}  # forgotten once passed


def test_a_lane_to_leave_has_an_active_stop_line_before_its_end():
    from lexsumo.driving.scene import LANE_LEAVE, LANE_ROUTE, LANE_SLOW, LANE_USABLE

    shape = np.array([[0.0, 0.0], [30.0, 0.0]])
    mk = lambda lid, internal=False: SimpleNamespace(  # noqa: E731
        id=lid, shape=shape, width=3.2, internal=internal)
    net = SimpleNamespace(lane_index={"a": 0, "b": 1, "c": 2, ":j": 3, "d": 4},
                          lanes=[mk("a"), mk("b"), mk("c"), mk(":j", True), mk("d")])
    # a speed-gain change's lane (LANE_SLOW) continues along the route: no stop line
    rows = lanes.lane_end_rows(net, ["a", "b", "c", ":j", "gone", "d"],
                               [LANE_LEAVE, LANE_USABLE, LANE_ROUTE, LANE_LEAVE, LANE_LEAVE,
                                LANE_SLOW])
    assert len(rows) == 1 and rows[0]["active"] == 1.0
    assert rows[0]["xy"][0] == pytest.approx(30.0 - lanes.STOP_BACK)
    assert rows[0]["heading"] == pytest.approx(0.0) and rows[0]["half_width"] == 1.6
