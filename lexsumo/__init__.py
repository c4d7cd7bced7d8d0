"""lexsumo: rulebook continuation planning inside Eclipse SUMO.

The top level exposes the generic rulebook/solver layer (no driving, no SUMO)::

    import lexsumo as lx
    rb = lx.Rulebook([lx.Rule("a", fa), (lx.Rule("b", fb), lx.Rule("c", fc))])
    res = lx.solve(rb, x0, method="time-scale", bounds=(lo, hi), starts=16, seed=0)
"""

from lexsumo import _config  # noqa: F401  (float64 before any JAX array exists)

__version__ = "0.1.0"

from lexsumo.core.rulebook import (  # noqa: E402
    RANK_TOL,
    Rule,
    Rulebook,
    get_rule,
    register_rule,
    rule_names,
)
from lexsumo.core.solvers import METHODS, Solver, SolveResult, make_solver, solve  # noqa: E402

__all__ = [
    "METHODS",
    "RANK_TOL",
    "Rule",
    "Rulebook",
    "SolveResult",
    "Solver",
    "get_rule",
    "make_solver",
    "register_rule",
    "rule_names",
    "solve",
]
