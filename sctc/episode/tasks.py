"""Tasks: which skill, scene and world, how an episode starts and when it has succeeded.

The tasks are data: task files (``sctc.episode.taskfile``) whose outcomes are measured on the
simulation's ground truth (``sctc.episode.outcomes``). Any other skill runs in a world as a
task whose one outcome is its own ``success`` phase (:func:`task_for_world`)."""

from __future__ import annotations

import logging
from pathlib import Path

from sctc import ir
from sctc.episode.outcomes import Outcomes, SkillSuccess
from sctc.episode.task_spec import Criterion as Criterion
from sctc.episode.task_spec import TaskSpec as TaskSpec

_LOG = logging.getLogger("sctc.episode.tasks")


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
