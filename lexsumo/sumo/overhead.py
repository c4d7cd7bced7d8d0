"""Plain libsumo vs lexsumo's ``--method sumo`` on the same game config, ego and window.

Used by ``lexsumo bench sim`` (the overhead ratio); here because only ``lexsumo/sumo/``
talks to SUMO. Both loops make the same subscriptions (the ego's variables and the
vehicle / person context within the radius, :func:`subscription_vars`), read them every
step and count the vehicles in the network (``vehicle.getIDCount``) every step. The
lexsumo loop's time includes every observed step's row (``StepRecord.row()``, its rules
evaluated in batches, the last partial batch included). lexsumo runs twice: in one
process and with ``observe_process=True`` (perception and rules in a second process,
:mod:`lexsumo.sumo.observe_process`; its records are waited for inside the timing;
``cpu_ms_per_step`` is the main process's CPU only).
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path
from typing import Any, NamedTuple


class OverheadCase(NamedTuple):
    """A game config at a demand scale and a measured window (s of simulated time)."""

    label: str
    cfg: str  # .sumocfg of the wheel's tools/game
    scale: float  # SUMO's --scale (demand factor)
    begin: float  # s, window start (the ego is picked then)
    duration: float  # s, window length
    duration_quick: float  # s, window length with --quick


#: the >= 200-vehicle city: the 6x6 signalised grid at demand x6 (241-262 vehicles)
CITY = OverheadCase("grid6 city", "grid6.sumocfg", 6.0, 150.0, 20.0, 10.0)
#: the earlier case (Braunschweig, 64-68 vehicles)
BS3D = OverheadCase("bs3d", "bs3d.sumocfg", 4.0, 150.0, 20.0, 10.0)
CASES = (CITY, BS3D)
RADIUS = 60.0  # m, the controller's default perception radius
STEP = 0.1  # s


def _start_game(case: OverheadCase, tmp: Path) -> Any:
    """libsumo on a headless copy of SUMO's game config at 0.1 s steps."""
    import libsumo

    from lexsumo.sumo.session import headless_config, sumo_home

    game = sumo_home() / "tools" / "game" / case.cfg
    libsumo.start(["sumo", "-c", str(headless_config(game, tmp / case.cfg)), "--step-length",
                   f"{STEP:g}", "--no-step-log", "true", "--no-warnings", "true", "--seed",
                   "7", "--scale", f"{case.scale:g}", "--collision.action", "warn"])
    return libsumo


def _pick_ego(sumo: Any) -> str:
    """The first passenger car (sorted ids) on a normal edge: the same in both loops."""
    for vid in sorted(sumo.vehicle.getIDList()):
        if (sumo.vehicle.getVehicleClass(vid) == "passenger"
                and not sumo.vehicle.getRoadID(vid).startswith(":")):
            return vid
    raise RuntimeError("no passenger car on the road")


def subscription_vars(tc: Any) -> tuple[list[int], list[int], list[int]]:
    """The controller's subscriptions: (ego, context vehicle, context person) variables."""
    from lexsumo.sumo.agents import person_vars, vehicle_vars
    from lexsumo.sumo.egolink import ego_vars

    return ego_vars(tc), vehicle_vars(tc), person_vars(tc)


def _subscribe_plain(sumo: Any, ego: str) -> None:
    tc = sumo.constants
    ev, vv, pv = subscription_vars(tc)
    sumo.vehicle.subscribe(ego, ev)
    sumo.vehicle.subscribeContext(ego, tc.CMD_GET_VEHICLE_VARIABLE, RADIUS, vv)
    sumo.vehicle.subscribeContext(ego, tc.CMD_GET_PERSON_VARIABLE, RADIUS, pv)


MODES = ("plain", "lexsumo", "lexsumo-2p")  # plain libsumo; lexsumo in 1 / 2 processes


def window(case: OverheadCase, mode: str, tmp: Path, steps: int) -> dict[str, Any]:
    """One loop of ``steps`` SUMO steps from ``case.begin``: plain libsumo reading the
    subscriptions, or ``EgoController(method="sumo")`` on the same ego (``mode`` one of
    ``MODES``). ``ms_per_step``
    (whole loop, wall), ``cpu_ms_per_step`` (the process's CPU time: less sensitive to
    other loads on a shared machine), ``sumo_ms`` (``simulationStep`` alone), vehicles
    mean / min, ``loop_ms_per_step`` (the loop without ``drain_ms``, the rows read
    after the last step)."""
    sumo = _start_game(case, tmp)
    try:
        while sumo.simulation.getTime() < case.begin - 1e-9:
            sumo.simulationStep()
        ego, ctrl = _pick_ego(sumo), None
        if mode != "plain":
            from lexsumo.sumo.controller import EgoController

            ctrl = EgoController(ego, None, sumo_module=sumo, method="sumo",
                                 extend_route=True, radius=RADIUS,
                                 observe_process=mode == "lexsumo-2p")
            ctrl.step()  # takeover (network parse, subscriptions, compile): not timed
        else:
            _subscribe_plain(sumo, ego)
        counts, sim, recs = [], 0.0, []
        clock = time.perf_counter
        t0, c0 = clock(), time.process_time()
        for _ in range(steps):
            ts = clock()
            sumo.simulationStep()
            sim += clock() - ts
            counts.append(sumo.vehicle.getIDCount())
            if ctrl is None:
                sumo.vehicle.getSubscriptionResults(ego)
                sumo.vehicle.getContextSubscriptionResults(ego)
            elif not ctrl.finished:
                recs.append(ctrl.step())
        t_loop = clock()
        if ctrl is not None:  # every record's row, the last batch's rules included
            ctrl._observer.batch.flush()
            rows = [r.row() for r in recs if r is not None]
            assert len(rows) >= steps - 1
        t_end = clock()
        ms = (t_end - t0) * 1e3 / steps
        cpu = (time.process_time() - c0) * 1e3 / steps
        if ctrl is not None:
            ctrl.close()
        return {"ego": ego, "vehicles_mean": statistics.fmean(counts),
                "vehicles_min": min(counts), "ms_per_step": ms, "cpu_ms_per_step": cpu,
                "sumo_ms": sim * 1e3 / steps, "loop_ms_per_step": (t_loop - t0) * 1e3 / steps,
                "drain_ms": (t_end - t_loop) * 1e3}
    finally:
        sumo.close()


def compare(case: OverheadCase, tmp: Path, reps: int = 3, quick: bool = False
            ) -> dict[str, Any]:
    """``reps`` interleaved rounds (plain, lexsumo, lexsumo-2p) of :func:`window`:
    medians; ``ratio`` / ``ratio_2p`` = lexsumo in one / two processes over plain, the
    whole window; ``step_ratio`` / ``step_ratio_2p`` the same per step while SUMO runs,
    without the rows read after its last step (``drain_ms``, once per run: the second
    process's last steps and partial rule batch are scored then)."""
    steps = int(round((case.duration_quick if quick else case.duration) / STEP))
    runs: dict[str, list[dict]] = {m: [] for m in MODES}
    for i in range(reps):
        for m in MODES:
            runs[m].append(window(case, m, tmp / f"{i}-{m}", steps))

    def med(m: str, key: str) -> float:
        return statistics.median(r[key] for r in runs[m])

    plain, plain_cpu = med("plain", "ms_per_step"), med("plain", "cpu_ms_per_step")
    out = {"case": case.label, "config": case.cfg, "scale": case.scale, "begin": case.begin,
           "steps": steps, "reps": reps, "ego": runs["lexsumo"][0]["ego"],
           "vehicles_mean": runs["lexsumo"][0]["vehicles_mean"],
           "vehicles_min": runs["lexsumo"][0]["vehicles_min"],
           "plain_ms": plain, "plain_sumo_ms": med("plain", "sumo_ms"),
           "plain_cpu_ms": plain_cpu}
    for m, sfx in (("lexsumo", ""), ("lexsumo-2p", "_2p")):
        ms, cpu = med(m, "ms_per_step"), med(m, "cpu_ms_per_step")
        out |= {f"lexsumo{sfx}_ms": ms, f"ratio{sfx}": ms / max(plain, 1e-9),
                f"lexsumo{sfx}_sumo_ms": med(m, "sumo_ms"), f"lexsumo{sfx}_cpu_ms": cpu,
                f"cpu_ratio{sfx}": cpu / max(plain_cpu, 1e-9),
                f"lexsumo{sfx}_drain_ms": med(m, "drain_ms"),
                f"step_ratio{sfx}": med(m, "loop_ms_per_step") / max(plain, 1e-9),
                f"all_ratios{sfx}": [b["ms_per_step"] / max(a["ms_per_step"], 1e-9)
                                     for a, b in zip(runs["plain"], runs[m], strict=True)]}
    return out
