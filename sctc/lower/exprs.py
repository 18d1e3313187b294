"""Lowering expressions: units to SI, dimensions checked, constants folded."""

from __future__ import annotations

import math
from typing import cast

from sctc import ir
from sctc.diagnostics import Diagnostic, error, warning
from sctc.frontend.parse import ast as A
from sctc.ir import units as U
from sctc.lower.scope import AXES, DOF_ALIASES, ResolveError, Scope

Dim = U.Dim
Typed = tuple[ir.Expr, "Dim | None"]  # None: a bare number, compatible with any dimension

SPECIAL_NAMES = {"time_in_phase", "inf"}
FUNCTIONS = (
    "distance",
    "angle",
    "dot",
    "ramp",
    "poly",
    "clamp",
    "abs",
    "sqrt",
    "sin",
    "cos",
    "force",
)
DISTANCE_DOFS = {
    "position": ir.POSITION_DOFS,
    "orientation": ir.ORIENTATION_DOFS,
    "all": ir.DOFS,
    "rpy": ir.ORIENTATION_DOFS,
}


def dof_dim(dof: str) -> Dim:
    return U.LENGTH if dof in ir.POSITION_DOFS else U.ANGLE


def quantity(num: A.Num) -> tuple[float, Dim | None]:
    if num.unit is None:
        return num.value, None
    scale, dim = U.parse_unit(num.unit)
    return num.value * scale, dim


def parse_dofs(name: str, span) -> tuple[str, ...]:
    if name in DISTANCE_DOFS:
        return DISTANCE_DOFS[name]
    if name and all(c in AXES for c in name) and len(set(name)) == len(name):
        return tuple(sorted(name, key=AXES.index))
    if name in DOF_ALIASES:
        return (DOF_ALIASES[name],)
    raise ResolveError(
        error(
            "bad-dofs",
            f"`{name}` does not name DoFs",
            span,
            "use xy, xyz, z, position, orientation or all",
        )
    )


class ExprLowerer:
    def __init__(self, scope: Scope, diags: list[Diagnostic], kind: str = "sct"):
        self.scope = scope
        self.diags = diags
        self.kind = kind

    # ---------------------------------------------------------------- helpers
    def const(self, e: ir.Expr) -> float | None:
        return e.value if isinstance(e, ir.Const) else None

    def constant(self, expr: A.Expr, want: Dim | None, what: str) -> float:
        """Lower ``expr`` to a number [SI]; it must be constant and of dimension ``want``."""
        e, d = self.lower(expr)
        v = self.const(e)
        if v is None:
            raise ResolveError(error("not-constant", f"{what} must be a constant", span_of(expr)))
        self.check_dim(d, want, expr, what)
        return v

    def check_dim(self, got: Dim | None, want: Dim | None, expr: A.Expr, what: str) -> None:
        if got is None or want is None or got == want:
            if got is None and want not in (None, U.NONE) and self.kind == "sct":
                v = _bare_value(expr)
                if v is not None and v != 0 and not math.isinf(v):
                    self.diags.append(
                        warning(
                            "missing-unit",
                            f"{what} is a bare number; assuming {U.SI_UNIT.get(want, 'SI')}",
                            span_of(expr),
                            f"write the unit, e.g. `{_fmt(v)} {U.SI_UNIT.get(want, '')}`",
                        )
                    )
            return
        raise ResolveError(
            error(
                "unit-mismatch",
                f"{what} should be {U.describe(want)}, but this is {U.describe(got)}",
                span_of(expr),
                f"use a unit of {U.describe(want)}: "
                f"{', '.join(_units_for(want)) or U.SI_UNIT.get(want, '')}",
            )
        )

    # ---------------------------------------------------------------- lowering
    def lower(self, expr: A.Expr, ref: ir.FrameExpr | None = None) -> Typed:
        if isinstance(expr, A.Num):
            try:
                v, d = quantity(expr)
            except U.UnitError as exc:
                raise ResolveError(error("unknown-unit", str(exc), expr.span)) from None
            return ir.Const(v), d
        if isinstance(expr, A.UnOp):
            e, d = self.lower(expr.arg, ref)
            if expr.op == "+":
                return e, d
            c = self.const(e)
            return (ir.Const(-c) if c is not None else ir.Unary("neg", e)), d
        if isinstance(expr, A.BinOp):
            return self._binop(expr, ref)
        if isinstance(expr, A.Ref):
            return self._ref(expr, ref)
        if isinstance(expr, A.Call):
            return self._call(expr, ref)
        if isinstance(expr, A.Vec):
            raise ResolveError(
                error(
                    "unexpected-list",
                    "a list is not allowed here",
                    expr.span,
                    "lists are for ranges (`in [lo, hi]`) and boxes",
                )
            )
        raise ResolveError(error("unsupported", "unsupported expression", span_of(expr)))

    def _binop(self, expr: A.BinOp, ref) -> Typed:
        a, da = self.lower(expr.left, ref)
        b, db = self.lower(expr.right, ref)
        ca, cb = self.const(a), self.const(b)
        if expr.op in "+-":
            if da is not None and db is not None and da != db:
                raise ResolveError(
                    error(
                        "unit-mismatch",
                        f"cannot {'add' if expr.op == '+' else 'subtract'} "
                        f"{U.describe(db)} and {U.describe(da)}",
                        expr.span,
                    )
                )
            d = da if da is not None else db
        elif expr.op == "*":
            d = (da or U.NONE) * (db or U.NONE) if (da or db) else None
        else:
            d = (da or U.NONE) / (db or U.NONE) if (da or db) else None
            if cb == 0:
                raise ResolveError(error("division-by-zero", "division by zero", expr.span))
        if ca is not None and cb is not None:
            v = {"+": ca + cb, "-": ca - cb, "*": ca * cb, "/": ca / cb if cb else 0.0}[expr.op]
            return ir.Const(v), d
        return ir.Binary(expr.op, a, b), d

    def _ref(self, expr: A.Ref, ref) -> Typed:
        head = expr.parts[0]
        if len(expr.parts) == 1:
            if head == "inf":
                return ir.Const(math.inf), None
            if head == "time_in_phase":
                return ir.TimeInPhase(), U.TIME
            if head in self.scope.channels:
                return ir.Input(head), U.NONE
            if head == "trigger" and self.scope.trigger:
                return ir.Input("trigger"), U.NONE
            if head.startswith("x") and head[1:].isdigit():
                raise ResolveError(
                    error(
                        "unknown-channel",
                        f"the interface has no input channel `{head}`",
                        expr.span,
                        f"the interface declares: {', '.join(self.scope.channels) or 'nothing'}",
                    )
                )
        if len(expr.parts) == 2:
            prop = self.scope.property(head, expr.parts[1])
            if prop is not None:  # a number of the object's class, in SI units
                return ir.Const(prop.value), prop.dim
        frame, dof = self.scope.frame_dof(expr)
        return ir.Dof(frame, dof, ref), dof_dim(dof)

    def _call(self, c: A.Call, ref) -> Typed:
        pos = [a for a in c.args if a.key is None and a.pair is None]
        kw = {a.key: a.value for a in c.args if a.key is not None}
        pairs = [(a.value, a.pair) for a in c.args if a.pair is not None]
        n = c.name
        if n == "distance":
            if len(pos) < 2 or not all(isinstance(p.value, A.Ref) for p in pos[:2]):
                raise ResolveError(
                    error("bad-call", "distance(a, b[, dofs]) takes two frames", c.span)
                )
            a = self.scope.frame_only(cast(A.Ref, pos[0].value))
            b = self.scope.frame_only(cast(A.Ref, pos[1].value))
            dofs = ir.POSITION_DOFS
            if len(pos) > 2:
                names = pos[2].value
                if not (isinstance(names, A.Ref) and len(names.parts) == 1):
                    raise ResolveError(
                        error(
                            "bad-dofs",
                            "the third argument names DoFs",
                            c.span,
                            "for example `xy` or `position`",
                        )
                    )
                dofs = parse_dofs(names.parts[0], names.span)
            weights = (1.0,) * len(dofs)
            if "weights" in kw:
                w = kw["weights"]
                if not isinstance(w, A.Vec) or len(w.items) != len(dofs):
                    raise ResolveError(
                        error("bad-call", f"weights needs {len(dofs)} numbers", span_of(w))
                    )
                weights = tuple(self.constant(x, None, "a weight") for x in w.items)
            frame = self.scope.frame_arg(kw["in"], "`in =`", c.span) if "in" in kw else None
            dim = (
                U.LENGTH
                if all(d in ir.POSITION_DOFS for d in dofs)
                else U.ANGLE
                if all(d in ir.ORIENTATION_DOFS for d in dofs)
                else U.NONE
            )
            return ir.Distance(a, b, dofs, weights, frame), dim
        if n in ("angle", "dot"):
            if len(pos) != 2 or not all(isinstance(p.value, A.Ref) for p in pos):
                raise ResolveError(
                    error(
                        "bad-call",
                        f"{n}(a.axis, b.axis) takes two frame axes",
                        c.span,
                        "for example `angle(grasped.tip.z, world.z)`",
                    )
                )
            fa, xa = self.scope.frame_axis(cast(A.Ref, pos[0].value))
            fb, xb = self.scope.frame_axis(cast(A.Ref, pos[1].value))
            if n == "angle":
                return ir.AxisAngle(fa, xa, fb, xb), U.ANGLE
            return ir.Dot(fa, xa, fb, xb), U.NONE
        if n == "ramp":
            if len(pos) != 1 or len(pairs) != 2:
                raise ResolveError(
                    error(
                        "bad-call",
                        "ramp(x, x0 -> y0, x1 -> y1)",
                        c.span,
                        "for example `ramp(d, 20 cm -> 0 rad, 3 cm -> 0.3 rad)`",
                    )
                )
            arg, darg = self.lower(pos[0].value, ref)
            (x0e, y0e), (x1e, y1e) = pairs
            x0 = self.constant(x0e, darg, "a ramp breakpoint")
            x1 = self.constant(x1e, darg, "a ramp breakpoint")
            y0v, dy = self.lower(y0e)
            y1v, dy1 = self.lower(y1e)
            y0, y1 = self.const(y0v), self.const(y1v)
            if y0 is None or y1 is None:
                raise ResolveError(error("not-constant", "ramp values must be constants", c.span))
            if dy and dy1 and dy != dy1:
                raise ResolveError(
                    error("unit-mismatch", "the ramp's two values differ in unit", c.span)
                )
            if x0 == x1:
                raise ResolveError(error("empty-range", "the ramp's breakpoints are equal", c.span))
            return ir.Ramp(arg, x0, y0, x1, y1), dy or dy1
        if n == "poly":
            if len(pos) < 2:
                raise ResolveError(error("bad-call", "poly(x, c0, c1, ...)", c.span))
            arg, _ = self.lower(pos[0].value, ref)
            coeffs = tuple(self.constant(p.value, None, "a coefficient") for p in pos[1:])
            return ir.Polynomial(arg, coeffs), None
        if n == "clamp":
            if len(pos) != 3:
                raise ResolveError(error("bad-call", "clamp(x, lo, hi)", c.span))
            arg, d = self.lower(pos[0].value, ref)
            lo = self.constant(pos[1].value, d, "clamp's lower bound")
            hi = self.constant(pos[2].value, d, "clamp's upper bound")
            if lo > hi:
                raise ResolveError(error("empty-range", "clamp's bounds are reversed", c.span))
            return ir.Clamp(arg, lo, hi), d
        if n in ("abs", "sqrt", "sin", "cos"):
            if len(pos) != 1:
                raise ResolveError(error("bad-call", f"{n}(x) takes one argument", c.span))
            arg, d = self.lower(pos[0].value, ref)
            if n in ("sin", "cos"):
                self.check_dim(d, U.ANGLE, pos[0].value, f"the argument of {n}")
                d = U.NONE
            return ir.Unary(n, arg), d
        if n == "force":
            if not pos:
                return ir.Force(None, None), U.FORCE
            if not isinstance(pos[0].value, A.Ref):
                raise ResolveError(
                    error("bad-call", "force(frame.axis) takes a frame axis", c.span)
                )
            f, axis = self.scope.frame_axis(pos[0].value)
            x, y, z = (1.0 if a == axis else 0.0 for a in AXES)
            return ir.Force((x, y, z), f), U.FORCE
        raise ResolveError(
            error("unknown-function", f"unknown function `{n}`", c.span, _hint_fn(n))
        )


def _hint_fn(n: str) -> str:
    from sctc.diagnostics import did_you_mean

    return did_you_mean(n, FUNCTIONS) or f"functions are: {', '.join(FUNCTIONS)}"


def _units_for(d: Dim) -> list[str]:
    return {
        U.LENGTH: ["m", "cm", "mm"],
        U.ANGLE: ["rad", "deg"],
        U.TIME: ["s", "ms"],
        U.FORCE: ["N"],
        U.ROT_STIFFNESS: ["N*m/rad"],
        U.LIN_STIFFNESS: ["N/m"],
        U.SPEED: ["m/s", "cm/s"],
        U.ANGULAR_SPEED: ["rad/s", "deg/s"],
    }.get(d, [])


def _fmt(v: float) -> str:
    return f"{v:g}"


def _bare_value(expr: A.Expr) -> float | None:
    if isinstance(expr, A.Num):
        return expr.value
    if isinstance(expr, A.UnOp) and isinstance(expr.arg, A.Num):
        return -expr.arg.value if expr.op == "-" else expr.arg.value
    return None


def span_of(expr) -> ir.Span | None:
    return getattr(expr, "span", None)
