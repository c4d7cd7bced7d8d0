"""Validation of Scene inputs: ``check_inputs`` (make_scene's lists), ``check_scene`` (a
built Scene, Planner.plan). A NaN/inf or absurd value is a one-line ``ValueError``
naming the field (``agents[3].width``, ``scene.lane_width[2]``).

More agents than ``MAX_AGENTS``: ``select_agents`` keeps the nearest (by centre distance
to the ego, stable), so a far agent is dropped before a near one.
"""

from __future__ import annotations

from typing import Any

import numpy as np

COORD_MAX = 1e5  # m: local-frame coordinates
SPEED_MAX = 150.0  # m/s: agent speed, ego speed, lane speed
SIZE_MAX = 100.0  # m: agent length / width, lane width
MASS_MAX = 1e6  # kg
HEADING_MAX = 1e3  # rad
KINDS = (0, 1)


def _arr(value: Any, name: str, shape: tuple[int, ...] | None = None) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected numbers, got {type(value).__name__}") from None
    if shape is not None and a.shape != shape:
        raise ValueError(f"{name}: expected shape {shape}, got {a.shape}")
    if not np.isfinite(a).all():
        raise ValueError(f"{name}: expected finite values, got {a.tolist()}")
    return a


def _bounded(value: Any, name: str, lo: float, hi: float, *, open_lo: bool = False) -> float:
    v = float(_arr(value, name, ()))
    if v < lo or v > hi or (open_lo and v <= lo):
        rng = f"({lo:g}, {hi:g}]" if open_lo else f"[{lo:g}, {hi:g}]"
        raise ValueError(f"{name}: expected a value in {rng}, got {v:g}")
    return v


def _coords(value: Any, name: str, shape: tuple[int, ...] | None) -> np.ndarray:
    a = _arr(value, name, shape)
    if a.size and np.abs(a).max() > COORD_MAX:
        raise ValueError(f"{name}: coordinates beyond {COORD_MAX:g} m")
    return a


#: per-item scalar keys -> (lo, hi, open_lo)
_LANE_KEYS = {"width": (0.0, SIZE_MAX, True), "speed": (0.0, SPEED_MAX, False),
              "ok": (0.0, 1.0, False)}
_AGENT_KEYS = {"heading": (-HEADING_MAX, HEADING_MAX, False), "length": (0.0, SIZE_MAX, True),
               "width": (0.0, SIZE_MAX, True), "mass": (0.0, MASS_MAX, True)}


def _gather(items: list[Any], key: str) -> tuple[list[int], np.ndarray | None]:
    """Indices of the items holding ``key`` and their values as one float array (None if
    they do not form one)."""
    idx = [i for i, it in enumerate(items) if key in it]
    try:
        return idx, np.asarray([items[i][key] for i in idx], dtype=np.float64)
    except (TypeError, ValueError):
        return idx, None


def _column(items: list[Any], key: str, where: str, lo: float, hi: float,
            open_lo: bool) -> None:
    """Vectorised bounds of ``item[key]`` over the items that have it."""
    idx, v = _gather(items, key)
    if not idx:
        return
    if v is None or v.shape != (len(idx),):
        for i in idx:  # find the offending one
            _arr(items[i][key], f"{where}[{i}].{key}", ())
        return
    ok = np.isfinite(v) & (v >= lo) & (v <= hi) & ((v > lo) if open_lo else True)
    if not ok.all():
        i = idx[int(np.argmin(ok))]
        _bounded(items[i][key], f"{where}[{i}].{key}", lo, hi, open_lo=open_lo)


def _vectors(items: list[Any], key: str, where: str, limit: float) -> None:
    idx, v = _gather(items, key)
    if not idx:
        return
    if v is None or v.shape != (len(idx), 2) or not np.isfinite(v).all() or (
            np.abs(v).max() > limit):
        for i in idx:
            a = _arr(items[i][key], f"{where}[{i}].{key}", (2,))
            if np.abs(a).max() > limit:
                raise ValueError(f"{where}[{i}].{key}: beyond {limit:g}")


def check_inputs(lanes: Any, agents: Any, goal_xy: Any, ego_v: Any) -> None:
    """Validate make_scene's plain inputs (see ``lexsumo.driving.scene.make_scene``)."""
    _coords(goal_xy, "goal_xy", (2,))
    _bounded(ego_v, "ego_v", 0.0, SPEED_MAX)
    for i, lane in enumerate(lanes):
        if not isinstance(lane, dict) or "xy" not in lane:
            raise ValueError(f"lanes[{i}]: expected a dict with 'xy'")
        xy = _coords(lane["xy"], f"lanes[{i}].xy", None)
        if xy.ndim != 2 or xy.shape[1] != 2 or len(xy) < 1:
            raise ValueError(f"lanes[{i}].xy: expected shape (K, 2) with K >= 1, "
                             f"got {xy.shape}")
    for key, (lo, hi, open_lo) in _LANE_KEYS.items():
        _column(lanes, key, "lanes", lo, hi, open_lo)
    for i, ag in enumerate(agents):
        if not isinstance(ag, dict):
            raise ValueError(f"agents[{i}]: expected a dict")
        if "kind" in ag and (isinstance(ag["kind"], bool) or ag["kind"] not in KINDS):
            raise ValueError(f"agents[{i}].kind: expected one of {KINDS} (KIND_PEDESTRIAN, "
                             f"KIND_VEHICLE), got {ag['kind']!r}")
    _vectors(agents, "xy", "agents", COORD_MAX)
    _vectors(agents, "vel", "agents", SPEED_MAX)
    for key, (lo, hi, open_lo) in _AGENT_KEYS.items():
        _column(agents, key, "agents", lo, hi, open_lo)


def select_agents(agents: list[dict[str, Any]], n: int) -> list[dict[str, Any]]:
    """At most ``n`` agents: all of them, or the ``n`` nearest the ego (stable)."""
    if len(agents) <= n:
        return agents
    dist = [float(np.hypot(*np.asarray(a.get("xy", (0.0, 0.0)), float))) for a in agents]
    keep = sorted(sorted(range(len(agents)), key=lambda i: dist[i])[:n])
    return [agents[i] for i in keep]


_POS = float(np.nextafter(0.0, 1.0))  # an open lower bound 0 as a closed one
#: Scene fields check_scene bounds -> (lo, hi), the bounds inclusive
_RANGES = {"ego_v": (0.0, SPEED_MAX), "goal_xy": (-COORD_MAX, COORD_MAX),
           "lane_xy": (-COORD_MAX, COORD_MAX), "lane_width": (_POS, SIZE_MAX),
           "lane_speed": (0.0, SPEED_MAX), "agent_heading": (-HEADING_MAX, HEADING_MAX),
           "agent_length": (_POS, SIZE_MAX), "agent_width": (_POS, SIZE_MAX),
           "agent_mass": (_POS, MASS_MAX), "agent_xy": (-COORD_MAX, COORD_MAX),
           "agent_vel": (-SPEED_MAX, SPEED_MAX), "area_xy": (-COORD_MAX, COORD_MAX),
           "center_slack": (0.0, SIZE_MAX)}
_LANE_FIELDS = ("lane_xy", "lane_width", "lane_speed")
_AGENT_FIELDS = ("agent_heading", "agent_length", "agent_width", "agent_mass", "agent_xy",
                 "agent_vel", "agent_kind")
_FIELDS = (*_RANGES, "lane_mask", "agent_mask", "agent_kind")
#: (shape, dtype) of each of _FIELDS -> the flat (lo, hi) bounds of the _RANGES fields
_BOUNDS: dict[tuple, tuple[np.ndarray, np.ndarray]] = {}


def _layout_ok(f: dict[str, np.ndarray]) -> bool:
    """Whether the arrays ``f`` (field -> array) have the dtypes and consistent shapes
    :func:`_all_in_range`'s flat test assumes."""
    lm, am = f["lane_mask"], f["agent_mask"]

    def rows(names: tuple[str, ...]) -> set[int]:
        return {f[n].shape[0] if f[n].ndim else -1 for n in names}

    return not (any(f[n].dtype != np.float64 for n in _RANGES) or lm.dtype != bool
                or am.dtype != bool or f["ego_v"].shape != () or f["goal_xy"].shape != (2,)
                or lm.ndim != 1 or am.ndim != 1 or f["agent_vel"].shape != (len(am), 2)
                or rows(_LANE_FIELDS) != {len(lm)} or rows(_AGENT_FIELDS) != {len(am)})


def _all_in_range(scene: Any) -> bool:
    """Whether every entry of ``scene``, masked or not, passes :func:`check_scene`'s tests
    (a sufficient condition, a few numpy calls; layout and bounds checked / built once
    per field shapes and dtypes)."""
    try:
        arr = [np.asarray(getattr(scene, n)) for n in _FIELDS]
    except Exception:  # noqa: BLE001 - the full check names the field
        return False
    key = tuple((a.shape, a.dtype.str) for a in arr)
    b = _BOUNDS.get(key)
    if b is None:
        f = dict(zip(_FIELDS, arr, strict=True))
        if not _layout_ok(f):
            return False
        lo = np.concatenate([np.full(f[n].size, _RANGES[n][0]) for n in _RANGES])
        hi = np.concatenate([np.full(f[n].size, _RANGES[n][1]) for n in _RANGES])
        b = _BOUNDS[key] = (lo, hi)
    n = len(_RANGES)
    flat = np.concatenate([a.ravel() for a in arr[:n]])
    vel, kind = arr[_FIELDS.index("agent_vel")], arr[n + 2]
    return bool(((flat >= b[0]) & (flat <= b[1])).all()
                and (np.hypot(vel[:, 0], vel[:, 1]) <= SPEED_MAX).all()
                and ((kind == 0) | (kind == 1)).all())


def check_scene(scene: Any) -> None:
    """Validate a built Scene's valid entries (masks applied). A Scene whose every entry
    is in range (the padding included, as ``Perception`` and ``make_scene`` build them)
    passes in a few numpy calls; otherwise each field is checked and the first bad one
    named."""
    if not _all_in_range(scene):
        check_fields(scene)


def check_fields(scene: Any) -> None:
    """:func:`check_scene` field by field: a ValueError naming the first bad entry."""
    lm = np.asarray(scene.lane_mask, bool)
    am = np.asarray(scene.agent_mask, bool)
    _bounded(scene.ego_v, "scene.ego_v", 0.0, SPEED_MAX)
    _bounded(getattr(scene, "center_slack", 0.0), "scene.center_slack", 0.0, SIZE_MAX)
    _coords(scene.goal_xy, "scene.goal_xy", (2,))
    _coords(np.asarray(scene.lane_xy)[lm], "scene.lane_xy", None)
    for name, arr, mask, lo, hi, open_lo in (
            ("lane_width", scene.lane_width, lm, 0.0, SIZE_MAX, True),
            ("lane_speed", scene.lane_speed, lm, 0.0, SPEED_MAX, False),
            ("agent_heading", scene.agent_heading, am, -HEADING_MAX, HEADING_MAX, False),
            ("agent_length", scene.agent_length, am, 0.0, SIZE_MAX, True),
            ("agent_width", scene.agent_width, am, 0.0, SIZE_MAX, True),
            ("agent_mass", scene.agent_mass, am, 0.0, MASS_MAX, True)):
        a = np.asarray(arr, np.float64)
        v = a[mask]
        ok = np.isfinite(v) & (v >= lo) & (v <= hi) & ((v > lo) if open_lo else True)
        if not ok.all():
            i = int(np.flatnonzero(mask)[int(np.argmin(ok))])
            _bounded(a[i], f"scene.{name}[{i}]", lo, hi, open_lo=open_lo)
    _coords(np.asarray(scene.agent_xy)[am], "scene.agent_xy", None)
    if hasattr(scene, "area_xy"):
        _coords(np.asarray(scene.area_xy)[np.asarray(scene.area_mask, bool)],
                "scene.area_xy", None)
    vel = _arr(np.asarray(scene.agent_vel)[am], "scene.agent_vel", None)
    if vel.size and np.hypot(vel[:, 0], vel[:, 1]).max() > SPEED_MAX:
        raise ValueError(f"scene.agent_vel: speed beyond {SPEED_MAX:g} m/s")
    kinds = np.asarray(scene.agent_kind)[am]
    bad = [k for k in kinds.tolist() if k not in KINDS]
    if bad:
        raise ValueError(f"scene.agent_kind: expected one of {KINDS}, got {bad[0]!r}")
