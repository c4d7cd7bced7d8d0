"""Planner settings are validated where they are loaded: one-line errors naming the file
and ``planner.<key>`` as written, before anything runs; lambda0 reaches the solver."""

from __future__ import annotations

from pathlib import Path

import pytest

from lexsumo.cli.main import main
from lexsumo.driving.planner import Planner
from lexsumo.driving.planner_config import METHOD_OPTIONS, PlannerConfig
from lexsumo.run.overrides import apply_overrides
from lexsumo.run.scenario import load_scenario
from lexsumo.run.spec import spec_from_scenario

ROOT = Path(__file__).resolve().parents[2]
STRAIGHT = ROOT / "networks" / "straight" / "straight.net.xml"
BASE = f"""
[scenario]
network = "{STRAIGHT}"
duration = 2.0

[ego]
route = ["E0", "E1"]
depart_lane = 1

[planner]
starts = 2
"""


def _scenario(tmp_path: Path, planner_lines: str = "") -> Path:
    path = tmp_path / "scn.toml"
    path.write_text(BASE + planner_lines)
    return path


def _one_line_error(fn, *args) -> str:
    with pytest.raises(ValueError) as info:
        fn(*args)
    msg = str(info.value)
    assert "\n" not in msg, msg
    return msg


def test_an_unknown_planner_key_names_the_file_and_key_and_lists_the_valid_ones(tmp_path):
    path = _scenario(tmp_path, "lambda_0 = 2.0\n")
    msg = _one_line_error(load_scenario, path)
    assert msg.startswith(f"{path}: planner.lambda_0: unknown key"), msg
    assert "valid keys:" in msg and "lambda0" in msg and "starts" in msg


@pytest.mark.parametrize("line, key", [
    ("substeps = 0\n", "planner.substeps"),
    ("rho = 0.5\n", "planner.rho"),
    ("lambda0 = -1\n", "planner.lambda0"),
    ('max_iter = "many"\n', "planner.max_iter"),
    ("vehicle = { wheels = 4 }\n", "planner.vehicle"),
    ("solver_options = { bogus = 1 }\n", "planner.solver_options.bogus"),
])
def test_a_bad_planner_value_names_the_file_and_key(tmp_path, line, key):
    path = _scenario(tmp_path, line)
    msg = _one_line_error(load_scenario, path)
    assert msg.startswith(f"{path}: {key}"), msg


def test_preemptive_rejects_the_keys_it_does_not_use(tmp_path):
    msg = _one_line_error(load_scenario, _scenario(tmp_path, 'method = "preemptive"\nrho = 5\n'))
    assert "planner.rho: not used by method 'preemptive'" in msg
    # a time-scale table with rho fails when the run's method is preemptive
    scn = load_scenario(_scenario(tmp_path, "rho = 5\n"))
    msg = _one_line_error(spec_from_scenario, scn, "preemptive", 0)
    assert msg.startswith(f"{scn.path}: planner.rho: not used by method 'preemptive'"), msg
    assert spec_from_scenario(scn, "sumo", 0).planner.rho == 5


def test_overrides_are_validated_like_the_file(tmp_path):
    scn = load_scenario(_scenario(tmp_path))
    msg = _one_line_error(apply_overrides, scn, {"planner.bogus": 1})
    assert msg.startswith(f"{scn.path}: planner.bogus: unknown key"), msg
    assert apply_overrides(scn, {"planner.lambda0": 2.0}).planner.lambda0 == 2.0


def test_set_planner_bogus_exits_2_before_running(tmp_path, capsys):
    path = _scenario(tmp_path)
    out = tmp_path / "out"
    code = main(["run", str(path), "--set", "planner.bogus=1", "--out", str(out), "--quiet"])
    err = capsys.readouterr().err.strip()
    assert code == 2 and err.count("\n") == 0, err
    assert str(path) in err and "planner.bogus" in err, err
    assert not out.exists()


def test_lambda0_reaches_the_time_scale_solver(tmp_path):
    scn = apply_overrides(load_scenario(_scenario(tmp_path)), {"planner.lambda0": 3.0})
    config = spec_from_scenario(scn, "time-scale", 0).planner
    assert config.solver_kwargs()["lam0"] == 3.0
    planner = Planner(config.replace(rules=({"name": "progress"},), rulebook="custom", starts=1))
    assert planner.solver.opts["lam0"] == 3.0 and planner.solver.cfg.lam0 == 3.0
    # without it, the method's default (one table: METHOD_OPTIONS, then the core's)
    default = Planner(PlannerConfig(rules=({"name": "progress"},), starts=1))
    assert default.solver.cfg.rho == METHOD_OPTIONS["time-scale"]["rho"]
    assert default.solver.cfg.lam0 == 1.0


def test_rule_params_set_one_parameter_of_a_preset_rule() -> None:
    cfg = PlannerConfig(rulebook="traffic", rule_params={"curve_speed": {"a_lat_max": 6.0}})
    spec = next(r for r in cfg.rule_specs if r["name"] == "curve_speed")
    assert spec["a_lat_max"] == 6.0 and cfg.rule_param("curve_speed", "a_lat_max") == 6.0
    assert cfg.rulebook == "traffic" and cfg.replace(starts=2).rule_param(
        "curve_speed", "a_lat_max") == 6.0
    plain = PlannerConfig(rulebook="traffic")
    assert plain.rule_param("curve_speed", "a_lat_max") == 3.0  # the factory's default
    assert PlannerConfig().rule_param("curve_speed", "a_lat_max") is None  # paper: none
    with pytest.raises(ValueError, match="rule_params.curv_speed: no rule"):
        PlannerConfig(rulebook="traffic", rule_params={"curv_speed": {"a_lat_max": 6.0}})


def test_set_rule_param_on_a_toml_run_is_checked_before_running(tmp_path, capsys):
    path = _scenario(tmp_path)
    out = tmp_path / "out"
    code = main(["run", str(path), "--set", "planner.rule_params.progress.bogus=1",
                 "--out", str(out), "--quiet"])
    err = capsys.readouterr().err.strip()
    assert code == 2 and err.count("\n") == 0, err
    assert str(path) in err and "planner.rule_params" in err and "bogus" in err, err
    assert not out.exists()
