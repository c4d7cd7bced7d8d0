"""Lane outlines of a SUMO network read with the plain XML parser (no SUMO import).

:func:`lane_outlines` returns, per non-internal lane, its two border polylines (the lane's
``shape`` offset by ± half its ``width``), cropped to a bounding box: what the report maps
draw behind the ego trajectories.
"""

from __future__ import annotations

import gzip
import xml.etree.ElementTree as ET
from functools import lru_cache
from pathlib import Path

import numpy as np

__all__ = ["lane_outlines", "DEFAULT_WIDTH"]

DEFAULT_WIDTH = 3.2  # m, SUMO's default lane width

Box = tuple[float, float, float, float]  # x0, y0, x1, y1


def _shape(text: str) -> np.ndarray:
    pts = [tuple(map(float, p.split(",")[:2])) for p in text.split()]
    return np.asarray(pts, float).reshape(-1, 2)


def _offset(pts: np.ndarray, d: float) -> np.ndarray:
    """The polyline ``pts`` shifted by ``d`` m to its left (per-vertex mean normal)."""
    seg = np.diff(pts, axis=0)
    n = np.stack([-seg[:, 1], seg[:, 0]], axis=1)
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-9)
    vn = np.vstack([n[:1], (n[:-1] + n[1:]) / 2.0, n[-1:]])
    vn /= np.maximum(np.linalg.norm(vn, axis=1, keepdims=True), 1e-9)
    return pts + d * vn


@lru_cache(maxsize=8)
def _read(path: str, mtime: float) -> tuple[tuple[np.ndarray, float], ...]:
    opener = gzip.open if path.endswith(".gz") else open
    lanes = []
    with opener(path, "rb") as f:
        for _, el in ET.iterparse(f, events=("end",)):
            if el.tag == "edge":
                if el.get("function", "normal") == "normal":  # no internal, walking areas
                    for lane in el.iter("lane"):
                        pts = _shape(lane.get("shape", ""))
                        if len(pts) >= 2:
                            lanes.append((pts, float(lane.get("width", DEFAULT_WIDTH))))
                el.clear()
    return tuple(lanes)


def _meets(pts: np.ndarray, box: Box) -> bool:
    x0, y0, x1, y1 = box
    return bool(pts[:, 0].max() >= x0 and pts[:, 0].min() <= x1
                and pts[:, 1].max() >= y0 and pts[:, 1].min() <= y1)


def lane_outlines(net_file: str | Path, box: Box | None = None) -> list[np.ndarray]:
    """Border polylines (n x 2 arrays, m) of the lanes of ``net_file`` meeting ``box``.

    An unreadable or broken network yields no lanes (the map is drawn without them).
    """
    p = Path(net_file)
    try:
        lanes = _read(str(p), p.stat().st_mtime)
    except (OSError, ET.ParseError, ValueError):
        return []
    out = []
    for pts, width in lanes:
        if box is None or _meets(pts, box):
            out.extend([_offset(pts, width / 2.0), _offset(pts, -width / 2.0)])
    return out
