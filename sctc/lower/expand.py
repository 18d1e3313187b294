"""Expanding ``use`` of blocks (with argument substitution) and ``extends`` of phases."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from sctc.diagnostics import Diagnostic, did_you_mean, error, warning
from sctc.frontend.parse import ast as A

MAX_BLOCK_DEPTH = 16


@dataclass(frozen=True)
class Flat:
    """A statement after expansion, with the block softness it inherits and where it came from."""

    stmt: A.Stmt
    softness: A.SoftSpec | None
    blocks: tuple[str, ...]


def substitute(node, bindings: dict[str, A.Expr]):
    """Rewrite references whose head is a bound block parameter (generic over AST nodes)."""
    if isinstance(node, A.Ref):
        head = node.parts[0]
        if head in bindings:
            arg = bindings[head]
            if isinstance(arg, A.Ref):
                return A.Ref(arg.parts + node.parts[1:], node.span)
            if len(node.parts) == 1:
                return arg
        return node
    if isinstance(node, tuple):
        return tuple(substitute(x, bindings) for x in node)
    if dataclasses.is_dataclass(node) and not isinstance(node, type):
        changes = {}
        for f in dataclasses.fields(node):
            if f.name == "span":
                continue
            v = getattr(node, f.name)
            nv = substitute(v, bindings)
            if nv is not v:
                changes[f.name] = nv
        return dataclasses.replace(node, **changes) if changes else node
    return node


def bind_args(
    block: A.BlockDef, use: A.UseStmt, diags: list[Diagnostic]
) -> dict[str, A.Expr] | None:
    names = [p.name for p in block.params]
    bound: dict[str, A.Expr] = {}
    positional = [a for a in use.args if a.key is None and a.pair is None]
    if len(positional) > len(names):
        diags.append(
            error(
                "too-many-args",
                f"block `{block.name}` takes {len(names)} "
                f"argument{'s' if len(names) != 1 else ''}, got {len(positional)}",
                use.span,
            )
        )
        return None
    for p, a in zip(block.params, positional):
        bound[p.name] = a.value
    for a in use.args:
        if a.pair is not None:
            diags.append(error("bad-call", "`a -> b` is not a block argument", use.span))
            return None
        if a.key is not None:
            if a.key not in names:
                diags.append(
                    error(
                        "unknown-argument",
                        f"block `{block.name}` has no parameter `{a.key}`",
                        use.span,
                        did_you_mean(a.key, names),
                    )
                )
                return None
            if a.key in bound:
                diags.append(error("duplicate-argument", f"`{a.key}` is given twice", use.span))
                return None
            bound[a.key] = a.value
    from sctc.frontend.analyze.plausible import implausible
    from sctc.ir import units as U

    for p in block.params:
        if p.type != "frame" and p.type not in U.TYPE_DIMS:
            diags.append(
                error(
                    "unknown-type",
                    f"block parameter `{p.name}` has unknown type `{p.type}`",
                    p.span,
                    did_you_mean(p.type, list(U.TYPE_DIMS) + ["frame"])
                    or "types: frame, " + ", ".join(U.TYPE_DIMS),
                )
            )
            return None
        arg = bound.get(p.name)
        if arg is None:
            continue
        if p.type == "frame" and not isinstance(arg, A.Ref):
            diags.append(
                error(
                    "type-mismatch",
                    f"`{p.name}` of block `{block.name}` is a frame",
                    use.span,
                    "pass a frame such as `grasped.tip`",
                )
            )
            return None
        if p.type != "frame":
            num = arg.arg if isinstance(arg, A.UnOp) else arg
            if isinstance(num, A.Num) and num.unit is not None:
                try:
                    _, dim = U.parse_unit(num.unit)
                except U.UnitError:
                    continue
                if dim != U.TYPE_DIMS[p.type]:
                    diags.append(
                        error(
                            "unit-mismatch",
                            f"`{p.name}` of block `{block.name}` is "
                            f"{U.describe(U.TYPE_DIMS[p.type])}, but this is "
                            f"{U.describe(dim)}",
                            num.span,
                        )
                    )
                    return None
                scale = U.parse_unit(num.unit)[0]
                sign = -1.0 if isinstance(arg, A.UnOp) and arg.op == "-" else 1.0
                slip = implausible(sign * num.value * scale, dim, num.unit, num.span, f"`{p.name}`")
                if slip is not None:
                    diags.append(slip)
    for p in block.params:
        if p.name not in bound:
            if p.default is None:
                diags.append(
                    error(
                        "missing-argument",
                        f"block `{block.name}` needs `{p.name}`",
                        use.span,
                        f"write `use {block.name}({p.name} = ...)`",
                    )
                )
                return None
            bound[p.name] = p.default
    return bound


def expand(
    stmts: tuple[A.Stmt, ...],
    blocks: dict[str, A.BlockDef],
    diags: list[Diagnostic],
    used: set[str],
    softness: A.SoftSpec | None = None,
    stack: tuple[str, ...] = (),
) -> list[Flat]:
    out: list[Flat] = []
    for s in stmts:
        if not isinstance(s, A.UseStmt):
            out.append(Flat(s, softness, stack))
            continue
        if s.name not in blocks:
            diags.append(
                error(
                    "undefined-block",
                    f"block `{s.name}` is not defined",
                    s.span,
                    did_you_mean(s.name, blocks) or "import the library that defines it",
                )
            )
            continue
        if s.name in stack or len(stack) >= MAX_BLOCK_DEPTH:
            diags.append(
                error(
                    "recursive-block",
                    f"block `{s.name}` uses itself ({' -> '.join(stack + (s.name,))})",
                    s.span,
                )
            )
            continue
        used.add(s.name)
        block = blocks[s.name]
        bound = bind_args(block, s, diags)
        if bound is None:
            continue
        body = substitute(block.body, bound)
        out += expand(body, blocks, diags, used, block.softness or softness, stack + (s.name,))
    return out


def phase_statements(
    phase: A.PhaseDef,
    phases: dict[str, A.PhaseDef],
    blocks: dict[str, A.BlockDef],
    diags: list[Diagnostic],
    used: set[str],
    chain: tuple[str, ...] = (),
) -> list[Flat]:
    """The phase's statements: the parent's (without its transitions) first, then its own.

    A channel the phase maps itself replaces the parent's mapping of it (``extends`` never
    adds two displacements for one input); a channel mapped twice by the phase's own
    statements is a warning."""
    inherited: list[Flat] = []
    if phase.extends:
        parent = phases.get(phase.extends)
        if parent is None:
            diags.append(
                error(
                    "unknown-phase",
                    f"phase `{phase.name}` extends `{phase.extends}`, which is not a phase",
                    phase.span,
                    did_you_mean(phase.extends, phases),
                )
            )
        elif phase.extends in chain or phase.extends == phase.name:
            diags.append(
                error(
                    "recursive-extends",
                    f"phase `{phase.name}` extends itself through "
                    f"{' -> '.join(chain + (phase.name, phase.extends))}",
                    phase.span,
                )
            )
        else:
            inherited = [
                f
                for f in phase_statements(
                    parent, phases, blocks, diags, used, chain + (phase.name,)
                )
                if not isinstance(f.stmt, A.TransitionStmt)
            ]
    own = expand(phase.body, blocks, diags, used)
    mine = set().union(*(_map_channels(f) for f in own))
    inherited = [f for f in inherited if not (_map_channels(f) & mine)]
    if not chain:
        _warn_double_maps(phase, inherited, own, diags)
    return inherited + own


def _map_channels(f: Flat) -> set[str]:
    """The input channels a ``map`` statement reads (its plain names: ``x1``, ``x2``...)."""
    if not isinstance(f.stmt, A.MapStmt):
        return set()
    names: set[str] = set()

    def walk(node) -> None:
        if isinstance(node, A.Ref):
            if len(node.parts) == 1 and node.parts[0] not in ("inf", "time_in_phase"):
                names.add(node.parts[0])
        elif dataclasses.is_dataclass(node):
            for fld in dataclasses.fields(node):
                walk(getattr(node, fld.name))
        elif isinstance(node, tuple):
            for x in node:
                walk(x)

    walk(f.stmt.source)
    return names


def _warn_double_maps(
    phase: A.PhaseDef, inherited: list[Flat], own: list[Flat], diags: list[Diagnostic]
) -> None:
    first: dict[str, Flat] = {}
    for f in inherited + own:
        for ch in sorted(_map_channels(f)):
            prev = first.setdefault(ch, f)
            if prev is f or (prev in inherited and f in inherited):
                continue
            where = f"{prev.stmt.span.path}:{prev.stmt.span.line}" if prev.stmt.span else "?"
            diags.append(
                warning(
                    "channel-mapped-twice",
                    f"channel `{ch}` is mapped twice in phase `{phase.name}` (also at {where})",
                    f.stmt.span,
                    "both displacements add up every cycle: map each channel once",
                )
            )
