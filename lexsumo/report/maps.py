"""Per-run report figures (matplotlib, Agg): the trajectory map and the time series.

* :func:`trajectory_map` - ego x/y of every method and seed, one panel per scenario, cropped
  to the trajectories' bounding box (+ margin), lanes of the run's network behind, collisions
  and events marked; equal aspect unless the box is extremely elongated (then the short axis
  is stretched so that a lateral swerve stays visible, and the panel says so).
* :func:`time_series` - speed, rank and every rule's violation of one run, collisions marked.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from lexsumo.report.lanes import lane_outlines
from lexsumo.report.plots import _groups, _methods, _panels, _png
from lexsumo.report.traffic import _runs_of

__all__ = ["MAX_ASPECT", "crop_box", "trajectory_map", "time_series"]

MAX_ASPECT = 4.0  # a box longer than this times its width is drawn stretched
MIN_MARGIN = 4.0  # m, margin around the trajectories on each axis
LINESTYLES = ("-", "--", ":", "-.")


def crop_box(x: np.ndarray, y: np.ndarray) -> tuple[float, float, float, float]:
    """Bounding box of the finite points plus a margin of max(4 m, 5 %) on each axis."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    if not ok.any():
        return -1.0, -1.0, 1.0, 1.0
    x0, x1, y0, y1 = x[ok].min(), x[ok].max(), y[ok].min(), y[ok].max()
    mx = max(MIN_MARGIN, 0.05 * (x1 - x0))
    my = max(MIN_MARGIN, 0.05 * (y1 - y0))
    return float(x0 - mx), float(y0 - my), float(x1 + mx), float(y1 + my)


def _stretched(box: tuple[float, float, float, float]) -> bool:
    w, h = box[2] - box[0], box[3] - box[1]
    return max(w, h) > MAX_ASPECT * min(w, h)


def trajectory_map(steps: pd.DataFrame, networks: dict[str, str],
                   events: pd.DataFrame | None = None) -> bytes:
    """The map PNG; ``networks`` maps scenario -> .net.xml path ("" or absent: no lanes)."""
    groups = list(_groups(steps))
    fig, axes = _panels(max(len(groups), 1), ncols=1)
    for ax, (title, g) in zip(axes, groups, strict=False):
        box = crop_box(g["x"].to_numpy(), g["y"].to_numpy())
        net = networks.get(str(g["scenario"].iloc[0]), "")
        for line in lane_outlines(net, box) if net else []:
            ax.plot(line[:, 0], line[:, 1], color="0.75", lw=0.6, zorder=1)
        for i, m in enumerate(_methods(g)):
            gm = g[g["method"] == m]
            for j, (seed, r) in enumerate(gm.groupby("seed", sort=True)):
                r = r.sort_values("time")
                ax.plot(r["x"], r["y"], lw=1.2, color=f"C{i}", zorder=2,
                        ls=LINESTYLES[j % len(LINESTYLES)], label=f"{m} s{seed}")
        if events is not None and len(events):
            ev = events[events["run_id"].isin(set(g["run_id"]))]
            c = ev[ev["event"] == "collision"]
            ax.plot(c["x_m"], c["y_m"], "kx", ms=8, mew=2, zorder=3, label="collision")
            o = ev[ev["event"] != "collision"]
            if len(o):
                ax.plot(o["x_m"], o["y_m"], "r^", ms=7, zorder=3, label="rule event")
        ax.set_xlim(box[0], box[2])
        ax.set_ylim(box[1], box[3])
        note = ""
        if _stretched(box):
            note = " (axes not to scale)"
        else:
            ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(f"{title}: ego trajectories{note}", fontsize=10)
        ax.legend(fontsize=7, ncols=4, loc="best")
    return _png(fig)


def time_series(run: pd.DataFrame, rules: list[str]) -> bytes:
    """Speed, rank and rule violations over time of one run (its steps), collisions marked."""
    from matplotlib.figure import Figure

    r = run.sort_values("time")
    t = r["time"].to_numpy(float)
    fig = Figure(figsize=(9.0, 6.0), layout="constrained")
    ax_v, ax_r, ax_u = fig.subplots(3, 1, sharex=True)
    ax_v.plot(t, r["speed"], color="C0")
    ax_v.set_ylabel("speed (m/s)")
    ax_r.step(t, r["rank"], where="post", color="C1")
    ax_r.set_ylabel("rank")
    for k, rule in enumerate(rules):
        ax_u.plot(t, r[rule], label=rule, color=f"C{k + 2}")
    ax_u.set_yscale("symlog", linthresh=0.01)
    ax_u.set_ylabel("violation (symlog)")
    ax_u.set_xlabel("time (s)")
    if rules:
        ax_u.legend(fontsize=7, ncols=3)
    dt = float(np.median(np.diff(t))) if t.size > 1 else 0.1
    if "collision" in r:
        for a, b in _runs_of(r["collision"].to_numpy(bool)):
            for ax in (ax_v, ax_r, ax_u):
                ax.axvspan(t[a], t[b - 1] + dt, color="k", alpha=0.2, lw=0)
    first = r.iloc[0]
    fig.suptitle(f"{first['scenario']} · {first['method']} · seed {first['seed']} "
                 "(grey bands: collision)", fontsize=10)
    return _png(fig)
