"""Scalar expressions over frames, inputs, time and force."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Union

from sctc.ir.frames import POSITION_DOFS, FrameExpr

# --------------------------------------------------------------------------- scalar exprs


@dataclass(frozen=True)
class Const:
    value: float


@dataclass(frozen=True)
class Dof:
    """One Euler-pose component of ``subject`` expressed in ``ref`` (``ref^-1 @ subject``).

    When ``subject`` is a ``FacingFrame`` and ``ref`` is ``None``, the component is that of
    the facing frame's body in the facing frame. ``ref=None`` otherwise means the world.
    """

    subject: FrameExpr
    dof: str
    ref: FrameExpr | None = None


@dataclass(frozen=True)
class Distance:
    """Weighted Euclidean norm of selected components of ``a`` expressed in ``b``.

    ``dofs`` selects from ``DOFS``; position components in [m], orientation ones in [rad]
    (Euler components of the relative pose). ``weights`` has one entry per selected DoF.
    """

    a: FrameExpr
    b: FrameExpr
    dofs: tuple[str, ...] = POSITION_DOFS
    weights: tuple[float, ...] = (1.0, 1.0, 1.0)
    frame: FrameExpr | None = None  # components of (a - b) expressed in this frame; None: b


@dataclass(frozen=True)
class AxisAngle:
    """Angle [rad] between axis ``axis_a`` of frame ``a`` and axis ``axis_b`` of frame ``b``."""

    a: FrameExpr
    axis_a: str
    b: FrameExpr
    axis_b: str


@dataclass(frozen=True)
class TimeInPhase:
    """Seconds since the phase was entered [s]."""


@dataclass(frozen=True)
class Force:
    """Measured external force [N] along unit ``direction`` (in ``frame``; world if None).

    With ``direction=None`` the magnitude of the force.
    """

    direction: tuple[float, float, float] | None = None
    frame: FrameExpr | None = None


@dataclass(frozen=True)
class Input:
    """An interface channel's current value (``x1``.., or ``trigger``)."""

    channel: str


@dataclass(frozen=True)
class Unary:
    op: str  # "neg", "abs", "sqrt", "sin", "cos"
    arg: Expr


@dataclass(frozen=True)
class Binary:
    op: str  # "+", "-", "*", "/"
    left: Expr
    right: Expr


@dataclass(frozen=True)
class Polynomial:
    """``sum(coeffs[i] * arg**i)``: coefficients in increasing order."""

    arg: Expr
    coeffs: tuple[float, ...]


@dataclass(frozen=True)
class Clamp:
    arg: Expr
    lo: float
    hi: float


@dataclass(frozen=True)
class Ramp:
    """Linear interpolation from ``(x0, y0)`` to ``(x1, y1)``, held constant outside."""

    arg: Expr
    x0: float
    y0: float
    x1: float
    y1: float


@dataclass(frozen=True)
class Dot:
    """Dot product of axis ``axis_a`` of frame ``a`` with axis ``axis_b`` of frame ``b``."""

    a: FrameExpr
    axis_a: str
    b: FrameExpr
    axis_b: str


Expr = Union[
    Const,
    Dof,
    Distance,
    AxisAngle,
    TimeInPhase,
    Force,
    Input,
    Unary,
    Binary,
    Polynomial,
    Clamp,
    Ramp,
    Dot,
]
