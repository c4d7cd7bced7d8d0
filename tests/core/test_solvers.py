"""Solvers: each method reaches the minimum-rank set it should; multi-start; no recompiles;
bad input. Rulebooks are module-scoped so every jitted solver compiles once."""

from __future__ import annotations

from typing import NamedTuple

import jax.numpy as jnp
import numpy as np
import pytest

import lexsumo as lx

BOX = (np.full(2, -5.0), np.full(2, 5.0))
X0 = np.array([-2.0, 3.0])


@pytest.fixture(scope="module")
def region_rb() -> lx.Rulebook:
    """Top rule satisfiable only for x0 >= 1; the lower rule wants x = 0 (conflict).
    Minimum rank 1; lexicographic optimum (1, 0)."""
    return lx.Rulebook(
        [
            lx.Rule("region", lambda x: jnp.maximum(0.0, 1.0 - x[0]) ** 2),
            lx.Rule("origin", lambda x: jnp.sum(x**2)),
        ]
    )


@pytest.fixture(scope="module")
def unsat_rb() -> lx.Rulebook:
    """Unsatisfiable top rule (>= 1 everywhere, least at x0 = 2), conflicting lower rule.
    Minimum rank 0; lexicographic optimum (2, 0)."""
    return lx.Rulebook(
        [
            lx.Rule("top", lambda x: (x[0] - 2.0) ** 2 + 1.0),
            lx.Rule("low", lambda x: jnp.sum(x**2)),
        ]
    )


def _pull(c: float):  # noqa: ANN202
    return lambda x: (x[0] - c) ** 2 + 0.1 * x[1] ** 2


@pytest.mark.parametrize("method", ["time-scale", "central-path", "preemptive"])
def test_continuation_and_preemptive_reach_min_rank(region_rb, method) -> None:  # noqa: ANN001
    res = lx.solve(region_rb, X0, method=method, bounds=BOX)
    assert res.rank == 1
    assert res.violations[0] <= lx.RANK_TOL
    assert res.x[0] == pytest.approx(1.0, abs=1e-3)
    assert abs(res.x[1]) < 0.5  # the lower level is optimised inside the top level's set
    assert res.violations.shape == (2,) and res.method == method


def test_central_path_solves_lower_level_to_stationarity(region_rb) -> None:  # noqa: ANN001
    res = lx.solve(region_rb, X0, method="central-path", bounds=BOX)
    assert res.converged
    np.testing.assert_allclose(res.x, [1.0, 0.0], atol=1e-4)
    assert res.lam == pytest.approx(1e8)


@pytest.mark.parametrize("method", ["weighted-sum", "dws"])
def test_scalarisations_miss_the_min_rank_decision(region_rb, method) -> None:  # noqa: ANN001
    res = lx.solve(region_rb, X0, method=method, bounds=BOX)
    assert res.rank == 0  # traded the top rule off against the lower one
    assert res.violations[0] > 1e-3
    ts = lx.solve(region_rb, X0, method="time-scale", bounds=BOX)
    assert region_rb.compare(ts.violations, res.violations) == -1


@pytest.mark.parametrize("method", ["time-scale", "central-path", "preemptive"])
def test_unsatisfiable_top_rule(unsat_rb, method) -> None:  # noqa: ANN001
    res = lx.solve(unsat_rb, X0, method=method, bounds=BOX)
    assert res.rank == 0
    tol = 1e-3 if method == "preemptive" else 1e-5  # preemptive relaxes by tol_rel
    assert res.violations[0] == pytest.approx(1.0, abs=tol)  # top minimised first
    assert res.x[0] == pytest.approx(2.0, abs=np.sqrt(tol) + 1e-3)
    assert abs(res.x[1]) < 0.5
    ws = lx.solve(unsat_rb, X0, method="weighted-sum", bounds=BOX)
    assert unsat_rb.compare(res.violations, ws.violations) == -1
    assert ws.x[0] == pytest.approx(1.0, abs=1e-3)  # the weighted sum compromises


def test_equal_priority_level_sums_instead_of_ordering() -> None:
    a, b = lx.Rule("a", _pull(1.0)), lx.Rule("b", _pull(-1.0))
    tail = lx.Rule("tail", lambda x: (x[1] - 1.0) ** 2)
    tied = lx.solve(lx.Rulebook([(a, b), tail]), X0, method="time-scale", bounds=BOX)
    ordered = lx.solve(lx.Rulebook([a, b, tail]), X0, method="time-scale", bounds=BOX)
    assert tied.x[0] == pytest.approx(0.0, abs=1e-3)  # a + b is least halfway
    assert ordered.x[0] == pytest.approx(1.0, abs=1e-2)  # a first, b only inside a's optimum
    assert tied.rank == 0 and ordered.rank == 1


@pytest.fixture(scope="module")
def well_rb() -> lx.Rulebook:
    """Double well: the top rule is satisfiable only near x0 = -1; a violated local
    minimum near x0 = +1 traps descent from the right. Minimum rank 1."""

    def well(x):  # noqa: ANN001, ANN202
        g = (x[0] ** 2 - 1.0) ** 2 + 0.3 * x[0] - 0.1 + 0.5 * x[1] ** 2
        return jnp.maximum(0.0, g) ** 2

    return lx.Rulebook(
        [lx.Rule("well", well), lx.Rule("right", lambda x: jnp.sum((x - jnp.array([2.0, 0])) ** 2))]
    )


def test_nonconvex_needs_multistart(well_rb) -> None:  # noqa: ANN001
    box = (np.full(2, -2.5), np.full(2, 2.5))
    x0 = np.array([1.2, 0.3])
    one = lx.solve(well_rb, x0, bounds=box)
    many = lx.solve(well_rb, x0, bounds=box, starts=8, seed=1)
    again = lx.solve(well_rb, x0, bounds=box, starts=8, seed=1)
    assert one.rank == 0  # stuck in the violated well
    assert many.rank == 1 and many.x[0] < 0
    assert many.x_all.shape == (8, 2) and many.violations_all.shape == (8, 2)
    np.testing.assert_allclose(many.x_all[0], one.x, atol=1e-6)  # start 0 is x0 itself
    assert many.rank_all[many.best_start] == many.rank == many.rank_all.max()
    np.testing.assert_array_equal(many.x, again.x)  # deterministic given seed
    assert np.all(many.x_all >= box[0]) and np.all(many.x_all <= box[1])


def test_solver_takes_several_given_starts(well_rb) -> None:  # noqa: ANN001
    box = (np.full(2, -2.5), np.full(2, 2.5))
    solver = lx.make_solver(well_rb, "time-scale", 2, starts=4)
    x0 = np.array([1.2, 0.3])
    one = solver(x0, *box, seed=1)
    x1 = np.array([-1.0, 0.0])
    two = solver(np.array([x0, x1]), *box, seed=1)  # start 1 given
    np.testing.assert_array_equal(two.x_all[0], one.x_all[0])  # start 0 unchanged
    np.testing.assert_array_equal(two.x_all[2:], one.x_all[2:])  # the same random starts
    alone = lx.make_solver(well_rb, "time-scale", 2)(x1, *box)
    np.testing.assert_allclose(two.x_all[1], alone.x, atol=1e-12)  # solved from x1
    assert not np.allclose(one.x_all[1], two.x_all[1])
    with pytest.raises(ValueError, match=r"x0: expected shape \(2,\) or \(m <= 4, 2\)"):
        solver(np.zeros((5, 2)), *box)


@pytest.mark.parametrize("method", ["time-scale", "lex-polish"])
def test_starts_split_over_threads_give_the_same_result(well_rb, method) -> None:  # noqa: ANN001
    """5 starts on 2 threads (chunks of 3 and 2) and on 3: every start's descent, the
    selection and lex-polish's polish equal the one-call solve."""
    box = (np.full(2, -2.5), np.full(2, 2.5))
    x0 = np.array([[1.2, 0.3], [-0.4, 1.0]])
    ref = lx.make_solver(well_rb, method, 2, starts=5)(x0, *box, seed=3)
    for threads in (2, 3):
        split = lx.make_solver(well_rb, method, 2, starts=5, threads=threads)
        assert split.threads == threads
        res = split(x0, *box, seed=3)
        np.testing.assert_array_equal(res.x_all, ref.x_all)
        np.testing.assert_array_equal(res.violations_all, ref.violations_all)
        assert (res.best_start, res.rank, res.iterations) == (ref.best_start, ref.rank,
                                                               ref.iterations)
        np.testing.assert_array_equal(res.x, ref.x)
    assert lx.make_solver(well_rb, method, 2, starts=2, threads=8).threads == 2  # <= starts
    with pytest.raises(ValueError, match=r"threads: expected an integer >= 1, got 0"):
        lx.make_solver(well_rb, method, 2, starts=2, threads=0)


def test_keep_start_never_ends_worse_than_the_start() -> None:
    """At λ0 = 1 the lower rule pulls the descent out of the top rule's set; with a short
    budget it ends there (rank 0) although the start satisfied the top rule (rank 1);
    keep_start returns the start instead. lam0_starts solves each point from every λ0."""
    rb = lx.Rulebook([lx.Rule("box", lambda x: jnp.maximum(0.0, jnp.abs(x[0]) - 1.0) ** 2),
                      lx.Rule("far", lambda x: (x[0] - 5.0) ** 2 + x[1] ** 2)])
    box, x0 = (np.full(2, -10.0), np.full(2, 10.0)), np.zeros(2)
    plain = lx.make_solver(rb, "time-scale", 2, max_iter=2)(x0, *box)
    kept = lx.make_solver(rb, "time-scale", 2, max_iter=2, keep_start=True)(x0, *box)
    assert plain.rank == 0 and plain.x[0] > 1.0
    assert kept.rank == 1 and np.array_equal(kept.x, x0)
    two = lx.make_solver(rb, "time-scale", 2, starts=4, max_iter=2, lam0_starts=[1.0, 1e6])
    res = two(x0, *box, seed=2)
    pts = two._points(np.tile(x0, (4, 1)), 1, *box, 2)[0]  # the given row, padded to K
    np.testing.assert_array_equal(pts[:2], pts[2:])
    assert res.rank_all[0] == 0 and res.rank_all[2] == 1  # λ0 = 1e6 holds the box
    split = lx.make_solver(rb, "time-scale", 2, starts=4, max_iter=2, lam0_starts=[1.0, 1e6],
                           threads=2)(x0, *box, seed=2)
    np.testing.assert_array_equal(split.x_all, res.x_all)
    with pytest.raises(ValueError, match="option lam0_starts: starts = 3 is not a multiple"):
        lx.make_solver(rb, "time-scale", 2, starts=3, lam0_starts=[1.0, 10.0])
    with pytest.raises(ValueError, match="option lam0_starts: expected a list of numbers"):
        lx.make_solver(rb, "time-scale", 2, starts=2, lam0_starts=[1.0, -1.0])
    with pytest.raises(ValueError, match="option keep_start: expected true or false"):
        lx.make_solver(rb, "time-scale", 2, keep_start=1)


class Shift(NamedTuple):
    c: jnp.ndarray  # (2,)
    w: jnp.ndarray  # ()


def test_solver_compiles_once_across_data_and_values() -> None:
    rb = lx.Rulebook(
        [
            lx.Rule("band", lambda x, d: jnp.maximum(0.0, jnp.abs(x[0] - d.c[0]) - d.w) ** 2),
            lx.Rule("pull", lambda x, d: (x[0] - d.c[0] - 10.0) ** 2 + (x[1] - d.c[1]) ** 2),
        ]
    )
    solver = lx.make_solver(rb, "time-scale", n_dim=2, starts=4)
    seen = []
    for k in range(4):
        d = Shift(c=np.array([k, -k], dtype=float), w=np.float64(0.5 + k))
        lo, hi = np.full(2, -5.0 - k), np.full(2, 5.0 + k)
        res = solver(np.array([k, 1.0]), lo, hi, data=d, seed=k)
        seen.append(res.x.copy())
        assert res.rank == 1 and res.x[0] == pytest.approx(k + 0.5 + k, abs=1e-3)
    assert solver.n_traces == 1
    assert solver._fn._cache_size() == 1
    assert len({tuple(np.round(x, 6)) for x in seen}) == 4  # the values did change
    # solve() reuses one cached Solver per configuration
    for k in range(3):
        lx.solve(rb, np.array([0.0, k]), data=Shift(np.zeros(2), np.float64(1.0)))
    assert len(rb._solver_cache) == 1
    assert next(iter(rb._solver_cache.values())).n_traces == 1


def test_given_start_rows_coming_and_going_never_recompile() -> None:
    """x0 with 1..K rows is one compile (the rows padded, their number traced), and the
    starts are those of the rows alone: the given rows, then the seed's draws."""
    from lexsumo.core.startset import start_points

    rb = lx.Rulebook([lx.Rule("a", lambda x: jnp.maximum(0.0, x[0] + x[1] - 1.0) ** 2),
                      lx.Rule("b", lambda x: (x[0] - 2.0) ** 2 + (x[1] - 2.0) ** 2)])
    lo, hi = np.full(2, -3.0), np.full(2, 3.0)
    given = np.array([[0.5, 0.5], [-1.0, 2.0], [2.0, -2.0]])
    for threads in (1, 2):
        solver = lx.make_solver(rb, "time-scale", n_dim=2, starts=4, threads=threads)
        for m in (1, 3, 2):
            res = solver(given[:m], lo, hi, seed=5)
            assert np.isfinite(res.x).all()
        assert solver.n_traces == 1
    padded = np.zeros((4, 2))
    padded[:3] = given
    for m in (1, 2, 3, 4):
        rows = given[:m] if m < 4 else np.vstack([given, [[0.1, 0.2]]])
        padded[:m] = rows
        np.testing.assert_array_equal(start_points(padded, lo, hi, 5, 4, 1.0, m),
                                      start_points(rows, lo, hi, 5, 4, 1.0))


def test_history_records_lambda_f_rank(region_rb) -> None:  # noqa: ANN001
    res = lx.solve(region_rb, X0, bounds=BOX, history=True, lam0=2.0, rho=1.5)
    h = res.history
    assert set(h) == {"lam", "f", "rank"}
    assert len(h["lam"]) == len(h["f"]) == len(h["rank"]) == res.iterations
    assert h["lam"][0] == 2.0 and h["lam"][1] == 3.0
    assert np.all(np.diff(h["lam"]) >= 0) and h["lam"][-1] <= 1e8
    assert h["rank"][0] == 0 and h["rank"][-1] == 1
    assert lx.solve(region_rb, X0, bounds=BOX).history is None


@pytest.mark.parametrize(
    ("fn", "match"),
    [
        (lambda x: -jnp.sum(x**2) - 1.0, "rule 'bad'.*expected a violation >= 0"),
        (lambda x: jnp.sqrt(-1.0 - x[0] ** 2), "rule 'bad'.*expected a finite"),
        (lambda x: x, r"rule 'bad' returned shape \(2,\)"),
        (lambda x: jnp.sum(x > 0), "rule 'bad' returned dtype"),
    ],
)
def test_solve_rejects_bad_rules(fn, match) -> None:  # noqa: ANN001
    rb = lx.Rulebook([lx.Rule("ok", lambda x: jnp.sum(x**2)), lx.Rule("bad", fn)])
    with pytest.raises(ValueError, match=match):
        lx.solve(rb, X0)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"method": "newton"}, "method: unknown 'newton'; expected one of central-path"),
        ({"lam0": 0.0}, "option lam0: expected a number > 0"),
        ({"lam0": -1.0}, "option lam0"),
        ({"rho": 1.0}, "option rho: expected a number > 1"),
        ({"rho": 0.5, "method": "central-path"}, "option rho"),
        ({"bounds": (np.array([1.0, 0.0]), np.array([0.0, 1.0]))}, r"lo\[0\] = 1.0 > hi\[0\]"),
        ({"bounds": (np.zeros(3), np.ones(3))}, r"bounds lo: expected shape \(2,\)"),
        ({"bounds": (0.0,)}, "bounds: expected a pair"),
        ({"starts": 0}, "starts: expected an integer >= 1"),
        ({"max_iter": 0}, "option max_iter"),
        ({"foo": 1}, "unknown option"),
        ({"method": "weighted-sum", "weights": [1.0]}, "option weights: expected 2"),
        ({"schedule": "cosine"}, "option schedule"),
    ],
)
def test_bad_solver_input(region_rb, kwargs, match) -> None:  # noqa: ANN001
    with pytest.raises(ValueError, match=match):
        lx.solve(region_rb, X0, **kwargs)


def test_bad_x0_and_rulebook(region_rb) -> None:  # noqa: ANN001
    with pytest.raises(ValueError, match="x0: expected a non-empty 1-D"):
        lx.solve(region_rb, np.zeros((2, 2)))
    with pytest.raises(ValueError, match="rulebook: expected a lexsumo.Rulebook"):
        lx.solve([lx.Rule("a", lambda x: x[0])], X0)
    solver = lx.make_solver(region_rb, "time-scale", n_dim=2)
    with pytest.raises(ValueError, match=r"x0: expected shape \(2,\)"):
        solver(np.zeros(3))
    with pytest.raises(ValueError, match="n_dim"):
        lx.make_solver(region_rb, "time-scale", n_dim=0)


def test_bench_solvers_rows_and_json(tmp_path, monkeypatch) -> None:  # noqa: ANN001
    import json
    from types import SimpleNamespace

    import lexsumo.bench.solvers as bench
    from lexsumo.bench.problems import region_case

    monkeypatch.setattr(bench, "CONFIGS", [bench.CONFIGS[0]])
    monkeypatch.setattr(bench, "all_cases", lambda: [region_case()])
    out = tmp_path / "rows.json"
    assert bench.main(SimpleNamespace(json=str(out), quick=True)) == 0
    rows = json.loads(out.read_text())
    assert {(r["method"], r["starts"]) for r in rows} == {("time-scale", 1), ("time-scale", 16)}
    keys = {"method", "case", "starts", "median_ms", "p99_ms", "min_rank_share"}
    for r in rows:
        assert keys <= set(r) and r["case"] == "region-2d"
        assert r["min_rank_share"] == 1.0 and r["median_ms"] > 0
