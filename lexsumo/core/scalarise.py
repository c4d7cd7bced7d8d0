"""Scalarisations of a level-violation vector: the candidate function, DWS, weighted sum.

All functions take level violations ``lv (..., N)`` (most important first) and are
traceable by JAX (they also accept numpy arrays).

Candidate (paper, Definition 5): ``f(x, λ) = Σ_{i=0}^{N-1} λ^(N-i) L_i(x)``. lexsumo
always works with the normalised form ``f / λ^N = Σ_i λ^(-i) L_i`` (same minimisers
and same order for every λ > 0), with weights ``exp(-i·log λ)``: for λ = 1e8 and N = 8
the smallest weight is 1e-56, far from float64 underflow (1e-308) and nothing
overflows. A *difference* of two candidate values is computed level by level,
``Σ_i λ^(-i) (L_i(x) - L_i(y))`` (``candidate_diff``), so equal high levels cancel
exactly and the sign stays lexicographically right even when the lower-level terms
are far below the float64 resolution of the total; the solvers' line searches test
sufficient decrease in this differenced form.

DWS (Veer et al., paper appendix, Eq. DWS_reward): ``R(ρ) = Σ_{i=1}^N a^(N-i+1)
step(c ρ_i) + ρ_i / N`` with ``step`` the logistic sigmoid. Robustness from violation
(documented mapping): ``ρ_i = margin - L_i``, so a satisfied level has robustness
``margin > 0`` and ``step(c·margin) ≈ 1`` for ``c·margin ≫ 1``; a violated level has
``ρ_i < margin`` and the step term decays towards 0. Higher R is better.
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

DWS_A = 2.0  # base a: a >= 2 makes one higher step term outweigh all lower ones
DWS_C = 50.0  # sharpness c of the sigmoid step, 1/violation units
DWS_MARGIN = 0.1  # robustness of a satisfied level (violation units)

__all__ = [
    "level_weights",
    "candidate",
    "candidate_raw",
    "candidate_diff",
    "dws_robustness",
    "dws_reward",
    "weighted_sum",
]


def _xp(*arrays: Any) -> Any:
    return jnp if any(isinstance(a, jax.Array | jax.core.Tracer) for a in arrays) else np


def level_weights(lam: Any, n_levels: int) -> Any:
    """Normalised candidate weights ``λ^(-i)``, i = 0..N-1, shape ``(..., N)``; λ > 0."""
    xp = _xp(lam)
    lam = xp.asarray(lam, dtype=np.float64)
    i = xp.arange(n_levels, dtype=np.float64)
    return xp.exp(-i * xp.log(lam)[..., None])


def candidate(lv: Any, lam: Any) -> Any:
    """Normalised candidate ``f(x, λ) / λ^N = Σ_i λ^(-i) lv_i``; ``lv (..., N)`` -> ``(...)``."""
    xp = _xp(lv, lam)
    lv = xp.asarray(lv, dtype=np.float64)
    return xp.sum(level_weights(lam, lv.shape[-1]) * lv, axis=-1)


def candidate_raw(lv: Any, lam: Any) -> Any:
    """The paper's un-normalised ``Σ_i λ^(N-i) lv_i`` (may overflow; for reference/tests)."""
    xp = _xp(lv, lam)
    lv = xp.asarray(lv, dtype=np.float64)
    n = lv.shape[-1]
    p = xp.arange(n, 0, -1, dtype=np.float64)
    return xp.sum(xp.asarray(lam, dtype=np.float64)[..., None] ** p * lv, axis=-1)


def candidate_diff(lv: Any, lw: Any, lam: Any) -> Any:
    """``(f(v, λ) - f(w, λ)) / λ^N`` computed level by level (order-exact, see module doc)."""
    xp = _xp(lv, lw, lam)
    d = xp.asarray(lv, dtype=np.float64) - xp.asarray(lw, dtype=np.float64)
    return xp.sum(level_weights(lam, d.shape[-1]) * d, axis=-1)


def dws_robustness(lv: Any, margin: float = DWS_MARGIN) -> Any:
    """Robustness from level violations: ``ρ_i = margin - lv_i`` (satisfied ⇒ ρ = margin)."""
    return margin - lv


def dws_reward(lv: Any, a: float = DWS_A, c: float = DWS_C, margin: float = DWS_MARGIN) -> Any:
    """DWS reward ``R = Σ_{i=1}^N a^(N-i+1) sigmoid(c ρ_i) + ρ_i / N`` (higher is better).

    ``lv (..., N)`` level violations, most important first -> ``(...)``.
    """
    xp = _xp(lv)
    lv = xp.asarray(lv, dtype=np.float64)
    n = lv.shape[-1]
    rho = dws_robustness(lv, margin)
    w = xp.asarray(float(a)) ** xp.arange(n, 0, -1, dtype=np.float64)  # a^(N-i+1), i = 1..N
    step = 0.5 * (1.0 + xp.tanh(0.5 * c * rho))  # logistic sigmoid, overflow-free
    return xp.sum(w * step + rho / n, axis=-1)


def weighted_sum(v: Any, weights: Any = None) -> Any:
    """``Σ_i w_i v_i`` over the last axis; ``weights`` default all ones."""
    xp = _xp(v, weights)
    v = xp.asarray(v, dtype=np.float64)
    if weights is None:
        return xp.sum(v, axis=-1)
    return xp.sum(xp.asarray(weights, dtype=np.float64) * v, axis=-1)
