"""The shipped SUMO networks and their demand: geometry, pedestrians, signals, rebuild.

Every claim in networks/README.md is checked against the committed .net.xml with
sumolib; the rebuild test runs the wheel's netconvert; the demand tests run the
wheel's plain ``sumo`` binary for two simulated minutes.
"""

from __future__ import annotations

import math
import re
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import sumolib

from lexsumo.sumo import netbuild

NETWORKS = Path(__file__).resolve().parents[2] / "networks"

# name -> (driving lanes per direction, lane width m, speed m/s, traffic lights);
# the arterial's main road M* has 2 lanes per direction, its side street S* 1.
CLAIMS = {
    "straight": (1, 3.2, 13.89, set()),
    "arterial": (2, 3.2, 13.89, {"c"}),
    "rural": (1, 3.5, 22.22, set()),
    "grid": (1, 3.2, 13.89, {"B1"}),
}
# networks checked by the rebuild only (turn lanes, a ring: not the CLAIMS layout)
REBUILT = {*CLAIMS, "roundabout", "junction"}


def _read(name: str) -> sumolib.net.Net:
    return sumolib.net.readNet(
        str(NETWORKS / name / f"{name}.net.xml"), withInternal=True, withPedestrianConnections=True
    )


@pytest.fixture(scope="module", params=sorted(CLAIMS))
def net(request):
    return request.param, _read(request.param)


def _normal_edges(n: sumolib.net.Net) -> list:
    return [e for e in n.getEdges(withInternal=False) if e.getFunction() == ""]


def test_every_network_directory_is_claimed():
    assert set(netbuild.available()) == REBUILT


def test_lanes_sidewalks_and_speeds(net):
    name, n = net
    lanes, width, speed, _ = CLAIMS[name]
    edges = _normal_edges(n)
    assert len(edges) >= 6
    for e in edges:
        sidewalk, *driving = e.getLanes()
        assert sidewalk.getIndex() == 0
        assert sidewalk.allows("pedestrian") and not sidewalk.allows("passenger"), e.getID()
        expect = 1 if name == "arterial" and "S" in e.getID() else lanes
        assert len(driving) == expect, e.getID()
        for lane in driving:
            assert lane.allows("passenger") and not lane.allows("pedestrian"), lane.getID()
            assert lane.getWidth() == pytest.approx(width), lane.getID()
            assert lane.getSpeed() == pytest.approx(speed), lane.getID()


def test_walkingareas_everywhere(net):
    name, n = net
    walk = [e for e in n.getEdges(withInternal=True) if e.getFunction() == "walkingarea"]
    # every junction (dead ends included) joins its sidewalks with a walking area
    assert len({e.getFromNode().getID() for e in walk}) == len(n.getNodes()), name


def test_crossings_where_claimed():
    crossings = {
        name: {
            e.getFromNode().getID()
            for e in _read(name).getEdges(withInternal=True)
            if e.getFunction() == "crossing"
        }
        for name in CLAIMS
    }
    assert crossings["straight"] == set() and crossings["rural"] == set()
    assert {"c", "w1", "e1"} <= crossings["arterial"]
    assert len(crossings["grid"]) == 9  # every grid junction has crossings


def test_traffic_lights_control_the_crossings(net):
    name, n = net
    tls = {t.getID(): t for t in n.getTrafficLights()}
    assert set(tls) == CLAIMS[name][3]
    for tid, t in tls.items():
        controlled_from = {c[0].getEdge().getFunction() for c in t.getConnections()}
        assert "walkingarea" in controlled_from, f"{name}: {tid} does not signal pedestrians"
        node = n.getNode(tid)
        assert node.getType() == "traffic_light"
        assert len(node.getIncoming()) >= 6  # 4 road arms + walking areas


def test_tls_cycle_is_sixty_seconds():
    for name in ("arterial", "grid"):
        root = ET.parse(NETWORKS / name / f"{name}.net.xml").getroot()
        for logic in root.iter("tlLogic"):
            total = sum(float(p.get("duration")) for p in logic.iter("phase"))
            assert total == pytest.approx(60.0), (name, logic.get("id"))
            states = [p.get("state") for p in logic.iter("phase")]
            assert any("G" in s for s in states) and any("y" in s for s in states)


def test_opposite_lanes_pair_every_edge(net):
    """The leftmost driving lane's neighbour is the reverse edge's leftmost lane."""
    name, n = net
    for e in _normal_edges(n):
        left = e.getLanes()[-1]
        assert left.getNeigh() is not None, f"{name}: {left.getID()} has no opposite lane"
        neigh = n.getLane(left.getNeigh())
        other = neigh.getEdge()
        assert other.getFromNode() == e.getToNode() and other.getToNode() == e.getFromNode()
        assert neigh.getIndex() == len(other.getLanes()) - 1
        assert neigh.getNeigh() == left.getID()
        # geometrically adjacent: centre lines one lane width apart at the middle
        a = sumolib.geomhelper.positionAtShapeOffset(left.getShape(), left.getLength() / 2)
        _, dist = neigh.getClosestLanePosAndDist(a)
        assert dist == pytest.approx(left.getWidth() / 2 + neigh.getWidth() / 2, abs=0.05)


def test_straight_geometry_matches_the_paper_frame():
    n = _read("straight")
    for i in range(4):
        lane = n.getLane(f"E{i}_1")
        (x0, y0), (x1, y1) = lane.getShape()[0], lane.getShape()[-1]
        assert (y0, y1) == (pytest.approx(-1.6), pytest.approx(-1.6))
        assert x1 - x0 == pytest.approx(100.0)
        assert n.getLane(f"-E{i}_1").getShape()[0][1] == pytest.approx(1.6)
    assert sum(n.getEdge(f"E{i}").getLength() for i in range(4)) == pytest.approx(400.0)


def test_rural_road_curves():
    n = _read("rural")

    def heading(p, q):
        return math.degrees(math.atan2(q[1] - p[1], q[0] - p[0]))

    shape = [p for i in range(3) for p in n.getEdge(f"R{i}").getLanes()[1].getShape()]
    heads = [heading(p, q) for p, q in zip(shape, shape[1:], strict=False) if p != q]
    assert max(heads) > 40.0 and heads[-1] < -10.0  # the left curve and then the right one
    # smooth: no kink larger than 5 degrees between consecutive segments
    turns = [abs((b - a + 180) % 360 - 180) for a, b in zip(heads, heads[1:], strict=False)]
    assert max(turns) < 5.0
    assert sum(n.getEdge(f"R{i}").getLength() for i in range(3)) == pytest.approx(1087.5, abs=1)


def _strip_comments(text: str) -> str:
    return re.sub(r"<!--.*?-->", "", text, flags=re.DOTALL)


def test_netbuild_reproduces_the_committed_networks(tmp_path):
    assert netbuild.main(["--out", str(tmp_path)]) == 0
    for name in sorted(REBUILT):
        built = (tmp_path / f"{name}.net.xml").read_text()
        committed = (NETWORKS / name / f"{name}.net.xml").read_text()
        assert _strip_comments(built) == _strip_comments(committed), name
        assert built == committed, f"{name}: header differs (netconvert version changed?)"
        assert "generated on" not in built


def test_netbuild_rejects_unknown_names(tmp_path, capsys):
    assert netbuild.main(["nowhere", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert "unknown network 'nowhere'" in err and "straight" in err and "\n" not in err


def test_netbuild_reports_a_broken_source(tmp_path):
    src = tmp_path / "bad"
    src.mkdir()
    (src / "bad.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/></nodes>')
    (src / "bad.edg.xml").write_text('<edges><edge id="x" from="a" to="zz"/></edges>')
    (src / "bad.netccfg").write_text(
        '<configuration><input><node-files value="bad.nod.xml"/>'
        '<edge-files value="bad.edg.xml"/></input></configuration>'
    )
    with pytest.raises(RuntimeError, match="netconvert failed on"):
        netbuild.build("bad", networks_dir=tmp_path, out_dir=tmp_path / "out")
    assert not (tmp_path / "out" / "bad.net.xml").exists()


# ------------------------------------------------------------------------- demand


def _demand(name: str) -> Path:
    return NETWORKS / name / f"{name}.traffic.rou.xml"


def test_demand_uses_probability_flows_on_existing_edges(net):
    name, n = net
    root = ET.parse(_demand(name)).getroot()
    flows = root.findall("flow")
    people = root.findall("personFlow")
    assert len(flows) >= 2 and len(people) >= 2
    for f in flows:
        assert 0 < float(f.get("probability")) <= 0.2, f.get("id")
        assert f.get("period") is None and f.get("number") is None
        for key in ("from", "to"):
            assert n.hasEdge(f.get(key)), (name, f.get("id"), f.get(key))
    for p in people:
        assert 0 < float(p.get("probability")) <= 0.05
        walk = p.find("walk")
        assert n.getEdge(walk.get("from")).getLanes()[0].allows("pedestrian")
        assert n.hasEdge(walk.get("to"))


def _run_sumo(name: str, seed: int, tmp_path: Path, end: int = 120) -> dict[str, dict]:
    out = tmp_path / f"{name}_{seed}.xml"
    proc = subprocess.run(
        [
            netbuild.wheel_binary("sumo"),
            "-n",
            str(NETWORKS / name / f"{name}.net.xml"),
            "-r",
            str(_demand(name)),
            "--end",
            str(end),
            "--step-length",
            "0.1",
            "--seed",
            str(seed),
            "--no-step-log",
            "--duration-log.statistics",
            "--collision.check-junctions",
            "--collision.action",
            "warn",
            "--statistic-output",
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 0, proc.stderr
    assert "Error" not in proc.stderr and "Warning" not in proc.stderr, proc.stderr
    root = ET.parse(out).getroot()
    return {c.tag: dict(c.attrib) for c in root if c.tag != "performance"}  # no wall times


@pytest.mark.sumo
@pytest.mark.parametrize("name", sorted(CLAIMS))
def test_demand_runs_in_sumo_without_teleports_or_collisions(name, tmp_path):
    a = _run_sumo(name, 1, tmp_path)
    assert int(a["vehicles"]["inserted"]) >= 8
    assert int(a["vehicles"]["waiting"]) <= 2
    assert int(a["persons"]["loaded"]) > 0 and int(a["persons"]["running"]) > 0
    assert int(a["teleports"]["total"]) == 0
    assert int(a["safety"]["collisions"]) == 0
    assert float(a["vehicleTripStatistics"]["speed"]) > 5.0  # traffic moves
    # the seed makes the random demand reproducible, and another seed changes it
    assert _run_sumo(name, 1, tmp_path) == a
    b = _run_sumo(name, 2, tmp_path)
    keys = ("vehicles", "vehicleTripStatistics")
    assert [a[k] for k in keys] != [b[k] for k in keys]


@pytest.mark.sumo
@pytest.mark.parametrize(("name", "route"), [("straight", "E0 E1 E2 E3"), ("rural", "R0 R1 R2")])
def test_sumo_overtakes_through_the_opposite_lane(name, route, tmp_path):
    """SUMO's own driver passes a slow car via the oncoming lane: the opposites work."""
    rou = tmp_path / "overtake.rou.xml"
    rou.write_text(
        f"""<routes>
    <vType id="slow" vClass="passenger" maxSpeed="4" length="4.5"/>
    <vType id="fast" vClass="passenger" length="4.5" sigma="0"/>
    <route id="r" edges="{route}"/>
    <vehicle id="slow" type="slow" route="r" depart="0" departLane="1" departPos="60"
             departSpeed="max"/>
    <vehicle id="fast" type="fast" route="r" depart="0" departLane="1" departPos="5"
             departSpeed="max"/>
</routes>"""
    )
    fcd = tmp_path / "fcd.xml"
    proc = subprocess.run(
        [
            netbuild.wheel_binary("sumo"),
            "-n",
            str(NETWORKS / name / f"{name}.net.xml"),
            "-r",
            str(rou),
            "--end",
            "60",
            "--no-step-log",
            "--fcd-output",
            str(fcd),
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 0 and "Warning" not in proc.stderr, proc.stderr
    lanes, passed = set(), False
    for _, el in ET.iterparse(fcd):
        if el.tag == "timestep":
            d = {v.get("id"): v for v in el}
            if "fast" in d:
                lanes.add(d["fast"].get("lane"))
                if "slow" in d and d["fast"].get("lane") == d["slow"].get("lane"):
                    passed |= float(d["fast"].get("pos")) > float(d["slow"].get("pos"))
            el.clear()
    oncoming = {f"-{e}_1" for e in route.split()}
    assert lanes & oncoming, sorted(lanes)  # drove on the oncoming lane
    assert passed, "the fast car ends up ahead of the slow one"
