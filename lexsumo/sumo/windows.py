"""Lane windows of several lanes at once: project the ego, crop, resample (numpy).

:func:`lane_windows` is, row by row and bit for bit, the per-lane sequence it replaced in
:meth:`lexsumo.sumo.perceive.Perception._lanes_world`::

    s_c, _ = polyline.project(shape, s, xy)
    poly = polyline.crop_polyline(shape, s, s_c - back, s_c + fwd)
    window = scene.resample_polyline(poly, n)

(``tests/sumo/test_lane_windows.py`` checks it on every lane of the shipped networks).
Exactness rests on three facts about numpy's kernels, all checked there: ``np.interp``
(reproduced by :func:`interp_rows`: the last knot at or left of ``x``, the knot's value
on a knot, ``slope * (x - xp[j]) + fp[j]`` between), ``np.vecdot`` equal to ``np.dot``
for 2-vectors (BLAS, not ``a0 * b0 + a1 * b1``) and ``np.linalg.norm(axis=1)`` equal
to ``sqrt(x * x + y * y)``. A cropped polyline's points outside the crop are kept as
repeats of its end points: zero-length segments change neither the arc lengths nor the
interpolation.
"""

from __future__ import annotations

import numpy as np

from lexsumo.sumo.polyline import _point_seg_dist, run_out


def interp_rows(x: np.ndarray, xp: np.ndarray, fp: np.ndarray, n_xp: np.ndarray
                ) -> np.ndarray:
    """``np.interp(x[i], xp[i, :n_xp[i]], fp[i, :n_xp[i], c])`` for every row i and
    column c, bit for bit.

    ``x (m, n)`` finite; ``xp (m, K)`` ascending per row, padded past ``n_xp`` with
    ``+inf``; ``fp (m, K, C)``; ``n_xp (m,)`` >= 1 -> ``(m, n, C)``."""
    rows = np.arange(len(xp))[:, None]
    j = (xp[:, None, :] <= x[:, :, None]).sum(axis=-1) - 1  # last knot <= x, -1 if none
    last = (n_xp - 1)[:, None]
    jc = np.minimum(np.maximum(j, 0), last)
    jn = np.minimum(jc + 1, last)
    x0, x1, y0, y1 = xp[rows, jc], xp[rows, jn], fp[rows, jc], fp[rows, jn]
    inner = ((j >= 0) & (j < last) & (x0 != x))[..., None]  # so x0 < x < x1
    # a knot (or j < 0: fp[0], numpy's left value; past the end: fp[-1]) -> y0
    slope = (y1 - y0) / np.where(inner, (x1 - x0)[..., None], 1.0)
    out = np.where(inner, slope * (x - x0)[..., None] + y0, y0)
    bad = inner & np.isnan(out)
    if bad.any():  # numpy's retry from the right knot, then the flat segment
        out = np.where(bad, slope * (x - x1)[..., None] + y1, out)
        out = np.where(bad & np.isnan(out) & (y0 == y1), y0, out)
    return out


def pad_lanes(shapes: list[np.ndarray], arcs: list[np.ndarray]
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Polylines ``shapes[i] (K_i, 2)`` with arc lengths ``arcs[i] (K_i,)``, K_i >= 2, as
    ``(xy (m, K, 2), s (m, K), counts (m,))``: points past K_i repeat the last one, arc
    lengths past K_i are ``+inf``."""
    counts = np.array([len(a) for a in arcs])
    K = int(counts.max())
    xy = np.empty((len(shapes), K, 2))
    s = np.full((len(shapes), K), np.inf)
    for i, (sh, a) in enumerate(zip(shapes, arcs, strict=True)):
        xy[i, :len(a)], xy[i, len(a):] = sh, sh[-1]
        s[i, :len(a)] = a
    return xy, s, counts


def extended_lanes(lanes: list, key: tuple[tuple[int, float, float], ...]
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``lanes[i]`` (``LaneGeom``) run on straight ``ahead`` m past its end and ``behind``
    m before its start (:func:`run_out`) for each ``(i, ahead, behind)`` of ``key``,
    padded (:func:`pad_lanes`)."""
    ext = [run_out(lanes[i].shape, lanes[i].s, ahead, behind) for i, ahead, behind in key]
    return pad_lanes([e[0] for e in ext], [e[1] for e in ext])


def meets(p: np.ndarray, others: np.ndarray, tol: float = 0.1) -> np.ndarray:
    """Whether each point ``p (m, 2)`` is within ``tol`` m (per axis) of one of ``others
    (n, 2)`` -> ``(m,)`` bool (a lane's end at another's start: a joint)."""
    d = np.abs(p[:, None, :] - others[None, :, :]) < tol
    return (d[..., 0] & d[..., 1]).any(axis=1)


def project_rows(xy: np.ndarray, s: np.ndarray, counts: np.ndarray, p: np.ndarray
                 ) -> np.ndarray:
    """Arc length m of point ``p (2,)`` on each padded polyline (:func:`pad_lanes`):
    :func:`lexsumo.sumo.polyline.project`'s, bit for bit -> ``(m,)``."""
    m, K = s.shape
    seg = np.concatenate([xy[:, :-1], xy[:, 1:]], axis=-1)  # (m, K-1, 4)
    d = _point_seg_dist(p, seg.reshape(-1, 4)).reshape(m, K - 1)
    d[np.arange(K - 1)[None] >= (counts - 1)[:, None]] = np.inf  # padding segments
    k = np.argmin(d, axis=1)
    rows = np.arange(m)
    a, ab = xy[rows, k], xy[rows, k + 1] - xy[rows, k]
    L = np.hypot(ab[:, 0], ab[:, 1])
    L = np.where(L == 0.0, 1e-9, L)
    t = np.minimum(np.maximum(np.vecdot(p - a, ab) / (L * L), 0.0), 1.0)  # np.clip
    return s[rows, k] + t * L


def lane_windows(xy: np.ndarray, s: np.ndarray, counts: np.ndarray, p: np.ndarray,
                 back: float, fwd: float, n: int) -> np.ndarray:
    """Each padded polyline (:func:`pad_lanes`) cut to arc length ``[s_c - back, s_c +
    fwd]`` m around the projection ``s_c`` of ``p (2,)`` and resampled to ``n`` points
    equally spaced by arc length -> ``(m, n, 2)`` (see the module doc)."""
    m = len(s)
    rows = np.arange(m)
    end = s[rows, counts - 1]
    s_c = project_rows(xy, s, counts, p)
    s0, s1 = np.maximum(s_c - back, 0.0), np.minimum(s_c + fwd, end)
    # crop knots: [s0, arc lengths clipped into [s0, s1], s1]; an empty crop: s0 only
    inside = np.minimum(np.maximum(np.minimum(s, end[:, None]), s0[:, None]), s1[:, None])
    ss = np.concatenate([s0[:, None], inside, s1[:, None]], axis=1)
    ss[s1 <= s0] = s0[s1 <= s0, None]
    k = np.full(m, ss.shape[1])
    poly = interp_rows(ss, s, xy, counts)  # (m, K + 2, 2)
    dif = np.diff(poly, axis=1)
    arc = np.concatenate([np.zeros((m, 1)),
                          np.cumsum(np.sqrt(dif[..., 0] * dif[..., 0] + dif[..., 1] * dif[..., 1]),
                                    axis=1)], axis=1)
    total = arc[:, -1]
    t = np.arange(n)[None] * (total / (n - 1))[:, None]  # np.linspace(0, total, n)
    t[:, -1] = total
    out = interp_rows(t, arc, poly, k)
    flat = total <= 0.0  # no length: the first point repeated (resample_polyline)
    out[flat] = poly[flat, :1]
    return out
