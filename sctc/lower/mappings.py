"""Lowering input mappings: channels, scaled sums and normalized_scalar (Algorithm 1)."""

from __future__ import annotations

import dataclasses
from typing import cast

from sctc import ir
from sctc.diagnostics import did_you_mean, error
from sctc.frontend.parse import ast as A
from sctc.ir import units as U
from sctc.lower.exprs import span_of
from sctc.lower.scope import ResolveError
from sctc.lower.state import LoweringState, Vec3


class MappingLowering(LoweringState):
    """Mixin of ``SkillLowerer``: ``map`` statements."""

    def _map_term(self, e: A.Expr) -> tuple[ir.MapTerm, float]:
        """A mapping source as (term, coefficient)."""
        if isinstance(e, A.UnOp):
            t, k = self._map_term(e.arg)
            return t, (-k if e.op == "-" else k)
        if isinstance(e, A.BinOp) and e.op == "*":
            for a, b in ((e.left, e.right), (e.right, e.left)):
                lo, d = self.el.lower(a)
                factor = self.el.const(lo)
                if factor is not None:
                    self.el.check_dim(d, U.NONE, a, "a mapping's factor")
                    t, k = self._map_term(b)
                    return t, k * factor
        if isinstance(e, A.Ref) and len(e.parts) == 1:
            name = e.parts[0]
            if name in self.scope.channels:
                return ir.Input(name), 1.0
            raise ResolveError(
                error(
                    "unknown-channel",
                    f"the interface has no input channel `{name}`",
                    e.span,
                    did_you_mean(name, self.scope.channels)
                    or f"the interface declares: {', '.join(self.scope.channels)}",
                )
            )
        if isinstance(e, A.Call) and e.name == "normalized_scalar":
            return self._normalized_scalar(e), 1.0
        if isinstance(e, A.BinOp) and e.op in "+-":
            ta, ka = self._map_term(e.left)
            tb, kb = self._map_term(e.right)
            kb = -kb if e.op == "-" else kb
            # a sum of map terms, held in ir.Binary (whose operands are declared ir.Expr; a
            # NormalizedScalar term is not one)
            return ir.Binary(
                "+",
                ir.Binary("*", ir.Const(ka), cast(ir.Expr, ta)),
                ir.Binary("*", ir.Const(kb), cast(ir.Expr, tb)),
            ), 1.0
        raise ResolveError(
            error(
                "bad-mapping",
                "a mapping's input is a channel, a scaled "
                "channel, a sum of them, or normalized_scalar(...)",
                span_of(e),
                "for example `map 0.5 * x1 -> wheelchair.origin.x`",
            )
        )

    def _normalized_scalar(self, c: A.Call) -> ir.NormalizedScalar:
        pos = [a.value for a in c.args if a.key is None and a.pair is None]
        kw = {a.key: a.value for a in c.args if a.key is not None}
        unknown = set(kw) - {"along", "scale", "in"}
        if unknown:
            raise ResolveError(
                error(
                    "unknown-argument",
                    f"normalized_scalar has no argument `{sorted(unknown)[0]}`",
                    c.span,
                    "its arguments: channels, along =, scale =, in =",
                )
            )
        if not 1 <= len(pos) <= 3 or "along" not in kw:
            raise ResolveError(
                error(
                    "bad-call",
                    "normalized_scalar(x1, x2, along = frame.axis[, scale = k])",
                    c.span,
                    "for example `normalized_scalar(x1, x2, along = grasped.tip.x)`",
                )
            )
        chans: list[str | None] = []
        for p in pos:
            if not (
                isinstance(p, A.Ref) and len(p.parts) == 1 and p.parts[0] in self.scope.channels
            ):
                raise ResolveError(
                    error("unknown-channel", "normalized_scalar takes input channels", span_of(p))
                )
            chans.append(p.parts[0])
        while len(chans) < 3:
            chans.append(None)
        if not isinstance(kw["along"], A.Ref):
            raise ResolveError(error("bad-call", "`along` names a frame axis", c.span))
        frame, axis = self.scope.frame_axis(kw["along"])
        ks = [1.0] * len(pos)
        if "scale" in kw:
            sc = kw["scale"]
            if isinstance(sc, A.Vec):
                ks = self._vector(sc, U.NONE, "the scale")
                if len(ks) != len(pos):
                    raise ResolveError(
                        error(
                            "bad-vector",
                            f"scale needs {len(pos)} numbers, one per channel",
                            sc.span,
                        )
                    )
            else:
                ks = [self.el.constant(sc, U.NONE, "the scale")] * len(pos)
        ks += [0.0] * (3 - len(ks))
        scaling = cast(Vec3, tuple(k if ch else 0.0 for k, ch in zip(ks, chans)))
        input_frame = (
            self.scope.frame_arg(kw["in"], "`in =`", c.span)
            if "in" in kw
            else self.scope.role_frame("wheelchair", "origin", c.span)
        )
        return ir.NormalizedScalar(tuple(chans), scaling, frame, axis, input_frame)

    def _map(self, s: A.MapStmt, mappings: list[ir.Mapping]) -> None:
        term, k = self._map_term(s.source)
        frame, dof = self.scope.frame_dof(s.target)
        if s.scale is not None:
            k *= self.el.constant(s.scale, U.NONE, "a mapping's scale")
        idx = ir.DOFS.index(dof)
        if mappings and mappings[-1].ref == frame and mappings[-1].components[idx] is None:
            last = mappings[-1]
            comps = list(last.components)
            scal = list(last.scaling)
            spans = list(last.component_spans or (None,) * 6)
            comps[idx], scal[idx], spans[idx] = term, k, s.span
            mappings[-1] = dataclasses.replace(
                last, components=tuple(comps), scaling=tuple(scal), component_spans=tuple(spans)
            )
            return
        comps = [None] * 6
        scal = [0.0] * 6
        spans = [None] * 6
        comps[idx], scal[idx], spans[idx] = term, k, s.span
        mappings.append(ir.Mapping(frame, tuple(comps), tuple(scal), s.span, tuple(spans)))
