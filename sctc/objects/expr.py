"""Quantity expressions of class files: ``-radius - 5 mm``, ``height / 2``, ``90 deg``.

A frame's coordinates may be written in terms of its class's properties, so that a frame
follows the object's size (a cup's opening at ``[0, 0, height]``). An expression is numbers
with optional units, property names, ``+ - * /`` and parentheses; nothing is executed (a
small recursive-descent parser, no ``eval``). Units are checked: ``height + 90 deg`` is an
error. A bare number takes the unit the place expects (metres in ``xyz``, radians in
``rpy``), as plain YAML numbers always have.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import NamedTuple

from sctc.errors import SctcError
from sctc.ir import units as U

_TOKEN = re.compile(
    r"\s*(?:(?P<num>(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?)(?:\s*(?P<unit>(?:[A-Za-z]+)"
    r"(?:[*/][A-Za-z]+)*))?|(?P<name>[A-Za-z_][A-Za-z0-9_]*)|(?P<op>[-+*/()]))"
)


class ExprError(SctcError, ValueError):
    """An expression does not parse, names an unknown property or mixes units."""


class Quantity(NamedTuple):
    """A value [SI] and its dimension; ``dim`` None is a bare number (adapts to its use)."""

    value: float
    dim: U.Dim | None


def _tokens(text: str) -> list[tuple[str, str, str]]:
    out, pos = [], 0
    text = text.rstrip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m or m.end() == pos:
            raise ExprError(f"cannot read `{text[pos:].strip()}` in `{text}`")
        if m.group("num") is not None:
            out.append(("num", m.group("num"), m.group("unit") or ""))
        elif m.group("name") is not None:
            out.append(("name", m.group("name"), ""))
        else:
            out.append(("op", m.group("op"), ""))
        pos = m.end()
    return out


def _same(a: Quantity, b: Quantity, op: str, text: str) -> U.Dim | None:
    if a.dim is None:
        return b.dim
    if b.dim is None or a.dim == b.dim:
        return a.dim
    raise ExprError(f"`{text}` {op}s {U.describe(a.dim)} and {U.describe(b.dim)}")


def _mul(a: U.Dim | None, b: U.Dim | None, div: bool) -> U.Dim | None:
    if a is None and b is None:
        return None
    a, b = a or U.NONE, b or U.NONE
    return a / b if div else a * b


class _Parser:
    def __init__(self, text: str, props: Mapping[str, Quantity]) -> None:
        self.text, self.props = text, props
        self.toks = _tokens(text)
        self.i = 0

    def peek(self) -> str | None:
        return self.toks[self.i][1] if self.i < len(self.toks) else None

    def take(self) -> tuple[str, str, str]:
        if self.i >= len(self.toks):
            raise ExprError(f"`{self.text}` ends too early")
        self.i += 1
        return self.toks[self.i - 1]

    def expr(self) -> Quantity:
        a = self.term()
        while self.peek() in ("+", "-"):
            op = self.take()[1]
            b = self.term()
            dim = _same(a, b, "add" if op == "+" else "subtract", self.text)
            a = Quantity(a.value + b.value if op == "+" else a.value - b.value, dim)
        return a

    def term(self) -> Quantity:
        a = self.unary()
        while self.peek() in ("*", "/"):
            op = self.take()[1]
            b = self.unary()
            if op == "/" and b.value == 0.0:
                raise ExprError(f"`{self.text}` divides by zero")
            v = a.value * b.value if op == "*" else a.value / b.value
            a = Quantity(v, _mul(a.dim, b.dim, op == "/"))
        return a

    def unary(self) -> Quantity:
        if self.peek() in ("-", "+"):
            sign = -1.0 if self.take()[1] == "-" else 1.0
            q = self.unary()
            return Quantity(sign * q.value, q.dim)
        return self.atom()

    def atom(self) -> Quantity:
        kind, tok, unit = self.take()
        if kind == "num":
            if not unit:
                return Quantity(float(tok), None)
            try:
                scale, dim = U.parse_unit(unit)
            except U.UnitError as exc:
                raise ExprError(f"{exc} in `{self.text}`") from None
            return Quantity(float(tok) * scale, dim)
        if kind == "name":
            if tok not in self.props:
                known = ", ".join(sorted(self.props)) or "none"
                raise ExprError(f"`{tok}` is not a property of the class (its properties: {known})")
            return self.props[tok]
        if tok == "(":
            q = self.expr()
            if self.take()[1] != ")":
                raise ExprError(f"`{self.text}`: a `)` is missing")
            return q
        raise ExprError(f"`{self.text}`: unexpected `{tok}`")


def evaluate(text: str, props: Mapping[str, Quantity]) -> Quantity:
    """The value of expression ``text`` with ``props`` (name -> Quantity). Raises ExprError."""
    p = _Parser(text, props)
    q = p.expr()
    if p.i != len(p.toks):
        raise ExprError(f"`{text}`: unexpected `{p.peek()}`")
    return q


def coordinate(value: object, props: Mapping[str, Quantity], dim: U.Dim) -> float:
    """One coordinate of a frame: a YAML number (already in SI) or an expression string
    whose dimension is ``dim`` (or bare). Raises ExprError."""
    if isinstance(value, bool) or value is None:
        raise ExprError(f"expected a number or an expression, got {value!r}")
    if isinstance(value, (int, float)):
        return float(value)
    q = evaluate(str(value), props)
    if q.dim is not None and q.dim != dim:
        raise ExprError(f"`{value}` is {U.describe(q.dim)}; {U.describe(dim)} goes here")
    return q.value
