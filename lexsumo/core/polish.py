"""Lexicographic polish: slide along the boundary of satisfied higher levels (generic core).

After the time-scale schedule (Algorithm 2) the rank is usually right but the
magnitudes are not: once λ is large, a plain descent step on ``Σ λ^(-i) L_i`` cannot
slide along the boundary of a satisfied higher level (it gives the higher level back
or stalls), so an unavoidable violation is larger than needed and lower levels end
just above the tolerance.

``polish(level_fn, z, lo, hi, cfg)`` works level by level, most important first. For
level j it takes ``cfg.iters`` steps on ``L_j`` alone:

  * direction: ``-P ∇L_j``, where P projects onto the free coordinates (a coordinate
    at a bound whose gradient pushes out is fixed) and onto the null space of the
    gradients of the active higher levels i < j (those with ``L_i > 0``: at their
    minimum or just on a satisfied boundary), via ``pinv`` of the (normalised) rows,
    plus a Gauss-Newton restoration that pulls the active levels back to ``L_i0`` (tol/4
    if satisfied): a curved boundary is left at second order along its tangent;
  * lexicographic backtracking: the trial ``clip(z + s d, lo, hi)`` is accepted only if
    ``L_j`` decreases by the Armijo amount and no higher level gets worse beyond its
    allowance: ``max(L_i, tol / 2)`` for a satisfied level (``L_i <= tol``: it stays
    satisfied), ``max(L_i, L_i0 (1 + rel))`` otherwise, ``L_i0`` its value when the pass
    over level j started (so the growth does not compound); ``s ← beta s``, at most
    ``max_ls`` trials;
    the next trial length doubles the last accepted one, within ``[step0, step_max]``.

Fixed budget (at most ``N · iters`` steps; a level stops after 3 failed steps in a row),
traceable inside one jitted solve.
A step is only taken when it is lexicographically no worse, so the result is never
lexicographically worse than the input (up to ``rel`` on violated higher levels).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import jax
import jax.numpy as jnp
from jax import lax

from lexsumo.core.rulebook import RANK_TOL

__all__ = ["POLISH_OPTIONS", "PolishConfig", "polish", "polish_best"]

#: solver options of method "lex-polish" on top of time-scale's (steps per level, trials)
POLISH_OPTIONS = ("polish_iters", "polish_ls")


@dataclass(frozen=True)
class PolishConfig:
    """Static polish configuration (hashable). Lengths in units of z (box widths)."""

    n_levels: int = 1
    iters: int = 20  # at most this many steps per level
    max_ls: int = 16
    step0: float = 0.05
    step_max: float = 0.5
    beta: float = 0.3
    c1: float = 1e-4
    rel: float = 1e-6  # allowed relative growth of a violated higher level per level pass
    tol: float = RANK_TOL
    rcond: float = 1e-6
    gmin: float = 1e-7  # a level's gradient norm below this counts as zero
    r_max: float = 0.01  # restoration steps longer than this are dropped


def _direction(g: Any, jac: Any, lv: Any, lv0: Any, z: Any, lo: Any, hi: Any, j: Any,
               cfg: PolishConfig) -> Any:
    """Projected steepest-descent direction ``(n,)`` for level j (zero if none) and the
    restoration step ``(n,)`` for the active higher levels (``lv0 (N,)``: their targets)."""
    free = ~(((z <= lo) & (g > 0)) | ((z >= hi) & (g < 0)))
    a = jnp.where(free[None, :], jac, 0.0)  # (N, n)
    nrm = jnp.linalg.norm(a, axis=1, keepdims=True)
    # active: higher levels > 0 whose gradient is not numerically zero (an interior
    # minimum of a violated level is left to the acceptance test, not projected out)
    act = (jnp.arange(cfg.n_levels) < j) & (lv > 0) & (nrm[:, 0] > cfg.gmin)
    a = jnp.where(act[:, None], a, 0.0)
    a = a / jnp.where(nrm > 0, nrm, 1.0)
    gf = jnp.where(free, g, 0.0)
    p = gf - jnp.linalg.pinv(a, rtol=cfg.rcond) @ (a @ gf)
    pn = jnp.linalg.norm(p)
    d = jnp.where(pn > 0, -p / jnp.where(pn > 0, pn, 1.0), 0.0)
    # restoration: a Gauss-Newton step bringing the active levels back to their value at
    # the start of this level's pass (satisfied ones: to tol / 4)
    target = jnp.where(lv0 <= cfg.tol, 0.25 * cfg.tol, lv0)
    e = jnp.where(act, jnp.maximum(lv - target, 0.0), 0.0)
    a_raw = jnp.where(act[:, None] & free[None, :], jac, 0.0)
    r = -jnp.linalg.pinv(a_raw, rtol=cfg.rcond) @ e
    return d, jnp.where(jnp.linalg.norm(r) <= cfg.r_max, r, 0.0)  # only small corrections


def polish(level_fn: Callable[[Any], Any], z0: Any, lo: Any, hi: Any,
           cfg: PolishConfig) -> Any:
    """Polished ``z (n,)`` from ``z0 (n,)`` in ``[lo, hi]``; ``level_fn(z) -> (N,)``."""
    jac_fn = jax.jacfwd(level_fn)
    idx = jnp.arange(cfg.n_levels)

    def step(j: Any, z: Any, s_prev: Any, lv0: Any) -> tuple[Any, Any]:
        lv, jac = level_fn(z), jac_fn(z)
        g = jac[j]
        d, r = _direction(g, jac, lv, lv0, z, lo, hi, j, cfg)
        higher = idx < j
        allow = jnp.where(lv0 <= cfg.tol, jnp.maximum(lv, 0.5 * cfg.tol),
                          jnp.maximum(lv, lv0 * (1.0 + cfg.rel)))

        def ok_at(s: Any) -> tuple[Any, Any]:
            zn = jnp.clip(z + s * d + r, lo, hi)
            ln = level_fn(zn)
            dec = ln[j] - lv[j] <= cfg.c1 * jnp.dot(g, zn - z)
            keep = jnp.all(jnp.where(higher, ln <= allow, True))
            return zn, dec & keep & (ln[j] < lv[j]) & jnp.all(jnp.isfinite(ln))

        def cond(c: tuple) -> Any:
            return (~c[2]) & (c[3] < cfg.max_ls)

        def body(c: tuple) -> tuple:
            s, _, _, i = c
            s = jnp.where(i > 0, s * cfg.beta, s)
            zn, ok = ok_at(s)
            return s, zn, ok, i + 1

        s0 = jnp.clip(2.0 * s_prev, cfg.step0, cfg.step_max)
        live = (lv[j] > 0) & jnp.any(d != 0)
        s, zn, ok, _ = lax.while_loop(cond, body, (s0, z, ~live, 0))
        ok = ok & live
        return jnp.where(ok, zn, z), jnp.where(ok, s, jnp.maximum(s, 1e-12))

    def level(j: Any, z: Any) -> Any:
        def go(c: tuple) -> Any:  # stop after 3 failed steps in a row
            return (c[2] < cfg.iters) & (c[3] < 3)

        def it(c: tuple) -> tuple:
            zn, s = step(j, c[0], c[1], lv0)
            moved = jnp.any(zn != c[0])
            return zn, s, c[2] + 1, jnp.where(moved, 0, c[3] + 1)

        lv0 = level_fn(z)
        c0 = (z, jnp.asarray(cfg.step0 / 2.0), 0, 0)
        return lax.while_loop(go, it, c0)[0]

    return lax.fori_loop(0, cfg.n_levels, level, jnp.clip(z0, lo, hi))


def polish_config(n_levels: int, opts: dict[str, Any]) -> PolishConfig:
    """``PolishConfig`` from solver options ``polish_iters`` (20), ``polish_ls`` (16)."""
    kw = {"iters": opts.get("polish_iters", 20), "max_ls": opts.get("polish_ls", 16)}
    for key, v in zip(POLISH_OPTIONS, kw.values(), strict=True):
        if not isinstance(v, int) or isinstance(v, bool) or v < 1:
            raise ValueError(f"option {key}: expected an integer >= 1, got {v!r}")
    return PolishConfig(n_levels=n_levels, tol=float(opts.get("tol", RANK_TOL)), **kw)


def polish_best(out: dict[str, Any], level_fn: Callable[[Any], Any], off: Any, scl: Any,
                zlo: Any, zhi: Any, opts: dict[str, Any], rb: Any, data: Any) -> dict[str, Any]:
    """Polish the best start of a multi-start result (traceable).

    ``out`` holds per start ``x (K, n)``, ``lv (K, N)``, ``f (K,)``, ``lam (K,)``,
    ``violations (K, R)`` and ``best``; the solve ran in ``z = (x - off) / scl``
    (``level_fn(z) -> (N,)``, box ``[zlo, zhi]``). Row ``best`` is replaced by its polish
    (never lexicographically worse, so it stays the best); f is the normalised candidate.
    """
    b = out["best"]
    n_lv = out["lv"].shape[1]
    z = polish(level_fn, (out["x"][b] - off) / scl, zlo, zhi, polish_config(n_lv, opts))
    x = jnp.clip(off + scl * z, off + scl * zlo, off + scl * zhi)
    lv = level_fn(z)
    w = jnp.exp(-jnp.arange(n_lv) * jnp.log(out["lam"][b]))
    new = dict(out)
    new["x"] = out["x"].at[b].set(x)
    new["lv"] = out["lv"].at[b].set(lv)
    new["f"] = out["f"].at[b].set(jnp.dot(w, lv))
    new["violations"] = out["violations"].at[b].set(rb.eval_jax(x, data))
    return new
