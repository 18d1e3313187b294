"""Pose interpolator limits and toppra profiles."""

import numpy as np
import pytest

from sctc.control import InterpolatorLimits, PoseInterpolator, auto_motion_profile
from sctc.geometry.spatial import exp3, log3, pose, rpy_matrix


def test_interpolator_respects_limits_and_arrives():
    lim = InterpolatorLimits(linear_velocity=0.3, linear_acceleration=1.0)
    ip = PoseInterpolator(1e-3, lim)
    ip.reset(np.eye(4))
    target = pose(rpy_matrix(0.4, -0.3, 0.8), np.array([0.3, -0.2, 0.1]))
    vel, tw = [], []
    for _ in range(4000):
        out = ip.step(target)
        vel.append(out.twist)
        tw.append(out.H[:3, 3])
    vel = np.array(vel)
    speed = np.linalg.norm(vel[:, :3], axis=1)
    acc = np.linalg.norm(np.diff(vel[:, :3], axis=0), axis=1) / 1e-3
    assert speed.max() <= 0.3 + 1e-9
    assert acc.max() <= 1.0 + 1e-6
    assert np.linalg.norm(np.linalg.norm(vel[:, 3:], axis=1)).max() > 0
    assert np.linalg.norm(vel[:, 3:], axis=1).max() <= lim.angular_velocity + 1e-9
    np.testing.assert_allclose(out.H, target, atol=1e-5)


def test_log_exp_roundtrip():
    rng = np.random.default_rng(1)
    for _ in range(50):
        w = rng.normal(size=3)
        w *= rng.uniform(0, 3.1) / np.linalg.norm(w)
        np.testing.assert_allclose(log3(exp3(w)), w, atol=1e-9)


def test_auto_profile_is_time_optimal_trapezoid():
    prof = auto_motion_profile("z", 0.10)  # 0.1 m/s, 0.3 m/s^2 defaults
    assert prof.duration == pytest.approx(0.1 / 0.1 + 0.1 / 0.3, rel=0.02)
    assert prof.at(0.0) == 0.0 and prof.at(prof.duration) == 1.0
    assert np.all(np.diff(prof.progress) >= 0.0)
    slow = auto_motion_profile("z", 0.10, duration=3.0)
    assert slow.duration == 3.0 and slow.at(1.5) == pytest.approx(0.5, abs=0.05)
    with pytest.raises(ValueError, match="unknown dof"):
        auto_motion_profile("w", 0.1)


def test_trapezoid_is_the_time_optimal_profile():
    """The analytic profile meets its limits with equality where a time-optimal one must:
    full acceleration to the speed limit, cruise, full braking; a triangle when the path is
    too short to reach the speed limit; and the compiled auto-motion profile is the
    equal-thirds trapezoid of its duration."""
    from sctc.codegen.profiles import trapezoid_profile
    from sctc.control.trajectory import time_parameterize, trapezoid

    t = np.linspace(0.0, 2.0, 20001)
    s, T = trapezoid(0.8, 2.0, t)
    assert T == pytest.approx(1 / 0.8 + 0.8 / 2.0)
    v = np.gradient(s, t)
    acc = np.gradient(v, t)
    assert v.max() == pytest.approx(0.8, abs=1e-3) and np.abs(acc).max() <= 2.0 + 1e-2
    s, T = trapezoid(5.0, 1.0, t)  # a triangle: peak speed sqrt(a) = 1 < 5
    assert T == pytest.approx(2.0) and np.gradient(s, t).max() == pytest.approx(1.0, abs=1e-3)
    p = trapezoid_profile(3.0)
    assert p.at(1.0) == pytest.approx(0.25, abs=1e-3) and p.at(1.5) == pytest.approx(0.5)
    # a diagonal move: the slower DoF sets the pace
    tp = time_parameterize([0.1, 0.3], [0.1, 0.1], [0.3, 0.3])
    assert tp.duration == pytest.approx(0.3 / 0.1 + 0.1 / 0.3, rel=1e-3)
