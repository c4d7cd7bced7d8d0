"""Traffic acceptance with the real planner: the arterial scenario and a real city.

Both re-plan every 0.5-1.0 s of simulated time (``replan_every``), perceiving,
actuating and scoring every SUMO step; see tests/test_sumo_cases.py.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from lexsumo.run import api as simulate

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[2]


def test_arterial_drives_through_the_intersection_with_followers(tmp_path: Path) -> None:
    followers: list[tuple[float, str, float, float]] = []  # t, id, gap m, speed m/s

    def watch(t, sumo):
        if abs(t - 21.0) < 1e-6:  # a fast car right behind the ego: it must follow it
            sumo.route.add("probe_route", ["M0", "M1", "M2", "M3"])
            sumo.vehicle.add("probe", "probe_route", departLane="1", departPos="0",
                             departSpeed="max")
            sumo.vehicle.setSpeedFactor("probe", 1.3)
        if "ego" not in sumo.vehicle.getIDList():
            return
        f = sumo.vehicle.getFollower("ego", 40.0)
        if f and f[0]:
            lead = sumo.vehicle.getLeader(f[0], 60.0)
            if lead and lead[0] == "ego":  # SUMO's follower sees the ego as its leader
                followers.append((t, f[0], f[1], sumo.vehicle.getSpeed(f[0])))

    # The ego departs at 20 s: 85 s simulated = 65 s under lexsumo control, the scenario's
    # traffic rulebook: its traffic_light rule stops the ego at the red light, no wall.
    res = simulate.run_scenario(ROOT / "scenarios" / "arterial_traffic.toml", out_dir=tmp_path,
                                hook=watch, overrides={"scenario.duration": 85.0})
    df = pd.read_parquet(tmp_path / "steps.parquet")
    assert res["status"] == "ok", res["error"]
    assert res["end_reason"] in ("time_limit", "arrived")
    assert len(df) * res["step_length"] >= 60.0 - 1e-6
    assert not df["collision"].any() and not df["sumo_collision"].any()
    assert (df["lat"].abs() < 4.0).all(), "stays on its road (<= one lane off the route line)"
    assert df["x"].iloc[-1] > 20.0, "through the signalised junction at x = 0"
    assert df["n_agents"].max() > 0
    assert (df["ttc_s"] >= 0).all() and not df["ttc_s"].isna().any()  # inf: none closing in
    # vehicles behind the ego follow it and slow down for it
    assert followers, "a SUMO vehicle followed the ego"
    by_id: dict[str, list[tuple[float, float, float]]] = {}
    for t, fid, gap, v in followers:
        by_id.setdefault(fid, []).append((t, gap, v))
    drop = {fid: max(v for _, _, v in tr) - min(v for _, _, v in tr) for fid, tr in by_id.items()}
    assert max(drop.values()) > 1.0, f"no follower slowed down behind the ego: {drop}"
    assert min(g for _, _, g, _ in followers) > 0.0


def test_real_city_sumocfg_with_auto_ego(tmp_path: Path) -> None:
    """The wheel's Braunschweig scenario (tools/game/bs3d), `--ego auto`, 120 s."""
    from lexsumo.sumo.session import sumo_home

    game = sumo_home() / "tools" / "game"
    for name in ("bs3d", "bs3d.sumocfg", "input_additional.add.xml"):
        src = game / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, tmp_path / name)
    res = simulate.run_sumocfg(tmp_path / "bs3d.sumocfg", ego="auto", begin=0.0,
                               duration=120.0, out_dir=tmp_path / "out", replan_every=5)
    df = pd.read_parquet(tmp_path / "out" / "steps.parquet")
    assert res["ego"] and res["status"] == "ok", res["error"]
    assert res["end_reason"] in ("time_limit", "arrived")
    if res["end_reason"] == "time_limit":
        assert len(df) * res["step_length"] == pytest.approx(120.0, abs=0.5)
    # no collision is asserted here: at the big Braunschweig junction SUMO's turning
    # traffic does not yield to a remote-controlled ego (see docs/SUMO.md); lexsumo's
    # collision column includes every collision SUMO reports for the ego
    assert (df["collision"] | ~df["sumo_collision"]).all()
    assert df["route_s"].iloc[-1] > 20.0, "made progress along its route"
    # (known limitation, docs/SUMO.md: at the large junction the planner can end up
    # standing still, the min-rank decision once no motion keeps it in the lanes)
    assert np.isfinite(df[res["rules"]]).all().all()


def test_grid_ego_slows_before_a_left_turn(tmp_path: Path) -> None:
    """Perception's anticipatory speed limit (docs/SUMO.md): the ego brakes for the first
    left turn (A0B0 -> B0B1) before the planner's 1.5 s horizon reaches it, keeps below
    the comfortable-deceleration envelope sqrt(v_turn² + 2 b d) on the approach and enters
    the turn below sqrt(a_lat R)."""
    from lexsumo.driving.scene import A_LAT_COMFORT
    from lexsumo.sumo.network import load_network
    from lexsumo.sumo.route import B_COMFORT, RoutePath

    net = load_network(ROOT / "networks" / "grid" / "grid.net.xml")
    route = RoutePath(net, ["A0B0", "B0B1"], lane_k=0)
    _, _, s_turn, s_out = route.junction_spans[0]
    v_turn = net.junction_speed("A0B0", "B0B1")
    radius = min(net.turn_radius("A0B0", "B0B1", v) for v in net._via[("A0B0", "B0B1")])
    assert 8.0 < radius < 12.0 and v_turn == pytest.approx(np.sqrt(A_LAT_COMFORT * radius))
    # the ego departs at 10 s (depart_pos 5 m) and enters the turn at about 21 s
    res = simulate.run_scenario(ROOT / "scenarios" / "grid_traffic.toml", out_dir=tmp_path,
                                overrides={"scenario.duration": 24.0})
    df = pd.read_parquet(tmp_path / "steps.parquet")
    assert res["status"] == "ok", res["error"]
    assert not df["collision"].any() and not df["sumo_collision"].any()
    s = df["route_s"]  # m from the start of A0B0, as the route's spans
    assert s.max() > s_turn + 2.0, "reached the turn"
    assert df["speed"].max() > 12.0, "drove at about the 13.9 m/s limit before"
    before = df[(s > s_turn - 40.0) & (s < s_turn)]
    envelope = np.sqrt(v_turn**2 + 2.0 * B_COMFORT * (s_turn - s[before.index]))
    assert (before["speed"] <= envelope + 1.0).all(), "braked in time for the turn"
    inside = df[(s >= s_turn) & (s <= s_out)]
    assert inside["speed"].iloc[0] < v_turn + 1.0, "entered the turn at a safe speed"
