"""A batch spec is validated at load: bad planner settings in its overrides or grid fail
before any run starts, as one line naming the spec file and the key."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from lexsumo.batch.spec import BatchTask, load_spec
from lexsumo.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "scenarios" / "post_overtake.toml"


def _spec(tmp_path: Path, extra: str, methods: tuple[str, ...] = ("time-scale",)) -> Path:
    path = tmp_path / "spec.toml"
    path.write_text(f'scenarios = ["{SCENARIO}"]\nmethods = {json.dumps(list(methods))}\n'
                    f"seeds = [0]\nduration = 1.0\n{extra}")
    return path


@pytest.mark.parametrize("extra, key", [
    ('[overrides]\n"planner.bogus" = 1\n', "planner.bogus: unknown key"),
    ("[overrides.planner]\nlambda_0 = 2.0\n", "planner.lambda_0: unknown key"),
    ('[grid]\n"planner.starts" = [0]\n', "planner.starts: expected an integer >= 1"),
])
def test_bad_planner_settings_fail_at_load_naming_spec_and_key(tmp_path, extra, key):
    spec = _spec(tmp_path, extra)
    with pytest.raises(ValueError) as info:
        load_spec(spec)
    msg = str(info.value)
    assert "\n" not in msg and msg.startswith(f"{spec}: ") and key in msg, msg


def test_a_method_that_cannot_take_the_planner_settings_fails_at_load(tmp_path):
    spec = _spec(tmp_path, '[overrides]\n"planner.rho" = 5.0\n', ("time-scale", "preemptive"))
    with pytest.raises(ValueError, match=r"planner\.rho: not used by method 'preemptive'"):
        load_spec(spec)


def test_cli_batch_exits_2_before_any_run_starts(tmp_path, capsys):
    spec = _spec(tmp_path, '[grid]\n"planner.starts" = [0]\n')
    out = tmp_path / "out"
    assert main(["batch", str(spec), "--out", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and str(spec) in err and "planner.starts" in err, err
    assert not out.exists()


def test_tasks_are_batch_tasks_with_the_default_runner(tmp_path):
    spec = load_spec(_spec(tmp_path, '[grid]\n"planner.lambda0" = [1.0, 2.0]\n'))
    assert len(spec.runs) == 2 and all(isinstance(t, BatchTask) for t in spec.runs)
    assert {t.runner for t in spec.runs} == {"lexsumo.run.api:run_scenario"}
    assert sorted(t.overrides["planner.lambda0"] for t in spec.runs) == [1.0, 2.0]
