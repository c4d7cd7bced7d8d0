"""sumo-gui as people watch a planner: follow the ego, draw its plans, colour it by rank.

:class:`GuiView` is used by :class:`lexsumo.sumo.controller.EgoController`; it is active
only when the SUMO module has a ``gui`` domain with a view (sumo-gui through traci), and
then at takeover tracks and zooms to the ego, paces the loop to ``delay_ms`` per step,
and on every new plan
draws the plan's trajectory as a polygon (layer ``LAYER``, updated with
``polygon.setShape``) and colours the ego by the plan's rank. Every call is cosmetic: a
failing one disables the view, never the run.

TraCI has no ``gui.setDelay`` (eclipse-sumo/sumo#5430; only sumo-gui's ``--delay`` option
at start): the delay is used when the module has it, else :meth:`GuiView.pace` sleeps so
that each controller step takes at least ``delay_ms`` of wall time.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from lexsumo.driving.scene import EgoState, local_to_world

LAYER = 110  # polygon layer above the road network
ZOOM = 900.0  # % of sumo-gui's default zoom (about a 60 m wide view)
PLAN_COLOR = (0, 200, 255, 255)
#: ego colour by plan rank: 0 (all satisfied) green ... red, beyond the table dark red
RANK_COLORS = ((0, 200, 0, 255), (255, 220, 0, 255), (255, 140, 0, 255), (255, 40, 0, 255),
               (200, 0, 120, 255))


class GuiView:
    """The sumo-gui view of ego ``ego_id`` (inactive without a GUI view).

    Args:
        sumo: the traci (or libsumo) module.
        ego_id: SUMO vehicle id of the ego.
        delay_ms: ms of wall time per simulation step (None: sumo-gui's own delay).
    """

    def __init__(self, sumo: Any, ego_id: str, delay_ms: float | None = None) -> None:
        self.sumo, self.ego_id, self.delay_ms = sumo, ego_id, delay_ms
        self.view = self._view()
        self.poly_id = f"lexsumo_plan_{ego_id}"
        self._poly = False
        self._last = 0.0
        self.n_drawn = 0

    @property
    def active(self) -> bool:
        """There is a sumo-gui view to draw in."""
        return self.view is not None

    def _view(self) -> str | None:
        gui = getattr(self.sumo, "gui", None)
        if gui is None:
            return None
        try:
            views = list(gui.getIDList())
        except Exception:  # noqa: BLE001 - libsumo / headless: no GUI
            return None
        return views[0] if views else None

    def takeover(self) -> None:
        """Track and zoom to the ego; set the delay (``delay_ms``)."""
        if self.view is None:
            return
        gui = self.sumo.gui
        try:
            gui.trackVehicle(self.view, self.ego_id)
            gui.setZoom(self.view, ZOOM)
            if self.delay_ms is not None and hasattr(gui, "setDelay"):
                gui.setDelay(float(self.delay_ms))
                self.delay_ms = None  # sumo-gui paces itself
        except Exception:  # noqa: BLE001 - cosmetic
            self.view = None

    def pace(self) -> None:
        """Sleep until ``delay_ms`` have passed since the previous call (GUI only)."""
        if self.view is None or not self.delay_ms:
            return
        now = time.perf_counter()
        wait = self._last + 1e-3 * float(self.delay_ms) - now
        if self._last and wait > 0:
            time.sleep(wait)
        self._last = time.perf_counter()

    def show_plan(self, plan: Any, state: EgoState | None) -> None:
        """Draw ``plan.states (T+1, 4)`` (local frame of ``state``, world frame centre
        pose) as the plan polygon and colour the ego by ``plan.rank``."""
        if self.view is None or state is None:
            return
        xy = np.asarray(plan.states, dtype=float).reshape(-1, 4)[:, :2]
        shape = [tuple(map(float, p)) for p in local_to_world(state, xy)]
        if len(shape) < 2:
            return
        color = RANK_COLORS[min(max(int(plan.rank), 0), len(RANK_COLORS) - 1)]
        try:
            if self._poly:
                self.sumo.polygon.setShape(self.poly_id, shape)
            else:
                self.sumo.polygon.add(self.poly_id, shape, PLAN_COLOR, fill=False,
                                      layer=LAYER, lineWidth=0.4)
                self._poly = True
            self.sumo.vehicle.setColor(self.ego_id, color)
            self.n_drawn += 1
        except Exception:  # noqa: BLE001 - cosmetic
            self.view = None
