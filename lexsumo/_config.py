"""Process-wide JAX configuration: lexsumo computes in float64 on the CPU.

Imported first by ``lexsumo/__init__.py`` so that every array lexsumo creates is
float64 (λ up to 1e8 with N = 8 levels needs it; see ``rulebook.candidate``).
"""

import os

os.environ.setdefault("JAX_PLATFORMS", "cpu")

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
