"""Numeric rigid-body maths on numpy arrays, on Pinocchio's SO(3) and SE(3) functions.

Poses are 4x4 homogeneous matrices, translations [m], rotation vectors and angles [rad].
Euler angles follow :mod:`sctc.ir`: ``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``. The symbolic
twin of this module, for CasADi graphs, is :mod:`sctc.geometry.pose`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pinocchio as pin


def vnorm(x: np.ndarray) -> float:
    """``float(np.linalg.norm(x))`` (x's unit), bit for bit: its ravel, dot and square root,
    without its ~3 us of wrapper."""
    v = np.asarray(x)
    if v.dtype != np.float64:
        return float(np.linalg.norm(v))
    v = v.ravel(order="K")
    return math.sqrt(v.dot(v))


def skew(w: np.ndarray | Sequence[float]) -> np.ndarray:
    """The 3x3 cross-product matrix of ``w``: ``skew(w) @ v == w x v``."""
    return pin.skew(np.asarray(w, dtype=float))


def exp3(w: np.ndarray | Sequence[float]) -> np.ndarray:
    """The rotation matrix of rotation vector ``w`` [rad]."""
    return pin.exp3(np.asarray(w, dtype=float))


def log3(R: np.ndarray) -> np.ndarray:
    """The rotation vector [rad] of rotation matrix ``R``, with angle in [0, pi]."""
    return pin.log3(R)


def rpy_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """The rotation matrix ``Rz(yaw) @ Ry(pitch) @ Rx(roll)`` of angles [rad]."""
    return pin.rpy.rpyToMatrix(float(roll), float(pitch), float(yaw))


def rpy(R: np.ndarray) -> np.ndarray:
    """``[roll, pitch, yaw]`` [rad] of ``R``, pitch in [-pi/2, pi/2]."""
    return pin.rpy.matrixToRpy(R)


def rot_z(yaw: float) -> np.ndarray:
    """The rotation by ``yaw`` [rad] about the z axis."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def yaw_of(R: np.ndarray) -> float:
    """The heading [rad] of ``R``'s x axis projected on the world xy plane."""
    return math.atan2(R[1, 0], R[0, 0])


def wrap_angle(a: float) -> float:
    """``a`` [rad] wrapped to [-pi, pi)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def pose(R: np.ndarray, p: np.ndarray | Sequence[float]) -> np.ndarray:
    """The 4x4 pose of rotation ``R`` and translation ``p`` [m]."""
    H = np.eye(4)
    H[:3, :3] = R
    H[:3, 3] = p
    return H


def euler_pose(
    xyz: np.ndarray | Sequence[float], angles: np.ndarray | Sequence[float]
) -> np.ndarray:
    """The 4x4 pose of translation ``xyz`` [m] and ``angles`` = roll, pitch, yaw [rad]."""
    r, p, y = angles
    return pose(rpy_matrix(r, p, y), xyz)


def euler_of(H: np.ndarray) -> np.ndarray:
    """``[x, y, z, roll, pitch, yaw]`` ([m], [rad]) of a 4x4 pose."""
    out = np.empty(6)
    out[:3] = H[:3, 3]
    out[3:] = rpy(H[:3, :3])
    return out


def inv(H: np.ndarray) -> np.ndarray:
    """The inverse of a 4x4 pose."""
    return pin.SE3(H).inverse().homogeneous


def retract(H: np.ndarray, delta: np.ndarray) -> np.ndarray:
    """The pose ``(p + delta[:3], exp3(delta[3:]) @ R)``: ``delta`` in world axes."""
    return pose(exp3(delta[3:6]) @ H[:3, :3], H[:3, 3] + delta[:3])


def difference(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """The ``delta`` with ``retract(A, delta) == B`` (world translation, rotation vector)."""
    return np.concatenate([B[:3, 3] - A[:3, 3], log3(B[:3, :3] @ A[:3, :3].T)])


def rotation_error(R_from: np.ndarray, R_to: np.ndarray) -> np.ndarray:
    """The rotation vector [rad] in world axes that takes ``R_from`` to ``R_to``."""
    return log3(R_to @ R_from.T)


def limit_step(
    A: np.ndarray, B: np.ndarray, max_lin: float, max_ang: float
) -> tuple[np.ndarray, bool]:
    """Move from pose ``A`` towards ``B`` by at most ``max_lin`` [m] and ``max_ang`` [rad].

    Args:
        A: the pose to start from.
        B: the pose to move to.
        max_lin: the largest translation [m].
        max_ang: the largest rotation [rad].

    Returns:
        The pose reached and whether the step was cut short (``B`` itself when not).
    """
    # well inside both bounds (a 0.1 % margin over the exact test below): B, cheaply; the
    # compiled skill cycle (sctc/native/skill.cpp) makes the same test
    dx, dy, dz = B[0, 3] - A[0, 3], B[1, 3] - A[1, 3], B[2, 3] - A[2, 3]
    c = 0.5 * (float((A[:3, :3] * B[:3, :3]).sum()) - 1.0)  # cos of the rotation angle
    if dx * dx + dy * dy + dz * dz <= (0.999 * max_lin) ** 2 and c >= math.cos(0.999 * max_ang):
        return B, False
    d = difference(A, B)
    nl, na = vnorm(d[:3]), vnorm(d[3:])
    scale = min(1.0, max_lin / nl if nl > 0 else 1.0, max_ang / na if na > 0 else 1.0)
    if scale >= 1.0:
        return B, False
    return retract(A, scale * d), True
