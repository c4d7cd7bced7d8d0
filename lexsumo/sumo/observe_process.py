"""The ``sumo`` method's perception and rules in a second process, beside SUMO's steps.

With ``method="sumo"`` nothing lexsumo computes goes back into SUMO, so the Scene, the
footprint check, the rules and the records of an observed step need not be done before
SUMO's next step. ``EgoController(observe_process=True)`` keeps in its own process only
SUMO's steps and reads (the ego's pose, SUMO's collisions and faults, the route upkeep,
scripted pedestrians, and one :class:`lexsumo.sumo.snapshot.SnapshotReader` read per
step) and sends each step to a worker process (:mod:`lexsumo.sumo.observe_worker`),
which runs the same :func:`lexsumo.sumo.observer.observe_pose` on a
:class:`lexsumo.sumo.snapshot.ReplaySumo` of that step. libsumo holds the GIL through
``simulationStep``, so a thread could not overlap it; the worker runs on another core.

The records are the same as in one process (``tests/sumo/test_observe_process.py``
compares steps.parquet). ``step()`` returns a :class:`RemoteRecord` at once; reading
any of its fields waits for the worker to have scored that step (the run loop reads
rows ``DRAIN_EVERY`` steps behind, so it does not wait until the run's end). A failure
in the worker is raised at that read.

Protocol (a socket pair, ``multiprocessing.connection`` framing; request / reply only,
so neither side blocks on a full pipe while the other sends):

* ``("init", setup, snapshot)`` -> ``("ready", route arc length)``
* ``("steps", [(t, pose, collided, snapshot, route), ...])``, no reply
* ``("sync", need)`` -> ``("records", ([StepRecord, ...], route arc length))`` or
  ``("error", exc)``
* ``("close", need)`` -> as ``sync``, then the worker exits
"""

from __future__ import annotations

import math
import os
import socket
import subprocess
import sys
import time
from multiprocessing.connection import Connection
from typing import Any

import numpy as np

from lexsumo.driving.planner_config import SINGLE_THREAD_ENV
from lexsumo.schema import StepRecord

__all__ = ["ObserveProcess", "RemoteObserver", "RemoteRecord"]

SEND_EVERY = 10  # observed steps per message: each wakes the worker (in a VM, costly)
ROUTE_BOUND = 2.0  # the route's arc length grows at most this many times the distance
# travelled (a point moving around a bend's inside projects faster), plus ROUTE_MARGIN m
# (the projection's small jumps at a kink's inside)
ROUTE_MARGIN = 10.0
TRACK_BEYOND = 200.0  # m: tracking stops with more than EXTEND_AHEAD + this ahead (each
# re-entry waits for the worker; an extension by straightest successors adds ~EXTEND_AHEAD)


class RemoteObserver:
    """An ``EgoController``'s observed steps through an :class:`ObserveProcess`: what
    stays in SUMO's process of :func:`lexsumo.sumo.observer.observe_step`."""

    def __init__(self, ctrl: Any) -> None:
        from lexsumo.sumo.snapshot import SnapshotReader

        self.ctrl, self.proc = ctrl, ObserveProcess()
        self.reader = SnapshotReader(ctrl.sumo, ctrl.ego_id)
        self._route: tuple | None = None  # the extended route, sent with the next step
        self._seen = 0
        self._xy = (0.0, 0.0)  # the pose (x, y) m at the last route sync ...
        self._travel = 0.0  # ... and the distance m travelled since
        self._tracking = False  # projecting the route here, as the worker does

    @classmethod
    def start(cls, ctrl: Any) -> RemoteObserver | None:
        """One for ``ctrl`` if its planner can be rebuilt in the worker (lexsumo's
        Planner from its config), else None (observed in this process)."""
        from lexsumo.driving.planner import Planner

        return cls(ctrl) if type(ctrl.planner) is Planner else None

    def takeover(self, t: float) -> None:
        """The worker's takeover at ``t`` s (its perception and compile: ``compile_s``)."""
        from lexsumo.sumo.snapshot import constants_of

        c = self.ctrl
        t0 = time.perf_counter()
        r = c.route
        setup = {"network": c.network, "constants": constants_of(c.sumo), "ego_id": c.ego_id,
                 "route": (list(r.edges), r.lane_k, r.vclass, r._last_s),
                 "size": (c.length, c.width), "radius": c.radius, "vclass": c.vclass,
                 "horizon": c.perception.horizon, "stop_walls": c.perception.stop_walls,
                 "areas": c.perception.areas, "planner": c.planner.config,
                 "params": c.params, "state": tuple(c.state), "t": t, "dt": c.dt}
        r._last_s = self.proc.takeover(setup, self.reader.read())
        self._xy = (float(c.state.x), float(c.state.y))
        c.compile_s = time.perf_counter() - t0

    def route_changed(self) -> None:
        """The controller extended its route: the worker's follows before its next step."""
        r = self.ctrl.route
        self._route = (list(r.edges), r.lane_k, r.vclass, r._last_s)

    def step(self, t: float) -> RemoteRecord | None:
        """One observed step at ``t`` s (see :func:`lexsumo.sumo.observer.observe_step`)."""
        c = self.ctrl
        st = c.link.pose()
        if st is None:
            c.finished, c.end_reason = True, "arrived"
            return None
        rec = self.proc.step(t, st, c.link.collided(), self.reader.read(), self._route,
                             self._seen > 0)
        self._route, self._seen = None, self._seen + 1
        c.state = st
        c._update_jaywalkers(t, st)
        if c.extend_route:
            self._route_upkeep(st.x, st.y)
        return rec

    def _route_upkeep(self, x: float, y: float) -> None:
        """The route extension of :func:`lexsumo.sumo.observer.observe_step`, on the
        worker's route arc length (``route._last_s``, which the extension reads), for
        the ego at ``(x, y)`` m.

        Far from the route's end (an upper bound of the worker's arc length, from the
        distance travelled since it was last known, is more than ``EXTEND_AHEAD`` +
        ``ROUTE_MARGIN`` m before it) the extension cannot be due and nothing is done
        (plain floats: this runs at every SUMO step). Nearer, the worker is waited for
        once, and from then on the route is projected here at every step as the
        worker's perception does it (the same projections from the same state: the
        same arc lengths), until an extension leaves the route's end more than
        ``EXTEND_AHEAD + TRACK_BEYOND`` m ahead."""
        from lexsumo.sumo.egolink import EXTEND_AHEAD

        c, r = self.ctrl, self.ctrl.route
        if self._tracking:
            r.project(np.array([x, y]))
        else:
            self._travel += math.hypot(x - self._xy[0], y - self._xy[1])
            self._xy = (x, y)
            bound = r._last_s + ROUTE_BOUND * self._travel + ROUTE_MARGIN
            if r.length - bound >= EXTEND_AHEAD:
                return
            r._last_s = self.proc.route_s()  # the worker's, as the extension reads it
            self._tracking = True
        c._maybe_extend()
        r = c.route
        if r.length - r._last_s >= EXTEND_AHEAD + TRACK_BEYOND:
            self._tracking, self._xy, self._travel = False, (x, y), 0.0

    def close(self) -> None:
        self.proc.close()


class RemoteRecord:
    """The record of observed step ``index``, filled in by the worker when first read."""

    __slots__ = ("_owner", "_index", "_rec")

    def __init__(self, owner: ObserveProcess, index: int) -> None:
        self._owner, self._index, self._rec = owner, index, None

    def __getattr__(self, name: str) -> Any:
        if self._rec is None:
            self._rec = self._owner.record(self._index)
        return getattr(self._rec, name)


class ObserveProcess:
    """The main process's end: starts the worker at once (it imports while SUMO runs up
    to the takeover), sends it the takeover and every observed step."""

    def __init__(self) -> None:
        # a plain subprocess, not multiprocessing's spawn: that re-runs the user's script
        # (a plugin loop without ``if __name__ == "__main__"`` would start SUMO again)
        ours, theirs = socket.socketpair()
        env = {**os.environ, **SINGLE_THREAD_ENV}  # SUMO has the other core
        self._proc = subprocess.Popen(
            [sys.executable, "-m", "lexsumo.sumo.observe_worker", str(theirs.fileno())],
            pass_fds=(theirs.fileno(),), env=env, stdin=subprocess.DEVNULL)
        theirs.close()
        self._conn = Connection(ours.detach())
        self._done: list[StepRecord] = []
        self._steps: list[tuple] = []  # steps not sent yet
        self._last_s = 0.0  # the worker's route arc length at the last reply
        self._issued = 0
        self._error: BaseException | None = None
        self._open = True

    def takeover(self, setup: dict[str, Any], snapshot: dict[str, Any]) -> float:
        """Build the worker's Perception, planner rules and Observer (``setup``: see
        :meth:`RemoteObserver.takeover`) on the takeover snapshot and compile; the
        worker's route arc length m after that perception."""
        self._conn.send(("init", setup, snapshot))
        kind, value = self._recv()
        if kind == "error":
            self._open = False
            raise value
        self._last_s = float(value)
        return self._last_s

    def step(self, t: float, pose: Any, collided: bool, snapshot: dict[str, Any],
             route: tuple | None, expects_record: bool) -> RemoteRecord | None:
        """Send one observed step (``route``: the new route's (edges, lane_k, vclass,
        last_s) when it was extended after the previous step); its record's handle when
        the step completes one (not at the first)."""
        self._steps.append((t, tuple(pose), bool(collided), snapshot, route))
        if len(self._steps) >= SEND_EVERY:
            self._send_steps()
        if not expects_record:
            return None
        self._issued += 1
        return RemoteRecord(self, self._issued - 1)

    def _send_steps(self) -> None:
        steps, self._steps = self._steps, []
        if not self._open or not steps:
            return
        try:
            self._conn.send(("steps", steps))
        except OSError as exc:  # the worker died: raised at the next record read
            self._open = False
            self._error = RuntimeError(f"the observe worker process died ({exc})")

    def route_s(self) -> float:
        """The worker's route arc length m after every step sent (waits for it)."""
        self._sync("sync", -1)
        return self._last_s

    def record(self, index: int) -> StepRecord:
        """Record ``index`` (waits for the worker to have scored it)."""
        if index >= len(self._done) and self._open:
            self._sync("sync", index)
        if index < len(self._done):
            return self._done[index]
        raise self._error or RuntimeError("the observe worker ended before this step")

    def close(self) -> None:
        """Collect every record, stop the worker (a failure there is raised at the read
        of the first record it did not score)."""
        if self._open:
            try:
                self._sync("close", self._issued - 1)
            except BaseException as exc:  # noqa: BLE001 - kept for the record reads
                self._error = self._error or exc
            self._open = False
        try:
            self._proc.wait(timeout=10.0)
        except subprocess.TimeoutExpired:
            self._proc.kill()
            self._proc.wait()
        self._conn.close()

    def _sync(self, kind: str, index: int) -> None:
        """Wait for the worker's scored records; the rules of a partly filled batch are
        scored now only if record ``index`` is in it (as a read of a queued record does
        in one process: the same batches, the same floats)."""
        self._send_steps()
        if not self._open:
            raise self._error or RuntimeError("the observe worker has stopped")
        self._conn.send((kind, index - len(self._done)))
        reply, value = self._recv()
        if reply == "error":
            self._open = False
            self._error = value
            raise value
        records, self._last_s = value
        self._done += records
        if kind == "close":
            self._open = False

    def _recv(self) -> tuple[str, Any]:
        try:
            return self._conn.recv()
        except (EOFError, OSError) as exc:
            self._open = False
            raise RuntimeError(f"the observe worker process died "
                               f"(exit code {self._proc.poll()})") from exc
