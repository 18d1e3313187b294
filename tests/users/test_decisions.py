"""Users' decisions on constructed observations (runtime only, no physics)."""

from __future__ import annotations

import numpy as np
import pytest
from harness import ManualPourLoop, PourLoop, compiled

from sctc.users import SPACEMOUSE, Intent, SimulatedUser, make_user
from sctc.users.geometry import channels_for, ee_twist
from sctc.users.observation import Observation


def test_least_squares_drives_towards_goal():
    rng = np.random.default_rng(0)
    for _ in range(20):
        M = np.zeros((6, 3))
        M[:3] = rng.normal(size=(3, 3)) * 0.08
        v = rng.normal(size=3) * 0.05
        c = channels_for(M, np.concatenate([v, np.zeros(3)]))
        assert np.all(np.abs(c) <= 1 + 1e-12)
        assert (M @ c)[:3] @ v > 0  # moves towards the goal


def test_least_squares_ignores_unmapped_channels():
    M = np.zeros((6, 3))
    M[2, 2] = 0.08
    c = channels_for(M, np.array([0.1, 0.1, 0.04, 0, 0, 0]))
    assert c[0] == 0 and c[1] == 0 and c[2] == pytest.approx(0.5)


def test_least_squares_with_nearly_parallel_columns():
    """The pour phase maps x1 and x2 to the same rotation (normalized_scalar along the tip)."""
    col = np.array([-0.01, -0.05, 0.11, -1.0, 0.19, 0.0])
    M = np.column_stack([0.1 * col + 1e-3 * np.r_[1, 0, 0, 0, 0, 0], col, [0, 0, 0.08, 0, 0, 0]])
    want = 0.34 * col
    c = channels_for(M, want)
    assert c[1] > 0.3 and abs(c[0]) < 0.1
    assert (M @ c) @ want > 0.9 * np.linalg.norm(M @ c) * np.linalg.norm(want)


def test_rotation_about_a_point():
    tw = ee_twist(np.array([0.0, 0.1, 0.0]), np.zeros(3), np.array([0, 0, 1.0]), np.zeros(3))
    # rotating about a point 10 cm to the left moves the origin to +x
    assert tw[:3] == pytest.approx([0.1, 0, 0])


@pytest.mark.parametrize("profile", ["spacemouse", "semg"])
def test_shared_pour_reaches_pour_and_triggers_only_when_full(profile):
    loop = PourLoop()
    user = make_user(profile, 3)
    user.reset(3, "pour_water", "shared")
    phases, r = [], None
    for _ in range(4000):
        obs = loop.observe()
        if not phases or phases[-1] != obs.phase:
            phases.append(obs.phase)
        if obs.phase == "pour":
            loop.liquid["in_target"] = min(0.95, loop.liquid["in_target"] + 0.003)
        cmd = user.act(obs)
        if cmd.trigger:
            assert obs.phase == "pour" and loop.liquid["in_target"] > 0.5
        r = loop.step(cmd)
        if r.terminal:
            break
    assert phases[:4] == ["lift", "carry", "tilt", "pour"]
    assert r.terminal == "success"
    tip, mug = obs.frames["thermos.tip"][:3, 3], obs.frames["mug.opening"][:3, 3]
    assert np.hypot(*(tip - mug)[:2]) < 0.1  # from 0.23 m (the skill's own tip point differs)


def test_no_trigger_while_the_mug_stays_empty():
    """Nothing pours: the generic user tries the pour's channels, and presses only once no
    channel helps any more (the template allows no more tilt), never before."""
    loop = PourLoop()
    user = make_user("spacemouse", 0)
    user.reset(0, "pour_water", "shared")
    pressed = False
    for _ in range(3000):
        obs = loop.observe()
        cmd = user.act(obs)
        if cmd.trigger:
            assert obs.phase == "pour" and user.intent._exhausted
            pressed = True
        r = loop.step(cmd)
        if r.terminal:
            break
    assert pressed


def test_manual_pour_switches_modes_to_correct_the_tip():
    loop = ManualPourLoop()
    user = make_user("spacemouse", 1)
    user.reset(1, "pour_water", "manual")
    modes = []
    for _ in range(6000):
        obs = loop.observe()
        th = obs.frames["thermos.tip"]
        if not modes or modes[-1] != obs.phase:
            modes.append(obs.phase)
        if np.arccos(th[2, 2]) > 1.0:
            loop.liquid["in_target"] = min(0.95, loop.liquid["in_target"] + 0.003)
        cmd = user.act(obs)
        assert not cmd.trigger  # manual control has no click to give
        if loop.liquid["in_target"] >= 0.9 and not user.last_intent.w.any():
            break  # poured: the user stops
        loop.step(cmd)
    assert loop.liquid["in_target"] >= 0.9
    # translate, rotate, and back to translation at least once (rotation is about the TCP)
    assert modes[:2] == ["manual:translation", "manual:rotation"]
    assert modes.count("manual:translation") >= 2
    assert loop.mc.switches >= 3
    assert loop.mc.closed  # never opened the hand holding the thermos


def _drawer_obs(ee: np.ndarray, opened: float, phase: str, t: float = 0.0) -> Observation:
    origin = np.eye(4)
    origin[:3, 3] = (0.9 - opened, -0.3, 0.0)
    origin[:3, :3] = np.diag([-1.0, -1.0, 1.0])  # x out of the cabinet, towards the chair
    grasp = origin.copy()
    grasp[:3, 3] += origin[:3, :3] @ np.array([0.075, 0.0, 0.625])
    # as in the drawer scene: grasp z into the cabinet, x up
    grasp[:3, :3] = np.column_stack([[0, 0, 1.0], [0, -1.0, 0], -origin[:3, 0]])
    M = np.zeros((6, 3))
    M[:3, :3] = np.eye(3) * 0.08
    frames = {
        "drawer.origin": origin,
        "drawer.grasp": grasp,
        "ee.tcp": ee,
        "wheelchair.origin": np.eye(4),
    }
    sk = compiled("open_drawer")
    exits = sk.phases[sk.phase_index(phase)].exits
    return Observation(
        t,
        phase,
        (),
        None,
        frames,
        None,
        ee,
        M,
        False,
        "open_drawer",
        "shared",
        exits,
        {"drawer": "drawer"},
    )


def test_trigger_press_has_reaction_time_and_hold():
    user = SimulatedUser(SPACEMOUSE, 0)
    user.reset(0, "open_drawer", "shared")
    ee = np.eye(4)
    presses = []
    for k in range(300):
        t = k * 0.01
        obs = _drawer_obs(ee, 0.0, "approach", t)
        obs = obs._replace(frames={**obs.frames, "ee.tcp": obs.frames["drawer.grasp"]})
        presses.append(user.act(obs).trigger)
    first = presses.index(True) * 0.01
    expect = SPACEMOUSE.delay_s + SPACEMOUSE.trigger_delay_s
    assert expect - 0.02 <= first <= expect + 0.03
    held = np.diff(np.flatnonzero(np.diff(np.r_[0, presses, 0])))[0] * 0.01
    assert held == pytest.approx(SPACEMOUSE.trigger_hold_s, abs=0.021)


def test_intent_is_pure_observation():
    """Intents only read frames, liquid, phase, mapping: no simulator object needed."""
    loop = PourLoop()
    it = make_user("semg", 0).intent
    out = it(loop.observe(), 2.0, 1.5)
    assert isinstance(out, Intent) and out.point.shape == (3,)


def test_the_least_squares_are_numpys_to_the_last_bit():
    """channels_for calls numpy's LAPACK routine without its wrapper: the same bits, and
    numpy's own answer where the routine gives up."""
    from sctc.users.geometry import _lstsq

    rng = np.random.default_rng(0)
    for k in range(500):
        A, b = rng.normal(size=(6, 3)), rng.normal(size=6)
        if k % 3 == 0:
            A[:, 2] = A[:, 1] * (1 + 1e-10)  # rank deficient under rcond
        if k % 5 == 0:
            A[:, 0] = 0.0
        assert np.array_equal(_lstsq(A, b, 0.05), np.linalg.lstsq(A, b, rcond=0.05)[0])
    with pytest.raises(np.linalg.LinAlgError):
        _lstsq(np.full((6, 3), np.nan), np.ones(6), 0.05)


def test_the_channels_are_numpys_least_squares_to_the_last_bit():
    """channels_for checks its columns and scales on Python floats: the same bits as the
    numpy expressions it stands for, dead and near-dead columns and list input included."""

    def reference(M, tw, rot_weight=0.1, rcond=0.05):
        M = np.asarray(M, dtype=float)
        W = np.array([1.0, 1.0, 1.0, rot_weight, rot_weight, rot_weight])
        A, b = W[:, None] * M, W * np.asarray(tw, dtype=float)
        c = np.linalg.lstsq(A, b, rcond=rcond)[0]
        c = np.where(np.abs(M).sum(axis=0) > 1e-12, c, 0.0)
        peak = float(np.abs(c).max()) if c.size else 0.0
        return c / peak if peak > 1.0 else c

    rng = np.random.default_rng(3)
    for k in range(2000):
        n = 1 + k % 6
        M = rng.normal(size=(6, n)) * 10.0 ** rng.integers(-4, 3)
        if k % 4 == 0:
            M[:, k % n] = 0.0  # a channel that moves nothing
        if k % 9 == 0:
            M[:, 0] = 1e-13 * rng.normal(size=6)  # one that moves next to nothing
        tw = rng.normal(size=6) * 10.0 ** rng.integers(-3, 2)
        rw = (0.1, 1.0)[k % 2]
        args = (M.tolist(), list(tw)) if k % 5 == 0 else (M, tw)
        got, want = channels_for(*args, rot_weight=rw), reference(M, tw, rw)
        assert got.shape == want.shape and got.tobytes() == want.tobytes(), k


def test_the_manual_users_plan_runs_on_the_compiled_cycle():
    """The plan's cycle compiled (as the episode's runtime under shared control) keeps the
    interpreted plan's phases and targets, through the pour's transitions."""
    from harness import T_TH_GRASP, P

    from sctc.geometry.spatial import inv
    from sctc.runtime import MeasuredState, RuntimeConfig, UserInput, World, bind
    from sctc.users.plan import PlanIntent, _bind_plan

    th, mug = P((0.75, -0.25, 0.80)), P((0.85, -0.05, 0.75))
    world = World({"grasped": th, "target": mug}, {"grasped": inv(T_TH_GRASP)})
    skill, cfg = compiled("pour_water"), RuntimeConfig(dt=0.01)
    fast, nrt = _bind_plan(skill, world, th @ T_TH_GRASP, cfg)
    slow = bind(skill, world, th @ T_TH_GRASP, cfg, native=True)
    assert nrt is not None  # a compiler is at hand: the plan's cycle is compiled
    plan = PlanIntent()
    plan._native = nrt
    seen = MeasuredState(objects={"target": mug}, grasped={"grasped": True})
    phases = set()
    for k in range(3000):
        ui = UserInput((0.0, 0.0, 1.0) if k < 300 else (0.6, 0.4, 0.8), k % 400 == 399)
        plan._step(fast, ui, seen)
        slow.step(ui, seen)
        assert fast.phase == slow.phase
        np.testing.assert_allclose(fast.target_pose, slow.target_pose, atol=1e-12)
        phases.add(fast.phase)
    assert len(phases) >= 3 and nrt.native_cycles > 1000
