"""Rigid transforms over CasADi SX in the paper's Euler convention.

``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``; lengths [m], angles [rad].
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import casadi as ca

AXES: dict[str, tuple[int, float]] = {
    "x": (0, 1.0),
    "y": (1, 1.0),
    "z": (2, 1.0),
    "-x": (0, -1.0),
    "-y": (1, -1.0),
    "-z": (2, -1.0),
}
NORM_EPS = 1e-12  # [m^2] smoothing inside sqrt: keeps derivatives finite at zero length
SMALL_ANGLE2 = 1e-10  # [rad^2] below this, series expansions are used


def smooth_norm(v: ca.SX) -> ca.SX:
    """``sqrt(v.v + NORM_EPS)``: a norm with a finite derivative at 0 (bias <= 1e-6)."""
    return ca.sqrt(ca.dot(v, v) + NORM_EPS)


def skew(w: ca.SX) -> ca.SX:
    return ca.vertcat(
        ca.horzcat(0, -w[2], w[1]),
        ca.horzcat(w[2], 0, -w[0]),
        ca.horzcat(-w[1], w[0], 0),
    )


def rot_x(a: ca.SX | float) -> ca.SX:
    c, s = ca.cos(a), ca.sin(a)
    return ca.vertcat(ca.horzcat(1, 0, 0), ca.horzcat(0, c, -s), ca.horzcat(0, s, c))


def rot_y(a: ca.SX | float) -> ca.SX:
    c, s = ca.cos(a), ca.sin(a)
    return ca.vertcat(ca.horzcat(c, 0, s), ca.horzcat(0, 1, 0), ca.horzcat(-s, 0, c))


def rot_z(a: ca.SX | float) -> ca.SX:
    c, s = ca.cos(a), ca.sin(a)
    return ca.vertcat(ca.horzcat(c, -s, 0), ca.horzcat(s, c, 0), ca.horzcat(0, 0, 1))


def rotation_from_euler(rpy: Sequence[ca.SX | float] | ca.SX) -> ca.SX:
    """``Rz(yaw) @ Ry(pitch) @ Rx(roll)`` for ``rpy = (roll, pitch, yaw)`` [rad]."""
    return ca.mtimes([rot_z(rpy[2]), rot_y(rpy[1]), rot_x(rpy[0])])


def euler_from_rotation(R: ca.SX) -> ca.SX:
    """Inverse of :func:`rotation_from_euler`; pitch in [-pi/2, pi/2] (gimbal lock at the ends)."""
    roll = ca.atan2(R[2, 1], R[2, 2])
    pitch = ca.atan2(-R[2, 0], ca.sqrt(R[2, 1] ** 2 + R[2, 2] ** 2 + NORM_EPS * 1e-12))
    yaw = ca.atan2(R[1, 0], R[0, 0])
    return ca.vertcat(roll, pitch, yaw)


def exp_so3(w: ca.SX) -> ca.SX:
    """Rodrigues' formula for a rotation vector ``w`` [rad]; series expansion near 0."""
    t2 = ca.dot(w, w)
    t = ca.sqrt(t2)
    a = ca.if_else(t2 < SMALL_ANGLE2, 1 - t2 / 6, ca.sin(t) / t)
    b = ca.if_else(t2 < SMALL_ANGLE2, 0.5 - t2 / 24, (1 - ca.cos(t)) / t2)
    K = skew(w)
    return ca.SX.eye(3) + a * K + b * ca.mtimes(K, K)


def log_so3(R: ca.SX) -> ca.SX:
    """Rotation vector [rad] of ``R`` (valid for angles below pi; ambiguous at pi)."""
    v = 0.5 * ca.vertcat(R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1])
    c = 0.5 * (R[0, 0] + R[1, 1] + R[2, 2] - 1)
    s2 = ca.dot(v, v)
    s = ca.sqrt(s2)
    theta = ca.atan2(s, c)
    f = ca.if_else(s2 < SMALL_ANGLE2, 1 + s2 / 6, theta / s)
    return f * v


@dataclass(frozen=True)
class Pose3:
    """A rigid transform: rotation ``R`` (3x3 SX) and translation ``p`` [m] (3x1 SX)."""

    R: ca.SX
    p: ca.SX

    @staticmethod
    def identity() -> Pose3:
        return Pose3(ca.SX.eye(3), ca.SX.zeros(3, 1))

    @staticmethod
    def from_matrix(H: ca.SX) -> Pose3:
        """From a 4x4 homogeneous matrix (or a 16-vector stored column-major)."""
        if H.shape == (16, 1):
            H = ca.reshape(H, 4, 4)
        return Pose3(H[:3, :3], H[:3, 3])

    @staticmethod
    def from_euler(
        xyz: Sequence[ca.SX | float] | ca.SX, rpy: Sequence[ca.SX | float] | ca.SX
    ) -> Pose3:
        """Euler pose: translation [m] and roll-pitch-yaw [rad]."""
        return Pose3(rotation_from_euler(rpy), ca.vertcat(xyz[0], xyz[1], xyz[2]))

    def matrix(self) -> ca.SX:
        return ca.vertcat(ca.horzcat(self.R, self.p), ca.horzcat(0, 0, 0, 1))

    def flat(self) -> ca.SX:
        """The 4x4 matrix as a column-major 16-vector (the layout of runtime buffers)."""
        return ca.reshape(self.matrix(), 16, 1)

    def __matmul__(self, other: Pose3) -> Pose3:
        return Pose3(ca.mtimes(self.R, other.R), ca.mtimes(self.R, other.p) + self.p)

    def inv(self) -> Pose3:
        Rt = self.R.T
        return Pose3(Rt, -ca.mtimes(Rt, self.p))

    def euler(self) -> ca.SX:
        """The 6-vector ``[x, y, z, roll, pitch, yaw]``."""
        return ca.vertcat(self.p, euler_from_rotation(self.R))

    def axis(self, name: str) -> ca.SX:
        """Unit axis ``x``/``y``/``z`` (or ``-x``..) of this frame, in its parent frame."""
        try:
            i, sign = AXES[name]
        except KeyError:
            raise ValueError(f"unknown axis {name!r}: use one of {sorted(AXES)}") from None
        return sign * self.R[:, i]

    def relative(self, ref: Pose3) -> Pose3:
        """This pose expressed in ``ref``: ``ref^-1 @ self``."""
        return ref.inv() @ self


def retract(H: Pose3, delta: ca.SX) -> Pose3:
    """World retraction: ``(p + delta[:3], exp(delta[3:]) @ R)``; delta in [m] and [rad]."""
    return Pose3(ca.mtimes(exp_so3(delta[3:6]), H.R), H.p + delta[0:3])


def retract_linear(H: Pose3, delta: ca.SX) -> Pose3:
    """First-order retraction ``(p + dp, (I + skew(dw)) @ R)``: same derivative at delta = 0."""
    return Pose3(H.R + ca.mtimes(skew(delta[3:6]), H.R), H.p + delta[0:3])


def pose_jacobian(fn: Callable[[Pose3], ca.SX], H: Pose3) -> tuple[ca.SX, ca.SX]:
    """Value and dense Jacobian of ``fn(retract(H, delta))`` w.r.t. ``delta`` at ``delta = 0``."""
    d = ca.SX.sym("delta", 6)
    expr = fn(retract_linear(H, d))
    J = ca.substitute(ca.jacobian(expr, d), d, ca.DM.zeros(6))
    return fn(H), ca.densify(J)


def axis_angle(a: ca.SX, b: ca.SX) -> ca.SX:
    """Angle [rad] between vectors ``a`` and ``b`` via atan2 (finite derivative except at 0)."""
    return ca.atan2(smooth_norm(ca.cross(a, b)), ca.dot(a, b))


def weighted_distance(components: ca.SX, weights: Sequence[float]) -> ca.SX:
    """``sqrt(sum(w_i * c_i^2))`` smoothed at zero."""
    w = ca.DM(list(weights))
    return ca.sqrt(ca.sum1(w * components**2) + NORM_EPS)
