"""Step API: bad input, world glitches, FSM re-evaluation, livelock, step bound, autos."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from ir_examples import pour_water_world

from sctc import ir
from sctc.codegen import compile_skill
from sctc.runtime import MeasuredState, RuntimeConfig, UserInput, World, bind

sys.path.insert(0, str(Path(__file__).parent))
from skills import TCP, XYZ, one_phase, pose, z_bound  # noqa: E402

NAN, INF = float("nan"), float("inf")


@pytest.mark.parametrize(
    "bad",
    [
        (NAN, 0.0, 0.0),
        (0.0, INF, 0.0),
        (0.0, 0.0, -INF),
        (1.5, 0.0, 0.0),
        (0.0, 0.0),
        UserInput((0.0, 0.0, 0.0), trigger=NAN),
        "garbage",
        None,
    ],
)
def test_bad_input_holds_the_target_and_logs(pour_bound, bad):
    b = pour_bound
    for _ in range(5):
        b.step((0.0, 0.0, 0.0))
    before = b.target_pose
    r = b.step(bad)
    assert r.status == "hold"
    np.testing.assert_array_equal(r.target_pose, before)
    assert [e.kind for e in r.events] == ["input_rejected"]
    assert b.log[-1].kind == "input_rejected"
    assert np.isfinite(r.target_pose).all()
    r2 = b.step((0.0, 0.0, 0.0))  # recovers on the next good input
    assert r2.status != "hold"


def test_nan_world_and_wrench_are_rejected_and_never_reach_the_target(pour_bound):
    b = pour_bound
    bad = np.full((4, 4), NAN)
    r = b.step((0.5, 0.0, 0.0), MeasuredState(wrench=[NAN] * 6, objects={"target": bad}))
    assert np.isfinite(r.target_pose).all()
    assert {e.kind for e in r.events} == {"world_rejected"}


def test_object_pose_jump_is_limited_by_the_step_bound(pour_bound):
    b = pour_bound
    L = b.layout
    i = L.object_pose("target")
    before = b.P[i : i + 16].reshape(4, 4, order="F").copy()
    jumped = before.copy()
    jumped[:3, 3] += (1.0, 0.0, 0.0)
    r = b.step((0.0, 0.0, 0.0), MeasuredState(objects={"target": jumped}))
    after = b.P[i : i + 16].reshape(4, 4, order="F")
    assert np.linalg.norm(after[:3, 3] - before[:3, 3]) == pytest.approx(b.cfg.max_step_m)
    assert "world_limited" in [e.kind for e in r.events]


def test_target_never_jumps_more_than_the_step_bound():
    cfg = RuntimeConfig(max_step_m=0.002, max_step_rad=0.01)
    skill = compile_skill(one_phase(z_bound("high", 1.0, ir.INF)))
    b = bind(skill, World({}), pose((0.0, 0.0, 0.0)), cfg)
    prev = b.target_pose
    kinds = []
    for _ in range(50):
        r = b.step((1.0, 1.0, 1.0))
        kinds += [e.kind for e in r.events]
        assert np.linalg.norm(r.target_pose[:3, 3] - prev[:3, 3]) <= 0.002 + 1e-12
        prev = r.target_pose
    assert "step_limited" in kinds


def _chain(guard_ab, guard_bc, guard_ba=None) -> ir.Skill:
    ta = (ir.Transition("b", guard_ab),)
    tb = (ir.Transition("c", guard_bc),) + ((ir.Transition("a", guard_ba),) if guard_ba else ())
    return ir.Skill(
        "fsm",
        (),
        ir.Interface(),
        (
            ir.Phase("a", (XYZ,), transitions=ta, initial=True),
            ir.Phase("b", (XYZ,), transitions=tb),
            ir.Phase("c", (XYZ,), terminal="success"),
        ),
    )


def test_new_phase_guards_are_evaluated_again_in_the_same_cycle():
    high = ir.Compare(ir.Dof(TCP, "z"), ">", 0.5)
    b = bind(compile_skill(_chain(high, high)), World({}), pose((0, 0, 1.0)))
    r = b.step((0.0, 0.0, 0.0))
    assert r.phase == "c" and r.terminal == "success"
    assert [e.detail for e in r.events if e.kind == "phase_entered"] == ["from a", "from b"]


def test_trigger_fires_at_most_one_transition_per_press():
    b = bind(compile_skill(_chain(ir.Trigger(), ir.Trigger())), World({}), pose((0, 0, 0)))
    assert b.step(UserInput((0, 0, 0), True)).phase == "b"
    assert b.step(UserInput((0, 0, 0), True)).phase == "b"  # still held: no new edge
    b.step(UserInput((0, 0, 0), False))
    assert b.step(UserInput((0, 0, 0), True)).phase == "c"


def test_livelock_is_reported_and_step_returns():
    always = ir.Compare(ir.Const(1.0), ">", 0.0)
    never = ir.Compare(ir.Const(0.0), ">", 1.0)
    cfg = RuntimeConfig(max_transitions=5)
    b = bind(compile_skill(_chain(always, never, always)), World({}), pose((0, 0, 0)), cfg)
    r = b.step((0.1, 0.0, 0.0))
    kinds = [e.kind for e in r.events]
    assert kinds.count("phase_entered") == 5 and kinds[-1] == "livelock"
    assert np.isfinite(r.target_pose).all() and r.status != "hold"


def test_hysteresis_as_written(pour_bound):
    """tilt -> translate only beyond 0.27 m although translate -> tilt is below 0.25 m."""
    tilt = pour_bound.skill.phases[pour_bound.skill.phase_index("tilt")]
    assert tilt.transitions == ("pour", "translate")


def test_auto_motion_lifts_and_then_hands_over(pour_bound):
    b = pour_bound
    z0 = b.target_pose[2, 3]
    progress = []
    for _ in range(1001):
        r = b.step((0.0, 0.0, 0.0))
        progress.append(r.progress)
    assert r.phase == "translate"
    assert b.target_pose[2, 3] - z0 == pytest.approx(0.10, abs=1e-9)
    assert progress[0] > 0 and progress[999] == pytest.approx(1.0)
    assert np.all(np.diff(progress[:1000]) >= -1e-12)
    # user input is muted while the auto motion runs
    b2 = bind(
        b.skill,
        World(pour_water_world()["objects"], pour_water_world()["grasps"]),
        pour_water_world()["ee"],
    )
    r = b2.step((1.0, 0.0, 0.0))
    assert r.target_pose[0, 3] == pytest.approx(pour_water_world()["ee"][0, 3], abs=1e-12)


def test_pour_water_runs_through_its_phases_without_violation(pour_bound):
    b = pour_bound
    seen, worst = [], 0.0
    for k in range(9000):
        if k < 1000:
            u = (0.0, 0.0, 0.0, 0.0)
        elif k < 6000:
            u = (0.3, -0.7, -0.3 if k < 2000 else 0.0, 0.0)
        else:
            u = (0.4, 0.2, 0.0, 1.0 if k == 8800 else 0.0)
        r = b.step(u)
        worst = max(worst, r.violation)
        if not seen or seen[-1] != r.phase:
            seen.append(r.phase)
    assert seen[:4] == ["lift", "translate", "tilt", "pour"], seen
    assert seen[-1] == "done"
    assert worst <= 1e-6


def test_bind_reports_missing_roles(pour):
    from sctc.runtime import BindError

    with pytest.raises(BindError, match="target"):
        bind(pour, World({"bottle": np.eye(4)}), np.eye(4))


def test_step_limited_moves_keep_hard_constraints():
    """A soft goal far away drags the target along a hard sphere: every cycle is clipped by
    the step bound, and the clipped pose is pulled back onto the sphere."""
    sphere = ir.Manifold(
        "shell", "sphere", TCP, ir.WorldFrame("world", "origin"), (("radius", 0.5), ("side", "on"))
    )
    goal = ir.Bound("far_x", ir.Dof(TCP, "x"), 1.0, ir.INF, ir.Softness(False, 10.0))
    cfg = RuntimeConfig(max_step_m=0.003, max_step_rad=0.02)
    b = bind(compile_skill(one_phase(sphere, goal)), World({}), pose((0.0, 0.0, 0.5)), cfg)
    prev = b.target_pose
    statuses = set()
    for _ in range(1000):
        r = b.step((0.0, 0.0, 0.0))
        statuses.add(r.status)
        assert r.violation <= 1e-6  # RuntimeConfig.hard_tol
        assert np.linalg.norm(r.target_pose[:3, 3]) == pytest.approx(0.5, abs=1e-6)
        assert np.linalg.norm(r.target_pose[:3, 3] - prev[:3, 3]) <= 0.003 + 1e-12
        prev = r.target_pose
    assert "bounded" in statuses
    assert r.target_pose[0, 3] > 0.45  # it slid along the sphere towards the soft goal


def test_force_grasp_and_time_guards():
    push = ir.Compare(ir.Force(direction=(0.0, 0.0, 1.0)), ">", 10.0)
    held = ir.GraspState("cup", True)
    late = ir.Compare(ir.TimeInPhase(), ">=", 0.0049)
    skill = ir.Skill(
        "guards",
        (ir.Parameter("cup", "cup"),),
        ir.Interface(),
        (
            ir.Phase("a", (XYZ,), transitions=(ir.Transition("b", push),), initial=True),
            ir.Phase("b", (XYZ,), transitions=(ir.Transition("c", held),)),
            ir.Phase("c", (XYZ,), transitions=(ir.Transition("d", late),)),
            ir.Phase("d", terminal="success"),
        ),
    )
    b = bind(compile_skill(skill), World({"cup": np.eye(4)}), np.eye(4))
    assert b.step((0, 0, 0), MeasuredState(wrench=[0, 0, 5, 0, 0, 0])).phase == "a"
    assert b.step((0, 0, 0), MeasuredState(wrench=[0, 0, 12, 0, 0, 0])).phase == "b"
    assert b.step((0, 0, 0)).phase == "b"
    assert b.step((0, 0, 0), MeasuredState(grasped={"cup": True})).phase == "c"
    phases = [b.step((0, 0, 0)).phase for _ in range(8)]
    assert phases.index("d") == 4  # entered c at t=0; 5 ms later (cycle 5 in c) it leaves


def test_guard_values_are_exposed(pour_bound):
    targets, fire, values = pour_bound.guard_values()
    assert targets == ("translate",) and fire.shape == (1,) and values.shape == (0,)
