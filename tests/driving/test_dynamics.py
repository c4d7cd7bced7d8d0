"""Kinematic bicycle (Kong et al. 2015): exact integration, saturation, bounds, gradients."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import lexsumo  # noqa: F401  (float64)
from lexsumo.driving.dynamics import (
    VehicleParams,
    input_bounds,
    rollout,
    rollout_fine,
    slip_angle,
    step,
    step_np,
)

P = VehicleParams()


def _ode(s: np.ndarray, a: float, delta: float, p: VehicleParams) -> np.ndarray:
    """Kong et al. 2015 Eq. 1 (speed saturated to [0, v_max])."""
    beta = np.arctan(p.l_r / (p.l_f + p.l_r) * np.tan(delta))
    x, y, yaw, v = s
    vd = a if (0.0 < v < p.v_max or (v <= 0 and a > 0) or (v >= p.v_max and a < 0)) else 0.0
    return np.array([v * np.cos(yaw + beta), v * np.sin(yaw + beta), v / p.l_r * np.sin(beta), vd])


def _rk4(s0: np.ndarray, u: np.ndarray, dt: float, p: VehicleParams, n: int = 200) -> np.ndarray:
    s = np.array(s0, float)
    out = [s.copy()]
    h = dt / n
    for a, d in u.reshape(-1, 2):
        for _ in range(n):
            k1 = _ode(s, a, d, p)
            k2 = _ode(s + 0.5 * h * k1, a, d, p)
            k3 = _ode(s + 0.5 * h * k2, a, d, p)
            k4 = _ode(s + h * k3, a, d, p)
            s = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            s[3] = min(max(s[3], 0.0), p.v_max)
        out.append(s.copy())
    return np.array(out)


@pytest.mark.parametrize(
    "u",
    [
        [1.0, 0.2, -2.0, -0.3, 0.5, 0.05],
        [0.0, 0.0, 0.0, 0.4, 3.0, -0.5],
        [-4.5, 0.1, -4.5, -0.1, -4.5, 0.0],  # stops within the horizon: no reversing
    ],
)
def test_rollout_matches_fine_rk4_of_the_ode(u: list[float]) -> None:
    s0 = np.array([1.0, -2.0, 0.3, 8.0])
    exact = np.asarray(rollout(s0, np.array(u), 0.5, P))
    ref = _rk4(s0, np.array(u), 0.5, P)
    assert exact.shape == (4, 4)
    np.testing.assert_allclose(exact, ref, atol=2e-4)


def test_straight_line_and_constant_acceleration() -> None:
    s = np.asarray(step(jnp.array([0.0, 0.0, 0.0, 10.0]), 2.0, 0.0, 0.5, P))
    np.testing.assert_allclose(s, [10.0 * 0.5 + 0.5 * 2.0 * 0.25, 0.0, 0.0, 11.0], atol=1e-12)


def test_braking_stops_and_never_reverses() -> None:
    s = np.asarray(step(jnp.array([0.0, 0.0, 0.0, 3.0]), -4.5, 0.0, 2.0, P))
    assert s[3] == 0.0
    np.testing.assert_allclose(s[0], 3.0**2 / (2 * 4.5), atol=1e-12)


def test_speed_saturates_at_v_max() -> None:
    s = np.asarray(step(jnp.array([0.0, 0.0, 0.0, P.v_max - 1.0]), 2.0, 0.0, 1.0, P))
    assert s[3] == P.v_max
    # 0.5 s to reach v_max (covering v_max*0.5 - 0.25), then 0.5 s at v_max
    np.testing.assert_allclose(s[0], (P.v_max - 1.0) * 0.5 + 0.25 + 0.5 * P.v_max, atol=1e-12)


def test_constant_steering_drives_a_circle_of_radius_lr_over_sin_beta() -> None:
    delta = 0.3
    radius = P.l_r / np.sin(float(slip_angle(delta, P)))
    circumference = 2 * np.pi * radius
    v = 5.0
    s = np.asarray(step(jnp.array([0.0, 0.0, 0.0, v]), 0.0, delta, circumference / v, P))
    np.testing.assert_allclose(s[:2], [0.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(s[2], 2 * np.pi, atol=1e-9)


def test_substeps_sample_the_same_trajectory() -> None:
    s0 = jnp.array([0.0, 0.0, 0.1, 7.0])
    u = jnp.array([1.0, 0.3, -3.0, -0.2, 0.0, 0.1])
    coarse = np.asarray(rollout(s0, u, 0.5, P))
    fine = np.asarray(rollout_fine(s0, u, 0.5, P, substeps=5))
    assert fine.shape == (16, 4)
    np.testing.assert_allclose(fine[::5], coarse, atol=1e-12)


def test_gradient_matches_finite_differences_and_is_finite_at_zero_steering() -> None:
    s0 = jnp.array([0.0, 0.0, 0.0, 6.0])

    @jax.jit
    def f(u: jnp.ndarray) -> jnp.ndarray:
        tr = rollout_fine(s0, u, 0.5, P, 5)
        return jnp.sum(tr[:, 1] ** 2) + jnp.sum(tr[:, 0])

    grad = jax.jit(jax.grad(f))
    for u in (jnp.zeros(6), jnp.array([1.0, 0.2, -1.0, -0.1, 0.5, 0.3])):
        g = np.asarray(grad(u))
        assert np.isfinite(g).all()
        eps = 1e-6
        fd = [(f(u + eps * e) - f(u - eps * e)) / (2 * eps) for e in jnp.eye(6)]
        np.testing.assert_allclose(g, np.asarray(fd), rtol=1e-5, atol=1e-6)


def test_input_bounds_interleave_accel_and_steering() -> None:
    lo, hi = input_bounds(3, P)
    np.testing.assert_array_equal(lo, [P.a_min, -P.delta_max] * 3)
    np.testing.assert_array_equal(hi, [P.a_max, P.delta_max] * 3)


def test_vehicle_params_validation() -> None:
    with pytest.raises(ValueError, match="unknown key 'wheelbase'"):
        VehicleParams.from_dict({"wheelbase": 2.7})
    with pytest.raises(ValueError, match="vehicle.a_min"):
        VehicleParams(a_min=1.0)
    with pytest.raises(ValueError, match="vehicle.length"):
        VehicleParams(length=-1.0)
    assert VehicleParams.from_dict({"mass": 1200}).mass == 1200.0
    with pytest.raises(ValueError, match="substeps"):
        rollout_fine(jnp.zeros(4), jnp.zeros(2), 0.5, P, 0)


@pytest.mark.parametrize("libm", [True, False])
def test_numpy_step_matches_jax_step(libm: bool) -> None:
    """step_np is the host twin of step: same state on random inputs (both trig sets),
    including |a| below the midpoint-rule threshold, standstill and v_max saturation."""
    rng = np.random.default_rng(0)
    for p in (P, VehicleParams(l_f=1.1, l_r=1.6, v_max=13.9)):
        for _ in range(200):
            s = np.array([*rng.normal(0, 50, 2), rng.uniform(-4, 4),
                          rng.choice([0.0, rng.uniform(0, 22)])])
            a = float(rng.choice([0.0, 1e-5, -1e-5, rng.uniform(-6, 3)]))
            d, dt = float(rng.uniform(-0.5, 0.5)), float(rng.choice([0.1, 0.5]))
            got = step_np(s, a, d, dt, p, libm=libm)
            assert got.shape == (4,)
            np.testing.assert_allclose(got, np.asarray(step(s, a, d, dt, p)), rtol=0, atol=1e-11)
