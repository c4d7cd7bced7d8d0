"""The planner's settings: ``PlannerConfig`` (a ``[planner]`` table, validated) and
``METHOD_OPTIONS``, the planner's default solver options per method.

Every error is a one-line ValueError naming ``planner.<key>`` as the user wrote it.
Re-exported by ``lexsumo.driving.planner``.
"""

from __future__ import annotations

import dataclasses
import inspect
import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from lexsumo._config import EIGEN_FLAG
from lexsumo.core.solvers import METHODS, OPTIONS
from lexsumo.driving.dynamics import VehicleParams
from lexsumo.driving.rules.driving import PAPER_RULES
from lexsumo.driving.rules.traffic import TRAFFIC_RULEBOOK

__all__ = ["DEFAULT_RULEBOOK", "METHOD_OPTIONS", "RULEBOOKS", "SOLVER_FIELDS", "THREADS_ENV",
           "PlannerConfig", "default_threads"]

# The planner's defaults per method (solver option names), its real-time budgets: the one
# home of the planner's lam0/rho/max_iter defaults (an option absent here takes the core's
# default, ``lexsumo.core.solvers.DEFAULTS``). ``PlannerConfig`` fields override them.
# Algorithm 1 descends at most ``inner_max`` steps per λ (ρ = 10: 9 λ values to 1e8).
METHOD_OPTIONS: dict[str, dict[str, Any]] = {
    "central-path": {"max_iter": 200, "inner_max": 20, "rho": 10.0},
    # Algorithm 2: ρ = 5 per step reaches λ_max = 1e8 in 12 steps (the core's ρ = 1.5
    # needs 46); measured on the case studies and the 16-agent scene: same ranks. Not on by
    # default: keep_start with lam0_starts (1, 10) (bench quality: min rank 0.980 -> 0.990
    # at the same wall time), because in traffic the better decision is to stand: on the
    # wheel's cross and A10KW at 0.1 s the ego stood 7-12 s where changing lanes violates
    # route_lane and standing only progress (docs/SOLVERS.md)
    "time-scale": {"rho": 5.0, "max_iter": 30},
    "dws": {"max_iter": 150},
    "weighted-sum": {"max_iter": 150},
}
# lex-polish: the time-scale schedule and budget, then the polish with its own defaults
METHOD_OPTIONS["lex-polish"] = dict(METHOD_OPTIONS["time-scale"])
#: PlannerConfig field -> solver option; a method not listing the option rejects the field
SOLVER_FIELDS = {"lambda0": "lam0", "rho": "rho", "max_iter": "max_iter"}


#: rulebook presets (``planner.rulebook``): rule tables, most important first.
#: ``paper``: the paper's Table I (offline case studies, jaywalker / post_overtake
#: scenarios); ``traffic``: real junctions (docs/RULES.md).
RULEBOOKS: dict[str, tuple[dict[str, Any], ...]] = {
    "paper": tuple({"name": n} for n in PAPER_RULES),
    "traffic": TRAFFIC_RULEBOOK,
}
DEFAULT_RULEBOOK = "paper"  # when neither planner.rules nor planner.rulebook is given
THREADS_ENV = "LEXSUMO_THREADS"  # default of planner.threads (see default_threads)
#: a process that runs one planner (or rule evaluator) beside others, one per core:
#: single-threaded BLAS / XLA and planner (set before JAX is imported)
SINGLE_THREAD_ENV = {
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "XLA_FLAGS": EIGEN_FLAG,  # and a one-thread XLA pool (lexsumo/_config.py)
    THREADS_ENV: "1",
}


def _default_rules() -> list[dict[str, Any]]:
    return [dict(r) for r in RULEBOOKS[DEFAULT_RULEBOOK]]


def _resolve_rules(rules: Any, rulebook: Any) -> tuple[Any, str]:
    """(rule tables, rulebook name): explicit ``rules`` win (backwards compatible); a
    ``rulebook`` preset name fills them; rules equal to a preset are that preset."""
    if rulebook is not None and rulebook not in RULEBOOKS and rulebook != "custom":
        raise ValueError(f"planner.rulebook: unknown {rulebook!r}; valid: "
                         f"{', '.join(RULEBOOKS)}")
    presets = {k: [dict(r) for r in v] for k, v in RULEBOOKS.items()}
    if rules is None:
        name = rulebook if rulebook in RULEBOOKS else DEFAULT_RULEBOOK
        return tuple(presets[name]), name
    given = [r if isinstance(r, dict) else list(r) for r in rules] \
        if isinstance(rules, list | tuple) else rules
    match = next((k for k, v in presets.items() if given == v), None)
    if rulebook in RULEBOOKS and match is not None:  # e.g. replace(rulebook=...) on a preset
        return tuple(presets[rulebook]), rulebook
    if rulebook in RULEBOOKS and match != rulebook:
        raise ValueError("planner.rulebook: give either a rulebook preset or planner.rules, "
                         "not both")
    return rules, match or "custom"


def default_threads() -> int:
    """``$LEXSUMO_THREADS`` if set (batch workers: 1), else the CPUs this process may use."""
    env = os.environ.get(THREADS_ENV, "").strip()
    if env:
        try:
            n = int(env)
        except ValueError:
            n = 0
        if n < 1:
            raise ValueError(f"${THREADS_ENV}: expected an integer >= 1, got {env!r}")
        return n
    try:
        return max(len(os.sched_getaffinity(0)), 1)
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


@dataclass(frozen=True)
class PlannerConfig:
    """Planner configuration (e.g. a scenario's ``[planner]`` table).

    ``rulebook``: a preset name (``RULEBOOKS``: ``"paper"`` | ``"traffic"``) filling
    ``rules``; ``None`` = ``DEFAULT_RULEBOOK``; after validation it names the preset in
    use (``"custom"`` for explicit rules matching none).
    ``rules``: list of ``{"name": ..., **params}`` in rulebook order (most important
    first); an entry may be a list of such tables: rules of equal priority forming one
    level (violations summed), e.g. ``[{name="a"}, [{name="b"}, {name="c"}]]``;
    ``rule_modules``: modules imported first (they register user rules);
    ``rule_params``: ``{rule name: {param: value}}`` merged into that rule's table of the
    rulebook in use (e.g. ``{"curve_speed": {"a_lat_max": 6.0}}`` on a preset); a name not
    in the rulebook is a ValueError, a parameter its rule does not take one when the
    planner is built;
    ``lambda0`` (λ_0 > 0), ``rho`` (ρ > 1), ``max_iter`` (>= 1): None = the method's
    default (``METHOD_OPTIONS``); a method that does not use one (``preemptive``: none of
    them; ``weighted-sum``/``dws``: lambda0, rho) rejects it with a ValueError;
    ``solver_options``: further options of ``lexsumo.make_solver`` (checked against the
    method's options, ``lexsumo.core.solvers.OPTIONS``); ``threads``: the starts are
    solved on this many threads at once (the same decision; None = ``default_threads``:
    ``$LEXSUMO_THREADS``, else the CPUs available); ``substeps``: rule
    samples per input step; ``lane_points``: each lane is cut to the stretch the ego can
    reach over the horizon and resampled to this many points (``window_lanes``) before
    solving; 0 keeps the scene's lanes. Times in s.
    """

    method: str = "time-scale"
    horizon: float = 1.5
    dt: float = 0.5
    starts: int = 8
    seed: int = 0
    lambda0: float | None = None
    rho: float | None = None
    max_iter: int | None = None
    rules: tuple[dict[str, Any], ...] | None = None
    rulebook: str | None = None
    rule_modules: tuple[str, ...] = ()
    rule_params: dict[str, dict[str, Any]] = field(default_factory=dict)
    vehicle: VehicleParams = field(default_factory=VehicleParams)
    warm_start: bool = False
    substeps: int = 5
    lane_points: int = 9
    solver_options: dict[str, Any] = field(default_factory=dict)
    threads: int | None = None

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise ValueError(
                f"planner.method: unknown {self.method!r}; valid: {', '.join(METHODS)}"
            )
        for key in ("horizon", "dt"):
            v = getattr(self, key)
            if not isinstance(v, int | float) or not np.isfinite(v) or v <= 0:
                raise ValueError(f"planner.{key}: expected a number > 0 s, got {v!r}")
        steps = self.horizon / self.dt
        if abs(steps - round(steps)) > 1e-9 or round(steps) < 1:
            raise ValueError(f"planner.horizon: expected a multiple of dt={self.dt}, "
                             f"got {self.horizon}")
        if not isinstance(self.lane_points, int) or self.lane_points not in range(
                0, 1000) or self.lane_points == 1:
            raise ValueError(f"planner.lane_points: expected 0 or an integer >= 2, "
                             f"got {self.lane_points!r}")
        for key in ("starts", "substeps"):
            v = getattr(self, key)
            if not isinstance(v, int) or isinstance(v, bool) or v < 1:
                raise ValueError(f"planner.{key}: expected an integer >= 1, got {v!r}")
        th = self.threads
        if th is not None and (not isinstance(th, int) or isinstance(th, bool) or th < 1):
            raise ValueError(f"planner.threads: expected an integer >= 1, got {th!r}")
        if not isinstance(self.seed, int) or isinstance(self.seed, bool):
            raise ValueError(f"planner.seed: expected an integer, got {self.seed!r}")
        rules, book = _resolve_rules(self.rules, self.rulebook)
        object.__setattr__(self, "rulebook", book)
        if not isinstance(rules, list | tuple) or not rules:
            raise ValueError("planner.rules: expected a non-empty list of {name=..., ...}")
        norm: list[Any] = []
        for i, r in enumerate(rules):
            group = r if isinstance(r, list | tuple) else None
            members = group if group is not None else [r]
            if group is not None and not group:
                raise ValueError(f"planner.rules[{i}]: an empty list; expected rules of one level")
            for r2 in members:
                if not isinstance(r2, dict) or not isinstance(r2.get("name"), str):
                    raise ValueError(f"planner.rules[{i}]: expected a table with a string "
                                     "'name' (or a list of such tables: one level)")
            norm.append(dict(r) if group is None else tuple(dict(r2) for r2 in group))
        object.__setattr__(self, "rules", tuple(norm))
        mods = self.rule_modules
        if isinstance(mods, str) or not all(isinstance(m, str) for m in mods):
            raise ValueError("planner.rule_modules: expected a list of module names")
        object.__setattr__(self, "rule_modules", tuple(mods))
        self._check_rule_params()
        try:
            object.__setattr__(self, "vehicle", VehicleParams.from_dict(self.vehicle))
        except (TypeError, ValueError) as exc:
            msg = str(exc)
            raise ValueError(f"planner.{msg}" if msg.startswith("vehicle")
                             else f"planner.vehicle: {msg}") from None
        if not isinstance(self.warm_start, bool):
            raise ValueError(f"planner.warm_start: expected true or false, got "
                             f"{self.warm_start!r}")
        self._check_solver_fields()

    def _check_rule_params(self) -> None:
        rp = self.rule_params
        if not isinstance(rp, dict):
            raise ValueError("planner.rule_params: expected a table {rule name = {param = value}}")
        names = [r["name"] for r in self._specs()]
        for name, params in rp.items():
            if name not in names:
                raise ValueError(f"planner.rule_params.{name}: no rule {name!r} in the "
                                 f"rulebook (its rules: {', '.join(names)})")
            if not isinstance(params, dict) or "name" in params:
                raise ValueError(f"planner.rule_params.{name}: expected a table of "
                                 f"parameters (param = value), got {params!r}")
        object.__setattr__(self, "rule_params", {k: dict(v) for k, v in rp.items()})

    def _specs(self) -> tuple[dict[str, Any], ...]:
        return tuple(r2 for r in self.rules for r2 in (r if isinstance(r, tuple) else (r,)))

    def _check_solver_fields(self) -> None:
        """lambda0 / rho / max_iter / solver_options: values, and used by the method."""
        valid = OPTIONS[self.method]
        for key, opt in SOLVER_FIELDS.items():
            v = getattr(self, key)
            if v is None:
                continue
            if opt not in valid:
                users = ", ".join(m for m in METHODS if opt in OPTIONS[m])
                raise ValueError(f"planner.{key}: not used by method {self.method!r} "
                                 f"(only by {users}); remove it")
            number = isinstance(v, int | float) and not isinstance(v, bool)
            if key == "max_iter" and (not isinstance(v, int) or isinstance(v, bool) or v < 1):
                raise ValueError(f"planner.max_iter: expected an integer >= 1, got {v!r}")
            if key == "lambda0" and not (number and np.isfinite(v) and v > 0):
                raise ValueError(f"planner.lambda0: expected a number > 0, got {v!r}")
            if key == "rho" and not (number and np.isfinite(v) and v > 1):
                raise ValueError(f"planner.rho: expected a number > 1, got {v!r}")
        if not isinstance(self.solver_options, dict):
            raise ValueError("planner.solver_options: expected a table/dict")
        for k in self.solver_options:
            if k not in valid:
                raise ValueError(f"planner.solver_options.{k}: unknown option for method "
                                 f"{self.method!r}; valid: {', '.join(valid)}")

    def solver_kwargs(self) -> dict[str, Any]:
        """``make_solver`` options: ``METHOD_OPTIONS``, ``solver_options``, then the fields."""
        opts = {**METHOD_OPTIONS.get(self.method, {}), **self.solver_options}
        for key, opt in SOLVER_FIELDS.items():
            if getattr(self, key) is not None:
                opts[opt] = getattr(self, key)
        return opts

    @property
    def rule_specs(self) -> tuple[dict[str, Any], ...]:
        """The rule tables flattened in rulebook order (a level's list expanded), each with
        its ``rule_params`` merged in."""
        return tuple({**r, **self.rule_params.get(r["name"], {})} for r in self._specs())

    def rule_param(self, name: str, key: str) -> Any:
        """Parameter ``key`` of rule ``name`` in this rulebook: its table's value, else its
        factory's default; None if the rulebook has no such rule or parameter."""
        spec = next((r for r in self.rule_specs if r["name"] == name), None)
        if spec is None:
            return None
        if key in spec:
            return spec[key]
        from lexsumo.core.rulebook import rule_parameters

        par = rule_parameters(name).get(key)
        return None if par is None or par.default is inspect.Parameter.empty else par.default

    @property
    def rule_levels(self) -> tuple[tuple[int, ...], ...]:
        """Indices into ``rule_specs`` per rulebook level."""
        out, i = [], 0
        for r in self.rules:
            n = len(r) if isinstance(r, tuple) else 1
            out.append(tuple(range(i, i + n)))
            i += n
        return tuple(out)

    @property
    def n_threads(self) -> int:
        """Threads the starts are solved on: ``threads``, else :func:`default_threads`."""
        return self.threads if self.threads is not None else default_threads()

    @property
    def steps(self) -> int:
        """Number of input steps T over the horizon."""
        return int(round(self.horizon / self.dt))

    @classmethod
    def from_dict(cls, d: dict[str, Any] | None) -> PlannerConfig:
        """Build from a plain dict (a ``[planner]`` table).

        Raises a one-line ValueError naming ``planner.<key>``; an unknown key lists the
        valid ones.
        """
        if not isinstance(d, dict | None):
            raise ValueError(f"planner: expected a table, got {d!r}")
        d = dict(d or {})
        valid = [f.name for f in dataclasses.fields(cls)]
        for k in d:
            if k not in valid:
                raise ValueError(f"planner.{k}: unknown key {k!r}; valid keys: "
                                 f"{', '.join(valid)}")
        return cls(**d)

    def replace(self, **changes: Any) -> PlannerConfig:
        """A copy with ``changes`` applied (validated)."""
        return dataclasses.replace(self, **changes)
