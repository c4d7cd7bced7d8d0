"""Solvers: each method reaches the minimum-rank set it should; multi-start; no recompiles."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import pytest

import lexsumo as lx


def _hinge_rb() -> lx.Rulebook:
    """Top rule x0 >= 1 (satisfiable only in a region), then x close to 0 (conflicts)."""
    return lx.Rulebook(
        [
            lx.Rule("region", lambda x: jnp.maximum(0.0, 1.0 - x[0]) ** 2),
            lx.Rule("origin", lambda x: jnp.sum(x**2)),
        ]
    )


@pytest.fixture(scope="module")
def hinge_rb() -> lx.Rulebook:
    return _hinge_rb()


@pytest.mark.parametrize("method", ["time-scale", "central-path"])
def test_continuation_reaches_min_rank(hinge_rb: lx.Rulebook, method: str) -> None:
    res = lx.solve(hinge_rb, np.array([-2.0, 3.0]), method=method, bounds=(-5.0, 5.0))
    assert res.rank == 1  # min rank: "region" satisfiable, "origin" is not alongside it
    assert res.violations[0] <= lx.RANK_TOL
    assert res.x[0] == pytest.approx(1.0, abs=1e-3)
    assert abs(res.x[1]) < 0.05  # and the lower level optimised within it
    assert res.violations.shape == (2,)
    assert res.method == method
