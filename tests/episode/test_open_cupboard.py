"""The bundled open_cupboard task: a cupboard built from the library on a built counter,
its door pulled open along a cylinder about its hinge, the hinge angle a declared outcome."""

from __future__ import annotations

import math

from sctc.episode import run_episode
from sctc.episode.outcomes import JointOpen
from sctc.episode.tasks import default_tasks
from sctc.users import make_user


def test_the_generic_user_pulls_the_cupboard_open_past_60_degrees():
    task = default_tasks()["open_cupboard"]
    (joint,) = [o for o in task.criterion.items if isinstance(o, JointOpen)]
    assert joint.joint == "cabinet_hinge" and joint.at_least == math.radians(60)
    res = run_episode(task, make_user("semg", 3), seed=3)
    assert res.success, res.reason
    assert res.metrics["safety_trips"] == 0
    assert res.metrics["phases_visited"][-3:] == ["release", "leave", "done"]
