"""Preemptive lexicographic baseline: N sequential constrained solves with scipy SLSQP.

Level j = 0..N-1 in turn: minimise ``L_j(x)`` subject to the box and
``L_i(x) <= L_i* + tol_abs + tol_rel · L_i*`` for every higher level i < j, where
``L_i*`` is the value level i reached in its own solve. Values and Jacobians come
from one JAX-jitted function ``x -> (L(x) (N,), dL/dx (N, n))``. A level already at
0 is skipped; an SLSQP result that breaks a higher level's constraint (beyond
``RANK_TOL``) is discarded and the previous point kept. Starts are solved one after
another (this is the slow reference, not a jitted solve).

Defaults: ``tol_abs = 1e-8`` (below ``RANK_TOL`` so a satisfied level stays
satisfied), ``tol_rel = 1e-4``, ``maxiter = 100`` SLSQP iterations per level.
``f`` is the normalised candidate at λ = 1e8 (only used to break ties between starts);
``lam`` is NaN and there is no history.
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from scipy.optimize import minimize

from lexsumo.core.rulebook import RANK_TOL, Rulebook, select_best
from lexsumo.core.scalarise import candidate

__all__ = ["PreemptiveEngine"]


class PreemptiveEngine:
    """Sequential SLSQP solves for one rulebook; ``run(xs (K, n), lo, hi, data) -> dict``."""

    def __init__(self, rb: Rulebook, opts: dict[str, Any], tol: float = RANK_TOL) -> None:
        self.rb = rb
        self.tol = tol
        self.tol_abs = float(opts.get("tol_abs", 1e-8))
        self.tol_rel = float(opts.get("tol_rel", 1e-4))
        self.maxiter = int(opts.get("maxiter", 100))
        lm = jnp.asarray(rb.level_matrix)

        def levels(x: Any, data: Any) -> Any:
            return rb.eval_jax(x, data) @ lm

        self._vj = jax.jit(lambda x, d: (levels(x, d), jax.jacfwd(levels)(x, d)))
        self._viol = jax.jit(rb.eval_jax)

    def _one(
        self, x0: np.ndarray, lo: np.ndarray, hi: np.ndarray, bounds: list, data: Any
    ) -> tuple[np.ndarray, int, bool]:
        cache: dict[bytes, tuple[np.ndarray, np.ndarray]] = {}

        def vj(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            key = x.tobytes()
            if key not in cache:
                v, j = jax.device_get(self._vj(x, data))
                cache.clear()
                cache[key] = (np.asarray(v), np.asarray(j))
            return cache[key]

        x = np.asarray(x0, dtype=np.float64)
        best: list[float] = []
        nit, ok_all = 0, True
        for j in range(self.rb.n_levels):
            lv = vj(x)[0]
            if lv[j] <= 0.0:
                best.append(0.0)
                continue
            caps = [b + self.tol_abs + self.tol_rel * b for b in best]
            cons = [
                {
                    "type": "ineq",
                    "fun": (lambda z, i=i, c=c: c - vj(z)[0][i]),
                    "jac": (lambda z, i=i: -vj(z)[1][i]),
                }
                for i, c in enumerate(caps)
            ]
            res = minimize(
                lambda z, j=j: vj(z)[0][j],
                x,
                jac=lambda z, j=j: vj(z)[1][j],
                bounds=bounds,
                constraints=cons,
                method="SLSQP",
                options={"maxiter": self.maxiter, "ftol": 1e-12},
            )
            nit += int(res.nit)
            ok_all &= bool(res.success)
            xn = np.clip(np.asarray(res.x, dtype=np.float64), lo, hi)
            lvn = vj(xn)[0]
            keeps = all(lvn[i] <= caps[i] + self.tol for i in range(j))
            if keeps and np.all(np.isfinite(lvn)) and lvn[j] <= lv[j]:
                x = xn
            best.append(float(vj(x)[0][j]))
        return x, nit, ok_all

    def run(self, xs: np.ndarray, lo: np.ndarray, hi: np.ndarray, data: Any) -> dict[str, Any]:
        """Solve every start in ``xs (K, n)``; returns arrays stacked over starts."""
        bounds = [
            (None if not np.isfinite(a) else float(a), None if not np.isfinite(b) else float(b))
            for a, b in zip(lo, hi, strict=True)
        ]
        xo, its, oks = [], [], []
        for x0 in xs:
            x, nit, ok = self._one(x0, lo, hi, bounds, data)
            xo.append(x)
            its.append(nit)
            oks.append(ok)
        x_all = np.stack(xo)
        viol = np.asarray(jax.device_get(jax.vmap(lambda x: self._viol(x, data))(x_all)))
        lv = viol @ self.rb.level_matrix
        f = np.asarray(candidate(lv, 1e8))
        return {
            "x": x_all,
            "lv": lv,
            "f": f,
            "lam": np.full(len(xs), np.nan),
            "iterations": np.asarray(its),
            "converged": np.asarray(oks),
            "violations": viol,
            "best": select_best(lv, f, self.tol),
        }
