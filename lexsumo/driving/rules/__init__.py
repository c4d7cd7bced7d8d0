"""Driving rules (registered by name in ``lexsumo.core.rulebook``'s registry on import).

Rules: ``avoid_collision``, ``drivable_area``, ``speed_limit``, ``lane_centering``,
``progress`` (the paper's Table I, in that order: ``PAPER_RULES``). A user adds a rule
from their own module with ``lexsumo.register_rule(name, factory)`` where
``factory(**params) -> fn(states (K, 4), times (K,), scene) -> violation >= 0``, and names
the module in ``PlannerConfig(rule_modules=[...])``.

Traffic rules (``traffic.py``, the ``traffic`` rulebook ``TRAFFIC_RULEBOOK``):
``traffic_light``, ``right_of_way``, ``safe_distance``, ``curve_speed``,
``route_lane``, ``progress_rate``; order and rationale in docs/RULES.md.
"""

from lexsumo.driving.rules.driving import (  # noqa: F401
    PAPER_RULES,
    avoid_collision,
    drivable_area,
    lane_centering,
    progress,
    speed_limit,
)
from lexsumo.driving.rules.traffic import (  # noqa: F401
    TRAFFIC_RULEBOOK,
    TRAFFIC_RULES,
    curve_speed,
    progress_rate,
    right_of_way,
    route_lane,
    safe_distance,
    traffic_light,
)
