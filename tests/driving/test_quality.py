"""bench quality on a tiny suite (shares in [0, 1]; the reference is never lexicographically
worse than the planner's brake start; cached) and the opt-in start set."""

from __future__ import annotations

import numpy as np
import pytest

from lexsumo.bench import quality as q
from lexsumo.bench.quality_suite import CATEGORIES, make_suite
from lexsumo.driving.planner import Planner, PlannerConfig
from lexsumo.driving.scene import make_scene
from lexsumo.driving.starts import build_starts, drivable_lanes, shift_plan


def test_suite_deterministic_and_covers_categories() -> None:
    a, b = make_suite(len(CATEGORIES)), make_suite(len(CATEGORIES))
    assert [c for _, c, _ in a] == list(CATEGORIES)
    for (_, _, s1), (_, _, s2) in zip(a, b, strict=True):
        for x, y in zip(s1, s2, strict=True):
            np.testing.assert_array_equal(x, y)


def test_tiny_quality_bench(tmp_path) -> None:
    out = q.run_quality(6, variants=["time-scale-1"], cache_dir=tmp_path)
    (row,) = out["rows"]
    for key in ("min_rank_share", "eq_better_share", "better_share"):
        assert 0.0 <= row[key] <= 1.0
    assert row["median_cpu_ms"] > 0 and out["suite"]["n"] == 6
    assert not out["suite"]["ref_cached"]
    pl = Planner(PlannerConfig())
    cfg = pl.config
    brake = np.tile([cfg.vehicle.a_min, 0.0], (cfg.steps, 1))
    for (_, _, scene), ref_v in zip(make_suite(6), out["ref_v"], strict=True):
        bv = np.array([pl.evaluate(scene, brake)[n] for n in pl.rule_names])
        assert pl.rulebook.compare(ref_v, bv) <= 0
    again = q.reference(pl, make_suite(6), tmp_path)
    assert bool(again["cached"])
    np.testing.assert_array_equal(again["v"], out["ref_v"])


def test_cmp_ref_tolerance() -> None:
    ref = np.array([0.0, 10.0])
    assert q.cmp_ref(np.array([0.0, 10.005]), ref) == 0
    assert q.cmp_ref(np.array([0.0, 10.02]), ref) == 1
    assert q.cmp_ref(np.array([0.0, 9.98]), ref) == -1
    assert q.cmp_ref(np.array([1e-3, 0.0]), ref) == 1


def _straight(y: float, ok: float) -> dict:
    xs = np.linspace(-20.0, 80.0, 12)
    xy = np.stack([xs, np.full_like(xs, y)], 1)
    return {"xy": xy if ok else xy[::-1], "width": 3.5, "ok": ok, "speed": 13.89}


def test_build_starts_covers_lanes_and_previous_plan() -> None:
    scene = make_scene([_straight(0.0, 1.0), _straight(-3.5, 1.0), _straight(3.5, 0.0),
                        _straight(7.0, 0.0)], [], (60.0, 0.0), 10.0)
    assert drivable_lanes(scene) == [0, 1, 2]
    cfg = PlannerConfig(starts=8)
    prev = np.tile([1.0, 0.05], 3)
    st = build_starts(scene, cfg, prev)
    assert st.shape == (5, 6)
    np.testing.assert_array_equal(st[0], np.tile([cfg.vehicle.a_min, 0.0], 3))
    assert st[2, 1] < 0 < st[3, 1]  # towards the right lane, then the oncoming one
    np.testing.assert_allclose(st[4], shift_plan(prev, 3))
    assert build_starts(scene, cfg.replace(starts=2)).shape == (2, 6)


@pytest.mark.parametrize("cat", ["in-oncoming", "multi-lane"])
def test_build_starts_in_bounds(cat: str) -> None:
    i = CATEGORIES.index(cat)
    scene = make_suite(i + 1)[i][2]
    cfg = PlannerConfig()
    st = build_starts(scene, cfg)
    v = cfg.vehicle
    assert np.all(st[:, 0::2] >= v.a_min) and np.all(st[:, 0::2] <= v.a_max)
    assert np.all(np.abs(st[:, 1::2]) <= v.delta_max)


def test_variants_filter_rejects_unknown() -> None:
    from types import SimpleNamespace

    with pytest.raises(SystemExit, match="lex-polsh"):
        q.main(SimpleNamespace(variants="time-scale,lex-polsh", scenes=2, quick=False, json=None))
