"""``lexsumo run`` with real SUMO: -c --set keys, SUMO options after --, the config's
seed, tripinfo / network / sumo_command in run.json, fcd.xml replay, safe run dirs."""

from __future__ import annotations

import json
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from lexsumo.cli.main import main

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[2]
STRAIGHT = ROOT / "networks" / "straight" / "straight.net.xml"
INFEASIBLE = ROOT / "scenarios" / "jaywalker_infeasible.toml"


def _cfg(tmp_path: Path, seed: int | None = 4242) -> Path:
    (tmp_path / "r.rou.xml").write_text(
        '<routes><route id="r" edges="E0 E1 E2 E3"/>'
        '<vehicle id="car" route="r" depart="0" departLane="1" departSpeed="10"/></routes>')
    rnd = f'<random_number><seed value="{seed}"/></random_number>' if seed is not None else ""
    cfg = tmp_path / "t.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{STRAIGHT}"/>'
                   '<route-files value="r.rou.xml"/></input>'
                   f'<time><step-length value="0.1"/></time>{rnd}</configuration>')
    return cfg


def _fcd(path: Path, vid: str) -> dict[str, float]:
    return {ts.get("time"): float(v.get("x")) for ts in ET.parse(path).getroot()
            for v in ts if v.get("id") == vid}


def test_sumocfg_set_keys_sumo_options_seed_tripinfo_and_replay(tmp_path: Path, capsys) -> None:
    from lexsumo.run.api import run_sumocfg
    from lexsumo.sumo.session import sumo_binary

    cfg, out = _cfg(tmp_path), tmp_path / "o"
    code = main(["run", "-c", str(cfg), "--ego", "auto", "--method", "sumo", "--duration",
                 "2", "--out", str(out), "--quiet", "--set", "planner.starts=2", "--",
                 "--tripinfo-output", "trip.xml"])
    assert code == 0, capsys.readouterr().err
    rec = json.loads((out / "run.json").read_text())
    assert rec["planner"]["starts"] == 2
    assert rec["seed"] == 4242 and "--seed" not in rec["sumo_command"]  # the config's seed
    cmd = rec["sumo_command"]
    assert cmd[cmd.index("--tripinfo-output") + 1] == str((out / "trip.xml").resolve())
    assert (out / "trip.xml").is_file() and rec["network"] == str(STRAIGHT)
    for key in ("duration", "timeLoss", "waitingTime", "waitingCount"):
        assert isinstance(rec["tripinfo"][key], float), rec["tripinfo"]
    assert isinstance(rec.get("compile_s", 0.0), float) and rec["fcd"] == "ego"
    # fcd.xml holds the ego only and replays with its vType file
    recorded = _fcd(out / "fcd.xml", "car")
    assert recorded and {v.get("id") for ts in ET.parse(out / "fcd.xml").getroot()
                         for v in ts} == {"car"}
    replay = tmp_path / "replay.xml"
    subprocess.run([sumo_binary("sumo"), "-n", str(STRAIGHT), "-a",
                    str(out / "ego.vtype.add.xml"), "--device.fcd-replay.files",
                    str(out / "fcd.xml"), "--fcd-output", str(replay), "--no-step-log",
                    "--end", "3", "--step-length", "0.1"], check=True, capture_output=True,
                   timeout=60)
    replayed = _fcd(replay, "car")
    common = sorted(set(recorded) & set(replayed))
    assert len(common) >= 5
    assert all(abs(recorded[t] - replayed[t]) < 0.5 for t in common)
    # the seed SUMO actually runs with: the config's, or --seed when given
    seen: list[str] = []

    def hook(t: float, sumo) -> None:
        if not seen:
            seen.append(sumo.simulation.getOption("seed"))

    run_sumocfg(cfg, ego="car", method="sumo", duration=0.5, out_dir=tmp_path / "o2",
                hook=hook)
    assert seen == ["4242"]
    seen.clear()
    rec = run_sumocfg(cfg, ego="car", method="sumo", duration=0.5, seed=7,
                      out_dir=tmp_path / "o3", hook=hook)
    assert seen == ["7"] and rec["seed"] == 7


def test_scenario_names_stay_inside_the_output_root(tmp_path: Path, capsys,
                                                    monkeypatch) -> None:
    text = INFEASIBLE.read_text().replace('"../networks/straight/straight.net.xml"',
                                          json.dumps(str(STRAIGHT)))
    monkeypatch.chdir(tmp_path)
    for name in ("../../x", "/abs"):
        p = tmp_path / "s.toml"
        p.write_text(text.replace('name = "jaywalker_infeasible"', f"name = {json.dumps(name)}"))
        code = main(["run", str(p), "--method", "sumo", "--duration", "0.3", "--quiet",
                     "--fcd", "none"])
        assert code == 0, capsys.readouterr().err
    made = sorted(str(q.relative_to(tmp_path)) for q in tmp_path.rglob("run.json"))
    assert made == ["runs/abs/run.json", "runs/x/run.json"], made
    assert not Path("/abs").exists() and not (tmp_path.parent.parent / "x").exists()


def test_a_warning_is_one_line_naming_the_command(tmp_path: Path) -> None:
    # Python's default format added the file:line and the source line of the warn call
    import subprocess
    import sys

    cfg = _cfg(tmp_path)
    proc = subprocess.run(
        [sys.executable, "-m", "lexsumo.cli.main", "run", "-c", str(cfg), "--ego", "car",
         "--duration", "0.6", "--set", "planner.starts=1", "--out", str(tmp_path / "o"),
         "--", "--step-length", "0.3"], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if "neither a multiple" in ln]
    assert len(lines) == 1 and lines[0].startswith("lexsumo run: warning: SUMO step 0.3 s")
    assert "RuntimeWarning" not in proc.stderr and ".py:" not in proc.stderr
