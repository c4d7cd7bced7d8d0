"""Standstill recovery: lane centering's tolerance widened where it alone holds the ego.

A rulebook's lexicographic optimum can be to stand for ever: where every motion from a
standstill leaves the centering band for a moment (the ego stopped at an angle in a
tight exit, or 0.4 m off a kinked lane) and standing violates only the lowest rule,
progress, standing is what the rulebook asks for. The traffic rulebook ranks
``lane_centering`` above ``progress_rate`` on purpose (ranked below it, the ego wove
between lanes), so the trap is the order's, not the solver's. Measured on the
roundabout network at 1 s steps (ego 1, 60 s): the ego stood 19 s in an exit at rank 9
(only progress violated); a vehicle then came up behind it and it swerved off the road
for the rest of the run (0.72x SUMO's distance, 33 % of the steps off the road).
Planned with the tolerance 0.25 m wider, the same Scene gives a drive-on plan with no
rule but progress violated.

:class:`StandstillRecovery` is the controller's way out, as a deadlock timer (SUMO's
own drivers teleport after ``time-to-teleport``): after the ego has stood ``STUCK_AFTER``
s (speed below ``STAND_SPEED`` m/s) with plans violating only the last rule, each
further ``STEP_AFTER`` s of standing adds ``SLACK_STEP`` m to the Scene's
``center_slack`` (up to ``SLACK_MAX``), which lane_centering adds to its tolerance; it
drops back to 0 once the ego drives (faster than ``RELEASE_SPEED`` m/s) with the
executed step centred again, or has driven so for ``RELEASE_AFTER`` s. Every rule
above centering still decides, and the recorded violations are scored on the Scene
without the slack. Only for rulebooks whose last rule is ``progress_rate`` and which
have ``lane_centering`` (the traffic preset): the paper's ``progress`` is a distance,
never 0, so "only the last rule violated" is no sign of a trap there.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from lexsumo.driving.scene import Scene

__all__ = ["StandstillRecovery"]

STAND_SPEED = 0.1  # m/s, below it the ego stands
STUCK_AFTER = 2.0  # s standing at the last rule's rank before the slack starts
STEP_AFTER = 1.0  # s of further standing per slack step
SLACK_STEP = 0.25  # m per step
SLACK_MAX = 0.5  # m: tolerance 0.5 + 0.5 m keeps a 1.8 m car's side 0.3 m past a 3.2 m
# lane's marking at most
RELEASE_SPEED = 1.0  # m/s, driving again
RELEASE_AFTER = 2.0  # s of driving after which the slack drops even off the centre line
# (the slack lets the ego drive up to 1 m off it: "centred again" alone might never come)


class StandstillRecovery:
    """The ego's standstill recovery (module doc); ``enabled`` from the rule names."""

    def __init__(self, rule_names: Sequence[str]) -> None:
        names = tuple(rule_names)
        self.enabled = bool(names) and names[-1] == "progress_rate" and "lane_centering" in names
        self.last_rank = len(names) - 1
        self.slack = 0.0  # m
        self._stuck_since: float | None = None  # s, standing at the last rank since
        self._driving_since: float | None = None  # s, faster than RELEASE_SPEED since

    def apply(self, scene: Scene) -> Scene:
        """``scene`` with the current slack (the same object at slack 0)."""
        if self.slack <= 0.0:
            return scene
        return scene._replace(center_slack=np.asarray(self.slack, dtype=np.float64))

    def update(self, t: float, v: float, plan_rank: int, centred: bool) -> None:
        """After a step planned at ``t`` s from speed ``v`` m/s: the plan's rank and
        whether the executed step kept lane_centering's own tolerance."""
        if not self.enabled:
            return
        if v > RELEASE_SPEED:
            if self._driving_since is None:
                self._driving_since = t
            if centred or t - self._driving_since >= RELEASE_AFTER - 1e-9:
                self.slack, self._stuck_since = 0.0, None
                return
        else:
            self._driving_since = None
        if v >= STAND_SPEED or (self.slack == 0.0 and plan_rank != self.last_rank):
            if self.slack == 0.0:  # not stuck: the timer starts over (kept while recovering)
                self._stuck_since = None
            return
        if self._stuck_since is None:
            self._stuck_since = t
        steps = int((t - self._stuck_since - STUCK_AFTER) // STEP_AFTER) + 1
        if steps > 0:
            self.slack = max(self.slack, min(SLACK_MAX, steps * SLACK_STEP))
