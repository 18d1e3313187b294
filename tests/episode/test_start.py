"""How an episode starts: the arm's posture found once per world (the IK's restarts are
the same for every trial), and the settling moves on the compiled cycle, bit for bit."""

from __future__ import annotations

import numpy as np

from sctc.episode import start
from sctc.episode.prepare import resolve_task, set_up
from sctc.objects.world import load_world
from sctc.sim.build import scene_source


def _drawer():
    task = resolve_task("open_drawer")
    w, _ = load_world(task.world)
    return task, w


def test_a_start_posture_is_found_once_per_scene_and_placements(monkeypatch):
    from sctc.episode.perception import pose_matrix

    task, w = _drawer()
    scene = scene_source(w)
    placements = {i.name: pose_matrix(i.pose) for i in w.instances}
    placements["wheelchair"] = pose_matrix(w.wheelchair)
    calls = []
    ik = start._ik
    monkeypatch.setattr(start, "_ik", lambda *a, **k: calls.append(1) or ik(*a, **k))
    monkeypatch.setattr(start, "_POSTURES", {})
    robot = start.RobotModel()
    G1, q1 = start._posture(robot, scene, placements, "drawer", 0.15)
    G2, q2 = start._posture(robot, scene, placements, "drawer", 0.15)
    assert len(calls) == 1 and np.array_equal(q1, q2) and np.array_equal(G1, G2)
    q2[0] += 1.0  # a copy: the cached posture stays as found
    assert np.array_equal(start._posture(robot, scene, placements, "drawer", 0.15)[1], q1)
    moved = dict(placements)
    moved["drawer"] = moved["drawer"].copy()
    moved["drawer"][0, 3] += 0.01
    start._posture(robot, scene, moved, "drawer", 0.15)
    start._posture(robot, scene, placements, "drawer", 0.10)
    assert len(calls) == 3  # another placement, another distance: solved anew
    assert start._start_key("kitchen", placements, "drawer", 0.15) is None  # a bare name


def test_the_compiled_settling_leaves_the_state_the_python_one_does(monkeypatch):
    """The pour starts with the thermos in hand: 2.4 s of the stack closing the hand."""
    task = resolve_task("pour_water")
    sims = []
    for native in (True, False):
        monkeypatch.setattr(start, "_POSTURES", {})
        if not native:
            monkeypatch.setattr(start, "native_cycle", lambda sim, stack: None)
        sims.append(set_up(task).sim)
    a, b = (s.data for s in sims)
    assert a.time == b.time > 2.0
    for name in ("qpos", "qvel", "act", "qacc_warmstart", "xfrc_applied"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name


def test_a_skill_is_compiled_once_per_process_and_again_when_it_changes(monkeypatch, tmp_path):
    import dataclasses

    from sctc.episode import prepare
    from sctc.native.skill import skill_functions

    task, w = _drawer()
    db = prepare.load_db()
    calls = []
    compile_skill = prepare.compile_skill
    monkeypatch.setattr(prepare, "_COMPILED", {})
    monkeypatch.setattr(
        prepare, "compile_skill", lambda s: calls.append(s.name) or compile_skill(s)
    )
    a, b = prepare.load_skill(task, w, db), prepare.load_skill(task, w, db)
    assert a is b and calls == ["open_drawer"]
    # its compiled C functions too, for as long as the skill lives
    assert skill_functions(a) is skill_functions(a)
    # the same skill in another file (its source spans differ) is compiled anew
    src = prepare.skills_dir() / "open_drawer.sct"
    (tmp_path / "open_drawer.sct").write_text(src.read_text())
    c = prepare.load_skill(
        dataclasses.replace(task, skill=str(tmp_path / "open_drawer.sct")), w, db
    )
    assert c is not a and len(calls) == 2
    assert [p.name for p in c.phases] == [p.name for p in a.phases]
