"""Deep lint: chatter, livelock, impossible transitions, empty phases, dead axes, slips.

These checks reason over the guards and constraints as sets of values (interval
arithmetic over identical expressions, see ``guards``). Checks that need the geometry
(reachability under the constraints, for the robot over a scene) live in ``geometric``.
"""

from __future__ import annotations

import math

from sctc import describe, ir
from sctc.diagnostics import Diagnostic, error, warning
from sctc.frontend.analyze.guards import (
    Atom,
    Interval,
    bound_atoms,
    dnf,
    entry_atoms,
    localize,
    natural_range,
    phase_bounds,
    term_sat,
)

MAX_CYCLE = 6


def _terms(t: ir.Transition, phase: str) -> list[tuple[Atom, ...]]:
    return [localize(term, phase) for term in dnf(t.guard)]


def _entry(p: ir.Phase) -> list[Atom]:
    return list(localize(tuple(entry_atoms(p)), p.name))


def _chain_sat(
    chain: list[tuple[ir.Phase, ir.Transition]], skill: ir.Skill, first_entered: bool = False
) -> bool:
    """Can these transitions fire one after the other within one cycle?

    The first phase may have been active for any time (unless ``first_entered``); every
    later one has just been entered.
    """
    combos: list[list[Atom]] = [[]]
    for i, (p, t) in enumerate(chain):
        extra = _entry(p) if (i > 0 or first_entered) else []
        combos = [c + extra + list(term) for c in combos for term in _terms(t, p.name)]
        combos = [c for c in combos if term_sat(c)][:256]
        if not combos:
            return False
    return True


def _cycles(skill: ir.Skill) -> list[list[tuple[ir.Phase, ir.Transition]]]:
    """Simple cycles of transitions, up to MAX_CYCLE long, each once."""
    out = []
    seen: set[tuple[str, ...]] = set()
    phases = {p.name: p for p in skill.phases}

    def walk(start: str, path: list[tuple[ir.Phase, ir.Transition]], visited: set[str]) -> None:
        cur = phases[path[-1][1].target] if path else phases[start]
        if path and cur.name == start:
            key = tuple(sorted(p.name + ">" + t.target for p, t in path))
            if key not in seen:
                seen.add(key)
                out.append(list(path))
            return
        if len(path) >= MAX_CYCLE:
            return
        for t in cur.transitions:
            if t.target in phases and (t.target == start or t.target not in visited):
                walk(start, path + [(cur, t)], visited | {t.target})

    for p in skill.phases:
        walk(p.name, [], {p.name})
    return out


def _shared_gap(g: list[tuple[Atom, ...]], h: list[tuple[Atom, ...]]) -> float | None:
    """Smallest gap between the intervals two guards put on a common expression."""
    best = None
    for t in g:
        for u in h:
            for a in t:
                for b in u:
                    if a.expr is None or b.expr is None or a.expr != b.expr:
                        continue
                    ia, ib = a.interval, b.interval
                    if ia is None or ib is None:
                        continue
                    gap = max(ib.lo - ia.hi, ia.lo - ib.hi)
                    if best is None or gap < best:
                        best = gap
    return best


def check_chatter_and_livelock(skill: ir.Skill) -> list[Diagnostic]:
    out: list[Diagnostic] = []
    for cyc in _cycles(skill):
        names = [p.name for p, _ in cyc] + [cyc[0][0].name]
        where = cyc[0][1].span
        if len(cyc) != 2 and _chain_sat(cyc, skill, first_entered=True):
            if len(cyc) == 1:
                p, t = cyc[0]
                out.append(
                    error(
                        "livelock",
                        f"phase `{p.name}` re-enters itself when "
                        f"{describe.guard(t.guard)}, and can again in the same cycle",
                        t.span,
                        "a transition to the phase itself is never needed; remove it",
                    )
                )
            else:
                out.append(
                    error(
                        "livelock",
                        "these transitions can all fire in one cycle, again and "
                        "again: " + " -> ".join(names),
                        where,
                        "break the cycle: make one condition exclusive of the others",
                    )
                )
            continue
        if len(cyc) == 2 and _chain_sat(cyc, skill):
            (a, t1), (b, t2) = cyc
            out.append(
                error(
                    "chatter",
                    f"`{a.name}` -> `{b.name}` ({describe.guard(t1.guard)}) and its way "
                    f"back ({describe.guard(t2.guard)}) can hold at once: the skill enters "
                    f"`{b.name}` and leaves it in the same cycle"
                    + (", again and again (a livelock)" if _chain_sat(cyc, skill, True) else ""),
                    t1.span,
                    "make the two conditions exclusive, with a dead band between them",
                )
            )
            continue
        if len(cyc) == 2:
            (a, t1), (b, t2) = cyc
            gap = _shared_gap(_terms(t1, a.name), _terms(t2, b.name))
            if gap is not None and abs(gap) <= 1e-12:
                out.append(
                    warning(
                        "chatter",
                        f"`{a.name}` -> `{b.name}` and back meet at one value with no "
                        "dead band: noise on the input makes the skill chatter between them",
                        t1.span,
                        "leave a dead band between the two thresholds, as in "
                        "`-> tilt when d < 20 cm` and `-> carry when d > 25 cm`",
                    )
                )
    return out


def check_impossible(skill: ir.Skill) -> list[Diagnostic]:
    """Guards that never hold: by the values an expression can take, or by the phase's own
    hard constraints (a distance the constraints forbid)."""
    out: list[Diagnostic] = []
    for p in skill.phases:
        pb = phase_bounds(p)
        bounds = bound_atoms(pb) if not any(iv.empty for iv in pb.values()) else []
        for t in p.transitions:
            terms = _terms(t, p.name)
            if not any(term_sat(list(term)) for term in terms):
                out.append(
                    error(
                        "impossible-transition",
                        f"the condition of `{p.name}` -> "
                        f"`{t.target}` can never hold: {describe.guard(t.guard)}",
                        t.span,
                        "check the sign and the unit of the threshold",
                    )
                )
            elif not any(term_sat(list(term) + bounds) for term in terms):
                out.append(
                    error(
                        "impossible-transition",
                        f"phase `{p.name}`'s own constraints "
                        f"forbid the condition of `{p.name}` -> `{t.target}`: "
                        f"{describe.guard(t.guard)}",
                        t.span,
                        "relax the constraint, or change the threshold",
                    )
                )
    return out


def check_empty_phases(skill: ir.Skill) -> list[Diagnostic]:
    """Hard constraints of one phase that contradict one another (on the same expression)."""
    out: list[Diagnostic] = []
    for p in skill.phases:
        seen: dict = {}
        for c in p.constraints:
            if not (isinstance(c, ir.Bound) and c.softness.hard):
                continue
            iv = Interval(c.lo, c.hi)
            nat = natural_range(c.expr)
            prev = seen.get(c.expr, (nat, None))[0]
            both = prev.intersect(iv)
            if both.empty:
                first = seen.get(c.expr, (None, None))[1]
                why = (
                    f"it contradicts `{first.name}`"
                    if first is not None
                    else f"{describe.expr(c.expr)} cannot take such values"
                )
                out.append(
                    error(
                        "empty-phase",
                        f"phase `{p.name}` can never satisfy `{c.name}`: {why}",
                        c.span,
                        "make one of them soft, or fix the bounds",
                    )
                )
            seen[c.expr] = (both, c)
    return out


_VERTICAL = ("world", "wheelchair")  # frames whose z axis is the world's z


def _same_axis(a: ir.FrameExpr, b: ir.FrameExpr, dof: str) -> bool:
    """Do `a` and `b` share the axis of translation `dof` whatever the world does?"""
    if a == b:
        return True
    return (
        dof == "z"
        and isinstance(a, ir.WorldFrame)
        and isinstance(b, ir.WorldFrame)
        and a.role in _VERTICAL
        and b.role in _VERTICAL
        and a.offset.rpy[:2] == (0, 0)
        and b.offset.rpy[:2] == (0, 0)
    )


def _fixed(p: ir.Phase) -> list[tuple[ir.FrameExpr, str]]:
    """(frame, DoF) pairs that hard fixed-value constraints pin, for EE-attached subjects."""
    from sctc.lower.scope import WORLD, moves_with_ee

    out = []
    for c in p.constraints:
        if (
            isinstance(c, ir.Bound)
            and c.softness.hard
            and isinstance(c.expr, ir.Dof)
            and abs(c.hi - c.lo) < 1e-12
            and moves_with_ee(c.expr.subject)
            and not isinstance(c.expr.subject, ir.FacingFrame)
        ):
            out.append((c.expr.ref or WORLD, c.expr.dof))
    return out


def check_dead_axes(skill: ir.Skill) -> list[Diagnostic]:
    """Channels that move nothing: scaled by zero, or driving a translation a constraint fixes."""
    return [d for p in skill.phases for d in phase_dead_axes(p)]


def phase_dead_axes(p: ir.Phase) -> list[Diagnostic]:
    """``check_dead_axes`` for one phase."""
    out: list[Diagnostic] = []
    fixed = _fixed(p)
    for m in p.mappings:
        for i, (dof, term, k) in enumerate(zip(ir.DOFS, m.components, m.scaling)):
            if term is None:
                continue
            if k == 0:
                out.append(
                    warning(
                        "dead-axis",
                        f"in `{p.name}`, {describe.map_term(term)} "
                        f"is scaled by 0 and moves nothing",
                        m.span_of(i),
                    )
                )
            elif dof in ir.POSITION_DOFS and any(
                d == dof and _same_axis(m.ref, f, dof) for f, d in fixed
            ):
                out.append(
                    warning(
                        "dead-axis",
                        f"in `{p.name}`, {describe.map_term(term)} drives "
                        f"{describe.frame_name(m.ref)}.{dof}, which a constraint fixes: the "
                        "input does nothing",
                        m.span_of(i),
                        "map the channel to a DoF the constraints leave free",
                    )
                )
    return out


def check_slips(skill: ir.Skill) -> list[Diagnostic]:
    """Unit and sign slips in constraints: bounds outside what the expression can take."""
    out: list[Diagnostic] = []
    for p in skill.phases:
        for c in p.constraints:
            if not isinstance(c, ir.Bound):
                continue
            nat = natural_range(c.expr)
            if nat == Interval(-math.inf, math.inf, True, True):
                continue
            d = describe.expr_dim(c.expr)
            if c.hi < nat.lo - 1e-12 or c.lo > nat.hi + 1e-12:
                continue  # reported as an empty phase
            if (math.isfinite(c.lo) and c.lo < nat.lo - 1e-9 and math.isinf(c.hi)) or (
                math.isfinite(c.hi) and c.hi > nat.hi + 1e-9 and math.isinf(c.lo)
            ):
                out.append(
                    warning(
                        "sign-slip",
                        f"`{c.name}` always holds: {describe.expr(c.expr)} lies in "
                        f"[{describe.num(nat.lo, d)}, {describe.num(nat.hi, d)}]",
                        c.span,
                        "check the sign and the unit of the bound",
                    )
                )
        for m in p.mappings:
            for i, k in enumerate(m.scaling):
                if abs(k) > 20:
                    out.append(
                        warning(
                            "unit-slip",
                            f"a mapping scale of {k:g} in `{p.name}` "
                            "makes one full deflection move 20 times the rate",
                            m.span_of(i),
                            "scales are plain factors, usually ≤ 3",
                        )
                    )
    return out


def deep_lint(skill: ir.Skill) -> list[Diagnostic]:
    out: list[Diagnostic] = []
    for check in (
        check_chatter_and_livelock,
        check_impossible,
        check_empty_phases,
        check_dead_axes,
        check_slips,
    ):
        out += check(skill)
    return out
