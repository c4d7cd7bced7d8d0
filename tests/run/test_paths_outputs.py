"""Output-path rules, the batch lock, tripinfo/fcd helpers and the controller kwargs."""

from __future__ import annotations

import json
import os
import socket
import subprocess

import pytest

from lexsumo.batch.lock import LOCK, acquire, batch_lock, release
from lexsumo.run.outputs import filter_fcd, output_args, read_tripinfo
from lexsumo.run.paths import is_output_option, option_value, resolve_sumo_outputs


def test_relative_outputs_land_in_the_run_dir_and_outside_ones_are_refused(tmp_path):
    out = tmp_path / "run"
    args = resolve_sumo_outputs(["--tripinfo-output", "t.xml", "--summary-output=s.xml",
                                 "--step-length", "1", "--tripinfo-output.write-unfinished",
                                 "true"], out)
    assert args[:2] == ["--tripinfo-output", str((out / "t.xml").resolve())]
    assert args[2:4] == ["--summary-output", str((out / "s.xml").resolve())]
    assert args[4:] == ["--step-length", "1", "--tripinfo-output.write-unfinished", "true"]
    for bad in (["--save-configuration", "/elsewhere.cfg"], ["--log", "../x.log"],
                ["--fcd-output", str(tmp_path / "x.xml")], ["--save-state.files", "/s"],
                ["--error-log=/e.txt"], ["--output-prefix", "../p"]):
        with pytest.raises(ValueError, match="outside the run directory"):
            resolve_sumo_outputs(bad, out)
    assert not out.exists()
    assert is_output_option("--netstate-dump") and is_output_option("--summary")
    assert is_output_option("--emission-output") and not is_output_option("--seed")
    assert option_value(["--seed", "3", "--seed=4"], "--seed") == "4"
    assert option_value(["--step-length", "-1"], "--step-length") == "-1"


def test_output_args_respect_the_users_files(tmp_path):
    args, files = output_args([], tmp_path, "ego")
    assert files["fcd_raw"].name == ".fcd.all.xml" and "--tripinfo-output" in args
    args, files = output_args(["--tripinfo-output", str(tmp_path / "t.xml")], tmp_path, "none")
    assert "--fcd-output" not in args and "--tripinfo-output" not in args
    assert files["tripinfo"] == tmp_path / "t.xml"
    with pytest.raises(ValueError, match="--fcd"):
        output_args([], tmp_path, "some")


def test_tripinfo_and_fcd_filter(tmp_path):
    (tmp_path / "t.xml").write_text('<tripinfos><tripinfo id="a" duration="1"/>'
                                    '<tripinfo id="ego" duration="12.5" timeLoss="3" '
                                    'vType="x"/></tripinfos>')
    assert read_tripinfo(tmp_path / "t.xml", "ego") == {"duration": 12.5, "timeLoss": 3.0,
                                                        "vType": "x"}
    assert read_tripinfo(tmp_path / "t.xml", "nope") is None
    raw = tmp_path / ".fcd.all.xml"
    raw.write_text('<fcd-export><timestep time="0.00"><vehicle id="a" x="1"/>'
                   '<vehicle id="ego" x="2"/></timestep><timestep time="0.10">'
                   '<vehicle id="a" x="3"/></timestep></fcd-export>')
    filter_fcd(raw, tmp_path / "fcd.xml", "ego")
    text = (tmp_path / "fcd.xml").read_text()
    assert 'id="ego"' in text and 'id="a"' not in text and not raw.exists()


def test_lock_refuses_a_live_holder_and_takes_over_a_dead_one(tmp_path):
    sleeper = subprocess.Popen(["sleep", "60"])
    try:
        (tmp_path / LOCK).write_text(json.dumps({"pid": sleeper.pid,
                                                 "host": socket.gethostname()}))
        with pytest.raises(ValueError, match=f"pid {sleeper.pid}"):
            acquire(tmp_path)
    finally:
        sleeper.kill()
        sleeper.wait()
    path = acquire(tmp_path)  # the holder is dead now
    assert json.loads(path.read_text())["pid"] == os.getpid()
    release(path)
    assert not path.exists()
    (tmp_path / LOCK).write_text(json.dumps({"pid": 1, "host": "another-host"}))
    with pytest.raises(ValueError, match="another-host"):
        acquire(tmp_path)
    (tmp_path / LOCK).unlink()
    with batch_lock(tmp_path), pytest.raises(ValueError, match="another batch"):
        acquire(tmp_path)
    assert not (tmp_path / LOCK).exists()


def test_gui_delay_is_passed_only_when_given():
    from lexsumo.run.loop import _ctrl_kwargs

    assert _ctrl_kwargs(None) == {}
    assert _ctrl_kwargs(20) == {"gui_delay_ms": 20.0}


def test_device_output_files_are_confined_to_the_run_directory(tmp_path) -> None:
    """A device's output file (SSM, rerouting) lands in the run directory or is refused;
    fcd-replay's input files are not outputs."""
    from lexsumo.run.paths import is_output_option, resolve_sumo_outputs

    assert is_output_option("--device.ssm.file") and is_output_option("--device.rerouting.output")
    assert not is_output_option("--device.fcd-replay.files")
    assert not is_output_option("--device.ssm.measures")
    out = resolve_sumo_outputs(["--device.ssm.file", "ssm.xml"], tmp_path, "args")
    assert out == ["--device.ssm.file", str((tmp_path / "ssm.xml").resolve())]
    with pytest.raises(ValueError, match="writes outside the run directory"):
        resolve_sumo_outputs(["--device.ssm.file", "/elsewhere/x.xml"], tmp_path, "args")


def test_read_ssm_takes_the_egos_extreme_measures(tmp_path) -> None:
    from lexsumo.run.outputs import read_ssm

    f = tmp_path / "ssm.xml"
    f.write_text(
        '<SSMLog><conflict begin="1" end="5" ego="ego" foe="a">'
        '<minTTC time="2" value="1.5"/><minPET time="3" value="NA"/>'
        '<maxDRAC time="2" value="2.0"/></conflict>'
        '<conflict begin="6" end="9" ego="ego" foe="b"><minTTC time="7" value="0.8"/>'
        '<minPET time="8" value="1.1"/><maxDRAC time="7" value="3.5"/></conflict>'
        '<conflict begin="1" end="2" ego="other" foe="ego"><minTTC time="1" value="0.1"/>'
        '</conflict></SSMLog>')
    assert read_ssm(f, "ego") == {"conflicts": 2, "min_ttc_s": 0.8, "min_pet_s": 1.1,
                                  "max_drac_m_s2": 3.5}
    assert read_ssm(tmp_path / "none.xml", "ego") is None
