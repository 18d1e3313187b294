"""Task files: the bundled tasks are data, their outcomes measured in the simulation, and a
wrong task file is a located diagnostic."""

from __future__ import annotations

import textwrap

import pytest

from sctc.episode import default_tasks
from sctc.episode.outcomes import JointOpen, LiquidIn, OffsetPast, Outcomes, SkillSuccess
from sctc.episode.taskfile import TaskFileError, load_tasks, parse_task
from sctc.sim import Simulation, load_scene


def test_the_bundled_tasks_are_task_files():
    tasks = default_tasks()
    assert {"pour_water", "open_drawer", "open_door", "press_switch"} <= set(tasks)
    pour, drawer, door = tasks["pour_water"], tasks["open_drawer"], tasks["open_door"]
    assert pour.binding == (("grasped", "thermos"), ("target", "mug"))
    assert (pour.start, pour.in_hand, pour.liquid, pour.safety_force) == (
        "in_hand",
        ("grasped",),
        True,
        25.0,
    )
    (lq,) = pour.criterion.items
    assert isinstance(lq, LiquidIn) and lq.fraction == 0.8
    assert (lq.source.radius, lq.source.height) == pytest.approx((0.034, 0.25))  # the class's
    assert (drawer.start, drawer.start_back, drawer.tracked) == (
        "before",
        0.15,
        (("drawer", "handle"),),
    )
    (j,) = drawer.criterion.items
    assert (j.joint, j.at_least) == ("drawer_slide", pytest.approx(0.2))
    hinge, through = door.criterion.items
    assert (hinge.joint, hinge.ever) == ("door_hinge", True)
    assert (through.of, through.ref, through.axis) == ("wheelchair.origin", "doorway.origin", "x")
    assert through.at_least == pytest.approx(0.65) and door.timeout_s == 240.0
    assert default_tasks()["open_door"].criterion is not door.criterion  # fresh state per run


def test_outcomes_measure_the_simulation():
    sim = Simulation(load_scene("drawer"))
    crit = Outcomes((JointOpen("drawer_slide", 0.2),))
    crit.bind(sim)
    assert not crit.done(sim) and crit.progress(sim) == pytest.approx(0.0, abs=0.01)
    adr = sim.model.joint("drawer_slide").qposadr[0]
    sim.data.qpos[adr] = 0.1
    assert crit.progress(sim) == pytest.approx(0.5, abs=1e-6) and not crit.done(sim)
    sim.data.qpos[adr] = 0.25
    assert crit.done(sim)
    sim = Simulation(load_scene("door"))
    crit = Outcomes(
        (
            JointOpen("door_hinge", 1.0, ever=True),
            OffsetPast("wheelchair.origin", "doorway.origin", "x", 0.65),
            SkillSuccess(),
        )
    )
    crit.bind(sim)
    adr = sim.model.joint("door_hinge").qposadr[0]
    sim.data.qpos[adr] = 1.2
    crit.progress(sim)  # the door stood open once: that outcome stays met
    sim.data.qpos[adr] = 0.0
    assert not crit.done(sim)
    through = crit.items[1]
    assert through.value(sim) == pytest.approx(-0.97, abs=1e-6)  # the chair before the door
    crit.on_terminal("success")
    base = sim.model.joint("base_x").qposadr[0]
    sim.data.qpos[base] = 0.97 + 0.65 + 0.01
    import mujoco

    mujoco.mj_forward(sim.model, sim.data)
    assert crit.done(sim)


def _task(tmp_path, text: str):
    p = tmp_path / "t.yaml"
    p.write_text(textwrap.dedent(text))
    return parse_task(p.read_text(), str(p))


def test_task_file_mistakes_are_located(tmp_path):
    task, diags = _task(
        tmp_path,
        """\
        skill: open_drawer.sct
        world: drawer
        start: {before: drawer, back: 15 parsecs}
        timeout: 90
        outcomes:
          - joint: {role: drawr, joint: slide, at_least: 20 cm}
          - poured: {}
          - offset: {of: wheelchair.origin, from: drawer.origin, along: w, at_least: 1 m}
        """,
    )
    assert task is None
    got = {(d.code, d.span.line, d.span.column) for d in diags}
    assert ("task-value", 3, 31) in got  # parsecs
    assert ("task-value", 4, 10) in got  # a bare 90: not a time
    assert ("task-role", 6, 19) in got  # drawr
    assert ("unknown-outcome", 7, 5) in got
    assert ("task-value", 8, 65) in got  # along: w
    role = next(d for d in diags if d.code == "task-role")
    assert role.hint == "did you mean `drawer`?"
    task, diags = _task(tmp_path, "skill: open_drawer.sct\nworld: drawer\n")
    assert task is None and [d.code for d in diags] == ["task-format"]  # no outcomes
    task, diags = _task(
        tmp_path,
        "skill: pour_water.sct\nworld: kitchen\noutcomes:\n"
        "  - liquid: {from: target, into: grasped, at_least: 80}\n",
    )
    assert [d.code for d in diags] == ["task-value"]  # 80 is not a fraction


def test_a_users_task_folder_adds_tasks(tmp_path, monkeypatch):
    (tmp_path / "tasks").mkdir()
    (tmp_path / "tasks" / "reach_mug.yaml").write_text(
        textwrap.dedent(
            """\
            # bound by class: the skill's one container role takes the mug (no bind: given)
            skill: reach.sct
            world: drawer
            outcomes:
              - skill: success
              - joint: {role: box, joint: slide, at_least: 5 cm}
            """
        )
    )
    (tmp_path / "tasks" / "reach.sct").write_text(
        'import "lib/motion.sct"\n\nskill reach(box: drawer)\n  interface: x1, x2, x3, trigger\n'
        "  phase go initial\n    use translate()\n    -> done success when trigger\n"
    )
    monkeypatch.setenv("SCTC_PATH", str(tmp_path))
    tasks = load_tasks()
    t = tasks["reach_mug"]
    assert t.binding == (("box", "drawer"),) and t.start == "home"
    assert [type(o) for o in t.criterion.items] == [SkillSuccess, JointOpen]
    (tmp_path / "tasks" / "open_drawer.yaml").write_text("skill: x.sct\nworld: drawer\n")
    with pytest.raises(TaskFileError) as e:
        load_tasks()
    assert e.value.diagnostics[0].code == "duplicate-task"


def test_liquid_outcomes_need_a_container_class(tmp_path):
    task, diags = _task(
        tmp_path,
        """\
        skill: open_door.sct
        world: door
        outcomes:
          - liquid: {from: door, into: doorway, at_least: 0.5}
        """,
    )
    assert task is None and {d.code for d in diags} == {"task-value"}
    assert "holds no liquid" in diags[0].message and "inner_radius" in diags[0].hint


def test_the_docs_task_file_is_the_bundled_one():
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    doc = (root / "docs" / "tasks.md").read_text()
    example = doc.split("```yaml\n", 1)[1].split("```", 1)[0]
    task, diags = parse_task(example, str(root / "models" / "tasks" / "example.yaml"))
    assert task is not None and not diags, diags
    bundled = default_tasks()["open_drawer"]
    for field in ("skill", "binding", "start", "start_back", "tracked", "timeout_s"):
        assert getattr(task, field) == getattr(bundled, field), field


def test_placements_vary_within_the_declared_ranges():
    import numpy as np

    from sctc.episode.vary import apply, draw

    door = default_tasks()["open_door"]
    (g,) = door.vary
    assert g.instances == ("door", "doorway")
    assert (g.lateral, g.depth, g.yaw) == pytest.approx((0.15, 0.15, np.radians(10)))
    offsets = [draw(door.vary, s)[0] for s in range(200)]
    assert offsets[3] == draw(door.vary, 3)[0]  # reproducible per seed
    assert (
        max(abs(o.lateral) for o in offsets) <= 0.15 and max(abs(o.yaw) for o in offsets) <= g.yaw
    )
    assert max(abs(o.lateral) for o in offsets) > 0.12  # the range is used
    H = np.eye(4)
    H[:3, 3] = (0.97, -0.38, 0.0)
    chair = np.eye(4)
    out = apply({"door": H, "doorway": H.copy(), "wheelchair": chair}, draw(door.vary, 7))
    np.testing.assert_allclose(out["door"], out["doorway"])  # they move together
    o = draw(door.vary, 7)[0]
    np.testing.assert_allclose(out["door"][:3, 3], (0.97 + o.depth, -0.38 + o.lateral, 0.0))
    assert np.degrees(np.arctan2(out["door"][1, 0], out["door"][0, 0])) == pytest.approx(
        np.degrees(o.yaw)
    )


def test_a_reach_outcome_measures_distance_and_tilt(tmp_path):
    from sctc.episode.outcomes import Reached
    from sctc.sim.build import scene_source

    task, diags = _task(
        tmp_path,
        """\
        skill: pour_water.sct
        world: kitchen
        outcomes:
          - reach: {of: target.opening, to: wheelchair.mouth, within: 3 cm, tilt_at_most: 35 deg}
        """,
    )
    assert not diags, diags
    (reach,) = task.criterion.items
    assert isinstance(reach, Reached) and reach.of == "mug.opening"
    assert reach.to == "wheelchair.mouth" and reach.tilt_at_most == pytest.approx(0.6109, 1e-3)
    from sctc.objects.world import load_world

    w, _ = load_world("kitchen")
    sim = Simulation(load_scene(scene_source(w)))
    reach.bind(sim)
    f = sim.frames()
    gap = float(sum((f["mug.opening"][:3, 3] - f["wheelchair.mouth"][:3, 3]) ** 2) ** 0.5)
    assert reach.value(sim) == pytest.approx(gap) and not reach.holds(sim)
    assert reach.tilt(sim) == pytest.approx(0.0, abs=1e-6)
    bad = "  - reach: {of: target.opening, to: wheelchair.mouth, within: 3 kg}\n"
    _, diags = _task(tmp_path, "skill: pour_water.sct\nworld: kitchen\noutcomes:\n" + bad)
    assert [(d.code, d.span.line) for d in diags] == [("task-value", 4)]


def test_a_broken_task_file_leaves_the_others_and_says_why(tmp_path, monkeypatch):
    import subprocess
    import sys

    (tmp_path / "tasks").mkdir()
    (tmp_path / "tasks" / "half_written.yaml").write_text("skill: open_drawer.sct\nworld: drwer\n")
    monkeypatch.setenv("SCTC_PATH", str(tmp_path))
    assert "open_drawer" in default_tasks() and "half_written" not in default_tasks()
    cmd = [sys.executable, "-m", "sctc.cli", "run", "half_written"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert r.returncode != 0 and "task `half_written` does not load" in r.stderr
    assert "half_written.yaml:2:8" in r.stderr and "Traceback" not in r.stderr


def test_an_offset_is_read_from_mujocos_arrays_as_from_the_frames():
    import mujoco
    import numpy as np

    sim = Simulation(load_scene("door"))
    ref = next(n for n in sim.frames() if n.startswith("door."))
    rng = np.random.default_rng(3)
    for axis in ("x", "y", "z"):
        o = OffsetPast("ee.tcp", ref, axis, 0.1)
        assert o.value(sim) == o.value_in(sim.frames())  # unbound: through the 4x4 poses
        o.bind(sim)
        for _ in range(20):
            sim.data.qpos[:] += rng.normal(scale=0.05, size=sim.data.qpos.shape)
            mujoco.mj_kinematics(sim.model, sim.data)
            assert o.value(sim) == o.value_in(sim.frames())  # to the bit
