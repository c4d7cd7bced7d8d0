"""One closed-loop run: scenario schema (validated at load), run spec, loop, records."""
