"""Search directions of the lexicographic polish for one level (generic core, traceable).

Level j is minimised subject to the active higher levels i < j (``L_i > 0`` with a
non-zero gradient), held near their value, and the box. Two directions ``(n,)``:

  * ``newton_direction``: an equality-constrained SQP step on the working set W (active
    levels whose least-squares multiplier is >= 0, plus the coordinates at a bound the
    gradient pushes out). With ``A`` the normalised rows of W and ``Z`` an orthonormal
    basis of its null space (SVD), the step is ``d = d_r + Z p`` with the range-space
    restoration ``d_r = -A_raw⁺ (L_W - target)`` (Gauss-Newton on the held levels) and
    ``p = -|Z'HZ|⁻¹ Z'(g + H d_r)``, H the Hessian of the Lagrangian
    ``L_j + Σ_W μ_i L_i`` (so a curved boundary is followed to second order) made
    positive definite by taking absolute eigenvalues (saddle-free), floored; its length
    is capped at ``step_max`` box widths.
  * ``gradient_direction``: the unit projected steepest-descent direction ``-Z Z' g``
    (the fallback when the Newton step finds no acceptable point).

``correction(...)`` is the second-order correction of a trial point: the same
Gauss-Newton restoration evaluated at the trial (its levels and Jacobian), also for a
level the trial pushed over its cap (a satisfied boundary met on the way).
Lengths are in units of z (box widths); ``L (N,)``, ``J (N, n)``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp

__all__ = ["WorkingSet", "correction", "gradient_direction", "newton_direction", "working_set"]


class WorkingSet(NamedTuple):
    """Level j's working set at z: ``act (N,)`` held levels, ``free (n,)`` coordinates
    not fixed at a bound, ``basis (n, n)`` null-space columns (zero columns elsewhere),
    ``mu (N,)`` multipliers of the raw levels (0 off the working set), ``target (N,)``."""

    act: Any
    free: Any
    basis: Any
    mu: Any
    target: Any


def working_set(g: Any, jac: Any, lv: Any, target: Any, z: Any, lo: Any, hi: Any,
                held: Any, gmin: float, rcond: float) -> WorkingSet:
    """The working set of a level with gradient ``g (n,)`` (module doc): among the levels
    ``held (N,)``; ``target (N,)`` the values they are restored to."""
    free = ~(((z <= lo) & (g > 0)) | ((z >= hi) & (g < 0)))
    a = jnp.where(free[None, :], jac, 0.0)
    nrm = jnp.linalg.norm(a, axis=1)
    act = held & (lv > 0) & (nrm > gmin)
    gf = jnp.where(free, g, 0.0)

    def normed(mask: Any) -> Any:
        return jnp.where(mask[:, None], a / jnp.where(nrm > 0, nrm, 1.0)[:, None], 0.0)

    # least-squares multipliers g + A'μ = 0 of the normalised rows; a row with μ < 0 is
    # not binding (descending L_j decreases it too) and leaves the working set
    mu_n = -jnp.linalg.pinv(normed(act).T, rtol=rcond) @ gf
    act = act & (mu_n >= 0)
    rows = jnp.concatenate([normed(act), jnp.diag(jnp.where(free, 0.0, 1.0))], axis=0)
    _, s, vt = jnp.linalg.svd(rows, full_matrices=False)  # s (n,), vt (n, n)
    null = s <= rcond * jnp.maximum(jnp.max(s), 1.0)
    basis = vt.T * null[None, :]
    mu = jnp.where(act, jnp.maximum(mu_n, 0.0) / jnp.where(nrm > 0, nrm, 1.0), 0.0)
    return WorkingSet(act, free, basis, mu, target)


def _restoration(rows: Any, free: Any, target: Any, jac: Any, lv: Any, r_max: float,
                 rcond: float) -> Any:
    """``-J_rows⁺ (L_rows - target)`` (n,) on the free coordinates, dropped (0) if
    longer than ``r_max``."""
    e = jnp.where(rows, jnp.maximum(lv - target, 0.0), 0.0)
    a_raw = jnp.where(rows[:, None] & free[None, :], jac, 0.0)
    r = -jnp.linalg.pinv(a_raw, rtol=rcond) @ e
    return jnp.where(jnp.linalg.norm(r) <= r_max, r, 0.0)


def correction(ws: WorkingSet, jac_trial: Any, lv_trial: Any, over: Any, gmin: float,
               r_max: float, rcond: float) -> tuple[Any, Any]:
    """Second-order corrections ``(n,), (n,)`` of a trial point (levels ``lv_trial (N,)``,
    Jacobian ``jac_trial (N, n)`` there): Gauss-Newton restorations of the held levels and
    of those over their cap at the trial (``over (N,)``), on ``L`` (exact for a level
    linear near its boundary) and on ``√L`` (exact for a squared hinge, whose restoration
    on ``L`` only halves the distance)."""
    nrm = jnp.linalg.norm(jnp.where(ws.free[None, :], jac_trial, 0.0), axis=1)
    rows = (ws.act | over) & (nrm > gmin)
    lin = _restoration(rows, ws.free, ws.target, jac_trial, lv_trial, r_max, rcond)
    rt = jnp.sqrt(jnp.maximum(lv_trial, 1e-300))
    jac_rt = jac_trial / (2.0 * rt[:, None])
    sq = _restoration(rows, ws.free, jnp.sqrt(ws.target), jac_rt, rt, r_max, rcond)
    return lin, sq


def gradient_direction(ws: WorkingSet, g: Any) -> Any:
    """Unit projected steepest-descent direction ``(n,)`` (0 if the projection is 0)."""
    p = -ws.basis @ (ws.basis.T @ jnp.where(ws.free, g, 0.0))
    pn = jnp.linalg.norm(p)
    return jnp.where(pn > 1e-14, p / jnp.where(pn > 1e-14, pn, 1.0), 0.0)


def barrier(jac: Any, lv: Any, cap: Any, mask: Any, t: Any) -> tuple[Any, Any, Any]:
    """Log-barrier ``-t Σ log(cap_i - L_i)`` over the levels ``mask (N,)`` below their cap:
    (weights ``t / s_i (N,)``, its gradient ``(n,)``, its Gauss-Newton part of the
    Hessian ``Σ t g_i g_i' / s_i² (n, n)``), ``s_i = cap_i - L_i``."""
    s = cap - lv
    on = mask & (s > 0) & jnp.isfinite(cap)
    w = jnp.where(on, t / jnp.where(on, s, 1.0), 0.0)
    outer = jac.T @ ((w * w / jnp.maximum(t, 1e-300))[:, None] * jac)
    return w, w @ jac, outer


def newton_direction(level_fn: Callable[[Any], Any], ws: WorkingSet, z: Any, g: Any,
                     jac: Any, lv: Any, j: Any, bar: tuple[Any, Any, Any], step_max: float,
                     r_max: float, rcond: float) -> Any:
    """Saddle-free SQP step ``(n,)`` of level j on the working set (module doc); ``g`` is
    the gradient of ``L_j`` plus the barrier ``bar`` (``barrier``) of the violated held
    levels, whose Hessian is added."""
    n_lv = lv.shape[0]
    w = jnp.where(jnp.arange(n_lv) == j, 1.0, ws.mu) + bar[0]
    hess = jax.hessian(lambda x: jnp.dot(w, level_fn(x)))(z) + bar[2]  # of the Lagrangian
    hess = jnp.where(jnp.isfinite(hess), hess, 0.0)
    d_r = _restoration(ws.act, ws.free, ws.target, jac, lv, r_max, rcond)
    zb = ws.basis
    null = jnp.any(zb != 0, axis=0)
    hr = zb.T @ hess @ zb + jnp.diag(jnp.where(null, 0.0, 1.0))
    ev, q = jnp.linalg.eigh(0.5 * (hr + hr.T))
    ev = jnp.abs(ev)
    ev = jnp.maximum(ev, 1e-8 * jnp.maximum(jnp.max(ev), 1e-12))
    gr = zb.T @ jnp.where(ws.free, g + hess @ d_r, 0.0)
    p = zb @ (-(q @ ((q.T @ gr) / ev)))
    d = d_r + p
    dn = jnp.linalg.norm(d)
    d = jnp.where(dn > step_max, d * (step_max / jnp.where(dn > 0, dn, 1.0)), d)
    ok = jnp.all(jnp.isfinite(d)) & (jnp.dot(g, p) < 0)
    return jnp.where(ok, d, 0.0)
