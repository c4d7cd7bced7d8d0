"""``lexsumo report DIR -o report.html [--baseline METHOD]``: statistics report of one run
directory or a whole batch, written as HTML (self-contained) + Markdown + CSV tables."""

from __future__ import annotations

import argparse


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register ``lexsumo report``."""
    p = sub.add_parser("report", help="HTML/Markdown/CSV statistics report of runs",
                       description=__doc__.splitlines()[0])
    p.add_argument("dir", metavar="DIR", help="a run directory or a batch directory")
    p.add_argument("-o", "--out", default="report.html", metavar="FILE.html",
                   help="HTML file to write (report.md and report_*.csv go next to it)")
    p.add_argument("--baseline", default="sumo", metavar="METHOD",
                   help="method to compare against (default sumo, skipped if absent; "
                        "'none' for no comparison)")
    p.add_argument("--title", default=None, help="report title")
    p.set_defaults(func=report_command)


def report_command(args: argparse.Namespace) -> int:
    """Build the report and print the written files."""
    from lexsumo.report.html import build_report

    baseline = None if args.baseline.lower() == "none" else args.baseline
    files = build_report(args.dir, args.out, baseline=baseline, title=args.title)
    print(f"wrote {files['html']}, {files['md']} and "
          f"{sum(k.startswith('csv_') for k in files)} CSV tables")
    return 0
