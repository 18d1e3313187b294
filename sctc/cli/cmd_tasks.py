"""``sctc tasks``: the skills that apply to a world's objects."""

from __future__ import annotations

from sctc.cli.common import add_objects_option, print_diags


def add_arguments(c) -> None:
    c.add_argument("scene", metavar="WORLD", help="a world file, or kitchen, drawer, door")
    c.add_argument("--format", choices=("text", "json"), default="text")
    add_objects_option(c)


def run(args) -> int:
    import json

    from sctc.objects import load_world
    from sctc.objects.db import load_db_checked
    from sctc.tasks import available_tasks

    db, diags = load_db_checked()
    world, wdiags = load_world(args.scene, db)
    diags += wdiags
    if world is None or any(d.is_error for d in diags):
        from sctc.diagnostics import read_sources

        print_diags(diags, read_sources(diags), "text")
        return 1
    tasks = available_tasks(world, db)
    if args.format == "json":
        print(
            json.dumps(
                {
                    "world": world.path,
                    "tasks": [
                        {
                            "skill": t.skill,
                            "path": t.path,
                            "binding": dict(t.binding),
                            "needs_in_hand": list(t.needs_in_hand),
                        }
                        for t in tasks
                    ],
                },
                indent=2,
            )
        )
    else:
        names = ", ".join(f"{i.name} ({i.cls})" for i in world.instances)
        print(f"objects: {names}")
        for t in tasks:
            print("  " + t.label())
        if not tasks:
            print("  no skill applies to these objects")
    return 0
