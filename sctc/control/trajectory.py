"""Time-parameterization of autonomous motions with toppra (e.g. "up 10 cm after the grasp")."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import toppra as ta
import toppra.algorithm as algo
import toppra.constraint as constraint

from sctc.ir import DOFS


class TimedPath(NamedTuple):
    """A path sampled at ``times`` [s]; ``progress`` in [0, 1] along it."""

    times: np.ndarray
    progress: np.ndarray
    duration: float

    def at(self, t: float) -> float:
        """Progress s in [0, 1] at time ``t`` [s] after the start."""
        return float(np.interp(t, self.times, self.progress))


def time_parameterize(
    amount: np.ndarray | float,
    velocity: np.ndarray | float,
    acceleration: np.ndarray | float,
    samples: int = 200,
) -> TimedPath:
    """Time-optimal progress profile for a straight displacement ``amount`` (per DoF).

    ``velocity`` and ``acceleration`` are per-DoF limits in the units of ``amount`` per
    second (per second squared). Uses toppra on the straight path from 0 to ``amount``.
    """
    amount = np.atleast_1d(np.asarray(amount, dtype=float))
    if not np.any(amount):
        return TimedPath(np.array([0.0, 1e-3]), np.array([1.0, 1.0]), 0.0)
    vlim = np.broadcast_to(np.atleast_1d(velocity), amount.shape).astype(float)
    alim = np.broadcast_to(np.atleast_1d(acceleration), amount.shape).astype(float)
    if np.any(vlim <= 0) or np.any(alim <= 0):
        raise ValueError("velocity and acceleration limits must be > 0")
    way = np.linspace(0.0, 1.0, 5)[:, None] * amount[None, :]
    path = ta.SplineInterpolator(np.linspace(0.0, 1.0, 5), way)
    cons = [
        constraint.JointVelocityConstraint(np.stack((-vlim, vlim), axis=1)),
        constraint.JointAccelerationConstraint(np.stack((-alim, alim), axis=1)),
    ]
    inst = algo.TOPPRA(cons, path, parametrizer="ParametrizeConstAccel")
    traj = inst.compute_trajectory(0.0, 0.0)
    if traj is None:
        raise RuntimeError("toppra found no time parameterization: check the limits")
    T = float(traj.duration)
    times = np.linspace(0.0, T, samples)
    pos = traj(times)
    k = int(np.argmax(np.abs(amount)))
    s = np.clip(pos[:, k] / amount[k], 0.0, 1.0)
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
