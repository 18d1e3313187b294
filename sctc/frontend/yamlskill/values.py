"""The values both YAML dialects share: numbers with their SI units, frame references,
expressions and guards in sctc's own syntax, and the diagnostic an import stops with."""

from __future__ import annotations

import dataclasses
import math
from typing import NoReturn

from sctc.diagnostics import Diagnostic, error
from sctc.errors import SctcError
from sctc.frontend.parse import ast as A
from sctc.ir import Span
from sctc.located_yaml import LV

DOF_UNITS = {"x": "m", "y": "m", "z": "m", "roll": "rad", "pitch": "rad", "yaw": "rad"}
BUILTIN = ("wheelchair", "world", "ee")


class ImportFailed(SctcError):
    def __init__(self, diag: Diagnostic):
        super().__init__(diag.message)
        self.diag = diag


def _fail(code: str, msg: str, span: Span, hint: str | None = None) -> NoReturn:
    raise ImportFailed(error(code, msg, span, hint))


def _num(v: LV, unit: str | None = None) -> A.Expr:
    x = v.value
    if isinstance(x, bool) or not isinstance(x, (int, float, str)):
        _fail("yaml-type", f"expected a number, got {_show(x)}", v.span)
    if isinstance(x, str):
        s = x.strip().lower()
        if s in ("inf", "+inf", ".inf", "+.inf"):
            return A.Ref(("inf",), v.span)
        if s in ("-inf", "-.inf"):
            return A.UnOp("-", A.Ref(("inf",), v.span), v.span)
        return _sct_expr(v)
    if isinstance(x, float) and math.isinf(x):
        r = A.Ref(("inf",), v.span)
        return A.UnOp("-", r, v.span) if x < 0 else r
    if isinstance(x, float) and math.isnan(x):
        _fail("yaml-value", "NaN is not a number a skill can use", v.span)
    val = float(x)
    if val < 0:
        return A.UnOp("-", A.Num(-val, unit, v.span, _fmt(-val)), v.span)
    return A.Num(val, unit, v.span, _fmt(val))


def _fmt(v: float) -> str:
    return f"{v:.15g}"


def _show(x: object) -> str:
    s = repr(x)
    return s if len(s) < 40 else s[:37] + "..."


def _sct_expr(v: LV) -> A.Expr:
    """A string in .sct expression syntax, e.g. ``"20 cm"`` or ``"distance(a, b, xy)"``."""
    from sctc.frontend.parse import parse_text

    text = f"skill _s()\n  phase _p initial\n    constrain {v.value} = 0\n"
    m, d = parse_text(text, v.span.path)
    if d or m is None or not m.skills:
        _fail("yaml-expression", f"`{v.value}` is not a number or an expression", v.span)
    stmt = m.skills[0].phases[0].body[0]
    if not isinstance(stmt, A.ConstrainStmt):
        _fail("yaml-expression", f"`{v.value}` is not a number or an expression", v.span)
    return _respan(stmt.lhs, v.span)


def _sct_stmt(v: LV, prefix: str = "") -> A.Stmt:
    from sctc.frontend.parse import parse_text

    if not isinstance(v.value, str) or "\n" in v.value:
        _fail("yaml-type", "expected one statement as a string", v.span)
    text = f"skill _s()\n  phase _p initial\n    {prefix}{v.value}\n"
    m, d = parse_text(text, v.span.path)
    if d or m is None or not m.skills or not m.skills[0].phases[0].body:
        msg = d[0].message if d else "not a statement"
        _fail("yaml-expression", f"`{v.value}`: {msg}", v.span, d[0].hint if d else None)
    return _respan(m.skills[0].phases[0].body[0], v.span)


def _sct_guard(v: LV) -> A.GuardNode:
    st = _sct_stmt(LV(f"when {v.value}", v.span), prefix="-> _x ")
    assert isinstance(st, A.TransitionStmt) and st.guard is not None
    return st.guard


def _respan(node, span: Span):
    if isinstance(node, tuple):
        return tuple(_respan(x, span) for x in node)
    if isinstance(node, Span):
        return span
    if dataclasses.is_dataclass(node) and not isinstance(node, type):
        return dataclasses.replace(
            node, **{f.name: _respan(getattr(node, f.name), span) for f in dataclasses.fields(node)}
        )
    return node


def _frame_ref(v: LV, what: str = "a frame") -> A.Ref:
    """``[object, frame]`` or ``[object, frame, AXIS]`` -> a Ref."""
    if isinstance(v.value, str):
        return A.Ref(tuple(v.value.split(".")), v.span)
    if (
        not v.is_list
        or not 1 <= len(v.value) <= 3
        or not all(isinstance(x.value, str) for x in v.value)
    ):
        _fail(
            "yaml-frame",
            f"{what} is written [object, frame]",
            v.span,
            "for example `frame: [wheelchair, origin]`",
        )
    parts = [x.value for x in v.value]
    if len(parts) == 3:
        parts[2] = parts[2].lower()
    return A.Ref(tuple(parts), v.span)


def _channel(name: str) -> str:
    return name.replace("_", "") if name.startswith("x_") else name


def _six(v: LV | None, what: str) -> list[LV]:
    if v is None or not v.is_list or len(v.value) != 6:
        _fail(
            "yaml-vector",
            f"{what} needs six entries [x, y, z, alpha, beta, gamma]",
            v.span if v is not None else Span("", 0, 0),
        )
    return v.value
