"""The bundled press_switch task: a world of library objects, a start before the button,
and declared outcomes measured on the simulation (the button's joint)."""

from __future__ import annotations

from sctc.episode import run_episode
from sctc.episode.tasks import default_tasks
from sctc.users import make_user


def test_the_generic_user_presses_the_button_and_the_joint_says_so():
    task = default_tasks()["press_switch"]
    res = run_episode(task, make_user("semg", 2), seed=2)
    assert res.success, res.reason
    assert res.metrics["safety_trips"] == 0
    assert res.metrics["phases_visited"] == ["press", "back", "done"]
    # the joint outcome: the button went in by at least 5 mm of its 8 mm
    crit = task.criterion
    assert any(getattr(o, "joint", "") == "opener_press" for o in crit.items)
