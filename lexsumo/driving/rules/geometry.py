"""Traceable geometry for the driving rules: footprints, discs, distances to lane polylines.

All functions are pure ``jax.numpy``; shapes in the docstrings (K time samples,
L lanes of P points, A agents, n discs). Units m, rad.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import jax
import jax.numpy as jnp

BIG = 1e3  # m, distance used for padded (invalid) lanes


def split_rule(core: Callable[..., Any], fixed: Callable[..., Any] | None = None,
               uses_lane: bool = False) -> Callable[..., Any]:
    """A rule ``fn(states (K, 4), times (K,), scene)`` made of two parts the planner can
    call apart: ``fixed(times, scene)`` (the decision-independent terms, computed once
    per scene) and ``core(states, times, scene, fixed, lane)`` with ``lane`` the ego's
    :func:`lane_frame` (shared by every lane rule; None unless ``uses_lane``).

    ``fn`` is exactly their composition; ``fn.core``, ``fn.fixed``, ``fn.uses_lane``
    expose the parts.
    """

    def fn(states: Any, times: Any, scene: Any) -> Any:
        lane = lane_frame(states[:, :2], scene.lane_xy, scene.lane_mask) if uses_lane else None
        return core(states, times, scene, None if fixed is None else fixed(times, scene), lane)

    fn.core, fn.fixed, fn.uses_lane = core, fixed, uses_lane  # type: ignore[attr-defined]
    return fn


def safe_norm(v: Any, axis: int = -1, eps: float = 1e-12) -> Any:
    """Euclidean norm with a finite gradient at 0 (``sqrt(|v|² + eps)``)."""
    if axis in (-1, v.ndim - 1) and v.shape[-1] == 2:  # 2-D: elementwise, no reduction op
        return jnp.sqrt(v[..., 0] * v[..., 0] + v[..., 1] * v[..., 1] + eps)
    return jnp.sqrt(jnp.sum(v * v, axis=axis) + eps)


def dot2(a: Any, b: Any) -> Any:
    """``Σ a·b`` over a last axis of size 2, elementwise (``a0 b0 + a1 b1``): no reduce op,
    which XLA's CPU backend hands to a slow library kernel above a size threshold."""
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1]


def disc_layout(length: Any, width: Any, n: int) -> tuple[Any, Any]:
    """Cover a ``length × width`` rectangle with ``n`` equal discs along its length.

    Returns (offsets ``(..., n)`` m along the heading from the centre, radius ``(...)`` m).
    """
    length = jnp.asarray(length)
    width = jnp.asarray(width)
    i = jnp.arange(n, dtype=jnp.float64)
    seg = length[..., None] / n
    offsets = -0.5 * length[..., None] + (i + 0.5) * seg
    radius = jnp.sqrt((0.5 * length / n) ** 2 + (0.5 * width) ** 2)
    return offsets, radius


def disc_centres(xy: Any, heading: Any, offsets: Any) -> Any:
    """Disc centres ``(..., n, 2)`` from centres ``xy (..., 2)``, heading ``(...)``, offsets."""
    d = jnp.stack([jnp.cos(heading), jnp.sin(heading)], axis=-1)  # (..., 2)
    return xy[..., None, :] + offsets[..., :, None] * d[..., None, :]


def corners(states: Any, length: float, width: float) -> Any:
    """Footprint corners ``(K, 4, 2)`` of the ego rectangle at ``states (K, 4)``."""
    c, s = jnp.cos(states[:, 2]), jnp.sin(states[:, 2])
    fwd = jnp.stack([c, s], axis=-1)[:, None, :]
    left = jnp.stack([-s, c], axis=-1)[:, None, :]
    sx = jnp.array([0.5, 0.5, -0.5, -0.5])[None, :, None] * length
    sy = jnp.array([0.5, -0.5, -0.5, 0.5])[None, :, None] * width
    return states[:, None, :2] + sx * fwd + sy * left


def polyline_distance(p: Any, lane_xy: Any, lane_mask: Any) -> Any:
    """Unsigned distance from points ``p (..., 2)`` to each lane polyline -> ``(..., L)``.

    ``lane_xy (L, P, 2)``, ``lane_mask (L,)`` bool; invalid lanes get ``BIG``. Beyond a
    polyline's ends the distance is to the end point, so off-the-end counts as away.
    Differentiable in ``p`` only (the lanes are data): the derivative is the nearest
    segment's ``e / |e|`` (``e`` the point minus its projection), without reverse mode
    through every segment's distance and their minimum.
    """
    a = lane_xy[:, :-1, :]  # (L, S, 2)
    d = lane_xy[:, 1:, :] - a
    return jnp.where(lane_mask, _segments_min(p, a, d), BIG)


def _offsets(p: Any, a: Any, d: Any) -> tuple[Any, Any]:
    """Points ``p (..., 2)`` minus their projections on segments ``a + [0, 1] d``
    (``(L, S, 2)`` each): ``(ex, ey)``, each ``(..., L, S)``."""
    q = p[..., None, None, :] - a
    t = jnp.clip(dot2(q, d) / (dot2(d, d) + 1e-12), 0.0, 1.0)
    return q[..., 0] - t * d[..., 0], q[..., 1] - t * d[..., 1]


@jax.custom_jvp
def _segments_min(p: Any, a: Any, d: Any) -> Any:
    ex, ey = _offsets(p, a, d)  # sqrt is monotonic: the root of the least square is exact
    return jnp.sqrt(min_last(ex * ex + ey * ey + 1e-12))


@_segments_min.defjvp
def _segments_min_jvp(primals: tuple, tangents: tuple) -> tuple[Any, Any]:
    p, a, d = primals
    ex, ey = _offsets(p, a, d)
    sq = ex * ex + ey * ey + 1e-12
    best, bx, by = sq[..., 0], ex[..., 0], ey[..., 0]  # the first nearest segment's
    for i in range(1, sq.shape[-1]):
        nearer = sq[..., i] < best
        best = jnp.where(nearer, sq[..., i], best)
        bx, by = jnp.where(nearer, ex[..., i], bx), jnp.where(nearer, ey[..., i], by)
    dist, dp = jnp.sqrt(best), tangents[0]
    return dist, (bx * dp[..., None, 0] + by * dp[..., None, 1]) / dist


def outside_areas(p: Any, area_xy: Any, area_mask: Any) -> Any:
    """Distance (m) of points ``p (..., 2)`` outside the union of the closed polygons
    ``area_xy (J, Q, 2)`` (``area_mask (J,)``) -> ``(...)``: 0 inside one, ``BIG``
    without any. Inside by the crossing number (no gradient: a point inside gets none,
    as a satisfied rule must), outside the distance to the nearest edge (the root of
    the least square, :func:`polyline_distance`'s: the same values as every edge's
    root and their minimum)."""
    a = area_xy
    b = jnp.roll(area_xy, -1, axis=1)  # (J, Q, 2): edge i runs a_i -> a_{i+1}
    e = b - a
    dist = _segments_min(p, a, e)  # (..., J): the nearest edge's, with its derivative
    py, px = p[..., None, None, 1], p[..., None, None, 0]
    spans = (a[..., 1] > py) != (b[..., 1] > py)  # the edge spans the point's y
    den = jnp.where(spans, e[..., 1], 1.0)
    cross = spans & (px < a[..., 0] + (py - a[..., 1]) * e[..., 0] / den)
    inside = jnp.sum(cross.astype(jnp.int32), axis=-1) % 2 == 1  # (..., J)
    out = jnp.where(area_mask, jnp.where(inside, 0.0, dist), BIG)
    return min_last(out)


def min_last(x: Any) -> Any:
    """``jnp.min(x, axis=-1)`` as a chain of elementwise minima (exact: min does not
    round), which XLA fuses with its operands instead of calling a library reduce."""
    out = x[..., 0]
    for i in range(1, x.shape[-1]):
        out = jnp.minimum(out, x[..., i])
    return out


def lane_frame(p: Any, lane_xy: Any, lane_mask: Any) -> tuple[Any, Any, Any, Any]:
    """Points ``p (K, 2)`` in each lane's frame at the nearest polyline segment.

    Returns ``dist (K, L)`` unsigned distance to the centre line (``BIG`` for invalid
    lanes), ``lat (K, L)`` signed lateral offset (left of the travel direction
    positive), ``theta (K, L)`` the segment's direction in rad and ``over (K, L)`` the
    distance travelled beyond the polyline's first/last point (0 within it).
    """
    a = lane_xy[:, :-1, :]  # (L, S, 2)
    d = lane_xy[:, 1:, :] - a
    dd = jnp.sum(d * d, axis=-1) + 1e-12  # (L, S)
    q = p[:, None, None, :] - a[None]  # (K, L, S, 2)
    t_raw = jnp.sum(q * d, axis=-1) / dd
    t = jnp.clip(t_raw, 0.0, 1.0)
    dist = safe_norm(q - t[..., None] * d)  # (K, L, S)
    idx = jnp.argmin(dist, axis=-1)  # (K, L)
    n_seg = a.shape[1]

    one_hot = jnp.arange(a.shape[1])[None, None, :] == idx[..., None]  # (K, L, S)

    def pick(arr: Any) -> Any:  # (K, L, S) -> (K, L): arr at idx (a masked sum, no gather)
        return jnp.sum(jnp.where(one_hot, arr, 0.0), axis=-1)

    qx, qy = pick(q[..., 0]), pick(q[..., 1])
    dx = pick(jnp.broadcast_to(d[None, ..., 0], t.shape))
    dy = pick(jnp.broadcast_to(d[None, ..., 1], t.shape))
    seg_len = jnp.sqrt(dx * dx + dy * dy + 1e-12)
    lat = (dx * qy - dy * qx) / seg_len
    tr = pick(t_raw)
    over = jnp.where((idx == 0) & (tr < 0.0), -tr * seg_len, 0.0)
    over = over + jnp.where((idx == n_seg - 1) & (tr > 1.0), (tr - 1.0) * seg_len, 0.0)
    dmin = jnp.where(lane_mask, jnp.min(dist, axis=-1), BIG)
    return dmin, lat, jnp.arctan2(dy, dx), over


def agent_positions(scene: Any, times: Any) -> Any:
    """Constant-velocity agent centres ``(K, A, 2)`` at ``times (K,)`` s."""
    return scene.agent_xy[None, :, :] + times[:, None, None] * scene.agent_vel[None, :, :]


def ego_velocity(states: Any) -> Any:
    """Ego velocity vectors ``(K, 2)`` m/s (along the heading)."""
    return states[:, 3:4] * jnp.stack([jnp.cos(states[:, 2]), jnp.sin(states[:, 2])], axis=-1)


def capsule_layout(length: Any, width: Any) -> tuple[Any, Any]:
    """A ``length × width`` rectangle as a capsule: (half axis length m, radius m).

    The axis runs along the heading; radius ``width / 2`` and half axis
    ``max(0, length - width) / 2``, so the capsule never reaches beyond the rectangle
    (its corners are cut by ``(√2 - 1) width / 2``, covered by the safety distance).
    """
    length, width = jnp.asarray(length), jnp.asarray(width)
    return 0.5 * jnp.maximum(length - width, 0.0), 0.5 * width


def _point_segment(p: Any, a: Any, b: Any) -> Any:
    """Distance from points ``p (..., 2)`` to segments ``a, b (..., 2)`` -> ``(...)``."""
    d, q = b - a, p - a
    t = jnp.clip(dot2(q, d) / (dot2(d, d) + 1e-12), 0.0, 1.0)
    return safe_norm(q - t[..., None] * d)


def capsule_distance(c1: Any, h1: Any, l1: Any, c2: Any, h2: Any, l2: Any) -> Any:
    """Distance between the axes of two capsules (broadcast shapes ``(...)``).

    Centres ``c (..., 2)`` m, headings ``h`` rad, half axis lengths ``l`` m. Exact when
    the axes do not cross (the closest pair then involves an axis end point); crossing
    axes give at most the shorter half axis, i.e. still a deep overlap.
    """
    return capsule_ends_distance(*capsule_ends(c1, h1, l1), *capsule_ends(c2, h2, l2))


def capsule_ends(c: Any, h: Any, half: Any) -> tuple[Any, Any]:
    """Axis end points ``(a, b)``, each ``(..., 2)``, of capsules centred at ``c (..., 2)``
    with heading ``h (...)`` rad and half axis length ``half`` m."""
    d = jnp.stack([jnp.cos(h), jnp.sin(h)], axis=-1) * jnp.asarray(half)[..., None]
    return c - d, c + d


def capsule_ends_distance(a1: Any, b1: Any, a2: Any, b2: Any) -> Any:
    """:func:`capsule_distance` from the axes' end points ``(..., 2)`` -> ``(...)``."""
    return jnp.minimum(jnp.minimum(_point_segment(a1, a2, b2), _point_segment(b1, a2, b2)),
                       jnp.minimum(_point_segment(a2, a1, b1), _point_segment(b2, a1, b1)))


def window_polylines(xy: Any, radius: Any, points: int) -> Any:
    """Traceable ``planner.window_lanes``: polylines ``xy (L, P, 2)`` cut to arc length
    ``±radius`` m around their point nearest the origin, resampled to ``points`` points.

    The same arithmetic as the numpy original (its values to rounding), for one jitted
    ``Planner.evaluate_motion``.
    """
    seg = xy[:, 1:] - xy[:, :-1]  # (L, S, 2)
    seg_len = jnp.sqrt(dot2(seg, seg))  # (L, S)
    cum = jnp.concatenate([jnp.zeros((xy.shape[0], 1)), jnp.cumsum(seg_len, axis=1)], axis=1)
    dd = jnp.maximum(seg_len**2, 1e-12)
    t = jnp.clip(dot2(-xy[:, :-1], seg) / dd, 0.0, 1.0)  # origin projections
    foot = xy[:, :-1] + t[..., None] * seg
    j = jnp.argmin(jnp.sqrt(dot2(foot, foot)), axis=1)[:, None]  # (L, 1)

    def at(arr: Any, k: Any) -> Any:  # arr (L, S[, 2]) at k (L, W)
        return jnp.take_along_axis(arr, k if arr.ndim == 2 else k[..., None], axis=1)

    s0 = (at(cum, j) + at(t, j) * at(seg_len, j))[:, 0]
    lo = jnp.maximum(s0 - radius, 0.0)
    hi = jnp.minimum(s0 + radius, cum[:, -1])
    target = lo[:, None] + (hi - lo)[:, None] * jnp.linspace(0.0, 1.0, points)[None]  # (L, W)
    k = jnp.clip(jnp.sum(cum[:, None, :] <= target[:, :, None], axis=-1) - 1, 0,
                 seg.shape[1] - 1)
    frac = jnp.clip((target - at(cum, k)) / jnp.maximum(at(seg_len, k), 1e-12), 0.0, 1.0)
    return at(xy[:, :-1], k) + frac[..., None] * at(seg, k)
