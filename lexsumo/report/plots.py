"""Report figures (matplotlib, Agg, no pyplot): each function returns PNG bytes.

* :func:`rule_violation` - per-rule violated share by method (mean, 95% CI over seeds)
* :func:`rank_histogram` - share of time at each rank, by method
* :func:`plan_time` - plan-time distribution (ms) by method
* :func:`baseline_difference` - paired difference to the baseline per rule (95 % CI)

The map and per-run time series are in :mod:`lexsumo.report.maps`.
"""

from __future__ import annotations

import io
from collections.abc import Iterator

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

__all__ = ["rule_violation", "rank_histogram", "plan_time", "baseline_difference"]

PANEL_W, PANEL_H = 6.4, 3.2


def _png(fig: Figure) -> bytes:
    FigureCanvasAgg(fig)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    return buf.getvalue()


def _panels(n: int, ncols: int = 2) -> tuple[Figure, list]:
    ncols = min(ncols, n)
    nrows = -(-n // ncols)
    fig = Figure(figsize=(PANEL_W * ncols, PANEL_H * nrows), layout="constrained")
    axes = fig.subplots(nrows, ncols, squeeze=False).ravel().tolist()
    for ax in axes[n:]:
        ax.set_visible(False)
    return fig, axes[:n]


def _groups(df: pd.DataFrame) -> Iterator[tuple[str, pd.DataFrame]]:
    for (sc, var), g in df.groupby(["scenario", "variant"], sort=True):
        yield (f"{sc} [{var}]" if var else str(sc)), g


def _methods(df: pd.DataFrame) -> list[str]:
    return sorted(df["method"].unique().tolist())


def rule_violation(rule_summary: pd.DataFrame, rules: list[str]) -> bytes:
    """Grouped bars: x = rule, one bar per method, height = violated share (+ 95% CI)."""
    groups = list(_groups(rule_summary))
    fig, axes = _panels(max(len(groups), 1))
    for ax, (title, g) in zip(axes, groups, strict=False):
        methods = _methods(g)
        width = 0.8 / max(len(methods), 1)
        x = np.arange(len(rules))
        for i, m in enumerate(methods):
            gm = g[g["method"] == m].set_index("rule").reindex(rules)
            err = gm["violated_share_ci95"].to_numpy(float)
            ax.bar(x + (i - (len(methods) - 1) / 2) * width, gm["violated_share_mean"], width,
                   yerr=np.where(np.isfinite(err), err, 0), capsize=2, label=m)
        ax.set_xticks(x, [r.replace("_", "\n") for r in rules], fontsize=8)
        ax.set_ylim(0, 1.05)
        ax.set_ylabel("share of time violated")
        ax.set_title(title, fontsize=10)
        ax.legend(fontsize=7, ncols=3)
    return _png(fig)


def rank_histogram(ranks: pd.DataFrame, n_levels: int) -> bytes:
    """Bars: x = rank (0 .. N, N = all satisfied), one bar per method, height = share."""
    groups = list(_groups(ranks))
    fig, axes = _panels(max(len(groups), 1))
    for ax, (title, g) in zip(axes, groups, strict=False):
        methods = _methods(g)
        width = 0.8 / max(len(methods), 1)
        x = np.arange(n_levels + 1)
        for i, m in enumerate(methods):
            share = g[g["method"] == m].set_index("rank")["share"].reindex(x, fill_value=0)
            ax.bar(x + (i - (len(methods) - 1) / 2) * width, share, width, label=m)
        ax.set_xticks(x)
        ax.set_xlabel("rank (index of the most important violated level; N = none)")
        ax.set_ylabel("share of time")
        ax.set_title(title, fontsize=10)
        ax.legend(fontsize=7, ncols=3)
    return _png(fig)


def _planned(g: pd.DataFrame) -> pd.Series:
    if "planned" in g:
        return g["planned"].fillna(False).astype(bool)
    return g["plan_ms"].fillna(0) > 0


def plan_time(steps: pd.DataFrame) -> bytes:
    """Box plots of plan_ms of the planned steps per method (log scale), one panel per
    scenario; a method without plans is labelled "no plans"."""
    groups = list(_groups(steps))
    fig, axes = _panels(max(len(groups), 1))
    for ax, (title, g) in zip(axes, groups, strict=False):
        methods = _methods(g)
        data = [g.loc[(g["method"] == m) & planned, "plan_ms"].dropna().to_numpy(float)
                for m, planned in ((m, _planned(g)) for m in methods)]
        labels = [m if d.size else f"{m}\n(no plans)" for m, d in zip(methods, data,
                                                                      strict=True)]
        data = [d if d.size else np.array([np.nan]) for d in data]
        ax.boxplot(data, tick_labels=labels, showfliers=False, whis=(1, 99))
        if any(np.isfinite(d).any() for d in data):
            ax.set_yscale("log")
        ax.set_ylabel("plan time (ms), whiskers p1-p99")
        ax.tick_params(axis="x", labelsize=7)
        ax.set_title(title, fontsize=10)
    return _png(fig)


def baseline_difference(comparison: pd.DataFrame, rules: list[str], baseline: str) -> bytes:
    """Per scenario: method - baseline violated share per rule, paired by seed (95 % CI)."""
    groups = list(_groups(comparison))
    fig, axes = _panels(max(len(groups), 1))
    for ax, (title, g) in zip(axes, groups, strict=False):
        methods = _methods(g)
        y = np.arange(len(rules))[::-1]
        step = 0.8 / max(len(methods), 1)
        for i, m in enumerate(methods):
            gm = g[g["method"] == m].set_index("rule").reindex(rules)
            err = gm["diff_ci95"].to_numpy(float)
            ax.errorbar(gm["diff_mean"], y + (i - (len(methods) - 1) / 2) * step,
                        xerr=np.where(np.isfinite(err), err, 0), fmt="o", capsize=3,
                        color=f"C{i}", label=m)
        ax.axvline(0, color="k", lw=0.8)
        ax.set_xlim(-1.05, 1.05)
        ax.set_yticks(y, rules, fontsize=8)
        ax.set_xlabel(f"share of time violated: method - {baseline} (95 % CI, clipped)")
        ax.set_title(title, fontsize=10)
        ax.legend(fontsize=7)
    return _png(fig)
