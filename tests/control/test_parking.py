"""The chair parks at a goal beside its path: it backs up onto the goal's line, comes
forward along it and turns to the goal's heading (a kinematic chair, the drive's ramps)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sctc.control.parking import Parking, goal_errors

ACCEL = (0.6, 1.5)  # [m/s^2], [rad/s^2]: the episode's drive ramps


def _pose(x: float, y: float, yaw: float) -> np.ndarray:
    H = np.eye(4)
    H[:2, :2] = [[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]]
    H[:2, 3] = x, y
    return H


def _park(start, goal, t_max=30.0, dt=0.001):
    x, y, th = start
    v = w = 0.0
    law, H_goal = Parking(), _pose(*goal)
    xs = [x]
    for k in range(int(t_max / dt)):
        cmd = law.compute_command(_pose(x, y, th), H_goal)
        if cmd.arrived:
            return k * dt, (x, y, th), min(xs)
        v += max(-ACCEL[0] * dt, min(ACCEL[0] * dt, cmd.forward - v))
        w += max(-ACCEL[1] * dt, min(ACCEL[1] * dt, cmd.yaw_rate - w))
        x, y, th = x + v * math.cos(th) * dt, y + v * math.sin(th) * dt, th + w * dt
        xs.append(x)
    raise AssertionError(f"not parked after {t_max} s: stage {law.stage}, at {(x, y, th)}")


@pytest.mark.parametrize(
    "dx, dy, dyaw",
    [
        (0, 0.15, 0),
        (0, -0.15, 0),
        (0.15, 0.15, 10),
        (-0.15, -0.15, -10),
        (-0.15, 0, 0),
        (0.15, -0.1, 10),
        (0, 0, 10),
        (0.1, 0, 0),
        (-0.05, 0.05, -5),
    ],
)
def test_the_chair_parks_from_offsets_of_15_cm_and_10_deg(dx, dy, dyaw):
    goal = (1.0, 0.5, math.radians(20))
    g = _pose(*goal)
    # the start: the goal offset by (dx, dy) in its own frame, turned by dyaw
    p = g[:2, 3] + g[:2, 0] * dx + g[:2, 1] * dy
    start = (p[0], p[1], goal[2] + math.radians(dyaw))
    t, end, _ = _park(start, goal)
    ex, ey, eth = goal_errors(_pose(*end), g)
    assert abs(ex) <= 0.012 and abs(ey) <= 0.012 and abs(eth) <= math.radians(1.5)
    assert t < 25.0


def test_a_chair_beside_its_goal_backs_up_at_most_the_bounded_distance():
    _, _, x_min = _park((0.0, 0.15, 0.0), (0.0, 0.0, 0.0))
    assert -0.85 < x_min < -0.3  # it needs room behind it, and takes no more than that


def test_a_chair_already_there_does_not_move():
    cmd = Parking().compute_command(_pose(1, 2, 0.3), _pose(1.005, 2.005, 0.31))
    assert cmd.arrived and cmd.forward == 0.0 and cmd.yaw_rate == 0.0
