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
    """Run the command line; bad input (ValueError) is one line on stderr, exit 2.

    ``lexsumo run ... -- SUMO-OPTIONS``: everything after the first ``--`` goes to SUMO.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    extra: list[str] = []
    if "--" in argv:
        i = argv.index("--")
        argv, extra = argv[:i], argv[i + 1:]
    parser = build_parser()
    args = parser.parse_args(argv)
    args.sumo_args = extra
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
