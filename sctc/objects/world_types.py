"""A world file's data: its object instances, how the robot starts, the world itself."""

from __future__ import annotations

from dataclasses import dataclass, field

from sctc.ir import IDENTITY, Pose, Span
from sctc.objects.db import ObjectDB


@dataclass(frozen=True)
class Instance:
    """An object of the world. ``cls`` is the class its frames and properties come from:
    the class as written, or ``<class>@<name>`` when the instance sets its own ``params``
    (``base_cls`` is then the class as written). ``built``: made from the class's model,
    not one of the base scene's own objects."""

    name: str
    cls: str
    pose: Pose = IDENTITY
    in_hand: bool = False
    span: Span | None = None  # where the instance is written
    base_cls: str = ""
    built: bool = False

    @property
    def written_cls(self) -> str:
        return self.base_cls or self.cls


@dataclass(frozen=True)
class WorldStart:
    """How an episode in this world starts: ``kind`` is ``home``, ``arm`` (``arm_q`` [rad]),
    ``before`` (the hand ``back`` [m] behind ``instance``'s grasp frame) or ``in_hand``."""

    kind: str = "home"
    instance: str | None = None
    back: float = 0.15
    arm_q: tuple[float, ...] | None = None
    span: Span | None = None


@dataclass(frozen=True)
class World:
    path: str
    scene: str | None
    wheelchair: Pose
    instances: tuple[Instance, ...]
    start: WorldStart | None = None
    # the object classes with the instances' own (``<class>@<name>``); None: the one loaded
    db: ObjectDB | None = field(default=None, compare=False, repr=False)

    @property
    def built(self) -> tuple[Instance, ...]:
        """The instances built from their classes' models."""
        return tuple(i for i in self.instances if i.built)

    def instance(self, name: str) -> Instance:
        for i in self.instances:
            if i.name == name:
                return i
        raise KeyError(name)
