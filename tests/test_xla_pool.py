"""JAX's CPU client in a single-thread process (``$LEXSUMO_THREADS`` = 1, as batch and
bench workers and the observe worker run): one XLA pool thread, every CPU still usable
(``lexsumo/_config.py``)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

PROBE = """
import json, os
import lexsumo
import jax, jax.numpy as jnp
jax.jit(lambda x: jnp.sin(x) @ x)(jnp.ones((4, 4))).block_until_ready()
names = [open(f"/proc/self/task/{t}/comm").read().strip() for t in os.listdir("/proc/self/task")]
print(json.dumps({"pool": names.count("tf_XLAEigen"), "cpus": sorted(os.sched_getaffinity(0))}))
"""


def _probe(threads: str | None) -> dict:
    env = {k: v for k, v in os.environ.items() if k != "LEXSUMO_THREADS"}
    if threads is not None:
        env["LEXSUMO_THREADS"] = threads
    out = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True,
                         text=True, check=True, timeout=120).stdout
    return json.loads(out.strip().splitlines()[-1])


def test_single_thread_process_has_one_xla_pool_thread_and_every_cpu() -> None:
    cpus = sorted(os.sched_getaffinity(0))
    one = _probe("1")
    assert one["pool"] == 1
    assert one["cpus"] == cpus  # the pinning during the client's start is undone
    if len(cpus) >= 2:  # without the variable XLA starts one pool thread per CPU
        assert _probe(None)["pool"] == len(cpus)
