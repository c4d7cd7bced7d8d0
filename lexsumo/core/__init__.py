"""Generic rulebook core: rules, rulebooks, candidate functions and solvers.

Knows nothing of driving or SUMO and imports nothing else of lexsumo (but the
float64 JAX configuration). ``import lexsumo as lx`` re-exports its public names.
"""
