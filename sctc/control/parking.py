"""Parking the wheelchair at a goal pose (``auto drive to FRAME``): a non-holonomic manoeuvre.

A chair cannot move sideways. To line up with a goal that lies beside its path (a doorway
15 cm to the left), it backs up while it steers onto the goal's line, then drives forward
along that line to the goal, and finally turns in place to the goal's heading.

Both straight stretches follow the line with the same law: the desired heading points back
to the line, ``theta_d = -s * atan(e_y / lookahead)`` for travel direction ``s`` (+1 forward,
-1 backward), and the yaw rate servos the heading to it. Either way the lateral error decays
as ``exp(-distance / lookahead)``, so the back-up stretch is long enough for the error to
shrink below the tolerance before the chair comes forward again.

Errors ``e_x, e_y, e_theta`` are the chair's origin and heading in the goal frame (its x
along the goal's heading, projected onto the floor).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from sctc.geometry.spatial import yaw_of


@dataclass(frozen=True)
class ParkingConfig:
    """Speeds [m/s], [rad/s], gains [1/s], lengths [m], tolerances [m], [rad]."""

    speed: float = 0.15
    yaw_rate: float = 0.3
    speed_gain: float = 1.5
    heading_gain: float = 2.5
    lookahead: float = 0.25
    max_approach: float = math.radians(20.0)  # steepest heading towards the line
    back_per_offset: float = 4.5  # back-up distance per metre of lateral error
    back_min: float = 0.15
    back_max: float = 0.8
    position_tol: float = 0.012
    heading_tol: float = math.radians(1.5)
    line_tol: float = 0.006  # lateral error below which the chair comes forward


class ParkCommand(NamedTuple):
    forward: float  # [m/s]
    yaw_rate: float  # [rad/s]
    arrived: bool
    stage: str  # "back", "forward", "turn" or "arrived"


def _wrap(a: float) -> float:
    return math.atan2(math.sin(a), math.cos(a))


def goal_errors(H_chair: np.ndarray, H_goal: np.ndarray) -> tuple[float, float, float]:
    """The chair's origin [m] and heading [rad] in the goal's floor frame."""
    yaw_g = yaw_of(H_goal)
    c, s = math.cos(yaw_g), math.sin(yaw_g)
    dx, dy = H_chair[0, 3] - H_goal[0, 3], H_chair[1, 3] - H_goal[1, 3]
    yaw = yaw_of(H_chair)
    return c * dx + s * dy, -s * dx + c * dy, _wrap(yaw - yaw_g)


class Parking:
    """The manoeuvre's state (its stage and back-up point); :meth:`reset` at a new goal."""

    def __init__(self, cfg: ParkingConfig | None = None) -> None:
        self.cfg = cfg or ParkingConfig()
        self.reset()

    def reset(self) -> None:
        self.stage = ""
        self._back_to = 0.0

    def _start(self, ex: float, ey: float, eth: float) -> str:
        cfg = self.cfg
        if self._there(ex, ey, eth):
            return "arrived"
        if abs(ey) <= cfg.line_tol and ex <= cfg.position_tol:
            return "forward" if ex < -cfg.position_tol else "turn"
        back = min(max(cfg.back_min, cfg.back_per_offset * abs(ey)), cfg.back_max)
        self._back_to = min(ex, 0.0) - back
        return "back"

    def _there(self, ex: float, ey: float, eth: float) -> bool:
        cfg = self.cfg
        return (
            abs(ex) <= cfg.position_tol
            and abs(ey) <= cfg.position_tol
            and abs(eth) <= cfg.heading_tol
        )

    def compute_command(self, H_chair: np.ndarray, H_goal: np.ndarray) -> ParkCommand:
        """This cycle's forward speed and yaw rate towards ``H_goal`` (both 4x4, world)."""
        cfg = self.cfg
        ex, ey, eth = goal_errors(H_chair, H_goal)
        if not self.stage:
            self.stage = self._start(ex, ey, eth)
        if self.stage == "back" and ex <= self._back_to + 0.01:
            self.stage = "forward"
        if self.stage == "forward" and ex >= -cfg.position_tol:
            self.stage = "turn" if abs(ey) <= cfg.position_tol else self._start(ex, ey, eth)
        if self.stage == "turn":
            if self._there(ex, ey, eth):
                self.stage = "arrived"
            elif abs(ey) > 2.0 * cfg.position_tol or abs(ex) > 2.0 * cfg.position_tol:
                self.stage = self._start(ex, ey, eth)
        if self.stage == "arrived":
            if not self._there(ex, ey, eth):
                self.stage = self._start(ex, ey, eth)
            else:
                return ParkCommand(0.0, 0.0, True, "arrived")
        if self.stage == "turn":
            w = _clip(-cfg.heading_gain * eth, cfg.yaw_rate)
            return ParkCommand(0.0, w, False, "turn")
        if self.stage == "back":
            v = -min(cfg.speed, cfg.speed_gain * (ex - self._back_to) + 0.02)
        else:
            v = min(cfg.speed, cfg.speed_gain * -ex + 0.02)
        sgn = 1.0 if v >= 0.0 else -1.0
        th_d = -sgn * _clip(math.atan(ey / cfg.lookahead), cfg.max_approach)
        err = _wrap(th_d - eth)
        w = _clip(cfg.heading_gain * err, cfg.yaw_rate)
        # slow down while the heading catches up: the chair does not swing past the line
        v *= max(0.25, 1.0 - abs(err) / cfg.max_approach)
        return ParkCommand(v, w, False, self.stage)


def _clip(x: float, lim: float) -> float:
    return min(max(x, -lim), lim)
