"""The robot benchmark never dies of its own start state: an undrawable scramble is drawn
again with another seed, or the episode is skipped with its reason."""

from __future__ import annotations

from benchmarks import robot
from setitup.errors import SetItUpError
from setitup.models import Scene

SCENE = Scene.model_validate({"objects": [{"name": "plate", "size": [0.3, 0.3],
                                           "pose": [1.5, 1.0, 0.0]}]})


def _scramble_failing_below(limit: int):
    def scramble(scene, seed, reachable=None):
        if seed < limit:
            raise SetItUpError("could not scramble 1 objects (too full)")
        return scene.with_poses([[0.5, 0.5, float(seed)]])
    return scramble


def test_an_undrawable_start_state_is_drawn_again_with_another_seed(monkeypatch):
    monkeypatch.setattr("setitup.robot.scramble.scramble", _scramble_failing_below(2000))
    present, drawn = robot._start_state(SCENE, 16, None)
    assert drawn == 2016 and present.objects[0].pose.theta == 2016.0


def test_a_start_state_never_drawn_skips_the_episode_with_its_reason(monkeypatch):
    monkeypatch.setattr("setitup.robot.scramble.scramble", _scramble_failing_below(10**9))
    present, why = robot._start_state(SCENE, 16, None)
    assert present is None and "too full" in why and "16" in why
