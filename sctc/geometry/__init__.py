"""A small typed layer over CasADi SX: poses, Euler poses, distances and manifold residuals.

Conventions (same as :mod:`sctc.ir`): lengths [m], angles [rad]; Euler pose
``[x, y, z, roll, pitch, yaw]`` with ``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``.

The pose displacement used for every Jacobian is the *world retraction*
``retract(H, delta) = (p + delta[:3], exp(skew(delta[3:])) @ R)``: a translation [m] in the
world frame and a rotation vector [rad] in the world frame, applied on the left.
"""

from sctc.geometry.manifolds import Row, box_rows, cone_rows, cylinder_rows, plane_rows, sphere_rows
from sctc.geometry.pose import (
    AXES,
    Pose3,
    axis_angle,
    euler_from_rotation,
    exp_so3,
    log_so3,
    pose_jacobian,
    retract,
    retract_linear,
    rotation_from_euler,
    skew,
    smooth_norm,
    weighted_distance,
)

__all__ = [
    "AXES",
    "Pose3",
    "Row",
    "axis_angle",
    "box_rows",
    "cone_rows",
    "cylinder_rows",
    "euler_from_rotation",
    "exp_so3",
    "log_so3",
    "plane_rows",
    "pose_jacobian",
    "retract",
    "retract_linear",
    "rotation_from_euler",
    "skew",
    "smooth_norm",
    "sphere_rows",
    "weighted_distance",
]
