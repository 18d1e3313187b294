"""Pose interpolator limits and toppra profiles."""

import numpy as np
import pytest

from sctc.control import InterpolatorLimits, PoseInterpolator, auto_motion_profile
from sctc.control.spatial import exp3, log3, pose, rpy_matrix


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


def test_toppra_profile_is_time_optimal_trapezoid():
    prof = auto_motion_profile("z", 0.10)  # 0.1 m/s, 0.3 m/s^2 defaults
    assert prof.duration == pytest.approx(0.1 / 0.1 + 0.1 / 0.3, rel=0.02)
    assert prof.at(0.0) == 0.0 and prof.at(prof.duration) == 1.0
    assert np.all(np.diff(prof.progress) >= 0.0)
    slow = auto_motion_profile("z", 0.10, duration=3.0)
    assert slow.duration == 3.0 and slow.at(1.5) == pytest.approx(0.5, abs=0.05)
    with pytest.raises(ValueError, match="unknown dof"):
        auto_motion_profile("w", 0.1)
