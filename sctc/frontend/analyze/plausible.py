"""Plausibility of written quantities: the unit slips that type-check but cannot be meant.

A value of the right dimension can still be absurd for a wheelchair-mounted arm: a rate of
``30 rad/s`` (meant ``deg/s``), a frame turned by ``70 rad``, a success distance of ``20 m``.
:func:`implausible` judges one written constant against the scale of the robot and its
scene; :func:`check_plausible` judges a lowered skill's guard thresholds, phase by phase.
Each finding is a warning that names the likely unit and the fix.
"""

from __future__ import annotations

import math
from collections.abc import Iterator

from sctc import ir
from sctc.diagnostics import Diagnostic, warning
from sctc.ir import units as U

TAU = 2.0 * math.pi
GRAVITY = 9.81  # [m/s^2]
ARM_REACH = 1.1  # [m] from the shoulder, the hand's tool frame included
NO_FOLLOW_SPAN = 2.0  # [m] two frames one phase can bring together without the chair moving
SCENE_SPAN = 10.0  # [m] the largest distance a guard of a phase that drives the chair can mean
FORCE_MARGIN = 3.0  # [N] a force guard needs this much above the held object's weight

# dimension -> (largest plausible magnitude [SI], what it is, the smaller unit one likely meant)
_LIMITS: dict[U.Dim, tuple[float, str]] = {
    U.ANGLE: (TAU, "more than a full turn"),
    U.ANGULAR_SPEED: (math.pi, "more than half a turn per second"),
    U.SPEED: (1.0, "faster than 1 m/s (the chair drives at most 0.6 m/s)"),
    U.LENGTH: (3.0, "longer than 3 m, beyond the arm's reach and the objects near it"),
}
_SMALLER = {"rad": "deg", "rad/s": "deg/s", "m": "cm", "m/s": "cm/s", "cm": "mm", "cm/s": "mm/s"}


def implausible(
    value: float, dim: U.Dim | None, unit: str | None, span: ir.Span | None, what: str
) -> Diagnostic | None:
    """A warning if ``value`` [SI], written in ``unit``, is beyond what ``what`` can mean."""
    if dim not in _LIMITS or not math.isfinite(value):
        return None
    limit, beyond = _LIMITS[dim]
    if abs(value) <= limit + 1e-12:
        return None
    unit = unit or U.SI_UNIT.get(dim, "")
    written = value
    if unit:
        try:
            written = value / U.parse_unit(unit)[0]
        except U.UnitError:
            return None
    code = "degrees-as-radians" if dim == U.ANGLE else "unit-slip"
    smaller = _SMALLER.get(unit.replace(" ", ""))
    hint = f"write `{written:g} {smaller}`" if smaller else "check the unit"
    meant = f"; is it in {smaller}?" if smaller else ""
    return warning(code, f"{what} of {written:g} {unit} is {beyond}{meant}", span, hint)


def _compares(g: ir.Guard) -> Iterator[ir.Compare]:
    if isinstance(g, ir.Compare):
        yield g
    elif isinstance(g, (ir.And, ir.Or)):
        for a in g.args:
            yield from _compares(a)
    elif isinstance(g, ir.Not):
        yield from _compares(g.arg)


def _is_position_distance(e: ir.Expr) -> bool:
    return isinstance(e, ir.Distance) and all(d in ir.POSITION_DOFS for d in e.dofs)


def held_mass(skill: ir.Skill, phase: ir.Phase, masses: dict[str, float]) -> tuple[str, float]:
    """The role the hand holds in ``phase`` and its mass [kg] (``("", 0)``: none known)."""
    role = phase.controller.hand.grasp
    if role is None:
        held = [p.name for p in skill.parameters if p.in_hand]
        role = held[0] if held else None
    if role is None or role not in masses:
        return "", 0.0
    return role, masses[role]


def check_plausible(skill: ir.Skill, masses: dict[str, float] | None = None) -> list[Diagnostic]:
    """Guard thresholds against the scene's scale and the held object's weight.

    ``masses`` maps roles to their class's ``mass`` [kg], where the class declares one.
    """
    masses = masses or {}
    out: list[Diagnostic] = []
    for p in skill.phases:
        follows = p.controller.whole_body.enabled  # the chair moves only by `follow`
        span_limit = SCENE_SPAN if follows else NO_FOLLOW_SPAN
        role, mass = held_mass(skill, p, masses)
        for t in p.transitions:
            for c in _compares(t.guard):
                if _is_position_distance(c.expr) and c.value > span_limit:
                    out.append(_far_distance(p, c, follows))
                elif (
                    isinstance(c.expr, ir.Force)
                    and c.expr.direction is None
                    and c.op in (">", ">=")
                    and mass > 0.0
                    and c.value < mass * GRAVITY + FORCE_MARGIN
                ):
                    w = mass * GRAVITY
                    out.append(
                        warning(
                            "force-below-weight",
                            f"`force() {c.op} {c.value:g} N` in `{p.name}` is met by the "
                            f"held `{role}`'s own weight ({w:.1f} N) as soon as it is lifted",
                            c.span,
                            f"use a threshold above {w + FORCE_MARGIN + 2.0:.0f} N, or a "
                            "force along a direction",
                        )
                    )
    return out


def _far_distance(p: ir.Phase, c: ir.Compare, follows: bool) -> Diagnostic:
    fires = c.op in ("<", "<=")
    if follows:
        why = f"farther than anything in the scene ({SCENE_SPAN:g} m)"
    else:
        why = (
            f"more than {NO_FOLLOW_SPAN:g} m, and the chair does not move in `{p.name}` "
            f"(the arm reaches about {ARM_REACH:g} m)"
        )
    effect = "it holds on entering the phase" if fires else "it can never hold"
    return warning(
        "unit-slip",
        f"a distance threshold of {c.value:g} m is {why}: {effect}",
        c.span,
        f"is it in cm? write `{c.value:g} cm`",
    )
