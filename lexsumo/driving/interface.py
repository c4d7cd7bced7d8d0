"""The planner interface the SUMO controller relies on (a ``typing.Protocol``).

Any object with these members can drive the ego: ``lexsumo.driving.planner.Planner``
is the reference implementation; a user's own planner needs no base class.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

from lexsumo.driving.scene import Scene


@runtime_checkable
class PlannerLike(Protocol):
    """What ``lexsumo.sumo.controller.EgoController`` calls on a planner.

    ``config`` must carry ``dt`` (s, planner step), ``steps`` (horizon / dt) and
    ``vehicle`` (``lexsumo.driving.dynamics.VehicleParams``).
    """

    config: Any
    rule_names: tuple[str, ...]

    def plan(self, scene: Scene) -> Any:
        """A ``Plan`` with ``u (T, 2)``, ``states (T+1, 4)``, ``violations``, ``rank``."""
        ...

    def evaluate_motion(self, scene: Scene, states: Any, dt: float) -> dict[str, float]:
        """The rules on an executed motion ``states (K, 4)`` sampled every ``dt`` s."""
        ...

    def rank(self, violations: dict[str, float]) -> int:
        """Rank of per-rule violations (index of the first violated level)."""
        ...

    def reset(self) -> None:
        """Forget per-run state (previous plan)."""
        ...
