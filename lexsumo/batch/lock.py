"""One batch per output directory: ``DIR/.lock`` holds the running batch's pid and host.

A second ``lexsumo batch`` on the same ``--out`` is refused (exit 2); a lock left by a
dead process on the same host (kill -9) is taken over. Locks of another host are
never taken over: remove ``DIR/.lock`` by hand if that host's batch is gone.
"""

from __future__ import annotations

import contextlib
import json
import os
import socket
from collections.abc import Iterator
from pathlib import Path

LOCK = ".lock"


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _try_create(path: Path) -> bool:
    try:
        fd = os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
    except FileExistsError:
        return False
    with os.fdopen(fd, "w") as fh:
        json.dump({"pid": os.getpid(), "host": socket.gethostname()}, fh)
    return True


def acquire(out_dir: Path) -> Path:
    """Create ``out_dir/.lock`` or raise a one-line ValueError naming its holder."""
    path = Path(out_dir) / LOCK
    for _ in range(3):
        if _try_create(path):
            return path
        try:
            holder = json.loads(path.read_text(encoding="utf-8"))
            pid, host = int(holder["pid"]), str(holder["host"])
        except (OSError, ValueError, KeyError, TypeError):
            pid, host = -1, socket.gethostname()  # half-written: treat as stale
        if host == socket.gethostname() and (pid < 0 or not _alive(pid)):
            with contextlib.suppress(FileNotFoundError):
                path.unlink()  # a dead batch's lock: take it over
            continue
        raise ValueError(f"{out_dir}: another batch is running on this directory (pid {pid} "
                         f"on {host}, {path}); wait for it or choose another --out")
    raise ValueError(f"{out_dir}: cannot take the lock {path}")


def release(path: Path) -> None:
    """Remove the lock if this process holds it."""
    with contextlib.suppress(OSError, ValueError, KeyError, TypeError):
        if int(json.loads(path.read_text(encoding="utf-8"))["pid"]) == os.getpid():
            path.unlink()


@contextlib.contextmanager
def batch_lock(out_dir: Path) -> Iterator[Path]:
    """``with batch_lock(DIR):`` hold the lock for the block."""
    path = acquire(out_dir)
    try:
        yield path
    finally:
        release(path)
