"""Planner contract: config from dicts, user rule modules, no recompiles, safe fallback,
evaluate_motion, determinism."""

from __future__ import annotations

import sys
import textwrap

import numpy as np
import pytest

from lexsumo.driving.cases import get_case, pedestrian, perceive
from lexsumo.driving.planner import Plan, Planner, PlannerConfig, window_lanes
from lexsumo.driving.rules.driving import PAPER_RULES
from lexsumo.driving.scene import MAX_AGENTS, EgoState, make_scene
from lexsumo.driving.starts import lane_follow_start

FAST = {"method": "time-scale", "starts": 2, "max_iter": 60}


@pytest.fixture(scope="module")
def planner() -> Planner:
    return Planner(PlannerConfig.from_dict(FAST))


def _scene(n_agents: int):
    case = get_case("jaywalker-infeasible")
    agents = [pedestrian(15.0 + 3.0 * i, -0.5 - 0.2 * i) for i in range(n_agents)]
    return perceive(case.__class__(case.name, case.ego0, tuple(agents)), case.ego0)


def test_config_defaults_and_dict_validation() -> None:
    cfg = PlannerConfig()
    assert cfg.method == "time-scale" and cfg.horizon == 1.5 and cfg.dt == 0.5
    assert cfg.steps == 3 and not cfg.warm_start
    assert [r["name"] for r in cfg.rules] == list(PAPER_RULES)
    cfg = PlannerConfig.from_dict({"vehicle": {"mass": 1200.0}, "rules": [{"name": "progress"}]})
    assert cfg.vehicle.mass == 1200.0 and cfg.rules == ({"name": "progress"},)
    with pytest.raises(ValueError, match=r"unknown key 'horizn'.*valid keys: method"):
        PlannerConfig.from_dict({"horizn": 2.0})
    with pytest.raises(ValueError, match="planner.horizon: expected a multiple of dt"):
        PlannerConfig(horizon=1.2, dt=0.5)
    with pytest.raises(ValueError, match="planner.method"):
        PlannerConfig(method="gradient")
    with pytest.raises(ValueError, match="planner.starts"):
        PlannerConfig(starts=0)
    with pytest.raises(ValueError, match="vehicle: unknown key"):
        PlannerConfig.from_dict({"vehicle": {"wheels": 4}})
    with pytest.raises(ValueError, match="unknown rule 'no_such_rule'"):
        Planner({"rules": [{"name": "no_such_rule"}]})
    with pytest.raises(ValueError, match="planner.rule_modules: cannot import"):
        Planner({"rule_modules": ["no_such_module_xyz"]})


def test_user_rule_module_is_imported_and_its_rule_planned_with(tmp_path, monkeypatch) -> None:
    mod = tmp_path / "my_rules_mod.py"
    mod.write_text(textwrap.dedent("""
        import jax.numpy as jnp
        from lexsumo import register_rule

        def stay_left(min_y=1.0):
            def fn(states, times, scene):
                g = jnp.maximum(0.0, min_y - states[:, 1])
                return jnp.sum(g * g)
            return fn

        register_rule("stay_left", stay_left, replace=True)
    """))
    monkeypatch.syspath_prepend(str(tmp_path))
    try:
        p = Planner({**FAST, "rule_modules": ["my_rules_mod"],
                     "rules": [{"name": "stay_left", "min_y": 0.5}, {"name": "progress"}]})
        plan = p.plan(perceive(get_case("post-overtake"), EgoState(0.0, 0.0, 0.0, 8.0)))
    finally:
        sys.modules.pop("my_rules_mod", None)
    assert p.rule_names == ("stay_left", "progress")
    assert plan.violations["stay_left"] < 0.5  # it steered left although progress pulls right
    assert plan.states[-1, 1] > 0.3


def test_plan_contract_and_determinism(planner: Planner) -> None:
    scene = _scene(1)
    a, b = planner.plan(scene), planner.plan(scene)
    assert isinstance(a, Plan)
    assert a.u.shape == (3, 2) and a.states.shape == (4, 4)
    assert list(a.violations) == list(PAPER_RULES)
    assert all(np.isfinite(v) and v >= 0 for v in a.violations.values())
    assert a.rank == planner.rank(a.violations)
    assert not a.fallback and a.reason == "" and a.plan_ms > 0 and a.iterations > 0
    np.testing.assert_array_equal(a.u, b.u)
    lo, hi = planner.lo.reshape(3, 2), planner.hi.reshape(3, 2)
    assert np.all(a.u >= lo) and np.all(a.u <= hi)
    np.testing.assert_allclose(a.states[0], [0.0, 0.0, 0.0, float(scene.ego_v)])


def test_one_start_is_solved_not_a_fallback() -> None:
    """One start is the brake row of build_starts; the solver took it as a row (1, n)
    and refused it, so every 1-start plan was the braking fallback."""
    one = Planner(PlannerConfig.from_dict({**FAST, "starts": 1}))
    plan = one.plan(_scene(0))
    assert not plan.fallback, plan.reason
    assert plan.iterations > 0 and plan.rank == one.rank(plan.violations)
    assert np.max(plan.u[:, 0]) > one.config.vehicle.a_min  # free road: not braking


def test_threads_do_not_change_the_plan(monkeypatch) -> None:
    """The starts solved on 2 threads give the plan of one thread; the default comes
    from $LEXSUMO_THREADS (batch workers: 1), else the CPUs available."""
    scene = _scene(3)
    cfg = PlannerConfig.from_dict({**FAST, "starts": 4})
    one, two = (Planner(cfg.replace(threads=n)) for n in (1, 2))
    a, b = one.plan(scene), two.plan(scene)
    assert two.solver.threads == 2 and one.solver.threads == 1
    np.testing.assert_array_equal(a.u, b.u)
    assert a.violations == b.violations and a.rank == b.rank
    monkeypatch.setenv("LEXSUMO_THREADS", "1")
    assert PlannerConfig().n_threads == 1 and PlannerConfig(threads=3).n_threads == 3
    monkeypatch.setenv("LEXSUMO_THREADS", "x")
    with pytest.raises(ValueError, match=r"\$LEXSUMO_THREADS: expected an integer >= 1"):
        PlannerConfig().n_threads  # noqa: B018
    with pytest.raises(ValueError, match="planner.threads: expected an integer >= 1"):
        PlannerConfig(threads=0)


def test_agents_coming_and_going_never_recompile(planner: Planner) -> None:
    planner.plan(_scene(1))
    traces = planner.solver.n_traces
    for n in (0, 3, MAX_AGENTS):
        plan = planner.plan(_scene(n))
        assert np.isfinite(plan.u).all()
    assert planner.solver.n_traces == traces


def test_lanes_coming_and_going_never_recompile() -> None:
    """The number of lane-following starts changes with the lanes near the ego; on one
    thread (batch workers) each new number was a recompile of the whole solve (11-14 s
    per plan on the wheel's grid6)."""
    p = Planner(PlannerConfig.from_dict({**FAST, "starts": 4, "threads": 1}))
    case = get_case("post-overtake")
    for y in (0.0, 1.75, 3.5, 30.0):  # in a lane, between them, off every lane
        plan = p.plan(perceive(case, EgoState(0.0, y, 0.0, 8.0)))
        assert np.isfinite(plan.u).all() and not plan.fallback
    assert p.solver.n_traces == 1


def test_solver_failure_returns_a_finite_braking_fallback(monkeypatch, planner: Planner) -> None:
    scene = _scene(1)

    def broken(*args, **kwargs):
        raise FloatingPointError("boom")

    monkeypatch.setattr(planner, "solver", broken)
    plan = planner.plan(scene)
    assert plan.fallback and "boom" in plan.reason
    np.testing.assert_array_equal(plan.u, [[planner.config.vehicle.a_min, 0.0]] * 3)
    assert np.isfinite(plan.states).all() and plan.states[-1, 3] < plan.states[0, 3]
    assert all(np.isfinite(v) for v in plan.violations.values())


def test_non_finite_rule_falls_back_and_reports_finite_numbers(tmp_path, monkeypatch) -> None:
    from lexsumo import register_rule

    def nan_rule():
        return lambda states, times, scene: states[0, 0] * float("nan")

    register_rule("always_nan_test", nan_rule, replace=True)
    p = Planner({**FAST, "rules": [{"name": "always_nan_test"}, {"name": "progress"}]})
    plan = p.plan(_scene(0))
    assert plan.fallback and "non-finite" in plan.reason
    assert all(np.isfinite(v) for v in plan.violations.values())
    assert np.isfinite(plan.u).all() and np.isfinite(plan.states).all()


def test_evaluate_motion_scores_an_executed_step(planner: Planner) -> None:
    scene = _scene(1)
    t = np.linspace(0.0, 0.5, 6)
    into_ped = np.stack([9.0 + 4.0 * t, -0.5 + 0 * t, 0 * t, 0 * t + 4.0], 1)
    ok = np.stack([13.8 * t, 0 * t, 0 * t, 0 * t + 13.8], 1)
    bad = planner.evaluate_motion(scene, into_ped, 0.1)
    good = planner.evaluate_motion(scene, ok, 0.1)
    assert list(bad) == list(PAPER_RULES)
    assert bad["avoid_collision"] > 0 and good["avoid_collision"] == 0.0
    assert good["drivable_area"] == good["speed_limit"] == good["lane_centering"] == 0.0
    assert good["progress"] > 0
    with pytest.raises(ValueError, match="states: expected shape"):
        planner.evaluate_motion(scene, np.zeros((3, 3)), 0.1)
    with pytest.raises(ValueError, match="dt: expected"):
        planner.evaluate_motion(scene, ok, 0.0)
    # a scene already seen is not checked again; any other scene is
    with pytest.raises(ValueError, match="scene.agent_xy"):
        planner.evaluate_motion(scene._replace(agent_xy=np.full((16, 2), np.inf)), ok, 0.1)
    planner.plan(scene)
    with pytest.raises(ValueError, match="scene.agent_xy"):
        planner.plan(scene._replace(agent_xy=np.full((16, 2), np.inf)))


def test_window_lanes_keeps_the_geometry_near_the_ego() -> None:
    xs = np.linspace(-100.0, 400.0, 24)
    lane = {"xy": np.stack([xs, 0.5 + 0.01 * xs], 1), "width": 3.5, "ok": 1.0, "speed": 10.0}
    sc = make_scene([lane], [], (100.0, 0.0), 10.0)
    w = window_lanes(sc, 30.0, 9)
    assert w.lane_xy.shape == (sc.lane_xy.shape[0], 9, 2)
    pts = w.lane_xy[0]
    np.testing.assert_allclose(pts[:, 1], 0.5 + 0.01 * pts[:, 0], atol=1e-9)  # on the lane
    s = np.concatenate([[0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    np.testing.assert_allclose(s[-1], 60.0, rtol=1e-9)  # ±30 m of arc around the ego
    assert pts[0, 0] < 0 < pts[-1, 0]


def test_plan_rejects_a_non_scene(planner: Planner) -> None:
    with pytest.raises(ValueError, match="scene: expected a lexsumo.driving.scene.Scene"):
        planner.plan({"lanes": []})


def test_rule_scale_multiplies_the_violation() -> None:
    base = Planner({**FAST, "rules": [{"name": "progress"}]})
    scaled = Planner({**FAST, "rules": [{"name": "progress", "scale": 0.1}]})
    scene = _scene(0)
    st = np.tile([0.0, 0.0, 0.0, 10.0], (3, 1))
    v1 = base.evaluate_motion(scene, st, 0.1)["progress"]
    v2 = scaled.evaluate_motion(scene, st, 0.1)["progress"]
    np.testing.assert_allclose(v2, 0.1 * v1, rtol=1e-12)
    with pytest.raises(ValueError, match="scale: expected a number > 0"):
        Planner({"rules": [{"name": "progress", "scale": 0.0}]})


def test_starts_brake_follow_lanes_then_the_shifted_plan_warm_start_puts_it_first() -> None:
    from lexsumo.driving.starts import shift_plan

    planner = Planner(PlannerConfig.from_dict({**FAST, "starts": 4}))

    seen = []
    real = planner.solver

    def recording(x0, *args, **kwargs):
        seen.append(np.array(x0))
        return real(x0, *args, **kwargs)

    scene = _scene(1)
    planner.solver = recording
    try:
        first = planner.plan(scene)
        second = planner.plan(scene)  # cold: braking first, the shifted plan among the starts
        object.__setattr__(planner.config, "warm_start", True)
        planner.plan(scene)
    finally:
        object.__setattr__(planner.config, "warm_start", False)
        planner.solver = real
    brake = np.tile([planner.config.vehicle.a_min, 0.0], 3)
    follow = lane_follow_start(planner._local(scene), 0.5, 3, planner.config.vehicle)
    np.testing.assert_array_equal(seen[0][0], brake)
    np.testing.assert_array_equal(seen[0][1], follow)  # the nearest route lane
    assert not any(np.allclose(x, shift_plan(first.u, 3)) for x in seen[0])  # no plan yet
    np.testing.assert_array_equal(seen[1][0], brake)
    assert any(np.allclose(x, shift_plan(first.u, 3)) for x in seen[1])
    np.testing.assert_array_equal(seen[2][0], second.u.ravel())
    assert all(len(x) <= planner.config.starts for x in seen)


def test_lane_following_start_steers_along_a_curve_at_the_lane_speed() -> None:
    from lexsumo.driving.dynamics import rollout

    R, v = 250.0, 18.0
    phi = np.linspace(-10.0, 40.0, 24) / R
    lane = {"xy": np.stack([R * np.sin(phi), R - R * np.cos(phi)], 1), "width": 3.5,
            "ok": 1.0, "speed": 22.2}
    right = dict(lane, xy=np.stack([R * np.sin(phi), -R * np.sin(phi)], 1), ok=0.0)
    scene = make_scene([right, lane], [], (60.0, 7.0), v)  # the route lane is lane 1
    p = PlannerConfig().vehicle
    u = lane_follow_start(scene, 0.5, 3, p)
    st = np.asarray(rollout(np.array([0.0, 0.0, 0.0, v]), u, 0.5, p))
    lateral = np.hypot(st[:, 0], st[:, 1] - R) - R
    assert np.all(np.abs(lateral) < 0.15), lateral  # on the curve (straight: 1.7 m off)
    assert np.all(u[1::2] > 0.005) and st[-1, 3] > v  # steering left, speeding up
    assert st[-1, 3] <= p.v_max + 1e-9
    np.testing.assert_array_equal(  # no lane at all: brake straight
        lane_follow_start(make_scene([], [], (10.0, 0.0), v), 0.5, 3, p), np.tile([-6.0, 0.0], 3))


def test_a_sidewalk_walker_does_not_stop_the_ego_a_walker_in_the_lane_does(planner) -> None:
    case = get_case("post-overtake")
    ego = EgoState(0.0, 0.0, 0.0, 10.0)

    def plan_with(y: float):
        walker = dict(pedestrian(12.0, y), vel=(1.4, 0.0), heading=0.0)
        return planner.plan(perceive(case.__class__(case.name, ego, (walker,)), ego))

    side = plan_with(-3.2)  # sidewalk, 3.2 m right of the lane centre
    assert side.violations["avoid_collision"] == 0.0
    assert side.rank >= 4 and side.states[-1, 3] > 9.5  # keeps its speed, in lane
    assert abs(side.states[-1, 1]) < 0.2
    lane = plan_with(-0.5)  # in the lane: the 2 m safety distance holds, the ego reacts
    assert lane.states[-1, 3] < 8.0 or abs(lane.states[-1, 1]) > 1.0


def test_a_list_entry_in_rules_is_one_level_of_equal_priority() -> None:
    cfg = PlannerConfig.from_dict({**FAST, "rules": [
        {"name": "avoid_collision"}, [{"name": "drivable_area"}, {"name": "lane_centering"}],
        {"name": "progress"}]})
    assert [r["name"] for r in cfg.rule_specs] == [
        "avoid_collision", "drivable_area", "lane_centering", "progress"]
    assert cfg.rule_levels == ((0,), (1, 2), (3,))
    p = Planner(cfg)
    assert p.rule_names == ("avoid_collision", "drivable_area", "lane_centering", "progress")
    assert p.rulebook.levels == ((0,), (1, 2), (3,))
    # ego in the oncoming lane: drivable_area and lane_centering are summed in level 1
    v = {"avoid_collision": 0.0, "drivable_area": 0.0, "lane_centering": 2e-6, "progress": 9.0}
    assert p.rank(v) == 1
    plan = p.plan(perceive(get_case("post-overtake"), get_case("post-overtake").ego0))
    assert set(plan.violations) == set(p.rule_names) and np.isfinite(plan.u).all()
    with pytest.raises(ValueError, match=r"planner.rules\[1\]: an empty list"):
        PlannerConfig(rules=[{"name": "progress"}, []])
    with pytest.raises(ValueError, match=r"planner.rules\[0\]: expected a table"):
        PlannerConfig(rules=[[{"name": "progress"}, "speed_limit"]])
    with pytest.raises(ValueError, match="duplicate rule names"):
        Planner({"rules": [[{"name": "progress"}, {"name": "progress"}]]})
