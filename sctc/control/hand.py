"""Hand joint impedance with named configurations and per-joint stiffness.

Each finger has three actuated joints (abduction, proximal and middle flexion); the distal
joint follows the middle one through the model's coupling. ``tau = k (q_t - q) - d qd + g``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sctc.ir import HandCommand
from sctc.robot import FINGERS, HAND_ACTUATED

_FLEX_MAX = math.radians(75.0)


def _config(**per_segment: float) -> dict[str, float]:
    return {f"{f}_{s}": v for f in FINGERS for s, v in per_segment.items()}


CONFIGURATIONS: dict[str, dict[str, float]] = {
    "open": _config(abd=0.0, prox=0.0, mid=0.0),
    "power": _config(abd=0.0, prox=_FLEX_MAX, mid=_FLEX_MAX),
    # thumb tucked against the palm, fingers open: approach a bar handle near a panel
    "ready": {
        **_config(abd=0.0, prox=0.0, mid=0.0),
        "thumb_prox": _FLEX_MAX,
        "thumb_mid": _FLEX_MAX,
    },
    # fingers curled around a bar handle, thumb tucked: pull drawers and doors
    "hook": _config(abd=0.0, prox=_FLEX_MAX, mid=_FLEX_MAX),
    "pinch": {
        **_config(abd=0.0, prox=0.2, mid=0.2),
        "thumb_prox": 0.9,
        "thumb_mid": 0.6,
        "index_prox": 0.9,
        "index_mid": 0.6,
    },
}
"""Joint targets [rad] of the named configurations ("hold" keeps the current posture)."""

_SEGMENT_LIMITS = {"abd": 0.5, "prox": 1.5, "mid": 0.8}  # [N*m]
TORQUE_LIMITS = np.array([_SEGMENT_LIMITS[n.split("_")[1]] for n in HAND_ACTUATED])


@dataclass(frozen=True)
class HandConfig:
    damping: float = 0.02  # [N*m*s/rad]
    # the joint targets move towards a new configuration at most this fast, so fingers close
    # in about half a second instead of slamming shut ([A], no published figure)
    target_rate: float = 3.0  # [rad/s]


class HandController:
    """Joint impedance of the 15 actuated hand joints (order ``HAND_ACTUATED``)."""

    def __init__(self, cfg: HandConfig | None = None) -> None:
        self.cfg = cfg or HandConfig()
        self._cache: tuple[HandCommand, np.ndarray, np.ndarray] | None = None
        self._hold: np.ndarray | None = None

    def targets(self, cmd: HandCommand, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Joint targets [rad] and stiffness [N*m/rad] of ``cmd`` (``q``: current, for hold)."""
        if self._cache is not None and self._cache[0] is cmd:
            return self._cache[1], self._cache[2]
        if cmd.configuration == "hold":
            if self._hold is None:
                self._hold = np.array(q, dtype=float)
            base = dict(zip(HAND_ACTUATED, self._hold, strict=True))
        elif cmd.configuration == "custom":
            base = dict(CONFIGURATIONS["open"])
        elif cmd.configuration in CONFIGURATIONS:
            base = dict(CONFIGURATIONS[cmd.configuration])
        else:
            raise ValueError(
                f"unknown hand configuration {cmd.configuration!r}: use one of "
                f"{sorted(CONFIGURATIONS) + ['hold', 'custom']}"
            )
        if cmd.configuration != "hold":
            self._hold = None
        stiff = dict.fromkeys(HAND_ACTUATED, float(cmd.stiffness))
        for name, value in cmd.joints:
            if name not in base:
                raise ValueError(f"unknown hand joint {name!r}: use one of {HAND_ACTUATED}")
            base[name] = float(value)
        for name, value in cmd.joint_stiffness:
            if name not in stiff:
                raise ValueError(f"unknown hand joint {name!r}: use one of {HAND_ACTUATED}")
            stiff[name] = float(value)
        qt = np.array([base[n] for n in HAND_ACTUATED])
        k = np.array([stiff[n] for n in HAND_ACTUATED])
        self._cache = (cmd, qt, k)
        return qt, k

    def torque(
        self, cmd: HandCommand, q: np.ndarray, qd: np.ndarray, gravity: np.ndarray
    ) -> np.ndarray:
        """Torques [N*m] for the actuated joints from their positions, velocities, gravity."""
        qt, k = self.targets(cmd, q)
        tau = k * (qt - q) - self.cfg.damping * qd + gravity
        return np.clip(tau, -TORQUE_LIMITS, TORQUE_LIMITS)
