"""Scenario TOML schema: loading, validation with one-line errors, overrides.

A scenario names a SUMO network and demand, the ego vehicle lexsumo drives, the
planner settings, the perception radius and scripted pedestrians (jaywalkers).
Paths in the file are relative to the file. Every error is a ``ValueError`` whose
message is one line naming the scenario file and the dotted key, e.g.::

    scenarios/x.toml: key 'scenario.duration' must be a positive number, got -3
    scenarios/x.toml: unknown key 'ego.foo' (valid: depart, depart_lane, ...)

Schema (defaults in brackets)::

    [scenario]  name [file stem], description [""], network (required, .net.xml),
                routes [[]], additional [[]], step_length [0.1] s, begin [0.0] s,
                duration (required, > 0) s simulated after begin, sumo_args [[]],
                seed [0] (SUMO --seed and planner seed; the CLI's --seed overrides)
    [ego]       id ["ego"], insert [true] (false: a vehicle of the demand with this id),
                route (edge ids, required when insert), depart [begin] s,
                depart_pos [0.0] m along the first edge (front bumper, as SUMO),
                depart_lane [0] (lane index; index 0 is the sidewalk on the shipped
                networks, so their driving lanes start at 1), depart_speed [0.0] m/s
                (also the initial continuous speed), start_lat [0.0] m lateral offset
                from the lane centre at takeover (+ left; one lane width = oncoming
                lane), takeover ["insertion"] or a time in s, vtype ["passenger"]
                (SUMO vClass), length [4.5] m, width [1.8] m
    [planner]   a ``lexsumo.driving.planner.PlannerConfig`` (keys and defaults there),
                validated here: ``planner.<key>`` errors like every other table
    [perception] radius [60.0] m: agents and lanes within this radius of the ego (at
                least: grown for a fast route, ``lexsumo.sumo.route.sight_radius``)
    [[jaywalker]] id (required, unique), start / target = {lane, pos, lat} (lane id,
                m along the lane, m lateral, + left), speed [1.3] m/s, exactly one of
                trigger_time s (appear at this time) or trigger_distance m (appear when
                the ego's centre comes within this distance of ``start``), after
                ["freeze"] | "continue" (keep walking the same heading)
    [expected]  free-form table for golden tests and docs

The network is read once (plain XML, no SUMO import; ``lexsumo.run.net_index``) to
check that route edges exist and connect, that the ego's depart lane admits its
vClass and that jaywalker lanes exist. The typed table reads and their one-line
errors are ``lexsumo.run.checks``. This module must not import libsumo, traci or
sumolib.
"""

from __future__ import annotations

import copy
import dataclasses
import tomllib
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from lexsumo.run import bounds as B
from lexsumo.run.checks import Checker as _Checker
from lexsumo.run.checks import resolve_file as _resolve

# imported under the private names this module has always used for them
from lexsumo.run.net_index import NetIndex as _NetIndex
from lexsumo.run.net_index import allows as _allows
from lexsumo.run.net_index import net_index as _net_index

if TYPE_CHECKING:
    from lexsumo.driving.planner import PlannerConfig

AFTER_CHOICES = ("freeze", "continue")

_TABLES = ("scenario", "ego", "planner", "perception", "jaywalker", "expected")
_SCENARIO_KEYS = ("name", "description", "network", "routes", "additional", "step_length",
                  "begin", "duration", "sumo_args", "seed")
_EGO_KEYS = ("id", "insert", "route", "depart", "depart_pos", "depart_lane", "depart_speed",
             "start_lat", "takeover", "vtype", "length", "width")
_PERCEPTION_KEYS = ("radius",)
_JAYWALKER_KEYS = ("id", "start", "target", "speed", "trigger_time", "trigger_distance", "after")
_POINT_KEYS = ("lane", "pos", "lat")


@dataclass(frozen=True)
class LanePoint:
    """A point given relative to a SUMO lane: ``pos`` m along it, ``lat`` m to its left."""

    lane: str
    pos: float
    lat: float = 0.0


@dataclass(frozen=True)
class JaywalkerSpec:
    """A scripted pedestrian (SUMO does not model jaywalking).

    It appears at ``start`` when triggered (``trigger_time`` reached, or the ego's
    centre within ``trigger_distance`` m of ``start``), walks straight to ``target``
    at ``speed`` m/s and then freezes there or continues on the same heading.
    Exactly one of ``trigger_time`` / ``trigger_distance`` is set.
    """

    id: str
    start: LanePoint
    target: LanePoint
    speed: float = 1.3
    trigger_time: float | None = None
    trigger_distance: float | None = None
    after: str = "freeze"


@dataclass(frozen=True)
class EgoSpec:
    """The ego vehicle. ``takeover`` is None for "on insertion", else a time in s."""

    id: str = "ego"
    insert: bool = True
    route: list[str] = field(default_factory=list)
    depart: float = 0.0
    depart_pos: float = 0.0
    depart_lane: int = 0
    depart_speed: float = 0.0
    start_lat: float = 0.0
    takeover: float | None = None
    vtype: str = "passenger"
    length: float = 4.5
    width: float = 1.8


@dataclass(frozen=True)
class PerceptionSpec:
    """Perception settings: agents and lanes within ``radius`` m of the ego."""

    radius: float = 60.0


@dataclass(frozen=True)
class Scenario:
    """A validated scenario. Paths are absolute; ``raw`` is the parsed TOML (overrides
    are applied to it and re-validated: ``lexsumo.run.overrides.apply_overrides``)."""

    name: str
    path: Path
    description: str
    network: Path
    routes: list[Path]
    additional: list[Path]
    step_length: float
    begin: float
    duration: float
    seed: int
    sumo_args: list[str]
    ego: EgoSpec
    planner: PlannerConfig
    perception: PerceptionSpec
    jaywalkers: list[JaywalkerSpec]
    expected: dict[str, Any]
    raw: dict[str, Any]

    @property
    def end(self) -> float:
        """Simulation time at which the run ends (``begin + duration``)."""
        return self.begin + self.duration


# -------------------------------------------------------------------------- loading


def _lane_point(file: Path, prefix: str, value: Any, net: _NetIndex) -> LanePoint:
    c = _Checker(file, prefix, value, _POINT_KEYS)
    lane = c.string("lane")
    if lane not in net.lanes:
        raise ValueError(f"{file}: key '{prefix}.lane' names lane {lane!r} not in the network")
    pos = c.number("pos", minimum=0.0, maximum=B.POS_MAX)
    length = net.lanes[lane][0]
    if pos > length:
        raise c.error("pos", f"must be <= the length of lane {lane!r} ({length:.2f} m)", pos)
    lat = c.number("lat", 0.0, minimum=-B.LATERAL_MAX, maximum=B.LATERAL_MAX)
    return LanePoint(lane=lane, pos=pos, lat=lat)


def _net(file: Path, s: _Checker, network: Path) -> _NetIndex:
    try:
        return _net_index(str(network), network.stat().st_mtime)
    except (ET.ParseError, OSError, ValueError, EOFError) as exc:
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise ValueError(
            f"{file}: key 'scenario.network' names a broken SUMO network "
            f"{s.table['network']!r}: {msg}"
        ) from None


def _scenario_table(file: Path, top: _Checker) -> tuple[dict[str, Any], _NetIndex]:
    """``[scenario]``: the keyword arguments of Scenario it sets, and the network index."""
    base = file.resolve().parent
    s = _Checker(file, "scenario", top.required("scenario"), _SCENARIO_KEYS)
    network = _resolve(
        base, file, "scenario.network", s.string("network"), (".net.xml", ".net.xml.gz")
    )
    net = _net(file, s, network)
    files = {
        key: [
            _resolve(base, file, f"scenario.{key}[{i}]", v, (".xml", ".xml.gz"))
            for i, v in enumerate(s.strings(key))
        ]
        for key in ("routes", "additional")
    }
    begin = s.number("begin", 0.0, minimum=0.0, maximum=B.TIME_MAX)
    step_length = s.number("step_length", 0.1, minimum=B.STEP_LENGTH[0],
                           maximum=B.STEP_LENGTH[1])
    duration = s.number("duration", positive=True, maximum=B.DURATION_MAX)
    if duration < step_length:
        raise s.error("duration", f"must be at least one step ({step_length:g} s)", duration)
    out = dict(
        name=s.string("name", file.stem),
        description=s.string("description", " ", nonempty=False).strip(),
        network=network, step_length=step_length, begin=begin, duration=duration,
        seed=s.integer("seed", 0, maximum=B.SEED_MAX - 1), sumo_args=s.strings("sumo_args"),
        **files,
    )
    return out, net


def _check_route(file: Path, route: list[str], net: _NetIndex) -> None:
    for i, edge in enumerate(route):
        if edge not in net.edges:
            raise ValueError(
                f"{file}: key 'ego.route' edge {edge!r} (index {i}) is not in the network"
            )
        if i and edge not in net.succ.get(route[i - 1], ()):
            raise ValueError(
                f"{file}: key 'ego.route' edge {edge!r} does not follow {route[i - 1]!r} "
                "(no connection in the network)"
            )


def _check_depart(e: _Checker, route: list[str], lane: int, pos: float, vtype: str,
                  net: _NetIndex) -> None:
    lanes = net.edges[route[0]]
    if lane >= len(lanes):
        raise e.error("depart_lane", f"must be < {len(lanes)} (lanes of edge {route[0]!r})", lane)
    lane_entry = net.lanes[lanes[lane]]
    if not _allows(lane_entry, vtype):
        raise e.error(
            "depart_lane",
            f"must index a lane that allows {vtype!r}; lane {lanes[lane]!r} does not"
            " (index 0 is the sidewalk on networks with sidewalks)",
            lane,
        )
    if pos > lane_entry[0]:
        raise e.error(
            "depart_pos", f"must be <= the length of edge {route[0]!r} ({lane_entry[0]:.2f})", pos
        )


def _takeover(e: _Checker, insert: bool, depart: float) -> float | None:
    raw = e.table.get("takeover", "insertion")
    if isinstance(raw, str):
        if raw != "insertion":
            raise e.error("takeover", 'must be "insertion" or a time in s', raw)
        return None
    takeover = e.number("takeover", minimum=0.0, maximum=B.TIME_MAX)
    if insert and takeover < depart:
        raise e.error("takeover", f"must be >= ego.depart ({depart:g})", takeover)
    return takeover


def _ego_table(file: Path, top: _Checker, begin: float, net: _NetIndex) -> EgoSpec:
    """``[ego]``: checked against the network (route, depart lane and position)."""
    e = _Checker(file, "ego", top.required("ego"), _EGO_KEYS)
    insert = e.boolean("insert", True)
    route = e.strings("route")
    if insert and not route:
        raise ValueError(f"{file}: key 'ego.route' must list at least one edge (ego.insert = true)")
    if not insert and route:
        raise ValueError(
            f"{file}: key 'ego.route' is only allowed with ego.insert = true (the demand's "
            "vehicle keeps its own route)"
        )
    _check_route(file, route, net)
    depart = e.number("depart", begin, minimum=0.0, maximum=B.TIME_MAX)
    if depart < begin:
        raise e.error("depart", f"must be >= scenario.begin ({begin:g})", depart)
    vtype = e.string("vtype", "passenger")
    depart_lane = e.integer("depart_lane", 0, maximum=1000)
    depart_pos = e.number("depart_pos", 0.0, minimum=0.0, maximum=B.POS_MAX)
    if insert:
        _check_depart(e, route, depart_lane, depart_pos, vtype, net)
    return EgoSpec(
        id=e.string("id", "ego"), insert=insert, route=route, depart=depart,
        depart_pos=depart_pos, depart_lane=depart_lane,
        depart_speed=e.number("depart_speed", 0.0, minimum=0.0, maximum=B.SPEED_MAX),
        start_lat=e.number("start_lat", 0.0, minimum=-B.LATERAL_MAX, maximum=B.LATERAL_MAX),
        takeover=_takeover(e, insert, depart), vtype=vtype,
        length=e.number("length", 4.5, minimum=B.LENGTH[0], maximum=B.LENGTH[1]),
        width=e.number("width", 1.8, minimum=B.WIDTH[0], maximum=B.WIDTH[1]),
    )


def _planner_table(file: Path, top: _Checker) -> PlannerConfig:
    """``[planner]``: a validated ``PlannerConfig`` (errors name ``planner.<key>``)."""
    from lexsumo.driving.planner import PlannerConfig

    table = top.table.get("planner", {})
    if not isinstance(table, dict):
        raise top.error("planner", "must be a table", table)
    try:
        config = PlannerConfig.from_dict(copy.deepcopy(table))
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{file}: {exc}") from None
    B.check_planner(file, config)
    return config


def _jaywalker_tables(file: Path, top: _Checker, ego_id: str,
                      net: _NetIndex) -> list[JaywalkerSpec]:
    """``[[jaywalker]]``: unique ids, one trigger each, lane points on the network."""
    jw_raw = top.table.get("jaywalker", [])
    if not isinstance(jw_raw, list):
        raise top.error("jaywalker", "must be an array of tables ([[jaywalker]])", jw_raw)
    out: list[JaywalkerSpec] = []
    seen: set[str] = set()
    for i, item in enumerate(jw_raw):
        j = _Checker(file, f"jaywalker[{i}]", item, _JAYWALKER_KEYS)
        jid = j.string("id")
        if jid in seen or jid == ego_id:
            raise j.error("id", "must be unique among the jaywalkers and the ego", jid)
        seen.add(jid)
        has_t, has_d = j.has("trigger_time"), j.has("trigger_distance")
        if has_t == has_d:
            raise ValueError(
                f"{file}: key 'jaywalker[{i}]' needs exactly one of trigger_time or "
                "trigger_distance"
            )
        after = j.table.get("after", "freeze")
        if after not in AFTER_CHOICES:
            raise j.error("after", 'must be "freeze" or "continue"', after)
        out.append(JaywalkerSpec(
            id=jid,
            start=_lane_point(file, f"jaywalker[{i}].start", j.required("start"), net),
            target=_lane_point(file, f"jaywalker[{i}].target", j.required("target"), net),
            speed=j.number("speed", 1.3, positive=True, maximum=B.SPEED_MAX),
            trigger_time=(j.number("trigger_time", minimum=0.0, maximum=B.TIME_MAX)
                          if has_t else None),
            trigger_distance=(j.number("trigger_distance", positive=True,
                                       maximum=B.RADIUS_MAX) if has_d else None),
            after=after,
        ))
    return out


def scenario_from_dict(data: dict[str, Any], path: str | Path) -> Scenario:
    """Validate a parsed scenario table; ``path`` is the TOML file it came from.

    Relative paths inside ``data`` are resolved against ``path``'s folder. Raises
    ``ValueError`` (one line: file, dotted key, what was expected) on bad input.
    """
    file = Path(path)
    raw = copy.deepcopy(data)
    top = _Checker(file, "", raw, _TABLES)
    fields, net = _scenario_table(file, top)
    ego = _ego_table(file, top, fields["begin"], net)
    planner = _planner_table(file, top)
    p = _Checker(file, "perception", raw.get("perception", {}), _PERCEPTION_KEYS)
    perception = PerceptionSpec(radius=p.number("radius", 60.0, positive=True,
                                                maximum=B.RADIUS_MAX))
    jaywalkers = _jaywalker_tables(file, top, ego.id, net)
    expected = raw.get("expected", {})
    if not isinstance(expected, dict):
        raise top.error("expected", "must be a table", expected)
    return Scenario(path=file.resolve(), ego=ego, planner=planner, perception=perception,
                    jaywalkers=jaywalkers, expected=copy.deepcopy(expected), raw=raw, **fields)


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario TOML file.

    Raises ``ValueError`` with a one-line message naming the file (and the key)
    for a missing or malformed file and for every schema violation.
    """
    file = Path(path)
    try:
        text = file.read_bytes()
    except FileNotFoundError:
        raise ValueError(f"{file}: scenario file not found") from None
    except OSError as exc:
        raise ValueError(f"{file}: cannot read scenario file: {exc.strerror}") from None
    try:
        data = tomllib.loads(text.decode("utf-8"))
    except UnicodeDecodeError:
        raise ValueError(f"{file}: malformed TOML: not UTF-8 text") from None
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"{file}: malformed TOML: {str(exc).splitlines()[0]}") from None
    except RecursionError:
        raise ValueError(f"{file}: malformed TOML: nested too deeply") from None
    return scenario_from_dict(data, file)


def replace(scenario: Scenario, **changes: Any) -> Scenario:
    """``dataclasses.replace`` for a Scenario (no re-validation; for programmatic use)."""
    return dataclasses.replace(scenario, **changes)
