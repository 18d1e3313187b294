"""Generalized-momentum observer of external joint torques, and the wrench they imply.

``r = K_o (M v - p0 - sum((tau + C^T v - g + r) dt))`` with ``C^T v = Mdot v - (n - g)`` where
``n`` are Pinocchio's nonlinear effects and ``Mdot`` is the backward difference of the mass
matrix, so no Coriolis matrix is needed. ``r`` converges to the external joint torques with
time constant ``1 / K_o``.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from sctc.control.dynamics import RobotModel


class MomentumObserver:
    """Estimates external generalized forces [N*m] (or [N] on slide joints)."""

    def __init__(self, robot: RobotModel, gain: float = 60.0, dt: float = 1e-3) -> None:
        self.robot = robot
        self.gain = gain
        self.dt = dt
        self.damping = np.asarray(robot.model.damping, dtype=float).copy()
        self._data = robot.model.createData()
        self.residual = np.zeros(robot.nv)
        self._integral = np.zeros(robot.nv)
        self._M_prev: np.ndarray | None = None

    def _mass(self, q: np.ndarray) -> np.ndarray:
        M = pin.crba(self.robot.model, self._data, q)
        return np.triu(M) + np.triu(M, 1).T

    def reset(self, q: np.ndarray, v: np.ndarray) -> None:
        M = self._mass(q)
        self._M_prev = M
        self._integral = M @ v
        self.residual = np.zeros(self.robot.nv)

    def update(self, q: np.ndarray, v: np.ndarray, tau: np.ndarray) -> np.ndarray:
        """One step with the measured joint torques ``tau`` (actuator side, all joints)."""
        if self._M_prev is None:
            self.reset(q, v)
        model, data = self.robot.model, self._data
        M = self._mass(q)
        nle = pin.nonLinearEffects(model, data, q, v)
        Mdot_v = (M - self._M_prev) @ v / self.dt
        self._M_prev = M
        rhs = tau - self.damping * v + Mdot_v - nle + self.residual
        self._integral += rhs * self.dt
        self.residual = self.gain * (M @ v - self._integral)
        return self.residual


def wrench_from_torques(J_arm: np.ndarray, tau_ext: np.ndarray, eps: float = 1e-3) -> np.ndarray:
    """Wrench [N, N*m] at the Jacobian's point that explains arm torques ``tau_ext``.

    Least squares on ``J_arm^T F = tau_ext`` with a small regularisation ``eps``.
    """
    A = J_arm @ J_arm.T
    A[np.diag_indices(6)] += eps
    return np.linalg.solve(A, J_arm @ tau_ext)
