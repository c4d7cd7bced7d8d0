"""The closed loop of one run: SUMO + EgoController -> steps.parquet, run.json, fcd.xml,
tripinfo.xml, ego.vtype.add.xml (``lexsumo.run.outputs``), sumo.log.

run.json also records ``sumo_command`` (the SUMO command line actually started), ``seed``
(the SUMO seed in effect), ``network``, ``tripinfo`` (the ego's entry), ``fcd`` (mode)
and ``compile_s`` (the controller's, when it has one). User SUMO options are checked
first (``lexsumo.run.paths``): nothing is written before they pass.

``closed_loop(spec, out_dir=...)`` runs a :class:`lexsumo.run.spec.RunSpec` (already
validated by ``lexsumo.run.spec``; the public entry points are ``lexsumo.run.api``). It
builds the :class:`lexsumo.sumo.controller.EgoController` the plugin API exposes and
talks to SUMO only through ``lexsumo.sumo`` objects.

Per step (SUMO step ``dt``, e.g. 0.1 s): ``simulationStep`` -> controller.step()
(perceive at t, plan, integrate u_0 over dt, moveToXY for t + dt) -> one
``lexsumo.schema.StepRecord``. A row at time t holds the ego state at t, the input
applied over [t, t + dt], the plan made at t, and each rule's violation of the executed
motion over [t, t + dt] (``planner.evaluate_motion`` on the scene perceived at t).

End reasons (``run.json["end_reason"]``): ``time_limit``, ``arrived``,
``ego_removed``, ``teleported``, ``off_route``, ``not_departed``, ``sumo_error``,
``error``. The parquet is written in a ``finally`` (rows so far are kept on any failure
but bad input) and ``run.json`` last, atomically: a run directory is complete when
run.json exists.
"""

from __future__ import annotations

import dataclasses
import os
import sys
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from lexsumo.run.records import summarise, versions, write_run_json, write_steps
from lexsumo.run.spec import AUTO_SEARCH_S, RunSpec
from lexsumo.schema import STATUS_FAILED, STATUS_OK, SUMO_METHOD, RunRecord
from lexsumo.sumo.vehicles import (
    AUTO_CLEARANCE,
    expected_vehicles,
    insert_ego,
    pick_auto_ego,
    require_present,
)

if TYPE_CHECKING:
    from lexsumo.driving.planner import PlannerConfig

_PLANNERS: dict[str, Any] = {}
DRAIN_EVERY = 256  # records read at a time, the newest as many kept (a multiple of EVAL_BATCH)
AUTO_REPORT_S = 5.0  # s of wall time between `--ego auto` search lines


def get_planner(config: PlannerConfig) -> Any:
    """One Planner (and one JIT compile) per planner config per process, reset."""
    from lexsumo.driving.planner import Planner

    key = repr(config)  # equal configs share one Planner (and its compiled solver)
    p = _PLANNERS.get(key)
    if p is None:
        p = _PLANNERS[key] = Planner(config)
    return _reset(p)


def _reset(planner: Any) -> Any:
    """No warm start carried between runs: runs are deterministic."""
    if hasattr(planner, "reset"):
        planner.reset()
    elif hasattr(planner, "_prev_u"):
        planner._prev_u = None
    return planner


@dataclass
class _Outcome:
    """What the loop collected: rows, per-step timings, how it ended."""

    rows: list[dict[str, Any]] = field(default_factory=list)
    timings: dict[str, list[float]] = field(default_factory=lambda: {
        "sumo_ms": [], "perceive_ms": [], "plan_ms": [], "actuate_ms": []})
    end_reason: str = "time_limit"
    status: str = STATUS_OK
    error: str | None = None
    ctrl: Any = None
    vtype: dict[str, str] | None = None  # the ego's vType, read at takeover
    queue: list[tuple[Any, float]] = field(default_factory=list)  # records not yet read

    def fail(self, reason: str, error: str) -> None:
        self.end_reason, self.status, self.error = reason, STATUS_FAILED, error

    def add(self, rec: Any, sumo_ms: float) -> None:
        """Keep ``rec``; its row is read by :meth:`drain` (the ``sumo`` method's records
        get their rules in batches: reading each at once would evaluate them one by one)."""
        self.queue.append((rec, sumo_ms))
        if len(self.queue) >= 2 * DRAIN_EVERY:
            self.drain(DRAIN_EVERY)

    def drain(self, n: int | None = None) -> None:
        """The rows and timings of the oldest ``n`` queued records (all if None), in
        order. The newest ``DRAIN_EVERY`` stay queued while the loop runs: with the
        ``sumo`` method's second process (``--second-process``) their rules may not be
        scored yet, and reading them would make SUMO's process wait for the worker."""
        n = len(self.queue) if n is None else n
        queue, self.queue = self.queue[:n], self.queue[n:]
        for rec, sumo_ms in queue:
            self._add(rec, sumo_ms)

    def _add(self, rec: Any, sumo_ms: float) -> None:
        row, perceive_ms, actuate_ms, planned = _unpack(rec)
        self.rows.append(row)
        self.timings["sumo_ms"].append(sumo_ms)
        self.timings["perceive_ms"].append(perceive_ms)
        if planned:
            self.timings["plan_ms"].append(row["plan_ms"])
        self.timings["actuate_ms"].append(actuate_ms)


def _unpack(rec: Any) -> tuple[dict[str, Any], float, float, bool]:
    """(row, perceive ms, actuate ms, planned) of a ``StepRecord``."""
    return rec.row(), rec.timing.perceive_ms, rec.timing.actuate_ms, bool(rec.planned)


def _sumo_args(spec: RunSpec, out: Path, gui: bool, fcd: str
               ) -> tuple[list[str], dict[str, Path]]:
    """SUMO's command line (without the binary) and the output files lexsumo reads.

    Checks first (nothing is written before): user output paths inside ``out``."""
    from lexsumo.run.outputs import checked_user_args, output_args
    from lexsumo.sumo.session import headless_config

    args = checked_user_args(list(spec.sumo_args), out)
    extra, files = output_args(args, out, fcd, spec.ego_id, spec.begin)
    if spec.sumocfg is not None:
        out.mkdir(parents=True, exist_ok=True)
        cfg = spec.sumocfg if gui else headless_config(spec.sumocfg, out / "sumo.sumocfg")
        args = ["-c", str(cfg), *args]
    args += extra + [
        "--collision.check-junctions", "true",
        "--collision.action", "warn",
        "--collision.mingap-factor", "0",  # physical contact only (default: gap < minGap)
        "--no-step-log", "true",
        "--duration-log.disable", "true",
    ]
    if spec.pass_seed and "--seed" not in args:
        args += ["--seed", str(spec.seed)]
    return args, files


def _progress_bar(spec: RunSpec, enabled: bool) -> Any:
    try:
        import tqdm
    except ImportError:  # pragma: no cover
        return None
    return tqdm.tqdm(total=int(round(spec.duration / spec.step_length)), unit="step",
                     file=sys.stderr, disable=not enabled, desc=spec.name, leave=False)


class _AutoSearch:
    """``--ego auto``: a passenger car departing after ``spec.begin`` with room around
    it (:func:`lexsumo.sumo.vehicles.pick_auto_ego`); while the search runs, a line on
    stderr every ``AUTO_REPORT_S`` s of wall time (unless quiet): in a jammed network
    every car may depart beside another, and the search goes on for ``AUTO_SEARCH_S``
    s of simulated time."""

    def __init__(self, spec: RunSpec, report: bool) -> None:
        self.spec, self.report = spec, report
        self.tally: Counter[str] = Counter()
        self._next = time.perf_counter() + AUTO_REPORT_S

    def __call__(self, sumo: Any, t: float) -> str:
        """The car picked at ``t`` s, "" while none has departed; a ValueError when
        none will."""
        spec = self.spec
        vid = pick_auto_ego(sumo, self.tally) if t >= spec.begin - 1e-9 else ""
        if vid:
            return vid
        if t > spec.begin + AUTO_SEARCH_S or expected_vehicles(sumo) <= 0:
            raise ValueError(f"--ego auto: no passenger car departed with "
                             f"{AUTO_CLEARANCE:g} m clear on its edge between t="
                             f"{spec.begin:g} and {t:g} s ({self._counts()}); pick one "
                             f"with --ego ID")
        if self.report and time.perf_counter() >= self._next:
            self._next = time.perf_counter() + AUTO_REPORT_S
            print(f"--ego auto: searching at t={t:g} s ({self._counts()}, none with "
                  f"{AUTO_CLEARANCE:g} m clear yet)", file=sys.stderr, flush=True)
        return ""

    def _counts(self) -> str:
        return (f"{self.tally['departed']} vehicles departed, "
                f"{self.tally['cars']} of them passenger cars")


def _drive(session: Any, spec: RunSpec, planner: Any, res: _Outcome,
           replan_every: int | None, hook: Any, bar: Any,
           ctrl_kwargs: dict[str, Any] | None = None, report: bool = False) -> None:
    """Step SUMO until the run ends, filling ``res``; run failures are recorded in
    ``res``, a ValueError (bad input only seen while running) propagates. ``report``:
    the ``--ego auto`` search's progress lines on stderr."""
    from lexsumo.sumo.controller import EgoController, EgoFault
    from lexsumo.sumo.session import sumo_errors
    from lexsumo.sumo.vehicles import ego_vtype

    sumo, errors = session.module, session.error_types()

    def make_ctrl(vid: str) -> Any:
        return EgoController(
            vid, planner, sumo_module=sumo, network=str(spec.network), radius=spec.radius,
            method=SUMO_METHOD if spec.method == SUMO_METHOD else None,
            takeover_time=spec.takeover, start_lat=spec.start_lat,
            init_speed=spec.init_speed, extend_route=spec.extend_route,
            jaywalkers=spec.jaywalkers, replan_every=replan_every, **(ctrl_kwargs or {}))

    t_end = None if spec.duration_from_takeover else spec.begin + spec.duration
    auto = _AutoSearch(spec, report)
    try:
        res.ctrl = make_ctrl(spec.ego_id) if spec.ego_id else None
        while True:
            t0 = time.perf_counter()
            session.step()
            sumo_ms = (time.perf_counter() - t0) * 1e3
            t = session.time
            if hook is not None:
                hook(t, sumo)
            if res.ctrl is None:
                spec.ego_id = auto(sumo, t)
                if not spec.ego_id:
                    continue
                res.ctrl = make_ctrl(spec.ego_id)
            ctrl = res.ctrl
            if spec.strict_present and not ctrl.active and t >= spec.begin - 1e-9:
                require_present(sumo, spec.ego_id, t)
            rec = ctrl.step()
            if res.vtype is None and ctrl.active:
                res.vtype = ego_vtype(sumo, spec.ego_id)
            if t_end is None and ctrl.active:
                t_end = ctrl.takeover_at + spec.duration
            if rec is not None:
                res.add(rec, sumo_ms)
                if bar is not None:
                    bar.update(1)
            if ctrl.finished:
                res.end_reason = ctrl.end_reason or "arrived"
                return
            limit = t_end if t_end is not None else spec.begin + spec.duration
            if t + spec.step_length >= limit - 1e-9:
                if not ctrl.active:
                    res.fail("not_departed", f"ego {spec.ego_id!r} did not depart before "
                             f"t={t:g} s")
                return
    except EgoFault as exc:
        res.fail(exc.reason, str(exc))
    except ValueError:
        raise
    except errors as exc:
        res.fail("sumo_error", sumo_errors(session.error_log)
                 or f"{type(exc).__name__}: {exc}")
    except Exception as exc:  # noqa: BLE001 - record any failure, keep the rows
        res.fail("error", f"{type(exc).__name__}: {exc}")


def _ctrl_kwargs(gui_delay_ms: float | None, observe_process: bool = False
                 ) -> dict[str, Any]:
    """``gui_delay_ms`` for the controller, only when given and accepted; and
    ``observe_process`` when set."""
    extra = {"observe_process": True} if observe_process else {}
    if gui_delay_ms is None:
        return extra
    import inspect

    from lexsumo.sumo.controller import EgoController

    params = inspect.signature(EgoController.__init__).parameters
    if "gui_delay_ms" not in params and not any(
            p.kind is p.VAR_KEYWORD for p in params.values()):
        raise ValueError("--delay: this EgoController does not support a GUI delay yet")
    return {"gui_delay_ms": float(gui_delay_ms), **extra}


def _finish_files(out: Path, files: dict[str, Path], fcd: str, res: _Outcome,
                  ego: str) -> dict[str, Any]:
    """After SUMO closed: fcd.xml filtered, ego.vtype.add.xml, the ego's tripinfo, the
    other vehicles' time loss."""
    from lexsumo.run.outputs import (
        VTYPE_FILE,
        filter_fcd,
        others_time_loss,
        read_ssm,
        read_tripinfo,
        write_vtype,
    )

    if fcd == "ego" and "fcd_raw" in files:
        filter_fcd(files["fcd_raw"], out / "fcd.xml", ego)
    if res.vtype is not None:
        write_vtype(out / VTYPE_FILE, res.vtype)
    extra: dict[str, Any] = {"fcd": fcd}
    trip = read_tripinfo(files["tripinfo"], ego)
    if trip is not None:
        extra["tripinfo"] = trip
    others = others_time_loss(files["tripinfo"], ego)
    if others is not None:
        extra["traffic"] = others
    ssm = read_ssm(files["ssm"], ego) if "ssm" in files else None
    if ssm is not None:
        extra["ssm"] = ssm
    return extra


def closed_loop(spec: RunSpec, *, out_dir: str | os.PathLike, quiet: bool = True,
                progress: bool = False, gui: bool = False, replan_every: int | None = None,
                hook: Any = None, planner: Any = None, fcd: str = "ego",
                gui_delay_ms: float | None = None, observe_process: bool = False
                ) -> dict[str, Any]:
    """Run a RunSpec into ``out_dir``; returns the run.json content (see the module doc).

    ``planner``: a prebuilt planner instead of one built from ``spec.planner``;
    ``fcd``: ``ego`` | ``all`` | ``none`` (``lexsumo.run.outputs``); ``gui_delay_ms``:
    passed to the controller (sumo-gui delay) when given; ``observe_process``: with the
    ``sumo`` method, perception and rules in a second process (the same records).
    """
    from lexsumo.run.paths import check_out_dir
    from lexsumo.sumo.session import SumoSession, sumo_binary

    if replan_every is not None and replan_every < 1:
        raise ValueError(f"replan_every must be an integer >= 1, got {replan_every}")
    out = check_out_dir(out_dir)
    ctrl_kwargs = _ctrl_kwargs(gui_delay_ms, observe_process and not gui)
    args, files = _sumo_args(spec, out, gui, fcd)  # checks before anything is written
    given = planner is not None
    planner = _reset(planner) if given else get_planner(spec.planner)
    rule_names = tuple(planner.rule_names)
    if not given and spec.insert is None:
        # a demand ego (.sumocfg): the controller builds the planner at takeover with
        # the vehicle parameters of the ego's SUMO vType (bus, truck, ...)
        planner = spec.planner
    out.mkdir(parents=True, exist_ok=True)
    for stale in ("run.json", "steps.parquet"):
        (out / stale).unlink(missing_ok=True)
    session = SumoSession(args, gui=gui, error_log=out / "sumo.log")
    res, bar, bad_input = _Outcome(), None, False
    wall0 = time.perf_counter()
    try:
        session.start()
        if spec.insert is not None:
            insert_ego(session.module, spec.ego_id, spec.insert)
        bar = _progress_bar(spec, progress and not quiet)
        _drive(session, spec, planner, res, replan_every, hook, bar, ctrl_kwargs,
               report=not quiet)
    except ValueError:
        bad_input = True
        raise
    finally:
        if bar is not None:
            bar.close()
        wall = time.perf_counter() - wall0
        if res.ctrl is not None:
            res.ctrl.close(flush=False)  # session.close() takes the flushing step
        session.close()
        res.drain()
        if not bad_input:
            write_steps(out / "steps.parquet", res.rows, rule_names)
    ctrl = res.ctrl
    extra = {"ego": spec.ego_id, "step_length": spec.step_length,
             "replan_every": ctrl.replan_every if ctrl is not None else replan_every,
             "planner": spec.planner_table, "network": str(spec.network),
             "sumo_command": [sumo_binary("sumo-gui" if gui else "sumo"), *session.started_args]}
    if ctrl is not None and ctrl.active:  # the ego's vehicle model as planned (SI units)
        extra["vehicle"] = dataclasses.asdict(ctrl.params)
        extra["substeps"] = int(ctrl.substeps)
        if ctrl.observe:
            extra["observe_process"] = getattr(ctrl, "remote", None) is not None
    compile_s = getattr(ctrl, "compile_s", None)
    if isinstance(compile_s, int | float):
        extra["compile_s"] = float(compile_s)
    extra.update(_finish_files(out, files, fcd, res, spec.ego_id))
    record = RunRecord(
        scenario=spec.name, scenario_file=spec.scenario_file, method=spec.method,
        seed=spec.seed, rules=list(rule_names), versions=versions(session),
        status=res.status, error=res.error, end_reason=res.end_reason,
        summary=summarise(res.rows, rule_names, spec.step_length, wall, res.timings,
                          ctrl.takeover_at if ctrl is not None else None),
        extra=extra)
    return write_run_json(out / "run.json", record)
