"""Lark parse tree -> skill AST (``sctc.frontend.parse.ast``), keeping source spans."""

from __future__ import annotations

from typing import Any

from lark import Token, Transformer, v_args

import sctc.frontend.parse.ast as A
from sctc.errors import SctcError
from sctc.ir import Span


class BuildError(SctcError):
    """A construct the grammar accepts but the AST cannot hold (reported as a diagnostic)."""

    def __init__(self, code: str, message: str, span: Span, hint: str | None = None):
        super().__init__(message)
        self.code, self.message, self.span, self.hint = code, message, span, hint


def _tok_span(path: str, t: Token) -> Span:
    return Span(path, t.line or 0, t.column or 0, t.end_line or 0, t.end_column or 0)


def _code(line: str) -> str:
    """The line without its comment and trailing blanks."""
    quoted = False
    for i, ch in enumerate(line):
        if ch == '"':
            quoted = not quoted
        elif ch == "#" and not quoted:
            return line[:i].rstrip()
    return line.rstrip()


def _bin(op: str):
    """The transformer method of the binary operator ``op``."""

    def f(self, meta, ch):
        return A.BinOp(op, ch[0], ch[1], self._span(meta))

    return f


@v_args(meta=True)
class AstBuilder(Transformer):
    def __init__(self, path: str, text: str = ""):
        super().__init__(visit_tokens=False)
        self.path = path
        self.lines = text.splitlines()

    def _span(self, meta) -> Span:
        if getattr(meta, "empty", True):
            return Span(self.path, 0, 0)
        end_line, end_col = meta.end_line, meta.end_column
        n = len(self.lines)
        if end_line > meta.line and 0 < meta.line <= n:
            # a statement's last token is its newline: end it where its text ends instead
            nxt = self.lines[end_line - 1] if end_line <= n else ""
            if end_col <= len(nxt) - len(nxt.lstrip()) + 1:
                last = min(end_line - 1, n)
                while last > meta.line and not _code(self.lines[last - 1]):
                    last -= 1
                end_line, end_col = last, len(_code(self.lines[last - 1])) + 1
        return Span(self.path, meta.line, meta.column, end_line, end_col)

    # ------------------------------------------------------------- expressions
    def quantity(self, meta, ch):
        num, unit = ch
        return A.Num(
            float(num), str(unit) if unit is not None else None, self._span(meta), str(num)
        )

    def dotted(self, meta, ch):
        return A.Ref(tuple(str(c) for c in ch), self._span(meta))

    def vector(self, meta, ch):
        *items, unit = ch
        return A.Vec(tuple(items), str(unit) if unit is not None else None, self._span(meta))

    def call(self, meta, ch):
        name, *args = ch
        args = tuple(a for a in args if a is not None)
        return A.Call(str(name), args, self._span(meta))

    def arg_pos(self, meta, ch):
        return A.Arg(ch[0])

    def arg_kw(self, meta, ch):
        return A.Arg(ch[1], key=str(ch[0]))

    def arg_pair(self, meta, ch):
        return A.Arg(ch[0], pair=ch[1])

    add = _bin("+")
    sub = _bin("-")
    mul = _bin("*")
    div = _bin("/")

    def neg(self, meta, ch):
        return A.UnOp("-", ch[0], self._span(meta))

    def pos(self, meta, ch):
        return A.UnOp("+", ch[0], self._span(meta))

    # ------------------------------------------------------------- guards
    def g_or(self, meta, ch):
        return ch[0] if len(ch) == 1 else A.GBool("or", tuple(ch), self._span(meta))

    def g_and(self, meta, ch):
        return ch[0] if len(ch) == 1 else A.GBool("and", tuple(ch), self._span(meta))

    def g_neg(self, meta, ch):
        return A.GBool("not", (ch[0],), self._span(meta))

    def g_cmp(self, meta, ch):
        return A.GCmp(ch[0], str(ch[1]), ch[2], self._span(meta))

    def g_range(self, meta, ch):
        return A.GRange(ch[0], ch[1], self._span(meta))

    def g_trigger(self, meta, ch):
        return A.GWord("trigger", None, self._span(meta))

    def g_auto_done(self, meta, ch):
        return A.GWord("auto done", None, self._span(meta))

    def g_grasped(self, meta, ch):
        return A.GWord("grasped", str(ch[0]), self._span(meta))

    def g_released(self, meta, ch):
        return A.GWord("released", str(ch[0]), self._span(meta))

    # ------------------------------------------------------------- statements
    def softness(self, meta, ch):
        _soft, weight, priority = ch
        return A.SoftSpec(True, weight, priority, self._span(meta))

    def priority_only(self, meta, ch):
        return A.SoftSpec(False, None, ch[0], self._span(meta))

    def map_stmt(self, meta, ch):
        return A.MapStmt(ch[0], ch[1], ch[2], self._span(meta))

    def relative(self, meta, ch):
        return ch[0]

    def rel_cmp(self, meta, ch):
        return (str(ch[0]), ch[1])

    def rel_range(self, meta, ch):
        return ("in", ch[0])

    def rel_inside(self, meta, ch):
        return ("inside", ch[0])

    def rel_on(self, meta, ch):
        return ("on", ch[0])

    def rel_outside(self, meta, ch):
        return ("outside", ch[0])

    def constrain_stmt(self, meta, ch):
        lhs, (rel, rhs), relative, *soft = ch
        softness = soft[0] if soft else None
        return A.ConstrainStmt(lhs, rel, rhs, relative, softness, self._span(meta))

    def use_stmt(self, meta, ch):
        name, *args = ch
        return A.UseStmt(str(name), tuple(a for a in args if a is not None), self._span(meta))

    def transition(self, meta, ch):
        target, outcome, guard = ch
        return A.TransitionStmt(
            str(target), str(outcome) if outcome is not None else None, guard, self._span(meta)
        )

    def auto_stmt(self, meta, ch):
        return A.AutoStmt(ch[0], ch[1], ch[2], self._span(meta))

    def auto_drive(self, meta, ch):
        return A.AutoDriveStmt(ch[0], ch[1], self._span(meta))

    def hand_stmt(self, meta, ch):
        config, grasp, stiffness = ch
        return A.HandStmt(
            str(config), str(grasp) if grasp is not None else None, stiffness, self._span(meta)
        )

    def hand_joint(self, meta, ch):
        joint, value, stiffness = ch
        return A.HandStmt("custom", None, stiffness, self._span(meta), str(joint), value)

    def safety_stmt(self, meta, ch):
        return A.SafetyStmt(ch[0], self._span(meta))

    def stiff_item(self, meta, ch):
        return (str(ch[0]), ch[1])

    def stiffness_stmt(self, meta, ch):
        return A.StiffnessStmt(tuple(ch), self._span(meta))

    def damping_stmt(self, meta, ch):
        return A.DampingStmt(ch[0], self._span(meta))

    def elbow_stmt(self, meta, ch):
        return A.ElbowStmt(ch[0], ch[1], self._span(meta))

    def follow_stmt(self, meta, ch):
        lo, hi, hold = ch
        return A.FollowStmt(lo, hi, hold is not None, self._span(meta))

    # ------------------------------------------------------------- top level
    def import_stmt(self, meta, ch):
        return A.Import(str(ch[0])[1:-1], self._span(meta))

    def param(self, meta, ch):
        name, cls, in_hand = ch
        return A.Param(str(name), str(cls), in_hand is not None, self._span(meta))

    def interface_stmt(self, meta, ch):
        return A.InterfaceDecl(tuple(str(c) for c in ch), self._span(meta))

    def rates_stmt(self, meta, ch):
        return A.RatesDecl(ch[0], ch[1], self._span(meta))

    def facing(self, meta, ch):
        return ("facing", (ch[0], ch[1]))

    def offset(self, meta, ch):
        return ("offset", ch[0])

    def rotated(self, meta, ch):
        return ("rotated", ch[0])

    def frame_def(self, meta, ch):
        name, base, *mods = ch
        seen: dict[str, Any] = {}  # each modifier's value, as its rule built it
        for key, value in mods:
            if key in seen:
                raise BuildError(
                    "duplicate-modifier", f"frame `{name}` has `{key}` twice", self._span(meta)
                )
            seen[key] = value
        facing, facing_from = seen.get("facing") or (None, None)
        return A.FrameDef(
            str(name),
            base,
            facing,
            seen.get("offset"),
            seen.get("rotated"),
            self._span(meta),
            facing_from,
        )

    def phase_flag(self, meta, ch):
        return str(ch[0])

    def phase_def(self, meta, ch):
        name = str(ch[0])
        flags: list[str] = []
        extends = None
        body: list = []
        for c in ch[1:]:
            if c is None:
                continue
            if isinstance(c, str) and not isinstance(c, Token):
                flags.append(c)
            elif isinstance(c, Token):
                extends = str(c)
            else:
                body.append(c)
        return A.PhaseDef(name, tuple(flags), extends, tuple(body), self._span(meta))

    def skill_def(self, meta, ch):
        name, *rest = ch
        params = []
        interface = rates = None
        frames, phases, defaults = [], [], []
        for c in rest:
            if c is None:
                continue
            if isinstance(c, A.Param):
                params.append(c)
            elif isinstance(c, A.InterfaceDecl):
                if interface is not None:
                    raise BuildError(
                        "duplicate-interface", "the skill declares its interface twice", c.span
                    )
                interface = c
            elif isinstance(c, A.RatesDecl):
                rates = c
            elif isinstance(c, A.FrameDef):
                frames.append(c)
            elif isinstance(c, A.PhaseDef):
                phases.append(c)
            else:
                defaults.append(c)
        return A.SkillDef(
            str(name),
            tuple(params),
            interface,
            rates,
            tuple(frames),
            tuple(phases),
            tuple(defaults),
            self._span(meta),
        )

    def bparam(self, meta, ch):
        return A.BlockParam(str(ch[0]), str(ch[1]), ch[2], self._span(meta))

    def block_def(self, meta, ch):
        name, *rest = ch
        params, body, soft = [], [], None
        for c in rest:
            if c is None:
                continue
            if isinstance(c, A.BlockParam):
                params.append(c)
            elif isinstance(c, A.SoftSpec):
                soft = c
            else:
                body.append(c)
        return A.BlockDef(str(name), tuple(params), soft, tuple(body), self._span(meta))

    def start(self, meta, ch):
        imports = tuple(c for c in ch if isinstance(c, A.Import))
        blocks = tuple(c for c in ch if isinstance(c, A.BlockDef))
        skills = tuple(c for c in ch if isinstance(c, A.SkillDef))
        return A.Module(self.path, imports, blocks, skills)
