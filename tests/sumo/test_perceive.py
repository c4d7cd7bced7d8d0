"""Perception on a real SUMO scene (the game's ``cross`` junction): stop lines on every
approach lane, drivable lanes from SUMO's lane graph, the traffic rules on them."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

libsumo = pytest.importorskip("libsumo")

import jax.numpy as jnp  # noqa: E402

import lexsumo.driving.rules  # noqa: E402,F401  (registers the rules)
from lexsumo.core.rulebook import get_rule  # noqa: E402
from lexsumo.driving.scene import EgoState  # noqa: E402
from lexsumo.sumo.convert import centre_from_front, yaw_from_angle  # noqa: E402
from lexsumo.sumo.network import load_network  # noqa: E402
from lexsumo.sumo.perceive import Perception  # noqa: E402
from lexsumo.sumo.route import RoutePath  # noqa: E402

GAME = Path(libsumo.__file__).parents[1] / "sumo" / "tools" / "game" / "cross"


@pytest.fixture(scope="module")
def red_approach():
    """A vehicle within 60 m of a red light on cross (SUMO drives everything)."""
    if not (GAME / "cross.net.xml").is_file():
        pytest.skip("SUMO game scenarios not installed")
    libsumo.start(["sumo", "-n", str(GAME / "cross.net.xml"), "-r", str(GAME / "cross.rou.xml"),
                   "-a", str(GAME / "cross.tls.add.xml"), "--no-step-log", "--no-warnings"])
    try:
        for _ in range(3000):
            libsumo.simulationStep()
            for v in libsumo.vehicle.getIDList():
                tls = libsumo.vehicle.getNextTLS(v)
                lane = libsumo.vehicle.getLaneID(v)
                if (tls and tls[0][3] in "rR" and 15 < tls[0][2] < 50 and lane
                        and not lane.startswith(":")):
                    yield v
                    return
        pytest.skip("no vehicle before a red light")
    finally:
        libsumo.close()


def _perception(v: str) -> tuple[Perception, EgoState]:
    net = load_network(GAME / "cross.net.xml")
    edges = list(libsumo.vehicle.getRoute(v))[libsumo.vehicle.getRouteIndex(v):]
    route = RoutePath(net, edges, libsumo.vehicle.getLaneIndex(v))
    px, py = libsumo.vehicle.getPosition(v)
    yaw = yaw_from_angle(libsumo.vehicle.getAngle(v))
    x, y = centre_from_front(px, py, yaw, libsumo.vehicle.getLength(v))
    route.project(np.array([x, y]), window=1e9)
    per = Perception(libsumo, net, v, route)
    per.subscribe()
    libsumo.simulationStep()  # fill the context subscriptions
    return per, EgoState(x, y, yaw, 0.0)


def test_red_light_binds_every_approach_lane_and_lane_ok(red_approach):
    v = red_approach
    per, ego = _perception(v)
    if libsumo.vehicle.getNextTLS(v)[0][3] not in "rR":
        pytest.skip("the light changed")
    scene = per.perceive(ego, libsumo.simulation.getTime()).scene
    edge = libsumo.vehicle.getRoadID(v)
    n_lanes = libsumo.edge.getLaneNumber(edge)
    assert int((scene.stop_active > 0.5).sum()) >= 1
    rule = get_rule("traffic_light").fn
    t = jnp.arange(1, 16) * 0.1
    # drive 60 m straight along each stop line's lane: crossing on red violates
    for s in range(n_lanes):
        if scene.stop_active[s] < 0.5:
            continue
        h = float(scene.stop_heading[s])
        c = np.asarray(scene.stop_xy[s]) - 15.0 * np.array([np.cos(h), np.sin(h)])
        d = 20.0 * np.array([np.cos(h), np.sin(h)])
        st = jnp.asarray([[*(c + d * k / 15), h, 20.0] for k in range(1, 16)])
        assert float(rule(st, t, scene)) > 0.0
    # lane_ok levels of the current edge's lanes from SUMO's best lanes: a route lane if
    # the route continues from it without a change, else usable while the reserve (the
    # ego's own lane 80 m, others 200 m) remains, then to leave; all drivable
    from lexsumo.driving.scene import LANE_LEAVE, LANE_ROUTE, LANE_USABLE
    from lexsumo.sumo.lanes import CHANGE_RESERVE, ENTER_RESERVE

    best = {b[0]: b for b in libsumo.vehicle.getBestLanes(v)}
    pos, cur = libsumo.vehicle.getLanePosition(v), libsumo.vehicle.getLaneID(v)
    ids = per._lane_cache["ids"]
    checked = 0
    for row, lid in enumerate(ids):
        if lid not in best:
            continue
        b, reserve = best[lid], CHANGE_RESERVE if lid == cur else ENTER_RESERVE
        expect = LANE_ROUTE if b[4] and b[3] == 0 else (
            LANE_USABLE if b[1] - pos > reserve else LANE_LEAVE)
        assert scene.lane_ok[row] == pytest.approx(expect), lid
        checked += 1
    assert checked == n_lanes


def test_junction_polygons_only_when_asked_for(red_approach):
    v = red_approach
    per, ego = _perception(v)
    t = libsumo.simulation.getTime()
    assert not per.perceive(ego, t).scene.area_mask.any()  # off by default
    per.areas, per._lane_cache_xy = True, None  # as the controller sets it; query again
    scene = per.perceive(ego, t).scene
    assert scene.area_mask.any()  # the junction of the red light ahead
    poly = scene.area_xy[int(np.argmax(scene.area_mask))]
    assert np.hypot(poly[:, 0], poly[:, 1]).min() < 60.0  # within the lane window


def test_scene_reaches_past_a_junction_with_many_lanes(tmp_path, monkeypatch):
    """fokr_bs_demo at 1 s, ego 0 at its takeover: a 3-lane approach, a junction with 5
    route lanes and a 5-lane edge after it. The junction's lanes beyond its nearest three
    give way to the edge after it, so the Scene reaches past the junction and the ego does
    not brake before it (with all 8 rows taken by the approach and the junction the Scene
    ended 15 m ahead and the second plan braked at 5.9 m/s² on a free road)."""
    from lexsumo.bench import cities
    from lexsumo.driving.planner import Planner
    from lexsumo.run.api import run_sumocfg

    begin = cities.GAMES["fokr_bs_demo"]
    cfg = cities.make_config("fokr_bs_demo", 1.0, begin + 300.0, tmp_path / "run.sumocfg")
    plans, plan = [], Planner.plan

    def recording(self, scene):
        p = plan(self, scene)
        plans.append((scene, p))
        return p

    monkeypatch.setattr(Planner, "plan", recording)
    run_sumocfg(cfg, ego="auto", begin=begin, duration=1.0, seed=cities.SEED,
                out_dir=tmp_path / "out")
    assert len(plans) >= 3  # the compile plan, then one every 0.5 s
    for scene, p in plans[1:]:
        lanes = scene.lane_mask & (scene.lane_ok > 0.5)
        ahead = float(np.asarray(scene.lane_xy)[lanes][..., 0].max())
        assert ahead > 20.0, ahead  # m ahead of the ego on a route lane (was 15 m)
        assert p.u[0, 0] > -1.0, p.u  # no braking before the free junction


def test_radius_grows_to_the_sight_distance_of_a_fast_route():
    """The wheel's ramp game: a 120 km/h highway route gets a radius in which the ego can
    stop from 120 km/h (with 60 m the speed on sight was 25.5 m/s, and the ego drove
    0.80x SUMO's driver over 20 s); the 50 km/h on-ramp and a slow ego keep 60 m."""
    from lexsumo.sumo.route import SIGHT_RADIUS_MAX, sight_radius, v_sight

    net = load_network(GAME.parent / "ramp" / "ramp.net.xml")
    highway = RoutePath(net, ["gneE2", "offramp", "gneE3", "gneE7", "gneE8", "gneE11"])
    r = sight_radius(60.0, highway, 5.0, 55.6)
    assert 95.0 < r < 110.0
    assert v_sight(r, 5.0) >= 33.33 > v_sight(60.0, 5.0)
    assert sight_radius(60.0, RoutePath(net, ["gneE15"]), 5.0, 55.6) == 60.0  # 13.89 m/s
    assert sight_radius(60.0, highway, 12.0, 22.0) == 60.0  # a truck limited to 22 m/s
    assert sight_radius(200.0, highway, 5.0, 55.6) == 200.0  # the user's radius is a floor
    autobahn = SimpleNamespace(net=SimpleNamespace(lanes=[SimpleNamespace(speed=83.3)]),
                               edge_spans=[("e", 0, 0.0, 100.0)])  # bs3d's 300 km/h lanes
    assert sight_radius(60.0, autobahn, 5.0, 83.3) == SIGHT_RADIUS_MAX
