"""Pose interpolator: follows a (jumpy) target pose with velocity and acceleration limits.

Translation and rotation are handled as vectors (position [m], rotation vector [rad]) with the
same law: the commanded speed towards the target is the least of the speed limit, the speed
from which the acceleration limit can still brake before the target, and a linear gain near
the target; the velocity then moves towards it by at most ``accel * dt`` per step. The output
is continuous in velocity, bounded in acceleration, and never overshoots by more than one
braking step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from sctc.geometry.spatial import exp3, log3


@dataclass(frozen=True)
class InterpolatorLimits:
    """Velocity [m/s], [rad/s] and acceleration [m/s^2], [rad/s^2] limits, gain [1/s]."""

    linear_velocity: float = 0.5
    linear_acceleration: float = 2.0
    angular_velocity: float = 1.5
    angular_acceleration: float = 6.0
    gain: float = 15.0


class InterpolatedPose(NamedTuple):
    H: np.ndarray  # 4x4 world pose of the commanded tcp
    twist: np.ndarray  # (6,) [linear m/s; angular rad/s], world frame


def _approach(err: np.ndarray, vel: np.ndarray, vmax: float, amax: float, k: float, dt: float):
    dist = math.sqrt(float(err @ err))
    if dist > 1e-12:
        speed = min(vmax, math.sqrt(2.0 * amax * dist), k * dist)
        v_des = err * (speed / dist)
    else:
        v_des = np.zeros(3)
    dv = v_des - vel
    n = math.sqrt(float(dv @ dv))
    lim = amax * dt
    if n > lim:
        dv = dv * (lim / n)
    return vel + dv


class PoseInterpolator:
    """Stateful interpolator; call ``reset`` with the measured pose, then ``step`` each cycle."""

    def __init__(self, dt: float = 1e-3, limits: InterpolatorLimits | None = None) -> None:
        self.dt = dt
        self.limits = limits or InterpolatorLimits()
        self._H = np.eye(4)
        self._v = np.zeros(3)
        self._w = np.zeros(3)

    def reset(self, H: np.ndarray) -> None:
        """Start at pose ``H`` (4x4) at rest."""
        self._H = np.array(H, dtype=float)
        self._v = np.zeros(3)
        self._w = np.zeros(3)

    @property
    def pose(self) -> np.ndarray:
        return self._H

    def step(self, H_tar: np.ndarray) -> InterpolatedPose:
        """Advance one cycle towards ``H_tar`` (4x4 world pose)."""
        lim, dt = self.limits, self.dt
        H = self._H
        self._v = _approach(
            H_tar[:3, 3] - H[:3, 3],
            self._v,
            lim.linear_velocity,
            lim.linear_acceleration,
            lim.gain,
            dt,
        )
        rot_err = log3(H_tar[:3, :3] @ H[:3, :3].T)
        self._w = _approach(
            rot_err, self._w, lim.angular_velocity, lim.angular_acceleration, lim.gain, dt
        )
        Hn = np.empty((4, 4))
        Hn[:3, 3] = H[:3, 3] + self._v * dt
        Hn[:3, :3] = exp3(self._w * dt) @ H[:3, :3]
        Hn[3] = (0.0, 0.0, 0.0, 1.0)
        self._H = Hn
        return InterpolatedPose(Hn, np.concatenate((self._v, self._w)))
