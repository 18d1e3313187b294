"""Whole-body: the base follows when the target leaves the arm's box, heading can be held."""

import numpy as np
import pytest

from sctc.control import WholeBodyFollower
from sctc.geometry.spatial import pose, rot_z, yaw_of
from sctc.ir import ControllerParams, WholeBodyBounds


def _box_around(lp, half=(0.15, 0.15, 0.3), hold=False):
    p = (np.linalg.inv(lp.sim.state().H_chair) @ lp.H0)[:3, 3]
    return WholeBodyBounds(lo=tuple(p - half), hi=tuple(p + half), enabled=True, hold_heading=hold)


def test_base_follows_when_target_leaves_the_box(loop):
    lp = loop()
    box = _box_around(lp)
    H_tar = lp.H0.copy()
    H_tar[:3, 3] += (0.6, 0.25, 0.0)
    lp.run(H_tar, ControllerParams(whole_body=box), 5000)
    s = lp.sim.state()
    assert s.q[0] > 0.3  # the chair drove forward
    assert abs(yaw_of(s.H_chair)) > 0.01  # and turned to bring the side excursion back
    p = (np.linalg.inv(s.H_chair) @ lp.sim.tcp_pose())[:3, 3]
    assert np.all(p >= np.array(box.lo) - 0.01) and np.all(p <= np.array(box.hi) + 0.01)
    np.testing.assert_allclose(lp.sim.tcp_pose()[:3, 3], H_tar[:3, 3], atol=5e-3)
    # no sideways motion in the chair frame (non-holonomic)
    vel = s.v[:2]
    lateral = -np.sin(s.q[2]) * vel[0] + np.cos(s.q[2]) * vel[1]
    assert abs(lateral) < 1e-3


def test_base_stays_inside_the_box_and_when_disabled(loop):
    lp = loop()
    H_tar = lp.H0.copy()
    H_tar[:3, 3] += (0.05, 0.05, 0.05)  # still inside the box
    lp.run(H_tar, ControllerParams(whole_body=_box_around(lp)), 1500)
    np.testing.assert_allclose(lp.sim.state().q[:3], 0.0, atol=5e-4)  # only reaction drift
    H_tar[:3, 3] += (0.4, 0.0, 0.0)  # outside, but whole-body off
    lp.run(H_tar, ControllerParams(), 1500)
    np.testing.assert_allclose(lp.sim.state().q[:3], 0.0, atol=5e-4)  # only reaction drift


def test_heading_hold_keeps_yaw(loop):
    lp = loop()
    H_tar = lp.H0.copy()
    H_tar[:3, 3] += (0.5, 0.25, 0.0)
    lp.run(H_tar, ControllerParams(whole_body=_box_around(lp, hold=True)), 4000)
    s = lp.sim.state()
    assert s.q[0] > 0.25
    assert abs(s.q[2]) < 2e-3


def test_follower_reference_law():
    f = WholeBodyFollower(1e-3)
    box = WholeBodyBounds(lo=(0.5, -0.5, 0), hi=(0.9, 0.0, 2), enabled=True)
    H = pose(rot_z(0.3), np.array([1.0, 2.0, 0.0]))
    inside = H @ np.array([0.7, -0.2, 1.0, 1.0])
    for _ in range(3000):
        cmd = f.step(H, inside[:3], box)
    assert cmd == (0.0, 0.0)
    ahead = H @ np.array([1.2, -0.2, 1.0, 1.0])
    for _ in range(3000):
        cmd = f.step(H, ahead[:3], box)
    assert cmd.forward == pytest.approx(0.3 * f.cfg.gain) and cmd.yaw_rate == pytest.approx(0)
