"""The lowered skill: frozen dataclasses, every name resolved, every number in SI units.

This is the contract between the front end (parse -> analyze -> lower) and the back end
(codegen -> runtime). Nothing here refers to source text except the optional ``span``
used to point diagnostics and reports back at the skill file.

Conventions
-----------
* A pose is a 4x4 homogeneous transform; a constant pose is stored as ``Pose(xyz, rpy)``.
* Euler pose ``[x, y, z, roll, pitch, yaw]`` (the paper's ``[x, y, z, alpha, beta, gamma]``):
  ``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``.
* ``DOFS`` names the six components in that order; index with ``DOFS.index(name)``.
* Lengths [m], angles [rad], time [s], force [N], torque [N*m], stiffness [N/m] or
  [N*m/rad].
* User inputs are the interface channels ``x1..xN`` in [-1, 1] and ``trigger`` in {0, 1}.
  A mapping turns them into a displacement per control cycle of
  ``channel * scaling * rate * dt``, where ``rate`` is the interface's ``linear_rate`` [m/s]
  for x, y, z and ``angular_rate`` [rad/s] for roll, pitch, yaw.
"""

from __future__ import annotations

from sctc.ir.constraints import (
    AutoDrive,
    AutoMotion,
    Bound,
    Constraint,
    Manifold,
    Mapping,
    MapTerm,
    NormalizedScalar,
    Softness,
)
from sctc.ir.exprs import (
    AxisAngle,
    Binary,
    Clamp,
    Const,
    Distance,
    Dof,
    Dot,
    Expr,
    Force,
    Input,
    Polynomial,
    Ramp,
    TimeInPhase,
    Unary,
)
from sctc.ir.frames import (
    DOFS,
    IDENTITY,
    INF,
    ORIENTATION_DOFS,
    POSITION_DOFS,
    EEFrame,
    FacingFrame,
    FrameExpr,
    OffsetFrame,
    Pose,
    Span,
    WorldFrame,
)
from sctc.ir.guards import (
    And,
    AutoDone,
    Compare,
    GraspState,
    Guard,
    InRange,
    Not,
    Or,
    Transition,
    Trigger,
)
from sctc.ir.skill import (
    ControllerParams,
    HandCommand,
    Interface,
    Parameter,
    Phase,
    Skill,
    WholeBodyBounds,
)

__all__ = [
    "And",
    "AutoDone",
    "AutoDrive",
    "AutoMotion",
    "AxisAngle",
    "Binary",
    "Bound",
    "Clamp",
    "Compare",
    "Const",
    "Constraint",
    "ControllerParams",
    "DOFS",
    "Distance",
    "Dof",
    "Dot",
    "EEFrame",
    "Expr",
    "FacingFrame",
    "Force",
    "FrameExpr",
    "GraspState",
    "Guard",
    "HandCommand",
    "IDENTITY",
    "INF",
    "InRange",
    "Input",
    "Interface",
    "Manifold",
    "MapTerm",
    "Mapping",
    "NormalizedScalar",
    "Not",
    "ORIENTATION_DOFS",
    "OffsetFrame",
    "Or",
    "POSITION_DOFS",
    "Parameter",
    "Phase",
    "Polynomial",
    "Pose",
    "Ramp",
    "Skill",
    "Softness",
    "Span",
    "TimeInPhase",
    "Transition",
    "Trigger",
    "Unary",
    "WholeBodyBounds",
    "WorldFrame",
]
