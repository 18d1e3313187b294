"""Hard constraints hold on every cycle: whatever the projection ends with (its iteration cap,
a QP status other than solved), the target the runtime uses is within 1e-6 of the hard rows,
and the fallback it took is reported in the StepResult and as an event."""

from __future__ import annotations

import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sctc import ir
from sctc.codegen import compile_skill
from sctc.geometry import spatial
from sctc.runtime import RuntimeConfig, World, bind

sys.path.insert(0, str(Path(__file__).parent))
from skills import TCP, WORLD, one_phase, pose  # noqa: E402

HARD_TOL = 1e-6


def _manifold(kind: str, size: float, side: str) -> tuple[ir.Manifold, tuple[float, ...]]:
    """A hard manifold about the world origin and a start point that satisfies it."""
    if kind == "cone":
        half = 0.2 + 0.8 * size  # [rad]
        return ir.Manifold("m", "cone", TCP, WORLD, (("half_angle", half),)), (0.0, 0.0, 0.4)
    if kind == "cylinder":
        r = 0.2 + 0.4 * size
        params = (("radius", r), ("radius_tolerance", 0.01), ("min_height", 0.1))
        params += (("max_height", 0.9),)
        return ir.Manifold("m", "cylinder", TCP, WORLD, params), (r, 0.0, 0.5)
    if kind == "plane":
        side = {"inside": "below", "outside": "above"}.get(side, side)
        start = (0.3, 0.1, 0.5 + {"above": 0.05, "below": -0.05, "on": 0.0}[side])
        return ir.Manifold("m", "plane", TCP, WORLD, (("offset", 0.5), ("side", side))), start
    if kind == "sphere":
        r = 0.3 + 0.4 * size
        start_r = {"inside": 0.5 * r, "outside": 1.5 * r, "on": r}[side]
        params = (("radius", r), ("side", side))
        return ir.Manifold("m", "sphere", TCP, WORLD, params), (0.0, start_r * 0.6, start_r * 0.8)
    half = 0.05 + 0.3 * size
    params = (("lo", (0.4 - half, -half, 0.5 - half)), ("hi", (0.4 + half, half, 0.5 + half)))
    return ir.Manifold("m", "box", TCP, WORLD, params), (0.4, 0.0, 0.5)


def _violation(b, H: np.ndarray) -> float:
    """Hard-row violation at ``H`` evaluated from the compiled rows, not from the runtime."""
    ph = b.skill.phases[b.phase_index]
    g = np.array(ph.functions["rows"](H.ravel(order="F"), b.P)[0]).ravel()
    worst = 0.0
    for i, r in enumerate(ph.rows):
        if r.hard:
            worst = max(worst, r.lo - g[i], g[i] - r.hi)
    return worst


goal = st.tuples(
    st.sampled_from(ir.DOFS),
    st.floats(-1.5, 1.5),
    st.sampled_from(["eq", "ge", "le"]),
    st.floats(0.1, 100.0),
)


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    kind=st.sampled_from(["cone", "cylinder", "plane", "sphere", "box"]),
    size=st.floats(0.0, 1.0),
    side=st.sampled_from(["inside", "outside", "on"]),
    goals=st.lists(goal, min_size=0, max_size=3),
    step=st.tuples(st.floats(0.0005, 0.03), st.floats(0.005, 0.2)),
    inputs=st.lists(
        st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)), min_size=1, max_size=4
    ),
    tilt=st.floats(-0.5, 0.5),
)
def test_no_target_leaves_the_hard_rows(kind, size, side, goals, step, inputs, tilt):
    m, start = _manifold(kind, size, side)
    soft = []
    for i, (dof, value, op, weight) in enumerate(goals):
        lo, hi = {"eq": (value, value), "ge": (value, ir.INF), "le": (-ir.INF, value)}[op]
        soft.append(ir.Bound(f"goal{i}", ir.Dof(TCP, dof), lo, hi, ir.Softness(False, weight)))
    cfg = RuntimeConfig(max_step_m=step[0], max_step_rad=step[1])
    b = bind(compile_skill(one_phase(m, *soft)), World({}), pose(start, (tilt, 0, 0)), cfg)
    prev = b.target_pose
    assert _violation(b, prev) <= HARD_TOL  # the start is on the manifold
    for k in range(60):
        r = b.step(inputs[k % len(inputs)])
        H = r.target_pose
        assert np.isfinite(H).all()
        assert _violation(b, H) <= HARD_TOL, (r.status, r.fallback)
        assert r.violation <= HARD_TOL
        d = spatial.difference(prev, H)
        assert np.linalg.norm(d[:3]) <= step[0] + 1e-9
        assert r.fallback != "approach"  # the target never left the manifold
        prev = H


def test_sqp_at_its_cap_off_the_sphere_is_never_used():
    """A soft goal far away drags the target along a hard sphere, every cycle cut by the step
    bound: on today's packages the SQP ends at its 8-iteration cap 5e-4 off the sphere on some
    cycles. The runtime must not use such a target: it iterates more, restores, or holds."""
    sphere = ir.Manifold("shell", "sphere", TCP, WORLD, (("radius", 0.5), ("side", "on")))
    goal = ir.Bound("far_x", ir.Dof(TCP, "x"), 1.0, ir.INF, ir.Softness(False, 10.0))
    cfg = RuntimeConfig(max_step_m=0.003, max_step_rad=0.02)
    b = bind(compile_skill(one_phase(sphere, goal)), World({}), pose((0.0, 0.0, 0.5)), cfg)
    fallbacks = set()
    for _ in range(1000):
        r = b.step((0.0, 0.0, 0.0))
        assert _violation(b, r.target_pose) <= HARD_TOL
        fallbacks.add(r.fallback)
        if r.fallback is not None:
            assert any(e.kind == "hard_fallback" for e in b.log)
    assert r.target_pose[0, 3] > 0.45  # it still slid along the sphere towards the goal
    assert fallbacks <= {None, "iterations", "restoration", "last_feasible"}


def _capped(cfg: RuntimeConfig, **kw) -> RuntimeConfig:
    return replace(cfg, projection=replace(cfg.projection, **kw))


def test_fallback_chain_reports_each_step():
    """A soft goal outside a hard sphere: with one SQP iteration the projection ends off
    the sphere. More iterations fix it; without them, restoration does; with restoration
    disabled too, the previous target is kept. Each is reported."""
    sphere = ir.Manifold("shell", "sphere", TCP, WORLD, (("radius", 0.5), ("side", "inside")))
    goal = ir.Bound("far_x", ir.Dof(TCP, "x"), 0.4, ir.INF, ir.Softness(False, 10.0))
    H0 = pose((0.0, 0.0, 0.45))
    base = RuntimeConfig(max_step_m=10.0, max_step_rad=10.0)

    def first_step(**kw):
        cfg = replace(base, projection=replace(base.projection, max_sqp_iter=1, **kw))
        b = bind(compile_skill(one_phase(sphere, goal)), World({}), H0, cfg)
        r = b.step((0.0, 0.0, 0.0))
        assert r.fallback is not None  # the SQP itself ended off the sphere
        assert _violation(b, r.target_pose) <= HARD_TOL
        return b, r

    b, r = first_step(extra_sqp_iter=40, extra_budget_s=1e9)
    assert r.fallback == "iterations" and r.target_pose[0, 3] > 0.2
    assert b.log[-1].kind == "hard_fallback" and b.log[-1].detail.startswith("iterations")

    b, r = first_step(extra_sqp_iter=0)
    assert r.fallback == "restoration" and r.target_pose[0, 3] > 0.2
    assert b.log[-1].detail.startswith("restoration")

    b, r = first_step(extra_sqp_iter=0, restore_iter=0)
    assert r.fallback == "last_feasible"
    np.testing.assert_array_equal(r.target_pose, H0)


def test_a_phase_entered_off_its_constraints_approaches_them_monotonically():
    """A hard plane 5 cm above the start: the step bound lets the target reach it over
    several cycles; each is reported as "approach" and the violation shrinks every cycle."""
    plane = ir.Manifold("floor", "plane", TCP, WORLD, (("offset", 0.55), ("side", "above")))
    cfg = RuntimeConfig(max_step_m=0.004, max_step_rad=0.02)
    b = bind(compile_skill(one_phase(plane)), World({}), pose((0.3, 0.0, 0.5)), cfg)
    seen, last = [], np.inf
    for _ in range(30):
        r = b.step((0.0, 0.0, 0.0))
        seen.append(r.fallback)
        if r.fallback == "approach":
            assert r.violation < last
            last = r.violation
    assert seen[0] == "approach"
    assert seen[-1] is None and r.target_pose[2, 3] == pytest.approx(0.55, abs=HARD_TOL)
