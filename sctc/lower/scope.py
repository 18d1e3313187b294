"""Name resolution: dotted references to frames, DoFs, channels and well-known names."""

from __future__ import annotations

from dataclasses import dataclass, field

from sctc import ir
from sctc.diagnostics import Diagnostic, did_you_mean, error
from sctc.errors import SctcError
from sctc.frontend.parse import ast as A
from sctc.objects.db import ObjectDB, Property

DOF_ALIASES = {
    "x": "x",
    "y": "y",
    "z": "z",
    "roll": "roll",
    "pitch": "pitch",
    "yaw": "yaw",
    "alpha": "roll",
    "beta": "pitch",
    "gamma": "yaw",
}
AXES = ("x", "y", "z")
WORLD = ir.WorldFrame("world", "origin")
# Well-known roles every skill can name, and their object classes.
BUILTIN_ROLES = {"ee": "ee", "wheelchair": "wheelchair", "world": "world"}


class ResolveError(SctcError):
    def __init__(self, diag: Diagnostic):
        super().__init__(diag.message)
        self.diag = diag


@dataclass(frozen=True)
class Role:
    """A parameter: its declared class, and the class whose frames it uses.

    ``instance_cls`` is the class of the world object it is bound to, when the skill is
    compiled for a world: a thermos bound to a `bottle` parameter has the thermos's tip.
    """

    name: str
    cls: str
    in_hand: bool = False
    instance_cls: str | None = None

    @property
    def frame_cls(self) -> str:
        return self.instance_cls or self.cls


@dataclass
class Scope:
    """What names mean inside one skill (mutable only while the skill is being lowered)."""

    db: ObjectDB
    roles: dict[str, Role]
    frames: dict[str, ir.FrameExpr]
    channels: tuple[str, ...]
    trigger: bool
    goal_role: str | None
    used_frames: set[str] = field(default_factory=set)

    # ----------------------------------------------------------------- frames
    def names(self) -> list[str]:
        return list(self.roles) + list(self.frames) + list(BUILTIN_ROLES) + list(self.channels)

    def role_class(self, role: str) -> str | None:
        """The class whose frames and properties ``role`` has (None: not a role)."""
        if role in self.roles:
            return self.roles[role].frame_cls
        return BUILTIN_ROLES.get(role)

    def property(self, role: str, name: str) -> Property | None:
        """Property ``name`` of the object bound to ``role`` [SI], if it is one (a frame of
        the same name wins; classes cannot define both)."""
        cls = self.role_class(role)
        if cls is None or name in self.db.frames(cls):
            return None
        return self.db.properties(cls).get(name)

    def role_frame(self, role: str, frame: str, span) -> ir.FrameExpr:
        """Frame ``frame`` of the object bound to ``role``."""
        if role == "ee":
            specs = self.db.frames("ee")
            if frame not in specs:
                raise ResolveError(
                    error(
                        "unknown-frame",
                        f"the end-effector has no frame `{frame}`",
                        span,
                        did_you_mean(frame, specs),
                    )
                )
            return ir.EEFrame(frame, None, specs[frame].offset)
        if role in ("world",):
            return WORLD
        cls = "wheelchair" if role == "wheelchair" else self.roles[role].frame_cls
        specs = self.db.frames(cls)
        if frame not in specs:
            raise ResolveError(
                error(
                    "unknown-frame",
                    f"`{role}` is a `{cls}`, which has no frame `{frame}`",
                    span,
                    did_you_mean(frame, specs) or f"its frames are: {', '.join(sorted(specs))}",
                )
            )
        spec = specs[frame]
        if spec.facing_body is not None:
            body = self.role_frame(role, spec.facing_body, span)
            trole, tframe = spec.facing_toward or ("goal", "opening")
            if trole == "goal":
                if self.goal_role is None:
                    raise ResolveError(
                        error(
                            "no-goal",
                            f"frame `{role}.{frame}` faces the skill's goal, but the skill "
                            "has no target parameter",
                            span,
                            "add a parameter such as `target: container`",
                        )
                    )
                trole = self.goal_role
            toward = self.role_frame(trole, tframe, span)
            return ir.FacingFrame(f"{role}.{frame}", body, toward, WORLD)
        if role != "wheelchair" and self.roles[role].in_hand:
            return ir.EEFrame(frame, role, spec.offset)
        return ir.WorldFrame(role, frame, spec.offset)

    def frame(self, ref: A.Ref, allow_rest: int = 1) -> tuple[ir.FrameExpr, tuple[str, ...]]:
        """Resolve the frame part of ``ref``; return it and the remaining parts (a DoF...)."""
        parts = ref.parts
        head = parts[0]
        if head in self.frames:
            self.used_frames.add(head)
            frame, rest = self.frames[head], parts[1:]
        elif head in self.roles or head in BUILTIN_ROLES:
            cls = self.roles[head].frame_cls if head in self.roles else BUILTIN_ROLES[head]
            specs = self.db.frames(cls)
            if len(parts) > 1 and parts[1] in specs:
                frame, rest = self.role_frame(head, parts[1], ref.span), parts[2:]
            else:
                default = "tcp" if head == "ee" else "origin"
                frame, rest = self.role_frame(head, default, ref.span), parts[1:]
                if rest and rest[0] not in DOF_ALIASES and rest[0] not in ("position",):
                    props = self.db.properties(cls)
                    if rest[0] in props:
                        raise ResolveError(
                            error(
                                "property-not-frame",
                                f"`{head}.{rest[0]}` is a property of `{cls}` "
                                f"({props[rest[0]].text}), not a frame",
                                ref.span,
                                f"use it where a number goes, e.g. `radius = {head}.{rest[0]}`",
                            )
                        )
                    raise ResolveError(
                        error(
                            "unknown-frame",
                            f"`{head}` is a `{cls}`, which has no frame `{rest[0]}`",
                            ref.span,
                            did_you_mean(rest[0], list(specs) + list(DOF_ALIASES) + list(props))
                            or f"its frames are: {', '.join(sorted(specs))}"
                            + (f"; its properties: {', '.join(sorted(props))}" if props else ""),
                        )
                    )
        else:
            raise ResolveError(
                error(
                    "undefined-name",
                    f"`{head}` is not defined",
                    ref.span,
                    did_you_mean(head, self.names()),
                )
            )
        if len(rest) > allow_rest:
            raise ResolveError(
                error("bad-reference", f"`{ref.dotted}` has too many parts", ref.span)
            )
        return frame, rest

    def frame_only(self, ref: A.Ref) -> ir.FrameExpr:
        frame, rest = self.frame(ref, allow_rest=0)
        return frame

    def frame_arg(self, value: A.Expr, what: str, span: ir.Span) -> ir.FrameExpr:
        """The frame an argument names (``in = wheelchair.origin``); a number or an
        expression there is an error at ``span`` (the argument's, or its call's)."""
        if not isinstance(value, A.Ref):
            raise ResolveError(
                error(
                    "bad-call",
                    f"{what} takes a frame",
                    getattr(value, "span", None) or span,
                    "name one, for example `in = wheelchair.origin`",
                )
            )
        return self.frame_only(value)

    def frame_dof(self, ref: A.Ref) -> tuple[ir.FrameExpr, str]:
        frame, rest = self.frame(ref)
        if not rest:
            raise ResolveError(
                error(
                    "missing-dof",
                    f"`{ref.dotted}` is a frame; name one of its DoFs",
                    ref.span,
                    f"for example `{ref.dotted}.z` or `{ref.dotted}.pitch`",
                )
            )
        dof = rest[0]
        if dof not in DOF_ALIASES:
            raise ResolveError(
                error(
                    "unknown-dof",
                    f"`{dof}` is not a DoF",
                    ref.span,
                    did_you_mean(dof, DOF_ALIASES) or "DoFs are x, y, z, roll, pitch, yaw",
                )
            )
        return frame, DOF_ALIASES[dof]

    def frame_axis(self, ref: A.Ref) -> tuple[ir.FrameExpr, str]:
        frame, rest = self.frame(ref)
        if not rest or rest[0] not in AXES:
            raise ResolveError(
                error(
                    "missing-axis",
                    f"`{ref.dotted}` must name an axis: x, y or z",
                    ref.span,
                    f"for example `{ref.dotted}.x`" if not rest else None,
                )
            )
        return frame, rest[0]


def moves_with_ee(f: ir.FrameExpr) -> bool:
    """True when the frame's origin and orientation follow the end-effector target pose."""
    if isinstance(f, ir.EEFrame):
        return True
    if isinstance(f, ir.FacingFrame):
        return moves_with_ee(f.body)
    if isinstance(f, ir.OffsetFrame):
        return moves_with_ee(f.base)
    return False


def frame_name(f: ir.FrameExpr) -> str:
    if isinstance(f, ir.EEFrame):
        return f"{f.via}.{f.frame}" if f.via else f"ee.{f.frame}"
    if isinstance(f, ir.WorldFrame):
        return f"{f.role}.{f.frame}"
    return f.name
