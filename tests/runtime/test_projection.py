"""Projection: identity when inactive, simultaneous vs sequential, QP cross-checks,
infeasible sets."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
import qpsolvers

from sctc import ir
from sctc.runtime.projection import ProjectionConfig, make_qp

sys.path.insert(0, str(Path(__file__).parent))
from skills import TCP, WORLD, one_phase, pose, project_once, z_bound  # noqa: E402


def test_projection_returns_input_when_no_constraint_is_active():
    H = pose((0.3, 0.1, 0.5), (0.1, 0.2, 0.3))
    for skill in (one_phase(), one_phase(z_bound("floor", 0.0, 1.0))):
        _, r = project_once(skill, H)
        assert r.status == "free" and r.iterations == 0
        np.testing.assert_allclose(r.target_pose, H, atol=1e-14)  # re-orthonormalised


def test_projection_moves_to_the_nearest_point_of_a_bound():
    H = pose((0.3, 0.1, 0.2), (0.1, 0.2, 0.3))
    _, r = project_once(one_phase(z_bound("floor", 0.5, 1.0)), H)
    assert r.status == "solved" and r.violation <= 1e-7
    expected = H.copy()
    expected[2, 3] = 0.5
    np.testing.assert_allclose(r.target_pose, expected, atol=1e-9)


def _plane_and_sphere():
    sphere = ir.Manifold(
        "ball",
        "sphere",
        TCP,
        ir.WorldFrame("world", "origin", ir.Pose((0, 0, 0.3))),
        (("radius", 0.3), ("side", "inside")),
    )
    return one_phase(z_bound("height", 0.5, ir.INF), sphere)


def test_sequential_violates_an_earlier_constraint_and_the_qp_does_not():
    H = pose((0.35, 0.0, 0.55))
    skill = _plane_and_sphere()
    _, seq = project_once(skill, H, mode="sequential")
    _, qp = project_once(skill, H, mode="qp")
    z_seq, p_qp = seq.target_pose[2, 3], qp.target_pose[:3, 3]
    assert z_seq < 0.5 - 1e-3  # the sphere undid the height constraint
    assert seq.violation > 1e-3
    assert qp.violation <= 1e-7
    assert p_qp[2] >= 0.5 - 1e-7
    assert np.linalg.norm(p_qp - (0, 0, 0.3)) <= 0.3 + 1e-7


def test_sequential_baseline_in_numpy_agrees_with_sequential_mode():
    from sctc.runtime.baseline import Baseline

    H = pose((0.35, 0.0, 0.55))
    skill = _plane_and_sphere()
    _, seq = project_once(skill, H, mode="sequential")
    base = Baseline(skill, {}, H)
    out = base.step(np.zeros(3))
    np.testing.assert_allclose(out[:3, 3], seq.target_pose[:3, 3], atol=1e-6)


def test_infeasible_hard_constraints_relax_lowest_priority_first():
    H = pose((0.3, 0.0, 0.5))
    skill = one_phase(z_bound("high", 0.6, ir.INF, priority=1), z_bound("low", -ir.INF, 0.4))
    b, r = project_once(skill, H)
    assert r.status == "relaxed" and r.relaxed == ("low",)
    assert r.target_pose[2, 3] == pytest.approx(0.6, abs=1e-8)  # the kept one holds
    assert any(e.kind == "constraint_relaxed" and "low" in e.detail for e in r.events)
    assert np.isfinite(r.target_pose).all()


def test_relaxation_gives_way_minimally():
    """The lowest-priority constraint is not in the conflict: relaxing in order would give it
    up too. Only the conflicting one gives way, and the bystander still holds."""
    H = pose((0.3, 0.0, 0.5))
    bystander = ir.Bound("x_cap", ir.Dof(TCP, "x"), -ir.INF, 0.35, ir.Softness(True, 1.0, 0))
    skill = one_phase(
        bystander,
        z_bound("high", 0.6, ir.INF, priority=2),
        z_bound("low", -ir.INF, 0.4, priority=1),
        mappings=(),
    )
    b, r = project_once(skill, H)
    assert r.status == "relaxed" and r.relaxed == ("low",)
    assert r.target_pose[2, 3] == pytest.approx(0.6, abs=1e-8)
    assert r.target_pose[0, 3] <= 0.35 + 1e-8


def test_equal_priority_relaxes_the_later_declared_constraint():
    H = pose((0.3, 0.0, 0.5))
    skill = one_phase(z_bound("first", 0.6, ir.INF), z_bound("second", -ir.INF, 0.4))
    _, r = project_once(skill, H)
    assert r.relaxed == ("second",)
    assert r.target_pose[2, 3] == pytest.approx(0.6, abs=1e-8)


def test_soft_priorities_are_honoured():
    H = pose((0.3, 0.0, 0.5))
    skill = one_phase(
        z_bound("up", 0.7, ir.INF, hard=False, priority=1),
        z_bound("down", -ir.INF, 0.3, hard=False, priority=0),
    )
    _, r = project_once(skill, H)
    z = r.target_pose[2, 3]
    assert 0.69 < z < 0.7  # the higher-priority soft row nearly holds
    assert np.isfinite(r.target_pose).all()


def test_hard_beats_soft():
    H = pose((0.3, 0.0, 0.5))
    skill = one_phase(
        z_bound("soft", 0.7, ir.INF, hard=False, weight=1e6), z_bound("hard", -ir.INF, 0.6)
    )
    _, r = project_once(skill, H)
    assert r.target_pose[2, 3] == pytest.approx(0.6, abs=1e-8)
    assert r.relaxed == ()


def _kkt(Q, q, C, lo, hi, x, z, tol):
    r = Q @ x + q + C.T @ z
    assert np.abs(r).max() <= tol, "stationarity"
    Cx = C @ x
    assert (Cx >= lo - tol).all() and (Cx <= hi + tol).all(), "primal feasibility"
    assert (z[z > tol] >= 0).all()
    up, down = z > tol, z < -tol
    assert np.allclose(Cx[up], hi[up], atol=1e-6), "complementarity (upper)"
    assert np.allclose(Cx[down], lo[down], atol=1e-6), "complementarity (lower)"


@pytest.mark.parametrize("seed", range(40))
def test_random_qps_match_daqp_with_kkt_and_duality_gap(seed):
    rng = np.random.default_rng(seed)
    n, m = 6 + int(rng.integers(0, 3)), int(rng.integers(1, 10))
    Q = np.diag(rng.uniform(0.05, 4.0, n))
    q = rng.normal(size=n)
    C = rng.normal(size=(m, n))
    x0 = rng.normal(size=n) * 0.3  # a feasible point
    c0 = C @ x0
    lo = c0 - rng.uniform(0.0, 1.0, m)
    hi = c0 + rng.uniform(0.0, 1.0, m)
    lo[rng.random(m) < 0.3] = -1e20
    hi[rng.random(m) < 0.3] = 1e20
    qp = make_qp(n, m, ProjectionConfig())
    qp.init(Q, q, None, None, C, lo, hi)
    qp.solve()
    res = qp.results
    assert str(res.info.status).endswith("PROXQP_SOLVED")
    assert abs(res.info.duality_gap) <= 1e-8
    x, z = res.x, res.z
    _kkt(Q, q, C, lo, hi, x, z, 1e-7)
    fin_hi, fin_lo = hi < 1e19, lo > -1e19
    G = np.vstack([C[fin_hi], -C[fin_lo]])
    h = np.concatenate([hi[fin_hi], -lo[fin_lo]])
    for solver in ("daqp", "quadprog"):
        xr = qpsolvers.solve_qp(Q, q, G, h, solver=solver)
        assert xr is not None
        np.testing.assert_allclose(x, xr, atol=1e-6, err_msg=solver)
    obj = 0.5 * x @ Q @ x + q @ x
    assert obj == pytest.approx(0.5 * xr @ Q @ xr + q @ xr, abs=1e-8)


def test_infeasible_linear_qp_terminates_quickly():
    qp = make_qp(6, 2, ProjectionConfig())
    C = np.zeros((2, 6))
    C[:, 2] = 1.0
    qp.init(np.eye(6), np.zeros(6), None, None, C, np.array([1.0, -1e20]), np.array([1e20, 0.0]))
    qp.solve()
    assert not str(qp.results.info.status).endswith("PROXQP_SOLVED")
    assert qp.results.info.iter <= 100 * 50


def test_cone_and_cylinder_projection_hold_within_tolerance(door):
    from ir_examples import open_door_world

    from sctc.runtime import World, bind

    w = open_door_world()
    b = bind(door, World(w["objects"]), w["ee"])
    # start outside the cone: big sideways pose relative to the handle
    b.H_prev[:] = pose((0.6, 0.4, 1.0)).ravel(order="F")
    r = b.step((0.0, 0.0, 0.0))
    for _ in range(200):
        r = b.step((0.0, 0.0, 0.0))
    assert r.violation <= 1e-9
    _ = WORLD


def test_sequential_mode_runs_a_whole_skill(pour):
    from dataclasses import replace

    from ir_examples import pour_water_world

    from sctc.runtime import RuntimeConfig, World, bind

    w = pour_water_world()
    cfg = RuntimeConfig()
    cfg = replace(cfg, projection=replace(cfg.projection, mode="sequential"))
    b = bind(pour, World(w["objects"], w["grasps"]), w["ee"], cfg)
    for k in range(4000):
        r = b.step((0.3, -0.7, 0.0) if k > 1000 else (0.0, 0.0, 0.0))
        assert np.isfinite(r.target_pose).all()
    assert r.status == "sequential" and r.phase in ("tilt", "pour")
