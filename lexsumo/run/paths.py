"""Output paths: checked run directories, sanitised names, SUMO options writing files.

``check_out_dir`` refuses an ``--out`` that is an existing file or not writable;
``safe_name`` turns a scenario name into one path component (``"../../x"`` -> ``"x"``);
``resolve_sumo_outputs`` makes relative SUMO output paths (``--tripinfo-output trip.xml``)
point into the run directory and refuses output options naming a path outside it
(``--save-configuration /elsewhere``, any ``*-output``, ``--log``, ``--error-log``,
``--save-*``). Every error is a one-line ``ValueError``; nothing is written before.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

__all__ = ["check_out_dir", "safe_name", "resolve_sumo_outputs", "is_output_option",
           "option_value"]

#: the run directory stands for this while a scenario is checked (before --out is known)
PLACEHOLDER_DIR = "/nonexistent-run-dir"
_UNSAFE = re.compile(r"[^A-Za-z0-9_.=+-]+")
_OUTPUT_EXACT = {"log", "l", "error-log", "message-log", "output-prefix", "log-file",
                 "netstate-dump", "ndump", "netstate", "summary", "tripinfo", "vehroutes"}


def safe_name(name: str, default: str = "run") -> str:
    """``name`` as one safe path component: no separators, no leading dots, <= 100 chars."""
    last = str(name).replace("\\", "/").split("/")
    parts = [p for p in last if p not in ("", ".", "..")]
    text = _UNSAFE.sub("-", "-".join(parts)).lstrip(".-")[:100]
    return text or default


def check_out_dir(path: str | os.PathLike, what: str = "--out") -> Path:
    """``path`` if it can be a (new or existing) output directory, else a ValueError."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise ValueError(f"{what} {p}: exists and is not a directory")
    probe = p
    while not probe.exists():
        if probe.parent == probe:
            break
        probe = probe.parent
    if probe.exists() and not probe.is_dir():
        raise ValueError(f"{what} {p}: {probe} is a file, not a directory")
    if probe.exists() and not os.access(probe, os.W_OK | os.X_OK):
        raise ValueError(f"{what} {p}: {probe} is not writable")
    return p


def is_output_option(name: str) -> bool:
    """True for SUMO options that write a file (``*-output``, ``log``, ``save-*``, a
    device's ``device.NAME.file`` such as the SSM device's ...)."""
    n = name.lstrip("-")
    base = n.split(".")[0]
    if base == "device" and n.endswith((".file", "-output", ".output")):
        return True
    return (base.endswith("-output") or base in _OUTPUT_EXACT or base.startswith("save-")
            or base == "output") and not n.endswith(
        (".write-unfinished", ".write-undeparted", ".geo", ".utm", ".signals", ".distance",
         ".acceleration", ".params", ".attributes", ".precision", ".aggregated",
         ".skip-empty", ".max-leader-distance", ".speed-relative", ".filter-shapes",
         ".filter-edges.input-file", ".split", ".period", ".begin", ".end", ".write-attributes",
         ".relative", ".sorted", ".commented", ".template", ".use-ids"))


def _split(args: list[str]) -> list[tuple[str, str | None]]:
    """``[(option, value-or-None)]`` of a SUMO argument list (``--opt=v`` split)."""
    out: list[tuple[str, str | None]] = []
    i = 0
    while i < len(args):
        a = args[i]
        if a.startswith("-") and "=" in a:
            k, v = a.split("=", 1)
            out.append((k, v))
            i += 1
        elif a.startswith("-") and i + 1 < len(args) and not _is_option(args[i + 1]):
            out.append((a, args[i + 1]))
            i += 2
        else:
            out.append((a, None))
            i += 1
    return out


def _is_option(text: str) -> bool:
    return text.startswith("-") and not re.fullmatch(r"-\d+(\.\d*)?([eE][-+]?\d+)?", text)


def option_value(args: list[str], *names: str) -> str | None:
    """The last value given for any of ``names`` (``--seed``) in ``args``, or None."""
    found = None
    for k, v in _split(args):
        if k in names:
            found = v
    return found


def resolve_sumo_outputs(args: list[str], out_dir: str | os.PathLike,
                         where: str = "sumo_args") -> list[str]:
    """``args`` with relative output paths inside ``out_dir``; outside ones refused."""
    root = Path(out_dir).resolve()
    res: list[str] = []
    for k, v in _split(list(args)):
        if not is_output_option(k) or v is None or v.lower() in ("true", "false"):
            res += [k] if v is None else [k, v]
            continue
        paths = []
        for part in v.split(","):
            p = Path(part) if Path(part).is_absolute() else root / part
            p = p.resolve()
            if p != root and root not in p.parents:
                named = "" if str(root) == PLACEHOLDER_DIR else f" {root}"
                raise ValueError(f"{where}: {k} {part!r} writes outside the run directory"
                                 f"{named}; give a path inside it (or a relative one)")
            paths.append(str(p))
        res += [k, ",".join(paths)]
    return res
