"""Stepping a scene with the controller stack in the loop, and reading EDAN's sensors."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, NamedTuple

import mujoco
import numpy as np

from sctc.sim.frames import frame_poses, site_pose
from sctc.sim.robot import BASE_JOINTS
from sctc.sim.scene import Scene
from sctc.sim.state import RobotState

if TYPE_CHECKING:
    from sctc.control.stack import StackOutput

_WARNINGS = {int(v): k for k, v in mujoco.mjtWarning.__members__.items() if k != "mjNWARNING"}


class SimulationWarning(RuntimeError):
    """MuJoCo raised a warning (instability, too many contacts, ...)."""


class WristWrench(NamedTuple):
    force: np.ndarray  # (3,) [N] in the wrist sensor frame
    torque: np.ndarray  # (3,) [N*m]


class Simulation:
    """Wraps a ``Scene``: applies stack outputs, steps, reads the robot state and frames."""

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self.model = scene.model
        self.data = scene.data
        self.index = scene.index
        nb = len(BASE_JOINTS)
        self._arm_dof = self.index.dof[nb : nb + 7]
        if self.model.opt.timestep <= 0:
            raise ValueError("model timestep must be > 0")

    @property
    def dt(self) -> float:
        return float(self.model.opt.timestep)

    @property
    def time(self) -> float:
        return float(self.data.time)

    def state(self) -> RobotState:
        """Measured state: joint positions, velocities, torques (arm: torque sensors)."""
        d, ix = self.data, self.index
        tau = d.qfrc_actuator[ix.dof].copy()
        tau[3:10] = d.sensordata[ix.arm_torque_sensor]
        return RobotState(
            d.time,
            d.qpos[ix.qpos].copy(),
            d.qvel[ix.dof].copy(),
            tau,
            site_pose(self.model, d, ix.chair_site),
        )

    def wrist_wrench(self) -> WristWrench:
        s, ix = self.data.sensordata, self.index
        f, t = ix.wrist_force_sensor, ix.wrist_torque_sensor
        return WristWrench(s[f : f + 3].copy(), s[t : t + 3].copy())

    def apply(self, out: StackOutput) -> None:
        """Write arm and hand torques and the base command into ``data.ctrl``."""
        d, ix = self.data, self.index
        d.ctrl[ix.arm_act] = out.arm_torque
        d.ctrl[ix.hand_act] = out.hand_torque
        self.drive(out.base.forward, out.base.yaw_rate)

    def drive(self, forward: float, yaw_rate: float) -> None:
        """Non-holonomic base command: forward speed [m/s] and yaw rate [rad/s]."""
        d, ix = self.data, self.index
        yaw = d.qpos[ix.qpos[2]]
        d.ctrl[ix.base_act] = (forward * math.cos(yaw), forward * math.sin(yaw), yaw_rate)

    def step(self, n: int = 1) -> None:
        """Advance ``n`` physics steps; raises ``SimulationWarning`` on any MuJoCo warning."""
        mujoco.mj_step(self.model, self.data, n)
        self.check_warnings()

    def check_warnings(self) -> None:
        counts = self.data.warning.number
        if counts.any():
            bad = [f"{_WARNINGS.get(i, i)} (x{n})" for i, n in enumerate(counts) if n > 0]
            raise SimulationWarning(
                f"MuJoCo warnings at t={self.data.time:.3f} s: {', '.join(bad)}; reduce the "
                "timestep or the controller gains, or check the scene's contacts"
            )

    def frames(self) -> dict[str, np.ndarray]:
        """World poses (4x4) of every ``<instance>.<frame>`` site."""
        return frame_poses(self.model, self.data)

    def tcp_pose(self) -> np.ndarray:
        return site_pose(self.model, self.data, self.index.tcp_site)
