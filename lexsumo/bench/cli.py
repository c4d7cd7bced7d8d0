"""``lexsumo bench NAME [--json FILE] [--quick] [--scenes N]``: run ``lexsumo.bench.NAME.main``."""

from __future__ import annotations

import argparse
import importlib

BENCHES = ("solvers", "planner", "sim", "batch", "quality", "cities")


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("bench", help="run a benchmark and print a table (optionally JSON rows)")
    p.add_argument("name", choices=BENCHES)
    p.add_argument("--json", metavar="FILE", help="write the rows as a JSON list")
    p.add_argument("--quick", action="store_true", help="fewer repetitions (smoke run)")
    p.add_argument("--ray", action="store_true",
                   help="batch: 1 vs 2 Ray nodes on loopback instead of local workers")
    p.add_argument("--scenes", type=int, metavar="N", help="quality: number of generated scenes")
    p.add_argument("--variants", metavar="V[,V..]",
                   help="quality: only these variants (default all)")
    p.add_argument("--steps", metavar="S[,S..]",
                   help="cities: SUMO step lengths in s, 'own' for the configuration's "
                        "(default 0.1,0.5; --quick 0.1)")
    p.add_argument("--networks", metavar="NET[,NET..]", help="cities: only these networks")
    p.add_argument("--egos", type=int, metavar="N", help="cities: egos per network (default 3)")
    p.add_argument("--duration", type=float, metavar="S",
                   help="cities: seconds after takeover (default 60)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    mod = importlib.import_module(f"lexsumo.bench.{args.name}")
    return int(mod.main(args) or 0)
