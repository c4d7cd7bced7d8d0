"""Time to collision on hand-made scenes (leader-follower TTC, bumper to bumper)."""

from __future__ import annotations

import math

import pytest

from lexsumo.driving.scene import KIND_VEHICLE, make_scene
from lexsumo.driving.surrogate import ttc

LANE = [{"xy": [[-50.0, 0.0], [100.0, 0.0]], "width": 3.2, "speed": 13.9, "ok": 1.0}]


def _car(x: float, y: float, vx: float) -> dict:
    return {"xy": [x, y], "vel": [vx, 0.0], "heading": 0.0, "length": 4.0, "width": 1.8,
            "kind": KIND_VEHICLE}


def test_ttc_of_a_slower_leader_is_gap_over_closing_speed() -> None:
    s = make_scene(LANE, [_car(24.0, 0.3, 4.0)], (100.0, 0.0), 10.0)
    # gap = 24 - (4.5 + 4) / 2 = 19.75 m, closing 6 m/s
    assert ttc(s, 4.5, 1.8) == pytest.approx(19.75 / 6.0)


def test_no_ttc_for_faster_leaders_cars_behind_or_beside() -> None:
    agents = [_car(20.0, 0.0, 15.0), _car(-15.0, 0.0, 0.0), _car(10.0, 3.2, 0.0)]
    assert ttc(make_scene(LANE, agents, (100.0, 0.0), 10.0), 4.5, 1.8) == math.inf
    assert ttc(make_scene(LANE, [], (100.0, 0.0), 10.0), 4.5, 1.8) == math.inf


def test_overlapping_footprint_is_zero() -> None:
    assert ttc(make_scene(LANE, [_car(3.0, 0.0, 10.0)], (100.0, 0.0), 10.0), 4.5, 1.8) == 0.0
