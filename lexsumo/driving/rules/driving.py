"""The paper's driving rulebook (Table I), registered by name in the core registry.

Each factory ``factory(**params) -> fn(states (K, 4), times (K,), scene) -> scalar``
returns a violation ``>= 0`` of the ego motion sampled at ``times`` (s, from the scene's
t = 0) in the scene's local frame; ``states`` rows are ``(x, y, yaw, v)``. Every rule is
exactly 0 where satisfied and, following the paper's Definition 1, its gradient
vanishes only there: each is a sum of one-sided squared penalties ``max(0, g)^2`` of
geometric gaps ``g`` with non-zero gradient where ``g > 0`` (``progress`` is a
distance, never 0 far from the goal). A hard ``min`` over lanes keeps the exact zero
(a soft-min would not); its kinks lie where two lanes are equally near.

The planner fills ``ego_length``, ``ego_width`` and ``ego_mass`` from its vehicle
parameters when a factory accepts them and the configuration does not set them.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import jax.numpy as jnp

from lexsumo.core.rulebook import register_rule
from lexsumo.driving.rules.geometry import (
    BIG,
    agent_positions,
    capsule_ends,
    capsule_ends_distance,
    capsule_layout,
    corners,
    disc_centres,
    disc_layout,
    dot2,
    ego_velocity,
    outside_areas,
    polyline_distance,
    safe_norm,
    split_rule,
)
from lexsumo.driving.scene import KIND_PEDESTRIAN, LANE_DRIVABLE

RuleFn = Callable[[Any, Any, Any], Any]


def _positive(name: str, val: float, allow_zero: bool = False) -> float:
    val = float(val)
    if not (val >= 0 if allow_zero else val > 0):
        raise ValueError(f"{name}: expected {'>= 0' if allow_zero else '> 0'}, got {val}")
    return val


def avoid_collision(
    safety_ped: float = 2.0,
    safety_veh: float = 0.5,
    safety_ped_off_road: float = 0.3,
    off_road_margin: float = 1.0,
    n_discs: int = 3,
    agent_discs: int = 3,
    v_floor: float = 1.0,
    ego_length: float = 4.5,
    ego_width: float = 1.8,
    ego_mass: float = 1500.0,
    footprint: str = "discs",
    lane_type: bool = False,
    passing_safety: float | None = None,
) -> RuleFn:
    """Kinetic-energy transfer times squared penetration into (footprint + safety distance).

    ``Σ_k Σ_agents mask · E_ka · Σ_disc-pairs max(0, r_e + r_a + safety - d)^2`` with
    ``E = ½ m_e m_a / (m_e + m_a) · (|v_ego - v_agent|² + v_floor²)`` in kJ (the energy
    of a perfectly inelastic impact; ``v_floor`` m/s keeps an overlap at zero relative
    speed a violation). Footprints: ``n_discs`` / ``agent_discs`` discs covering the
    rectangles; ``safety`` is ``safety_ped`` m for a pedestrian on the road,
    ``safety_ped_off_road`` m for a pedestrian off every lane of the scene (e.g. on the
    sidewalk: the scene's lanes are the vehicle lanes) and ``safety_veh`` m for vehicles.
    A pedestrian is on the road at a sample when its predicted centre lies within half
    a lane width + ``off_road_margin`` m of some lane's centre line (the margin keeps
    the full distance for people at the kerb edge or about to step in); this depends on
    the scene only, never on the decision. Units kJ·m².

    Traffic options (the paper keeps the defaults): ``footprint="capsule"`` replaces the
    discs by one capsule per body (radius w/2, :func:`capsule_layout`), which never
    inflates a long vehicle beyond its width (three discs make a 12.5 x 2.4 m bus 4.8 m
    wide); ``lane_type=True`` takes a pedestrian's road/sidewalk status from
    ``scene.agent_on_road`` (SUMO's lane type) where it is known (>= 0);
    ``passing_safety`` m replaces ``safety_veh`` for a vehicle that at t = 0 (local frame:
    the ego at the origin, heading +x) is behind the ego's centre, beside its corridor
    (``|y| > (w_e + w_a) / 2``) and drives its way: a car passing in the next lane keeps
    its own clearance (fokr_bs_demo's 2.5 m lanes: one passing 0.43 m beside the standing
    ego made every motion a collision, and the plan fled off the road).
    """
    if footprint not in ("discs", "capsule"):
        raise ValueError(f"footprint: expected 'discs' or 'capsule', got {footprint!r}")
    _positive("safety_ped", safety_ped, True)
    _positive("safety_ped_off_road", safety_ped_off_road, True)
    _positive("off_road_margin", off_road_margin, True)
    _positive("safety_veh", safety_veh, True)
    if passing_safety is not None:
        _positive("passing_safety", passing_safety, True)
    _positive("v_floor", v_floor)
    if int(n_discs) < 1 or int(agent_discs) < 1:
        raise ValueError(f"n_discs/agent_discs: expected >= 1, got {n_discs}/{agent_discs}")
    e_off, e_rad = disc_layout(ego_length, ego_width, int(n_discs))
    e_half, e_r = capsule_layout(ego_length, ego_width)

    def fixed(times: Any, scene: Any) -> dict[str, Any]:
        """The decision-independent terms: agents' footprints and safety distances."""
        a_xy = agent_positions(scene, times)  # (K, A, 2)
        # pedestrians off every lane (sidewalk) get the smaller safety distance
        d_lane = polyline_distance(a_xy, scene.lane_xy, scene.lane_mask)  # (K, A, L)
        near = d_lane <= 0.5 * scene.lane_width + off_road_margin
        on_road = jnp.any(near & scene.lane_mask, axis=-1)
        if lane_type:
            known = scene.agent_on_road[None, :] >= 0
            on_road = jnp.where(known, scene.agent_on_road[None, :] > 0.5, on_road)
        ped = (scene.agent_kind == KIND_PEDESTRIAN)[None, :]
        veh = safety_veh
        if passing_safety is not None:
            beside = jnp.abs(scene.agent_xy[:, 1]) > 0.5 * (ego_width + scene.agent_width)
            passing = ((scene.agent_xy[:, 0] < 0.0) & beside
                       & (jnp.cos(scene.agent_heading) > 0.0))[None, :]
            veh = jnp.where(passing, passing_safety, safety_veh)
        safety = jnp.where(ped, jnp.where(on_road, safety_ped, safety_ped_off_road), veh)
        m_eff = ego_mass * scene.agent_mass / (ego_mass + scene.agent_mass)
        out = {"m_eff": m_eff}
        if footprint == "capsule":
            a_half, a_r = capsule_layout(scene.agent_length, scene.agent_width)
            out["ends"] = capsule_ends(a_xy, scene.agent_heading[None, :], a_half[None, :])
            out["reach"] = e_r + a_r[None, :] + safety  # (K, A)
        else:
            a_off, a_rad = disc_layout(scene.agent_length, scene.agent_width, int(agent_discs))
            out["a_c"] = disc_centres(a_xy, scene.agent_heading[None, :], a_off[None])
            out["reach"] = e_rad + a_rad[None, :] + safety  # (K, A); a_c (K, A, na, 2)
        return out

    def core(states: Any, times: Any, scene: Any, fx: dict[str, Any], lane: Any) -> Any:
        if footprint == "capsule":
            e_a, e_b = capsule_ends(states[:, None, :2], states[:, None, 2], e_half)
            dist = capsule_ends_distance(e_a, e_b, *fx["ends"])  # (K, A)
            pen = jnp.maximum(0.0, fx["reach"] - dist)
            pen2 = pen * pen
        else:
            ego_c = disc_centres(states[:, :2], states[:, 2], e_off)  # (K, ne, 2)
            pen2 = disc_pair_penetration(ego_c, fx["a_c"], fx["reach"])  # (K, A)
        v_rel = ego_velocity(states)[:, None, :] - scene.agent_vel[None, :, :]
        energy = 0.5e-3 * fx["m_eff"][None, :] * (dot2(v_rel, v_rel) + v_floor**2)
        return jnp.sum(jnp.where(scene.agent_mask[None, :], energy * pen2, 0.0))

    return split_rule(core, fixed)


def disc_pair_penetration(ego_c: Any, a_c: Any, reach: Any) -> Any:
    """``Σ_{i,j} max(0, reach - |ego_c_i - a_c_j|)^2 -> (K, A)`` for ego discs
    ``ego_c (K, ne, 2)``, agent discs ``a_c (K, A, na, 2)`` and ``reach (K, A)``.

    The pairs are summed one by one in row-major order (the order of ``jnp.sum`` over
    the (ne, na) axes) with elementwise ops only: a reduce over a (K, A, ne, na) array is
    handed by XLA's CPU backend to a library kernel from 32 agents on, ~17x slower per
    evaluation inside the solver loop (the 16 -> 32 agent cliff of the plan time).
    """
    total = None
    for i in range(ego_c.shape[1]):
        ex, ey = ego_c[:, None, i, 0], ego_c[:, None, i, 1]  # (K, 1)
        for j in range(a_c.shape[2]):
            dx, dy = ex - a_c[:, :, j, 0], ey - a_c[:, :, j, 1]
            pen = jnp.maximum(0.0, reach - jnp.sqrt(dx * dx + dy * dy + 1e-12))
            total = pen * pen if total is None else total + pen * pen
    return total


def _min_over(dist: Any, select: Any) -> Any:
    """Hard min over the last (lane) axis of ``dist`` restricted to ``select (L,)``."""
    return jnp.min(jnp.where(select, dist, BIG), axis=-1)


def drivable_area(ego_length: float = 4.5, ego_width: float = 1.8,
                  areas: bool = False, exact: bool = False, margin: float = 0.0) -> RuleFn:
    """How far the ego footprint lies outside the lanes whose direction matches the route.

    ``Σ_k Σ_corners min_{ok lanes} (max(0, |e_c| - w/2) + over)^2`` (m²): ``e_c`` is a
    footprint corner's lateral offset in the lane's frame at the segment nearest the
    ego centre (exact on straight lanes), ``over`` the distance beyond the lane's
    ends. Oncoming lanes (``lane_ok = 0``) and off-road count as outside. ``exact``
    (traffic rulebook): a corner is also inside where ``max(0, d_c - w/2)``, ``d_c`` its
    distance to the lane's polyline, says so (the smaller of the two per corner): the
    centre's segment frame put the rear corner of a car in a 10 m-radius ramp 0.2 m
    "outside" a lane it was inside, and no motion from standstill was allowed (A10KW at
    1 s); the polyline distance alone is strict at kinked joints and lane ends, and
    stranded grid6's egos in its acute junctions (4.7 and 11.7 % off). ``areas``
    (traffic rulebook): a corner inside one of the Scene's junction polygons
    (``scene.area_xy``) is inside, outside them its distance to the nearest counts if
    smaller (``geometry.outside_areas``). ``margin`` m (traffic rulebook 0.1): a corner
    that far beyond a lane's edge is still inside (on the lane marking: SUMO's lane
    width runs to the marking's centre line).
    """
    half_mark = _positive("margin", margin, True)
    ox = jnp.array([0.5, 0.5, -0.5, -0.5]) * ego_length
    oy = jnp.array([0.5, -0.5, -0.5, 0.5]) * ego_width
    for key, val in (("areas", areas), ("exact", exact)):
        if not isinstance(val, bool):
            raise ValueError(f"{key}: expected true or false, got {val!r}")

    def core(states: Any, times: Any, scene: Any, fx: Any, lane: Any) -> Any:
        ok = scene.lane_mask & (scene.lane_ok > 0.5)
        if exact or areas:
            cs = corners(states, ego_length, ego_width)  # (K, 4, 2)
        _, lat, theta, over = lane
        rel = states[:, 2:3] - theta  # (K, L)
        e = (lat[:, :, None] + jnp.sin(rel)[:, :, None] * ox
             + jnp.cos(rel)[:, :, None] * oy)  # (K, L, 4)
        out = jnp.maximum(0.0, jnp.abs(e) - 0.5 * scene.lane_width[None, :, None] - half_mark)
        out = out + over[:, :, None]
        o = jnp.min(jnp.where(ok[None, :, None], out, BIG), axis=1)  # (K, 4)
        if exact:
            d = polyline_distance(cs, scene.lane_xy, ok)  # (K, 4, L)
            out = jnp.maximum(0.0, d - 0.5 * scene.lane_width - half_mark)
            o = jnp.minimum(o, jnp.min(jnp.where(ok, out, BIG), axis=-1))  # (K, 4)
        if areas:
            o = jnp.minimum(o, outside_areas(cs, scene.area_xy, scene.area_mask))
        return jnp.sum(o * o)

    return split_rule(core, uses_lane=True)


def _nearest_lane(lane: Any) -> Any:
    dist = lane[0]  # (K, L), from lane_frame
    return dist, jnp.argmin(dist, axis=-1)


def speed_limit(tolerance: float = 0.0, decel: float | None = None) -> RuleFn:
    """Excess speed over the limit of the nearest lane: ``Σ_k max(0, v - limit - tol)^2``.

    ``decel`` m/s² (None: off): an ego already over the limit complies while it brakes at
    least this hard, as drivers do at a lower limit: the limit at sample time ``t_k`` is
    ``max(limit, v0 - decel t_k)`` with ``v0`` = ``scene.ego_v`` (without it, the excess
    at the start, which no input changes, makes braking at full force the only optimum).
    """
    tol = _positive("tolerance", tolerance, True)
    dec = None if decel is None else _positive("decel", decel)

    def core(states: Any, times: Any, scene: Any, fx: Any, lane: Any) -> Any:
        _, idx = _nearest_lane(lane)
        limit = jnp.asarray(scene.lane_speed)[idx]
        if dec is not None:
            limit = jnp.maximum(limit, scene.ego_v - dec * times)
        excess = jnp.maximum(0.0, states[:, 3] - limit - tol)
        return jnp.sum(excess * excess)

    return split_rule(core, uses_lane=True)


def lane_centering(tolerance: float = 0.1, lanes: str = "any") -> RuleFn:
    """Distance of the ego centre to the centre line of the lane it is in (m²).

    ``Σ_k max(0, min_lanes d_lane - tol - slack)^2``; ``lanes="any"`` (the paper: the
    current lane, whatever its direction) or ``"ok"`` (only lanes matching the route);
    ``slack`` = ``scene.center_slack`` m (0 unless a standstill recovery widened it,
    :mod:`lexsumo.driving.recovery`).
    """
    tol = _positive("tolerance", tolerance, True)
    if lanes not in ("any", "ok"):
        raise ValueError(f"lanes: expected 'any' or 'ok', got {lanes!r}")

    def core(states: Any, times: Any, scene: Any, fx: Any, lane: Any) -> Any:
        dist, _ = _nearest_lane(lane)
        sel = scene.lane_mask if lanes == "any" else \
            scene.lane_mask & (scene.lane_ok > LANE_DRIVABLE)
        g = jnp.maximum(0.0, _min_over(dist, sel) - tol - scene.center_slack)
        return jnp.sum(g * g)

    return split_rule(core, uses_lane=True)


def progress(tolerance: float = 0.0) -> RuleFn:
    """Distance (m) still to go: from the last sampled ego position to the scene's goal.

    ``max(0, |p_K - goal| - tol)``; 0 only within ``tol`` of the goal.
    """
    tol = _positive("tolerance", tolerance, True)

    def fn(states: Any, times: Any, scene: Any) -> Any:
        return jnp.maximum(0.0, safe_norm(states[-1, :2] - scene.goal_xy) - tol)

    return fn


PAPER_RULES = ("avoid_collision", "drivable_area", "speed_limit", "lane_centering", "progress")

for _name, _factory in zip(
    PAPER_RULES, (avoid_collision, drivable_area, speed_limit, lane_centering, progress),
    strict=True,
):
    register_rule(_name, _factory, replace=True)
