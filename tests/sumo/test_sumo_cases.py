"""The paper's case studies closed-loop in SUMO with the real planner (acceptance).

Asserted on steps.parquet. The planner re-plans every 0.5 s (``replan_every=5`` at
0.1 s SUMO steps: the paper's receding horizon of 1.5 s in 0.5 s steps), executing
the current plan's inputs in between; every SUMO step is still perceived, actuated
and scored. One run per (scenario, method), shared by the assertions on it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from lexsumo.run import api as simulate

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[2]
RULES_0_3 = ["avoid_collision", "drivable_area", "speed_limit", "lane_centering"]
TOL = 1e-6
_RUNS: dict[tuple[str, str], tuple[dict, pd.DataFrame]] = {}


def _run(tmp_path_factory, scenario: str, method: str | None, duration: float):
    key = (scenario, method or "")
    if key not in _RUNS:
        out = tmp_path_factory.mktemp(f"{scenario}_{method}")
        res = simulate.run_scenario(ROOT / "scenarios" / f"{scenario}.toml", method=method,
                                    out_dir=out, replan_every=5,
                                    overrides={"scenario.duration": duration})
        _RUNS[key] = (res, pd.read_parquet(out / "steps.parquet"))
    return _RUNS[key]


def test_infeasible_jaywalker_swerves_without_collision(tmp_path_factory) -> None:
    res, df = _run(tmp_path_factory, "jaywalker_infeasible", None, 8.0)
    assert res["status"] == "ok" and res["end_reason"] == "time_limit"
    assert (df["avoid_collision"] <= TOL).all(), "avoid_collision zero throughout"
    assert not df["collision"].any() and not df["sumo_collision"].any()
    passing = df[(df["x"] > 55.0) & (df["x"] < 75.0)]
    assert (passing["drivable_area"] > TOL).any(), "leaves its lane to pass the jaywalker"
    assert abs(df["y"].iloc[-1] + 1.6) < 0.5, "back in the ego lane (centre y = -1.6)"
    assert (df["drivable_area"].iloc[-5:] <= TOL).all(), "and inside the drivable area"
    assert df["x"].iloc[-1] > 80.0, "past the jaywalker at x = 70"


def test_feasible_jaywalker_stops_in_lane(tmp_path_factory) -> None:
    res, df = _run(tmp_path_factory, "jaywalker_feasible", None, 10.0)
    assert res["status"] == "ok"
    assert not df["collision"].any()
    assert df["speed"].iloc[-1] < 0.1, "comes to a stop"
    front = df["x"].iloc[-1] + 2.25
    assert front < 30.0 - 0.25, "before the pedestrian at x = 30"
    assert (df[RULES_0_3] <= TOL).all().all(), "rules 0-3 at zero throughout"


def test_feasible_offline_geometry_reproduces_offline(tmp_path: Path) -> None:
    """lexsumo/offline.py's feasible case in SUMO: a pedestrian frozen 15 m ahead of the
    ego's centre, 0.5 m right of the lane centre, ego at 18 km/h: stop in lane."""
    jw = {"lane": "E0_1", "pos": 2.75 + 15.0, "lat": -0.5}
    res = simulate.run_scenario(ROOT / "scenarios" / "jaywalker_feasible.toml", out_dir=tmp_path,
                                replan_every=5, overrides={"scenario.duration": 5.0,
                                                           "jaywalker.0.start": jw,
                                                           "jaywalker.0.target": jw})
    df = pd.read_parquet(tmp_path / "steps.parquet")
    assert res["status"] == "ok" and not df["collision"].any()
    assert df["speed"].iloc[-1] < 0.1 and df["x"].iloc[-1] + 2.25 < jw["pos"] - 0.25
    assert (df[RULES_0_3] <= TOL).all().all()
    assert abs(df["y"].iloc[-1] + 1.6) < 0.3


@pytest.mark.parametrize("method", ["time-scale", "central-path"])
def test_post_overtake_returns_to_own_lane(tmp_path_factory, method: str) -> None:
    res, df = _run(tmp_path_factory, "post_overtake", method, 3.0)
    assert res["status"] == "ok" and res["method"] == method
    assert df["y"].iloc[0] == pytest.approx(1.6, abs=1e-6), "starts in the oncoming lane"
    assert df["drivable_area"].iloc[0] > TOL
    assert (df["drivable_area"].iloc[-5:] <= TOL).all()
    assert abs(df["y"].iloc[-1] + 1.6) < 0.5
    assert not df["collision"].any()


def test_post_overtake_dws_matches_offline(tmp_path_factory) -> None:
    """The paper reports DWS going straight on in the oncoming lane. docs/CASE_STUDIES.md:
    "Our DWS also returns" offline (projected descent follows the linear drivable_area
    robustness term back to the lane); SUMO reproduces that offline behaviour."""
    res, df = _run(tmp_path_factory, "post_overtake", "dws", 3.0)
    assert res["status"] == "ok" and res["method"] == "dws"
    assert df["drivable_area"].iloc[0] > TOL
    assert (df["drivable_area"].iloc[-5:] <= TOL).all()
    assert abs(df["y"].iloc[-1] + 1.6) < 0.5


def test_case_run_is_deterministic(tmp_path_factory, tmp_path: Path) -> None:
    """Same scenario, method, seed -> identical steps.parquet (timings aside)."""
    _, df = _run(tmp_path_factory, "post_overtake", "time-scale", 3.0)
    simulate.run_scenario(ROOT / "scenarios" / "post_overtake.toml", method="time-scale",
                          out_dir=tmp_path, replan_every=5, overrides={"scenario.duration": 3.0})
    again = pd.read_parquet(tmp_path / "steps.parquet")
    pd.testing.assert_frame_equal(df.drop(columns="plan_ms"), again.drop(columns="plan_ms"))
    assert np.isfinite(df["plan_ms"]).all()
