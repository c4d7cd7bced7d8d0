"""The same 8-run batch on a real two-node Ray cluster on loopback gives identical results.

The cluster (``lexsumo.batch.cluster.LocalCluster``) is one ``ray start --block`` process
per node on 127.0.0.2, stopped by terminating those processes (and their process groups),
not ``ray stop``, which would end every Ray instance of the machine's user.
"""

from __future__ import annotations

import json
import os
import secrets
import socket
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
from _batch_helpers import RUNNER, TESTS, eight_run_spec, local_batch, run_result

pytestmark = pytest.mark.ray

VENV_BIN = Path(sys.executable).parent
# Ray >= 2.5x starts clusters with token authentication: one token for the test cluster,
# its workers and the driver (all through the environment)
TOKEN = secrets.token_hex(32)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(TESTS), env.get("PYTHONPATH", "")])
    env["RAY_USAGE_STATS_ENABLED"] = "0"
    env["RAY_AUTH_TOKEN"] = TOKEN
    return env


@pytest.fixture(scope="module")
def ray_cluster():
    """Two Ray nodes (1 CPU each) on loopback, as `lexsumo batch --local-nodes 2` starts."""
    from lexsumo.batch.cluster import LocalCluster

    os.environ["RAY_AUTH_TOKEN"] = TOKEN  # the cluster's nodes inherit it
    with LocalCluster(nodes=2, cpus_per_node=1) as address:
        yield address


def test_ray_batch_gives_the_local_results(ray_cluster, tmp_path):
    local_out, local_res = local_batch()
    assert local_res.ok == 8
    spec = eight_run_spec(tmp_path / "spec.toml")
    out = tmp_path / "ray"
    r = subprocess.run([sys.executable, "-m", "lexsumo.cli.main", "batch", str(spec), "--out",
                        str(out), "--backend", "ray", "--address", ray_cluster,
                        "--runner", RUNNER, "--allow-runner", "--no-progress"],
                       env=_env(), capture_output=True, text=True, timeout=400)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "8 runs: 8 ok, 0 failed" in r.stdout
    local_ids = sorted(p.name for p in (local_out / "runs").iterdir())
    assert sorted(p.name for p in (out / "runs").iterdir()) == local_ids
    driver_pids = set()
    for rid in local_ids:
        a_steps, a_meta = run_result(local_out / "runs" / rid)
        b_steps, b_meta = run_result(out / "runs" / rid)
        pd.testing.assert_frame_equal(a_steps, b_steps, check_exact=True)
        assert a_meta == b_meta
        batch = json.loads((out / "runs" / rid / "run.json").read_text())["batch"]
        assert Path(batch["python"]).parent == VENV_BIN  # Ray workers run the project's venv
        driver_pids.add(batch["pid"])
    assert len(driver_pids) >= 1
    manifest = json.loads((out / "batch.json").read_text())
    assert manifest["backend"] == "ray" and manifest["address"] == ray_cluster
    assert ray_cluster.startswith("127."), "the test cluster stays on loopback"
    assert manifest["counts"] == {"ok": 8}


def test_unreachable_ray_address_is_a_one_line_error(tmp_path):
    spec = eight_run_spec(tmp_path / "spec.toml")
    r = subprocess.run([sys.executable, "-m", "lexsumo.cli.main", "batch", str(spec), "--out",
                        str(tmp_path / "o"), "--backend", "ray", "--address",
                        f"127.0.0.1:{_free_port()}", "--runner", RUNNER, "--allow-runner",
                        "--no-progress"],
                       env=_env(), capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stderr[-2000:]
    assert "cannot connect to a Ray cluster" in r.stderr.strip().splitlines()[-1]
