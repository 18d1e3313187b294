"""Which skills apply to a world: the task list the wheelchair's tablet shows."""

from __future__ import annotations

import itertools
from pathlib import Path
from typing import NamedTuple

from sctc import ir
from sctc.frontend import check_file
from sctc.objects.db import ObjectDB
from sctc.objects.world import World
from sctc.paths import skills_dir


class Task(NamedTuple):
    skill: str
    path: str
    binding: tuple[tuple[str, str], ...]  # (role, instance)
    needs_in_hand: tuple[str, ...]  # instances that must be grasped first

    def label(self) -> str:
        args = ", ".join(f"{r}={i}" for r, i in self.binding)
        out = f"{self.skill}({args})"
        if self.needs_in_hand:
            out += f"  [after grasping {', '.join(self.needs_in_hand)}]"
        return out


def bundled_skills(root: Path | None = None) -> list[Path]:
    """Skill files shipped in ``skills/`` (library blocks in ``skills/lib`` excluded)."""
    root = root or skills_dir()
    out = []
    for p in sorted(root.rglob("*")):
        parts = p.relative_to(root).parts
        # libraries hold blocks; the paper's listings are references, not tasks; a user's
        # root also holds object classes, worlds and task files
        skip = ("lib", "paper", "objects", "worlds", "tasks")
        if p.suffix not in (".sct", ".yaml", ".yml") or any(d in parts for d in skip):
            continue
        out.append(p)
    return out


def search_path_skills() -> list[Path]:
    """The skills of every folder on the search path (``$SCTC_PATH``), then the bundled."""
    from sctc.analyze.program import search_path

    seen: list[Path] = []
    for root in search_path():
        for p in bundled_skills(root):
            if p.resolve() not in seen:
                seen.append(p.resolve())
    return seen


def bindings(skill: ir.Skill, world: World, db: ObjectDB) -> list[Task]:
    """Every assignment of distinct world instances to the skill's parameters."""
    options = []
    for p in skill.parameters:
        options.append([i for i in world.instances if db.is_a(i.cls, p.cls)])
    tasks = []
    for combo in itertools.product(*options):
        if len({i.name for i in combo}) != len(combo):
            continue
        need = tuple(i.name for p, i in zip(skill.parameters, combo) if p.in_hand and not i.in_hand)
        binding = tuple((p.name, i.name) for p, i in zip(skill.parameters, combo))
        tasks.append(Task(skill.name, skill.source_path, binding, need))
    return tasks


def available_tasks(
    world: World, db: ObjectDB, skill_files: list[Path] | None = None
) -> list[Task]:
    """The tasks of ``world``: each skill (by default every skill on the search path) with
    each way its parameters bind to distinct instances."""
    out = []
    db = world.db or db  # the instances' own classes (their ``params``)
    for path in skill_files if skill_files is not None else search_path_skills():
        res = check_file(path, db, run_lint=False)
        if res.skill is None:
            continue
        out += bindings(res.skill, world, db)
    # tasks that need nothing first come first
    return sorted(out, key=lambda t: (bool(t.needs_in_hand), t.skill, t.binding))
