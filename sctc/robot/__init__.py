"""EDAN: its joints' and sites' names, its home posture and limits, and its model file.

The controllers (``sctc.control``) and the simulation (``sctc.sim``) both take EDAN's names
and numbers from here, so neither imports the other for them. ``sctc.robot.state`` holds
the measured state the simulation hands to the controllers.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from sctc.paths import models_dir

BASE_JOINTS: tuple[str, ...] = ("base_x", "base_y", "base_yaw")
ARM_JOINTS: tuple[str, ...] = tuple(f"arm_j{i}" for i in range(1, 8))
FINGERS: tuple[str, ...] = ("thumb", "index", "middle", "ring", "little")
FINGER_SEGMENTS: tuple[str, ...] = ("abd", "prox", "mid", "dist")
HAND_JOINTS: tuple[str, ...] = tuple(f"{f}_{s}" for f in FINGERS for s in FINGER_SEGMENTS)
HAND_ACTUATED: tuple[str, ...] = tuple(
    f"{f}_{s}" for f in FINGERS for s in FINGER_SEGMENTS if s != "dist"
)
ROBOT_JOINTS: tuple[str, ...] = BASE_JOINTS + ARM_JOINTS + HAND_JOINTS

ARM_TORQUE_LIMITS = np.array([176.0, 176.0, 100.0, 100.0, 100.0, 38.0, 38.0])  # [N*m]
# [rad] ready posture: tcp at (0.68, -0.42, 0.85) m in the chair frame, palm facing left
ARM_HOME = np.array([-1.03, 0.88, 0.86, -1.9, -0.45, -0.81, 1.23])
TCP_SITE = "ee.tcp"
FLANGE_SITE = "ee.flange"
CHAIR_SITE = "wheelchair.origin"


def edan_xml() -> Path:
    """Path of the robot-only MJCF (the file Pinocchio loads)."""
    path = models_dir() / "edan" / "edan.xml"
    if not path.is_file():
        raise FileNotFoundError(
            f"{path} is missing: run from a source checkout or reinstall the sctc wheel"
        )
    return path
