"""HTML + Markdown + CSV report of one run or a whole batch (``lexsumo report DIR``).

:func:`build_report` reads the run directories under ``DIR`` (``lexsumo.report.store``),
computes ``lexsumo.report.stats`` and writes, for ``-o OUT/report.html``:

* ``report.html`` - self-contained (figures embedded as base64 PNG, opens offline)
* ``report.md`` - the same tables, figures as ``report_figures/*.png``
* ``report_<table>.csv`` - ``runs, summary, rules, episodes, ranks, plan_time,
  baseline`` (one CSV per statistics table; columns in docs/REPORTS.md)
"""

from __future__ import annotations

import base64
import html
import math
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import pandas as pd

from lexsumo.report import plots as report_plots
from lexsumo.report import stats, store

__all__ = ["build_report"]

CSS = """body{font-family:sans-serif;margin:2em;max-width:1300px}
table{border-collapse:collapse;margin:0.5em 0 1.2em}td,th{border:1px solid #bbb;
padding:2px 6px;font-size:13px;text-align:right}th{background:#eee}
td:first-child,th:first-child{text-align:left}img{max-width:100%}
.fail{color:#b00}"""


def _fmt(v: Any) -> str:
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        if math.isnan(v):
            return "–"
        return f"{v:.4g}"
    return str(v)


def _pm(mean: float, half: float) -> str:
    if mean is None or (isinstance(mean, float) and math.isnan(mean)):
        return "–"
    return f"{mean:.3f}" if math.isnan(half) else f"{mean:.3f} ± {half:.3f}"


class _Doc:
    """Collects the report once, rendered to both HTML and Markdown."""

    def __init__(self) -> None:
        self.html: list[str] = []
        self.md: list[str] = []

    def heading(self, level: int, text: str, anchor: str | None = None) -> None:
        ident = f' id="{html.escape(anchor)}"' if anchor else ""
        self.html.append(f"<h{level}{ident}>{html.escape(text)}</h{level}>")
        self.md.append(f"\n{'#' * level} {text}\n")

    def para(self, text: str) -> None:
        self.html.append(f"<p>{html.escape(text)}</p>")
        self.md.append(f"{text}\n")

    def table(self, df: pd.DataFrame, ident: str, caption: str = "") -> None:
        cols = [str(c) for c in df.columns]
        rows = [[_fmt(v) for v in r] for r in df.itertuples(index=False, name=None)]
        cap = f"<caption>{html.escape(caption)}</caption>" if caption else ""
        head = "".join(f"<th>{html.escape(c)}</th>" for c in cols)
        body = "".join("<tr>" + "".join(f"<td>{html.escape(v)}</td>" for v in r) + "</tr>"
                       for r in rows)
        self.html.append(f'<table id="{html.escape(ident)}" class="stats">{cap}'
                         f"<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>")
        if caption:
            self.md.append(f"*{caption}*\n")
        esc = [[c.replace("|", "\\|") for c in r] for r in [cols, *rows]]
        self.md.append("| " + " | ".join(esc[0]) + " |")
        self.md.append("|" + "---|" * len(cols))
        self.md.extend("| " + " | ".join(r) + " |" for r in esc[1:])
        self.md.append("")

    def figure(self, png: bytes, name: str, alt: str, fig_dir: Path) -> None:
        fig_dir.mkdir(parents=True, exist_ok=True)
        (fig_dir / f"{name}.png").write_bytes(png)
        b64 = base64.b64encode(png).decode("ascii")
        self.html.append(f'<figure><img alt="{html.escape(alt)}" '
                         f'src="data:image/png;base64,{b64}"><figcaption>'
                         f"{html.escape(alt)}</figcaption></figure>")
        self.md.append(f"![{alt}]({fig_dir.name}/{name}.png)\n")


def _group_label(scenario: str, variant: str) -> str:
    return f"{scenario} [{variant}]" if variant else scenario


def _rules_of_runs(runs: pd.DataFrame, steps: pd.DataFrame) -> list[str]:
    for r in runs.loc[runs["status"] == "ok", "rules"]:
        if r:
            return store.rule_names(steps, r.split(","))
    return store.rule_names(steps)


def build_report(path: str | Path, out: str | Path, baseline: str | None = "sumo",
                 title: str | None = None) -> dict[str, Path]:
    """Write the report of the runs under ``path`` to ``out`` (.html) + .md + CSVs.

    ``baseline`` is the method compared against; the default ``"sumo"`` is skipped when
    absent, an explicitly chosen method that is absent raises ValueError. Returns the
    written files by kind.
    """
    out = Path(out)
    if out.suffix.lower() not in (".html", ".htm"):
        raise ValueError(f"-o {out}: expected an .html file name")
    runs = store.load_runs(path)
    steps = store.load_steps(path, status="ok")
    methods = sorted(set(runs["method"]))
    if baseline is not None and baseline not in methods:
        if baseline != "sumo":
            raise ValueError(f"--baseline {baseline!r}: not a method of {path} "
                             f"(methods: {', '.join(methods)})")
        baseline = None
    rules = _rules_of_runs(runs, steps)
    out.parent.mkdir(parents=True, exist_ok=True)
    stem = out.with_suffix("")
    fig_dir = out.parent / f"{out.stem}_figures"
    written: dict[str, Path] = {}
    S = stats.compute(steps, rules, baseline) if len(steps) else None

    tables: dict[str, pd.DataFrame] = {"runs": runs}
    if S is not None:
        tables["runs"] = runs.merge(S.runs.drop(columns=["scenario", "variant", "method",
                                                         "seed"]), on="run_id", how="left")
        tables.update(summary=S.summary, rules=S.rule_summary, episodes=S.episodes,
                      ranks=S.ranks, plan_time=S.plan_time, baseline=S.comparison)
    for name, df in tables.items():
        p = Path(f"{stem}_{name}.csv")
        df.to_csv(p, index=False)
        written[f"csv_{name}"] = p

    doc = _Doc()
    title = title or f"lexsumo report: {Path(path).resolve().name}"
    doc.heading(1, title)
    n_ok = int((runs["status"] == "ok").sum())
    doc.para(f"{len(runs)} runs ({n_ok} ok, {len(runs) - n_ok} failed or incomplete) from "
             f"{Path(path).resolve()}; generated {datetime.now(UTC):%Y-%m-%d %H:%M} UTC. "
             f"Violation tolerance {stats.TOL:g}; ± is the 95% t-interval over seeds.")
    failed = runs[runs["status"] != "ok"]
    if len(failed):
        doc.heading(2, "Failed runs", "failed")
        doc.table(failed[["run_id", "status", "error"]], "failed-runs")
    if S is None:
        doc.para("No successful run: no statistics.")
    else:
        _body(doc, S, steps, rules, fig_dir)
    page = ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>{html.escape(title)}</title><style>{CSS}</style></head><body>\n"
            + "\n".join(doc.html) + "\n</body></html>\n")
    out.write_text(page, encoding="utf-8")
    md = out.with_suffix(".md")
    md.write_text("\n".join(doc.md).lstrip() + "\n", encoding="utf-8")
    written.update(html=out, md=md)
    return written


def _body(doc: _Doc, S: stats.Stats, steps: pd.DataFrame, rules: list[str],
          fig_dir: Path) -> None:
    summ = S.summary.copy()
    summ["at_best_rank_share"] = [_pm(m, h) for m, h in zip(
        summ.pop("at_best_rank_share_mean"), summ.pop("at_best_rank_share_ci95"), strict=True)]
    summ["all_satisfied_share"] = [_pm(m, h) for m, h in zip(
        summ.pop("all_satisfied_share_mean"), summ.pop("all_satisfied_share_ci95"), strict=True)]
    doc.heading(2, "Overview: scenario × method", "overview")
    doc.table(summ, "overview", "runs, simulated time (s), collision events, runs with a "
              "collision, mean plan time (ms), share of time at the best rank reached by any "
              "method, share of time with every rule satisfied")

    doc.heading(2, "Figures", "figures")
    n_levels = int(max(steps["rank"].max(), len(rules)))
    doc.figure(report_plots.rule_violation(S.rule_summary, rules), "rule_violation",
               "Per-rule share of time violated by method (95% CI over seeds)", fig_dir)
    doc.figure(report_plots.rank_histogram(S.ranks, n_levels), "rank_histogram",
               "Rank distribution over time by method", fig_dir)
    doc.figure(report_plots.plan_time(steps), "plan_time", "Plan-time distribution", fig_dir)
    doc.figure(report_plots.trajectories(steps), "trajectories", "Example trajectories",
               fig_dir)

    rs, pt, rk = S.rule_summary, S.plan_time, S.ranks
    for (sc, var), gs in S.summary.groupby(["scenario", "variant"], sort=True):
        label = _group_label(sc, var)
        doc.heading(2, f"Scenario {label}", f"scenario-{sc}-{var}")
        for method in gs["method"]:
            sel = (rs["scenario"] == sc) & (rs["variant"] == var) & (rs["method"] == method)
            t = rs[sel]
            tab = pd.DataFrame({
                "rule": t["rule"].astype(str),
                "violated share": [_pm(m, h) for m, h in zip(
                    t["violated_share_mean"], t["violated_share_ci95"], strict=True)],
                "violated time (s)": t["violated_time"], "episodes": t["episodes"],
                "episodes/run": t["episodes_per_run"],
                "mean episode (s)": t["episode_mean_duration"],
                "max episode (s)": t["episode_max_duration"],
                "max severity": t["max_severity"], "mean severity": t["mean_severity"]})
            doc.heading(3, f"{label} · {method}", f"table-{sc}-{var}-{method}")
            doc.table(tab, f"rules-{sc}-{var}-{method}", f"{method} on {label}: per rule")
            p = pt[(pt["scenario"] == sc) & (pt["variant"] == var) & (pt["method"] == method)]
            r = rk[(rk["scenario"] == sc) & (rk["variant"] == var) & (rk["method"] == method)]
            ranks = ", ".join(f"{int(a)}: {b:.3f}" for a, b in zip(r["rank"], r["share"],
                                                                     strict=True))
            if len(p):
                q = p.iloc[0]
                doc.para(f"Plan time (ms): p50 {_fmt(q['p50'])}, p90 {_fmt(q['p90'])}, "
                         f"p99 {_fmt(q['p99'])}, max {_fmt(q['max'])}. "
                         f"Time share by rank: {ranks}.")
    if S.baseline is not None and len(S.comparison):
        c = S.comparison
        doc.heading(2, f"Comparison with the baseline '{S.baseline}'", "baseline")
        doc.para("Difference of the per-rule share of time violated, method minus baseline, "
                 "paired by seed (negative = fewer violations than the baseline).")
        tab = pd.DataFrame({
            "scenario": [_group_label(a, b) for a, b in zip(c["scenario"], c["variant"],
                                                             strict=True)],
            "method": c["method"], "rule": c["rule"].astype(str), "seeds": c["n_pairs"],
            "method share": c["method_share"], "baseline share": c["baseline_share"],
            "difference": [_pm(m, h) for m, h in zip(c["diff_mean"], c["diff_ci95"],
                                                      strict=True)]})
        doc.table(tab, "baseline-comparison")
    eps = S.episodes
    if len(eps):
        doc.heading(2, "Longest violation episodes", "episodes")
        top = eps.sort_values(["duration", "extremum"], ascending=False).head(20)
        doc.table(top[["run_id", "rule", "start", "duration", "steps", "extremum", "mean"]]
                  .assign(rule=lambda d: d["rule"].astype(str)), "episodes-top",
                  "the 20 longest episodes (all episodes in the episodes CSV)")
