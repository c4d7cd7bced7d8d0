"""The traffic rulebook's rules on hand-built scenes (local frame, ego 4.5 x 1.8 m)."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from lexsumo.core.rulebook import get_rule
from lexsumo.driving.planner_config import RULEBOOKS, PlannerConfig
from lexsumo.driving.rules.driving import PAPER_RULES
from lexsumo.driving.scene import KIND_PEDESTRIAN, KIND_VEHICLE, make_scene

jax.config.update("jax_enable_x64", True)

LANE_W = 3.2


def _lanes(n: int = 2, ok=None, speed: float = 13.89) -> list[dict]:
    ok = ok if ok is not None else [True] * n
    return [{"xy": [[-20.0, i * LANE_W], [80.0, i * LANE_W]], "width": LANE_W, "ok": ok[i],
             "speed": speed} for i in range(n)]


def _straight(v: float, y: float = 0.0, k: int = 15, dt: float = 0.1) -> tuple:
    t = np.arange(1, k + 1) * dt
    st = np.stack([v * t, np.full(k, y), np.zeros(k), np.full(k, v)], axis=1)
    return jnp.asarray(st), jnp.asarray(t)


def _rule(name: str, **kw):
    return get_rule(name, **kw).fn


def test_presets_and_backwards_compatibility():
    assert [r["name"] for r in PlannerConfig().rule_specs] == list(PAPER_RULES)
    assert PlannerConfig().rulebook == "paper"
    cfg = PlannerConfig(rulebook="traffic")
    assert cfg.rule_specs == RULEBOOKS["traffic"]
    explicit = PlannerConfig(rules=[{"name": "progress"}])
    assert explicit.rulebook == "custom" and len(explicit.rules) == 1
    with pytest.raises(ValueError, match="planner.rulebook"):
        PlannerConfig(rulebook="nope")


def test_red_light_on_adjacent_lane_is_a_violation_green_is_not():
    # two-lane approach, stop lines 10 m ahead on both lanes; ego in the left lane
    stops = [{"xy": (10.0, i * LANE_W), "heading": 0.0, "half_width": LANE_W / 2,
              "active": 1.0} for i in range(2)]
    fn = _rule("traffic_light")
    scene = make_scene(_lanes(), [], (60, 0), 10.0, stops=stops)
    st, t = _straight(10.0, y=LANE_W)  # front crosses x = 10 at ~0.8 s
    assert float(fn(st, t, scene)) > 0.0
    st_stop, _ = _straight(0.0, y=LANE_W)
    assert float(fn(st_stop, t, scene)) == 0.0
    green = make_scene(_lanes(), [], (60, 0), 10.0,
                       stops=[dict(s, active=0.0) for s in stops])
    assert float(fn(st, t, green)) == 0.0
    g = jax.grad(lambda s: fn(s, t, scene))(st)
    assert float(jnp.abs(g).sum()) > 0.0


def test_bus_in_next_lane_and_min_gap_queue_do_not_violate_collision():
    coll = _rule("avoid_collision", footprint="capsule", lane_type=True)
    bus = {"xy": (0.0, LANE_W), "vel": (0.0, 0.0), "heading": 0.0, "length": 12.5,
           "width": 2.4, "mass": 12000.0, "kind": KIND_VEHICLE}
    # queue: leader 4.5 m car, 1.0 m (SUMO minGap) ahead of the ego's front bumper
    lead = {"xy": (2.25 + 1.0 + 2.25, 0.0), "vel": (0.0, 0.0), "heading": 0.0,
            "length": 4.5, "width": 1.8, "mass": 1500.0, "kind": KIND_VEHICLE}
    st, t = _straight(0.0)
    for agent in (bus, lead):
        scene = make_scene(_lanes(), [agent], (60, 0), 0.0)
        assert float(coll(st, t, scene)) == 0.0
        # the paper's discs do flag the bus in the next lane
    paper = _rule("avoid_collision")
    assert float(paper(st, t, make_scene(_lanes(), [bus], (60, 0), 0.0))) > 0.0
    # an actual overlap still is one
    hit = make_scene(_lanes(), [dict(lead, xy=(4.0, 0.0))], (60, 0), 0.0)
    assert float(coll(st, t, hit)) > 0.0


def test_sidewalk_pedestrian_gets_no_on_road_distance():
    coll = _rule("avoid_collision", footprint="capsule", lane_type=True)
    # person on the inner half of a 2 m sidewalk: 1.6 + 0.5 m from the lane centre
    ped = {"xy": (5.0, -2.1), "vel": (0.0, 0.0), "length": 0.5, "width": 0.5,
           "mass": 75.0, "kind": KIND_PEDESTRIAN, "on_road": 0.0}
    st, t = _straight(8.0)
    assert float(coll(st, t, make_scene(_lanes(), [ped], (60, 0), 8.0))) == 0.0
    unknown = dict(ped, on_road=-1.0)  # distance band (paper): 2 m safety applies
    assert float(coll(st, t, make_scene(_lanes(), [unknown], (60, 0), 8.0))) > 0.0


def test_progress_rate_is_zero_at_the_desired_speed():
    fn = _rule("progress_rate")
    scene = make_scene(_lanes(speed=13.0), [], (60, 0), 13.0)
    st, t = _straight(13.0)
    assert float(fn(st, t, scene)) == 0.0
    slow, _ = _straight(5.0)
    assert float(fn(slow, t, scene)) > 0.0


def test_safe_distance_curve_speed_right_of_way():
    lead = {"xy": (12.0, 0.0), "vel": (10.0, 0.0), "heading": 0.0, "length": 4.5,
            "width": 1.8, "mass": 1500.0, "kind": KIND_VEHICLE}
    scene = make_scene(_lanes(), [lead], (60, 0), 10.0)
    st, t = _straight(10.0)
    sd = _rule("safe_distance")
    assert float(sd(st, t, scene)) > 0.0  # gap 7.5 m < 1 + 10 m
    far = make_scene(_lanes(), [dict(lead, xy=(20.0, 0.0))], (60, 0), 10.0)
    assert float(sd(st, t, far)) == 0.0
    # curve: R = 20 m at 10 m/s -> 5 m/s² > 3
    k = 15
    tt = np.arange(1, k + 1) * 0.1
    yaw = 10.0 / 20.0 * tt
    curve = jnp.asarray(np.stack([20 * np.sin(yaw), 20 * (1 - np.cos(yaw)), yaw,
                                  np.full(k, 10.0)], axis=1))
    cs = _rule("curve_speed")
    assert float(cs(curve, jnp.asarray(tt), scene)) > 0.0
    assert float(cs(st, t, scene)) == 0.0
    zone = make_scene(_lanes(), [], (60, 0), 10.0,
                      zones=[{"xy": (8.0, 0.0), "radius": 2.0, "t0": 0.0, "t1": 5.0}])
    row = _rule("right_of_way")
    assert float(row(st, t, zone)) > 0.0
    stop, _ = _straight(0.0)
    assert float(row(stop, t, zone)) == 0.0


def _binds_from_the_braking_distance(name: str, scene) -> None:
    """13.9 m/s towards a red line / closed zone ``scene`` holds 30-35 m ahead: coasting
    violates ``name`` (the braking distance from the horizon's end), the rule without a
    braking distance (decel 0) does not, braking at 4.5 m/s² from t = 0 does not."""
    fn = _rule(name)
    coast, t = _straight(13.9)
    assert float(fn(coast, t, scene)) > 0.0
    assert float(_rule(name, decel=0.0)(coast, t, scene)) == 0.0  # the old rule
    v = np.maximum(13.9 - 4.5 * np.asarray(t), 0.0)  # braking at 4.5 m/s² from t = 0
    x = np.cumsum(v * 0.1)
    brake = jnp.asarray(np.stack([x, 0 * x, 0 * x, v], axis=1))
    assert float(fn(brake, t, scene)) == 0.0
    with pytest.raises(ValueError, match="decel"):
        _rule(name, decel=-1.0)


def test_a_closed_zone_binds_from_the_braking_distance_not_only_at_its_edge():
    # a zone 35 m ahead closed over the whole horizon: the coasting ego stays 12 m short
    # of it within the 1.5 s, but a stop at 4.5 m/s² from there needs 21 m
    zone = {"xy": (35.0, 0.0), "radius": 3.0, "t0": 0.0, "t1": 9.0}
    _binds_from_the_braking_distance(
        "right_of_way", make_scene(_lanes(1), [], (60, 0), 13.9, zones=[zone]))
    # the braking distance counts towards a zone ahead of the capsule's front end
    # (4.5 m long, 1.8 m wide: at x + 1.35 m), not to one the ego has reached
    fn = _rule("right_of_way")
    st, tt = jnp.asarray([[18.0, 0.0, 0.0, 13.9]]), jnp.asarray([1.0])
    beside = dict(zone, radius=2.0)  # 4 m to the side: outside, braking distance aside
    for x, binds in ((19.0, False), (21.0, True)):
        sc = make_scene(_lanes(1), [], (60, 0), 13.9, zones=[dict(beside, xy=(x, 4.0))])
        assert (float(fn(st, tt, sc)) > 0.0) == binds
    # nor while the zone is open
    later = make_scene(_lanes(1), [], (60, 0), 13.9, zones=[dict(zone, t0=2.0)])
    assert float(fn(*_straight(13.9), later)) == 0.0


def test_red_light_binds_from_the_braking_distance_not_only_at_the_line():
    # 13.9 m/s, line 30 m ahead: the front reaches x = 23 m within the horizon, short of
    # the line, but a stop at 4.5 m/s² from the last sample needs 21 m more
    stop = [{"xy": (30.0, 0.0), "heading": 0.0, "half_width": LANE_W / 2, "active": 1.0}]
    _binds_from_the_braking_distance(
        "traffic_light", make_scene(_lanes(1), [], (60, 0), 13.9, stops=stop))


def test_progress_rate_target_does_not_rise_with_a_faster_lane_ahead():
    # the ego at the end of a slow junction lane (5 m/s), a 12 m/s lane starts at its nose:
    # driving on must violate progress_rate less than standing (it stood for 40 s)
    lanes = [{"xy": [[-20.0, 0.0], [0.5, 0.0]], "width": LANE_W, "ok": 1.0, "speed": 5.0},
             {"xy": [[0.5, 0.0], [60.0, 0.0]], "width": LANE_W, "ok": 1.0, "speed": 12.0}]
    scene = make_scene(lanes, [], (60, 0), 0.0)
    fn = _rule("progress_rate")
    t = np.arange(1, 16) * 0.1
    v = 2.0 * t
    go = jnp.asarray(np.stack([np.cumsum(v * 0.1), 0 * t, 0 * t, v], axis=1))
    stand, _ = _straight(0.0)
    assert float(fn(go, jnp.asarray(t), scene)) < float(fn(stand, jnp.asarray(t), scene))


def test_route_lane_pulls_off_a_lane_to_leave_only():
    from lexsumo.driving.scene import LANE_LEAVE, LANE_ROUTE, LANE_SLOW, LANE_USABLE

    fn = _rule("route_lane")
    st, t = _straight(10.0, y=LANE_W)  # in lane 1 all along
    for level, violated in ((LANE_LEAVE, True), (LANE_SLOW, True), (LANE_USABLE, False),
                            (LANE_ROUTE, False)):
        scene = make_scene(_lanes(2, ok=[LANE_ROUTE, level]), [], (60, 0), 10.0)
        assert (float(fn(st, t, scene)) > 0.0) == violated, level
    leave = make_scene(_lanes(2, ok=[LANE_ROUTE, LANE_LEAVE]), [], (60, 0), 10.0)
    g = jax.grad(lambda s: fn(s, t, leave))(st)
    assert float(g[:, 1].sum()) > 0.0  # moving right (towards lane 0) lowers it
    in_route, _ = _straight(10.0, y=0.0)
    assert float(fn(in_route, t, leave)) == 0.0
    drivable = get_rule("drivable_area").fn
    assert float(drivable(st, t, leave)) == 0.0  # a lane to leave is still drivable
    assert float(_rule("lane_centering", lanes="ok")(st, t, leave)) == 0.0


def test_junction_polygon_is_drivable_and_its_outside_distance_is_exact():
    from lexsumo.driving.rules.geometry import outside_areas
    from lexsumo.driving.scene import AREA_POINTS, area_polygon

    square = np.array([[0.0, -10.0], [20.0, -10.0], [20.0, 10.0], [0.0, 10.0]])
    poly = area_polygon(square)
    assert poly.shape == (AREA_POINTS, 2) and np.all(poly[4:] == square[-1])
    a = np.linspace(0, 6.2, 60)
    many = np.stack([np.cos(a) * 10, np.sin(a) * 10], axis=1)
    assert area_polygon(many).shape == (AREA_POINTS, 2)  # hull, decimated
    scene = make_scene(_lanes(1), [], (60, 0), 5.0, areas=[square])
    p = jnp.asarray([[5.0, 0.0], [25.0, 0.0], [5.0, -13.0], [-1.0, 11.0]])
    d = np.asarray(outside_areas(p, scene.area_xy, scene.area_mask))
    assert d[0] == 0.0  # inside
    np.testing.assert_allclose(d[1:], [5.0, 3.0, np.sqrt(2.0)], atol=1e-6)
    # the derivative: none inside, outside the unit vector away from the nearest edge
    g = jax.grad(lambda q: jnp.sum(outside_areas(q, scene.area_xy, scene.area_mask)))(p)
    np.testing.assert_allclose(g, [[0, 0], [1, 0], [0, -1], [-0.5**0.5, 0.5**0.5]], atol=1e-9)
    # without a polygon: BIG (the lanes decide)
    none = make_scene(_lanes(1), [], (60, 0), 5.0)
    assert float(outside_areas(p, none.area_xy, none.area_mask)[0]) >= 1e3

    # the ego 6 m left of a single lane: off the road, unless inside the junction polygon
    fn = _rule("drivable_area", areas=True, exact=True, ego_length=4.5, ego_width=1.8)
    st, t = _straight(2.0, y=6.0)
    st = st.at[:, 0].add(5.0)  # x 5.2 .. 8 m: the whole footprint inside the square
    assert float(fn(st, t, none)) > 1.0
    assert float(fn(st, t, scene)) == 0.0
    g = jax.grad(lambda s: fn(s, t, none))(st)
    assert float(g[:, 1].sum()) > 0.0  # moving right (to the lane) lowers it


def test_exact_corner_distance_on_a_curved_lane():
    # a 12 m-radius left curve; the ego on its centre line, tangent to it
    R, a = 12.0, np.linspace(-0.8, 0.8, 40)
    xy = np.stack([R * np.sin(a), R - R * np.cos(a)], axis=1)
    scene = make_scene([{"xy": xy, "width": 3.2, "ok": True, "speed": 10.0}], [], (20, 5), 3.0)
    th = np.linspace(0.0, 0.4, 15)  # driving along the arc
    st = jnp.asarray(np.stack([R * np.sin(th), R - R * np.cos(th), th, np.full(15, 3.0)], 1))
    t = jnp.asarray(np.arange(1, 16) * 0.1)
    exact = _rule("drivable_area", exact=True, ego_length=4.5, ego_width=1.8)
    assert float(exact(st, t, scene)) == 0.0  # every corner within 1.6 m of the arc
    off = st.at[:, 1].add(1.5)  # 1.5 m further left: a corner leaves the lane
    assert float(exact(off, t, scene)) > 0.0
    with pytest.raises(ValueError, match="exact"):
        get_rule("drivable_area", exact="yes")


def test_drivable_margin_counts_a_corner_on_the_marking_as_inside():
    scene = make_scene(_lanes(1), [], (60, 0), 5.0)  # one 3.2 m lane on y = 0
    for exact in (False, True):
        strict = _rule("drivable_area", exact=exact, ego_length=4.5, ego_width=1.8)
        marking = _rule("drivable_area", exact=exact, ego_length=4.5, ego_width=1.8,
                        margin=0.1)
        on_line, t = _straight(5.0, y=0.75)  # left corners 0.05 m beyond the lane's edge
        assert float(strict(on_line, t, scene)) > 0.0
        assert float(marking(on_line, t, scene)) == 0.0
        beyond, _ = _straight(5.0, y=0.9)  # 0.2 m beyond: still outside
        assert float(marking(beyond, t, scene)) > 0.0
    with pytest.raises(ValueError, match="margin"):
        get_rule("drivable_area", margin=-0.1)


def test_safe_distance_is_krauss_gap_behind_a_faster_leader():
    # fokr_bs_demo's takeover: ego 10.8 m/s, 11.1 m behind a car at 13.15 m/s. The headway
    # alone (1 + 10.8 m) is short, but the leader pulls away: Krauss's safe gap
    # tau v + (v² - v_a²) / (2 b) is 4.55 m, so the rule holds; an equally fast or slower
    # leader at that gap violates it, and no leader may be closer than d_min
    sd = _rule("safe_distance")
    st, t = _straight(10.8)

    def lead(gap: float, v_a: float) -> object:
        car = {"xy": (gap + 4.5, 0.0), "vel": (v_a, 0.0), "heading": 0.0, "length": 4.5,
               "width": 1.8, "mass": 1500.0, "kind": KIND_VEHICLE}
        return make_scene(_lanes(), [car], (60, 0), 10.8)

    assert float(sd(st, t, lead(11.1, 13.15))) == 0.0
    assert float(sd(st, t, lead(11.1, 10.8))) > 0.0
    assert float(sd(st, t, lead(11.1, 8.0))) > float(sd(st, t, lead(11.1, 10.8)))
    assert float(sd(st, t, lead(0.3, 13.15))) > 0.0  # d_min still binds


def test_passing_safety_relaxes_only_cars_passing_from_behind_beside():
    # fokr_bs_demo's 2.5 m lanes: a car passes the standing ego 0.4 m beside it (capsule
    # clearance), inside safety_veh (0.5 m) but outside passing_safety (0.2 m)
    plain = _rule("avoid_collision", footprint="capsule")
    rule = _rule("avoid_collision", footprint="capsule", passing_safety=0.2)
    stand, t = _straight(0.0)
    drive, _ = _straight(10.0)

    def car(x: float, y: float, v: float) -> object:
        a = {"xy": (x, y), "vel": (v, 0.0), "heading": 0.0, "length": 4.5, "width": 1.8,
             "mass": 1500.0, "kind": KIND_VEHICLE}
        return make_scene(_lanes(), [a], (60, 0), 0.0)

    passer = car(-8.0, -2.2, 10.6)
    assert float(plain(stand, t, passer)) > 0.0
    assert float(rule(stand, t, passer)) == 0.0
    # the ego passing a standing car beside it keeps the full margin; so does a car from
    # behind in the ego's own corridor (a rear-end), and a real overlap counts in any case
    assert float(rule(drive, t, car(8.0, -2.2, 0.0))) > 0.0
    assert float(rule(stand, t, car(-8.0, 0.0, 10.6))) > 0.0
    assert float(rule(stand, t, car(-8.0, -1.9, 10.6))) > 0.0
    with pytest.raises(ValueError, match="passing_safety"):
        _rule("avoid_collision", passing_safety=-1.0)


def test_safe_distance_keeps_the_front_out_of_the_lane_of_a_car_beside():
    # A10KW at 0.1 s: the creeping ego (0.6 m/s, 0.26 rad towards the next lane) put its
    # front into the lane of a car standing beside it; SUMO, whose lanes are 1-D and
    # which places the ego by its front bumper, then had both on one lane with a gap of
    # -3.84 m: a collision, though the bodies were 0.35 m apart
    sd = _rule("safe_distance", corridor=0.6, ego_length=5.0)
    k, t = 5, jnp.arange(1, 6) * 0.1

    def ego(y: float, yaw: float) -> object:
        return jnp.asarray(np.tile([0.0, y, yaw, 0.6], (k, 1)))

    def car(x: float, y: float) -> object:
        return make_scene(_lanes(), [{"xy": (x, y), "vel": (0.0, 0.0), "heading": 0.0,
                                      "length": 5.0, "width": 1.8, "mass": 1500.0,
                                      "kind": KIND_VEHICLE}], (60, 0), 0.6)

    turning = ego(1.0, 0.26)  # front at y = 1.64, 1.56 m from the next lane's centre
    assert float(sd(turning, t, car(-0.6, LANE_W))) > 1.0  # beside: its lane entered
    assert float(sd(turning, t, car(-9.0, LANE_W))) == 0.0  # 4 m behind the ego's back
    assert float(sd(ego(0.0, 0.0), t, car(-0.6, LANE_W))) == 0.0  # beside, own lane kept
    assert float(sd(ego(0.0, 0.0), t, car(-7.0, 0.0))) == 0.0  # a follower 2 m behind
    # the penalty rises as the front moves into the lane (a gradient to steer back out)
    assert float(sd(ego(0.8, 0.26), t, car(-0.6, LANE_W))) < float(
        sd(turning, t, car(-0.6, LANE_W)))
