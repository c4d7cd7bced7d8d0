"""Lexicographic polish: minimise level by level, holding the higher ones (generic core).

After the time-scale schedule (Algorithm 2) the rank is usually right but the
magnitudes are not: once λ is large, a plain descent step on ``Σ λ^(-i) L_i`` cannot
slide along the boundary of a satisfied higher level (it gives the higher level back
or stalls), so an unavoidable violation is larger than needed and lower levels end
just above the tolerance.

``polish(level_fn, z, lo, hi, cfg)`` works level by level, most important first; a
satisfied level (``L_j <= tol``) is skipped. A violated level j is minimised with at most
``cfg.iters`` steps, each an SQP-like step (``lexsumo.core.lexstep``: a saddle-free
Newton step on the Hessian of the Lagrangian in the null space of the satisfied higher
levels on their boundary, the violated higher levels held by a log-barrier below their
cap, plus a Gauss-Newton restoration; the projected steepest-descent direction when it
fails) with a
lexicographic backtracking test: a trial ``clip(z + s d, lo, hi)`` (else its
second-order correction) is accepted only if ``L_j`` decreases by the Armijo amount and
no higher level i exceeds its cap, fixed when level i's own pass ended at
``L_i* = L_i``: ``max(L_i*, tol / 2)`` if satisfied (``L_i* <= tol``: it stays
satisfied), ``L_i* (1 + rel)`` otherwise (the caps do not compound over passes). So a
violated level is first minimised to its (local) minimum, then held within ``rel``.

Fixed budget (at most ``N · iters`` steps; a level stops after a step that fails or
decreases it by less than ``ftol`` relative), traceable inside one jitted solve. A step
is only taken when it keeps every higher level within its cap, so the result is never
lexicographically worse than the input beyond ``rel`` on violated higher levels (and
``tol / 2`` on satisfied ones).
``polish_best`` polishes the ``cfg.n_polish`` best distinct starts of a multi-start
result and keeps the lexicographically best.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import jax
import jax.numpy as jnp
from jax import lax

from lexsumo.core.lexstep import (
    barrier,
    correction,
    gradient_direction,
    newton_direction,
    working_set,
)
from lexsumo.core.rulebook import RANK_TOL, select_best

__all__ = ["POLISH_OPTIONS", "PolishConfig", "polish", "polish_best", "polish_merge",
           "polish_needed", "polish_pick"]

#: solver options of method "lex-polish" on top of time-scale's
POLISH_OPTIONS = ("polish_iters", "polish_ls", "polish_starts", "polish_rel", "polish_when")
#: ``polish_when``: "always", or "violated": only when the best start violates a level
#: above the last (where the rank or an unavoidable violation's size is at stake)
POLISH_WHEN = ("always", "violated")


@dataclass(frozen=True)
class PolishConfig:
    """Static polish configuration (hashable). Lengths in units of z (box widths)."""

    n_levels: int = 1
    iters: int = 30  # at most this many steps per level
    max_ls: int = 10  # trials per line search of the gradient fallback
    newton_ls: int = 8  # trials per line search of the Newton step (s = 1, 1/2, ...)
    ftol: float = 1e-6  # a level stops when a step decreases it by less (relative)
    n_polish: int = 2  # best distinct starts polished
    step0: float = 0.05  # gradient fallback: first trial length
    step_max: float = 0.25  # Newton steps are capped at this length
    beta: float = 0.4
    c1: float = 1e-4
    rel: float = 1e-4  # cap of a violated higher level: L_i* (1 + rel)
    barrier: float = 1e-4  # log-barrier weight of the violated higher levels, times L_j
    tol: float = RANK_TOL
    rcond: float = 1e-6
    gmin: float = 1e-7  # a level's gradient norm below this counts as zero
    r_max: float = 0.01  # restoration steps longer than this are dropped
    dedup: float = 1e-3  # starts closer than this (max norm) count as one
    only_violated: bool = False  # polish_when = "violated"


def polish(level_fn: Callable[[Any], Any], z0: Any, lo: Any, hi: Any,
           cfg: PolishConfig) -> Any:
    """Polished ``z (n,)`` from ``z0 (n,)`` in ``[lo, hi]``; ``level_fn(z) -> (N,)``."""
    jac_fn = jax.jacfwd(level_fn)
    idx = jnp.arange(cfg.n_levels)

    def search(j: Any, z: Any, d: Any, s0: Any, lv: Any, jac: Any, cap: Any, ws: Any,
               beta: float, max_ls: int) -> tuple[Any, Any, Any, Any]:
        """Backtracking along d from length s0: (z_new, accepted, s, L_j(z_new))."""
        g = jac[j]
        allow = jnp.where(idx < j, jnp.maximum(cap, lv), jnp.inf)

        def tests(zn: Any, ln: Any) -> tuple[Any, Any]:
            dec = (ln[j] - lv[j] <= cfg.c1 * jnp.dot(g, zn - z)) & (ln[j] < lv[j])
            return dec & jnp.all(jnp.isfinite(ln)), jnp.all(ln <= allow)

        def body(c: tuple) -> tuple:
            s, _, _, _, i = c
            s = jnp.where(i > 0, s * beta, s)
            zn = jnp.clip(z + s * d, lo, hi)
            ln = level_fn(zn)
            dec, keep = tests(zn, ln)

            def soc(_: Any) -> tuple[Any, Any, Any]:  # second-order correction of the trial
                rs = correction(ws, jac_fn(zn), ln, (idx < j) & (ln > allow), cfg.gmin,
                                cfg.r_max, cfg.rcond)
                zc = jnp.clip(zn + rs[0], lo, hi)
                lc = level_fn(zc)
                dc, kc = tests(zc, lc)

                def on_sqrt(_: Any) -> tuple[Any, Any, Any]:
                    zq = jnp.clip(zn + rs[1], lo, hi)
                    lq = level_fn(zq)
                    dq, kq = tests(zq, lq)
                    return zq, dq & kq, lq[j]

                return lax.cond(dc & kc, lambda _: (zc, dc & kc, lc[j]), on_sqrt, None)

            # only a trial that decreases L_j but leaves a higher level's cap is corrected
            zc, good, lj = lax.cond(dec & ~keep, soc, lambda _: (zn, dec & keep, ln[j]), None)
            return s, zc, good, lj, i + 1

        live = jnp.any(d != 0)
        s, zn, good, lj, _ = lax.while_loop(lambda c: (~c[2]) & (c[4] < max_ls), body,
                                            (s0, z, ~live, lv[j], 0))
        good = good & live
        return jnp.where(good, zn, z), good, s, jnp.where(good, lj, lv[j])

    def step(j: Any, z: Any, s_prev: Any, cap: Any, star: Any) -> tuple[Any, Any, Any, Any]:
        """One step on level j: (z_new, trial length, L_j before, L_j after)."""
        lv, jac = level_fn(z), jac_fn(z)
        g = jac[j]
        target = jnp.where(star <= cfg.tol, 0.25 * cfg.tol, star)
        # violated higher levels: a log-barrier below their cap (the slack is a volume
        # around their minimum, where their gradient vanishes); satisfied ones: held
        violated = (idx < j) & (star > cfg.tol)
        bar = barrier(jac, lv, cap, violated, cfg.barrier * lv[j])
        ws = working_set(g + bar[1], jac, lv, target, z, lo, hi, (idx < j) & ~violated,
                         cfg.gmin, cfg.rcond)
        d = newton_direction(level_fn, ws, z, g + bar[1], jac, lv, j, bar, cfg.step_max,
                             cfg.r_max, cfg.rcond)
        res = search(j, z, d, jnp.asarray(1.0), lv, jac, cap, ws, 0.5, cfg.newton_ls)

        def fallback(_: Any) -> tuple[Any, Any, Any, Any]:
            s0 = jnp.clip(2.0 * s_prev, cfg.step0, cfg.step_max)
            d_g = gradient_direction(ws, g + bar[1])
            return search(j, z, d_g, s0, lv, jac, cap, ws, cfg.beta, cfg.max_ls)

        zn, good, s, lj = lax.cond(res[1], lambda _: (res[0], res[1], s_prev, res[3]),
                                   fallback, None)
        return (jnp.where(good, zn, z), jnp.where(good, s, jnp.maximum(s, 1e-12)), lv[j],
                jnp.where(good, lj, lv[j]))

    def level(j: Any, c: tuple) -> tuple:
        z, cap, star = c

        def go(s: tuple) -> Any:  # a violated level; stop after a failed / negligible step
            return (s[2] < cfg.iters) & ~s[3] & (s[4] > cfg.tol)

        def it(s: tuple) -> tuple:
            zn, sp, l0, l1 = step(j, s[0], s[1], cap, star)
            return zn, sp, s[2] + 1, l0 - l1 <= cfg.ftol * l0, l1

        lj = level_fn(z)[j]
        z, _, _, _, lj = lax.while_loop(go, it, (z, jnp.asarray(cfg.step0 / 2.0), 0, False, lj))
        cap = cap.at[j].set(jnp.where(lj <= cfg.tol, jnp.maximum(lj, 0.5 * cfg.tol),
                                      lj * (1.0 + cfg.rel)))
        return z, cap, star.at[j].set(lj)

    inf = jnp.full(cfg.n_levels, jnp.inf)
    return lax.fori_loop(0, cfg.n_levels, level, (jnp.clip(z0, lo, hi), inf, inf))[0]


def polish_config(n_levels: int, opts: dict[str, Any]) -> PolishConfig:
    """``PolishConfig`` from solver options ``polish_iters`` (30), ``polish_ls`` (10),
    ``polish_starts`` (2), ``polish_rel`` (1e-4)."""
    d = PolishConfig()
    kw = {"iters": opts.get("polish_iters", d.iters), "max_ls": opts.get("polish_ls", d.max_ls),
          "n_polish": opts.get("polish_starts", d.n_polish)}
    for key, v in zip(POLISH_OPTIONS, kw.values(), strict=False):
        if not isinstance(v, int) or isinstance(v, bool) or v < 1:
            raise ValueError(f"option {key}: expected an integer >= 1, got {v!r}")
    when = opts.get("polish_when", "always")
    if when not in POLISH_WHEN:
        raise ValueError(f"option polish_when: expected one of {', '.join(POLISH_WHEN)}, "
                         f"got {when!r}")
    rel = opts.get("polish_rel", d.rel)
    if isinstance(rel, bool) or not isinstance(rel, int | float) or not 0 <= rel <= 0.1:
        raise ValueError(f"option polish_rel: expected a number in [0, 0.1], got {rel!r}")
    return PolishConfig(n_levels=n_levels, tol=float(opts.get("tol", RANK_TOL)),
                        rel=float(rel), only_violated=when == "violated", **kw)


def polish_needed(lv: Any, best: Any, cfg: PolishConfig) -> Any:
    """Whether the starts with levels ``lv (K, N)`` and best row ``best`` are polished:
    always, or (``only_violated``) when the best row violates a level above the last."""
    if not cfg.only_violated:
        return jnp.asarray(True)
    return jnp.any(lv[best, :-1] > cfg.tol)


def _distinct_best(lv: Any, f: Any, z: Any, m: int, tol: float, dedup: float) -> Any:
    """Indices ``(m,)`` of the m lexicographically best rows of ``lv (K, N)``, skipping
    rows within ``dedup`` (max norm of ``z (K, n)``) of one already taken while others
    remain (a row may repeat when fewer than m are distinct)."""
    taken = jnp.zeros(lv.shape[0], bool)
    near = jnp.zeros(lv.shape[0], bool)
    out = []
    for _ in range(m):
        cand = ~taken & ~near
        cand = jnp.where(jnp.any(cand), cand, ~taken)
        cand = jnp.where(jnp.any(cand), cand, jnp.ones_like(taken))
        b = select_best(jnp.where(cand[:, None], lv, jnp.inf), jnp.where(cand, f, jnp.inf), tol)
        out.append(b)
        taken = taken.at[b].set(True)
        near = near | (jnp.max(jnp.abs(z - z[b]), axis=1) <= dedup)
    return jnp.stack(out)


def polish_best(out: dict[str, Any], level_fn: Callable[[Any], Any], off: Any, scl: Any,
                zlo: Any, zhi: Any, opts: dict[str, Any], rb: Any, data: Any) -> dict[str, Any]:
    """Polish the best distinct starts of a multi-start result (traceable).

    ``out`` holds per start ``x (K, n)``, ``lv (K, N)``, ``f (K,)``, ``lam (K,)``,
    ``violations (K, R)`` and ``best``; the solve ran in ``z = (x - off) / scl``
    (``level_fn(z) -> (N,)``, box ``[zlo, zhi]``). The ``polish_starts`` best distinct
    rows are replaced by their polish and ``best`` is selected again; f is the
    normalised candidate at each row's λ. The same as :func:`polish_pick`, then
    :func:`polish` of each picked row, then :func:`polish_merge` (the pieces the
    threaded solve runs apart).
    """
    cfg = polish_config(out["lv"].shape[1], opts)
    rows, zs = polish_pick(out, off, scl, opts)

    def run(_: Any) -> dict[str, Any]:
        zp = lax.map(lambda z: polish(level_fn, z, zlo, zhi, cfg), zs)
        return polish_merge(out, rows, zp, level_fn, off, scl, zlo, zhi, opts, rb, data)

    if not cfg.only_violated:
        return run(None)
    return lax.cond(polish_needed(out["lv"], out["best"], cfg), run, lambda _: dict(out), None)


def polish_pick(out: dict[str, Any], off: Any, scl: Any, opts: dict[str, Any]
                ) -> tuple[Any, Any]:
    """The rows ``(m,)`` :func:`polish_best` polishes and their points ``z (m, n)``."""
    cfg = polish_config(out["lv"].shape[1], opts)
    zs = (out["x"] - off) / scl
    rows = _distinct_best(out["lv"], out["f"], zs, min(cfg.n_polish, zs.shape[0]), cfg.tol,
                          cfg.dedup)
    return rows, zs[rows]


def polish_merge(out: dict[str, Any], rows: Any, zp: Any, level_fn: Callable[[Any], Any],
                 off: Any, scl: Any, zlo: Any, zhi: Any, opts: dict[str, Any], rb: Any,
                 data: Any) -> dict[str, Any]:
    """``out`` with ``rows`` replaced by their polished points ``zp (m, n)``, best again."""
    n_lv = out["lv"].shape[1]
    cfg = polish_config(n_lv, opts)
    xp = jnp.clip(off + scl * zp, off + scl * zlo, off + scl * zhi)
    lvp = jax.vmap(level_fn)(zp)
    w = jnp.exp(-jnp.arange(n_lv)[None, :] * jnp.log(out["lam"][rows])[:, None])
    new = dict(out)
    new["x"] = out["x"].at[rows].set(xp)
    new["lv"] = out["lv"].at[rows].set(lvp)
    new["f"] = out["f"].at[rows].set(jnp.sum(w * lvp, axis=1))
    new["violations"] = out["violations"].at[rows].set(jax.vmap(lambda x: rb.eval_jax(x, data))(xp))
    new["best"] = select_best(new["lv"], new["f"], cfg.tol, cfg.rel)
    return new
