"""SUMO's files of a run: the command line's outputs, tripinfo, fcd.xml, the ego's vType.

* ``tripinfo.xml``: ``--tripinfo-output`` (with ``.write-unfinished``, so an ego that has
  not arrived gets an entry at the end); run.json ``tripinfo`` is the ego's entry.
* ``fcd.xml`` (``--fcd``): ``ego`` (default) keeps only the ego's ``<vehicle>`` entries
  (SUMO writes every vehicle to ``.fcd.all.xml``, filtered after close, because an
  ``--ego auto`` id is unknown when SUMO starts); ``all`` keeps SUMO's file; ``none``
  writes none.
* ``ego.vtype.add.xml``: the ego's vType, so the ego-only fcd.xml replays in SUMO::

      sumo -n NET.net.xml -a DIR/ego.vtype.add.xml --device.fcd-replay.files DIR/fcd.xml
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

from lexsumo.run.paths import option_value, resolve_sumo_outputs

FCD_MODES = ("ego", "all", "none")
FCD_ALL = ".fcd.all.xml"
TRIPINFO = "tripinfo.xml"
VTYPE_FILE = "ego.vtype.add.xml"


SSM = "ssm.xml"
SSM_ARGS = ("--device.ssm.measures", "TTC DRAC PET", "--device.ssm.range", "50")


def output_args(user: list[str], out: Path, fcd: str, ego: str = "", begin: float = 0.0
                ) -> tuple[list[str], dict[str, Path]]:
    """lexsumo's output options (those the user did not give) and the files to read.

    With the ego's id known at start (``ego``), SUMO's SSM device is attached to it
    (``ssm.xml``: its conflicts with TTC, DRAC and PET), unless the user configures SSM.
    ``--fcd ego`` records from the takeover window's ``begin`` s on
    (``--device.fcd.begin``): a configuration's warm-up wrote every vehicle and person
    before it (545 MB for two minutes of the wheel's grid6 at demand x6)."""
    if fcd not in FCD_MODES:
        raise ValueError(f"--fcd: expected one of {', '.join(FCD_MODES)}, got {fcd!r}")
    args: list[str] = []
    files: dict[str, Path] = {}
    user_fcd = option_value(user, "--fcd-output")
    if user_fcd is None and fcd != "none":
        files["fcd_raw"] = out / (FCD_ALL if fcd == "ego" else "fcd.xml")
        args += ["--fcd-output", str(files["fcd_raw"])]
        if fcd == "ego" and begin > 0 and option_value(user, "--device.fcd.begin") is None:
            args += ["--device.fcd.begin", f"{begin:g}"]
    trip = option_value(user, "--tripinfo-output")
    files["tripinfo"] = Path(trip) if trip else out / TRIPINFO
    if trip is None:
        args += ["--tripinfo-output", str(files["tripinfo"])]
    if option_value(user, "--tripinfo-output.write-unfinished") is None:
        args += ["--tripinfo-output.write-unfinished", "true"]
    if ego and not any(a.startswith("--device.ssm") for a in user):
        files["ssm"] = out / SSM
        args += ["--device.ssm.explicit", ego, "--device.ssm.file", str(files["ssm"]),
                 *SSM_ARGS]
    return args, files


def read_ssm(path: Path, ego: str) -> dict[str, Any] | None:
    """The ego's conflicts in SUMO's SSM output: ``conflicts`` (count), ``min_ttc_s``,
    ``min_pet_s`` (post-encroachment time), ``max_drac_m_s2`` (None where SUMO logged
    none). None if there is no such file."""
    if not Path(path).is_file():
        return None
    n, best = 0, {"minTTC": None, "minPET": None, "maxDRAC": None}
    try:
        for _, el in ET.iterparse(path):
            if el.tag == "conflict" and el.get("ego") == ego:
                n += 1
                for child in el:
                    v = _num(child.get("value", ""))
                    if child.tag in best and isinstance(v, float):
                        old = best[child.tag]
                        pick = max if child.tag == "maxDRAC" else min
                        best[child.tag] = v if old is None else pick(old, v)
                el.clear()
    except ET.ParseError:
        return None
    return {"conflicts": n, "min_ttc_s": best["minTTC"], "min_pet_s": best["minPET"],
            "max_drac_m_s2": best["maxDRAC"]}


def checked_user_args(args: list[str], out: Path) -> list[str]:
    """``args`` with relative output paths inside ``out`` (outside ones refused)."""
    return resolve_sumo_outputs(args, out, "SUMO options")


def read_tripinfo(path: Path, ego: str) -> dict[str, Any] | None:
    """The ego's ``<tripinfo>`` attributes (numbers as floats), None if absent."""
    if not ego or not Path(path).is_file():
        return None
    try:
        for _, el in ET.iterparse(path):
            if el.tag == "tripinfo" and el.get("id") == ego:
                return {k: _num(v) for k, v in el.attrib.items() if k != "id"}
            el.clear()
    except ET.ParseError:
        return None
    return None


def others_time_loss(path: Path, ego: str) -> dict[str, Any] | None:
    """What the run did to the traffic around the ego: over every other vehicle in SUMO's
    tripinfo (arrived ones, and unfinished ones with ``write-unfinished``),
    ``others_time_loss_s`` (sum of ``timeLoss``, s) and ``others_vehicles`` (count).
    Compared with the same seed driven by SUMO's own driver (the report's baseline), the
    difference is the time the ego cost the others. None if there is no tripinfo."""
    if not Path(path).is_file():
        return None
    total, n = 0.0, 0
    try:
        for _, el in ET.iterparse(path):
            if el.tag == "tripinfo" and el.get("id") != ego:
                total += float(el.get("timeLoss", 0.0))
                n += 1
            el.clear()
    except (ET.ParseError, ValueError):
        return None
    return {"others_time_loss_s": total, "others_vehicles": n}


def _num(v: str) -> Any:
    try:
        return float(v)
    except ValueError:
        return v


def filter_fcd(raw: Path, dest: Path, ego: str) -> None:
    """Write ``dest`` with only the ego's ``<vehicle>`` per timestep; remove ``raw``."""
    if not raw.is_file():
        return
    tmp = dest.with_name(f".{dest.name}.tmp")
    try:
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write('<?xml version="1.0" encoding="UTF-8"?>\n<fcd-export>\n')
            for _, el in ET.iterparse(raw):
                if el.tag != "timestep":
                    continue
                keep = [v for v in el if v.tag == "vehicle" and v.get("id") == ego]
                if keep:
                    fh.write(f'  <timestep time="{el.get("time")}">\n')
                    for v in keep:
                        fh.write(f"    {ET.tostring(v, encoding='unicode').strip()}\n")
                    fh.write("  </timestep>\n")
                el.clear()
            fh.write("</fcd-export>\n")
        os.replace(tmp, dest)
    except ET.ParseError:  # SUMO died mid-write: keep what SUMO wrote
        tmp.unlink(missing_ok=True)
        os.replace(raw, dest)
        return
    raw.unlink(missing_ok=True)


def write_vtype(path: Path, attrs: dict[str, str]) -> None:
    """``ego.vtype.add.xml``: one ``<vType>`` in an ``<additional>`` file."""
    root = ET.Element("additional")
    ET.SubElement(root, "vType", attrs)
    ET.ElementTree(root).write(path, encoding="unicode")
