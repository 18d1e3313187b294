"""The safety force is the external force net of the held object's known weight."""

from __future__ import annotations

from sctc.episode import Command, run_episode
from sctc.episode.tasks import task_for_world
from sctc.objects.binding import bind_roles
from sctc.objects.db import load_db
from sctc.objects.world import load_world
from sctc.verify import check_file

# The thermos (0.9 kg with its water: about 9 N) lifted off the table and held still under
# a 6 N threshold: the observer reads its weight, which is no contact.
SKILL = """\
skill hold_still(cup: bottle in hand)
  interface: x1, x2, x3, trigger
  safety force > 6 N
  phase lift initial
    auto move wheelchair.origin.z by 10 cm within 2 s
    hand power grasp cup stiffness 0.5 N*m/rad
    -> hold when auto done
  phase hold
    hand power grasp cup stiffness 0.5 N*m/rad
    -> done success when time_in_phase > 1.5 s
  phase done success
    hand power grasp cup stiffness 0.5 N*m/rad
"""


class Still:
    def reset(self, seed, task, control) -> None:
        pass

    def act(self, obs) -> Command:
        return Command((0.0, 0.0, 0.0), False)


def test_a_held_objects_weight_does_not_trip_the_safety(tmp_path):
    path = tmp_path / "hold.sct"
    path.write_text(SKILL)
    skill = check_file(path).skill
    db = load_db()
    world, _ = load_world("kitchen", db)
    binding = bind_roles(skill, world, db)
    task = task_for_world(skill, path, world.path, world.scene, binding.roles, timeout_s=6.0)
    res = run_episode(task, Still(), out_dir=tmp_path / "run")
    assert res.metrics["safety_trips"] == 0, res.reason
    assert res.success
