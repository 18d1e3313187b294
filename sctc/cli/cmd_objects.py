"""``sctc objects``: the object classes, or the model builders."""

from __future__ import annotations

import sys

from sctc.cli.common import add_objects_option, print_diags


def add_arguments(c) -> None:
    c.add_argument("names", nargs="*", metavar="CLASS", help="only these classes (or builders)")
    c.add_argument(
        "--builders", action="store_true", help="the parametric models and their parameters"
    )
    c.add_argument(
        "--markdown", action="store_true", help="the reference of docs/objects.md, in Markdown"
    )
    add_objects_option(c)


def run(args) -> int:
    """The classes on the search path (parent, model, properties, frames), or the builders of
    parametric models with their parameters and defaults."""
    from sctc.diagnostics import did_you_mean, read_sources

    if args.builders:
        from sctc.objects.models import builders

        known = builders()
        for n in args.names:
            if n not in known:
                hint = did_you_mean(n, known) or f"builders: {', '.join(sorted(known))}"
                print(f"sctc objects: no builder `{n}`; {hint}", file=sys.stderr)
                return 1
        units = {"length": "m", "angle": "rad", "mass": "kg"}
        for name, b in sorted(known.items()):
            if args.names and name not in args.names:
                continue
            kind = "loose" if b.free else "fixed"
            print(
                f"{name} ({kind}; parts: {', '.join(b.parts)}; frames on `{b.frames_on}`"
                + (f"; joints: {', '.join(b.joints)}" if b.joints else "")
                + ")"
            )
            print(f"  {b.doc}")
            for prm in b.params:
                unit = units.get(prm.dim, "")
                print(f"  {prm.name:<16} {prm.default:g} {unit:<4} {prm.doc}")
        return 0
    from sctc.objects.db import load_db_checked

    db, diags = load_db_checked()
    if diags:
        print_diags(diags, read_sources(diags), "text")
        return 1
    if args.markdown:
        from sctc.objects.reference import classes_markdown

        sys.stdout.write(classes_markdown(db))
        return 0
    for n in args.names:
        if not db.has(n):
            hint = did_you_mean(n, db.names) or f"classes: {', '.join(sorted(db.names))}"
            print(f"sctc objects: no class `{n}`; {hint}", file=sys.stderr)
            return 1
    for c in sorted(db.classes, key=lambda c: c.name):
        if args.names and c.name not in args.names:
            continue
        found = db.model(c.name)
        model = ""
        if found is not None:
            m = found[1]
            model = f"; model: {m.builder or m.mjcf}" + (
                f" (from {found[0]})" if found[0] != c.name else ""
            )
        where = f"{c.span.path}:{c.span.line}" if c.span else ""
        print(f"{c.name}" + (f" is {c.parent}" if c.parent else "") + model + f"  [{where}]")
        props = db.properties(c.name)
        if props:
            print("  properties: " + ", ".join(f"{p.name} = {p.text}" for p in props.values()))
        print("  frames: " + ", ".join(sorted(db.frames(c.name))))
    return 0
