"""``--ego auto`` in a network where every car departs beside another: progress lines
while it searches, and an error that says what it found."""

from __future__ import annotations

from pathlib import Path

import pytest

from lexsumo.run import loop
from lexsumo.run.api import run_sumocfg

ROOT = Path(__file__).resolve().parents[2]


def _jammed_config(tmp: Path) -> Path:
    """The straight road with a truck stopped at the start of its first edge and a car
    a second from standstill queueing behind it: each car departs a few metres behind
    the one before, as soon as there is room."""
    (tmp / "jam.rou.xml").write_text(
        '<routes>\n'
        '  <vType id="car" vClass="passenger" length="4.5"/>\n'
        '  <vType id="lorry" vClass="truck" length="12"/>\n'
        '  <vehicle id="truck" type="lorry" depart="0" departSpeed="0">'
        '<route edges="E0 E1"/><stop lane="E0_1" endPos="19.5" duration="1000"/></vehicle>\n'
        '  <flow id="jam" type="car" begin="1" end="20" period="1" from="E0" to="E3" '
        'departSpeed="0" departPos="base"/>\n'
        '</routes>\n')
    net = ROOT / "networks" / "straight" / "straight.net.xml"
    cfg = tmp / "jam.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{net}"/>'
                   '<route-files value="jam.rou.xml"/></input></configuration>\n')
    return cfg


def test_auto_ego_reports_its_search_and_says_why_it_found_none(tmp_path, monkeypatch,
                                                                 capsys):
    monkeypatch.setattr(loop, "AUTO_REPORT_S", 0.0)  # a line at every searched step
    monkeypatch.setattr(loop, "AUTO_SEARCH_S", 40.0)  # cars wait to be inserted: a cap
    with pytest.raises(ValueError) as err:
        run_sumocfg(_jammed_config(tmp_path), ego="auto", begin=0.0, duration=30.0,
                    out_dir=tmp_path / "out", quiet=False)
    msg = str(err.value)
    assert msg.startswith("--ego auto: no passenger car departed with 15 m clear")
    assert "between t=0 and 41 s" in msg, msg
    # the queue fills the edge: fewer than the 19 cars due departed, and the truck is no
    # passenger car
    n_cars = int(msg.split(" of them passenger cars")[0].rsplit(", ", 1)[1])
    assert f"{n_cars + 1} vehicles departed, " in msg and 1 <= n_cars <= 19, msg
    assert "--ego ID" in msg and "\n" not in msg
    lines = [ln for ln in capsys.readouterr().err.splitlines()
             if ln.startswith("--ego auto: searching at t=")]
    assert len(lines) >= 10 and "none with 15 m clear yet" in lines[-1]
