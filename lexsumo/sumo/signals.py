"""Traffic lights as virtual walls: the Scene has no signals, so a red (or still
avoidable yellow) light ahead becomes a standing obstacle across the lane at its stop
line, which every rulebook already avoids."""

from __future__ import annotations

import math
from typing import Any

from lexsumo.driving.scene import EgoState
from lexsumo.sumo.route import RoutePath

COMFORT_DECEL = 3.0  # m/s², a yellow light is a stop line only if stopping needs less
STOP_WALL_LENGTH = 1.0  # m, the virtual obstacle standing for a red light's stop line
STOP_WALL_WIDTH = 3.0  # m


def stop_lines(sumo: Any, ego_id: str, route: RoutePath, st: EgoState, ego_length: float,
               radius: float) -> list[dict]:
    """Virtual walls (world frame) for the next traffic light of vehicle ``ego_id``.

    One wall at the light's stop line while it shows red, or yellow when stopping at
    ``COMFORT_DECEL`` is still possible from speed ``st.v``, within ``radius`` m; [] else.
    Each wall is a dict ``xy (2,)`` m, ``heading`` rad, ``length``, ``width`` m
    (``Perception.perceive``'s ``extra`` agents). ``ego_length`` m: SUMO measures the
    distance from the front bumper, ``route._last_s`` is the ego's centre.
    """
    try:
        tls = sumo.vehicle.getNextTLS(ego_id)
    except Exception:  # noqa: BLE001 - off-road: no link ahead
        return []
    out = []
    for _tid, _link, dist, state in tls[:1]:
        if dist > radius or dist < 0:
            continue
        s = state.lower() if isinstance(state, str) else ""
        red = s in ("r", "u")
        yellow = s == "y" and dist > st.v * st.v / (2 * COMFORT_DECEL)
        if not (red or yellow):
            continue
        s_stop = route._last_s + 0.5 * ego_length + dist + 0.5 * STOP_WALL_LENGTH
        p0, p1 = route.point(s_stop - 0.5), route.point(s_stop + 0.5)
        out.append({"xy": route.point(s_stop),
                    "heading": math.atan2(p1[1] - p0[1], p1[0] - p0[0]),
                    "length": STOP_WALL_LENGTH, "width": STOP_WALL_WIDTH})
    return out
