"""Lowering a skill's AST to the IR (``sctc.ir``): phases, mappings, constraints, guards."""

from __future__ import annotations

import dataclasses
import hashlib

from sctc import ir
from sctc.diagnostics import Diagnostic, did_you_mean, error, warning
from sctc.frontend.analyze.plausible import implausible
from sctc.frontend.parse import ast as A
from sctc.ir import units as U
from sctc.lower.constraints import ConstraintLowering
from sctc.lower.controller import KEEP_HAND, ControllerLowering
from sctc.lower.expand import Flat, phase_statements
from sctc.lower.exprs import ExprLowerer, quantity, span_of
from sctc.lower.mappings import MappingLowering
from sctc.lower.scope import WORLD, ResolveError, Role, Scope
from sctc.objects.db import ObjectDB


def _written_unit(e: A.Expr) -> str | None:
    num = e.arg if isinstance(e, A.UnOp) else e
    return num.unit if isinstance(num, A.Num) else None


def _rate(el: ExprLowerer, e: A.Expr, dim: U.Dim, what: str) -> float:
    v = el.constant(e, dim, what)
    d = implausible(v, dim, _written_unit(e), span_of(e), what)
    if d is not None:
        el.diags.append(d)
    return v


class SkillLowerer(MappingLowering, ConstraintLowering, ControllerLowering):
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
        goal: str | None = None
        for name in ("goal", "target"):
            if name in roles and not roles[name].in_hand:
                goal = name
                break
        if goal is None:
            goal = next((r.name for r in roles.values() if not r.in_hand), None)
        channels: tuple[str, ...] = ("x1", "x2", "x3")
        trigger = True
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
        iface = ir.Interface(channels, trigger, span=sk.interface.span if sk.interface else None)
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
            [Flat(s, None, ()) for s in sk.defaults],
            ir.ControllerParams(hand=KEEP_HAND),
            skill_level=True,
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
                origin = scope.frame_only(fd.facing_from) if fd.facing_from is not None else None
                frame = ir.FacingFrame(fd.name, base, toward, WORLD, origin)
            if fd.offset is not None or fd.rotated is not None:
                xyz = self._vec3(fd.offset, U.LENGTH, "an offset") if fd.offset else (0, 0, 0)
                rpy = self._vec3(fd.rotated, U.ANGLE, "a rotation") if fd.rotated else (0, 0, 0)
                self._plausible_vec(fd.offset, xyz, U.LENGTH, "an offset")
                self._plausible_vec(fd.rotated, rpy, U.ANGLE, "a rotation")
                frame = ir.OffsetFrame(fd.name, frame, ir.Pose(xyz, rpy))
            elif fd.facing is None:
                frame = ir.OffsetFrame(fd.name, base, ir.IDENTITY)
        except ResolveError as exc:
            self.diags.append(exc.diag)
            return
        scope.frames[fd.name] = frame
        scope.used_frames.discard(fd.name)

    def _plausible_vec(self, v: A.Vec | None, vals, dim: U.Dim, what: str) -> None:
        """One warning for the first implausible item of a written list (a unit slip)."""
        if v is None:
            return
        for item, val in zip(v.items, vals):
            unit = _written_unit(item) or v.unit
            d = implausible(val, dim, unit, span_of(item), what)
            if d is not None:
                self.diags.append(d)
                return

    def _vec3(self, v: A.Vec, dim: U.Dim, what: str) -> tuple[float, float, float]:
        vals = self._vector(v, dim, what)
        if len(vals) != 3:
            raise ResolveError(error("bad-vector", f"{what} needs three numbers", v.span))
        return (vals[0], vals[1], vals[2])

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
        drive: ir.AutoDrive | None = None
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
                elif isinstance(s, A.AutoDriveStmt):
                    if drive is not None:
                        raise ResolveError(
                            error("several-drives", "a phase drives the chair once", s.span)
                        )
                    drive = self._auto_drive(s)
            except ResolveError as exc:
                self.diags.append(exc.diag)
        controller = self._controller(flat, defaults)
        if drive is not None and autos:
            self.diags.append(
                error(
                    "drive-and-move",
                    "a phase either moves the hand (`auto move`) or drives the chair "
                    "(`auto drive`), not both",
                    drive.span,
                    "split it into two phases, one after the other (`-> next when auto done`)",
                )
            )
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
            drive,
        )

    # ------------------------------------------------------------------ mappings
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

    def _auto_drive(self, s: A.AutoDriveStmt) -> ir.AutoDrive:
        goal = self.scope.frame_only(s.target)
        dur = self.el.constant(s.within, U.TIME, "the time limit")
        if dur <= 0:
            raise ResolveError(
                error("bad-duration", "the time limit must be positive", span_of(s.within))
            )
        return ir.AutoDrive(goal, dur, s.span)

    # ------------------------------------------------------------------ controller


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
