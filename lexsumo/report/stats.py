"""Rule-violation statistics over runs (definitions in docs/REPORTS.md, "Statistics").

Input: a steps table as returned by :func:`lexsumo.report.store.load_steps` (metadata columns
``run_id, scenario, variant, method, seed`` + the ``steps.parquet`` columns). Groups are
``scenario x variant x method`` (``variant`` = the grid parameters, ``""`` without grid).

* A rule is *violated* at a step when its violation is ``> tol`` (``RANK_TOL = 1e-6``,
  as for the rank). Each step stands for ``dt`` s of simulated time, ``dt`` = the
  run's median time increment.
* An *episode* is a maximal run of consecutive violated steps of one rule in one run:
  ``start`` (time of its first step), ``duration`` (steps x dt), ``extremum`` (largest
  violation) and ``mean`` (mean violation over its steps).
* ``rank`` is the steps' rank (index of the most important violated level, N = all
  satisfied; higher is better). The *best rank* at a (scenario, variant, seed, time) is
  the highest rank any method of the batch reached there; ``at_best_rank_share`` is the
  share of a run's steps at that best rank: the batch's estimate of the paper's
  "time at minimum rank" (a minimum-rank decision satisfies the most important rules
  achievable).
* Confidence intervals are over seeds (runs): mean +- t(0.975, n-1) s / sqrt(n); with
  n < 2 the half-width is NaN. Baseline differences are paired by seed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats as st

from lexsumo.core.rulebook import RANK_TOL

__all__ = ["TOL", "GROUP", "mean_ci", "episodes", "run_stats", "rule_run_stats",
           "group_summary", "rule_summary", "rank_distribution", "planned_mask", "plan_time",
           "baseline_comparison", "Stats", "compute"]

TOL = RANK_TOL
GROUP = ["scenario", "variant", "method"]
RUN = ["run_id", "scenario", "variant", "method", "seed"]


def mean_ci(values: np.ndarray | pd.Series | list[float]) -> tuple[float, float, int]:
    """``(mean, half_width, n)`` of the t-based 95% CI over the finite ``values``."""
    a = np.asarray(values, dtype=float)
    a = a[np.isfinite(a)]
    n = int(a.size)
    if n == 0:
        return float("nan"), float("nan"), 0
    if n < 2:
        return float(a.mean()), float("nan"), 1
    half = float(st.t.ppf(0.975, n - 1) * a.std(ddof=1) / np.sqrt(n))
    return float(a.mean()), half, n


def _dt(times: np.ndarray) -> float:
    return float(np.median(np.diff(times))) if times.size > 1 else 0.0


def _runs_of(mask: np.ndarray) -> list[tuple[int, int]]:
    """Maximal runs of True in ``mask`` as (first index, last index + 1)."""
    m = np.concatenate([[False], np.asarray(mask, bool), [False]]).astype(np.int8)
    d = np.diff(m)
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1), strict=True))


def _by_run(steps: pd.DataFrame):
    for _, g in steps.groupby("run_id", sort=True):
        yield g.sort_values("time", kind="stable")


def episodes(steps: pd.DataFrame, rules: list[str], tol: float = TOL) -> pd.DataFrame:
    """One row per violation episode: run keys, rule, start, end, duration, steps,
    extremum, mean."""
    rows = []
    for g in _by_run(steps):
        t = g["time"].to_numpy(float)
        dt = _dt(t)
        keys = g.iloc[0][RUN].to_dict()
        for rule in rules:
            v = g[rule].to_numpy(float)
            for a, b in _runs_of(v > tol):
                seg = v[a:b]
                rows.append({**keys, "rule": rule, "start": t[a], "end": t[b - 1] + dt,
                             "duration": (b - a) * dt, "steps": b - a,
                             "extremum": float(seg.max()), "mean": float(seg.mean())})
    cols = [*RUN, "rule", "start", "end", "duration", "steps", "extremum", "mean"]
    return _rule_order(pd.DataFrame(rows, columns=cols), rules)


def _rule_order(df: pd.DataFrame, rules: list[str]) -> pd.DataFrame:
    """Make ``rule`` an ordered categorical (rulebook order) so tables sort by priority."""
    df["rule"] = pd.Categorical(df["rule"], categories=list(rules), ordered=True)
    return df


def _best_rank(steps: pd.DataFrame) -> pd.Series:
    """Per step: the best (highest) rank reached by any method at its scenario/variant/seed/time."""
    key = [steps["scenario"], steps["variant"], steps["seed"], steps["time"].round(6)]
    return steps.groupby(key, sort=False)["rank"].transform("max")


def _mean_planned(g: pd.DataFrame) -> float:
    v = g.loc[planned_mask(g), "plan_ms"].to_numpy(float) if "plan_ms" in g else np.array([])
    v = v[np.isfinite(v)]
    return float(v.mean()) if v.size else float("nan")


def run_stats(steps: pd.DataFrame, rules: list[str], tol: float = TOL) -> pd.DataFrame:
    """One row per run: n_steps, dt, sim_time, collisions (episodes of ``collision``),
    collided, fallback_share, mean_plan_ms, mean_rank, min_rank, all_satisfied_share
    (every rule <= tol), at_best_rank_share."""
    steps = steps.assign(_best=_best_rank(steps))
    rows = []
    for g in _by_run(steps):
        n = len(g)
        dt = _dt(g["time"].to_numpy(float))
        rank = g["rank"].to_numpy(float)
        coll = g["collision"].to_numpy(float) > 0 if "collision" in g else np.zeros(n, bool)
        ok = (g[rules].to_numpy(float) <= tol).all(axis=1) if rules else np.ones(n, bool)
        row = g.iloc[0][RUN].to_dict()
        row.update(
            n_steps=n, dt=dt, sim_time=n * dt, collisions=len(_runs_of(coll)),
            collided=bool(coll.any()),
            fallback_share=float(g["fallback"].astype(float).mean()) if "fallback" in g
            else float("nan"),
            mean_plan_ms=_mean_planned(g),
            mean_rank=float(rank.mean()), min_rank=float(rank.min()),
            all_satisfied_share=float(ok.mean()),
            at_best_rank_share=float((rank >= g["_best"].to_numpy(float)).mean()),
        )
        rows.append(row)
    return pd.DataFrame(rows)


def rule_run_stats(steps: pd.DataFrame, rules: list[str], tol: float = TOL) -> pd.DataFrame:
    """One row per (run, rule): violated_steps, violated_share, violated_time, episodes,
    max_severity, violation_sum (over violated steps), mean_severity (its mean)."""
    rows = []
    for g in _by_run(steps):
        dt = _dt(g["time"].to_numpy(float))
        keys = g.iloc[0][RUN].to_dict()
        for rule in rules:
            v = g[rule].to_numpy(float)
            bad = v > tol
            k = int(bad.sum())
            rows.append({**keys, "rule": rule, "violated_steps": k,
                         "violated_share": k / len(v) if len(v) else float("nan"),
                         "violated_time": k * dt, "episodes": len(_runs_of(bad)),
                         "max_severity": float(v.max()) if len(v) else float("nan"),
                         "violation_sum": float(v[bad].sum()),
                         "mean_severity": float(v[bad].mean()) if k else float("nan")})
    return _rule_order(pd.DataFrame(rows), rules)


def _ci_cols(df: pd.DataFrame, by: list[str], col: str, prefix: str) -> pd.DataFrame:
    out = df.groupby(by, sort=True)[col].apply(lambda s: pd.Series(mean_ci(s.to_numpy())))
    out = out.unstack()
    out.columns = [f"{prefix}_mean", f"{prefix}_ci95", "n"][: len(out.columns)]
    return out.drop(columns="n", errors="ignore")


def group_summary(runs: pd.DataFrame) -> pd.DataFrame:
    """Per scenario x variant x method: runs, sim_time, collisions, runs_collided,
    mean_plan_ms, at_best_rank_share / all_satisfied_share (mean, ci95 over seeds)."""
    g = runs.groupby(GROUP, sort=True)
    out = pd.DataFrame({"runs": g.size(), "sim_time": g["sim_time"].sum(),
                        "collisions": g["collisions"].sum(),
                        "runs_collided": g["collided"].sum(),
                        "mean_plan_ms": g["mean_plan_ms"].mean()})
    for col in ("at_best_rank_share", "all_satisfied_share"):
        out = out.join(_ci_cols(runs, GROUP, col, col))
    return out.reset_index()


def rule_summary(rule_runs: pd.DataFrame, eps: pd.DataFrame) -> pd.DataFrame:
    """Per scenario x variant x method x rule: violated share (mean, ci95 over seeds),
    violated_time, episodes (total, per run), episode duration (mean, max), max_severity,
    mean_severity (mean violation over all violated steps)."""
    by = [*GROUP, "rule"]
    g = rule_runs.groupby(by, sort=True)
    out = pd.DataFrame({"runs": g.size(), "violated_time": g["violated_time"].sum(),
                        "episodes": g["episodes"].sum(),
                        "episodes_per_run": g["episodes"].mean(),
                        "max_severity": g["max_severity"].max()})
    k = g["violated_steps"].sum()
    out["mean_severity"] = (g["violation_sum"].sum() / k.where(k > 0)).astype(float)
    out = _ci_cols(rule_runs, by, "violated_share", "violated_share").join(out)
    ed = eps.groupby(by)["duration"].agg(episode_mean_duration="mean",
                                         episode_max_duration="max")
    out = out.join(ed)
    return out.reset_index()


def rank_distribution(steps: pd.DataFrame) -> pd.DataFrame:
    """Per scenario x variant x method x rank: steps, time (s) and share of the steps."""
    dts = {rid: _dt(g["time"].to_numpy(float)) for rid, g in _by_run_id(steps)}
    s = steps.assign(_dt=steps["run_id"].map(dts))
    g = s.groupby([*GROUP, "rank"], sort=True)
    out = pd.DataFrame({"steps": g.size(), "time": g["_dt"].sum()}).reset_index()
    out["share"] = out["steps"] / out.groupby(GROUP)["steps"].transform("sum")
    return out


def _by_run_id(steps: pd.DataFrame):
    for rid, g in steps.groupby("run_id", sort=True):
        yield rid, g.sort_values("time", kind="stable")


def planned_mask(steps: pd.DataFrame) -> np.ndarray:
    """Steps where a plan was made: ``planned`` if present, else ``plan_ms > 0``."""
    if "planned" in steps:
        return steps["planned"].fillna(False).to_numpy(bool)
    if "plan_ms" in steps:
        return steps["plan_ms"].fillna(0).to_numpy(float) > 0
    return np.zeros(len(steps), bool)


def plan_time(steps: pd.DataFrame) -> pd.DataFrame:
    """Per scenario x variant x method: plan_ms p50, p90, p99, mean, max over the
    planned steps (``planned_steps`` = 0 and NaN statistics: no plans, e.g. ``sumo``)."""
    rows = []
    steps = steps.assign(_planned=planned_mask(steps))
    for key, g in steps.groupby(GROUP, sort=True):
        v = g.loc[g["_planned"], "plan_ms"].to_numpy(float) if "plan_ms" in g else np.array([])
        v = v[np.isfinite(v)]
        q = np.percentile(v, [50, 90, 99]) if v.size else [np.nan] * 3
        rows.append({**dict(zip(GROUP, key, strict=True)), "planned_steps": int(v.size),
                     "p50": q[0], "p90": q[1], "p99": q[2],
                     "mean": float(v.mean()) if v.size else np.nan,
                     "max": float(v.max()) if v.size else np.nan})
    return pd.DataFrame(rows, columns=[*GROUP, "planned_steps", "p50", "p90", "p99", "mean",
                                       "max"])


def baseline_comparison(rule_runs: pd.DataFrame, baseline: str) -> pd.DataFrame:
    """Per scenario x variant x method (not ``baseline``) x rule: the method's violated
    share minus the baseline's, paired by seed: n_pairs, diff_mean, diff_ci95,
    method_share, baseline_share (means over the paired seeds)."""
    cols = [*GROUP, "rule", "n_pairs", "method_share", "baseline_share", "diff_mean",
            "diff_ci95"]
    base = rule_runs[rule_runs["method"] == baseline]
    if base.empty:
        return pd.DataFrame(columns=cols)
    b = base[["scenario", "variant", "seed", "rule", "violated_share"]].rename(
        columns={"violated_share": "_base"})
    m = rule_runs[rule_runs["method"] != baseline].merge(
        b, on=["scenario", "variant", "seed", "rule"], how="inner")
    rows = []
    for key, g in m.groupby([*GROUP, "rule"], sort=True):
        mean, half, n = mean_ci((g["violated_share"] - g["_base"]).to_numpy())
        rows.append({**dict(zip([*GROUP, "rule"], key, strict=True)), "n_pairs": n,
                     "method_share": g["violated_share"].mean(),
                     "baseline_share": g["_base"].mean(), "diff_mean": mean, "diff_ci95": half})
    return pd.DataFrame(rows, columns=cols)


@dataclass
class Stats:
    """All tables of a report (each a DataFrame; see the functions of the same name)."""

    rules: list[str]
    runs: pd.DataFrame
    rule_runs: pd.DataFrame
    episodes: pd.DataFrame
    summary: pd.DataFrame
    rule_summary: pd.DataFrame
    ranks: pd.DataFrame
    plan_time: pd.DataFrame
    baseline: str | None
    comparison: pd.DataFrame


def compute(steps: pd.DataFrame, rules: list[str], baseline: str | None = None,
            tol: float = TOL) -> Stats:
    """Every statistic of ``steps`` (ok runs). ``baseline`` absent from the data -> no
    comparison (empty table)."""
    runs = run_stats(steps, rules, tol)
    rr = rule_run_stats(steps, rules, tol)
    eps = episodes(steps, rules, tol)
    if baseline is not None and baseline not in set(steps["method"]):
        baseline = None
    return Stats(rules=list(rules), runs=runs, rule_runs=rr, episodes=eps,
                 summary=group_summary(runs), rule_summary=rule_summary(rr, eps),
                 ranks=rank_distribution(steps), plan_time=plan_time(steps),
                 baseline=baseline,
                 comparison=baseline_comparison(rr, baseline) if baseline else
                 pd.DataFrame())
