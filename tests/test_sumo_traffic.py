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

from lexsumo import simulate

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[1]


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

    # The ego departs at 20 s: 85 s simulated = 65 s under lexsumo control, the default
    # rulebook (sidewalk walkers get avoid_collision's small off-road safety distance).
    res = simulate.run(ROOT / "scenarios" / "arterial_traffic.toml", out_dir=tmp_path,
                       hook=watch, overrides={"scenario.duration": 85.0})
    df = pd.read_parquet(tmp_path / "steps.parquet")
    assert res["status"] == "ok", res["error"]
    assert res["end_reason"] in ("time_limit", "arrived")
    assert len(df) * res["step_length"] >= 60.0 - 1e-6
    assert not df["collision"].any() and not df["sumo_collision"].any()
    assert (df["lat"].abs() < 4.0).all(), "stays on its road (<= one lane off the route line)"
    assert df["x"].iloc[-1] > 20.0, "through the signalised junction at x = 0"
    assert df["n_agents"].max() > 0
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
