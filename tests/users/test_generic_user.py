"""The generic simulated user pursues any skill's goal from the phase's exits, as the tablet
states them (sctc.codegen.goals), and the task's declared outcomes: no task-specific code."""

from __future__ import annotations

from pathlib import Path

from sctc import ir
from sctc.codegen.goals import _dnf, phase_exits, steps_to_success
from sctc.episode.episode import Episode
from sctc.objects.db import load_db
from sctc.paths import skills_dir
from sctc.users import make_user
from sctc.users.goal import GoalIntent
from sctc.verify import check_file


def test_exits_of_the_drawer_skill():
    skill = check_file(skills_dir() / "open_drawer.sct", load_db()).skill
    assert steps_to_success(skill) == {
        "done": 0,
        "release": 1,
        "pull": 2,
        "grasp": 3,
        "approach": 4,
    }
    ex = dict(zip([p.name for p in skill.phases], phase_exits(skill)))
    (to_grasp,) = ex["approach"]
    assert to_grasp["target"] == "grasp" and to_grasp["steps"] == 3
    (alt,) = to_grasp["alternatives"]
    kinds = sorted(c["kind"] for c in alt)
    assert kinds == ["compare", "trigger"]
    dist = next(c for c in alt if c["kind"] == "compare")
    assert dist["op"] == "<" and abs(dist["value"] - 0.05) < 1e-12
    assert dist["expr"]["kind"] == "distance" and dist["expr"]["b"]["role"] == "drawer"
    back = next(e for e in ex["grasp"] if e["target"] == "approach")
    assert back["steps"] == 4
    assert {"kind": "grasped", "role": "drawer", "grasped": True, "negated": True} in (
        back["alternatives"][0]
    )


def test_guards_become_alternatives():
    t = ir.Trigger()
    near = ir.Compare(ir.TimeInPhase(), "<", 1.0)
    g = ir.Not(ir.And((t, ir.Or((near, ir.AutoDone())))))
    alts = _dnf(g)  # not (t and (near or done)) == (not t) or (not near and not done)
    assert [sorted(c["kind"] for c in a) for a in alts] == [["trigger"], ["auto_done", "compare"]]
    assert all(c.get("negated") for a in alts for c in a)


def test_one_user_for_every_task_and_both_controls():
    """No task-specific user code: the generic user, which under manual control tracks its
    own plan of the same skill with the same goal-seeking core."""
    from sctc.users.plan import PlanIntent
    from sctc.users.tasks import make_intent

    assert isinstance(make_intent("shared"), GoalIntent)
    manual = make_intent("manual")
    assert isinstance(manual, PlanIntent) and isinstance(manual.goal, GoalIntent)
    import sctc.users as users

    left = {p.stem for p in Path(users.__file__).parent.glob("*.py")}
    assert not left & {"pour", "handles"}


def test_generic_user_opens_the_drawer():
    ep = Episode("open_drawer", make_user("generic:semg", 0), seed=0)
    assert isinstance(ep.user.intent, GoalIntent)
    while ep.advance():
        pass
    res = ep.finish()
    assert res.success, res.metrics
    assert {"grasp", "pull"} <= set(res.metrics["phases_visited"])


def _door_against_a_closer(clear_gain: float) -> float:
    """The door's opening [rad] after 20 s of probing: channel 0 moves the hand's target
    along the swing (0.1 rad/s pushed fully), channel 1 does nothing. The leaf follows the
    target with a lag (0.5 s: the closer, the compliant hand) and still swings on from the
    phase before (its run-out peaks above where the first trial settles)."""
    from types import SimpleNamespace

    import numpy as np

    from sctc.users.goal import GoalIntent

    mapping = np.zeros((6, 2))
    mapping[0, 0] = mapping[1, 1] = 1.0
    obs = SimpleNamespace(mapping=mapping, frames={}, target_pose=np.eye(4))
    gi = GoalIntent()
    gi.reset()
    gi.clear_gain = clear_gain
    target, angle, run_out, dt = 0.14, 0.14, 0.12, 0.01
    for k in range(int(20 / dt)):
        push = float(gi._probing(obs, angle + run_out, True, np.zeros(3), k * dt).v[0])
        target = max(0.1, target + dt * 0.1 * push)  # the closed door stops the target
        angle += dt * (target - angle) / 0.5
        run_out *= 1.0 - dt / 0.8 if k > 50 else 1.0  # it swings on, then comes back
    return angle


def test_probing_keeps_a_channel_that_works_against_a_spring():
    """A door's closer: the angle rises while the user pushes the right channel and falls
    back between trials, so the best angle seen (in the last phase's run-out) may never
    come again within a trial. A trial that itself moves the angle on clearly helps."""
    assert _door_against_a_closer(0.01) > 0.6  # the user keeps pushing it open
    # judged against the best seen only, every trial looks like winning back lost ground
    assert _door_against_a_closer(float("inf")) < 0.3


def test_the_same_user_opens_the_drawer_under_manual_control():
    """Manual control: the user tracks its plan of the skill mode by mode, closes the hand
    with the skill's own grasp preset, and pulls the drawer open."""
    ep = Episode("open_drawer", make_user("spacemouse", 1), "manual", seed=1)
    assert ep.manual_ctl.cfg.hand_close == "hook" and ep.manual_ctl.cfg.hand_open == "ready"
    assert ep.manual_ctl.cfg.safety_force == 60.0  # the skill's (and the task's) threshold
    modes = set()
    while ep.advance():
        modes.add(ep.phase)
    res = ep.finish()
    assert res.success, res.metrics
    assert {"manual:translation", "manual:fingers"} <= modes
    assert res.metrics["mode_switches"] >= 2
    plan = ep.user.intent.plan
    assert plan.phase in ("pull", "release")  # the plan followed the skill to its pull
