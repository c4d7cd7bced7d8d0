"""lexsumo: rulebook continuation planning inside Eclipse SUMO.

The top level exposes the generic rulebook/solver layer (no driving, no SUMO)::

    import lexsumo as lx
    rb = lx.Rulebook([lx.Rule("a", fa), (lx.Rule("b", fb), lx.Rule("c", fc))])
    res = lx.solve(rb, x0, method="time-scale", bounds=(lo, hi), starts=16, seed=0)
"""

from lexsumo import _config  # noqa: F401  (float64 before any JAX array exists)

__version__ = "0.1.0"

try:  # the core lands in rulebook.py / solvers.py
    from lexsumo.rulebook import (  # noqa: F401
        Rule,
        Rulebook,
        get_rule,
        register_rule,
        rule_names,
    )
    from lexsumo.solvers import METHODS, SolveResult, make_solver, solve  # noqa: F401
except ImportError:  # pragma: no cover - only while the core is being built
    pass
