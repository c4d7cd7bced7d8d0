"""The sumo method's batched rule evaluation (observer.MotionBatch, DeferredRecord) gives
each step the values of one ``evaluate_motion`` per step, whenever it is read."""

from __future__ import annotations

import numpy as np
import pytest

from lexsumo.driving.planner import Planner, PlannerConfig
from lexsumo.driving.scene import KIND_PEDESTRIAN, KIND_VEHICLE, EgoState, make_scene
from lexsumo.sumo.observer import DeferredRecord, MotionBatch, make_record
from lexsumo.sumo.perceive import Perceived


@pytest.fixture(scope="module")
def planner() -> Planner:
    return Planner(PlannerConfig())


def _steps(n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        lanes = [{"xy": np.c_[np.linspace(-20, 60, 9), np.full(9, y)], "width": 3.2,
                  "ok": ok, "speed": 13.9} for y, ok in ((0.0, 1.0), (3.5, 0.5))]
        agents = [{"xy": tuple(rng.uniform([-5, -4], [40, 4])), "vel": (rng.uniform(0, 12), 0.0),
                   "heading": 0.0, "length": 4.5, "width": 1.8, "mass": 1500.0,
                   "kind": int(rng.choice([KIND_VEHICLE, KIND_PEDESTRIAN]))}
                  for _ in range(int(rng.integers(0, 5)))]
        v = float(rng.uniform(0, 14))
        scene = make_scene(lanes, agents, (60.0, 0.0), v)
        dt = 0.1 + float(rng.normal()) * 1e-15  # SUMO's time differences vary by ulps
        motion = np.array([[0.0, 0.0, 0.0, v],
                           [v * dt, rng.normal() * 0.05, rng.normal() * 0.02, v + rng.normal()]])
        out.append((scene, motion, dt))
    return out


def _record(names, scene):
    per = Perceived(scene, [], 0, 0.0, 0.0)
    return make_record(names, 0.0, EgoState(0.0, 0.0, 0.0, 1.0), 0.0, 0.0, -1, per, False,
                       False, None, size=(4.5, 1.8), cls=DeferredRecord)


@pytest.mark.parametrize("n", [32, 45, 7])
def test_batched_records_equal_single_evaluation(planner, n):
    """Full batches (one vmapped call) and the rest read early (45: 13 left, one padded
    call; 7: below MIN_BATCHED, one by one): the same rank and violations as
    evaluate_motion per step, bit for bit."""
    names = tuple(planner.rule_names)
    steps = _steps(n, seed=n)
    batch = MotionBatch(planner, names, 32)
    recs = []
    for scene, motion, dt in steps:
        recs.append(_record(names, scene))
        batch.add(recs[-1], scene, motion, dt)
    assert len(batch._items) == n % 32  # full batches were evaluated when full
    for rec, (scene, motion, dt) in zip(recs, steps, strict=True):
        ref = planner.evaluate_motion(scene, motion, dt)
        assert rec.violations == ref  # the first read of a queued one flushes the rest
        assert rec.rank == planner.rank(ref)
        assert rec.row()["rank"] == rec.rank
    assert not batch._items


def test_bad_scene_raises_when_added(planner):
    names = tuple(planner.rule_names)
    scene, motion, dt = _steps(1)[0]
    bad = scene._replace(lane_width=np.full_like(scene.lane_width, -1.0))
    with pytest.raises(ValueError, match="lane_width"):
        MotionBatch(planner, names, 32).add(_record(names, bad), bad, motion, dt)
