"""``lexsumo run``: one closed-loop SUMO run -> DIR/steps.parquet, run.json, fcd.xml.

    lexsumo run SCENARIO.toml [--method M] [--seed S] [--out DIR] [--gui] [--quiet]
    lexsumo run -c FILE.sumocfg --ego ID|auto [--begin T] [--duration D] [--method M] [--out DIR]
        [--set planner.starts=2 ...] [-- SUMO options, e.g. --tripinfo-output trip.xml]

SUMO options after ``--`` (and a scenario's ``sumo_args``) go to SUMO; relative output
paths land in ``--out``, outputs naming a path outside it are refused. ``-c`` runs keep
the configuration's seed unless ``--seed`` is given; ``--set`` takes ``planner.<key>``,
``rules``, ``perception.radius`` and ``ego.id`` there. ``--fcd ego`` (default) writes
the ego's trajectory only (replay: docs/SUMO.md), ``all`` every vehicle, ``none`` none.

Bad input (missing/broken network, unknown ego, malformed TOML, unknown key or rule,
negative duration, ...) raises ValueError: one line on stderr, exit code 2. A run that
fails mid-way (SUMO error, ego lost) still writes its rows and run.json and exits 1.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from pathlib import Path
from typing import Any


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Register ``lexsumo run``."""
    p = sub.add_parser("run", help="run one scenario (TOML) or an existing .sumocfg in SUMO",
                       description=__doc__.splitlines()[0])
    p.add_argument("scenario", nargs="?", help="scenario TOML file")
    p.add_argument("-c", "--sumocfg", metavar="FILE", help="an existing SUMO configuration")
    p.add_argument("--ego", help="vehicle id to take over, or 'auto' (with -c)")
    p.add_argument("--begin", type=float, default=0.0,
                   help="with -c: take over at/after this time, s (default 0)")
    p.add_argument("--duration", type=float, default=None,
                   help="s simulated after takeover (-c, default 60) or scenario.duration")
    p.add_argument("--method", help="planner method, or 'sumo' (SUMO drives, rules evaluated)")
    p.add_argument("--seed", type=int, help="SUMO and planner seed")
    p.add_argument("--out", metavar="DIR", help="output directory (default runs/<name>)")
    p.add_argument("--radius", type=float, default=None, help="perception radius, m")
    p.add_argument("--replan-every", type=int, default=None, metavar="K",
                   help="plan every K SUMO steps (default: every planner.dt, i.e. 0.5 s, "
                        "plus an immediate re-plan when the stored plan breaks a rule)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario key, e.g. planner.starts=4 (repeatable)")
    p.add_argument("--gui", action="store_true", help="run sumo-gui (through traci)")
    p.add_argument("--delay", type=float, default=None, metavar="MS",
                   help="with --gui: delay per simulation step, ms")
    p.add_argument("--fcd", choices=("ego", "all", "none"), default="ego",
                   help="fcd.xml content: the ego only (default), all vehicles, or none")
    p.add_argument("--second-process", action="store_true",
                   help="with --method sumo: perception and rules in a second process (the "
                        "same records; faster on runs of about 2000 steps or more, its start "
                        "costs ~1.5 s)")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no summary")
    p.set_defaults(func=run_command)


def _parse_set(items: list[str]) -> dict[str, Any]:
    out = {}
    for it in items:
        if "=" not in it:
            raise ValueError(f"--set: expected KEY=VALUE, got {it!r}")
        k, v = it.split("=", 1)
        try:
            out[k.strip()] = json.loads(v)
        except json.JSONDecodeError:
            out[k.strip()] = v
    return out


def _check_args(args: argparse.Namespace) -> None:
    from lexsumo.run.bounds import SEED_MAX
    from lexsumo.run.paths import check_out_dir

    if args.seed is not None and not 0 <= args.seed < SEED_MAX:
        raise ValueError(f"--seed must be an integer in [0, {SEED_MAX - 1}], got {args.seed}")
    if args.out is not None:
        check_out_dir(args.out)
    if args.delay is not None:
        if not args.gui:
            raise ValueError("--delay: only with --gui")
        if not (math.isfinite(args.delay) and 0 <= args.delay <= 60_000):
            raise ValueError(f"--delay must be within [0, 60000] ms, got {args.delay:g}")
    if args.gui:
        from lexsumo.sumo.session import check_display

        check_display()
    if not math.isfinite(args.begin) or args.begin < 0:
        raise ValueError(f"--begin must be a time >= 0 s, got {args.begin:g}")
    if args.duration is not None and not (math.isfinite(args.duration) and args.duration > 0):
        raise ValueError(f"--duration must be a positive number of seconds, got {args.duration:g}")
    if args.replan_every is not None and args.replan_every < 1:
        raise ValueError(f"--replan-every must be >= 1, got {args.replan_every}")
    if args.sumocfg:
        if args.scenario:
            raise ValueError("give either SCENARIO.toml or -c FILE.sumocfg, not both")
        if not args.ego:
            raise ValueError("-c needs --ego ID or --ego auto")
    else:
        if not args.scenario:
            raise ValueError("give a scenario TOML file or -c FILE.sumocfg --ego ID|auto")
        if args.ego:
            raise ValueError("--ego only applies with -c FILE.sumocfg")


def _run(args: argparse.Namespace, progress: bool) -> tuple[dict[str, Any], Path]:
    """The run (run.json content) and its output directory; all input checked first."""
    from lexsumo.run.api import run_scenario, run_sumocfg
    from lexsumo.run.paths import check_out_dir, safe_name

    common = dict(quiet=args.quiet, progress=progress, gui=args.gui,
                  replan_every=args.replan_every, fcd=args.fcd, gui_delay_ms=args.delay,
                  observe_process=args.second_process)
    sumo_args = list(getattr(args, "sumo_args", []) or [])
    overrides = _parse_set(args.set)
    if args.sumocfg:
        out = check_out_dir(args.out or Path("runs") / safe_name(Path(args.sumocfg).stem))
        return run_sumocfg(
            args.sumocfg, ego=args.ego, begin=args.begin,
            duration=60.0 if args.duration is None else args.duration,
            method=args.method, seed=args.seed, out_dir=out,
            radius=60.0 if args.radius is None else args.radius, sumo_args=sumo_args,
            overrides=overrides, **common), out
    from lexsumo.run.overrides import apply_overrides
    from lexsumo.run.scenario import load_scenario

    if args.duration is not None:
        overrides["scenario.duration"] = args.duration
    if args.radius is not None:
        overrides["perception.radius"] = args.radius
    if sumo_args:
        overrides["scenario.sumo_args"] = [*_scenario_sumo_args(args.scenario), *sumo_args]
    scn = load_scenario(args.scenario)
    if overrides:
        scn = apply_overrides(scn, overrides)
    out = check_out_dir(args.out or Path("runs") / safe_name(scn.name))
    return run_scenario(scn, method=args.method, seed=args.seed, out_dir=out, **common), out


def _scenario_sumo_args(path: str) -> list[str]:
    """The scenario's own ``scenario.sumo_args`` (validated later by the loader)."""
    from lexsumo.run.scenario import load_scenario

    return list(load_scenario(path).sumo_args)


def run_command(args: argparse.Namespace) -> int:
    """``lexsumo run``: exit 0 (ok), 1 (the run failed; recorded) or 2 (bad input)."""
    _check_args(args)
    progress = not args.quiet and not os.environ.get("CI") and sys.stderr.isatty()
    res, out = _run(args, progress)
    if not args.quiet:
        s = res["summary"]
        rf = s.get("realtime_factor") or 0.0
        print(f"{res['scenario']} [{res['method']}] ego={res['ego']}: {res['end_reason']} "
              f"after {s['steps']} steps ({s['sim_s']:.1f} s simulated, {rf:.1f}x real time), "
              f"collision={s['collision']}, max violations "
              + ", ".join(f"{k}={v:.3g}" for k, v in s["violation_max"].items())
              + f" -> {out}")
    if res["status"] != "ok":
        print(f"lexsumo run: run failed: {res['end_reason']}: {res['error']}", file=sys.stderr)
        return 1
    return 0
