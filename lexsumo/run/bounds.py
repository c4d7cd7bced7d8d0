"""Upper and lower bounds on every number that sizes work or geometry.

A value outside these bounds would hang (``planner.horizon = 1e6``: 2e6 decision
variables; ``perception.radius = 1e12``: the whole network every step), crash SUMO
(``ego.depart_speed = 1e6``) or make no physical sense (``ego.length = 1e6``). Each
check raises a one-line ``ValueError`` naming the file and the dotted key.
"""

from __future__ import annotations

import math
from typing import Any

SEED_MAX = 2**31  # SUMO's --seed range: 0 <= seed < 2**31
STEP_LENGTH = (1e-3, 10.0)  # s
DURATION_MAX = 86_400.0 * 7  # s simulated
TIME_MAX = 86_400.0 * 365  # s: begin, depart, takeover, trigger times
SPEED_MAX = 70.0  # m/s: ego.depart_speed, jaywalker speed
LENGTH = (0.2, 30.0)  # m: ego length
WIDTH = (0.2, 5.0)  # m: ego width
LATERAL_MAX = 100.0  # m: start_lat, lane point lat
RADIUS_MAX = 1000.0  # m: perception radius, trigger distances
POS_MAX = 1e6  # m along a lane
#: planner keys -> (min, max) (integers inclusive)
PLANNER = {"horizon": (1e-3, 30.0), "dt": (1e-3, 10.0), "steps": (1, 200),
           "starts": (1, 256), "substeps": (1, 50), "lane_points": (0, 200),
           "max_iter": (1, 100_000), "lambda0": (1e-12, 1e12), "rho": (1.0, 1e6)}


def check_range(file: Any, key: str, value: float, lo: float, hi: float) -> float:
    """``value`` if finite and within ``[lo, hi]``, else a one-line ValueError."""
    if not (isinstance(value, int | float) and not isinstance(value, bool)
            and math.isfinite(value) and lo <= value <= hi):
        raise ValueError(f"{file}: key '{key}' must be within [{lo:g}, {hi:g}], got {value!r}")
    return float(value)


def check_seed(file: Any, key: str, seed: Any) -> int:
    """``seed`` if an integer in SUMO's range ``[0, 2**31)``, else a ValueError."""
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < SEED_MAX:
        raise ValueError(f"{file}: key '{key}' must be an integer in [0, {SEED_MAX - 1}], "
                         f"got {seed!r}")
    return seed


def check_planner(file: Any, config: Any) -> None:
    """Bounds of a validated PlannerConfig (``planner.<key>`` named in the error)."""
    lim = PLANNER
    check_range(file, "planner.horizon", config.horizon, *lim["horizon"])
    check_range(file, "planner.dt", config.dt, *lim["dt"])
    if config.steps > lim["steps"][1]:
        raise ValueError(f"{file}: key 'planner.horizon' gives {config.steps} steps of dt="
                         f"{config.dt:g} s; at most {lim['steps'][1]}")
    for key in ("starts", "substeps", "lane_points"):
        check_range(file, f"planner.{key}", getattr(config, key), *lim[key])
    check_seed(file, "planner.seed", config.seed)
    for key, opt in (("max_iter", "max_iter"), ("lambda0", "lambda0"), ("rho", "rho")):
        v = getattr(config, key)
        if v is not None:
            check_range(file, f"planner.{key}", v, *lim[opt])
    _check_rules(file, config)
    v = config.vehicle
    for attr, lo, hi in (("length", *LENGTH), ("width", *WIDTH), ("v_max", 0.1, SPEED_MAX)):
        if hasattr(v, attr):
            check_range(file, f"planner.vehicle.{attr}", getattr(v, attr), lo, hi)


def _check_rules(file: Any, config: Any) -> None:
    """Every ``planner.rules`` name is registered (after ``rule_modules`` are imported)."""
    import importlib

    import lexsumo.driving.rules  # noqa: F401  (registers the driving rules)
    from lexsumo.core.rulebook import get_rule, rule_factory, rule_names

    for m in config.rule_modules:
        try:
            importlib.import_module(m)
        except ImportError as exc:
            raise ValueError(f"{file}: key 'planner.rule_modules': cannot import {m!r} "
                             f"({exc})") from None
    for i, spec in enumerate(config.rule_specs):
        if rule_factory(spec["name"]) is None:
            raise ValueError(f"{file}: key 'planner.rules' entry {i}: unknown rule "
                             f"{spec['name']!r} (valid: {', '.join(rule_names())})")
        params = {k: v for k, v in spec.items() if k not in ("name", "scale")}
        try:  # the factory checks its parameters (nothing is compiled)
            get_rule(spec["name"], **params)
        except ValueError as exc:
            key = "planner.rule_params" if spec["name"] in config.rule_params else "planner.rules"
            raise ValueError(f"{file}: key '{key}' ({spec['name']}): {exc}") from None
