"""lex-polish: the time-scale schedule plus a lexicographic polish reaches the optimum on the
boundary of a satisfied higher rule, where plain time-scale stops short."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import pytest

import lexsumo as lx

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


def test_polish_curved_boundary_within_tolerance(circle_rb: lx.Rulebook) -> None:
    best = (np.sqrt(10.0) - 1.0) ** 2
    ts = lx.solve(circle_rb, X0, method="time-scale", bounds=BOX, **OPTS)
    lp = lx.solve(circle_rb, X0, method="lex-polish", bounds=BOX, **OPTS)
    assert lp.rank == 1 and lp.violations[0] <= lx.RANK_TOL
    assert lp.violations[1] <= ts.violations[1] + 1e-12
    assert lp.violations[1] < best * (1 + 1e-3)


def test_polish_unavoidable_top_violation_not_worse() -> None:
    """An unavoidable top violation (least at x0 = 2): the polish keeps it and improves the
    lower rule; never lexicographically worse than time-scale."""
    rb = lx.Rulebook([lx.Rule("top", lambda x: (x[0] - 2.0) ** 2 + 1.0),
                      lx.Rule("low", lambda x: jnp.sum(x**2))])
    ts = lx.solve(rb, X0, method="time-scale", bounds=BOX, **OPTS)
    lp = lx.solve(rb, X0, method="lex-polish", bounds=BOX, starts=4, **OPTS)
    assert lp.rank == 0
    assert rb.compare(lp.violations, ts.violations) <= 0
    assert abs(lp.violations[0] - 1.0) < 1e-6 and lp.violations[1] < 4.0 + 1e-3


def test_polish_options_validated(hinge_rb: lx.Rulebook) -> None:
    with pytest.raises(ValueError, match="polish_iters"):
        lx.solve(hinge_rb, X0, method="lex-polish", bounds=BOX, polish_iters=0)
    with pytest.raises(ValueError, match="unknown option"):
        lx.solve(hinge_rb, X0, method="time-scale", bounds=BOX, polish_iters=3)
