"""Rebuild the shipped SUMO networks from their plain-XML sources.

Usage::

    python -m lexsumo.sumo.netbuild [NAME ...] [--networks DIR] [--out DIR]

Every network lives in ``networks/<name>/`` with its plain-XML sources
(``<name>.nod.xml``, ``<name>.edg.xml``, ``<name>.typ.xml``, ...) and a netconvert
configuration ``<name>.netccfg`` that names them; the build writes
``<name>.net.xml`` next to them (or into ``--out``). The netconvert used is the one
of the installed ``eclipse-sumo`` wheel, never one found through ``SUMO_HOME``.

The output is deterministic: netconvert's header comment (generation time and the
absolute paths of the configuration) is replaced by a fixed one, so re-running the
build reproduces the committed files byte for byte.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

#: Repository folder holding one sub-folder per network.
NETWORKS_DIR = Path(__file__).resolve().parents[2] / "networks"

_HEADER = re.compile(r"<!--.*?-->\s*", re.DOTALL)


def wheel_binary(name: str) -> str:
    """Path of a binary (``netconvert``, ``sumo``, ...) of the installed SUMO wheel.

    Looks in the ``sumo`` package's ``bin`` folder first, then next to the running
    Python (a virtualenv's ``bin``). Raises ``FileNotFoundError`` if neither has it.
    """
    candidates: list[str] = []
    try:
        import sumo  # the eclipse-sumo wheel

        candidates.append(os.path.join(sumo.SUMO_HOME, "bin", name))
    except ImportError:
        pass
    candidates.append(os.path.join(os.path.dirname(sys.executable), name))
    for path in candidates:
        if os.path.isfile(path) and os.access(path, os.X_OK):
            return path
    found = shutil.which(name, path=os.path.dirname(sys.executable))
    if found:
        return found
    raise FileNotFoundError(
        f"{name} of the eclipse-sumo wheel not found (pip install eclipse-sumo); looked at "
        + ", ".join(candidates)
    )


def netconvert_binary() -> str:
    """Path of the installed SUMO wheel's ``netconvert``."""
    return wheel_binary("netconvert")


def available(networks_dir: Path = NETWORKS_DIR) -> list[str]:
    """Names of the networks that have a ``<name>/<name>.netccfg``, sorted."""
    return sorted(
        p.name for p in Path(networks_dir).iterdir() if (p / f"{p.name}.netccfg").is_file()
    )


def normalise(text: str, name: str, version: str) -> str:
    """Replace netconvert's generated header comment with a fixed one.

    ``text`` is the whole ``.net.xml``; only the first comment (the one before
    ``<net``) is replaced.
    """
    head, sep, body = text.partition("<net ")
    if not sep:
        raise ValueError(f"{name}.net.xml: no <net> element in netconvert output")
    head = _HEADER.sub("", head)
    stamp = (
        f"<!-- Built by `python -m lexsumo.sumo.netbuild {name}` from {name}.netccfg"
        f" with {version}. Do not edit: edit the plain-XML sources and rebuild. -->\n\n"
    )
    return head.rstrip() + "\n\n" + stamp + sep + body


def _version(binary: str) -> str:
    out = subprocess.run([binary, "--version"], capture_output=True, text=True, check=True)
    first = out.stdout.strip().splitlines()[0] if out.stdout.strip() else "netconvert"
    return first.replace("Eclipse SUMO ", "").strip()


def build(name: str, *, networks_dir: Path = NETWORKS_DIR, out_dir: Path | None = None) -> Path:
    """Build one network; returns the path of the written ``<name>.net.xml``.

    Raises ``ValueError`` for an unknown network and ``RuntimeError`` (with
    netconvert's message) when netconvert fails.
    """
    src = Path(networks_dir) / name
    cfg = src / f"{name}.netccfg"
    if not cfg.is_file():
        raise ValueError(
            f"unknown network {name!r}: {cfg} not found (available: "
            + ", ".join(available(networks_dir))
            + ")"
        )
    out_dir = Path(out_dir) if out_dir is not None else src
    out_dir.mkdir(parents=True, exist_ok=True)
    out = out_dir / f"{name}.net.xml"
    tmp = out_dir / f".{name}.net.xml.tmp"
    binary = netconvert_binary()
    proc = subprocess.run(
        [binary, "-c", str(cfg), "-o", str(tmp)],
        capture_output=True,
        text=True,
    )
    if proc.returncode != 0:
        tmp.unlink(missing_ok=True)
        msg = (proc.stderr or proc.stdout).strip().splitlines()
        raise RuntimeError(f"netconvert failed on {cfg}: {msg[-1] if msg else proc.returncode}")
    text = normalise(tmp.read_text(encoding="utf-8"), name, _version(binary))
    tmp.unlink()
    out.write_text(text, encoding="utf-8")
    return out


def main(argv: list[str] | None = None) -> int:
    """Command line entry point; returns the exit code."""
    parser = argparse.ArgumentParser(
        prog="python -m lexsumo.sumo.netbuild", description=__doc__.splitlines()[0]
    )
    parser.add_argument("names", nargs="*", metavar="NAME", help="networks to build (default all)")
    parser.add_argument("--networks", type=Path, default=NETWORKS_DIR, help="networks folder")
    parser.add_argument("--out", type=Path, default=None, help="write the .net.xml files here")
    args = parser.parse_args(argv)
    try:
        names = args.names or available(args.networks)
        for name in names:
            path = build(name, networks_dir=args.networks, out_dir=args.out)
            print(f"built {name}: {path}")
    except (ValueError, RuntimeError, FileNotFoundError) as exc:
        print(f"netbuild: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
