"""One SUMO step's reads for perception, so that a Scene can be built in another process.

:class:`SnapshotReader` (in the process that runs SUMO) makes, after each SUMO step,
every call :class:`lexsumo.sumo.perceive.Perception` may make in that step (with
``lane_choice`` off: the ``sumo`` method) and returns the results as a plain dict;
static results (a light's controlled links, an internal lane's foes and links) are read
once, the first time their id appears, and shipped once. :class:`ReplaySumo` (in the
other process) answers those calls from the dicts: the same ``sumo.vehicle.getX(id)``
interface, so Perception runs unchanged on it and builds the same Scene.

A call the snapshot lacks raises :class:`SnapshotMiss`, a ``BaseException`` on purpose:
Perception catches ``Exception`` around SUMO reads that fail off the road network, and a
missing read must not pass for one of those.
"""

from __future__ import annotations

import types
from typing import Any

__all__ = ["ReplaySumo", "SnapshotMiss", "SnapshotReader", "constants_of"]

#: the per-step reads of the ego (vehicle domain): ``sumo.vehicle.<name>(ego_id)``
EGO_CALLS = ("getContextSubscriptionResults", "getBestLanes", "getLanePosition",
             "getLaneID", "getNextTLS", "getNextLinks")


class SnapshotMiss(BaseException):
    """Perception asked for a SUMO read the snapshot does not hold (a lexsumo bug)."""


class _Raised:
    """A read that raised in SUMO (e.g. ``getBestLanes`` off the road network)."""

    def __init__(self, message: str) -> None:
        self.message = message


def constants_of(sumo: Any) -> types.SimpleNamespace:
    """The module's constants (``sumo.constants``) as a picklable namespace."""
    tc = sumo.constants
    return types.SimpleNamespace(**{k: getattr(tc, k) for k in dir(tc)
                                    if k.isupper() and isinstance(getattr(tc, k), (int, float))})


def _call(fn: Any, *args: Any) -> Any:
    try:
        return fn(*args)
    except Exception as exc:  # noqa: BLE001 - replayed as the same failure
        return _Raised(f"{type(exc).__name__}: {exc}")


class SnapshotReader:
    """Reads the snapshots of ego ``ego_id`` from a running SUMO (libsumo / traci)."""

    def __init__(self, sumo: Any, ego_id: str) -> None:
        self.sumo, self.ego_id = sumo, ego_id
        self._tls: list[str] = []  # every light the ego has had ahead (Perception's memory)
        self._sent: set[tuple[str, str]] = set()  # internal lanes' static reads shipped
        self._ego_calls = [(name, getattr(sumo.vehicle, name)) for name in EGO_CALLS]

    def read(self) -> dict[str, Any]:
        """This step's reads: ``{"ego": {call: result}, "tls": {id: state},
        "static": {(call, id): result}}`` (static: only those not shipped before)."""
        sumo, ego_id = self.sumo, self.ego_id
        try:  # one handler for the usual step (this runs at every SUMO step)
            ego = {name: f(ego_id) for name, f in self._ego_calls}
        except Exception:  # noqa: BLE001 - read again, each failure kept for the replay
            ego = {name: _call(f, ego_id) for name, f in self._ego_calls}
        static: dict[tuple[str, str], Any] = {}
        tls, links, cur = ego["getNextTLS"], ego["getNextLinks"], ego["getLaneID"]
        if tls and not isinstance(tls, _Raised):
            for row in tls:
                if row[0] not in self._tls:
                    self._tls.append(row[0])
                    static[("trafficlight.getControlledLinks", row[0])] = _call(
                        sumo.trafficlight.getControlledLinks, row[0])
        if links and not isinstance(links, _Raised):
            for lk in links[:2]:
                if lk[4] and ("lane.getInternalFoes", lk[4]) not in self._sent:
                    self._sent.add(("lane.getInternalFoes", lk[4]))
                    static[("lane.getInternalFoes", lk[4])] = _call(sumo.lane.getInternalFoes,
                                                                    lk[4])
        if isinstance(cur, str) and cur[:1] == ":" and ("lane.getLinks", cur) not in self._sent:
            self._sent.add(("lane.getLinks", cur))
            static[("lane.getLinks", cur)] = _call(sumo.lane.getLinks, cur)
        state = sumo.trafficlight.getRedYellowGreenState
        return {"ego": ego, "tls": {tid: _call(state, tid) for tid in self._tls},
                "static": static}


class _Domain:
    """One domain (``vehicle``, ``lane``, ``trafficlight``) of :class:`ReplaySumo`."""

    def __init__(self, replay: ReplaySumo, name: str) -> None:
        self._replay, self._name = replay, name

    def __getattr__(self, call: str) -> Any:
        return lambda key: self._replay.answer(self._name, call, key)


class ReplaySumo:
    """The reads of one snapshot at a time, as a SUMO module (see the module doc)."""

    def __init__(self, constants: types.SimpleNamespace, ego_id: str) -> None:
        self.constants, self.ego_id = constants, ego_id
        self.vehicle = _Domain(self, "vehicle")
        self.lane = _Domain(self, "lane")
        self.trafficlight = _Domain(self, "trafficlight")
        self._snap: dict[str, Any] = {"ego": {}, "tls": {}}
        self._static: dict[tuple[str, str], Any] = {}

    def load(self, snap: dict[str, Any]) -> None:
        """Answer from ``snap`` (a :meth:`SnapshotReader.read`) from now on."""
        self._snap = snap
        self._static.update(snap["static"])

    def answer(self, domain: str, call: str, key: str) -> Any:
        """The result of ``sumo.<domain>.<call>(key)`` in the loaded snapshot."""
        if domain == "vehicle" and key == self.ego_id and call in self._snap["ego"]:
            out = self._snap["ego"][call]
        elif domain == "trafficlight" and call == "getRedYellowGreenState" \
                and key in self._snap["tls"]:
            out = self._snap["tls"][key]
        elif (f"{domain}.{call}", key) in self._static:
            out = self._static[(f"{domain}.{call}", key)]
        else:
            raise SnapshotMiss(f"sumo.{domain}.{call}({key!r}) is not in the snapshot")
        if isinstance(out, _Raised):
            raise RuntimeError(out.message)
        return out
