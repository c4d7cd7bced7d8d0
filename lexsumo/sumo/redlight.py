"""SUMO's own verdict on red lights: a run hook that logs the signal of every stop
line the ego passes.

``SignalWatch`` is a ``hook(t, sumo_module)`` for ``lexsumo.run.api.run_scenario`` /
``run_sumocfg``. Each step it asks SUMO for the ego's next traffic-light link
(``vehicle.getNextTLS``: tls id, link index, distance, state). When that signal drops
out of the list (or its distance jumps up) while it was close ahead, the ego crossed
its stop line in this step (an ego off every lane, road "", is judged once it is back
on one). The crossing is logged with the state SUMO showed at the step before (what
held while the ego entered the junction) for the last link the ego was on (a lane
change in front of the line changes the link index): ``r``/``R``/``u`` is a red-light
crossing. Independent of the planner's own signal rule.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

RED = frozenset("rRu")  # red, red (priority), red-yellow: vehicles must not enter
NEAR_M = 15.0  # a link this close ahead that vanishes was passed (not a route change)


@dataclass
class Crossing:
    """One stop line passed: time (s), tls id, link index, SUMO state, distance at t - dt."""

    t: float
    tls: str
    link: int
    state: str
    dist: float

    @property
    def red(self) -> bool:
        return self.state in RED


@dataclass
class SignalWatch:
    """Hook logging the ego's stop-line crossings; ``ego_id`` "" = the ``--ego auto`` car.

    With ``ego_id == ""`` it picks the ego as the run loop does
    (``lexsumo.sumo.vehicles.pick_auto_ego`` at the same step, from ``begin`` on).
    """

    ego_id: str = ""
    begin: float = 0.0
    crossings: list[Crossing] = field(default_factory=list)
    _prev: tuple[str, int, float, str] | None = None

    def __call__(self, t: float, sumo: Any) -> None:
        if not self.ego_id:
            if t < self.begin - 1e-9:
                return
            from lexsumo.sumo.vehicles import pick_auto_ego

            self.ego_id = pick_auto_ego(sumo)
            return
        try:
            nxt = sumo.vehicle.getNextTLS(self.ego_id)
        except Exception:  # noqa: BLE001 - ego gone (arrived, removed)
            return
        cur = (nxt[0][0], int(nxt[0][1]), float(nxt[0][2]), nxt[0][3]) if nxt else None
        prev = self._prev
        passed = cur is None or cur[0] != prev[0] or cur[2] > prev[2] + 1.0 if prev else False
        if prev is not None and prev[2] <= NEAR_M and passed:
            if not sumo.vehicle.getRoadID(self.ego_id):
                return  # off every lane (SUMO lost the link): decide once back on a lane
            self.crossings.append(Crossing(t, prev[0], prev[1], prev[3], prev[2]))
        self._prev = cur

    @property
    def red_crossings(self) -> list[Crossing]:
        return [c for c in self.crossings if c.red]
