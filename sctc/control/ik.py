"""Inverse kinematics of the arm (base fixed) by damped least squares, for initial postures."""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from sctc.control.dynamics import RobotModel
from sctc.geometry.spatial import log3


class IKResult(NamedTuple):
    q: np.ndarray  # full configuration, ROBOT_JOINTS order
    error: float  # remaining pose error (position [m] + rotation [rad] norm)
    converged: bool


def solve_ik(
    robot: RobotModel,
    H_goal: np.ndarray,
    q0: np.ndarray,
    frame: int | None = None,
    tol: float = 1e-6,
    iterations: int = 300,
    damping: float = 1e-3,
    restarts: int = 0,
    seed: int = 0,
    accept: Callable[[np.ndarray], bool] | None = None,
) -> IKResult:
    """Arm joints that put ``frame`` (default ``ee.tcp``) at ``H_goal``; other joints stay.

    With ``restarts`` > 0, also tries that many random arm seeds and returns the converged
    solution closest to ``q0``'s arm joints (else the best one found). ``accept(q)``
    rejects converged postures (an elbow in the user's torso): a rejected one counts as
    not converged.
    """

    def solve(q: np.ndarray) -> IKResult:
        r = _solve(robot, H_goal, q, frame, tol, iterations, damping)
        if r.converged and accept is not None and not accept(r.q):
            return r._replace(converged=False)
        return r

    best = solve(np.asarray(q0, dtype=float))
    rng = np.random.default_rng(seed)
    arm = robot.arm
    for _ in range(restarts):
        q = np.array(q0, dtype=float)
        q[arm] = rng.uniform(-1.5, 1.5, arm.size)
        r = solve(q)
        if r.converged and (
            not best.converged
            or np.sum((r.q[arm] - q0[arm]) ** 2) < np.sum((best.q[arm] - q0[arm]) ** 2)
        ):
            best = r
        elif not best.converged and r.error < best.error:
            best = r
    return best


def _solve(robot, H_goal, q0, frame, tol, iterations, damping) -> IKResult:
    frame = robot.tcp if frame is None else frame
    m, d = robot.model, robot.data
    q = np.array(q0, dtype=float)
    arm = robot.arm
    lo = m.lowerPositionLimit[arm]
    hi = m.upperPositionLimit[arm]
    err = np.inf
    for _ in range(iterations):
        pin.computeJointJacobians(m, d, q)
        pin.updateFramePlacement(m, d, frame)
        H = d.oMf[frame].homogeneous
        e = np.concatenate((H_goal[:3, 3] - H[:3, 3], log3(H_goal[:3, :3] @ H[:3, :3].T)))
        err = float(np.linalg.norm(e))
        if err < tol:
            break
        J = pin.getFrameJacobian(m, d, frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)[:, arm]
        dq = J.T @ np.linalg.solve(J @ J.T + damping * np.eye(6), e)
        q[arm] = np.clip(q[arm] + dq, lo, hi)
    return IKResult(q, err, err < tol)
