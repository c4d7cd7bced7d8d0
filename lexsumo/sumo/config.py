"""Reading a ``.sumocfg`` with sumolib (imported lazily: ``lexsumo.run`` calls this)."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class SumoConfig:
    """The options of a SUMO configuration lexsumo needs (paths absolute, times in s)."""

    path: Path
    net_file: Path | None
    step_length: float
    begin: float
    end: float | None = None
    seed: int | None = None  # the configuration's <seed>; None: SUMO's default
    inputs: tuple[tuple[str, str, Path], ...] = ()  # (option, value as written, path)


def read_sumocfg(path: str | os.PathLike) -> SumoConfig:
    """Parse ``path`` (``sumolib.options.readOptions``; times by ``miscutils.parseTime``).

    Raises ``ValueError`` (one line naming the file) if it cannot be read or parsed.
    """
    from xml.sax import SAXException

    from sumolib.miscutils import parseTime
    from sumolib.options import readOptions

    cfg = Path(path)
    try:
        opts = {o.name: o.value for o in readOptions(str(cfg))}
    except (SAXException, OSError) as exc:
        raise ValueError(f"{cfg}: cannot read SUMO configuration: {exc}") from None
    net = opts.get("net-file")
    try:
        step = float(parseTime(opts.get("step-length", "1")))
        begin = float(parseTime(opts.get("begin", "0")))
        end = float(parseTime(opts["end"])) if opts.get("end") not in (None, "") else None
        seed = int(opts["seed"]) if opts.get("seed") not in (None, "") else None
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{cfg}: bad time or seed value in the configuration: {exc}") from None
    net_file = (cfg.parent / net.split(",")[0]).resolve() if net else None
    inputs = tuple((k, part, (cfg.parent / part).resolve())
                   for k in INPUT_OPTIONS if opts.get(k)
                   for part in (p.strip() for p in str(opts[k]).split(",")) if part)
    return SumoConfig(cfg.resolve(), net_file, step, begin, end, seed, inputs)


#: input file options of a configuration checked to exist before SUMO starts
INPUT_OPTIONS = ("net-file", "route-files", "additional-files", "weight-files",
                 "junction-taz", "state-files")
