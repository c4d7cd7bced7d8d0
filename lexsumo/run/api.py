"""The Python API of one closed-loop run: ``run_scenario`` and ``run_sumocfg``.

Both validate all their input first (a one-line ``ValueError``, nothing written), then
run ``lexsumo.run.loop.closed_loop`` and return the run.json content
(``lexsumo.schema.RunRecord.to_json``); the run directory gets steps.parquet, run.json
and fcd.xml.
"""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any

from lexsumo.run.loop import closed_loop
from lexsumo.run.spec import spec_from_scenario, spec_from_sumocfg

if TYPE_CHECKING:
    from lexsumo.driving.planner import PlannerConfig
    from lexsumo.run.scenario import Scenario

__all__ = ["run_scenario", "run_sumocfg"]


def run_scenario(scenario: str | os.PathLike | Scenario, *, method: str | None = None,
                 seed: int | None = None, out_dir: str | os.PathLike,
                 overrides: dict[str, Any] | None = None, quiet: bool = True,
                 progress: bool = False, gui: bool = False, replan_every: int | None = None,
                 hook: Any = None, planner: Any = None, fcd: str = "ego",
                 gui_delay_ms: float | None = None, observe_process: bool = False
                 ) -> dict[str, Any]:
    """Run one scenario (a TOML path or a loaded Scenario); returns the run.json content.

    ``method``: a planner method or ``"sumo"`` (SUMO drives; rules evaluated).
    ``seed``: SUMO ``--seed`` and planner seed (default: the scenario's).
    ``overrides``: dotted keys (``lexsumo.run.overrides.apply_overrides``).
    ``replan_every``: plan every k SUMO steps; None (default) = every planner step
    ``planner.dt`` (0.5 s, the paper's receding horizon: k = 5 at 0.1 s SUMO steps), with
    an immediate re-plan when the stored plan would break a rule above its rank.
    ``hook(t, sumo_module)``: called after each SUMO step (tests use it to inject faults).
    ``planner``: a prebuilt planner instead of one from the scenario's ``[planner]``.
    ``fcd``: ``"ego"`` (default, the ego only), ``"all"`` or ``"none"``;
    ``gui_delay_ms``: sumo-gui delay per step (with ``gui``); ``observe_process``: with
    ``method="sumo"``, perception and rules in a second process (the same records; faster
    from about 2000 steps: the worker takes ~1.5 s to start).
    """
    from lexsumo.run.overrides import apply_overrides
    from lexsumo.run.scenario import load_scenario

    scn = load_scenario(scenario) if isinstance(scenario, str | os.PathLike) else scenario
    if overrides:
        scn = apply_overrides(scn, overrides)
    spec = spec_from_scenario(scn, method, seed)
    return closed_loop(spec, out_dir=out_dir, quiet=quiet, progress=progress, gui=gui,
                       replan_every=replan_every, hook=hook, planner=planner, fcd=fcd,
                       gui_delay_ms=gui_delay_ms, observe_process=observe_process)


def run_sumocfg(cfg: str | os.PathLike, *, ego: str = "auto", begin: float = 0.0,
                duration: float = 60.0, method: str | None = None, seed: int | None = None,
                out_dir: str | os.PathLike,
                planner: PlannerConfig | dict[str, Any] | None = None,
                radius: float = 60.0, quiet: bool = True, progress: bool = False,
                gui: bool = False, replan_every: int | None = None, hook: Any = None,
                planner_obj: Any = None, sumo_args: list[str] | None = None,
                overrides: dict[str, Any] | None = None, fcd: str = "ego",
                gui_delay_ms: float | None = None, observe_process: bool = False
                ) -> dict[str, Any]:
    """Take over ``ego`` (an id or ``"auto"``) in an existing SUMO configuration.

    ``planner``: the planner settings (a ``[planner]``-style dict or a PlannerConfig);
    ``planner_obj``: a prebuilt planner instead. ``sumo_args``: more SUMO options
    (outputs resolved inside ``out_dir``); ``overrides``: ``--set`` keys
    (``lexsumo.run.spec.SUMOCFG_SET_KEYS``). ``seed`` None keeps the configuration's.
    ``observe_process``: as :func:`run_scenario`'s.
    """
    spec = spec_from_sumocfg(cfg, ego, begin, duration, method, seed, planner, radius,
                             sumo_args, overrides)
    return closed_loop(spec, out_dir=out_dir, quiet=quiet, progress=progress, gui=gui,
                       replan_every=replan_every, hook=hook, planner=planner_obj, fcd=fcd,
                       gui_delay_ms=gui_delay_ms, observe_process=observe_process)
