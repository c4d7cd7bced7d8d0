"""Traffic measures per run and the events table (definitions in docs/REPORTS.md).

* :func:`run_traffic` - per run: ``distance_m`` (path length of x, y), ``mean_speed_m_s``,
  ``stops`` (transitions into speed < ``STOP_SPEED``), ``waiting_time_s`` (time below it),
  ``min_ttc_s`` (smallest finite ``ttc_s`` of steps.parquet; NaN if none or no column),
  and from run.json's ``tripinfo`` (SUMO's tripinfo attributes) ``travel_time_s``,
  ``time_loss_s`` when any run has them, ``others_time_loss_s`` (run.json ``traffic``: the
  other vehicles' summed time loss), ``min_pet_s`` / ``ssm_min_ttc_s`` (run.json ``ssm``:
  SUMO's SSM device on the ego); ``compile_s`` when any run reports it.
* :func:`baseline_traffic` - each measure minus the baseline method's, paired by seed.
* :func:`events` - collision events and signal/yield rule events (rules named like
  ``traffic_light``, ``red_light``, ``yield``, ``right_of_way``): one row per maximal run.
"""

from __future__ import annotations

import re

import numpy as np
import pandas as pd

from lexsumo.report.stats import RUN, TOL, mean_ci

__all__ = ["STOP_SPEED", "SIGNAL_RULE", "run_traffic", "signal_rules", "events",
           "group_traffic", "baseline_traffic"]

STOP_SPEED = 0.1  # m/s: below it the ego is stopped (SUMO's waiting threshold)
SIGNAL_RULE = re.compile(r"traffic_light|red_light|yield|right_of_way")
TRIP_COLUMNS = ("travel_time_s", "time_loss_s", "others_time_loss_s", "min_pet_s",
                "ssm_min_ttc_s")
MEASURES = ("distance_m", "mean_speed_m_s", "stops", "waiting_time_s", "min_ttc_s")


def _runs_of(mask: np.ndarray) -> list[tuple[int, int]]:
    m = np.diff(np.concatenate([[0], np.asarray(mask, np.int8), [0]]))
    return list(zip(np.flatnonzero(m == 1), np.flatnonzero(m == -1), strict=True))


def _dt(t: np.ndarray) -> float:
    return float(np.median(np.diff(t))) if t.size > 1 else 0.0


def _min_finite(x: pd.Series) -> float:
    """The smallest finite value (NaN if none: no agent ever closed in)."""
    v = x.to_numpy(float)
    v = v[np.isfinite(v)]
    return float(v.min()) if v.size else float("nan")


def run_traffic(steps: pd.DataFrame, runs: pd.DataFrame | None = None) -> pd.DataFrame:
    """One row per run of ``steps`` (see the module docstring); ``runs`` from load_runs."""
    rows = []
    for _, g in steps.groupby("run_id", sort=True):
        g = g.sort_values("time", kind="stable")
        t, v = g["time"].to_numpy(float), g["speed"].to_numpy(float)
        xy = g[["x", "y"]].to_numpy(float)
        low = v < STOP_SPEED
        rows.append({**g.iloc[0][RUN].to_dict(),
                     "distance_m": float(np.hypot(*np.diff(xy, axis=0).T).sum()),
                     "mean_speed_m_s": float(v.mean()) if v.size else float("nan"),
                     "stops": int(np.count_nonzero(low[1:] & ~low[:-1])),
                     "waiting_time_s": float(low.sum() * _dt(t)),
                     "min_ttc_s": _min_finite(g["ttc_s"]) if "ttc_s" in g else float("nan")})
    out = pd.DataFrame(rows, columns=[*RUN, *MEASURES])
    if runs is not None and len(out):
        extra = [c for c in (*TRIP_COLUMNS, "compile_s")
                 if c in runs and runs[c].notna().any()]
        if extra:
            out = out.merge(runs[["run_id", *extra]], on="run_id", how="left")
    return out


def group_traffic(traffic: pd.DataFrame) -> pd.DataFrame:
    """Means of the traffic measures per scenario x variant x method (+ ``runs``)."""
    cols = [c for c in traffic.columns if c not in RUN]
    g = traffic.groupby(["scenario", "variant", "method"], sort=True)
    return g[cols].mean().join(g.size().rename("runs")).reset_index()


def baseline_traffic(traffic: pd.DataFrame, baseline: str) -> pd.DataFrame:
    """Per scenario x variant x method (not ``baseline``) x traffic measure: the method's
    value minus the baseline's on the same seed: n_pairs, method_mean, baseline_mean,
    diff_mean, diff_ci95 (95 % t-interval over the pairs)."""
    cols = ["scenario", "variant", "method", "measure", "n_pairs", "method_mean",
            "baseline_mean", "diff_mean", "diff_ci95"]
    measures = [c for c in (*MEASURES, *TRIP_COLUMNS) if c in traffic]
    base = traffic[traffic["method"] == baseline]
    if base.empty or not measures:
        return pd.DataFrame(columns=cols)
    keys = ["scenario", "variant", "seed"]
    m = traffic[traffic["method"] != baseline].merge(
        base[[*keys, *measures]], on=keys, how="inner", suffixes=("", "_base"))
    rows = []
    for (scn, var, meth), g in m.groupby(["scenario", "variant", "method"], sort=True):
        for c in measures:
            pair = g[[c, f"{c}_base"]].astype(float).dropna()
            if pair.empty:
                continue
            mean, half, n = mean_ci((pair[c] - pair[f"{c}_base"]).to_numpy())
            rows.append({"scenario": scn, "variant": var, "method": meth, "measure": c,
                         "n_pairs": n, "method_mean": pair[c].mean(),
                         "baseline_mean": pair[f"{c}_base"].mean(), "diff_mean": mean,
                         "diff_ci95": half})
    return pd.DataFrame(rows, columns=cols)


def signal_rules(steps: pd.DataFrame, rules: list[str]) -> list[str]:
    """The rules of ``rules`` named like a traffic light / red light / yield rule."""
    return [r for r in rules if SIGNAL_RULE.search(r) and r in steps]


def events(steps: pd.DataFrame, rules: list[str], tol: float = TOL) -> pd.DataFrame:
    """Collision and signal-rule events: run keys, event, time_s (first step), x_m, y_m,
    duration_s, steps, max_violation (NaN for collisions)."""
    cols = [*RUN, "event", "time_s", "x_m", "y_m", "duration_s", "steps", "max_violation"]
    sig = signal_rules(steps, rules)
    rows = []
    for _, g in steps.groupby("run_id", sort=True):
        g = g.sort_values("time", kind="stable")
        t, dt = g["time"].to_numpy(float), _dt(g["time"].to_numpy(float))
        x, y = g["x"].to_numpy(float), g["y"].to_numpy(float)
        keys = g.iloc[0][RUN].to_dict()
        masks = [("collision", g["collision"].to_numpy(bool), None)] if "collision" in g \
            else []
        masks += [(r, g[r].to_numpy(float) > tol, g[r].to_numpy(float)) for r in sig]
        for name, mask, val in masks:
            for a, b in _runs_of(mask):
                rows.append({**keys, "event": name, "time_s": t[a], "x_m": x[a], "y_m": y[a],
                             "duration_s": (b - a) * dt, "steps": int(b - a),
                             "max_violation": float(val[a:b].max()) if val is not None
                             else float("nan")})
    return pd.DataFrame(rows, columns=cols).sort_values(
        ["run_id", "time_s"], kind="stable", ignore_index=True)
