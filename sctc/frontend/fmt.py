"""The canonical formatter: AST -> ``.sct`` text that parses back to the same AST.

Comments are not part of the AST, so ``sctc fmt`` keeps a file's leading comment block and
refuses (with a diagnostic) to rewrite files with comments elsewhere unless ``--force``.
"""

from __future__ import annotations

from sctc.frontend.parse import ast as A

INDENT = "  "
_PREC = {"+": 1, "-": 1, "*": 2, "/": 2}


def num(n: A.Num) -> str:
    text = n.text or f"{n.value:.15g}"
    return f"{text} {n.unit}" if n.unit else text


def expr(e: A.Expr, prec: int = 0) -> str:
    if isinstance(e, A.Num):
        return num(e)
    if isinstance(e, A.Ref):
        return e.dotted
    if isinstance(e, A.Vec):
        inner = "[" + ", ".join(expr(x) for x in e.items) + "]"
        return f"{inner} {e.unit}" if e.unit else inner
    if isinstance(e, A.Call):
        return f"{e.name}(" + ", ".join(arg(a) for a in e.args) + ")"
    if isinstance(e, A.UnOp):
        s = e.op + expr(e.arg, 3)
        return f"({s})" if prec > 3 else s
    if isinstance(e, A.BinOp):
        p = _PREC[e.op]
        s = f"{expr(e.left, p)} {e.op} {expr(e.right, p + 1)}"
        return f"({s})" if p < prec else s
    raise TypeError(f"not an expression: {e!r}")


def arg(a: A.Arg) -> str:
    if a.pair is not None:
        return f"{expr(a.value)} -> {expr(a.pair)}"
    if a.key is not None:
        return f"{a.key} = {expr(a.value)}"
    return expr(a.value)


def guard(g: A.GuardNode, prec: int = 0) -> str:
    if isinstance(g, A.GCmp):
        return f"{expr(g.left)} {g.op} {expr(g.right)}"
    if isinstance(g, A.GRange):
        return f"{expr(g.expr)} in {expr(g.range)}"
    if isinstance(g, A.GWord):
        return f"{g.word}({g.role})" if g.role is not None else g.word
    if g.op == "not":
        s = "not " + guard(g.args[0], 3)
        return s
    p = 1 if g.op == "or" else 2
    s = f" {g.op} ".join(guard(a, p + 1) for a in g.args)
    return f"({s})" if p < prec else s


def softness(s: A.SoftSpec | None) -> str:
    if s is None:
        return ""
    out = ""
    if s.soft:
        out += " soft"
        if s.weight is not None:
            out += f" weight {expr(s.weight)}"
    if s.priority is not None:
        out += f" priority {expr(s.priority)}"
    return out


def stmt(s: A.Stmt) -> str:
    if isinstance(s, A.MapStmt):
        out = f"map {expr(s.source)} -> {s.target.dotted}"
        return out + (f" scale {expr(s.scale)}" if s.scale is not None else "")
    if isinstance(s, A.ConstrainStmt):
        if s.relation in ("in", "inside", "on", "outside"):
            rel = f"{s.relation} {expr(s.rhs)}"
        else:
            rel = f"{s.relation} {expr(s.rhs)}"
        out = f"constrain {expr(s.lhs)} {rel}"
        if s.relative_to is not None:
            out += f" relative to {s.relative_to.dotted}"
        return out + softness(s.softness)
    if isinstance(s, A.UseStmt):
        return f"use {s.name}(" + ", ".join(arg(a) for a in s.args) + ")"
    if isinstance(s, A.TransitionStmt):
        out = f"-> {s.target}"
        if s.outcome:
            out += f" {s.outcome}"
        if s.guard is not None:
            out += f" when {guard(s.guard)}"
        return out
    if isinstance(s, A.AutoStmt):
        return f"auto move {s.target.dotted} by {expr(s.by)} within {expr(s.within)}"
    if isinstance(s, A.AutoDriveStmt):
        return f"auto drive to {s.target.dotted} within {expr(s.within)}"
    if isinstance(s, A.HandStmt):
        if s.joint is not None:
            out = f"hand joint {s.joint} = {expr(s.value)}"  # type: ignore[arg-type]
        else:
            out = f"hand {s.configuration}"
            if s.grasp:
                out += f" grasp {s.grasp}"
        if s.stiffness is not None:
            out += f" stiffness {expr(s.stiffness)}"
        return out
    if isinstance(s, A.SafetyStmt):
        return f"safety force > {expr(s.force)}"
    if isinstance(s, A.StiffnessStmt):
        return "stiffness " + ", ".join(f"{k} {expr(v)}" for k, v in s.items)
    if isinstance(s, A.DampingStmt):
        return f"damping {expr(s.ratio)}"
    if isinstance(s, A.ElbowStmt):
        out = f"elbow {expr(s.joints)}"
        return out + (f" stiffness {expr(s.stiffness)}" if s.stiffness is not None else "")
    if isinstance(s, A.FollowStmt):
        out = f"follow outside box({expr(s.lo)}, {expr(s.hi)})"
        return out + (" hold heading" if s.hold_heading else "")
    raise TypeError(f"not a statement: {s!r}")


def _comments(text: str) -> dict[int, tuple[str, bool]]:
    """Line -> (comment, stands alone on its line)."""
    out: dict[int, tuple[str, bool]] = {}
    for i, line in enumerate(text.splitlines(), 1):
        quoted = False
        for j, ch in enumerate(line):
            if ch == '"':
                quoted = not quoted
            elif ch == "#" and not quoted:
                out[i] = (line[j:].rstrip(), not line[:j].strip())
                break
    return out


class _Writer:
    def __init__(self, text: str | None):
        self.lines: list[str] = []
        self.comments = _comments(text) if text else {}
        self.src = text.splitlines() if text else []
        self.done: set[int] = set()

    def blank(self) -> None:
        if self.lines and self.lines[-1] != "":
            self.lines.append("")

    def emit(self, depth: int, text: str, span=None) -> None:
        line = getattr(span, "line", 0) or 0
        if line and self.comments:
            for n in sorted(self.comments):
                c, alone = self.comments[n]
                if n < line and alone and n not in self.done:
                    self.lines.append(INDENT * depth + c)
                    self.done.add(n)
                    if n < len(self.src) and not self.src[n].strip() and n + 1 < line:
                        self.blank()
            last = max(line, (getattr(span, "end_line", 0) or 0) - 1)
            trailing = [
                self.comments[n][0]
                for n in range(line, last + 1)
                if n in self.comments and not self.comments[n][1] and n not in self.done
            ]
            self.done.update(
                n for n in range(line, last + 1) if n in self.comments and not self.comments[n][1]
            )
            if trailing:
                text = text + "  " + " ".join(trailing)
        self.lines.append(INDENT * depth + text)

    def finish(self) -> str:
        for n in sorted(self.comments):
            if n not in self.done:
                self.lines.append(self.comments[n][0])
        while self.lines and self.lines[-1] == "":
            self.lines.pop()
        return "\n".join(self.lines) + "\n"


def format_module(m: A.Module, text: str | None = None) -> str:
    """Print ``m`` canonically; with the source ``text``, its comments are kept in place."""
    w = _Writer(text)
    for imp in m.imports:
        w.emit(0, f'import "{imp.path}"', imp.span)
    items = sorted(m.blocks + m.skills, key=lambda x: (x.span.line, x.span.column))
    for item in items:
        if isinstance(item, A.BlockDef):
            _block(w, item)
        else:
            _skill(w, item)
    return w.finish()


def _head(span):
    """A definition's span covers its whole body; its header is the first line."""
    return type(span)(span.path, span.line, span.column, span.line + 1, 0)


def _block(w: _Writer, b: A.BlockDef) -> None:
    w.blank()
    params = ", ".join(
        f"{p.name}: {p.type}" + (f" = {expr(p.default)}" if p.default is not None else "")
        for p in b.params
    )
    w.emit(0, f"block {b.name}({params}){softness(b.softness)}", _head(b.span))
    for s in b.body:
        w.emit(1, stmt(s), s.span)


def _skill(w: _Writer, sk: A.SkillDef) -> None:
    if True:
        w.blank()
        params = ", ".join(
            f"{p.name}: {p.cls}" + (" in hand" if p.in_hand else "") for p in sk.params
        )
        w.emit(0, f"skill {sk.name}({params})", _head(sk.span))
        if sk.interface is not None:
            w.emit(1, "interface: " + ", ".join(sk.interface.names), sk.interface.span)
        if sk.rates is not None:
            w.emit(1, f"rates: {expr(sk.rates.linear)}, {expr(sk.rates.angular)}", sk.rates.span)
        for s in sk.defaults:
            w.emit(1, stmt(s), s.span)
        for f in sk.frames:
            line = f"frame {f.name} = {f.base.dotted}"
            if f.facing is not None:
                line += f" facing {f.facing.dotted}"
                if f.facing_from is not None:
                    line += f" from {f.facing_from.dotted}"
            if f.offset is not None:
                line += f" offset {expr(f.offset)}"
            if f.rotated is not None:
                line += f" rotated {expr(f.rotated)}"
            w.emit(1, line, f.span)
        for p in sk.phases:
            w.blank()
            head = f"phase {p.name}"
            for flag in p.flags:
                head += f" {flag}"
            if p.extends:
                head += f" extends {p.extends}"
            w.emit(1, head, _head(p.span))
            for s in p.body:
                w.emit(2, stmt(s), s.span)


def strip_spans(node):
    """The AST without source positions, for comparing two parses."""
    import dataclasses

    if isinstance(node, tuple):
        return tuple(strip_spans(x) for x in node)
    if dataclasses.is_dataclass(node) and not isinstance(node, type):
        vals = {}
        for f in dataclasses.fields(node):
            if f.name in ("span", "path"):
                continue
            v = getattr(node, f.name)
            if f.name == "text":
                continue
            vals[f.name] = strip_spans(v)
        return (type(node).__name__, tuple(sorted(vals.items())))
    return node
