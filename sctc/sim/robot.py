"""Index maps of EDAN's joints, actuators, sensors and sites into a compiled MuJoCo model
(the names themselves: :mod:`sctc.robot`)."""

from __future__ import annotations

from typing import NamedTuple

import mujoco
import numpy as np

from sctc.robot import (
    ARM_JOINTS,
    BASE_JOINTS,
    CHAIR_SITE,
    FLANGE_SITE,
    HAND_ACTUATED,
    ROBOT_JOINTS,
    TCP_SITE,
)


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
        tcp_site=site(TCP_SITE),
        flange_site=site(FLANGE_SITE),
        chair_site=site(CHAIR_SITE),
    )
