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

import os
import sys
import time
from pathlib import Path
from typing import Any

from lexsumo.run.records import (  # noqa: F401 - re-exported (public names of this module)
    BASE_COLUMNS,
    BOOL_COLUMNS,
    EXTRA_COLUMNS,
    INT_COLUMNS,
    _json_default,
    _median,
    _summary,
    _versions,
    _write_json_atomic,
    _write_parquet,
)
from lexsumo.run.spec import (  # noqa: F401 - re-exported (public names of this module)
    AUTO_CLEARANCE,
    AUTO_SEARCH_S,
    SUMO_METHOD,
    RunSpec,
    _pick_auto,
    _planner_dict,
    _require_present,
    _sumocfg_values,
    _time_value,
    spec_from_scenario,
    spec_from_sumocfg,
)

_PLANNERS: dict[str, Any] = {}


def _get_planner(cfg: dict[str, Any]) -> Any:
    """One Planner (and one JIT compile) per planner config per process."""
    from lexsumo.driving.planner import Planner, PlannerConfig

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


def run(scenario: Any, *, method: str | None = None, seed: int | None = None,
        out_dir: str | os.PathLike, overrides: dict[str, Any] | None = None,
        quiet: bool = True, progress: bool = False, gui: bool = False,
        replan_every: int | None = None, hook: Any = None, planner: Any = None) -> dict:
    """Run one scenario (a TOML path or a loaded Scenario); returns the run.json content.

    ``method``: a planner method or ``"sumo"`` (SUMO drives; rules evaluated).
    ``seed``: SUMO ``--seed`` and planner seed (default: the scenario's).
    ``overrides``: dotted keys applied with ``lexsumo.run.scenario.apply_overrides``.
    ``replan_every``: plan every k SUMO steps; None (default) = every planner step
    ``planner.dt`` (0.5 s, the paper's receding horizon: k = 5 at 0.1 s SUMO steps), with an
    immediate re-plan when the stored plan would break a rule above its rank.
    ``hook(t, sumo_module)``: called after each SUMO step (tests use it to inject faults).
    ``planner``: a prebuilt Planner instead of one from the scenario's ``[planner]`` table.
    Bad input raises ValueError before anything is written.
    """
    from lexsumo.run.scenario import apply_overrides, load_scenario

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
