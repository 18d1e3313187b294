"""Lowering a skill's AST to the IR (``sctc.ir``): phases, mappings, constraints, guards."""

from __future__ import annotations

import dataclasses
import hashlib
import math

from sctc import ir
from sctc.analyze import units as U
from sctc.diagnostics import Diagnostic, did_you_mean, error, warning
from sctc.lower.expand import Flat, phase_statements
from sctc.lower.exprs import ExprLowerer, quantity, span_of
from sctc.lower.scope import WORLD, ResolveError, Role, Scope, moves_with_ee
from sctc.objects.db import ObjectDB
from sctc.parse import ast as A

HAND_CONFIGURATIONS = ("open", "ready", "power", "pinch", "hook", "hold", "relax")
MANIFOLDS = ("cone", "cylinder", "plane", "sphere", "box")
TAU = 2 * math.pi


def _rate(el: ExprLowerer, e: A.Expr, dim: U.Dim, what: str) -> float:
    return el.constant(e, dim, what)


class SkillLowerer:
    """Lowers one ``SkillDef``; collects diagnostics instead of raising."""

    def __init__(
        self,
        skill: A.SkillDef,
        blocks: dict[str, A.BlockDef],
        db: ObjectDB,
        kind: str = "sct",
        sources: dict[str, str] | None = None,
        instance_classes: dict[str, str] | None = None,
    ):
        self.instance_classes = dict(instance_classes or {})
        self.skill = skill
        self.sources = sources or {}
        source_text = self.sources.get(skill.span.path, "")
        self.blocks = blocks
        self.db = db
        self.kind = kind
        self.source_text = source_text
        self.diags: list[Diagnostic] = []
        self.used_blocks: set[str] = set()

    # ------------------------------------------------------------------ entry
    def lower(self) -> ir.Skill | None:
        sk = self.skill
        roles: dict[str, Role] = {}
        for p in sk.params:
            if p.name in roles or p.name in ("ee", "wheelchair", "world"):
                self.diags.append(
                    error("duplicate-name", f"parameter `{p.name}` is already defined", p.span)
                )
                continue
            if not self.db.has(p.cls):
                self.diags.append(
                    error(
                        "unknown-class",
                        f"`{p.cls}` is not an object class",
                        p.span,
                        did_you_mean(p.cls, self.db.names),
                    )
                )
                continue
            inst = self.instance_classes.get(p.name)
            if inst is not None and not self.db.is_a(inst, p.cls):
                self.diags.append(
                    error(
                        "wrong-class",
                        f"`{p.name}` is a `{p.cls}`; a `{inst}` cannot be bound to it",
                        p.span,
                    )
                )
                inst = None
            roles[p.name] = Role(p.name, p.cls, p.in_hand, inst)
        goal = None
        for name in ("goal", "target"):
            if name in roles and not roles[name].in_hand:
                goal = name
                break
        if goal is None:
            goal = next((r.name for r in roles.values() if not r.in_hand), None)
        channels, trigger = ("x1", "x2", "x3"), True
        if sk.interface is not None:
            names = sk.interface.names
            trigger = "trigger" in names
            channels = tuple(n for n in names if n != "trigger")
            if len(set(names)) != len(names):
                self.diags.append(
                    error(
                        "duplicate-name", "the interface names a channel twice", sk.interface.span
                    )
                )
        scope = Scope(self.db, roles, {}, channels, trigger, goal)
        self.scope = scope
        self.el = ExprLowerer(scope, self.diags, self.kind)
        iface = ir.Interface(channels, trigger)
        if sk.rates is not None:
            try:
                iface = dataclasses.replace(
                    iface,
                    linear_rate=_rate(self.el, sk.rates.linear, U.SPEED, "the linear rate"),
                    angular_rate=_rate(
                        self.el, sk.rates.angular, U.ANGULAR_SPEED, "the angular rate"
                    ),
                )
            except ResolveError as exc:
                self.diags.append(exc.diag)
        for fd in sk.frames:
            self._frame_def(fd)
        phases_ast = self._phase_table()
        phases = []
        defaults = self._controller(
            [Flat(s, None, ()) for s in sk.defaults], ir.ControllerParams(), skill_level=True
        )
        for pd in phases_ast.values():
            ph = self._phase(pd, phases_ast, defaults)
            if ph is not None:
                phases.append(ph)
        for fd in sk.frames:
            if fd.name not in scope.used_frames:
                self.diags.append(
                    warning(
                        "unused-frame",
                        f"frame `{fd.name}` is never used",
                        fd.span,
                        "remove it, or use it in a phase",
                    )
                )
        if any(d.is_error for d in self.diags):
            return None
        digest = hashlib.sha256(self.source_text.encode()).hexdigest()
        params = tuple(ir.Parameter(p.name, p.cls, p.span, p.in_hand) for p in sk.params)
        return ir.Skill(
            sk.name, params, iface, tuple(phases), sk.span.path, digest, tuple(scope.frames.items())
        )

    # ------------------------------------------------------------------ frames
    def _frame_def(self, fd: A.FrameDef) -> None:
        scope = self.scope
        if fd.name in scope.frames or fd.name in scope.roles:
            self.diags.append(error("duplicate-name", f"`{fd.name}` is already defined", fd.span))
            return
        try:
            base = scope.frame_only(fd.base)
            frame: ir.FrameExpr = base
            if fd.facing is not None:
                toward = scope.frame_only(fd.facing)
                frame = ir.FacingFrame(fd.name, base, toward, WORLD)
            if fd.offset is not None or fd.rotated is not None:
                xyz = self._vec3(fd.offset, U.LENGTH, "an offset") if fd.offset else (0, 0, 0)
                rpy = self._vec3(fd.rotated, U.ANGLE, "a rotation") if fd.rotated else (0, 0, 0)
                frame = ir.OffsetFrame(fd.name, frame, ir.Pose(xyz, rpy))
            elif fd.facing is None:
                frame = ir.OffsetFrame(fd.name, base, ir.IDENTITY)
        except ResolveError as exc:
            self.diags.append(exc.diag)
            return
        scope.frames[fd.name] = frame
        scope.used_frames.discard(fd.name)

    def _vec3(self, v: A.Vec, dim: U.Dim, what: str) -> tuple[float, float, float]:
        vals = self._vector(v, dim, what)
        if len(vals) != 3:
            raise ResolveError(error("bad-vector", f"{what} needs three numbers", v.span))
        return (vals[0], vals[1], vals[2])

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

    # ------------------------------------------------------------------ phases
    def _phase_table(self) -> dict[str, A.PhaseDef]:
        table: dict[str, A.PhaseDef] = {}
        for pd in self.skill.phases:
            if pd.name in table:
                self.diags.append(
                    error("duplicate-phase", f"phase `{pd.name}` is defined twice", pd.span)
                )
                continue
            if "success" in pd.flags and "abort" in pd.flags:
                self.diags.append(
                    error("bad-phase-flags", "a phase ends in success or abort, not both", pd.span)
                )
            table[pd.name] = pd
        # implicit terminal phases from `-> done success`
        for pd in self.skill.phases:
            for s in pd.body:
                if isinstance(s, A.TransitionStmt) and s.outcome:
                    if s.target not in table:
                        table[s.target] = A.PhaseDef(s.target, (s.outcome,), None, (), s.span)
                    elif table[s.target].terminal not in (None, s.outcome):
                        self.diags.append(
                            error(
                                "conflicting-outcome",
                                f"phase `{s.target}` ends in "
                                f"{table[s.target].terminal}, not {s.outcome}",
                                s.span,
                            )
                        )
                    elif table[s.target].terminal is None:
                        self.diags.append(
                            error(
                                "conflicting-outcome",
                                f"phase `{s.target}` is not terminal; "
                                f"remove `{s.outcome}` here or mark the phase `{s.outcome}`",
                                s.span,
                            )
                        )
        initials = [p for p in table.values() if p.initial]
        if not table:
            self.diags.append(
                error(
                    "no-phases",
                    f"skill `{self.skill.name}` has no phases",
                    self.skill.span,
                    "add `phase NAME initial`",
                )
            )
        elif not initials:
            first = next(iter(table.values()))
            self.diags.append(
                error(
                    "no-initial-phase",
                    "no phase is marked `initial`",
                    first.span,
                    f"write `phase {first.name} initial`",
                )
            )
        elif len(initials) > 1:
            self.diags.append(
                error(
                    "several-initial-phases", "more than one phase is `initial`", initials[1].span
                )
            )
        return table

    def _phase(
        self, pd: A.PhaseDef, table: dict[str, A.PhaseDef], defaults: ir.ControllerParams
    ) -> ir.Phase | None:
        flat = phase_statements(pd, table, self.blocks, self.diags, self.used_blocks)
        mappings: list[ir.Mapping] = []
        constraints: list[ir.Constraint] = []
        transitions: list[ir.Transition] = []
        autos: list[ir.AutoMotion] = []
        blocks: list[str] = []
        for f in flat:
            for b in f.blocks:
                if b not in blocks:
                    blocks.append(b)
            s = f.stmt
            try:
                if isinstance(s, A.MapStmt):
                    self._map(s, mappings)
                elif isinstance(s, A.ConstrainStmt):
                    c = self._constrain(s, f.softness, len(constraints))
                    if f.blocks:
                        c = dataclasses.replace(c, name=f"{'/'.join(f.blocks)}: {c.name}")
                    constraints.append(c)
                elif isinstance(s, A.TransitionStmt):
                    transitions.append(self._transition(s, table))
                elif isinstance(s, A.AutoStmt):
                    autos.append(self._auto(s))
            except ResolveError as exc:
                self.diags.append(exc.diag)
        controller = self._controller(flat, defaults)
        if pd.terminal and transitions:
            self.diags.append(
                warning(
                    "transition-from-terminal",
                    f"phase `{pd.name}` ends the skill; its transitions never fire",
                    transitions[0].span,
                )
            )
        return ir.Phase(
            pd.name,
            tuple(mappings),
            tuple(constraints),
            tuple(transitions),
            controller,
            tuple(autos),
            pd.initial,
            pd.terminal,
            tuple(blocks),
            pd.extends,
            pd.span,
        )

    # ------------------------------------------------------------------ mappings
    def _map_term(self, e: A.Expr) -> tuple[ir.MapTerm, float]:
        """A mapping source as (term, coefficient)."""
        if isinstance(e, A.UnOp):
            t, k = self._map_term(e.arg)
            return t, (-k if e.op == "-" else k)
        if isinstance(e, A.BinOp) and e.op == "*":
            for a, b in ((e.left, e.right), (e.right, e.left)):
                lo, d = self.el.lower(a)
                if self.el.const(lo) is not None:
                    self.el.check_dim(d, U.NONE, a, "a mapping's factor")
                    t, k = self._map_term(b)
                    return t, k * self.el.const(lo)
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
            a, ka = self._map_term(e.left)
            b, kb = self._map_term(e.right)
            kb = -kb if e.op == "-" else kb
            return ir.Binary(
                "+", ir.Binary("*", ir.Const(ka), a), ir.Binary("*", ir.Const(kb), b)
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
        scaling = tuple(k if ch else 0.0 for k, ch in zip(ks, chans))
        input_frame = (
            self.scope.frame_only(kw["in"])
            if "in" in kw
            else self.scope.role_frame("wheelchair", "origin", c.span)
        )
        return ir.NormalizedScalar(tuple(chans), scaling, frame, axis, input_frame)  # type: ignore[arg-type]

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

    # ------------------------------------------------------------------ constraints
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
        if want == U.ANGLE and got in (None, U.ANGLE) and math.isfinite(value) and abs(value) > TAU:
            unit = "rad" if got == U.ANGLE else "no unit"
            self.diags.append(
                warning(
                    "degrees-as-radians",
                    f"{value:g} rad is more than a full turn; is this in degrees ({unit} given)?",
                    span_of(expr),
                    f"write `{value:g} deg`",
                )
            )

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
        params: list[tuple[str, object]] = []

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
            lo = self._vector(need("lo", 1), U.LENGTH, "the box's lower corner")
            hi = self._vector(need("hi", 2), U.LENGTH, "the box's upper corner")
            if len(lo) != 3 or len(hi) != 3:
                raise ResolveError(error("bad-vector", "box corners have three numbers", call.span))
            if any(a > b for a, b in zip(lo, hi)):
                raise ResolveError(
                    error("empty-range", "the box is empty: lo exceeds hi", call.span)
                )
            params += [("lo", tuple(lo)), ("hi", tuple(hi))]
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
        return ir.Manifold(name, kind, subject, ref, tuple(params), softness, s.span)  # type: ignore[arg-type]

    # ------------------------------------------------------------------ transitions
    def _transition(self, s: A.TransitionStmt, table: dict[str, A.PhaseDef]) -> ir.Transition:
        if s.target not in table:
            raise ResolveError(
                error(
                    "unknown-phase",
                    f"transition to `{s.target}`, which is not a phase",
                    s.span,
                    did_you_mean(s.target, table)
                    or f"declare `phase {s.target}` or write `-> {s.target} success when ...`",
                )
            )
        guard = self._guard(s.guard) if s.guard is not None else ir.And(())
        return ir.Transition(s.target, guard, s.span)

    def _guard(self, g: A.GuardNode) -> ir.Guard:
        if isinstance(g, A.GBool):
            args = tuple(self._guard(a) for a in g.args)
            if g.op == "not":
                return ir.Not(args[0])
            return ir.And(args) if g.op == "and" else ir.Or(args)
        if isinstance(g, A.GWord):
            if g.word == "trigger":
                if not self.scope.trigger:
                    raise ResolveError(
                        error(
                            "unknown-channel",
                            "the interface has no trigger",
                            g.span,
                            "add `trigger` to `interface:`",
                        )
                    )
                return ir.Trigger(g.span)
            if g.word == "auto done":
                return ir.AutoDone(g.span)
            if g.role not in self.scope.roles:
                raise ResolveError(
                    error(
                        "undefined-name",
                        f"`{g.role}` is not a parameter",
                        g.span,
                        did_you_mean(g.role or "", self.scope.roles),
                    )
                )
            return ir.GraspState(g.role, g.word == "grasped", g.span)
        if isinstance(g, A.GRange):
            e, d = self.el.lower(g.expr)
            if len(g.range.items) != 2:
                raise ResolveError(error("bad-range", "a range is `[lo, hi]`", g.range.span))
            lo, hi = self._range(g.range, d, g)
            return ir.InRange(e, lo, hi, g.span)
        lhs, dl = self.el.lower(g.left)
        rhs, dr = self.el.lower(g.right)
        if dl is not None and dr is not None and dl != dr:
            raise ResolveError(
                error(
                    "unit-mismatch",
                    f"comparing {U.describe(dl)} with {U.describe(dr)}",
                    span_of(g.right),
                )
            )
        c = self.el.const(rhs)
        op = "==" if g.op == "=" else g.op
        if c is None:
            return ir.Compare(ir.Binary("-", lhs, rhs), op, 0.0, g.span)
        self.el.check_dim(dr, dl, g.right, "the threshold")
        self._degrees(c, dl, dr, g.right)
        return ir.Compare(lhs, op, c, g.span)

    # ------------------------------------------------------------------ auto
    def _auto(self, s: A.AutoStmt) -> ir.AutoMotion:
        frame, dof = self.scope.frame_dof(s.target)
        from sctc.lower.exprs import dof_dim

        amount = self.el.constant(s.by, dof_dim(dof), "the motion")
        dur = self.el.constant(s.within, U.TIME, "the duration")
        if dur <= 0:
            raise ResolveError(
                error("bad-duration", "the duration must be positive", span_of(s.within))
            )
        return ir.AutoMotion(frame, dof, amount, dur, s.span)

    # ------------------------------------------------------------------ controller
    def _controller(
        self, flat: list[Flat], base: ir.ControllerParams, skill_level: bool = False
    ) -> ir.ControllerParams:
        c = base
        hand = base.hand
        joints = dict(hand.joints)
        jstiff = dict(hand.joint_stiffness)
        for f in flat:
            s = f.stmt
            try:
                if skill_level and not isinstance(s, A.CONTROLLER_STMTS):
                    self.diags.append(
                        error(
                            "misplaced-statement",
                            "only controller settings "
                            "(hand, safety, stiffness, damping, elbow, follow) "
                            "may stand outside a phase",
                            s.span,
                            "move it into a phase",
                        )
                    )
                elif isinstance(s, A.SafetyStmt):
                    v = self.el.constant(s.force, U.FORCE, "the safety threshold")
                    if v <= 0:
                        raise ResolveError(
                            error("bad-force", "the safety threshold is positive", s.span)
                        )
                    c = dataclasses.replace(c, safety_force=v)
                elif isinstance(s, A.StiffnessStmt):
                    tr, rot = list(c.translational_stiffness), list(c.rotational_stiffness)
                    for key, e in s.items:
                        if key in ("translation", "x", "y", "z"):
                            v = self.el.constant(e, U.LIN_STIFFNESS, f"the {key} stiffness")
                            idx = [0, 1, 2] if key == "translation" else ["x", "y", "z"].index(key)
                            for i in idx if isinstance(idx, list) else [idx]:
                                tr[i] = v
                        elif key in ("rotation", "roll", "pitch", "yaw"):
                            v = self.el.constant(e, U.ROT_STIFFNESS, f"the {key} stiffness")
                            idx = (
                                [0, 1, 2]
                                if key == "rotation"
                                else ["roll", "pitch", "yaw"].index(key)
                            )
                            for i in idx if isinstance(idx, list) else [idx]:
                                rot[i] = v
                        elif key == "nullspace":
                            c = dataclasses.replace(
                                c,
                                nullspace_stiffness=self.el.constant(
                                    e, U.ROT_STIFFNESS, "the null-space stiffness"
                                ),
                            )
                        else:
                            raise ResolveError(
                                error(
                                    "unknown-stiffness",
                                    f"unknown stiffness `{key}`",
                                    s.span,
                                    "use translation, rotation, x, y, z, roll, pitch, yaw "
                                    "or nullspace",
                                )
                            )
                        if v < 0:
                            raise ResolveError(
                                error("bad-stiffness", "stiffness is not negative", s.span)
                            )
                    c = dataclasses.replace(
                        c, translational_stiffness=tuple(tr), rotational_stiffness=tuple(rot)
                    )
                elif isinstance(s, A.DampingStmt):
                    v = self.el.constant(s.ratio, U.NONE, "the damping ratio")
                    if not 0 < v <= 2:
                        raise ResolveError(
                            error(
                                "bad-damping",
                                "a damping ratio is in (0, 2]",
                                s.span,
                                "0.7 is a good start",
                            )
                        )
                    c = dataclasses.replace(c, damping_ratio=v)
                elif isinstance(s, A.ElbowStmt):
                    q = self._vector(s.joints, U.ANGLE, "the elbow configuration")
                    if len(q) != 7:
                        raise ResolveError(error("bad-vector", "the arm has 7 joints", s.span))
                    c = dataclasses.replace(c, elbow=tuple(q))
                    if s.stiffness is not None:
                        c = dataclasses.replace(
                            c,
                            nullspace_stiffness=self.el.constant(
                                s.stiffness, U.ROT_STIFFNESS, "the null-space stiffness"
                            ),
                        )
                elif isinstance(s, A.FollowStmt):
                    lo = self._vector(s.lo, U.LENGTH, "the box's lower corner")
                    hi = self._vector(s.hi, U.LENGTH, "the box's upper corner")
                    if len(lo) != 3 or len(hi) != 3:
                        raise ResolveError(
                            error("bad-vector", "box corners have three numbers", s.span)
                        )
                    if any(a >= b for a, b in zip(lo, hi)):
                        raise ResolveError(error("empty-range", "the box is empty", s.span))
                    c = dataclasses.replace(
                        c, whole_body=ir.WholeBodyBounds(tuple(lo), tuple(hi), s.hold_heading, True)
                    )
                elif isinstance(s, A.HandStmt):
                    stiff = hand.stiffness
                    if s.stiffness is not None:
                        stiff = self.el.constant(s.stiffness, U.ROT_STIFFNESS, "the hand stiffness")
                    if s.joint is not None:
                        joints[s.joint] = self.el.constant(s.value, U.ANGLE, "a joint angle")
                        if s.stiffness is not None:
                            jstiff[s.joint] = stiff
                        hand = dataclasses.replace(
                            hand,
                            configuration="custom"
                            if hand.configuration == "open"
                            else hand.configuration,
                        )
                    else:
                        if s.configuration not in HAND_CONFIGURATIONS:
                            raise ResolveError(
                                error(
                                    "unknown-hand-configuration",
                                    f"unknown hand configuration `{s.configuration}`",
                                    s.span,
                                    did_you_mean(s.configuration, HAND_CONFIGURATIONS)
                                    or f"use one of {', '.join(HAND_CONFIGURATIONS)}",
                                )
                            )
                        if s.grasp is not None and s.grasp not in self.scope.roles:
                            raise ResolveError(
                                error(
                                    "undefined-name",
                                    f"`{s.grasp}` is not a parameter",
                                    s.span,
                                    did_you_mean(s.grasp, self.scope.roles),
                                )
                            )
                        hand = dataclasses.replace(
                            hand, configuration=s.configuration, stiffness=stiff, grasp=s.grasp
                        )
            except ResolveError as exc:
                self.diags.append(exc.diag)
        hand = dataclasses.replace(
            hand, joints=tuple(joints.items()), joint_stiffness=tuple(jstiff.items())
        )
        return dataclasses.replace(c, hand=hand)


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


def lower_skill(
    skill: A.SkillDef,
    blocks: dict[str, A.BlockDef],
    db: ObjectDB,
    kind: str = "sct",
    sources: dict[str, str] | None = None,
    instance_classes: dict[str, str] | None = None,
) -> tuple[ir.Skill | None, list[Diagnostic], set[str]]:
    """Lower one skill; ``instance_classes`` (role -> class of the bound world object) makes
    frames come from the objects the skill will run on rather than the declared classes."""
    lw = SkillLowerer(skill, blocks, db, kind, sources, instance_classes)
    try:
        out = lw.lower()
    except ResolveError as exc:  # a problem outside any statement
        lw.diags.append(exc.diag)
        out = None
    return out, lw.diags, lw.used_blocks


def quantity_si(num: A.Num) -> float:
    return quantity(num)[0]
