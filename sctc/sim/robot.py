"""EDAN's names and numbers as the MJCF defines them, and index maps into a compiled model."""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

import mujoco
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


class RobotIndex(NamedTuple):
    """Where EDAN's joints and actuators sit inside a compiled MuJoCo model (maybe a scene).

    Arrays follow ``ROBOT_JOINTS`` order (the order Pinocchio uses too).
    """

    qpos: np.ndarray  # qpos address of each robot joint
    dof: np.ndarray  # dof address of each robot joint
    base_act: np.ndarray  # actuators of base_x, base_y, base_yaw
    arm_act: np.ndarray  # actuators of the 7 arm joints
    hand_act: np.ndarray  # actuators of HAND_ACTUATED
    arm_torque_sensor: np.ndarray  # sensordata address of each arm joint torque sensor
    wrist_force_sensor: int  # sensordata address of the wrist force (3) then torque (3)
    wrist_torque_sensor: int
    tcp_site: int
    flange_site: int
    chair_site: int


def robot_index(model: mujoco.MjModel) -> RobotIndex:
    """Index maps of EDAN inside ``model``; raises if the model does not contain EDAN."""

    def jid(name: str) -> int:
        i = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        if i < 0:
            raise KeyError(f"joint {name!r} not in the model: include models/edan/edan.xml")
        return i

    def aid(name: str) -> int:
        i = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, name)
        if i < 0:
            raise KeyError(f"actuator {name!r} not in the model: include models/edan/edan.xml")
        return i

    def sid(name: str) -> int:
        i = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, name)
        if i < 0:
            raise KeyError(f"sensor {name!r} not in the model: include models/edan/edan.xml")
        return int(model.sensor_adr[i])

    def site(name: str) -> int:
        i = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, name)
        if i < 0:
            raise KeyError(f"site {name!r} not in the model: include models/edan/edan.xml")
        return i

    joints = [jid(n) for n in ROBOT_JOINTS]
    return RobotIndex(
        qpos=np.array([model.jnt_qposadr[j] for j in joints]),
        dof=np.array([model.jnt_dofadr[j] for j in joints]),
        base_act=np.array([aid(n) for n in BASE_JOINTS]),
        arm_act=np.array([aid(n) for n in ARM_JOINTS]),
        hand_act=np.array([aid(n) for n in HAND_ACTUATED]),
        arm_torque_sensor=np.array([sid(f"{n}_torque") for n in ARM_JOINTS]),
        wrist_force_sensor=sid("wrist_force"),
        wrist_torque_sensor=sid("wrist_torque"),
        tcp_site=site(TCP_SITE),
        flange_site=site(FLANGE_SITE),
        chair_site=site(CHAIR_SITE),
    )
