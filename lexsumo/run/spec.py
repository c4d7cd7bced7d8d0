"""RunSpec: everything one closed-loop run needs, from a scenario or a .sumocfg.

``spec_from_scenario`` and ``spec_from_sumocfg`` build it (all input checked there);
``lexsumo.sumo.vehicles`` picks and checks the ego during the run
(``--ego auto`` / an id). No SUMO import here: the .sumocfg is read by
``lexsumo.sumo.config`` (lazily) and the helpers take the running ``sumo`` module.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from lexsumo.core.solvers import METHODS
from lexsumo.schema import SUMO_METHOD

if TYPE_CHECKING:
    from lexsumo.driving.planner import PlannerConfig
    from lexsumo.run.scenario import Scenario

AUTO_SEARCH_S = 3600.0  # s after --begin within which `--ego auto` must find a car


@dataclass
class RunSpec:
    """Everything one run needs (validated): a scenario's or a .sumocfg's.

    ``planner`` is the planner configuration of the run (method and seed applied; the
    scenario's method when ``method`` is ``"sumo"``: its rules score SUMO's driving);
    ``planner_table`` is what run.json records under ``"planner"``.
    """

    name: str
    scenario_file: str
    network: Path
    sumo_args: list[str]
    step_length: float
    begin: float  # takeover window start (scenario: SUMO begin)
    duration: float  # s simulated, after begin (scenario) or after takeover (sumocfg)
    seed: int
    method: str
    planner: PlannerConfig
    planner_table: dict[str, Any]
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
    pass_seed: bool = True  # give SUMO --seed (False: the configuration's own seed)
    begin_hint: str = ""  # appended to "has not departed" errors


def check_method(method: str) -> str:
    """``method`` if it is a planner method or ``"sumo"``, else a one-line ValueError."""
    if method != SUMO_METHOD and method not in METHODS:
        raise ValueError(f"method: unknown {method!r}; valid: {', '.join(METHODS)}, "
                         f"{SUMO_METHOD}")
    return method


def _run_planner(config: PlannerConfig, table: dict[str, Any], method: str, seed: int,
                 vehicle: dict[str, float] | None = None
                 ) -> tuple[PlannerConfig, dict[str, Any]]:
    """The run's config (method, seed and the ego's size applied) and its run.json record."""
    d = dict(table)
    changes: dict[str, Any] = {"seed": seed}
    if method != SUMO_METHOD:
        d["method"] = changes["method"] = method
    d["seed"] = seed
    if vehicle is not None and "vehicle" not in d:
        d["vehicle"] = vehicle
        changes["vehicle"] = vehicle
    return config.replace(**changes), d


def spec_from_scenario(scn: Scenario, method: str | None, seed: int | None) -> RunSpec:
    """A RunSpec from a loaded Scenario; a method its ``[planner]`` cannot take fails here."""
    from lexsumo.run.bounds import check_seed

    seed = check_seed("--seed", "seed", scn.seed if seed is None else seed)
    method = check_method(method or scn.planner.method)
    if not scn.ego.insert:
        _check_demand_ego(scn)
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
    _check_sumo_args(scn.sumo_args, f"{scn.path}: key 'scenario.sumo_args'")
    try:
        config, table = _run_planner(scn.planner, scn.raw.get("planner", {}), method, seed,
                                     {"length": float(e.length), "width": float(e.width)})
    except ValueError as exc:
        raise ValueError(f"{scn.path}: {exc} (method {method!r})") from None
    return RunSpec(
        name=scn.name, scenario_file=str(scn.path), network=Path(scn.network), sumo_args=args,
        step_length=float(scn.step_length), begin=float(scn.begin),
        duration=float(scn.duration), seed=seed, method=method, planner=config,
        planner_table=table, radius=float(scn.perception.radius), ego_id=e.id, insert=insert,
        takeover=e.takeover, start_lat=float(e.start_lat),
        init_speed=float(e.depart_speed) if e.insert else None,
        jaywalkers=list(scn.jaywalkers),
    )


def _check_sumocfg_args(cfg: Path, ego: str, begin: float, duration: float) -> None:
    if not cfg.is_file():
        raise ValueError(f"SUMO configuration not found: {cfg}")
    if not (isinstance(duration, int | float) and math.isfinite(duration) and duration > 0):
        raise ValueError(f"--duration must be a positive number of seconds, got {duration}")
    if not (isinstance(begin, int | float) and math.isfinite(begin) and begin >= 0):
        raise ValueError(f"--begin must be a time >= 0 s, got {begin}")
    if not ego:
        raise ValueError("--ego: give a vehicle id or 'auto'")


def _check_sumo_args(args: list[str], where: str) -> None:
    """Options lexsumo reserves, and output paths outside any run directory."""
    from lexsumo.run.paths import PLACEHOLDER_DIR, option_value, resolve_sumo_outputs

    for a in args:
        if a.split("=")[0] in ("--error-log", "-c", "--configuration-file", "--remote-port"):
            raise ValueError(f"{where}: {a.split('=')[0]} is set by lexsumo; remove it")
    resolve_sumo_outputs(args, PLACEHOLDER_DIR, where)  # the run dir is checked later
    if option_value(args, "--seed") is not None:
        from lexsumo.run.bounds import check_seed

        try:
            value = int(option_value(args, "--seed") or "")
        except ValueError:
            value = option_value(args, "--seed")  # type: ignore[assignment]
        check_seed(where, "--seed", value)
    step = option_value(args, "--step-length")
    if step is not None:
        from lexsumo.run.bounds import STEP_LENGTH, check_range

        try:
            check_range(where, "--step-length", float(step), *STEP_LENGTH)
        except ValueError:
            raise ValueError(f"{where}: --step-length must be within [{STEP_LENGTH[0]:g}, "
                             f"{STEP_LENGTH[1]:g}] s, got {step!r}") from None


def _check_demand_ego(scn: Scenario) -> None:
    """``ego.insert = false``: the id must be a vehicle, trip or flow of the demand."""
    import xml.etree.ElementTree as ET

    ids: set[str] = set()
    flows: set[str] = set()
    for f in [*scn.routes, *scn.additional]:
        try:
            for _, el in ET.iterparse(f):
                if el.tag in ("vehicle", "trip"):
                    ids.add(el.get("id", ""))
                elif el.tag == "flow":
                    flows.add(el.get("id", ""))
                el.clear()
        except (ET.ParseError, OSError):
            return  # SUMO reports a broken demand file itself
    e = scn.ego.id
    if e in ids or any(e.startswith(f"{fl}.") for fl in flows):
        return
    raise ValueError(f"{scn.path}: key 'ego.id' names {e!r}, which is no vehicle, trip or "
                     "flow of scenario.routes (ego.insert = false)")


#: ``--set`` keys a ``-c`` run takes (besides ``planner.<key>``)
SUMOCFG_SET_KEYS = ("planner.<key>", "rules", "rules.<rule>.<param>", "perception.radius",
                    "ego.id")


def sumocfg_overrides(overrides: dict[str, Any], table: dict[str, Any], radius: float,
                      ego: str) -> tuple[dict[str, Any], float, str]:
    """Apply ``--set`` keys to a ``-c`` run: (planner table, radius, ego id)."""
    import copy

    table = copy.deepcopy(table)
    for key, value in overrides.items():
        parts = key.split(".")
        if parts[0] == "rules" and len(parts) == 1:
            parts = ["planner", "rules"]
        elif parts[0] == "rules" and len(parts) == 3:  # one parameter of one rule
            parts = ["planner", "rule_params", *parts[1:]]
        if parts[0] == "planner" and len(parts) >= 2 and all(parts):
            node = table
            for part in parts[1:-1]:
                node = node.setdefault(part, {})
                if not isinstance(node, dict):
                    raise ValueError(f"--set {key}: '{part}' is not a table")
            node[parts[-1]] = copy.deepcopy(value)
        elif key == "perception.radius":
            from lexsumo.run.bounds import RADIUS_MAX, check_range

            radius = check_range("--set", key, value, 1e-3, RADIUS_MAX)
        elif key == "ego.id":
            if not isinstance(value, str) or not value:
                raise ValueError(f"--set {key}: expected a vehicle id or 'auto', got {value!r}")
            ego = value
        else:
            raise ValueError(f"--set: unknown key {key!r} for a -c run (valid: "
                             f"{', '.join(SUMOCFG_SET_KEYS)})")
    return table, radius, ego


def _check_inputs(cfg: Path, conf: Any, begin: float) -> None:
    """Every input file the configuration names exists; --begin before its end."""
    for opt, value, path in conf.inputs:
        if not path.is_file():
            raise ValueError(f"{cfg}: {opt} names a file that does not exist: {value!r} "
                             f"(looked for {path})")
    if conf.end is not None and begin >= conf.end:
        raise ValueError(f"--begin {begin:g}: at or after the configuration's end "
                         f"({conf.end:g} s, {cfg}); choose an earlier --begin")


#: the rulebook of ``-c`` runs when the user names none (docs/RULES.md)
SUMOCFG_RULEBOOK = "traffic"


def spec_from_sumocfg(cfg: str | os.PathLike, ego: str = "auto", begin: float = 0.0,
                      duration: float = 60.0, method: str | None = None, seed: int | None = None,
                      planner: PlannerConfig | dict[str, Any] | None = None,
                      radius: float = 60.0, sumo_args: list[str] | None = None,
                      overrides: dict[str, Any] | None = None) -> RunSpec:
    """A RunSpec for an existing SUMO configuration and ego id (or ``"auto"``).

    The configuration's own seed is kept unless ``seed`` is given (``spec.seed`` is the
    seed in effect: ``seed``, a ``--seed`` in ``sumo_args``, the configuration's
    ``<seed>`` or SUMO's default 23423). ``overrides``: ``--set`` keys
    (``SUMOCFG_SET_KEYS``).
    """
    from lexsumo.driving.planner import PlannerConfig
    from lexsumo.run.bounds import RADIUS_MAX, STEP_LENGTH, check_planner, check_range, check_seed
    from lexsumo.run.paths import option_value
    from lexsumo.sumo.config import read_sumocfg
    from lexsumo.sumo.network import load_network

    cfg = Path(cfg)
    _check_sumocfg_args(cfg, ego, begin, duration)
    if seed is not None:
        check_seed("--seed", "seed", seed)
    user_args = list(sumo_args or [])
    _check_sumo_args(user_args, "SUMO options after --")
    conf = read_sumocfg(cfg)
    if conf.net_file is None:
        raise ValueError(f"{cfg}: no net-file in the configuration")
    if not conf.net_file.is_file():
        raise ValueError(f"{cfg}: network file not found: {conf.net_file}")
    start = max(float(begin), conf.begin)
    _check_inputs(cfg, conf, start)
    if isinstance(planner, PlannerConfig) and overrides:
        raise ValueError("overrides: give the planner as a [planner]-style dict to use "
                         "--set keys with it (not a PlannerConfig)")
    if isinstance(planner, PlannerConfig):
        config, table = planner, {}
    else:
        table = dict(planner or {})
        table, radius, ego = sumocfg_overrides(dict(overrides or {}), table, radius, ego)
        if "rules" not in table and "rulebook" not in table:
            table["rulebook"] = SUMOCFG_RULEBOOK  # real junctions: the traffic rulebook
        try:
            config = PlannerConfig.from_dict(table)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"--set / planner: {exc}") from None
    check_planner("planner", config)
    check_range("--radius", "perception.radius", radius, 1e-3, RADIUS_MAX)
    load_network(conf.net_file)  # a broken network fails here, before SUMO starts
    method = check_method(method or config.method)
    config, table = _run_planner(config, table, method, 0 if seed is None else int(seed))
    args = ["--seed", str(seed)] if seed is not None else []
    args += user_args
    user_seed = option_value(args, "--seed")
    sumo_seed = int(user_seed) if user_seed is not None else (
        conf.seed if conf.seed is not None else SUMO_DEFAULT_SEED)
    step = option_value(args, "--step-length")
    step_length = float(step) if step is not None else conf.step_length
    check_range(cfg, "step-length", step_length, *STEP_LENGTH)
    return RunSpec(
        name=cfg.stem, scenario_file=str(cfg.resolve()), network=conf.net_file, sumo_args=args,
        step_length=step_length, begin=start, duration=float(duration),
        seed=sumo_seed, method=method, planner=config, planner_table=table,
        radius=float(radius), ego_id="" if ego == "auto" else ego,
        auto_ego=ego == "auto", strict_present=ego != "auto",
        takeover=None if ego == "auto" else start,
        extend_route=True, duration_from_takeover=True, sumocfg=cfg.resolve(),
        pass_seed=False,
    )


SUMO_DEFAULT_SEED = 23423  # SUMO's --seed default
