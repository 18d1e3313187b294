"""The tablet's task list: the skills that apply to the world's objects, each ready to run.

A task is a skill of the search path bound to world instances
(:func:`sctc.tasks.available_tasks`, from the object database and its class inheritance).
The study's tasks (pour water, open drawer, open door) keep their own start condition and
success criterion; any other skill starts at EDAN's home posture and succeeds when its FSM
reaches a success phase.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import NamedTuple

from sctc.episode.outcomes import Outcomes, SkillSuccess
from sctc.episode.tasks import TaskSpec, default_tasks
from sctc.objects.db import ObjectDB
from sctc.objects.world import World
from sctc.tasks import Task, available_tasks


class TaskEntry(NamedTuple):
    id: str  # "pour_water(grasped=thermos, target=mug)"
    skill: str
    binding: tuple[tuple[str, str], ...]
    needs_in_hand: tuple[str, ...]
    spec: TaskSpec

    def as_json(self) -> dict:
        return {
            "id": self.id,
            "skill": self.skill,
            "title": self.skill.replace("_", " "),
            "binding": {r: i for r, i in self.binding},
            "needs_in_hand": list(self.needs_in_hand),
        }


def _spec(task: Task, world: World) -> TaskSpec:
    for spec in default_tasks().values():
        if Path(str(spec.skill)).stem == task.skill and spec.binding == task.binding:
            return replace(spec, world=world.path)
    return TaskSpec(
        name=task.skill,
        skill=task.path,
        scene=world.scene or "",
        world=world.path,
        binding=task.binding,
        criterion=Outcomes((SkillSuccess(),)),
        timeout_s=300.0,
    )


def task_entries(world: World, db: ObjectDB) -> list[TaskEntry]:
    """Every task of the search path's skills on ``world``'s instances, study tasks first."""
    out = []
    for t in available_tasks(world, db):
        args = ", ".join(f"{r}={i}" for r, i in t.binding)
        out.append(
            TaskEntry(f"{t.skill}({args})", t.skill, t.binding, t.needs_in_hand, _spec(t, world))
        )
    study = set(default_tasks())
    return sorted(out, key=lambda e: (e.skill not in study, e.id))
