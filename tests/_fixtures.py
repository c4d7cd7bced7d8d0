"""A tiny hand-made batch directory (steps.parquet + run.json written by hand).

Three runs of scenario ``s`` with rules ``r1`` (level 0) and ``r2`` (level 1), dt = 0.1 s:

* ``A`` method m1 seed 0: r1 = [0, .5, .7, 0, .2, 1e-7], r2 = .3 everywhere,
  rank [1, 0, 0, 1, 0, 1], collision [F, F, T, T, F, T], plan_ms 1..6
* ``B`` method m2 seed 0: r1 = 0, r2 = [0, 0, .4, .4, 0, 0], rank [2, 2, 1, 1, 2, 2],
  plan_ms 10
* ``C`` method m1 seed 1: no violation, rank 2, plan_ms 7
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

RULES = ["r1", "r2"]
RUNS = {
    "A": ("m1", 0, [0, 0.5, 0.7, 0, 0.2, 1e-7], [0.3] * 6, [1, 0, 0, 1, 0, 1],
          [0, 0, 1, 1, 0, 1], [1, 2, 3, 4, 5, 6]),
    "B": ("m2", 0, [0.0] * 6, [0, 0, 0.4, 0.4, 0, 0], [2, 2, 1, 1, 2, 2], [0] * 6, [10] * 6),
    "C": ("m1", 1, [0.0] * 6, [0.0] * 6, [2] * 6, [0] * 6, [7] * 6),
}


def write_run(run_dir: Path, run_id: str, method: str, seed: int, r1, r2, rank, coll, plan,
              scenario: str = "s") -> None:
    """Write one run directory like ``lexsumo.batch.runner`` would."""
    run_dir.mkdir(parents=True)
    n = len(r1)
    t = np.arange(n) * 0.1
    pd.DataFrame({
        "time": t, "x": t * 10.0, "y": np.zeros(n), "heading": np.zeros(n),
        "speed": np.full(n, 10.0), "accel": np.zeros(n), "steer": np.zeros(n),
        "rank": np.asarray(rank, np.int64), "plan_ms": np.asarray(plan, float),
        "n_agents": np.ones(n, np.int64), "collision": np.asarray(coll, bool),
        "r1": np.asarray(r1, float), "r2": np.asarray(r2, float),
        "fallback": np.zeros(n, bool),
    }).to_parquet(run_dir / "steps.parquet", index=False)
    meta = {"scenario": scenario, "scenario_file": f"/x/{scenario}.toml", "method": method,
            "seed": seed, "rules": RULES, "versions": {}, "end_reason": "time_limit",
            "status": "ok", "error": None, "summary": {},
            "batch": {"run_id": run_id, "scenario": scenario, "params": {}, "variant": ""}}
    (run_dir / "run.json").write_text(json.dumps(meta))


def make_batch(root: Path, failed: bool = True) -> Path:
    """``root/runs/{A,B,C}`` (+ a failed run ``F`` without steps)."""
    for rid, spec in RUNS.items():
        write_run(root / "runs" / rid, rid, *spec)
    if failed:
        (root / "runs" / "F").mkdir(parents=True)
        (root / "runs" / "F" / "run.json").write_text(json.dumps({
            "scenario": "s", "method": "m2", "seed": 1, "status": "failed",
            "error": "RuntimeError: boom", "batch": {"run_id": "F", "scenario": "s"}}))
    return root


# --- a traffic batch: scenario "road", methods time-scale / sumo, seeds 0 / 1 ---------------
#
# 40 steps of 0.1 s, rules ``r1`` and ``red_light``; a straight two-lane road network
# ``road.net.xml`` (+ an internal lane and a far-away edge that must not be drawn).
#
# * ``P0`` time-scale s0: speed 10 x10, 0 x10, 5 x10, 0 x5, 5 x5 (2 stops, 1.5 s stopped),
#   y = -1.6, ``planned`` every 5th step with plan_ms 20 + i (else 0), red_light 0.5 at
#   steps 12-14, compile_s 3.5, run.json ``network`` relative to the run directory
# * ``P1`` time-scale s1: an older run without ``planned``: plan_ms 30 every 4th step, else
#   0; speed 10, a swerve y = -1.6 + 3.2 sin(pi (i - 15) / 10) for i in 15..25, compile_s
#   4.5, run.json ``network`` absolute
# * ``S0`` sumo s0: speed 10, collision at steps 20-22 (r1 = 1 there), stopped from step 23;
#   tripinfo duration 12.3, timeLoss 4.56; network only through its scenario file
# * ``S1`` sumo s1: speed 10; tripinfo duration 8.0, timeLoss 0.25

TRAFFIC_RULES = ["r1", "red_light"]
N_TRAFFIC = 40
NET_XML = """<net version="1.20">
  <edge id=":j_0" function="internal"><lane id=":j_0_0" index="0" speed="13.9" length="5"
    width="3.2" shape="200,-1.6 205,-1.6"/></edge>
  <edge id="E0" from="a" to="b"><lane id="E0_0" index="0" speed="13.9" length="200"
    width="3.2" shape="0,-1.6 200,-1.6"/></edge>
  <edge id="-E0" from="b" to="a"><lane id="-E0_0" index="0" speed="13.9" length="200"
    width="3.2" shape="200,1.6 0,1.6"/></edge>
  <edge id="far" from="c" to="d"><lane id="far_0" index="0" speed="13.9" length="100"
    width="3.2" shape="0,500 100,500"/></edge>
</net>
"""


def traffic_profiles() -> dict[str, dict]:
    """The per-run columns of the traffic batch (see above), by run id."""
    n, i = N_TRAFFIC, np.arange(N_TRAFFIC)
    ten = np.full(n, 10.0)
    swerve = np.where((i >= 15) & (i <= 25), 3.2 * np.sin(np.pi * (i - 15) / 10), 0.0)
    return {
        "P0": dict(method="time-scale", seed=0,
                   speed=np.r_[[10.0] * 10, [0.0] * 10, [5.0] * 10, [0.0] * 5, [5.0] * 5],
                   y=np.full(n, -1.6), plan_ms=np.where(i % 5 == 0, 20.0 + i, 0.0),
                   planned=i % 5 == 0, red_light=np.where((i >= 12) & (i <= 14), 0.5, 0.0),
                   coll=np.zeros(n, bool), extra={"compile_s": 3.5,
                                                  "network": "../../road.net.xml"}),
        "P1": dict(method="time-scale", seed=1, speed=ten, y=-1.6 + swerve,
                   plan_ms=np.where(i % 4 == 0, 30.0, 0.0), planned=None,
                   red_light=np.zeros(n), coll=np.zeros(n, bool),
                   extra={"compile_s": 4.5, "network": "ABS"}),
        "S0": dict(method="sumo", seed=0, speed=np.where(i >= 23, 0.0, 10.0),
                   y=np.full(n, -1.6), plan_ms=np.zeros(n), planned=None,
                   red_light=np.zeros(n), coll=(i >= 20) & (i <= 22),
                   extra={"tripinfo": {"duration": 12.3, "timeLoss": 4.56,
                                       "waitingTime": 1.7, "waitingCount": 1}}),
        "S1": dict(method="sumo", seed=1, speed=ten, y=np.full(n, -1.6), plan_ms=np.zeros(n),
                   planned=None, red_light=np.zeros(n), coll=np.zeros(n, bool),
                   extra={"tripinfo": {"duration": 8.0, "timeLoss": 0.25,
                                       "waitingTime": 0.0, "waitingCount": 0}}),
    }


def make_traffic_batch(root: Path) -> Path:
    """``root/runs/{P0,P1,S0,S1}``, ``root/road.net.xml``, ``root/road.toml``."""
    (root / "runs").mkdir(parents=True)
    (root / "road.net.xml").write_text(NET_XML)
    (root / "road.toml").write_text('[scenario]\nname = "road"\nnetwork = "road.net.xml"\n')
    t = np.arange(N_TRAFFIC) * 0.1
    for rid, p in traffic_profiles().items():
        d = root / "runs" / rid
        d.mkdir()
        x = np.r_[0.0, np.cumsum(p["speed"][:-1] * 0.1)]
        cols = {"time": t, "x": x, "y": p["y"], "heading": np.zeros(N_TRAFFIC),
                "speed": p["speed"], "accel": np.zeros(N_TRAFFIC),
                "steer": np.zeros(N_TRAFFIC), "rank": np.where(p["coll"], 0, 2),
                "plan_ms": p["plan_ms"], "n_agents": np.ones(N_TRAFFIC, np.int64),
                "collision": p["coll"], "r1": p["coll"].astype(float),
                "red_light": p["red_light"]}
        if p["planned"] is not None:
            cols["planned"] = p["planned"]
        pd.DataFrame(cols).to_parquet(d / "steps.parquet", index=False)
        extra = dict(p["extra"])
        if extra.get("network") == "ABS":
            extra["network"] = str(root / "road.net.xml")
        meta = {"scenario": "road", "scenario_file": str(root / "road.toml"),
                "method": p["method"], "seed": p["seed"], "rules": TRAFFIC_RULES,
                "versions": {}, "end_reason": "time_limit", "status": "ok", "error": None,
                "summary": {}, "batch": {"run_id": rid, "scenario": "road", "params": {},
                                         "variant": ""}, **extra}
        (d / "run.json").write_text(json.dumps(meta))
    return root
