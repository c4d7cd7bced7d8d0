"""``lexsumo`` command line: run | batch | report | bench | figures.

Each subcommand lives in its own module and registers its arguments through
``add_parser(subparsers)``; this file only dispatches, so importing the CLI does
not import SUMO, Ray or matplotlib until a subcommand needs them.
"""

from __future__ import annotations

import argparse
import importlib
import sys

# subcommand -> module exposing add_parser(subparsers); each sets ``func(args) -> int``
COMMANDS = {
    "run": "lexsumo.cli.run",
    "batch": "lexsumo.cli.batch",
    "report": "lexsumo.cli.report",
    "bench": "lexsumo.bench.cli",
    "figures": "lexsumo.driving.figures",
}


def build_parser() -> argparse.ArgumentParser:
    """The ``lexsumo`` parser with every subcommand registered."""
    parser = argparse.ArgumentParser(prog="lexsumo", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for modname in COMMANDS.values():
        importlib.import_module(modname).add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; bad input (ValueError) is one line on stderr, exit 2."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except (ValueError, FileNotFoundError) as exc:
        print(f"lexsumo {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("lexsumo: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
