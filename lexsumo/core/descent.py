"""Projected steepest descent with a backtracking line search and λ schedules (one start).

``descend(cfg, level_fn, x0, lo, hi)`` runs one whole solve inside a single
``lax.while_loop`` (traceable; ``lexsumo.core.solvers`` vmaps and jits it over starts and
calls it in box-scaled coordinates, see there).

Objective. Every method minimises ``F(x) = w(λ) · T(L(x))`` where ``L(x) (N,)`` are the
level violations: the normalised candidate (``T = L``, ``w = λ^(-i)``), the weighted
sum (``T = L``, fixed ``w``) or the DWS loss (``T = -R(L)``, ``w = 1``).

Step. Direction ``u = -g/‖g‖`` (normalised steepest descent, so the step length is in
units of x whatever the scale λ^(-j) of the active level); the trial point follows the
projection arc ``x(s) = clip(x + s u, lo, hi)``. Backtracking Armijo: accept the first
``s`` with ``F(x(s)) - F(x) <= c1 · g · (x(s) - x)`` (the Armijo rule along the
projection arc, Bertsekas 1976), else ``s ← beta · s``, at most ``max_ls`` trials; if
none is accepted x stays and the next iteration starts from the shrunken s. The
decrease ``F(x(s)) - F(x)`` is evaluated level by level (``Σ w_i (T_i(x(s)) -
T_i(x))``), so it stays exact when higher levels are constant and lower-level terms
are 1e-50 of the total.

Trial length (``step_rule``): "bb" (default) starts from the Barzilai-Borwein length
``‖Δx‖² / (Δx · Δĝ) · ‖ĝ‖`` computed on the scaled gradient ĝ = λ^j g of the active
level j (falls back to "grow" when j changed or Δx · Δĝ <= 0); "grow" starts from
``min(grow · s_prev, step_max)``. The first iteration tries ``step0``.

Stationarity. ``σ = ‖P ĝ‖``, the projected (components pushing out of an active bound
zeroed) scaled gradient ĝ = λ^j g, where ``j`` is the rank of x (first level with
``L_j > RANK_TOL``, capped at N-1): the gradient of ``f/λ^(N-j)``, i.e. measured on the
level being worked on. For weighted-sum and DWS ``σ = ‖P g‖``.

λ schedules (``schedule``):
  * time-scale "geometric" (Algorithm 2): λ ← min(ρλ, λ_max) after every ``k`` steps.
  * "adaptive": λ ← min(ρλ, λ_max) only when progress at the current λ stalls, i.e. the
    step moved x by < ``xtol`` or σ < ``gtol``, or after ``k_max`` steps at the same λ.
  * central-path (Algorithm 1): λ ← min(ρλ, λ_max) when σ < ``gtol`` (stationary at this
    λ, warm-started from the previous λ's solution) or after ``inner_max`` steps.

Termination (first that holds):
  1. ``max_iter`` steps taken (``converged = False`` unless 2 or 3 held);
  2. λ = λ_max (always true for weighted-sum/DWS) and σ < ``gtol``;
  3. λ = λ_max and the step moved x by less than ``xtol`` (line search exhausted or a
     bound-stationary point), after at least ``min_iter`` steps.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import jax
import jax.numpy as jnp
from jax import lax

from lexsumo.core.rulebook import RANK_TOL
from lexsumo.core.scalarise import dws_reward

__all__ = ["DEFAULTS", "DescentConfig", "descend"]

#: the core's default options per method: the one home of the lam0 / rho / max_iter
#: defaults (``lexsumo.core.solvers`` merges them under the caller's options;
#: ``DescentConfig``'s own are time-scale's)
DEFAULTS: dict[str, dict[str, Any]] = {
    "time-scale": {"lam0": 1.0, "rho": 1.5, "max_iter": 100, "max_ls": 4,
                   "schedule": "geometric"},
    "central-path": {"lam0": 1.0, "rho": 4.0, "max_iter": 2000, "inner_max": 50},
    "weighted-sum": {"max_iter": 300},
    "dws": {"max_iter": 300},
}
_TS = DEFAULTS["time-scale"]


@dataclass(frozen=True)
class DescentConfig:
    """Static solver configuration (hashable: it is part of the jit cache key)."""

    objective: str = "candidate"  # "candidate" | "weighted-sum" | "dws"
    schedule: str = "geometric"  # "geometric" | "adaptive" | "central-path" | "none"
    n_levels: int = 1
    lam0: float = _TS["lam0"]
    rho: float = _TS["rho"]
    lam_max: float = 1e8
    k: int = 1  # steps per λ update (geometric)
    k_max: int = 10  # adaptive: at most this many steps per λ
    inner_max: int = 50  # central-path: at most this many steps per λ
    max_iter: int = _TS["max_iter"]
    min_iter: int = 1
    gtol: float = 1e-6
    xtol: float = 1e-9
    step0: float = 1.0  # initial trial step length, units of x
    step_max: float = 1e3
    step_min: float = 1e-12
    step_rule: str = "bb"  # "bb" (Barzilai-Borwein trial length) | "grow"
    grow: float = 2.0
    beta: float = 0.5
    c1: float = 1e-4
    max_ls: int = 30
    weights: tuple[float, ...] | None = None  # weighted-sum, per level
    dws_a: float = 2.0
    dws_c: float = 50.0
    dws_margin: float = 0.1
    history: bool = False


def _terms_and_weights(cfg: DescentConfig) -> tuple[Callable, Callable]:
    n = cfg.n_levels
    if cfg.objective == "candidate":
        i = jnp.arange(n, dtype=jnp.float64)
        return (lambda lv: lv), (lambda lam: jnp.exp(-i * jnp.log(lam)))
    if cfg.objective == "weighted-sum":
        w = jnp.ones(n) if cfg.weights is None else jnp.asarray(cfg.weights, dtype=jnp.float64)
        return (lambda lv: lv), (lambda lam: w)

    def neg_reward(lv: Any) -> Any:
        return -dws_reward(lv, cfg.dws_a, cfg.dws_c, cfg.dws_margin)[None]

    return neg_reward, (lambda lam: jnp.ones(1))


def descend(
    cfg: DescentConfig, level_fn: Callable[[Any], Any], x0: Any, lo: Any, hi: Any,
    lam0: Any = None,
) -> dict[str, Any]:
    """One projected-descent solve from ``x0 (n,)`` in the box ``[lo, hi]`` (traceable);
    ``lam0`` (traced scalar) the initial λ instead of ``cfg.lam0``.

    ``level_fn(x) -> (N,)`` level violations. Returns a dict with ``x (n,)``, ``lv (N,)``,
    ``f`` (objective at the final λ), ``lam``, ``iterations``, ``converged``, ``sigma``
    and, when ``cfg.history``, ``hist_lam``, ``hist_f``, ``hist_rank`` ``(max_iter,)``
    (NaN / -1 after the last iteration).
    """
    terms_of, weights_of = _terms_and_weights(cfg)
    lam_max = cfg.lam_max if cfg.objective == "candidate" else cfg.lam0
    n_lv = cfg.n_levels

    def obj(x: Any, w: Any) -> tuple[Any, tuple[Any, Any]]:
        lv = level_fn(x)
        t = terms_of(lv)
        return jnp.dot(w, t), (t, lv)

    vg = jax.value_and_grad(obj, has_aux=True)

    def line_search(x: Any, g: Any, t0: Any, w: Any, s_init: Any) -> tuple[Any, Any, Any]:
        gn = jnp.linalg.norm(g)
        u = jnp.where(gn > 0, -g / jnp.where(gn > 0, gn, 1.0), 0.0)

        def trial(s: Any) -> tuple[Any, Any]:
            xn = jnp.clip(x + s * u, lo, hi)
            dt = terms_of(level_fn(xn)) - t0
            df = jnp.dot(w, dt)
            return xn, df <= cfg.c1 * jnp.dot(g, xn - x)

        def cond(c: tuple) -> Any:
            _, _, ok, i = c
            return (~ok) & (i < cfg.max_ls)

        def body(c: tuple) -> tuple:
            s, _, _, i = c
            s = jnp.where(i > 0, s * cfg.beta, s)
            xn, ok = trial(s)
            return s, xn, ok, i + 1

        s, xn, ok, _ = lax.while_loop(cond, body, (s_init, x, jnp.array(False), 0))
        return jnp.where(ok, xn, x), s, ok

    def scaled(x: Any, g: Any, lv: Any, lam: Any) -> tuple[Any, Any, Any]:
        """(σ, scaled gradient ĝ = λ^j g, active level j)."""
        if cfg.objective != "candidate":
            j, gs = jnp.asarray(0), g
        else:
            bad = lv > RANK_TOL
            j = jnp.where(jnp.any(bad), jnp.argmax(bad), n_lv - 1)
            gs = g * jnp.exp(j * jnp.log(lam))
        at_lo = (x <= lo) & (g > 0)
        at_hi = (x >= hi) & (g < 0)
        return jnp.linalg.norm(jnp.where(at_lo | at_hi, 0.0, gs)), gs, j

    def rank_of(lv: Any) -> Any:
        bad = lv > RANK_TOL
        return jnp.where(jnp.any(bad), jnp.argmax(bad), n_lv)

    hist0 = {}
    if cfg.history:
        hist0 = {
            "hist_lam": jnp.full(cfg.max_iter, jnp.nan),
            "hist_f": jnp.full(cfg.max_iter, jnp.nan),
            "hist_rank": jnp.full(cfg.max_iter, -1, dtype=jnp.int32),
        }
    bb0 = {}
    if cfg.step_rule == "bb":
        bb0 = {"x_prev": x0 * 0.0, "g_prev": x0 * 0.0, "j_prev": jnp.asarray(-1)}
    state0 = {
        "x": jnp.clip(x0, lo, hi),
        "lam": jnp.asarray(cfg.lam0 if lam0 is None else lam0, dtype=jnp.float64),
        "step": jnp.asarray(cfg.step0 / cfg.grow, dtype=jnp.float64),
        "it": jnp.asarray(0),
        "inner": jnp.asarray(0),
        "done": jnp.asarray(False),
        "conv": jnp.asarray(False),
        "sigma": jnp.asarray(jnp.inf),
        **hist0,
        **bb0,
    }

    def body(st: dict) -> dict:
        x, lam = st["x"], st["lam"]
        w = weights_of(lam)
        (f, (t0, lv)), g = vg(x, w)
        sigma, gs, j = scaled(x, g, lv, lam)
        s_init = jnp.minimum(st["step"] * cfg.grow, cfg.step_max)
        if cfg.step_rule == "bb":  # Barzilai-Borwein length on the active level's gradient
            dx, dg = x - st["x_prev"], gs - st["g_prev"]
            sy = jnp.dot(dx, dg)
            ok = (st["j_prev"] == j) & (sy > 0) & (st["it"] > 0)
            bb = jnp.dot(dx, dx) / jnp.where(ok, sy, 1.0) * jnp.linalg.norm(gs)
            s_init = jnp.where(ok, jnp.clip(bb, cfg.step_min, cfg.step_max), s_init)
        xn, s, _ = line_search(x, g, t0, w, s_init)
        moved = jnp.linalg.norm(xn - x)
        it = st["it"] + 1
        inner = st["inner"] + 1
        if cfg.schedule == "geometric":
            upd = inner >= cfg.k
        elif cfg.schedule == "adaptive":
            upd = (moved < cfg.xtol) | (sigma < cfg.gtol) | (inner >= cfg.k_max)
        elif cfg.schedule == "central-path":
            upd = (sigma < cfg.gtol) | (inner >= cfg.inner_max)
        else:
            upd = jnp.asarray(False)
        at_max = lam >= lam_max
        conv = at_max & ((sigma < cfg.gtol) | ((moved < cfg.xtol) & (it >= cfg.min_iter)))
        new = dict(st)
        new.update(
            x=xn,
            lam=jnp.where(upd, jnp.minimum(lam * cfg.rho, lam_max), lam),
            step=s,
            it=it,
            inner=jnp.where(upd, 0, inner),
            conv=conv,
            done=conv | (it >= cfg.max_iter),
            sigma=sigma,
        )
        if cfg.step_rule == "bb":
            new.update(x_prev=x, g_prev=gs, j_prev=j)
        if cfg.history:
            i = st["it"]
            new["hist_lam"] = st["hist_lam"].at[i].set(lam)
            new["hist_f"] = st["hist_f"].at[i].set(f)
            new["hist_rank"] = st["hist_rank"].at[i].set(rank_of(lv).astype(jnp.int32))
        return new

    st = lax.while_loop(lambda s: ~s["done"], body, state0)
    w = weights_of(st["lam"])
    lv = level_fn(st["x"])
    out = {
        "x": st["x"],
        "lv": lv,
        "f": jnp.dot(w, terms_of(lv)),
        "lam": st["lam"],
        "iterations": st["it"],
        "converged": st["conv"],
        "sigma": st["sigma"],
    }
    if cfg.history:
        out.update({k: st[k] for k in ("hist_lam", "hist_f", "hist_rank")})
    return out
