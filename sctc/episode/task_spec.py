"""A task's description: which skill, scene and world, how an episode starts, and the
criterion of its success."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from sctc.episode.vary import VaryGroup

if TYPE_CHECKING:
    from sctc.codegen.compile import CompiledSkill
    from sctc.sim import Simulation


class Criterion(Protocol):
    """Success measured in simulation. ``progress`` in [0, 1]; ``done`` when achieved."""

    def bind(self, sim: Simulation) -> None: ...

    def progress(self, sim: Simulation) -> float: ...

    def done(self, sim: Simulation) -> bool: ...


@dataclass(frozen=True)
class TaskSpec:
    """One task of the study.

    ``skill``: a skill file (``.sct``/``.yaml``, relative to ``skills/`` or absolute), a
    ``.sctc`` artifact, or a ``CompiledSkill``. ``binding``: role -> scene instance.
    ``tracked``: role -> the frame perception sees (the origin is recovered through the
    object database). ``start``: ``"home"``, ``"in_hand"`` (the instance of the first held
    role is grasped by the hand, through contact, before the episode starts) or ``"before"``
    (the hand turned towards the first role's grasp frame, ``start_back`` [m] behind it).
    ``arm_q``: start posture [rad] (``None``: EDAN's home). ``safety_force`` [N]: the
    manual baseline's threshold (shared control uses the skill's).
    """

    name: str
    skill: str | Path | CompiledSkill
    scene: str
    world: str
    binding: tuple[tuple[str, str], ...]
    criterion: Criterion = field(compare=False)
    timeout_s: float = 120.0
    start: str = "home"
    in_hand: tuple[str, ...] = ()  # roles held from the start
    tracked: tuple[tuple[str, str], ...] = ()
    arm_q: tuple[float, ...] | None = None
    start_back: float = 0.15  # [m]
    safety_force: float | None = None  # [N] manual control's; None: the skill's
    liquid: bool = False
    vary: tuple[VaryGroup, ...] = ()  # placement ranges for varied trials (sctc.episode.vary)
    start_role: str | None = None  # the role a "before" start turns to (None: the first)
    start_explicit: bool = False  # the task sets its start; else the world's ``start`` holds

    @property
    def roles(self) -> dict[str, str]:
        return dict(self.binding)
