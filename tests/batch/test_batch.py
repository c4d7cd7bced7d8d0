"""Batch runs in a local process pool: completion, failures, kill + resume, bad input."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from _batch_helpers import (
    RUNNER,
    SCENARIOS,
    TESTS,
    eight_run_spec,
    expected_ids,
    local_batch,
    snapshot,
    sumo_spec,
    write_spec,
)

from lexsumo.batch.runner import run_batch
from lexsumo.batch.spec import load_spec
from lexsumo.cli.main import main

EXPECTED_IDS = sorted(f"post_overtake__{m}__s{s}" for m in ("time-scale", "sumo")
                      for s in range(4))


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(TESTS), env.get("PYTHONPATH", "")])
    return env


def test_a_run_raising_in_a_worker_is_recorded_and_the_others_complete(tmp_path):
    spec = write_spec(tmp_path / "s.toml", ["post_overtake"], ["sumo"], [0, 1, 2], 1.0)
    res = run_batch(spec, tmp_path / "out", workers=2, runner="_batch_helpers:failing_run",
                    progress=False)
    assert (res.ok, res.failed) == (2, 1)
    meta = json.loads((tmp_path / "out/runs/post_overtake__sumo__s1/run.json").read_text())
    assert meta["status"] == "failed"
    assert meta["error"].startswith("RuntimeError: injected failure for seed 1 (worker pid ")
    assert int(meta["error"].split("pid ")[1].rstrip(")")) != os.getpid()
    assert "failing_run" in meta["traceback"] and "Traceback" in meta["traceback"]
    for s in (0, 2):
        d = tmp_path / f"out/runs/post_overtake__sumo__s{s}"
        assert json.loads((d / "run.json").read_text())["status"] == "ok"
        assert len(pd.read_parquet(d / "steps.parquet")) > 0
    assert "1 failed" in res.summary() and "injected failure" in res.summary()
    # resume keeps the failure; --retry-failed redoes it (and it fails again)
    again = run_batch(spec, tmp_path / "out", resume=True, runner="_batch_helpers:failing_run",
                      progress=False)
    assert (again.skipped, again.ok, again.failed) == (3, 0, 0)
    retry = run_batch(spec, tmp_path / "out", resume=True, retry_failed=True, workers=1,
                      runner="_batch_helpers:failing_run", progress=False)
    assert (retry.skipped, retry.failed) == (2, 1)


def _complete(runs: Path) -> list[str]:
    return sorted(p.name for p in runs.iterdir()
                  if not p.name.startswith(".") and (p / "run.json").is_file())


def test_killed_batch_resumes_with_every_run_once_and_finished_runs_untouched(tmp_path,
                                                                            capsys):
    spec = sumo_spec(tmp_path / "spec.toml", duration=2.0)
    ids = expected_ids(spec)
    out = tmp_path / "out"
    cmd = [str(Path(sys.executable).parent / "lexsumo"), "batch", str(spec), "--out", str(out),
           "--workers", "2", "--runner", RUNNER, "--allow-runner", "--no-progress"]
    proc = subprocess.Popen(cmd, env=_env(), start_new_session=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 240
    try:
        while time.monotonic() < deadline and proc.poll() is None:
            if (out / "runs").is_dir() and len(_complete(out / "runs")) >= 2:
                break
            time.sleep(0.02)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the batch and its workers, mid-way
        proc.wait()
    time.sleep(0.2)
    done = _complete(out / "runs")
    assert 2 <= len(done) < len(ids), f"kill did not land part-way: {done}"
    before = {rid: snapshot(out / "runs" / rid) for rid in done}
    manifest = json.loads((out / "batch.json").read_text())  # updated as runs finished
    assert manifest["counts"].get("ok", 0) >= 1 and manifest["counts"]["pending"] >= 1
    assert json.loads((out / ".lock").read_text())["pid"] == proc.pid  # left by the kill
    # report before --resume: the finished runs, and the missing ones named
    assert main(["report", str(out), "-o", str(tmp_path / "r" / "report.html")]) == 0
    err = capsys.readouterr().err
    missing = sorted(set(ids) - set(done))
    assert f"{len(ids)} planned, {len(missing)} missing: {', '.join(missing)}" in err, err
    # an incomplete final directory (no run.json) must be redone, not skipped
    todo = sorted(set(ids) - set(done))
    (out / "runs" / todo[0]).mkdir(exist_ok=True)
    (out / "runs" / todo[0] / "steps.parquet").write_bytes(b"partial")

    r = subprocess.run(cmd + ["--resume"], env=_env(), capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert f"{len(done)} skipped" in r.stdout
    assert sorted(os.listdir(out / "runs")) == ids  # every run once, no tmp dirs
    for rid in ids:
        assert json.loads((out / "runs" / rid / "run.json").read_text())["status"] == "ok"
    for rid, snap in before.items():
        assert snapshot(out / "runs" / rid) == snap, f"{rid} was touched by the resume"
    assert pd.read_parquet(out / "runs" / todo[0] / "steps.parquet").shape[0] > 0
    assert json.loads((out / "batch.json").read_text())["counts"] == {"ok": len(ids)}
    assert not (out / ".lock").exists()  # the dead batch's lock was taken over, released


SC = SCENARIOS / "post_overtake.toml"


@pytest.mark.parametrize("text, expect", [
    (None, "batch spec file not found"),
    ("scenarios = [", "malformed TOML"),
    (f'scenarios = ["{SC}"]\nmethods = ["sumo"]\nseeds = [0]\nfoo = 1',
     "unknown key 'foo' (valid: name, scenarios"),
    (f'scenarios = ["{SC}"]\nmethods = []\nseeds = [0]',
     "key 'methods' must be a non-empty list of strings"),
    (f'scenarios = ["{SC}"]\nmethods = ["sumo"]\nseeds = [0, 1.5]',
     "key 'seeds[1]' must be an integer in [0, 2147483647], got 1.5"),
    (f'scenarios = ["{SC}"]\nmethods = ["sumo"]\nseeds = "0"',
     "key 'seeds' must be a non-empty list of integers"),
    (f'scenarios = ["{SC}"]\nmethods = ["sumo", "fast"]\nseeds = [0]',
     "key 'methods[1]': unknown method 'fast' (valid: central-path"),
    ('scenarios = ["nope.toml"]\nmethods = ["sumo"]\nseeds = [0]',
     "key 'scenarios[0]': scenario file not found"),
    (f'scenarios = ["{SC}"]\nmethods = ["sumo"]\nseeds = [0]\n[grid]\n"ego.foo" = [1, 2]',
     "unknown key 'ego.foo'"),
    (f'scenarios = ["{SC}"]\nmethods = ["sumo"]\nseeds = [0]\nduration = -1',
     "key 'duration' must be a positive number"),
    ('methods = ["sumo"]\nseeds = [0]', "missing key 'scenarios'"),
])
def test_bad_spec_is_one_line_error_exit_2(tmp_path, capsys, text, expect):
    spec = tmp_path / "bad.toml"
    if text is not None:
        spec.write_text(text)
    assert main(["batch", str(spec), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and expect in err and str(spec) in err, err
    assert not (tmp_path / "o").exists()


def test_spec_expansion_grid_and_stable_ids(tmp_path):
    spec = write_spec(tmp_path / "g.toml", ["post_overtake"], ["sumo", "dws"], [3], 2.0,
                      '[overrides]\nplanner.starts = 2\n[grid]\n"scenario.step_length" = '
                      '[0.1, 0.2]\n')
    s = load_spec(spec)
    assert len(s.runs) == 4
    ids = [t.run_id for t in s.runs]
    assert len(set(ids)) == 4 and all(i.startswith("post_overtake__") for i in ids)
    assert ids == [t.run_id for t in load_spec(spec).runs]  # stable
    t = s.runs[0]
    assert t.overrides == {"planner.starts": 2, "scenario.duration": 2.0,
                           "scenario.step_length": 0.1}
    assert t.params == {"scenario.step_length": 0.1}
    assert t.variant == "scenario.step_length=0.1" and t.run_id.split("__")[-1][0] == "g"
    assert load_spec(SCENARIOS / "batch_traffic.toml").runs.__len__() == 6 * 4 * 20
    assert len(load_spec(SCENARIOS / "batch_smoke.toml").runs) == 8


# The local 8-run batch runs last in this file, so that tests/test_ray_batch.py compares it
# with the Ray batch right after (the code base must not change between the two).
def test_eight_runs_with_two_local_workers_complete():
    out, res = local_batch()
    assert (res.total, res.ok, res.failed, res.skipped) == (8, 8, 0, 0), res.summary()
    assert sorted(p.name for p in (out / "runs").iterdir()) == EXPECTED_IDS
    pids = set()
    for rid in EXPECTED_IDS:
        d = out / "runs" / rid
        assert {"steps.parquet", "run.json"} <= {p.name for p in d.iterdir()}
        meta = json.loads((d / "run.json").read_text())
        assert meta["status"] == "ok" and meta["batch"]["run_id"] == rid
        assert meta["method"] == rid.split("__")[1] and meta["seed"] == int(rid[-1])
        assert meta["batch"]["overrides"] == {"planner.starts": 2, "scenario.duration": 1.0}
        steps = pd.read_parquet(d / "steps.parquet")
        assert len(steps) > 0 and {"time", "x", "y", "rank", "plan_ms"} <= set(steps.columns)
        pids.add(meta["batch"]["pid"])
    assert len(pids) == 8  # a fresh worker process for every run, none in the driver
    assert os.getpid() not in pids
    manifest = json.loads((out / "batch.json").read_text())
    assert manifest["counts"] == {"ok": 8} and len(manifest["runs"]) == 8
    assert manifest["backend"] == "local" and manifest["workers"] == 2


def test_existing_batch_without_resume_is_refused_and_kept(tmp_path, capsys):
    out, _ = local_batch()
    before = snapshot(out / "runs" / EXPECTED_IDS[0])
    spec = eight_run_spec(tmp_path / "spec.toml")
    assert main(["batch", str(spec), "--out", str(out), "--runner", RUNNER, "--allow-runner"]) == 2
    err = capsys.readouterr().err.strip()
    assert "already holds a batch" in err and "--resume" in err and "\n" not in err
    assert snapshot(out / "runs" / EXPECTED_IDS[0]) == before


def test_second_concurrent_batch_on_the_same_out_is_refused(tmp_path, capsys):
    import socket

    spec = sumo_spec(tmp_path / "spec.toml", duration=1.0)
    out = tmp_path / "out"
    out.mkdir()
    holder = subprocess.Popen(["sleep", "60"])
    try:
        (out / ".lock").write_text(json.dumps({"pid": holder.pid,
                                               "host": socket.gethostname()}))
        assert main(["batch", str(spec), "--out", str(out), "--no-progress"]) == 2
        err = capsys.readouterr().err.strip()
        assert "another batch is running" in err and str(holder.pid) in err, err
        assert "\n" not in err and not (out / "runs").exists()
    finally:
        holder.kill()
        holder.wait()


def test_tmp_leftovers_are_named_in_the_refusal(tmp_path, capsys):
    spec = sumo_spec(tmp_path / "spec.toml", duration=1.0)
    out = tmp_path / "out"
    (out / "runs" / ".tmp-x-1-abc").mkdir(parents=True)
    assert main(["batch", str(spec), "--out", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert ".tmp-* leftovers" in err and "--resume" in err, err
