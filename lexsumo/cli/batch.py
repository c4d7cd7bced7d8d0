"""``lexsumo batch SPEC.toml --out DIR [--workers N] [--backend local|ray] [--address HOST:PORT
| --local-nodes N] [--resume]``: run a batch spec (see ``lexsumo.batch.spec``) and print a summary.

A run function other than the default (the spec's ``runner`` or ``--runner``) runs
arbitrary code: it needs ``--allow-runner`` (or ``allow_runner = true`` in the spec).
One batch per ``--out`` at a time (``DIR/.lock``: pid and host; a dead holder's lock on
this host is taken over). ``DIR/batch.json`` lists every planned run and its status
(``pending`` until it finished) and is updated as runs finish.

Exit status: 0 when every run is ok, 1 when some run failed (recorded in its run.json),
2 for bad input, 130 when interrupted (finished runs are kept; continue with --resume).
"""

from __future__ import annotations

import argparse
import sys
from typing import Any


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer >= 1, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected an integer >= 1, got {text!r}")
    return value


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register ``lexsumo batch``."""
    p = sub.add_parser("batch", help="run scenarios x methods x seeds (local processes or Ray)",
                       description="Run a batch spec (scenarios x methods x seeds) on local "
                                   "worker processes or a Ray cluster and print a summary.")
    p.add_argument("spec", metavar="SPEC.toml", help="batch spec file")
    p.add_argument("--out", "-o", required=True, metavar="DIR", help="batch output directory")
    p.add_argument("--workers", type=_positive_int, default=None,
                   help="local worker processes (default: CPU count)")
    p.add_argument("--backend", choices=("local", "ray"), default="local")
    p.add_argument("--address", metavar="HOST:PORT", default=None,
                   help="Ray cluster to submit to (default: start a local one)")
    p.add_argument("--local-nodes", type=_positive_int, default=None, metavar="N",
                   help="with --backend ray: start an N-node Ray cluster on loopback for this "
                        "batch (1 CPU per node; lexsumo.batch.cluster)")
    p.add_argument("--resume", action="store_true",
                   help="skip complete runs in DIR, redo incomplete ones")
    p.add_argument("--retry-failed", action="store_true",
                   help="with --resume, also redo runs recorded as failed")
    p.add_argument("--reuse-workers", action="store_true",
                   help="run several simulations per worker process (faster start-up; "
                        "only if the run function is safe to call repeatedly)")
    p.add_argument("--runner", metavar="MODULE:FUNC", default=None,
                   help="run function replacing the spec's (default lexsumo.run.api:run_scenario)")
    p.add_argument("--allow-runner", action="store_true",
                   help="allow a run function other than the default (it runs arbitrary code)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=batch_command)


def _cluster(nodes: int | None) -> Any:
    """A LocalCluster of ``nodes`` nodes (its address), or a context yielding None."""
    import contextlib

    if not nodes:
        return contextlib.nullcontext(None)
    from lexsumo.batch.cluster import LocalCluster

    return LocalCluster(nodes=nodes, cpus_per_node=1)


def batch_command(args: argparse.Namespace) -> int:
    """Run the batch; see the module docstring for the exit status."""
    from lexsumo.batch.runner import run_batch
    from lexsumo.batch.spec import load_spec

    if args.address and args.backend != "ray":
        raise ValueError("--address: only with --backend ray")
    if args.local_nodes and (args.backend != "ray" or args.address):
        raise ValueError("--local-nodes: only with --backend ray and without --address")
    if args.retry_failed and not args.resume:
        raise ValueError("--retry-failed: only with --resume")
    if args.runner and not args.allow_runner:
        raise ValueError(f"--runner {args.runner}: runs arbitrary code; add --allow-runner")
    from lexsumo.run.paths import check_out_dir

    check_out_dir(args.out)
    spec = load_spec(args.spec, allow_runner=args.allow_runner)
    from lexsumo.batch.backends import sigterm_as_interrupt

    with sigterm_as_interrupt(), _cluster(args.local_nodes) as address:
        res = run_batch(spec, args.out, workers=args.workers, backend=args.backend,
                        address=address or args.address, resume=args.resume,
                        runner=args.runner, progress=not args.no_progress,
                        retry_failed=args.retry_failed, isolate=not args.reuse_workers)
    print(res.summary())
    sys.stdout.flush()
    return 1 if res.failed else 0
