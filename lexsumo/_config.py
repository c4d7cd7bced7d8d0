"""Process-wide JAX configuration: lexsumo computes in float64 on the CPU, with XLA's
Eigen kernels single-threaded.

Imported first by ``lexsumo/__init__.py`` so that every array lexsumo creates is
float64 (λ up to 1e8 with N = 8 levels needs it; see ``rulebook.candidate``).

Eigen single-threaded (``--xla_cpu_multi_thread_eigen=false`` added to ``XLA_FLAGS``
unless the flag is already there): with XLA's intra-op thread pool, a reduction's
summation order depends on the pool, so the same plan differed in the last bits between
a ``lexsumo run`` and a batch worker (which always ran single-threaded) and, through the
closed loop, whole runs differed (the wheel's A10KW at 1 s, ego 0, 40 s with lex-polish:
0.60x against 1.13x SUMO's distance). Off, a plan depends only on its inputs. Cost
(2026-12-17, side by side): ``bench quality`` CPU per plan 21.3 / 122.4 ms (time-scale /
lex-polish) with the pool, 18.5 / 119.9 without; in the closed loop the pool's second
core sped the plans up: infeasible jaywalker, time-scale, 3 alternating rounds, 23.6-27.3x
real time with it, 21.6-25.0x without (plan 11.1-13.3 against 12.8-14.9 ms); the ``sumo``
method the same within noise. The starts still run on ``planner.threads`` threads. It
must be set before JAX's CPU backend starts, so a process that computed with JAX before
importing lexsumo keeps the pool.

One-thread pool in single-thread processes (``$LEXSUMO_THREADS`` = 1: batch and bench
workers, the observe worker). XLA's CPU client runs every computation on its own thread
pool, one thread per CPU the process may use, and spreads the thunks of one computation
over those threads; the Eigen flag above does not change that (nor did the
``intra_op_parallelism_threads=1`` those workers used to pass: XLA ignores it). For the
planner's small kernels this costs more than it gains: a plan of 8 starts on one Python
thread took 24.8 ms wall and 45.6 ms CPU with the two threads, 26.5 ms and 26.8 ms with
one (16 agents; the same decision). A worker beside another worker, or beside SUMO,
took the other's core. Here the CPU client is created while the process is pinned to
one CPU, so its pool has one thread, and then every thread gets all CPUs back.
"""

import contextlib
import os

os.environ.setdefault("JAX_PLATFORMS", "cpu")
EIGEN_FLAG = "--xla_cpu_multi_thread_eigen=false"
if "xla_cpu_multi_thread_eigen" not in os.environ.get("XLA_FLAGS", ""):
    os.environ["XLA_FLAGS"] = f"{os.environ.get('XLA_FLAGS', '')} {EIGEN_FLAG}".strip()

import jax  # noqa: E402

jax.config.update("jax_enable_x64", True)

# Whole solves are jitted once per (rulebook, method, shapes); a persistent cache
# makes the second `lexsumo run` (and every batch worker) skip that compile.
if not os.environ.get("LEXSUMO_NO_JAX_CACHE"):
    _cache = os.environ.get(
        "LEXSUMO_JAX_CACHE", os.path.join(os.path.expanduser("~"), ".cache", "lexsumo", "jax")
    )
    jax.config.update("jax_compilation_cache_dir", _cache)
    jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.2)


def _one_thread_pool() -> None:
    """Start JAX's CPU client with a one-thread pool (see the module doc)."""
    try:
        allowed = os.sched_getaffinity(0)
    except (AttributeError, OSError):  # pragma: no cover - not Linux
        return
    if len(allowed) <= 1:
        return
    os.sched_setaffinity(0, {min(allowed)})
    try:
        jax.devices("cpu")
    finally:
        for tid in os.listdir("/proc/self/task"):
            with contextlib.suppress(OSError):  # a thread that ended meanwhile
                os.sched_setaffinity(int(tid), allowed)


if os.environ.get("LEXSUMO_THREADS", "").strip() == "1":
    _one_thread_pool()
