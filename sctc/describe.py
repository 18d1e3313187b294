"""Lowered skills in words: frames, expressions, guards, mappings and constraints as text.

Used by `sctc viz`, run reports and the tablet ("x1 moves grasped.tip along x").
"""

from __future__ import annotations

import math

from sctc import ir

_DOF_WORDS = {
    "x": "along x",
    "y": "along y",
    "z": "along z",
    "roll": "in roll",
    "pitch": "in pitch",
    "yaw": "in yaw",
}


def frame_name(f: ir.FrameExpr | None) -> str:
    if f is None:
        return "world"
    if isinstance(f, ir.EEFrame):
        return f"{f.via}.{f.frame}" if f.via else ("ee" if f.frame == "tcp" else f"ee.{f.frame}")
    if isinstance(f, ir.WorldFrame):
        return "world" if f.role == "world" else f"{f.role}.{f.frame}"
    return f.name


def num(v: float, dim: str = "") -> str:
    """A value [SI] with a readable unit: angles in degrees, short lengths in cm."""
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    if dim == "angle":
        return f"{math.degrees(v):.3g} deg"
    if dim == "length":
        return f"{v * 100:.3g} cm" if abs(v) < 1 else f"{v:.3g} m"
    if dim == "time":
        return f"{v:.3g} s"
    if dim == "force":
        return f"{v:.3g} N"
    return f"{v:.4g}"


def expr_dim(e: ir.Expr) -> str:
    if isinstance(e, ir.Dof):
        return "length" if e.dof in ir.POSITION_DOFS else "angle"
    if isinstance(e, ir.Distance):
        if all(d in ir.POSITION_DOFS for d in e.dofs):
            return "length"
        if all(d in ir.ORIENTATION_DOFS for d in e.dofs):
            return "angle"
        return ""
    if isinstance(e, ir.AxisAngle):
        return "angle"
    if isinstance(e, ir.TimeInPhase):
        return "time"
    if isinstance(e, ir.Force):
        return "force"
    if isinstance(e, (ir.Ramp, ir.Clamp)):
        return expr_dim(e.arg) if isinstance(e, ir.Clamp) else ""
    if isinstance(e, ir.Binary) and e.op in "+-":
        return expr_dim(e.left) or expr_dim(e.right)
    return ""


def _dofs(d: tuple[str, ...]) -> str:
    if d == ir.POSITION_DOFS:
        return "position"
    if d == ir.ORIENTATION_DOFS:
        return "orientation"
    if all(x in ir.POSITION_DOFS for x in d):
        return "".join(d)
    return "+".join(d)


def expr(e: ir.Expr) -> str:
    if isinstance(e, ir.Const):
        return num(e.value)
    if isinstance(e, ir.Dof):
        s = f"{frame_name(e.subject)}.{e.dof}"
        return s + (f" (in {frame_name(e.ref)})" if e.ref is not None else "")
    if isinstance(e, ir.Distance):
        return f"distance({frame_name(e.a)}, {frame_name(e.b)}, {_dofs(e.dofs)})"
    if isinstance(e, ir.AxisAngle):
        return f"angle({frame_name(e.a)}.{e.axis_a}, {frame_name(e.b)}.{e.axis_b})"
    if isinstance(e, ir.Dot):
        return f"dot({frame_name(e.a)}.{e.axis_a}, {frame_name(e.b)}.{e.axis_b})"
    if isinstance(e, ir.TimeInPhase):
        return "time_in_phase"
    if isinstance(e, ir.Force):
        if e.direction is None:
            return "force()"
        dirn = e.direction
        axis = "xyz"[max(range(3), key=lambda i: abs(dirn[i]))]
        return f"force({frame_name(e.frame)}.{axis})"
    if isinstance(e, ir.Input):
        return e.channel
    if isinstance(e, ir.Unary):
        return f"-{expr(e.arg)}" if e.op == "neg" else f"{e.op}({expr(e.arg)})"
    if isinstance(e, ir.Binary):
        return f"({expr(e.left)} {e.op} {expr(e.right)})"
    if isinstance(e, ir.Polynomial):
        return f"poly({expr(e.arg)}, {', '.join(f'{c:g}' for c in e.coeffs)})"
    if isinstance(e, ir.Clamp):
        return f"clamp({expr(e.arg)}, {e.lo:g}, {e.hi:g})"
    if isinstance(e, ir.Ramp):
        d = expr_dim(e.arg)
        return f"ramp({expr(e.arg)}, {num(e.x0, d)} -> {e.y0:.3g}, {num(e.x1, d)} -> {e.y1:.3g})"
    return type(e).__name__


def _op(op: str) -> str:
    return {"<=": "≤", ">=": "≥", "==": "="}.get(op, op)


def guard(g: ir.Guard, top: bool = True) -> str:
    if isinstance(g, ir.Compare):
        return f"{expr(g.expr)} {_op(g.op)} {num(g.value, expr_dim(g.expr))}"
    if isinstance(g, ir.InRange):
        d = expr_dim(g.expr)
        return f"{expr(g.expr)} in [{num(g.lo, d)}, {num(g.hi, d)}]"
    if isinstance(g, ir.Trigger):
        return "trigger"
    if isinstance(g, ir.AutoDone):
        return "auto done"
    if isinstance(g, ir.GraspState):
        return f"{'grasped' if g.grasped else 'released'}({g.role})"
    if isinstance(g, ir.Not):
        return f"not {guard(g.arg, False)}"
    if isinstance(g, (ir.And, ir.Or)):
        if not g.args:
            return "always" if isinstance(g, ir.And) else "never"
        word = " and " if isinstance(g, ir.And) else " or "
        s = word.join(guard(a, False) for a in g.args)
        return s if top or len(g.args) == 1 else f"({s})"
    return type(g).__name__


def map_term(t: ir.MapTerm | ir.Expr | None) -> str:
    if t is None:
        return ""
    if isinstance(t, ir.Input):
        return t.channel
    if isinstance(t, ir.NormalizedScalar):
        ch = ", ".join(c for c in t.channels if c)
        return f"({ch}) towards {frame_name(t.target_frame)}.{t.axis}"
    if isinstance(t, ir.Const):
        return f"{t.value:g}"
    if isinstance(t, ir.Binary):
        return f"{map_term(t.left)} {t.op} {map_term(t.right)}"
    return type(t).__name__


def mapping_lines(m: ir.Mapping) -> list[str]:
    """`x1 moves wheelchair.origin along x`, one line per driven DoF."""
    out = []
    for dof, term, k in zip(ir.DOFS, m.components, m.scaling):
        if term is None or k == 0:
            continue
        verb = "turns" if dof in ir.ORIENTATION_DOFS else "moves"
        scale = "" if k == 1 else f" (×{k:g})"
        out.append(f"{map_term(term)} {verb} {frame_name(m.ref)} {_DOF_WORDS[dof]}{scale}")
    return out


def constraint_line(c: ir.Constraint) -> str:
    soft = "" if c.softness.hard else f" [soft, weight {c.softness.weight:g}]"
    if c.softness.priority:
        soft += f" [priority {c.softness.priority}]"
    if isinstance(c, ir.Manifold):
        params = ", ".join(
            f"{k} {num(v, 'angle' if 'angle' in k else 'length')}"
            if isinstance(v, float)
            else f"{k} {v}"
            for k, v in c.params
        )
        return f"{frame_name(c.subject)} in {c.kind} at {frame_name(c.ref)} ({params}){soft}"
    d = expr_dim(c.expr)
    e = expr(c.expr)
    if isinstance(c.expr, ir.Binary) and c.expr.op == "-" and 0.0 in (c.lo, c.hi):
        # `a - b` compared with 0: say `a = b`, `a ≤ b` or `a ≥ b`
        left = expr(c.expr.left)
        right = (
            _ramp(c.expr.right, expr_dim(c.expr.left))
            if isinstance(c.expr.right, ir.Ramp)
            else expr(c.expr.right)
        )
        op = "=" if c.lo == c.hi else ("≤" if math.isinf(c.lo) else "≥" if math.isinf(c.hi) else "")
        if op:
            return f"{left} {op} {right}{soft}"
    if c.lo == c.hi:
        return f"{e} = {num(c.lo, d)}{soft}"
    if math.isinf(c.lo):
        return f"{e} ≤ {num(c.hi, d)}{soft}"
    if math.isinf(c.hi):
        return f"{e} ≥ {num(c.lo, d)}{soft}"
    return f"{e} in [{num(c.lo, d)}, {num(c.hi, d)}]{soft}"


def _ramp(r: ir.Ramp, ydim: str) -> str:
    d = expr_dim(r.arg)
    return (
        f"ramp({expr(r.arg)}, {num(r.x0, d)} -> {num(r.y0, ydim)}, "
        f"{num(r.x1, d)} -> {num(r.y1, ydim)})"
    )


def auto_line(a: ir.AutoMotion) -> str:
    d = "length" if a.dof in ir.POSITION_DOFS else "angle"
    return (
        f"auto: {frame_name(a.ref)} {_DOF_WORDS[a.dof]} by {num(a.amount, d)} in {a.duration:g} s"
    )


def controller_lines(c: ir.ControllerParams) -> list[str]:
    out = [
        f"stiffness {c.translational_stiffness[0]:g} N/m, {c.rotational_stiffness[0]:g} N·m/rad",
        f"safety at {c.safety_force:g} N",
        f"hand {c.hand.configuration}" + (f" holding {c.hand.grasp}" if c.hand.grasp else ""),
    ]
    if c.whole_body.enabled:
        out.append(
            "wheelchair follows outside its box"
            + (", heading held" if c.whole_body.hold_heading else "")
        )
    return out
