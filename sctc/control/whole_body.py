"""Whole-body coordination: the wheelchair follows when the end-effector leaves its box.

The commanded tcp position is expressed in the wheelchair frame. Its excursion outside the
``WholeBodyBounds`` box is turned into a desired planar velocity of a reference point on the
chair (the box centre, at least ``min_lever`` ahead of the axle), which a non-holonomic chair
realises exactly with forward speed ``v = vx + w * py`` and yaw rate ``w = vy / px``. With
``hold_heading`` the yaw rate instead servos the heading captured when holding started, and
only the forward excursion moves the chair.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from sctc.geometry.spatial import wrap_angle, yaw_of
from sctc.ir import WholeBodyBounds


@dataclass(frozen=True)
class WholeBodyConfig:
    """Gains [1/s], limits [m/s], [rad/s], [m/s^2], [rad/s^2] of the base follower."""

    gain: float = 2.0
    heading_gain: float = 2.0
    max_speed: float = 0.6
    max_yaw_rate: float = 0.6
    max_acceleration: float = 1.0
    max_yaw_acceleration: float = 1.5
    min_lever: float = 0.3  # [m] reference point at least this far ahead of the chair origin


def box_lever(bounds: WholeBodyBounds, cfg: WholeBodyConfig) -> tuple[float, float]:
    """Reference point (x, y) [m] in the chair frame: the box centre, x >= ``min_lever``."""
    lo, hi = np.asarray(bounds.lo, float), np.asarray(bounds.hi, float)
    finite = np.isfinite(lo) & np.isfinite(hi)
    centre = 0.5 * (np.where(finite, lo, 0.0) + np.where(finite, hi, 0.0))
    return max(float(centre[0]), cfg.min_lever), float(centre[1])


class BaseCommand(NamedTuple):
    forward: float  # [m/s]
    yaw_rate: float  # [rad/s]


class WholeBodyFollower:
    """Stateful (rate limits, held heading) base follower; ``reset`` at start."""

    def __init__(self, dt: float = 1e-3, cfg: WholeBodyConfig | None = None) -> None:
        self.dt = dt
        self.cfg = cfg or WholeBodyConfig()
        self._cmd = BaseCommand(0.0, 0.0)
        self._heading: float | None = None

    def reset(self) -> None:
        self._cmd = BaseCommand(0.0, 0.0)
        self._heading = None

    def stop(self) -> BaseCommand:
        """Immediate stop (safety): zero command, and the next motion ramps up again."""
        self._cmd = BaseCommand(0.0, 0.0)
        return self._cmd

    def excursion(self, p_chair: np.ndarray, bounds: WholeBodyBounds) -> np.ndarray:
        """How far [m] the point ``p_chair`` (wheelchair frame) lies outside the box."""
        lo = np.asarray(bounds.lo, dtype=float)
        hi = np.asarray(bounds.hi, dtype=float)
        return p_chair - np.minimum(np.maximum(p_chair, lo), hi)

    def step(self, H_chair: np.ndarray, p_ee: np.ndarray, bounds: WholeBodyBounds) -> BaseCommand:
        """Base command from the chair pose (4x4) and the commanded tcp position [m] (world)."""
        cfg = self.cfg
        v_des = w_des = 0.0
        if bounds.enabled:
            R = H_chair[:3, :3]
            p_c = R.T @ (p_ee - H_chair[:3, 3])
            exc = self.excursion(p_c, bounds)
            vx, vy = cfg.gain * exc[0], cfg.gain * exc[1]
            yaw = yaw_of(R)
            if bounds.hold_heading:
                if self._heading is None:
                    self._heading = yaw
                w_des = -cfg.heading_gain * wrap_angle(yaw - self._heading)
                v_des = vx
            else:
                self._heading = None
                px, py = box_lever(bounds, cfg)
                w_des = vy / px
                v_des = vx + w_des * py
        else:
            self._heading = None
        v_des = min(max(v_des, -cfg.max_speed), cfg.max_speed)
        w_des = min(max(w_des, -cfg.max_yaw_rate), cfg.max_yaw_rate)
        dv = cfg.max_acceleration * self.dt
        dw = cfg.max_yaw_acceleration * self.dt
        v = self._cmd.forward + min(max(v_des - self._cmd.forward, -dv), dv)
        w = self._cmd.yaw_rate + min(max(w_des - self._cmd.yaw_rate, -dw), dw)
        if not math.isfinite(v) or not math.isfinite(w):
            raise FloatingPointError("whole-body command is not finite: check the bounds box")
        self._cmd = BaseCommand(v, w)
        return self._cmd
