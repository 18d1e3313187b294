"""A skill lowerer's fields and its list helper, declared once for the parts that share them
(``MappingLowering``, ``ConstraintLowering``, ``ControllerLowering``);
:class:`~sctc.lower.skill.SkillLowerer` sets them."""

from __future__ import annotations

from sctc.diagnostics import Diagnostic, error
from sctc.frontend.parse import ast as A
from sctc.ir import units as U
from sctc.lower.exprs import ExprLowerer, span_of
from sctc.lower.scope import ResolveError, Scope

Vec3 = tuple[float, float, float]  # x, y, z (or roll, pitch, yaw)


class LoweringState:
    """The scope, the expression lowerer, the diagnostics and the sources of one skill."""

    scope: Scope
    el: ExprLowerer
    diags: list[Diagnostic]
    sources: dict[str, str]  # path -> source text

    def _vector(self, v: A.Expr, dim: U.Dim | None, what: str) -> list[float]:
        if not isinstance(v, A.Vec):
            raise ResolveError(
                error("bad-vector", f"{what} must be a list `[a, b, ...]`", span_of(v))
            )
        scale, vdim = 1.0, None
        if v.unit:
            try:
                scale, vdim = U.parse_unit(v.unit)
            except U.UnitError as exc:
                raise ResolveError(error("unknown-unit", str(exc), v.span)) from None
            if dim is not None and vdim != dim:
                raise ResolveError(
                    error(
                        "unit-mismatch",
                        f"{what} should be {U.describe(dim)}, but this is {U.describe(vdim)}",
                        v.span,
                    )
                )
        out = []
        for item in v.items:
            e, d = self.el.lower(item)
            c = self.el.const(e)
            if c is None:
                raise ResolveError(
                    error("not-constant", f"{what} must hold constants", span_of(item))
                )
            if d is not None:
                if v.unit:
                    raise ResolveError(
                        error(
                            "unit-mismatch",
                            "give the unit once, after the list, or on every item",
                            span_of(item),
                        )
                    )
                self.el.check_dim(d, dim, item, what)
                out.append(c)
            else:
                if not v.unit:
                    self.el.check_dim(None, dim, item, what)
                out.append(c * scale)
        return out
