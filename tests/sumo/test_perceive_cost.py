"""The cheaper perception paths (lexsumo bench sim's overhead) give the same values as
the straightforward ones they replaced: bit for bit, since steps.parquet must not change."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from lexsumo.driving.scene import KIND_VEHICLE
from lexsumo.sumo.footprints import lane_velocity
from lexsumo.sumo.network import LaneGeom
from lexsumo.sumo.perceive import Perception
from lexsumo.sumo.polyline import _point_seg_dist, project


def _project_ref(shape: np.ndarray, s: np.ndarray, p: np.ndarray) -> tuple[float, float]:
    """``project`` as it was: the nearest of all segments, also for one segment."""
    k = int(np.argmin(_point_seg_dist(p, np.hstack([shape[:-1], shape[1:]]))))
    a, b = shape[k], shape[k + 1]
    ab = b - a
    L = float(np.hypot(*ab)) or 1e-9
    t = float(np.clip(np.dot(p - a, ab) / (L * L), 0.0, 1.0))
    lat = float((ab[0] * (p[1] - a[1]) - ab[1] * (p[0] - a[0])) / L)
    return float(s[k] + t * L), lat


def _arc(shape: np.ndarray) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(shape, axis=0).T))])


@pytest.mark.parametrize("n_points", [2, 3, 7])
def test_project_same_as_all_segments(n_points):
    rng = np.random.default_rng(n_points)
    shape = np.cumsum(rng.normal(size=(n_points, 2)) * 10.0, axis=0)
    s = _arc(shape)
    for p in rng.normal(size=(200, 2)) * 30.0:
        assert project(shape, s, p) == _project_ref(shape, s, p)


def _lane_velocity_ref(net, horizon, lane_id, pos, speed, heading_vel):
    """``Perception._lane_velocity`` as it was: each end point interpolated alone."""
    k = net.lane_index.get(lane_id)
    if k is None or pos is None or speed < 0.5 or pos < 0.0:
        return heading_vel
    lane = net.lanes[k]
    shape, sl = lane.shape, lane.s
    s0, s1 = min(pos, sl[-1]), pos + speed * horizon

    def at(q):
        if q <= sl[-1]:
            return np.array([np.interp(q, sl, shape[:, 0]), np.interp(q, sl, shape[:, 1])])
        seg = shape[-1] - shape[-2]
        return shape[-1] + (q - sl[-1]) * seg / max(float(np.hypot(*seg)), 1e-9)

    chord = at(s1) - at(s0)
    n = float(np.hypot(*chord))
    if n < 1e-6:
        return heading_vel
    return speed * chord[0] / n, speed * chord[1] / n


def _fake_net(rng: np.random.Generator) -> SimpleNamespace:
    lanes = []
    for i in range(4):
        shape = np.cumsum(rng.normal(size=(2 + 2 * i, 2)) * 8.0, axis=0)
        s = _arc(shape)
        lanes.append(LaneGeom(f"e{i}_0", f"e{i}", 0, shape, s, 3.2, 13.9, float(s[-1]),
                              False, frozenset({"passenger"})))
    # no links: beyond a lane's end the prediction goes straight on (as the reference)
    index = {ln.id: i for i, ln in enumerate(lanes)}
    return SimpleNamespace(lanes=lanes, lane_index=index, path_ahead=lambda lane_id, signals=0:
                           (lanes[index[lane_id]].shape, lanes[index[lane_id]].s))


def test_lane_velocity_same_as_per_point():
    rng = np.random.default_rng(3)
    net = _fake_net(rng)
    me = SimpleNamespace(net=net, horizon=1.5)
    for _ in range(400):
        lane = f"e{rng.integers(0, 5)}_0"  # e4_0: unknown lane
        length = net.lanes[int(lane[1])].length if lane in net.lane_index else 10.0
        pos = float(rng.uniform(-1.0, length + 5.0))
        speed = float(rng.choice([0.0, 0.3, rng.uniform(0.5, 20.0)]))
        hv = (float(rng.normal()), float(rng.normal()))
        assert (lane_velocity(me.net, me.horizon, lane, pos, speed, hv)
                == _lane_velocity_ref(net, 1.5, lane, pos, speed, hv))


def _context(rng: np.random.Generator, tc, n: int) -> dict:
    res = {}
    for i in range(n):
        xy = tuple(rng.normal(size=2) * 30.0)
        r = {tc.VAR_POSITION: xy, tc.VAR_ANGLE: float(rng.uniform(0, 360)),
             tc.VAR_SPEED: float(rng.uniform(0, 15)), tc.VAR_LANE_ID: f"e{i % 5}_0"}
        if i % 4 == 3:  # a person (one riding)
            r[tc.VAR_VEHICLE] = "bus" if i == 7 else ""
        else:
            r.update({tc.VAR_LENGTH: 4.5, tc.VAR_WIDTH: 1.8, tc.VAR_VEHICLECLASS: "passenger",
                      tc.VAR_LANEPOSITION: float(rng.uniform(0, 30))})
        res[f"a{i}"] = r
    return res


def test_agents_kept_same_as_all():
    """Only the kept agents get the lane velocity / on_road: the same as the full list."""
    libsumo = pytest.importorskip("libsumo")
    tc = libsumo.constants
    rng = np.random.default_rng(5)
    net = _fake_net(rng)
    net.lane_function = {}
    res = _context(rng, tc, 40)
    sumo = SimpleNamespace(vehicle=SimpleNamespace(getContextSubscriptionResults=lambda _: res))

    def fresh() -> Perception:
        p = object.__new__(Perception)
        p.sumo, p.net, p.ego_id, p.horizon, p._tc, p._prev_person = sumo, net, "ego", 1.5, tc, {}
        return p

    from lexsumo.driving.scene import EgoState

    ego = EgoState(1.0, -2.0, 0.3, 5.0)
    full, n_full = fresh().agents(ego, 10.0)
    kept, n_kept = fresh().agents(ego, 10.0, keep=16)
    assert n_full == n_kept == len(full) == 39 and len(kept) == 16
    assert kept == full[:16]
    assert any(a.kind == KIND_VEHICLE and (a.vx, a.vy) != (0.0, 0.0) for a in kept)


def _point_at_ref(shape, s, pos, lat=0.0):
    """``point_at`` as it was (np.clip on scalars)."""
    import math

    pos = float(np.clip(pos, 0.0, s[-1]))
    k = int(np.clip(np.searchsorted(s, pos, side="right") - 1, 0, len(s) - 2))
    a, b = shape[k], shape[k + 1]
    L = float(s[k + 1] - s[k]) or 1e-9
    t = (pos - s[k]) / L
    h = math.atan2(b[1] - a[1], b[0] - a[0])
    base = a + t * (b - a)
    return np.array([base[0] - lat * math.sin(h), base[1] + lat * math.cos(h), h])


@pytest.mark.parametrize("n_points", [2, 5])
def test_point_at_and_project_with_segments_same_as_before(n_points):
    from lexsumo.sumo.polyline import point_at

    rng = np.random.default_rng(10 + n_points)
    shape = np.cumsum(rng.normal(size=(n_points, 2)) * 10.0, axis=0)
    s = _arc(shape)
    seg = np.hstack([shape[:-1], shape[1:]])
    for p in rng.normal(size=(200, 2)) * 30.0:
        assert project(shape, s, p, seg) == _project_ref(shape, s, p)
    for pos in [*rng.uniform(-5.0, s[-1] + 5.0, 200), 0.0, float(s[-1]), float(s[1])]:
        lat = float(rng.normal())
        assert np.array_equal(point_at(shape, s, pos, lat), _point_at_ref(shape, s, pos, lat))


def test_frame_changes_same_as_stacked():
    """world_to_local / vec_world_to_local fill their output instead of np.stack: the
    same values."""
    from lexsumo.driving.scene import EgoState, vec_world_to_local, world_to_local

    rng = np.random.default_rng(5)
    for _ in range(300):
        ego = EgoState(*(rng.normal(size=3) * [300.0, 300.0, 3.0]), 5.0)
        c, s = np.cos(ego.yaw), np.sin(ego.yaw)
        for shape in [(2,), (5, 2), (8, 24, 2)]:
            v = rng.normal(size=shape) * 300.0
            d = v - np.array([ego.x, ego.y])
            ref = np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], -1)
            rot = np.stack([c * v[..., 0] + s * v[..., 1], -s * v[..., 0] + c * v[..., 1]], -1)
            assert np.array_equal(world_to_local(ego, v), ref)
            assert np.array_equal(vec_world_to_local(ego, v), rot)


def test_lane_order_rounding_same_as_round_of_numpy_floats():
    """_lanes_world sorts by np.round(dist, 1) (one call) instead of round(dist[k], 1)."""
    rng = np.random.default_rng(6)
    d = np.concatenate([rng.uniform(0, 60, 20000), np.arange(0, 60, 0.05)])
    assert np.round(d, 1).tolist() == [float(round(v, 1)) for v in d]
