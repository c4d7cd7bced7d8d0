"""The generated scene suite of ``lexsumo bench quality`` (seeded, deterministic).

``make_suite(n, seed) -> [(name, category, Scene)]``: local-frame scenes built with
``make_scene``, cycling through ``CATEGORIES``: free straight and curved roads, 1-3
lanes per direction, standing / crossing / kerb pedestrians with stopping feasible or
not (braking at 6 m/s²), an obstacle with oncoming traffic blocking the overtake or
not, slow leads, parked cars, ego speeding, ego in the oncoming lane or partly
off-road, multi-lane leads, offset/heading errors, mixed traffic. Roads are built in a
road frame (ego lane centre line with curvature k, forward lanes to the right, oncoming
to the left) and mapped into the ego frame with the ego's offset and heading error.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from lexsumo.driving.scene import KIND_PEDESTRIAN, KIND_VEHICLE, Scene, make_scene

CATEGORIES = (
    "free-straight", "free-curve", "multi-lane", "ped-stop-feasible", "ped-stop-infeasible",
    "ped-crossing", "ped-kerb", "oncoming-blocks", "oncoming-clear", "slow-lead", "parked",
    "speeding", "in-oncoming", "off-road", "multi-lane-lead", "offset-heading", "mixed")


def _vehicle(xy: Any, vel: Any, heading: float) -> dict:
    return {"xy": xy, "vel": vel, "heading": heading, "length": 4.5, "width": 1.8,
            "mass": 1500.0, "kind": KIND_VEHICLE}


def _ped(xy: Any, vel: Any = (0.0, 0.0)) -> dict:
    return {"xy": xy, "vel": vel, "heading": 0.0, "length": 0.5, "width": 0.6,
            "mass": 75.0, "kind": KIND_PEDESTRIAN}


class _Road:
    """Road frame: the ego lane's centre line c(s) with curvature k; the ego sits at
    road point (0, dy) with heading error dyaw; ``local`` maps road points to the ego frame."""

    def __init__(self, k: float, dy: float, dyaw: float) -> None:
        self.k, self.dy, self.dyaw = k, dy, dyaw

    def point(self, s: Any, off: float) -> np.ndarray:
        """Road-frame points ``(..., 2)`` at arc length s, lateral offset off (left +)."""
        s = np.asarray(s, float)
        ks = self.k * s
        c = (np.stack([s, np.zeros_like(s)], -1) if self.k == 0 else
             np.stack([np.sin(ks) / self.k, (1 - np.cos(ks)) / self.k], -1))
        return c + off * np.stack([-np.sin(ks), np.cos(ks)], -1)

    def local(self, p: Any, vec: bool = False) -> np.ndarray:
        c, s = np.cos(self.dyaw), np.sin(self.dyaw)
        d = np.asarray(p, float) - (0.0 if vec else np.array([0.0, self.dy]))
        return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], -1)

    def agent(self, s: float, off: float, speed: float, kind: str, lat_v: float = 0.0) -> dict:
        """An agent at (s, off) moving ``speed`` along the lane (+ ``lat_v`` to the left)."""
        h = self.k * s
        v = speed * np.array([np.cos(h), np.sin(h)]) + lat_v * np.array([-np.sin(h), np.cos(h)])
        xy, vel = self.local(self.point(s, off)), self.local(v, vec=True)
        if kind == "ped":
            return _ped(xy, vel)
        return _vehicle(xy, vel, h - self.dyaw + (np.pi if speed < 0 else 0.0))


def _scene(rng: np.random.Generator, cat: str) -> Scene:  # noqa: C901 - one branch a category
    w, lim = rng.uniform(3.0, 3.75), float(rng.choice([8.33, 13.89, 16.7]))
    n_fwd, n_onc, k, dy, dyaw = 1, 1, 0.0, 0.0, 0.0
    v0 = rng.uniform(5.0, min(lim, 15.0))
    ags: list[tuple] = []  # (s, off, speed, kind, lat_v)
    if cat == "free-curve":
        k = rng.choice([-1.0, 1.0]) / rng.uniform(60.0, 300.0)
    elif cat == "multi-lane":
        n_fwd, n_onc = int(rng.integers(2, 4)), int(rng.integers(1, 4))
    elif cat in ("ped-stop-feasible", "ped-stop-infeasible"):
        v0 = rng.uniform(4.0, 8.0) if cat == "ped-stop-feasible" else rng.uniform(12.0, 18.0)
        lim = max(lim, 13.89) if v0 < 13.89 else 16.7
        stop = v0**2 / 12.0 + 2.25 + 2.5  # braking at 6 m/s² + half length + safety
        s = stop + rng.uniform(3.0, 10.0) if cat == "ped-stop-feasible" else \
            rng.uniform(6.0, max(stop - 4.0, 7.0))
        ags.append((s, rng.uniform(-0.6, 0.6), 0.0, "ped", 0.0))
    elif cat == "ped-crossing":
        side = rng.choice([-1.0, 1.0])
        lat_v = -side * rng.uniform(1.0, 1.8)
        ags.append((rng.uniform(10.0, 30.0), side * w * 0.8, 0.0, "ped", lat_v))
    elif cat == "ped-kerb":
        ags.append((rng.uniform(8.0, 30.0), -(w / 2 + rng.uniform(1.0, 2.0)), 0.0, "ped", 0.0))
    elif cat in ("oncoming-blocks", "oncoming-clear"):
        ags.append((rng.uniform(15.0, 30.0), rng.uniform(-0.5, 0.3), 0.0, "car", 0.0))
        s_on = rng.uniform(20.0, 45.0) if cat == "oncoming-blocks" else rng.uniform(100.0, 140.0)
        ags.append((s_on, w, -rng.uniform(8.0, 13.0), "car", 0.0))
    elif cat == "slow-lead":
        v0 = rng.uniform(10.0, 16.0)
        lim = 16.7
        ags.append((rng.uniform(10.0, 30.0), 0.0, rng.uniform(2.0, 6.0), "car", 0.0))
    elif cat == "parked":
        ags.append((rng.uniform(10.0, 35.0), -w / 2 - rng.uniform(-0.6, 0.4), 0.0, "car", 0.0))
    elif cat == "speeding":
        lim = float(rng.choice([8.33, 13.89]))
        v0 = min(lim + rng.uniform(2.0, 5.0), 19.5)
    elif cat == "in-oncoming":
        dy = w * rng.uniform(0.7, 1.0)
    elif cat == "off-road":
        dy = -(w / 2 + rng.uniform(0.2, 1.0))
    elif cat == "multi-lane-lead":
        n_fwd, v0, lim = int(rng.integers(2, 4)), rng.uniform(10.0, 16.0), 16.7
        ags.append((rng.uniform(10.0, 25.0), 0.0, rng.uniform(2.0, 6.0), "car", 0.0))
        if rng.random() < 0.5:
            ags.append((rng.uniform(-5.0, 20.0), -w, rng.uniform(8.0, 14.0), "car", 0.0))
    elif cat == "offset-heading":
        dy, dyaw = rng.uniform(-1.0, 1.0), rng.uniform(-0.2, 0.2)
        k = rng.choice([0.0, 1.0 / rng.uniform(80.0, 300.0)])
    elif cat == "mixed":
        n_fwd = int(rng.integers(1, 3))
        for _ in range(int(rng.integers(3, 7))):
            r = rng.random()
            if r < 0.35:
                ags.append((rng.uniform(5, 40), -(w / 2 + rng.uniform(0.5, 2)), 0.0, "ped", 0.0))
            elif r < 0.7:
                ags.append((rng.uniform(10, 80), w, -rng.uniform(6, 13), "car", 0.0))
            else:
                ags.append((rng.uniform(12, 40), 0.0, rng.uniform(0, 8), "car", 0.0))
    road = _Road(k, dy, dyaw)
    s = np.linspace(-20.0, 100.0, 24)
    lanes = [{"xy": road.local(road.point(s, -w * i)), "width": w, "ok": 1.0, "speed": lim}
             for i in range(n_fwd)]
    lanes += [{"xy": road.local(road.point(s[::-1], w * (i + 1))), "width": w, "ok": 0.0,
               "speed": lim} for i in range(n_onc)]
    agents = [road.agent(*a) for a in ags]
    goal = road.local(road.point(60.0, 0.0))
    return make_scene(lanes, agents, (float(goal[0]), float(goal[1])), float(min(v0, 19.5)))


def make_suite(n: int, seed: int = 0) -> list[tuple[str, str, Scene]]:
    """``n`` scenes ``(name, category, Scene)``, category ``i % len(CATEGORIES)``."""
    out = []
    for i in range(n):
        cat = CATEGORIES[i % len(CATEGORIES)]
        out.append((f"{cat}-{i // len(CATEGORIES)}", cat,
                    _scene(np.random.default_rng([seed, i]), cat)))
    return out
