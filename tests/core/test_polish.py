"""lex-polish: the time-scale schedule plus a lexicographic (SQP-like) polish reaches the
optimum on the boundary of a satisfied higher rule, where plain time-scale stops short,
and is never lexicographically worse than its input."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import lexsumo as lx
from lexsumo.core.polish import PolishConfig, polish

BOX = (np.full(2, -5.0), np.full(2, 5.0))
X0 = np.array([-3.0, 0.5])
OPTS = {"max_iter": 30, "rho": 5.0}  # the planner's time-scale budget


@pytest.fixture(scope="module")
def hinge_rb() -> lx.Rulebook:
    """Top rule satisfied in the half-plane x0 + x1 <= 1 (a non-squared hinge); the lower
    rule wants (2, 2). Lexicographic optimum on the boundary: (-1/4, 5/4), lower = 6.75."""
    return lx.Rulebook([
        lx.Rule("half", lambda x: jnp.maximum(0.0, x[0] + x[1] - 1.0)),
        lx.Rule("far", lambda x: (x[0] - 2.0) ** 2 + 3.0 * (x[1] - 2.0) ** 2),
    ])


@pytest.fixture(scope="module")
def circle_rb() -> lx.Rulebook:
    """Top rule satisfied in the unit disc; optimum (3, 1)/√10, lower = (√10 - 1)²."""
    return lx.Rulebook([
        lx.Rule("disc", lambda x: jnp.maximum(0.0, x[0] ** 2 + x[1] ** 2 - 1.0)),
        lx.Rule("far", lambda x: (x[0] - 3.0) ** 2 + (x[1] - 1.0) ** 2),
    ])


def test_polish_reaches_boundary_optimum_time_scale_does_not(hinge_rb: lx.Rulebook) -> None:
    ts = lx.solve(hinge_rb, X0, method="time-scale", bounds=BOX, **OPTS)
    lp = lx.solve(hinge_rb, X0, method="lex-polish", bounds=BOX, **OPTS)
    assert ts.rank == lp.rank == 1
    assert lp.violations[0] <= lx.RANK_TOL
    assert abs(lp.violations[1] - 6.75) < 1e-4
    np.testing.assert_allclose(lp.x, [-0.25, 1.25], atol=1e-4)
    assert ts.violations[1] > 6.75 + 1e-3  # the known failure: stuck short of the boundary


def test_polish_curved_boundary(circle_rb: lx.Rulebook) -> None:
    """The Newton step on the Lagrangian's Hessian follows the curved boundary."""
    best = (np.sqrt(10.0) - 1.0) ** 2
    ts = lx.solve(circle_rb, X0, method="time-scale", bounds=BOX, **OPTS)
    lp = lx.solve(circle_rb, X0, method="lex-polish", bounds=BOX, **OPTS)
    assert lp.rank == 1 and lp.violations[0] <= lx.RANK_TOL
    assert ts.violations[1] > best * (1 + 1e-3)
    assert lp.violations[1] < best * (1 + 1e-5)
    np.testing.assert_allclose(lp.x, np.array([3.0, 1.0]) / np.sqrt(10.0), atol=1e-4)


def test_polish_slides_along_squared_hinge_to_the_corner() -> None:
    """Driving rules are squared hinges (zero gradient on their boundary). Top: stay in the
    disc |x| <= 1, squared; middle: x1 >= 0.5, squared (satisfiable on the disc); lower:
    linear pull to the right, 4 - x0. Optimum at the corner (√0.75, 0.5), 4 - √0.75."""
    rb = lx.Rulebook([
        lx.Rule("disc", lambda x: jnp.maximum(0.0, x[0] ** 2 + x[1] ** 2 - 1.0) ** 2),
        lx.Rule("up", lambda x: jnp.maximum(0.0, 0.5 - x[1]) ** 2),
        lx.Rule("right", lambda x: 4.0 - x[0]),
    ])
    x0 = np.array([-0.5, 0.9])
    ts = lx.solve(rb, x0, method="time-scale", bounds=BOX, **OPTS)
    lp = lx.solve(rb, x0, method="lex-polish", bounds=BOX, **OPTS)
    assert lp.rank == 2 and np.all(lp.violations[:2] <= lx.RANK_TOL)
    assert lp.violations[2] <= ts.violations[2]
    assert abs(lp.violations[2] - (4.0 - np.sqrt(0.75))) < 1e-3
    np.testing.assert_allclose(lp.x, [np.sqrt(0.75), 0.5], atol=2e-3)


def test_polish_unavoidable_top_violation_minimised_then_held() -> None:
    """An unavoidable top violation (least, 1, at x0 = 2): the polish keeps it within its
    relative cap (1 + polish_rel) and then improves the lower rule; lower = x0² + x1²
    cannot go below (2 - 0.01)² = 3.9601 with x0 within 0.01 of 2 (rel = 1e-4)."""
    rb = lx.Rulebook([lx.Rule("top", lambda x: (x[0] - 2.0) ** 2 + 1.0),
                      lx.Rule("low", lambda x: jnp.sum(x**2))])
    ts = lx.solve(rb, X0, method="time-scale", bounds=BOX, starts=4, **OPTS)
    lp = lx.solve(rb, X0, method="lex-polish", bounds=BOX, starts=4, **OPTS)
    assert lp.rank == 0
    assert lp.violations[0] <= ts.violations[0] * (1 + 1e-4) + 1e-12
    assert 3.96 - 1e-9 <= lp.violations[1] < min(ts.violations[1], 3.99)
    exact = lx.solve(rb, X0, method="lex-polish", bounds=BOX, starts=4, polish_rel=0.0, **OPTS)
    assert exact.violations[0] <= ts.violations[0] + 1e-12  # rel = 0: not even the slack


N_DIM, N_LV = 4, 3


def _levels(p: dict, z: jax.Array) -> jax.Array:
    """Random levels: squared hinges of convex-quadratic gaps (some satisfiable, some not),
    a quadratic bowl last; ``z (N_DIM,)`` in the unit box."""
    d = z[None, :] - p["c"]
    quad = jnp.einsum("ki,kij,kj->k", d, p["q"], d)
    return jnp.concatenate([jnp.maximum(0.0, quad[:-1] + p["b"][:-1]) ** 2, quad[-1:]])


@jax.jit
def _polish_random(p: dict, z0: jax.Array) -> jax.Array:
    cfg = PolishConfig(n_levels=N_LV, rel=0.0)
    return polish(lambda z: _levels(p, z), z0, jnp.zeros(N_DIM), jnp.ones(N_DIM), cfg)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 100_000))
def test_polish_never_worse_than_its_input(seed: int) -> None:
    """With polish_rel = 0, the output is lexicographically no worse than the input in the
    exact order where a satisfied level (<= RANK_TOL) counts as 0."""
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(N_LV, N_DIM, N_DIM)) * 0.5
    p = {"q": jnp.asarray(np.einsum("kij,klj->kil", a, a) + 0.1 * np.eye(N_DIM)),
         "c": jnp.asarray(rng.uniform(0.0, 1.0, size=(N_LV, N_DIM))),
         "b": jnp.asarray(rng.uniform(-0.3, 0.3, size=N_LV))}
    z0 = jnp.asarray(rng.uniform(0.0, 1.0, size=N_DIM))
    z = np.asarray(_polish_random(p, z0))
    assert np.all((z >= 0) & (z <= 1))

    def q(v: jax.Array) -> np.ndarray:
        v = np.asarray(v)
        return np.where(v <= lx.RANK_TOL, 0.0, v)

    out, inp = q(_levels(p, jnp.asarray(z))), q(_levels(p, z0))
    diff = np.flatnonzero(out != inp)
    assert diff.size == 0 or out[diff[0]] < inp[diff[0]], (out, inp)
    assert np.any(out != inp) or np.all(z == np.asarray(z0))  # moved only if it gained


@pytest.mark.parametrize("threads", [1, 2])
def test_polish_when_violated_polishes_only_a_violated_higher_level(
        hinge_rb: lx.Rulebook, threads: int) -> None:
    """polish_when = "violated": where the best start satisfies every level above the last
    (hinge: time-scale's end point is inside the half-plane) the result is time-scale's,
    unpolished; where one is violated (an unavoidable top rule) it is the full polish's.
    The same on one thread and with the starts split over two."""
    kw = {"bounds": BOX, "starts": 4, "threads": threads, **OPTS}
    ts = lx.solve(hinge_rb, X0, method="time-scale", **kw)
    lazy = lx.solve(hinge_rb, X0, method="lex-polish", polish_when="violated", **kw)
    assert ts.violations[0] <= lx.RANK_TOL
    np.testing.assert_array_equal(lazy.x, ts.x)
    assert lazy.violations[1] > 6.75 + 1e-3  # not polished
    rb = lx.Rulebook([lx.Rule("top", lambda x: (x[0] - 2.0) ** 2 + 1.0),
                      lx.Rule("low", lambda x: jnp.sum(x**2))])
    full = lx.solve(rb, X0, method="lex-polish", **kw)
    lazy = lx.solve(rb, X0, method="lex-polish", polish_when="violated", **kw)
    np.testing.assert_array_equal(lazy.x, full.x)
    assert lazy.violations[1] < lx.solve(rb, X0, method="time-scale", **kw).violations[1]


def test_polish_options_validated(hinge_rb: lx.Rulebook) -> None:
    with pytest.raises(ValueError, match="polish_iters"):
        lx.solve(hinge_rb, X0, method="lex-polish", bounds=BOX, polish_iters=0)
    with pytest.raises(ValueError, match="polish_starts"):
        lx.solve(hinge_rb, X0, method="lex-polish", bounds=BOX, polish_starts=0)
    with pytest.raises(ValueError, match="polish_rel"):
        lx.solve(hinge_rb, X0, method="lex-polish", bounds=BOX, polish_rel=-1.0)
    with pytest.raises(ValueError, match="option polish_when: expected one of always, "
                                         "violated, got 'never'"):
        lx.solve(hinge_rb, X0, method="lex-polish", bounds=BOX, polish_when="never")
    with pytest.raises(ValueError, match="unknown option"):
        lx.solve(hinge_rb, X0, method="time-scale", bounds=BOX, polish_iters=3)
