"""What a simulated user wants, per task and phase, from what it can see.

An intent names a point the user watches (the thermos tip, the hand), the velocity it wants
for that point [m/s], the angular velocity it wants for the held object or hand [rad/s],
whether it is time to press the trigger, and, for manual control, the hand action it wants.
Intents read only the observation: frames, the visible liquid, the phase on the tablet.
"""

from __future__ import annotations

from typing import NamedTuple, Protocol

import numpy as np

from sctc.users.geometry import frame

V_MAX = 0.08  # [m/s] the fastest a user asks for (the skills' rate)
W_MAX = 0.5  # [rad/s]
Z = np.zeros(3)


class Intent(NamedTuple):
    point: np.ndarray  # (3,) world position of the watched point [m]
    v: np.ndarray  # (3,) wanted velocity of that point [m/s]
    w: np.ndarray  # (3,) wanted angular velocity [rad/s]
    trigger: bool = False  # the goal of this phase is visibly reached: press
    grip: str | None = None  # manual control: "close" / "open" the hand, else None
    pos_err: float = 0.0  # [m] how far the watched point is from where it should be
    rot_err: float = 0.0  # [rad] how far the orientation is from what it should be
    drive: tuple[float, float] | None = None  # manual control: the chair's (forward [m/s],
    # yaw rate [rad/s]) the user wants, else None


class TaskIntent(Protocol):
    def reset(self) -> None: ...
    def __call__(self, obs, gain_pos: float, gain_rot: float) -> Intent: ...


def point(frames, name: str) -> np.ndarray:
    return frame(frames, name)[:3, 3]


def hand(obs) -> np.ndarray:
    """Where the user sees the hand: the measured tool centre point, else the target."""
    f = obs.frames.get("ee.tcp")
    return np.asarray(f if f is not None else obs.target_pose, dtype=float)


def lag(obs, direction: np.ndarray) -> float:
    """How far [m] the hand the user sees trails its target along ``direction`` (a unit
    vector): the hand pushes against something."""
    f = obs.frames.get("ee.tcp")
    if f is None:
        return 0.0
    return float((np.asarray(obs.target_pose)[:3, 3] - np.asarray(f)[:3, 3]) @ direction)


def liquid(obs, *keys: str) -> float | None:
    liq = obs.liquid or {}
    for k in keys:
        if k in liq and liq[k] is not None:
            return float(liq[k])
    return None
