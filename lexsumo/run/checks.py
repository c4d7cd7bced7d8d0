"""Typed reads from parsed TOML tables with one-line errors naming the file and dotted key.

Generic helpers for validating a TOML document (used by ``lexsumo.run.scenario``)::

    scenarios/x.toml: key 'scenario.duration' must be a positive number, got -3
    scenarios/x.toml: unknown key 'ego.foo' (valid: depart, depart_lane, ...)
    scenarios/x.toml: missing key 'ego.route'

Every error is a ``ValueError``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any


class Checker:
    """Typed reads from one TOML table with errors naming the file and dotted key."""

    def __init__(self, file: str | Path, prefix: str, table: Any, valid: tuple[str, ...] | None):
        self.file = str(file)
        self.prefix = prefix
        if not isinstance(table, dict):
            raise self.error_for(prefix, "must be a table", table)
        self.table = table
        if valid is not None:
            for key in table:
                if key not in valid:
                    raise ValueError(
                        f"{self.file}: unknown key '{self.key(key)}' (valid: {', '.join(valid)})"
                    )

    def key(self, name: str) -> str:
        return f"{self.prefix}.{name}" if self.prefix else name

    def error_for(self, key: str, expected: str, got: Any) -> ValueError:
        return ValueError(f"{self.file}: key '{key}' {expected}, got {show(got)}")

    def error(self, name: str, expected: str, got: Any) -> ValueError:
        return self.error_for(self.key(name), expected, got)

    def has(self, name: str) -> bool:
        return name in self.table

    def required(self, name: str) -> Any:
        if name not in self.table:
            raise ValueError(f"{self.file}: missing key '{self.key(name)}'")
        return self.table[name]

    def string(self, name: str, default: str | None = None, *, nonempty: bool = True) -> str:
        value = self.table.get(name, default) if default is not None else self.required(name)
        if not isinstance(value, str) or (nonempty and not value.strip()):
            expected = "must be a non-empty string" if nonempty else "must be a string"
            raise self.error(name, expected, value)
        return value

    def number(
        self,
        name: str,
        default: float | None = None,
        *,
        minimum: float | None = None,
        positive: bool = False,
        maximum: float | None = None,
    ) -> float:
        value = self.table.get(name, default) if default is not None else self.required(name)
        ok = isinstance(value, int | float) and not isinstance(value, bool)
        ok = ok and math.isfinite(value)
        if positive:
            ok = ok and value > 0
            expected = "must be a positive number"
        elif minimum is not None:
            ok = ok and value >= minimum
            expected = f"must be a number >= {minimum:g}"
        else:
            expected = "must be a number"
        if ok and maximum is not None and value > maximum:
            ok, expected = False, f"{expected} <= {maximum:g}"
        if not ok:
            raise self.error(name, expected, value)
        return float(value)

    def integer(self, name: str, default: int | None = None, *, minimum: int = 0,
                maximum: int | None = None) -> int:
        value = self.table.get(name, default) if default is not None else self.required(name)
        bad = not isinstance(value, int) or isinstance(value, bool) or value < minimum
        if bad or (maximum is not None and value > maximum):
            rng = f"in [{minimum}, {maximum}]" if maximum is not None else f">= {minimum}"
            raise self.error(name, f"must be an integer {rng}", value)
        return int(value)

    def boolean(self, name: str, default: bool) -> bool:
        value = self.table.get(name, default)
        if not isinstance(value, bool):
            raise self.error(name, "must be true or false", value)
        return value

    def strings(self, name: str) -> list[str]:
        value = self.table.get(name, [])
        if not isinstance(value, list) or not all(isinstance(v, str) and v for v in value):
            raise self.error(name, "must be a list of non-empty strings", value)
        return list(value)


def show(value: Any) -> str:
    """A short TOML-ish rendering of a bad value for an error message."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return repr(value)
    if isinstance(value, dict):
        return "a table"
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def resolve_file(base: Path, file: Path, key: str, value: str, suffixes: tuple[str, ...]) -> Path:
    """``value`` as an absolute path (relative to ``base``) to an existing file ending in
    one of ``suffixes``; else a ``ValueError`` naming ``file`` and ``key``."""
    path = Path(value)
    if not path.is_absolute():
        path = base / path
    path = path.resolve()
    if not path.is_file():
        raise ValueError(f"{file}: key '{key}' names a file that does not exist: {value!r}")
    if suffixes and not path.name.endswith(suffixes):
        raise ValueError(
            f"{file}: key '{key}' must name a {' or '.join(suffixes)} file, got {value!r}"
        )
    return path
