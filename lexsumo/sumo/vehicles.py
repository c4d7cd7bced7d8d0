"""Vehicle-level SUMO operations of a run: insert a scenario's ego, pick and check an ego.

The run loop (``lexsumo.run.loop``) calls these with the running SUMO module; they are
here because only ``lexsumo/sumo/`` talks to SUMO.
"""

from __future__ import annotations

import math
from collections import Counter
from typing import Any

EGO_TYPE = "lexsumo_ego_type"


def insert_ego(sumo: Any, ego_id: str, ins: dict[str, Any] | None) -> None:
    """Add a scenario's ego (``RunSpec.insert``: vtype, length, width, route, depart,
    depart_lane, depart_pos, depart_speed) with its own vType ``EGO_TYPE``."""
    assert ins is not None
    vt = sumo.vehicletype
    vt.copy("DEFAULT_VEHTYPE", EGO_TYPE)
    vt.setVehicleClass(EGO_TYPE, ins["vtype"])
    vt.setLength(EGO_TYPE, float(ins["length"]))
    vt.setWidth(EGO_TYPE, float(ins["width"]))
    vt.setSpeedFactor(EGO_TYPE, 1.0)
    vt.setSpeedDeviation(EGO_TYPE, 0.0)
    rid = f"lexsumo_route_{ego_id}"
    sumo.route.add(rid, ins["route"])
    sumo.vehicle.add(ego_id, rid, typeID=EGO_TYPE, depart=f"{ins['depart']:g}",
                     departLane=str(int(ins["depart_lane"])),
                     departPos=f"{ins['depart_pos']:g}", departSpeed=f"{ins['depart_speed']:g}")


def expected_vehicles(sumo: Any) -> int:
    """Vehicles running or still to depart (0: the simulation has nothing left)."""
    return int(sumo.simulation.getMinExpectedNumber())


AUTO_CLEARANCE = 15.0  # m: `--ego auto` skips cars departing next to another vehicle


def pick_auto_ego(sumo: Any, tally: Counter[str] | None = None) -> str:
    """A passenger car (vClass passenger, length <= 6 m) among the vehicles just departed,
    with no other vehicle within AUTO_CLEARANCE m on its edge (a car inserted beside
    another would start the run inside a near-collision). ``tally`` (if given) counts
    the ``departed`` vehicles looked at and the ``cars`` among them."""
    departed = sorted(sumo.simulation.getDepartedIDList())
    if tally is not None:
        tally["departed"] += len(departed)
    for vid in departed:
        try:
            if (sumo.vehicle.getVehicleClass(vid) != "passenger"
                    or sumo.vehicle.getLength(vid) > 6.0):
                continue
            if tally is not None:
                tally["cars"] += 1
            x, y = sumo.vehicle.getPosition(vid)
            others = [o for o in sumo.edge.getLastStepVehicleIDs(sumo.vehicle.getRoadID(vid))
                      if o != vid]
            if all(math.dist((x, y), sumo.vehicle.getPosition(o)) > AUTO_CLEARANCE
                   for o in others):
                return vid
        except Exception:  # noqa: BLE001 - vanished within the step
            continue
    return ""


def require_present(sumo: Any, ego_id: str, t: float) -> None:
    """Raise a one-line ValueError unless ``ego_id`` is on the road at ``t``."""
    if ego_id in sumo.vehicle.getIDList():
        return
    try:
        sumo.vehicle.getRoute(ego_id)  # known to SUMO but not on the road
    except Exception:  # noqa: BLE001
        raise ValueError(f"--ego: unknown vehicle id {ego_id!r} (not in the simulation at "
                         f"t={t:g} s)") from None
    raise ValueError(f"--ego: vehicle {ego_id!r} has not departed yet at t={t:g} s "
                     f"(use --begin to take it over later, or --ego auto)")


def ego_vtype(sumo: Any, ego: str) -> dict[str, str] | None:
    """The ego's vType attributes read from the running SUMO (None if it is gone)."""
    try:
        tid = sumo.vehicle.getTypeID(ego)
        vt = sumo.vehicletype
        return {"id": tid, "vClass": vt.getVehicleClass(tid), "length": f"{vt.getLength(tid):g}",
                "width": f"{vt.getWidth(tid):g}", "minGap": f"{vt.getMinGap(tid):g}",
                "maxSpeed": f"{vt.getMaxSpeed(tid):g}"}
    except Exception:  # noqa: BLE001 - the ego left the simulation
        return None
