"""Constraints (bounds and manifolds with their softness), input mappings (Algorithm 1)
and automatic motions."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Union

from sctc.ir.exprs import Binary, Const, Expr, Input
from sctc.ir.frames import FrameExpr, Span

# --------------------------------------------------------------------------- constraints


@dataclass(frozen=True)
class Softness:
    """Hard rows are QP constraints; soft rows get a slack penalised by ``weight``.

    ``priority``: higher is more important; when hard rows conflict, the lowest priority
    gives way first.
    """

    hard: bool = True
    weight: float = 1.0
    priority: int = 0


@dataclass(frozen=True)
class Bound:
    """``lo <= expr <= hi``; a fixed value has ``lo == hi``; ``-inf``/``inf`` for one side."""

    name: str
    expr: Expr
    lo: float
    hi: float
    softness: Softness = Softness()
    span: Span | None = None


@dataclass(frozen=True)
class Manifold:
    """The point ``subject`` (its origin) kept on or inside a geometric set.

    kinds and their ``params``:
    * ``cone``: apex frame ``ref``; axis ``axis`` of ``ref``; ``half_angle`` [rad];
      point inside the cone.
    * ``cylinder``: axis ``axis`` of ``ref`` through its origin; ``radius`` [m]
      (``radius_tolerance`` [m] band), ``min_height``/``max_height`` [m] along the axis.
    * ``plane``: normal ``axis`` of ``ref``; ``offset`` [m]; ``side`` "above"|"below"|"on".
    * ``sphere``: centre ``ref``; ``radius`` [m]; ``side`` "inside"|"outside"|"on".
    * ``box``: in ``ref``, ``lo`` and ``hi`` corners (x, y, z) [m].
    """

    name: str
    kind: str
    subject: FrameExpr
    ref: FrameExpr
    params: tuple[tuple[str, float | str | tuple[float, ...]], ...]
    softness: Softness = Softness()
    span: Span | None = None

    def param(self, key: str, default: Any = None) -> Any:
        """The parameter ``key`` (a number, a word or a vector, by kind), else ``default``."""
        for k, v in self.params:
            if k == key:
                return v
        return default


Constraint = Union[Bound, Manifold]


# --------------------------------------------------------------------------- input maps


@dataclass(frozen=True)
class NormalizedScalar:
    """The paper's ``normalized_scalar``: projects the scaled input vector on a direction.

    ``s = dot(v, a) `` where ``v = (scaling * channels)`` is a 3-vector in ``input_frame``
    (the wheelchair by default) and ``a`` is axis ``axis`` of ``target_frame``, expressed in
    ``input_frame``, projected on its xy plane and normalised.
    """

    channels: tuple[str | None, ...]  # three entries, None where no channel
    scaling: tuple[float, float, float]
    target_frame: FrameExpr
    axis: str
    input_frame: FrameExpr


MapTerm = Union[Input, NormalizedScalar, Binary, Const]


@dataclass(frozen=True)
class Mapping:
    """One entry of Algorithm 1: displace ``ref`` along its own DoFs.

    ``components[i]`` drives ``DOFS[i]`` (None leaves it still); ``scaling[i]`` multiplies.
    """

    ref: FrameExpr
    components: tuple[MapTerm | None, ...]
    scaling: tuple[float, ...] = (1.0,) * 6
    span: Span | None = None
    component_spans: tuple[Span | None, ...] = ()  # where each DoF's `map` is written

    def span_of(self, index: int) -> Span | None:
        if index < len(self.component_spans) and self.component_spans[index] is not None:
            return self.component_spans[index]
        return self.span


@dataclass(frozen=True)
class AutoMotion:
    """An autonomous displacement of ``ref`` along ``dof`` by ``amount`` over ``duration``.

    While it runs it replaces the phase's input mappings; the runtime time-parameterises
    it (a time-optimal trapezoid) and drives a progress value s in [0, 1].
    """

    ref: FrameExpr
    dof: str
    amount: float
    duration: float
    span: Span | None = None


@dataclass(frozen=True)
class AutoDrive:
    """The chair parks itself at ``goal``: its origin on the frame's origin, its heading along
    the frame's x, within ``timeout`` [s] (``auto done`` once it stands there). The arm rides
    along; the user's input is ignored while it drives."""

    goal: FrameExpr
    timeout: float
    span: Span | None = None
