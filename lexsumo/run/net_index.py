"""A SUMO network read as plain XML: lanes, their vClass permissions, edge connections.

Just what scenario validation needs (``lexsumo.run.scenario``): that route edges exist and
connect, that a depart lane admits a vClass and that named lanes exist. Plain or
gzipped ``.net.xml``; parsed once per file version. This module must not import
libsumo, traci or sumolib.
"""

from __future__ import annotations

import gzip
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import lru_cache


@dataclass(frozen=True)
class NetIndex:
    """What validation needs from a .net.xml: lanes, their permissions, connections."""

    lanes: dict[str, tuple[float, tuple[str, ...] | None, tuple[str, ...]]]  # len, allow, disallow
    edges: dict[str, tuple[str, ...]]  # normal edge id -> its lane ids by index
    succ: dict[str, frozenset[str]]  # edge -> edges reachable over one connection


@lru_cache(maxsize=16)
def net_index(path: str, mtime: float) -> NetIndex:
    """Parse a SUMO network (plain or gzipped XML) once per file version."""
    del mtime  # part of the cache key only
    opener = gzip.open if path.endswith(".gz") else open
    lanes: dict[str, tuple[float, tuple[str, ...] | None, tuple[str, ...]]] = {}
    edges: dict[str, list[str]] = {}
    succ: dict[str, set[str]] = {}
    with opener(path, "rb") as fh:
        current_edge: str | None = None
        for event, elem in ET.iterparse(fh, events=("start", "end")):
            tag = elem.tag
            if event == "start":
                if tag == "edge":
                    fn = elem.get("function", "normal")
                    current_edge = elem.get("id") if fn == "normal" else None
                    if current_edge is not None:
                        edges[current_edge] = []
                elif tag == "lane":
                    allow = elem.get("allow")
                    lanes[elem.get("id", "")] = (
                        float(elem.get("length", "0")),
                        tuple(allow.split()) if allow is not None else None,
                        tuple(elem.get("disallow", "").split()),
                    )
                    if current_edge is not None:
                        edges[current_edge].append(elem.get("id", ""))
                elif tag == "connection":
                    succ.setdefault(elem.get("from", ""), set()).add(elem.get("to", ""))
            else:
                if tag == "edge":
                    current_edge = None
                if tag in ("edge", "connection", "junction", "tlLogic"):
                    elem.clear()
    if not edges:
        raise ValueError("no edges")
    return NetIndex(
        lanes=lanes,
        edges={k: tuple(v) for k, v in edges.items()},
        succ={k: frozenset(v) for k, v in succ.items()},
    )


def allows(entry: tuple[float, tuple[str, ...] | None, tuple[str, ...]], vclass: str) -> bool:
    """Whether a lane entry of ``NetIndex.lanes`` admits ``vclass`` (SUMO allow/disallow)."""
    _, allow, disallow = entry
    if allow is not None and "all" not in allow:
        return vclass in allow
    return vclass not in disallow and "all" not in disallow
