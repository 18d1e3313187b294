"""The skill AST: what the author wrote, with source spans, before names are resolved.

Both front ends build it: the ``.sct`` parser and the importer of the paper's YAML. The
formatter prints it back, so every node keeps what is needed to reproduce the text.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Union

from sctc.ir import Span

# --------------------------------------------------------------------------- expressions


@dataclass(frozen=True)
class Num:
    """A number with an optional unit as written (``10 cm``, ``0.4``)."""

    value: float
    unit: str | None
    span: Span
    text: str = ""


@dataclass(frozen=True)
class Ref:
    """A dotted name: ``grasped.tip.pitch``, ``x1``, ``time_in_phase``."""

    parts: tuple[str, ...]
    span: Span

    @property
    def dotted(self) -> str:
        return ".".join(self.parts)


@dataclass(frozen=True)
class Vec:
    items: tuple[Expr, ...]
    unit: str | None
    span: Span


@dataclass(frozen=True)
class Arg:
    """A call argument: positional, ``key = value``, or a pair ``a -> b``."""

    value: Expr
    key: str | None = None
    pair: Expr | None = None


@dataclass(frozen=True)
class Call:
    name: str
    args: tuple[Arg, ...]
    span: Span


@dataclass(frozen=True)
class BinOp:
    op: str
    left: Expr
    right: Expr
    span: Span


@dataclass(frozen=True)
class UnOp:
    op: str  # "-" or "+"
    arg: Expr
    span: Span


Expr = Union[Num, Ref, Vec, Call, BinOp, UnOp]

# --------------------------------------------------------------------------- guards


@dataclass(frozen=True)
class GCmp:
    left: Expr
    op: str
    right: Expr
    span: Span


@dataclass(frozen=True)
class GRange:
    expr: Expr
    range: Vec
    span: Span


@dataclass(frozen=True)
class GWord:
    """``trigger``, ``auto done``, ``grasped(role)``, ``released(role)``."""

    word: str
    role: str | None
    span: Span


@dataclass(frozen=True)
class GBool:
    op: str  # "and", "or", "not"
    args: tuple[GuardNode, ...]
    span: Span


GuardNode = Union[GCmp, GRange, GWord, GBool]

# --------------------------------------------------------------------------- statements


@dataclass(frozen=True)
class SoftSpec:
    soft: bool
    weight: Expr | None
    priority: Expr | None
    span: Span


@dataclass(frozen=True)
class MapStmt:
    source: Expr
    target: Ref
    scale: Expr | None
    span: Span


@dataclass(frozen=True)
class ConstrainStmt:
    lhs: Expr
    relation: str  # "<", "<=", ">", ">=", "=", "==", "in", "inside", "on", "outside"
    rhs: Expr  # an expression, a Vec for "in", a Call for manifolds
    relative_to: Ref | None
    softness: SoftSpec | None
    span: Span


@dataclass(frozen=True)
class UseStmt:
    name: str
    args: tuple[Arg, ...]
    span: Span


@dataclass(frozen=True)
class TransitionStmt:
    target: str
    outcome: str | None  # "success", "abort" declares an implicit terminal phase
    guard: GuardNode | None
    span: Span


@dataclass(frozen=True)
class AutoStmt:
    target: Ref
    by: Expr
    within: Expr
    span: Span


@dataclass(frozen=True)
class AutoDriveStmt:
    """``auto drive to FRAME within T``: the chair parks itself at ``FRAME`` (its origin on
    the frame's origin, its heading along the frame's x) within ``T``; the arm rides along."""

    target: Ref
    within: Expr
    span: Span


@dataclass(frozen=True)
class HandStmt:
    configuration: str
    grasp: str | None
    stiffness: Expr | None
    span: Span
    joint: str | None = None  # for ``hand joint NAME = value``
    value: Expr | None = None


@dataclass(frozen=True)
class SafetyStmt:
    force: Expr
    span: Span


@dataclass(frozen=True)
class StiffnessStmt:
    items: tuple[tuple[str, Expr], ...]
    span: Span


@dataclass(frozen=True)
class DampingStmt:
    ratio: Expr
    span: Span


@dataclass(frozen=True)
class ElbowStmt:
    joints: Vec
    stiffness: Expr | None
    span: Span


@dataclass(frozen=True)
class FollowStmt:
    lo: Expr
    hi: Expr
    hold_heading: bool
    span: Span


Stmt = Union[
    MapStmt,
    ConstrainStmt,
    UseStmt,
    TransitionStmt,
    AutoStmt,
    AutoDriveStmt,
    HandStmt,
    SafetyStmt,
    StiffnessStmt,
    DampingStmt,
    ElbowStmt,
    FollowStmt,
]

CONTROLLER_STMTS = (HandStmt, SafetyStmt, StiffnessStmt, DampingStmt, ElbowStmt, FollowStmt)

# --------------------------------------------------------------------------- top level


@dataclass(frozen=True)
class Param:
    name: str
    cls: str
    in_hand: bool
    span: Span


@dataclass(frozen=True)
class InterfaceDecl:
    names: tuple[str, ...]
    span: Span


@dataclass(frozen=True)
class RatesDecl:
    linear: Expr
    angular: Expr
    span: Span


@dataclass(frozen=True)
class FrameDef:
    name: str
    base: Ref
    facing: Ref | None
    offset: Vec | None
    rotated: Vec | None
    span: Span
    facing_from: Ref | None = None  # the direction is from this frame's origin, not the base's


@dataclass(frozen=True)
class PhaseDef:
    name: str
    flags: tuple[str, ...]  # "initial", "success", "abort"
    extends: str | None
    body: tuple[Stmt, ...]
    span: Span

    @property
    def initial(self) -> bool:
        return "initial" in self.flags

    @property
    def terminal(self) -> str | None:
        for f in ("success", "abort"):
            if f in self.flags:
                return f
        return None


@dataclass(frozen=True)
class SkillDef:
    name: str
    params: tuple[Param, ...]
    interface: InterfaceDecl | None
    rates: RatesDecl | None
    frames: tuple[FrameDef, ...]
    phases: tuple[PhaseDef, ...]
    defaults: tuple[Stmt, ...]  # controller statements at skill level
    span: Span


@dataclass(frozen=True)
class BlockParam:
    name: str
    type: str
    default: Expr | None
    span: Span


@dataclass(frozen=True)
class BlockDef:
    name: str
    params: tuple[BlockParam, ...]
    softness: SoftSpec | None
    body: tuple[Stmt, ...]
    span: Span


@dataclass(frozen=True)
class Import:
    path: str
    span: Span


@dataclass(frozen=True)
class Module:
    path: str
    imports: tuple[Import, ...]
    blocks: tuple[BlockDef, ...]
    skills: tuple[SkillDef, ...]
    kind: str = "sct"  # "sct" or "yaml"
