"""Time parameterisation of autonomous motions (``ir.AutoMotion``) with toppra.

The geometric path is the progress ``s`` in [0, 1] (the displacement is ``amount * s``).
toppra computes the time-optimal parameterisation under a velocity limit ``1.5 / T`` and
an acceleration limit ``4.5 / T^2`` [1/s, 1/s^2], which is a trapezoidal profile of
duration ``T`` with one third accelerating, one third cruising and one third braking. The
profile is sampled once at compile time (the runtime only interpolates a table, and toppra
is not needed to load an artifact).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

N_SAMPLES = 201


class Profile(NamedTuple):
    """Progress ``s`` [0..1] sampled on a uniform time grid over ``[0, duration]`` [s]."""

    duration: float
    s: tuple[float, ...]

    def at(self, t: float) -> float:
        if t <= 0.0:
            return 0.0
        if t >= self.duration:
            return 1.0
        x = t / self.duration * (len(self.s) - 1)
        i = int(x)
        f = x - i
        return self.s[i] * (1.0 - f) + self.s[i + 1] * f


def toppra_profile(duration: float, n: int = N_SAMPLES) -> Profile:
    """Trapezoidal progress profile of ``duration`` [s] computed by toppra."""
    if not duration > 0.0:
        raise ValueError(f"auto motion duration must be > 0 s, got {duration}")
    import toppra as ta  # compile time only
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    ta.setup_logging("WARNING")
    path = ta.SplineInterpolator(np.linspace(0, 1, 5), np.linspace(0, 1, 5)[:, None])
    v, a = 1.5 / duration, 4.5 / duration**2
    inst = algo.TOPPRA(
        [
            constraint.JointVelocityConstraint(np.array([[-v, v]])),
            constraint.JointAccelerationConstraint(np.array([[-a, a]])),
        ],
        path,
        parametrizer="ParametrizeConstAccel",
    )
    traj = inst.compute_trajectory(0.0, 0.0)
    if traj is None:
        raise RuntimeError(f"toppra found no parameterisation for duration {duration} s")
    ts = np.linspace(0.0, traj.duration, n)
    s = np.clip(np.asarray(traj(ts)).ravel(), 0.0, 1.0)
    s = np.maximum.accumulate(s)
    s[0], s[-1] = 0.0, 1.0
    return Profile(float(duration), tuple(float(x) for x in s))
