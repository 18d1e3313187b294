"""Manual control, the baseline without a template, as EDAN's manual mode: the same 3
channels drive one mode at a time (translation, rotation about the TCP, the fingers, the
wheelchair); the head switch cycles through them, and each switch costs dead time."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sctc.episode.mapping import twist
from sctc.episode.perception import rotation
from sctc.ir import ControllerParams, HandCommand

MODES: tuple[str, ...] = ("translation", "rotation", "fingers", "wheelchair")


@dataclass(frozen=True)
class ManualConfig:
    """Rates per unit input, the head switch's dead time [s], the hand's presets and the
    safety threshold [N]. A task's manual control takes the hand presets and the threshold
    of its skill (:func:`from_skill`): only the interface differs."""

    linear_rate: float = 0.08  # [m/s]
    angular_rate: float = 0.5  # [rad/s]
    drive_rate: float = 0.16  # [m/s] the chair, forward
    yaw_rate: float = 0.4  # [rad/s] the chair, turning
    switch_dead_time: float = 1.5  # [s] input ignored after a mode switch
    hand_close: str = "power"  # configuration the fingers close to
    hand_open: str = "open"  # configuration the fingers open to
    hand_stiffness: float = 0.5  # [N*m/rad]
    safety_force: float = 40.0  # [N]


def from_skill(skill, safety_force: float | None = None) -> ManualConfig:
    """The manual configuration with ``skill``'s hand presets: the fingers close as its first
    grasping phase does and open as its first phase that opens them; the threshold is
    ``safety_force`` (the task's) or the initial phase's."""
    close = opened = None
    stiffness = 0.5
    phases = sorted(skill.phases, key=lambda p: not p.initial)
    for p in phases:
        h = (p.controller or {}).get("hand") or {}
        cfg = str(h.get("configuration", "keep"))
        if cfg == "keep":
            continue
        if h.get("grasp") is not None and close is None:
            close, stiffness = cfg, float(h.get("stiffness", 0.5))
        elif h.get("grasp") is None and opened is None:
            opened = cfg
    if safety_force is None:
        safety_force = float((phases[0].controller or {}).get("safety_force", 40.0))
    return ManualConfig(
        hand_close=close or "power",
        hand_open=opened or "open",
        hand_stiffness=stiffness,
        safety_force=safety_force,
    )


class ManualControl:
    """Turns commands into end-effector targets (and chair commands) for the stack.

    Translation moves the target in the wheelchair frame (x1 forward, x2 left, x3 up);
    rotation turns it about the end-effector's own point, axes of the wheelchair frame;
    fingers: x1 > 0.5 closes the hand, x1 < -0.5 opens it; wheelchair: x1 drives forward,
    x2 turns left. The target rides with the chair (:meth:`ride`).
    """

    def __init__(
        self, H_start: np.ndarray, cfg: ManualConfig = ManualConfig(), closed: bool = False
    ) -> None:
        self.cfg = cfg
        self.H = np.array(H_start, dtype=float)
        self.mode_index = 0
        self.switches = 0
        self.dead_until = -1.0
        self.closed = closed
        self.base = (0.0, 0.0)  # the chair's (forward [m/s], yaw rate [rad/s])
        self._prev_switch = False
        self._params: dict[bool, ControllerParams] = {}

    @property
    def mode(self) -> str:
        return MODES[self.mode_index]

    def params(self) -> ControllerParams:
        """Controller parameters for the current hand state (cached)."""
        p = self._params.get(self.closed)
        if p is None:
            cfg = self.cfg
            hand = HandCommand(
                cfg.hand_close if self.closed else cfg.hand_open, stiffness=cfg.hand_stiffness
            )
            p = ControllerParams(hand=hand, safety_force=cfg.safety_force)
            self._params[self.closed] = p
        return p

    def mapping(self, H_chair: np.ndarray, dt: float = 1e-3) -> np.ndarray:
        """6 x 3 twist per unit channel in the current mode: the end-effector's, or in
        ``wheelchair`` the chair's (zero in ``fingers``)."""
        out = np.zeros((6, 3))
        if self.mode == "translation":
            out[:3] = H_chair[:3, :3] * self.cfg.linear_rate
        elif self.mode == "rotation":
            out[3:] = H_chair[:3, :3] * self.cfg.angular_rate
        elif self.mode == "wheelchair":
            out[:3, 0] = H_chair[:3, 0] * self.cfg.drive_rate
            out[5, 1] = self.cfg.yaw_rate
        return out

    def ride(self, dH: np.ndarray) -> None:
        """The chair moved by ``dH`` (world, 4x4): the arm's target moves with it."""
        self.H = dH @ self.H

    def step(
        self, channels: tuple[float, ...], switch: bool, t: float, H_chair: np.ndarray, dt: float
    ) -> np.ndarray:
        """Advance one cycle of ``dt`` [s] at time ``t`` [s]; returns the target (4x4)."""
        rising = switch and not self._prev_switch
        self._prev_switch = switch
        self.base = (0.0, 0.0)
        if t < self.dead_until:
            return self.H
        if rising:
            self.mode_index = (self.mode_index + 1) % len(MODES)
            self.switches += 1
            self.dead_until = t + self.cfg.switch_dead_time
            return self.H
        u = np.clip(np.asarray(channels[:3], dtype=float), -1.0, 1.0)
        R = H_chair[:3, :3]
        if self.mode == "translation":
            self.H[:3, 3] += R @ u * (self.cfg.linear_rate * dt)
        elif self.mode == "rotation":
            w = R @ u * (self.cfg.angular_rate * dt)
            a = float(np.linalg.norm(w))
            if a > 0.0:
                self.H[:3, :3] = rotation(w / a, a) @ self.H[:3, :3]
        elif self.mode == "wheelchair":
            self.base = (float(u[0]) * self.cfg.drive_rate, float(u[1]) * self.cfg.yaw_rate)
        elif u[0] > 0.5:
            self.closed = True
        elif u[0] < -0.5:
            self.closed = False
        return self.H


__all__ = ["MODES", "ManualConfig", "ManualControl", "from_skill", "twist"]
