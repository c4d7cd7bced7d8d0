"""HTML + Markdown + CSV report of one run or a whole batch (``lexsumo report DIR``).

:func:`build_report` reads the run directories under ``DIR`` (``lexsumo.report.store``),
computes ``lexsumo.report.stats`` and writes, for ``-o OUT/report.html``:

* ``report.html`` - one self-contained file (PNG figures as base64, plotly.js inlined once
  for the interactive map and time series; opens offline)
* ``report.md`` - the same tables, figures as ``report_figures/*.png``
* ``report_<table>.csv`` - ``runs, summary, rules, episodes, ranks, plan_time, baseline,
  traffic, events`` (SI column names, see docs/REPORTS.md); a table without rows is not
  written (the report says so)
"""

from __future__ import annotations

import html
from datetime import UTC, datetime
from pathlib import Path

import pandas as pd

from lexsumo.report import sections, stats, store, traffic
from lexsumo.report.doc import CSS, Doc

__all__ = ["build_report"]

#: per-table CSV column renames to SI names (units as suffixes)
CSV_UNITS: dict[str, dict[str, str]] = {
    "runs": {"dt": "dt_s", "sim_time": "sim_time_s"},
    "summary": {"sim_time": "sim_time_s"},
    "rules": {"violated_time": "violated_time_s",
              "episode_mean_duration": "episode_mean_duration_s",
              "episode_max_duration": "episode_max_duration_s"},
    "episodes": {"start": "start_s", "end": "end_s", "duration": "duration_s"},
    "ranks": {"time": "time_s"},
    "plan_time": {"p50": "p50_ms", "p90": "p90_ms", "p99": "p99_ms", "mean": "mean_ms",
                  "max": "max_ms"},
}
#: optional run columns (from run.json) dropped from the runs CSV when no run has them
OPTIONAL_RUN_COLUMNS = ("compile_s", *store.TRIPINFO.values())


def _rules_of_runs(runs: pd.DataFrame, steps: pd.DataFrame) -> list[str]:
    for r in runs.loc[runs["status"] == "ok", "rules"]:
        if r:
            return store.rule_names(steps, r.split(","))
    return store.rule_names(steps)


def _tables(runs: pd.DataFrame, S: stats.Stats | None, steps: pd.DataFrame,
            rules: list[str]) -> dict[str, pd.DataFrame]:
    """Every CSV table by name (stats column names; SI renames at writing)."""
    runs = runs.drop(columns=[c for c in OPTIONAL_RUN_COLUMNS
                              if c in runs and runs[c].isna().all()])
    if S is None:
        return {"runs": runs}
    per_run = S.runs.drop(columns=["scenario", "variant", "method", "seed", "n_steps"])
    return {"runs": runs.merge(per_run, on="run_id", how="left"), "summary": S.summary,
            "rules": S.rule_summary, "episodes": S.episodes, "ranks": S.ranks,
            "plan_time": S.plan_time, "baseline": S.comparison,
            "traffic": traffic.run_traffic(steps, runs),
            "events": traffic.events(steps, rules)}


def write_csvs(tables: dict[str, pd.DataFrame], stem: Path) -> tuple[dict[str, Path],
                                                                        list[str]]:
    """Write ``<stem>_<name>.csv`` per non-empty table (8 significant digits); returns the
    written files (``csv_<name>``) and the names of the skipped empty tables."""
    written, skipped = {}, []
    for name, df in tables.items():
        if df.empty:
            skipped.append(name)
            continue
        p = Path(f"{stem}_{name}.csv")
        df.rename(columns=CSV_UNITS.get(name, {})).to_csv(p, index=False, float_format="%.8g")
        written[f"csv_{name}"] = p
    return written, skipped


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
    S = stats.compute(steps, rules, baseline) if len(steps) else None
    tables = _tables(runs, S, steps, rules)
    written, skipped = write_csvs(tables, out.with_suffix(""))

    doc = Doc()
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
        ctx = sections.Context(doc=doc, S=S, steps=steps, rules=rules, runs=runs,
                               tables=tables, fig_dir=out.parent / f"{out.stem}_figures")
        sections.body(ctx)
    if skipped:
        doc.para("Tables without rows, not written as CSV: " + ", ".join(skipped) + ".")
    page = ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>{html.escape(title)}</title><style>{CSS}</style></head><body>\n"
            + "\n".join(doc.html) + "\n</body></html>\n")
    out.write_text(page, encoding="utf-8")
    md = out.with_suffix(".md")
    md.write_text("\n".join(doc.md).lstrip() + "\n", encoding="utf-8")
    written.update(html=out, md=md)
    return written
