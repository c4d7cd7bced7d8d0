"""``lexsumo report``: broken run directories are skipped and listed, the rest reported."""

from __future__ import annotations

import json
from pathlib import Path

from _fixtures import make_batch

from lexsumo.cli.main import main


def test_broken_runs_are_skipped_listed_and_compared_with_the_manifest(tmp_path: Path,
                                                                        capsys) -> None:
    root = make_batch(tmp_path / "b")
    (root / "runs" / "L").mkdir()
    (root / "runs" / "L" / "run.json").write_text("[1, 2]")
    (root / "batch.json").write_text(json.dumps({"runs": [
        {"run_id": r} for r in ("A", "B", "C", "F", "L", "M")]}))
    out = tmp_path / "r" / "report.html"
    assert main(["report", str(root), "-o", str(out)]) == 0, capsys.readouterr().err
    err = capsys.readouterr().err
    assert f"skipped {root / 'runs' / 'L'}: run.json holds a JSON list" in err, err
    assert "6 planned, 2 missing: L, M" in err, err
    assert out.is_file()
