"""``lexsumo bench sim``: closed-loop SUMO runs, real-time factor and per-step time split.

Per (scenario, method, replan_every): one warm-up run (JIT compile, network parse)
then one measured run. Reported per step, medians over the run's steps: ``sumo_ms``
(``simulationStep``), ``perceive_ms`` (Scene from SUMO), ``plan_ms`` (over the steps
that planned), ``actuate_ms`` (integrate + moveToXY + speed + route/jaywalker
upkeep); ``realtime_factor`` = simulated s / wall s of the whole measured run.

Targets (issue 4): perceive + actuate <= 1 ms per step; >= 50x real time on the
infeasible jaywalker at 0.1 s steps.

Overhead (:func:`overhead`): SUMO's ``grid6`` game at demand x6 (>= 200 vehicles in the
network, the count printed) and ``bs3d`` at x4, 0.1 s steps, the same ego and 20 s
window (10 s with ``--quick``): plain libsumo with the controller's subscriptions (ego
+ vehicle / person context within 60 m, read every step) vs
``EgoController(method="sumo")``, ``REPS`` interleaved pairs, medians; ``ratio`` =
lexsumo / plain ms per step; ``step`` = ``simulationStep`` alone.
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]
REPS = 9  # interleaved rounds (plain, one process, two processes) per overhead case

# (scenario, method, replan_every, duration s, duration s with --quick or None: skipped,
# planner.starts or None: the scenario's). Durations count from the scenario's begin (the
# arterial's ego departs at 20 s); replan_every 5 at 0.1 s steps is the default schedule
CASES = [
    ("jaywalker_infeasible", "time-scale", 1, 12.0, 6.0, None),
    ("jaywalker_infeasible", "time-scale", 5, 12.0, 6.0, None),
    ("jaywalker_infeasible", "time-scale", 5, 12.0, 6.0, 1),
    ("jaywalker_infeasible", "sumo", 1, 12.0, 6.0, None),
    ("jaywalker_infeasible", "lex-polish", 5, 12.0, None, None),  # best bench quality
    ("jaywalker_feasible", "central-path", 5, 10.0, None, None),
    ("post_overtake", "dws", 5, 10.0, None, None),
    ("arterial_traffic", "time-scale", 5, 80.0, 30.0, None),
    ("arterial_traffic", "sumo", 1, 80.0, 30.0, None),
]


def measure(scenario: str, method: str, replan_every: int, duration: float,
            out: Path, starts: int | None = None) -> dict:
    """One warm-up and one measured run; the bench row."""
    from lexsumo.run.api import run_scenario

    path = ROOT / "scenarios" / f"{scenario}.toml"
    over: dict[str, Any] = {"scenario.duration": duration}
    if starts is not None:
        over["planner.starts"] = starts
    run_scenario(path, method=method, out_dir=out / "warmup", replan_every=replan_every,
                 overrides=over)
    res = run_scenario(path, method=method, out_dir=out / "run", replan_every=replan_every,
                       overrides=over)
    s = res["summary"]
    t = s["timing_ms"]
    return {
        "scenario": scenario, "method": method, "replan_every": replan_every,
        "starts": starts,  # None: the scenario's
        "step_length": res["step_length"], "steps": s["steps"],
        "realtime_factor": s["realtime_factor"], "sumo_ms": t["sumo_ms"],
        "perceive_ms": t["perceive_ms"], "plan_ms": t["plan_ms"],
        "actuate_ms": t["actuate_ms"], "end_reason": res["end_reason"],
    }


def main(args: argparse.Namespace) -> int:
    quick = bool(getattr(args, "quick", False))
    rows = []
    with tempfile.TemporaryDirectory(prefix="lexsumo-bench-sim-") as tmp:
        for i, (scn, method, k, dur, dur_quick, starts) in enumerate(CASES):
            if quick and dur_quick is None:
                continue
            d = dur_quick if quick else dur
            rows.append(measure(scn, method, k, d, Path(tmp) / str(i), starts))
            r = rows[-1]
            kk = "" if starts is None else f" starts={starts}"
            print(f"{r['scenario']:22s} {r['method']:12s} k={r['replan_every']}{kk:9s} "
                  f"{r['realtime_factor']:7.1f}x  sumo {r['sumo_ms']:.3f}  perceive "
                  f"{r['perceive_ms']:.3f}  plan {r['plan_ms']:.2f}  actuate "
                  f"{r['actuate_ms']:.3f} ms/step  ({r['steps']} steps, {r['end_reason']})",
                  flush=True)
    for o in overhead(quick):
        rows.append({"overhead": o})
        print(f"overhead {o['case']} ({o['config']} x{o['scale']:g}, vehicles mean "
              f"{o['vehicles_mean']:.0f} min {o['vehicles_min']}, ego {o['ego']}, {o['steps']} "
              f"steps of 0.1 s from {o['begin']:g} s, median of {o['reps']}): plain libsumo "
              f"{o['plain_ms']:.2f} (step {o['plain_sumo_ms']:.2f}) vs lexsumo --method sumo "
              f"{o['lexsumo_ms']:.2f} (step {o['lexsumo_sumo_ms']:.2f}) ms/step, ratio "
              f"{o['ratio']:.2f}; with a second process {o['lexsumo_2p_ms']:.2f} (step "
              f"{o['lexsumo_2p_sumo_ms']:.2f}), ratio {o['ratio_2p']:.2f}; per step while "
              f"SUMO runs {o['step_ratio']:.2f} / {o['step_ratio_2p']:.2f} (target <= 1.3), "
              f"rows read after the last step {o['lexsumo_drain_ms']:.0f} / "
              f"{o['lexsumo_2p_drain_ms']:.0f} ms", flush=True)
    if getattr(args, "json", None):
        Path(args.json).write_text(json.dumps(rows, indent=2) + "\n")
    return 0


# ----------------------------------------------------------------------- overhead
def overhead(quick: bool = False) -> list[dict[str, Any]]:
    """Per case of ``lexsumo.sumo.overhead.CASES`` (the >= 200-vehicle city first): plain
    libsumo with the same subscriptions vs lexsumo ``--method sumo``, same config, ego and
    window, ``REPS`` interleaved pairs, medians; ``ratio`` = lexsumo / plain ms/step."""
    from lexsumo.sumo.overhead import CASES, compare

    out = []
    with tempfile.TemporaryDirectory(prefix="lexsumo-bench-overhead-") as tmp:
        for i, case in enumerate(CASES):
            out.append(compare(case, Path(tmp) / str(i), reps=2 if quick else REPS,
                               quick=quick))
    return out
