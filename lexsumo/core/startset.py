"""The starts of a multi-start solve: their points, and their split over threads.

``start_points`` draws the K start rows (given rows first, the rest from the seed).
``StartSplit`` solves them on ``solver.threads`` threads at once: the rows are cut into
contiguous chunks (sizes differ by at most one), each chunk is one jitted call of the
solver's ``_solve_rows`` on its own thread (XLA releases the GIL while it runs), and the
best start is chosen over all rows as in the one-call solve (``_finish``: the selection on
the host, numpy ``select_best``; lex-polish: its picked rows polished one per thread too,
then merged and selected in jitted calls). Each start's descent is the same computation
either way, so the result is the same; measured on 2 cores, 8 starts of the 16-agent
planner: 21.6 ms in one call, 13.4 ms as 2 x 4 (``lexsumo bench planner``, docs/SOLVERS.md).
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from lexsumo.core.polish import polish, polish_config, polish_merge, polish_needed, polish_pick
from lexsumo.core.rulebook import select_best

__all__ = ["StartSplit", "keep_better_starts", "start_points"]


def start_points(x0: Any, lo: Any, hi: Any, seed: Any, k: int, scale: float,
                 m: Any = None) -> Any:
    """Starts ``(K, n)``: the first rows = clip(x0) (``x0 (n,)`` or ``(r, n)``); the others
    uniform in finite boxes, else noisy x0[0] (the same draws as for ``x0 (n,)``: row
    i >= 1 is draw i - 1 whatever the number of given rows).

    ``m`` (traced int, optional): only the first ``m`` rows of ``x0 (K, n)`` are given,
    the others padding; the same starts as ``x0[:m]`` without recompiling for each m."""
    x0 = jnp.atleast_2d(x0)
    r, n = x0.shape
    m = r if m is None else m
    if r < k:  # padding rows: never selected below
        x0 = jnp.concatenate([x0, jnp.zeros((k - r, n))], axis=0)
    x0c = jnp.clip(x0, lo, hi)
    key = jax.random.PRNGKey(seed)
    ku, kn = jax.random.split(key)
    fin = jnp.isfinite(lo) & jnp.isfinite(hi)
    u = jax.random.uniform(ku, (k - 1, n), dtype=jnp.float64)
    box = jnp.where(fin, lo, 0.0) + u * jnp.where(fin, hi - lo, 0.0)
    noise = jax.random.normal(kn, (k - 1, n), dtype=jnp.float64)
    noisy = jnp.clip(x0[0] + scale * noise, lo, hi)
    draws = jnp.where(fin, box, noisy)  # (K - 1, n): row i >= 1 of the starts is draw i - 1
    rows = jnp.concatenate([x0c[:1], draws], axis=0)  # (K, n)
    return jnp.where((jnp.arange(k) < m)[:, None], x0c, rows)


def keep_better_starts(out: dict[str, Any], xs: Any, lv0: Any, tol: float) -> dict[str, Any]:
    """Option ``keep_start`` (traceable): each start's result is its descent's end point,
    or the start itself ``xs (k, n)`` (levels ``lv0 (k, N)``) where that is
    lexicographically better (``select_best`` of the pair, f at the row's final λ): a
    continuation from a good start need not end worse than it began (at λ0 = 1 the lower
    levels pull the descent off a braking start that every higher level accepts)."""
    n_lv = lv0.shape[1]
    w = jnp.exp(-jnp.arange(n_lv)[None, :] * jnp.log(out["lam"])[:, None])
    f0 = jnp.sum(w * lv0, axis=1)
    pick = jax.vmap(lambda a, b, fa, fb: select_best(jnp.stack([a, b]), jnp.stack([fa, fb]),
                                                     tol))(out["lv"], lv0, out["f"], f0)
    take = pick == 1
    new = dict(out)
    new["x"] = jnp.where(take[:, None], xs, out["x"])
    new["lv"] = jnp.where(take[:, None], lv0, out["lv"])
    new["f"] = jnp.where(take, f0, out["f"])
    return new


_POOLS: dict[int, ThreadPoolExecutor] = {}  # threads -> the pool all solvers share


def _pool(threads: int) -> ThreadPoolExecutor:
    pool = _POOLS.get(threads)
    if pool is None:
        pool = _POOLS[threads] = ThreadPoolExecutor(threads, thread_name_prefix="lexsumo-starts")
    return pool


class StartSplit:
    """``split(x0, m, lo, hi, data, seed) -> out`` (host arrays, as the one-call solve's)
    for a descent ``Solver`` with ``threads > 1``, or lex-polish with ``polish_when =
    "violated"`` (its polish a call of its own, run only where needed)."""

    def __init__(self, solver: Any) -> None:
        self.solver = solver
        self._points = jax.jit(solver._points)
        self._rows = jax.jit(solver._solve_rows)
        if solver.method == "lex-polish":  # the polished rows on the threads too
            self._pick = jax.jit(self._pick_rows)
            self._polish = jax.jit(self._polish_row)
            self._merge = jax.jit(self._merge_rows)
            self._cfg = polish_config(solver.rb.n_levels, solver.opts)
            self._select = jax.jit(self._select_best)
            self._warm = False

    def _pick_rows(self, out: dict[str, Any], lo: Any, hi: Any, data: Any) -> Any:
        off, scl, *_ = self.solver._frame(lo, hi, data)
        return polish_pick(out, off, scl, self.solver.opts)

    def _select_best(self, out: dict[str, Any]) -> tuple[Any, Any]:
        s = self.solver
        best = select_best(out["lv"], out["f"], s.tol)
        return best, polish_needed(out["lv"], best, self._cfg)

    def _polish_row(self, z: Any, lo: Any, hi: Any, data: Any) -> Any:
        s = self.solver
        _, _, zlo, zhi, level_fn = s._frame(lo, hi, data)
        return polish(level_fn, z, zlo, zhi, self._cfg)

    def _merge_rows(self, out: dict[str, Any], rows: Any, zp: Any, lo: Any, hi: Any,
                    data: Any) -> dict[str, Any]:
        s = self.solver
        off, scl, zlo, zhi, level_fn = s._frame(lo, hi, data)
        return polish_merge(out, rows, zp, level_fn, off, scl, zlo, zhi, s.opts, s.rb, data)

    def __call__(self, x0: Any, m: int, lo: Any, hi: Any, data: Any, seed: int
                 ) -> dict[str, Any]:
        s = self.solver
        xs, lam0 = (np.asarray(a) for a in self._points(x0, np.int64(m), lo, hi,
                                                         np.int64(seed)))
        chunks = zip(np.array_split(xs, s.threads), np.array_split(lam0, s.threads),
                     strict=True)
        futs = [_pool(s.threads).submit(
            lambda c: jax.device_get(self._rows(c[0], c[1], lo, hi, data)), c) for c in chunks]
        parts = [f.result() for f in futs]
        out = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
        if s.method != "lex-polish":  # the one-call solve's _finish, on the host
            return {**out, "best": select_best(out["lv"], out["f"], s.tol)}
        plain, need = None, True
        if self._cfg.only_violated:  # the unpolished result, kept where no polish is needed
            best, need = self._select(out)
            plain = {**out, "best": np.asarray(best)}
            if not bool(need) and self._warm:
                return plain
        rows, zs = self._pick(out, lo, hi, data)
        futs = [_pool(s.threads).submit(lambda z: self._polish(z, lo, hi, data), z)
                for z in np.asarray(zs)]
        zp = np.stack([np.asarray(f.result()) for f in futs])
        polished = jax.device_get(self._merge(out, rows, zp, lo, hi, data))
        self._warm = True  # the first solve polishes (compiles) even where not needed
        return polished if bool(need) else plain
