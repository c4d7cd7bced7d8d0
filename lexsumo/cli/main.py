"""``lexsumo`` command line: run | batch | report | bench | figures.

Each subcommand lives in its own module and registers its arguments through
``add_parser(subparsers)``; this file only dispatches, so importing the CLI does
not import SUMO, Ray or matplotlib until a subcommand needs them.
"""

from __future__ import annotations

import argparse
import importlib
import sys
import warnings
from typing import Any

# subcommand -> module exposing add_parser(subparsers); each sets ``func(args) -> int``
COMMANDS = {
    "run": "lexsumo.cli.run",
    "batch": "lexsumo.cli.batch",
    "report": "lexsumo.cli.report",
    "bench": "lexsumo.bench.cli",
    "figures": "lexsumo.driving.figures",
}


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (no usage block): ``lexsumo run: error: ...``."""

    def error(self, message: str) -> Any:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message.splitlines()[0]} (see --help)\n")


def build_parser() -> argparse.ArgumentParser:
    """The ``lexsumo`` parser with every subcommand registered."""
    parser = _Parser(prog="lexsumo", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for modname in COMMANDS.values():
        importlib.import_module(modname).add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; bad input (ValueError) is one line on stderr, exit 2.

    ``lexsumo run ... -- SUMO-OPTIONS``: everything after the first ``--`` goes to SUMO.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    extra: list[str] = []
    if "--" in argv:
        i = argv.index("--")
        argv, extra = argv[:i], argv[i + 1:]
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse: --help (0) or a usage error (2, one line)
        return int(exc.code or 0)
    args.sumo_args = extra
    # a warning is one line naming the command, not Python's file:line and source line
    warnings.formatwarning = lambda msg, *_a, **_k: f"lexsumo {args.command}: warning: {msg}\n"
    try:
        if extra and args.command != "run":
            raise ValueError("SUMO options after -- only apply to lexsumo run")
        return int(args.func(args) or 0)
    except (ValueError, FileNotFoundError) as exc:
        print(f"lexsumo {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except RecursionError:
        print(f"lexsumo {args.command}: error: input nested too deeply", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("lexsumo: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
