"""Stepping a scene with the controller stack in the loop, and reading EDAN's sensors."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from sctc.errors import SctcError
from sctc.robot import BASE_JOINTS
from sctc.robot.state import RobotState
from sctc.sim.frames import frame_poses, site_pose
from sctc.sim.liquid import LiquidCosim
from sctc.sim.scene import Scene

if TYPE_CHECKING:
    from sctc.control.stack import StackOutput

_EYE4 = np.eye(4)
_WARNINGS = {int(v): k for k, v in mujoco.mjtWarning.__members__.items() if k != "mjNWARNING"}


class SimulationWarning(SctcError, RuntimeError):
    """MuJoCo raised a warning (instability, too many contacts, ...)."""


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
        # Views into MjData's fixed buffers, made once: every attribute access of the
        # bindings builds a new array, and state()/apply() run at every 1 ms step.
        d, ix = self.data, self.index
        self._qpos, self._qvel, self._ctrl = d.qpos, d.qvel, d.ctrl
        self._qfrc_act, self._sensor = d.qfrc_actuator, d.sensordata
        self._chair_xpos = d.site_xpos[ix.chair_site]
        self._chair_xmat = d.site_xmat[ix.chair_site].reshape(3, 3)
        self._arm_tau_slot = slice(nb, nb + len(ix.arm_torque_sensor))
        self._yaw_adr = int(ix.qpos[2])
        self._warn = d.warning.number  # a view: MuJoCo's warning counters
        self._no_warning = bytes(self._warn.nbytes)  # comparing bytes: 0.15 us, .any(): 0.75
        self._frame_ids: dict[str, int] = {}  # frame name -> site id (``frame``)
        self.liquid = (
            LiquidCosim(scene.liquid, self.model, self.data) if scene.liquid is not None else None
        )

    @property
    def dt(self) -> float:
        return float(self.model.opt.timestep)

    @property
    def time(self) -> float:
        return float(self.data.time)

    def state(self) -> RobotState:
        """Measured state: joint positions, velocities, torques (arm: torque sensors)."""
        ix = self.index
        tau = self._qfrc_act.take(ix.dof)  # copies
        tau[self._arm_tau_slot] = self._sensor.take(ix.arm_torque_sensor)
        H = _EYE4.copy()
        H[:3, :3] = self._chair_xmat
        H[:3, 3] = self._chair_xpos
        return RobotState(self.data.time, self._qpos.take(ix.qpos), self._qvel.take(ix.dof), tau, H)

    def apply(self, out: StackOutput) -> None:
        """Write arm and hand torques and the base command into ``data.ctrl``."""
        ix, ctrl = self.index, self._ctrl
        ctrl[ix.arm_act] = out.arm_torque
        ctrl[ix.hand_act] = out.hand_torque
        self.drive(out.base.forward, out.base.yaw_rate)

    def drive(self, forward: float, yaw_rate: float) -> None:
        """Non-holonomic base command: forward speed [m/s] and yaw rate [rad/s]."""
        yaw = self._qpos[self._yaw_adr]
        vx, vy = forward * math.cos(yaw), forward * math.sin(yaw)
        self._ctrl[self.index.base_act] = (vx, vy, yaw_rate)

    def step(self, n: int = 1) -> None:
        """Advance ``n`` physics steps; raises ``SimulationWarning`` on any MuJoCo warning."""
        if self.liquid is None:
            mujoco.mj_step(self.model, self.data, n)
        else:
            for _ in range(n):
                mujoco.mj_step(self.model, self.data)
                self.liquid.after_step()
        self.check_warnings()

    def check_warnings(self) -> None:
        liquid = self.liquid
        if self._warn.tobytes() != self._no_warning or (liquid is not None and liquid.n_warnings):
            counts = self._warn + (liquid.warnings if liquid is not None else 0)
            bad = [f"{_WARNINGS.get(i, i)} (x{n})" for i, n in enumerate(counts) if n > 0]
            raise SimulationWarning(
                f"MuJoCo warnings at t={self.data.time:.3f} s: {', '.join(bad)}; reduce the "
                "timestep or the controller gains, or check the scene's contacts"
            )

    def frames(self) -> dict[str, np.ndarray]:
        """World poses (4x4) of every ``<instance>.<frame>`` site."""
        return frame_poses(self.model, self.data)

    def frame(self, name: str) -> np.ndarray:
        """World pose (4x4) of the ``<instance>.<frame>`` site ``name`` (as in
        :meth:`frames`, one site read); ``KeyError`` if the scene has no such frame."""
        ids = self._frame_ids
        sid = ids.get(name)
        if sid is None:
            sid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, name)
            if sid < 0 or "." not in name:
                raise KeyError(name)
            ids[name] = sid
        return site_pose(self.model, self.data, sid)

    def tcp_pose(self) -> np.ndarray:
        return site_pose(self.model, self.data, self.index.tcp_site)
