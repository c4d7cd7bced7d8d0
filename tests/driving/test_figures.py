"""``lexsumo figures``: writes readable PNGs; bad input is a one-line error (exit 2)."""

from __future__ import annotations

import numpy as np
import pytest

from lexsumo.cli.main import main


def _png(path) -> np.ndarray:
    import matplotlib.image as mpimg

    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return mpimg.imread(str(path))


def test_figures_writes_level_sets_and_trajectories(tmp_path) -> None:
    out = tmp_path / "figs"
    rc = main(["figures", "--out", str(out), "--duration", "1.0", "--methods", "time-scale",
               "--cases", "jaywalker-infeasible", "--grid", "25"])
    assert rc == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == ["jaywalker-infeasible.png", "levelsets.png"]
    for name in names:
        img = _png(out / name)
        assert img.shape[0] > 200 and img.shape[1] > 600
        assert img[..., :3].std() > 0.05, f"{name} looks blank"


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--methods", "gradient"], "unknown method 'gradient'"),
        (["--cases", "roundabout"], "unknown case study 'roundabout'"),
        (["--duration", "-1"], "--duration"),
    ],
)
def test_figures_bad_input_exits_2_with_one_line(tmp_path, capsys, argv, message) -> None:
    rc = main(["figures", "--out", str(tmp_path), *argv])
    err = capsys.readouterr().err
    assert rc == 2 and message in err and len(err.strip().splitlines()) == 1
