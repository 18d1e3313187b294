"""``ir.Skill`` -> :class:`CompiledSkill`: CasADi functions per phase plus the metadata the
runtime needs (everything an artifact stores; no reference to the grammar or the IR)."""

from __future__ import annotations

import dataclasses
import hashlib
from dataclasses import dataclass, field
from typing import Any

import casadi as ca

from sctc import ir
from sctc.codegen.goals import phase_exits, phase_shapes
from sctc.codegen.layout import ParamLayout
from sctc.codegen.lower import BUILTIN_ROLES, LoweringError
from sctc.codegen.phase import PhaseFunctions, PoseWeights, RowInfo, compile_phase
from sctc.codegen.profiles import Profile, trapezoid_profile


@dataclass(frozen=True)
class CompiledPhase:
    name: str
    functions: dict[str, ca.Function]
    rows: tuple[RowInfo, ...]
    constraints: tuple[str, ...]
    n_soft: int
    hessian: tuple[float, ...]
    transitions: tuple[str, ...]  # targets, in guard order
    autos: tuple[Profile, ...]
    initial: bool
    terminal: str | None
    controller: dict = field(default_factory=dict)
    # the exits as a user reads them (sctc.codegen.goals): JSON, per transition
    exits: tuple[dict, ...] = ()
    # ``auto drive``: the time limit [s] of the chair's parking (its goal: "drive_goal")
    drive_timeout: float | None = None
    # the geometric constraints as drawable shapes (sctc.codegen.goals.phase_shapes): JSON
    shapes: tuple[dict, ...] = ()


@dataclass(frozen=True)
class CompiledSkill:
    """A skill ready to run: see :func:`sctc.runtime.bind`."""

    name: str
    source_hash: str
    channels: tuple[str, ...]
    linear_rate: float
    angular_rate: float
    layout: ParamLayout
    phases: tuple[CompiledPhase, ...]
    weights: PoseWeights
    parameters: tuple[tuple[str, str], ...]  # (role, class)

    def phase_index(self, name: str) -> int:
        for i, p in enumerate(self.phases):
            if p.name == name:
                return i
        raise KeyError(f"no phase {name!r}; phases are {[p.name for p in self.phases]}")

    @property
    def initial(self) -> int:
        return next(i for i, p in enumerate(self.phases) if p.initial)

    def content_hash(self) -> str:
        """Hash of the serialized functions and metadata (keys the C build cache)."""
        h = hashlib.sha256(self.source_hash.encode())
        for p in self.phases:
            for k in sorted(p.functions):
                h.update(p.functions[k].serialize().encode())
        return h.hexdigest()[:16]


def check_skill(skill: ir.Skill) -> None:
    """Structural checks the runtime relies on; raises LoweringError saying what to fix."""
    names = [p.name for p in skill.phases]
    if len(set(names)) != len(names):
        raise LoweringError(f"duplicate phase names in {names}")
    inits = [p.name for p in skill.phases if p.initial]
    if len(inits) != 1:
        raise LoweringError(f"exactly one phase must be initial, found {inits or 'none'}")
    for p in skill.phases:
        for t in p.transitions:
            if t.target not in names:
                raise LoweringError(
                    f"transition to unknown phase {t.target!r}; phases are {names}",
                    f"phase {p.name!r}",
                    t.span,
                )
    for r in skill.roles:
        if r in BUILTIN_ROLES:
            raise LoweringError(f"parameter name {r!r} is reserved; rename it")


def compile_skill(
    skill: ir.Skill, weights: PoseWeights | None = None, *, profiles: bool = True
) -> CompiledSkill:
    """Lower every phase of ``skill`` to CasADi functions.

    Args:
        skill: the lowered skill (``check_file(...).skill``).
        weights: the projection metric (default :class:`PoseWeights()`).
        profiles: sample each auto motion's progress profile (its time-optimal trapezoid);
            False leaves them empty (``Profile(duration, ())``), for analyses that bind the
            skill but never step it (the geometric lint).

    Returns:
        The ``CompiledSkill``: per phase its functions (mapping, rows, guards), rows and
        transitions, and the parameter layout shared by all phases.

    Raises:
        LoweringError: a phase cannot be lowered; the message names the phase, the
            constraint and its source span.
    """
    weights = weights or PoseWeights()
    check_skill(skill)
    layout = ParamLayout(
        channels=tuple(skill.interface.channels),
        roles=tuple(skill.roles),
        n_auto=max((len(p.auto) for p in skill.phases), default=0),
    )
    phases = []
    exits = phase_exits(skill)
    for p, ex in zip(skill.phases, exits):
        pf: PhaseFunctions = compile_phase(p, layout, skill.interface, weights)
        phases.append(
            CompiledPhase(
                name=p.name,
                functions=pf.functions,
                rows=pf.rows,
                constraints=tuple(c.name for c in p.constraints),
                n_soft=pf.n_soft,
                hessian=pf.hessian,
                transitions=tuple(t.target for t in p.transitions),
                autos=tuple(
                    trapezoid_profile(a.duration) if profiles else Profile(a.duration, ())
                    for a in p.auto
                ),
                initial=p.initial,
                terminal=p.terminal,
                controller=_jsonable(dataclasses.asdict(p.controller)),
                exits=ex,
                drive_timeout=p.drive.timeout if p.drive is not None else None,
                shapes=phase_shapes(p),
            )
        )
    return CompiledSkill(
        name=skill.name,
        source_hash=skill.source_hash,
        channels=layout.channels,
        linear_rate=skill.interface.linear_rate,
        angular_rate=skill.interface.angular_rate,
        layout=layout,
        phases=tuple(phases),
        weights=weights,
        parameters=tuple((p.name, p.cls) for p in skill.parameters),
    )


def _jsonable(x: Any) -> Any:
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, float) and x in (float("inf"), float("-inf")):
        return "inf" if x > 0 else "-inf"
    return x
