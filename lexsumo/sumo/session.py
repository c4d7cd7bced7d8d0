"""Starting and stopping SUMO: headless through libsumo, sumo-gui through traci.

libsumo runs ONE simulation per process and has no labels: :class:`SumoSession`
closes any simulation left open before starting another (tests run several in a
row) and its ``close`` is idempotent and safe after SUMO died.
"""

from __future__ import annotations

import contextlib
import os
import shutil
from pathlib import Path
from typing import Any

_OPEN: SumoSession | None = None


def sumo_home() -> Path:
    """SUMO_HOME of the installed eclipse-sumo wheel (never set by hand)."""
    import sumo

    return Path(sumo.SUMO_HOME)


def sumo_binary(name: str = "sumo") -> str:
    """Path of a SUMO executable (``sumo``, ``sumo-gui``, ``netconvert``)."""
    cand = sumo_home() / "bin" / name
    if cand.exists():
        return str(cand)
    found = shutil.which(name)
    if not found:
        raise ValueError(f"SUMO executable {name!r} not found (is eclipse-sumo installed?)")
    return found


def check_display() -> None:
    """A one-line ValueError when no X/Wayland display is available for sumo-gui."""
    if os.environ.get("WAYLAND_DISPLAY"):
        return
    disp = os.environ.get("DISPLAY", "")
    if not disp:
        raise ValueError("--gui: no display (DISPLAY is not set); run without --gui, or "
                         "under X (e.g. xvfb-run)")
    if disp.startswith(":") and not disp.startswith("::"):
        num = disp[1:].split(".")[0]
        sock = Path(f"/tmp/.X11-unix/X{num}")
        if num.isdigit() and Path("/tmp/.X11-unix").is_dir() and not sock.exists():
            raise ValueError(f"--gui: display {disp} is not reachable (no {sock}); run "
                             "without --gui, or under X (e.g. xvfb-run)")


class _captured_fds:  # noqa: N801 - a context manager used like a function
    """Redirect the process's stdout/stderr (fds 1, 2) to a temp file: libsumo prints
    its errors there, and lexsumo reports them as one line instead."""

    def __enter__(self) -> _captured_fds:
        import sys
        import tempfile

        for stream in (sys.stdout, sys.stderr):
            with contextlib.suppress(Exception):
                stream.flush()
        self._tmp = tempfile.TemporaryFile(mode="w+b")
        self._saved = []
        for fd in (1, 2):
            try:
                self._saved.append((fd, os.dup(fd)))
                os.dup2(self._tmp.fileno(), fd)
            except OSError:
                pass
        return self

    def __exit__(self, *exc: object) -> None:
        for fd, saved in self._saved:
            os.dup2(saved, fd)
            os.close(saved)
        self._saved = []

    def text(self) -> str:
        self._tmp.seek(0)
        return self._tmp.read().decode(errors="replace")


def _first_error(text: str) -> str:
    for line in text.splitlines():
        if "Error" in line:
            return line.strip()
    return ""


def sumo_errors(path: Path | None) -> str:
    """First 'Error:' line of a SUMO error log, or ''."""
    if path is None or not Path(path).exists():
        return ""
    for line in Path(path).read_text(errors="replace").splitlines():
        if "Error" in line:
            return line.strip()
    return ""


class SumoSession:
    """One running SUMO.

    ``args``: SUMO command-line options (without the binary). ``gui``: run sumo-gui
    through traci instead of headless libsumo. ``module`` is then ``libsumo`` or
    ``traci``: both expose the same ``vehicle``/``person``/``simulation`` API.
    """

    def __init__(self, args: list[str], gui: bool = False, error_log: Path | None = None) -> None:
        self.args = list(args)
        self.gui = gui
        self.error_log = error_log
        self.module: Any = None
        self.closed = True
        self.started_args: list[str] = []  # the command line actually started (no binary)

    def start(self) -> SumoSession:
        global _OPEN
        if _OPEN is not None:
            _OPEN.close()
        args = list(self.args)
        if self.error_log is not None:
            Path(self.error_log).parent.mkdir(parents=True, exist_ok=True)
            args += ["--error-log", str(self.error_log)]
        if self.gui:
            check_display()
            args += ["--start", "--quit-on-end"]
        self.started_args = args
        captured = ""
        try:
            if self.gui:
                import traci

                traci.start([sumo_binary("sumo-gui"), *args])
                self.module = traci
            else:
                import libsumo

                if libsumo.isLoaded():
                    libsumo.close()
                with _captured_fds() as cap:
                    try:
                        libsumo.start([sumo_binary("sumo"), *args])
                    finally:
                        captured = cap.text()
                self.module = libsumo
        except Exception as exc:
            detail = (sumo_errors(self.error_log) or _first_error(captured)
                      or (str(exc).splitlines() or [type(exc).__name__])[0])
            raise ValueError(f"SUMO failed to start: {detail}") from exc
        self.closed = False
        _OPEN = self
        return self

    def error_types(self) -> tuple[type[BaseException], ...]:
        """Exception classes the SUMO module raises (TraCIException, FatalTraCIError)."""
        m = self.module
        if self.gui:
            return (m.exceptions.TraCIException, m.exceptions.FatalTraCIError)
        return (m.TraCIException, m.FatalTraCIError)

    def step(self) -> None:
        self.module.simulationStep()

    @property
    def time(self) -> float:
        return float(self.module.simulation.getTime())

    def version(self) -> str:
        try:
            return str(self.module.getVersion()[1])
        except Exception:
            return "unknown"

    def close(self) -> None:
        """Close SUMO (idempotent; tolerates a simulation that already died).

        libsumo: one more step first, so that no ``moveToXY`` is left pending (libsumo
        1.28 keeps it across close/start and the next simulation segfaults)."""
        global _OPEN
        if self.closed:
            return
        self.closed = True
        if _OPEN is self:
            _OPEN = None
        try:
            if self.gui:
                self.module.close(wait=False)
            elif self.module.isLoaded():
                try:
                    self.module.simulationStep()
                finally:
                    self.module.close()
        except Exception:  # already closed / connection lost
            pass

    def __enter__(self) -> SumoSession:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.close()


def resolve_option_path(module: Any, option: str) -> Path | None:
    """A file option of the running SUMO (e.g. ``net-file``) as an existing path."""
    try:
        val = module.simulation.getOption(option)
    except Exception:
        return None
    if not val:
        return None
    val = val.split(",")[0]
    cands = [Path(val)]
    try:
        cfg = module.simulation.getOption("configuration-file")
        if cfg:
            cands.append(Path(cfg).parent / val)
    except Exception:
        pass
    for c in cands:
        if c.exists():
            return c
    return Path(os.path.abspath(val))


def headless_config(cfg: Path, dest: Path) -> Path:
    """A copy of ``cfg`` at ``dest`` without its ``<gui_only>`` section.

    Headless sumo rejects gui-only options (``osg-view`` in the wheel's Braunschweig
    game). Input paths that exist relative to the original are made absolute; other
    relative paths (outputs) now resolve next to ``dest``, i.e. in the run directory.
    """
    import xml.etree.ElementTree as ET

    tree = ET.parse(cfg)
    root = tree.getroot()
    for sec in list(root):
        if sec.tag == "gui_only":
            root.remove(sec)
    for el in root.iter():
        val = el.attrib.get("value")
        if not val or el.tag in ("begin", "end", "step-length"):
            continue
        parts = [p.strip() for p in val.split(",")]
        if all(p and not os.path.isabs(p) and (cfg.parent / p).exists() for p in parts):
            el.set("value", ",".join(str((cfg.parent / p).resolve()) for p in parts))
    dest.parent.mkdir(parents=True, exist_ok=True)
    tree.write(dest)
    return dest
