"""``lexsumo report DIR -o report.html [--baseline METHOD]``: statistics report of one run
directory or a whole batch, written as HTML (self-contained) + Markdown + CSV tables.

Paths are checked first (DIR a directory, ``-o`` a writable ``.html`` file path). Run
directories that are unreadable or incomplete (run.json not an object or without a
status, an ok run without a readable steps.parquet holding the step columns) are
skipped and listed by path on stderr; with a batch manifest (``DIR/batch.json``) the
planned runs are compared with the complete ones ("8 planned, 2 missing: ...").
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

from lexsumo.schema import BASE_COLUMNS


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register ``lexsumo report``."""
    p = sub.add_parser("report", help="HTML/Markdown/CSV report of a batch directory or one "
                                      "run directory",
                       description="Report of a batch directory (or one run directory): a "
                                   "self-contained HTML page (figures, interactive map and time "
                                   "series), Markdown and CSV tables.")
    p.add_argument("dir", metavar="DIR", help="a run directory or a batch directory")
    p.add_argument("-o", "--out", default="report.html", metavar="FILE.html",
                   help="HTML file to write (report.md and report_*.csv go next to it)")
    p.add_argument("--baseline", default="sumo", metavar="METHOD",
                   help="method to compare against (default sumo, skipped if absent; "
                        "'none' for no comparison)")
    p.add_argument("--title", default=None, help="report title")
    p.set_defaults(func=report_command)


def check_paths(src: Path, out: Path) -> None:
    """One-line ValueErrors for a bad DIR or ``-o`` before any work."""
    if not src.exists():
        raise ValueError(f"{src}: no such run or batch directory")
    if not src.is_dir():
        raise ValueError(f"{src}: not a directory (give a run or batch directory)")
    if out.is_dir():
        raise ValueError(f"-o {out}: is a directory; give an .html file name")
    if out.suffix.lower() not in (".html", ".htm"):
        raise ValueError(f"-o {out}: expected an .html file name")
    parent = out.parent if str(out.parent) else Path(".")
    probe = parent
    while not probe.exists() and probe.parent != probe:
        probe = probe.parent
    if not probe.is_dir():
        raise ValueError(f"-o {out}: {probe} is not a directory")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise ValueError(f"-o {out}: {probe} is not writable")
    if out.exists() and not os.access(out, os.W_OK):
        raise ValueError(f"-o {out}: not writable")


def run_problem(run_dir: Path) -> str:
    """Why ``run_dir`` cannot be reported ("" if it can)."""
    try:
        meta = json.loads((run_dir / "run.json").read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        return f"unreadable run.json ({type(exc).__name__})"
    if not isinstance(meta, dict):
        return f"run.json holds a JSON {type(meta).__name__}, not an object"
    if not isinstance(meta.get("status"), str):
        return "run.json has no status (incomplete)"
    if meta["status"] != "ok":
        return ""
    try:
        import pyarrow.parquet as pq

        cols = set(pq.read_schema(run_dir / "steps.parquet").names)
    except Exception as exc:  # noqa: BLE001 - any unreadable parquet
        return f"unreadable steps.parquet ({type(exc).__name__})"
    missing = [c for c in BASE_COLUMNS if c not in cols]
    return f"steps.parquet lacks columns {', '.join(missing)}" if missing else ""


def _run_dirs(src: Path) -> list[Path]:
    if (src / "run.json").is_file():
        return [src]
    return sorted(f.parent for f in src.rglob("run.json")
                  if not any(p.startswith(".") for p in f.relative_to(src).parts[:-1]))


def manifest_note(src: Path, complete: set[str]) -> str:
    """"N planned, M missing: ids" from ``src/batch.json``, "" without a manifest."""
    try:
        data = json.loads((src / "batch.json").read_text(encoding="utf-8"))
        planned = [r["run_id"] for r in data["runs"]]
    except (OSError, ValueError, KeyError, TypeError):
        return ""
    missing = [r for r in planned if r not in complete]
    if not missing:
        return ""
    shown = ", ".join(missing[:10]) + (", ..." if len(missing) > 10 else "")
    return (f"{src / 'batch.json'}: {len(planned)} planned, {len(missing)} missing: {shown} "
            f"(continue with lexsumo batch SPEC --out {src} --resume)")


def _good_view(src: Path, good: list[Path], tmp: Path) -> Path:
    """A directory holding the reportable runs only (their files symlinked)."""
    view = tmp / "runs"
    for d in good:
        rel = d.resolve().relative_to(src.resolve()) if d != src else Path(d.name)
        dest = view / rel
        dest.mkdir(parents=True)
        for f in d.iterdir():
            if f.is_file():
                (dest / f.name).symlink_to(f.resolve())
    return tmp


def report_command(args: argparse.Namespace) -> int:
    """Build the report and print the written files (skipped runs on stderr)."""
    from lexsumo.report.html import build_report

    src, out = Path(args.dir), Path(args.out)
    check_paths(src, out)
    baseline = None if args.baseline.lower() == "none" else args.baseline
    dirs = _run_dirs(src)
    problems = {d: run_problem(d) for d in dirs}
    good = [d for d in dirs if not problems[d]]
    for d, why in problems.items():
        if why:
            print(f"lexsumo report: skipped {d}: {why}", file=sys.stderr)
    note = manifest_note(src, {d.name for d in good})
    if note:
        print(f"lexsumo report: {note}", file=sys.stderr)
    if not good:
        raise ValueError(f"{src}: holds no complete run" + (f" ({note})" if note else ""))
    with tempfile.TemporaryDirectory(prefix="lexsumo-report-") as tmp:
        path = src if len(good) == len(dirs) else _good_view(src, good, Path(tmp))
        try:
            files = build_report(path, out, baseline=baseline, title=args.title)
        except ValueError:
            raise
        except (OSError, KeyError, TypeError, IndexError, AttributeError) as exc:
            raise ValueError(f"{src}: cannot build the report: {type(exc).__name__}: "
                             f"{str(exc).splitlines()[0] if str(exc) else ''}") from None
    print(f"wrote {files['html']}, {files['md']} and "
          f"{sum(k.startswith('csv_') for k in files)} CSV tables")
    return 0
