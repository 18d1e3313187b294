"""Time-parameterization of straight autonomous motions (e.g. "up 10 cm after the grasp").

Along a straight path the time-optimal profile under per-DoF velocity and acceleration
limits is analytic: the progress ``s`` in [0, 1] has the tightest limits of the DoFs,
``v = min v_i / |d_i|`` and ``a = min a_i / |d_i|``, and follows a trapezoid (accelerate,
cruise, brake) or, when ``v^2 / a > 1``, a triangle that never reaches ``v``.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from sctc.ir import DOFS


class TimedPath(NamedTuple):
    """A path sampled at ``times`` [s]; ``progress`` in [0, 1] along it."""

    times: np.ndarray
    progress: np.ndarray
    duration: float

    def at(self, t: float) -> float:
        """Progress s in [0, 1] at time ``t`` [s] after the start."""
        return float(np.interp(t, self.times, self.progress))


def trapezoid(v: float, a: float, t: np.ndarray) -> tuple[np.ndarray, float]:
    """Progress at times ``t`` [s] of the time-optimal rest-to-rest profile over ``s`` in
    [0, 1] with speed limit ``v`` [1/s] and acceleration limit ``a`` [1/s^2]; and its
    duration [s]."""
    if v * v / a >= 1.0:  # a triangle: the peak speed sqrt(a) stays under v
        v = math.sqrt(a)
    ta = v / a  # accelerating (and braking) [s]
    T = 1.0 / v + ta
    t = np.clip(np.asarray(t, float), 0.0, T)
    s = np.where(
        t < ta,
        0.5 * a * t * t,
        np.where(t < T - ta, 0.5 * a * ta * ta + v * (t - ta), 1.0 - 0.5 * a * (T - t) ** 2),
    )
    return np.clip(s, 0.0, 1.0), T


def time_parameterize(
    amount: np.ndarray | float,
    velocity: np.ndarray | float,
    acceleration: np.ndarray | float,
    samples: int = 200,
) -> TimedPath:
    """Time-optimal progress profile for a straight displacement ``amount`` (per DoF).

    ``velocity`` and ``acceleration`` are per-DoF limits in the units of ``amount`` per
    second (per second squared).
    """
    amount = np.atleast_1d(np.asarray(amount, dtype=float))
    if not np.any(amount):
        return TimedPath(np.array([0.0, 1e-3]), np.array([1.0, 1.0]), 0.0)
    vlim = np.broadcast_to(np.atleast_1d(velocity), amount.shape).astype(float)
    alim = np.broadcast_to(np.atleast_1d(acceleration), amount.shape).astype(float)
    if np.any(vlim <= 0) or np.any(alim <= 0):
        raise ValueError("velocity and acceleration limits must be > 0")
    moving = np.abs(amount) > 0
    v = float(np.min(vlim[moving] / np.abs(amount[moving])))
    a = float(np.min(alim[moving] / np.abs(amount[moving])))
    _, T = trapezoid(v, a, np.zeros(1))
    times = np.linspace(0.0, T, samples)
    s, _ = trapezoid(v, a, times)
    s[-1] = 1.0
    return TimedPath(times, np.maximum.accumulate(s), T)


def auto_motion_profile(
    dof: str, amount: float, duration: float | None = None, linear=(0.1, 0.3), angular=(0.5, 1.5)
) -> TimedPath:
    """Profile of an ``ir.AutoMotion`` along ``dof`` by ``amount`` [m] or [rad].

    ``linear``/``angular`` are (velocity, acceleration) limits. If ``duration`` [s] is given
    and longer than the time-optimal one, the profile is stretched to it.
    """
    if dof not in DOFS:
        raise ValueError(f"unknown dof {dof!r}: use one of {DOFS}")
    vel, acc = linear if DOFS.index(dof) < 3 else angular
    prof = time_parameterize(abs(amount), vel, acc)
    if duration is not None and duration > prof.duration > 0.0:
        scale = duration / prof.duration
        prof = TimedPath(prof.times * scale, prof.progress, duration)
    return prof
