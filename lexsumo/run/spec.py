"""RunSpec: everything one closed-loop run needs, from a scenario TOML or a .sumocfg.

``spec_from_scenario`` and ``spec_from_sumocfg`` build it; ``_pick_auto`` and
``_require_present`` choose and check the ego during the run (``--ego auto`` / an id).
No SUMO import here: the helpers take the running ``sumo`` module as an argument.
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from lexsumo.core.solvers import METHODS

SUMO_METHOD = "sumo"
AUTO_SEARCH_S = 3600.0  # s after --begin within which `--ego auto` must find a car


@dataclass
class RunSpec:
    """Everything one run needs, from a scenario TOML or a .sumocfg."""

    name: str
    scenario_file: str
    network: Path
    sumo_args: list[str]
    step_length: float
    begin: float  # takeover window start (scenario: SUMO begin)
    duration: float  # s simulated, after begin (scenario) or after takeover (sumocfg)
    seed: int
    method: str
    planner: dict[str, Any]
    radius: float
    ego_id: str
    insert: dict[str, Any] | None = None  # lexsumo inserts the ego (route, depart, ...)
    takeover: float | None = None
    start_lat: float = 0.0
    init_speed: float | None = None
    auto_ego: bool = False
    strict_present: bool = False  # the ego must be on the road at `begin` (sumocfg + id)
    extend_route: bool = False
    duration_from_takeover: bool = False
    jaywalkers: list[Any] = field(default_factory=list)
    sumocfg: Path | None = None  # rewritten without <gui_only> for headless sumo


def _planner_dict(planner: dict[str, Any], method: str | None, seed: int,
                  length: float | None = None, width: float | None = None) -> dict[str, Any]:
    d = dict(planner)
    if method and method != SUMO_METHOD and method not in METHODS:
        raise ValueError(f"method: unknown {method!r}; valid: {', '.join(METHODS)}, "
                         f"{SUMO_METHOD}")
    if method and method != SUMO_METHOD:
        d["method"] = method
    d.setdefault("seed", seed)
    if seed is not None:
        d["seed"] = seed
    if length is not None and "vehicle" not in d:
        d["vehicle"] = {"length": float(length), "width": float(width)}
    return d


def spec_from_scenario(scn: Any, method: str | None, seed: int | None) -> RunSpec:
    """A RunSpec from a loaded ``lexsumo.run.scenario.Scenario``."""
    seed = int(scn.seed if seed is None else seed)
    method = method or scn.planner.get("method", "time-scale")
    e = scn.ego
    insert = None
    if e.insert:
        insert = {"route": list(e.route), "depart": e.depart, "depart_pos": e.depart_pos,
                  "depart_lane": e.depart_lane, "depart_speed": e.depart_speed,
                  "vtype": e.vtype, "length": e.length, "width": e.width}
    args = ["-n", str(scn.network)]
    if scn.routes:
        args += ["-r", ",".join(str(p) for p in scn.routes)]
    if scn.additional:
        args += ["-a", ",".join(str(p) for p in scn.additional)]
    args += ["--begin", f"{scn.begin:g}", "--step-length", f"{scn.step_length:g}"]
    args += list(scn.sumo_args)
    return RunSpec(
        name=scn.name, scenario_file=str(scn.path), network=Path(scn.network), sumo_args=args,
        step_length=float(scn.step_length), begin=float(scn.begin),
        duration=float(scn.duration), seed=seed, method=method,
        planner=_planner_dict(scn.planner, method, seed, e.length, e.width),
        radius=float(scn.perception.radius), ego_id=e.id, insert=insert,
        takeover=e.takeover, start_lat=float(e.start_lat),
        init_speed=float(e.depart_speed) if e.insert else None,
        jaywalkers=list(scn.jaywalkers),
    )


def _sumocfg_values(cfg: Path) -> dict[str, str]:
    try:
        root = ET.parse(cfg).getroot()
    except (ET.ParseError, OSError) as exc:
        raise ValueError(f"{cfg}: cannot read SUMO configuration: {exc}") from exc
    out = {}
    for el in root.iter():
        if "value" in el.attrib:
            out[el.tag] = el.attrib["value"]
    return out


def _time_value(v: str) -> float:
    if ":" in v:
        parts = [float(p) for p in v.split(":")]
        while len(parts) < 3:
            parts.insert(0, 0.0)
        return parts[-3] * 3600 + parts[-2] * 60 + parts[-1]
    return float(v)


def spec_from_sumocfg(cfg: str | os.PathLike, ego: str = "auto", begin: float = 0.0,
                      duration: float = 60.0, method: str | None = None, seed: int | None = None,
                      planner: dict[str, Any] | None = None, radius: float = 60.0,
                      sumo_args: list[str] | None = None) -> RunSpec:
    """A RunSpec for an existing SUMO configuration and ego id (or ``"auto"``)."""
    cfg = Path(cfg)
    if not cfg.is_file():
        raise ValueError(f"SUMO configuration not found: {cfg}")
    if not (isinstance(duration, int | float) and math.isfinite(duration) and duration > 0):
        raise ValueError(f"--duration must be a positive number of seconds, got {duration}")
    if not (isinstance(begin, int | float) and math.isfinite(begin) and begin >= 0):
        raise ValueError(f"--begin must be a time >= 0 s, got {begin}")
    if not ego:
        raise ValueError("--ego: give a vehicle id or 'auto'")
    vals = _sumocfg_values(cfg)
    net = vals.get("net-file")
    if not net:
        raise ValueError(f"{cfg}: no net-file in the configuration")
    net_path = (cfg.parent / net.split(",")[0]).resolve()
    if not net_path.is_file():
        raise ValueError(f"{cfg}: network file not found: {net_path}")
    step = float(vals.get("step-length", 1.0))
    cfg_begin = _time_value(vals.get("begin", "0"))
    seed_v = 0 if seed is None else int(seed)
    method = method or (planner or {}).get("method", "time-scale")
    args = []
    if seed is not None:
        args += ["--seed", str(seed_v)]
    args += list(sumo_args or [])
    return RunSpec(
        name=cfg.stem, scenario_file=str(cfg.resolve()), network=net_path, sumo_args=args,
        step_length=step, begin=max(float(begin), cfg_begin), duration=float(duration),
        seed=seed_v, method=method, planner=_planner_dict(planner or {}, method, seed_v),
        radius=float(radius), ego_id="" if ego == "auto" else ego,
        auto_ego=ego == "auto", strict_present=ego != "auto",
        takeover=None if ego == "auto" else max(float(begin), cfg_begin),
        extend_route=True, duration_from_takeover=True, sumocfg=cfg.resolve(),
    )

AUTO_CLEARANCE = 15.0  # m: `--ego auto` skips cars departing next to another vehicle


def _pick_auto(sumo: Any) -> str:
    """A passenger car (vClass passenger, length <= 6 m) among the vehicles just departed,
    with no other vehicle within AUTO_CLEARANCE m on its edge (a car inserted beside
    another would start the run inside a near-collision)."""
    for vid in sorted(sumo.simulation.getDepartedIDList()):
        try:
            if (sumo.vehicle.getVehicleClass(vid) != "passenger"
                    or sumo.vehicle.getLength(vid) > 6.0):
                continue
            x, y = sumo.vehicle.getPosition(vid)
            others = [o for o in sumo.edge.getLastStepVehicleIDs(sumo.vehicle.getRoadID(vid))
                      if o != vid]
            if all(math.dist((x, y), sumo.vehicle.getPosition(o)) > AUTO_CLEARANCE
                   for o in others):
                return vid
        except Exception:  # noqa: BLE001 - vanished within the step
            continue
    return ""


def _require_present(sumo: Any, ego_id: str, t: float) -> None:
    if ego_id in sumo.vehicle.getIDList():
        return
    try:
        sumo.vehicle.getRoute(ego_id)  # known to SUMO but not on the road
    except Exception:  # noqa: BLE001
        raise ValueError(f"--ego: unknown vehicle id {ego_id!r} (not in the simulation at "
                         f"t={t:g} s)") from None
    raise ValueError(f"--ego: vehicle {ego_id!r} has not departed yet at t={t:g} s "
                     f"(use --begin to take it over later, or --ego auto)")
