"""The vectorised lane windows (``lexsumo.sumo.windows``) are bit for bit the per-lane
project / crop / resample they replaced, on real lanes (steps.parquet must not change)."""

from __future__ import annotations

import glob
from pathlib import Path

import numpy as np
import pytest

from lexsumo.driving.scene import resample_polyline
from lexsumo.sumo.network import load_network
from lexsumo.sumo.perceive import LANE_AHEAD, LANE_BACK
from lexsumo.sumo.polyline import crop_polyline, project, run_out
from lexsumo.sumo.session import sumo_home
from lexsumo.sumo.windows import interp_rows, lane_windows, meets, pad_lanes

ROOT = Path(__file__).resolve().parents[2]
GAME = sumo_home() / "tools" / "game"
NETS = sorted(glob.glob(str(ROOT / "networks" / "*" / "*.net.xml"))) + [
    str(GAME / "grid6" / "grid6.net.xml"), str(GAME / "fkk_in" / "ingolstadt.net.xml.gz"),
    str(GAME / "bs3d" / "bs.net.xml")]


def _window_ref(shape: np.ndarray, s: np.ndarray, p: np.ndarray, back: float, fwd: float,
                n: int) -> np.ndarray:
    """One lane's window as ``Perception._lanes_world`` computed it before."""
    s_c, _ = project(shape, s, p)
    return resample_polyline(crop_polyline(shape, s, s_c - back, s_c + fwd), n)


def test_interp_rows_is_numpy_interp():
    """Knots with repeats, points left / right of them and on them."""
    rng = np.random.default_rng(0)
    for _ in range(2000):
        k = int(rng.integers(1, 8))
        xp = np.sort(rng.integers(0, 6, size=k).astype(float) * rng.uniform(0.5, 2.0))
        fp = rng.normal(size=(k, 2))
        x = np.concatenate([rng.uniform(-1.0, 13.0, size=10), xp])
        pad_x, pad_f = np.full(9, np.inf), np.zeros((9, 2))
        pad_x[:k], pad_f[:k] = xp, fp
        got = interp_rows(x[None], pad_x[None], pad_f[None], np.array([k]))[0]
        for c in range(2):
            assert np.array_equal(got[:, c], np.interp(x, xp, fp[:, c]))


@pytest.mark.parametrize("path", NETS, ids=lambda p: Path(p).stem)
def test_lane_windows_same_as_per_lane(path):
    """Groups of 8 lanes of the network with the run-outs perception uses, the ego near
    a lane point (on it, beside it, 20 m off)."""
    net = load_network(path)
    rng = np.random.default_rng(len(net.lanes))
    lanes = [ln for ln in net.lanes if len(ln.shape) >= 2]
    for i in range(0, len(lanes), 8):
        grp = lanes[i:i + 8]
        runs = [(float(rng.choice([0.0, 2.0, LANE_AHEAD + LANE_BACK])),
                 float(rng.choice([0.0, 2.0]))) for _ in grp]
        ext = [run_out(ln.shape, ln.s, a, b) for ln, (a, b) in zip(grp, runs, strict=True)]
        padded = pad_lanes([e[0] for e in ext], [e[1] for e in ext])
        for _ in range(2):
            ln = grp[int(rng.integers(len(grp)))]
            p = ln.shape[int(rng.integers(len(ln.shape)))] + rng.normal(size=2) * float(
                rng.choice([0.0, 1.0, 20.0]))
            ref = np.stack([_window_ref(sh, s, p, LANE_BACK, LANE_AHEAD, 24) for sh, s in ext])
            assert np.array_equal(lane_windows(*padded, p, LANE_BACK, LANE_AHEAD, 24), ref)


def test_meets_same_as_per_point():
    rng = np.random.default_rng(1)
    for _ in range(200):
        pts = np.round(rng.uniform(0, 3, size=(int(rng.integers(1, 9)), 2)), 1)
        others = pts[rng.permutation(len(pts))] + rng.choice([0.0, 0.05, 0.2], size=pts.shape)
        ref = [any(abs(p[0] - q[0]) < 0.1 and abs(p[1] - q[1]) < 0.1 for q in others)
               for p in pts]
        assert meets(pts, others).tolist() == ref
