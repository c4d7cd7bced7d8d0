"""Kinematic bicycle model (Kong et al. 2015) and its rollout over a planning horizon.

State ``s = (x, y, yaw, v)``: position of the reference point (the centre of mass,
taken as the footprint centre) in m, heading ψ in rad (CCW from +x), speed in m/s.
Input ``(a, δ)``: acceleration m/s² and front steering angle rad.

Continuous model (Kong et al. 2015, Eq. 1, rear steering 0)::

    β   = atan(l_r / (l_f + l_r) · tan δ)         slip angle of the velocity at the CoM
    ẋ   = v cos(ψ + β),  ẏ = v sin(ψ + β)
    ψ̇   = v / l_r · sin β
    v̇   = a                                       (speed held in [0, v_max]: no reversing)

Discretisation: zero-order hold on ``(a, δ)`` over each step and *exact* integration of
the model under that hold. With δ constant, β is constant and the CoM moves on a
circular arc of curvature ``κ = sin β / l_r``; the arc length ``s`` is the exact
integral of the saturated speed ``clip(v0 + a t, 0, v_max)``; the end pose follows from
the chord ``s · sinc(κ s / 2)`` at angle ``ψ + β + κ s / 2`` (smooth at κ = 0). There is
therefore no discretisation error for piecewise-constant inputs, whatever ``dt``;
``substeps`` only samples the same trajectory more densely (rules use it so that a
fast ego cannot tunnel through an obstacle between two 0.5 s samples).

Decision vector ``u``: flat ``(2*T,)`` = ``[a_0, δ_0, a_1, δ_1, ...]``.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

_A_EPS = 1e-4  # |a| below this uses the (exact for unsaturated speed) midpoint rule


@dataclass(frozen=True)
class VehicleParams:
    """Ego vehicle parameters (m, kg, m/s², rad, m/s)."""

    l_f: float = 1.35  # CoM to front axle
    l_r: float = 1.35  # CoM to rear axle
    length: float = 4.5  # footprint, centred on the CoM
    width: float = 1.8
    mass: float = 1500.0
    a_min: float = -6.0  # strongest braking
    a_max: float = 3.0
    delta_max: float = 0.5  # |δ| bound
    v_max: float = 20.0

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            val = getattr(self, f.name)
            if not isinstance(val, int | float) or not np.isfinite(val):
                raise ValueError(f"vehicle.{f.name}: expected a finite number, got {val!r}")
        for name in ("l_f", "l_r", "length", "width", "mass", "a_max", "delta_max", "v_max"):
            if getattr(self, name) <= 0:
                raise ValueError(f"vehicle.{name}: expected > 0, got {getattr(self, name)}")
        if self.a_min >= 0:
            raise ValueError(f"vehicle.a_min: expected < 0 (braking), got {self.a_min}")
        if self.delta_max >= np.pi / 2:
            raise ValueError(f"vehicle.delta_max: expected < pi/2 rad, got {self.delta_max}")

    @classmethod
    def from_dict(cls, d: dict[str, Any] | VehicleParams | None) -> VehicleParams:
        """Build from a plain dict; unknown keys raise ValueError listing the valid ones."""
        if d is None:
            return cls()
        if isinstance(d, VehicleParams):
            return d
        if not isinstance(d, dict):
            raise ValueError(f"vehicle: expected a table/dict, got {type(d).__name__}")
        valid = [f.name for f in dataclasses.fields(cls)]
        for k in d:
            if k not in valid:
                raise ValueError(f"vehicle: unknown key {k!r}; valid keys: {', '.join(valid)}")
        return cls(**{k: float(v) if isinstance(v, int) else v for k, v in d.items()})


def input_bounds(horizon_steps: int, params: VehicleParams) -> tuple[np.ndarray, np.ndarray]:
    """Box bounds ``(lo, hi)``, each ``(2*T,)``, on the flat decision ``u``."""
    lo = np.tile([params.a_min, -params.delta_max], horizon_steps).astype(np.float64)
    hi = np.tile([params.a_max, params.delta_max], horizon_steps).astype(np.float64)
    return lo, hi


def slip_angle(delta: Any, params: VehicleParams) -> Any:
    """β = atan(l_r / (l_f + l_r) · tan δ) in rad."""
    return jnp.arctan(params.l_r / (params.l_f + params.l_r) * jnp.tan(delta))


def _speed_integral(w: Any, v_max: float) -> Any:
    """Antiderivative G(w) of clip(w, 0, v_max) in w (G(0) = 0)."""
    inner = 0.5 * w * w
    upper = 0.5 * v_max * v_max + v_max * (w - v_max)
    return jnp.where(w <= 0.0, 0.0, jnp.where(w <= v_max, inner, upper))


def step(s: Any, a: Any, delta: Any, dt: float, params: VehicleParams) -> Any:
    """Exact state after holding ``(a, δ)`` for ``dt`` s from ``s (4,)`` -> ``(4,)``."""
    x, y, yaw, v0 = s[0], s[1], s[2], s[3]
    v_max = params.v_max
    v1 = v0 + a * dt
    small = jnp.abs(a) < _A_EPS
    a_safe = jnp.where(small, 1.0, a)
    dist = jnp.where(
        small,
        jnp.clip(v0 + 0.5 * a * dt, 0.0, v_max) * dt,
        (_speed_integral(v1, v_max) - _speed_integral(v0, v_max)) / a_safe,
    )
    beta = slip_angle(delta, params)
    dyaw = jnp.sin(beta) / params.l_r * dist
    chord = dist * jnp.sinc(dyaw / (2.0 * jnp.pi))  # jnp.sinc(z) = sin(pi z)/(pi z)
    ang = yaw + beta + 0.5 * dyaw
    return jnp.stack(
        [x + chord * jnp.cos(ang), y + chord * jnp.sin(ang), yaw + dyaw, jnp.clip(v1, 0.0, v_max)]
    )


def rollout_fine(s0: Any, u: Any, dt: float, params: VehicleParams, substeps: int = 1) -> Any:
    """States at every ``dt / substeps`` over the horizon: ``(T*substeps + 1, 4)``.

    ``s0 (4,)``; ``u (2*T,)`` flat or ``(T, 2)``. Row 0 is ``s0``; row ``k·substeps``
    is the state at the end of input step ``k``.
    """
    if substeps < 1:
        raise ValueError(f"substeps: expected an integer >= 1, got {substeps}")
    s0 = jnp.asarray(s0, dtype=jnp.float64)
    uu = jnp.asarray(u, dtype=jnp.float64).reshape(-1, 2)
    uu = jnp.repeat(uu, substeps, axis=0)
    h = dt / substeps

    def body(s, ui):
        s1 = step(s, ui[0], ui[1], h, params)
        return s1, s1

    _, traj = jax.lax.scan(body, s0, uu)
    return jnp.concatenate([s0[None], traj], axis=0)


def rollout_vec(s0: Any, u: Any, dt: float, params: VehicleParams, substeps: int = 1) -> Any:
    """:func:`rollout_fine` without a sequential scan (the same exact model; equal up to
    floating-point reassociation of the cumulative sums): ``(T*substeps + 1, 4)``.

    Only the saturated speed is a recurrence (unrolled, scalars); arc lengths, slip,
    yaw increments and chords are vectorised over the N = T·substeps sub-steps; yaw and
    position are cumulative sums.
    """
    s0 = jnp.asarray(s0, dtype=jnp.float64)
    uu = jnp.repeat(jnp.asarray(u, dtype=jnp.float64).reshape(-1, 2), substeps, axis=0)
    a, delta = uu[:, 0], uu[:, 1]  # (N,)
    h, v_max = dt / substeps, params.v_max
    vs = [s0[3]]
    for k in range(uu.shape[0]):  # unrolled: v_{k+1} = clip(v_k + a_k h, 0, v_max)
        vs.append(jnp.clip(vs[-1] + a[k] * h, 0.0, v_max))
    v0 = jnp.stack(vs[:-1])  # (N,) speed at the start of each sub-step
    v1 = v0 + a * h
    small = jnp.abs(a) < _A_EPS
    a_safe = jnp.where(small, 1.0, a)
    dist = jnp.where(small, jnp.clip(v0 + 0.5 * a * h, 0.0, v_max) * h,
                     (_speed_integral(v1, v_max) - _speed_integral(v0, v_max)) / a_safe)
    beta = slip_angle(delta, params)
    dyaw = jnp.sin(beta) / params.l_r * dist
    chord = dist * jnp.sinc(dyaw / (2.0 * jnp.pi))
    yaw = s0[2] + jnp.concatenate([jnp.zeros(1), jnp.cumsum(dyaw)])  # (N+1,)
    ang = yaw[:-1] + beta + 0.5 * dyaw
    x = s0[0] + jnp.concatenate([jnp.zeros(1), jnp.cumsum(chord * jnp.cos(ang))])
    y = s0[1] + jnp.concatenate([jnp.zeros(1), jnp.cumsum(chord * jnp.sin(ang))])
    traj = jnp.stack([x, y, yaw, jnp.stack(vs)], axis=1)
    return traj.at[0].set(s0)


def rollout(s0: Any, u: Any, dt: float, params: VehicleParams) -> Any:
    """States at the end of each input step: ``s0 (4,)``, ``u (2*T,)`` -> ``(T+1, 4)``."""
    return rollout_fine(s0, u, dt, params, 1)


def step_np(s: np.ndarray, a: float, delta: float, dt: float, params: VehicleParams, *,
            libm: bool = True) -> np.ndarray:
    """:func:`step` in plain numpy on the host (no JAX dispatch, ~20x cheaper per call).

    ``s (4,)`` = (x m, y m, yaw rad, v m/s), ``a`` m/s², ``delta`` rad, ``dt`` s -> ``(4,)``.
    ``libm`` picks the transcendental functions: Python's ``math`` (C libm; the SUMO
    ego's integrator) or numpy's ufuncs (the planner's warm start). numpy's SIMD
    ``tan``/``arctan`` may differ from libm by an ulp, so each caller keeps its own to
    stay bit-identical with earlier runs; both agree with :func:`step` to ~1e-12.
    """
    tan, atan, sin, cos = (math.tan, math.atan, math.sin, math.cos) if libm else \
        (np.tan, np.arctan, np.sin, np.cos)
    x, y, yaw, v0 = s
    v_max = params.v_max

    def g(w: float) -> float:  # antiderivative of clip(w, 0, v_max)
        if w <= 0.0:
            return 0.0
        return 0.5 * w * w if w <= v_max else 0.5 * v_max * v_max + v_max * (w - v_max)

    v1 = v0 + a * dt
    small = abs(a) < _A_EPS
    dist = min(max(v0 + 0.5 * a * dt, 0.0), v_max) * dt if small else (g(v1) - g(v0)) / a
    beta = atan(params.l_r / (params.l_f + params.l_r) * tan(delta))
    dyaw = sin(beta) / params.l_r * dist
    chord = dist * np.sinc(dyaw / (2.0 * np.pi))  # np.sinc(z) = sin(pi z)/(pi z)
    ang = yaw + beta + 0.5 * dyaw
    return np.array([x + chord * cos(ang), y + chord * sin(ang), yaw + dyaw,
                     min(max(v1, 0.0), v_max)])
