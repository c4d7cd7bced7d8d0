"""Solver methods and their options: names, defaults, validation (generic core).

``METHODS``, ``OPTIONS`` (valid option names per method), ``check_options`` (the core's
defaults, ``lexsumo.core.descent.DEFAULTS``, under the caller's; a one-line ValueError
naming the option) and ``descent_config`` (the static ``DescentConfig`` of a method).
``lexsumo.core.solvers`` documents what each option does.
"""

from __future__ import annotations

from dataclasses import fields
from typing import Any

import numpy as np

from lexsumo.core.descent import DEFAULTS, DescentConfig
from lexsumo.core.polish import POLISH_OPTIONS
from lexsumo.core.rulebook import Rulebook

__all__ = ["METHODS", "OPTIONS", "check_options", "descent_config"]

METHODS = ("central-path", "time-scale", "preemptive", "weighted-sum", "dws", "lex-polish")

_GRAD = ("max_iter", "min_iter", "gtol", "xtol", "step0", "step_max", "step_min", "step_rule",
         "grow", "beta", "c1", "max_ls", "start_scale", "tol", "history", "scale")
_LAM = ("lam0", "rho", "lam_max", "keep_start", "lam0_starts")
OPTIONS = {
    "time-scale": _GRAD + _LAM + ("schedule", "k", "k_max"),
    "central-path": _GRAD + _LAM + ("inner_max",),
    "weighted-sum": _GRAD + ("weights",),
    "dws": _GRAD + ("a", "c", "margin"),
    "preemptive": ("tol_abs", "tol_rel", "maxiter", "start_scale", "tol", "history"),
}
# lex-polish: the time-scale schedule (its defaults), then a lexicographic polish
OPTIONS["lex-polish"] = OPTIONS["time-scale"] + POLISH_OPTIONS
DEFAULTS.setdefault("lex-polish", DEFAULTS["time-scale"])


def check_options(method: str, options: dict[str, Any]) -> dict[str, Any]:
    if method not in METHODS:
        raise ValueError(f"method: unknown {method!r}; expected one of {', '.join(METHODS)}")
    bad = sorted(set(options) - set(OPTIONS[method]))
    if bad:
        raise ValueError(
            f"method {method!r}: unknown option(s) {bad}; valid: {', '.join(OPTIONS[method])}"
        )
    opts = {**DEFAULTS.get(method, {}), **options}
    pos = {"lam0": 0, "lam_max": 0, "gtol": 0, "xtol": 0, "step0": 0, "step_max": 0, "step_min": 0,
           "c1": 0, "tol": -1e-300, "start_scale": -1e-300, "tol_abs": -1e-300,
           "tol_rel": -1e-300, "c": 0, "margin": -np.inf}
    for key, low in pos.items():
        if key in opts:
            v = opts[key]
            if not isinstance(v, int | float) or not np.isfinite(v) or not v > low:
                rel = ">= 0" if low < 0 and low > -1 else "> 0"
                rel = "finite" if low == -np.inf else rel
                raise ValueError(f"option {key}: expected a number {rel}, got {v!r}")
    for key in ("rho", "grow"):
        v = opts.get(key, 2.0)
        if isinstance(v, bool) or not (isinstance(v, int | float) and np.isfinite(v)
                                       and 1 < v <= 1e6):
            raise ValueError(f"option {key}: expected a number > 1 (finite, <= 1e6), got {v!r}")
    if "beta" in opts and not (isinstance(opts["beta"], float) and 0 < opts["beta"] < 1):
        raise ValueError(f"option beta: expected a float in (0, 1), got {opts['beta']!r}")
    if "a" in opts and not (isinstance(opts["a"], int | float) and opts["a"] > 1):
        raise ValueError(f"option a: expected a number > 1, got {opts['a']!r}")
    for key in ("max_iter", "min_iter", "max_ls", "k", "k_max", "inner_max", "maxiter"):
        v = opts.get(key, 1)
        if isinstance(v, bool) or not (isinstance(v, int) and 1 <= v <= 10_000_000):
            raise ValueError(f"option {key}: expected an integer >= 1 (<= 1e7), got {v!r}")
    ls = opts.get("lam0_starts")
    if ls is not None and (isinstance(ls, str) or not isinstance(ls, list | tuple) or not ls
                           or not all(isinstance(v, int | float) and not isinstance(v, bool)
                                      and np.isfinite(v) and 0 < v <= opts.get("lam_max", 1e8)
                                      for v in ls)):
        raise ValueError(f"option lam0_starts: expected a list of numbers in (0, lam_max], "
                         f"got {ls!r}")
    if not isinstance(opts.get("keep_start", False), bool):
        raise ValueError(f"option keep_start: expected true or false, got {opts['keep_start']!r}")
    if opts.get("schedule", "geometric") not in ("geometric", "adaptive"):
        raise ValueError(
            f"option schedule: expected 'geometric' or 'adaptive', got {opts['schedule']!r}"
        )
    if opts.get("scale", "box") not in ("box", "none"):
        raise ValueError(f"option scale: expected 'box' or 'none', got {opts['scale']!r}")
    if opts.get("step_rule", "bb") not in ("bb", "grow"):
        raise ValueError(f"option step_rule: expected 'bb' or 'grow', got {opts['step_rule']!r}")
    if "lam0" in opts and opts.get("lam_max", 1e8) < opts["lam0"]:
        raise ValueError(f"option lam_max: expected >= lam0 = {opts['lam0']}")
    return opts


def descent_config(rb: Rulebook, method: str, opts: dict[str, Any]) -> DescentConfig:
    names = {f.name for f in fields(DescentConfig)}
    kw = {k: v for k, v in opts.items() if k in names}
    kw["n_levels"] = rb.n_levels
    kw["history"] = bool(opts.get("history", False))
    if method in ("time-scale", "lex-polish"):
        kw.update(objective="candidate", schedule=opts.get("schedule", "geometric"))
    elif method == "central-path":
        kw.update(objective="candidate", schedule="central-path")
    elif method == "weighted-sum":
        w = opts.get("weights")
        if w is not None:
            w = tuple(float(a) for a in np.asarray(w, dtype=float).ravel())
            if len(w) != rb.n_levels or not all(np.isfinite(w)) or min(w) < 0:
                raise ValueError(
                    f"option weights: expected {rb.n_levels} finite weights >= 0, got {w}"
                )
        kw.update(objective="weighted-sum", schedule="none", weights=w)
    else:
        kw.update(objective="dws", schedule="none", dws_a=float(opts.get("a", 2.0)),
                  dws_c=float(opts.get("c", 50.0)), dws_margin=float(opts.get("margin", 0.1)))
    return DescentConfig(**kw)
