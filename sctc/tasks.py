"""Which skills apply to a world: the task list the wheelchair's tablet shows."""

from __future__ import annotations

from pathlib import Path

from sctc.objects.binding import Task as Task
from sctc.objects.binding import bindings as bindings
from sctc.objects.db import ObjectDB
from sctc.objects.world import World
from sctc.paths import skills_dir
from sctc.verify import check_file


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
    from sctc.frontend.analyze.program import search_path

    seen: list[Path] = []
    for root in search_path():
        for p in bundled_skills(root):
            if p.resolve() not in seen:
                seen.append(p.resolve())
    return seen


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
