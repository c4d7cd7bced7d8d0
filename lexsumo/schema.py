"""The on-disk contract, in one place: step records, run records, column lists, methods.

Writers (``lexsumo.run.records``, ``lexsumo.batch``) and readers (``lexsumo.report``)
both use these names; nothing else defines a column list. Pure Python: no JAX, no SUMO.

``steps.parquet`` (one row per SUMO step the ego was controlled or observed):
``BASE_COLUMNS`` + one float column per rule (rulebook order, named by the rule) +
``EXTRA_COLUMNS``. World frame: ``x, y`` m (ego centre); ``heading`` rad CCW from +x,
wrapped to (-π, π]; ``speed`` m/s; ``accel`` m/s²; ``steer`` rad; ``plan_ms`` the solve
time of the plan made at this step (0 when none was made: see ``planned``).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, fields
from typing import Any

#: the paper's rulebook (Table I), most important first
PAPER_RULES = ("avoid_collision", "drivable_area", "speed_limit", "lane_centering", "progress")
#: rules assumed when a run.json does not list its own
DEFAULT_RULES = PAPER_RULES

#: planner methods of the core (``lexsumo.core.solvers.METHODS``) plus SUMO's own driver
SUMO_METHOD = "sumo"

BASE_COLUMNS = ("time", "x", "y", "heading", "speed", "accel", "steer", "rank", "plan_ms",
                "n_agents", "collision")
EXTRA_COLUMNS = ("fallback", "sumo_collision", "route_s", "lat", "planned", "ttc_s",
                 "center_slack")
#: steps.parquet columns other than the per-rule violations, in file order
STEP_COLUMNS = BASE_COLUMNS + EXTRA_COLUMNS
BOOL_COLUMNS = frozenset({"collision", "fallback", "sumo_collision", "planned"})
INT_COLUMNS = frozenset({"rank", "n_agents"})
#: metadata columns ``lexsumo.report.store.load_steps`` puts in front of the step columns
META_COLUMNS = ("run_id", "scenario", "method", "seed", "variant")

#: run.json ``status`` values
STATUS_OK, STATUS_FAILED = "ok", "failed"


def wrap_angle(a: float) -> float:
    """An angle in rad wrapped to (-π, π]."""
    w = math.remainder(a, 2.0 * math.pi)
    return math.pi if w == -math.pi else w


def step_columns(rule_names: tuple[str, ...] | list[str]) -> list[str]:
    """Every steps.parquet column, in file order, for a rulebook with these rules."""
    return list(BASE_COLUMNS) + list(rule_names) + list(EXTRA_COLUMNS)


@dataclass(frozen=True)
class StepTiming:
    """Wall-clock split of one controller step, ms (not written to steps.parquet)."""

    perceive_ms: float = 0.0
    actuate_ms: float = 0.0
    eval_ms: float = 0.0


@dataclass(frozen=True)
class StepRecord:
    """One controlled (or observed) SUMO step: what steps.parquet holds per row.

    ``violations`` maps each rule name to the violation of the executed step (>= 0);
    ``rank`` is the plan's rank (controlled) or the executed step's (observed).
    """

    time: float
    x: float
    y: float
    heading: float
    speed: float
    accel: float
    steer: float
    rank: int
    plan_ms: float
    n_agents: int
    collision: bool
    violations: dict[str, float]
    fallback: bool = False
    sumo_collision: bool = False
    route_s: float = 0.0
    lat: float = 0.0
    planned: bool = False
    ttc_s: float = math.inf
    center_slack: float = 0.0  # m, the standstill recovery's widening of lane centering
    timing: StepTiming = field(default_factory=StepTiming)

    def row(self) -> dict[str, Any]:
        """The flat steps.parquet row (rule violations as their own columns)."""
        out = {c: getattr(self, c) for c in STEP_COLUMNS}
        out["heading"] = wrap_angle(float(self.heading))
        out.update({k: float(v) for k, v in self.violations.items()})
        return out


@dataclass
class RunRecord:
    """``run.json``: one run's metadata, written last (atomically) by its producer.

    ``summary`` is ``lexsumo.run.records.summarise``'s dict (steps, distance, collisions,
    violation maxima, timings); ``batch`` is added by a batch worker (run id, grid
    parameters). A run directory is complete when its run.json exists. Written only by
    ``lexsumo.run.records.write_run_json``.
    """

    scenario: str
    scenario_file: str | None
    method: str
    seed: int | None
    rules: list[Any]
    versions: dict[str, str]
    status: str = STATUS_OK
    error: str | None = None
    end_reason: str | None = None
    summary: dict[str, Any] = field(default_factory=dict)
    extra: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        """The dict written to run.json (``extra`` keys merged at the top level)."""
        d = asdict(self)
        extra = d.pop("extra")
        return {**d, **extra}

    @classmethod
    def from_json(cls, data: dict[str, Any], **defaults: Any) -> RunRecord:
        """A record from a run.json dict, ``defaults`` filling missing keys; keys that are
        not fields go to ``extra`` (so ``to_json`` gives the same keys back)."""
        merged = {"rules": [], "versions": {}, **defaults, **data}
        names = {f.name for f in fields(cls)} - {"extra"}
        known = {k: v for k, v in merged.items() if k in names}
        extra = {k: v for k, v in merged.items() if k not in names}
        return cls(**known, extra=extra)

    @classmethod
    def failed(cls, *, scenario: str, scenario_file: str | None, method: str,
               seed: int | None, error: str, versions: dict[str, str],
               end_reason: str = "error", **extra: Any) -> RunRecord:
        """The record of a run that could not complete (no steps or a broken run)."""
        return cls(scenario=scenario, scenario_file=scenario_file, method=method, seed=seed,
                   rules=[], versions=versions, status=STATUS_FAILED, error=error,
                   end_reason=end_reason, extra=dict(extra))
