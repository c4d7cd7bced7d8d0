"""Receding-horizon rulebook planner: local-frame ``Scene`` -> ``Plan``.

The decision is the flat input sequence ``u (2T,) = [a_0, δ_0, ...]`` over
``T = horizon / dt`` steps, bounded by the vehicle's limits. Each configured rule is
evaluated on the exact bicycle rollout from ``(0, 0, 0, scene.ego_v)`` sampled every
``dt / substeps`` (excluding t = 0, which no decision can change), and the rulebook
(one level per configuration entry, in order; a list entry is one level) is minimised
by the core's solver.

Starts (``lexsumo.driving.starts.build_starts``). Start 0 is the fixed input "brake hard
straight ahead" ``(a_min, 0)`` at every step (the paper's, Section V-A); with K >= 2
starts, then one pure-pursuit start per drivable lane the ego could change into (route
lanes nearest first, then the nearest oncoming lane: without a lane start the descent
did not find the steering that holds a 250 m-radius curve at speed and the ego slowed
to 6.6 m/s; with only the nearest lane's, the ego stood still after a turn on the wheel's
``cross`` where the nearest lane was the junction's, behind it), then the previous plan
shifted by one step; ``warm_start = True`` puts the previous plan's ``u`` first.
The remaining starts are uniform random in the input box
(the paper's Rand(D), drawn by the core from ``seed``; the same every call, so a plan is
a deterministic function of the scene). Measured on the case studies
(docs/CASE_STUDIES.md): from ``u = 0`` a pedestrian ahead leaves the descent near a
saddle, while from the braking start it both finds the in-lane stop when one exists and
swerves when none does.

One jitted solver is built per Planner; scenes are data (fixed padded shapes), so the
planner never recompiles as agents come and go. The planner never returns NaN/inf:
if the solver raises or returns a non-finite decision, the Plan is the fallback
``a = a_min, δ = 0`` (brake along the lane) with ``fallback=True`` and a ``reason``.
"""

from __future__ import annotations

import importlib
import time
from dataclasses import dataclass
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

import lexsumo.driving.rules  # noqa: F401  (registers the driving rules)
from lexsumo.core.rulebook import RANK_TOL, Rule, Rulebook, get_rule, rule_parameters
from lexsumo.core.solvers import make_solver
from lexsumo.driving.dynamics import (
    VehicleParams,
    input_bounds,
    rollout_fine,
    rollout_vec,
)
from lexsumo.driving.planner_config import PlannerConfig  # its home; imported from here too
from lexsumo.driving.rules.geometry import lane_frame, split_rule, window_polylines
from lexsumo.driving.scene import Scene
from lexsumo.driving.scene_checks import check_scene
from lexsumo.driving.starts import build_starts

_EGO_KEYS = {"ego_length": "length", "ego_width": "width", "ego_mass": "mass"}
_FINITE_MAX = 1e12  # violations reported for a non-finite evaluation
MOTION_BATCH = 32  # evaluate_motions pads its batch to a multiple of this (one compile)


@dataclass
class Plan:
    """A planner decision. ``u (T, 2)`` (a m/s², δ rad); ``states (T+1, 4)`` local frame."""

    u: np.ndarray
    states: np.ndarray
    violations: dict[str, float]
    rank: int
    iterations: int
    lam: float
    plan_ms: float
    fallback: bool
    reason: str


def window_lanes(scene: Scene, radius: float, points: int) -> Scene:
    """The scene with each lane cut to arc length ``±radius`` m around its point nearest
    the ego (origin) and resampled to ``points`` points: ``lane_xy (L, points, 2)``.

    Exact for straight lanes; on curves the chord error is ``(2·radius/(points-1))²/(8R)``
    for curve radius R. Rules see the lanes only near the ego, where it can reach.
    """
    xy = np.asarray(scene.lane_xy, dtype=np.float64)  # (L, P, 2)
    seg = np.diff(xy, axis=1)  # (L, S, 2)
    seg_len = np.linalg.norm(seg, axis=-1)  # (L, S)
    cum = np.concatenate([np.zeros((xy.shape[0], 1)), np.cumsum(seg_len, axis=1)], axis=1)
    dd = np.maximum(seg_len**2, 1e-12)
    t = np.clip(np.sum(-xy[:, :-1] * seg, axis=-1) / dd, 0.0, 1.0)  # origin projections
    dist = np.linalg.norm(xy[:, :-1] + t[..., None] * seg, axis=-1)
    j = np.argmin(dist, axis=1)
    rows = np.arange(xy.shape[0])
    s0 = cum[rows, j] + t[rows, j] * seg_len[rows, j]
    lo = np.maximum(s0 - radius, 0.0)
    hi = np.minimum(s0 + radius, cum[:, -1])
    target = lo[:, None] + (hi - lo)[:, None] * np.linspace(0.0, 1.0, points)[None]  # (L, W)
    k = np.clip(np.sum(cum[:, None, :] <= target[:, :, None], axis=-1) - 1, 0, seg.shape[1] - 1)
    base = np.take_along_axis(cum, k, axis=1)
    ln = np.take_along_axis(seg_len, k, axis=1)
    frac = np.clip((target - base) / np.maximum(ln, 1e-12), 0.0, 1.0)
    a = np.take_along_axis(xy[:, :-1], k[..., None], axis=1)
    d = np.take_along_axis(seg, k[..., None], axis=1)
    return scene._replace(lane_xy=a + frac[..., None] * d)


def _import_rule_modules(mods: tuple[str, ...]) -> None:
    for m in mods:
        try:
            importlib.import_module(m)
        except ImportError as exc:
            raise ValueError(f"planner.rule_modules: cannot import {m!r}: {exc}") from exc


def _build_rule_fn(spec: dict[str, Any], vehicle: VehicleParams) -> Any:
    """The driving rule ``fn(states, times, scene)`` for ``spec`` (ego params filled in).

    The key ``scale`` (reserved by the planner, default 1) multiplies the violation: it
    changes nothing for the candidate function as λ → ∞ but does for DWS and weighted sums.
    """
    name = spec["name"]
    params = {k: v for k, v in spec.items() if k not in ("name", "scale")}
    scale = spec.get("scale", 1.0)
    if not isinstance(scale, int | float) or not np.isfinite(scale) or scale <= 0:
        raise ValueError(f"planner.rules[{name!r}].scale: expected a number > 0, got {scale!r}")
    sig = rule_parameters(name)
    for key, attr in _EGO_KEYS.items():
        if key in sig and key not in params:
            params[key] = getattr(vehicle, attr)
    fn = get_rule(name, **params).fn
    if scale == 1.0:
        return fn
    core = getattr(fn, "core", None)
    if core is not None:  # keep the parts apart (the planner calls them separately)
        return split_rule(lambda s, t, sc, fx, ln: scale * core(s, t, sc, fx, ln),
                          fn.fixed, fn.uses_lane)
    return lambda states, times, scene: scale * fn(states, times, scene)


class Planner:
    """Rulebook planner; ``plan(scene) -> Plan``, ``evaluate_motion(scene, states, dt)``."""

    def __init__(self, config: PlannerConfig | dict[str, Any] | None = None, *,
                 hoist: bool = True) -> None:
        """``hoist=False``: the reference evaluation (a scan rollout; every rule on its own,
        with its own lane projection), which the equivalence tests and ``lexsumo bench
        planner`` compare with; ``True``: the vectorised rollout and one lane projection
        shared by the lane rules (the same values up to floating-point reassociation)."""
        cfg = config if isinstance(config, PlannerConfig) else PlannerConfig.from_dict(config)
        self.config, self.hoist = cfg, bool(hoist)
        _import_rule_modules(cfg.rule_modules)
        specs = cfg.rule_specs
        names = [r["name"] for r in specs]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise ValueError(f"planner.rules: duplicate rule names {dup}")
        self._fns = [_build_rule_fn(r, cfg.vehicle) for r in specs]
        self.rule_names: tuple[str, ...] = tuple(names)
        T, n_sub = cfg.steps, cfg.substeps
        self._times = jnp.arange(1, T * n_sub + 1, dtype=jnp.float64) * (cfg.dt / n_sub)
        # one shared rollout (and lane projection) per evaluation: the core calls
        # prepare once, then each rule
        if self.hoist:
            rules = [Rule(n, self._hoisted_rule(f)) for n, f in zip(names, self._fns, strict=True)]
            prepare = self._prepare
        else:
            rules = [Rule(n, self._plain_rule(f)) for n, f in zip(names, self._fns, strict=True)]
            prepare = lambda u, scene: self._traj(u, scene)[1:]  # noqa: E731
        levels = [tuple(rules[i] for i in lev) for lev in cfg.rule_levels]
        self.rulebook = Rulebook([lev[0] if len(lev) == 1 else lev for lev in levels],
                                 prepare=prepare)
        self.solver = make_solver(self.rulebook, cfg.method, 2 * T, starts=cfg.starts,
                                  threads=cfg.n_threads,
                                  **cfg.solver_kwargs())
        self.lo, self.hi = input_bounds(T, cfg.vehicle)
        self._rollout = jax.jit(lambda u, v0: rollout_fine(
            jnp.stack([0.0, 0.0, 0.0, v0]), u, cfg.dt, cfg.vehicle, 1))
        self._eval = jax.jit(lambda st, tm, scene: jnp.stack(
            [f(st, tm, scene) for f in self._fns]))
        # evaluate_motion on a new scene: the lane window and the rules in one jitted call
        self._eval_motion = jax.jit(lambda st, tm, scene: self._eval(
            st, tm, self._local_traced(scene)))
        self._eval_motions = jax.jit(jax.vmap(lambda st, tm, scene: self._eval(
            st, tm, self._local_traced(scene))))
        self._prev_u: np.ndarray | None = None
        # (scene, its lane-windowed local scene or None): the last scene validated, by
        # identity (held, so its id is not reused); Scenes are immutable NamedTuples
        self._seen: tuple[Scene, Scene | None] | None = None

    def _traj(self, u: Any, scene: Scene) -> Any:
        s0 = jnp.stack([0.0, 0.0, 0.0, jnp.asarray(scene.ego_v, jnp.float64)])
        roll = rollout_vec if self.hoist else rollout_fine
        return roll(s0, u, self.config.dt, self.config.vehicle, self.config.substeps)

    # -- fast evaluation: rules split into scene-only and decision parts, one lane frame
    def _plain_rule(self, f: Any) -> Any:
        return lambda traj, scene: f(traj, self._times, scene)

    def _prepare(self, u: Any, scene: Scene) -> tuple[Any, Any]:
        """``(states (K, 4), lane_frame of the ego centres or None)`` for decision u."""
        traj = self._traj(u, scene)[1:]
        uses = any(getattr(f, "uses_lane", False) for f in self._fns)
        lane = lane_frame(traj[:, :2], scene.lane_xy, scene.lane_mask) if uses else None
        return traj, lane

    def _hoisted_rule(self, f: Any) -> Any:
        """Rule i on the prepared ``(states, lane)``. Its decision-independent part
        ``f.fixed(times, scene)`` depends on the solve's data only, so XLA's while-loop
        invariant code motion computes it once per solve (measured: faster than passing
        it precomputed, which costs a second jitted call per plan)."""
        core, fixed = getattr(f, "core", None), getattr(f, "fixed", None)

        def rule(z: tuple[Any, Any], scene: Scene) -> Any:
            if core is None:  # a user rule: the plain function
                return f(z[0], self._times, scene)
            fx = None if fixed is None else fixed(self._times, scene)
            return core(z[0], self._times, scene, fx, z[1] if f.uses_lane else None)

        return rule

    @staticmethod
    def _check_scene(scene: Any) -> Scene:
        if not isinstance(scene, Scene):
            raise ValueError(
                f"scene: expected a lexsumo.driving.scene.Scene, got {type(scene).__name__}")
        check_scene(scene)  # NaN/inf or absurd values: a ValueError naming the field
        return scene

    def _local(self, scene: Scene) -> Scene:
        cfg = self.config
        if cfg.lane_points == 0:
            return scene
        h, v0 = cfg.horizon, max(float(np.asarray(scene.ego_v)), 0.0)
        reach = min(v0 * h + 0.5 * cfg.vehicle.a_max * h * h, cfg.vehicle.v_max * h)
        return window_lanes(scene, reach + cfg.vehicle.length + 10.0, cfg.lane_points)

    def _local_traced(self, scene: Scene) -> Scene:
        """:meth:`_local` in jax (inside a jitted function; the same values to rounding)."""
        cfg = self.config
        if cfg.lane_points == 0:
            return scene
        h, v0 = cfg.horizon, jnp.maximum(jnp.asarray(scene.ego_v, jnp.float64), 0.0)
        reach = jnp.minimum(v0 * h + 0.5 * cfg.vehicle.a_max * h * h, cfg.vehicle.v_max * h)
        xy = jnp.asarray(scene.lane_xy, jnp.float64)
        return scene._replace(lane_xy=window_polylines(
            xy, reach + cfg.vehicle.length + 10.0, cfg.lane_points))

    def _checked_local(self, scene: Any) -> Scene:
        """The validated, lane-windowed ``scene``, reused when it is the last one seen."""
        if self._seen is not None and self._seen[0] is scene and self._seen[1] is not None:
            return self._seen[1]
        local = self._local(self._check_scene(scene))
        self._seen = (scene, local)
        return local

    def _violations_dict(self, v: np.ndarray) -> dict[str, float]:
        v = np.asarray(v, float)
        if not np.isfinite(v).all():
            v = np.nan_to_num(v, nan=_FINITE_MAX, posinf=_FINITE_MAX)
        return dict(zip(self.rule_names, v.tolist(), strict=True))

    def plan(self, scene: Scene) -> Plan:
        """Solve the rulebook on ``scene``; never NaN/inf (see the module doc)."""
        t0 = time.perf_counter()
        scene = self._checked_local(scene)
        cfg, T = self.config, self.config.steps
        # brake, follow each drivable lane, the previous plan shifted (starts.py)
        x0 = build_starts(scene, cfg, self._prev_u)
        if cfg.warm_start and self._prev_u is not None:
            x0 = np.concatenate([self._prev_u[None], x0])[: max(cfg.starts, 1)]
        reason, res = "", None
        try:
            res = self.solver(x0, self.lo, self.hi, data=scene, seed=cfg.seed)
            if not (np.isfinite(res.x).all() and np.isfinite(res.violations).all()):
                reason = "solver returned a non-finite decision or violation"
        except Exception as exc:  # noqa: BLE001 - any solver failure falls back
            reason = f"solver failed: {type(exc).__name__}: {exc}"
        if reason:
            u = np.tile([cfg.vehicle.a_min, 0.0], T)
            viol = np.asarray(self.rulebook.violations(u, scene))
            rank, iters, lam = self.rulebook.rank(np.nan_to_num(viol, nan=_FINITE_MAX)), 0, 0.0
            if res is not None:
                iters = res.iterations
        else:
            u, viol, rank, iters, lam = res.x, res.violations, res.rank, res.iterations, res.lam
        v0 = float(np.asarray(scene.ego_v))
        states = np.asarray(self._rollout(jnp.asarray(u), v0))
        if not np.isfinite(states).all():  # pragma: no cover - exact model, finite inputs
            states = np.nan_to_num(states)
        self._prev_u = np.asarray(u, float)
        ms = (time.perf_counter() - t0) * 1e3
        lam = float(lam) if np.isfinite(lam) else 0.0
        return Plan(u=np.asarray(u, float).reshape(T, 2), states=states,
                    violations=self._violations_dict(viol), rank=int(rank),
                    iterations=int(iters), lam=lam, plan_ms=ms, fallback=bool(reason),
                    reason=reason)

    def evaluate_motion(self, scene: Scene, states: Any, dt: float) -> dict[str, float]:
        """The rules on an executed local-frame motion ``states (K, 4)`` sampled every ``dt``
        s from the scene's t = 0; rows 1.. are scored (row 0 is the state planned from).

        The scene is validated once (the last scene seen, by identity, is not checked
        again); on a scene :meth:`plan` windowed the rules run on that window, else the
        lane window and the rules are one jitted call."""
        seen = self._seen is not None and self._seen[0] is scene
        if not seen:
            self._check_scene(scene)
            self._seen = (scene, None)
        local = self._seen[1] if self._seen is not None else None
        st = np.asarray(states, dtype=np.float64)
        if st.ndim != 2 or st.shape[1] != 4 or st.shape[0] < 1:
            raise ValueError(f"states: expected shape (K, 4) with K >= 1, got {st.shape}")
        if not np.isfinite(dt) or dt <= 0:
            raise ValueError(f"dt: expected a step > 0 s, got {dt}")
        times = np.arange(st.shape[0], dtype=np.float64) * dt
        if st.shape[0] > 1:
            st, times = st[1:], times[1:]
        v = self._eval_motion(st, times, scene) if local is None else self._eval(st, times, local)
        return self._violations_dict(np.asarray(v))

    def evaluate_motions(self, scenes: list[Scene], states: Any, dts: Any, *,
                         checked: bool = False) -> list[dict[str, float]]:
        """:meth:`evaluate_motion` of motions ``states (B, K, 4)`` sampled every ``dts (B,)``
        s on ``scenes`` (B of them), in one vmapped jitted call: the same values (the
        batch padded to a multiple of ``MOTION_BATCH`` with the last motion, one compile).
        ``checked``: the scenes already passed ``_check_scene``."""
        for sc in () if checked else scenes:
            if self._seen is None or self._seen[0] is not sc:
                self._check_scene(sc)
        st, dts = np.asarray(states, dtype=np.float64), np.asarray(dts, dtype=np.float64)
        n = len(scenes)
        if st.ndim != 3 or st.shape[0] != n or st.shape[1] < 1 or st.shape[2] != 4:
            raise ValueError(f"states: expected shape ({n}, K, 4) with K >= 1, got {st.shape}")
        if dts.shape != (n,) or not (np.isfinite(dts).all() and (dts > 0).all()):
            raise ValueError(f"dts: expected {n} steps > 0 s, got {dts}")
        k = st.shape[1]
        pad = -n % MOTION_BATCH
        scenes = [*scenes, *[scenes[-1]] * pad]
        st, dts = np.concatenate([st, st[-1:].repeat(pad, 0)]), np.append(dts, [dts[-1]] * pad)
        times = np.arange(k, dtype=np.float64)[None] * dts[:, None]
        if k > 1:
            st, times = st[:, 1:], times[:, 1:]
        batch = Scene(*[np.stack(f) for f in zip(*scenes, strict=True)])
        v = np.asarray(self._eval_motions(st, times, batch))
        return [self._violations_dict(r) for r in v[:n]]

    def _evaluate_motion_host(self, scene: Scene, states: Any, dt: float) -> dict[str, float]:
        """The reference :meth:`evaluate_motion` (validate, numpy lane window, jitted rules
        on every call), for the equivalence test and ``lexsumo bench planner``."""
        scene = self._local(self._check_scene(scene))
        st = np.asarray(states, dtype=np.float64)
        times = np.arange(st.shape[0], dtype=np.float64) * dt
        if st.shape[0] > 1:
            st, times = st[1:], times[1:]
        return self._violations_dict(np.asarray(self._eval(st, times, scene)))

    def evaluate(self, scene: Scene, u: Any) -> dict[str, float]:
        """The violations of decision ``u (T, 2)`` (accel m/s², steer rad) on ``scene``:
        the same evaluation :meth:`plan` minimises (rollout, sampling, lane window)."""
        scene = self._checked_local(scene)
        T = self.config.steps
        arr = np.asarray(u, dtype=np.float64)
        if arr.shape not in ((T, 2), (2 * T,)):
            raise ValueError(f"u: expected shape ({T}, 2), got {arr.shape}")
        if not np.isfinite(arr).all():
            raise ValueError("u: expected finite inputs")
        viol = self.rulebook.violations(arr.reshape(-1), scene)
        return self._violations_dict(np.asarray(viol))

    def reset(self) -> None:
        """Forget the previous plan (the warm start): call between runs."""
        self._prev_u = None

    def rank(self, violations: dict[str, float] | np.ndarray) -> int:
        """Rank of per-rule violations (dict by name or array in rulebook order)."""
        if isinstance(violations, dict):
            violations = [violations[n] for n in self.rule_names]
        return self.rulebook.rank(np.asarray(violations, float), RANK_TOL)
