"""The same plan in every kind of process: a plan does not depend on XLA's thread pool or
on how many threads solve the starts (``lexsumo._config``)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np

from lexsumo.bench.planner_speed import sixteen_agent_scene
from lexsumo.driving.cases import case_planner_config
from lexsumo.driving.planner import Planner
from lexsumo.driving.planner_config import SINGLE_THREAD_ENV

# lex-polish is the method whose plan moved with the pool (its pseudo-inverses and
# eigen-decompositions amplify the last bits); 8 starts on 2 threads here
PLAN = """
import json, sys
from lexsumo.bench.planner_speed import sixteen_agent_scene
from lexsumo.driving.cases import case_planner_config
from lexsumo.driving.planner import Planner
p = Planner(case_planner_config("lex-polish", starts=8, threads=int(sys.argv[1])))
r = p.plan(sixteen_agent_scene())
print(json.dumps([float(v) for v in r.u.ravel()]))
"""


def _plan_in(env: dict[str, str], threads: int) -> np.ndarray:
    out = subprocess.run([sys.executable, "-c", PLAN, str(threads)], env=env,
                         capture_output=True, text=True, check=True, timeout=600)
    return np.asarray(json.loads(out.stdout.strip().splitlines()[-1]))


def test_a_plan_is_the_same_in_a_batch_worker_and_in_a_run():
    # here: the test's own environment, to which importing lexsumo added the flag
    here = Planner(case_planner_config("lex-polish", starts=8, threads=2))
    u = np.asarray(here.plan(sixteen_agent_scene()).u).ravel()
    # a batch worker's environment: single-threaded BLAS / XLA, one planner thread
    worker = _plan_in({**os.environ, **SINGLE_THREAD_ENV}, threads=1)
    assert np.array_equal(u, worker), np.abs(u - worker).max()
