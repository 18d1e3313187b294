"""`auto drive to FRAME`: the chair parks itself at a frame of the world, backing up to line
up with it when it stands beside it, the arm riding along."""

from __future__ import annotations

import json
import math

import numpy as np

from sctc.control.parking import goal_errors
from sctc.episode import Command, run_episode
from sctc.episode.tasks import task_for_world
from sctc.objects.binding import bind_roles
from sctc.objects.db import load_db
from sctc.objects.world import load_world
from sctc.verify import check_file

SKILL = """\
skill line_up(doorway: doorway)
  interface: x1, x2, x3, trigger
  phase line_up initial
    auto drive to doorway.stand within 25 s
    hand ready
    -> done success when auto done
    -> gave_up abort when time_in_phase > 26 s
  phase done success
    hand ready
  phase gave_up abort
"""

# the chair stopped 12 cm to the left of the doorway's line, 10 cm short and turned by 6 deg
WORLD = """\
scene: door
wheelchair: {xyz: [0.20, 0.12, 0], rpy: [0, 0, 0.105]}
objects:
  door: {class: door, xyz: [0.97, -0.38, 0]}
  doorway: {class: doorway, xyz: [0.97, -0.38, 0]}
start: {arm: [-84 deg, -72 deg, 125 deg, -83 deg, 64 deg, -115 deg, -26 deg]}
"""


class Still:
    def reset(self, seed, task, control) -> None:
        pass

    def act(self, obs) -> Command:
        return Command((0.3, 0.0, 0.0), True)  # ignored while the chair drives itself


def test_the_chair_lines_up_with_the_doorway(tmp_path):
    (tmp_path / "line_up.sct").write_text(SKILL)
    (tmp_path / "off.yaml").write_text(WORLD)
    skill = check_file(tmp_path / "line_up.sct").skill
    assert skill.phase("line_up").drive is not None
    db = load_db()
    world, _ = load_world(str(tmp_path / "off.yaml"), db)
    binding = bind_roles(skill, world, db)
    task = task_for_world(
        skill, tmp_path / "line_up.sct", world.path, world.scene, binding.roles, timeout_s=30.0
    )
    poses = []
    res = run_episode(
        task,
        Still(),
        out_dir=tmp_path / "run",
        hook=lambda t, sim: poses.append((sim.state().H_chair, sim.tcp_pose())),
    )
    assert res.success, res.reason
    events = json.loads((tmp_path / "run" / "events.json").read_text())
    assert [e["detail"] for e in events if e["kind"] == "drive"][-1] == "parked"
    # where it stands: doorway.stand, 67 cm before the hinge's plane, on the opening's centre
    goal = np.eye(4)
    goal[:3, 3] = (0.97 - 0.67, -0.38 + 0.38, 0.0)
    ex, ey, eth = goal_errors(poses[-1][0], goal)
    assert abs(ex) < 0.02 and abs(ey) < 0.02 and abs(eth) < math.radians(2.0)
    # it backed up to get into line: a chair cannot move sideways
    xs = [H[0, 3] for H, _ in poses]
    assert min(xs) < 0.20 - 0.2
    # the arm rode along: the hand kept its place relative to the chair
    rel0 = np.linalg.inv(poses[0][0]) @ poses[0][1]
    rel1 = np.linalg.inv(poses[-1][0]) @ poses[-1][1]
    assert np.linalg.norm(rel1[:3, 3] - rel0[:3, 3]) < 0.03


def test_the_drive_goal_is_the_compiled_functions_value(tmp_path):
    from sctc.codegen.compile import compile_skill
    from sctc.runtime.step import World, bind

    (tmp_path / "line_up.sct").write_text(SKILL)
    skill = compile_skill(check_file(tmp_path / "line_up.sct").skill)
    rng = np.random.default_rng(5)
    f = skill.phases[skill.phase_index("line_up")].functions["drive_goal"]
    seen = set()
    for _ in range(5):
        H = np.eye(4)
        H[:3, 3] = rng.uniform(-1.0, 1.0, 3)
        H_ee = np.eye(4)
        H_ee[:3, 3] = rng.uniform(0.2, 0.8, 3)
        rt = bind(skill, World(objects={"doorway": H}), H_ee)
        for _ in range(3):  # the bound buffer reads the runtime's arrays at each call
            goal = rt.drive_goal()
            want = np.array(f(rt.H_prev, rt.P)).reshape(4, 4, order="F")
            assert goal is not None and goal.tobytes() == want.tobytes()
            seen.add(goal.tobytes())
            H_ee[:3, 3] += 0.05
            rt.move_target(H_ee)
            rt.P[rt.layout.object_pose("doorway") + 12] += 0.1  # the doorway's x [m]
    assert len(seen) == 15  # the doorway moved between calls, and the goal with it
    rt.phase_index = skill.phase_index("done")
    assert rt.drive_goal() is None
