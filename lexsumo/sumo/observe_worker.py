"""The worker process of :mod:`lexsumo.sumo.observe_process` (``python -m`` this module
with the socket's file descriptor): one controller's Perception on a
:class:`lexsumo.sumo.snapshot.ReplaySumo`, its rules and its Observer."""

from __future__ import annotations

import dataclasses
import pickle
import sys
from multiprocessing.connection import Connection
from typing import Any

import numpy as np

from lexsumo.schema import StepRecord


def _plain(rec: Any) -> StepRecord:
    """A scored :class:`lexsumo.sumo.observer.DeferredRecord` as a plain StepRecord."""
    return StepRecord(**{f.name: getattr(rec, f.name) for f in dataclasses.fields(StepRecord)})


def _picklable(exc: BaseException) -> BaseException:
    try:
        pickle.dumps(exc)
        return exc
    except Exception:  # noqa: BLE001
        return RuntimeError(f"{type(exc).__name__}: {exc}")


class _Worker:
    """The worker's state: the Perception on a ReplaySumo, the rules, the Observer."""

    def __init__(self, setup: dict[str, Any], snapshot: dict[str, Any]) -> None:
        from lexsumo.driving.scene import EgoState
        from lexsumo.sumo.egolink import make_planner
        from lexsumo.sumo.network import load_network
        from lexsumo.sumo.observer import Observer, make_record
        from lexsumo.sumo.perceive import Perception
        from lexsumo.sumo.route import RoutePath, turn_a_lat
        from lexsumo.sumo.snapshot import ReplaySumo

        self.net = load_network(setup["network"])
        self.sumo = ReplaySumo(setup["constants"], setup["ego_id"])
        self.sumo.load(snapshot)
        self.route = RoutePath(self.net, *setup["route"][:3], last_s=setup["route"][3])
        self.size = setup["size"]
        per = self.perception = Perception(self.sumo, self.net, setup["ego_id"], self.route,
                                           setup["radius"], setup["vclass"], self.size,
                                           setup["horizon"], turn_a_lat(setup["planner"]))
        per.stop_walls, per.areas = setup["stop_walls"], setup["areas"]
        self.planner = make_planner(setup["planner"])
        self.observer = Observer(self.planner, setup["params"])
        rules = tuple(self.planner.rule_names)
        size = self.size
        self.record = lambda *a, **kw: make_record(rules, *a, size=size, **kw)
        self._route_cls, self._state_cls = RoutePath, EgoState
        # the controller's _compile, on the same Scene
        st = EgoState(*setup["state"])
        scene = per.perceive(st, setup["t"]).scene
        motion = np.zeros((2, 4))
        motion[:, 3] = st.v
        self.planner.evaluate_motion(scene, motion, setup["dt"])
        if hasattr(self.planner, "evaluate_motions"):
            self.planner.evaluate_motions([scene], motion[None], [setup["dt"]])
        self.pending: list[Any] = []

    def step(self, t: float, pose: tuple, collided: bool, snapshot: dict[str, Any],
             route: tuple | None) -> None:
        from lexsumo.sumo.observer import observe_pose

        self.sumo.load(snapshot)
        if route is not None:
            self.route = self._route_cls(self.net, *route[:3], last_s=route[3])
            self.perception.route = self.route
            self.perception.route_changed()
        rec = observe_pose(self.observer, self.perception, self.record, t,
                           self._state_cls(*pose), collided, self.size)
        if rec is not None:
            self.pending.append(rec)

    def records(self, need: int) -> list[StepRecord]:
        """The scored records not returned yet; the open batch is scored first if the
        ``need``-th of them (0-based) is not scored yet."""
        scored = [r for r in self.pending if object.__getattribute__(r, "_batch") is None]
        if need >= len(scored):
            self.observer.batch.flush()
            scored = self.pending
        out = [_plain(r) for r in scored]
        self.pending = self.pending[len(scored):]
        return out


def serve(conn: Any) -> None:
    """The worker process: serve one controller's messages until ``close``."""
    import lexsumo.driving.planner  # noqa: F401 - imported while SUMO runs to the takeover
    import lexsumo.sumo.perceive  # noqa: F401

    worker: _Worker | None = None
    error: BaseException | None = None
    while True:
        try:
            msg = conn.recv()
        except EOFError:
            return
        kind = msg[0]
        if kind == "steps":
            for step in msg[1] if error is None and worker is not None else ():
                try:
                    worker.step(*step)
                except BaseException as exc:  # noqa: BLE001 - reported at the next sync
                    error = _picklable(exc)
                    break
            continue
        if kind == "init":
            try:
                worker = _Worker(*msg[1:])
                conn.send(("ready", worker.route._last_s))
            except BaseException as exc:  # noqa: BLE001
                conn.send(("error", _picklable(exc)))
                return
            continue
        if error is None and worker is not None:
            try:
                conn.send(("records", (worker.records(msg[1]), worker.route._last_s)))
            except BaseException as exc:  # noqa: BLE001
                error = _picklable(exc)
        if error is not None:
            conn.send(("error", error))
        if kind == "close" or error is not None:
            return


if __name__ == "__main__":
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the main process's to handle;
    serve(Connection(int(sys.argv[1])))  # its end closes the socket, and this one returns
