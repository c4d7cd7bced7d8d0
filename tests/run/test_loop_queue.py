"""The run loop reads records' rows DRAIN_EVERY steps behind SUMO (a second process's
newest records may not be scored yet), in order, and every one of them at the end."""

from __future__ import annotations

from types import SimpleNamespace

from lexsumo.run.loop import DRAIN_EVERY, _Outcome


class _Rec:
    """A record whose row read is counted (as a RemoteRecord's read waits)."""

    reads: list[int] = []

    def __init__(self, i: int) -> None:
        self.i = i
        self.timing = SimpleNamespace(perceive_ms=0.1, actuate_ms=0.2)
        self.planned = False

    def row(self) -> dict:
        _Rec.reads.append(self.i)
        return {"i": self.i}


def test_rows_are_read_a_window_behind_and_all_at_the_end():
    _Rec.reads = []
    out = _Outcome()
    n = 2 * DRAIN_EVERY + 17
    for i in range(n):
        out.add(_Rec(i), 1.0)
        # never the newest DRAIN_EVERY: their rows may still be in the worker
        assert not _Rec.reads or _Rec.reads[-1] < i + 1 - DRAIN_EVERY
    assert len(out.rows) == DRAIN_EVERY  # one window read so far
    out.drain()
    assert [r["i"] for r in out.rows] == list(range(n)) == _Rec.reads
    assert len(out.timings["sumo_ms"]) == n and not out.queue
