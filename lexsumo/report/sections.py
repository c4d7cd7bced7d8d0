"""The sections of the report body (figures, tables), written into a :class:`Doc`.

Order: overview, interactive map and time series, figures (map, rank distribution, rule
violations, baseline difference, plan time), traffic measures, plan time, events, one section
per scenario (per-rule tables, time series of the first seed of each method), baseline
comparison, longest episodes. matplotlib and plotly are imported here only when used.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from lexsumo.report import stats, traffic
from lexsumo.report.doc import Doc, fmt, group_label, pm

__all__ = ["Context", "body"]

MAX_EVENTS_SHOWN = 50


@dataclass
class Context:
    """What every section reads."""

    doc: Doc
    S: stats.Stats
    steps: pd.DataFrame
    rules: list[str]
    runs: pd.DataFrame
    tables: dict[str, pd.DataFrame]
    fig_dir: Path

    @property
    def networks(self) -> dict[str, str]:
        """scenario -> .net.xml of its first run that names one."""
        ok = self.runs[self.runs["network"].astype(bool)] if "network" in self.runs else []
        return {} if not len(ok) else dict(ok.groupby("scenario")["network"].first())


def body(c: Context) -> None:
    """Every section, in order."""
    _overview(c)
    _interactive(c)
    _figures(c)
    _traffic(c)
    _plan_time(c)
    _events(c)
    _scenarios(c)
    _baseline(c)
    _episodes(c)


def _overview(c: Context) -> None:
    summ = c.S.summary.copy()
    for col in ("at_best_rank_share", "all_satisfied_share"):
        summ[col] = [pm(m, h) for m, h in zip(summ.pop(f"{col}_mean"),
                                              summ.pop(f"{col}_ci95"), strict=True)]
    c.doc.heading(2, "Overview: scenario × method", "overview")
    c.doc.table(summ.rename(columns={"sim_time": "sim_time_s"}), "overview",
                "runs, simulated time (s), collision events, runs with a collision, mean "
                "plan time over planned steps (ms), share of time at the best rank reached "
                "by any method, share of time with every rule satisfied")


def _interactive(c: Context) -> None:
    from lexsumo.report.interactive import MAX_RUNS, interactive_html

    c.doc.heading(2, "Interactive: map and time series of one run", "interactive")
    n = c.steps["run_id"].nunique()
    c.doc.para("Pick scenario, method and seed; drag to zoom, double-click to reset, hover "
               "for values." + (f" Shown: {MAX_RUNS} of {n} runs (lowest seeds first)."
                                if n > MAX_RUNS else ""))
    c.doc.raw(interactive_html(c.steps, c.rules, c.networks),
              "(The interactive map and time series are in the HTML report.)")


def _figures(c: Context) -> None:
    from lexsumo.report import maps, plots

    S, d = c.S, c.doc
    d.heading(2, "Figures", "figures")
    d.figure(maps.trajectory_map(c.steps, c.networks, c.tables["events"]), "map",
             "map of the ego trajectories of every method and seed (x: collision, "
             "triangle: rule event; lanes from the run's network)", c.fig_dir)
    n_levels = int(max(c.steps["rank"].max(), len(c.rules)))
    d.figure(plots.rank_histogram(S.ranks, n_levels), "rank_distribution",
             "rank distribution: share of time at each rank by method", c.fig_dir)
    d.figure(plots.rule_violation(S.rule_summary, c.rules), "rule_violation",
             "rule violation: per-rule share of time violated by method (95% CI over seeds)",
             c.fig_dir)
    if S.baseline is not None and len(S.comparison):
        d.figure(plots.baseline_difference(S.comparison, c.rules, S.baseline), "baseline",
                 f"baseline difference: share of time violated, method - {S.baseline}, "
                 "paired by seed, 95% CI", c.fig_dir)
    d.figure(plots.plan_time(c.steps), "plan_time",
             "plan time distribution over the planned steps", c.fig_dir)


def _traffic(c: Context) -> None:
    t = c.tables["traffic"]
    c.doc.heading(2, "Traffic measures", "traffic")
    c.doc.para(f"Means over the runs (per run: the traffic CSV). Stopped: speed < "
               f"{traffic.STOP_SPEED:g} m/s; stops = transitions into it.")
    c.doc.table(traffic.group_traffic(t), "traffic")
    base = c.S.baseline
    k = traffic.baseline_traffic(t, base) if base else pd.DataFrame()
    if len(k):
        c.doc.para(f"Each measure minus the baseline '{base}' on the same seed (mean ± 95 % "
                   "interval over the paired seeds); others_time_loss_s is what the ego "
                   "cost the other vehicles against SUMO's own driver in its place.")
        c.doc.table(pd.DataFrame({
            "scenario": [group_label(a, b) for a, b in zip(k["scenario"], k["variant"],
                                                           strict=True)],
            "method": k["method"], "measure": k["measure"], "seeds": k["n_pairs"],
            "method mean": k["method_mean"],
            "baseline mean": k["baseline_mean"],
            "difference": [pm(m, h) for m, h in zip(k["diff_mean"], k["diff_ci95"],
                                                    strict=True)]}), "traffic-baseline")


def _plan_time(c: Context) -> None:
    p = c.S.plan_time.copy()
    c.doc.heading(2, "Plan time", "plan-time")
    rows = []
    comp = c.runs.groupby(["scenario", "variant", "method"])["compile_s"].mean() \
        if "compile_s" in c.runs and c.runs["compile_s"].notna().any() else None
    for r in p.itertuples(index=False):
        row = {"scenario": group_label(r.scenario, r.variant), "method": r.method,
               "planned steps": r.planned_steps}
        if r.planned_steps:
            row.update({k: fmt(getattr(r, k)) for k in ("p50", "p90", "p99", "mean", "max")})
        else:
            row.update({"p50": "no plans", **dict.fromkeys(("p90", "p99", "mean", "max"), "")})
        if comp is not None:
            row["compile (s)"] = fmt(float(comp.get((r.scenario, r.variant, r.method),
                                                    float("nan"))))
        rows.append(row)
    c.doc.table(pd.DataFrame(rows), "plan-time",
                "plan time (ms) over the steps where a plan was made"
                + ("; compile time (s) separately, mean over runs" if comp is not None else ""))


def _events(c: Context) -> None:
    ev = c.tables["events"]
    c.doc.heading(2, "Events", "events")
    sig = traffic.signal_rules(c.steps, c.rules)
    what = "collisions" + (f" and {', '.join(sig)} violations" if sig else "")
    if ev.empty:
        c.doc.para(f"No events ({what}).")
        return
    c.doc.para(f"{len(ev)} events ({what}); one row per maximal run of steps"
               + (f", the first {MAX_EVENTS_SHOWN} shown (all in the events CSV)."
                  if len(ev) > MAX_EVENTS_SHOWN else "."))
    cols = ["run_id", "event", "time_s", "x_m", "y_m", "duration_s", "max_violation"]
    c.doc.table(ev[cols].head(MAX_EVENTS_SHOWN), "events")


def _rule_table(t: pd.DataFrame) -> pd.DataFrame:
    return pd.DataFrame({
        "rule": t["rule"].astype(str),
        "violated share": [pm(m, h) for m, h in zip(
            t["violated_share_mean"], t["violated_share_ci95"], strict=True)],
        "violated time (s)": t["violated_time"], "episodes": t["episodes"],
        "episodes/run": t["episodes_per_run"],
        "mean episode (s)": t["episode_mean_duration"],
        "max episode (s)": t["episode_max_duration"],
        "max severity": t["max_severity"], "mean severity": t["mean_severity"]})


def _scenarios(c: Context) -> None:
    from lexsumo.report import maps

    rs, rk = c.S.rule_summary, c.S.ranks
    for (sc, var), gs in c.S.summary.groupby(["scenario", "variant"], sort=True):
        label = group_label(sc, var)
        c.doc.heading(2, f"Scenario {label}", f"scenario-{sc}-{var}")
        for method in gs["method"]:
            key = (rs["scenario"] == sc) & (rs["variant"] == var) & (rs["method"] == method)
            c.doc.heading(3, f"{label} · {method}", f"table-{sc}-{var}-{method}")
            c.doc.table(_rule_table(rs[key]), f"rules-{sc}-{var}-{method}",
                        f"{method} on {label}: per rule")
            r = rk[(rk["scenario"] == sc) & (rk["variant"] == var) & (rk["method"] == method)]
            c.doc.para("Time share by rank: " + ", ".join(
                f"{int(a)}: {b:.3f}" for a, b in zip(r["rank"], r["share"], strict=True)) + ".")
            g = c.steps[(c.steps["scenario"] == sc) & (c.steps["variant"] == var)
                        & (c.steps["method"] == method)]
            first = g[g["seed"] == g["seed"].min()]
            rid = str(first["run_id"].iloc[0])
            c.doc.figure(maps.time_series(first, c.rules), f"series_{rid}",
                         f"time series of speed, rank and rule violations: {rid}", c.fig_dir)


def _baseline(c: Context) -> None:
    S = c.S
    if S.baseline is None or not len(S.comparison):
        return
    k = S.comparison
    c.doc.heading(2, f"Comparison with the baseline '{S.baseline}'", "baseline")
    c.doc.para("Difference of the per-rule share of time violated, method minus baseline, "
               "paired by seed (negative = fewer violations than the baseline).")
    tab = pd.DataFrame({
        "scenario": [group_label(a, b) for a, b in zip(k["scenario"], k["variant"],
                                                       strict=True)],
        "method": k["method"], "rule": k["rule"].astype(str), "seeds": k["n_pairs"],
        "method share": k["method_share"], "baseline share": k["baseline_share"],
        "difference": [pm(m, h) for m, h in zip(k["diff_mean"], k["diff_ci95"], strict=True)]})
    c.doc.table(tab, "baseline-comparison")


def _episodes(c: Context) -> None:
    eps = c.S.episodes
    if not len(eps):
        return
    c.doc.heading(2, "Longest violation episodes", "episodes")
    top = eps.sort_values(["duration", "extremum"], ascending=False).head(20)
    c.doc.table(top[["run_id", "rule", "start", "duration", "steps", "extremum", "mean"]]
                .assign(rule=lambda d: d["rule"].astype(str)), "episodes-top",
                "the 20 longest episodes (all episodes in the episodes CSV)")
