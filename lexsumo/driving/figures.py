"""``lexsumo figures --out DIR``: the paper's figures from the offline case studies.

* ``levelsets.png`` (paper Fig. 1): the jaywalker configuration and the candidate
  ``f(u, λ) = Σ λ^(N-i) r_i(u)`` over the 2-D input space ``(a, δ)`` for a horizon of
  0.5 s in one step with v0 = 5 m/s, at λ = 0.5 and λ = 34 (darker = preferred; the
  colour is ``log10 f``).
* ``<case>.png`` for each case study (paper Figs. 2-4): the executed closed-loop
  trajectories of Algorithm 1 (central-path), Algorithm 2 (time-scale) and DWS on the
  road, with the pedestrian and its safety distance.

matplotlib is imported only when the command runs.
"""

from __future__ import annotations

import argparse
import os
from typing import Any

import numpy as np

from lexsumo.driving.cases import (
    CASES,
    ROAD_X,
    CaseStudy,
    case_planner_config,
    closed_loop,
    get_case,
    pedestrian,
    perceive,
)
from lexsumo.driving.planner import Planner

METHOD_LABEL = {"central-path": "Algorithm 1 (central-path)",
                "time-scale": "Algorithm 2 (time-scale)", "dws": "DWS"}
LEVELSET_LAMBDAS = (0.5, 34.0)


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("figures", help="write the paper's figures (PNG) from offline runs")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory")
    p.add_argument("--methods", default="central-path,time-scale,dws",
                   help="comma-separated solver methods for the trajectory figures")
    p.add_argument("--cases", default=",".join(CASES), help="comma-separated case studies")
    p.add_argument("--duration", type=float, default=None,
                   help="closed-loop seconds per case (default: each case's, 10 s)")
    p.add_argument("--grid", type=int, default=121, help="level-set grid points per axis")
    p.set_defaults(func=run)


def _draw_road(ax: Any, case: CaseStudy, x_lim: tuple[float, float]) -> None:
    from matplotlib.patches import Rectangle

    w = case.lane_width
    ax.add_patch(Rectangle((x_lim[0], -w / 2), x_lim[1] - x_lim[0], 2 * w, color="0.85", zorder=0))
    for y in (-w / 2, 1.5 * w):
        ax.plot(x_lim, [y, y], color="0.3", lw=1.2, zorder=1)
    ax.plot(x_lim, [w / 2, w / 2], color="0.3", lw=1.0, ls=(0, (6, 6)), zorder=1)
    ax.annotate("", xy=(x_lim[0] + 6, 0), xytext=(x_lim[0] + 1, 0),
                arrowprops={"arrowstyle": "->", "color": "0.5"})
    ax.annotate("", xy=(x_lim[0] + 1, w), xytext=(x_lim[0] + 6, w),
                arrowprops={"arrowstyle": "->", "color": "0.5"})


def _draw_agents(ax: Any, case: CaseStudy, safety: float) -> None:
    from matplotlib.patches import Circle

    for a in case.agents:
        x, y = a["xy"]
        r = float(np.hypot(a["length"] / 6, a["width"] / 2))  # one of the footprint discs
        ax.add_patch(Circle((x, y), r + safety, color="gold", alpha=0.45, zorder=2,
                            label="pedestrian + safety distance"))
        ax.add_patch(Circle((x, y), 0.3, color="darkorange", zorder=3))


def _draw_ego(ax: Any, states: np.ndarray, length: float, width: float, dark: bool) -> None:
    from matplotlib.patches import Rectangle
    from matplotlib.transforms import Affine2D

    for k, (x, y, yaw, _v) in enumerate(states):
        first = dark and k == 0
        rect = Rectangle((-length / 2, -width / 2), length, width,
                         facecolor="darkgreen" if first else "limegreen",
                         edgecolor="darkgreen", alpha=0.9 if first else 0.35, lw=0.6, zorder=4)
        rect.set_transform(Affine2D().rotate(yaw).translate(x, y) + ax.transData)
        ax.add_patch(rect)


def _safety(planner: Planner) -> float:
    for r in planner.config.rule_specs:
        if r["name"] == "avoid_collision":
            return float(r.get("safety_ped", 2.0))
    return 0.0


def levelsets(out_dir: str, grid: int = 121) -> str:
    """Write ``levelsets.png``; returns its path."""
    import jax
    import matplotlib.pyplot as plt

    from lexsumo.core.scalarise import candidate_raw
    from lexsumo.driving.scene import EgoState

    planner = Planner(case_planner_config(horizon=0.5, dt=0.5, starts=1))
    vp = planner.config.vehicle
    case = CaseStudy("levelsets", EgoState(0.0, 0.0, 0.0, 5.0), (pedestrian(6.5, -0.5),))
    scene = planner._local(perceive(case, case.ego0))
    a = np.linspace(vp.a_min, vp.a_max, grid)
    d = np.linspace(-vp.delta_max, vp.delta_max, grid)
    aa, dd = np.meshgrid(a, d)
    u = np.stack([aa.ravel(), dd.ravel()], axis=1)
    rb = planner.rulebook
    viol = np.asarray(jax.jit(jax.vmap(lambda x: rb.eval_jax(x, scene)))(u))
    lv = rb.level_violations(viol)
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2), gridspec_kw={"width_ratios": [1.4, 1, 1]})
    ax = axes[0]
    _draw_road(ax, case, (-4.0, 12.0))
    _draw_agents(ax, case, _safety(planner))
    for uu in ((vp.a_min, 0.0), (0.0, 0.0), (0.0, vp.delta_max)):
        st = np.asarray(planner._rollout(np.asarray(uu), 5.0))
        ax.plot(st[:, 0], st[:, 1], "-o", ms=2, lw=1, color="green")
    _draw_ego(ax, np.array([[0.0, 0.0, 0.0, 5.0]]), vp.length, vp.width, True)
    ax.set(xlim=(-4, 12), ylim=(-3, 6.5), aspect="equal", xlabel="x [m]", ylabel="y [m]",
           title="(a) configuration: ego at 5 m/s, jaywalker + safety distance")
    for ax, lam, tag in zip(axes[1:], LEVELSET_LAMBDAS, "bc", strict=True):
        f = np.asarray(candidate_raw(lv, lam)).reshape(aa.shape)
        z = np.log10(f + 1e-300)
        cs = ax.contourf(aa, dd, z, levels=24, cmap="viridis")
        ax.contour(aa, dd, z, levels=12, colors="k", linewidths=0.3)
        k = int(np.argmin(f))
        ax.plot(u[k, 0], u[k, 1], "r*", ms=12, label="minimum")
        fig.colorbar(cs, ax=ax, label="log10 f(u, λ)")
        ax.set(xlabel="acceleration a [m/s²]", ylabel="steering δ [rad]",
               title=f"({tag}) λ = {lam:g}: darker is preferred")
        ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    path = os.path.join(out_dir, "levelsets.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def trajectories(out_dir: str, case_name: str, methods: list[str],
                 duration: float | None = None,
                 planners: dict[str, Planner] | None = None) -> tuple[str, dict[str, Any]]:
    """Write ``<case>.png`` with one panel per method; returns (path, loop results).

    ``planners`` caches one Planner (one compiled solver) per method across calls."""
    import matplotlib.pyplot as plt

    case = get_case(case_name)
    planners = {} if planners is None else planners
    for m in methods:
        if m not in planners:
            planners[m] = Planner(case_planner_config(m))
    results = {m: closed_loop(planners[m], case, duration) for m in methods}
    xs = np.concatenate([r.fine_states[:, 0] for r in results.values()]
                        + [np.array([a["xy"][0] + 4.0 for a in case.agents])])
    hi = max(float(xs.max()) + 6.0, float(xs.min()) + 30.0)
    x_lim = (max(ROAD_X[0], float(xs.min()) - 6.0), min(ROAD_X[1], hi))
    fig, axes = plt.subplots(len(methods), 1, figsize=(12, 2.3 * len(methods) + 0.6),
                             squeeze=False)
    vp = case_planner_config().vehicle
    for ax, (m, r) in zip(axes[:, 0], results.items(), strict=True):
        _draw_road(ax, case, x_lim)
        _draw_agents(ax, case, 2.0)
        _draw_ego(ax, r.states, vp.length, vp.width, True)
        ax.plot(r.fine_states[:, 0], r.fine_states[:, 1], color="darkgreen", lw=1.2, zorder=5)
        ranks = ", ".join(str(k) for k in r.ranks[:12]) + (" ..." if len(r.ranks) > 12 else "")
        ax.set(xlim=x_lim, ylim=(-case.lane_width, 2.2 * case.lane_width), aspect="equal",
               ylabel="y [m]", title=f"{case.name}: {METHOD_LABEL.get(m, m)} — ranks {ranks}")
    axes[-1, 0].set_xlabel("x [m] (green: ego every 0.5 s, dark: start)")
    fig.tight_layout()
    path = os.path.join(out_dir, f"{case.name}.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path, results


def run(args: argparse.Namespace) -> int:
    import matplotlib

    matplotlib.use("Agg")
    from lexsumo.core.solvers import METHODS

    methods = [m.strip() for m in args.methods.split(",") if m.strip()]
    for m in methods:
        if m not in METHODS:
            raise ValueError(f"--methods: unknown method {m!r}; valid: {', '.join(METHODS)}")
    cases = [c.strip() for c in args.cases.split(",") if c.strip()]
    for c in cases:
        get_case(c)
    if args.duration is not None and args.duration <= 0:
        raise ValueError(f"--duration: expected seconds > 0, got {args.duration}")
    if args.grid < 3:
        raise ValueError(f"--grid: expected an integer >= 3, got {args.grid}")
    os.makedirs(args.out, exist_ok=True)
    print(levelsets(args.out, args.grid))
    planners: dict[str, Planner] = {}
    for c in cases:
        path, _ = trajectories(args.out, c, methods, args.duration, planners)
        print(path)
    return 0
