"""The paper's driving rules: Definition 1 (>= 0, zero iff satisfied, gradient zero only
there), finite-difference gradients, masks and parameters."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import lexsumo.driving.rules  # noqa: F401  (registers the rules)
from lexsumo.core.rulebook import get_rule
from lexsumo.driving.rules.driving import PAPER_RULES
from lexsumo.driving.scene import KIND_PEDESTRIAN, KIND_VEHICLE, make_scene

W = 3.5
XS = np.linspace(-60.0, 200.0, 24)
LANES = [
    {"xy": np.stack([XS, 0 * XS], 1), "width": W, "ok": 1.0, "speed": 13.89},
    {"xy": np.stack([XS[::-1], 0 * XS + W], 1), "width": W, "ok": 0.0, "speed": 13.89},
]
PED = {"xy": (15.0, -0.5), "vel": (0.0, 0.0), "heading": 1.57, "length": 0.5, "width": 0.6,
       "mass": 75.0, "kind": KIND_PEDESTRIAN}
CAR = {"xy": (40.0, W), "vel": (-10.0, 0.0), "heading": np.pi, "length": 4.5, "width": 1.8,
       "mass": 1500.0, "kind": KIND_VEHICLE}
SCENE = make_scene(LANES, [PED, CAR], (180.0, 0.0), 10.0)
TIMES = jnp.linspace(0.1, 1.5, 15)
FNS = {n: get_rule(n).fn for n in PAPER_RULES}
_VG = {n: jax.jit(jax.value_and_grad(lambda s, f=f: f(s, TIMES, SCENE))) for n, f in FNS.items()}


def _traj(y: float, v: float, x0: float = 0.0, yaw: float = 0.0) -> jnp.ndarray:
    x = x0 + v * np.cos(yaw) * np.asarray(TIMES)
    yy = y + v * np.sin(yaw) * np.asarray(TIMES)
    return jnp.asarray(np.stack([x, yy, np.full(15, yaw), np.full(15, v)], 1))


def _value_and_grad(name: str, states: jnp.ndarray) -> tuple[float, np.ndarray]:
    v, g = _VG[name](states)
    return float(v), np.asarray(g)


def test_satisfied_motion_gives_exact_zeros_and_zero_gradients() -> None:
    st = _traj(0.0, 10.0, x0=-40.0)  # centred in its lane, far behind the pedestrian
    for name in PAPER_RULES[:4]:
        v, g = _value_and_grad(name, st)
        assert v == 0.0, name
        assert np.all(g == 0.0), name
    v, g = _value_and_grad("progress", st)
    assert v > 200.0 and np.linalg.norm(g) > 0  # far from the goal: always violated


@pytest.mark.parametrize(
    ("name", "states"),
    [
        ("avoid_collision", _traj(0.0, 10.0, x0=5.0)),  # drives through the pedestrian
        ("drivable_area", _traj(W, 10.0)),  # in the oncoming lane
        ("drivable_area", _traj(-3.0, 10.0)),  # off-road to the right
        ("speed_limit", _traj(0.0, 16.0)),
        ("lane_centering", _traj(0.9, 10.0, yaw=0.05)),
        ("progress", _traj(0.0, 10.0)),
    ],
)
def test_violated_rule_is_positive_and_gradient_matches_finite_differences(
    name: str, states: jnp.ndarray
) -> None:
    v, g = _value_and_grad(name, states)
    assert v > 0.0
    assert np.linalg.norm(g) > 0.0
    rng = np.random.default_rng(0)
    fn = jax.jit(lambda s: FNS[name](s, TIMES, SCENE))
    eps = 1e-6
    for _ in range(6):  # directional derivatives along random directions
        d = jnp.asarray(rng.normal(size=states.shape))
        fd = (float(fn(states + eps * d)) - float(fn(states - eps * d))) / (2 * eps)
        np.testing.assert_allclose(np.sum(g * np.asarray(d)), fd, rtol=1e-4, atol=1e-6)


@pytest.mark.parametrize("name", PAPER_RULES)
def test_gradient_vanishes_only_where_satisfied_on_random_motions(name: str) -> None:
    """Definition 1 over 400 random motions around the pedestrian and both lanes."""
    rng = np.random.default_rng(1)
    n = 400
    y = rng.uniform(-4.0, 6.0, n)
    v = rng.uniform(0.0, 20.0, n)
    x0 = rng.uniform(-10.0, 20.0, n)
    yaw = rng.uniform(-0.6, 0.6, n)
    centred = rng.random(n) < 0.3  # a third exactly on a lane centre, heading along it
    y[centred] = rng.choice([0.0, W], centred.sum())
    yaw[centred] = 0.0
    batch = jnp.stack([_traj(*a) for a in zip(y, v, x0, yaw, strict=True)])
    # the batch reorders _traj's arguments as (y, v, x0, yaw)
    vals, grads = jax.jit(jax.vmap(_VG[name]))(batch)
    vals, gnorm = np.asarray(vals), np.linalg.norm(np.asarray(grads).reshape(n, -1), axis=1)
    assert np.all(vals >= 0.0)
    assert np.all(np.isfinite(gnorm))
    assert np.all(gnorm[vals > 0] > 0.0), "stationary point with a positive violation"
    assert np.all(gnorm[vals == 0] == 0.0)
    if name != "progress":
        assert 0 < np.sum(vals == 0) < n, "the sample must contain satisfied and violated motions"


def test_agent_mask_removes_an_agent_and_safety_distance_scales_reach() -> None:
    st = _traj(1.3, 10.0, x0=5.0)  # passes 1.8 m left of the pedestrian, clear of the car
    fn = FNS["avoid_collision"]
    assert float(fn(st, TIMES, SCENE)) > 0.0
    masked = SCENE._replace(agent_mask=np.zeros_like(SCENE.agent_mask))
    assert float(fn(st, TIMES, masked)) == 0.0
    small = get_rule("avoid_collision", safety_ped=0.0).fn
    assert float(small(st, TIMES, SCENE)) == 0.0  # footprints alone do not touch


def test_collision_violation_grows_with_relative_speed() -> None:
    fn = FNS["avoid_collision"]
    slow = jnp.asarray(np.tile([12.0, -0.5, 0.0, 2.0], (15, 1)))
    fast = slow.at[:, 3].set(15.0)
    assert float(fn(fast, TIMES, SCENE)) > 10 * float(fn(slow, TIMES, SCENE)) > 0.0


def test_oncoming_vehicle_is_predicted_at_constant_velocity() -> None:
    fn = FNS["avoid_collision"]
    parked = np.tile([27.0, W, 0.0, 0.0], (15, 1))  # the car reaches x = 27 at t = 1.3 s
    v = float(fn(jnp.asarray(parked), TIMES, SCENE))
    only_ped = SCENE._replace(agent_mask=np.array([True] + [False] * 15))
    assert v > 0.0 and float(fn(jnp.asarray(parked), TIMES, only_ped)) == 0.0


def test_lane_centering_any_lane_versus_matching_lanes_only() -> None:
    st = _traj(W, 10.0)  # centred in the oncoming lane
    assert float(FNS["lane_centering"](st, TIMES, SCENE)) == 0.0
    ok_only = get_rule("lane_centering", lanes="ok").fn
    assert float(ok_only(st, TIMES, SCENE)) > 0.0


def test_lane_centering_tolerance_widens_by_the_scene_slack() -> None:
    fn = get_rule("lane_centering", tolerance=0.5).fn
    st = _traj(0.8, 10.0)  # 0.8 m off the centre: 0.3 m beyond the tolerance
    assert float(fn(st, TIMES, SCENE)) == pytest.approx(15 * 0.3**2)
    assert float(fn(st, TIMES, SCENE._replace(center_slack=np.asarray(0.25)))) == \
        pytest.approx(15 * 0.05**2)
    assert float(fn(st, TIMES, SCENE._replace(center_slack=np.asarray(0.5)))) == 0.0


def test_speed_limit_uses_the_nearest_lane() -> None:
    lanes = [dict(LANES[0]), dict(LANES[1], speed=20.0)]
    sc = make_scene(lanes, [], (180.0, 0.0), 15.0)
    fn = FNS["speed_limit"]
    assert float(fn(_traj(0.0, 15.0), TIMES, sc)) > 0.0
    assert float(fn(_traj(W, 15.0), TIMES, sc)) == 0.0


def _braking(v0: float, a: float) -> jnp.ndarray:
    v = np.maximum(v0 - a * np.asarray(TIMES), 0.0)
    x = np.cumsum(v) * 0.1
    return jnp.asarray(np.stack([x, 0 * x, 0 * x, v], 1))


def test_speed_limit_decel_lets_an_ego_over_the_limit_brake_gently() -> None:
    sc = make_scene(LANES, [], (180.0, 0.0), 16.0)  # 2.1 m/s over the 13.89 m/s limit
    plain, gentle = FNS["speed_limit"], get_rule("speed_limit", decel=3.0).fn
    # braking at 3 m/s² complies with decel=3 (and at 6 as well); without decel only the
    # harder braking reduces the violation, and neither removes it at the first samples
    assert float(gentle(_braking(16.0, 3.0), TIMES, sc)) == 0.0
    assert float(gentle(_braking(16.0, 6.0), TIMES, sc)) == 0.0
    assert float(gentle(_braking(16.0, 2.0), TIMES, sc)) > 0.0
    assert float(gentle(_traj(0.0, 16.0), TIMES, sc)) > 0.0  # holding the speed does not
    assert 0.0 < float(plain(_braking(16.0, 6.0), TIMES, sc)) < float(
        plain(_braking(16.0, 3.0), TIMES, sc))
    # below the limit it is the plain rule
    assert float(gentle(_traj(0.0, 13.0), TIMES, sc)) == float(plain(_traj(0.0, 13.0), TIMES, sc))
    with pytest.raises(ValueError, match="decel"):
        get_rule("speed_limit", decel=0.0)


def test_bad_parameters_raise_value_errors_naming_them() -> None:
    with pytest.raises(ValueError, match="avoid_collision"):
        get_rule("avoid_collision", safety=1.0)  # unknown keyword
    with pytest.raises(ValueError, match="safety_ped"):
        get_rule("avoid_collision", safety_ped=-1.0)
    with pytest.raises(ValueError, match="lanes"):
        get_rule("lane_centering", lanes="left")
    with pytest.raises(ValueError, match="unknown rule 'nope'"):
        get_rule("nope")


def _walker_scene(y: float) -> object:
    walker = dict(PED, xy=(12.0, y), vel=(1.4, 0.0), heading=0.0)
    return make_scene(LANES, [walker], (180.0, 0.0), 10.0)


def test_sidewalk_walker_gets_the_off_road_safety_distance_and_a_road_walker_the_full_one() -> None:
    # ego centred in its lane, straight ahead at 10 m/s, passing the walker at 12-27 m
    st = _traj(0.0, 10.0)
    fn = FNS["avoid_collision"]
    # sidewalk 3.2 m right of the lane centre (lane edge at -1.75 m): ego disc 1.17 m +
    # walker disc 0.31 m + 2 m reaches 3.48 m > 3.2 m; with the 0.3 m off-road distance
    # it reaches 1.78 m and the straight-ahead motion is clear
    assert float(fn(st, TIMES, _walker_scene(-3.2))) == 0.0
    full = get_rule("avoid_collision", safety_ped_off_road=2.0).fn
    assert float(full(st, TIMES, _walker_scene(-3.2))) > 0.0
    # a walker in the lane (1.6 m right of its centre) keeps the full 2 m distance
    v, g = jax.value_and_grad(lambda s: fn(s, TIMES, _walker_scene(-1.6)))(st)
    assert float(v) > 0.0 and float(jnp.linalg.norm(g)) > 0.0
    none_off = get_rule("avoid_collision", safety_ped_off_road=0.0).fn
    assert float(none_off(st, TIMES, _walker_scene(-1.6))) == float(v)
    # 0.2 m left of the centre the 0.3 m distance would clear it (1.78 m < 1.8 m): 2 m holds
    assert float(fn(_traj(0.2, 10.0), TIMES, _walker_scene(-1.6))) > 0.0
    # at the kerb edge (1 m outside the lane) the full distance still holds
    assert float(fn(st, TIMES, _walker_scene(-2.7))) > 0.0
    assert float(get_rule("avoid_collision", off_road_margin=0.5).fn(
        st, TIMES, _walker_scene(-2.7))) == 0.0
    with pytest.raises(ValueError, match="safety_ped_off_road"):
        get_rule("avoid_collision", safety_ped_off_road=-1.0)


def test_polyline_distance_gradient_is_the_nearest_segments_as_autodiff_of_the_plain_min() -> None:
    """The custom derivative (the nearest segment's e/|e|) equals reverse and forward
    mode through every segment's distance and their minimum; the value is the same min."""
    from lexsumo.driving.rules.geometry import BIG, polyline_distance

    def plain(p: jax.Array, lane_xy: jax.Array) -> jax.Array:
        a, d = lane_xy[:, :-1], lane_xy[:, 1:] - lane_xy[:, :-1]
        q = p[..., None, None, :] - a
        t = jnp.clip(jnp.sum(q * d, -1) / (jnp.sum(d * d, -1) + 1e-12), 0.0, 1.0)
        e = q - t[..., None] * d
        return jnp.min(jnp.sqrt(jnp.sum(e * e, -1) + 1e-12), axis=-1)

    rng = np.random.default_rng(3)
    lanes = jnp.asarray(np.cumsum(rng.normal(0.0, 3.0, (5, 7, 2)) + [4.0, 0.0], axis=1))
    mask = jnp.asarray([True, True, True, True, False])
    pts = jnp.asarray(rng.normal(0.0, 12.0, (6, 4, 2)))  # some beyond the polylines' ends
    got = polyline_distance(pts, lanes, mask)
    np.testing.assert_array_equal(got[..., :4], plain(pts, lanes)[..., :4])
    np.testing.assert_array_equal(got[..., 4], BIG)  # the masked lane
    w = jnp.asarray(rng.normal(size=(6, 4, 4)))

    def loss(f):  # noqa: ANN001, ANN202
        return lambda p: jnp.sum(w * f(p)[..., :4] ** 2)

    g_new = jax.grad(loss(lambda p: polyline_distance(p, lanes, mask)))(pts)
    g_ref = jax.grad(loss(lambda p: plain(p, lanes)))(pts)
    np.testing.assert_allclose(g_new, g_ref, rtol=1e-9, atol=1e-9)
    tangent = jnp.asarray(rng.normal(size=pts.shape))
    _, j_new = jax.jvp(lambda p: polyline_distance(p, lanes, mask)[..., :4], (pts,), (tangent,))
    _, j_ref = jax.jvp(lambda p: plain(p, lanes)[..., :4], (pts,), (tangent,))
    np.testing.assert_allclose(j_new, j_ref, rtol=1e-9, atol=1e-9)
