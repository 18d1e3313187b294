"""An object in hand stays grasped in every phase until a phase opens the hand: a phase
without a `hand` line keeps the hand as the previous phase left it."""

from __future__ import annotations

from sctc.episode import Command, run_episode
from sctc.episode.tasks import task_for_world
from sctc.objects.binding import bind_roles
from sctc.objects.db import load_db
from sctc.objects.world import load_world
from sctc.sim import is_grasped
from sctc.verify import check_file

SKILL = """\
skill carry_then_let_go(cup: bottle in hand)
  interface: x1, x2, x3, trigger
  phase hold initial  # no hand line: the start's grasp holds
    -> still when time_in_phase > 1 s
  phase still  # still none
    -> open when time_in_phase > 1 s
  phase open
    hand open
    -> after when time_in_phase > 0.8 s
  phase after  # none again: the hand stays open
    -> done success when time_in_phase > 0.5 s
"""


class Still:
    def reset(self, seed, task, control) -> None:
        pass

    def act(self, obs) -> Command:
        return Command((0.0, 0.0, 0.0), False)


def test_the_grasp_holds_until_a_phase_opens_the_hand(tmp_path):
    path = tmp_path / "carry.sct"
    path.write_text(SKILL)
    skill = check_file(path).skill
    assert skill.phase("hold").controller.hand.configuration == "keep"
    db = load_db()
    world, _ = load_world("kitchen", db)
    binding = bind_roles(skill, world, db)
    assert binding.roles == (("cup", "thermos"),)
    task = task_for_world(skill, path, world.path, world.scene, binding.roles, timeout_s=6.0)
    seen: list[tuple[float, bool]] = []
    res = run_episode(
        task,
        Still(),
        out_dir=tmp_path / "run",
        hook=lambda t, sim: seen.append((t, is_grasped(sim.model, sim.data, "thermos"))),
    )
    assert res.success, res.metrics
    held_until = max(t for t, g in seen if g)
    assert all(g for t, g in seen if t < 1.9)  # hold and still: grasped throughout
    assert 2.0 <= held_until < 2.8  # let go once `open` began (at 2 s)
    assert not any(g for t, g in seen if t > 3.0)  # and `after` did not close it again
