"""The controller's robot model: Pinocchio, built from the same MJCF as the simulation."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin

from sctc.robot import ARM_JOINTS, BASE_JOINTS, HAND_JOINTS, ROBOT_JOINTS, TCP_SITE, edan_xml


class RobotModel:
    """Pinocchio model of EDAN with cached index sets.

    Configuration ``q`` and velocity ``v`` follow ``ROBOT_JOINTS`` (all joints are 1-DoF, so
    ``nq == nv``). The distal-finger coupling of the MJCF is not part of this model.
    """

    def __init__(self, xml: Path | None = None) -> None:
        self.model = pin.buildModelFromMJCF(str(xml or edan_xml()))
        self.data = self.model.createData()
        names = [self.model.names[i] for i in range(1, self.model.njoints)]
        if tuple(names) != ROBOT_JOINTS:
            raise ValueError(
                f"Pinocchio joint order {names} differs from ROBOT_JOINTS: keep one joint per "
                "body in models/edan/edan.xml, in the order of sctc.robot.ROBOT_JOINTS"
            )
        self.nv = self.model.nv
        self.base = np.arange(len(BASE_JOINTS))
        self.arm = np.arange(len(BASE_JOINTS), len(BASE_JOINTS) + len(ARM_JOINTS))
        self.hand = np.arange(self.arm[-1] + 1, self.arm[-1] + 1 + len(HAND_JOINTS))
        self.tcp = self.frame(TCP_SITE)

    def frame(self, name: str) -> int:
        """Pinocchio frame id of an MJCF site or body ``name``."""
        if not self.model.existFrame(name):
            raise KeyError(f"frame {name!r} is not in the Pinocchio model of EDAN")
        return self.model.getFrameId(name)

    def update(self, q: np.ndarray, v: np.ndarray) -> None:
        """Kinematics, joint Jacobians, mass matrix and nonlinear terms at ``(q, v)``."""
        pin.computeAllTerms(self.model, self.data, q, v)
        pin.updateFramePlacements(self.model, self.data)

    def pose(self, frame: int) -> np.ndarray:
        """World pose (4x4) of ``frame`` after ``update``."""
        return self.data.oMf[frame].homogeneous

    def jacobian(self, frame: int) -> np.ndarray:
        """6 x nv world-aligned Jacobian [linear; angular] at the frame origin."""
        return pin.getFrameJacobian(
            self.model, self.data, frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        )

    def gravity(self, q: np.ndarray) -> np.ndarray:
        """Generalized gravity torques [N*m] (or [N] for the slide joints)."""
        return pin.computeGeneralizedGravity(self.model, self.data, q)
