"""Traffic measures, plan time over planned steps, events, lanes and the map crop, checked
against the hand-made traffic batch of tests/_fixtures.py."""

from __future__ import annotations

import numpy as np
import pytest
from _fixtures import N_TRAFFIC, TRAFFIC_RULES, make_traffic_batch, traffic_profiles

from lexsumo.report import maps, stats, store, traffic
from lexsumo.report.lanes import lane_outlines


@pytest.fixture(scope="module")
def batch(tmp_path_factory):
    return make_traffic_batch(tmp_path_factory.mktemp("traffic"))


@pytest.fixture(scope="module")
def steps(batch):
    return store.load_steps(batch)


def test_store_adds_planned_for_older_runs_and_reads_run_json_extras(batch, steps):
    prof = traffic_profiles()
    p1 = steps[steps["run_id"] == "P1"]
    assert p1["planned"].dtype == bool
    assert list(p1["planned"]) == list(prof["P1"]["plan_ms"] > 0)  # no column: plan_ms > 0
    p0 = steps[steps["run_id"] == "P0"]
    assert list(p0["planned"]) == list(prof["P0"]["planned"])  # the column as written
    runs = store.load_runs(batch).set_index("run_id")
    net = str((batch / "road.net.xml").resolve())
    # relative to the run dir (P0), absolute (P1), through the scenario file (S0, S1)
    assert set(runs["network"]) == {net}
    assert runs.loc["P0", "compile_s"] == 3.5 and np.isnan(runs.loc["S0", "compile_s"])
    assert runs.loc["S0", "travel_time_s"] == 12.3 and runs.loc["S1", "time_loss_s"] == 0.25
    assert np.isnan(runs.loc["P0", "travel_time_s"])
    assert "planned" not in store.rule_names(steps)


def test_traffic_measures_by_hand(batch, steps):
    t = traffic.run_traffic(steps, store.load_runs(batch)).set_index("run_id")
    v0 = traffic_profiles()["P0"]["speed"]
    assert t.loc["P0", "stops"] == 2 and t.loc["P0", "waiting_time_s"] == pytest.approx(1.5)
    assert t.loc["P0", "distance_m"] == pytest.approx(0.1 * v0[:-1].sum())  # 17 m
    assert t.loc["P0", "mean_speed_m_s"] == pytest.approx(v0.mean())
    assert t.loc["S0", "stops"] == 1
    assert t.loc["S0", "waiting_time_s"] == pytest.approx(0.1 * (N_TRAFFIC - 23))
    assert t.loc["S1", "stops"] == 0 and t.loc["S1", "waiting_time_s"] == 0
    assert t.loc["P1", "distance_m"] > t.loc["S1", "distance_m"]  # the swerve is longer
    assert t.loc["S0", "travel_time_s"] == 12.3 and t.loc["S0", "time_loss_s"] == 4.56
    assert t.loc["P1", "compile_s"] == 4.5
    g = traffic.group_traffic(t.reset_index()).set_index("method")
    assert g.loc["sumo", "runs"] == 2
    assert g.loc["sumo", "travel_time_s"] == pytest.approx((12.3 + 8.0) / 2)


def test_traffic_without_tripinfo_has_no_trip_columns(steps):
    t = traffic.run_traffic(steps)
    assert "travel_time_s" not in t and "compile_s" not in t and len(t) == 4


def test_plan_time_over_planned_steps_only(steps):
    prof = traffic_profiles()
    pt = stats.plan_time(steps).set_index("method")
    ms = np.r_[prof["P0"]["plan_ms"][prof["P0"]["planned"]],
               prof["P1"]["plan_ms"][prof["P1"]["plan_ms"] > 0]]
    assert pt.loc["time-scale", "planned_steps"] == ms.size == 18
    assert pt.loc["time-scale", "p50"] == pytest.approx(np.percentile(ms, 50))
    assert pt.loc["time-scale", "p50"] > 0  # all steps would give a median of 0
    assert pt.loc["time-scale", "max"] == pytest.approx(55.0)
    assert pt.loc["sumo", "planned_steps"] == 0 and np.isnan(pt.loc["sumo", "p50"])
    runs = stats.run_stats(steps, TRAFFIC_RULES).set_index("run_id")
    assert runs.loc["P1", "mean_plan_ms"] == pytest.approx(30.0)


def test_events_collisions_and_signal_rules(steps):
    ev = traffic.events(steps, TRAFFIC_RULES)
    assert list(ev["event"]) == ["red_light", "collision"]
    red, coll = ev.iloc[0], ev.iloc[1]
    assert (red["run_id"], red["steps"]) == ("P0", 3)
    assert red["time_s"] == pytest.approx(1.2) and red["max_violation"] == 0.5
    assert red["x_m"] == pytest.approx(10.0)  # 10 steps at 10 m/s, then stopped
    assert (coll["run_id"], coll["steps"]) == ("S0", 3)
    assert coll["time_s"] == pytest.approx(2.0) and coll["x_m"] == pytest.approx(20.0)
    assert coll["y_m"] == pytest.approx(-1.6) and coll["duration_s"] == pytest.approx(0.3)
    assert traffic.signal_rules(steps, ["r1", "yield_ped", "traffic_light"]) == []
    assert list(traffic.events(steps, ["r1"])["event"]) == ["collision"]


def test_lane_outlines_skip_internal_and_crop(batch):
    net = batch / "road.net.xml"
    lines = lane_outlines(net, (-10, -10, 250, 10))
    assert len(lines) == 4  # E0 and -E0, two borders each; no internal, no far edge
    ys = sorted({round(float(ln[0, 1]), 6) for ln in lines})
    assert ys == [-3.2, 0.0, 3.2]
    assert len(lane_outlines(net)) == 6  # uncropped: the far edge too
    assert lane_outlines(batch / "missing.net.xml") == []


def test_crop_box_keeps_a_swerve_visible_on_a_long_road():
    x = np.linspace(0, 1100, 200)
    y = -1.6 + np.where((x > 500) & (x < 520), 3.0, 0.0)
    box = maps.crop_box(x, y)
    assert box[0] == pytest.approx(-55) and box[2] == pytest.approx(1155)  # 5 % margin
    assert box[1] == pytest.approx(-5.6) and box[3] == pytest.approx(5.4)  # 4 m margin
    assert maps._stretched(box)
    assert not maps._stretched(maps.crop_box(np.array([0, 50]), np.array([0, 30])))


def test_baseline_traffic_pairs_measures_by_seed() -> None:
    """method - baseline per traffic measure, only on seeds both have, with a t-interval."""
    import pandas as pd

    from lexsumo.report.traffic import baseline_traffic

    rows = []
    for seed, (a, b) in enumerate([(10.0, 7.0), (12.0, 8.0), (11.0, 9.0)]):
        rows.append({"run_id": f"p{seed}", "scenario": "s", "variant": "", "method": "plan",
                     "seed": seed, "distance_m": a, "others_time_loss_s": 2.0 * a})
        rows.append({"run_id": f"b{seed}", "scenario": "s", "variant": "", "method": "sumo",
                     "seed": seed, "distance_m": b, "others_time_loss_s": 2.0 * b})
    rows.append({"run_id": "p9", "scenario": "s", "variant": "", "method": "plan", "seed": 9,
                 "distance_m": 100.0, "others_time_loss_s": 0.0})  # no baseline: unpaired
    k = baseline_traffic(pd.DataFrame(rows), "sumo").set_index("measure")
    assert k.loc["distance_m", "n_pairs"] == 3
    assert k.loc["distance_m", "diff_mean"] == pytest.approx(3.0)  # (3 + 4 + 2) / 3
    assert k.loc["others_time_loss_s", "diff_mean"] == pytest.approx(6.0)
    assert k.loc["distance_m", "diff_ci95"] > 0


def test_others_time_loss_sums_every_other_vehicle(tmp_path) -> None:
    from lexsumo.run.outputs import others_time_loss

    f = tmp_path / "tripinfo.xml"
    f.write_text('<tripinfos><tripinfo id="ego" timeLoss="50"/><tripinfo id="a" timeLoss="1.5"/>'
                 '<tripinfo id="b" timeLoss="2.25"/></tripinfos>')
    assert others_time_loss(f, "ego") == {"others_time_loss_s": 3.75, "others_vehicles": 2}
    assert others_time_loss(tmp_path / "missing.xml", "ego") is None
