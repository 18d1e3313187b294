"""Transition guards and transitions of the phases' finite-state machine."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Union

from sctc.ir.exprs import Expr
from sctc.ir.frames import Span

# --------------------------------------------------------------------------- guards


@dataclass(frozen=True)
class Compare:
    expr: Expr
    op: str  # "<", "<=", ">", ">=", "=="
    value: float
    span: Span | None = None


@dataclass(frozen=True)
class InRange:
    expr: Expr
    lo: float
    hi: float
    span: Span | None = None


@dataclass(frozen=True)
class Trigger:
    """True on the cycle the user's trigger is pressed (rising edge)."""

    span: Span | None = None


@dataclass(frozen=True)
class GraspState:
    """True when the hand holds (``grasped=True``) or has released the object ``role``."""

    role: str
    grasped: bool = True
    span: Span | None = None


@dataclass(frozen=True)
class AutoDone:
    """True when the phase's autonomous motion has finished."""

    span: Span | None = None


@dataclass(frozen=True)
class And:
    args: tuple[Guard, ...]


@dataclass(frozen=True)
class Or:
    args: tuple[Guard, ...]


@dataclass(frozen=True)
class Not:
    arg: Guard


Guard = Union[Compare, InRange, Trigger, GraspState, AutoDone, And, Or, Not]


@dataclass(frozen=True)
class Transition:
    target: str
    guard: Guard
    span: Span | None = None
