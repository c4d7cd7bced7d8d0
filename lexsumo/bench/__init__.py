"""Benchmarks: ``lexsumo bench solvers|planner|sim|batch`` (commands, not timed tests)."""
