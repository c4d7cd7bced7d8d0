"""The SUMO co-simulation runtime on a real SUMO (libsumo), with a stand-in planner.

The stand-in (tests/conftest.py StubPlanner) keeps these tests free of JAX solves;
the case studies with the real planner are in test_sumo_cases.py.
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from conftest import RULES, StubPlanner

from lexsumo.driving.interface import PlannerLike
from lexsumo.driving.scene import Scene, make_scene
from lexsumo.run import api as simulate
from lexsumo.run.scenario import load_scenario, replace
from lexsumo.schema import StepRecord
from lexsumo.sumo.controller import EgoController
from lexsumo.sumo.network import load_network
from lexsumo.sumo.session import SumoSession

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[2]
STRAIGHT = ROOT / "networks" / "straight" / "straight.net.xml"
INFEASIBLE = ROOT / "scenarios" / "jaywalker_infeasible.toml"
POST = ROOT / "scenarios" / "post_overtake.toml"


def _session(*extra: str) -> SumoSession:
    return SumoSession(["-n", str(STRAIGHT), "--step-length", "0.1", "--no-step-log", "true",
                        "--collision.action", "warn", *extra]).start()


def _add(sumo, vid: str, pos: float, speed: float, route=("E0", "E1", "E2", "E3")) -> None:
    rid = f"r_{vid}"
    sumo.route.add(rid, list(route))
    sumo.vehicle.add(vid, rid, departPos=str(pos), departLane="1", departSpeed=str(speed))


# --------------------------------------------------------------------------- geometry
def test_network_lanes_near_excludes_sidewalks_and_flags_direction() -> None:
    net = load_network(STRAIGHT)
    assert load_network(STRAIGHT) is net  # parsed once per process
    idx, dist = net.lanes_near(np.array([50.0, -1.6]), 20.0)
    ids = [net.lanes[i].id for i in idx]
    assert ids[0] == "E0_1" and dist[0] == pytest.approx(0.0)
    assert "-E0_1" in ids
    assert not any(i.endswith("_0") for i in ids), "sidewalks are not drivable lanes"
    ok = net.route_lanes(["E0", "E1"])
    assert net.lane_index["E0_1"] in ok and net.lane_index["E1_1"] in ok
    assert net.lane_index["-E0_1"] not in ok
    with pytest.raises(ValueError, match="does not follow"):
        net.check_route(["E0", "E2"])


def test_perception_scene_local_frame_centre_and_direction() -> None:
    """Vehicles are reported by SUMO at the FRONT bumper: the Scene holds the centre."""
    stub = StubPlanner(speed=0.0)
    with _session() as s:
        sumo = s.module
        _add(sumo, "ego", 20.0, 0.0)
        _add(sumo, "lead", 45.0, 0.0)
        sumo.vehicletype.copy("DEFAULT_VEHTYPE", "long")
        sumo.vehicle.setType("lead", "long")
        sumo.vehicle.setLength("lead", 6.0)
        ctrl = EgoController("ego", stub, sumo_module=sumo, network=str(STRAIGHT))
        sumo.simulationStep()  # both inserted at their depart positions, not yet moved
        rec = ctrl.step()
        assert isinstance(stub, PlannerLike) and ctrl.planner is stub
        assert isinstance(rec, StepRecord) and ctrl.active and rec.planned
        assert set(rec.violations) == set(RULES) and rec.timing.perceive_ms >= 0.0
        assert rec.row()["x"] == rec.x
        sc = stub.scenes[0]
        ego_len = sumo.vehicle.getLength("ego")
        assert rec.x == pytest.approx(20.0 - ego_len / 2)
        k = int(np.flatnonzero(sc.agent_mask)[0])
        assert sc.agent_xy[k, 0] == pytest.approx((45.0 - 3.0) - (20.0 - ego_len / 2), abs=1e-6)
        assert sc.agent_xy[k, 1] == pytest.approx(0.0, abs=1e-6)
        assert sc.agent_length[k] == pytest.approx(6.0)
        lanes = np.flatnonzero(sc.lane_mask)
        own = [i for i in lanes if abs(sc.lane_xy[i, :, 1]).max() < 0.1]
        onc = [i for i in lanes if abs(sc.lane_xy[i, :, 1] - 3.2).max() < 0.1]
        assert own and all(sc.lane_ok[i] == 1.0 for i in own)
        assert onc and all(sc.lane_ok[i] == 0.0 for i in onc)
        # oncoming polylines are ordered along their own travel direction (-x here)
        assert all(sc.lane_xy[i, -1, 0] < sc.lane_xy[i, 0, 0] for i in onc)
        assert np.hypot(*sc.goal_xy) == pytest.approx(60.0, abs=1.0)
        # the fast Scene fill equals the contract's make_scene on the same content
        lanes = [{"xy": sc.lane_xy[i], "width": sc.lane_width[i], "ok": sc.lane_ok[i],
                  "speed": sc.lane_speed[i]} for i in lanes]
        agents = [{"xy": sc.agent_xy[i], "vel": sc.agent_vel[i],
                   "heading": sc.agent_heading[i], "length": sc.agent_length[i],
                   "width": sc.agent_width[i], "mass": sc.agent_mass[i],
                   "kind": sc.agent_kind[i]} for i in np.flatnonzero(sc.agent_mask)]
        ref = make_scene(lanes, agents, tuple(sc.goal_xy), float(sc.ego_v))
        for name, a, b in zip(Scene._fields, sc, ref, strict=True):
            assert np.asarray(a).dtype == np.asarray(b).dtype, name
            np.testing.assert_allclose(a, b, atol=1e-9, err_msg=name)


# --------------------------------------------------------------- actuation / overtake
class LateralPlanner(StubPlanner):
    """Steers to a lateral target ``lat`` (m, + left) relative to the ego lane centre."""

    def plan(self, scene):
        self.target_lat = self.lat
        return super().plan(scene)


def test_overtake_into_oncoming_lane_keeps_route_and_exact_pose() -> None:
    """moveToXY with keepRoute=3: off-lane / oncoming positions are exact and the ego's
    route is never replaced by the oncoming edge (the vanishing single-edge-route bug)."""
    pl = LateralPlanner(speed=12.0)
    pl.lat = 0.0
    route = ("E0", "E1", "E2", "E3")
    with _session() as s:
        sumo = s.module
        _add(sumo, "ego", 5.0, 12.0, route)
        ctrl = EgoController("ego", pl, sumo_module=sumo, network=str(STRAIGHT),
                             init_speed=12.0, replan_every=1)  # a feedback stub: every step
        max_y, lanes_seen = -9.0, set()
        for _ in range(200):
            sumo.simulationStep()
            t = sumo.simulation.getTime()
            pl.lat = 3.2 if 2.0 <= t < 9.0 else 0.0
            rec = ctrl.step()
            if rec is None:
                continue
            fx, fy = sumo.vehicle.getPosition("ego")
            yaw = rec.heading
            # SUMO shows the pose commanded one step earlier: front bumper of our state
            assert fx == pytest.approx(rec.x + 0.5 * ctrl.length * math.cos(yaw), abs=1e-6)
            assert fy == pytest.approx(rec.y + 0.5 * ctrl.length * math.sin(yaw), abs=1e-6)
            assert tuple(sumo.vehicle.getRoute("ego")) == route
            max_y = max(max_y, rec.y)
            lanes_seen.add(sumo.vehicle.getLaneID("ego"))
        assert max_y > 1.2, "the ego reached the oncoming lane (centre y = +1.6)"
        assert "ego" in sumo.vehicle.getIDList()
        assert abs(rec.y + 1.6) < 0.2, "and came back to its own lane"
        assert sumo.vehicle.getLaneID("ego") in ("E1_1", "E2_1")


def test_followers_react_to_the_ego_speed() -> None:
    """setPreviousSpeed: a SUMO follower brakes when lexsumo brakes the ego."""
    pl = StubPlanner(speed=13.0)
    with _session() as s:
        sumo = s.module
        _add(sumo, "ego", 40.0, 13.0)
        _add(sumo, "follower", 15.0, 13.0)
        ctrl = EgoController("ego", pl, sumo_module=sumo, network=str(STRAIGHT), init_speed=13)
        f_speed, gaps = [], []
        for _ in range(120):
            sumo.simulationStep()
            if sumo.simulation.getTime() > 2.0:
                pl.speed = 0.0
            rec = ctrl.step()
            if rec is None:
                continue
            f_speed.append(sumo.vehicle.getSpeed("follower"))
            fx, _ = sumo.vehicle.getPosition("follower")
            gaps.append(rec.x - 0.5 * ctrl.length - fx)
            assert not rec.collision
        assert rec.speed < 0.5
        assert min(f_speed[-10:]) < 1.0, "the follower stopped behind the ego"
        assert min(gaps) > 0.5
        assert not sumo.simulation.getCollisions()


# ------------------------------------------------------------------------ simulate.run
def _short(path: Path, **ov) -> object:
    scn = load_scenario(path)
    return replace(scn, **ov) if ov else scn


def test_run_outputs_and_determinism(tmp_path: Path) -> None:
    res1 = simulate.run_scenario(INFEASIBLE, out_dir=tmp_path / "a",
                                 planner=StubPlanner(speed=10.0),
                                 overrides={"scenario.duration": 3.0})
    simulate.run_scenario(INFEASIBLE, out_dir=tmp_path / "b", planner=StubPlanner(speed=10.0),
                          overrides={"scenario.duration": 3.0})
    for d in ("a", "b"):
        assert (tmp_path / d / "fcd.xml").stat().st_size > 0
        assert json.loads((tmp_path / d / "run.json").read_text())["status"] == "ok"
    assert res1["end_reason"] == "time_limit" and res1["rules"] == list(RULES)
    assert set(res1) >= {"scenario", "scenario_file", "method", "seed", "rules", "versions",
                         "end_reason", "status", "error", "summary"}
    a = pd.read_parquet(tmp_path / "a" / "steps.parquet")
    b = pd.read_parquet(tmp_path / "b" / "steps.parquet")
    assert list(a.columns[:11]) == ["time", "x", "y", "heading", "speed", "accel", "steer",
                                    "rank", "plan_ms", "n_agents", "collision"]
    assert list(a.columns[11:16]) == list(RULES) and "fallback" in a.columns
    assert len(a) == 29  # takeover at 0.1 s, last row at 2.9 s: [t, t + dt] within 3 s
    pd.testing.assert_frame_equal(a.drop(columns="plan_ms"), b.drop(columns="plan_ms"))
    assert a["x"].is_monotonic_increasing


def test_arrival_at_route_end(tmp_path: Path) -> None:
    scn = load_scenario(INFEASIBLE)
    ego = dataclasses.replace(scn.ego, route=["E3"], depart_pos=150.0)
    scn = replace(scn, ego=ego, jaywalkers=[])
    res = simulate.run_scenario(scn, out_dir=tmp_path, planner=StubPlanner(speed=13.89))
    assert res["end_reason"] == "arrived" and res["status"] == "ok"
    df = pd.read_parquet(tmp_path / "steps.parquet")
    length = load_network(STRAIGHT).lanes[load_network(STRAIGHT).lane_index["E3_1"]].length
    assert 0 < len(df) < 50
    assert df["route_s"].iloc[-1] > length - 150.0 - 5.0 - 4.0


def test_sumo_error_mid_run_keeps_rows(tmp_path: Path) -> None:
    def kill(t, sumo):
        if t >= 1.0:
            sumo.close()  # libsumo gone: the next SUMO call fails

    res = simulate.run_scenario(INFEASIBLE, out_dir=tmp_path, planner=StubPlanner(), hook=kill)
    assert res["end_reason"] == "sumo_error" and res["status"] == "failed" and res["error"]
    saved = json.loads((tmp_path / "run.json").read_text())
    assert saved["end_reason"] == "sumo_error"
    df = pd.read_parquet(tmp_path / "steps.parquet")
    assert len(df) == 9 and df["time"].iloc[-1] == pytest.approx(0.9)


def test_ego_removed_is_a_fault(tmp_path: Path) -> None:
    def remove(t, sumo):
        if abs(t - 1.5) < 1e-6:
            sumo.vehicle.remove("ego")

    res = simulate.run_scenario(INFEASIBLE, out_dir=tmp_path, planner=StubPlanner(), hook=remove)
    assert res["end_reason"] == "ego_removed" and res["status"] == "failed"
    assert len(pd.read_parquet(tmp_path / "steps.parquet")) == 14


def test_jaywalker_is_scripted_and_perceived(tmp_path: Path) -> None:
    seen: list[tuple[float, tuple[float, float]]] = []

    def watch(t, sumo):
        if "jaywalker" in sumo.person.getIDList():
            seen.append((t, sumo.person.getPosition("jaywalker")))

    res = simulate.run_scenario(INFEASIBLE, out_dir=tmp_path, planner=StubPlanner(speed=13.89),
                                hook=watch, overrides={"scenario.duration": 6.0})
    assert res["status"] == "ok"
    df = pd.read_parquet(tmp_path / "steps.parquet")
    jw = load_scenario(INFEASIBLE).jaywalkers[0]
    y0, y1 = -1.6 + jw.start.lat, -1.6 + jw.target.lat  # E0_1's centre is y = -1.6
    first_t, first_p = seen[0]
    # appears when the ego's centre is within trigger_distance of the start point
    ego_at = df[df["time"] <= first_t + 1e-9].iloc[-1]
    assert math.hypot(ego_at["x"] - jw.start.pos, ego_at["y"] - y0) <= \
        jw.trigger_distance + 13.89 * 0.2
    assert first_p[0] == pytest.approx(jw.start.pos) and first_p[1] == pytest.approx(y0, abs=0.15)
    # walks to the target at its speed, then freezes there
    late = [p for t, p in seen if t > first_t + 1.0]
    assert late and all(p[1] == pytest.approx(y1, abs=1e-6) for p in late)
    assert df["n_agents"].max() == 1
    # the stand-in drives straight on: lexsumo's footprint check records the hit that
    # SUMO's own check misses (a moved person stays on its sidewalk lane in SUMO)
    assert df["collision"].any() and not df["sumo_collision"].any()


def test_sumo_method_observes_native_driver(tmp_path: Path) -> None:
    res = simulate.run_scenario(POST, method="sumo", out_dir=tmp_path, planner=StubPlanner(),
                                overrides={"scenario.duration": 4.0})
    assert res["method"] == "sumo" and res["status"] == "ok"
    df = pd.read_parquet(tmp_path / "steps.parquet")
    assert len(df) >= 35 and df["x"].is_monotonic_increasing
    # SUMO's driver stays in its lane: start_lat is not applied, y stays at the centre
    assert np.allclose(df["y"], -1.6, atol=1e-6)
    assert df["speed"].between(0, 15).all() and np.isfinite(df[list(RULES)]).all().all()


def test_plugin_with_traci_module(tmp_path: Path) -> None:
    """The same controller inside a user's traci loop (sumo as a subprocess)."""
    import traci

    from lexsumo.sumo.session import sumo_binary

    traci.start([sumo_binary("sumo"), "-n", str(STRAIGHT), "--step-length", "0.1",
                 "--no-step-log", "true"])
    try:
        traci.route.add("r", ["E0", "E1"])
        traci.vehicle.add("ego", "r", departPos="5", departLane="1", departSpeed="10")
        ctrl = EgoController("ego", StubPlanner(speed=10.0), sumo_module=traci,
                             network=str(STRAIGHT))
        rows = []
        for _ in range(30):
            traci.simulationStep()
            r = ctrl.step()
            if r:
                rows.append(r)
        assert len(rows) == 30 and rows[-1].x > rows[0].x + 25.0
        fx, _ = traci.vehicle.getPosition("ego")
        assert fx == pytest.approx(rows[-1].x + 0.5 * ctrl.length, abs=1e-6)
    finally:
        traci.close()
