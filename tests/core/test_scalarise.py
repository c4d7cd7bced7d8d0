"""Scalarisations: Proposition 1 (property test), DWS counter-example, numerics, gradients."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import lexsumo as lx
from lexsumo.core.scalarise import (
    candidate,
    candidate_diff,
    candidate_raw,
    dws_reward,
    level_weights,
    weighted_sum,
)

N = 8
# violations on a grid (values 0 or k/100 up to 1e3) so differences are >= 0.01
viol = st.lists(
    st.one_of(st.just(0.0), st.integers(1, 100_000).map(lambda k: k / 100.0)),
    min_size=N,
    max_size=N,
)


def _lex(v: np.ndarray, w: np.ndarray) -> int:
    for a, b in zip(v, w, strict=True):
        if a != b:
            return -1 if a < b else 1
    return 0


def _lam_star(v: np.ndarray, w: np.ndarray) -> float:
    """λ above which Σ λ^-i (v_i - w_i) has the sign of the first nonzero difference."""
    d = v - w
    nz = np.flatnonzero(d)
    return 1.0 + np.abs(d).max() / abs(d[nz[0]]) if nz.size else 1.0


@settings(max_examples=300, deadline=None)
@given(viol, viol, st.integers(0, N - 1))
def test_candidate_order_agrees_with_lexicographic_for_large_lambda(a, b, share) -> None:
    v, w = np.asarray(a), np.asarray(b)
    w[:share] = v[:share]  # many pairs tie on the top levels and differ low down
    lex = _lex(v, w)
    lam_star = _lam_star(v, w)
    for lam in (2.0 * lam_star, 1e3 * lam_star, 1e8):
        if lam < lam_star * 1.0001:
            continue
        d = float(candidate_diff(v, w, lam))
        assert np.sign(d) == lex, (lam, d)
    # up to 1e8 with N = 8 nothing overflows and the normalised value is finite
    assert np.isfinite(candidate(v, 1e8)) and np.isfinite(candidate(w, 1e8))
    if v[0] != w[0]:  # the scalar itself orders pairs that differ at the top
        assert np.sign(candidate(v, 1e8) - candidate(w, 1e8)) == lex


def test_candidate_is_the_normalised_paper_function() -> None:
    lv = np.array([0.5, 2.0, 0.0, 3.0])
    for lam in (0.5, 3.0, 10.0):
        np.testing.assert_allclose(candidate(lv, lam) * lam**4, candidate_raw(lv, lam))
    w = level_weights(1e8, N)
    assert w[0] == 1.0 and w[-1] == pytest.approx(1e-56) and np.all(w > 0)


def test_small_lambda_trades_levels_off() -> None:
    # with λ small the candidate prefers the lexicographically worse vector
    v, w = np.array([0.1, 100.0]), np.array([0.0, 200.0])
    assert _lex(w, v) == -1
    assert candidate_diff(w, v, 2.0) > 0  # λ = 2: still a trade-off
    assert candidate_diff(w, v, _lam_star(w, v) * 1.01) < 0


def test_dws_appendix_counterexample() -> None:
    """Both decisions violate levels α < β (1 < α < β < N); x is lexicographically better
    (smaller violation at α) but much worse at β, and DWS prefers y."""
    n, alpha, beta = 5, 2, 3
    vx, vy = np.zeros(n), np.zeros(n)
    vx[alpha], vy[alpha] = 1.0, 1.2  # violated: the sigmoid steps are ~0 for both
    vx[beta], vy[beta] = 2.0, 1.0
    rb = lx.Rulebook([lx.Rule(f"r{i}", lambda x: x[0]) for i in range(n)])
    assert rb.compare(vx, vy) == -1  # x ≺ y
    assert dws_reward(vx) < dws_reward(vy)  # DWS ranks y above x
    lam = 10.0 * _lam_star(vx, vy)
    assert candidate_diff(vx, vy, lam) < 0  # the candidate agrees with the rulebook


def test_dws_mapping_and_weighted_sum() -> None:
    sat = dws_reward(np.zeros(3))
    assert dws_reward(np.array([0.0, 0.0, 1.0])) < sat
    # violating the top level costs more than violating all lower ones (a = 2)
    assert dws_reward(np.array([1.0, 0.0, 0.0])) < dws_reward(np.array([0.0, 1.0, 1.0]))
    assert weighted_sum(np.array([1.0, 2.0])) == 3.0
    assert weighted_sum(np.array([1.0, 2.0]), np.array([2.0, 0.5])) == 3.0


def test_gradients_agree_with_finite_differences() -> None:
    rb = lx.Rulebook(
        [
            lx.Rule("a", lambda x: jnp.maximum(0.0, 1.0 - x[0]) ** 2),
            (lx.Rule("b", lambda x: jnp.sin(x[1]) ** 2), lx.Rule("c", lambda x: x[0] ** 4)),
            lx.Rule("d", lambda x: jnp.sum((x - 2.0) ** 2)),
        ]
    )
    lm = jnp.asarray(rb.level_matrix)

    def f(x, lam):  # noqa: ANN001, ANN202
        return candidate(rb.eval_jax(x, None) @ lm, lam)

    g = jax.jit(jax.grad(f))
    f = jax.jit(f)
    rng = np.random.default_rng(3)
    for lam in (1.0, 7.0, 1e3):
        x = rng.normal(size=2)
        ga = np.asarray(g(jnp.asarray(x), lam))
        h = 1e-6
        fd = np.array(
            [(f(x + h * e, lam) - f(x - h * e, lam)) / (2 * h) for e in np.eye(2)], dtype=float
        )
        np.testing.assert_allclose(ga, fd, rtol=1e-6, atol=1e-9)
