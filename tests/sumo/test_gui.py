"""``--gui``: sumo-gui under Xvfb follows the ego, draws its plans and takes a screenshot.

Needs Debian's ``xvfb`` (``apt-get install -y xvfb``); the test fails, not skips,
without it. It starts ``Xvfb`` on a free display itself and stops it at the end.
"""

from __future__ import annotations

import dataclasses
import os
import shutil
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
from conftest import StubPlanner

from lexsumo.sumo.controller import EgoController
from lexsumo.sumo.gui import RANK_COLORS

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[2]
STRAIGHT = ROOT / "networks" / "straight" / "straight.net.xml"


class _DrawPlanner(StubPlanner):
    """The stub with a plan running 12 m straight ahead (local frame)."""

    def plan(self, scene):
        p = super().plan(scene)
        return dataclasses.replace(p, states=np.array([[4.0 * k, 0.0, 0.0, 8.0]
                                                       for k in range(4)]))


def _free_display() -> int:
    for n in range(91, 200):
        if not (Path(f"/tmp/.X{n}-lock").exists() or Path(f"/tmp/.X11-unix/X{n}").exists()):
            return n
    raise RuntimeError("no free X display number in :91-:199")


@pytest.fixture
def xvfb(monkeypatch: pytest.MonkeyPatch):
    exe = shutil.which("Xvfb")
    if exe is None:
        pytest.fail("Xvfb is missing: install it with `apt-get install -y xvfb` (Debian)")
    n = _free_display()
    proc = subprocess.Popen([exe, f":{n}", "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    sock = Path(f"/tmp/.X11-unix/X{n}")
    for _ in range(100):
        if sock.exists() or proc.poll() is not None:
            break
        time.sleep(0.05)
    assert proc.poll() is None and sock.exists(), f"Xvfb :{n} did not start"
    monkeypatch.setenv("DISPLAY", f":{n}")
    try:
        yield n
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()


def test_sumo_gui_tracks_ego_draws_plans_and_screenshots(xvfb: int, tmp_path: Path) -> None:
    import sumolib
    import traci

    gui_bin = sumolib.checkBinary("sumo-gui")
    assert os.path.exists(gui_bin), gui_bin
    traci.start([gui_bin, "-n", str(STRAIGHT), "--step-length", "0.1", "--start",
                 "--quit-on-end", "--no-step-log", "true", "--window-size", "1024,768"])
    try:
        traci.route.add("r", ["E0", "E1", "E2", "E3"])
        traci.vehicle.add("ego", "r", departPos="20", departLane="1", departSpeed="8")
        traci.route.add("back", ["-E3", "-E2", "-E1", "-E0"])
        for i, pos in enumerate((360.0, 375.0, 390.0)):  # oncoming traffic in the view
            traci.vehicle.add(f"onc{i}", "back", departPos=str(pos), departLane="1",
                              departSpeed="10")
        ctrl = EgoController("ego", _DrawPlanner(speed=8.0), sumo_module=traci,
                             network=str(STRAIGHT), gui_delay_ms=40)
        recs = []
        t0 = time.perf_counter()
        for _ in range(20):  # 2 s
            traci.simulationStep()
            rec = ctrl.step()
            if rec is not None:
                recs.append(rec)
        assert time.perf_counter() - t0 >= 0.04 * 18  # paced to 40 ms per step
        view = ctrl.gui.view
        assert ctrl.gui.active and view is not None
        assert traci.gui.getTrackedVehicle(view) == "ego"
        assert ctrl.gui.n_drawn == sum(r.planned for r in recs) >= 2
        poly = ctrl.gui.poly_id
        assert poly in traci.polygon.getIDList()
        shape = traci.polygon.getShape(poly)  # the last plan, from the ego's centre, ahead
        ego = ctrl.state
        assert len(shape) == 4 and shape[-1][0] - shape[0][0] == pytest.approx(12.0)
        assert shape[0][1] == pytest.approx(-1.6) and shape[0][0] < ego.x + 1e-6
        assert traci.vehicle.getColor("ego") == RANK_COLORS[recs[-1].rank]
        png = tmp_path / "view.png"
        traci.gui.screenshot(view, str(png))
        traci.simulationStep()  # the screenshot is taken during the next step
        ctrl.close()
        for _ in range(20):
            if png.exists() and png.stat().st_size > 0:
                break
            time.sleep(0.1)
        assert png.exists(), "sumo-gui wrote no screenshot"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert png.stat().st_size > 3000, f"screenshot only {png.stat().st_size} bytes"
    finally:
        traci.close()
