"""Structural lint checks over a lowered skill (the first checks; deep analysis comes later).

Each check returns diagnostics with a code, a location and, where it helps, a fix hint.
"""

from __future__ import annotations

from collections.abc import Iterable

from sctc import ir
from sctc.diagnostics import Diagnostic, error, warning
from sctc.frontend.parse import ast as A


def reachable(skill: ir.Skill) -> set[str]:
    seen: set[str] = set()
    try:
        todo = [skill.initial.name]
    except StopIteration:
        return seen
    while todo:
        n = todo.pop()
        if n in seen:
            continue
        seen.add(n)
        todo += [t.target for t in skill.phase(n).transitions]
    return seen


def check_reachability(skill: ir.Skill) -> list[Diagnostic]:
    out = []
    seen = reachable(skill)
    for p in skill.phases:
        if p.name not in seen:
            out.append(
                warning(
                    "unreachable-phase",
                    f"phase `{p.name}` can never be entered",
                    p.span,
                    "add a transition to it, or remove it",
                )
            )
    return out


def check_exits(skill: ir.Skill) -> list[Diagnostic]:
    out = []
    for p in skill.phases:
        if p.terminal is None and not p.transitions:
            out.append(
                error(
                    "no-exit",
                    f"phase `{p.name}` has no way out and does not end the skill",
                    p.span,
                    f"add a transition, or mark it `phase {p.name} success` (or `abort`)",
                )
            )
    if not any(p.terminal == "success" for p in skill.phases):
        out.append(
            warning(
                "no-success",
                f"skill `{skill.name}` has no phase that ends in success",
                skill.phases[0].span if skill.phases else None,
                "mark the last phase `success`",
            )
        )
    return out


def _ends(skill: ir.Skill) -> set[str]:
    """Phases from which some phase that ends the skill can be reached."""
    into: dict[str, list[str]] = {p.name: [] for p in skill.phases}
    for p in skill.phases:
        for t in p.transitions:
            into.setdefault(t.target, []).append(p.name)
    todo = [p.name for p in skill.phases if p.terminal is not None]
    seen: set[str] = set()
    while todo:
        n = todo.pop()
        if n not in seen:
            seen.add(n)
            todo += into.get(n, [])
    return seen


def check_trap_cycles(skill: ir.Skill) -> list[Diagnostic]:
    """Phases the skill can enter but never leave for an end: each closed group is named,
    with its transitions, at the first of them."""
    ends, entered = _ends(skill), reachable(skill)
    trapped = [p for p in skill.phases if p.name in entered and p.name not in ends]
    names = {p.name for p in trapped}
    out: list[Diagnostic] = []
    done: set[str] = set()
    for p in trapped:
        if p.name in done or not p.transitions:
            continue  # a phase without transitions is `no-exit`
        group = _closed_group(skill, p.name, names)
        if group is None:
            continue  # it leads into another trapped group, which is reported itself
        done |= group
        members = [q for q in skill.phases if q.name in group]
        moves = [(q, t) for q in members for t in q.transitions]
        listed = ", ".join(
            f"`{q.name} -> {t.target}`" + (f" (line {t.span.line})" if t.span else "")
            for q, t in moves
        )
        first = min(
            (t.span for _, t in moves if t.span is not None),
            key=lambda s: (s.line, s.column),
            default=None,
        )
        order = " and ".join(f"`{q.name}`" for q in members)
        out.append(
            error(
                "no-way-to-end",
                f"once entered, {order} lead only to each other and never to a phase that "
                f"ends the skill: {listed}",
                first if first is not None else members[0].span,
                "add a transition from one of them to a phase marked `success` or `abort`",
            )
        )
    return out


def _closed_group(skill: ir.Skill, start: str, trapped: set[str]) -> set[str] | None:
    """The phases mutually reachable with ``start``, if no transition leaves them."""
    fwd = _reach_within(skill, start, trapped)
    group = {n for n in fwd if start in _reach_within(skill, n, trapped)}
    for n in group:
        if any(t.target not in group for t in skill.phase(n).transitions):
            return None
    return group


def _reach_within(skill: ir.Skill, start: str, allowed: set[str]) -> set[str]:
    seen, todo = set(), [start]
    while todo:
        n = todo.pop()
        if n in seen or n not in allowed:
            continue
        seen.add(n)
        todo += [t.target for t in skill.phase(n).transitions]
    return seen


def _fixed_key(c: ir.Bound):
    if isinstance(c.expr, ir.Dof) and c.lo == c.hi:
        return (c.expr.subject, c.expr.dof, c.expr.ref)
    return None


def check_fixed_values(skill: ir.Skill) -> list[Diagnostic]:
    out = []
    for p in skill.phases:
        seen: dict[object, ir.Bound] = {}
        for c in p.constraints:
            if not isinstance(c, ir.Bound):
                continue
            key = _fixed_key(c)
            if key is None:
                continue
            assert isinstance(c.expr, ir.Dof)  # a fixed key is a DoF's
            if key in seen:
                first = seen[key]
                if abs(first.lo - c.lo) > 1e-12:
                    out.append(
                        error(
                            "conflicting-fixed",
                            f"phase `{p.name}` fixes "
                            f"{c.expr.dof} twice, to {first.lo:g} and {c.lo:g}",
                            c.span,
                            "keep one of the two",
                        )
                    )
                else:
                    out.append(
                        warning(
                            "duplicate-constraint",
                            f"phase `{p.name}` fixes {c.expr.dof} to {c.lo:g} twice",
                            c.span,
                        )
                    )
            else:
                seen[key] = c
    return out


def check_unused_blocks(module: A.Module, used: set[str]) -> list[Diagnostic]:
    """Blocks defined in the skill's own file and used by no phase."""
    if not module.skills:
        return []
    return [
        warning(
            "unused-block",
            f"block `{b.name}` is never used",
            b.span,
            "remove it, or move it to a library file",
        )
        for b in module.blocks
        if b.name not in used
    ]


def check_channels(skill: ir.Skill) -> list[Diagnostic]:
    """Interface channels no phase maps (a warning: the user's input does nothing)."""
    used: set[str] = set()

    def walk(x: object) -> None:
        if isinstance(x, ir.Input):
            used.add(x.channel)
        elif isinstance(x, ir.NormalizedScalar):
            used.update(c for c in x.channels if c)
        elif isinstance(x, ir.Binary):
            walk(x.left)
            walk(x.right)

    for p in skill.phases:
        for m in p.mappings:
            for c in m.components:
                walk(c)
    out = []
    for ch in skill.interface.channels:
        if ch not in used and any(p.mappings for p in skill.phases):
            out.append(
                warning(
                    "unused-channel",
                    f"input channel `{ch}` is mapped in no phase",
                    skill.interface.span or (skill.phases[0].span if skill.phases else None),
                    "map it, or drop it from `interface:`",
                )
            )
    return out


def _auto_dones(g: ir.Guard) -> list[ir.AutoDone]:
    if isinstance(g, ir.AutoDone):
        return [g]
    if isinstance(g, (ir.And, ir.Or)):
        return [a for x in g.args for a in _auto_dones(x)]
    if isinstance(g, ir.Not):
        return _auto_dones(g.arg)
    return []


def check_auto_done(skill: ir.Skill) -> list[Diagnostic]:
    """``auto done`` in a phase with no ``auto move`` is true from the phase's first cycle."""
    out = []
    for p in skill.phases:
        if p.auto or p.drive is not None:
            continue
        for t in p.transitions:
            for a in _auto_dones(t.guard):
                out.append(
                    warning(
                        "auto-done-without-auto",
                        f"`auto done` in phase `{p.name}`, which has no `auto move`: it is "
                        f"true at once, so `-> {t.target}` fires as soon as the phase begins",
                        a.span or t.span or p.span,
                        "add an `auto move` to the phase, or use another condition",
                    )
                )
    return out


def lint(skill: ir.Skill, module: A.Module, used_blocks: set[str]) -> list[Diagnostic]:
    checks: Iterable[list[Diagnostic]] = (
        check_reachability(skill),
        check_exits(skill),
        check_trap_cycles(skill),
        check_fixed_values(skill),
        check_unused_blocks(module, used_blocks),
        check_channels(skill),
        check_auto_done(skill),
    )
    return [d for c in checks for d in c]


_DOF_WORDS = {"position", "orientation", "all", "rpy", "roll", "pitch", "yaw"}
_KNOWN_HEADS = {"ee", "wheelchair", "world", "time_in_phase", "inf", "trigger", "x", "y", "z"}


def check_block_names(module: A.Module) -> list[Diagnostic]:
    """In a library file, every name a block uses is one of its parameters or built in."""
    import dataclasses

    from sctc.diagnostics import did_you_mean

    out: list[Diagnostic] = []
    blocks = {b.name for b in module.blocks}
    for b in module.blocks:
        params = {p.name for p in b.params}

        def walk(node, b=b, params=params) -> None:
            if isinstance(node, A.Ref):
                head = node.parts[0]
                channel = head.startswith("x") and head[1:].isdigit()
                dofs = len(node.parts) == 1 and (set(head) <= set("xyz") or head in _DOF_WORDS)
                if head not in params and head not in _KNOWN_HEADS and not channel and not dofs:
                    out.append(
                        error(
                            "undefined-name",
                            f"block `{b.name}` uses `{head}`, which is not one of its parameters",
                            node.span,
                            did_you_mean(head, params)
                            or f"add a parameter: `block {b.name}(..., {head}: frame)`",
                        )
                    )
                return
            if isinstance(node, A.UseStmt) and node.name not in blocks:
                out.append(
                    warning(
                        "undefined-block",
                        f"block `{node.name}` is not defined in "
                        "this file; make sure the skill imports it",
                        node.span,
                    )
                )
            if isinstance(node, tuple):
                for x in node:
                    walk(x)
            elif dataclasses.is_dataclass(node) and not isinstance(node, type):
                for f in dataclasses.fields(node):
                    if f.name == "key" or f.name == "span":
                        continue
                    walk(getattr(node, f.name))

        for s in b.body:
            walk(s)
    return out
