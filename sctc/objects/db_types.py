"""The object database's data: a class, its frames, its model, its typed properties."""

from __future__ import annotations

import re
from dataclasses import dataclass

from sctc.diagnostics import Diagnostic
from sctc.errors import SctcError
from sctc.ir import IDENTITY, Pose, Span
from sctc.ir import units as U

# names a property may not take: they already mean something after `role.`
RESERVED = frozenset(
    {"x", "y", "z", "roll", "pitch", "yaw", "alpha", "beta", "gamma", "position", "orientation"}
)
CLASS_KEYS = ("is", "doc", "frames", "properties", "model", "hold")
# the hand presets that hold an object (`hold:` of a class: how the hand takes it)
HOLDING_PRESETS = ("power", "pinch", "hook", "hold")
_QUANTITY = re.compile(r"^\s*([-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?)\s*([A-Za-z*/]*)\s*$")


class ObjectDBError(SctcError, ValueError):
    """The object classes do not load; ``diagnostics`` say where and why."""

    def __init__(self, diagnostics: list[Diagnostic]):
        self.diagnostics = diagnostics
        first = diagnostics[0] if diagnostics else None
        where = f"{first.span.path}:{first.span.line}: " if first and first.span else ""
        super().__init__(where + (first.message if first else "object classes do not load"))


@dataclass(frozen=True)
class FrameSpec:
    """A class frame: a constant offset from the object origin, or a derived facing frame.

    ``raw`` keeps the six coordinates as written (x, y, z [m], roll, pitch, yaw [rad]) when
    any is an expression of the class's properties (``height / 2``); ``offset`` is then
    evaluated for the class that uses the frame (a subclass's or an instance's sizes).
    ``on`` (written ``part:``) names the part of the object's model the frame rides on (a
    door's ``leaf``); None is the model's default part."""

    name: str
    offset: Pose = IDENTITY
    facing_body: str | None = None  # frame of the same object
    facing_toward: tuple[str, str] | None = None  # (role, frame); role "goal" = skill target
    raw: tuple[object, ...] | None = None
    on: str | None = None
    span: Span | None = None


@dataclass(frozen=True)
class ModelSpec:
    """A class's physical model: a parametric ``builder`` (sctc.objects.models) or an MJCF
    file (``mjcf``, an absolute path) whose first body is the object."""

    builder: str | None = None
    mjcf: str | None = None
    span: Span | None = None


@dataclass(frozen=True)
class Property:
    """A typed property: ``value`` in SI units, its dimension, and how it was written."""

    name: str
    value: float
    dim: U.Dim = U.NONE
    text: str = ""
    span: Span | None = None


@dataclass(frozen=True)
class ClassInfo:
    name: str
    parent: str | None
    doc: str = ""
    frames: tuple[FrameSpec, ...] = ()
    properties: tuple[Property, ...] = ()
    span: Span | None = None  # where the class is defined
    model: ModelSpec | None = None
    hold: str | None = None  # the hand preset that holds it (None: the parent's, or power)
