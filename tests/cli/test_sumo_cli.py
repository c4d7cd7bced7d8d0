"""``lexsumo run``: bad input -> one line naming what is wrong, exit 2 (real SUMO)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from lexsumo.cli.main import main

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[2]
STRAIGHT = ROOT / "networks" / "straight" / "straight.net.xml"
INFEASIBLE = ROOT / "scenarios" / "jaywalker_infeasible.toml"


def _err(capsys, argv: list[str]) -> str:
    code = main(argv)
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert err.count("\n") == 0 and err.startswith("lexsumo run: error:"), err
    return err


def _scenario(tmp_path: Path, text: str, name: str = "s.toml") -> Path:
    p = tmp_path / name
    default = INFEASIBLE.read_text().replace('"../networks/straight/straight.net.xml"',
                                             json.dumps(str(STRAIGHT)))
    p.write_text(text or default)
    return p


def _sumocfg(tmp_path: Path) -> Path:
    (tmp_path / "r.rou.xml").write_text(
        '<routes><route id="r" edges="E0 E1 E2 E3"/>'
        '<vehicle id="early" route="r" depart="0" departLane="1" departSpeed="10"/>'
        '<vehicle id="late" route="r" depart="50" departLane="1"/></routes>')
    cfg = tmp_path / "t.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{STRAIGHT}"/>'
                   '<route-files value="r.rou.xml"/></input>'
                   '<time><step-length value="0.1"/></time></configuration>')
    return cfg


def test_missing_network(tmp_path: Path, capsys) -> None:
    base = _scenario(tmp_path, "").read_text()
    p = _scenario(tmp_path, base.replace(json.dumps(str(STRAIGHT)), '"nope.net.xml"'), "m.toml")
    assert "scenario.network" in _err(capsys, ["run", str(p), "--out", str(tmp_path / "o")])
    assert not (tmp_path / "o" / "run.json").exists()


def test_broken_network(tmp_path: Path, capsys) -> None:
    bad = tmp_path / "broken.net.xml"
    bad.write_text("<net><edge id='E0'><lane id='E0_0' shape='0,0 ")
    base = _scenario(tmp_path, "").read_text()
    p = _scenario(tmp_path, base.replace(json.dumps(str(STRAIGHT)), json.dumps(str(bad))), "b.toml")
    assert "broken.net.xml" in _err(capsys, ["run", str(p), "--out", str(tmp_path / "o")])


def test_malformed_toml_unknown_key_unknown_rule(tmp_path: Path, capsys) -> None:
    p = _scenario(tmp_path, "[scenario\nname = 1\n", "x.toml")
    assert "x.toml" in _err(capsys, ["run", str(p)])
    base = _scenario(tmp_path, "").read_text()
    p = _scenario(tmp_path, base.replace("[ego]\n", "[ego]\nfoo = 1\n"), "k.toml")
    assert "ego.foo" in _err(capsys, ["run", str(p)])
    p = _scenario(tmp_path, base.replace("[planner]\n", '[planner]\nrules = [{name = "nope"}]\n'),
                  "r.toml")
    assert "nope" in _err(capsys, ["run", str(p), "--out", str(tmp_path / "o")])


def test_negative_duration(tmp_path: Path, capsys) -> None:
    p = _scenario(tmp_path, "")
    assert "duration" in _err(capsys, ["run", str(p), "--duration", "-3"])
    cfg = _sumocfg(tmp_path)
    assert "duration" in _err(capsys, ["run", "-c", str(cfg), "--ego", "auto", "--duration", "-1"])


def test_unknown_ego_and_not_departed(tmp_path: Path, capsys) -> None:
    cfg = _sumocfg(tmp_path)
    err = _err(capsys, ["run", "-c", str(cfg), "--ego", "ghost", "--out", str(tmp_path / "o")])
    assert "ghost" in err and "unknown" in err
    err = _err(capsys, ["run", "-c", str(cfg), "--ego", "late", "--out", str(tmp_path / "o")])
    assert "late" in err and "not departed" in err
    assert not (tmp_path / "o" / "run.json").exists()


def test_cli_runs_sumocfg_in_a_subprocess(tmp_path: Path) -> None:
    """The installed entry point end to end (progress bar off, quiet)."""
    cfg = _sumocfg(tmp_path)
    exe = shutil.which("lexsumo", path=str(Path(sys.executable).parent))
    assert exe
    out = tmp_path / "run"
    proc = subprocess.run([exe, "run", "-c", str(cfg), "--ego", "early", "--duration", "2",
                           "--method", "sumo", "--out", str(out), "--quiet"],
                          capture_output=True, text=True, timeout=240)
    assert proc.returncode == 0, proc.stderr
    res = json.loads((out / "run.json").read_text())
    assert res["ego"] == "early" and res["method"] == "sumo" and res["status"] == "ok"
    assert (out / "fcd.xml").exists() and (out / "steps.parquet").exists()


def test_cli_runs_a_scenario(tmp_path: Path, capsys) -> None:
    out = tmp_path / "o"
    code = main(["run", str(ROOT / "scenarios" / "post_overtake.toml"), "--method", "sumo",
                 "--duration", "1.5", "--seed", "3", "--out", str(out)])
    assert code == 0, capsys.readouterr().err
    res = json.loads((out / "run.json").read_text())
    assert res["seed"] == 3 and res["method"] == "sumo" and res["end_reason"] == "time_limit"
    assert "post_overtake [sumo]" in capsys.readouterr().out
