"""Batches of runs: spec (validated before any run starts), runner, backends (local, Ray)."""
