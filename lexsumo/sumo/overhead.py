"""Plain libsumo vs lexsumo's ``--method sumo`` on the same game config, ego and window.

Used by ``lexsumo bench sim`` (the overhead ratio); here because only ``lexsumo/sumo/``
talks to SUMO.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

#: (game .sumocfg, demand scale, window start s, window s, window s with --quick)
OVERHEAD_CASE = ("bs3d.sumocfg", 4.0, 150.0, 20.0, 10.0)


def _start_game(cfg: str, scale: float, tmp: Path) -> Any:
    """libsumo on a headless copy of SUMO's game ``cfg`` at 0.1 s steps."""
    import libsumo

    from lexsumo.sumo.session import headless_config, sumo_home

    game = sumo_home() / "tools" / "game" / cfg
    libsumo.start(["sumo", "-c", str(headless_config(game, tmp / cfg)), "--step-length",
                   "0.1", "--no-step-log", "true", "--no-warnings", "true", "--seed", "7",
                   "--scale", f"{scale:g}", "--collision.action", "warn"])
    return libsumo


def _pick_ego(sumo: Any) -> str:
    """The first passenger car (sorted ids) on a normal edge: the same in both loops."""
    for vid in sorted(sumo.vehicle.getIDList()):
        if (sumo.vehicle.getVehicleClass(vid) == "passenger"
                and not sumo.vehicle.getRoadID(vid).startswith(":")):
            return vid
    raise RuntimeError("no passenger car on the road")


def window(lexsumo_sumo: bool, tmp: Path, begin: float, steps: int) -> dict[str, Any]:
    """ms per SUMO step over ``steps`` steps from ``begin`` s: plain libsumo with the
    controller's subscriptions (ego + vehicle / person context within 60 m, read every
    step), or lexsumo's ``EgoController(method="sumo")`` on the same ego."""
    import time

    cfg, scale = OVERHEAD_CASE[0], OVERHEAD_CASE[1]
    sumo = _start_game(cfg, scale, tmp)
    try:
        while sumo.simulation.getTime() < begin - 1e-9:
            sumo.simulationStep()
        ego, n_veh = _pick_ego(sumo), sumo.vehicle.getIDCount()
        tc, ctrl = sumo.constants, None
        if lexsumo_sumo:
            from lexsumo.sumo.controller import EgoController

            ctrl = EgoController(ego, None, sumo_module=sumo, method="sumo",
                                 extend_route=True)
            ctrl.step()  # takeover (network parse, subscriptions, compile): not timed
        else:
            sumo.vehicle.subscribe(ego, [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED,
                                         tc.VAR_ROAD_ID, tc.VAR_ROUTE_INDEX])
            sumo.vehicle.subscribeContext(ego, tc.CMD_GET_VEHICLE_VARIABLE, 60.0, [
                tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_LENGTH, tc.VAR_WIDTH,
                tc.VAR_VEHICLECLASS])
            sumo.vehicle.subscribeContext(ego, tc.CMD_GET_PERSON_VARIABLE, 60.0, [
                tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED])
        t0 = time.perf_counter()
        for _ in range(steps):
            sumo.simulationStep()
            if ctrl is not None and not ctrl.finished:
                ctrl.step()
            elif ctrl is None:
                sumo.vehicle.getSubscriptionResults(ego)
                sumo.vehicle.getContextSubscriptionResults(ego)
        ms = (time.perf_counter() - t0) * 1e3 / steps
        if ctrl is not None:
            ctrl.close()
        return {"ego": ego, "vehicles": n_veh, "ms_per_step": ms}
    finally:
        sumo.close()
