"""The speed-gain lane choice (lexsumo.sumo.lanechoice) on a two-lane edge.

The network is a stand-in with the attributes SpeedGain reads (lanes, lane_index,
edge_lanes); the closed-loop effect on SUMO (bs3d at 1 s) is in test_game_steps.
"""

from types import SimpleNamespace

import numpy as np

from lexsumo.driving.scene import LANE_ROUTE, LANE_SLOW, LANE_USABLE
from lexsumo.sumo.lanechoice import GAIN, HOLD, PERSIST, SpeedGain, expected_speed
from lexsumo.sumo.network import LaneGeom


def _net(n: int = 2, length: float = 200.0):
    lanes = [LaneGeom(f"e_{i}", "e", i, np.array([[0.0, 3.2 * i], [length, 3.2 * i]]),
                      np.array([0.0, length]), 3.2, 13.89, length, False) for i in range(n)]
    return SimpleNamespace(lanes=lanes, lane_index={ln.id: i for i, ln in enumerate(lanes)},
                           edge_lanes={"e": list(range(n))})


LEVELS = {"e_0": LANE_ROUTE, "e_1": LANE_ROUTE}
QUEUE_0 = [("e_0", 70.0, 0.0, 5.0)]  # a standing car 15 m ahead of the ego (pos 50)
QUEUE_1 = [("e_1", 82.0, 0.0, 5.0)]  # ... and 27 m ahead in the left lane: 3 m/s gain
FREE_1 = [("e_1", 120.0, 0.0, 5.0)]  # 65 m ahead: the left lane's limit, 10.8 m/s gain


def _run(sg: SpeedGain, occ, t_end: float, lane: str = "e_0", pos: float = 50.0,
         levels=LEVELS) -> list[bool]:
    return [sg.update(t, lane, pos, 8.0, 5.0, levels, occ)
            for t in np.arange(0.0, t_end + 1e-9, 0.5)]


def test_expected_speed_queue_and_free_lane():
    assert expected_speed(13.89, None, 0.0) == 13.89
    assert expected_speed(13.89, 2.5, 0.0) == 0.0
    assert abs(expected_speed(13.89, 22.5, 1.0) - 6.0) < 1e-12
    assert expected_speed(13.89, 500.0, 10.0) == 13.89


def test_changes_to_the_shorter_queue_after_the_gain_persists():
    sg = SpeedGain(_net())
    changed = _run(sg, QUEUE_0 + QUEUE_1, PERSIST - 0.5)
    assert not any(changed) and sg.target is None  # not before PERSIST s
    assert sg.update(PERSIST, "e_0", 50.0, 8.0, 5.0, LEVELS, QUEUE_0 + QUEUE_1)
    assert (sg.target, sg.leave) == ("e_1", "e_0")
    lv = sg.levels(LEVELS)
    assert lv == {"e_0": LANE_SLOW, "e_1": LANE_ROUTE}
    assert LEVELS == {"e_0": LANE_ROUTE, "e_1": LANE_ROUTE}  # not modified in place
    # mapped onto the target lane half-way (1.4 m off its centre): not done yet
    assert not sg.update(PERSIST + 0.5, "e_1", 52.0, 8.0, 5.0, LEVELS, QUEUE_0 + QUEUE_1,
                         -1.4)
    # near the target's centre: done, the levels are SUMO's again
    assert sg.update(PERSIST + 1.0, "e_1", 54.0, 8.0, 5.0, LEVELS, QUEUE_0 + QUEUE_1, 0.2)
    assert sg.target is None and sg.levels(LEVELS) == LEVELS


def test_a_large_gain_decides_sooner():
    """A gain g above 2 GAIN needs PERSIST * 2 GAIN / g s (0.37 s here), not PERSIST."""
    sg = SpeedGain(_net())
    assert not sg.update(0.0, "e_0", 50.0, 8.0, 5.0, LEVELS, QUEUE_0 + FREE_1)
    assert sg.update(0.5, "e_0", 50.0, 8.0, 5.0, LEVELS, QUEUE_0 + FREE_1)
    assert sg.target == "e_1" and PERSIST > 0.5


def test_no_change_without_gain_room_or_route_lane():
    # equal queues: no gain
    sg = SpeedGain(_net())
    assert not any(_run(sg, QUEUE_0 + [("e_1", 70.0, 0.0, 5.0)], 5.0))
    # a car beside the ego in the left lane: no room
    sg = SpeedGain(_net())
    assert not any(_run(sg, QUEUE_0 + QUEUE_1 + [("e_1", 52.0, 8.0, 5.0)], 5.0))
    # the left lane does not continue along the route
    sg = SpeedGain(_net())
    assert not any(_run(sg, QUEUE_0, 5.0, levels={"e_0": LANE_ROUTE, "e_1": LANE_USABLE}))
    # too close to the end of the edge
    sg = SpeedGain(_net(length=58.0))  # 8 m of the edge left
    assert not any(_run(sg, QUEUE_0, 5.0))


def test_choice_dropped_when_the_gain_vanishes_after_hold():
    sg = SpeedGain(_net())
    _run(sg, QUEUE_0 + QUEUE_1, PERSIST)
    assert sg.target == "e_1"
    # the left queue grew to the ego's level: the gain is gone, but HOLD s keep the choice
    same = QUEUE_0 + [("e_1", 70.0, 0.0, 5.0)]
    assert not sg.update(PERSIST + 0.5, "e_0", 50.0, 8.0, 5.0, LEVELS, same)
    assert sg.update(PERSIST + HOLD, "e_0", 50.0, 8.0, 5.0, LEVELS, same)
    assert sg.target is None and GAIN > 0
