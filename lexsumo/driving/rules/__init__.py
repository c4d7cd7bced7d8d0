"""Driving rules (registered by name in ``lexsumo.core.rulebook``'s registry on import).

Rules: ``avoid_collision``, ``drivable_area``, ``speed_limit``, ``lane_centering``,
``progress`` (the paper's Table I, in that order: ``PAPER_RULES``). A user adds a rule
from their own module with ``lexsumo.register_rule(name, factory)`` where
``factory(**params) -> fn(states (K, 4), times (K,), scene) -> violation >= 0``, and names
the module in ``PlannerConfig(rule_modules=[...])``.
"""

from lexsumo.driving.rules.driving import (  # noqa: F401
    PAPER_RULES,
    avoid_collision,
    drivable_area,
    lane_centering,
    progress,
    speed_limit,
)
