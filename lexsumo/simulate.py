"""The closed loop for one run: SUMO + EgoController -> steps.parquet, run.json, fcd.xml.

``run(scenario, ...)`` runs a TOML scenario; ``run_sumocfg(cfg, ego=..., ...)`` runs any
existing SUMO configuration (real city networks included). Both build the same
:class:`lexsumo.sumo.controller.EgoController` the plugin API exposes, and talk to
SUMO only through ``lexsumo.sumo`` objects.

Per step (SUMO step ``dt``, e.g. 0.1 s): ``simulationStep`` -> controller.step()
(perceive at t, plan, integrate u_0 over dt, moveToXY for t + dt) -> one row.
A row at time t holds the ego state at t, the input applied over [t, t + dt], the
plan made at t, and each rule's violation of the executed motion over [t, t + dt]
(``planner.evaluate_motion`` on the scene perceived at t).

End reasons (``run.json["end_reason"]``): ``time_limit``, ``arrived``,
``ego_removed``, ``teleported``, ``off_route``, ``not_departed``, ``sumo_error``,
``error``.
The parquet is written in a ``finally`` (rows so far are kept on any failure) and
``run.json`` last, atomically (tmp + rename): a run directory is complete when
run.json exists.
"""

from __future__ import annotations

import json
import math
import os
import platform
import sys
import time
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

BASE_COLUMNS = ("time", "x", "y", "heading", "speed", "accel", "steer", "rank", "plan_ms",
                "n_agents", "collision")
EXTRA_COLUMNS = ("fallback", "sumo_collision", "route_s", "lat")
BOOL_COLUMNS = {"collision", "fallback", "sumo_collision"}
INT_COLUMNS = {"rank", "n_agents"}
SUMO_METHOD = "sumo"
AUTO_SEARCH_S = 3600.0  # s after --begin within which `--ego auto` must find a car

_PLANNERS: dict[str, Any] = {}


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
    if method and method != SUMO_METHOD:
        d["method"] = method
    d.setdefault("seed", seed)
    if seed is not None:
        d["seed"] = seed
    if length is not None and "vehicle" not in d:
        d["vehicle"] = {"length": float(length), "width": float(width)}
    return d


def spec_from_scenario(scn: Any, method: str | None, seed: int | None) -> RunSpec:
    """A RunSpec from a loaded ``lexsumo.scenario.Scenario``."""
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


def _get_planner(cfg: dict[str, Any]) -> Any:
    """One Planner (and one JIT compile) per planner config per process."""
    from lexsumo.planner import Planner, PlannerConfig

    config = PlannerConfig.from_dict(cfg)
    key = repr(config)  # equal configs share one Planner (and its compiled solver)
    p = _PLANNERS.get(key)
    if p is None:
        p = _PLANNERS[key] = Planner(config)
    if hasattr(p, "reset"):
        p.reset()
    elif hasattr(p, "_prev_u"):
        p._prev_u = None  # no warm start carried between runs: runs are deterministic
    return p


def _versions(session: Any) -> dict[str, str]:
    import jax

    import lexsumo

    return {"lexsumo": lexsumo.__version__, "sumo": session.version() if session else "",
            "jax": jax.__version__, "numpy": np.__version__,
            "python": platform.python_version()}


def _write_parquet(path: Path, rows: list[dict], rule_names: tuple[str, ...]) -> None:
    import pyarrow as pa
    import pyarrow.parquet as pq

    cols = list(BASE_COLUMNS) + list(rule_names) + list(EXTRA_COLUMNS)
    data: dict[str, Any] = {}
    for c in cols:
        vals = [r.get(c) for r in rows]
        if c in BOOL_COLUMNS:
            data[c] = pa.array([bool(v) for v in vals], type=pa.bool_())
        elif c in INT_COLUMNS:
            data[c] = pa.array([int(v) for v in vals], type=pa.int64())
        else:
            data[c] = pa.array([float("nan") if v is None else float(v) for v in vals],
                               type=pa.float64())
    tmp = path.with_suffix(".parquet.tmp")
    pq.write_table(pa.table(data), tmp)
    os.replace(tmp, path)


def _write_json_atomic(path: Path, obj: dict) -> None:
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(obj, indent=2, default=_json_default) + "\n")
    os.replace(tmp, path)


def _json_default(o: Any) -> Any:
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, Path):
        return str(o)
    return str(o)


def _median(xs: list[float]) -> float:
    return float(np.median(xs)) if xs else 0.0


def _summary(rows: list[dict], rule_names: tuple[str, ...], dt: float, wall_s: float,
             timings: dict[str, list[float]], takeover: float | None) -> dict[str, Any]:
    n = len(rows)
    sim_s = n * dt
    out: dict[str, Any] = {
        "steps": n,
        "takeover_time": takeover,
        "end_time": rows[-1]["time"] + dt if rows else None,
        "sim_s": sim_s,
        "wall_s": wall_s,
        "realtime_factor": sim_s / wall_s if wall_s > 0 else None,
        "collision": any(r["collision"] for r in rows),
        "collision_steps": int(sum(r["collision"] for r in rows)),
        "sumo_collision": any(r["sumo_collision"] for r in rows),
        "fallback_steps": int(sum(r["fallback"] for r in rows)),
        "distance_m": float(sum(r["speed"] for r in rows) * dt),
        "min_speed": float(min((r["speed"] for r in rows), default=0.0)),
        "mean_speed": float(np.mean([r["speed"] for r in rows])) if rows else 0.0,
        "violation_max": {k: float(max((r[k] for r in rows), default=0.0)) for k in rule_names},
        "violation_sum": {k: float(sum(r[k] for r in rows)) for k in rule_names},
        "final_violation": {k: float(rows[-1][k]) if rows else None for k in rule_names},
        "max_rank": int(max((r["rank"] for r in rows), default=0)),
        "timing_ms": {k: _median(v) for k, v in timings.items()},
    }
    return out


def run(scenario: Any, *, method: str | None = None, seed: int | None = None,
        out_dir: str | os.PathLike, overrides: dict[str, Any] | None = None,
        quiet: bool = True, progress: bool = False, gui: bool = False,
        replan_every: int | None = None, hook: Any = None, planner: Any = None) -> dict:
    """Run one scenario (a TOML path or a loaded Scenario); returns the run.json content.

    ``method``: a planner method or ``"sumo"`` (SUMO drives; rules evaluated).
    ``seed``: SUMO ``--seed`` and planner seed (default: the scenario's).
    ``overrides``: dotted keys applied with ``lexsumo.scenario.apply_overrides``.
    ``replan_every``: plan every k SUMO steps; None (default) = every planner step
    ``planner.dt`` (0.5 s, the paper's receding horizon: k = 5 at 0.1 s SUMO steps), with an
    immediate re-plan when the stored plan would break a rule above its rank.
    ``hook(t, sumo_module)``: called after each SUMO step (tests use it to inject faults).
    ``planner``: a prebuilt Planner instead of one from the scenario's ``[planner]`` table.
    Bad input raises ValueError before anything is written.
    """
    from lexsumo.scenario import apply_overrides, load_scenario

    scn = load_scenario(scenario) if isinstance(scenario, str | os.PathLike) else scenario
    if overrides:
        scn = apply_overrides(scn, overrides)
    spec = spec_from_scenario(scn, method, seed)
    return execute(spec, out_dir=out_dir, quiet=quiet, progress=progress, gui=gui,
                   replan_every=replan_every, hook=hook, planner=planner)


def run_sumocfg(cfg: str | os.PathLike, *, ego: str = "auto", begin: float = 0.0,
                duration: float = 60.0, method: str | None = None, seed: int | None = None,
                out_dir: str | os.PathLike, planner: dict[str, Any] | None = None,
                radius: float = 60.0, quiet: bool = True, progress: bool = False,
                gui: bool = False, replan_every: int | None = None, hook: Any = None,
                planner_obj: Any = None) -> dict:
    """Take over ``ego`` (an id or ``"auto"``) in an existing SUMO configuration."""
    spec = spec_from_sumocfg(cfg, ego, begin, duration, method, seed, planner, radius)
    return execute(spec, out_dir=out_dir, quiet=quiet, progress=progress, gui=gui,
                   replan_every=replan_every, hook=hook, planner=planner_obj)


def _insert_ego(sumo: Any, spec: RunSpec, net: Any) -> None:
    ins = spec.insert
    assert ins is not None
    v = sumo.vehicle
    tid = "lexsumo_ego_type"
    sumo.vehicletype.copy("DEFAULT_VEHTYPE", tid)
    sumo.vehicletype.setVehicleClass(tid, ins["vtype"])
    sumo.vehicletype.setLength(tid, float(ins["length"]))
    sumo.vehicletype.setWidth(tid, float(ins["width"]))
    sumo.vehicletype.setSpeedFactor(tid, 1.0)
    sumo.vehicletype.setSpeedDeviation(tid, 0.0)
    rid = f"lexsumo_route_{spec.ego_id}"
    sumo.route.add(rid, ins["route"])
    v.add(spec.ego_id, rid, typeID=tid, depart=f"{ins['depart']:g}",
          departLane=str(int(ins["depart_lane"])), departPos=f"{ins['depart_pos']:g}",
          departSpeed=f"{ins['depart_speed']:g}")


def execute(spec: RunSpec, *, out_dir: str | os.PathLike, quiet: bool = True,
            progress: bool = False, gui: bool = False, replan_every: int | None = None,
            hook: Any = None, planner: Any = None) -> dict:
    """Run a RunSpec; see the module docstring for the outputs and end reasons."""
    from lexsumo.sumo.controller import EgoController, EgoFault
    from lexsumo.sumo.network import load_network
    from lexsumo.sumo.pedestrians import Jaywalker
    from lexsumo.sumo.session import SumoSession, headless_config, sumo_errors

    if replan_every is not None and replan_every < 1:
        raise ValueError(f"replan_every must be an integer >= 1, got {replan_every}")
    # ---- validate before anything runs or is written
    net = load_network(spec.network)
    if spec.insert is not None:
        net.check_route(spec.insert["route"])
        edge0 = spec.insert["route"][0]
        n_lanes = len(net.edge_lanes[edge0])
        lane = int(spec.insert["depart_lane"])
        if not 0 <= lane < n_lanes:
            raise ValueError(f"ego.depart_lane: edge {edge0!r} has lanes 0..{n_lanes - 1}, "
                             f"got {lane}")
        if spec.insert["vtype"] not in net.lanes[net.edge_lanes[edge0][lane]].allowed:
            raise ValueError(f"ego.depart_lane: lane {edge0}_{lane} does not allow "
                             f"vClass {spec.insert['vtype']!r} (a sidewalk?)")
    for i, j in enumerate(spec.jaywalkers):
        Jaywalker(j, net, i)  # raises ValueError on a bad lane point
    if planner is None:
        planner = _get_planner(spec.planner)
    elif hasattr(planner, "_prev_u"):
        planner._prev_u = None
    rule_names = tuple(planner.rule_names)

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    for stale in ("run.json", "steps.parquet"):
        (out / stale).unlink(missing_ok=True)
    fcd = out / "fcd.xml"
    err_log = out / "sumo.log"
    args = list(spec.sumo_args)
    if spec.sumocfg is not None:
        cfg = spec.sumocfg if gui else headless_config(spec.sumocfg, out / "sumo.sumocfg")
        args = ["-c", str(cfg), *args]
    args += [
        "--fcd-output", str(fcd),
        "--collision.check-junctions", "true",
        "--collision.action", "warn",
        "--collision.mingap-factor", "0",  # physical contact only (default: gap < minGap)
        "--no-step-log", "true",
        "--duration-log.disable", "true",
    ]
    if not any(a == "--seed" for a in args):
        args += ["--seed", str(spec.seed)]
    session = SumoSession(args, gui=gui, error_log=err_log)
    rows: list[dict] = []
    timings: dict[str, list[float]] = {"sumo_ms": [], "perceive_ms": [], "plan_ms": [],
                                       "actuate_ms": []}
    end_reason, error, status = "time_limit", None, "ok"
    ctrl = None
    wall0 = time.perf_counter()
    user_error: ValueError | None = None
    bar = None
    try:
        session.start()
        sumo = session.module
        errors = session.error_types()
        if spec.insert is not None:
            _insert_ego(sumo, spec, net)
        try:
            import tqdm

            total = int(round(spec.duration / spec.step_length))
            bar = tqdm.tqdm(total=total, unit="step", file=sys.stderr,
                            disable=not progress or quiet, desc=spec.name, leave=False)
        except ImportError:  # pragma: no cover
            bar = None
        ego_id = spec.ego_id
        t_end = None if spec.duration_from_takeover else spec.begin + spec.duration

        def make_ctrl(vid: str) -> Any:
            return EgoController(
                vid, planner, sumo_module=sumo, network=str(spec.network), radius=spec.radius,
                method=SUMO_METHOD if spec.method == SUMO_METHOD else None,
                takeover_time=spec.takeover, start_lat=spec.start_lat,
                init_speed=spec.init_speed, extend_route=spec.extend_route,
                jaywalkers=spec.jaywalkers, replan_every=replan_every)

        try:
            if ego_id:
                ctrl = make_ctrl(ego_id)
            while True:
                t0 = time.perf_counter()
                session.step()
                sumo_ms = (time.perf_counter() - t0) * 1e3
                t = session.time
                if hook is not None:
                    hook(t, sumo)
                if ctrl is None:  # --ego auto: wait for a passenger car departing after begin
                    if t >= spec.begin - 1e-9:
                        ego_id = _pick_auto(sumo)
                    if not ego_id:
                        if (t > spec.begin + AUTO_SEARCH_S
                                or sumo.simulation.getMinExpectedNumber() <= 0):
                            raise ValueError(f"--ego auto: no passenger car departs after "
                                             f"t={spec.begin:g} s")
                        continue
                    spec.ego_id = ego_id
                    ctrl = make_ctrl(ego_id)
                if spec.strict_present and not ctrl.active and t >= spec.begin - 1e-9:
                    _require_present(sumo, ego_id, t)
                row = ctrl.step()
                if t_end is None and ctrl.active:
                    t_end = ctrl.takeover_at + spec.duration
                if row is not None:
                    rows.append(row)
                    timings["sumo_ms"].append(sumo_ms)
                    timings["perceive_ms"].append(row["_perceive_ms"])
                    if row.get("_planned", True):
                        timings["plan_ms"].append(row["plan_ms"])
                    timings["actuate_ms"].append(row["_actuate_ms"])
                    if bar is not None:
                        bar.update(1)
                if ctrl.finished:
                    end_reason = ctrl.end_reason or "arrived"
                    break
                limit = t_end if t_end is not None else spec.begin + spec.duration
                if t + spec.step_length >= limit - 1e-9:
                    if not ctrl.active:
                        end_reason, status = "not_departed", "failed"
                        error = f"ego {ego_id!r} did not depart before t={t:g} s"
                    break
        except EgoFault as exc:
            end_reason, error, status = exc.reason, str(exc), "failed"
        except ValueError:
            raise
        except errors as exc:
            end_reason, status = "sumo_error", "failed"
            error = sumo_errors(err_log) or f"{type(exc).__name__}: {exc}"
        except Exception as exc:  # noqa: BLE001 - record any failure, keep the rows
            end_reason, status = "error", "failed"
            error = f"{type(exc).__name__}: {exc}"
    except ValueError as exc:
        user_error = exc
    finally:
        if bar is not None:
            bar.close()
        wall = time.perf_counter() - wall0
        if ctrl is not None:
            ctrl.close(flush=False)  # session.close() takes the flushing step
        session.close()
        if user_error is None:
            _write_parquet(out / "steps.parquet", rows, rule_names)
    if user_error is not None:
        raise user_error
    result = {
        "scenario": spec.name,
        "scenario_file": spec.scenario_file,
        "method": spec.method,
        "seed": spec.seed,
        "ego": spec.ego_id,
        "rules": list(rule_names),
        "versions": _versions(session),
        "end_reason": end_reason,
        "status": status,
        "error": error,
        "step_length": spec.step_length,
        "replan_every": ctrl.replan_every if ctrl is not None else replan_every,
        "planner": spec.planner,
        "summary": _summary(rows, rule_names, spec.step_length, wall, timings,
                            ctrl.takeover_at if ctrl is not None else None),
    }
    _write_json_atomic(out / "run.json", result)
    return result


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
