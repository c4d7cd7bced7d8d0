"""Statistics on a hand-made fixture equal values computed by hand (see tests/_fixtures.py)."""

from __future__ import annotations

import math

import pyarrow.dataset as ds
import pytest
from _fixtures import RULES, make_batch

from lexsumo.core.rulebook import RANK_TOL
from lexsumo.report import stats, store

T975_1 = 12.706204736174707  # t(0.975, 1 degree of freedom)


@pytest.fixture(scope="module")
def batch(tmp_path_factory):
    return make_batch(tmp_path_factory.mktemp("fixture"))


@pytest.fixture(scope="module")
def S(batch):
    steps = store.load_steps(batch)
    return stats.compute(steps, RULES, baseline="m2")


def test_store_reads_ok_runs_with_metadata(batch):
    runs = store.load_runs(batch)
    assert list(runs["run_id"]) == ["A", "C", "B", "F"]  # sorted by scenario, method, seed
    assert dict(zip(runs["run_id"], runs["status"], strict=True))["F"] == "failed"
    assert dict(zip(runs["run_id"], runs["n_steps"], strict=True)) == {"A": 6, "B": 6, "C": 6,
                                                                      "F": 0}
    steps = store.load_steps(batch)
    assert sorted(set(steps["run_id"])) == ["A", "B", "C"]
    assert list(steps.columns[:6]) == ["run_id", "scenario", "method", "seed", "variant", "step"]
    assert len(store.load_steps(batch, status=None)) == 18
    assert store.rule_names(steps, RULES) == RULES
    assert store.find_run_dirs(batch / "runs" / "A") == [batch / "runs" / "A"]
    with pytest.raises(ValueError, match="no such run"):
        store.find_run_dirs(batch / "nope")


def test_readable_with_pyarrow_dataset_and_duckdb(batch):
    files = sorted(str(p) for p in batch.glob("runs/*/steps.parquet"))
    table = ds.dataset(files, format="parquet").to_table()
    assert table.num_rows == 18 and "r1" in table.column_names
    import duckdb  # in the dev extra

    n = duckdb.sql(f"SELECT count(*) FROM read_parquet('{batch}/runs/*/steps.parquet') "
                   "WHERE r1 > 1e-6").fetchone()[0]
    assert n == 3


def test_tolerance_is_the_rank_tolerance():
    assert stats.TOL == RANK_TOL


def test_episodes_by_hand(S):
    e = S.episodes[S.episodes["run_id"] == "A"]
    r1 = e[e["rule"] == "r1"]
    assert list(r1["start"]) == pytest.approx([0.1, 0.4])
    assert list(r1["duration"]) == pytest.approx([0.2, 0.1])
    assert list(r1["steps"]) == [2, 1]
    assert list(r1["extremum"]) == pytest.approx([0.7, 0.2])
    assert list(r1["mean"]) == pytest.approx([0.6, 0.2])
    r2 = e[e["rule"] == "r2"]
    assert len(r2) == 1 and r2.iloc[0]["duration"] == pytest.approx(0.6)
    b = S.episodes[(S.episodes["run_id"] == "B")]
    assert len(b) == 1 and b.iloc[0]["rule"] == "r2"
    assert b.iloc[0]["start"] == pytest.approx(0.2) and b.iloc[0]["steps"] == 2
    assert (S.episodes["run_id"] == "C").sum() == 0


def test_run_stats_by_hand(S):
    r = S.runs.set_index("run_id")
    assert r.loc["A", "sim_time"] == pytest.approx(0.6)
    assert r.loc["A", "collisions"] == 2 and bool(r.loc["A", "collided"])
    assert r.loc["B", "collisions"] == 0
    # best rank per time over m1/m2 at seed 0 = B's rank; A reaches it only at step 3
    assert r.loc["A", "at_best_rank_share"] == pytest.approx(1 / 6)
    assert r.loc["B", "at_best_rank_share"] == pytest.approx(1.0)
    assert r.loc["C", "at_best_rank_share"] == pytest.approx(1.0)
    assert r.loc["A", "all_satisfied_share"] == 0.0
    assert r.loc["B", "all_satisfied_share"] == pytest.approx(4 / 6)
    assert r.loc["A", "min_rank"] == 0 and r.loc["A", "mean_plan_ms"] == pytest.approx(3.5)


def test_rule_summary_by_hand(S):
    rs = S.rule_summary.set_index(["method", "rule"])
    a = rs.loc[("m1", "r1")]
    assert a["runs"] == 2
    assert a["violated_share_mean"] == pytest.approx(0.25)  # (3/6 + 0) / 2
    assert a["violated_share_ci95"] == pytest.approx(T975_1 * 0.25)  # s = .3536, /sqrt(2)
    assert a["episodes"] == 2 and a["episodes_per_run"] == pytest.approx(1.0)
    assert a["episode_mean_duration"] == pytest.approx(0.15)
    assert a["episode_max_duration"] == pytest.approx(0.2)
    assert a["max_severity"] == pytest.approx(0.7)
    assert a["mean_severity"] == pytest.approx((0.5 + 0.7 + 0.2) / 3)
    assert a["violated_time"] == pytest.approx(0.3)
    b = rs.loc[("m2", "r2")]
    assert b["runs"] == 1 and b["violated_share_mean"] == pytest.approx(2 / 6)
    assert math.isnan(b["violated_share_ci95"])  # one seed: no interval
    assert math.isnan(rs.loc[("m2", "r1"), "mean_severity"])  # never violated
    assert list(S.rule_summary["rule"].astype(str).unique()) == RULES  # rulebook order


def test_ranks_plan_time_and_summary_by_hand(S):
    rk = S.ranks[S.ranks["method"] == "m1"].set_index("rank")
    assert list(rk.index) == [0, 1, 2]
    assert list(rk["steps"]) == [3, 3, 6]
    assert list(rk["share"]) == pytest.approx([0.25, 0.25, 0.5])
    assert list(rk["time"]) == pytest.approx([0.3, 0.3, 0.6])
    pt = S.plan_time.set_index("method")
    assert pt.loc["m1", "p50"] == pytest.approx(6.5)  # [1..6, 7 x6], linear interpolation
    assert pt.loc["m1", "p90"] == pytest.approx(7.0)
    assert pt.loc["m2", "p99"] == pytest.approx(10.0)
    sm = S.summary.set_index("method")
    assert sm.loc["m1", "runs"] == 2 and sm.loc["m1", "sim_time"] == pytest.approx(1.2)
    assert sm.loc["m1", "collisions"] == 2 and sm.loc["m1", "runs_collided"] == 1
    assert sm.loc["m1", "at_best_rank_share_mean"] == pytest.approx((1 / 6 + 1) / 2)


def test_baseline_comparison_paired_by_seed(S):
    c = S.comparison.set_index("rule")
    assert set(S.comparison["method"]) == {"m1"}
    assert list(c["n_pairs"]) == [1, 1]  # only seed 0 has both methods
    assert c.loc["r1", "diff_mean"] == pytest.approx(0.5)
    assert c.loc["r2", "diff_mean"] == pytest.approx(1 - 2 / 6)
    assert math.isnan(c.loc["r1", "diff_ci95"])


def test_mean_ci():
    m, h, n = stats.mean_ci([1.0, 2.0, 3.0])
    assert (m, n) == (2.0, 3)
    assert h == pytest.approx(4.302652729911275 * 1.0 / math.sqrt(3))
    assert math.isnan(stats.mean_ci([])[0]) and stats.mean_ci([float("nan"), 1.0])[2] == 1
