"""Time parameterisation of autonomous motions (``ir.AutoMotion``).

The geometric path is the progress ``s`` in [0, 1] (the displacement is ``amount * s``).
Its time-optimal parameterisation under a velocity limit ``1.5 / T`` and an acceleration
limit ``4.5 / T^2`` [1/s, 1/s^2] is a trapezoidal profile of duration ``T`` with one third
accelerating, one third cruising and one third braking, computed analytically
(``sctc.control.trajectory.trapezoid``) and sampled once at compile time (the runtime only
interpolates a table).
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


def trapezoid_profile(duration: float, n: int = N_SAMPLES) -> Profile:
    """The time-optimal progress profile of ``duration`` [s] under the speed limit
    ``1.5 / T`` and the acceleration limit ``4.5 / T^2``: a trapezoid of equal thirds."""
    if not duration > 0.0:
        raise ValueError(f"auto motion duration must be > 0 s, got {duration}")
    from sctc.control.trajectory import trapezoid

    T = float(duration)
    s, _ = trapezoid(1.5 / T, 4.5 / T**2, np.linspace(0.0, T, n))
    s = np.maximum.accumulate(s)
    s[0], s[-1] = 0.0, 1.0
    return Profile(T, tuple(float(x) for x in s))
