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
        self.model = _built(Path(xml or edan_xml())).copy()
        self.data = self.model.createData()
        self._text: str | None = None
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

    def text(self) -> str:
        """The model in Pinocchio's text archive (``saveToString``), as the compiled cycle
        loads it; made once per robot (about 2 ms)."""
        if self._text is None:
            self._text = self.model.saveToString()
        return self._text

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


# the models built from MJCF in this process, by file and modification time: a study's
# trials each build a robot (4 ms from the file, 0.04 ms as a copy of this one)
_BUILT: dict[tuple[str, int], pin.Model] = {}


def _built(xml: Path) -> pin.Model:
    """Pinocchio's model of ``xml``, built once per process while the file is unchanged;
    callers copy it (``RobotModel`` owns its model)."""
    try:
        key = (str(xml.resolve()), xml.stat().st_mtime_ns)
    except OSError:
        return pin.buildModelFromMJCF(str(xml))  # Pinocchio says why it cannot read it
    got = _BUILT.get(key)
    if got is None:
        if len(_BUILT) >= 8:
            _BUILT.clear()
        got = _BUILT[key] = pin.buildModelFromMJCF(str(xml))
    return got
