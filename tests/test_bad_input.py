"""Bad-input corpus: every case is exit 2 / ValueError with ONE line naming the key.

Scenario TOML, batch spec, CLI arguments, report, Python API. In-process (no SUMO start)
except the ``sumo``-marked cases at the end.
"""

from __future__ import annotations

import copy
import json
import tomllib
from pathlib import Path

import numpy as np
import pytest

from lexsumo.cli.main import main

ROOT = Path(__file__).resolve().parents[1]
STRAIGHT = ROOT / "networks" / "straight" / "straight.net.xml"
BASE_TOML = ROOT / "scenarios" / "jaywalker_infeasible.toml"


def _base() -> dict:
    raw = tomllib.loads(BASE_TOML.read_text())
    raw["scenario"]["network"] = str(STRAIGHT)
    return raw


def _set(raw: dict, key: str, value) -> dict:
    raw = copy.deepcopy(raw)
    node = raw
    parts = key.split(".")
    for p in parts[:-1]:
        node = node[int(p)] if p.isdigit() else node.setdefault(p, {})
    if value is _DEL:
        node.pop(parts[-1])
    else:
        node[int(parts[-1]) if parts[-1].isdigit() else parts[-1]] = value
    return raw


_DEL = object()


def _one_line(msg: str, *needles: str) -> None:
    assert "\n" not in msg.strip(), msg
    for n in needles:
        assert n in msg, (n, msg)


# ------------------------------------------------------------------ scenario TOML (55)
SCENARIO_CASES = [
    ("scenario.duration", -3, "scenario.duration"),
    ("scenario.duration", 0, "scenario.duration"),
    ("scenario.duration", 1e12, "scenario.duration"),
    ("scenario.duration", "10", "scenario.duration"),
    ("scenario.duration", float("nan"), "scenario.duration"),
    ("scenario.step_length", 1e-9, "scenario.step_length"),
    ("scenario.step_length", 0, "scenario.step_length"),
    ("scenario.step_length", 100.0, "scenario.step_length"),
    ("scenario.begin", -1, "scenario.begin"),
    ("scenario.begin", 1e300, "scenario.begin"),
    ("scenario.seed", -1, "scenario.seed"),
    ("scenario.seed", 2**31, "scenario.seed"),
    ("scenario.seed", 1.5, "scenario.seed"),
    ("scenario.seed", True, "scenario.seed"),
    ("scenario.network", "nope.net.xml", "scenario.network"),
    ("scenario.network", 3, "scenario.network"),
    ("scenario.routes", ["missing.rou.xml"], "scenario.routes[0]"),
    ("scenario.routes", "x.xml", "scenario.routes"),
    ("scenario.sumo_args", "--x", "scenario.sumo_args"),
    ("scenario.sumo_args", ["--save-configuration", "/tmp/elsewhere.cfg"],
     "scenario.sumo_args"),
    ("scenario.sumo_args", ["--tripinfo-output", "/etc/trip.xml"], "scenario.sumo_args"),
    ("scenario.sumo_args", ["--error-log", "e.txt"], "scenario.sumo_args"),
    ("scenario.sumo_args", ["--seed", "-5"], "--seed"),
    ("scenario.sumo_args", ["--seed", str(2**40)], "--seed"),
    ("scenario.sumo_args", ["--step-length", "1e-9"], "--step-length"),
    ("scenario.bogus", 1, "scenario.bogus"),
    ("bogus.key", 1, "bogus"),
    ("ego.depart_speed", 1e6, "ego.depart_speed"),
    ("ego.depart_speed", -1, "ego.depart_speed"),
    ("ego.length", 1e6, "ego.length"),
    ("ego.length", 0, "ego.length"),
    ("ego.width", -1, "ego.width"),
    ("ego.width", 1e3, "ego.width"),
    ("ego.start_lat", 1e9, "ego.start_lat"),
    ("ego.depart_pos", 1e12, "ego.depart_pos"),
    ("ego.depart_lane", 10**6, "ego.depart_lane"),
    ("ego.depart_lane", 9, "ego.depart_lane"),
    ("ego.route", ["E0", "nope"], "ego.route"),
    ("ego.route", [], "ego.route"),
    ("ego.takeover", "later", "ego.takeover"),
    ("ego.takeover", 1e300, "ego.takeover"),
    ("ego.foo", 1, "ego.foo"),
    ("ego.insert", "yes", "ego.insert"),
    ("planner.horizon", 1e6, "planner.horizon"),
    ("planner.horizon", 200.0, "planner.horizon"),
    ("planner.dt", 0, "planner.dt"),
    ("planner.starts", 10**6, "planner.starts"),
    ("planner.starts", 0, "planner.starts"),
    ("planner.substeps", 10**4, "planner.substeps"),
    ("planner.lane_points", 10**5, "planner.lane_points"),
    ("planner.max_iter", 10**9, "planner.max_iter"),
    ("planner.rho", float("inf"), "planner.rho"),
    ("planner.seed", -1, "planner.seed"),
    ("planner.bogus", 1, "planner.bogus"),
    ("planner.method", "nope", "planner.method"),
    ("planner.rules", [{"name": "nope"}], "nope"),
    ("planner.vehicle.length", 1e6, "planner.vehicle.length"),
    ("perception.radius", 1e12, "perception.radius"),
    ("perception.radius", 0, "perception.radius"),
    ("perception.radius", "far", "perception.radius"),
    ("jaywalker.0.speed", 1e6, "speed"),
    ("jaywalker.0.speed", 0, "speed"),
    ("jaywalker.0.trigger_distance", 1e12, "trigger_distance"),
    ("jaywalker.0.start.lane", "nope_0", "start.lane"),
    ("jaywalker.0.start.pos", 1e12, "start.pos"),
    ("jaywalker.0.start.lat", float("inf"), "start.lat"),
    ("jaywalker.0.after", "fly", "after"),
    ("jaywalker.0.id", "ego", "id"),
    ("expected", 3, "expected"),
]


@pytest.mark.parametrize("key,value,needle", SCENARIO_CASES,
                         ids=[f"{k}={v!r}"[:60] for k, v, _ in SCENARIO_CASES])
def test_scenario_value(tmp_path: Path, key, value, needle) -> None:
    from lexsumo.run.scenario import scenario_from_dict
    from lexsumo.run.spec import spec_from_scenario

    path = tmp_path / "s.toml"
    with pytest.raises(ValueError) as exc:
        spec_from_scenario(scenario_from_dict(_set(_base(), key, value), path), None, None)
    _one_line(str(exc.value), str(path), needle)


def test_deeply_nested_toml_is_one_line(tmp_path: Path, capsys) -> None:
    p = tmp_path / "deep.toml"
    p.write_text("x = " + "[" * 20000 + "]" * 20000 + "\n")
    assert main(["run", str(p)]) == 2
    _one_line(capsys.readouterr().err, "deep.toml")


@pytest.mark.parametrize("text,needle", [
    ("[scenario\n", "malformed TOML"),
    ("\xff\xfe", "s.toml"),
    ("", "missing key 'scenario'"),
    ("[scenario]\nduration = 1\n", "scenario.network"),
    ("scenario = 3\n", "scenario"),
])
def test_scenario_file(tmp_path: Path, text, needle) -> None:
    from lexsumo.run.scenario import load_scenario

    p = tmp_path / "s.toml"
    p.write_bytes(text.encode("latin-1"))
    with pytest.raises(ValueError) as exc:
        load_scenario(p)
    _one_line(str(exc.value), needle)


def test_unknown_demand_ego_is_one_line(tmp_path: Path) -> None:
    from lexsumo.run.scenario import scenario_from_dict
    from lexsumo.run.spec import spec_from_scenario

    (tmp_path / "d.rou.xml").write_text('<routes><route id="r" edges="E0"/>'
                                        '<vehicle id="car" route="r" depart="0"/></routes>')
    raw = _set(_base(), "ego.insert", False)
    raw = _set(raw, "ego.route", _DEL)
    raw = _set(raw, "scenario.routes", [str(tmp_path / "d.rou.xml")])
    raw = _set(raw, "ego.id", "ghost")
    raw.pop("jaywalker")
    with pytest.raises(ValueError) as exc:
        spec_from_scenario(scenario_from_dict(raw, tmp_path / "s.toml"), None, None)
    _one_line(str(exc.value), "ego.id", "ghost")


# ------------------------------------------------------------------ batch spec (22)
def _spec(tmp_path: Path, **keys) -> Path:
    body = {"scenarios": [str(BASE_TOML)], "methods": ["sumo"], "seeds": [0], **keys}
    lines = []
    for k, v in body.items():
        if v is _DEL:
            continue
        lines.append(f"{k} = {_toml(v)}")
    p = tmp_path / "b.toml"
    p.write_text("\n".join(lines) + "\n")
    return p


def _toml(v) -> str:
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{json.dumps(k)} = {_toml(x)}" for k, x in v.items()) + " }"
    if isinstance(v, list):
        return "[" + ", ".join(_toml(x) for x in v) + "]"
    if isinstance(v, bool):
        return "true" if v else "false"
    return json.dumps(v)


BATCH_CASES = [
    (dict(scenarios=_DEL), "scenarios"),
    (dict(scenarios=[]), "scenarios"),
    (dict(scenarios=["nope.toml"]), "scenarios[0]"),
    (dict(scenarios=[str(BASE_TOML), str(BASE_TOML)]), "scenarios"),
    (dict(methods=["nope"]), "methods[0]"),
    (dict(methods=[]), "methods"),
    (dict(methods=["sumo", "sumo"]), "methods"),
    (dict(seeds=[-1]), "seeds[0]"),
    (dict(seeds=[2**31]), "seeds[0]"),
    (dict(seeds=[0, 0]), "seeds"),
    (dict(seeds="0"), "seeds"),
    (dict(seeds=[1.5]), "seeds[0]"),
    (dict(duration=-1), "duration"),
    (dict(duration="long"), "duration"),
    (dict(name=""), "name"),
    (dict(bogus=1), "bogus"),
    (dict(runner="nocolon"), "runner"),
    (dict(runner="os:system"), "allow_runner"),
    (dict(runner="no_such_module_x:run", allow_runner=True), "runner"),
    (dict(allow_runner="yes"), "allow_runner"),
    (dict(overrides={"planner.starts": 0}), "planner.starts"),
    (dict(overrides={"planner.horizon": 1e6}), "planner.horizon"),
    (dict(overrides={"perception.radius": 1e12}), "perception.radius"),
    (dict(overrides={"ego.depart_speed": 1e6}), "ego.depart_speed"),
    (dict(grid={"planner.starts": [2, 0]}), "planner.starts"),
    (dict(grid={"planner.starts": []}), "grid.planner.starts"),
    (dict(grid={"bogus.key": [1]}), "bogus"),
]


@pytest.mark.parametrize("keys,needle", BATCH_CASES, ids=[n for _, n in BATCH_CASES])
def test_batch_spec(tmp_path: Path, keys, needle) -> None:
    from lexsumo.batch.spec import load_spec

    p = _spec(tmp_path, **keys)
    with pytest.raises(ValueError) as exc:
        load_spec(p)
    _one_line(str(exc.value), "b.toml", needle)


def test_batch_spec_deeply_nested(tmp_path: Path) -> None:
    from lexsumo.batch.spec import load_spec

    p = tmp_path / "b.toml"
    p.write_text("x = " + "[" * 20000 + "]" * 20000 + "\n")
    with pytest.raises(ValueError) as exc:
        load_spec(p)
    _one_line(str(exc.value), "b.toml")


# ------------------------------------------------------------------ CLI (30)
def _cli(capsys, argv: list[str], *needles: str) -> None:
    code = main(argv)
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    _one_line(err, *needles)


def _cfg(tmp_path: Path, extra: str = "") -> Path:
    (tmp_path / "r.rou.xml").write_text('<routes><route id="r" edges="E0 E1"/>'
                                        '<vehicle id="v" route="r" depart="0"/></routes>')
    cfg = tmp_path / "t.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{STRAIGHT}"/>'
                   f'<route-files value="r.rou.xml"/>{extra}</input>'
                   '<time><step-length value="0.1"/><end value="100"/></time></configuration>')
    return cfg


def test_cli_corpus(tmp_path: Path, capsys, monkeypatch) -> None:
    s = str(BASE_TOML)
    afile = tmp_path / "afile"
    afile.write_text("x")
    cfg = str(_cfg(tmp_path))
    cases = [
        (["run"], "scenario"),
        (["run", s, "--seed", "-1"], "--seed"),
        (["run", s, "--seed", str(2**31)], "--seed"),
        (["run", s, "--seed", "x"], "--seed"),
        (["run", s, "--out", str(afile)], "not a directory"),
        (["run", s, "--out", str(afile / "sub")], "afile"),
        (["run", s, "--duration", "-3"], "--duration"),
        (["run", s, "--duration", "nan"], "--duration"),
        (["run", s, "--replan-every", "0"], "--replan-every"),
        (["run", s, "--delay", "10"], "--delay"),
        (["run", s, "--fcd", "some"], "--fcd"),
        (["run", s, "--set", "planner.starts"], "--set"),
        (["run", s, "--set", "bogus.key=1"], "bogus"),
        (["run", s, "--set", "planner.horizon=1e6"], "planner.horizon"),
        (["run", s, "--set", "perception.radius=1e12"], "perception.radius"),
        (["run", s, "--set", "ego.depart_speed=1e6"], "ego.depart_speed"),
        (["run", s, "--ego", "x"], "--ego"),
        (["run", s, "-c", cfg, "--ego", "auto"], "not both"),
        (["run", "-c", cfg], "--ego"),
        (["run", "-c", str(tmp_path / "no.sumocfg"), "--ego", "auto"], "no.sumocfg"),
        (["run", "-c", cfg, "--ego", "auto", "--set", "bogus.key=1"], "bogus.key"),
        (["run", "-c", cfg, "--ego", "auto", "--set", "planner.starts=0"], "planner.starts"),
        (["run", "-c", cfg, "--ego", "auto", "--set", "perception.radius=1e12"],
         "perception.radius"),
        (["run", "-c", cfg, "--ego", "auto", "--begin", "500"], "--begin"),
        (["run", "-c", cfg, "--ego", "auto", "--begin", "-1"], "--begin"),
        (["run", "-c", cfg, "--ego", "auto", "--out", str(tmp_path / "o1"), "--",
          "--save-configuration", str(tmp_path / "outside.cfg")], "--save-configuration"),
        (["run", "-c", cfg, "--ego", "auto", "--", "--tripinfo-output", "../x.xml"],
         "--tripinfo-output"),
        (["run", "-c", cfg, "--ego", "auto", "--", "--log", "/tmp/x.log"], "--log"),
        (["run", "-c", cfg, "--ego", "auto", "--", "--seed", "-3"], "--seed"),
        (["run", "-c", cfg, "--ego", "auto", "--", "--remote-port", "1"], "--remote-port"),
        (["batch", s, "--out", str(tmp_path / "b"), "--", "--x"], "--"),
        (["batch", str(tmp_path / "nospec.toml"), "--out", str(tmp_path / "b")], "nospec"),
        (["batch", s, "--out", str(afile)], "not a directory"),
        (["batch", s, "--out", str(tmp_path / "b"), "--runner", "os:system"],
         "--allow-runner"),
        (["batch", s, "--out", str(tmp_path / "b"), "--workers", "0"], "--workers"),
        (["batch", s, "--out", str(tmp_path / "b"), "--retry-failed"], "--retry-failed"),
        (["batch", s, "--out", str(tmp_path / "b"), "--address", "h:1"], "--address"),
        (["nosuchcommand"], "invalid choice"),
    ]
    for argv, needle in cases:
        _cli(capsys, argv, needle)
    assert not (tmp_path / "outside.cfg").exists()
    assert not (tmp_path / "o1").exists()
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    _cli(capsys, ["run", s, "--gui"], "display")


def test_missing_input_named_at_the_configuration_path(tmp_path: Path, capsys) -> None:
    cfg = _cfg(tmp_path, '<additional-files value="gone.add.xml"/>')
    _cli(capsys, ["run", "-c", str(cfg), "--ego", "auto", "--out", str(tmp_path / "o")],
         "additional-files", str(tmp_path / "gone.add.xml"))
    assert not (tmp_path / "o").exists()


# ------------------------------------------------------------------ report (10)
def _run_dir(root: Path, name: str, meta, cols: list[str] | None = None) -> Path:
    import pandas as pd

    d = root / "runs" / name
    d.mkdir(parents=True)
    (d / "run.json").write_text(json.dumps(meta))
    if cols is not None:
        pd.DataFrame({c: [0.0] for c in cols}).to_parquet(d / "steps.parquet")
    return d


def test_report_corpus(tmp_path: Path, capsys) -> None:
    afile = tmp_path / "afile"
    afile.write_text("x")
    listing = tmp_path / "listing"
    _run_dir(listing, "a", [1, 2])
    nocols = tmp_path / "nocols"
    _run_dir(nocols, "a", {"status": "ok", "method": "m"}, ["time", "x"])
    nostatus = tmp_path / "nostatus"
    _run_dir(nostatus, "a", {"method": "m"})
    empty = tmp_path / "empty"
    empty.mkdir()
    out = str(tmp_path / "r.html")
    for argv, needles in [
        (["report", str(tmp_path / "missing"), "-o", out], ("missing",)),
        (["report", str(afile), "-o", out], ("not a directory",)),
        (["report", str(listing), "-o", str(tmp_path)], ("is a directory",)),
        (["report", str(listing), "-o", str(tmp_path / "r.txt")], (".html",)),
        (["report", str(listing), "-o", str(afile / "r.html")], ("not a directory",)),
        (["report", str(listing), "-o", out], ("no complete run",)),
        (["report", str(nocols), "-o", out], ("no complete run",)),
        (["report", str(nostatus), "-o", out], ("no complete run",)),
        (["report", str(empty), "-o", out], ("no complete run",)),
    ]:
        code = main(argv)
        err = capsys.readouterr().err.strip().splitlines()
        assert code == 2, err
        assert err[-1].startswith("lexsumo report: error:"), err
        for n in needles:
            assert n in err[-1], (n, err)
    main(["report", str(nocols), "-o", out])
    err = capsys.readouterr().err
    assert "skipped" in err and "lacks columns" in err and str(nocols / "runs" / "a") in err


# ------------------------------------------------------------------ Python API (40)
def _lane(**kw) -> dict:
    return {"xy": np.c_[np.linspace(-10, 40, 6), np.zeros(6)], "width": 3.2, "ok": 1.0,
            "speed": 13.9, **kw}


def _agent(**kw) -> dict:
    return {"xy": (10.0, 0.0), "vel": (1.0, 0.0), "heading": 0.0, "length": 4.5,
            "width": 1.8, "mass": 1500.0, "kind": 1, **kw}


SCENE_CASES = [
    (dict(ego_v=-1.0), "ego_v"), (dict(ego_v=float("nan")), "ego_v"),
    (dict(ego_v=1e9), "ego_v"), (dict(goal_xy=(np.inf, 0)), "goal_xy"),
    (dict(goal_xy=(1.0,)), "goal_xy"),
    (dict(lanes=[_lane(width=0.0)]), "lanes[0].width"),
    (dict(lanes=[_lane(), _lane(width=-3.0)]), "lanes[1].width"),
    (dict(lanes=[_lane(width=float("nan"))]), "lanes[0].width"),
    (dict(lanes=[_lane(speed=-1.0)]), "lanes[0].speed"),
    (dict(lanes=[_lane(xy=[[0, 0], [np.nan, 1]])]), "lanes[0].xy"),
    (dict(lanes=[_lane(xy=[[0, 0], [1e9, 1]])]), "lanes[0].xy"),
    (dict(lanes=[_lane(xy=[1, 2, 3])]), "lanes[0].xy"),
    (dict(lanes=[{"width": 3.0}]), "lanes[0]"),
    (dict(agents=[_agent(xy=(np.nan, 0))]), "agents[0].xy"),
    (dict(agents=[_agent(), _agent(xy=(1e12, 0))]), "agents[1].xy"),
    (dict(agents=[_agent(vel=(np.inf, 0))]), "agents[0].vel"),
    (dict(agents=[_agent(vel=(1e5, 0))]), "agents[0].vel"),
    (dict(agents=[_agent(heading=np.nan)]), "agents[0].heading"),
    (dict(agents=[_agent(heading=1e9)]), "agents[0].heading"),
    (dict(agents=[_agent(length=0.0)]), "agents[0].length"),
    (dict(agents=[_agent(width=-1.0)]), "agents[0].width"),
    (dict(agents=[_agent(mass=0.0)]), "agents[0].mass"),
    (dict(agents=[_agent(kind=7)]), "agents[0].kind"),
    (dict(agents=[_agent(kind="car")]), "agents[0].kind"),
    (dict(agents=["not a dict"]), "agents[0]"),
]


@pytest.mark.parametrize("kw,needle", SCENE_CASES, ids=[n for _, n in SCENE_CASES])
def test_make_scene(kw, needle) -> None:
    from lexsumo.driving.scene import make_scene

    args = {"lanes": [_lane()], "agents": [_agent()], "goal_xy": (40.0, 0.0), "ego_v": 10.0,
            **kw}
    with pytest.raises(ValueError) as exc:
        make_scene(**args)
    _one_line(str(exc.value), needle)


def test_planner_check_scene() -> None:
    from lexsumo.driving.planner import Planner
    from lexsumo.driving.scene import make_scene

    sc = make_scene([_lane()], [_agent()], (40.0, 0.0), 10.0)
    for field, value, needle in [
        ("ego_v", np.asarray(-1.0), "scene.ego_v"),
        ("lane_width", np.r_[0.0, np.full(7, 3.2)], "scene.lane_width[0]"),
        ("agent_length", np.r_[np.nan, np.ones(15)], "scene.agent_length[0]"),
        ("agent_kind", np.r_[9, np.zeros(15, int)], "scene.agent_kind"),
        ("agent_xy", np.full((16, 2), np.inf), "scene.agent_xy"),
    ]:
        with pytest.raises(ValueError) as exc:
            Planner._check_scene(sc._replace(**{field: value}))
        _one_line(str(exc.value), needle)
    with pytest.raises(ValueError):
        Planner._check_scene("scene")


@pytest.mark.parametrize("opts,needle", [
    ({"rho": float("inf")}, "rho"), ({"rho": 1.0}, "rho"), ({"lam0": float("nan")}, "lam0"),
    ({"lam0": -1.0}, "lam0"), ({"max_iter": 10**9}, "max_iter"), ({"max_iter": 0}, "max_iter"),
    ({"bogus": 1}, "bogus"),
])
def test_core_solve_options(opts, needle) -> None:
    import jax.numpy as jnp

    import lexsumo as lx

    rb = lx.Rulebook([lx.Rule("a", lambda x: jnp.sum(x ** 2))])
    with pytest.raises(ValueError) as exc:
        lx.solve(rb, jnp.ones(2), **opts)
    _one_line(str(exc.value), needle)


def test_python_api_run_functions(tmp_path: Path) -> None:
    from lexsumo.run.api import run_scenario, run_sumocfg

    cfg = _cfg(tmp_path)
    for call, needle in [
        (lambda: run_scenario(BASE_TOML, seed=-1, out_dir=tmp_path / "a"), "seed"),
        (lambda: run_scenario(BASE_TOML, seed=2**31, out_dir=tmp_path / "a"), "seed"),
        (lambda: run_scenario(BASE_TOML, method="nope", out_dir=tmp_path / "a"), "method"),
        (lambda: run_scenario(BASE_TOML, overrides={"planner.horizon": 1e6},
                              out_dir=tmp_path / "a"), "planner.horizon"),
        (lambda: run_sumocfg(cfg, overrides={"x.y": 1}, out_dir=tmp_path / "a"), "x.y"),
        (lambda: run_sumocfg(cfg, seed=-2, out_dir=tmp_path / "a"), "seed"),
        (lambda: run_sumocfg(cfg, duration=-1, out_dir=tmp_path / "a"), "duration"),
        (lambda: run_sumocfg(cfg, sumo_args=["--summary-output", "/x.xml"],
                             out_dir=tmp_path / "a"), "--summary-output"),
        (lambda: run_sumocfg(cfg, planner={"starts": 10**6}, out_dir=tmp_path / "a"),
         "planner.starts"),
        (lambda: run_sumocfg(cfg, radius=1e12, out_dir=tmp_path / "a"), "radius"),
    ]:
        with pytest.raises(ValueError) as exc:
            call()
        _one_line(str(exc.value), needle)
    assert not (tmp_path / "a").exists()


def test_output_root_and_names(tmp_path: Path, monkeypatch) -> None:
    from lexsumo.run.paths import safe_name

    for name in ("../../x", "/abs", "..", "a/../../b", ".hidden", ""):
        s = safe_name(name)
        assert "/" not in s and not s.startswith(".") and s, (name, s)
        assert (tmp_path / s).resolve().parent == tmp_path.resolve()


# ------------------------------------------------------------------ needs SUMO (2)
@pytest.mark.sumo
def test_sumo_refuses_an_option_in_one_line(tmp_path: Path, capsys) -> None:
    p = tmp_path / "s.toml"
    text = BASE_TOML.read_text().replace('"../networks/straight/straight.net.xml"',
                                         json.dumps(str(STRAIGHT)))
    p.write_text(text.replace("seed = 0\n", 'seed = 0\nsumo_args = ["--no-such-option"]\n', 1))
    code = main(["run", str(p), "--out", str(tmp_path / "o"), "--quiet"])
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    _one_line(err, "SUMO failed to start", "no-such-option")

