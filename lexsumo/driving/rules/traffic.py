"""Traffic rules for real junctions (the ``traffic`` rulebook, docs/RULES.md).

Same contract and properties as the paper's rules (``driving.py``): each factory
returns ``fn(states (K, 4), times (K,), scene) -> violation >= 0``, a sum of one-sided
squared gaps ``max(0, g)^2`` that is exactly 0 where the rule holds and has a non-zero
gradient wherever ``g > 0``. Scene inputs: ``stop_*`` (traffic lights), ``zone_*``
(right of way), lanes (speeds, directions) and agents. Local frame, m, s, rad.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp

from lexsumo.core.rulebook import register_rule
from lexsumo.driving.rules.driving import RuleFn, _positive
from lexsumo.driving.rules.geometry import (
    BIG,
    _point_segment,
    agent_positions,
    capsule_layout,
    polyline_distance,
    split_rule,
)
from lexsumo.driving.scene import (
    A_LAT_COMFORT,
    KIND_VEHICLE,
    LANE_DRIVABLE,
    LANE_PREFERRED,
    LANE_USABLE,
)


def _front(states: Any, ego_length: float) -> Any:
    """Front-bumper centres ``(K, 2)`` of the ego at ``states (K, 4)``."""
    d = jnp.stack([jnp.cos(states[:, 2]), jnp.sin(states[:, 2])], axis=-1)
    return states[:, :2] + 0.5 * ego_length * d


def traffic_light(ego_length: float = 4.5, depth: float = 30.0, lat_margin: float = 0.25,
                  decel: float = 4.5) -> RuleFn:
    """Do not cross an active stop line (red, or yellow while a stop is possible), and
    stay able to stop before it.

    ``Σ_k Σ_s active_s · [|lat| <= hw_s + lat_margin, along < depth] ·
    max(0, along + v_k² / (2 decel))^2`` (m²) with ``(along, lat)`` the ego's front bumper
    in stop line s's frame (``along`` positive past the line in the approach's travel
    direction). Every lane of the approach has its own line, so a red light cannot be run
    from an adjacent lane. The braking distance at ``decel`` m/s² (0: none) makes the
    1.5 s horizon see a red light the ego reaches only later (at 13.9 m/s a stop line
    2 s ahead was planned through at full speed until the stop needed 6 m/s²).
    """
    _positive("depth", depth)
    _positive("lat_margin", lat_margin, True)
    _positive("decel", decel, True)
    inv = 0.0 if decel == 0 else 0.5 / decel

    def fn(states: Any, times: Any, scene: Any) -> Any:
        f = _front(states, ego_length)  # (K, 2)
        d = jnp.stack([jnp.cos(scene.stop_heading), jnp.sin(scene.stop_heading)], -1)  # (S, 2)
        q = f[:, None, :] - scene.stop_xy[None]  # (K, S, 2)
        along = jnp.sum(q * d[None], axis=-1)
        lat = q[..., 1] * d[None, :, 0] - q[..., 0] * d[None, :, 1]
        gate = (jnp.abs(lat) <= scene.stop_half_width[None] + lat_margin) & (along < depth)
        g = jnp.maximum(0.0, along + inv * states[:, 3:4] ** 2)
        return jnp.sum(jnp.where(gate & (scene.stop_active[None] > 0.5), g * g, 0.0))

    return fn


def right_of_way(ego_length: float = 4.5, ego_width: float = 1.8,
                 decel: float = 4.5) -> RuleFn:
    """Do not be in a conflict zone while a foe with priority is predicted in it, and stay
    able to stop before it while it is closed.

    ``Σ_k Σ_z [t0_z <= t_k <= t1_z] · max(0, r_z + w/2 + b_kz - d_kz)^2`` (m²): ``d`` the
    distance of zone z's centre to the ego's capsule axis, ``b = ramp(along) · v_k² /
    (2 decel)`` the braking distance (0: none) towards a zone whose centre lies ``along``
    m past the axis's front end (``ramp`` = clip(along / 1 m, 0, 1): no braking distance
    to a zone the ego has reached). As for ``traffic_light``, the braking distance lets
    the 1.5 s horizon see a zone the ego reaches only after it (grid6 at 1 s steps: a
    plan arrived at the horizon's end at the zone's edge at 10 m/s, and the next stood
    in the foe's path). Zones come from SUMO's link foes (vehicles on prioritised foe
    links, pedestrians on crossings; sumo/perceive).
    """
    _positive("decel", decel, True)
    inv = 0.0 if decel == 0 else 0.5 / decel
    half, r_e = capsule_layout(ego_length, ego_width)

    def fn(states: Any, times: Any, scene: Any) -> Any:
        hd = jnp.stack([jnp.cos(states[:, 2]), jnp.sin(states[:, 2])], -1)  # (K, 2)
        d = hd * half
        a, b = states[:, None, :2] - d[:, None], states[:, None, :2] + d[:, None]
        dist = _point_segment(scene.zone_xy[None], a, b)  # (K, Z)
        along = jnp.sum((scene.zone_xy[None] - b) * hd[:, None], axis=-1)  # (K, Z)
        brake = jnp.clip(along, 0.0, 1.0) * (inv * states[:, 3:4] ** 2)
        pen = jnp.maximum(0.0, scene.zone_radius[None] + r_e + brake - dist)
        on = ((times[:, None] >= scene.zone_t0[None]) & (times[:, None] <= scene.zone_t1[None])
              & scene.zone_mask[None])
        return jnp.sum(jnp.where(on, pen * pen, 0.0))

    return fn


def safe_distance(headway: float = 1.0, d_min: float = 1.0, corridor: float = 0.3,
                  ego_length: float = 4.5, ego_width: float = 1.8, decel: float = 4.5,
                  side_margin: float = 0.5) -> RuleFn:
    """Keep ``d_min + headway · v`` m to every vehicle ahead in the ego's corridor that
    drives the ego's way (heading within 90° of the ego's).

    ``Σ_k Σ_a [ahead, |lat| < (w_e + w_a)/2 + corridor, same way] ·
    max(0, d_min + τ v_k + max(0, v_k² - v_a²) / (2 decel) - gap)^2`` with ``v_a`` the
    leader's speed along the ego's heading: the extra braking distance to a slower
    leader (Krauss's safe gap; ``decel`` 0: none) makes a queue or a jam bind while a
    comfortable stop is still possible (with the headway alone, at 19 m/s the 1.5 s
    horizon saw a standing queue when a stop needed more than 6 m/s²).
    (m²), ``gap`` = longitudinal distance in the ego's heading frame minus both half
    lengths. Constant-velocity agents as in ``avoid_collision``.

    Plus, for a vehicle driving the ego's way, behind the ego's centre at t = 0 (ahead
    it is the leader term's), whose lane the ego's front enters, the
    overlap (m) of their extents along that vehicle's heading, with ``side_margin`` m,
    squared and weighted by ``clip((w_l / 2 + 0.1 - |y_f|) / 0.5, 0, 1)``, ``y_f`` the
    front's offset from the vehicle's centre line, ``w_l`` the width of the Scene lane
    nearest the vehicle (with 3.2 m on fokr_bs_demo's 2.5 m lanes, a front 0.8 m off
    its lane's centre counted, and the ego fell to 0.896x). SUMO's lanes are 1-D and
    the ego is on the lane of its front bumper (``moveToXY``'s position): a front that
    enters the lane of a car beside the ego puts both on one lane, overlapping, a
    collision for SUMO (A10KW at 0.1 s: the ego's front crossed beside a standing car,
    gap -3.84 m, with the bodies 0.35 m apart).
    """
    _positive("headway", headway, True)
    _positive("d_min", d_min, True)
    _positive("corridor", corridor, True)
    _positive("decel", decel, True)
    _positive("side_margin", side_margin, True)
    inv = 0.0 if decel == 0 else 0.5 / decel

    def fixed(times: Any, scene: Any) -> dict[str, Any]:
        """Agents' centres ``(K, A, 2)``, lateral reach ``(A,)``, vehicles ``(A,)``; for
        the front-in-lane term ``(1, A)``: heading cos / sin, half extent with the
        margin, half lane width and which vehicles count (behind the ego's centre)."""
        d_lane = polyline_distance(scene.agent_xy, scene.lane_xy, scene.lane_mask)  # (A, L)
        veh = scene.agent_mask & (scene.agent_kind == KIND_VEHICLE)
        return {"a_xy": agent_positions(scene, times),
                "lat_max": 0.5 * (ego_width + scene.agent_width) + corridor, "veh": veh,
                "ch": jnp.cos(scene.agent_heading)[None],
                "sh": jnp.sin(scene.agent_heading)[None],
                "half": (0.5 * scene.agent_length + side_margin)[None],
                "lane_half": 0.5 * scene.lane_width[jnp.argmin(d_lane, axis=1)][None],
                "side": (veh & (scene.agent_xy[:, 0] < 0.0))[None]}

    def core(states: Any, times: Any, scene: Any, fx: dict[str, Any], lane: Any) -> Any:
        a_xy = fx["a_xy"]
        c, s = jnp.cos(states[:, 2])[:, None], jnp.sin(states[:, 2])[:, None]
        q = a_xy - states[:, None, :2]
        along = c * q[..., 0] + s * q[..., 1]
        lat = -s * q[..., 0] + c * q[..., 1]
        gap = along - 0.5 * ego_length - 0.5 * scene.agent_length[None]
        inside = (jnp.abs(lat) < fx["lat_max"][None]) & (along > 0.0)
        # a leader drives the ego's way: an oncoming or crossing vehicle in the corridor
        # is avoid_collision's and right_of_way's (a turning ego swept its corridor over
        # a car waiting on the opposite entry of the roundabout and stood for 30 s)
        same_way = jnp.cos(scene.agent_heading[None] - states[:, 2:3]) > 0.0
        sel = inside & same_way & fx["veh"][None]
        v = states[:, 3:4]
        v_a = jnp.maximum(0.0, c * scene.agent_vel[None, :, 0] + s * scene.agent_vel[None, :, 1])
        # Krauss's safe gap: the braking-distance difference is negative behind a faster
        # leader (it pulls away), the requirement never below d_min
        need = jnp.maximum(0.0, headway * v + inv * (v * v - v_a * v_a))
        g = jnp.maximum(0.0, d_min + need - gap)
        # the ego's front on a same-way vehicle's lane, their extents along it overlapping
        ch, sh, half = fx["ch"], fx["sh"], fx["half"]
        qx, qy = 0.5 * ego_length * c - q[..., 0], 0.5 * ego_length * s - q[..., 1]
        along_f, lat_f = ch * qx + sh * qy, ch * qy - sh * qx  # front, vehicle's frame
        ov = jnp.maximum(0.0, jnp.minimum(along_f, half)
                         - jnp.maximum(along_f - ego_length, -half))
        w = jnp.clip((fx["lane_half"] + 0.1 - jnp.abs(lat_f)) / 0.5, 0.0, 1.0)
        side = jnp.where(same_way & fx["side"], w * ov * ov, 0.0)
        return jnp.sum(jnp.where(sel, g * g, 0.0)) + jnp.sum(side)

    return split_rule(core, fixed)


def _yaw_rate(states: Any, times: Any) -> Any:
    """Yaw rate ``(K,)`` rad/s by finite differences from the t = 0 state (yaw 0)."""
    yaw = jnp.concatenate([jnp.zeros(1), states[:, 2]])
    t = jnp.concatenate([jnp.zeros(1), times])
    return jnp.diff(yaw) / jnp.maximum(jnp.diff(t), 1e-6)


def curve_speed(a_lat_max: float = A_LAT_COMFORT) -> RuleFn:
    """Lateral acceleration ``v²κ = v·ψ'`` within ``a_lat_max`` m/s² on every curve.

    ``Σ_k max(0, |v_k ψ'_k| - a_lat_max)^2`` ((m/s²)²), ψ' by finite differences.
    """
    a_max = _positive("a_lat_max", a_lat_max)

    def fn(states: Any, times: Any, scene: Any) -> Any:
        a_lat = states[:, 3] * _yaw_rate(states, times)
        g = jnp.maximum(0.0, jnp.abs(a_lat) - a_max)
        return jnp.sum(g * g)

    return fn


def route_lane(tolerance: float = 0.1) -> RuleFn:
    """Change to a lane the route continues from before the current one ends.

    ``Σ_k [nearest drivable lane of sample k is to leave] · max(0, d_k - tol)^2`` (m²), a
    lane to leave having ``LANE_DRIVABLE < lane_ok < LANE_USABLE`` (``LANE_LEAVE``, or
    ``LANE_SLOW``: a speed-gain change, ``lexsumo.sumo.lanechoice``),
    ``d_k`` the distance of the ego centre to the nearest route lane's centre line
    (``lane_ok > LANE_PREFERRED``). Zero in a route lane or a lane whose end is still far
    (``LANE_USABLE``), so a step can satisfy it; 0 without a route lane. Ranked above
    ``lane_centering``: the lane change it asks for crosses between two centre lines,
    which ``lane_centering`` alone would forbid for ever (standing at the end of the
    wrong lane satisfies every rule but progress).
    """
    tol = _positive("tolerance", tolerance, True)

    def core(states: Any, times: Any, scene: Any, fx: Any, lane: Any) -> Any:
        dist = lane[0]  # (K, L)
        drive = scene.lane_mask & (scene.lane_ok > LANE_DRIVABLE)
        near = jnp.argmin(jnp.where(drive[None], dist, BIG), axis=1)  # (K,)
        leave = scene.lane_ok[near] < LANE_USABLE - 0.01  # near is drivable
        route = scene.lane_mask & (scene.lane_ok > LANE_PREFERRED)
        d = jnp.min(jnp.where(route[None], dist, BIG), axis=1)
        g = jnp.where(leave & jnp.any(route), jnp.maximum(0.0, d - tol), 0.0)
        return jnp.sum(g * g)

    return split_rule(core, uses_lane=True)


def progress_rate(margin: float = 1.0) -> RuleFn:
    """Progress as a rate: move along the route at the lane's desired speed.

    ``Σ_k max(0, v_des - margin - v_k cos(ψ_k - θ_k))^2`` ((m/s)²): ``θ_k`` the direction
    of the route lane nearest sample k; ``v_des`` the speed (the route's anticipatory
    limit) of the route lane nearest the ego at t = 0, fixed for the decision: taken at
    the samples, driving on from a slow lane into a faster one raised the target and
    made standing still the minimum (the ego stopped for 40 s after a turn on the
    wheel's ``cross`` at 1 s steps). Zero while driving within ``margin`` m/s below the
    desired speed, so a step can satisfy every rule; 0 without any route lane.
    """
    margin = _positive("margin", margin, True)

    def fixed(times: Any, scene: Any) -> dict[str, Any]:
        """``v_des`` (scalar): the speed of the route lane nearest the ego's start."""
        ok = scene.lane_mask & (scene.lane_ok > LANE_DRIVABLE)
        d0 = polyline_distance(jnp.zeros(2), scene.lane_xy, ok)  # (L,)
        one = jnp.arange(d0.shape[0]) == jnp.argmin(d0)
        v_des = jnp.sum(jnp.where(one, scene.lane_speed, 0.0))
        return {"v_des": jnp.where(jnp.any(ok), v_des, 0.0), "ok": ok}

    def core(states: Any, times: Any, scene: Any, fx: Any, lane: Any) -> Any:
        dist, _, theta, _ = lane
        dist = jnp.where(fx["ok"][None], dist, BIG)
        one = jnp.arange(dist.shape[1])[None] == jnp.argmin(dist, axis=1)[:, None]  # (K, L)
        th = jnp.sum(jnp.where(one, theta, 0.0), axis=1)
        g = jnp.maximum(0.0, fx["v_des"] - margin - states[:, 3] * jnp.cos(states[:, 2] - th))
        return jnp.sum(g * g)

    return split_rule(core, fixed, uses_lane=True)


#: the traffic rulebook (docs/RULES.md), most important first: rule tables
TRAFFIC_RULEBOOK: tuple[dict[str, Any], ...] = (
    {"name": "avoid_collision", "footprint": "capsule", "lane_type": True,
     "passing_safety": 0.2},
    # exact corner distances (curves); the junction polygons (areas=True) are not on by
    # default: the ego stood at rank 8 off its lane inside one (docs/RULES.md)
    # margin: a corner on the lane marking is inside (bs3d at 0.5 s: stopped 19 deg off
    # its lane with a front corner on the marking to the oncoming lane, every motion off
    # by 2-6 mm², the ego stood at rank 9 for 54 s)
    {"name": "drivable_area", "exact": True, "margin": 0.1},
    {"name": "traffic_light"},
    {"name": "right_of_way"},
    # corridor 0.6 m: (w_e + w_a)/2 + 0.6 = 2.4 m, so a half-lane swerve does not leave a
    # leader behind (with 0.3 m it did, and the ego stopped between two lanes), while a car
    # in the next lane (3.2 m) stays out with the ego 0.5 m off its centre
    {"name": "safe_distance", "corridor": 0.6},
    # not with decel=3 (brake gently back under a lower limit): it fixed grid6 ego 2 at
    # 1 s steps but gave a collision on A10KW at 1 s and stops of 2.5-3.5 s at 0.5 s
    # (docs/RULES.md, stop 20)
    {"name": "speed_limit"},
    {"name": "curve_speed"},
    {"name": "route_lane", "tolerance": 0.5},
    # within 0.5 m of the centre: a 1.8 m car stays inside a 3.2 m lane; with the paper's
    # 0.1 m, a turn's slight offset made standing still cheaper than driving on
    {"name": "lane_centering", "lanes": "ok", "tolerance": 0.5},
    {"name": "progress_rate"},
)
TRAFFIC_RULES = tuple(r["name"] for r in TRAFFIC_RULEBOOK)

for _name, _factory in (("traffic_light", traffic_light),
                        ("right_of_way", right_of_way), ("safe_distance", safe_distance),
                        ("curve_speed", curve_speed), ("route_lane", route_lane),
                        ("progress_rate", progress_rate)):
    register_rule(_name, _factory, replace=True)
