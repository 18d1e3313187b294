"""Where things are: source spans, constant poses, and frame expressions (evaluated
every cycle from the end-effector target and the world)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Union

DOFS: tuple[str, ...] = ("x", "y", "z", "roll", "pitch", "yaw")
POSITION_DOFS: tuple[str, ...] = DOFS[:3]
ORIENTATION_DOFS: tuple[str, ...] = DOFS[3:]
INF = float("inf")


@dataclass(frozen=True)
class Span:
    """Where something came from: file, 1-based line and column."""

    path: str
    line: int
    column: int
    end_line: int = 0
    end_column: int = 0


@dataclass(frozen=True)
class Pose:
    """A constant transform: translation [m] and roll-pitch-yaw [rad]."""

    xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)


IDENTITY = Pose()


# --------------------------------------------------------------------------- frames
# A frame expression is evaluated every cycle from the end-effector target pose H and the
# world (object poses by role, grasp transforms).


@dataclass(frozen=True)
class WorldFrame:
    """A frame fixed to a world object: ``H_world[role] @ offset``.

    ``role`` is a skill parameter name (``target``) or a well-known role
    (``wheelchair``, ``world``). ``offset`` comes from the object database.
    """

    role: str
    frame: str
    offset: Pose = IDENTITY


@dataclass(frozen=True)
class EEFrame:
    """A frame that moves with the end-effector target pose H.

    ``H @ T_grasp[via] @ offset`` when ``via`` names a grasped role (the transform from the
    end-effector to that object, measured at grasp time), else ``H @ offset``.
    """

    frame: str = "tcp"
    via: str | None = None
    offset: Pose = IDENTITY


@dataclass(frozen=True)
class FacingFrame:
    """Origin at ``body``; z along ``up``'s z axis; x the horizontal direction to ``toward``
    (from ``origin`` when given, else from ``body``: a direction from a fixed frame, such as
    the wheelchair, stays defined when the body passes straight over ``toward``).

    The paper's ``tip_goal``. The DoFs of a ``FacingFrame`` used as a *subject* are those of
    ``body`` expressed in this frame (the tilt of the bottle towards the target).
    """

    name: str
    body: FrameExpr
    toward: FrameExpr
    up: FrameExpr
    origin: FrameExpr | None = None  # direction from this frame's origin (None: from body)


@dataclass(frozen=True)
class OffsetFrame:
    """``base @ offset``: a named frame defined by a constant offset from another one."""

    name: str
    base: FrameExpr
    offset: Pose


FrameExpr = Union[WorldFrame, EEFrame, FacingFrame, OffsetFrame]
