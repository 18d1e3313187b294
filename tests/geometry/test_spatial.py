"""sctc.geometry.spatial: the numeric SO(3)/SE(3) maths against their definitions."""

import math

import numpy as np
import pytest

from sctc.geometry import spatial

RNG = np.random.default_rng(7)


def _rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def test_exp_and_log_invert_each_other_up_to_pi():
    for _ in range(200):
        axis = RNG.normal(size=3)
        w = axis / np.linalg.norm(axis) * RNG.uniform(0.0, math.pi - 1e-6)
        R = spatial.exp3(w)
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-14)
        np.testing.assert_allclose(spatial.log3(R), w, atol=1e-9)
    # at pi the angle is exact and the axis is one of its two signs
    w = spatial.log3(spatial.exp3([math.pi, 0.0, 0.0]))
    assert abs(abs(w[0]) - math.pi) < 1e-9 and np.allclose(w[1:], 0.0)


def test_skew_is_the_cross_product():
    a, b = RNG.normal(size=3), RNG.normal(size=3)
    np.testing.assert_allclose(spatial.skew(a) @ b, np.cross(a, b), atol=1e-15)


def test_rpy_is_rz_ry_rx_and_round_trips():
    for _ in range(100):
        r, p, y = RNG.uniform(-3, 3), RNG.uniform(-1.5, 1.5), RNG.uniform(-3, 3)
        R = spatial.rot_z(y) @ _ry(p) @ _rx(r)
        np.testing.assert_allclose(spatial.rpy_matrix(r, p, y), R, atol=1e-14)
        np.testing.assert_allclose(spatial.rpy(R), [r, p, y], atol=1e-9)
        H = spatial.euler_pose((0.1, -0.2, 0.3), (r, p, y))
        np.testing.assert_allclose(spatial.euler_of(H), [0.1, -0.2, 0.3, r, p, y], atol=1e-9)


def test_inverse_retract_and_difference():
    H = spatial.euler_pose(RNG.normal(size=3), RNG.uniform(-1, 1, 3))
    np.testing.assert_allclose(spatial.inv(H) @ H, np.eye(4), atol=1e-14)
    d = np.concatenate([RNG.normal(size=3) * 0.1, RNG.normal(size=3) * 0.3])
    np.testing.assert_allclose(spatial.difference(H, spatial.retract(H, d)), d, atol=1e-12)


def test_rotation_error_near_a_half_turn():
    """A 179.9 deg error is reported as such, not as no error."""
    R0 = np.eye(3)
    R1 = spatial.exp3([0.0, 0.0, math.pi - 1e-3])
    e = spatial.rotation_error(R0, R1)
    assert np.linalg.norm(e) == pytest.approx(math.pi - 1e-3, abs=1e-9)
    np.testing.assert_allclose(spatial.exp3(e) @ R0, R1, atol=1e-12)


def test_limit_step_bounds_both_parts():
    A = np.eye(4)
    B = spatial.euler_pose((0.3, 0.0, 0.0), (0.0, 0.0, 0.8))
    H, cut = spatial.limit_step(A, B, 0.01, 0.05)
    d = spatial.difference(A, H)
    assert cut
    assert np.linalg.norm(d[:3]) <= 0.01 + 1e-12 and np.linalg.norm(d[3:]) <= 0.05 + 1e-12
    # the same direction as the whole step
    full = spatial.difference(A, B)
    np.testing.assert_allclose(d / np.linalg.norm(d), full / np.linalg.norm(full), atol=1e-9)
    H2, cut2 = spatial.limit_step(A, B, 1.0, 1.0)
    assert not cut2 and H2 is B


def test_wrap_angle():
    for a in np.linspace(-20, 20, 81):
        w = spatial.wrap_angle(a)
        assert -math.pi <= w < math.pi
        assert math.isclose(math.cos(w), math.cos(a), abs_tol=1e-12)


def test_vnorm_is_numpys_norm_to_the_bit():
    for _ in range(300):
        x = RNG.normal(size=int(RNG.integers(1, 9))) * 10.0 ** RNG.uniform(-8, 8)
        assert spatial.vnorm(x) == float(np.linalg.norm(x))
    H = RNG.normal(size=(4, 4))
    for v in (H[:3, 3], H[:, 1], H[::-1, 2], H, H.T):  # strided, reversed, 2-D (Frobenius)
        assert spatial.vnorm(v) == float(np.linalg.norm(v))
    assert spatial.vnorm(np.array([3, 4])) == 5.0  # integers: numpy's own norm
    assert math.isnan(spatial.vnorm(np.array([1.0, np.nan])))
