"""check_scene's fast path (every entry in range, padding included) accepts only Scenes
the field-by-field check accepts, and the Scenes perception builds take it."""

from __future__ import annotations

import math

import numpy as np

from lexsumo.driving.scene import make_scene
from lexsumo.driving.scene_checks import (
    COORD_MAX,
    HEADING_MAX,
    MASS_MAX,
    SIZE_MAX,
    SPEED_MAX,
    _all_in_range,
    check_fields,
)

BAD = {"ego_v": [-1e-300, SPEED_MAX * (1 + 1e-15), math.nan],
       "goal_xy": [COORD_MAX * 1.0000001, -math.inf], "lane_xy": [math.nan, -2 * COORD_MAX],
       "lane_width": [0.0, -1.0, SIZE_MAX + 1e-9], "lane_speed": [-1e-12, math.inf],
       "agent_heading": [HEADING_MAX + 1e-9, math.nan], "agent_length": [0.0, math.inf],
       "agent_width": [-0.0, 101.0], "agent_mass": [0.0, MASS_MAX * 1.01],
       "agent_xy": [math.nan, 1e6], "agent_vel": [math.nan, 0.75 * SPEED_MAX],
       "agent_kind": [2, -1]}


def _scene(rng: np.random.Generator):
    lanes = [{"xy": np.c_[np.arange(4) * 5.0, np.full(4, 3.5 * i)], "width": 3.2,
              "ok": 1.0, "speed": 13.9} for i in range(int(rng.integers(0, 4)))]
    agents = [{"xy": tuple(rng.uniform(-50, 50, 2)), "vel": tuple(rng.uniform(-20, 20, 2)),
               "heading": float(rng.uniform(-3, 3)), "length": 4.5, "width": 1.8,
               "mass": 1500.0, "kind": int(rng.integers(0, 2))}
              for _ in range(int(rng.integers(0, 6)))]
    return make_scene(lanes, agents, (30.0, 0.0), float(rng.uniform(0, 20)))


def _passes(scene) -> bool:
    try:
        check_fields(scene)
    except ValueError:
        return False
    return True


def test_fast_path_only_accepts_valid_scenes():
    """One bad entry, masked or padding, in each field: the fast path never accepts what
    the full check rejects (it may refuse a valid Scene: the full check then decides)."""
    rng = np.random.default_rng(0)
    n_fast = 0
    for _ in range(300):
        sc = _scene(rng)
        assert _all_in_range(sc) and _passes(sc)
        name = list(BAD)[int(rng.integers(len(BAD)))]
        arr = np.array(getattr(sc, name))
        flat = arr.reshape(-1)
        flat[int(rng.integers(flat.size))] = rng.choice(BAD[name])
        bad = sc._replace(**{name: arr})
        if _all_in_range(bad):
            n_fast += 1
            assert _passes(bad), name
    assert n_fast < 300


def test_fast_path_refuses_odd_shapes_and_types():
    sc = _scene(np.random.default_rng(1))
    for change in ({"ego_v": np.array([3.0])}, {"lane_mask": sc.lane_mask.astype(float)},
                   {"lane_width": sc.lane_width[:-1]}, {"agent_vel": sc.agent_vel[:, :1]}):
        assert not _all_in_range(sc._replace(**change))
