"""Polylines (lane centre lines, routes) in the world frame, m: distances, arc-length
projection, crop, straight run-outs. Pure numpy, no SUMO calls."""

from __future__ import annotations

import math

import numpy as np


def arc_lengths(xy: np.ndarray) -> np.ndarray:
    """Cumulative arc length ``(K,)`` m of a polyline ``xy (K, 2)``, 0 at its start."""
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))])


def join(pieces: list[np.ndarray]) -> np.ndarray:
    """Polylines ``(K_i, 2)`` end to end as one ``(K, 2)``, repeated points dropped."""
    xy = np.concatenate(pieces)
    keep = np.concatenate([[True], np.linalg.norm(np.diff(xy, axis=0), axis=1) > 1e-6])
    return xy[keep]


def _point_seg_dist(p: np.ndarray, seg: np.ndarray) -> np.ndarray:
    """Distance from ``p (2,)`` to segments ``seg (S, 4)`` -> ``(S,)``."""
    a, b = seg[:, :2], seg[:, 2:]
    ab = b - a
    L2 = np.einsum("ij,ij->i", ab, ab)
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.where(L2 > 0, L2, 1.0), 0.0, 1.0)
    q = a + t[:, None] * ab
    return np.hypot(p[0] - q[:, 0], p[1] - q[:, 1])


def crop_polyline(shape: np.ndarray, s: np.ndarray, s0: float, s1: float) -> np.ndarray:
    """The part of polyline ``shape (K, 2)`` (arc lengths ``s (K,)``) between s0 and s1."""
    s0, s1 = max(s0, 0.0), min(s1, float(s[-1]))
    if s1 <= s0:
        p = np.array([np.interp(s0, s, shape[:, 0]), np.interp(s0, s, shape[:, 1])])
        return p[None]
    inner = (s > s0) & (s < s1)
    ss = np.concatenate([[s0], s[inner], [s1]])
    return np.stack([np.interp(ss, s, shape[:, 0]), np.interp(ss, s, shape[:, 1])], axis=1)


def run_out(shape: np.ndarray, s: np.ndarray, length: float, before: float = 0.0
            ) -> tuple[np.ndarray, np.ndarray]:
    """Polyline ``shape (K, 2)`` (arc lengths ``s``) extended ``length`` m straight on past
    its end and ``before`` m straight back before its start: ``(shape, s)``, ``s[0] = 0``."""
    if length > 0.0:
        d = shape[-1] - shape[-2]
        shape = np.vstack([shape, shape[-1] + length * d / max(float(np.hypot(*d)), 1e-9)])
        s = np.append(s, s[-1] + length)
    if before > 0.0:
        d = shape[1] - shape[0]
        shape = np.vstack([shape[0] - before * d / max(float(np.hypot(*d)), 1e-9), shape])
        s = np.concatenate([[0.0], s + before])
    return shape, s


def project(shape: np.ndarray, s: np.ndarray, p: np.ndarray, seg: np.ndarray | None = None
            ) -> tuple[float, float]:
    """Arc length and signed lateral offset (+ left) of point ``p`` on polyline ``shape``;
    ``seg``: its segments ``(K-1, 4)`` if already at hand (``hstack([shape[:-1], shape[1:]])``)."""
    k = 0  # one segment (a straight lane): the nearest without the distances
    if len(shape) > 2:
        if seg is None:
            seg = np.hstack([shape[:-1], shape[1:]])
        k = int(np.argmin(_point_seg_dist(p, seg)))
    a, b = shape[k], shape[k + 1]
    ab = b - a
    L = float(np.hypot(ab[0], ab[1])) or 1e-9
    t = float(min(max(np.dot(p - a, ab) / (L * L), 0.0), 1.0))  # np.clip, NaN kept
    lat = float((ab[0] * (p[1] - a[1]) - ab[1] * (p[0] - a[0])) / L)
    return float(s[k] + t * L), lat


def point_at(shape: np.ndarray, s: np.ndarray, pos: float, lat: float = 0.0) -> np.ndarray:
    """World point at arc length ``pos`` with lateral offset ``lat`` (+ left) -> ``(2,)``;
    also the lane heading there (rad) as a third element."""
    pos = float(min(max(pos, 0.0), s[-1]))  # np.clip
    k = min(max(int(np.searchsorted(s, pos, side="right")) - 1, 0), len(s) - 2)
    a, b = shape[k], shape[k + 1]
    L = float(s[k + 1] - s[k]) or 1e-9
    t = (pos - s[k]) / L
    h = math.atan2(b[1] - a[1], b[0] - a[0])
    base = a + t * (b - a)
    return np.array([base[0] - lat * math.sin(h), base[1] + lat * math.cos(h), h])
