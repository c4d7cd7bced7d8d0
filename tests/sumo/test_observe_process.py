"""The ``sumo`` method with perception and rules in a second process, on a real SUMO:
the same records as in one process (route extensions and scripted pedestrians included),
and failures that surface instead of passing silently."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest

from lexsumo.run import api as simulate
from lexsumo.sumo import observe_process as op
from lexsumo.sumo.overhead import OverheadCase, _pick_ego, _start_game
from lexsumo.sumo.snapshot import ReplaySumo, SnapshotMiss, _Raised, constants_of

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[2]
INFEASIBLE = ROOT / "scenarios" / "jaywalker_infeasible.toml"


def _steps(out: Path) -> pd.DataFrame:
    return pd.read_parquet(out / "steps.parquet")


def test_scenario_records_equal_one_process(tmp_path: Path) -> None:
    """The jaywalker scenario observed (its pedestrian is scripted in SUMO's process)."""
    runs = {}
    for proc in (False, True):
        out = tmp_path / str(proc)
        res = simulate.run_scenario(INFEASIBLE, method="sumo", out_dir=out,
                                    observe_process=proc)
        assert res["status"] == "ok"
        assert json.loads((out / "run.json").read_text())["observe_process"] is proc
        runs[proc] = _steps(out)
    assert len(runs[True]) > 50
    pd.testing.assert_frame_equal(runs[False], runs[True])


#: the wheel's fkk_in game at 0.1 s steps: its first car after 30 s has its route
#: extended twice (steps 47 and 73) before it arrives (step ~260)
FKK = OverheadCase("fkk_in", "fkk_in.sumocfg", 1.0, 30.0, 30.0, 30.0)


def test_cli_second_process_flag(tmp_path: Path) -> None:
    from lexsumo.cli.main import main

    for flag, expected in (([], False), (["--second-process"], True)):
        out = tmp_path / str(expected)
        assert main(["run", str(INFEASIBLE), "--method", "sumo", "--duration", "3",
                     "--out", str(out), "--quiet", *flag]) == 0
        assert json.loads((out / "run.json").read_text())["observe_process"] is expected
    pd.testing.assert_frame_equal(_steps(tmp_path / "False"), _steps(tmp_path / "True"))


def _rows(tmp: Path, proc: bool, steps: int, extended: list[int]) -> list[dict]:
    from lexsumo.sumo.controller import EgoController

    sumo = _start_game(FKK, tmp)
    try:
        while sumo.simulation.getTime() < FKK.begin - 1e-9:
            sumo.simulationStep()
        ctrl = EgoController(_pick_ego(sumo), None, sumo_module=sumo, method="sumo",
                             extend_route=True, observe_process=proc)
        assert (ctrl.remote is not None) is proc
        recs = []
        for _ in range(steps):
            if ctrl.finished:
                break
            n = None if ctrl.route is None else len(ctrl.route.edges)
            recs.append(ctrl.step())
            if n is not None and len(ctrl.route.edges) != n:
                extended.append(len(recs))
            sumo.simulationStep()
        rows = [r.row() for r in recs if r is not None]
        ctrl.close()
        return rows
    finally:
        sumo.close()


def test_records_equal_one_process_across_route_extensions(tmp_path: Path) -> None:
    """A demand ego whose short route is extended: near the route's end the main
    process takes the worker's route position (the extension reads it)."""
    ext_one: list[int] = []
    ext_two: list[int] = []
    one = _rows(tmp_path / "a", False, 600, ext_one)
    two = _rows(tmp_path / "b", True, 600, ext_two)
    assert len(ext_one) >= 2, "the window should extend the ego's route"
    assert ext_one == ext_two
    assert len(one) == len(two) >= 200
    assert one == two


def test_replay_refuses_a_read_it_does_not_hold() -> None:
    import libsumo

    replay = ReplaySumo(constants_of(libsumo), "ego")
    replay.load({"ego": {"getLaneID": "E0_1", "getBestLanes": _Raised("off the network")},
                 "tls": {"J1": "rG"}, "static": {("lane.getLinks", ":J1_0_0"): []}})
    assert replay.vehicle.getLaneID("ego") == "E0_1"
    assert replay.trafficlight.getRedYellowGreenState("J1") == "rG"
    assert replay.lane.getLinks(":J1_0_0") == []
    with pytest.raises(RuntimeError, match="off the network"):
        replay.vehicle.getBestLanes("ego")
    # a BaseException: Perception's `except Exception` around SUMO reads must not hide it
    with pytest.raises(SnapshotMiss, match="getSpeed"):
        replay.vehicle.getSpeed("ego")
    with pytest.raises(SnapshotMiss):
        replay.vehicle.getLaneID("other")


def test_worker_failure_is_raised_in_the_main_process(tmp_path: Path) -> None:
    proc = op.ObserveProcess()
    try:
        with pytest.raises(Exception, match="nowhere.net.xml"):
            proc.takeover({"network": str(tmp_path / "nowhere.net.xml")},
                          {"ego": {}, "tls": {}, "static": {}})
    finally:
        proc.close()
    assert proc._proc.returncode is not None
