"""The ego's class, size and dynamics come from its SUMO vType (bus, truck, bicycle)."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import StubPlanner

from lexsumo.driving.dynamics import VehicleParams
from lexsumo.sumo.controller import EgoController
from lexsumo.sumo.session import SumoSession

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[2]
STRAIGHT = ROOT / "networks" / "straight" / "straight.net.xml"

ROUTES = """<routes>
    <vType id="citybus" vClass="bus" length="12.0" width="2.55" accel="1.2" decel="4.0"
           emergencyDecel="7.0" maxSpeed="22.0" mass="12000"/>
    <vType id="lorry" vClass="truck" length="7.1" width="2.4" accel="1.3" decel="4.0"
           emergencyDecel="7.0" maxSpeed="25.0"/>
    <vType id="bike" vClass="bicycle" length="1.6" width="0.65"/>
    <vType id="car" vClass="passenger"/>
    <route id="r" edges="E0 E1 E2 E3"/>
    <vehicle id="bus" type="citybus" route="r" depart="0" departLane="1" departPos="10"
             departSpeed="8"/>
    <vehicle id="truck" type="lorry" route="r" depart="0" departLane="1" departPos="60"
             departSpeed="8"/>
    <vehicle id="cyclist" type="bike" route="r" depart="0" departLane="1" departPos="120"/>
    <vehicle id="lead" type="car" route="r" depart="0" departLane="1" departPos="150"
             departSpeed="8"/>
</routes>
"""


def _session(tmp_path: Path) -> SumoSession:
    rou = tmp_path / "vtypes.rou.xml"
    rou.write_text(ROUTES)
    return SumoSession(["-n", str(STRAIGHT), "-r", str(rou), "--step-length", "0.1",
                        "--no-step-log", "true", "--collision.action", "warn",
                        "--collision.check-junctions", "true",
                        "--collision.mingap-factor", "0"]).start()


def _drive(sumo, ctrl: EgoController, seconds: float) -> list:
    recs = []
    for _ in range(int(round(seconds / 0.1))):
        sumo.simulationStep()
        rec = ctrl.step()
        if rec is not None:
            recs.append(rec)
    return recs


@pytest.mark.parametrize("ego, vclass, length, width", [("bus", "bus", 12.0, 2.55),
                                                         ("truck", "truck", 7.1, 2.4)])
def test_bus_and_truck_are_planned_with_their_vtype(tmp_path: Path, ego: str, vclass: str,
                                                    length: float, width: float) -> None:
    """A planner given as a config is built at takeover with the vType's size and
    dynamics; the closed loop with the real planner runs without collision."""
    with _session(tmp_path) as s:
        sumo = s.module
        ctrl = EgoController(ego, {"method": "time-scale", "starts": 2}, sumo_module=sumo,
                             network=str(STRAIGHT))
        assert ctrl.compile_s == 0.0
        recs = _drive(sumo, ctrl, 3.0)
        veh = ctrl.planner.config.vehicle
        assert ctrl.vclass == vclass
        assert (veh.length, veh.width) == pytest.approx((length, width))
        assert (ctrl.length, ctrl.width) == pytest.approx((length, width))
        assert veh.a_max == pytest.approx(1.3 if ego == "truck" else 1.2)
        assert veh.a_min == pytest.approx(-6.0)  # min(emergencyDecel 7, max(decel 4, 6))
        assert veh.l_f + veh.l_r == pytest.approx(0.6 * length)
        assert ctrl.params == veh and ctrl.compile_s > 0.0
        assert len(recs) >= 29 and not any(r.collision or r.sumo_collision for r in recs)
        assert recs[-1].route_s - recs[0].route_s > 10.0  # it drove
        ctrl.close()


def test_explicit_vehicle_is_kept_and_planner_objects_untouched(tmp_path: Path) -> None:
    with _session(tmp_path) as s:
        sumo = s.module
        mine = {"length": 5.0, "width": 2.0}
        a = EgoController("bus", {"vehicle": mine}, sumo_module=sumo, network=str(STRAIGHT))
        stub = StubPlanner(speed=8.0)
        b = EgoController("truck", stub, sumo_module=sumo, network=str(STRAIGHT))
        sumo.simulationStep()
        a.step()
        b.step()
        assert a.planner.config.vehicle == VehicleParams(length=5.0, width=2.0)
        assert b.planner is stub and stub.config.vehicle == VehicleParams()
        assert (b.length, b.vclass) == (7.1, "truck")  # footprint: SUMO's
        a.close()
        b.close()


def test_bicycle_cannot_be_taken_over(tmp_path: Path) -> None:
    with _session(tmp_path) as s:
        sumo = s.module
        ctrl = EgoController("cyclist", StubPlanner(), sumo_module=sumo, network=str(STRAIGHT))
        sumo.simulationStep()
        with pytest.raises(ValueError, match=r"^ego 'cyclist' is a 'bicycle' \(vType 'bike'\)"
                                             r": lexsumo plans road vehicles: passenger, "):
            ctrl.step()


def test_sumocfg_run_plans_a_bus_with_its_vtype(tmp_path: Path) -> None:
    """`lexsumo run -c` on a demand bus: the planner's vehicle is the bus's vType."""
    from lexsumo.run.api import run_sumocfg

    rou = tmp_path / "vtypes.rou.xml"
    rou.write_text(ROUTES)
    cfg = tmp_path / "bus.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{STRAIGHT}"/>'
                   f'<route-files value="{rou}"/></input>'
                   '<time><step-length value="0.1"/></time></configuration>')
    res = run_sumocfg(cfg, ego="bus", duration=2.0, method="time-scale",
                      planner={"starts": 1}, out_dir=tmp_path / "out")
    assert res["status"] == "ok", res["error"]
    veh = res["vehicle"]
    assert (veh["length"], veh["width"], veh["v_max"]) == (12.0, 2.55, 22.0)
    assert res["summary"]["steps"] >= 19
