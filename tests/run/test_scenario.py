"""Scenario schema: the shipped scenarios load and fit their networks; bad input fails clearly."""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import pytest
import sumolib

from lexsumo.driving.planner import PlannerConfig
from lexsumo.run.overrides import apply_overrides
from lexsumo.run.scenario import (
    EgoSpec,
    JaywalkerSpec,
    LanePoint,
    Scenario,
    load_scenario,
)

ROOT = Path(__file__).resolve().parents[2]
# scenario files have a [scenario] table (scenarios/ also holds batch specs)
SCENARIOS = sorted(
    p for p in (ROOT / "scenarios").glob("*.toml") if "scenario" in tomllib.loads(p.read_text())
)
STRAIGHT = ROOT / "networks" / "straight" / "straight.net.xml"
A_MIN = 6.0  # m/s^2, the comfortable maximum deceleration the case studies assume


def test_the_shipped_scenario_set():
    names = {p.stem for p in SCENARIOS}
    assert {
        "jaywalker_infeasible",
        "jaywalker_feasible",
        "post_overtake",
        "straight_traffic",
        "arterial_traffic",
        "rural_traffic",
        "grid_traffic",
    } <= names


@pytest.fixture(scope="module")
def nets():
    cache: dict[Path, sumolib.net.Net] = {}

    def get(path: Path) -> sumolib.net.Net:
        if path not in cache:
            cache[path] = sumolib.net.readNet(str(path), withInternal=True)
        return cache[path]

    return get


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_shipped_scenario_loads_and_fits_its_network(path, nets):
    sc = load_scenario(path)
    assert isinstance(sc, Scenario) and sc.name == path.stem and sc.description
    assert sc.network.is_file() and sc.duration > 0 and sc.step_length == pytest.approx(0.1)
    assert sc.expected.get("behaviour"), "every scenario says what should happen"
    net = nets(sc.network)
    ego = sc.ego
    assert ego.insert and ego.route
    edges = [net.getEdge(e) for e in ego.route]  # raises KeyError for a missing edge
    for a, b in zip(edges, edges[1:], strict=False):
        assert b in a.getOutgoing(), f"{a.getID()} -> {b.getID()} not connected"
    lane = edges[0].getLanes()[ego.depart_lane]
    assert lane.allows("passenger")
    assert 0 <= ego.depart_pos <= lane.getLength()
    assert ego.depart_speed <= lane.getSpeed() + 1e-6
    for j in sc.jaywalkers:
        for p in (j.start, j.target):
            assert 0 <= p.pos <= net.getLane(p.lane).getLength()
    for rou in sc.routes:
        assert rou.is_file()


def test_traffic_scenarios_have_seeded_demand_and_pedestrians():
    for name in ("straight_traffic", "arterial_traffic", "rural_traffic", "grid_traffic"):
        sc = load_scenario(ROOT / "scenarios" / f"{name}.toml")
        assert sc.routes and all(r.name.endswith(".traffic.rou.xml") for r in sc.routes)
        text = sc.routes[0].read_text()
        assert "probability=" in text and "<personFlow" in text
        assert sc.ego.depart > sc.begin  # background traffic exists when the ego appears


def test_arterial_route_crosses_the_signalised_intersection(nets):
    sc = load_scenario(ROOT / "scenarios" / "arterial_traffic.toml")
    net = nets(sc.network)
    nodes = [net.getEdge(e).getToNode() for e in sc.ego.route[:-1]]
    assert "traffic_light" in {n.getType() for n in nodes}
    assert sc.duration - (sc.ego.depart - sc.begin) >= 60.0
    length = sum(net.getEdge(e).getLength() for e in sc.ego.route)
    assert length / 13.89 >= 60.0  # at the limit the route takes more than 60 s


def _jaywalker_geometry(sc: Scenario, net) -> tuple[float, float]:
    """(front-bumper gap to the jaywalker when it appears, stopping distance at A_MIN)."""
    (j,) = sc.jaywalkers
    assert j.after == "freeze"
    assert j.start.lane == j.target.lane == f"{sc.ego.route[0]}_{sc.ego.depart_lane}"
    assert j.target.lat == 0.0 and j.start.pos == j.target.pos  # freezes on the lane centre
    lane = net.getLane(j.start.lane)
    assert abs(j.start.lat) < lane.getWidth() / 2  # already stepping into the lane
    stop = sc.ego.depart_speed**2 / (2 * A_MIN)
    centre_at_depart = sc.ego.depart_pos - sc.ego.length / 2
    if j.trigger_distance is not None:
        front_gap = math.sqrt(j.trigger_distance**2 - j.start.lat**2) - sc.ego.length / 2
        # the ego is at cruise before the trigger fires
        assert j.start.pos - centre_at_depart > j.trigger_distance + 10.0
    else:
        assert j.trigger_time == pytest.approx(sc.ego.depart)  # visible from the start
        front_gap = j.start.pos - sc.ego.depart_pos
    return front_gap, stop


def test_infeasible_jaywalker_cannot_be_stopped_for(nets):
    sc = load_scenario(ROOT / "scenarios" / "jaywalker_infeasible.toml")
    assert sc.ego.depart_speed == pytest.approx(50 / 3.6, abs=0.01)
    gap, stop = _jaywalker_geometry(sc, nets(sc.network))
    assert stop > gap  # even full braking at the trigger reaches the pedestrian
    assert sc.expected["stopping_feasible"] is False
    # but there is time to swerve: > 1 s before reaching it
    assert gap / sc.ego.depart_speed > 1.0
    assert 10.0 <= sc.duration <= 12.0


def test_feasible_jaywalker_can_be_stopped_for(nets):
    sc = load_scenario(ROOT / "scenarios" / "jaywalker_feasible.toml")
    assert sc.ego.depart_speed == pytest.approx(18 / 3.6)
    gap, stop = _jaywalker_geometry(sc, nets(sc.network))
    assert stop * 3 < gap  # even at a third of a_min the ego stops in time
    assert sc.expected["stopping_feasible"] is True


def test_post_overtake_starts_on_the_oncoming_lane(nets):
    sc = load_scenario(ROOT / "scenarios" / "post_overtake.toml")
    net = nets(sc.network)
    lane = net.getEdge(sc.ego.route[0]).getLanes()[sc.ego.depart_lane]
    opposite = net.getLane(lane.getNeigh())
    assert sc.ego.start_lat == pytest.approx((lane.getWidth() + opposite.getWidth()) / 2)
    assert not sc.jaywalkers and not sc.routes


# ---------------------------------------------------------------------- bad input

GOOD = f"""
[scenario]
name = "t"
description = "test"
network = "{STRAIGHT}"
duration = 5.0

[ego]
route = ["E0", "E1"]
depart_lane = 1
depart_speed = 5.0

[planner]
method = "time-scale"
starts = 2

[[jaywalker]]
id = "p"
start = {{ lane = "E0_1", pos = 40.0, lat = -1.0 }}
target = {{ lane = "E0_1", pos = 40.0 }}
trigger_time = 1.0
"""


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "s.toml"
    path.write_text(text)
    return path


def _fails(tmp_path: Path, text: str, *needles: str) -> str:
    path = _write(tmp_path, text)
    with pytest.raises(ValueError) as info:
        load_scenario(path)
    msg = str(info.value)
    assert "\n" not in msg, msg
    assert msg.startswith(f"{path}: "), msg
    for needle in needles:
        assert needle in msg, msg
    return msg


def test_good_minimal_scenario_and_defaults(tmp_path):
    sc = load_scenario(_write(tmp_path, GOOD))
    assert sc.ego == EgoSpec(route=["E0", "E1"], depart_lane=1, depart_speed=5.0)
    assert sc.jaywalkers == [
        JaywalkerSpec(
            id="p",
            start=LanePoint("E0_1", 40.0, -1.0),
            target=LanePoint("E0_1", 40.0, 0.0),
            trigger_time=1.0,
        )
    ]
    assert sc.planner == PlannerConfig(method="time-scale", starts=2)
    assert sc.perception.radius == 60.0 and sc.seed == 0 and sc.begin == 0.0
    assert sc.ego.takeover is None and sc.routes == [] and sc.sumo_args == []
    assert sc.end == pytest.approx(5.0) and sc.expected == {}


def test_relative_paths_resolve_against_the_file(tmp_path):
    sub = tmp_path / "a" / "b"
    sub.mkdir(parents=True)
    rel = Path("..") / ".." / "net.net.xml"
    (tmp_path / "net.net.xml").write_bytes(STRAIGHT.read_bytes())
    path = sub / "s.toml"
    path.write_text(GOOD.replace(str(STRAIGHT), rel.as_posix()))
    assert load_scenario(path).network == (tmp_path / "net.net.xml").resolve()


def test_malformed_toml(tmp_path):
    _fails(tmp_path, GOOD + "\n[ego\n", "malformed TOML")


def test_missing_file(tmp_path):
    with pytest.raises(ValueError, match="scenario file not found"):
        load_scenario(tmp_path / "nope.toml")


@pytest.mark.parametrize(
    ("old", "new", "needles"),
    [
        ("[ego]", "[ego]\nfoo = 1", ("unknown key 'ego.foo'", "valid: id, insert")),
        ("[planner]", "[wheels]\nx = 1\n[planner]", ("unknown key 'wheels'",)),
        ("duration = 5.0", "duration = -3", ("'scenario.duration'", "positive number, got -3")),
        ("duration = 5.0", 'duration = "5"', ("'scenario.duration'", "got '5'")),
        ("duration = 5.0", "duration = true", ("'scenario.duration'", "got true")),
        ("duration = 5.0", "", ("missing key 'scenario.duration'",)),
        ("duration = 5.0", "duration = 0.01", ("'scenario.duration'", "at least one step")),
        ("duration = 5.0", "duration = 5.0\nseed = 1.5", ("'scenario.seed'", "integer")),
        ("duration = 5.0", "duration = 5.0\nroutes = [3]", ("'scenario.routes'",)),
    ],
)
def test_schema_errors_name_file_and_key(tmp_path, old, new, needles):
    assert old in GOOD
    _fails(tmp_path, GOOD.replace(old, new, 1), *needles)


def test_missing_or_broken_network(tmp_path):
    _fails(
        tmp_path,
        GOOD.replace(str(STRAIGHT), str(tmp_path / "missing.net.xml")),
        "key 'scenario.network'",
        "does not exist",
    )
    broken = tmp_path / "broken.net.xml"
    broken.write_text("<net><edge id='x'>")
    _fails(
        tmp_path,
        GOOD.replace(str(STRAIGHT), str(broken)),
        "key 'scenario.network'",
        "broken SUMO network",
    )
    not_net = tmp_path / "thing.xml"
    not_net.write_text("<net/>")
    _fails(tmp_path, GOOD.replace(str(STRAIGHT), str(not_net)), "'scenario.network'", ".net.xml")


def test_bad_jaywalker(tmp_path):
    _fails(
        tmp_path,
        GOOD.replace("trigger_time = 1.0", 'trigger_time = 1.0\nafter = "dance"'),
        "key 'jaywalker[0].after'",
        '"freeze" or "continue"',
        "got 'dance'",
    )
    _fails(
        tmp_path,
        GOOD.replace("trigger_time = 1.0", "trigger_time = 1.0\ntrigger_distance = 3.0"),
        "'jaywalker[0]'",
        "exactly one of trigger_time or trigger_distance",
    )
    _fails(tmp_path, GOOD.replace("trigger_time = 1.0", ""), "exactly one of")
    _fails(tmp_path, GOOD.replace('lane = "E0_1", pos = 40.0 }', 'lane = "E9_1", pos = 40.0 }'),
           "'jaywalker[0].target.lane'", "'E9_1' not in the network")  # fmt: skip
    _fails(
        tmp_path,
        GOOD.replace("pos = 40.0, lat = -1.0", "pos = 140.0, lat = -1.0"),
        "'jaywalker[0].start.pos'",
        "length of lane 'E0_1'",
    )
    _fails(tmp_path, GOOD.replace("lat = -1.0", "lat = -1.0, z = 2"), "'jaywalker[0].start.z'")
    _fails(tmp_path, GOOD.replace('id = "p"', 'id = "ego"'), "'jaywalker[0].id'", "unique")
    _fails(tmp_path, GOOD + "\nspeed = 0\n", "'jaywalker[0].speed'", "positive number, got 0")


def test_bad_ego(tmp_path):
    _fails(tmp_path, GOOD.replace('"E0", "E1"', '"E0", "E9"'), "'ego.route'", "'E9'")
    _fails(
        tmp_path,
        GOOD.replace('"E0", "E1"', '"E0", "E2"'),
        "'ego.route'",
        "'E2' does not follow 'E0'",
    )
    _fails(
        tmp_path,
        GOOD.replace("depart_lane = 1", "depart_lane = 0"),
        "'ego.depart_lane'",
        "'E0_0' does not",
        "sidewalk",
    )
    _fails(tmp_path, GOOD.replace("depart_lane = 1", "depart_lane = 2"), "'ego.depart_lane'")
    _fails(tmp_path, GOOD.replace('route = ["E0", "E1"]', "route = []"), "'ego.route'")
    _fails(tmp_path, GOOD.replace("[ego]", "[ego]\ninsert = false"), "'ego.route'", "insert")
    _fails(tmp_path, GOOD.replace("[ego]", '[ego]\ntakeover = "soon"'), "'ego.takeover'")
    _fails(tmp_path, GOOD.replace("[ego]", "[ego]\ntakeover = -1"), "'ego.takeover'", ">= 0")
    _fails(tmp_path, GOOD.replace("[ego]", "[ego]\ndepart_pos = 500.0"), "'ego.depart_pos'")
    _fails(tmp_path, GOOD.replace("[ego]", "[ego]\nwidth = -1"), "'ego.width'", "got -1")
    _fails(tmp_path, GOOD.replace("[ego]", "[ego]\ninsert = 1"), "'ego.insert'", "true or false")
    _fails(tmp_path, "planner = 3\n" + GOOD.replace("[planner]", "[expected]"), "'planner'")
    _fails(
        tmp_path,
        GOOD.replace("duration = 5.0", "duration = 5.0\nbegin = 2.0").replace(
            "[ego]", "[ego]\ndepart = 1.0"
        ),
        "'ego.depart'",
        ">= scenario.begin",
    )
    _fails(
        tmp_path, GOOD.replace("[ego]", "[perception]\nradius = 0\n[ego]"), "'perception.radius'"
    )


def test_demand_ego_and_takeover_time(tmp_path):
    text = GOOD.replace('route = ["E0", "E1"]', 'insert = false\nid = "veh7"\ntakeover = 3.5')
    sc = load_scenario(_write(tmp_path, text))
    assert not sc.ego.insert and sc.ego.id == "veh7" and sc.ego.takeover == 3.5


def test_apply_overrides(tmp_path):
    sc = load_scenario(_write(tmp_path, GOOD))
    new = apply_overrides(
        sc,
        {
            "planner.starts": 4,
            "planner.vehicle.a_min": -6.0,
            "scenario.duration": 7,
            "jaywalker.0.speed": 2.0,
            "ego.start_lat": 3.2,
        },
    )
    assert new.planner.starts == 4 and new.planner.vehicle.a_min == -6.0
    assert new.duration == 7.0 and new.jaywalkers[0].speed == 2.0 and new.ego.start_lat == 3.2
    assert new.raw["scenario"]["duration"] == 7
    # the original is untouched
    assert sc.planner.starts == 2 and sc.duration == 5.0 and "vehicle" not in sc.raw["planner"]
    with pytest.raises(ValueError, match=r"'scenario.duration' must be a positive number, got -3"):
        apply_overrides(sc, {"scenario.duration": -3})
    with pytest.raises(ValueError, match=r"unknown key 'ego.colour'"):
        apply_overrides(sc, {"ego.colour": "red"})
    with pytest.raises(ValueError, match=r"no element 'jaywalker.3'"):
        apply_overrides(sc, {"jaywalker.3.speed": 1.0})
    with pytest.raises(ValueError, match=r"'planner.method' is not a table"):
        apply_overrides(sc, {"planner.method.x": 1})


def test_scenario_module_does_not_import_sumo():
    text = (ROOT / "lexsumo" / "run" / "scenario.py").read_text()
    imports = [ln.split()[1] for ln in text.splitlines() if ln.startswith(("import ", "from "))]
    assert imports and not {m.split(".")[0] for m in imports} & {
        "libsumo",
        "traci",
        "sumolib",
        "sumo",
    }


def test_shipped_planner_tables_are_valid_planner_configs():
    for path in SCENARIOS:
        cfg = load_scenario(path).planner
        assert isinstance(cfg, PlannerConfig) and cfg.method == "time-scale", path.name


def test_replace_is_a_shallow_programmatic_copy(tmp_path):
    from lexsumo.run.scenario import replace

    sc = load_scenario(_write(tmp_path, GOOD))
    new = replace(sc, duration=9.0, jaywalkers=[])
    assert (new.duration, new.jaywalkers, new.ego) == (9.0, [], sc.ego)
    assert sc.duration == 5.0 and len(sc.jaywalkers) == 1
