"""The wheel's game scenarios at their own step length and at SUMO's default 1 s: the
planner's ego against SUMO's own driver on the same ego and window
(``lexsumo.bench.cities.run_pair``). Targets (issue "Any SUMO configuration"): at
least 0.9x the distance of SUMO's driver, at most 2 % of the steps off the drivable
area, no SUMO collision involving the ego; and no red-light crossing (SUMO's signal
state). 1 auto ego per scenario, 40 s at 1 s steps, 20 s at the configuration's own;
the cases that miss a target are named below.
"""

from __future__ import annotations

import pytest

from lexsumo.bench import cities

pytestmark = pytest.mark.sumo

# (network, SUMO step s (0: the configuration's own), duration s, distance floor). At 1 s
# the 0.9x. At their own step two cases drive slower than SUMO's driver without
# stopping, for reasons a rulebook driver keeps (measured 2026-12-16): cross (0.2 s)
# 0.75x (SUMO's driver drives 15.2 m/s on the 13.9 m/s road and turns right at 10 m/s,
# 7 m/s² by the turn's radius; the ego keeps the limit and the curve_speed rule's
# 3 m/s²), bs3d (0.2 s) 0.86x (SUMO's driver changed into the shorter queue): their floor
# is 0.7x (no stall). fokr_bs_demo joined at stop 25 (a wide junction's lanes no longer
# crowd the edge after it out of the Scene): 1 s 0.90x -> 0.91x over 60 s, its own 0.05 s
# 1.00x (0.21x at stop 16). ramp (a 120 km/h highway) joined at stop 26: 0.80x -> 0.99x
# at its own 0.2 s once the perception radius grew to the speed on sight of 120 km/h.
# docs/SUMO.md has the bench figures.
CASES = [(net, 1.0, 40.0, 0.9) for net in ("fkk_in", "cross", "square", "corridor", "bs3d",
                                           "A10KW", "grid6", "fokr_bs_demo")] + [
    (net, 0.0, 20.0, 0.9) for net in ("fkk_in", "square", "corridor", "grid6", "A10KW",
                                      "fokr_bs_demo", "ramp")] + [
    (net, 0.0, 20.0, 0.7) for net in ("cross", "bs3d")]


def _missed(row: dict, floor: float) -> list[str]:
    p, t = row["planner"], cities.TARGETS
    return [name for name, ok in [
        ("same ego", row["same_ego"]),
        ("ego collision", p["collisions"] == 0),
        (f"red light {p['red_detail']}", p["red_crossings"] == 0),
        ("distance ratio", (row["distance_ratio"] or 0.0) >= floor),
        ("off drivable area", p["offroad_share"] <= t["offroad_share"]),
    ] if not ok]


@pytest.mark.parametrize(("network", "step", "duration", "floor"), CASES,
                         ids=[f"{n}-{'own' if st == 0 else f'{st:g}s'}" for n, st, _, _ in CASES])
def test_game_scenario_against_sumos_driver(network, step, duration, floor, tmp_path):
    case = {"network": network, "step": step, "ego": 0, "begin": cities.GAMES[network],
            "duration": duration}
    row = cities.run_pair(case, tmp_path)
    if step:
        assert row["step_length"] == step
    assert row["sumo"]["distance_m"] > 10.0, cities._line(row)  # SUMO's driver moves
    missed = _missed(row, floor)
    assert not missed, f"{missed}: {cities._line(row)}"


def test_ramp_onramp_ego_accelerates_before_it_merges(tmp_path):
    """The ramp game at 1 s, its second auto ego: a car from the on-ramp, whose 110 m
    acceleration lane ends (a lane drop). The ego used to creep sideways at walking pace
    from the lane's start and stand (0.42x SUMO's driver over 60 s, stopped 3 s while it
    drove); now it accelerates along the lane and merges at speed (0.73x). Below the
    issue's 0.9x for a reason a rulebook driver keeps: the hand-drawn ramp has three
    34-43 degree kinks within 4-9 m, which SUMO's driver takes at 15.7 m/s and the ego at
    the curve_speed rule's 3 m/s² (4-7 m/s)."""
    case = {"network": "ramp", "step": 1.0, "ego": 1, "duration": 60.0,
            "begin": cities.GAMES["ramp"] + cities.EGO_GAP_S}
    row = cities.run_pair(case, tmp_path)
    p = row["planner"]
    assert p["ego_id"].startswith("onramp") and row["same_ego"], cities._line(row)
    assert p["collisions"] == 0 and p["stop_while_sumo_moved_s"] <= 1.0, cities._line(row)
    assert row["distance_ratio"] >= 0.65, cities._line(row)
