"""``lexsumo bench cities [--json FILE] [--quick]``: the planner against SUMO's own driver
on real junctions.

Networks: the eclipse-sumo wheel's game scenarios (``sumo/tools/game``: fkk_in, cross,
square, corridor, A10KW, bs3d, fokr_bs_demo, grid6, ramp: a 120 km/h highway with
an on- and an off-ramp; read in place) and the shipped
``networks/roundabout`` and ``networks/junction``. Per network, 3 egos (``--ego auto``:
the first passenger car departing after ``begin``, ``begin + 20`` s, ``begin + 40`` s),
60 s after takeover, at 0.1 s and 0.5 s SUMO steps; each run once with the planner
(``time-scale``) and once with ``method="sumo"`` on the same ego and window (same seed:
the simulations are identical until the takeover). ``--quick``: 1 ego, 20 s, 0.1 s.

The step length is set in a temporary copy of the configuration (inputs by absolute
path), so the run's ``step_length`` is the one SUMO uses. Metrics, all from SUMO's
outputs: distance (path length of the recorded positions), collisions involving the ego
(``sumo_collision`` rising edges), red-light crossings
(``lexsumo.sumo.redlight.SignalWatch``: SUMO's signal state of the link when the ego
passed its stop line), share of steps off the drivable area (``drivable_area >
RANK_TOL``), longest planner stop (speed < 0.1 m/s) while SUMO's driver moved at the
same time, and the rank distributions. Two worker processes; nothing is cached.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]
STOP_V = 0.1  # m/s: below this the ego stands
EGO_GAP_S = 20.0  # s between the begin times of a network's egos
SEED = 1

# name -> takeover window start (s): traffic established, before the demand ends
GAMES = {"fkk_in": 20.0, "cross": 20.0, "square": 20.0, "corridor": 30.0, "A10KW": 120.0,
         "bs3d": 20.0, "fokr_bs_demo": 54060.0, "grid6": 20.0, "ramp": 60.0}
OWN = {"roundabout": 60.0, "junction": 60.0}
TARGETS = {"distance_ratio": 0.9, "offroad_share": 0.02, "max_stop_s": 10.0}


def game_dir() -> Path:
    """The wheel's ``tools/game`` folder."""
    from lexsumo.sumo.session import sumo_home

    return sumo_home() / "tools" / "game"


def source_config(network: str) -> Path | None:
    """The game's .sumocfg, or None for a shipped network (built by ``make_config``)."""
    return game_dir() / f"{network}.sumocfg" if network in GAMES else None


def make_config(network: str, step: float, end: float, dest: Path) -> Path:
    """A .sumocfg for ``network`` at ``step`` s (0: the configuration's own step length;
    0.1 s for a shipped network) running until at least ``end`` s."""
    dest.parent.mkdir(parents=True, exist_ok=True)
    src = source_config(network)
    if src is None:
        d = ROOT / "networks" / network
        dest.write_text(
            "<configuration>\n    <input>\n"
            f'        <net-file value="{d / f"{network}.net.xml"}"/>\n'
            f'        <route-files value="{d / f"{network}.traffic.rou.xml"}"/>\n'
            "    </input>\n    <time>\n        <begin value=\"0\"/>\n"
            f'        <end value="{end:g}"/>\n        <step-length value="{step or 0.1:g}"/>\n'
            "    </time>\n</configuration>\n")
        return dest
    from lexsumo.sumo.config import read_sumocfg
    from lexsumo.sumo.session import headless_config

    old_end = read_sumocfg(src).end
    headless_config(src, dest)  # inputs made absolute, <gui_only> dropped
    tree = ET.parse(dest)
    root = tree.getroot()
    for sec in root:  # A10KW's verbose statistics would flood the bench's output
        for el in [e for e in sec if e.tag in ("verbose", "duration-log.statistics")]:
            sec.remove(el)
    time_sec = root.find("time")
    if time_sec is None:
        time_sec = ET.SubElement(root, "time")
    for key, val in (("step-length", f"{step:g}" if step else None),
                     ("end", f"{max(end, old_end or 0.0):g}")):
        el = time_sec.find(key)
        if val is None:  # the configuration's own step length
            continue
        if el is None:
            el = ET.SubElement(time_sec, key)
        el.set("value", val)
    tree.write(dest)
    return dest


def cases(quick: bool, steps: tuple[float, ...] | None = None,
          networks: tuple[str, ...] | None = None, egos: int | None = None,
          duration: float | None = None) -> list[dict[str, Any]]:
    """The run pairs of the bench: one dict per (network, step length, ego)."""
    steps = steps or ((0.1,) if quick else (0.1, 0.5))
    n_ego, dur = (1, 20.0) if quick else (3, 60.0)
    n_ego, dur = egos or n_ego, duration or dur
    nets = {**GAMES, **OWN}
    unknown = sorted(set(networks or ()) - set(nets))
    if unknown:
        raise SystemExit(f"bench cities: unknown network(s) {', '.join(unknown)}; "
                         f"expected some of {', '.join(nets)}")
    out = []
    for net, b0 in nets.items():
        if networks and net not in networks:
            continue
        for step in steps:
            for k in range(n_ego):
                out.append({"network": net, "step": step, "ego": k,
                            "begin": b0 + EGO_GAP_S * k, "duration": dur})
    return out


def _one(cfg: Path, case: dict[str, Any], method: str | None, out: Path) -> dict[str, Any]:
    import pandas as pd

    from lexsumo.run.api import run_sumocfg
    from lexsumo.sumo.redlight import SignalWatch

    watch = SignalWatch(begin=case["begin"])
    t0 = time.perf_counter()
    res = run_sumocfg(cfg, ego="auto", begin=case["begin"], duration=case["duration"],
                      method=method, seed=SEED, out_dir=out, hook=watch)
    steps = pd.read_parquet(out / "steps.parquet")
    return {"res": res, "steps": steps, "watch": watch, "wall_s": time.perf_counter() - t0}


def path_length(df: Any) -> float:
    """m driven: the length of the path of the recorded centre positions (the integrated
    speed over-counts a stop within a long step, e.g. 52.5 against 43 m at 1 s steps for
    two egos that stopped at the same place)."""
    import numpy as np

    if len(df) < 2:
        return 0.0
    return float(np.hypot(np.diff(df["x"]), np.diff(df["y"])).sum())


def _longest(mask: Any, dt: float) -> float:
    """Longest run of True in a boolean sequence, in s."""
    best = cur = 0
    for m in mask:
        cur = cur + 1 if m else 0
        best = max(best, cur)
    return best * dt


def metrics(run: dict[str, Any], dt: float, other: Any | None = None) -> dict[str, Any]:
    """Per-run figures from steps.parquet and the SignalWatch (``other``: SUMO's steps)."""
    from lexsumo.core.rulebook import RANK_TOL

    df, watch, res = run["steps"], run["watch"], run["res"]
    col = df["sumo_collision"].astype(bool).to_numpy() if len(df) else []
    hits = int(sum(1 for i, c in enumerate(col) if c and (i == 0 or not col[i - 1])))
    stopped = (df["speed"] < STOP_V).to_numpy()
    row = {"ego_id": res.get("ego"), "end_reason": res.get("end_reason"),
           "steps": len(df), "distance_m": path_length(df),
           "collisions": hits, "tls_passed": len(watch.crossings),
           "red_crossings": len(watch.red_crossings),
           "red_detail": [f"{c.tls}:{c.link}@{c.t:g}" for c in watch.red_crossings],
           "offroad_share": float((df["drivable_area"] > RANK_TOL).mean()) if len(df) else 0.0,
           "longest_stop_s": _longest(stopped, dt),
           "recovery_s": float((res.get("summary") or {}).get("recovery_s", 0.0)),
           "ranks": {int(k): int(v) for k, v in df["rank"].value_counts().sort_index().items()},
           "wall_s": round(run["wall_s"], 1)}
    if other is not None:
        moved = other.set_index(other["time"].round(6))["speed"] >= STOP_V
        t = df["time"].round(6)
        both = stopped & t.map(moved).fillna(False).astype(bool).to_numpy()
        row["stop_while_sumo_moved_s"] = _longest(both, dt)
    return row


def run_pair(case: dict[str, Any], tmp: str | Path) -> dict[str, Any]:
    """The planner run and the ``sumo`` run of one case; returns the bench row."""
    tmp = Path(tmp)
    tag = f"{case['network']}_{case['step']:g}_{case['ego']}"
    end = case["begin"] + case["duration"] + 300.0  # room for the ego's departure
    cfg = make_config(case["network"], case["step"], end, tmp / tag / "cfg" / "run.sumocfg")
    plan = _one(cfg, case, None, tmp / tag / "planner")
    sumo = _one(cfg, case, "sumo", tmp / tag / "sumo")
    dt = float(plan["res"].get("step_length") or case["step"])  # 0: the config's own
    p = metrics(plan, dt, sumo["steps"])
    s = metrics(sumo, dt)
    return {**case, "step_length": dt, "same_ego": p["ego_id"] == s["ego_id"],
            "distance_ratio": p["distance_m"] / s["distance_m"] if s["distance_m"] > 0 else None,
            "planner": p, "sumo": s}


def _line(r: dict[str, Any]) -> str:
    p, s = r["planner"], r["sumo"]
    ratio = "  n/a" if r["distance_ratio"] is None else f"{r['distance_ratio']:5.2f}"
    dt = r.get("step_length", r["step"])
    return (f"{r['network']:13s} dt={dt:<4g} ego {r['ego']} {p['ego_id']!s:>12.12s} "
            f"dist {p['distance_m']:6.1f}/{s['distance_m']:6.1f} m ({ratio})  coll "
            f"{p['collisions']}/{s['collisions']}  red {p['red_crossings']}/"
            f"{s['red_crossings']} (of {p['tls_passed']}/{s['tls_passed']})  off "
            f"{p['offroad_share']:.1%}/{s['offroad_share']:.1%}  stop "
            f"{p['stop_while_sumo_moved_s']:.1f} s  {p['end_reason']}/{s['end_reason']}  "
            f"{p['wall_s'] + s['wall_s']:.0f} s")


def summarise(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per (network, step length): the figures over that network's egos."""
    groups: dict[tuple[str, float], list[dict[str, Any]]] = {}
    for r in rows:
        groups.setdefault((r["network"], r["step"]), []).append(r)
    out = []
    for (net, step), rs in groups.items():
        agg: dict[str, Any] = {"network": net, "step": step, "egos": len(rs)}
        for who in ("planner", "sumo"):
            ms = [r[who] for r in rs]
            ranks: dict[int, int] = {}
            for m in ms:
                for k, v in m["ranks"].items():
                    ranks[k] = ranks.get(k, 0) + v
            n = sum(m["steps"] for m in ms) or 1
            agg[who] = {"distance_m": sum(m["distance_m"] for m in ms),
                        "collisions": sum(m["collisions"] for m in ms),
                        "red_crossings": sum(m["red_crossings"] for m in ms),
                        "tls_passed": sum(m["tls_passed"] for m in ms),
                        "offroad_share": sum(m["offroad_share"] * m["steps"] for m in ms) / n,
                        "longest_stop_s": max(m["longest_stop_s"] for m in ms),
                        "rank_share": {k: round(v / n, 3) for k, v in sorted(ranks.items())}}
        d = agg["sumo"]["distance_m"]
        agg["distance_ratio"] = agg["planner"]["distance_m"] / d if d > 0 else None
        agg["stop_while_sumo_moved_s"] = max(r["planner"]["stop_while_sumo_moved_s"]
                                             for r in rs)
        out.append(agg)
    return out


def _table(summary: list[dict[str, Any]]) -> str:
    lines = ["network        dt    ratio  coll p/s  red p/s  off p/s        stop  "
             "ranks planner | sumo"]
    for a in summary:
        p, s = a["planner"], a["sumo"]
        ratio = " n/a" if a["distance_ratio"] is None else f"{a['distance_ratio']:.2f}"
        lines.append(
            f"{a['network']:13s} {a['step'] or 'own':<4}  {ratio:>5s}  {p['collisions']:>3d}/"
            f"{s['collisions']:<3d}  {p['red_crossings']:>3d}/{s['red_crossings']:<3d} "
            f"{p['offroad_share']:5.1%}/{s['offroad_share']:<5.1%}  "
            f"{a['stop_while_sumo_moved_s']:5.1f} s  {p['rank_share']} | {s['rank_share']}")
    return "\n".join(lines)


def run_all(todo: list[dict[str, Any]], workers: int = 2
            ) -> tuple[list[dict[str, Any]], bool]:
    """Run the pairs in ``workers`` processes (single-threaded, as batch workers:
    ``WORKER_ENV``), printing a line per finished pair: ``(rows, interrupted)``. On
    Ctrl-C or SIGTERM the pending pairs are cancelled and the workers stopped (a pool
    left to finish its queue ran on for 25 min after its parent was killed); the rows
    finished so far are returned."""
    from lexsumo.batch.backends import sigterm_as_interrupt, terminate_pool, worker_env

    rows: list[dict[str, Any]] = []
    ctx = multiprocessing.get_context("spawn")
    with tempfile.TemporaryDirectory(prefix="lexsumo-bench-cities-") as tmp, worker_env(), \
            sigterm_as_interrupt():
        pool = ProcessPoolExecutor(max_workers=workers, mp_context=ctx)
        try:
            futs = [pool.submit(run_pair, c, tmp) for c in todo]
            for i, f in enumerate(futs):
                try:
                    rows.append(f.result())
                    print(f"[{i + 1}/{len(todo)}] {_line(rows[-1])}", flush=True)
                except Exception as exc:  # noqa: BLE001 - report and go on
                    c = todo[i]
                    print(f"[{i + 1}/{len(todo)}] {c['network']} dt={c['step']:g} "
                          f"ego {c['ego']}: FAILED {type(exc).__name__}: {exc}", flush=True)
        except KeyboardInterrupt:
            terminate_pool(pool)
            return rows, True
        pool.shutdown()
    return rows, False


def main(args: argparse.Namespace) -> int:
    quick = bool(getattr(args, "quick", False))
    steps = getattr(args, "steps", None)
    nets = getattr(args, "networks", None)
    try:
        step_t = tuple(0.0 if x == "own" else float(x) for x in steps.split(",")) \
            if steps else None
    except ValueError:
        raise SystemExit(f"bench cities: --steps {steps!r}: expected numbers like 0.1,1 "
                         "or 'own'") from None
    todo = cases(quick, step_t, tuple(nets.split(",")) if nets else None,
                 getattr(args, "egos", None), getattr(args, "duration", None))
    print(f"bench cities: {len(todo)} run pairs (planner + sumo), 2 workers", flush=True)
    t0 = time.perf_counter()
    rows, interrupted = run_all(todo)
    summary = summarise(rows)
    print(_table(summary))
    print(f"wall {time.perf_counter() - t0:.0f} s")
    if getattr(args, "json", None):
        Path(args.json).write_text(json.dumps({"rows": rows, "summary": summary,
                                               "interrupted": interrupted},
                                              indent=2, default=str) + "\n")
    if interrupted:
        print(f"bench cities: interrupted after {len(rows)} of {len(todo)} run pairs"
              + (f" (written to {args.json})" if getattr(args, "json", None) else ""),
              file=sys.stderr)
        return 130
    return 0
