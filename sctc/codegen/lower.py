"""Lowering of IR frames, scalar expressions, guards and constraints to CasADi SX."""

from __future__ import annotations

from dataclasses import dataclass, field

import casadi as ca

from sctc import ir
from sctc.codegen.layout import ParamLayout
from sctc.errors import SctcError
from sctc.geometry import Pose3, Row, axis_angle, smooth_norm, weighted_distance
from sctc.geometry import manifolds as mf

BUILTIN_ROLES = ("world", "wheelchair")
# [m] Within about this horizontal distance of the target, a FacingFrame's x axis turns
# smoothly towards the body's own x axis: straight above the target the direction "towards"
# it is undefined, and without the blend the frame (and every angle measured in it) would
# flip by half a turn as the body passes over. Far away the bias is FACING_BLEND^2 / d.
FACING_BLEND = 0.02


class LoweringError(SctcError, ValueError):
    """An IR construct that cannot be lowered; ``where`` names the phase/constraint."""

    def __init__(self, message: str, where: str = "", span: ir.Span | None = None):
        self.where = where
        self.span = span
        loc = f" at {span.path}:{span.line}:{span.column}" if span else ""
        super().__init__(f"{where}{loc}: {message}" if where else message + loc)


def const_pose(p: ir.Pose) -> Pose3:
    return Pose3.from_euler(p.xyz, p.rpy)


@dataclass
class Scope:
    """Evaluates IR against one end-effector pose ``H`` and the parameter vector ``P``."""

    H: Pose3
    P: ca.SX
    layout: ParamLayout
    _frames: dict = field(default_factory=dict)

    # ------------------------------------------------------------------ parameters
    def p(self, i: int) -> ca.SX:
        return self.P[i]

    def pose_at(self, i: int) -> Pose3:
        return Pose3.from_matrix(ca.reshape(self.P[i : i + 16], 4, 4))

    def channel(self, name: str) -> ca.SX:
        try:
            return self.P[self.layout.channel(name)]
        except KeyError as e:
            raise LoweringError(str(e.args[0])) from None

    def role_pose(self, role: str) -> Pose3:
        if role == "world":
            return Pose3.identity()
        if role == "wheelchair":
            return self.pose_at(self.layout.wheelchair)
        try:
            return self.pose_at(self.layout.object_pose(role))
        except KeyError as e:
            raise LoweringError(str(e.args[0])) from None

    # ------------------------------------------------------------------ frames
    def frame(self, f: ir.FrameExpr) -> Pose3:
        key = f
        hit = self._frames.get(key)
        if hit is not None:
            return hit
        out = self._frame(f)
        self._frames[key] = out
        return out

    def _frame(self, f: ir.FrameExpr) -> Pose3:
        if isinstance(f, ir.WorldFrame):
            return self.role_pose(f.role) @ const_pose(f.offset)
        if isinstance(f, ir.EEFrame):
            H = self.H
            if f.via is not None:
                try:
                    H = H @ self.pose_at(self.layout.grasp_pose(f.via))
                except KeyError as e:
                    raise LoweringError(str(e.args[0])) from None
            return H @ const_pose(f.offset)
        if isinstance(f, ir.OffsetFrame):
            return self.frame(f.base) @ const_pose(f.offset)
        if isinstance(f, ir.FacingFrame):
            body = self.frame(f.body)
            z = self.frame(f.up).R[:, 2]
            start = body.p if f.origin is None else self.frame(f.origin).p
            d = self.frame(f.toward).p - start
            d = d - ca.dot(d, z) * z
            bx = body.R[:, 0] - ca.dot(body.R[:, 0], z) * z
            x = d + FACING_BLEND**2 / (FACING_BLEND + smooth_norm(d)) * bx
            x = x / smooth_norm(x)
            y = ca.cross(z, x)
            return Pose3(ca.horzcat(x, y, z), body.p)
        raise LoweringError(f"unknown frame expression {type(f).__name__}")

    def dof_pose(self, subject: ir.FrameExpr, ref: ir.FrameExpr | None) -> Pose3:
        """``ref^-1 @ subject``; a FacingFrame subject without ref gives its body in it."""
        if ref is None and isinstance(subject, ir.FacingFrame):
            return self.frame(subject.body).relative(self.frame(subject))
        s = self.frame(subject)
        return s if ref is None else s.relative(self.frame(ref))

    # ------------------------------------------------------------------ scalars
    def expr(self, e: ir.Expr) -> ca.SX:
        if isinstance(e, ir.Const):
            return ca.SX(float(e.value))
        if isinstance(e, ir.Dof):
            i = _dof_index(e.dof)
            return self.dof_pose(e.subject, e.ref).euler()[i]
        if isinstance(e, ir.Distance):
            return self._distance(e)
        if isinstance(e, ir.AxisAngle):
            return axis_angle(self.frame(e.a).axis(e.axis_a), self.frame(e.b).axis(e.axis_b))
        if isinstance(e, ir.Dot):
            return ca.dot(self.frame(e.a).axis(e.axis_a), self.frame(e.b).axis(e.axis_b))
        if isinstance(e, ir.TimeInPhase):
            return self.P[self.layout.scalar("t_phase")]
        if isinstance(e, ir.Force):
            f = self.P[self.layout.wrench : self.layout.wrench + 3]
            if e.direction is None:
                return smooth_norm(f)
            d: ca.SX | ca.DM = ca.DM(list(e.direction))
            if e.frame is not None:
                d = ca.mtimes(self.frame(e.frame).R, d)
            return ca.dot(f, d)
        if isinstance(e, ir.Input):
            return self.channel(e.channel)
        if isinstance(e, ir.Unary):
            a = self.expr(e.arg)
            ops = {
                "neg": lambda v: -v,
                "abs": ca.fabs,
                "sqrt": ca.sqrt,
                "sin": ca.sin,
                "cos": ca.cos,
            }
            if e.op not in ops:
                raise LoweringError(f"unknown unary op {e.op!r}; use one of {sorted(ops)}")
            return ops[e.op](a)
        if isinstance(e, ir.Binary):
            a, b = self.expr(e.left), self.expr(e.right)
            if e.op == "+":
                return a + b
            if e.op == "-":
                return a - b
            if e.op == "*":
                return a * b
            if e.op == "/":
                return a / b
            raise LoweringError(f"unknown binary op {e.op!r}; use + - * /")
        if isinstance(e, ir.Polynomial):
            a = self.expr(e.arg)
            out = ca.SX(0.0)
            for c in reversed(e.coeffs):
                out = out * a + float(c)
            return out
        if isinstance(e, ir.Clamp):
            return ca.fmin(ca.fmax(self.expr(e.arg), e.lo), e.hi)
        if isinstance(e, ir.Ramp):
            if e.x1 == e.x0:
                raise LoweringError("ramp needs x0 != x1")
            a = self.expr(e.arg)
            s = ca.fmin(ca.fmax((a - e.x0) / (e.x1 - e.x0), 0.0), 1.0)
            return e.y0 + s * (e.y1 - e.y0)
        raise LoweringError(f"unknown expression {type(e).__name__}")

    def _distance(self, e: ir.Distance) -> ca.SX:
        if len(e.weights) != len(e.dofs):
            raise LoweringError(f"distance has {len(e.dofs)} dofs but {len(e.weights)} weights")
        a, b = self.frame(e.a), self.frame(e.b)
        ref = b if e.frame is None else self.frame(e.frame)
        dp = ca.mtimes(ref.R.T, a.p - b.p)
        rel = a.relative(b).euler()
        comps = []
        for d in e.dofs:
            i = _dof_index(d)
            comps.append(dp[i] if i < 3 else rel[i])
        return weighted_distance(ca.vertcat(*comps), e.weights)

    # ------------------------------------------------------------------ guards
    def guard(self, g: ir.Guard) -> ca.SX:
        """1.0 when the guard holds, else 0.0."""
        if isinstance(g, ir.Compare):
            v = self.expr(g.expr)
            ops = {"<": ca.lt, "<=": ca.le, ">": ca.gt, ">=": ca.ge, "==": ca.eq}
            if g.op not in ops:
                raise LoweringError(f"unknown comparison {g.op!r}; use one of {sorted(ops)}")
            return ops[g.op](v, g.value)
        if isinstance(g, ir.InRange):
            v = self.expr(g.expr)
            return ca.logic_and(v >= g.lo, v <= g.hi)
        if isinstance(g, ir.Trigger):
            return self.P[self.layout.scalar("trigger_edge")] > 0.5
        if isinstance(g, ir.GraspState):
            try:
                flag = self.P[self.layout.grasped_flag(g.role)] > 0.5
            except KeyError as e:
                raise LoweringError(str(e.args[0])) from None
            return flag if g.grasped else ca.logic_not(flag)
        if isinstance(g, ir.AutoDone):
            return self.P[self.layout.scalar("auto_done")] > 0.5
        if isinstance(g, ir.And):
            out = ca.SX(1.0)
            for a in g.args:
                out = ca.logic_and(out, self.guard(a))
            return out
        if isinstance(g, ir.Or):
            out = ca.SX(0.0)
            for a in g.args:
                out = ca.logic_or(out, self.guard(a))
            return out
        if isinstance(g, ir.Not):
            return ca.logic_not(self.guard(g.arg))
        raise LoweringError(f"unknown guard {type(g).__name__}")

    # ------------------------------------------------------------------ constraints
    def rows(self, c: ir.Constraint) -> list[Row]:
        if isinstance(c, ir.Bound):
            if c.lo > c.hi:
                raise LoweringError(f"bound lo {c.lo} > hi {c.hi}", c.name, c.span)
            return [Row(self.expr(c.expr), float(c.lo), float(c.hi), "value")]
        if isinstance(c, ir.Manifold):
            return self._manifold(c)
        raise LoweringError(f"unknown constraint {type(c).__name__}")

    def _manifold(self, c: ir.Manifold) -> list[Row]:
        q = self.frame(c.subject).relative(self.frame(c.ref)).p
        P = c.param
        try:
            if c.kind == "cone":
                return mf.cone_rows(q, str(P("axis", "z")), float(P("half_angle")))
            if c.kind == "cylinder":
                return mf.cylinder_rows(
                    q,
                    str(P("axis", "z")),
                    float(P("radius")),
                    float(P("radius_tolerance", 0.0)),
                    float(P("min_height", -mf.INF)),
                    float(P("max_height", mf.INF)),
                )
            if c.kind == "plane":
                return mf.plane_rows(
                    q, str(P("axis", "z")), float(P("offset", 0.0)), str(P("side", "above"))
                )
            if c.kind == "sphere":
                return mf.sphere_rows(q, float(P("radius")), str(P("side", "inside")))
            if c.kind == "box":
                return mf.box_rows(q, tuple(P("lo")), tuple(P("hi")))
        except (TypeError, ValueError) as e:
            raise LoweringError(f"{c.kind} manifold: {e}", c.name, c.span) from None
        raise LoweringError(
            f"unknown manifold kind {c.kind!r}; use cone, cylinder, plane, sphere or box",
            c.name,
            c.span,
        )


def _dof_index(name: str) -> int:
    try:
        return ir.DOFS.index(name)
    except ValueError:
        raise LoweringError(f"unknown dof {name!r}; use one of {ir.DOFS}") from None
