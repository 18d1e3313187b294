"""Tasks: which skill, scene and world, how an episode starts and when it has succeeded.

The tasks are data: task files (``sctc.episode.taskfile``) whose outcomes are measured on the
simulation's ground truth (``sctc.episode.outcomes``). Any other skill runs in a world as a
task whose one outcome is its own ``success`` phase (:func:`task_for_world`)."""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from sctc import ir
from sctc.episode.outcomes import Outcomes, SkillSuccess
from sctc.episode.vary import VaryGroup

if TYPE_CHECKING:
    from sctc.codegen.compile import CompiledSkill
    from sctc.sim import Simulation


class Criterion(Protocol):
    """Success measured in simulation. ``progress`` in [0, 1]; ``done`` when achieved."""

    def bind(self, sim: Simulation) -> None: ...

    def progress(self, sim: Simulation) -> float: ...

    def done(self, sim: Simulation) -> bool: ...


_LOG = logging.getLogger("sctc.episode.tasks")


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


def default_tasks() -> dict[str, TaskSpec]:
    """A fresh registry of the task files on the search path (``models/tasks/*.yaml``, then
    each ``$SCTC_PATH`` root's ``tasks/``): outcomes hold per-episode state, so each run
    gets its own. A task file that does not load is left out, with a warning
    (:func:`broken_tasks` says why)."""
    from sctc.episode.taskfile import load_tasks

    broken: dict = {}
    tasks = load_tasks(broken=broken)
    for name, diags in broken.items():
        d = diags[0]
        where = f"{d.span.path}:{d.span.line}:{d.span.column}: " if d.span else ""
        _LOG.warning("task `%s` is left out: %s%s", name, where, d.message)
    return tasks


def broken_tasks() -> dict[str, list]:
    """The task files on the search path that do not load: name -> their diagnostics."""
    from sctc.episode.taskfile import load_tasks

    broken: dict = {}
    load_tasks(broken=broken)
    return broken


TASKS: dict[str, TaskSpec] = default_tasks()


def task_for_world(
    skill: ir.Skill,
    path: str | Path,
    world_path: str,
    scene: str,
    binding: tuple[tuple[str, str], ...],
    timeout_s: float = 120.0,
) -> TaskSpec:
    """A task for any skill in any world: its roles bound (``sctc.objects.binding``), its
    success the skill's own ``success`` phase. An ``in hand`` role starts held: the hand
    grasps that instance through contact before the episode starts."""
    held = tuple(p.name for p in skill.parameters if p.in_hand)
    return TaskSpec(
        name=skill.name,
        skill=Path(path).resolve(),
        scene=scene,
        world=world_path,
        binding=binding,
        criterion=Outcomes((SkillSuccess(),)),
        timeout_s=timeout_s,
        start="in_hand" if held else "home",
        in_hand=held[:1],
        start_explicit=bool(held),
    )
