"""The measured robot state handed from the simulation to the controller stack."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class RobotState(NamedTuple):
    """Measured state, arrays in ``sctc.robot.ROBOT_JOINTS`` order."""

    time: float  # [s]
    q: np.ndarray  # [rad] / [m]
    v: np.ndarray  # [rad/s] / [m/s]
    tau: np.ndarray  # measured actuator torques [N*m] / [N] on every robot joint
    H_chair: np.ndarray  # 4x4 wheelchair pose (world)
