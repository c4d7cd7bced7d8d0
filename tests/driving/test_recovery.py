"""The standstill recovery (``lexsumo.driving.recovery``): when the slack starts, grows,
stops and drops back, and for which rulebooks it runs."""

from __future__ import annotations

import numpy as np
import pytest

from lexsumo.driving import recovery as R
from lexsumo.driving.recovery import StandstillRecovery
from lexsumo.driving.rules.driving import PAPER_RULES
from lexsumo.driving.rules.traffic import TRAFFIC_RULES
from lexsumo.driving.scene import make_scene
from lexsumo.driving.scene_checks import check_scene

LAST = len(TRAFFIC_RULES) - 1
LANE = {"xy": np.array([[-20.0, 0.0], [80.0, 0.0]]), "width": 3.2, "ok": 1.0, "speed": 13.9}


def _stand(rec: StandstillRecovery, t0: float, t1: float, rank: int = LAST) -> list[float]:
    """Slack after each 0.5 s step of standing from t0 to t1 s at ``rank``."""
    out = []
    for t in np.arange(t0, t1 + 1e-9, 0.5):
        rec.update(float(t), 0.0, rank, True)
        out.append(rec.slack)
    return out


def test_only_rulebooks_ending_in_a_progress_rate_with_centering_recover() -> None:
    assert StandstillRecovery(TRAFFIC_RULES).enabled
    assert not StandstillRecovery(PAPER_RULES).enabled  # progress is a distance, never 0
    assert not StandstillRecovery(tuple(n for n in TRAFFIC_RULES if n != "lane_centering")
                                  ).enabled
    off = StandstillRecovery(PAPER_RULES)
    assert _stand(off, 0.0, 20.0, rank=len(PAPER_RULES) - 1)[-1] == 0.0


def test_slack_grows_after_standing_at_the_last_rank_and_is_capped() -> None:
    rec = StandstillRecovery(TRAFFIC_RULES)
    slack = dict(zip(np.arange(0.0, 10.01, 0.5).round(1).tolist(), _stand(rec, 0.0, 10.0),
                     strict=True))
    assert slack[1.5] == 0.0  # not yet STUCK_AFTER s
    assert slack[R.STUCK_AFTER] == R.SLACK_STEP
    assert slack[R.STUCK_AFTER + R.STEP_AFTER] == 2 * R.SLACK_STEP
    assert slack[10.0] == R.SLACK_MAX


def test_no_slack_while_a_higher_rule_holds_the_ego_and_the_timer_restarts() -> None:
    rec = StandstillRecovery(TRAFFIC_RULES)
    assert max(_stand(rec, 0.0, 30.0, rank=LAST - 5)) == 0.0  # e.g. safe distance binds
    _stand(rec, 30.0, 31.5)  # 1.5 s at the last rank, then it creeps: the timer restarts
    rec.update(32.0, 0.5, LAST, True)
    assert _stand(rec, 32.5, 34.0)[-1] == 0.0
    assert _stand(rec, 34.5, 34.5)[-1] == R.SLACK_STEP


def test_slack_is_kept_until_the_ego_drives_centred_again() -> None:
    rec = StandstillRecovery(TRAFFIC_RULES)
    _stand(rec, 0.0, 5.0)
    assert rec.slack == R.SLACK_MAX
    rec.update(5.5, 3.0, LAST, False)  # driving out, still off the centre line
    assert rec.slack == R.SLACK_MAX
    rec.update(6.0, 0.5, LAST, True)  # centred but still slow
    assert rec.slack == R.SLACK_MAX
    rec.update(6.5, 3.0, LAST, True)
    assert rec.slack == 0.0


def test_apply_sets_the_scene_slack_and_returns_the_scene_itself_without() -> None:
    scene = make_scene([LANE], [], (60.0, 0.0), 0.0)
    rec = StandstillRecovery(TRAFFIC_RULES)
    assert rec.apply(scene) is scene and float(scene.center_slack) == 0.0
    _stand(rec, 0.0, 3.0)
    relaxed = rec.apply(scene)
    assert float(relaxed.center_slack) == pytest.approx(2 * R.SLACK_STEP)
    check_scene(relaxed)
    with pytest.raises(ValueError, match=r"scene\.center_slack"):
        check_scene(scene._replace(center_slack=np.asarray(-0.1)))


def test_slack_drops_after_driving_a_while_even_off_the_centre_line() -> None:
    rec = StandstillRecovery(TRAFFIC_RULES)
    _stand(rec, 0.0, 5.0)
    for t in np.arange(5.5, 5.5 + R.RELEASE_AFTER - 0.25, 0.5):
        rec.update(float(t), 3.0, LAST, False)
        assert rec.slack == R.SLACK_MAX
    rec.update(5.5 + R.RELEASE_AFTER, 3.0, LAST, False)
    assert rec.slack == 0.0
    rec.update(8.0, 0.5, LAST, False)  # slow again: the driving time starts over
    _stand(rec, 8.5, 12.0)
    rec.update(12.5, 3.0, LAST, False)
    assert rec.slack == R.SLACK_MAX
