"""Rules, rulebooks, rank/compare edge cases, the registry and rule validation."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import pytest

import lexsumo as lx
from lexsumo.core.rulebook import rank_of_levels, select_best


def _rb() -> lx.Rulebook:
    return lx.Rulebook(
        [
            lx.Rule("a", lambda x: jnp.maximum(0.0, x[0])),
            (lx.Rule("b", lambda x: x[1] ** 2), lx.Rule("c", lambda x: jnp.abs(x[0] - x[1]))),
            lx.Rule("d", lambda x: jnp.sum(x**2)),
        ]
    )


def test_structure_levels_and_names() -> None:
    rb = _rb()
    assert rb.names == ("a", "b", "c", "d")
    assert rb.levels == ((0,), (1, 2), (3,))
    assert rb.n_levels == 3 and rb.n_rules == 4
    v = rb.violations(np.array([2.0, -1.0]))
    np.testing.assert_allclose(v, [2.0, 1.0, 3.0, 5.0])
    np.testing.assert_allclose(rb.level_violations(v), [2.0, 4.0, 5.0])


def test_rank_all_satisfied_is_n_levels() -> None:
    rb = _rb()
    assert rb.rank(np.zeros(4)) == 3
    assert rb.rank([0.0, 0.0, 0.0, 1.0]) == 2
    assert rb.rank([1.0, 0.0, 0.0, 0.0]) == 0


def test_rank_equal_priority_level_sums() -> None:
    rb = _rb()
    # each of b, c below tol but their sum above it: the level is violated
    t = lx.RANK_TOL
    assert rb.rank([0.0, 0.6 * t, 0.6 * t, 0.0]) == 1
    assert rb.rank([0.0, 0.4 * t, 0.4 * t, 0.0]) == 3


def test_rank_value_at_tolerance_counts_as_satisfied() -> None:
    rb = _rb()
    t = lx.RANK_TOL
    assert rb.rank([t, 0.0, 0.0, 0.0]) == 3
    assert rb.rank([t * 1.0001, 0.0, 0.0, 0.0]) == 0
    assert rb.rank([0.5, 0.0, 0.0, 0.0], tol=1.0) == 3


def test_compare_lexicographic_ties_and_tolerance() -> None:
    rb = _rb()
    v = np.array([0.0, 1.0, 1.0, 9.0])
    w = np.array([0.0, 2.0, 0.5, 0.0])  # level 1: 2.0 vs 2.5 -> v better despite d
    assert rb.compare(v, w) == -1
    assert rb.compare(w, v) == 1
    assert rb.compare(v, v) == 0
    # equal-priority rules trade within the level: same level sums -> decided by d
    assert rb.compare([0, 1.5, 0.5, 1.0], [0, 0.5, 1.5, 2.0]) == -1
    # differences at or below tol are ties; above decide
    t = lx.RANK_TOL
    assert rb.compare([t, 0, 0, 5.0], [0, 0, 0, 5.0]) == 0
    assert rb.compare([0, 0, 0, 5.0], [2.0 * t, 0, 0, 0.0]) == -1
    # higher level dominates any lower amount
    assert rb.compare([1e-3, 0, 0, 0], [0, 1e6, 1e6, 1e6]) == 1


def test_rank_of_levels_batched_and_select_best() -> None:
    lv = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 3.0]])
    np.testing.assert_array_equal(rank_of_levels(lv), [1, 3, 0, 2])
    f = np.array([0.0, 5.0, 0.0, 0.0])
    assert int(select_best(lv, f)) == 1
    # tie on all levels within tol -> lower f, then lower index
    lv2 = np.array([[0.0, 1.0], [0.0, 1.0 + 1e-9], [0.0, 1.0]])
    assert int(select_best(lv2, np.array([3.0, 1.0, 1.0]))) == 1
    assert int(select_best(lv2, np.array([1.0, 1.0, 1.0]))) == 0
    # relative slack (lex-polish): 1.00005 ties with 1.0 at rel = 1e-4, the next level decides
    lv3 = np.array([[1.0, 5.0], [1.00005, 3.0], [1.0002, 1.0]])
    assert int(select_best(lv3, np.zeros(3))) == 0
    assert int(select_best(lv3, np.zeros(3), rel=1e-4)) == 1


def test_bad_rulebooks() -> None:
    f = lambda x: jnp.sum(x)  # noqa: E731
    with pytest.raises(ValueError, match="non-empty"):
        lx.Rulebook([])
    with pytest.raises(ValueError, match="level 1 is empty"):
        lx.Rulebook([lx.Rule("a", f), ()])
    with pytest.raises(ValueError, match="duplicate rule names"):
        lx.Rulebook([lx.Rule("a", f), lx.Rule("a", f)])
    with pytest.raises(ValueError, match="expected Rule"):
        lx.Rulebook([f])
    with pytest.raises(ValueError, match="Rule name"):
        lx.Rule("", f)
    with pytest.raises(ValueError, match="callable"):
        lx.Rule("a", 3.0)


def test_bad_violation_vectors() -> None:
    rb = _rb()
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 4\)"):
        rb.rank([0.0, 1.0])
    with pytest.raises(ValueError, match="NaN"):
        rb.compare([0, 0, 0, np.nan], [0, 0, 0, 0])


@pytest.mark.parametrize(
    ("fn", "match"),
    [
        (lambda x: -jnp.sum(x**2) - 1.0, "rule 'bad'.*>= 0"),
        (lambda x: jnp.log(-1.0 - jnp.sum(x**2)), "rule 'bad'.*finite"),
        (lambda x: x**2, r"rule 'bad' returned shape \(2,\), expected a scalar"),
        (lambda x: jnp.sum(x > 0), "rule 'bad' returned dtype .*int.*expected a floating"),
        (lambda x: jnp.all(x > 0), "rule 'bad' returned dtype bool"),
    ],
)
def test_check_rejects_bad_rules(fn, match) -> None:  # noqa: ANN001
    rb = lx.Rulebook([lx.Rule("ok", lambda x: jnp.sum(x**2)), lx.Rule("bad", fn)])
    with pytest.raises(ValueError, match=match):
        rb.check(np.array([1.0, 2.0]))


def test_registry_roundtrip_and_errors() -> None:
    name = "test_rulebook_quadratic"
    lx.register_rule(name, lambda centre=0.0: (lambda x: jnp.sum((x - centre) ** 2)))
    assert name in lx.rule_names()
    r = lx.get_rule(name, centre=1.0)
    assert r.name == name
    assert float(r(jnp.array([1.0, 3.0]))) == pytest.approx(4.0)
    with pytest.raises(ValueError, match="already registered"):
        lx.register_rule(name, lambda: (lambda x: x))
    lx.register_rule(name, lambda centre=0.0: (lambda x: jnp.sum(x - centre)), replace=True)
    with pytest.raises(ValueError, match=f"unknown rule 'test_rulebook_quadratc'.*{name}"):
        lx.get_rule("test_rulebook_quadratc")
    with pytest.raises(ValueError, match=f"rule '{name}': bad parameters"):
        lx.get_rule(name, radius=2.0)


def test_registry_decorator_and_data_rules() -> None:
    @lx.register_rule("test_rulebook_band", replace=True)
    def band(width: float = 1.0):  # noqa: ANN202
        return lambda x, d: jnp.maximum(0.0, jnp.abs(x[0] - d) - width) ** 2

    rb = lx.Rulebook([lx.get_rule("test_rulebook_band", width=0.5)])
    np.testing.assert_allclose(rb.violations(np.array([2.0]), data=jnp.asarray(0.0)), [2.25])


def test_prepare_transform_feeds_rules() -> None:
    rb = lx.Rulebook(
        [lx.Rule("first", lambda z: z[0]), lx.Rule("second", lambda z: z[1])],
        prepare=lambda x: jnp.stack([jnp.sum(x**2), jnp.sum(jnp.abs(x))]),
    )
    np.testing.assert_allclose(rb.violations(np.array([1.0, -2.0])), [5.0, 3.0])
    with pytest.raises(ValueError, match="prepare must be callable"):
        lx.Rulebook([lx.Rule("a", lambda z: z[0])], prepare=1)
