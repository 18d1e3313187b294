"""Cartesian impedance law of the arm in torque, with gravity compensation and elbow attractor.

``tau = J_arm^T (K e + D (v_d - J v)) + g_arm + N (k_n (q_n - q_arm) - d_n qd_arm)``
with the pose error ``e`` (position [m], rotation vector [rad]) of the tcp w.r.t. the
commanded pose, stiffness ``K`` given along the commanded tcp axes, damping
``D = 2 zeta sqrt(K Lambda)`` for a constant nominal Cartesian inertia ``Lambda``, and the
null-space projector ``N = I - J^T (J J^T + eps I)^-1 J``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sctc.geometry.spatial import log3
from sctc.ir import ControllerParams


@dataclass(frozen=True)
class ImpedanceConfig:
    """Nominal Cartesian inertia [kg], [kg*m^2] for damping design and torque limits."""

    linear_inertia: float = 10.0
    angular_inertia: float = 0.4
    nullspace_inertia: float = 0.5
    regularization: float = 1e-4
    torque_limits: tuple[float, ...] = (176.0, 176.0, 100.0, 100.0, 100.0, 38.0, 38.0)


class ImpedanceGains:
    """Stiffness and damping vectors derived from ``ControllerParams`` (cached per params)."""

    __slots__ = ("k", "d", "kn", "dn")

    def __init__(self, params: ControllerParams, cfg: ImpedanceConfig) -> None:
        kt = np.asarray(params.translational_stiffness, dtype=float)
        kr = np.asarray(params.rotational_stiffness, dtype=float)
        if np.any(kt < 0) or np.any(kr < 0) or params.damping_ratio < 0:
            raise ValueError("stiffness and damping ratio must be >= 0")
        z = params.damping_ratio
        self.k = np.concatenate((kt, kr))
        self.d = np.concatenate(
            (2 * z * np.sqrt(kt * cfg.linear_inertia), 2 * z * np.sqrt(kr * cfg.angular_inertia))
        )
        self.kn = float(params.nullspace_stiffness)
        self.dn = 2 * 0.7 * math.sqrt(max(self.kn, 0.0) * cfg.nullspace_inertia)


def impedance_torque(
    H: np.ndarray,
    J: np.ndarray,
    v: np.ndarray,
    H_d: np.ndarray,
    twist_d: np.ndarray,
    gains: ImpedanceGains,
    q_arm: np.ndarray,
    qd_arm: np.ndarray,
    q_null: np.ndarray,
    arm_cols: slice,
    cfg: ImpedanceConfig,
) -> tuple[np.ndarray, np.ndarray]:
    """Arm torques [N*m] (without gravity) and the Cartesian wrench [N, N*m] they realise.

    ``H``: measured tcp pose, ``J``: 6 x nv tcp Jacobian (world-aligned), ``v``: joint
    velocities of the whole robot, ``H_d``/``twist_d``: commanded pose and twist.
    """
    R_d = H_d[:3, :3]
    e = np.empty(6)
    e[:3] = H_d[:3, 3] - H[:3, 3]
    e[3:] = log3(R_d @ H[:3, :3].T)
    ev = twist_d - J @ v
    # stiffness/damping are diagonal in the commanded tcp frame
    el = np.concatenate((R_d.T @ e[:3], R_d.T @ e[3:]))
    evl = np.concatenate((R_d.T @ ev[:3], R_d.T @ ev[3:]))
    fl = gains.k * el + gains.d * evl
    F = np.concatenate((R_d @ fl[:3], R_d @ fl[3:]))
    Ja = J[:, arm_cols]
    tau = Ja.T @ F
    if gains.kn > 0.0:
        t0 = gains.kn * (q_null - q_arm) - gains.dn * qd_arm
        A = Ja @ Ja.T
        A[np.diag_indices(6)] += cfg.regularization
        tau += t0 - Ja.T @ np.linalg.solve(A, Ja @ t0)
    return tau, F
