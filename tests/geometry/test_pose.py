"""Geometry layer: conventions and finite-difference checks of every Jacobian."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from sctc.geometry import (
    Pose3,
    axis_angle,
    box_rows,
    cone_rows,
    cylinder_rows,
    euler_from_rotation,
    exp_so3,
    log_so3,
    plane_rows,
    pose_jacobian,
    rotation_from_euler,
    spatial,
    sphere_rows,
    weighted_distance,
)

RNG = np.random.default_rng(3)


def _num(f, *args):
    xs = [
        ca.SX.sym(f"a{i}", *np.shape(a)) if np.ndim(a) else ca.SX.sym(f"a{i}")
        for i, a in enumerate(args)
    ]
    F = ca.Function("f", xs, [f(*xs)])
    return np.array(F(*args)).squeeze()


def test_euler_convention_matches_rz_ry_rx():
    rpy = np.array([0.3, -0.4, 1.1])
    R = _num(lambda v: rotation_from_euler(v), rpy)
    r, p, y = rpy
    Rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    Ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    Rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    np.testing.assert_allclose(R, Rz @ Ry @ Rx, atol=1e-14)
    np.testing.assert_allclose(_num(lambda M: euler_from_rotation(M), R), rpy, atol=1e-12)
    np.testing.assert_allclose(spatial.euler_pose((0, 0, 0), rpy)[:3, :3], R, atol=1e-14)


@pytest.mark.parametrize(
    "w", [np.zeros(3), np.array([1e-7, 0, 0]), np.array([0.3, -0.2, 0.9]), np.array([0, 2.5, 0])]
)
def test_exp_log_round_trip(w):
    R = _num(lambda v: exp_so3(v), w)
    np.testing.assert_allclose(R, spatial.exp3(w), atol=1e-12)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(_num(lambda M: log_so3(M), R), w, atol=1e-9)
    np.testing.assert_allclose(spatial.log3(R), w, atol=1e-9)


def _random_pose() -> np.ndarray:
    return spatial.euler_pose(RNG.uniform(-1, 1, 3), RNG.uniform(-1.2, 1.2, 3))


def _fd_check(fn, H: np.ndarray, eps: float = 1e-6, rtol: float = 1e-5):
    """Jacobian from pose_jacobian vs central differences through the exact retraction."""
    Hs = ca.SX.sym("H", 16)
    val, J = pose_jacobian(fn, Pose3.from_matrix(Hs))
    F = ca.Function("F", [Hs], [val, J])
    flat = H.ravel(order="F")
    v0, J0 = (np.array(x) for x in F(flat))
    Jfd = np.zeros_like(J0)
    for i in range(6):
        d = np.zeros(6)
        d[i] = eps
        vp = np.array(F(spatial.retract(H, d).ravel(order="F"))[0])
        vm = np.array(F(spatial.retract(H, -d).ravel(order="F"))[0])
        Jfd[:, i] = ((vp - vm) / (2 * eps)).ravel()
    np.testing.assert_allclose(J0, Jfd, rtol=rtol, atol=1e-7)
    assert np.isfinite(v0).all()


REF = spatial.euler_pose((0.2, -0.1, 0.3), (0.1, 0.2, -0.4))
REF_P = Pose3(ca.DM(REF[:3, :3]), ca.DM(REF[:3, 3]))


def _q(H: Pose3) -> ca.SX:
    return H.relative(REF_P).p


CASES = {
    "euler": lambda H: H.relative(REF_P).euler(),
    "cone": lambda H: cone_rows(_q(H), "x", 0.4)[0].expr,
    "cone_neg": lambda H: cone_rows(_q(H), "-z", 0.3)[0].expr,
    "cylinder": lambda H: ca.vertcat(
        *[r.expr for r in cylinder_rows(_q(H), "z", 0.5, 0.01, 0.0, 1.0)]
    ),
    "plane": lambda H: plane_rows(_q(H), "y", 0.1, "above")[0].expr,
    "sphere": lambda H: sphere_rows(_q(H), 0.4, "inside")[0].expr,
    "box": lambda H: ca.vertcat(*[r.expr for r in box_rows(_q(H), (-1, -1, -1), (1, 1, 1))]),
    "axis_angle": lambda H: axis_angle(H.axis("z"), REF_P.axis("x")),
    "distance": lambda H: weighted_distance(H.relative(REF_P).euler()[[0, 1, 4]], (1.0, 2.0, 0.5)),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_jacobian_matches_finite_differences(name):
    for _ in range(5):
        _fd_check(CASES[name], _random_pose())


def test_manifold_rows_reject_bad_parameters():
    q = ca.SX.sym("q", 3)
    with pytest.raises(ValueError, match="half_angle"):
        cone_rows(q, "x", 2.0)
    with pytest.raises(ValueError, match="axis"):
        plane_rows(q, "w")
    with pytest.raises(ValueError, match="side"):
        sphere_rows(q, 1.0, "sideways")
