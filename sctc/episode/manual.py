"""Manual control, the baseline without a template: the same 3 channels move the target in
one mode at a time (translation, rotation or fingers); switching modes costs dead time."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sctc.episode.mapping import twist
from sctc.episode.perception import rotation
from sctc.ir import ControllerParams, HandCommand

MODES: tuple[str, ...] = ("translation", "rotation", "fingers")


@dataclass(frozen=True)
class ManualConfig:
    """Rates per unit input, the head switch's dead time [s], and the grasp the fingers make."""

    linear_rate: float = 0.08  # [m/s]
    angular_rate: float = 0.5  # [rad/s]
    switch_dead_time: float = 1.5  # [s] input ignored after a mode switch
    hand_close: str = "power"  # configuration the fingers close to
    hand_stiffness: float = 0.5  # [N*m/rad]
    safety_force: float = 40.0  # [N]


class ManualControl:
    """Turns commands into end-effector targets for the controller stack.

    Translation moves the target in the wheelchair frame (x1 forward, x2 left, x3 up);
    rotation turns it about the end-effector's own point, axes of the wheelchair frame;
    fingers: x1 > 0.5 closes the hand, x1 < -0.5 opens it.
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
        self._prev_switch = False
        self._params: dict[bool, ControllerParams] = {}

    @property
    def mode(self) -> str:
        return MODES[self.mode_index]

    def params(self) -> ControllerParams:
        """Controller parameters for the current hand state (cached)."""
        p = self._params.get(self.closed)
        if p is None:
            hand = HandCommand(self.cfg.hand_close if self.closed else "open",
                               stiffness=self.cfg.hand_stiffness)  # fmt: skip
            p = ControllerParams(hand=hand, safety_force=self.cfg.safety_force)
            self._params[self.closed] = p
        return p

    def mapping(self, H_chair: np.ndarray, dt: float = 1e-3) -> np.ndarray:
        """6 x 3 twist per unit channel in the current mode (zero in ``fingers``)."""
        out = np.zeros((6, 3))
        if self.mode == "translation":
            out[:3] = H_chair[:3, :3] * self.cfg.linear_rate
        elif self.mode == "rotation":
            out[3:] = H_chair[:3, :3] * self.cfg.angular_rate
        return out

    def step(
        self, channels: tuple[float, ...], switch: bool, t: float, H_chair: np.ndarray, dt: float
    ) -> np.ndarray:
        """Advance one cycle of ``dt`` [s] at time ``t`` [s]; returns the target (4x4)."""
        rising = switch and not self._prev_switch
        self._prev_switch = switch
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
        elif u[0] > 0.5:
            self.closed = True
        elif u[0] < -0.5:
            self.closed = False
        return self.H


__all__ = ["MODES", "ManualConfig", "ManualControl", "twist"]
