"""The chair driven from outside its whole-body law: manual control's wheelchair mode, the
tablet's drive, a hold; ramped in and out so that the chair never lurches."""

from __future__ import annotations

import numpy as np

from sctc.control.whole_body import BaseCommand

DRIVE_ACCEL = (0.6, 1.5)  # [m/s^2], [rad/s^2]: a directly driven chair ramps at most this fast


class BaseOverride:
    """The chair driven from outside the skill: ``drive`` (forward [m/s], yaw rate [rad/s]),
    or stopped while ``hold``; ramped within :data:`DRIVE_ACCEL` from whatever the
    whole-body law was doing, and zero on a safety trip.

    Its state is one array, which the compiled cycle ramps in place (``cycle.cpp``):
    [active, now forward, now yaw rate, kept (a drive or a hold), want forward, want yaw
    rate, applied (the last cycle's base command was this one's)].
    """

    def __init__(self) -> None:
        self.state = np.zeros(7)

    @property
    def active(self) -> bool:
        return bool(self.state[0] != 0.0)

    @property
    def now(self) -> tuple[float, float]:
        return float(self.state[1]), float(self.state[2])

    def apply(self, out, stack, drive, hold: bool, dt: float):
        s = self.state
        keep = drive is not None or hold
        want = drive if (drive is not None and not hold) else (0.0, 0.0)
        s[3] = 1.0 if keep else 0.0
        s[4], s[5] = want
        if not keep and s[0] == 0.0:
            s[6] = 0.0
            return out
        if s[0] == 0.0:
            s[1], s[2] = out.base.forward, out.base.yaw_rate
            s[0] = 1.0
        v0, w0 = float(s[1]), float(s[2])
        now = (
            v0 + max(-DRIVE_ACCEL[0] * dt, min(DRIVE_ACCEL[0] * dt, want[0] - v0)),
            w0 + max(-DRIVE_ACCEL[1] * dt, min(DRIVE_ACCEL[1] * dt, want[1] - w0)),
        )
        if out.tripped:
            now = (0.0, 0.0)
        s[1], s[2] = now
        if not keep and now == (0.0, 0.0):
            s[0] = 0.0  # back to the whole-body law
        s[6] = 1.0
        stack.drive_base(*now)
        return out._replace(base=BaseCommand(*now))
