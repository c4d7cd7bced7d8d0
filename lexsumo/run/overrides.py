"""Dotted-key overrides of a scenario (``--set``, a batch's ``overrides`` and ``grid``)."""

from __future__ import annotations

import copy
from typing import Any

from lexsumo.run.scenario import Scenario, scenario_from_dict


def _parse_key(key: str) -> list[str | int]:
    parts: list[str | int] = []
    for part in key.split("."):
        if not part:
            raise ValueError(f"override key {key!r}: empty component")
        parts.append(int(part) if part.isdigit() else part)
    return parts


def apply_overrides(scenario: Scenario, overrides: dict[str, Any]) -> Scenario:
    """A new Scenario with dotted keys replaced, validated like the file itself.

    Keys are dotted paths into the TOML, e.g. ``{"planner.starts": 4,
    "scenario.duration": 5, "jaywalker.0.speed": 2.0}`` (an integer component
    indexes an array of tables). Intermediate tables are created where missing.
    Relative paths are resolved against the scenario file's folder.
    """
    raw = copy.deepcopy(scenario.raw)
    file = scenario.path
    for key, value in overrides.items():
        parts = _parse_key(key)
        node: Any = raw
        for depth, part in enumerate(parts[:-1]):
            where = ".".join(str(p) for p in parts[: depth + 1])
            if isinstance(part, int):
                if not isinstance(node, list) or part >= len(node):
                    raise ValueError(f"{file}: override key '{key}': no element '{where}'")
                node = node[part]
            else:
                if not isinstance(node, dict):
                    parent = ".".join(str(p) for p in parts[:depth])
                    raise ValueError(f"{file}: override key '{key}': '{parent}' is not a table")
                node = node.setdefault(part, {})
        last = parts[-1]
        if isinstance(last, int):
            if not isinstance(node, list) or last >= len(node):
                raise ValueError(f"{file}: override key '{key}': no element '{key}'")
            node[last] = copy.deepcopy(value)
        elif isinstance(node, dict):
            node[last] = copy.deepcopy(value)
        else:
            parent = ".".join(str(p) for p in parts[:-1])
            raise ValueError(f"{file}: override key '{key}': '{parent}' is not a table")
    return scenario_from_dict(raw, file)
