"""Plain numpy rigid-transform helpers for the runtime (4x4 matrices, angles [rad])."""

from __future__ import annotations

import math

import numpy as np


def skew(w: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def exp_so3(w: np.ndarray) -> np.ndarray:
    t = float(np.linalg.norm(w))
    K = skew(w)
    if t < 1e-8:
        return np.eye(3) + K + 0.5 * K @ K
    return np.eye(3) + np.sin(t) / t * K + (1.0 - np.cos(t)) / t**2 * K @ K


def log_so3(R: np.ndarray) -> np.ndarray:
    """Rotation vector [rad]; robust up to and including pi (via the quaternion)."""
    q = quat_from_rotation(R)
    v = q[1:]
    s = float(np.linalg.norm(v))
    if s < 1e-12:
        return 2.0 * v
    return 2.0 * np.arctan2(s, q[0]) / s * v


def quat_from_rotation(R: np.ndarray) -> np.ndarray:
    """Unit quaternion ``(w, x, y, z)`` with ``w >= 0`` (Shepperd's method)."""
    tr = R[0, 0] + R[1, 1] + R[2, 2]
    if tr > 0:
        s = 2.0 * np.sqrt(tr + 1.0)
        q = np.array(
            [0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s]
        )
    else:
        i = int(np.argmax(np.diag(R)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(max(1.0 + R[i, i] - R[j, j] - R[k, k], 1e-300))
        q = np.zeros(4)
        q[0] = (R[k, j] - R[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (R[j, i] + R[i, j]) / s
        q[1 + k] = (R[k, i] + R[i, k]) / s
    q /= np.linalg.norm(q)
    return q if q[0] >= 0 else -q


def retract(H: np.ndarray, delta: np.ndarray) -> np.ndarray:
    """World retraction ``(p + dp, exp(dw) @ R)`` of a 4x4 pose."""
    out = np.eye(4)
    out[:3, :3] = exp_so3(delta[3:6]) @ H[:3, :3]
    out[:3, 3] = H[:3, 3] + delta[:3]
    return out


def difference(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """``delta`` with ``retract(A, delta) == B`` (world translation and rotation vector)."""
    return np.concatenate([B[:3, 3] - A[:3, 3], log_so3(B[:3, :3] @ A[:3, :3].T)])


def limit_step(
    A: np.ndarray, B: np.ndarray, max_lin: float, max_ang: float
) -> tuple[np.ndarray, bool]:
    """Move from ``A`` towards ``B`` by at most ``max_lin`` [m] and ``max_ang`` [rad]."""
    # well inside both bounds (a 0.1 % margin over the exact test below): B, at a tenth of
    # the cost (perception calls this for every object at 100 Hz)
    dx, dy, dz = B[0, 3] - A[0, 3], B[1, 3] - A[1, 3], B[2, 3] - A[2, 3]
    c = 0.5 * (float((A[:3, :3] * B[:3, :3]).sum()) - 1.0)  # cos of the rotation angle
    if dx * dx + dy * dy + dz * dz <= (0.999 * max_lin) ** 2 and c >= math.cos(0.999 * max_ang):
        return B, False
    d = difference(A, B)
    nl, na = float(np.linalg.norm(d[:3])), float(np.linalg.norm(d[3:]))
    scale = min(1.0, max_lin / nl if nl > 0 else 1.0, max_ang / na if na > 0 else 1.0)
    if scale >= 1.0:
        return B, False
    return retract(A, scale * d), True


def euler_pose(xyz, rpy) -> np.ndarray:
    """4x4 pose from translation [m] and roll-pitch-yaw [rad], ``R = Rz Ry Rx``."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    H = np.eye(4)
    H[:3, :3] = np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )
    H[:3, 3] = xyz
    return H


def euler_of(H: np.ndarray) -> np.ndarray:
    """``[x, y, z, roll, pitch, yaw]`` of a 4x4 pose."""
    R = H[:3, :3]
    return np.array(
        [
            H[0, 3],
            H[1, 3],
            H[2, 3],
            np.arctan2(R[2, 1], R[2, 2]),
            np.arctan2(-R[2, 0], np.hypot(R[2, 1], R[2, 2])),
            np.arctan2(R[1, 0], R[0, 0]),
        ]
    )


def inv(H: np.ndarray) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3] = H[:3, :3].T
    out[:3, 3] = -H[:3, :3].T @ H[:3, 3]
    return out
