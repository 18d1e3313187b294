"""Lowering constraints: bounds, ranges, softness and manifolds."""

from __future__ import annotations

import dataclasses
import math

from sctc import ir
from sctc.diagnostics import did_you_mean, error
from sctc.frontend.analyze.plausible import implausible
from sctc.frontend.parse import ast as A
from sctc.ir import units as U
from sctc.lower.exprs import span_of
from sctc.lower.scope import ResolveError, moves_with_ee
from sctc.lower.state import LoweringState

MANIFOLDS = ("cone", "cylinder", "plane", "sphere", "box")
TAU = 2 * math.pi


class ConstraintLowering(LoweringState):
    """Mixin of ``SkillLowerer``: ``constrain`` statements."""

    def _softness(self, spec: A.SoftSpec | None) -> ir.Softness:
        if spec is None:
            return ir.Softness()
        weight = self.el.constant(spec.weight, U.NONE, "a weight") if spec.weight else 1.0
        prio = self.el.constant(spec.priority, U.NONE, "a priority") if spec.priority else 0.0
        if weight <= 0:
            raise ResolveError(error("bad-weight", "a weight must be positive", spec.span))
        return ir.Softness(not spec.soft, weight, int(prio))

    def _constrain(
        self, s: A.ConstrainStmt, block_soft: A.SoftSpec | None, n: int
    ) -> ir.Constraint:
        softness = self._softness(s.softness or block_soft)
        ref = self.scope.frame_only(s.relative_to) if s.relative_to is not None else None
        name = _stmt_text(s, self.sources.get(s.span.path, "")) or f"constraint {n + 1}"
        if s.relation in ("inside", "on", "outside"):
            return self._manifold(s, softness, name)
        lhs, dl = self.el.lower(s.lhs, ref)
        self._check_subject(lhs, s)
        if s.relation == "in":
            vec = s.rhs
            if not isinstance(vec, A.Vec) or len(vec.items) != 2:
                raise ResolveError(error("bad-range", "a range is `[lo, hi]`", span_of(vec)))
            lo, hi = self._range(vec, dl, s)
        else:
            rhs, dr = self.el.lower(s.rhs, ref)
            if dl is not None and dr is not None and dl != dr:
                raise ResolveError(
                    error(
                        "unit-mismatch",
                        f"the two sides differ: {U.describe(dl)} and {U.describe(dr)}",
                        span_of(s.rhs),
                    )
                )
            c = self.el.const(rhs)
            if c is None:
                lhs, c = ir.Binary("-", lhs, rhs), 0.0
            else:
                self.el.check_dim(dr, dl, s.rhs, "the bound")
                self._degrees(c, dl, dr, s.rhs)
            lo, hi = {
                "<": (-math.inf, c),
                "<=": (-math.inf, c),
                ">": (c, math.inf),
                ">=": (c, math.inf),
                "=": (c, c),
                "==": (c, c),
            }[s.relation]
        return ir.Bound(name, lhs, lo, hi, softness, s.span)

    def _range(self, vec: A.Vec, dl, s) -> tuple[float, float]:
        vals = []
        scale, vdim = 1.0, None
        if vec.unit:
            scale, vdim = U.parse_unit(vec.unit)
            self.el.check_dim(vdim, dl, vec, "the range")
        for item in vec.items:
            e, d = self.el.lower(item)
            c = self.el.const(e)
            if c is None:
                raise ResolveError(error("not-constant", "a range holds constants", span_of(item)))
            if d is None and vec.unit:
                c *= scale
                d = vdim
            self.el.check_dim(d, dl, item, "the range's bound")
            self._degrees(c, dl, d, item)
            vals.append(c)
        lo, hi = vals
        if lo > hi:
            raise ResolveError(
                error(
                    "empty-range",
                    f"the range [{lo:g}, {hi:g}] is empty",
                    vec.span,
                    "write the lower bound first",
                )
            )
        return lo, hi

    def _degrees(self, value: float, want, got, expr) -> None:
        """A bound or threshold of more than a full turn: a slip of `deg`."""
        if want == U.ANGLE and got in (None, U.ANGLE):
            num = expr.arg if isinstance(expr, A.UnOp) else expr
            unit = num.unit if isinstance(num, A.Num) and num.unit else "rad"
            d = implausible(value, U.ANGLE, unit, span_of(expr), "an angle")
            if d is not None:
                self.diags.append(d)

    def _check_subject(self, e: ir.Expr, s: A.ConstrainStmt) -> None:
        subjects = []

        def walk(x):
            if isinstance(x, ir.Dof):
                subjects.append(x.subject)
            for f in dataclasses.fields(x) if dataclasses.is_dataclass(x) else ():
                v = getattr(x, f.name)
                if dataclasses.is_dataclass(v) and not isinstance(v, type) and not _is_frame(v):
                    walk(v)

        walk(e)
        for subj in subjects:
            if not moves_with_ee(subj):
                raise ResolveError(
                    error(
                        "fixed-subject",
                        "this constrains a frame that does not move with the "
                        "end-effector, so no motion of the robot can satisfy it",
                        span_of(s.lhs),
                        "constrain `ee`, a frame of an object `in hand`, or a frame built on them",
                    )
                )

    def _manifold(self, s: A.ConstrainStmt, softness: ir.Softness, name: str) -> ir.Manifold:
        lhs = s.lhs
        if not isinstance(lhs, A.Ref):
            raise ResolveError(
                error(
                    "bad-manifold",
                    "the subject of a manifold is a frame, e.g. `ee.position`",
                    span_of(lhs),
                )
            )
        parts = lhs.parts[:-1] if lhs.parts[-1] == "position" else lhs.parts
        subject = self.scope.frame_only(A.Ref(parts, lhs.span))
        if not moves_with_ee(subject):
            raise ResolveError(
                error(
                    "fixed-subject",
                    "this constrains a frame that does not move with the end-effector",
                    lhs.span,
                )
            )
        call = s.rhs
        if not isinstance(call, A.Call) or call.name not in MANIFOLDS:
            raise ResolveError(
                error(
                    "unknown-manifold",
                    "expected a manifold: " + ", ".join(MANIFOLDS),
                    span_of(call),
                    did_you_mean(getattr(call, "name", ""), MANIFOLDS),
                )
            )
        kw = {a.key: a.value for a in call.args if a.key is not None}
        pos = [a.value for a in call.args if a.key is None and a.pair is None]
        kind = call.name
        params: list[tuple[str, float | str | tuple[float, ...]]] = []

        def need(key: str, idx: int | None = None):
            if key in kw:
                return kw[key]
            if idx is not None and idx < len(pos):
                return pos[idx]
            raise ResolveError(error("missing-argument", f"{kind} needs `{key} = ...`", call.span))

        def axis_of(e: A.Expr) -> str:
            neg = False
            if isinstance(e, A.UnOp) and e.op == "-":
                neg, e = True, e.arg
            if isinstance(e, A.Ref) and len(e.parts) == 1 and e.parts[0] in ("x", "y", "z"):
                return ("-" if neg else "") + e.parts[0]
            raise ResolveError(error("bad-axis", "an axis is x, y, z, -x, -y or -z", span_of(e)))

        allowed = {
            "cone": {"apex", "axis", "half_angle"},
            "cylinder": {"axis", "radius", "tolerance", "min_height", "max_height"},
            "plane": {"frame", "normal", "offset"},
            "sphere": {"center", "radius"},
            "box": {"frame", "lo", "hi"},
        }[kind]
        for k in kw:
            if k not in allowed:
                raise ResolveError(
                    error(
                        "unknown-argument",
                        f"{kind} has no argument `{k}`",
                        call.span,
                        did_you_mean(k, allowed) or f"its arguments: {', '.join(sorted(allowed))}",
                    )
                )
        if kind == "cone":
            ref = self.scope.frame_only(need("apex", 0))
            params.append(("axis", axis_of(kw.get("axis", A.Ref(("z",), call.span)))))
            half = self.el.constant(need("half_angle", 1), U.ANGLE, "the half angle")
            if not 0 < half < math.pi / 2:
                raise ResolveError(
                    error(
                        "bad-angle",
                        "a cone's half angle is between 0 and 90 deg",
                        span_of(need("half_angle", 1)),
                    )
                )
            params.append(("half_angle", half))
        elif kind == "cylinder":
            ax = need("axis", 0)
            if not isinstance(ax, A.Ref):
                raise ResolveError(
                    error(
                        "bad-axis",
                        "the cylinder's axis is a frame axis, e.g. `door.hinge.z`",
                        span_of(ax),
                    )
                )
            ref, axis = self.scope.frame_axis(ax)
            params.append(("axis", axis))
            r = self.el.constant(need("radius", 1), U.LENGTH, "the radius")
            if r <= 0:
                raise ResolveError(error("bad-length", "a radius is positive", call.span))
            params.append(("radius", r))
            tol = (
                self.el.constant(kw["tolerance"], U.LENGTH, "the tolerance")
                if "tolerance" in kw
                else 0.0
            )
            params.append(("radius_tolerance", tol))
            lo = (
                self.el.constant(kw["min_height"], U.LENGTH, "min_height")
                if "min_height" in kw
                else -math.inf
            )
            hi = (
                self.el.constant(kw["max_height"], U.LENGTH, "max_height")
                if "max_height" in kw
                else math.inf
            )
            if lo > hi:
                raise ResolveError(
                    error("empty-range", "min_height is above max_height", call.span)
                )
            params += [("min_height", lo), ("max_height", hi)]
        elif kind == "plane":
            ref = self.scope.frame_only(need("frame", 0))
            params.append(("axis", axis_of(kw.get("normal", A.Ref(("z",), call.span)))))
            off = self.el.constant(kw["offset"], U.LENGTH, "the offset") if "offset" in kw else 0.0
            params.append(("offset", off))
            side = {"inside": "below", "outside": "above", "on": "on"}[s.relation]
            params.append(("side", side))
        elif kind == "sphere":
            ref = self.scope.frame_only(need("center", 0))
            r = self.el.constant(need("radius", 1), U.LENGTH, "the radius")
            if r <= 0:
                raise ResolveError(error("bad-length", "a radius is positive", call.span))
            params += [("radius", r), ("side", s.relation)]
        else:
            ref = self.scope.frame_only(need("frame", 0))
            corner_lo = self._vector(need("lo", 1), U.LENGTH, "the box's lower corner")
            corner_hi = self._vector(need("hi", 2), U.LENGTH, "the box's upper corner")
            if len(corner_lo) != 3 or len(corner_hi) != 3:
                raise ResolveError(error("bad-vector", "box corners have three numbers", call.span))
            if any(a > b for a, b in zip(corner_lo, corner_hi)):
                raise ResolveError(
                    error("empty-range", "the box is empty: lo exceeds hi", call.span)
                )
            params += [("lo", tuple(corner_lo)), ("hi", tuple(corner_hi))]
        if (
            kind in ("cone", "cylinder", "box")
            and s.relation != "inside"
            and not (kind == "cylinder" and s.relation == "on")
        ):
            raise ResolveError(
                error(
                    "bad-manifold",
                    f"write `inside {kind}(...)`"
                    + (" or `on cylinder(...)`" if kind == "cylinder" else ""),
                    s.span,
                )
            )
        return ir.Manifold(name, kind, subject, ref, tuple(params), softness, s.span)


def _is_frame(x) -> bool:
    return isinstance(x, (ir.WorldFrame, ir.EEFrame, ir.FacingFrame, ir.OffsetFrame))


def _stmt_text(s, text: str) -> str:
    span = s.span
    if not text or span is None or span.line <= 0:
        return ""
    lines = text.splitlines()
    if span.line > len(lines):
        return ""
    t = lines[span.line - 1].strip()
    t = t.split("#", 1)[0].strip()
    return t[:120]
