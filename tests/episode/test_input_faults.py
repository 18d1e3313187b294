"""A user's command that is not finite (NaN, inf) is rejected and held, never a press or a
full-speed lurch: the episode logs `input_rejected` and goes on when the input is good."""

from __future__ import annotations

import math

import numpy as np

from sctc.episode import Command, run_episode
from sctc.episode.tasks import task_for_world
from sctc.objects.binding import bind_roles
from sctc.objects.db import load_db
from sctc.objects.world import load_world
from sctc.verify import check_file

SKILL = """\
import "lib/motion.sct"

skill press_to_finish(cup: container)
  interface: x1, x2, x3, trigger
  phase wait initial
    use translate()
    -> done success when trigger
"""


class FaultyUser:
    """NaN as the trigger and inf as a channel for 1 s, then still; a real press at 2 s."""

    def reset(self, seed, task, control) -> None:
        pass

    def act(self, obs) -> Command:
        if obs.time < 1.0:
            return Command((math.inf, 0.0, -math.inf), math.nan)  # type: ignore[arg-type]
        return Command((0.0, 0.0, 0.0), 2.0 <= obs.time < 2.2)


def test_non_finite_input_is_held_and_logged(tmp_path):
    path = tmp_path / "press.sct"
    path.write_text(SKILL)
    skill = check_file(path).skill
    db = load_db()
    world, _ = load_world("kitchen", db)
    binding = bind_roles(skill, world, db, {"cup": "mug"})
    task = task_for_world(skill, path, world.path, world.scene, binding.roles, timeout_s=4.0)
    res = run_episode(task, FaultyUser(), out_dir=tmp_path / "run")
    events = (tmp_path / "run" / "events.json").read_text()
    assert "input_rejected" in events and "non-finite input" in events
    assert res.success and 2.0 <= res.metrics["completion_time_s"] <= 2.3  # the real press
    log = np.load(tmp_path / "run" / "log.npz")
    early = log["t"] < 1.0
    assert np.all(log["user"][early] == 0.0)  # held: no channel, no press
    moved = np.linalg.norm(log["target_pos"][early] - log["target_pos"][0], axis=1)
    assert moved.max() < 1e-9  # the inf channels did not drive the target
