"""Solvers behind one interface: ``solve`` and ``make_solver`` (generic core).

Methods (``METHODS``):
  * ``"time-scale"`` (default; paper Algorithm 2): one projected steepest-descent step
    (``k`` steps) on the normalised candidate ``Σ λ^(-i) L_i`` per λ update
    λ ← min(ρλ, λ_max); ``schedule="adaptive"`` raises λ only when progress stalls.
  * ``"central-path"`` (Algorithm 1): descend to stationarity (σ < gtol or
    ``inner_max`` steps) at each λ, then λ ← ρλ, warm-started.
  * ``"preemptive"``: N sequential scipy SLSQP solves (``lexsumo.core.preemptive``).
  * ``"weighted-sum"``: descent on ``Σ w_j L_j`` (``weights`` per level, default 1).
  * ``"dws"``: descent on ``-R(ρ)``, the DWS reward of Veer et al. (``lexsumo.core.scalarise``).
  * ``"lex-polish"``: ``"time-scale"``, then an SQP-like lexicographic polish of the best
    distinct starts (``lexsumo.core.polish``; options ``polish_iters``, ``polish_ls``,
    ``polish_starts``, ``polish_rel``).

Line search, schedules and termination conditions: see ``lexsumo.core.descent``.

Scaling (option ``scale``, default "box"): the descent runs in z = (x - lo) / (hi - lo)
for every coordinate with a finite box (z = x otherwise), a diagonal preconditioner
that makes steepest descent independent of the variables' units (e.g. m/s² vs rad);
``step0``, ``step_max`` and ``xtol`` are then in units of the box width.

Options (valid: ``OPTIONS``; defaults: ``lexsumo.core.descent.DEFAULTS``): lam0 = 1,
rho (time-scale 1.5, central-path 4), lam_max = 1e8, k = 1, k_max = 10, inner_max = 50,
max_iter (time-scale 100, central-path 2000, weighted-sum/dws 300), gtol = 1e-6, xtol = 1e-9,
step0 = 1, step_max = 1e3, step_rule = "bb", grow = 2, beta = 0.5, c1 = 1e-4, max_ls
(4 for time-scale, else 30), weights (weighted-sum), a = 2, c = 50, margin = 0.1
(dws), tol = RANK_TOL (multi-start selection), start_scale = 1, history = False;
time-scale / central-path also keep_start = False and lam0_starts = None (starts from
several initial λ; docs/SOLVERS.md). ``threads`` (a ``Solver`` argument, not an option):
the starts solved on that many threads at once (``lexsumo.core.startset``).

Multi-start: with ``starts=K`` start 0 is x0 (clipped to the bounds; a ``Solver`` also
takes ``x0 (m, n)``, m <= K: starts 0..m-1) and the remaining starts are drawn from
``seed``: uniform in [lo, hi] for coordinates with both bounds finite, else ``x0 +
start_scale · N(0, 1)`` clipped to the bounds (``start_scale`` default 1.0, units of x).
All K are solved in one jitted call (one after another); the result is the lexicographically best
start: among starts filter level by level (keep those within ``tol`` of the best value
at that level), then the lowest objective f, then the lowest start index. Deterministic
given (x0, bounds, data, seed).

A ``Solver`` is jitted once per (data structure, shapes); calling it again with new
values of x0/lo/hi/data/seed never recompiles (``solver.n_traces`` counts traces).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from lexsumo.core.descent import descend
from lexsumo.core.options import METHODS, OPTIONS, check_options, descent_config
from lexsumo.core.polish import polish_best, polish_config
from lexsumo.core.rulebook import RANK_TOL, Rulebook, rank_of_levels, select_best
from lexsumo.core.startset import StartSplit, keep_better_starts, start_points

__all__ = ["METHODS", "OPTIONS", "SolveResult", "Solver", "make_solver", "solve",
           "select_best"]


@dataclass
class SolveResult:
    """Result of a solve. Shapes: n decision size, R rules, N levels, K starts.

    ``x (n,)``, ``violations (R,)`` (rulebook order), ``rank`` (by level, RANK_TOL),
    ``f`` (objective minimised at the final λ: normalised candidate / weighted sum /
    -DWS reward), ``iterations`` (descent steps; SLSQP iterations for preemptive),
    ``lam`` (λ reached; NaN where there is none), ``wall_ms`` (host wall time of the
    call, including the transfer of results), ``converged`` (see ``lexsumo.core.descent``),
    ``history`` (None, or dict of arrays ``lam``, ``f``, ``rank`` per iteration of the
    best start), ``method``, ``best_start``, and per start ``x_all (K, n)``,
    ``violations_all (K, R)``, ``rank_all (K,)``, ``f_all (K,)``.
    """

    x: np.ndarray
    violations: np.ndarray
    rank: int
    f: float
    iterations: int
    lam: float
    wall_ms: float
    converged: bool
    history: dict[str, np.ndarray] | None
    method: str
    best_start: int
    x_all: np.ndarray
    violations_all: np.ndarray
    rank_all: np.ndarray
    f_all: np.ndarray


def _as_bounds(n: int, lo: Any, hi: Any) -> tuple[np.ndarray, np.ndarray]:
    out = []
    for name, b, fill in (("lo", lo, -np.inf), ("hi", hi, np.inf)):
        a = np.full(n, fill) if b is None else np.asarray(b, dtype=np.float64)
        if a.ndim == 0:
            a = np.full(n, float(a))
        if a.shape != (n,):
            raise ValueError(f"bounds {name}: expected shape ({n},) or a scalar, got {a.shape}")
        if np.isnan(a).any():
            raise ValueError(f"bounds {name}: contains NaN")
        out.append(a)
    bad = np.flatnonzero(out[0] > out[1])
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"bounds: lo[{i}] = {out[0][i]} > hi[{i}] = {out[1][i]}; expected lo<=hi")
    return out[0], out[1]


def _as_x0(n: int, x0: Any, max_rows: int = 1) -> np.ndarray:
    """``x0`` as ``(n,)`` or ``(m, n)`` with ``m <= max_rows``; one row ``(1, n)`` is
    ``(n,)`` (a 1-start planner passed its one start as a row, was refused, and every
    plan fell back to braking)."""
    a = np.asarray(x0, dtype=np.float64)
    if a.shape == (1, n):
        a = a[0]
    ok = a.shape == (n,) or (max_rows > 1 and a.ndim == 2 and a.shape[1] == n
                             and 1 <= a.shape[0] <= max_rows)
    if not ok:
        more = f" or (m <= {max_rows}, {n})" if max_rows > 1 else ""
        raise ValueError(f"x0: expected shape ({n},){more}, got {a.shape}")
    if not np.isfinite(a).all():
        raise ValueError("x0: expected finite values")
    return a


def _scalars_to_arrays(data: Any) -> Any:
    return jax.tree_util.tree_map(
        lambda a: np.asarray(a) if isinstance(a, int | float | bool) else a, data
    )


class Solver:
    """A compiled solver for one rulebook, method, decision size ``n_dim`` and ``starts``.

    ``solver(x0 (n,), lo (n,) | None, hi (n,) | None, data=None, seed=0) -> SolveResult``;
    ``x0`` may also be ``(m, n)`` with ``m <= starts``: m given starts, the rest random.
    Rule outputs are not value-checked per call (for speed); ``solver.check(x0, data)``
    or ``solve`` do that once.
    """

    def __init__(self, rb: Rulebook, method: str, n_dim: int, starts: int = 1, *,
                 threads: int = 1, **options: Any):
        if not isinstance(rb, Rulebook):
            raise ValueError(f"rulebook: expected a lexsumo.Rulebook, got {type(rb).__name__}")
        if not isinstance(n_dim, int | np.integer) or n_dim < 1:
            raise ValueError(f"n_dim: expected an integer >= 1, got {n_dim!r}")
        if not isinstance(starts, int | np.integer) or starts < 1:
            raise ValueError(f"starts: expected an integer >= 1, got {starts!r}")
        if isinstance(threads, bool) or not isinstance(threads, int | np.integer) or threads < 1:
            raise ValueError(f"threads: expected an integer >= 1, got {threads!r}")
        self.opts = check_options(method, dict(options))
        self.rb, self.method, self.n_dim, self.starts = rb, method, int(n_dim), int(starts)
        self.tol = float(self.opts.get("tol", RANK_TOL))
        lam0s = self.opts.get("lam0_starts")
        self.lam0s = None if lam0s is None else tuple(float(v) for v in lam0s)
        if self.lam0s is not None and self.starts % len(self.lam0s):
            raise ValueError(f"option lam0_starts: starts = {self.starts} is not a multiple "
                             f"of its {len(self.lam0s)} values")
        self.start_scale = float(self.opts.get("start_scale", 1.0))
        self.box_scale = self.opts.get("scale", "box") == "box"
        self.n_traces = 0
        if method == "preemptive":
            from lexsumo.core.preemptive import PreemptiveEngine

            self._engine = PreemptiveEngine(rb, self.opts, self.tol)
            self._fn = None
        else:
            self.cfg = descent_config(rb, method, self.opts)
            self._fn = jax.jit(self._run)
        # starts split over threads (one jitted solve of its rows each, run concurrently:
        # XLA releases the GIL); 1 = every start in the one jitted call
        self.threads = min(int(threads), self.starts) if self._fn is not None else 1
        # lex-polish with polish_when = "violated" too (on one thread): its polish is then
        # a call of its own, run (and compiled, at the first solve) only where needed
        lazy = method == "lex-polish" and polish_config(rb.n_levels, self.opts).only_violated
        self._split = StartSplit(self) if self.threads > 1 or lazy else None

    def _frame(self, lo: Any, hi: Any, data: Any) -> tuple[Any, ...]:
        """``(off, scl, zlo, zhi, level_fn)``: the descent runs in box-scaled coordinates
        z = (x - off) / scl (z in [0, 1] where the box is finite, z = x elsewhere), a
        diagonal preconditioner that makes the steepest-descent direction independent of
        each variable's units; ``level_fn(z) -> (N,)`` level values."""
        rb = self.rb
        lm = jnp.asarray(rb.level_matrix)
        fin = jnp.isfinite(lo) & jnp.isfinite(hi) & (hi > lo) & self.box_scale
        off = jnp.where(fin, lo, 0.0)
        scl = jnp.where(fin, hi - lo, 1.0)

        def level_fn(z: Any) -> Any:
            return rb.eval_jax(off + scl * z, data) @ lm

        return off, scl, (lo - off) / scl, (hi - off) / scl, level_fn

    def _points(self, x0: Any, m: Any, lo: Any, hi: Any, seed: Any) -> tuple[Any, Any]:
        """The K start rows ``(K, n)`` and their initial λ ``(K,)`` (traceable) from the
        first ``m`` rows of ``x0 (K, n)``: with ``lam0_starts`` (S values), K / S points,
        each solved from every λ0 (row r: point r mod K/S, λ0 number r div K/S)."""
        if self.lam0s is None:
            xs = start_points(x0, lo, hi, seed, self.starts, self.start_scale, m)
            return xs, jnp.full(self.starts, self.cfg.lam0)
        p = self.starts // len(self.lam0s)
        xs = start_points(x0[:p], lo, hi, seed, p, self.start_scale, jnp.minimum(m, p))
        return (jnp.tile(xs, (len(self.lam0s), 1)),
                jnp.repeat(jnp.asarray(self.lam0s, jnp.float64), p))

    def _solve_rows(self, xs: Any, lam0: Any, lo: Any, hi: Any, data: Any) -> dict[str, Any]:
        """Each start row of ``xs (k, n)`` descended from λ ``lam0 (k,)`` (traceable): per
        start x, lv, f, ..."""
        self.n_traces += 1  # runs at trace time only
        off, scl, zlo, zhi, level_fn = self._frame(lo, hi, data)
        cfg = self.cfg

        # starts one after another (lax.map), not vmapped: a vmapped while loop runs every
        # start to the slowest one and was measured 5-9x slower than K separate solves
        def one(a: tuple[Any, Any]) -> dict[str, Any]:
            return descend(cfg, level_fn, (a[0] - off) / scl, zlo, zhi, a[1])

        if xs.shape[0] == 1:
            out = jax.tree_util.tree_map(lambda a: a[None], one((xs[0], lam0[0])))
        else:
            out = jax.lax.map(one, (xs, lam0))
        out["x"] = jnp.clip(off + scl * out["x"], lo, hi)
        if self.opts.get("keep_start", False):  # xs: start_points' rows, inside the box
            out = keep_better_starts(out, xs, jax.vmap(level_fn)((xs - off) / scl), self.tol)
        out["violations"] = jax.vmap(lambda x: self.rb.eval_jax(x, data))(out["x"])
        return out

    def _finish(self, out: dict[str, Any], lo: Any, hi: Any, data: Any) -> dict[str, Any]:
        """The best start of ``out`` (lex-polish: its best starts polished first)."""
        out = dict(out)
        out["best"] = select_best(out["lv"], out["f"], self.tol)
        if self.method == "lex-polish":
            off, scl, zlo, zhi, level_fn = self._frame(lo, hi, data)
            out = polish_best(out, level_fn, off, scl, zlo, zhi, self.opts, self.rb, data)
        return out

    def _run(self, x0: Any, m: Any, lo: Any, hi: Any, data: Any, seed: Any) -> dict[str, Any]:
        xs, lam0 = self._points(x0, m, lo, hi, seed)
        return self._finish(self._solve_rows(xs, lam0, lo, hi, data), lo, hi, data)

    def check(self, x0: Any, data: Any = None) -> np.ndarray:
        """Validate every rule's output at x0 (see ``Rulebook.check``)."""
        return self.rb.check(np.atleast_2d(_as_x0(self.n_dim, x0, self.starts))[0], data)

    def __call__(
        self, x0: Any, lo: Any = None, hi: Any = None, data: Any = None, seed: int = 0
    ) -> SolveResult:
        x0 = _as_x0(self.n_dim, x0, self.starts)
        lo, hi = _as_bounds(self.n_dim, lo, hi)
        if not isinstance(seed, int | np.integer):
            raise ValueError(f"seed: expected an integer, got {seed!r}")
        data = _scalars_to_arrays(data)
        t0 = time.perf_counter()
        if self._fn is None:
            xs = np.asarray(start_points(x0, lo, hi, int(seed), self.starts, self.start_scale))
            out = self._engine.run(xs, lo, hi, data)
        else:  # the given rows padded to K: one compile whatever their number
            rows = np.atleast_2d(x0)
            xp = np.zeros((self.starts, self.n_dim))
            xp[:len(rows)] = rows
            if self._split is not None:
                out = self._split(xp, len(rows), lo, hi, data, int(seed))
            else:
                out = jax.device_get(self._fn(xp, np.int64(len(rows)), lo, hi, data,
                                              np.int64(seed)))
        wall = (time.perf_counter() - t0) * 1e3
        return self._result(out, wall)

    def _result(self, out: dict[str, Any], wall_ms: float) -> SolveResult:
        b = int(out["best"])
        viol = np.asarray(out["violations"], dtype=np.float64)
        rank_all = np.asarray(rank_of_levels(viol @ self.rb.level_matrix, self.tol), dtype=int)
        hist = None
        if "hist_lam" in out:
            n_it = int(out["iterations"][b])
            hist = {k: np.asarray(out[f"hist_{k}"][b][:n_it]) for k in ("lam", "f", "rank")}
        return SolveResult(
            x=np.asarray(out["x"][b]),
            violations=np.asarray(out["violations"][b]),
            rank=int(rank_all[b]),
            f=float(out["f"][b]),
            iterations=int(out["iterations"][b]),
            lam=float(out["lam"][b]),
            wall_ms=wall_ms,
            converged=bool(out["converged"][b]),
            history=hist,
            method=self.method,
            best_start=b,
            x_all=np.asarray(out["x"]),
            violations_all=np.asarray(out["violations"]),
            rank_all=rank_all,
            f_all=np.asarray(out["f"]),
        )


def make_solver(rb: Rulebook, method: str, n_dim: int, starts: int = 1, *, threads: int = 1,
                **options: Any) -> Solver:
    """Build (and compile on first call) a ``Solver``; options as listed in ``OPTIONS``;
    ``threads``: starts solved on that many threads at once (the same result)."""
    return Solver(rb, method, n_dim, starts, threads=threads, **options)


def _freeze(v: Any) -> Any:
    if isinstance(v, list | tuple | np.ndarray):
        return tuple(_freeze(a) for a in np.asarray(v, dtype=object).ravel())
    return v


def solve(
    rb: Rulebook,
    x0: Any,
    method: str = "time-scale",
    bounds: tuple[Any, Any] | None = None,
    starts: int = 1,
    seed: int = 0,
    data: Any = None,
    history: bool = False,
    **options: Any,
) -> SolveResult:
    """Minimise the rulebook lexicographically from ``x0 (n,)`` within ``bounds = (lo, hi)``.

    Validates the rules once at x0 (ValueError naming the rule), then runs a cached
    ``Solver`` (one per rulebook, method, n, starts, options).
    """
    if not isinstance(rb, Rulebook):
        raise ValueError(f"rulebook: expected a lexsumo.Rulebook, got {type(rb).__name__}")
    if method not in METHODS:
        raise ValueError(f"method: unknown {method!r}; expected one of {', '.join(METHODS)}")
    x0a = np.asarray(x0, dtype=np.float64)
    if x0a.ndim != 1 or x0a.size == 0:
        raise ValueError(f"x0: expected a non-empty 1-D array, got shape {x0a.shape}")
    n = x0a.shape[0]
    if bounds is None:
        lo = hi = None
    else:
        if not isinstance(bounds, tuple | list) or len(bounds) != 2:
            raise ValueError("bounds: expected a pair (lo, hi)")
        lo, hi = bounds
    lo_a, hi_a = _as_bounds(n, lo, hi)
    if history:
        options["history"] = True
    key = (method, n, int(starts), tuple(sorted((k, _freeze(v)) for k, v in options.items())))
    solver = rb._solver_cache.get(key)
    if solver is None:
        solver = make_solver(rb, method, n, starts, **options)
        rb._solver_cache[key] = solver
    rb.check(np.clip(_as_x0(n, x0a), lo_a, hi_a), _scalars_to_arrays(data))
    return solver(x0a, lo_a, hi_a, data=data, seed=seed)
